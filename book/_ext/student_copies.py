"""Student copies of the exercise notebooks: made at build time, offered on each page.

For every page under ``book/exercises/`` (an instructor notebook with solutions and
stored outputs) this extension

- writes its student copy into ``_static/student/`` of the built book when the build
  finishes, with ``scripts/make_student_notebooks.py`` (nbformat, from the cell tags and
  solution markers: stubs kept, solutions removed, outputs cleared, an install cell first,
  whose repository URL is ``repository.url`` of ``_config.yml``);
- puts a "Your copy" box under the page's title with a download link to that copy;
- points the page's launch buttons (Binder, Colab) at the committed student copy,
  ``book/exercises/student/NAME.ipynb``, instead of the instructor notebook, and the
  header's ``.ipynb`` download at the built student copy; the page's source copy in
  ``_sources/`` is replaced by the student copy too, so the built book hands out the
  instructor notebook only where the instructors' page links it (``{download}``).
  ``make exercises`` writes those copies and ``tests/test_student_notebooks.py`` checks
  that they are current: Binder and Colab open files of the repository, so the copy
  they launch must be committed, not only built.
"""

from __future__ import annotations

import html
import importlib.util
from pathlib import Path

from docutils import nodes
from sphinx.util import logging

LOGGER = logging.getLogger(__name__)
FOLDER = "book/exercises"
STATIC = "_static/student"


def _is_exercise(docname: str) -> bool:
    return docname.startswith(FOLDER + "/") and docname.count("/") == 2


def _script(srcdir: Path):
    spec = importlib.util.spec_from_file_location(
        "make_student_notebooks", srcdir / "scripts" / "make_student_notebooks.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _href(docname: str) -> str:
    name = docname.rsplit("/", 1)[1]
    return "../" * docname.count("/") + f"{STATIC}/{name}.ipynb"


def add_download_box(app, doctree, docname) -> None:
    """A box with the download link under the title of each exercise page."""
    if not _is_exercise(docname):
        return
    sections = list(doctree.findall(nodes.section))
    if not sections:
        return
    name = docname.rsplit("/", 1)[1]
    box = (
        '<div class="admonition tip student-copy">'
        '<p class="admonition-title">Your copy</p>'
        f'<p><a class="reference download" href="{html.escape(_href(docname))}" '
        f'download="{html.escape(name)}.ipynb">Download the student copy '
        f"<code>{html.escape(name)}.ipynb</code></a>: the exercises as stubs to fill in, "
        "without solutions or outputs. Run it in Jupyter, or open it with the launch "
        "buttons at the top of this page (Binder, Colab); its first cell installs the "
        "course's package where it is missing. Every answer is checked by "
        "<code>exercises.check</code>.</p></div>"
    )
    first = sections[0]
    title = first.next_node(nodes.title)
    at = first.index(title) + 1 if title is not None and title.parent is first else 0
    first.insert(at, nodes.raw("", box, format="html"))


def _retarget(obj, old: str, new: str) -> None:
    """Point the launch buttons (absolute Binder/Colab URLs) from ``old`` to ``new``.

    Relative URLs, such as the theme's "download the source" button
    (``_sources/...``), are left alone: the committed student copy is not among
    the built book's sources, and the download box offers it instead.
    """
    if isinstance(obj, dict):
        for key, value in obj.items():
            if key == "url" and isinstance(value, str) and "://" in value:
                obj[key] = value.replace(old, new)
            else:
                _retarget(value, old, new)
    elif isinstance(obj, list):
        for item in obj:
            _retarget(item, old, new)


def _download_student_copy(obj, source: str, copy: str) -> None:
    """The header's download button for ``source`` (``_sources/...ipynb``) gets ``copy``."""
    if isinstance(obj, dict):
        url = obj.get("url")
        if isinstance(url, str) and "://" not in url and url.endswith(source):
            obj["url"] = copy
            obj["tooltip"] = "Download the student copy (stubs to fill in, no solutions)"
        for value in obj.values():
            _download_student_copy(value, source, copy)
    elif isinstance(obj, list):
        for item in obj:
            _download_student_copy(item, source, copy)


def launch_student_copy(app, pagename, templatename, context, doctree) -> None:
    """Launch buttons of an exercise page open the committed student copy; its header's
    .ipynb download gives the built one."""
    if not _is_exercise(pagename):
        return
    name = pagename.rsplit("/", 1)[1]
    _retarget(
        context.get("header_buttons", []),
        f"{FOLDER}/{name}.ipynb",
        f"{FOLDER}/student/{name}.ipynb",
    )
    _download_student_copy(
        context.get("header_buttons", []), f"_sources/{pagename}.ipynb", _href(pagename)
    )


def write_copies(app, exception) -> None:
    """Write the student copies into the built book's _static/student/."""
    if exception is not None or app.builder.format != "html":
        return
    srcdir = Path(app.srcdir)
    messages = []
    status = _script(srcdir).build(
        [srcdir / FOLDER],
        Path(app.outdir) / STATIC,
        config=srcdir / "_config.yml",
        log=messages.append,
    )
    for message in messages:
        LOGGER.info(message)
    sources = Path(app.outdir) / "_sources" / FOLDER  # the page's source copy: the student's
    for copy in (Path(app.outdir) / STATIC).glob("*.ipynb"):
        if (sources / copy.name).is_file():
            (sources / copy.name).write_bytes(copy.read_bytes())
    if status:
        LOGGER.warning("student copies: %s", "; ".join(m for m in messages if "solution" in m))


def setup(app):
    app.connect("doctree-resolved", add_download_box)
    app.connect("html-page-context", launch_student_copy, priority=600)  # after the theme's
    app.connect("build-finished", write_copies)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
