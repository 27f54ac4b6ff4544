"""Tests of pendulum.tables: HTML and text tables that a book page can show.

The HTML is parsed back (html.parser) and the numbers read from it are compared with
the values put in, and relative differences with ones computed here by hand.
"""

from html.parser import HTMLParser

import numpy as np
import pytest

from pendulum import tables
from pendulum.records import MODULATION_FIELDS, Modulation


class _Cells(HTMLParser):
    """Collects the table's structure: the wrapper, header cells, body rows."""

    def __init__(self):
        super().__init__()
        self.stack = []
        self.wrapper_classes = []
        self.head = []
        self.body = []
        self.caption = None
        self._text = None
        self.row_header_scopes = []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "div":
            self.wrapper_classes.append(attrs.get("class"))
        if tag == "tr" and "tbody" in self.stack:
            self.body.append([])
        if tag in ("th", "td", "caption"):
            self._text = ""
            if tag == "th" and "tbody" in self.stack:
                self.row_header_scopes.append(attrs.get("scope"))
        self.stack.append(tag)

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, f"unbalanced </{tag}> in {self.stack}"
        self.stack.pop()
        if tag == "caption":
            self.caption = self._text
        elif tag in ("th", "td"):
            (self.head if "thead" in self.stack else self.body[-1]).append(self._text)
        if tag in ("th", "td", "caption"):
            self._text = None

    def handle_data(self, data):
        if self._text is not None:
            self._text += data


def parse(t):
    p = _Cells()
    p.feed(t._repr_html_())
    p.close()
    assert p.stack == [], "unclosed tags"
    return p


def number(cell: str) -> float:
    """Read a cell back: '−1.5×10⁻⁷' -> -1.5e-07, '+2.04 %' -> 0.0204."""
    sup = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")
    s = cell.replace("−", "-").strip()
    scale = 1.0
    if s.endswith("%"):
        s, scale = s[:-1].strip(), 0.01
    if "×10" in s:
        mant, exp = s.split("×10")
        return float(mant) * 10.0 ** int(exp.translate(sup)) * scale
    return float(s) * scale


@pytest.fixture
def pair():
    a = Modulation(
        sigma_x=np.float64(0.99123456789),
        sigma_x_side=1.0087,
        sigma_y=1.0,
        sigma_y_side=0.9824,
        delta_sigma=np.float64(0.0088),
        zeta_x=-0.2,
        zeta_y=0.1,
        period=np.float64(357.0),
        source="numerics",
    )
    b = Modulation(
        sigma_x=0.9911,
        sigma_x_side=1.009,
        sigma_y=1.0,
        sigma_y_side=None,
        delta_sigma=0.0095,
        zeta_x=-0.25,
        zeta_y=0.125,
        period=330.7,
        source="multiscale",
    )
    return a, b


def test_modulation_table_html_structure_and_values(pair):
    a, b = pair
    t = tables.modulation_table(
        a, b, headers=["numerics (reduced model)", "paper's formulas, Eq. (40)"], caption="Cap"
    )
    p = parse(t)
    assert p.wrapper_classes == ["pendulum-table"]
    assert p.caption == "Cap"
    assert p.head == ["quantity", "numerics (reduced model)", "paper's formulas, Eq. (40)"]
    assert len(p.body) == len(MODULATION_FIELDS)
    assert p.row_header_scopes == ["row"] * len(MODULATION_FIELDS)
    for row, field in zip(p.body, MODULATION_FIELDS, strict=True):
        assert len(row) == 3
        for cell, m in zip(row[1:], (a, b), strict=True):
            v = getattr(m, field)
            if v is None:
                assert cell == "—"
            else:
                assert number(cell) == pytest.approx(float(v), rel=1e-5)
    # The symbols, with subscripts as text (σ_x -> σ + x in <sub>).
    assert [r[0] for r in p.body] == ["σx", "σx′", "σy", "σy′", "Δσ", "ζx", "ζy", "T"]
    html = t._repr_html_()
    assert "<thead>" in html and "<tbody>" in html
    for bad in ("None", "np.float64", "float64", "nan", "array("):
        assert bad not in html and bad not in str(t)


def test_relative_differences_by_hand(pair):
    a, b = pair
    t = tables.modulation_table(a, b, headers=["num", "MS"], relative_to=a)
    p = parse(t)
    assert p.head == ["quantity", "num", "MS", "(MS − num)/|num|"]
    for row, field in zip(p.body, MODULATION_FIELDS, strict=True):
        va, vb = getattr(a, field), getattr(b, field)
        if vb is None:
            assert row[3] == "—"
            continue
        expected = (float(vb) - float(va)) / abs(float(va))
        got = number(row[3])
        assert got == pytest.approx(expected, rel=5e-3, abs=1e-12)
        assert row[3].endswith("%")
        if expected > 0:
            assert row[3].startswith("+")
    # The same reference given by index, and a reference outside the table.
    assert parse(tables.modulation_table(a, b, headers=["num", "MS"], relative_to=0)).body == (
        p.body
    )
    outside = parse(tables.modulation_table(b, headers=["MS"], relative_to=a, fields=["period"]))
    assert outside.head == ["quantity", "MS", "(MS − numerics)/|numerics|"]
    assert number(outside.body[0][2]) == pytest.approx((330.7 - 357.0) / 357.0, rel=5e-3)


def test_zero_reference_is_missing_not_infinite():
    z = Modulation(
        sigma_x=1.0,
        sigma_x_side=None,
        sigma_y=1.0,
        sigma_y_side=None,
        delta_sigma=0.0,
        zeta_x=0.0,
        zeta_y=0.0,
        period=None,
        source="numerics",
    )
    m = Modulation(
        sigma_x=1.0,
        sigma_x_side=None,
        sigma_y=1.0,
        sigma_y_side=None,
        delta_sigma=0.01,
        zeta_x=0.1,
        zeta_y=0.1,
        period=314.0,
        source="multiscale",
    )
    p = parse(tables.modulation_table(z, m, relative_to=z, fields=["delta_sigma", "zeta_x"]))
    assert [r[-1] for r in p.body] == ["—", "—"]


def test_fields_subset_in_order(pair):
    t = tables.modulation_table(*pair, headers=["x", "y"], fields=["period", "sigma_x"])
    assert [r[0] for r in parse(t).body] == ["T", "σx"]


def test_text_form_is_aligned_and_complete(pair):
    a, b = pair
    text = str(tables.modulation_table(a, b, headers=["numerics", "theory"], caption="Cap"))
    lines = text.splitlines()
    assert lines[0] == "Cap"
    assert lines[1].split() == ["quantity", "numerics", "theory"]
    assert set(lines[2].replace(" ", "")) == {"-"}
    assert len(lines) == 3 + len(MODULATION_FIELDS)
    assert lines[-1].split() == ["T", "357", "330.7"]
    assert "—" in lines[3 + MODULATION_FIELDS.index("sigma_y_side")]
    # repr is the text too: a stray expression statement never shows an object repr.
    assert repr(tables.modulation_table(a, b, headers=["numerics", "theory"])) == "\n".join(
        lines[1:]
    )


def test_default_headers_must_differ():
    m1 = Modulation(
        sigma_x=1,
        sigma_x_side=1,
        sigma_y=1,
        sigma_y_side=1,
        delta_sigma=0.1,
        zeta_x=0.1,
        zeta_y=0.1,
        period=31.4,
        source="numerics",
    )
    m2 = Modulation(
        sigma_x=1,
        sigma_x_side=1,
        sigma_y=1,
        sigma_y_side=1,
        delta_sigma=0.1,
        zeta_x=0.1,
        zeta_y=0.1,
        period=31.4,
        source="numerics",
    )
    with pytest.raises(ValueError, match="headers must differ"):
        tables.modulation_table(m1, m2)
    assert parse(tables.modulation_table(m1, m2, headers=["reduced", "rod"])).head[1:] == [
        "reduced",
        "rod",
    ]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"fields": ["sigma"]}, "fields must be names from sigma_x"),
        ({"headers": ["only one"]}, "headers must name the 2 records"),
        ({"headers": "ab"}, "headers must be a list"),
        ({"headers": ["a", ""]}, "non-empty"),
        ({"relative_to": 2}, "relative_to must be an index from 0 to 1"),
        ({"digits": 0}, "digits must be an integer from 1 to 17, got 0"),
    ],
)
def test_bad_input(pair, kwargs, message):
    kw = {"headers": ["a", "b"], **kwargs}
    with pytest.raises(ValueError, match=message):
        tables.modulation_table(*pair, **kw)


def test_not_a_modulation():
    with pytest.raises(TypeError, match="mods\\[0\\] must be a Modulation, not dict"):
        tables.modulation_table({"sigma_x": 1.0})
    with pytest.raises(ValueError, match="at least one"):
        tables.modulation_table()


def test_generic_table():
    t = tables.table(
        [["reduced", np.float64(703.8), 2.5e-9, None], ["rod", np.int64(3), -1234567.0, "n/a"]],
        ["model", "T (1/ω_y)", "drift", "note"],
        caption="Periods",
    )
    p = parse(t)
    # "ω_y" in a header is typeset with a subscript in HTML (issue 24: no ASCII subscripts).
    assert p.head == ["model", "T (1/ωy)", "drift", "note"]
    assert "1/<wbr/>ω<sub>y</sub>" in t._repr_html_() and "T (1/ω_y)" in str(t)
    assert p.body[0] == ["reduced", "703.8", "2.5×10⁻⁹", "—"]
    assert p.body[1][0:2] == ["rod", "3"]
    assert number(p.body[1][2]) == pytest.approx(-1234567.0)
    assert p.body[1][3] == "n/a"
    assert number(p.body[0][2]) == pytest.approx(2.5e-9)
    with pytest.raises(ValueError, match="rows\\[1\\] has 2 cells, but there are 3 headers"):
        tables.table([[1, 2, 3], [1, 2]], ["a", "b", "c"])
    with pytest.raises(TypeError, match="not dict"):
        tables.table([[{"a": 1}]], ["a"])
    with pytest.raises(TypeError, match="not list"):
        tables.table([[[1, 2]]], ["a"])


def test_html_is_escaped():
    p = parse(tables.table([["<b>x</b> & y"]], ["a<b"], caption="1 < 2"))
    assert p.head == ["a<b"] and p.body == [["<b>x</b> & y"]] and p.caption == "1 < 2"


@pytest.mark.parametrize(
    "value, text",
    [
        (None, "—"),
        (0.0, "0"),
        (703.8123456, "703.812"),
        (np.float64(-0.25), "-0.25"),
        (1.5e-7, "1.5×10⁻⁷"),
        (2.0e9, "2×10⁹"),
        (float("inf"), "∞"),
        (float("nan"), "NaN"),
        (np.int64(12), "12"),
        (True, "yes"),
        ("text", "text"),
    ],
)
def test_format_value(value, text):
    assert tables.format_value(value) == text


def test_format_value_percent():
    assert tables.format_value(0.0204, percent=True) == "+2.04 %"
    assert tables.format_value(-0.5, percent=True) == "-50 %"
    assert tables.format_value(0.0, percent=True) == "0 %"
    assert tables.format_value(None, percent=True) == "—"


def test_module_example():
    import doctest

    result = doctest.testmod(tables)
    assert result.attempted > 0 and result.failed == 0
