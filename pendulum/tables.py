"""Comparison tables for the book: HTML in a notebook, aligned text in a terminal.

A book page shows results as tables, never as dicts or reprs. Two functions make them:

- :func:`modulation_table` puts :class:`~pendulum.records.Modulation` records side by
  side, one row per field (σ_x, σ_x′, ..., T), optionally with the relative difference
  of each record from a reference;
- :func:`table` is the generic one: rows of numbers and strings under headers.

Both return a :class:`Table`. In Jupyter (and so in the built book) it shows as an HTML
``<table>`` with a ``<thead>``, inside ``<div class="pendulum-table">``: the book's
stylesheet (``book/_ext/static/pendulum-book.css``) lets that box scroll sideways on
a narrow phone screen instead of cutting the last columns off. ``str(table)`` is the
same table as aligned plain text. A missing value (``None``) shows as "—"; numbers are
plain numbers (``703.812``, ``1.5×10⁻⁷``), never ``np.float64(...)``.

Headers should say which model, which theory and which units a column holds, e.g.
``"numerics (reduced model)"`` or ``"paper's formulas, Eq. (40)"``.

Examples
--------
>>> from pendulum.records import Modulation
>>> common = dict(sigma_x=0.99, sigma_x_side=1.01, sigma_y=1.0, sigma_y_side=0.98, zeta_y=0.1)
>>> a = Modulation(**common, delta_sigma=0.01, zeta_x=-0.2, period=314.159, source="numerics")
>>> b = Modulation(**common, delta_sigma=0.0098, zeta_x=-0.25, period=320.571,
...                source="multiscale")
>>> t = modulation_table(a, b, headers=["numerics", "theory"], fields=["period"],
...                      relative_to=a)
>>> print(t)
quantity  numerics  theory   (theory − numerics)/|numerics|
--------  --------  -------  ------------------------------
T          314.159  320.571                         +2.04 %
"""

from __future__ import annotations

import html
import math
import numbers
import re
from collections.abc import Sequence

from .labels import FIELD_SYMBOLS as _FIELD_SYMBOLS
from .labels import source_label
from .records import MODULATION_FIELDS, Modulation

__all__ = ["Table", "table", "modulation_table", "format_value"]

#: What a missing value shows as.
MISSING = "—"

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def format_value(value, *, digits: int = 6, percent: bool = False) -> str:
    """One table cell as text: a plain number, a string, or "—" for ``None``.

    Parameters
    ----------
    value : None, str, bool, int, float or any real number (NumPy scalars included)
        The cell. ``None`` is a missing value.
    digits : int
        Significant digits of a non-integer number.
    percent : bool
        Show ``value`` (a relative difference) as a signed percentage, ``0.0204`` ->
        ``"+2.04 %"``.

    Returns
    -------
    str
        ``"703.812"``, ``"1.5×10⁻⁷"``, ``"-0.25"`` (the HTML form uses the
        typographic minus), ``"NaN"``, ``"∞"``.

    Raises
    ------
    TypeError
        For anything else (a dict, a list, an object): a table never shows a repr.
    ValueError
        For ``digits`` outside 1..17.
    """
    if (
        isinstance(digits, bool)
        or not isinstance(digits, numbers.Integral)
        or not 1 <= digits <= 17
    ):
        raise ValueError(f"digits must be an integer from 1 to 17, got {digits!r}")
    if value is None:
        return MISSING
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return "yes" if value else "no"
    if isinstance(value, numbers.Integral) and not percent:
        return str(int(value))
    if not isinstance(value, numbers.Real):
        raise TypeError(f"a table cell must be a number, a str or None, not {type(value).__name__}")
    v = float(value)
    if percent:
        v *= 100.0
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "∞" if v > 0 else "-∞"
    text = _format_float(v, 3 if percent else digits)
    if percent:
        return ("+" if v > 0 else "") + text + " %"
    return text


def _format_float(v: float, digits: int) -> str:
    if v == 0.0:
        return "0"
    exponent = math.floor(math.log10(abs(v)))
    if -4 <= exponent < max(digits, 6):
        text = f"{v:.{digits}g}"
        if "e" not in text:
            return text
    mantissa, _, exp = f"{v:.{digits}e}".partition("e")
    if "." in mantissa:
        mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}×10{str(int(exp)).translate(_SUPERSCRIPT)}"


class Table:
    """A table of formatted cells; HTML in Jupyter, aligned text from ``str``.

    Make one with :func:`table` or :func:`modulation_table`.

    Attributes
    ----------
    headers : tuple of str
        Column headers.
    rows : tuple of tuple of str
        The formatted cells, row by row (``"—"`` for missing values).
    caption : str or None
        Shown above the table.
    row_headers : bool
        Whether the first column names the row (rendered as ``<th scope="row">``).
    """

    def __init__(self, headers, rows, *, caption=None, row_headers=False, numeric=None):
        self.headers = tuple(headers)
        self.rows = tuple(tuple(r) for r in rows)
        self.caption = caption
        self.row_headers = bool(row_headers)
        n = len(self.headers)
        self._numeric = (
            tuple(tuple(False for _ in r) for r in self.rows)
            if numeric is None
            else tuple(tuple(r) for r in numeric)
        )
        for i, r in enumerate(self.rows):
            if len(r) != n:
                raise ValueError(f"rows[{i}] has {len(r)} cells, but there are {n} headers")

    # ------------------------------------------------------------ text
    def __str__(self) -> str:
        widths = [len(h) for h in self.headers]
        for r in self.rows:
            widths = [max(w, len(c)) for w, c in zip(widths, r, strict=True)]

        def line(cells, numeric):
            out = []
            for j, (c, w) in enumerate(zip(cells, widths, strict=True)):
                right = numeric[j] if numeric is not None else False
                out.append(c.rjust(w) if right else c.ljust(w))
            return "  ".join(out).rstrip()

        lines = []
        if self.caption:
            lines.append(self.caption)
        lines.append(line(self.headers, None))
        lines.append("  ".join("-" * w for w in widths))
        for r, num in zip(self.rows, self._numeric, strict=True):
            lines.append(line(r, num))
        return "\n".join(lines)

    def __repr__(self) -> str:
        return str(self)

    # ------------------------------------------------------------ HTML
    def _repr_html_(self) -> str:
        out = ['<div class="pendulum-table">', "<table>"]
        if self.caption:
            out.append(f"<caption>{_html_text(self.caption)}</caption>")
        out.append("<thead><tr>")
        # <wbr/> after "/": a narrow column breaks "(a − b)/|b|" there, not inside a word.
        out.extend(f'<th scope="col">{_header_html(h)}</th>' for h in self.headers)
        out.append("</tr></thead>")
        out.append("<tbody>")
        # data-label: the column's header, shown before each cell when a phone stacks the
        # table row by row (book/_ext/static/pendulum-book.css, phone.js).
        labels = [html.escape(_GREEK_SUB.sub(r"\1\2", h), quote=True) for h in self.headers]
        for r, num in zip(self.rows, self._numeric, strict=True):
            out.append("<tr>")
            for j, (c, is_num) in enumerate(zip(r, num, strict=True)):
                lab = f' data-label="{labels[j]}"'
                if j == 0 and self.row_headers:
                    out.append(f'<th scope="row"{lab}>{_html_symbol(c)}</th>')
                elif is_num:
                    out.append(f'<td class="num"{lab}>{_html_number(c)}</td>')
                else:
                    out.append(f"<td{lab}>{_html_text(c)}</td>")
            out.append("</tr>")
        out.append("</tbody>")
        out.append("</table>")
        out.append("</div>")
        return "".join(out)


#: A Greek symbol with an ASCII subscript, "σ_x", "ω_y" (not package names like "t_max").
_GREEK_SUB = re.compile(r"([α-ωΑ-Ω])_([A-Za-z0-9]{1,3})(?![A-Za-z0-9_])")
#: A hyphen-minus that is a minus sign: before a digit, at the start or after a space or "(".
_MINUS = re.compile(r"(^|[\s(\[])-(?=[0-9.])")


def _html_text(text: str) -> str:
    """Escaped text; "σ_x" as σ<sub>x</sub>, a typographic minus, "± 0.1" kept on one line."""
    out = html.escape(str(text), quote=False)
    out = _GREEK_SUB.sub(r"\1<sub>\2</sub>", out)
    out = _MINUS.sub("\\1\u2212", out)
    return out.replace(" ± ", "\u00a0±\u00a0").replace("± ", "±\u00a0")


def _header_html(text: str) -> str:
    """A column header: :func:`_html_text`, with a line-break opportunity after each "/"."""
    return _html_text(text.replace("/", "/\0")).replace("\0", "<wbr/>")


def _html_number(text: str) -> str:
    # The typographic minus; a number never breaks across lines.
    return html.escape(text, quote=False).replace("-", "−")


def _html_symbol(text: str) -> str:
    """``σ_x′`` -> ``σ<sub>x</sub>′`` (a single subscript after the first ``_``)."""
    base, sep, rest = text.partition("_")
    if not sep or not rest:
        return _html_text(text)
    sub = rest.rstrip("′")
    primes = rest[len(sub) :]
    return f"{_html_text(base)}<sub>{_html_text(sub)}</sub>{primes}"


def _check_headers(headers, n: int, what: str) -> tuple[str, ...]:
    if isinstance(headers, str) or not isinstance(headers, Sequence):
        raise ValueError(f"headers must be a list of {n} strings, got {headers!r}")
    headers = tuple(headers)
    if len(headers) != n:
        raise ValueError(f"headers must name the {n} {what}, got {len(headers)}: {headers!r}")
    for h in headers:
        if not isinstance(h, str) or not h.strip():
            raise ValueError(f"every header must be a non-empty string, got {h!r}")
    if len(set(headers)) != len(headers):
        raise ValueError(
            f"headers must differ from each other (say which model or theory), got {headers!r}"
        )
    return headers


def table(rows, headers, *, caption=None, digits: int = 6) -> Table:
    """A generic table: rows of numbers and strings under headers.

    Parameters
    ----------
    rows : sequence of sequences
        One list per row; each cell a number, a str or ``None`` (shown as "—").
    headers : sequence of str
        One header per column, all different. Name the model, the theory and the units.
    caption : str, optional
        Shown above the table.
    digits : int, optional
        Significant digits of non-integer numbers (keyword-only).

    Returns
    -------
    Table

    Raises
    ------
    ValueError
        If a row's length differs from the number of headers, or headers repeat.
    TypeError
        If a cell is neither a number, a str nor ``None``.
    """
    rows = [list(r) for r in rows]
    if isinstance(headers, str) or not isinstance(headers, Sequence):
        raise ValueError(f"headers must be a list of strings, got {headers!r}")
    headers = _check_headers(headers, len(headers), "columns")
    for i, r in enumerate(rows):
        if len(r) != len(headers):
            raise ValueError(f"rows[{i}] has {len(r)} cells, but there are {len(headers)} headers")
    cells = [[format_value(c, digits=digits) for c in r] for r in rows]
    numeric = [[_is_number(c) for c in r] for r in rows]
    return Table(headers, cells, caption=caption, numeric=numeric)


def _is_number(value) -> bool:
    return value is None or (isinstance(value, numbers.Real) and not isinstance(value, bool))


def _short(header: str) -> str:
    """A header's name without its qualifiers: "numerics (reduced model)" -> "numerics"."""
    cut = [k for k in (header.find(","), header.find(" (")) if k > 0]
    return header[: min(cut)] if cut else header


def _default_header(m: Modulation) -> str:
    return source_label(m.source)


def modulation_table(
    *mods: Modulation,
    headers=None,
    caption=None,
    fields=None,
    relative_to=None,
    digits: int = 6,
) -> Table:
    """Modulation records side by side, one row per field, as a table.

    Parameters
    ----------
    *mods : Modulation
        The records to compare (numerics, theories, measurements), one column each.
    headers : sequence of str, optional
        One header per record, all different: which model, which theory, which units,
        e.g. ``["numerics (reduced model)", "paper's formulas, Eq. (40)"]``. Default:
        each record's source label, which must then differ between records.
    caption : str, optional
        Shown above the table.
    fields : sequence of str, optional
        Which :data:`~pendulum.records.MODULATION_FIELDS` to show, in this order
        (default: all eight).
    relative_to : Modulation or int, optional
        A reference record (or the index of one of ``mods``). Adds one column per other
        record with its relative difference ``(value − reference) / |reference|`` in
        per cent; "—" where a value is missing or the reference is zero. The column's
        header states that sign convention, ``"(theory − numerics)/|numerics|"``, so a
        negative entry is a value below the reference (for a negative quantity such as
        ζ_x, one larger in magnitude).
    digits : int, optional
        Significant digits of the values (keyword-only).

    Returns
    -------
    Table
        Its first column is the quantity, e.g. "σ_x" or "T"; frequencies are in units
        of ω_y and T in units of 1/ω_y, as in :class:`~pendulum.records.Modulation`.

    Raises
    ------
    ValueError
        No records, an unknown field, headers of the wrong number or repeated, or
        ``relative_to`` out of range.
    TypeError
        If a record is not a :class:`~pendulum.records.Modulation`.
    """
    if not mods:
        raise ValueError("modulation_table needs at least one Modulation record")
    for i, m in enumerate(mods):
        if not isinstance(m, Modulation):
            raise TypeError(f"mods[{i}] must be a Modulation, not {type(m).__name__}")
    if fields is None:
        fields = MODULATION_FIELDS
    else:
        if isinstance(fields, str):
            fields = [fields]
        fields = tuple(fields)
        bad = [f for f in fields if f not in MODULATION_FIELDS]
        if bad or not fields:
            raise ValueError(
                f"fields must be names from {', '.join(MODULATION_FIELDS)}; got {list(fields)!r}"
            )
    if headers is None:
        headers = [_default_header(m) for m in mods]
    headers = _check_headers(headers, len(mods), "records")

    ref_index = None
    if relative_to is None:
        ref = None
    elif isinstance(relative_to, numbers.Integral) and not isinstance(relative_to, bool):
        if not -len(mods) <= relative_to < len(mods):
            raise ValueError(
                f"relative_to must be an index from 0 to {len(mods) - 1} (or a Modulation), "
                f"got {int(relative_to)}"
            )
        ref_index = int(relative_to) % len(mods)
        ref = mods[ref_index]
    elif isinstance(relative_to, Modulation):
        ref = relative_to
        ref_index = next((i for i, m in enumerate(mods) if m is ref), None)
    else:
        raise TypeError(
            f"relative_to must be a Modulation or an index, not {type(relative_to).__name__}"
        )

    all_headers = ["quantity", *headers]
    diffs: list[tuple[int, Modulation]] = []
    if ref is not None:
        ref_header = headers[ref_index] if ref_index is not None else _default_header(ref)
        diffs = [(i, m) for i, m in enumerate(mods) if i != ref_index]

        # The header states the sign: "(theory − numerics)/|numerics|", with the headers'
        # names shortened ("numerics (reduced model)" -> "numerics") where that stays unique.
        def diff_header(other: str, short: bool) -> str:
            a, b = (_short(other), _short(ref_header)) if short else (other, ref_header)
            return f"({a} − {b})/|{b}|"

        short = [diff_header(headers[i], True) for i, _ in diffs]
        short_ok = len(set(short)) == len(short) and not set(short) & set(all_headers)
        all_headers += short if short_ok else [diff_header(headers[i], False) for i, _ in diffs]
        if len(set(all_headers)) != len(all_headers):
            raise ValueError(f"headers must differ from each other, got {all_headers!r}")
        rel = {i: m.relative_error(ref) for i, m in diffs}

    rows, numeric = [], []
    for f in fields:
        row = [_FIELD_SYMBOLS.get(f, f)]
        row += [format_value(getattr(m, f), digits=digits) for m in mods]
        row += [format_value(rel[i][f], percent=True) for i, _ in diffs]
        rows.append(row)
        numeric.append([False] + [True] * (len(row) - 1))
    return Table(all_headers, rows, caption=caption, row_headers=True, numeric=numeric)
