"""Figures of the course: one function per figure kind, one shared style.

Every function takes results (a :class:`~pendulum.records.Trajectory`, a
:class:`~pendulum.records.Modulation`, a :class:`~pendulum.studies.SweepTable`,
snapshots from :func:`pendulum.studies.evolution_snapshots`), draws them,
and returns ``(fig, ax)`` or ``(fig, axes)``. Pass ``ax=`` (or ``axes=``) to
draw into an existing figure. Nothing here calls ``plt.show()`` and nothing
here computes physics; the FFT of :func:`pendulum.spectrum` is the only
number-crunching, and it lives in :mod:`pendulum.spectral`.

Style
-----
:data:`PALETTE` is the Okabe–Ito colour-blind-safe palette and
:data:`COLORS` assigns it to roles (``x`` and ``y``, numerics and each
theory). :data:`STYLE` holds the shared rcParams; :func:`style` applies
them as a context manager, and every function here draws inside it. Axes
carry symbols and units: lengths in the string length ``l``, time in
``1/ω_y``, angular frequencies in ``ω_y``.

Figure kinds
------------
:func:`figure`           an empty styled figure with a grid of axes
:func:`apparatus`        a schematic of the apparatus (``fig:coordinates``)
:func:`time_series`      ``x(t)`` and ``y(t)`` (``fig:x_t``, ``fig:y_t``)
:func:`trajectory`       the path in the horizontal plane (``fig:xy``,
                         ``fig:example``, ``fig:lissajous``)
:func:`spectrum`         amplitude spectra with labelled lines
                         (``fig:frequency spectrum``, ``fig:comparison c, f``)
:func:`comparison`       numerical and analytical path and spectrum
                         (one row of ``fig:comparison``)
:func:`evolution`        nine panels of the short-term ellipse over ``2T``
                         (``fig:evolution``)
:func:`energy`           relative energy error against time
:func:`deviation`        distance between two trajectories against time
:func:`sweep`            one quantity of a sweep, numerics and theories
:func:`sweep_panels`     ζ_x, σ_x, σ_x′, Δσ of a sweep (``fig:zetax_kappa``...)
:func:`curves`           markers against reference curves, any quantities
:func:`animation`        the bob and its trace (``FuncAnimation``);
                         :func:`animation_html` gives the embeddable HTML
:func:`typeset`          SymPy results as aligned display math, time
                         derivatives as dots (:func:`dot_notation`)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from ..labels import (
    AXIS_LABELS,
    FIELD_TEX,
    PALETTE,
    SOURCE_COLORS,
    SOURCE_LABELS,
)
from ..records import Modulation, Trajectory
from .style import (
    COLORS,
    STYLE,
    axes_or_new,
    figure,
    legend_above,
    legend_below,
    style,
    styled,
    tidy,
)

__all__ = [
    "PALETTE",
    "COLORS",
    "STYLE",
    "LABELS",
    "style",
    "figure",
    "apparatus",
    "time_series",
    "trajectory",
    "spectrum",
    "comparison",
    "evolution",
    "energy",
    "deviation",
    "sweep",
    "sweep_panels",
    "curves",
    "animation",
    "animation_html",
    "dot_notation",
    "typeset",
]

#: Axis labels (symbol and unit) of the paper's quantities (:data:`pendulum.labels.AXIS_LABELS`).
LABELS = AXIS_LABELS

# TeX of the four spectral lines, in the order they are drawn.
_SYMBOL = {k: FIELD_TEX[k] for k in ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side")}
_SOURCE_LABEL = SOURCE_LABELS

_MARKERS = {"multiscale": "-", "slowflow": "--", "experiment": ":"}


def _label(traj: Trajectory) -> str:
    # Three significant digits: a fitted κ or a measured amplitude has no more.
    return rf"$\kappa={traj.kappa:.3g}$, $x_0={traj.x0:.3g}$, $y_0={traj.y0:.3g}$"


# ----------------------------------------------------------------- apparatus
@styled
def apparatus(axes=None, x: float = 0.35, y: float = 0.5, X: float = 0.3):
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
    axes[0].set_title(_label(traj), loc="left", fontsize=9)
    return fig, axes


# ---------------------------------------------------------------- trajectory
@styled
def trajectory(
    traj: Trajectory,
    ax=None,
    t_range: tuple[float, float] | None = None,
    color: str | None = None,
    label: str | None = None,
    title: str | None = None,
    lw: float = 0.5,
    mark_release: bool = True,
    *,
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
    ax.set_title(title if title is not None else _label(traj), fontsize=9)
    leg = legend_below(ax)
    leg.legend_handles[0].set_linewidth(1.5)  # a thin path would vanish in the legend
    tidy(ax)
    return fig, ax


# ------------------------------------------------------------------ spectrum
def _theories(theory) -> list[Modulation]:
    if theory is None:
        return []
    if isinstance(theory, Modulation):
        return [theory]
    return list(theory)


@styled
def spectrum(
    traj: Trajectory,
    ax=None,
    modulation: Modulation | None = None,
    theory: Modulation | Iterable[Modulation] | None = None,
    components: Sequence[str] = ("x", "y"),
    window: float | str | None = "auto",
    pad: int = 4,
    floor: float = 1e-7,
):
    """Amplitude spectra of ``x`` and ``y`` with the paper's lines labelled.

    Parameters
    ----------
    traj : Trajectory
    ax : Axes, optional
    modulation : Modulation, optional
        A measured record (:func:`pendulum.modulation`); its σ_x, σ_x′, σ_y,
        σ_y′ are labelled on the curves.
    theory : Modulation or sequence of Modulation, optional
        Predictions. Each predicted line is a stem at its frequency, as high as
        its predicted amplitude where the theory gives one (the paper's formulas:
        ``a``, ``|ζ_x| a``, ``b``, ``|ζ_y| b``, from ``meta``), so a wrong
        modulation depth shows as a stem above or below the measured peak; a
        line without a predicted amplitude is a short tick above the axis.
    components : sequence of {"x", "y"}
    window : float or "auto", optional
        Half-width of the frequency window centred between σ_x and σ_y (of
        ``modulation``, else of the first theory); ``"auto"`` is
        ``7 |Δσ|`` within ``[0.02, 0.1]`` (about three lines either side);
        ``None`` shows ``0 <= ω <= 3.5`` (with the harmonics near 3).
    pad : int
        Zero padding of the FFT (see :func:`pendulum.spectrum`).
    floor : float
        Lower limit of the logarithmic amplitude axis.

    Returns
    -------
    fig, ax
    """
    from ..spectral import spectrum as _fft

    fig, ax = axes_or_new(ax, figsize=(5.6, 3.4))
    styles = {"x": "-", "y": "--"}
    for comp in components:
        sp = _fft(traj, component=comp, pad=pad)
        ax.semilogy(
            sp.omega,
            np.maximum(sp.amplitude, floor * 1e-2),
            styles.get(comp, "-"),
            color=COLORS.get(comp),
            lw=1.0,
            label=f"spectrum of ${comp}$",
        )
    if modulation is not None:
        _label_lines(ax, modulation, components)
    for th in _theories(theory):
        colour = COLORS.get(th.source, PALETTE["purple"])
        name = _SOURCE_LABEL.get(th.source, th.source)
        amps = _predicted_amplitudes(th)
        stems = [(getattr(th, f), amps[f]) for f in _SYMBOL if getattr(th, f) is not None]
        tall = [(f, h) for f, h in stems if h is not None and h > floor]
        ticks = [f for f, h in stems if h is None or h <= floor]
        if tall:
            fs, hs = zip(*tall, strict=True)
            ax.vlines(fs, floor, hs, color=colour, lw=1.6, zorder=3)
            ax.plot(
                fs,
                hs,
                "D",
                color=colour,
                mfc="white",
                mew=1.4,
                ms=5,
                zorder=4,
                label=f"lines predicted by the {name} (stem height: predicted amplitude)",
            )
        for k, f in enumerate(ticks):
            ax.axvline(
                f,
                ymax=0.08,
                color=colour,
                lw=2.0,
                label=f"lines predicted by the {name}" if k == 0 and not tall else None,
            )
    if window is not None:
        ref = modulation or (_theories(theory) or [None])[0]
        if ref is not None and ref.sigma_x is not None and ref.sigma_y is not None:
            c = 0.5 * (ref.sigma_x + ref.sigma_y)
            if window == "auto":
                window = min(max(7 * abs(ref.delta_sigma or 0.0), 0.02), 0.1)
            ax.set_xlim(c - window, c + window)
    else:
        ax.set_xlim(0, 3.5)
    top = max(np.max(line.get_ydata()) for line in ax.get_lines() if len(line.get_ydata()) > 2)
    ax.set_ylim(floor, 30 * top)
    ax.set_xlabel(LABELS["omega"])
    ax.set_ylabel(LABELS["amplitude"])
    ax.set_title(_label(traj) + f", record $0\\leq t\\leq{traj.t_max:.5g}$", loc="left", fontsize=9)
    legend_below(ax, ncols=3)
    tidy(ax)
    return fig, ax


def _predicted_amplitudes(th: Modulation) -> dict[str, float | None]:
    """Predicted amplitudes of the four lines, where the record's theory gives them.

    The paper's solution (Eq. (39)) is ``x = a cos σ_x t + ζ_x a cos σ_x′ t`` and
    likewise for ``y`` with ``b`` and ``ζ_y``; its record keeps ``a`` and ``b`` in
    ``meta``. Other records give None (no amplitude known).
    """
    a, b = th.meta.get("a"), th.meta.get("b")
    out: dict[str, float | None] = dict.fromkeys(_SYMBOL)
    if a is not None:
        out["sigma_x"] = abs(a)
        if th.zeta_x is not None:
            out["sigma_x_side"] = abs(th.zeta_x * a)
    if b is not None:
        out["sigma_y"] = abs(b)
        if th.zeta_y is not None:
            out["sigma_y_side"] = abs(th.zeta_y * b)
    return out


def _label_lines(ax, mod: Modulation, components):
    """Name the measured lines on the curves: σ_x, σ_x′ (x) and σ_y, σ_y′ (y)."""
    lines = mod.meta.get("lines_x"), mod.meta.get("lines_y")
    for comp, pk in zip(("x", "y"), lines, strict=True):
        if comp not in components or pk is None:
            continue
        for fld in (f"sigma_{comp}", f"sigma_{comp}_side"):
            f = getattr(mod, fld)
            if f is None:
                continue
            amp = pk.amplitude[pk.nearest(f)]
            ax.annotate(
                rf"${_SYMBOL[fld]}$",
                xy=(f, amp),
                xytext=(0, 9),
                textcoords="offset points",
                ha="center",
                va="bottom",
                fontsize=9,
                color=COLORS[comp],
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8),
            )


# ---------------------------------------------------------------- comparison
@styled
def comparison(
    numerical: Trajectory,
    analytical: Trajectory,
    measured: Modulation,
    predicted: Modulation | None = None,
    axes=None,
    t_range: tuple[float, float] | None = None,
    spectrum_of: Trajectory | None = None,
):
    """One row of the paper's Fig. 4 (``fig:comparison``): two paths and a spectrum.

    The two path panels share their limits, so a wider or narrower analytic
    pattern shows as one. Give each path over its own span (e.g. two of its own
    modulation periods): a path cut at another span draws part of its pattern
    twice, and that shows as a pale band.

    Parameters
    ----------
    numerical, analytical : Trajectory
        The integrated motion and the analytical solution sampled on a grid
        (e.g. :func:`pendulum.studies.analytical_path`).
    measured : Modulation
        :func:`pendulum.modulation` of ``numerical`` (labels the spectrum).
    predicted : Modulation, optional
        The theory's record (stems at its lines, as high as its predicted
        amplitudes; see :func:`spectrum`).
    axes : three Axes, optional
    t_range : (float, float), optional
        Time window of the two paths.
    spectrum_of : Trajectory, optional
        A longer record of the same release for the spectrum (finer lines);
        default ``numerical``.

    Returns
    -------
    fig, axes
    """
    if axes is None:
        fig = plt.figure(figsize=(7.6, 7.8))
        gs = fig.add_gridspec(2, 2, height_ratios=[1.15, 1])
        axes = [fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1]), fig.add_subplot(gs[1, :])]
    fig = axes[0].figure
    source = getattr(predicted, "source", "multiscale")
    theory_name = _SOURCE_LABEL.get(source, source)
    trajectory(
        numerical,
        ax=axes[0],
        t_range=t_range,
        label=f"numerics, $0\\leq t\\leq{numerical.t_max:.0f}$",
        title="numerical",
        lw=0.15,
    )
    trajectory(
        analytical,
        ax=axes[1],
        t_range=t_range,
        color=COLORS.get(source, COLORS["multiscale"]),
        label=f"{theory_name}, $0\\leq t\\leq{analytical.t_max:.0f}$",
        title="analytical",
        lw=0.15,
    )
    lim = max(max(abs(v) for v in ax.get_xlim() + ax.get_ylim()) for ax in axes[:2])
    for ax in axes[:2]:
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_locator(mpl.ticker.MaxNLocator(5, symmetric=True))
        # The release point in black and white: vermillion means the paper's formulas.
        leg = ax.get_legend()
        for h in ax.get_lines():
            if str(h.get_label()).startswith("release"):
                h.set_color(COLORS["numerics"])
                h.set_markerfacecolor("white")
                h.set_markeredgewidth(1.5)
        if leg:
            for h, text in zip(leg.legend_handles, leg.texts, strict=False):
                if text.get_text().startswith("release"):
                    h.set_color(COLORS["numerics"])
                    h.set_markerfacecolor("white")
                    h.set_markeredgewidth(1.5)
    long = numerical if spectrum_of is None else spectrum_of
    spectrum(long, ax=axes[2], modulation=measured, theory=predicted)
    fig.suptitle(_label(numerical), fontsize=10)
    axes[2].set_title(
        f"spectrum of the numerical solution, $0\\leq t\\leq{long.t_max:.0f}$",
        loc="left",
        fontsize=9,
    )
    return fig, np.asarray(axes, dtype=object)


# ----------------------------------------------------------------- evolution
@styled
def evolution(
    traj: Trajectory,
    snapshots,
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
    ax=None,
    labels=None,
    *,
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
    ax=None,
    label: str | None = None,
    *,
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
    ax.set_title(_label(reference), loc="left", fontsize=9)
    legend_below(ax)
    tidy(ax)
    return fig, ax


# -------------------------------------------------------------------- sweeps
@styled
def sweep(
    table,
    quantity: str,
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
            label=_SOURCE_LABEL.get(src, src),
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


# ------------------------------------------------------------------ typeset
def _index_of(var) -> str | None:
    """``"1"`` for the slow time ``T_1`` (a Symbol named ``T_1``), else None."""
    name = getattr(var, "name", "")
    return name[2:] if name.startswith("T_") and name[2:].isdigit() else None


def _operator_symbol(name: str):
    """A symbol printed as ``name`` but bracketed when raised to a power.

    ``(D_0 x_1)^2`` must not read as ``D_0 (x_1^2)``.
    """
    import sympy as sp
    from sympy.printing.precedence import PRECEDENCE

    cls = _OPERATOR_CLASS.get("cls")
    if cls is None:

        class OperatorSymbol(sp.Symbol):
            precedence = PRECEDENCE["Mul"]

        cls = _OPERATOR_CLASS["cls"] = OperatorSymbol
    return cls(name)


_OPERATOR_CLASS: dict = {}


def dot_notation(expr):
    r"""Compact notation for derivatives of unknown functions, for display.

    ``q(t)`` and its time derivatives become ``q``, ``\dot q``, ``\ddot q``.
    Functions of the slow times ``T_0, T_1, ...`` of the multiple-scales
    method become plain letters, and their partial derivatives the paper's
    operators: ``∂²x₁/∂T₀²`` is ``D_0^2 x_1`` and ``∂²x₁/∂T₁∂T₀`` is
    ``D_1 D_0 x_1``. Works on expressions, equations, matrices, dicts and
    lists of them.
    """
    import sympy as sp

    if isinstance(expr, dict):
        return {k: dot_notation(v) for k, v in expr.items()}
    if isinstance(expr, (list, tuple)):
        return type(expr)(dot_notation(v) for v in expr)
    if not isinstance(expr, sp.Basic):
        return expr
    rule = {}
    for d in expr.atoms(sp.Derivative):
        f = d.expr
        if not isinstance(f, sp.core.function.AppliedUndef):
            continue
        name = sp.latex(sp.Symbol(f.func.__name__))
        n = d.derivative_count
        if len(f.args) == 1 and set(d.variables) == {f.args[0]} and _index_of(f.args[0]) is None:
            accent = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}.get(n)
            rule[d] = sp.Symbol(accent + "{" + name + "}" if accent else f"{name}^{{({n})}}")
        elif all(_index_of(v) is not None for v, _ in d.variable_count):
            ops = []
            for v, c in sorted(d.variable_count, key=lambda vc: -int(_index_of(vc[0]))):
                op = r"\mathrm{D}_{" + _index_of(v) + "}"
                ops.append(op if c == 1 else f"{op}^{{{c}}}")
            rule[d] = _operator_symbol(" ".join(ops) + " " + name)
    out = expr.xreplace(rule)
    funcs = {
        f: sp.Symbol(f.func.__name__)
        for f in out.atoms(sp.core.function.AppliedUndef)
        if all(isinstance(v, sp.Symbol) for v in f.args)
        and (len(f.args) == 1 or all(_index_of(v) is not None for v in f.args))
    }
    return out.xreplace(funcs)


class _Pair:
    """An unevaluated ``lhs = rhs`` (``sympy.Eq`` of a matrix evaluates to a bool)."""

    def __init__(self, lhs, rhs):
        self.lhs, self.rhs = lhs, rhs


#: A wrapped line is also broken before a term that would take it past this many
#: characters of LaTeX source (a rough measure of its printed width). It is the phone's
#: measure, :data:`PHONE_CHARS`, since every display must fit a 390 px screen.
LINE_CHARS = 100

#: Without ``wrap``, a sum whose LaTeX is longer than this many characters (about the width
#: of a 390 px phone's column, where the book's stylesheet shows display math at the size
#: of the text) is broken before the term that would take a line past it.
PHONE_CHARS = 100


def _latex_lines(expr, wrap):
    import sympy as sp

    if not isinstance(expr, sp.Add) or (wrap is None and len(sp.latex(expr)) <= PHONE_CHARS):
        return [sp.latex(expr)]
    limit = LINE_CHARS if wrap is not None else PHONE_CHARS
    wrap = wrap if wrap is not None else len(expr.args)
    terms = expr.as_ordered_terms()
    lines, cur, count = [], "", 0
    for k, term in enumerate(terms):
        tex = sp.latex(term)
        if k > 0:
            tex = tex if tex.startswith("-") else "+ " + tex
        if count and (count >= wrap or len(cur) + len(tex) > limit):
            lines.append(cur)
            cur, count = "", 0
        cur += " " + tex
        count += 1
    lines.append(cur)
    return lines


def typeset(items, names=None, wrap: int | None = None, dots: bool = True, hanging: bool = False):
    """Typeset SymPy results as one aligned block of display math.

    Parameters
    ----------
    items : sympy expression, Eq, (lhs, rhs) pair, or a dict / list of them
        A bare expression ``e`` is shown as ``e = 0``; an ``Eq`` or a pair
        ``(lhs, rhs)`` as ``lhs = rhs`` (aligned at the ``=``, the right
        side wrapped; use a pair for matrices, which ``Eq`` would compare).
        Dict keys label the lines: plain text, or LaTeX between ``$`` signs.
    names : sequence of str, optional
        Labels for a list (LaTeX allowed).
    wrap : int, optional
        Break a long sum after this many terms per line. By default a sum whose LaTeX
        is longer than :data:`PHONE_CHARS` is broken before the term that would take a
        line past it, so that it fits a phone's screen.
    dots : bool
        Use dot notation for time derivatives (:func:`dot_notation`).
    hanging : bool
        Put the right side of each equation on the lines below its left
        side, indented, instead of aligning at the ``=`` (for equations too
        wide for the page even when wrapped).

    Returns
    -------
    IPython.display.Math
        Renders with MathJax in the book and in Jupyter.
    """
    import sympy as sp
    from IPython.display import Math

    if isinstance(items, dict):
        names, items = list(items.keys()), list(items.values())
    elif not isinstance(items, list):
        items = [items]
    if dots:
        items = [
            tuple(dot_notation(list(v))) if isinstance(v, tuple) else dot_notation(v) for v in items
        ]
    rows = []
    for k, item in enumerate(items):
        label = ""
        if names is not None:
            nm = str(names[k])
            label = (nm.replace("$", "") if "$" in nm else rf"\text{{{nm}:}}") + r"\quad "
        if isinstance(item, tuple) and len(item) == 2:  # (lhs, rhs), e.g. a matrix
            item = _Pair(*item)
        if isinstance(item, (sp.Equality, _Pair)) and hanging:  # lhs = / rhs lines below
            lines = _latex_lines(item.rhs, wrap)
            rows.append(f"& {label}{sp.latex(item.lhs)} =")
            rows.extend(f"& \\qquad {ln}" for ln in lines)
            continue
        if isinstance(item, (sp.Equality, _Pair)):  # lhs = (wrapped) rhs, aligned at "="
            lines = _latex_lines(item.rhs, wrap)
            rows.append(f"{label}{sp.latex(item.lhs)} &= {lines[0]}")
        else:  # (wrapped) expression = 0
            lines = _latex_lines(item, wrap)
            lines[-1] += " = 0"
            rows.append(f"{label}& {lines[0]}")
        rows.extend(f"& \\qquad {ln}" for ln in lines[1:])
    return Math(r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}")


# ------------------------------------------------------------ phase portrait
@styled
def phase_portrait(
    kappas: Sequence[float] = (0.01, 0.001, 0.0),
    x0: float = 0.1,
    y0: float = 0.2,
    *,
    model: str = "reduced",
    levels: int = 14,
    figsize=None,
):
    """The slow flow's phase portrait, one panel per ``κ``, at the release ``(x0, y0)``.

    Each panel shows, in ``ψ = 2 (arg B − arg A)`` and ``P = |A|²/N``
    (:mod:`pendulum.theory.slowflow.portrait`): level curves of the reduced
    Hamiltonian (grey), the separatrix (black, dashed), the release orbit (the
    slow flow's colour) and the release point. At ``κ = 0`` the release is a
    fixed point and the line ``ψ = 0`` is drawn as the line of fixed points.

    Parameters
    ----------
    kappas : sequence of float
        One panel each (1 to 4 panels).
    x0, y0 : float
        The release from rest.
    model : {"reduced", "sphere"}
    levels : int
        Number of grey level curves.
    figsize : tuple, optional

    Returns
    -------
    fig, axes
    """
    from ..theory.slowflow import portrait as sp_

    kappas = list(kappas)
    if not 1 <= len(kappas) <= 4:
        raise ValueError(f"kappas has {len(kappas)} values; give 1 to 4 (one panel each)")
    portraits = [sp_.portrait(k, x0, y0, model=model) for k in kappas]
    n = len(kappas)
    if figsize is None:
        figsize = (min(3.0 * n + 0.4, 9.5), 3.3)
    fig, axes = plt.subplots(1, n, figsize=figsize, sharey=True, squeeze=False)
    axes = axes[0]
    color = SOURCE_COLORS["slowflow" if model == "reduced" else "slowflow-sphere"]
    for ax, por in zip(axes, portraits, strict=True):
        lo, hi = float(np.min(por.h)), float(np.max(por.h))
        ax.contour(
            por.psi,
            por.P,
            por.h,
            levels=np.linspace(lo, hi, levels + 2)[1:-1],
            colors="0.65",
            negative_linestyles="solid",
            linewidths=0.6,
        )
        if por.separatrix_psi.size:
            for sign in (1, -1):  # the branches psi > 0 and psi < 0
                ax.plot(
                    sign * por.separatrix_psi,
                    por.separatrix_P,
                    "--",
                    color="black",
                    lw=1.1,
                    label="separatrix" if sign == 1 else None,
                )
        if por.fixed:
            ax.plot([0, 0], [0, 1], "-", color="black", lw=2.2, alpha=0.35, label="fixed points")
        else:
            ax.plot(por.release_psi, por.release_P, "-", color=color, lw=2.0, label="release orbit")
        ax.plot(
            [0.0],
            [por.release_P[por.release_psi.size // 2]],
            "o",
            color=color,
            ms=6,
            mec="black",
            mew=0.6,
            label="release",
            zorder=4,
        )
        ax.set_xlim(-math.pi, math.pi)
        ax.set_ylim(0, 1)
        ax.set_xticks([-math.pi, 0, math.pi], [r"$-\pi$", "0", r"$\pi$"])
        ax.set_xlabel(r"$\psi = 2(\arg B - \arg A)$")
        ax.set_title(rf"$\kappa = {por.kappa:g}$, $\mu = {por.mu:.3g}$", fontsize=9)
        tidy(ax)
    axes[0].set_ylabel(r"$P = |A|^2 / N$")
    handles = {}
    for ax in axes:
        for hd, lb in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(lb, hd)
    fig.legend(
        list(handles.values()),
        list(handles),
        loc="outside lower center",
        ncols=len(handles),
        fontsize=7.5,
    )
    return fig, axes


# ----------------------------------------------------------------- animation
def animation(
    traj: Trajectory,
    n_frames: int = 64,
    trail: float = 2 * math.pi,
    figsize=(3.7, 4.1),
    dpi: int = 80,
    interval: int = 80,
):
    """The bob moving, with its recent trace and the pattern built so far.

    The frames are spread evenly over the whole record, so that each frame
    jumps many oscillations and the animation shows the *slow* evolution:
    the bright trace is the last ``trail`` time units (one oscillation by
    default, the short-term ellipse), the faint one everything before.

    Parameters
    ----------
    traj : Trajectory
    n_frames : int
    trail : float
        Length of the bright trace, in units of ``1/ω_y``.
    figsize, dpi :
        Size of each frame; keep small for embedding.
    interval : int
        Milliseconds between frames.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is ``anim._fig``; it is closed so that it is not shown
        twice in a notebook.
    """
    from matplotlib.animation import FuncAnimation

    if isinstance(n_frames, bool) or not isinstance(n_frames, int) or n_frames < 2:
        raise ValueError(f"n_frames must be an integer >= 2; got {n_frames!r}")
    big = {"font.size": 11, "axes.labelsize": 11, "xtick.labelsize": 10, "ytick.labelsize": 10}
    with style(), mpl.rc_context(big):
        fig, ax = plt.subplots(figsize=figsize, dpi=dpi)
        ax.locator_params(nbins=5)
        lim = 1.1 * max(np.max(np.abs(traj.x)), np.max(np.abs(traj.y)))
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel(LABELS["x"])
        ax.set_ylabel(LABELS["y"])
        tidy(ax)
        # the faint pattern opaque, light and without antialiasing: each pixel is background
        # or pattern, which keeps the frames small (see evolution)
        light = 1 - 0.55 * (1 - np.array(mpl.colors.to_rgb(COLORS["pattern"])))
        (past,) = ax.plot([], [], color=light, lw=0.5, antialiased=False, label="pattern")
        (recent,) = ax.plot([], [], color=COLORS["ellipse"], lw=1.8, label="last oscillation")
        (bob,) = ax.plot([], [], "o", color=COLORS["bob"], ms=6, label="bob")
        title = ax.set_title("", fontsize=11)
        leg = ax.legend(
            loc="upper center",
            bbox_to_anchor=(0.5, -0.17),
            ncols=3,
            fontsize=9,
            handlelength=1.2,
            columnspacing=0.8,
        )
        leg.legend_handles[0].set_linewidth(1.5)
        leg.legend_handles[0].set_alpha(1.0)
    n_trail = max(2, int(round(trail / traj.mean_dt)))
    stops = np.linspace(n_trail, len(traj.t) - 1, n_frames).astype(int)
    step = max(1, len(traj.t) // 3000)  # thin the faint pattern (smaller frames)

    def draw(k):
        i = stops[k]
        past.set_data(traj.x[:i:step], traj.y[:i:step])
        recent.set_data(traj.x[i - n_trail : i + 1], traj.y[i - n_trail : i + 1])
        bob.set_data([traj.x[i]], [traj.y[i]])
        title.set_text(f"t = {traj.t[i]:.0f}")
        return past, recent, bob, title

    anim = FuncAnimation(fig, draw, frames=n_frames, interval=interval, blit=False)
    plt.close(fig)
    return anim


def animation_html(
    traj: Trajectory,
    embed_limit_mb: float = 3.0,
    frame_format: str = "jpeg",
    *,
    quality: int = 60,
    alt: str | None = None,
    **kwargs,
) -> str:
    """:func:`animation` as self-contained HTML/JavaScript (matplotlib's ``HTMLWriter``).

    The frames are embedded as JPEG by default: the dense pattern makes PNG
    frames four times larger. At the default size and ``quality`` a frame
    takes about 12 kB (16 kB in the page, base64-encoded).

    Parameters
    ----------
    traj : Trajectory
    embed_limit_mb : float
        matplotlib's ``animation.embed_limit``; frames beyond it are dropped
        (with a warning), so keep the animation below it.
    frame_format : {"jpeg", "png"}
    quality : int
        JPEG quality, 1 to 95 (keyword-only); ignored for PNG.
    alt : str, optional
        Alt text of the animation's image, for screen readers (keyword-only); default a
        sentence saying what the frames show.
    **kwargs
        Passed to :func:`animation`.
    """
    import html
    import tempfile
    from pathlib import Path

    from matplotlib.animation import HTMLWriter

    if frame_format not in ("jpeg", "png"):
        raise ValueError(f"frame_format must be 'jpeg' or 'png'; got {frame_format!r}")
    if isinstance(quality, bool) or not isinstance(quality, int) or not 1 <= quality <= 95:
        raise ValueError(f"quality must be an integer from 1 to 95; got {quality!r}")
    anim = animation(traj, **kwargs)
    rc = {"animation.embed_limit": embed_limit_mb, "animation.frame_format": frame_format}
    savefig = {"pil_kwargs": {"quality": quality}} if frame_format == "jpeg" else {}
    with mpl.rc_context(rc), tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp, "animation.html")
        writer = HTMLWriter(fps=1000 / anim._interval, embed_frames=True, default_mode="loop")
        # The figure's own dpi: in a kernel the house style sets savefig.dpi to 150, which
        # would triple the pixels (and the page's weight) of every frame.
        anim.save(str(path), writer=writer, dpi=anim._fig.dpi, savefig_kwargs=savefig)
        text = path.read_text()
    if alt is None:
        alt = (
            f"Animation in {kwargs.get('n_frames', 64)} frames of the bob in the horizontal "
            "plane: the bob, its last oscillation and the pattern it has drawn so far"
        )
    # matplotlib's controls are 11 buttons of 36 px and a 374 px slider: on a phone they
    # overflow the page. Let them shrink with the screen, and the frame too.
    narrow = (
        "<style>.animation{max-width:100%}.animation img{max-width:100%;height:auto}"
        "input[type=range].anim-slider{width:min(374px,100%)}"
        ".anim-buttons button{width:min(36px,8vw)}</style>"
    )
    text = text.replace('<div class="animation">', narrow + '\n<div class="animation">', 1)
    return text.replace("<img id=", f'<img alt="{html.escape(alt)}" id=', 1)
