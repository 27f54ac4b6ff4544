"""An α slider on the map of where the paper's formulas agree with the numerics."""

from __future__ import annotations

import numpy as np

from ..labels import FIELD_SYMBOLS, SOURCE_COLORS, SOURCE_LABELS
from ..plots.explorer import FONT as _FONT
from .explorer import validity_errors
from .raster import new_figure, png
from .widgets import error_html, require_widgets
from .widgets import ipw as _w
from .widgets import slider as _slider

__all__ = ["validity_widget"]

_C_MS, _C_SF = SOURCE_COLORS["multiscale"], SOURCE_COLORS["slowflow"]
_LABEL = SOURCE_LABELS

_QUANTITY_LABEL = {
    k: FIELD_SYMBOLS[k] for k in ("period", "zeta_x", "sigma_x", "sigma_y", "delta_sigma")
}


def validity_widget(
    *,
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
    require_widgets()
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

    fig = new_figure((12.5, 5.4), dpi)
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
        _w.FloatSlider,
        "alpha",
        min(max(alpha, lo), hi),
        lo,
        hi,
        0.0025,
        "α",
        fmt=".4f",
        width="420px",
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
            image.value = png(fig)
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
            message.value = error_html(f"{type(exc).__name__}: {exc}")

    slider.observe(update, names="value")
    update()
    return box
