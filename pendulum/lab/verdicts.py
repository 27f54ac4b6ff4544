"""The lab's verdicts: a measurement against the theories, an error budget, where each holds.

Three workflows for a student who has measured the pendulum with
:func:`pendulum.lab.analyse`:

* :func:`compare` sets the measured modulation period against the paper's
  formulas, the resonant slow flows of the ``reduced`` (paraboloid) and
  ``sphere`` models, and a direct simulation of the ``exact`` model (3-D rod,
  sphere) at the fitted κ, release amplitudes and damping, each as a relative
  difference and in units of the measurement's error bar.
* :func:`error_budget` follows the modulation period down the steps of
  idealisation at the paper's release points: ``exact`` → ``sphere`` (2-D, the
  rod's reduction) → ``reduced`` (the paraboloid) → the slow flow (averaging)
  → the paper's formula (non-resonant first order), with each step's share.
* :func:`error_map` computes, over κ × release amplitude, the relative error
  in T of the paper's formula and of the slow flow against full numerics,
  with the curves where the paper's non-resonant denominators vanish.

All results are plain data (dataclasses of numbers); :mod:`pendulum.lab.report`
turns them into tables.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..batch import simulate_many
from ..labels import source_label
from ..simulation import DEFAULT_GAMMA, simulate
from .analysis import analyse
from .result import MeasuredModulation
from .synthetic import synthetic_measurement

__all__ = [
    "ComparisonRow",
    "Comparison",
    "compare",
    "BudgetRow",
    "Budget",
    "error_budget",
    "PAPER_RELEASES",
    "BUDGET_STEPS",
    "ErrorMap",
    "error_map",
    "envelope_period",
]

#: The release points of the paper's figures (κ, x0, y0): the κ sweep of Fig. 5 at
#: its smallest κ, Fig. 4(a-c), Fig. 4(d-f) and Figs. 2-3.
PAPER_RELEASES = ((0.01, 0.03, 0.06), (0.01, 0.04, 0.08), (0.01, 0.06, 0.12), (0.01, 0.1, 0.2))


def _theory(name: str):
    from .. import theory

    return theory.get(name)


# ================================================================== compare
@dataclass(frozen=True)
class ComparisonRow:
    """One prediction of the measured modulation period.

    Attributes
    ----------
    source : str
        ``"experiment"``, a theory's registry name or ``"exact"``.
    label : str
        What it is, for a table header or row.
    period : float or None
        T in units of ``1/ω_y``.
    period_s : float or None
        T in seconds.
    relative : float or None
        ``(T − T_measured) / T_measured``.
    n_sigma : float or None
        ``(T − T_measured) / error(T_measured)``: the difference in units of the
        measurement's error bar.
    note : str
        Why a value is missing, or a caveat (a theory's validity note).
    """

    source: str
    label: str
    period: float | None
    period_s: float | None
    relative: float | None
    n_sigma: float | None
    note: str = ""


@dataclass(frozen=True)
class Comparison:
    """The result of :func:`compare`: a measurement and its predictions, row by row."""

    rows: tuple[ComparisonRow, ...]
    kappa: float
    release: tuple[float, float]
    amplitudes: tuple[float, float]
    period_error: float | None
    meta: dict[str, Any] = field(default_factory=dict, compare=False)

    def row(self, source: str) -> ComparisonRow:
        """The row of ``source`` (``ValueError`` naming the sources otherwise)."""
        for r in self.rows:
            if r.source == source:
                return r
        names = ", ".join(repr(r.source) for r in self.rows)
        raise ValueError(f"source must be one of {names}; got {source!r}")


def _row(source, label, T, measured, omega_y, err, note=""):
    if T is None:
        return ComparisonRow(source, label, None, None, None, None, note)
    rel = (T - measured) / measured
    n_sigma = (T - measured) / err if err else None
    return ComparisonRow(source, label, float(T), float(T / omega_y), rel, n_sigma, note)


def compare(
    measurement: MeasuredModulation,
    *,
    theories=("multiscale", "slowflow", "slowflow-sphere"),
    exact: bool = True,
) -> Comparison:
    """The measured modulation period against the theories and the ``exact`` model.

    Every prediction is made at the measurement's fitted κ. The theories take
    the release amplitudes times the rms decay factor of the record
    (``release`` × ``amplitude_factor_rms``: a decaying record
    measures the frequency shifts at its rms amplitude). The ``exact`` row is
    a simulation of the 3-D rod on the sphere at the fitted κ, the
    measurement's ``gamma`` (or the default γ), the release amplitudes and
    the fitted damping, sampled at the record's frame rate over the record's
    span and analysed by :func:`pendulum.lab.analyse` like the data,
    so that damping affects it in the same way.

    Parameters
    ----------
    measurement : MeasuredModulation
        The result of :func:`pendulum.lab.analyse`, with a κ.
    theories : sequence of str
        Theory registry names (keyword-only).
    exact : bool
        Whether to add the ``exact``-model simulation (a few seconds).

    Returns
    -------
    Comparison
        The measured row first, then one row per theory and the ``exact`` row.

    Raises
    ------
    ValueError
        If ``measurement`` is not a measured record with a κ and a period.
    """
    _check_measurement(measurement)
    m = measurement
    if m.kappa is None or measurement.period is None:
        raise ValueError(
            "measurement has no fitted kappa or no modulation period "
            f"({m.kappa_note or 'no modulation'}); nothing to compare"
        )
    kappa, omega_y = float(m.kappa), float(m.omega_y)
    release = tuple(float(v) for v in m.release)
    rms = float(m.amplitude_factor_rms)
    a, b = release[0] * rms, release[1] * rms
    T = float(measurement.period)
    err = m.errors.get("period")
    rows = [
        ComparisonRow("experiment", source_label("experiment"), T, T / omega_y, 0.0, 0.0,
                      "" if err else "no error bar (analysed with windows=0)")
    ]  # fmt: skip
    for name in theories:
        th = _theory(name)
        note = th.validity(kappa, a, b) or ""
        try:
            Tp = th.predict(kappa, a, b).period
        except (ValueError, ArithmeticError) as exc:
            rows.append(_row(name, th.label, None, T, omega_y, err, str(exc).split(";")[0]))
            continue
        rows.append(_row(name, th.label, Tp, T, omega_y, err, note))
    if exact:
        Te, note = _exact_period(measurement)
        rows.append(_row("exact", source_label("exact"), Te, T, omega_y, err, note))
    return Comparison(
        rows=tuple(rows), kappa=kappa, release=release, amplitudes=(a, b), period_error=err,
        meta={"gamma": m.gamma, "model": m.model, "omega_y": omega_y},
    )  # fmt: skip


def _check_measurement(measurement) -> None:
    if not isinstance(measurement, MeasuredModulation):
        raise ValueError(
            "measurement must be the MeasuredModulation that pendulum.lab.analyse "
            f"returns; got {type(measurement).__name__} with source "
            f"{getattr(measurement, 'source', None)!r}"
        )


def _exact_period(measurement: MeasuredModulation) -> tuple[float | None, str]:
    """T of the ``exact`` model filmed and analysed like the measurement."""
    import warnings

    m = measurement
    gamma = m.gamma
    gamma = DEFAULT_GAMMA if gamma is None or gamma == 0 else float(gamma)
    start_s = float(m.since_release_s or 0.0)  # release to the first frame
    fps = 1.0 / float(m.dt_s)
    try:
        sim = synthetic_measurement(
            m.kappa, m.release[0], m.release[1], length=m.length, duration_s=m.duration_s,
            fps=fps, noise=0.0, damping=max(0.0, m.damping), g=m.g, pixel=0.0,
            start_s=start_s, model="exact", gamma=gamma,
        )  # fmt: skip
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            mod = analyse(sim.t, sim.x, sim.y, length=m.length, g=m.g, rotate=0.0,
                          windows=0, min_periods=1)  # fmt: skip
    except (ValueError, ArithmeticError, RuntimeError) as exc:
        return None, f"simulation failed: {exc}"
    return mod.period, f"gamma = {gamma:g}, damping = {m.damping:.3g}, same frames"


# ============================================================ error budget
#: The steps of idealisation, from the real pendulum to the paper's formula:
#: (source, what it is, what the step from the previous one drops).
BUDGET_STEPS = (
    ("exact", "exact model (3-D rod, sphere)", ""),
    ("sphere", "sphere model (2-D)", "the rod's reduction to 2-D"),
    ("reduced", "reduced model (paraboloid)", "the sphere → the paraboloid"),
    ("slowflow", "slow flow of the reduced model", "averaging (1:1 resonance)"),
    ("multiscale", "the paper's formulas", "non-resonant first order"),
)


@dataclass(frozen=True)
class BudgetRow:
    """The modulation period at one release point, from every step of idealisation.

    Attributes
    ----------
    kappa, x0, y0 : float
        The release point.
    periods : dict
        T (units of ``1/ω_y``) by source of :data:`BUDGET_STEPS`, plus
        ``"slowflow-sphere"``; ``None`` where a theory has no value.
    shares : dict
        Each step's change of T relative to the exact model's T, by source
        (the change from the previous step; ``exact`` has none).
    """

    kappa: float
    x0: float
    y0: float
    periods: dict[str, float | None]
    shares: dict[str, float | None]


@dataclass(frozen=True)
class Budget:
    """The result of :func:`error_budget`."""

    rows: tuple[BudgetRow, ...]
    gamma: float
    verdict: str


def envelope_period(traj, *, smooth: float = 2 * math.pi) -> float | None:
    """The modulation period from the exchange of energy between x and y.

    A second method, independent of NAFF: ``E_x = ½ (vx² + ω_x² x²)`` with
    ``ω_x² = 1 − κ`` oscillates with the modulation period T. ``E_x`` is
    smoothed over one swing (``smooth``) to remove its ``2ω`` ripple; T is the
    mean spacing of its crossings of the mid level (linearly interpolated;
    crossings closer than an eighth of the record's mean spacing are the
    ripple's and are merged), upward and downward crossings counted apart and
    averaged. Returns ``None`` if either kind crosses fewer than twice (a
    record shorter than about 2T, or no exchange).
    """
    t, x, vx = np.asarray(traj.t), np.asarray(traj.x), np.asarray(traj.vx)
    dt = float(t[1] - t[0])
    e = 0.5 * (vx * vx + (1 - traj.kappa) * x * x)
    w = max(1, int(round(smooth / dt)))
    es = np.convolve(e, np.ones(w) / w, mode="valid")
    ts = t[: len(es)] + 0.5 * (w - 1) * dt
    span = float(es.max() - es.min())
    if not span > 1e-9 * float(es.max()):
        return None
    u = es - 0.5 * (es.max() + es.min())
    estimates = []
    for sign in (1, -1):
        i = np.flatnonzero((sign * u[:-1] < 0) & (sign * u[1:] >= 0))
        if len(i) < 2:
            return None
        tc = ts[i] + dt * u[i] / (u[i] - u[i + 1])
        keep = [tc[0]]
        gap = (tc[-1] - tc[0]) / max(1, len(tc) - 1) / 8
        for c in tc[1:]:
            if c - keep[-1] > max(gap, 4 * smooth):
                keep.append(c)
        if len(keep) < 2:
            return None
        estimates.append((keep[-1] - keep[0]) / (len(keep) - 1))
    return float(np.mean(estimates))


def _numerical_periods(points, model, gamma, n_periods=6):
    """T by :func:`pendulum.modulation` of one simulation per point and model."""
    from ..spectral import modulation
    from ..theory import get

    out = []
    for kappa, x0, y0 in points:
        Tsf = get("slowflow").predict(kappa, x0, y0).period or 2 * math.pi / kappa
        t_max = float(math.ceil(n_periods * Tsf * 1.3))
        tr = simulate(kappa, x0, y0, t_max=t_max, n=int(4 * t_max) + 1, model=model, gamma=gamma)
        out.append(modulation(tr).period)
    return out


def error_budget(*, points=PAPER_RELEASES, gamma: float = DEFAULT_GAMMA) -> Budget:
    """The modulation period down the steps of idealisation, at each release point.

    For each ``(κ, x0, y0)``: T from simulations of the ``exact`` (3-D rod with
    rod-to-bob mass ratio ``gamma``, exact sphere), ``sphere`` (2-D) and
    ``reduced`` (2-D paraboloid) models, measured by :func:`pendulum.modulation`;
    from the slow flows of the reduced model and of the sphere; and from the
    paper's formulas (``None`` where they have no physical root). Each step's
    share is its change of T relative to the exact T.

    Parameters
    ----------
    points : sequence of (κ, x0, y0)
        Default :data:`PAPER_RELEASES`.
    gamma : float
        Rod-to-bob mass ratio of the exact model.

    Returns
    -------
    Budget
        Rows in the order of ``points``; ``verdict`` says which model a
        measurement should be compared with.
    """
    from ..params import check_finite
    from ..theory import get

    gamma = check_finite("gamma", gamma)
    if gamma <= 0:
        raise ValueError(f"gamma (rod-to-bob mass ratio) must satisfy gamma > 0; got {gamma!r}")
    try:
        pts = [tuple(float(v) for v in p) for p in points]
    except (TypeError, ValueError):
        raise ValueError(f"points must be a sequence of (kappa, x0, y0); got {points!r}") from None
    if not pts or any(len(p) != 3 for p in pts):
        raise ValueError(f"points must be a non-empty sequence of (kappa, x0, y0); got {points!r}")
    for kappa, x0, y0 in pts:
        if not (math.isfinite(kappa) and 0 < kappa < 1):
            raise ValueError(
                f"each point's kappa must satisfy 0 < kappa < 1 (at kappa = 0 there is no "
                f"modulation to budget); got {kappa!r}"
            )
        if not (math.isfinite(x0) and math.isfinite(y0) and x0 > 0 and y0 > 0
                and x0 * x0 + y0 * y0 < 0.25):  # fmt: skip
            raise ValueError(
                f"each point's release must satisfy x0 > 0, y0 > 0 and x0² + y0² < 0.25 (units "
                f"of l); got ({x0!r}, {y0!r})"
            )
    numerics = {m: _numerical_periods(pts, m, gamma) for m in ("exact", "sphere", "reduced")}
    rows = []
    for k, (kappa, x0, y0) in enumerate(pts):
        periods: dict[str, float | None] = {m: numerics[m][k] for m in numerics}
        for name in ("slowflow", "slowflow-sphere", "multiscale"):
            try:
                periods[name] = get(name).predict(kappa, x0, y0).period
            except (ValueError, ArithmeticError):
                periods[name] = None
        ref = periods["exact"]
        shares: dict[str, float | None] = {"exact": None}
        for (prev, _, _), (src, _, _) in zip(BUDGET_STEPS, BUDGET_STEPS[1:], strict=False):
            a, b = periods[prev], periods[src]
            shares[src] = None if a is None or b is None or not ref else (b - a) / ref
        a, b = periods["exact"], periods["slowflow-sphere"]
        shares["slowflow-sphere"] = None if a is None or b is None else (b - a) / a
        rows.append(BudgetRow(kappa, x0, y0, periods, shares))
    verdict = (
        "Compare a measurement with the exact model (3-D rod on the sphere) at the fitted "
        "κ, or with the sphere's slow flow, which differs from it by the rod's reduction, "
        "of order (1 − γ)κ. The reduced model and the paper's formulas describe a "
        "paraboloid: their T differs from a real pendulum's by the sphere's share."
    )
    return Budget(tuple(rows), float(gamma), verdict)


# ================================================================ error map
@dataclass(frozen=True)
class ErrorMap:
    """Relative errors in T over κ × release amplitude (:func:`error_map`).

    Attributes
    ----------
    kappa : ndarray, shape (n_kappa,)
    alpha : ndarray, shape (n_alpha,)
        Release amplitude: ``x0 = alpha``, ``y0 = ratio · alpha``.
    ratio : float
    numerics : ndarray, shape (n_kappa, n_alpha)
        T of the ``model`` simulation (:func:`envelope_period`).
    errors : dict of ndarray
        ``(T_theory − T_numerics) / T_numerics`` by theory (``"multiscale"``,
        ``"slowflow"``); NaN where the theory has no value (the paper's
        formulas without a physical root).
    denominators : dict of ndarray
        The paper's non-resonant denominators ``2b² − a² − 4κ`` (``"x"``) and
        ``2a² − b² + 4κ`` (``"y"``) at the small-amplitude values ``a = x0``,
        ``b = y0``; their zero curves, ``κ = (2y0² − x0²)/4`` and
        ``κ = (y0² − 2x0²)/4``, are where the formulas break down.
    model : str
    seconds : float
        Wall time of the simulations.
    """

    kappa: np.ndarray
    alpha: np.ndarray
    ratio: float
    numerics: np.ndarray
    errors: dict[str, np.ndarray]
    denominators: dict[str, np.ndarray]
    model: str
    seconds: float


def error_map(kappa, alpha, *, ratio: float = 2.0, model: str = "reduced",
              n_periods: float = 3.5, workers: int | None = None,
              progress: bool = False) -> ErrorMap:  # fmt: skip
    """Where each theory holds: relative error in T over a κ × amplitude grid.

    Each point is released from rest at ``(alpha, ratio · alpha)`` and
    integrated with :func:`pendulum.simulate_many`, one batch per κ, for
    ``n_periods`` slow-flow periods of the slowest point of the batch at 2
    samples per unit time; its T is :func:`envelope_period` (cheaper than NAFF
    on a long record, and checked against it in the tests). The theories are
    the paper's formulas (:func:`pendulum.multiscale.predict`) and the
    resonant slow flow of the same model (:func:`pendulum.slowflow.period`).

    Parameters
    ----------
    kappa : array_like
        κ values, each in ``(0, 1)``.
    alpha : array_like
        Release amplitudes ``x0``, each ``> 0``.
    ratio : float
        ``y0 / x0`` (keyword-only; the paper's 2).
    model : {"reduced", "sphere"}
        The full numerics and the slow flow's model.
    n_periods : float
        Periods per record (``>= 2.5``).
    workers, progress
        As in :func:`pendulum.simulate_many`.

    Returns
    -------
    ErrorMap
    """
    import time

    from .. import multiscale, slowflow

    kappa = np.atleast_1d(np.asarray(kappa, dtype=float))
    alpha = np.atleast_1d(np.asarray(alpha, dtype=float))
    if kappa.ndim != 1 or not np.all((kappa > 0) & (kappa < 1)):
        raise ValueError(f"kappa must be a 1-D array of values in (0, 1); got {kappa.tolist()}")
    if alpha.ndim != 1 or not np.all(alpha > 0):
        raise ValueError(f"alpha must be a 1-D array of values > 0; got {alpha.tolist()}")
    if not (math.isfinite(ratio) and ratio > 0):
        raise ValueError(f"ratio must be a positive number; got {ratio!r}")
    if model not in ("reduced", "sphere"):
        raise ValueError(f"model must be 'reduced' or 'sphere'; got {model!r}")
    if not n_periods >= 2.5:
        raise ValueError(f"n_periods must satisfy n_periods >= 2.5; got {n_periods!r}")
    shape = (len(kappa), len(alpha))
    T_sf = np.array([[slowflow.period(k, a, ratio * a, model=model) for a in alpha]
                     for k in kappa])  # fmt: skip
    T_ms = np.full(shape, np.nan)
    for i, k in enumerate(kappa):
        for j, a in enumerate(alpha):
            try:
                T_ms[i, j] = multiscale.predict(k, a, ratio * a).period
            except (ValueError, ArithmeticError):
                continue
    K, A = np.meshgrid(kappa, alpha, indexing="ij")
    dx = 2 * (ratio * A) ** 2 - A**2 - 4 * K  # at the small-amplitude values a = x0, b = y0
    dy = 2 * A**2 - (ratio * A) ** 2 + 4 * K
    numerics = np.full(shape, np.nan)
    start = time.perf_counter()
    for i, k in enumerate(kappa):
        t_max = float(math.ceil(n_periods * np.max(T_sf[i]) + 20))
        trajs = simulate_many(k, alpha, ratio * alpha, t_max=t_max, n=int(2 * t_max) + 1,
                              model=model, workers=workers, progress=progress)  # fmt: skip
        for j, tr in enumerate(trajs):
            T = envelope_period(tr)
            numerics[i, j] = np.nan if T is None else T
    seconds = time.perf_counter() - start
    errors = {"multiscale": (T_ms - numerics) / numerics, "slowflow": (T_sf - numerics) / numerics}
    return ErrorMap(kappa, alpha, float(ratio), numerics, errors, {"x": dx, "y": dy}, model,
                    seconds)  # fmt: skip
