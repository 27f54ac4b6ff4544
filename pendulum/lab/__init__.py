"""The lab: from a filmed pendulum to κ, T and a verdict against the theories.

For students who film the apparatus and track the bob (Chapter 8). The steps, one
module each:

* :mod:`~pendulum.lab.tracker` reads a Tracker export (:func:`load_csv`);
  :mod:`~pendulum.lab.video` tracks the bob in a phone video itself, and
  :mod:`~pendulum.lab.video_render` renders test videos of a simulated pendulum;
* :mod:`~pendulum.lab.analysis` measures the record (:func:`analyse`), through
  :mod:`~pendulum.lab.sampling` (checks, even sampling), :mod:`~pendulum.lab.lines`
  (lines, tilt, release, decay) and :mod:`~pendulum.lab.kappa` (κ fitted by
  simulating the record's own model, and its error budget); the result is a
  :class:`MeasuredModulation` (:mod:`~pendulum.lab.result`);
* :mod:`~pendulum.lab.synthetic` makes realistic fake records
  (:func:`synthetic_measurement`), and :mod:`~pendulum.lab.coverage` checks on them
  that the error bars cover the truth;
* :mod:`~pendulum.lab.verdicts` sets a measurement against the theories
  (:func:`compare`), follows T down the steps of idealisation (:func:`error_budget`)
  and maps where each theory holds (:func:`error_map`);
* :mod:`~pendulum.lab.report` (tables) and :mod:`~pendulum.lab.figures` (figures)
  present the results.

>>> from pendulum import lab
>>> m = lab.synthetic_measurement(0.05, 0.05, 0.1, length=1.0, duration_s=300, seed=1)
>>> round(lab.analyse(m.t, m.x, m.y, length=1.0).period_s)
43
"""

from .analysis import MIN_SWINGS, amplitude_envelope, analyse, record
from .kappa import (
    GAMMA_RANGE,
    KAPPA_MODELS,
    fit_kappa,
    infer_kappa,
    kappa_2d_from_kappa,
    kappa_budget,
    kappa_from_detuning,
)
from .lines import SIGNIFICANCE, estimate_rotation, release_amplitudes
from .result import MeasuredModulation
from .sampling import MAX_GAP, MAX_SAMPLES, MIN_SAMPLES, UNIFORM_TOLERANCE
from .synthetic import Measurement, synthetic_measurement
from .tracker import Track, load_csv, write_tracker
from .verdicts import (
    BUDGET_STEPS,
    PAPER_RELEASES,
    Budget,
    BudgetRow,
    Comparison,
    ComparisonRow,
    ErrorMap,
    compare,
    envelope_period,
    error_budget,
    error_map,
)

__all__ = [
    "analyse",
    "record",
    "amplitude_envelope",
    "MeasuredModulation",
    "load_csv",
    "write_tracker",
    "Track",
    "synthetic_measurement",
    "Measurement",
    "infer_kappa",
    "fit_kappa",
    "kappa_budget",
    "kappa_from_detuning",
    "kappa_2d_from_kappa",
    "estimate_rotation",
    "release_amplitudes",
    "compare",
    "error_budget",
    "error_map",
    "envelope_period",
    "Comparison",
    "ComparisonRow",
    "Budget",
    "BudgetRow",
    "ErrorMap",
    "PAPER_RELEASES",
    "BUDGET_STEPS",
    "KAPPA_MODELS",
    "GAMMA_RANGE",
    "SIGNIFICANCE",
    "MIN_SAMPLES",
    "MIN_SWINGS",
    "MAX_SAMPLES",
    "UNIFORM_TOLERANCE",
    "MAX_GAP",
]

#: Submodules loaded on first use (``pendulum.lab.figures`` imports matplotlib,
#: ``pendulum.lab.video`` PyAV when it decodes): ``from pendulum.lab import figures``.
_LAZY = ("report", "figures", "coverage", "video", "video_render")


def __getattr__(name):
    import importlib

    if name in _LAZY:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module 'pendulum.lab' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
