"""The paper's own numbering: LaTeX labels to printed equation and figure numbers.

The course cites Jia et al., arXiv:2006.16337, by the numbers a reader of the PDF sees,
"Eq. (40)" and "Fig. 4(c)", never by the private LaTeX labels of its source. This module
is the one table that maps the two. ``tests/test_paper.py`` recounts every number from
the LaTeX source, so the table cannot drift from the paper.

>>> from pendulum import paper
>>> paper.eq("eq:T")
'Eq. (40)'
>>> paper.fig("fig:comparison c")
'Fig. 4(c)'
"""

from __future__ import annotations

__all__ = ["EQUATIONS", "FIGURES", "eq", "fig", "number"]

#: LaTeX label -> printed equation number (as in the arXiv PDF).
EQUATIONS: dict[str, str] = {
    "eq:coordinate_zc": "3",
    "eq:Lxy": "6",
    "eq:3D equations": "7",
    "eq:3D equations x": "7a",
    "eq:3D equations y": "7b",
    "eq:generating equations": "9",
    "eq:x1": "9a",
    "eq:y": "9b",
    "eq:X": "9c",
    "eq:trial": "10",
    "eq:two omegas": "13",
    "eq:lambda+- cases": "14",
    "eq:equivalent X": "16",
    "eq:simplified equations": "18",
    "eq:x final equation": "18a",
    "eq:simplified equations y": "18b",
    "eq:derivitive expansion": "20",
    "eq:x expansion": "21",
    "eq:1 order equation": "22",
    "eq:1 order x equation": "22a",
    "eq:1 order y equation": "22b",
    "eq:2 order equation": "23",
    "eq:2 order equation x": "23a",
    "eq:2 order equation y": "23b",
    "eq:3 order equation": "24",
    "eq:3 order equation x": "24a",
    "eq:3 order equation y": "24b",
    "eq:1 order solution": "25",
    "eq:2 order equation No.2": "26",
    "eq:2 order equation No.2 x": "26a",
    "eq:2 order equation No.2 y": "26b",
    "eq:D_1AB": "27",
    "eq:2 order solution": "28",
    "eq:to solve x3": "29",
    "eq:solve A": "30",
    "eq:A polar form": "31",
    "eq:A": "34",
    "eq:B": "35",
    "eq:full x3": "36",
    "eq:short x3": "37",
    "eq:x & y final": "39",
    "eq:x & y final x": "39a",
    "eq:x & y final y": "39b",
    "eq:T": "40",
    "eq:x0 & y0": "41",
}

#: LaTeX label -> printed figure number, with the panel letter where the label is a panel.
FIGURES: dict[str, str] = {
    "fig:coordinates": "1(a)",
    "fig:example": "1(b)",
    "fig:lissajous": "1(c)",
    "fig:x_t": "2(a)",
    "fig:y_t": "2(b)",
    "fig:xy": "2(c)",
    "fig:frequency spectrum": "2(d)",
    "fig:Simulative trajectory": "2",
    "fig:evolution": "3",
    "fig:comparison a": "4(a)",
    "fig:comparison b": "4(b)",
    "fig:comparison c": "4(c)",
    "fig:comparison d": "4(d)",
    "fig:comparison e": "4(e)",
    "fig:comparison f": "4(f)",
    "fig:comparison": "4",
    "fig:zetax_kappa": "5(a)",
    "fig:sigmax1_kappa": "5(b)",
    "fig:sigmax2_kappa": "5(c)",
    "fig:deltasigma_kappa": "5(d)",
    "fig:zetax_alpha": "6(a)",
    "fig:sigmax1_alpha": "6(b)",
    "fig:sigmax2_alpha": "6(c)",
    "fig:deltasigma_alpha": "6(d)",
    "fig:change with alpha": "6",
}


def number(label: str) -> str:
    """The printed number of an equation or figure label, e.g. ``"40"`` or ``"4(c)"``.

    Raises
    ------
    ValueError
        If ``label`` is not a label of the paper.
    """
    table = FIGURES if label.startswith("fig:") else EQUATIONS
    if label not in table:
        raise ValueError(
            f"label must be one of the paper's labels (see pendulum.paper.EQUATIONS and "
            f"FIGURES); got {label!r}"
        )
    return table[label]


def eq(label: str) -> str:
    """``"Eq. (n)"`` for an equation label, as the paper prints it."""
    return f"Eq. ({number(label)})"


def fig(label: str) -> str:
    """``"Fig. n"`` or ``"Fig. n(x)"`` for a figure label, as the paper prints it."""
    return f"Fig. {number(label)}"
