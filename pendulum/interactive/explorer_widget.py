"""The course's explorer: controls, a 2×2 figure and a readout (ipywidgets + matplotlib).

Presentation only: every number shown is computed by
:mod:`pendulum.interactive.explorer` (which simulates, measures and asks the theories
of :mod:`pendulum.theory`); the figure is :class:`pendulum.plots.explorer.ExplorerFigure`;
colours and labels come from :mod:`pendulum.labels`.

Examples
--------
>>> from pendulum.interactive import Explorer
>>> ex = Explorer()                  # doctest: +SKIP
>>> ex                               # displays the widget in a notebook  # doctest: +SKIP
>>> ex.set(kappa=0.02, alpha=0.04)   # one update for several controls  # doctest: +SKIP
>>> ex.values["T_numerics"]          # what the readout shows  # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import html
import math
import time
from typing import Any

from ..labels import SOURCE_LABELS
from ..plots.explorer import ExplorerFigure
from .explorer import EXPLORER_MODELS, ExplorerResult, compute
from .raster import LayeredFigure, new_figure
from .widgets import ipw as _w
from .widgets import require_widgets
from .widgets import slider as _slider

__all__ = ["Explorer", "readout_html", "readout_number"]

_LABEL = SOURCE_LABELS

#: Below this, a readout number is round-off (e.g. Δσ = σ_y − σ_x of two equal lines at κ = 0).
_ROUND_OFF = 1e-12


def readout_number(v, *, digits=4, signed=False) -> str:
    """A number of the readout: ``digits`` significant digits, a true minus sign, "—" for None."""
    if v is None:
        return "—"
    if abs(v) < _ROUND_OFF:
        return "0"
    s = f"{v:+.{digits}g}" if signed else f"{v:.{digits}g}"
    return s.replace("-", "−")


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
    n_periods : float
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
        ``kappa``, ``alpha``, ``ratio``, ``model``, ``n_periods``, ``damping``,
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
    plot : pendulum.plots.explorer.ExplorerFigure
        What draws the figure from each result (``axes``, ``lines`` and
        ``suptitle`` are its artists).
    """

    def __init__(
        self,
        *,
        kappa: float = 0.01,
        alpha: float = 0.03,
        ratio: float = 2.0,
        model: str = "reduced",
        n_periods: float = 4.0,
        damping: float = 0.0,
        length: float = 1.0,
        x0: float | None = None,
        y0: float | None = None,
        backend: str = "auto",
        figsize=(13.0, 9.0),
        dpi: int = 80,
    ):
        require_widgets()
        self.backend = backend
        self._hold_depth = 0
        self._programmatic = False
        self._release: tuple[float, float] | None = None  # a release the sliders cannot show
        self.range_notes: list[str] = []
        self.update_count = 0
        self.last_update_seconds: float | None = None

        c = {}
        c["kappa"] = _slider(_w.FloatSlider, "kappa", 0.01, 0.0, 0.1, 0.001, "κ", fmt=".3f")
        c["alpha"] = _slider(_w.FloatSlider, "alpha", 0.03, -0.5, 0.5, 0.005, "α = x₀", fmt=".3f")
        c["ratio"] = _slider(_w.FloatSlider, "ratio", 2.0, -4.0, 4.0, 0.1, "y₀ / x₀", fmt=".2f")
        c["n_periods"] = _slider(_w.FloatSlider, "n_periods", 4.0, 1.0, 10.0, 0.5, "span (× T)")
        c["damping"] = _slider(
            _w.FloatSlider, "damping", 0.0, 0.0, 0.002, 0.00005, "damping β", fmt=".5f"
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
            kappa=kappa, alpha=alpha, ratio=ratio, model=model, n_periods=n_periods, damping=damping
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
                    [c["n_periods"], c["damping"], c["length"]], layout=_w.Layout(flex_flow="wrap")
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

        self.figure = new_figure(figsize, dpi)
        self.plot = ExplorerFigure(self.figure)
        self.axes, self.lines, self.suptitle = self.plot.axes, self.plot.lines, self.plot.suptitle
        self._layers = LayeredFigure(
            self.figure, panels=self.plot.panels, dynamic=self.plot.dynamic
        )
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
            n_periods=float(c["n_periods"].value),
            damping=float(c["damping"].value),
            length=float(c["length"].value),
            backend=self.backend,
            overlays=bool(c["overlays"].value),
        )
        try:
            if res.error is None:
                t0 = time.perf_counter()
                self.plot.draw(res)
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

    @property
    def redraws(self) -> int:
        """How many times a panel's cached frame had to be redrawn (for the benchmark)."""
        return self._layers.redraws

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
            return "—" if sec is None else f"{readout_number(sec)} s"
        txt = readout_number(
            v.get(f"{key}_{src}"), digits=5 if key.startswith("sigma") else 4, signed=signed
        )
        r = rel.get(src, {}).get({"T": "period"}.get(key, key))
        if key in ("T", "zeta_x") and r is not None:
            pct = readout_number(100 * r, digits=2, signed=True)
            txt += f" <span style='color:#777;font-size:13px'>({pct}%)</span>"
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
        span = f"; simulated t = 0 … {res.t_span:.5g}" + (
            f" ({readout_number(secs)} s)" if secs else ""
        )
        # The span in units of T as simulated: rounded up, or raised to the spectral
        # analysis's minimum, it is not always the slider's value.
        ratio = res.t_span / res.t_reference if res.t_reference else res.inputs["n_periods"]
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
        f"x₀ = {readout_number(v['x0'])}, y₀ = {readout_number(v['y0'])}{span}. "
        "Percentages: difference from numerics.</div></div>"
    )
