"""Sphinx workarounds for the book's HTML assets (Jupyter Book 1 on Sphinx 7.4).

The built book must make no request outside the server that serves it, and must
load without console errors. Two things in the toolchain break that:

- Sphinx 7.4 registers an inline script added by an extension after the builder
  starts (``app.add_js_file(None, body=...)``) twice: once with filename ``None``
  and again, before writing, with filename ``""``. Two extensions JB1 loads do
  this (sphinx-togglebutton and sphinx-thebe), so every page declared
  ``const THEBE_JS_URL`` twice and the browser logged "Identifier 'THEBE_JS_URL'
  has already been declared". :func:`dedupe_scripts` drops such duplicates.
- matplotlib's ``Animation.to_jshtml`` (used by ``pendulum.plots.animation_html``)
  starts with a ``<link>`` to Font Awesome 4 on a CDN for its button icons. The
  theme already ships Font Awesome, whose script draws those icons (``fa fa-play``
  and the other v4 names), so :func:`drop_cdn_stylesheets` removes the link.
- The same animation is an ``<img>`` without alt text (myst-nb's ``image: alt`` cell
  option applies to image outputs only). :func:`animation_alt_text` gives it the alt
  text of its cell's ``:mystnb: image: alt:`` option.
"""

from __future__ import annotations

import html
import re

from docutils import nodes

#: Stylesheets that notebook outputs link from CDNs and the book already provides.
CDN_STYLESHEET = re.compile(
    r"<link\s+rel=\"stylesheet\"\s+href=\"https://maxcdn\.bootstrapcdn\.com/"
    r"font-awesome/[0-9.]+/css/font-awesome(?:\.min)?\.css\"\s*/?>\s*",
    re.IGNORECASE,
)


def _script_key(js) -> tuple:
    return (js.filename or "", js.priority, tuple(sorted(js.attributes.items())))


def dedupe_scripts(app, pagename, templatename, context, doctree) -> None:
    scripts = context.get("script_files")
    if not scripts:
        return
    seen: set[tuple] = set()
    unique = []
    for js in scripts:
        key = _script_key(js)
        if key not in seen:
            seen.add(key)
            unique.append(js)
    scripts[:] = unique


def drop_cdn_stylesheets(app, pagename, templatename, context, doctree) -> None:
    body = context.get("body")
    if body:
        context["body"] = CDN_STYLESHEET.sub("", body)


#: The frame image of ``Animation.to_jshtml`` (``<img id="_anim_img<uid>">``), without alt.
ANIMATION_IMG = re.compile(r"<img\s+id=\"_anim_img[0-9a-f]+\"(?![^>]*\balt=)", re.IGNORECASE)


def animation_alt_text(app, doctree, docname) -> None:
    for cell in doctree.findall(nodes.container):
        if cell.get("nb_element") != "cell_code":
            continue
        alt = ((cell.get("cell_metadata") or {}).get("mystnb") or {}).get("image", {}).get("alt")
        if not alt:
            continue
        attr = f'alt="{html.escape(" ".join(str(alt).split()), quote=True)}"'
        for raw in list(cell.findall(nodes.raw)):
            if "html" in raw.get("format", "").split() and ANIMATION_IMG.search(raw.astext()):
                text = ANIMATION_IMG.sub(lambda m, a=attr: f"{m.group(0)} {a}", raw.astext())
                raw.replace_self(nodes.raw(text, text, format=raw["format"]))


def setup(app):
    # After myst-nb has added its per-page (widget) scripts.
    app.connect("html-page-context", dedupe_scripts, priority=900)
    app.connect("html-page-context", drop_cdn_stylesheets, priority=900)
    app.connect("doctree-resolved", animation_alt_text)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
