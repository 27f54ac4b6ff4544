"""Interactive explorers for the notebooks and the Voilà app (ipywidgets + matplotlib).

Presentation only: every number shown is computed by the workflow layer,
:mod:`pendulum.explorer` (which simulates, measures and asks the theories of
:mod:`pendulum.theory`); colours and labels come from :mod:`pendulum.labels`.
Nothing here solves an equation of motion or evaluates a formula of the paper.

* :class:`Explorer` — the course's explorer: controls, a 2×2 figure
  (trajectory, spectrum, x(t) and y(t) with envelopes) and a readout of T
  and ζ_x from numerics, the paper's formulas and the slow flow.
* :func:`normal_mode_widget` — a κ slider beside the small-oscillation
  frequencies (``eq:two omegas``) and the Lissajous figure they make.
* :func:`validity_widget` — an α slider on a map of where the paper's
  ``eq:T`` agrees with numerics.

The figures are static matplotlib figures rendered to PNG into an
:class:`ipywidgets.Image` that is updated in place, so they work identically
in JupyterLab, in Voilà and in a headless browser. Sliders use
``continuous_update=False``: one update per release of the mouse.

Examples
--------
>>> from pendulum.widgets import Explorer
>>> ex = Explorer()                  # doctest: +SKIP
>>> ex                               # displays the widget in a notebook  # doctest: +SKIP
>>> ex.set(kappa=0.02, alpha=0.04)   # one update for several controls  # doctest: +SKIP
>>> ex.values["T_numerics"]          # what the readout shows  # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import html
import math
import os
import time
from typing import Any

import numpy as np
from matplotlib.colors import LinearSegmentedColormap, PowerNorm, to_rgb
from matplotlib.ticker import FuncFormatter, MaxNLocator, NullLocator
from matplotlib.transforms import blended_transform_factory

from ._raster import LayeredFigure as _LayeredFigure
from ._raster import new_figure as _new_figure
from ._raster import png as _png
from .explorer import (
    EXPLORER_MODELS,
    ExplorerResult,
    compute,
    normal_modes,
    rod_slow_mode,
    validity_errors,
)
from .labels import COMPONENT_COLORS, FIELD_SYMBOLS, SOURCE_COLORS, SOURCE_LABELS
from .params import Params
from .simulation import DEFAULT_GAMMA

try:
    import ipywidgets as _w

    _WIDGETS_ERROR: str | None = None
except Exception as exc:  # pragma: no cover - exercised without ipywidgets
    _w = None
    _WIDGETS_ERROR = f"{type(exc).__name__}: {exc}"

__all__ = ["Explorer", "readout_html", "normal_mode_widget", "validity_widget", "in_voila"]

# Style: legible on a projector.
_FONT = 15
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


def _require_widgets():
    if _w is None:
        raise ImportError(
            f"pendulum.widgets needs ipywidgets ({_WIDGETS_ERROR}); "
            "install it with `pip install 'ipywidgets>=8.1,<9'`"
        )


def in_voila() -> bool:
    """True inside a kernel started by Voilà (it sets ``VOILA_*`` variables)."""
    return any(k.startswith("VOILA_") for k in os.environ)


# --------------------------------------------------------------- drawing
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


#: Below this, a readout number is round-off (e.g. Δσ = σ_y − σ_x of two equal lines at κ = 0).
_ROUND_OFF = 1e-12


def _fmt(v, digits=4, signed=False) -> str:
    if v is None:
        return "—"
    if abs(v) < _ROUND_OFF:
        return "0"
    s = f"{v:+.{digits}g}" if signed else f"{v:.{digits}g}"
    return s.replace("-", "−")


def _slider(cls, name, value, lo, hi, step, desc, fmt=None, width="330px"):
    kw = dict(
        value=value,
        min=lo,
        max=hi,
        step=step,
        description=desc,
        continuous_update=False,
        style={"description_width": "110px"},
        layout=_w.Layout(width=width),
    )
    if fmt:
        kw["readout_format"] = fmt
    s = cls(**kw)
    s.add_class(f"pendulum-{name}")
    return s


class Explorer:
    """The course's interactive explorer of the asymmetric pendulum.

    Parameters
    ----------
    kappa : float
        Coupling coefficient, ``0 <= kappa <= 0.1`` on the slider.
    alpha, ratio : float
        Release point ``x0 = alpha``, ``y0 = ratio * alpha`` (the paper uses
        ``ratio = 2``). Or give ``x0`` and ``y0`` instead.
    model : {"linear", "reduced", "exact"}
    periods : float
        Time span in units of the predicted modulation period T (slow flow
        if available, else the paper's formula, else the linear normal modes).
    damping : float
        Viscous damping rate of the bob (needs ``simulate(..., damping=)``).
    length : float
        String length in metres; times are also shown in seconds.
    x0, y0 : float, optional
        Release point; overrides ``alpha`` and ``ratio``.
    backend : str
        Passed to :func:`pendulum.simulate`.
    figsize, dpi : optional
        Size of the rendered figure.

    Attributes
    ----------
    controls : dict of str to ipywidgets.Widget
        ``kappa``, ``alpha``, ``ratio``, ``model``, ``periods``, ``damping``,
        ``length``, ``overlays``.
    image : ipywidgets.Image
        The figure as PNG, replaced in place on every update.
    readout, message : ipywidgets.HTML
        The table of T and ζ_x, and the error/notes box.
    widget : ipywidgets.VBox
        The whole explorer (displaying the Explorer displays this).
    result : ExplorerResult
        What the last update computed.
    figure : matplotlib.figure.Figure
        The figure (no pyplot involved); its artists are updated in place.
    """

    def __init__(
        self,
        kappa: float = 0.01,
        alpha: float = 0.03,
        ratio: float = 2.0,
        model: str = "reduced",
        periods: float = 4.0,
        damping: float = 0.0,
        length: float = 1.0,
        *,
        x0: float | None = None,
        y0: float | None = None,
        backend: str = "auto",
        figsize=(13.0, 9.0),
        dpi: int = 80,
    ):
        _require_widgets()
        self.backend = backend
        self._hold_depth = 0
        self._programmatic = False
        self._release: tuple[float, float] | None = None  # a release the sliders cannot show
        self.range_notes: list[str] = []
        self.update_count = 0
        self.last_update_seconds: float | None = None

        c = {}
        c["kappa"] = _slider(_w.FloatSlider, "kappa", 0.01, 0.0, 0.1, 0.001, "κ", ".3f")
        c["alpha"] = _slider(_w.FloatSlider, "alpha", 0.03, -0.5, 0.5, 0.005, "α = x₀", ".3f")
        c["ratio"] = _slider(_w.FloatSlider, "ratio", 2.0, -4.0, 4.0, 0.1, "y₀ / x₀", ".2f")
        c["periods"] = _slider(_w.FloatSlider, "periods", 4.0, 1.0, 10.0, 0.5, "span (× T)")
        c["damping"] = _slider(
            _w.FloatSlider, "damping", 0.0, 0.0, 0.002, 0.00005, "damping β", ".5f"
        )
        c["length"] = _slider(_w.FloatSlider, "length", 1.0, 0.1, 3.0, 0.05, "string l (m)")
        c["model"] = _w.ToggleButtons(
            options=list(EXPLORER_MODELS),
            value="reduced",
            description="model",
            style={"description_width": "60px", "button_width": "90px"},
            tooltips=[
                "Lissajous limit: no coupling",
                "the paper's 2-D equations",
                "3-DOF with rod and exact string geometry",
            ],
        )
        c["overlays"] = _w.Checkbox(value=True, description="analytical overlays", indent=False)
        for name in ("model", "overlays"):
            c[name].add_class(f"pendulum-{name}")
        self.controls = c
        start = dict(
            kappa=kappa, alpha=alpha, ratio=ratio, model=model, periods=periods, damping=damping
        )
        start["length"] = length
        if x0 is not None or y0 is not None:
            start["x0"] = alpha if x0 is None else x0
            start["y0"] = ratio * start["x0"] if y0 is None else y0
        self._apply(start)

        self.image = _w.Image(format="png", layout=_w.Layout(width="100%", max_width="1040px"))
        self.image.add_class("pendulum-figure")
        self.readout = _w.HTML()
        self.readout.add_class("pendulum-readout")
        self.message = _w.HTML()
        self.message.add_class("pendulum-message")
        self.status = _w.HTML()
        self.status.add_class("pendulum-status")

        rows = _w.VBox(
            [
                _w.HBox([c["kappa"], c["alpha"], c["ratio"]], layout=_w.Layout(flex_flow="wrap")),
                _w.HBox(
                    [c["periods"], c["damping"], c["length"]], layout=_w.Layout(flex_flow="wrap")
                ),
                _w.HBox([c["model"], c["overlays"]], layout=_w.Layout(flex_flow="wrap")),
            ]
        )
        style = _w.HTML("<style>.pendulum-stale { opacity: 0.35; }</style>")
        self.widget = _w.VBox(
            [style, rows, self.message, self.image, self.readout, self.status],
            layout=_w.Layout(max_width="1060px"),
        )
        self.widget.add_class("pendulum-explorer")

        self.figure = _new_figure(figsize, dpi)
        self._build_axes()
        self.result: ExplorerResult | None = None
        for w in c.values():
            w.observe(self._on_change, names="value")
        self.update()

    # -- public API ------------------------------------------------------
    @property
    def values(self) -> dict[str, Any]:
        """The numbers in the readout (see :meth:`ExplorerResult.values`)."""
        return self.result.values() if self.result is not None else {}

    @property
    def release_point(self) -> tuple[float, float]:
        """``(x0, y0)``: from the α and ratio controls, or as set with ``x0``/``y0``.

        A release the two sliders cannot show (on the ``y`` axis, ``x0 = 0``,
        or with ``y0/x0`` beyond the ratio slider) is kept as given until α or
        the ratio is moved; the readout says so.
        """
        if self._release is not None:
            return self._release
        a = float(self.controls["alpha"].value)
        return a, float(self.controls["ratio"].value) * a

    def set(self, **values) -> None:
        """Set several controls with a single update, e.g. ``set(kappa=0.02, model="exact")``.

        ``x0``/``y0`` give the release point directly (any point: on an axis,
        or with negative coordinates). A value outside a slider's range
        extends the slider to reach it and is reported in the readout, never
        clipped silently.
        """
        self._apply(values)
        self._safe_update()

    @contextlib.contextmanager
    def hold(self):
        """Defer updates while several controls change (then call :meth:`update`)."""
        self._hold_depth += 1
        try:
            yield self
        finally:
            self._hold_depth -= 1

    def _apply(self, values: dict) -> None:
        values = dict(values)
        self.range_notes = []
        unknown = set(values) - set(self.controls) - {"x0", "y0"}
        if unknown:
            raise ValueError(
                f"unknown control(s) {sorted(unknown)}; valid: {sorted(self.controls)}, x0, y0"
            )
        release = None
        if "x0" in values or "y0" in values:
            old = self.release_point
            x0 = float(values.pop("x0", old[0]))
            y0 = float(values.pop("y0", old[1]))
            r = self.controls["ratio"]
            if x0 != 0 and r.min <= y0 / x0 <= r.max:
                values["alpha"], values["ratio"] = x0, y0 / x0
            else:  # the sliders cannot show it: keep it as given
                release = (x0, y0)
                values["alpha"] = x0
        self._programmatic = True
        try:
            with self.hold():
                for k, v in values.items():
                    self._set_control(k, v)
        finally:
            self._programmatic = False
        self._release = release
        if release is not None:
            self.range_notes.append(
                f"release (x₀, y₀) = ({release[0]:g}, {release[1]:g}) is set directly: the "
                "y₀ / x₀ slider cannot show it; moving α or y₀ / x₀ returns to the sliders"
            )

    def _set_control(self, name: str, value) -> None:
        w = self.controls[name]
        if isinstance(w, _w.FloatSlider):
            v = float(value)
            if not math.isfinite(v):
                raise ValueError(f"{name} must be finite; got {v:g}")
            if v < w.min or v > w.max:
                self.range_notes.append(
                    f"{w.description} = {v:g} is outside the slider's range "
                    f"[{w.min:g}, {w.max:g}]; the slider now reaches it"
                )
                if v < w.min:
                    w.min = v
                else:
                    w.max = v
            w.value = v
        else:
            w.value = value

    def update(self) -> ExplorerResult:
        """Recompute (through the package) and redraw in place. Never raises."""
        tick = time.perf_counter()
        c = self.controls
        x0, y0 = self.release_point
        res = compute(
            kappa=float(c["kappa"].value),
            x0=x0,
            y0=y0,
            model=c["model"].value,
            periods=float(c["periods"].value),
            damping=float(c["damping"].value),
            length=float(c["length"].value),
            backend=self.backend,
            overlays=bool(c["overlays"].value),
        )
        try:
            if res.error is None:
                t0 = time.perf_counter()
                self._draw(res)
                res.timings["draw"] = time.perf_counter() - t0
                t0 = time.perf_counter()
                self.image.value = self._render()
                res.timings["render"] = time.perf_counter() - t0
                self.image.remove_class("pendulum-stale")
        except Exception as exc:  # a drawing failure must not escape either
            res.error = f"could not draw this setting ({type(exc).__name__}: {exc})"
        if res.error is not None:
            self.image.add_class("pendulum-stale")  # dimmed: it shows the last valid setting
        self.result = res
        self.message.value = self._message_html(res)
        self.readout.value = self._readout_html(res)
        self.update_count += 1
        self.last_update_seconds = time.perf_counter() - tick
        if self.update_count > 1:  # the first one includes compiling: not worth showing
            self.status.value = (
                f"<span style='color:#666;font-size:12px'>last update took "
                f"{1000 * self.last_update_seconds:.0f} ms</span>"
            )
        return res

    def png(self) -> bytes:
        """The current figure as PNG bytes (for a static copy)."""
        return bytes(self.image.value)

    def static_figure(self):
        """The current figure as an :class:`IPython.display.Image` (the book's fallback)."""
        from IPython.display import Image

        return Image(data=self.png(), format="png")

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    # -- internals -------------------------------------------------------
    def _render(self) -> bytes:
        """Draw the figure (reusing cached panels where possible) to PNG bytes."""
        return self._layers.render()

    def _on_change(self, change):
        if not self._programmatic:
            if change.get("owner") in (self.controls["alpha"], self.controls["ratio"]):
                self._release = None  # the user moved a release slider: back to the sliders
            self.range_notes.clear()
        if not self._hold_depth:
            self._safe_update()

    def _safe_update(self):
        try:
            self.update()
        except Exception as exc:  # last line of defence: a message, never a traceback
            self.message.value = (
                "<div class='pendulum-error' style='background:#fde8e8;padding:8px 12px'>"
                f"Unexpected problem ({html.escape(type(exc).__name__)}: "
                f"{html.escape(str(exc))}); change a control to continue.</div>"
            )

    def _build_axes(self):
        fig = self.figure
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
        self._layers = _LayeredFigure(
            fig,
            panels=[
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
            ],
            dynamic=data,
        )

    @property
    def redraws(self) -> int:
        """How many times a panel's cached frame had to be redrawn (for the benchmark)."""
        return self._layers.redraws

    def _draw(self, res: ExplorerResult):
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

    def _message_html(self, res: ExplorerResult) -> str:
        parts = []
        if res.error:
            parts.append(
                "<div style='background:#fde8e8;border-left:6px solid #c62828;padding:8px 12px;"
                "font-size:16px;color:#7f1010' class='pendulum-error'>"
                f"<b>This setting cannot be shown.</b> {html.escape(res.error)}<br>"
                "<span style='font-size:14px'>Change a control to continue; the figure below "
                "is from the last valid setting.</span></div>"
            )
        if res.notes:
            items = "".join(f"<li>{html.escape(n)}</li>" for n in dict.fromkeys(res.notes))
            parts.append(
                "<div style='background:#fff6e0;border-left:6px solid #e0a000;padding:4px 12px;"
                f"font-size:14px' class='pendulum-notes'><ul style='margin:2px 0'>{items}</ul>"
                "</div>"
            )
        return "".join(parts)

    def _readout_html(self, res: ExplorerResult) -> str:
        notes = "".join(
            f"<div class='pendulum-range-note' style='font-size:14px;color:#8a5a00'>"
            f"{html.escape(n)}</div>"
            for n in dict.fromkeys(self.range_notes)
        )
        return readout_html(res) + notes


def readout_html(res: ExplorerResult) -> str:
    """The explorer's readout table as HTML (T, T in s, ζ_x, σ_x, σ_y, Δσ by source)."""
    v = res.values()
    model = res.inputs["model"]
    srcs = ["numerics", "multiscale", "slowflow"]
    heads = {"numerics": f"numerics ({model})", **{k: _LABEL[k] for k in srcs[1:]}}
    rel = {}
    for src in srcs[1:]:
        p = res.predictions.get(src)
        if p is not None and p.record is not None and res.numerics is not None:
            rel[src] = p.record.relative_error(res.numerics)

    def cell(src, key, signed=False):
        if src != "numerics" and v.get(f"status_{src}") != "ok":
            return "<span style='color:#999'>—</span>"
        if src == "numerics" and res.numerics is None:
            return "—"
        if key == "T_s":
            sec = v.get(f"T_{src}_s")
            return "—" if sec is None else f"{_fmt(sec)} s"
        txt = _fmt(v.get(f"{key}_{src}"), 5 if key.startswith("sigma") else 4, signed)
        r = rel.get(src, {}).get({"T": "period"}.get(key, key))
        if key in ("T", "zeta_x") and r is not None:
            txt += f" <span style='color:#777;font-size:13px'>({_fmt(100 * r, 2, True)}%)</span>"
        return txt

    rows = [
        ("T (modulation period, 1/ω_y)", "T", False),
        (f"T in seconds (l = {res.inputs['length']:g} m)", "T_s", False),
        ("ζ_x (modulation depth)", "zeta_x", True),
        ("σ_x", "sigma_x", False),
        ("σ_y", "sigma_y", False),
        ("Δσ = σ_y − σ_x", "delta_sigma", True),
    ]
    pad = "padding:2px 14px;text-align:right"
    th = "".join(f"<th style='{pad}'>{heads[src]}</th>" for src in srcs)
    body = ""
    for label, key, signed in rows:
        tds = "".join(
            f"<td style='{pad}' class='pendulum-{key}-{src}'>{cell(src, key, signed)}</td>"
            for src in srcs
        )
        body += f"<tr><td style='padding:2px 8px'>{label}</td>{tds}</tr>"
    status = [
        f"{_LABEL[src]}: {p.status}" for src, p in res.predictions.items() if p.status != "ok"
    ]
    status_html = (
        "<div class='pendulum-theory-status' style='font-size:15px;color:#8a5a00'>"
        + html.escape(" · ".join(status))
        + "</div>"
        if status
        else ""
    )
    span = ""
    if res.trajectory is not None:
        secs = res.seconds(res.t_span)
        span = f"; simulated t = 0 … {res.t_span:.5g}" + (f" ({_fmt(secs)} s)" if secs else "")
        # The span in units of T as simulated: rounded up, or raised to the spectral
        # analysis's minimum, it is not always the slider's value.
        ratio = res.t_span / res.t_reference if res.t_reference else res.inputs["periods"]
        if res.modulated:
            span += (
                f" = {ratio:.3g} T, T = {res.t_reference:.4g} (from {html.escape(res.reference)})"
            )
        else:  # κ = 0: a time unit, not a period
            span += (
                f" = {ratio:.3g} τ, τ = {res.t_reference:.4g} "
                "(a time unit: no modulation predicted)"
            )
    return (
        "<div style='font-size:16px'>"
        f"<table style='border-collapse:collapse' class='pendulum-table'><tr><th></th>{th}</tr>"
        f"{body}</table>{status_html}"
        "<div style='font-size:13px;color:#555'>"
        f"x₀ = {_fmt(v['x0'])}, y₀ = {_fmt(v['y0'])}{span}. "
        "Percentages: difference from numerics.</div></div>"
    )


# ---------------------------------------------------- normal-mode widget
def _error_html(text: str) -> str:
    """A chapter widget's error message (shown instead of a traceback)."""
    return (
        "<div style='background:#fde8e8;padding:6px' class='pendulum-error'>"
        f"{html.escape(text)}</div>"
    )


def normal_mode_widget(kappa: float = 0.05, gamma: float = DEFAULT_GAMMA, dpi: int = 80):
    """A κ slider beside the frequencies of small oscillations (``eq:two omegas``).

    Left: the slow azimuthal mode ``ω_x/ω_y = sqrt(1 − κ)`` to first order
    (:attr:`pendulum.Params.omega_x`) against κ, with the same frequency
    measured from a small-amplitude run of the 3-DOF ``rod`` model (NAFF on
    :func:`pendulum.simulate`), and the radial ``ω_y``. Right: the Lissajous
    figure of the ``linear`` model over one precession period.

    Returns
    -------
    ipywidgets.VBox
        With attributes ``controls``, ``image``, ``readout`` and ``values``
        (a dict refreshed on every update).
    """
    _require_widgets()
    kappas = np.linspace(0.005, 0.2, 40)
    first_order = np.array([Params.from_dimensionless(k, gamma=gamma).omega_x for k in kappas])
    first_order /= Params.from_dimensionless(0.5, gamma=gamma).omega_y
    # a few measured points (small kappa makes the rod's fast mode stiff to integrate)
    k_meas = np.linspace(0.02, 0.2, 7)
    meas = np.array([rod_slow_mode(k, gamma=gamma) for k in k_meas])

    fig = _new_figure((12.0, 5.2), dpi)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.14, top=0.88, wspace=0.28)
    ax_f, ax_l = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    ax_f.plot(kappas, first_order, color=_C_X, lw=2, label="ω_x: √(1 − κ) (first order)")
    ax_f.plot(k_meas, meas, "o", color=_C_X, mfc="none", ms=8, label="ω_x: rod model, measured")
    ax_f.axhline(1.0, color=_C_Y, lw=2, label="ω_y = 1")
    (cur,) = ax_f.plot([], [], "o", color="k", ms=11, zorder=5)
    (cur_meas,) = ax_f.plot([], [], "o", color="k", mfc="none", mew=2, ms=15, zorder=5)
    vline = ax_f.axvline(kappa, color="k", lw=1, ls=":")
    ax_f.set_xlabel("κ = m g / (k l)", fontsize=_FONT)
    ax_f.set_ylabel("frequency / ω_y", fontsize=_FONT)
    ax_f.set_title("normal-mode frequencies", fontsize=_FONT)
    ax_f.legend(fontsize=_FONT - 4, loc="lower left")
    (liss,) = ax_l.plot([], [], color=_C_X, lw=0.8)
    ax_l.set_aspect("equal")
    ax_l.set_xlim(-1.15, 1.15)
    ax_l.set_ylim(-1.15, 1.15)
    ax_l.set_xlabel("x / x₀", fontsize=_FONT)
    ax_l.set_ylabel("y / y₀", fontsize=_FONT)
    title_l = ax_l.set_title("", fontsize=_FONT)
    for ax in (ax_f, ax_l):
        ax.tick_params(labelsize=_FONT - 2)
        ax.grid(alpha=0.25)

    slider = _slider(_w.FloatSlider, "kappa", kappa, 0.005, 0.2, 0.005, "κ", ".3f", "420px")
    image = _w.Image(format="png", layout=_w.Layout(width="100%", max_width="960px"))
    readout = _w.HTML()
    message = _w.HTML()
    box = _w.VBox([slider, message, image, readout])
    box.controls = {"kappa": slider}
    box.image, box.readout, box.values = image, readout, {}

    def update(change=None):
        k = float(slider.value)
        try:
            nm = normal_modes(k, gamma=gamma)
            tr, amp = nm.lissajous, nm.lissajous.x0
            liss.set_data(tr.x / amp, tr.y / amp)
            cur.set_data([k], [nm.omega_x])
            cur_meas.set_data([k], [nm.omega_x_measured])
            vline.set_xdata([k, k])
            title_l.set_text(f"linear model, t = 0 … π/(ω_y − ω_x) = {nm.t_precession:.4g}")
            image.value = _png(fig)
            box.values = dict(
                kappa=k,
                omega_x=nm.omega_x,
                omega_x_measured=nm.omega_x_measured,
                omega_X=nm.omega_X,
                T_precession=nm.t_precession,
                T_precession_s=nm.t_precession_s,
            )
            readout.value = (
                "<div style='font-size:16px'>"
                f"ω_x/ω_y = √(1 − κ) = {nm.omega_x:.5f} (first order); rod model measured: "
                f"{nm.omega_x_measured:.5f}<br>rod's own ω_X/ω_y = 1/√κ = {nm.omega_X:.4g} "
                f"(the fast mode, γ = {gamma:g})<br>Lissajous precession: the figure returns "
                f"mirrored after π/(ω_y − ω_x) = {nm.t_precession:.4g} "
                f"({nm.t_precession_s:.4g} s for l = 1 m)</div>"
            )
            message.value = ""
        except Exception as exc:  # never a traceback
            message.value = _error_html(str(exc))

    slider.observe(update, names="value")
    update()
    return box


# ------------------------------------------------------- validity widget
_QUANTITY_LABEL = {
    k: FIELD_SYMBOLS[k] for k in ("period", "zeta_x", "sigma_x", "sigma_y", "delta_sigma")
}


def validity_widget(
    alpha: float = 0.03,
    ratio: float = 2.0,
    kappas=None,
    alphas=None,
    quantity: str = "period",
    n_periods: float = 6.0,
    dpi: int = 80,
):
    """An α slider on the validity map of the paper's formulas.

    The map (left) shows ``|q_theory / q_numerics − 1|`` for one
    :class:`~pendulum.records.Modulation` field ``q`` (default the modulation
    period T, ``eq:T``) over a grid of κ and α (release ``x0 = α``,
    ``y0 = ratio·α``, the reduced model). The slider moves a line across the
    map, and the right panel shows that cut, the slow flow beside the
    paper's formula. Points where the formula has no physical root
    (``NoPhysicalRoot``) are left blank.

    Every number comes from :func:`pendulum.studies.sweep` (numerics with
    ``simulate_many`` and ``modulation``; the theories' ``predict``). The
    map is computed once (a few seconds); each cut is cached.

    Parameters
    ----------
    alpha, ratio : float
        Initial slider value and ``y0 / x0``.
    kappas, alphas : array_like, optional
        Grid of the map (default 8 values of κ in [0.01, 0.1], 6 of α in
        [0.01, 0.06], the paper's ranges).
    quantity : {"period", "zeta_x", "sigma_x", "sigma_y", "delta_sigma"}
    n_periods : float
        Modulation periods per numerical record (``>= 4``).

    Returns
    -------
    ipywidgets.VBox
        With attributes ``controls``, ``image``, ``readout``, ``values``
        (the current cut) and ``table`` (the map's :class:`SweepTable`).
    """
    _require_widgets()
    if quantity not in _QUANTITY_LABEL:
        raise ValueError(f"quantity must be one of {tuple(_QUANTITY_LABEL)}; got {quantity!r}")
    kappas = np.linspace(0.01, 0.1, 8) if kappas is None else np.asarray(kappas, float)
    alphas = np.linspace(0.01, 0.06, 6) if alphas is None else np.asarray(alphas, float)
    q = _QUANTITY_LABEL[quantity]

    def errors(k_arr, a_arr):
        return validity_errors(k_arr, a_arr, ratio=ratio, quantity=quantity, n_periods=n_periods)

    K, Al = np.meshgrid(kappas, alphas)
    grid, table = errors(K, Al)
    fine_k = np.linspace(kappas[0], kappas[-1], 10)
    cache: dict[float, dict[str, np.ndarray]] = {}

    fig = _new_figure((12.5, 5.4), dpi)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.14, top=0.88, wspace=0.3)
    ax_m, ax_c = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    err = grid["multiscale"]
    if np.any(np.isfinite(err)):
        im = ax_m.pcolormesh(
            kappas,
            alphas,
            np.log10(np.maximum(err, 1e-6)),
            vmin=-4,
            vmax=0,
            cmap="viridis_r",
            shading="nearest",
        )
        cb = fig.colorbar(im, ax=ax_m)
        cb.set_label(f"log₁₀ |{q}_formula / {q}_numerics − 1|", fontsize=_FONT - 3)
        cb.ax.tick_params(labelsize=_FONT - 4)
    else:
        ax_m.text(
            0.5,
            0.5,
            f"{_LABEL['multiscale']}: not available",
            transform=ax_m.transAxes,
            ha="center",
            fontsize=_FONT,
        )
        ax_m.set_xlim(kappas[0], kappas[-1])
        ax_m.set_ylim(alphas[0], alphas[-1])
    cut = ax_m.axhline(alpha, color="w", lw=2.5)
    cut2 = ax_m.axhline(alpha, color="k", lw=1, ls="--")
    ax_m.set_xlabel("κ", fontsize=_FONT)
    ax_m.set_ylabel(f"α  (x₀ = α, y₀ = {ratio:g} α)", fontsize=_FONT)
    ax_m.set_title(f"where the paper's {q} holds (reduced model)", fontsize=_FONT)
    (c_ms,) = ax_c.semilogy([], [], "v-", color=_C_MS, ms=8, lw=2, label=_LABEL["multiscale"])
    (c_sf,) = ax_c.semilogy(
        [], [], "D-", color=_C_SF, ms=7, lw=2, mfc="none", label=_LABEL["slowflow"]
    )
    ax_c.axhspan(1e-6, 0.01, color=_C_SF, alpha=0.08)
    ax_c.axhline(0.01, color=_C_SF, lw=1, ls=":")
    ax_c.set_xlim(kappas[0], kappas[-1])
    ax_c.set_ylim(1e-5, 2)
    ax_c.set_xlabel("κ", fontsize=_FONT)
    ax_c.set_ylabel(f"|{q} / {q}_numerics − 1|", fontsize=_FONT)
    ax_c.legend(fontsize=_FONT - 4, loc="upper right")
    title_c = ax_c.set_title("", fontsize=_FONT)
    for ax in (ax_m, ax_c):
        ax.tick_params(labelsize=_FONT - 2)
    ax_c.grid(alpha=0.25, which="both")

    lo, hi = float(alphas.min()), float(alphas.max())
    slider = _slider(
        _w.FloatSlider, "alpha", min(max(alpha, lo), hi), lo, hi, 0.0025, "α", ".4f", "420px"
    )
    image = _w.Image(format="png", layout=_w.Layout(width="100%", max_width="1000px"))
    readout, message = _w.HTML(), _w.HTML()
    box = _w.VBox([slider, message, image, readout])
    box.controls = {"alpha": slider}
    box.image, box.readout, box.values, box.table = image, readout, {}, table

    def update(change=None):
        a = round(float(slider.value), 6)
        try:
            if a not in cache:
                cache[a] = errors(fine_k, np.full_like(fine_k, a))[0]
            e = cache[a]
            cut.set_ydata([a, a])
            cut2.set_ydata([a, a])
            c_ms.set_data(fine_k, e["multiscale"])
            c_sf.set_data(fine_k, e["slowflow"])
            title_c.set_text(f"cut at α = {a:g}")
            image.value = _png(fig)
            box.values = dict(alpha=a, kappa=fine_k, **{f"error_{k}": v for k, v in e.items()})
            lines = []
            for src in ("multiscale", "slowflow"):
                good = fine_k[np.isfinite(e[src]) & (e[src] < 0.01)]
                gaps = int(np.sum(~np.isfinite(e[src])))
                txt = (
                    f"{_LABEL[src]}: {q} within 1% for κ in [{good.min():.3g}, {good.max():.3g}]"
                    if good.size
                    else f"{_LABEL[src]}: {q} nowhere within 1% on this cut"
                )
                if gaps:
                    txt += f" ({gaps} of {fine_k.size} points: outside validity)"
                lines.append(txt)
            readout.value = "<div style='font-size:16px'>" + "<br>".join(lines) + "</div>"
            message.value = ""
        except Exception as exc:  # never a traceback
            message.value = _error_html(f"{type(exc).__name__}: {exc}")

    slider.observe(update, names="value")
    update()
    return box
