"""Figures of the course: one function per figure kind, one shared style.

Every function takes results (a :class:`~pendulum.records.Trajectory`, a
:class:`~pendulum.records.Modulation`, a :class:`~pendulum.studies.SweepTable`,
snapshots from :func:`pendulum.studies.evolution_snapshots`), draws them,
and returns ``(fig, ax)`` or ``(fig, axes)``. Pass ``ax=`` (or ``axes=``) to
draw into an existing figure. Options are keyword-only. Nothing here calls
``plt.show()`` and nothing here computes physics: the theories' records, sweeps and
portraits are computed by the caller; the FFT of :func:`pendulum.spectrum` that
:func:`spectrum` draws is the only number-crunching, and it lives in
:mod:`pendulum.spectral`.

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
:func:`path`             the path in the horizontal plane (``fig:xy``,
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
:func:`phase_portrait`   the slow flow's phase portraits the caller computed
:func:`animation`        the bob and its trace (``FuncAnimation``);
                         :func:`animation_html` gives the embeddable HTML
:func:`typeset`          SymPy results as aligned display math, time
                         derivatives as dots (:func:`dot_notation`); both live in
                         :mod:`pendulum.typeset` and are re-exported here for the book

Modules
-------
:mod:`~pendulum.plots.style` (palette, rcParams, shared helpers),
:mod:`~pendulum.plots.motion`, :mod:`~pendulum.plots.spectra`,
:mod:`~pendulum.plots.studies`, :mod:`~pendulum.plots.portraits`,
:mod:`~pendulum.plots.animations`. This module is their face.
"""

from __future__ import annotations

from ..labels import PALETTE
from ..typeset import dot_notation, typeset
from .animations import animation, animation_html
from .motion import apparatus, deviation, energy, evolution, path, time_series
from .portraits import phase_portrait
from .spectra import comparison, spectrum
from .studies import curves, sweep, sweep_panels
from .style import COLORS, LABELS, STYLE, figure, style

__all__ = [
    "PALETTE",
    "COLORS",
    "STYLE",
    "LABELS",
    "style",
    "figure",
    "apparatus",
    "time_series",
    "path",
    "spectrum",
    "comparison",
    "evolution",
    "energy",
    "deviation",
    "sweep",
    "sweep_panels",
    "curves",
    "phase_portrait",
    "animation",
    "animation_html",
    "dot_notation",
    "typeset",
]
