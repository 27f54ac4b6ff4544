"""A κ slider beside the normal-mode frequencies and the Lissajous figure they make."""

from __future__ import annotations

import numpy as np

from ..labels import COMPONENT_COLORS
from ..params import Params
from ..plots.explorer import FONT as _FONT
from ..simulation import DEFAULT_GAMMA
from .explorer import normal_modes, rod_slow_mode
from .raster import new_figure, png
from .widgets import error_html, require_widgets
from .widgets import ipw as _w
from .widgets import slider as _slider

__all__ = ["normal_mode_widget"]

_C_X, _C_Y = COMPONENT_COLORS["x"], COMPONENT_COLORS["y"]


def normal_mode_widget(*, kappa: float = 0.05, gamma: float = DEFAULT_GAMMA, dpi: int = 80):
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
    require_widgets()
    kappas = np.linspace(0.005, 0.2, 40)
    first_order = np.array([Params.from_dimensionless(k, gamma=gamma).omega_x for k in kappas])
    first_order /= Params.from_dimensionless(0.5, gamma=gamma).omega_y
    # a few measured points (small kappa makes the rod's fast mode stiff to integrate)
    k_meas = np.linspace(0.02, 0.2, 7)
    meas = np.array([rod_slow_mode(k, gamma=gamma) for k in k_meas])

    fig = new_figure((12.0, 5.2), dpi)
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

    slider = _slider(
        _w.FloatSlider, "kappa", kappa, 0.005, 0.2, 0.005, "κ", fmt=".3f", width="420px"
    )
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
            image.value = png(fig)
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
            message.value = error_html(str(exc))

    slider.observe(update, names="value")
    update()
    return box
