"""The one table of names, symbols and colours of the package.

Everything that prints or draws a quantity or a source reads its label here:
:class:`pendulum.records.Modulation` tables, :mod:`pendulum.plots`,
:mod:`pendulum.tables`, :mod:`pendulum.interactive`, the CLI and the theory
registry :mod:`pendulum.theory`. No other module keeps a table of labels.

This module is in the bottom layer: it imports nothing from the package.

Fields
------
:data:`FIELD_SYMBOLS`
    Plain-text (Unicode) symbol of each :class:`~pendulum.records.Modulation`
    field, for tables and readouts: ``sigma_x -> "σ_x"``.
:data:`FIELD_TEX`
    The same symbol in TeX, without dollars: ``sigma_x -> r"\\sigma_x"``.
:data:`AXIS_LABELS`
    Axis labels (symbol and unit, Matplotlib mathtext) of the fields and of the
    coordinates, time, frequency and sweep parameters.

Sources
-------
:data:`SOURCE_LABELS`
    The one display wording of every source of a result: ``"numerics"``,
    ``"multiscale"`` (the paper's formulas), ``"slowflow"``,
    ``"slowflow-sphere"``, ``"experiment"`` and the model names.

Colours
-------
One meaning per colour across the book (the Okabe–Ito palette, safe for the
common colour-vision deficiencies):

============  =========================================================
black         numerics: a simulated record and what is measured from it
blue          the x component (x(t), its spectrum)
orange        the y component (y(t), its spectrum)
vermillion    the paper's formulas (method of multiple scales)
green         the resonant slow flow (reduced model)
purple        the sphere: the slow flow on the sphere, the sphere model
sky           experiment: measured data
yellow        (unused, too faint on white)
============  =========================================================

:data:`SOURCE_COLORS` maps sources and :data:`COMPONENT_COLORS` maps ``x`` and
``y``. The short-time geometry figures (one record's pattern, its ellipse,
its tangency points, chapter 4) need more roles than there are colours; their
roles are :data:`GEOMETRY_COLORS` and are used in those figures only.
"""

from __future__ import annotations

__all__ = [
    "PALETTE",
    "FIELD_SYMBOLS",
    "FIELD_TEX",
    "AXIS_LABELS",
    "SOURCE_LABELS",
    "SOURCE_COLORS",
    "COMPONENT_COLORS",
    "GEOMETRY_COLORS",
    "source_label",
    "source_color",
]

#: The Okabe–Ito palette (Okabe & Ito 2008), safe for the common colour-vision deficiencies.
PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}

#: Plain-text symbol of every :class:`~pendulum.records.Modulation` field.
FIELD_SYMBOLS = {
    "sigma_x": "σ_x",
    "sigma_x_side": "σ_x′",
    "sigma_y": "σ_y",
    "sigma_y_side": "σ_y′",
    "delta_sigma": "Δσ",
    "zeta_x": "ζ_x",
    "zeta_y": "ζ_y",
    "period": "T",
}

#: TeX of every :class:`~pendulum.records.Modulation` field (no dollars).
FIELD_TEX = {
    "sigma_x": r"\sigma_x",
    "sigma_x_side": r"\sigma_x'",
    "sigma_y": r"\sigma_y",
    "sigma_y_side": r"\sigma_y'",
    "delta_sigma": r"\Delta\sigma",
    "zeta_x": r"\zeta_x",
    "zeta_y": r"\zeta_y",
    "period": "T",
}

#: Axis labels (symbol and unit) of the paper's quantities.
AXIS_LABELS = {
    "t": r"time $t$ ($1/\omega_y$)",
    "x": r"$x$ ($l$)",
    "y": r"$y$ ($l$)",
    "omega": r"angular frequency $\omega$ ($\omega_y$)",
    "amplitude": r"line amplitude ($l$)",
    "kappa": r"coupling coefficient $\kappa$",
    "alpha": r"release amplitude $\alpha$ ($l$), $x_0=\alpha$",
    "sigma_x": r"main line $\sigma_x$ ($\omega_y$)",
    "sigma_x_side": r"side line $\sigma_x'$ ($\omega_y$)",
    "sigma_y": r"main line $\sigma_y$ ($\omega_y$)",
    "sigma_y_side": r"side line $\sigma_y'$ ($\omega_y$)",
    "delta_sigma": r"$\Delta\sigma=\sigma_y-\sigma_x$ ($\omega_y$)",
    "zeta_x": r"modulation depth $\zeta_x$",
    "zeta_y": r"modulation depth $\zeta_y$",
    "period": r"modulation period $T$ ($1/\omega_y$)",
}

#: The one display label of every source of a result.
SOURCE_LABELS = {
    "numerics": "numerics",
    "multiscale": "paper's formulas",
    "slowflow": "slow flow",
    "slowflow-sphere": "slow flow on the sphere",
    "slowflow-order2": "slow flow, order 2",
    "slowflow-order2-sphere": "slow flow on the sphere, order 2",
    "experiment": "experiment",
    "linear": "linear model",
    "reduced": "reduced model",
    "rod": "rod model",
    "exact": "exact model",
    "sphere": "sphere model",
}

#: Colour of every source (see the module's table: one meaning per colour).
SOURCE_COLORS = {
    "numerics": PALETTE["black"],
    "multiscale": PALETTE["vermillion"],
    "slowflow": PALETTE["green"],
    "slowflow-sphere": PALETTE["purple"],
    "sphere": PALETTE["purple"],
    "experiment": PALETTE["sky"],
}

#: Colour of each component of the motion.
COMPONENT_COLORS = {"x": PALETTE["blue"], "y": PALETTE["orange"]}

#: Roles in the short-time geometry figures (chapter 4) only.
GEOMETRY_COLORS = {
    "pattern": PALETTE["sky"],
    "ellipse": PALETTE["orange"],
    "tangency": PALETTE["vermillion"],
    "envelope": PALETTE["blue"],
    "bob": PALETTE["black"],
    "reference": PALETTE["black"],
}


def source_label(source: str) -> str:
    """The display label of ``source``; a model name or unknown source reads as itself."""
    return SOURCE_LABELS.get(source, source)


def source_color(source: str) -> str:
    """The colour of ``source``; numerics' black for a source without its own colour."""
    return SOURCE_COLORS.get(source, SOURCE_COLORS["numerics"])
