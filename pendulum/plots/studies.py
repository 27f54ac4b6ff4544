"""Figures of parameter studies: a sweep's quantities against the swept parameter, and curves.

Each figure draws a computed :class:`~pendulum.studies.SweepTable` (or plain arrays)
and the theories' records the caller evaluated; nothing here calls a theory.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np

from ..labels import PALETTE, source_label
from .style import COLORS, LABELS, axes_or_new, styled, tidy

__all__ = ["sweep", "sweep_panels", "curves"]

_MARKERS = {"multiscale": "-", "slowflow": "--", "experiment": ":"}


# -------------------------------------------------------------------- sweeps
@styled
def sweep(
    table,
    quantity: str,
    *,
    ax=None,
    absolute: bool = False,
    sources=None,
    logy: bool = False,
    logx: bool = False,
    curves: dict | None = None,
    guide: tuple | None = None,
):
    """One quantity of a sweep: numerics as markers, theories as lines.

    Parameters
    ----------
    table : pendulum.studies.SweepTable
    quantity : str
        A :class:`~pendulum.records.Modulation` field, e.g. ``"delta_sigma"``.
    ax : Axes, optional
    absolute : bool
        Plot ``|quantity|`` (e.g. ζ_x, which is negative for these releases).
    sources : sequence of str, optional
        Default all sources of the table.
    logy, logx : bool
        Logarithmic ordinate, abscissa.
    curves : dict of str to (array_like, sequence of Modulation or None), optional
        A theory evaluated on a fine grid of the swept parameter, by source:
        ``{"multiscale": (values, records)}``. Its line is drawn from these
        records instead of from the sweep points, so it does not kink between
        them; ``None`` records (no prediction there) leave a gap.
    guide : (array_like, array_like, str), optional
        A reference line ``(x, y, label)``, e.g. a power law, drawn dotted.

    Returns
    -------
    fig, ax
    """
    fig, ax = axes_or_new(ax, figsize=(4.6, 3.2))
    sources = table.sources if sources is None else sources
    curves = curves or {}
    x = table.values
    if "numerics" in sources:
        y = table.get(quantity, source="numerics")
        if absolute:
            y = np.abs(y)
        ax.plot(
            x, y, "o", color=COLORS["numerics"], mfc="none", mew=1.1, zorder=3, label="numerics"
        )
    for src in sources:
        if src == "numerics":
            continue
        if src in curves:
            xs, recs = curves[src]
            xs = np.asarray(xs, dtype=float)
            y = np.array(
                [
                    np.nan if m is None or getattr(m, quantity) is None else getattr(m, quantity)
                    for m in recs
                ],
                dtype=float,
            )
        else:
            xs, y = x, table.get(quantity, source=src)
        if absolute:
            y = np.abs(y)
        ax.plot(
            xs,
            y,
            _MARKERS.get(src, "-."),
            color=COLORS.get(src, PALETTE["purple"]),
            lw=1.6,
            label=source_label(src),
        )
    if guide is not None:
        gx, gy, glabel = guide
        ax.plot(gx, gy, ":", color=PALETTE["black"], lw=1.1, label=glabel)
    ylabel = LABELS.get(quantity, quantity)
    if absolute:
        ylabel = ylabel.replace(r"$\zeta_x$", r"$|\zeta_x|$").replace(r"$\zeta_y$", r"$|\zeta_y|$")
    if logy:
        ax.set_yscale("log")
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel(LABELS.get(table.parameter, table.parameter))
    ax.set_ylabel(ylabel)
    ax.legend(loc="best")
    tidy(ax)
    return fig, ax


@styled
def sweep_panels(
    table,
    *,
    quantities: Sequence[str] = ("zeta_x", "sigma_x", "sigma_x_side", "delta_sigma"),
    axes=None,
    absolute: Sequence[str] = ("zeta_x", "zeta_y"),
    title: str | None = None,
    curves: dict | None = None,
    loglog: Sequence[str] = (),
    guides: dict | None = None,
):
    """A grid of :func:`sweep` panels, by default the paper's four.

    ``quantities`` named in ``absolute`` are plotted as magnitudes, those in
    ``loglog`` on logarithmic axes. ``curves`` (fine-grid theory records, see
    :func:`sweep`) apply to every panel; ``guides`` maps a quantity to the
    ``guide`` of its panel.

    Returns
    -------
    fig, axes
    """
    n = len(quantities)
    guides = guides or {}
    if axes is None:
        ncols = 2 if n > 1 else 1
        nrows = math.ceil(n / ncols)
        fig, axes = plt.subplots(nrows, ncols, figsize=(8.6, 3.0 * nrows + 0.4))
    axes = np.atleast_1d(axes).ravel()
    fig = axes[0].figure
    for k, (ax, q) in enumerate(zip(axes, quantities, strict=False)):
        log = q in loglog
        sweep(
            table,
            q,
            ax=ax,
            absolute=q in absolute,
            curves=curves,
            logx=log,
            logy=log,
            guide=guides.get(q),
        )
        ax.set_title(f"({chr(97 + k)})", loc="left", fontsize=9)
    for ax in axes[n:]:
        ax.set_visible(False)
    if title is None:
        fixed = {"kappa": table.kappa, "x0": table.x0, "y0": table.y0}
        bits = [f"${_tex(k)}={v[0]:g}$" for k, v in fixed.items() if np.ptp(v) == 0]
        if table.parameter == "alpha":
            r = table.y0[0] / table.x0[0]
            bits.append(rf"$x_0=\alpha$, $y_0={r:g}\alpha$")
        title = ", ".join(bits)
    fig.suptitle(title, fontsize=10)
    return fig, axes[:n]


def _tex(name: str) -> str:
    return {"kappa": r"\kappa", "x0": "x_0", "y0": "y_0"}.get(name, name)


@styled
def curves(
    x,
    *,
    measured: dict | None = None,
    reference: dict | None = None,
    ax=None,
    xlabel: str = "",
    ylabel: str = "",
    logx: bool = False,
    logy: bool = False,
    title: str | None = None,
    colors: dict | None = None,
    reference_x=None,
):
    """Measured points (markers) against reference curves (lines).

    Parameters
    ----------
    x : array_like
        Abscissa shared by all series.
    measured : dict of str to array_like
        Label to values, drawn as markers (e.g. numerics of two models).
    reference : dict of str to array_like
        Label to values, drawn as lines (e.g. formulas).
    ax : Axes, optional
    xlabel, ylabel : str
        Axis labels, with symbol and unit.
    logx, logy : bool
    title : str, optional
    colors : dict of str to colour, optional
        Colour of a series by its label, so that a colour keeps one meaning
        across the book (e.g. the paper's formulas vermillion,
        :data:`pendulum.labels.SOURCE_COLORS`). Series without one take the
        colours of a cycle, the k-th line matching the k-th marker series.
    reference_x : array_like, optional
        Abscissa of the ``reference`` curves, e.g. a fine grid so that a formula
        is drawn smooth; default ``x``.

    Returns
    -------
    fig, ax
    """
    if not xlabel or not ylabel:
        raise ValueError("xlabel and ylabel must name the quantity and its unit")
    fig, ax = axes_or_new(ax, figsize=(4.8, 3.3))
    x = np.asarray(x, dtype=float)
    marks = ["o", "s", "^", "D", "v"]
    lines = ["-", "--", "-.", ":"]
    cyc = [PALETTE[k] for k in ("blue", "vermillion", "green", "orange", "purple")]
    colors = colors or {}
    xr = x if reference_x is None else np.asarray(reference_x, dtype=float)
    for k, (lab, y) in enumerate((measured or {}).items()):
        c = colors.get(lab, cyc[k % 5])
        ax.plot(x, y, marks[k % 5], color=c, mfc="none", mew=1.1, label=lab, zorder=3)
    for k, (lab, y) in enumerate((reference or {}).items()):
        c = colors.get(lab, cyc[k % 5])
        ax.plot(xr, y, lines[k % 4], color=c, lw=1.4, label=lab)
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.legend(loc="best")
    tidy(ax)
    return fig, ax
