"""pendulum.paper's numbering, recounted from the paper's LaTeX source.

The source sits in ``shared/seed/`` beside the repository (so in CI as well); the count
follows LaTeX's rules: ``align`` numbers each line not marked ``\\notag``, ``equation`` and
``multline`` one number each, ``subequations`` one number with letters, starred
environments none, and line breaks inside ``array``/``cases`` are not new lines.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from pendulum import paper

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT.parent / "shared" / "seed" / "000_90c7821bae5492c5.txt"


def _source() -> str:
    if not SOURCE.is_file():
        if os.environ.get("CI"):
            pytest.fail(f"the paper's source is missing in CI: {SOURCE}")
        pytest.skip(f"the paper's source is not beside this clone ({SOURCE})")
    return SOURCE.read_text().split(r"\begin{document}", 1)[1]


_ENV = r"subequations|align\*?|equation\*?|multline\*?|array|cases|figure"
_TOKEN = re.compile(
    rf"\\begin\{{({_ENV})\}}|\\end\{{({_ENV})\}}|\\label\{{([^}}]*)\}}|\\\\|\\notag|\\nonumber"
)


def _count(src: str) -> tuple[dict[str, str], dict[str, str]]:
    """Printed numbers of every equation and figure label, counted from the source."""
    eqs: dict[str, str] = {}
    figs: dict[str, str] = {}
    n = 0
    group = None  # number of the open subequations group
    letter = 0
    stack: list[str] = []
    pending: list[str] = []  # labels of the current display line
    unnumbered: list[str] = []  # labels met on \notag lines: they belong to the next number
    notag = False
    fig = 0

    def end_line():
        nonlocal n, letter, notag, pending, unnumbered
        if stack[-1].endswith("*") or notag:
            unnumbered += pending
        else:
            if group is not None:
                letter += 1
                num = f"{group}{chr(96 + letter)}"
            else:
                n += 1
                num = str(n)
            for lab in unnumbered + pending:
                eqs[lab] = num
            unnumbered = []
        pending = []
        notag = False

    for m in _TOKEN.finditer(src):
        begin, end, label = m.groups()
        inner = any(e in ("array", "cases") for e in stack)
        if begin == "figure":
            fig += 1
            stack.append(begin)
        elif end == "figure":
            stack.pop()
        elif begin in ("array", "cases"):
            stack.append(begin)
        elif end in ("array", "cases"):
            stack.pop()
        elif begin == "subequations":
            n += 1
            group, letter = n, 0
            stack.append(begin)
        elif end == "subequations":
            stack.pop()
            group = None
        elif begin:
            stack.append(begin)
            pending, notag = [], False
        elif end:
            end_line()
            stack.pop()
        elif label is not None:
            if stack and stack[-1] == "figure":
                # \subfigure[] panels carry their label inside; the caption's label is the figure's
                before = src[: m.start()].rsplit(r"\begin{figure}", 1)[1]
                panels = before.count(r"\subfigure")
                last = before.rsplit(r"\subfigure", 1)[-1]
                inside_panel = panels and last.count("{") > last.count("}")
                figs[label] = f"{fig}({chr(96 + panels)})" if inside_panel else str(fig)
            elif stack and stack[-1] == "subequations":
                eqs[label] = str(group)
            elif stack:
                pending.append(label)
        elif m.group(0) == "\\\\":
            if stack and stack[-1] not in ("subequations", "figure") and not inner:
                if not stack[-1].startswith("multline"):
                    end_line()
        elif not inner:
            notag = True
    return eqs, figs


def test_equation_numbers_match_the_source():
    eqs, _ = _count(_source())
    assert eqs == paper.EQUATIONS


def test_figure_numbers_match_the_source():
    _, figs = _count(_source())
    assert figs == paper.FIGURES


def test_lookups():
    assert paper.eq("eq:T") == "Eq. (40)"
    assert paper.fig("fig:comparison c") == "Fig. 4(c)"
    with pytest.raises(ValueError, match="label must be one of"):
        paper.number("eq:nope")
