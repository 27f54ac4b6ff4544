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

Two more keep pages light and figures the same size of type:

- myst-nb adds the widget manager (require.js, the 3.6 MB html-manager) and the
  notebook's widget state to every page whose notebook saved any widget state, even
  when no widget is displayed on it (a progress bar or a widget made in a cell that is
  not shown). :func:`drop_idle_widget_manager` keeps them only on a page that shows a
  live widget (a ``widget-view+json`` output).
- A figure is shown at the size it was drawn for: :func:`figure_widths` gives every
  cell-output PNG the CSS width of its size in inches (pixels / its dpi x 96 px), so
  that 10 pt type is 13 px on the screen in every figure, whatever its pixel size
  (a wide figure shrinks to the column). A figure drawn wider than the column links
  to the full-size image (Sphinx's scaled-image link): tap it on a phone.
- :func:`plain_marks` writes the execution table's ✅ as "✓ ran": without an emoji font
  (a plain Linux desktop) the emoji is an empty box.
- :func:`true_minus` writes the sign of a glued number ("{glue:text}`x:+.1f`", which
  Python formats with a hyphen-minus) as a true minus sign, like the tables' numbers.
- :func:`compress_images` re-encodes the built PNGs as 8-bit palette PNGs when that
  saves more than a tenth of the file (line figures: a third of the size, same look);
  the results are kept in ``_build/.png_cache`` by the hash of their source, so a
  rebuild does not encode them again.
"""

from __future__ import annotations

import hashlib
import html
import re
import shutil
from pathlib import Path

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


#: myst-nb's execution table marks a page with emoji, which render as an empty box
#: without an emoji font; the check marks of the text fonts say the same.
EMOJI_MARKS = {"\u2705": "\u2713 ran", "\u274c": "\u2717 failed"}


def plain_marks(app, pagename, templatename, context, doctree) -> None:
    body = context.get("body")
    if body and any(e in body for e in EMOJI_MARKS):
        for emoji, mark in EMOJI_MARKS.items():
            body = body.replace(emoji, mark)
        context["body"] = body


#: A glued number (myst-nb's ``<span class="pasted-text">``) that starts with a hyphen-minus.
GLUED_MINUS = re.compile(r'(<span class="pasted-text">)-(?=[0-9.])')


def true_minus(app, pagename, templatename, context, doctree) -> None:
    body = context.get("body")
    if body and GLUED_MINUS.search(body):
        context["body"] = GLUED_MINUS.sub("\\1\u2212", body)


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


#: The scripts myst-nb adds for ipywidgets (``nb_ipywidgets_js`` in _config.yml).
WIDGET_SCRIPTS = ("widgets-setup.js", "require.js", "embed-amd.js")
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def _is_widget_script(js) -> bool:
    if (js.attributes or {}).get("type") == WIDGET_STATE:
        return True
    name = (js.filename or "").rsplit("/", 1)[-1]
    return name in WIDGET_SCRIPTS


def drop_idle_widget_manager(app, pagename, templatename, context, doctree) -> None:
    scripts = context.get("script_files")
    body = context.get("body") or ""
    if not scripts or WIDGET_VIEW in body:
        return
    scripts[:] = [js for js in scripts if not _is_widget_script(js)]


#: CSS pixels per inch.
CSS_DPI = 96.0


def _png_size(path: Path):
    from PIL import Image

    with Image.open(path) as im:
        dpi = im.info.get("dpi", (None, None))[0]
        return im.size, dpi


def figure_widths(app, doctree, docname) -> None:
    for img in doctree.findall(nodes.image):
        if any(k in img for k in ("width", "height", "scale")):
            continue
        uri = img.get("uri", "")
        if not uri.lower().endswith(".png") or "://" in uri:
            continue
        # Only notebook outputs (myst-nb's images live in the jupyter_execute folder).
        parent = img.parent
        while parent is not None and not (
            isinstance(parent, nodes.container) and parent.get("nb_element")
        ):
            parent = parent.parent
        if parent is None:
            continue
        for base in (Path(app.srcdir), Path(app.srcdir) / Path(docname).parent, Path("/")):
            path = base / uri.lstrip("/") if base != Path("/") else Path(uri)
            if path.is_file():
                break
        else:
            continue
        try:
            (width, _height), dpi = _png_size(path)
        except Exception:  # noqa: BLE001 - not a PNG we can read: leave it as it is
            continue
        if not dpi or dpi < 50:
            continue
        img["width"] = f"{round(width / float(dpi) * CSS_DPI)}px"
        img["classes"] = [*img.get("classes", []), "pendulum-figure"]


def compress_images(app, exception) -> None:
    if exception is not None or app.builder.format != "html":
        return
    from PIL import Image

    folder = Path(app.outdir) / "_images"
    # Sphinx copies every image again on every build (the compressed copy differs from
    # its source), so each result is kept by the hash of what it was made from, and a
    # rebuild copies it back instead of encoding it again ("" = no gain: left as is).
    cache = Path(app.outdir).parent / ".png_cache"
    cache.mkdir(exist_ok=True)
    for path in sorted(folder.glob("*.png")):
        before = path.stat().st_size
        if before < 60_000:
            continue
        data = path.read_bytes()
        made = cache / (hashlib.sha256(data).hexdigest() + ".png")
        if made.is_file():
            if made.stat().st_size:
                shutil.copyfile(made, path)
            continue
        tmp = path.with_suffix(".tmp.png")
        try:
            with Image.open(path) as im:
                im.load()
                info = {k: v for k, v in im.info.items() if k == "dpi"}
                rgb = im.convert("RGBA") if "A" in im.getbands() else im.convert("RGB")
            pal = rgb.quantize(256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
            pal.save(tmp, optimize=True, **info)
        except Exception:  # noqa: BLE001 - leave an image Pillow cannot re-encode
            tmp.unlink(missing_ok=True)
            continue
        if tmp.stat().st_size < 0.9 * before:
            shutil.copyfile(tmp, made)
            tmp.replace(path)
        else:
            made.write_bytes(b"")
            tmp.unlink()


def setup(app):
    # After myst-nb has added its per-page (widget) scripts.
    app.connect("html-page-context", dedupe_scripts, priority=900)
    app.connect("html-page-context", drop_cdn_stylesheets, priority=900)
    app.connect("html-page-context", drop_idle_widget_manager, priority=900)
    app.connect("html-page-context", plain_marks, priority=900)
    app.connect("html-page-context", true_minus, priority=900)
    app.connect("doctree-resolved", animation_alt_text)
    app.connect("doctree-resolved", figure_widths)
    app.connect("build-finished", compress_images)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
