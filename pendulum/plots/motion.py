"""Figures of the motion: the apparatus, a record against time, its path, energy and ellipses.

Each figure draws what it is given (a :class:`~pendulum.records.Trajectory`, the
snapshots of :func:`pendulum.studies.evolution_snapshots`) and computes nothing.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from ..labels import PALETTE
from ..records import Trajectory
from .style import (
    COLORS,
    LABELS,
    axes_or_new,
    legend_above,
    legend_below,
    release_label,
    styled,
    tidy,
)

__all__ = ["apparatus", "time_series", "path", "evolution", "energy", "deviation"]


# ----------------------------------------------------------------- apparatus
@styled
def apparatus(*, axes=None, x: float = 0.35, y: float = 0.5, X: float = 0.3):
    """A schematic of the apparatus and its coordinates (``fig:coordinates``).

    Left: side view along the rod. Right: top view, with the rod's end
    deflected by ``X`` and the bob at ``(X + x, y)`` relative to ``O``.
    A drawing, not to scale: the lengths are picked for legibility.

    Returns
    -------
    fig, axes
    """
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.6))
    axes = np.atleast_1d(axes)
    fig = axes[0].figure
    k = PALETTE["black"]
    # side view: wall, rod along y, string of length l down to the bob
    ax = axes[0]
    ax.fill_between([-1.45, -1.3], -1.4, 0.6, color="0.8", lw=0)
    ax.plot([-1.3, 0.0], [0.0, 0.0], color=PALETTE["blue"], lw=5, solid_capstyle="butt")
    ax.plot([-0.6, 0.0], [0.6, 0.0], color="0.4", lw=0.8, ls="--")  # taut support string
    ax.plot([-0.8, -0.4], [0.6, 0.6], color="0.5", lw=3)
    ax.plot([0.0, y * 0.9], [0.0, -1.2], color=k, lw=1.2)
    ax.plot([0.0, 0.0], [0.0, -1.25], color="0.6", lw=0.8, ls=":")
    ax.plot([y * 0.9], [-1.2], "o", color=PALETTE["orange"], ms=14, mec=k)
    ax.annotate("elastic rod", (-0.9, 0.06), fontsize=9, color=PALETTE["blue"])
    ax.annotate("support string", (-0.2, 0.45), fontsize=8, color="0.35")
    ax.annotate("$l$", (0.28, -0.55), fontsize=11)
    ax.annotate("$m$", (y * 0.9 + 0.1, -1.35), fontsize=11)
    ax.annotate(
        "", (y * 0.9, -1.38), (0.0, -1.38), arrowprops=dict(arrowstyle="->", color=k, lw=1.0)
    )
    ax.annotate("$y$ (radial, along the rod)", (0.0, -1.58), fontsize=9)
    ax.set_title("(a) side view", loc="left", fontsize=9)
    # top view: rod along y, its end deflected by X along x
    ax = axes[1]
    ax.fill_between([-0.5, 0.5], -1.6, -1.45, color="0.8", lw=0)
    yy = np.linspace(0, 1, 50)
    ax.plot(X * yy**2 * (1.5 - 0.5 * yy), -1.45 + 1.45 * yy, color=PALETTE["blue"], lw=5)
    ax.plot([0, 0], [-1.45, 0], color="0.6", lw=0.8, ls=":")  # the rod at rest
    ax.plot([0], [0], "+", color=k, ms=10)
    ax.annotate("$O$", (-0.18, 0.04), fontsize=11)
    ax.plot([X], [0], "s", color=PALETTE["blue"], ms=5)
    # the deflection X, measured above the rod's end, clear of the rod
    ax.plot([0, 0], [0.04, 0.22], color="0.6", lw=0.8, ls=":")
    ax.annotate("", (X, 0.16), (0, 0.16), arrowprops=dict(arrowstyle="->", color=k, lw=1))
    ax.annotate("$X$", (X / 2 - 0.05, 0.22), fontsize=11)
    ax.plot([X, X + x], [0, y], color=k, lw=0.8, ls="--")
    ax.plot([X + x], [y], "o", color=PALETTE["orange"], ms=14, mec=k)
    ax.annotate(
        "", (X + x, y + 0.28), (X, y + 0.28), arrowprops=dict(arrowstyle="->", color=k, lw=1)
    )
    ax.annotate("$x$ (azimuthal)", (X - 0.05, y + 0.36), fontsize=9)
    ax.annotate(
        "", (X + x + 0.3, y), (X + x + 0.3, 0), arrowprops=dict(arrowstyle="->", color=k, lw=1)
    )
    ax.annotate("$y$", (X + x + 0.36, y / 2), fontsize=11)
    ax.annotate("rod's end", (X + 0.08, -0.12), fontsize=8, color=PALETTE["blue"])
    ax.annotate("elastic rod (top)", (X + 0.1, -1.0), fontsize=8, color=PALETTE["blue"])
    ax.set_title("(b) top view: $x_c = X + x$, $y_c = y$", loc="left", fontsize=9)
    for ax in axes:
        ax.set_aspect("equal")
        ax.axis("off")
    axes[0].set_xlim(-1.5, 1.0)
    axes[0].set_ylim(-1.7, 0.7)
    axes[1].set_xlim(-0.8, 1.3)
    axes[1].set_ylim(-1.65, 1.2)
    return fig, axes


# --------------------------------------------------------------- time series
@styled
def time_series(
    traj: Trajectory,
    *,
    components: Sequence[str] = ("x", "y"),
    axes=None,
    t_range: tuple[float, float] | None = None,
    period: float | None = None,
):
    """The components of a trajectory against time, one panel each.

    Parameters
    ----------
    traj : Trajectory
    components : sequence of {"x", "y", "X"}
    axes : sequence of Axes, optional
        One per component.
    t_range : (float, float), optional
        Time window to show; default the whole record.
    period : float, optional
        A modulation period ``T``; vertical dotted lines mark its multiples.

    Returns
    -------
    fig, axes
    """
    if axes is None:
        fig, axes = plt.subplots(
            len(components), 1, figsize=(7.5, 1.9 * len(components) + 0.4), sharex=True
        )
        axes = np.atleast_1d(axes)
    else:
        axes = np.atleast_1d(axes)
        fig = axes[0].figure
    if len(axes) != len(components):
        raise ValueError(f"axes must hold one Axes per component ({len(components)})")
    rec = traj if t_range is None else traj.window(*t_range)
    for ax, comp in zip(axes, components, strict=True):
        sig = getattr(rec, comp)
        if sig is None:
            raise ValueError(f"component {comp!r} is not in this trajectory ({traj.model!r})")
        # x blue, y orange; any other component (the rod's X) in the numerics' black
        colour = COLORS.get(comp, COLORS["numerics"])
        ax.plot(rec.t, sig, color=colour, lw=0.6, label=f"${comp}(t)$")
        ax.set_ylabel(LABELS.get(comp, f"${comp}$ ($l$)"))
        if period is not None:
            for k in range(int(rec.t[0] // period) + 1, int(rec.t[-1] // period) + 1):
                ax.axvline(k * period, color=PALETTE["black"], lw=0.8, ls=":")
            ax.plot([], [], color=PALETTE["black"], lw=0.8, ls=":", label=r"multiples of $T$")
        legend_above(ax)
        tidy(ax)
    axes[-1].set_xlabel(LABELS["t"])
    axes[0].set_title(release_label(traj), loc="left", fontsize=9)
    return fig, axes


# ---------------------------------------------------------------------- path
@styled
def path(
    traj: Trajectory,
    *,
    ax=None,
    t_range: tuple[float, float] | None = None,
    color: str | None = None,
    label: str | None = None,
    title: str | None = None,
    lw: float = 0.5,
    mark_release: bool = True,
    one_swing_in: int | None = None,
):
    """The bob's path in the horizontal plane.

    Parameters
    ----------
    traj : Trajectory
    ax : Axes, optional
    t_range : (float, float), optional
        Time window; default the whole record.
    color, label, title : str, optional
    lw : float
        Line width.
    mark_release : bool
        Mark the release point.
    one_swing_in : int, optional
        Draw only one swing (``2π`` time units) in every ``one_swing_in``, evenly spread
        over the record (keyword-only). Hundreds of swings fill the plot solid; a
        stroboscopic sample of them shows the shape of the loops, e.g. the ellipses of a
        drifting Lissajous figure.

    Returns
    -------
    fig, ax
    """
    fig, ax = axes_or_new(ax, figsize=(3.6, 3.6))
    rec = traj if t_range is None else traj.window(*t_range)
    if label is None:
        label = f"{traj.model} model"
    px, py = rec.x, rec.y
    if one_swing_in is not None:
        if isinstance(one_swing_in, bool) or not isinstance(one_swing_in, int) or one_swing_in < 1:
            raise ValueError(f"one_swing_in must be an integer >= 1; got {one_swing_in!r}")
        per = max(2, int(round(2 * math.pi / rec.mean_dt)))  # samples per swing
        starts = range(0, len(rec.t) - per, per * one_swing_in)
        gap = np.array([np.nan])
        m = per + per // 16 + 1  # a little over one swing, so that each loop closes
        px = np.concatenate([np.append(rec.x[i : i + m], gap) for i in starts])
        py = np.concatenate([np.append(rec.y[i : i + m], gap) for i in starts])
        label = f"{label}, one swing in {one_swing_in}"
    ax.plot(px, py, color=color or COLORS["numerics"], lw=lw, label=label, rasterized=True)
    if mark_release:
        ax.plot(  # white with a dark edge: visible on any path colour, no theory's colour
            [rec.x[0]],
            [rec.y[0]],
            "o",
            color="white",
            mec=PALETTE["black"],
            mew=1.2,
            ms=6,
            label=f"release at $t={rec.t[0]:g}$",
        )
    lim = 1.08 * max(np.max(np.abs(rec.x)), np.max(np.abs(rec.y)))
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(LABELS["x"])
    ax.set_ylabel(LABELS["y"])
    ax.set_title(title if title is not None else release_label(traj), fontsize=9)
    leg = legend_below(ax)
    leg.legend_handles[0].set_linewidth(1.5)  # a thin path would vanish in the legend
    tidy(ax)
    return fig, ax


# ----------------------------------------------------------------- evolution
@styled
def evolution(
    traj: Trajectory,
    snapshots,
    *,
    axes=None,
    envelope: np.ndarray | None = None,
    period: float | None = None,
    ncols: int = 3,
):
    """``fig:evolution``: the short-term ellipse at several instants.

    Each panel shows the whole pattern (light), the envelope (if given), the
    osculating ellipse at one instant with an arrow giving the sense of
    rotation of the bob, the bob itself, and the points of tangency of the
    ellipse with the envelope with arrows showing where they move next.

    Parameters
    ----------
    traj : Trajectory
        The record the snapshots were taken from (drawn as the pattern).
    snapshots : list of pendulum.studies.Snapshot
        From :func:`pendulum.studies.evolution_snapshots`.
    axes : array of Axes, optional
        One per snapshot.
    envelope : ndarray, shape (2, K), optional
        From :func:`pendulum.studies.envelope`.
    period : float, optional
        The modulation period ``T``; panel titles then give ``t/T``.
    ncols : int
        Columns of the panel grid.

    Returns
    -------
    fig, axes
    """
    n = len(snapshots)
    if axes is None:
        nrows = math.ceil(n / ncols)
        fig, axes = plt.subplots(
            nrows, ncols, figsize=(2.35 * ncols + 0.4, 2.4 * nrows + 0.7), sharex=True, sharey=True
        )
    axes = np.atleast_1d(axes).ravel()
    fig = axes[0].figure
    lim = 1.1 * max(np.max(np.abs(traj.x)), np.max(np.abs(traj.y)))
    # The pattern is thousands of crossing lines. Drawn at about 8 samples per time unit
    # (smooth at panel size), opaque, in the pattern colour mixed half with white and without
    # antialiasing, each pixel is either background or pattern: the PNG shrinks tenfold
    # (under 200 kB for nine panels at 150 dpi instead of 1.3 MB).
    step = max(1, int(len(traj.t) / (8 * (traj.t[-1] - traj.t[0]) + 1)))
    pattern_color = 1 - 0.5 * (1 - np.array(mpl.colors.to_rgb(COLORS["pattern"])))
    # Tangency points: diamonds with a dark edge, a shape and an outline that set them
    # apart from the orange ellipse they sit on; the bob is drawn on top of everything.
    tangency_style = dict(
        marker="D", ls="", ms=6.5, color=COLORS["tangency"], mec=PALETTE["black"], mew=0.7
    )
    bob_style = dict(marker="o", ls="", ms=5.5, color=COLORS["bob"], mec="white", mew=1.0)
    for k, (ax, snap) in enumerate(zip(axes, snapshots, strict=False)):
        ax.plot(
            traj.x[::step],
            traj.y[::step],
            color=pattern_color,
            lw=0.5,
            antialiased=False,
            zorder=1,
        )
        if envelope is not None:
            ax.plot(
                envelope[0],
                envelope[1],
                ".",
                color=COLORS["envelope"],
                ms=1.8,
                antialiased=False,
                zorder=2,
            )
        ex, ey = snap.ellipse
        ax.plot(ex, ey, color=COLORS["ellipse"], lw=1.8, zorder=3)
        # sense of rotation: an arrow along the ellipse, from the bob onwards
        j = max(2, len(ex) // 10)
        if snap.rotation != 0:
            ax.annotate(
                "",
                xy=(ex[j], ey[j]),
                xytext=(ex[0], ey[0]),
                arrowprops=dict(
                    arrowstyle="-|>", color=PALETTE["black"], lw=1.6, mutation_scale=16
                ),
                zorder=7,
            )
        tx, ty = snap.tangency
        ax.plot(tx, ty, zorder=6, **tangency_style)
        for p, q in zip(snap.tangency.T, snap.drift.T, strict=True):
            d = q - p
            if np.hypot(*d) > 1e-3 * lim:
                d = d / np.hypot(*d) * 0.22 * lim
                ax.annotate(
                    "",
                    xy=(p[0] + d[0], p[1] + d[1]),
                    xytext=(p[0], p[1]),
                    arrowprops=dict(
                        arrowstyle="-|>", color=COLORS["tangency"], lw=1.6, mutation_scale=14
                    ),
                    zorder=6,
                )
        ax.plot(*snap.position, zorder=8, **bob_style)
        sense = {1: "counter-clockwise", -1: "clockwise", 0: "planar"}[snap.rotation]
        when = f"t={snap.t:.0f}" if period is None else rf"t={snap.t / period:.2f}\,T"
        ax.set_title(f"({chr(97 + k)}) ${when}$, {sense}", fontsize=8.5)
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        tidy(ax)
    for ax in axes[n:]:
        ax.set_visible(False)
    for ax in axes[:n][-ncols:]:
        ax.set_xlabel(LABELS["x"])
    for ax in axes[:n:ncols]:
        ax.set_ylabel(LABELS["y"])
    # one legend for the whole figure
    handles = [
        mpl.lines.Line2D([], [], color=pattern_color, lw=2.0, label="pattern over the record"),
        mpl.lines.Line2D([], [], color=COLORS["ellipse"], lw=2.0, label="short-term ellipse"),
        mpl.lines.Line2D([], [], label="bob", **bob_style),
        mpl.lines.Line2D([], [], label="points of tangency", **tangency_style),
    ]
    if envelope is not None:
        handles.insert(
            1,
            mpl.lines.Line2D(
                [], [], marker=".", ms=6, ls="", color=COLORS["envelope"], label="envelope"
            ),
        )
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=8.5)
    return fig, axes[:n]


# -------------------------------------------------------------------- energy
@styled
def energy(
    trajs: Trajectory | Sequence[Trajectory],
    *,
    ax=None,
    labels=None,
    signed: bool = False,
    unit: float | None = None,
    unit_label: str | None = None,
):
    """Relative energy error against time.

    By default ``|E(t) − E(0)| / E(0)`` on a logarithmic axis, with machine epsilon
    marked. With ``signed=True`` the signed error ``(E(t) − E(0)) / E(0)`` on a linear
    axis, optionally in multiples of ``unit`` (e.g. machine epsilon): the way to see
    whether an error is a drift, an oscillation or a random walk of round-off, which a
    logarithmic axis of its absolute value hides (every zero crossing there is a spike
    and a walk away from zero looks like a step).

    Parameters
    ----------
    trajs : Trajectory or sequence of Trajectory
    ax : Axes, optional
    labels : sequence of str, optional
    signed : bool
        Plot the signed error on a linear axis (keyword-only).
    unit : float, optional
        With ``signed``, divide the error by this (keyword-only).
    unit_label : str, optional
        How the y label names ``unit``, e.g. ``r"$\varepsilon$"`` (keyword-only).

    Returns
    -------
    fig, ax
    """
    fig, ax = axes_or_new(ax, figsize=(5.6, 2.8))
    if isinstance(trajs, Trajectory):
        trajs = [trajs]
    if labels is None:
        labels = [f"{tr.model} model, {tr.backend} (tol {tr.tol:.1e})" for tr in trajs]
    if unit is not None and not (signed and unit > 0):
        raise ValueError(f"unit must be a positive number and needs signed=True; got {unit!r}")
    eps = np.finfo(float).eps
    # numerics are black (one meaning per colour); further runs grey, then light blue
    shades = [COLORS["numerics"], "0.6", PALETTE["sky"], "0.35"]
    for k, (tr, lab) in enumerate(zip(trajs, labels, strict=True)):
        e = tr.energy()
        rel = (e - e[0]) / abs(e[0])
        colour = shades[k % len(shades)]
        if signed:
            ax.plot(tr.t, rel / (unit or 1.0), lw=0.7, color=colour, label=lab)
        else:
            ax.semilogy(tr.t, np.maximum(np.abs(rel), eps / 10), lw=0.7, color=colour, label=lab)
    ax.set_xlabel(LABELS["t"])
    if signed:
        ax.axhline(0.0, color=PALETTE["black"], ls=":", lw=0.8)
        per = "" if unit is None else f" (units of {unit_label or f'{unit:.3g}'})"
        ax.set_ylabel(r"$(E(t)-E(0))\,/\,E(0)$" + per)
    else:
        ax.axhline(eps, color=PALETTE["black"], ls=":", lw=0.8, label="machine epsilon")
        ax.set_ylabel(r"$|E(t)-E(0)|\,/\,E(0)$")
        ax.set_ylim(eps / 10, None)
    legend_below(ax)
    tidy(ax)
    return fig, ax


@styled
def deviation(
    reference: Trajectory,
    other: Trajectory,
    *,
    ax=None,
    label: str | None = None,
    decades: float = 4.0,
):
    """Distance ``|r_other(t) − r_reference(t)|`` between two trajectories.

    Both must be sampled on the same grid. The logarithmic axis shows ``decades``
    decades below the largest distance: the two runs start at the same point, so the
    distance starts at zero, and an axis down to round-off would spend most of its
    height on the first instants.

    Returns
    -------
    fig, ax
    """
    if len(reference.t) != len(other.t) or not np.allclose(reference.t, other.t):
        raise ValueError("reference and other must be sampled on the same time grid")
    if not decades > 0:
        raise ValueError(f"decades must be a positive number; got {decades!r}")
    fig, ax = axes_or_new(ax, figsize=(5.6, 2.8))
    d = np.hypot(other.x - reference.x, other.y - reference.y)
    r0 = math.hypot(reference.x0, reference.y0)
    rel = np.maximum(d / r0, 1e-16)
    ax.semilogy(
        reference.t,
        rel,
        color=COLORS["numerics"],
        lw=0.5,
        label=label or f"{other.model} − {reference.model}",
        rasterized=True,
    )
    ax.set_ylim(rel.max() * 10.0**-decades, rel.max() * 2)
    ax.set_xlabel(LABELS["t"])
    ax.set_ylabel(r"$|\mathbf{r}_2-\mathbf{r}_1|\,/\,r_0$")
    ax.set_title(release_label(reference), loc="left", fontsize=9)
    legend_below(ax)
    tidy(ax)
    return fig, ax
