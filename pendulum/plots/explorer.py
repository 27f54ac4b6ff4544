"""The explorer's figure: trajectory, spectrum, x(t) and y(t), drawn from a computed result.

:class:`ExplorerFigure` lays out the four panels of :class:`pendulum.interactive.Explorer`
on a matplotlib ``Figure`` (no pyplot) and redraws them in place from an
:class:`~pendulum.interactive.explorer.ExplorerResult`: the record, its spectra, the
measured modulation and the theories' predictions, all computed by
:mod:`pendulum.interactive.explorer`. Nothing here simulates or evaluates a formula;
the envelopes and the density of the path are drawing aids.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from matplotlib.colors import LinearSegmentedColormap, PowerNorm, to_rgb
from matplotlib.ticker import FuncFormatter, MaxNLocator, NullLocator
from matplotlib.transforms import blended_transform_factory

from ..labels import COMPONENT_COLORS, SOURCE_COLORS, SOURCE_LABELS

__all__ = ["FONT", "ExplorerFigure"]

#: Font size of the interactive figures: legible on a projector.
FONT = 15
_FONT = FONT
# Colours and labels: pendulum.labels, the one table of the package.
_C_X, _C_Y = COMPONENT_COLORS["x"], COMPONENT_COLORS["y"]
_C_ENV, _C_MS, _C_SF = (SOURCE_COLORS[k] for k in ("numerics", "multiscale", "slowflow"))


#: The Explorer's time axes: in units of the predicted modulation period, or of a time unit
#: τ when none is predicted (κ = 0).
_TIME_LABEL = "t / T   (T: predicted modulation period, see title)"
_TIME_LABEL_UNMODULATED = "t / τ   (τ: a time unit, see title)"


def _lighten(colour: str, f: float) -> tuple[float, float, float]:
    """``colour`` mixed with white, a fraction ``f`` of white."""
    r, g, b = to_rgb(colour)
    return (r + (1 - r) * f, g + (1 - g) * f, b + (1 - b) * f)


_C_X_LIGHT = _lighten(_C_X, 0.65)
_DENSITY_CMAP = LinearSegmentedColormap.from_list(
    "pendulum_density", [_lighten(_C_X, 0.87), _lighten(_C_X, 0.4)]
)
_DENSITY_BINS = 150
_DENSITY_SAMPLES = 6000  # longer records are drawn as a density, shorter ones as a line

# Above this many samples (some 120 swings across ~450 pixels) x(t) is drawn as the
# band between its envelopes: the same picture, far cheaper to rasterise.
_BAND_SAMPLES = 3000
_LABEL = SOURCE_LABELS


def _envelope(t: np.ndarray, s: np.ndarray, dt: float, width: float = 2 * math.pi):
    """Upper and lower peak envelope: extremes over bins of ``width`` (a carrier period).

    A drawing aid (like a min/max decimation of the signal), not an analysis.
    """
    m = max(1, int(round(width / dt)))
    nb = len(s) // m
    if nb < 2:
        return t, s, s
    tb = t[: nb * m].reshape(nb, m).mean(axis=1)
    sb = s[: nb * m].reshape(nb, m)
    return tb, sb.max(axis=1), sb.min(axis=1)


def _density(x: np.ndarray, y: np.ndarray, ext: float) -> np.ndarray:
    """Time spent per pixel of the plane: a 2-D histogram of the (interpolated) path.

    The path is resampled so that consecutive points are at most about one bin
    apart; the histogram then shows the swings as continuous strokes.
    """
    step = float(np.max(np.hypot(np.diff(x), np.diff(y)))) if len(x) > 1 else 0.0
    k = int(min(max(math.ceil(step / (2 * ext / _DENSITY_BINS)), 1), 16))
    if k > 1:
        s = np.arange(len(x))
        f = np.linspace(0, len(x) - 1, (len(x) - 1) * k + 1)
        x, y = np.interp(f, s, x), np.interp(f, s, y)
    n = _DENSITY_BINS
    i = np.clip(((y + ext) * (n / (2 * ext))).astype(np.intp), 0, n - 1)
    j = np.clip(((x + ext) * (n / (2 * ext))).astype(np.intp), 0, n - 1)
    return np.bincount(i * n + j, minlength=n * n).reshape(n, n).astype(float)


def _nice_ceil(v: float) -> float:
    """The smallest of 1, 1.2, 1.4, ... 9, 10 (times a power of ten) that is >= v.

    Axis limits move in these steps, so that small changes keep the cached
    axes (ticks and labels) of the figure.
    """
    e = 10.0 ** math.floor(math.log10(v))
    for m in (1, 1.2, 1.4, 1.6, 1.8, 2, 2.5, 3, 3.5, 4, 4.5, 5, 6, 7, 8, 9, 10):
        if m * e >= v * (1 - 1e-12):
            return m * e
    return 10 * e  # pragma: no cover - unreachable


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _power_of_ten(v, pos=None) -> str:
    """Log-axis tick label ``10⁻³`` as plain text (mathtext is slow to draw)."""
    if v <= 0:
        return ""
    e = math.log10(v)
    if abs(e - round(e)) > 1e-6:
        return ""
    return "10" + str(int(round(e))).translate(_SUPERSCRIPT)


class ExplorerFigure:
    """The explorer's four panels on ``fig``, redrawn in place by :meth:`draw`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        An empty figure (e.g. :func:`pendulum.interactive.raster.new_figure`).

    Attributes
    ----------
    axes : dict of str to Axes
        ``xy``, ``spectrum``, ``x``, ``y``.
    lines : dict
        The artists :meth:`draw` updates.
    suptitle : matplotlib.text.Text
    panels : list of (Axes, bbox, key)
        Each panel's region of the figure (figure fractions) and a function whose
        value changes when its frame (limits, labels, legend) must be redrawn: what
        :class:`pendulum.interactive.raster.LayeredFigure` caches.
    dynamic : list of Artist
        The artists redrawn on every update.
    """

    def __init__(self, fig):
        self.figure = fig
        # Fixed layout (no layout engine: it would cost time on every draw). The square
        # trajectory panel leaves room for its legend on its right.
        ax_xy = fig.add_axes((0.075, 0.545, 0.26, 0.355))
        ax_sp = fig.add_axes((0.555, 0.545, 0.43, 0.355))
        ax_x = fig.add_axes((0.075, 0.075, 0.41, 0.35))
        ax_y = fig.add_axes((0.575, 0.075, 0.41, 0.35))
        self.axes = dict(xy=ax_xy, spectrum=ax_sp, x=ax_x, y=ax_y)
        for ax in self.axes.values():
            ax.tick_params(labelsize=_FONT - 2)
        ax_sp.grid(alpha=0.25)
        L: dict[str, Any] = {}
        # Trajectory in the plane.
        # The whole record as the density of the bob's positions (time spent per
        # pixel): cheap to draw at any length, and it shows the stationary pattern.
        L["xy"] = ax_xy.imshow(
            np.zeros((2, 2)),
            origin="lower",
            extent=(-1, 1, -1, 1),
            cmap=_DENSITY_CMAP,
            interpolation="nearest",
            aspect="auto",
            norm=PowerNorm(0.5, vmin=0, vmax=1),
        )
        (L["xy_line"],) = ax_xy.plot([], [], lw=0.6, color=_C_X_LIGHT, label="whole record")
        (L["xy_win"],) = ax_xy.plot([], [], lw=2.0, color=_C_X, label="2 swings at t ≈ T/2")
        (L["xy_ms"],) = ax_xy.plot([], [], lw=2.0, color=_C_MS, ls="--", label=_LABEL["multiscale"])
        (L["xy0"],) = ax_xy.plot([], [], "o", color="k", ms=8, label="release")
        ax_xy.set_xlabel("x / l", fontsize=_FONT)
        ax_xy.set_ylabel("y / l", fontsize=_FONT)
        ax_xy.set_title("trajectory, seen from above", fontsize=_FONT)
        L["xy_legend"] = ax_xy.legend(
            loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=_FONT - 3, frameon=False
        )
        L["xy_legend"].legend_handles[0].set_linewidth(5)
        # Spectrum.
        (L["sp_x"],) = ax_sp.semilogy([], [], color=_C_X, lw=1.6, label="x")
        (L["sp_y"],) = ax_sp.semilogy([], [], color=_C_Y, lw=1.6, label="y")
        trans = blended_transform_factory(ax_sp.transData, ax_sp.transAxes)
        L["marks"] = {}
        for key, col, ls, sym in (
            ("sigma_x", _C_X, "-", "σx"),
            ("sigma_x_side", _C_X, ":", "σx′"),
            ("sigma_y", _C_Y, "-", "σy"),
            ("sigma_y_side", _C_Y, ":", "σy′"),
        ):
            ln = ax_sp.axvline(np.nan, color=col, ls=ls, lw=1.4, alpha=0.9)
            tx = ax_sp.text(
                0,
                1.01,
                sym,
                transform=trans,
                ha="center",
                va="bottom",
                fontsize=_FONT - 1,
                color=col,
            )
            L["marks"][key] = (ln, tx)
        (L["sp_ms"],) = ax_sp.plot(
            [], [], "v", transform=trans, color=_C_MS, ms=10, label=_LABEL["multiscale"]
        )
        (L["sp_sf"],) = ax_sp.plot(
            [],
            [],
            "D",
            transform=trans,
            color=_C_SF,
            ms=8,
            mfc="none",
            mew=2,
            label=_LABEL["slowflow"],
        )
        ax_sp.set_xlabel("spectrum: angular frequency ω / ω_y", fontsize=_FONT)
        ax_sp.set_ylabel("amplitude", fontsize=_FONT)
        # Lower centre, in two decades kept free below the spectrum's floor (see the
        # y limits in the update): the legend covers no line and no part of the floor.
        L["sp_legend"] = ax_sp.legend(
            loc="lower center", fontsize=_FONT - 4, framealpha=0.85, ncol=2
        )
        ax_sp.yaxis.set_minor_locator(NullLocator())  # cheaper to draw, as legible
        ax_sp.yaxis.set_major_formatter(FuncFormatter(_power_of_ten))  # plain text, no mathtext
        # Time series: the signal (a band where oscillations are unresolved),
        # its envelope and the paper's formula's envelope.
        for key, ax, col in (("x", ax_x, _C_X), ("y", ax_y, _C_Y)):
            (L[key],) = ax.plot([], [], lw=0.6, color=col)
            L[key + "_band"] = ax.fill_between(
                [0.0, 1.0], [0.0, 0.0], [0.0, 0.0], color=col, lw=0, antialiased=False
            )
            (L[key + "_hi"],) = ax.plot([], [], lw=2.2, color=_C_ENV)
            (L[key + "_lo"],) = ax.plot([], [], lw=2.2, color=_C_ENV)
            (L[key + "_ms_hi"],) = ax.plot([], [], lw=1.8, ls="--", color=_C_MS)
            (L[key + "_ms_lo"],) = ax.plot([], [], lw=1.8, ls="--", color=_C_MS)
            ax.set_xlabel(_TIME_LABEL, fontsize=_FONT)
            L[key + "_ylabel"] = ax.set_ylabel(f"{key} / {key}₀", fontsize=_FONT)
            L[key + "_title"] = ax.text(
                0, 1.025, "", transform=ax.transAxes, fontsize=_FONT, va="bottom"
            )
            ax.xaxis.set_major_locator(MaxNLocator(6, integer=True))
        for ax in (ax_xy, ax_x, ax_y):
            ax.yaxis.set_major_locator(MaxNLocator(5))
        ax_xy.xaxis.set_major_locator(MaxNLocator(5))
        ax_sp.xaxis.set_major_locator(MaxNLocator(5))
        self.lines = L
        self.suptitle = fig.suptitle("", fontsize=_FONT + 1, y=0.99)
        # Redrawn on every update; the rest of each panel (frame, ticks, labels,
        # legend) is cached and redrawn only when that panel's limits or labels change.
        # The spectrum's ticks move with its lines, so they are redrawn every time.
        data = [L["xy"], L["xy_line"], L["xy_win"], L["xy_ms"], L["xy0"]]
        for key in ("x", "y"):
            data += [L[key + k] for k in ("", "_band", "_hi", "_lo", "_ms_hi", "_ms_lo")]
            data.append(L[key + "_title"])
        data += [ax_sp.xaxis, ax_sp.yaxis, L["sp_x"], L["sp_y"]]
        for ln, tx in L["marks"].values():
            data += [ln, tx]
        data += [L["sp_ms"], L["sp_sf"], L["sp_legend"], self.suptitle]

        def limits(ax):  # the axis labels change too (x / x₀ or x / l; t / T or t / τ)
            return lambda: (ax.get_xlim(), ax.get_ylim(), ax.get_xlabel(), ax.get_ylabel())

        xy_texts = L["xy_legend"].get_texts()
        self.panels = [
            (
                ax_xy,
                (0.0, 0.47, 0.53, 0.95),
                lambda: (
                    ax_xy.get_xlim(),
                    ax_xy.get_ylim(),
                    tuple(t.get_text() for t in xy_texts),
                ),
            ),
            (ax_sp, (0.53, 0.47, 1.0, 0.95), lambda: ()),
            (ax_x, (0.0, 0.0, 0.5, 0.47), limits(ax_x)),
            (ax_y, (0.5, 0.0, 1.0, 0.47), limits(ax_y)),
        ]
        self.dynamic = data

    def draw(self, res) -> None:
        """Redraw the panels from ``res``, an :class:`pendulum.interactive.ExplorerResult`."""
        L, A = self.lines, self.axes
        tr, num = res.trajectory, res.numerics
        inp = res.inputs
        show = inp["overlays"]
        ov = res.overlay if show else None
        ms = res.predictions.get("multiscale")
        sf = res.predictions.get("slowflow")

        # Trajectory.
        ext = _nice_ceil(1.08 * max(np.max(np.abs(tr.x)), np.max(np.abs(tr.y)), 1e-6))
        dense = len(tr.t) > _DENSITY_SAMPLES
        if dense:
            hist = _density(tr.x, tr.y, ext)
            L["xy"].set_data(np.ma.masked_equal(hist / max(hist.max(), 1), 0))
            L["xy"].set_extent((-ext, ext, -ext, ext))
        L["xy"].set_visible(dense)
        L["xy_line"].set_data(*(([], []) if dense else (tr.x, tr.y)))
        L["xy0"].set_data([tr.x0], [tr.y0])
        # Two swings around half a modulation period, where the orbit is most open.
        half = 0.5 * (num.period if num is not None and num.period else res.t_reference)
        t_mid = min(half, tr.t_max - 2 * math.pi)
        win = (tr.t >= t_mid - 2 * math.pi) & (tr.t <= t_mid + 2 * math.pi)
        L["xy_win"].set_data(tr.x[win], tr.y[win])
        L["xy_ms"].set_data(*((ov[0][win], ov[1][win]) if ov is not None else ([], [])))
        ms_label = _LABEL["multiscale"] + ("" if ov is not None else " (n/a)")
        L["xy_legend"].get_texts()[2].set_text(ms_label)
        L["sp_legend"].get_texts()[2].set_text(
            _LABEL["multiscale"] + ("" if ms and ms.record and show else " (n/a)")
        )
        L["sp_legend"].get_texts()[3].set_text(
            _LABEL["slowflow"] + ("" if sf and sf.record and show else " (n/a)")
        )
        A["xy"].set_xlim(-ext, ext)
        A["xy"].set_ylim(-ext, ext)
        A["xy"].set_aspect("equal", adjustable="box")

        # Time series in units of the predicted T: signal, envelope, formula's envelope.
        unit = res.t_reference
        tt = tr.t / unit
        for key in ("x", "y"):
            # In units of the release amplitude (the envelope then reads as a ratio,
            # and the axes keep their limits as the amplitude changes).
            s0 = getattr(tr, key + "0")
            scale = abs(s0) if s0 else 1.0
            L[key + "_ylabel"].set_text(f"{key} / {key}₀" if s0 else f"{key} / l")
            s = getattr(tr, key) / scale
            tb, hi, lo = _envelope(tt, s, tr.dt / unit, 2 * math.pi / unit)
            if len(s) > _BAND_SAMPLES:  # unresolved oscillations: draw them as a band
                L[key + "_band"].set_data(tb, lo, hi)
                L[key + "_band"].set_visible(True)
                L[key].set_data([], [])
            else:
                L[key].set_data(tt, s)
                L[key + "_band"].set_visible(False)
            L[key + "_hi"].set_data(tb, hi)
            L[key + "_lo"].set_data(tb, lo)
            if ov is not None:
                s_ov = ov[0 if key == "x" else 1] / scale
                env = _envelope(tt, s_ov, tr.dt / unit, 2 * math.pi / unit)
                L[key + "_ms_hi"].set_data(env[0], env[1])
                L[key + "_ms_lo"].set_data(env[0], env[2])
            else:
                L[key + "_ms_hi"].set_data([], [])
                L[key + "_ms_lo"].set_data([], [])
            ax = A[key]
            ax.set_xlim(0, tr.t_max / unit)
            amp = _nice_ceil(1.08 * max(np.max(np.abs(s)), 1e-6))
            ax.set_ylim(-amp, amp)
        legend = "black: envelope" + (f", dashed: {_LABEL['multiscale']}" if ov is not None else "")
        L["x_title"].set_text(f"x(t)   {legend}")
        L["y_title"].set_text(f"y(t)   {legend}")

        # Spectrum, zoomed on the lines.
        sx, sy = res.spectra["x"], res.spectra["y"]
        marks = [getattr(num, k) for k in L["marks"]] if num else []
        marks = [m for m in marks if m is not None]
        ds = abs(num.delta_sigma) if num and num.delta_sigma else 0.0
        if marks:
            pad = max(3 * ds, 0.01)
            lo_w, hi_w = min(marks) - pad, max(marks) + pad
        else:
            lo_w, hi_w = 0.8, 1.1
        amax = 1e-12
        for line, sp in ((L["sp_x"], sx), (L["sp_y"], sy)):
            m = (sp.omega >= lo_w) & (sp.omega <= hi_w)
            line.set_data(sp.omega[m], sp.amplitude[m])
            if m.any():
                amax = max(amax, float(np.max(sp.amplitude[m])))
        ax = A["spectrum"]
        ax.set_xlim(lo_w, hi_w)
        ax.set_ylim(amax * 3e-7, amax * 3)  # the lowest two decades hold the legend
        placed: list[float] = []
        for key, (ln, tx) in L["marks"].items():
            v = getattr(num, key) if num else None
            ok = v is not None
            ln.set_visible(ok)
            tx.set_visible(ok)
            if ok:
                ln.set_xdata([v, v])
                # Stagger labels of lines that (nearly) coincide, e.g. at κ = 0.
                near = sum(abs(v - u) < 0.05 * (hi_w - lo_w) for u in placed)
                tx.set_position((v, 1.01 + 0.07 * near))
                placed.append(v)
        for line, pred, yv in ((L["sp_ms"], ms, 0.95), (L["sp_sf"], sf, 0.87)):
            rec = pred.record if (pred is not None and show) else None
            fs = (
                []
                if rec is None
                else [
                    getattr(rec, k) for k in ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side")
                ]
            )
            fs = [f for f in fs if f is not None and lo_w <= f <= hi_w]
            line.set_data(fs, [yv] * len(fs))

        # Title.
        name = _LABEL[inp["model"]]  # "reduced model": pendulum.labels
        extra = f", damping β = {inp['damping']:g}" if inp["damping"] else ""
        secs = res.seconds(unit)
        # a dimensionless T is never set equal to seconds: "T = 703.8 (224.7 s at l = 1 m)"
        in_s = f" ({secs:.4g} s at l = {inp['length']:g} m)" if secs else ""
        head = f"{name}, κ = {inp['kappa']:g}, x₀ = {inp['x0']:.4g}, y₀ = {inp['y0']:.4g}{extra}"
        if res.modulated:
            self.suptitle.set_text(f"{head}   ·   T = {unit:.4g}{in_s}, from {res.reference}")
        else:  # κ = 0: the time axis is in a unit, not in a period that does not exist
            self.suptitle.set_text(f"{head}   ·   no modulation predicted; τ = {unit:.4g}{in_s}")
        for key in ("x", "y"):
            A[key].set_xlabel(_TIME_LABEL if res.modulated else _TIME_LABEL_UNMODULATED)
