"""Workflows built on the numerics and the theories; none of it is new physics.

Everything here *combines* results of the layers below (``simulate``,
``modulation``, the theories of :mod:`pendulum.theory`). The book's figures
are drawn from what these functions return. One module per job:

:mod:`pendulum.studies.policy`
    The package's one record-length policy: :func:`record_length`,
    :data:`T_MIN`, :data:`T_CAP`.
:mod:`pendulum.studies.sweeps`
    :func:`sweep`, :func:`sweep_kappa`, :func:`sweep_alpha` and their
    :class:`SweepTable`.
:mod:`pendulum.studies.geometry`
    Short-time ellipse geometry of one record: :func:`evolution_snapshots`,
    :func:`envelope`, :func:`axis_orientation`.
:mod:`pendulum.studies.comparisons`
    :func:`theory_comparison`, :func:`analytical_path`, :func:`compare_models`.

The surface measurements :func:`planar_frequencies` and
:func:`precession_rates` live in :mod:`pendulum.surfaces`, beside the closed
forms they test, and are reachable here too.
"""

from __future__ import annotations

from ..surfaces import planar_frequencies, precession_rates
from .comparisons import (
    ModelComparison,
    TheoryComparison,
    analytical_path,
    compare_models,
    theory_comparison,
)
from .geometry import PLANAR, Snapshot, axis_orientation, envelope, evolution_snapshots
from .policy import T_CAP, T_MIN, record_length, reference_period
from .sweeps import (
    MAX_PASSES,
    SWEEP_DT,
    SweepTable,
    measured_period,
    sweep,
    sweep_alpha,
    sweep_kappa,
)

__all__ = [
    "SweepTable",
    "sweep",
    "sweep_kappa",
    "measured_period",
    "sweep_alpha",
    "record_length",
    "reference_period",
    "T_MIN",
    "T_CAP",
    "SWEEP_DT",
    "MAX_PASSES",
    "PLANAR",
    "Snapshot",
    "evolution_snapshots",
    "envelope",
    "axis_orientation",
    "analytical_path",
    "TheoryComparison",
    "theory_comparison",
    "ModelComparison",
    "compare_models",
    "planar_frequencies",
    "precession_rates",
]
