"""The course's interactive figures: the explorer and the chapter widgets, and their static frames.

:mod:`~pendulum.interactive.explorer`
    The computation behind every widget: one setting of the controls run through
    the package (:func:`compute`, :func:`normal_modes`, :func:`validity_errors`).
:mod:`~pendulum.interactive.explorer_widget`
    :class:`Explorer`, the course's explorer (controls, figure, readout).
:mod:`~pendulum.interactive.normal_modes`, :mod:`~pendulum.interactive.validity`
    :func:`normal_mode_widget` and :func:`validity_widget`, the chapters' widgets.
:mod:`~pendulum.interactive.widgets`
    What the widgets share (ipywidgets, sliders, :func:`in_voila`).
:mod:`~pendulum.interactive.static_frames`
    The widgets' figures recorded over a grid of settings, for the static book.
:mod:`~pendulum.interactive.raster`
    Figures without pyplot, rendered to PNG with cached panels.

The widgets need ipywidgets; without it they raise ImportError on construction,
and everything else here works.

Examples
--------
>>> from pendulum.interactive import Explorer, static_frames   # doctest: +SKIP
>>> Explorer(kappa=0.02)                                        # doctest: +SKIP
"""

from . import static_frames
from .explorer import ExplorerResult, compute
from .explorer_widget import Explorer, readout_html
from .normal_modes import normal_mode_widget
from .validity import validity_widget
from .widgets import in_voila

__all__ = [
    "Explorer",
    "ExplorerResult",
    "compute",
    "readout_html",
    "normal_mode_widget",
    "validity_widget",
    "in_voila",
    "static_frames",
]
