"""pendulum.paper's numbering, recounted from the paper's LaTeX source.

The source sits in ``shared/seed/`` beside the repository in CI (``conftest.paper_source``
skips these tests in a clone with nothing beside it, and fails them under ``CI=true``); the count
follows LaTeX's rules: ``align`` numbers each line not marked ``\\notag``, ``equation`` and
``multline`` one number each, ``subequations`` one number with letters, starred
environments none, and line breaks inside ``array``/``cases`` are not new lines.
"""

from __future__ import annotations

import re

import pytest
from conftest import paper_source

from pendulum import paper


def _source() -> str:
    return paper_source().split(r"\begin{document}", 1)[1]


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


@pytest.mark.parametrize(("ci", "outcome"), [("", "skipped"), ("true", "failed")])
def test_without_the_paper_these_tests_skip_outside_ci_and_fail_under_ci(tmp_path, ci, outcome):
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env |= {"PENDULUM_PAPER": str(tmp_path / "missing.tex"), "CI": ci}
    test = f"{__file__}::test_equation_numbers_match_the_source"
    run = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rsf", "-p", "no:cacheprovider", test],
        capture_output=True, text=True, env=env, cwd=tmp_path, timeout=300,
    )  # fmt: skip
    summary = run.stdout.strip().splitlines()[-1]
    assert f"1 {outcome}" in summary, run.stdout
    assert "paper's LaTeX source is not at" in run.stdout  # the reason says what is missing
