"""The slow flow's phase portrait, drawn from the portraits the theory computed.

The caller computes each panel with :func:`pendulum.theory.slowflow.portrait.portrait`
and passes the records; the figure only draws them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np

from ..labels import SOURCE_COLORS
from .style import styled, tidy

__all__ = ["phase_portrait"]


# ------------------------------------------------------------ phase portrait
@styled
def phase_portrait(portraits: Sequence, *, levels: int = 14, figsize=None):
    """The slow flow's phase portraits, one panel each, as the theory computed them.

    Each panel shows, in ``ψ = 2 (arg B − arg A)`` and ``P = |A|²/N``
    (:mod:`pendulum.theory.slowflow.portrait`): level curves of the reduced
    Hamiltonian (grey), the separatrix (black, dashed), the release orbit (the
    slow flow's colour) and the release point. At ``κ = 0`` the release is a
    fixed point and the line ``ψ = 0`` is drawn as the line of fixed points.

    Parameters
    ----------
    portraits : sequence of pendulum.theory.slowflow.portrait.Portrait
        One panel each (1 to 4 panels), e.g.
        ``[portrait(k, 0.1, 0.2) for k in (0.01, 0.001, 0.0)]``. A portrait of the
        ``"sphere"`` model draws its orbit in that model's colour.
    levels : int
        Number of grey level curves.
    figsize : tuple, optional

    Returns
    -------
    fig, axes
    """
    portraits = list(portraits)
    if not 1 <= len(portraits) <= 4:
        raise ValueError(f"portraits has {len(portraits)} values; give 1 to 4 (one panel each)")
    n = len(portraits)
    if figsize is None:
        figsize = (min(3.0 * n + 0.4, 9.5), 3.3)
    fig, axes = plt.subplots(1, n, figsize=figsize, sharey=True, squeeze=False)
    axes = axes[0]
    for ax, por in zip(axes, portraits, strict=True):
        color = SOURCE_COLORS["slowflow" if por.model == "reduced" else "slowflow-sphere"]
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
