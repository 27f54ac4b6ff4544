"""Comparisons of one release: numerics against a theory, or one model against another.

:func:`theory_comparison` integrates a release, measures it and samples a
theory's solution on the same grid (one row of the paper's Fig. 4,
``fig:comparison``); :func:`analytical_path` is that sampled solution, a
:class:`~pendulum.records.Trajectory` from :mod:`pendulum.theory`.
:func:`compare_models` integrates the same release in two models and
quantifies how far apart they end up (``rod`` against ``reduced``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..records import Modulation, Trajectory
from ..simulation import simulate
from ..spectral import modulation
from ..theory import get as get_theory

__all__ = [
    "analytical_path",
    "TheoryComparison",
    "theory_comparison",
    "ModelComparison",
    "compare_models",
]


def analytical_path(kappa: float, x0: float, y0: float, t, *, theory: str = "multiscale"):
    """The analytic ``x(t), y(t)`` of a theory for a release from rest.

    Parameters
    ----------
    kappa, x0, y0 : float
    t : array_like
        Sample times.
    theory : str
        A name of :func:`pendulum.theory.names`: ``"multiscale"`` is the
        paper's Eq. (45) (``eq:x & y final``), ``"slowflow"`` the resonant
        slow flow.

    Returns
    -------
    Trajectory
        With ``model == theory`` and ``backend == "theory"``.
    """
    return get_theory(theory).trajectory(kappa, x0, y0, np.asarray(t, dtype=float))


@dataclass(frozen=True, eq=False)
class TheoryComparison:
    """Numerics and a theory for one release (one row of ``fig:comparison``).

    Attributes
    ----------
    run : Trajectory
        The long record the modulation is measured from.
    record : Trajectory
        The first ``n_shown`` measured modulation periods, densely sampled.
    path : Trajectory
        The theory's analytic solution on the same grid as ``record``.
    measured, predicted : Modulation
        ``modulation(run)`` and the theory's prediction.
    """

    run: Trajectory
    record: Trajectory
    path: Trajectory
    measured: Modulation
    predicted: Modulation


def theory_comparison(
    kappa: float,
    x0: float,
    y0: float,
    *,
    theory: str = "multiscale",
    t_max: float = 8000.0,
    n_shown: float = 2.0,
    samples: int = 20_000,
) -> TheoryComparison:
    """Integrate, measure, and sample the theory's solution over the same span.

    Parameters
    ----------
    kappa, x0, y0 : float
        Release from rest at ``(x0, y0)``.
    theory : str
        A name of :func:`pendulum.theory.names`.
    t_max : float
        Length of the record that is measured (several modulation periods).
    n_shown : float
        How many measured modulation periods ``record`` and ``path`` cover.
    samples : int
        Samples of ``record`` and ``path``.
    """
    th = get_theory(theory)
    run = simulate(kappa, x0, y0, t_max=t_max)
    measured = modulation(run)
    predicted = th.predict(kappa, x0, y0)
    span = n_shown * (measured.period if measured.period is not None else t_max / n_shown)
    record = simulate(kappa, x0, y0, t_max=span, n=samples)
    path = th.trajectory(kappa, x0, y0, record.t)
    return TheoryComparison(run, record, path, measured, predicted)


@dataclass(frozen=True)
class ModelComparison:
    """Two models released from the same point, and how far apart they are.

    Attributes
    ----------
    trajectories : tuple of Trajectory
        ``(reference, other)``.
    modulations : tuple of Modulation
        Their measured modulations.
    max_deviation : float
        ``max |r_other − r_reference|`` over the record, in units of ``l``.
    relative_deviation : float
        ``max_deviation`` over the release distance ``sqrt(x0² + y0²)``.
    relative_error : dict
        ``other.relative_error(reference)`` field by field.
    """

    trajectories: tuple[Trajectory, Trajectory]
    modulations: tuple[Modulation, Modulation]
    max_deviation: float
    relative_deviation: float
    relative_error: dict


def compare_models(
    kappa: float,
    x0: float,
    y0: float,
    t_max: float,
    *,
    models: tuple[str, str] = ("reduced", "rod"),
    n: int | None = None,
    **kwargs,
) -> ModelComparison:
    """Integrate one release in two models and quantify the difference.

    ``n`` is the number of samples of each record. Extra keyword arguments
    (``gamma``, ``rod_start``, ``backend``...) go to :func:`pendulum.simulate`.
    """
    ref = simulate(kappa, x0, y0, t_max, n=n, model=models[0], **kwargs)
    oth = simulate(kappa, x0, y0, t_max, n=n, model=models[1], **kwargs)
    dev = float(np.max(np.hypot(oth.x - ref.x, oth.y - ref.y)))
    m_ref, m_oth = modulation(ref), modulation(oth)
    return ModelComparison(
        trajectories=(ref, oth),
        modulations=(m_ref, m_oth),
        max_deviation=dev,
        relative_deviation=dev / math.hypot(x0, y0),
        relative_error=m_oth.relative_error(m_ref),
    )
