"""The lab's figures: a measurement's amplitude envelope, and where each theory holds.

Presentation only, in the style of :mod:`pendulum.plots` (one function per figure
kind, an optional ``ax=``, returns ``(fig, ax)``, never ``plt.show()``):

* :func:`envelope` — the amplitudes of x and y of a measured record against time in
  seconds, with the fitted decay ``exp(−damping ω_y t)``;
* :func:`coverage` — the lab's coverage study: each record's error in units of its
  error bar, and the error bars' size;
* :func:`error_map` — a heat map of one theory's relative error in T from
  :func:`pendulum.lab.error_map`, with the curves where the paper's non-resonant
  denominators vanish.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.patches import Rectangle as mpl_rect

from .lab import ErrorMap
from .lab_result import MeasuredModulation
from .labels import COMPONENT_COLORS, source_label
from .plots.style import axes_or_new, styled, tidy
from .records import Trajectory

__all__ = ["envelope", "error_map", "coverage"]


@styled
def envelope(record: Trajectory, measurement: MeasuredModulation, ax=None):
    """Amplitudes of x and y of a measured record (:func:`pendulum.experiment.record`).

    The two amplitudes exchange energy with the modulation period and decay
    together; the dashed line is the total amplitude of the first window times
    ``exp(−damping ω_y t)`` with the fitted damping.
    """
    from .experiment import amplitude_envelope

    fig, ax = axes_or_new(ax, figsize=(6.0, 3.2))
    omega = measurement.omega_y
    tc, ax_, ay_ = amplitude_envelope(record)
    ts = tc / omega
    ax.plot(ts, ax_, color=COMPONENT_COLORS["x"], label="amplitude of $x$")
    ax.plot(ts, ay_, color=COMPONENT_COLORS["y"], label="amplitude of $y$")
    total = np.sqrt(ax_**2 + ay_**2)
    d = measurement.damping
    q = measurement.quality_factor
    ax.plot(ts, total[0] * np.exp(-d * (tc - tc[0])), "k--", lw=1,
            label=f"total, fitted decay ($Q$ = {q:.0f})")  # fmt: skip
    ax.plot(ts, total, color="0.5", lw=0.8, label="total amplitude")
    ax.set_xlabel("time $t$ (s)")
    ax.set_ylabel("amplitude (units of $l$)")
    ax.set_ylim(0, None)
    ax.legend(loc="lower left", fontsize="small", ncols=2)
    tidy(ax)
    return fig, ax


@styled
def error_map(result: ErrorMap, theory: str, ax=None, limit: float = 0.3):
    """Heat map of ``theory``'s relative error in T over κ × release amplitude.

    Colours run from −``limit`` to +``limit`` on a symmetric logarithmic scale
    (linear within ±0.3 %; a diverging map; larger errors saturate); grey cells
    have no value (the paper's formulas without a physical root). Contours: the
    relative error ±1 % (thin) and the zero curves of the paper's denominators
    ``2b² − a² − 4κ`` (solid) and ``2a² − b² + 4κ`` (dashed).
    """
    if theory not in result.errors:
        raise ValueError(f"theory must be one of {', '.join(map(repr, result.errors))}; "
                         f"got {theory!r}")  # fmt: skip
    fig, ax = axes_or_new(ax, figsize=(5.2, 4.0))
    err = np.ma.masked_invalid(result.errors[theory])
    A, K = np.meshgrid(result.alpha, result.kappa)
    cmap = _diverging()
    cmap.set_bad((0, 0, 0, 0))  # no value: the hatched grey background shows through
    from matplotlib.colors import SymLogNorm
    from matplotlib.patches import Patch

    no_root = {"facecolor": "0.55", "hatch": "////", "edgecolor": "0.3"}
    ax.set_facecolor(no_root["facecolor"])
    ax.add_patch(mpl_rect((0, 0), 1, 1, transform=ax.transAxes, zorder=-1, lw=0, **no_root))
    norm = SymLogNorm(linthresh=0.003, linscale=0.5, vmin=-limit, vmax=limit, base=10)
    mesh = ax.pcolormesh(A, K, err, cmap=cmap, norm=norm, shading="nearest")
    if np.ma.count_masked(err):
        ax.legend(
            handles=[Patch(label="no physical root", **no_root)],
            loc="upper right",
            frameon=True,
            framealpha=0.9,
        )
    ticks = [t for t in (0.003, 0.01, 0.03, 0.1, 0.3) if t <= limit]
    cb = fig.colorbar(mesh, ax=ax, extend="both", ticks=[-t for t in ticks[::-1]] + [0] + ticks)
    cb.set_label(f"relative error in $T$, {source_label(theory)}")
    cb.ax.yaxis.set_major_formatter(_percent())
    if np.nanmin(np.abs(err)) < 0.01 < np.nanmax(np.abs(err)):
        ax.contour(A, K, _away_from_poles(err), levels=[0.01], colors="k",
                   linewidths=0.6)  # fmt: skip
    for key, ls in (("x", "-"), ("y", "--")):
        d = result.denominators[key]
        if np.nanmin(d) < 0 < np.nanmax(d):
            ax.contour(A, K, d, levels=[0.0], colors="k", linewidths=1.6, linestyles=ls)
    ax.set_xlabel(rf"release $x_0 = \alpha$, $y_0 = {result.ratio:g}\alpha$ (units of $l$)")
    ax.set_ylabel(r"$\kappa$")
    ax.set_xlim(result.alpha[0], result.alpha[-1])
    ax.set_ylim(result.kappa[0], result.kappa[-1])
    return fig, ax


def _away_from_poles(err, jump: float = 0.03):
    """``|err|``, with NaN in every 3×3 neighbourhood that holds errors of both signs
    beyond ``jump`` (a pole of the theory, where the error jumps through ∞) or a cell
    without a value: the ±1 % contour then follows the error, not the specks a grid leaves
    along a pole."""
    e = np.asarray(err.filled(np.nan), dtype=float)
    rows, cols = e.shape
    pad = np.pad(e, 1, constant_values=np.nan)
    inner = np.pad(np.ones(e.shape, dtype=bool), 1, constant_values=False)
    offsets = [(i, j) for i in range(3) for j in range(3)]
    win = np.stack([pad[i : i + rows, j : j + cols] for i, j in offsets])
    in_grid = np.stack([inner[i : i + rows, j : j + cols] for i, j in offsets])
    finite = np.isfinite(win)
    high = np.where(finite, win, -np.inf).max(axis=0)
    low = np.where(finite, win, np.inf).min(axis=0)
    missing = (~finite & in_grid).any(axis=0)  # a neighbour in the grid without a value
    out = np.abs(e)
    out[((high > jump) & (low < -jump)) | missing] = np.nan
    return out


def _diverging():
    import matplotlib as mpl

    return mpl.colormaps["RdBu_r"].copy()


def _percent():
    from matplotlib.ticker import FuncFormatter

    return FuncFormatter(
        lambda v, _: f"{100 * v:+g} %".replace("-", "\u2212") if not math.isclose(v, 0) else "0"
    )


@styled
def coverage(result, axes=None):
    """The coverage study (:mod:`pendulum.studies.lab_coverage`): do the error bars cover κ?

    Left: each record's pull ``(κ_found − κ_true)/error`` against the modulation
    periods it spans, with the bands of 2 and 3 error bars. Right: the error bar
    relative to κ, with the 8 % mark for records of at least 3 periods. Returns
    ``(fig, (ax_pull, ax_error))``.
    """
    import matplotlib.pyplot as plt

    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.4), constrained_layout=True)
    else:
        fig = axes[0].figure
    ax_p, ax_e = axes
    recs = [r for r in result.records if r.pull is not None]
    n = np.array([r.n_periods for r in recs])
    pull = np.array([r.pull for r in recs])
    rel = np.array([100 * r.relative_error for r in recs])
    kap = np.array([r.settings["kappa"] for r in recs])
    from matplotlib.colors import LogNorm
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

    norm = LogNorm(vmin=min(kap.min(), 0.005), vmax=max(kap.max(), 0.05))
    for band, shade in ((3, "0.93"), (2, "0.85")):
        ax_p.axhspan(-band, band, color=shade, zorder=0, label=f"within {band} error bars")
    sc = ax_p.scatter(n, pull, c=kap, norm=norm, cmap="viridis", s=22, zorder=3)
    ax_p.axhline(0, color="k", lw=0.6)
    ax_p.set_xlabel("modulation periods filmed")
    ax_p.set_ylabel(r"$(\kappa_\mathrm{found} - \kappa_\mathrm{true})$ / error bar")
    ax_p.set_ylim(-3.5, 3.5)
    ax_p.legend(loc="lower right", fontsize="small")
    ax_e.scatter(n, rel, c=kap, norm=norm, cmap="viridis", s=22, zorder=3)
    ax_e.axhline(8, color="k", ls="--", lw=1, label="8 %: the target for 3 periods or more")
    ax_e.axvline(3, color="0.5", ls=":", lw=1)
    ax_e.set_xlabel("modulation periods filmed")
    ax_e.set_ylabel(r"error bar / $\kappa$ (%)")
    ax_e.set_yscale("log")
    ax_e.set_ylim(0.1, 15)
    ax_e.yaxis.set_major_locator(FixedLocator([0.1, 0.2, 0.5, 1, 2, 5, 10]))
    ax_e.yaxis.set_minor_locator(NullLocator())
    ax_e.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax_e.legend(loc="upper left", fontsize="small")
    cb = fig.colorbar(sc, ax=ax_e)
    cb.set_label(r"true $\kappa$")
    for a in axes:
        tidy(a)
    return fig, (ax_p, ax_e)
