"""What a student must not meet on the built pages, counted in the HTML (no browser).

- Every column of signed percentages (a relative difference: "+0.4 %", "−2.2 %"), and every
  column headed "a vs b", says in its header which way the difference is taken, as a
  formula "(a − b)/b"; a table that
  names its rows instead of its columns (``<th scope="row">``) says it in the row's name
  or in its caption. Chapter 6 stated the convention once, and a reader of chapter 7 took
  "−20.6 %" for an underestimate.
- No cell a student sees unfolded shows an ``assert`` (a guard of the page's numbers runs
  in a cell tagged ``remove-cell``).
- No output dumps raw data: a JSON object (a data file's machine-readable header line).

After ``make book``; the checks read ``_build/html``.
"""

from __future__ import annotations

import re

import pytest
from bookpages import BUILD, article, text_nodes, toc_pages

pytestmark = pytest.mark.html

if not (BUILD / "index.html").is_file():
    pytest.skip(
        f"no built book at {BUILD}: run `make book` first (these checks run after the build)",
        allow_module_level=True,
    )

PAGES = [p for p in toc_pages() if p.path.is_file()]

#: A signed percentage: "+0.4 %", "−2.178 %", "-0.9%".
SIGNED_PERCENT = re.compile(r"^[+−-]\s?\d[\d.,]*\s?%$")
#: A sign convention: "(order 2 − numerics)/numerics", "(rod − reduced)/ reduced",
#: "(T after the step − T before it)/T".
CONVENTION = re.compile(r"\([^()]*?\S\s[−-]\s\S[^()]*\)\s*/")

#: Headers written by a package function outside the book (pendulum/lab_report.py,
#: ``comparison``): renamed there, the mark turns this page's check into a pass (strict).
PENDING: dict[str, str] = {}


def _text(node) -> str:
    return " ".join(node.get_text(" ", strip=True).split()).replace("\xa0", " ")


def _signed(cells: list[str]) -> bool:
    cells = [c for c in cells if c not in ("", "—")]
    hits = sum(bool(SIGNED_PERCENT.match(c)) for c in cells)
    return bool(cells) and hits >= max(1, (len(cells) + 1) // 2)


def difference_columns(page_html: str) -> tuple[int, list[str]]:
    """(how many signed-percentage columns and rows the page has, those without a convention)."""
    found, missing = 0, []
    for table in article(page_html).select("table"):
        heads = [_text(th) for th in table.select("thead th")]
        rows = [[_text(c) for c in tr.find_all(["td", "th"])] for tr in table.select("tbody tr")]
        caption = table.find("caption")
        caption = _text(caption) if caption else ""
        for j, head in enumerate(heads):
            compared = re.search(r"\bvs\.?\s", head)  # "paper's formulas vs numerics"
            if j and (compared or _signed([r[j] for r in rows if j < len(r)])):
                found += 1
                if not CONVENTION.search(head):
                    missing.append(f"column {head!r} of {caption[:60]!r}")
        for tr, cells in zip(table.select("tbody tr"), rows, strict=True):
            key = tr.find(["td", "th"])
            if key is not None and key.name == "th" and key.get("scope") == "row":
                if _signed(cells[1:]):
                    found += 1
                    if not (CONVENTION.search(cells[0]) or CONVENTION.search(caption)):
                        missing.append(f"row {cells[0]!r} of {caption[:60]!r}")
    return found, missing


def _params():
    out = []
    for p in PAGES:
        marks = ()
        if p.docname in PENDING:
            marks = pytest.mark.xfail(reason=PENDING[p.docname], strict=True)
        out.append(pytest.param(p, marks=marks, id=p.docname))
    return out


@pytest.mark.parametrize("page", _params())
def test_difference_columns_state_their_sign_convention(page):
    _, missing = difference_columns(page.html)
    assert not missing, (
        "relative differences without their sign convention in the header, e.g. "
        "'(order 2 − numerics)/numerics':\n  " + "\n  ".join(missing)
    )


def test_the_book_has_difference_columns_to_check():
    """The check above counts something: section 7.1's three tables alone have five."""
    per_page = {p.docname: difference_columns(p.html)[0] for p in PAGES}
    assert per_page.get("book/07b_one_order_further", 0) >= 5, per_page
    assert sum(per_page.values()) >= 15, per_page


def test_the_convention_pattern_tells_a_bare_name_from_a_formula():
    assert CONVENTION.search("(order 2 − numerics)/numerics")
    assert CONVENTION.search("(rod model − reduced model)/ |reduced model|")
    assert not CONVENTION.search("order 2")
    assert not CONVENTION.search("error (%)")
    assert not CONVENTION.search("vs measured")


FOLDED = {"tag_hide-input", "tag_hide-cell", "tag_remove-input"}


@pytest.mark.parametrize("page", PAGES, ids=str)
def test_no_unfolded_assert(page):
    shown = []
    for cell in article(page.html).select("div.cell"):
        source = cell.select_one(".cell_input")
        if source is None or FOLDED & set(cell.get("class") or []):
            continue
        shown += [
            ln.strip() for ln in source.get_text().splitlines() if re.match(r"\s*assert\b", ln)
        ]
    assert not shown, (
        "asserts a student reads (move them to a remove-cell guard):\n  " + "\n  ".join(shown)
    )


JSON_OBJECT = re.compile(r'\{\s*"[^"]+"\s*:\s*[^,}]+,\s*"[^"]+"\s*:')


@pytest.mark.parametrize("page", PAGES, ids=str)
def test_no_output_dumps_json(page):
    dumps = []
    for out in article(page.html).select("div.cell_output"):
        text = out.get_text()
        dumps += [m.group(0)[:80] for m in JSON_OBJECT.finditer(text)]
    assert not dumps, "raw JSON in a cell's output (show it as a table):\n  " + "\n  ".join(dumps)


@pytest.mark.parametrize("page", PAGES, ids=str)
def test_glued_numbers_carry_a_true_minus(page):
    """ "−0.9 %" in the text as in the tables: a glued number's sign is U+2212, not "-"."""
    glued = [_text(s) for s in article(page.html).select("span.pasted-text")]
    hyphen = [g for g in glued if re.match(r"-[0-9.]", g)]
    assert not hyphen, f"glued numbers with a hyphen-minus: {hyphen}"


def test_the_minus_check_sees_negative_glued_numbers():
    signed = [
        _text(s)
        for p in PAGES
        for s in article(p.html).select("span.pasted-text")
        if re.match(r"[-−][0-9.]", _text(s))
    ]
    assert len(signed) >= 10, signed


SIGNED_ZERO = re.compile(r"[-−]0(?:\.0+)?\s?%")


@pytest.mark.parametrize("page", PAGES, ids=str)
def test_no_signed_zero_in_the_text(page):
    """ "−0.00 %" reads as a result with a sign; a difference that rounds to zero is
    "within 0.01 %"."""
    found = []
    for para in article(page.html).select("p, li"):
        if para.find_parent(class_=["cell_output", "highlight"]):
            continue
        text = "".join(t for t, _ in text_nodes(para))  # a glued number is a node of its own
        found += [m.group(0) for m in SIGNED_ZERO.finditer(" ".join(text.split()))]
    assert not found, f"signed zeros in the running text: {found}"
