"""What the HTML checks know about the book: its pages, their sources, their figure cells.

Shared by the checks in tests/html. Nothing here needs a browser.

- :data:`BUILD` is the built HTML (``PENDULUM_BOOK_HTML``, default ``_build/html``);
  :data:`EXECUTED` the executed notebooks myst-nb writes next to it
  (``_build/jupyter_execute``).
- :func:`toc_pages` reads ``_toc.yml``; :func:`source` reads a page's source (MyST
  Markdown via jupytext, or ``.ipynb``) as a notebook.
- :func:`figure_cells` finds the code cells that draw a figure.
- :func:`article` parses a built page and returns its main text (``article.bd-article``);
  :func:`text_nodes` walks its running text, without code blocks, scripts and math.
"""

from __future__ import annotations

import functools
import os
import re
from dataclasses import dataclass
from pathlib import Path

import bs4
import nbformat
import yaml

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PENDULUM_BOOK_HTML", ROOT / "_build" / "html")).resolve()
EXECUTED = BUILD.parent / "jupyter_execute"

#: A code cell draws a figure when its source (comments stripped) calls a drawing
#: function of pendulum.plots, pyplot, or makes subplots. The names excluded here are
#: the plots helpers that draw nothing (typesetting, notation, style tables).
FIGURE_CALL = re.compile(
    r"\bplots\.(?!(?:typeset|dot_notation|COLORS|PALETTE|STYLE|LABELS|style)\b)[A-Za-z_]\w*"
    r"|\bplt\.(?!(?:close|rcParams|rc_context|style|rcdefaults)\b)\w+"
    r"|\bsubplots\("
)

#: Tags that take a cell and its outputs off the page, or keep it from running (a
#: student's stub shown as code): such cells show no figure.
HIDDEN = {"remove-cell", "remove-output", "skip-execution"}


@dataclass(frozen=True)
class TocPage:
    """One page of _toc.yml."""

    docname: str  # "book/01_phenomenon"
    part: str | None  # the part's caption, None for the root page
    depth: int = 0  # 0: a chapter of its part, 1: a section of a chapter, ...

    @property
    def html(self) -> str:
        """The built page, relative to :data:`BUILD`."""
        return self.docname + ".html"

    @property
    def path(self) -> Path:
        return BUILD / self.html

    @property
    def source_path(self) -> Path:
        for ext in (".md", ".ipynb"):
            p = ROOT / (self.docname + ext)
            if p.is_file():
                return p
        raise FileNotFoundError(f"no source for {self.docname}")

    @property
    def executed_path(self) -> Path:
        return EXECUTED / (self.docname + ".ipynb")

    def __str__(self) -> str:
        return self.docname


@functools.cache
def toc_pages() -> tuple[TocPage, ...]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    pages = [TocPage(toc["root"], None)]

    def walk(entries, part, depth=0):
        for e in entries or []:
            if "file" in e:
                pages.append(TocPage(e["file"], part, depth))
            walk(e.get("sections"), part, depth + 1)

    for part in toc.get("parts", []):
        walk(part.get("chapters"), part.get("caption"))
    walk(toc.get("chapters"), None)
    return tuple(pages)


def course_chapters() -> tuple[TocPage, ...]:
    """The numbered chapters: the top-level entries of the part captioned "The course"."""
    return tuple(p for p in toc_pages() if p.part == "The course" and p.depth == 0)


@functools.cache
def source(page: TocPage) -> nbformat.NotebookNode:
    path = page.source_path
    if path.suffix == ".ipynb":
        return nbformat.read(path, as_version=4)
    import jupytext

    return jupytext.read(path)


@functools.cache
def executed(page: TocPage) -> nbformat.NotebookNode | None:
    path = page.executed_path
    return nbformat.read(path, as_version=4) if path.is_file() else None


def _code(cell) -> str:
    return "\n".join(line.split("#", 1)[0] for line in cell.source.splitlines())


def tags(cell) -> set[str]:
    return set(cell.get("metadata", {}).get("tags", []))


def draws(cell) -> bool:
    """A code cell whose source calls a drawing function."""
    return cell.cell_type == "code" and bool(FIGURE_CALL.search(_code(cell)))


def figure_cells(nb) -> list:
    """The code cells that draw a figure the reader sees (not removed from the page)."""
    return [c for c in nb.cells if draws(c) and not tags(c) & HIDDEN]


def first_line(cell) -> str:
    lines = [ln for ln in cell.source.splitlines() if ln.strip()]
    return lines[0][:90] if lines else "(empty)"


def image_outputs(cell) -> list:
    """Outputs of an executed cell that show a picture (PNG, SVG, JPEG, or HTML with <img>)."""
    found = []
    for out in cell.get("outputs", []):
        data = out.get("data", {})
        if any(k.startswith("image/") for k in data):
            found.append(out)
        elif "<img" in "".join(data.get("text/html", "")):
            found.append(out)
    return found


# ------------------------------------------------------------------ HTML
@functools.cache
def soup(page_html: str) -> bs4.BeautifulSoup:
    return bs4.BeautifulSoup((BUILD / page_html).read_text(encoding="utf-8"), "html.parser")


def article(page_html: str) -> bs4.Tag:
    """The page's main text: ``<article class="bd-article">`` (else ``<main>``)."""
    s = soup(page_html)
    node = s.select_one("article.bd-article") or s.find("main")
    assert node is not None, f"{page_html}: no <article> or <main> element"
    return node


#: Elements whose text is not running text: code blocks, cell inputs, scripts, math.
NOT_PROSE = {"pre", "script", "style", "textarea", "template", "noscript"}
NOT_PROSE_CLASSES = {"highlight", "math", "cell_input", "cell_output", "output"}
BIBLIOGRAPHY_CLASSES = {"citation", "citation-list", "bibliography"}


def _skipped(tag: bs4.Tag, extra_classes=frozenset()) -> bool:
    if tag.name in NOT_PROSE:
        return True
    classes = set(tag.get("class") or [])
    return bool(classes & (NOT_PROSE_CLASSES | extra_classes))


def text_nodes(node: bs4.Tag, *, skip_classes=frozenset()):
    """Yield ``(text, ancestors)`` for every text node of running text under ``node``.

    ``ancestors`` is the list of enclosing tag names (innermost last), to tell
    whether a text sits in a link (``"a"``) or a heading (``"h1"``...).
    Code blocks (``<pre>``, ``.highlight``), notebook cells, scripts and math are skipped;
    inline ``<code>`` in prose is running text.
    """

    def walk(tag, ancestors):
        for child in tag.children:
            if isinstance(child, bs4.Comment):
                continue
            if isinstance(child, bs4.NavigableString):
                if str(child).strip():
                    yield str(child), ancestors
            elif isinstance(child, bs4.Tag) and not _skipped(child, skip_classes):
                yield from walk(child, [*ancestors, child.name])

    yield from walk(node, [node.name])


def context(text: str, start: int, end: int, width: int = 40) -> str:
    return " ".join(text[max(0, start - width) : end + width].split())
