"""Spectra: the amplitude spectrum with the paper's lines, and the comparison of Fig. 4.

The lines drawn are those of a measured :class:`~pendulum.records.Modulation` and of
the theories' records the caller passes; the amplitude spectrum itself is the FFT
display of :func:`pendulum.spectrum` (:mod:`pendulum.spectral`, a layer below).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from ..labels import FIELD_TEX, PALETTE, source_label
from ..records import Modulation, Trajectory
from .motion import path
from .style import COLORS, LABELS, axes_or_new, legend_below, release_label, styled, tidy

__all__ = ["spectrum", "comparison"]

# TeX of the four spectral lines, in the order they are drawn.
_SYMBOL = {k: FIELD_TEX[k] for k in ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side")}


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
    *,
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
    from ..spectral import spectrum as fft_spectrum  # the FFT display, one layer below

    fig, ax = axes_or_new(ax, figsize=(5.6, 3.4))
    styles = {"x": "-", "y": "--"}
    for comp in components:
        sp = fft_spectrum(traj, component=comp, pad=pad)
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
        name = source_label(th.source)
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
    ax.set_title(
        release_label(traj) + f", record $0\\leq t\\leq{traj.t_max:.5g}$", loc="left", fontsize=9
    )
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
    *,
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
    theory_name = source_label(source)
    path(
        numerical,
        ax=axes[0],
        t_range=t_range,
        label=f"numerics, $0\\leq t\\leq{numerical.t_max:.0f}$",
        title="numerical",
        lw=0.15,
    )
    path(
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
    fig.suptitle(release_label(numerical), fontsize=10)
    axes[2].set_title(
        f"spectrum of the numerical solution, $0\\leq t\\leq{long.t_max:.0f}$",
        loc="left",
        fontsize=9,
    )
    return fig, np.asarray(axes, dtype=object)
