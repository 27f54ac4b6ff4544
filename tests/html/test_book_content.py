"""What the reader must find on the built pages: figures, captions, alt text, links.

A check that passes on an empty page checks nothing, so these count what must be
there, from the pages' sources (``make check-html``, after ``make book``):

- every code cell that draws a figure (see :data:`bookpages.FIGURE_CALL`; cells tagged
  ``remove-cell``/``remove-output`` excepted) has an image among its outputs in the
  executed notebook (``_build/jupyter_execute``), and each page shows at least as
  many images as its source has such cells;
- each such cell is a numbered, captioned figure (``:mystnb: figure: caption/name``
  and ``image: alt`` metadata), rendered as a ``<figure>`` whose caption reads
  "Fig. N.M ..." and which the text references;
- every image in a page's text has meaningful alt text (words, not a file path);
- no raw LaTeX label of the paper (``eq:...``, ``fig:...``) appears in running text
  or headings (code blocks excepted);
- every "chapter N" in running text is a link;
- chapters are numbered, and the book has a favicon.

No browser is needed here; test_built_book.py visits the pages in Chromium.
"""

from __future__ import annotations

import re

import pytest
from bookpages import (
    BUILD,
    EXECUTED,
    TocPage,
    article,
    context,
    course_chapters,
    executed,
    figure_cells,
    first_line,
    image_outputs,
    soup,
    source,
    text_nodes,
    toc_pages,
)

pytestmark = pytest.mark.html

if not (BUILD / "index.html").is_file():
    pytest.skip(
        f"no built book at {BUILD}: run `make book` first (these checks run after the build)",
        allow_module_level=True,
    )

PAGES = [p for p in toc_pages() if p.path.is_file()]
CHAPTERS = list(course_chapters())
#: Pages whose text may name the paper's LaTeX labels: the notation page maps them to
#: the printed numbers, the references list the literature.
LABEL_PAGES_EXEMPT = re.compile(r"notation|references")
#: Pages whose text may say "chapter N" of another book: the bibliography.
CHAPTER_LINK_EXEMPT = re.compile(r"references")

ids = str


def _figure_pages():
    return [p for p in PAGES if figure_cells(source(p))]


FIGURE_PAGES = _figure_pages()


def test_every_toc_page_is_built():
    missing = [p.html for p in toc_pages() if not p.path.is_file()]
    assert not missing, f"pages in _toc.yml that were not built: {missing}"
    assert CHAPTERS, "_toc.yml has no part captioned 'The course'"


def test_pages_with_figures_exist():
    """The book draws figures: if no page's source has a figure cell, the regex is broken."""
    assert len(FIGURE_PAGES) >= len(CHAPTERS) // 2, [str(p) for p in FIGURE_PAGES]


# ------------------------------------------------------------ figures
def _executed_cells(page: TocPage):
    """Pair every figure cell of the source with its cell in the executed notebook."""
    nb = executed(page)
    assert nb is not None, (
        f"no executed notebook {page.executed_path.relative_to(EXECUTED.parent)} "
        "(myst-nb writes one per executed page)"
    )
    by_source = {}
    for cell in nb.cells:
        if cell.cell_type == "code":
            by_source.setdefault(cell.source.strip(), []).append(cell)
    pairs = []
    for cell in figure_cells(source(page)):
        matches = by_source.get(cell.source.strip())
        assert matches, f"{page}: figure cell not in the executed notebook: {first_line(cell)}"
        pairs.append((cell, matches.pop(0)))
    return pairs


@pytest.mark.parametrize("page", FIGURE_PAGES, ids=ids)
def test_every_figure_cell_has_an_image_output(page):
    empty = [first_line(c) for c, run in _executed_cells(page) if not image_outputs(run)]
    assert not empty, (
        f"{page}: {len(empty)} figure cell(s) with no image output in the executed notebook "
        "(was MPLBACKEND=Agg swallowing figures?):\n  " + "\n  ".join(empty)
    )


def _page_images(page: TocPage):
    return article(page.html).find_all("img")


@pytest.mark.parametrize("page", FIGURE_PAGES, ids=ids)
def test_page_shows_an_image_per_figure_cell(page):
    n_cells = len(figure_cells(source(page)))
    n_images = len(_page_images(page))
    assert n_images >= n_cells, (
        f"{page.html}: {n_images} image(s) on the page, but its source has {n_cells} figure cell(s)"
    )


def _bad_alt(alt: str | None) -> str | None:
    if alt is None or not alt.strip():
        return "no alt text"
    a = alt.strip()
    if re.search(r"_images/|^\.{0,2}/|\.(?:png|jpe?g|svg|gif|webp)$", a, re.I) or (
        " " not in a and re.search(r"[\\/]", a)
    ):
        return f"alt text is a file path: {a[:70]!r}"
    words = re.findall(r"[^\W\d_]{2,}", a)
    if len(words) < 3:
        return f"alt text is not a description (fewer than 3 words): {a!r}"
    return None


@pytest.mark.parametrize("page", PAGES, ids=ids)
def test_images_have_meaningful_alt_text(page):
    bad = []
    for img in _page_images(page):
        problem = _bad_alt(img.get("alt"))
        if problem:
            where = img.get("src") or img.get("id") or "?"
            bad.append(f"{problem} ({where[-60:]})")
    assert not bad, f"{page.html}:\n  " + "\n  ".join(bad)


FIG_NUMBER = re.compile(r"^Fig\.\s*\d+(?:\.\d+)*\s*$")


def _figures(page: TocPage):
    """``(figure element, number text, caption text)`` of every figure with an image."""
    out = []
    for fig in article(page.html).find_all("figure"):
        if not fig.find("img"):
            continue
        number = fig.select_one("figcaption .caption-number")
        caption = fig.select_one("figcaption .caption-text")
        out.append(
            (
                fig,
                number.get_text(" ", strip=True) if number else "",
                caption.get_text(" ", strip=True) if caption else "",
            )
        )
    return out


def _is_html_animation(run) -> bool:
    """An output that is HTML with an <img> (an animation) and no image of its own."""
    datas = [o.get("data", {}) for o in run.get("outputs", [])]
    has_image = any(k.startswith("image/") for d in datas for k in d)
    return not has_image and any("<img" in "".join(d.get("text/html", "")) for d in datas)


def _image_figure_cells(page: TocPage):
    """Figure cells that must be numbered figures: all but HTML animations.

    A figure cell whose image went missing still counts, so a figureless book fails.
    """
    return [(cell, run) for cell, run in _executed_cells(page) if not _is_html_animation(run)]


@pytest.mark.parametrize("page", FIGURE_PAGES, ids=ids)
def test_figure_cells_are_captioned_named_figures(page):
    """Source side: each figure cell carries a caption, a fig- name and alt text."""
    bad = []
    for cell, _ in _image_figure_cells(page):
        if re.search(r"\bglue\(", cell.source):
            continue  # shown by a {glue:figure} directive, which carries the caption and name
        md = cell.metadata.get("mystnb", {})
        fig, img = md.get("figure", {}), md.get("image", {})
        problems = []
        if len(str(fig.get("caption", "")).split()) < 4:
            problems.append("no caption (mystnb.figure.caption)")
        if not re.fullmatch(r"fig-[a-z0-9][a-z0-9-]*", str(fig.get("name", ""))):
            problems.append("no name fig-chN-... (mystnb.figure.name)")
        if not str(img.get("alt", "")).strip():
            problems.append("no alt text (mystnb.image.alt)")
        if problems:
            bad.append(f"{first_line(cell)}: {', '.join(problems)}")
    assert not bad, f"{page.source_path.name}:\n  " + "\n  ".join(bad)


@pytest.mark.parametrize("page", FIGURE_PAGES, ids=ids)
def test_figures_are_numbered_and_captioned(page):
    """Page side: as many numbered, captioned figures as image figure cells."""
    n_cells = len(_image_figure_cells(page))
    figures = _figures(page)
    bad = [
        f"#{fig.get('id') or '?'}: number {num!r}, caption {cap[:50]!r}"
        for fig, num, cap in figures
        if not FIG_NUMBER.match(num) or len(cap.split()) < 4
    ]
    assert not bad, f"{page.html}: figures without a number or caption:\n  " + "\n  ".join(bad)
    assert len(figures) >= n_cells, (
        f"{page.html}: {len(figures)} numbered figure(s), but {n_cells} figure cell(s) "
        "draw an image (give each :mystnb: figure: caption/name)"
    )
    # Every image in a cell output sits in a figure.
    loose = [
        img.get("src", "?")[-50:]
        for out in article(page.html).select("div.cell_output")
        for img in out.find_all("img")
        if img.find_parent("figure") is None and not img.get("id", "").startswith("_anim_img")
    ]
    assert not loose, f"{page.html}: output images outside a numbered figure: {loose}"


@pytest.mark.parametrize("page", CHAPTERS, ids=ids)
def test_chapter_figures_carry_the_chapter_number(page):
    figures = _figures(page)
    if not figures:
        pytest.skip(f"{page.html} has no figures")
    bad = [num for _, num, _ in figures if not re.match(r"^Fig\.\s*\d+\.\d+", num)]
    assert not bad, f"{page.html}: figure numbers without the chapter number: {bad}"


def _all_hrefs() -> set[str]:
    hrefs = set()
    for p in PAGES:
        for a in article(p.html).find_all("a", href=True):
            hrefs.add(a["href"].split("#", 1)[-1] if "#" in a["href"] else "")
    return hrefs


@pytest.mark.parametrize("page", FIGURE_PAGES, ids=ids)
def test_figures_are_referenced_from_the_text(page):
    hrefs = _all_hrefs()
    unreferenced = [
        fig.get("id") for fig, _, _ in _figures(page) if fig.get("id") and fig["id"] not in hrefs
    ]
    assert not unreferenced, (
        f"{page.html}: figures no text refers to (use {{numref}}): {unreferenced}"
    )


# ------------------------------------------------------------ text
RAW_LABEL = re.compile(r"\b(?:eq|fig|tab|sec):\s?[A-Za-z0-9]")


@pytest.mark.parametrize(
    "page", [p for p in PAGES if not LABEL_PAGES_EXEMPT.search(p.docname)], ids=ids
)
def test_no_raw_latex_labels_in_running_text(page):
    found = []
    for text, ancestors in text_nodes(article(page.html)):
        for m in RAW_LABEL.finditer(text):
            where = "heading" if any(a in ancestors for a in ("h1", "h2", "h3", "h4")) else "text"
            found.append(f"{where}: …{context(text, m.start(), m.end())}…")
    assert not found, (
        f"{page.html}: the paper's LaTeX labels in the text (cite its printed numbers, "
        f"pendulum.paper.eq/fig):\n  " + "\n  ".join(found)
    )


CHAPTER_N = re.compile(r"\b[Cc]hapters?\s+\d+")


@pytest.mark.parametrize(
    "page", [p for p in PAGES if not CHAPTER_LINK_EXEMPT.search(p.docname)], ids=ids
)
def test_chapter_mentions_are_links(page):
    found = []
    skip = frozenset({"citation", "citation-list", "bibliography"})
    for text, ancestors in text_nodes(article(page.html), skip_classes=skip):
        if "a" in ancestors:
            continue
        for m in CHAPTER_N.finditer(text):
            found.append(f"…{context(text, m.start(), m.end())}…")
    assert not found, (
        f"{page.html}: {len(found)} 'chapter N' not linked (use {{doc}}`chapter N <file>`):"
        "\n  " + "\n  ".join(found)
    )


# ------------------------------------------------------------ navigation
def test_chapters_are_numbered():
    """The sidebar and each chapter's title carry its number (numbered: true in _toc.yml)."""
    bad = []
    for n, page in enumerate(CHAPTERS, start=1):
        h1 = article(page.html).find("h1")
        title = h1.get_text(" ", strip=True) if h1 else ""
        if not re.match(rf"^{n}\.?\s", title):
            bad.append(f"{page.html}: title {title[:60]!r} does not start with {n}.")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("page", PAGES, ids=ids)
def test_page_declares_a_local_favicon(page):
    links = [
        link
        for link in soup(page.html).find_all("link", href=True)
        if "icon" in (link.get("rel") or [])
    ]
    assert links, f"{page.html}: no <link rel=icon> (the browser asks for /favicon.ico: a 404)"
    for link in links:
        href = link["href"]
        assert not re.match(r"^(?:https?:)?//", href), f"{page.html}: favicon on a CDN: {href}"
        target = (page.path.parent / href.split("?", 1)[0]).resolve()
        assert target.is_file(), f"{page.html}: favicon {href} is not in the build"


@pytest.mark.parametrize("page", CHAPTERS, ids=ids)
def test_exercise_numbers_are_per_chapter(page):
    """Exercise 4.2, not Exercise 11 (sphinx-exercise numbers like figures)."""
    numbers = [
        n.get_text(" ", strip=True)
        for n in article(page.html).select(".exercise .caption-number, .exercise-title")
    ]
    numbers = [n for n in numbers if n.startswith("Exercise")]
    if not numbers:
        pytest.skip(f"{page.html} has no exercises")
    chapter = CHAPTERS.index(page) + 1
    bad = [n for n in numbers if not re.match(rf"^Exercise\s+{chapter}\.\d+", n)]
    assert not bad, f"{page.html}: exercise numbers not of chapter {chapter}: {bad}"


@pytest.mark.parametrize("page", CHAPTERS, ids=ids)
def test_exercise_titles_have_no_nested_parentheses(page):
    """ "Exercise 4.2 (Swings in a cycle, high school)", not "(... (high school))"."""
    bad = []
    for title in article(page.html).select(".exercise .admonition-title"):
        text = title.get_text(" ", strip=True)
        depth = deepest = 0
        for ch in text:
            depth += {"(": 1, ")": -1}.get(ch, 0)
            deepest = max(deepest, depth)
        if deepest > 1:
            bad.append(text)
    assert not bad, f"{page.html}: exercise titles with nested parentheses:\n  " + "\n  ".join(bad)
