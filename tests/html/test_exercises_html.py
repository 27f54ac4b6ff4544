"""The exercises in the built book (``make check-html``, after ``make book``).

- Every id in ``pendulum.exercises.catalog()`` is checked on a built page
  (``exercises.check("4.2", ...)`` in a code block), and every exercise on a page
  (an ``{exercise}`` box of a chapter, an "Exercise N.M" heading of a notebook) is
  in the catalog.
- In-chapter exercises are numbered per chapter ("Exercise 4.2"), as their ids.
- Each exercise notebook's page offers its student copy for download, the file is
  there, has stubs and no solutions, and the page's launch buttons open the
  committed student copy; so does the header's .ipynb download, and the page's
  copy in ``_sources/``.
- No worked answer shows unfolded on an exercise notebook's page: solution code, the
  outputs of solution cells, "✓ Exercise N.M: correct" and the model answers sit
  inside ``<details>`` dropdowns. The instructors' page links the instructor edition.
"""

from __future__ import annotations

import html
import json
import os
import re
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest

from pendulum import exercises

pytestmark = pytest.mark.html

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PENDULUM_BOOK_HTML", ROOT / "_build" / "html")).resolve()
if not (BUILD / "index.html").is_file():
    pytest.skip(f"no built book at {BUILD}: run `make book` first", allow_module_level=True)

CATALOG = exercises.catalog()
IDS = {row["id"] for row in CATALOG}
LABELS = {exercises.get(i).label: i for i in IDS if exercises.get(i).label}
PAGES = sorted({row["where"] for row in CATALOG})
NOTEBOOKS = [p for p in PAGES if p.startswith("book/exercises/")]
TAG = re.compile(r"<[^>]+>")


def _page(docname: str) -> str:
    path = BUILD / f"{docname}.html"
    assert path.is_file(), f"{docname} is not in the built book"
    return path.read_text(encoding="utf-8")


def _text(markup: str) -> str:
    return html.unescape(TAG.sub("", markup))


def _checked(markup: str) -> set[str]:
    """Ids passed to exercises.check in the page's code blocks."""
    code = " ".join(_text(b) for b in re.findall(r"<pre[^>]*>(.*?)</pre>", markup, re.S))
    return set(re.findall(r'exercises\.check\(\s*"(\d+\.\d+)"', code))


def _boxes(markup: str) -> list[tuple[str, str]]:
    """(label, title text) of every sphinx-exercise box."""
    out = []
    for m in re.finditer(r'<div[^>]*class="[^"]*\bexercise\b[^"]*"[^>]*id="([^"]+)"', markup):
        title = re.search(r'class="admonition-title"[^>]*>(.*?)</p>', markup[m.end() :], re.S)
        out.append((m.group(1), _text(title.group(1)) if title else ""))
    return out


def _headings(markup: str) -> set[str]:
    heads = re.findall(r"<h[2-4][^>]*>(.*?)</h[2-4]>", markup, re.S)
    return {m for h in heads for m in re.findall(r"Exercise (\d+\.\d+)", _text(h))}


def test_every_catalog_id_is_checked_on_a_page():
    checked = set()
    for docname in PAGES:
        checked |= _checked(_page(docname))
    assert IDS <= checked, f"in catalog() but checked on no page: {sorted(IDS - checked)}"


def test_every_exercise_on_a_page_is_in_the_catalog():
    seen = set()
    for docname in PAGES:
        markup = _page(docname)
        for label, _title in _boxes(markup):
            assert label in LABELS, f"{docname}: exercise box {label} is not in catalog()"
            seen.add(LABELS[label])
        seen |= _headings(markup)
        assert _checked(markup) <= IDS, (docname, _checked(markup) - IDS)
    assert seen <= IDS, sorted(seen - IDS)
    assert seen == IDS, f"in catalog() but shown on no page: {sorted(IDS - seen)}"


@pytest.mark.parametrize("docname", [p for p in PAGES if p not in NOTEBOOKS])
def test_chapter_exercises_are_numbered_per_chapter(docname):
    boxes = _boxes(_page(docname))
    assert boxes, docname
    for label, title in boxes:
        number = LABELS[label]
        assert title.startswith(f"Exercise {number}"), (label, title)
        assert title.count("(") <= 1, f"nested parentheses in {title!r}"


@pytest.mark.parametrize("docname", NOTEBOOKS)
def test_student_copy_download_and_launch(docname):
    markup = _page(docname)
    name = docname.rsplit("/", 1)[1]
    links = re.findall(r'href="([^"]*_static/student/' + re.escape(name) + r'\.ipynb)"', markup)
    assert links, f"{docname}: no download link to its student copy"
    target = (BUILD / docname).parent / links[0]
    assert target.resolve().is_file(), target
    nb = json.loads(target.read_text(encoding="utf-8"))
    text = "\n".join("".join(c["source"]) for c in nb["cells"])
    assert "NotImplementedError" in text and "# --- solution" not in text
    assert all(c.get("outputs", []) == [] for c in nb["cells"] if c["cell_type"] == "code")
    launch = re.findall(r'href="(https://(?:mybinder\.org|colab\.research)[^"]+)"', markup)
    assert launch, f"{docname}: no launch buttons"
    assert all(f"book/exercises/student/{name}.ipynb" in html.unescape(u) for u in launch), launch


class _Unfolded(HTMLParser):
    """The text of a page outside every ``<details>`` (and outside scripts and styles)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.depth, self.skip, self.parts = 0, 0, []

    def handle_starttag(self, tag, attrs):
        if tag == "details":
            self.depth += 1
        elif tag in ("script", "style"):
            self.skip += 1

    def handle_endtag(self, tag):
        if tag == "details":
            self.depth = max(0, self.depth - 1)
        elif tag in ("script", "style"):
            self.skip = max(0, self.skip - 1)

    def handle_data(self, data):
        if not self.depth and not self.skip:
            self.parts.append(data)


def _unfolded(markup: str) -> str:
    parser = _Unfolded()
    parser.feed(markup)
    return "".join(parser.parts)


@pytest.mark.parametrize("docname", NOTEBOOKS)
def test_no_worked_answer_unfolded(docname):
    """What a solution cell prints, its code, a check's ✓ and a model answer are folded."""
    markup = _page(docname)
    article = markup[markup.index('<article class="bd-article"') :]
    shown = _unfolded(article)
    assert "--- solution" not in shown and "end solution" not in shown
    assert not re.search(r"✓ Exercise \d+\.\d+: correct", shown), docname
    assert "Model answer" not in shown and "Rubric" not in shown
    assert "Show the worked solution" in article and "Show the check" in article
    nb = nbformat.read(ROOT / f"{docname}.ipynb", as_version=4)

    def printed(cell) -> set[str]:
        return {line.strip() for o in cell.outputs for line in o.get("text", "").splitlines()}

    code = [c for c in nb.cells if c.cell_type == "code"]
    solved = [c for c in code if "# --- solution" in c.source]
    elsewhere = set().union(*(printed(c) for c in code if c not in solved))  # the package's own
    for cell in solved:  # printed results of a solution cell
        for line in printed(cell) - elsewhere:
            if len(line) >= 12:
                assert html.escape(line) not in html.escape(shown), (docname, line)


@pytest.mark.parametrize("docname", NOTEBOOKS)
def test_header_download_gives_the_student_copy(docname):
    markup = _page(docname)
    name = docname.rsplit("/", 1)[1]
    assert f"_sources/{docname}.ipynb" not in markup, "the header still offers the instructor copy"
    source = BUILD / "_sources" / f"{docname}.ipynb"
    if source.is_file():
        text = source.read_text(encoding="utf-8")
        assert "# --- solution" not in text and "NotImplementedError" in text
    buttons = re.findall(r'href="([^"]*_static/student/' + re.escape(name) + r'\.ipynb)"', markup)
    assert len(buttons) >= 2, "the Your-copy box and the header's .ipynb download"


def test_instructors_page_links_the_instructor_edition():
    markup = _page("book/instructors")
    links = re.findall(r'href="([^"]*_downloads/[^"]+\.ipynb)"', markup)
    names = {link.rsplit("/", 1)[1] for link in links}
    assert names == {f"{p.rsplit('/', 1)[1]}.ipynb" for p in NOTEBOOKS}, names
    for link in links:
        text = (BUILD / "book" / link).resolve().read_text(encoding="utf-8")
        assert "# --- solution" in text, link  # the instructor notebook, with its solutions
