"""Workflows built on the numerics and the theories: sweeps and snapshots.

Everything here *combines* results of the layers below (``simulate``,
``modulation``, ``multiscale.predict``, ``slowflow.predict``); none of it is
new physics. The book's figures are drawn from what these functions return.

Sweeps
------
:func:`sweep` (and its two spellings :func:`sweep_kappa`, :func:`sweep_alpha`)
runs the numerics for a list of parameter points with
:func:`pendulum.simulate_many`, measures each with :func:`pendulum.modulation`
and asks each theory for its :class:`~pendulum.records.Modulation`. The result
is a :class:`SweepTable`: numerical and analytical fields side by side.

The record length of each point is chosen from a predicted modulation period
(``n_periods`` of them), and checked against the measured period afterwards:
a point whose record turned out to hold fewer than ``n_periods`` measured
periods is re-run with a longer record, until it holds enough. NAFF then
separates the main line from the side line, ``2|Δσ|`` away, with room to
spare.

Other workflows
---------------
:func:`evolution_snapshots` finds, at chosen instants, the short-term
(osculating) ellipse of the motion, its sense of rotation and its points of
tangency with the envelope of the pattern (the paper's ``fig:evolution``);
:func:`envelope` traces the envelope and :func:`axis_orientation` the
turning of the ellipse's major axis.
:func:`compare_models` integrates the same release in two models and
quantifies how far apart they end up (``rod`` against ``reduced``).
:func:`planar_frequencies` and :func:`precession_rates` measure the
amplitude-dependent frequency and Airy's precession for one model.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .params import check_finite
from .records import MODULATION_FIELDS, Modulation, Trajectory
from .simulation import simulate, simulate_many
from .spectral import ModulationWarning, modulation, peaks

__all__ = [
    "SweepTable",
    "sweep",
    "sweep_kappa",
    "sweep_alpha",
    "theory",
    "available_theories",
    "record_length",
    "Snapshot",
    "evolution_snapshots",
    "envelope",
    "axis_orientation",
    "Path",
    "analytical_path",
    "TheoryComparison",
    "theory_comparison",
    "ModelComparison",
    "compare_models",
    "planar_frequencies",
    "precession_rates",
]

#: Sampling interval of the sweep records (``modulation`` analyses at dt = 1).
SWEEP_DT = 0.5

#: A short-term ellipse whose minor-to-major axis ratio is below this is "planar".
PLANAR = 0.01

#: Passes of the record-length check (the first run included).
MAX_PASSES = 4

#: Shortest and longest record a sweep point may use (units of ``1/omega_y``).
T_MIN, T_CAP = 2000.0, 2.0e5

Predictor = Callable[[float, float, float], Modulation]


# ------------------------------------------------------------------ theories
def theory(name: str) -> Predictor:
    """The ``predict(kappa, x0, y0) -> Modulation`` function of a theory.

    Parameters
    ----------
    name : {"multiscale", "slowflow"}
        ``"multiscale"`` is the paper's method of multiple scales
        (:func:`pendulum.multiscale.predict`); ``"slowflow"`` the resonant
        slow flow (:func:`pendulum.slowflow.predict`).

    Raises
    ------
    ValueError
        If the name is unknown or the module is not available.
    """
    if name == "multiscale":
        try:
            from . import multiscale
        except ImportError as exc:
            raise ValueError(f"theory 'multiscale' is not available: {exc}") from None
        return multiscale.predict
    if name == "slowflow":
        try:
            from . import slowflow
        except ImportError as exc:
            raise ValueError(f"theory 'slowflow' is not available: {exc}") from None
        return slowflow.predict
    raise ValueError(f"theory must be 'multiscale' or 'slowflow'; got {name!r}")


def available_theories() -> tuple[str, ...]:
    """Names of the theories that import in this process."""
    out = []
    for name in ("multiscale", "slowflow"):
        try:
            theory(name)
        except ValueError:
            continue
        out.append(name)
    return tuple(out)


def _predictors(theories) -> dict[str, Predictor]:
    if isinstance(theories, str) or callable(theories):
        theories = (theories,)
    out: dict[str, Predictor] = {}
    for th in theories:
        if callable(th):
            out[getattr(th, "source", None) or getattr(th, "__name__", "theory")] = th
        else:
            out[th] = theory(th)
    if "numerics" in out:
        raise ValueError("'numerics' is reserved for the measured records; rename the theory")
    return out


def _predict(fn: Predictor, kappa: float, x0: float, y0: float):
    """Call a predictor; ``(record, None)`` or ``(None, reason)``.

    A theory that has no answer at a point (no physical root, a vanishing
    denominator) raises ``ValueError`` or ``ArithmeticError``; the sweep keeps
    going and remembers why.
    """
    try:
        return fn(kappa, x0, y0), None
    except (ValueError, ArithmeticError) as exc:
        return None, f"{type(exc).__name__}: {exc}"


# --------------------------------------------------------------- the table
def _value(m: Modulation | None, name: str) -> float:
    if m is None:
        return math.nan
    v = getattr(m, name)
    return math.nan if v is None else float(v)


@dataclass(frozen=True)
class SweepTable:
    """Numerical and analytical modulation records of a parameter sweep.

    Attributes
    ----------
    parameter : str
        Name of the swept parameter, e.g. ``"kappa"`` or ``"alpha"``.
    values : ndarray
        Its values, one per point.
    kappa, x0, y0 : ndarray
        The parameters of each point.
    t_max : ndarray
        Record length used for the numerics of each point.
    records : dict of str to tuple of Modulation or None
        ``records["numerics"]`` holds the measured records; every theory
        (``"multiscale"``, ``"slowflow"``, ...) holds its predictions, with
        ``None`` where it has none.
    notes : dict of str to tuple of str or None
        Why a record is missing (the error the theory raised), per source.
    model : str
        The model that was integrated.
    """

    parameter: str
    values: np.ndarray
    kappa: np.ndarray
    x0: np.ndarray
    y0: np.ndarray
    t_max: np.ndarray
    records: dict[str, tuple[Modulation | None, ...]]
    notes: dict[str, tuple[str | None, ...]] = field(default_factory=dict)
    model: str = "reduced"

    def __len__(self) -> int:
        return len(self.values)

    @property
    def sources(self) -> tuple[str, ...]:
        """``"numerics"`` first, then the theories."""
        return tuple(self.records)

    def get(self, name: str, source: str = "numerics") -> np.ndarray:
        """One field of :class:`~pendulum.records.Modulation` as an array.

        Missing values (no record, or a ``None`` field) are NaN.
        """
        if name not in MODULATION_FIELDS:
            raise ValueError(f"name must be one of {MODULATION_FIELDS}; got {name!r}")
        if source not in self.records:
            raise ValueError(f"source must be one of {self.sources}; got {source!r}")
        return np.array([_value(m, name) for m in self.records[source]])

    def relative_error(self, name: str, source: str, reference: str = "numerics"):
        """``(source − reference) / |reference|`` for one field, per point."""
        ref = self.get(name, reference)
        return (self.get(name, source) - ref) / np.abs(ref)

    def frame(self):
        """A :class:`pandas.DataFrame`: one row per point, ``field_source`` columns."""
        import pandas as pd

        cols = {
            self.parameter: self.values,
            "kappa": self.kappa,
            "x0": self.x0,
            "y0": self.y0,
            "t_max": self.t_max,
        }
        for name in MODULATION_FIELDS:
            for src in self.sources:
                cols[f"{name}_{src}"] = self.get(name, src)
        return pd.DataFrame(cols)


# -------------------------------------------------------------- the sweeps
def record_length(
    period: float | None, kappa: float, n_periods: float = 10, t_min=T_MIN, t_cap=T_CAP
) -> float:
    """A record length holding ``n_periods`` modulation periods.

    ``period`` is a predicted modulation period; when there is none, the
    small-amplitude estimate ``T ≈ π/(κ/2)`` is used (and ``t_cap`` at
    ``κ = 0``). The result lies in ``[t_min, t_cap]`` and is a whole number.
    """
    if period is None or not math.isfinite(period) or period <= 0:
        period = 2 * math.pi / kappa if kappa > 0 else t_cap
    return float(math.ceil(min(max(n_periods * period, t_min), t_cap)))


def _measure(traj: Trajectory, t_need: float) -> Modulation:
    rec = traj if traj.t_max <= t_need else traj.window(0.0, t_need)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModulationWarning)  # short records are re-run
        return modulation(rec)


def _run_group(points, t_group, model, backend, workers, progress):
    kap, a, b = (np.array([p[i] for p in points]) for i in range(3))
    n = int(round(t_group / SWEEP_DT)) + 1
    return simulate_many(
        kap,
        a,
        b,
        t_max=t_group,
        n=n,
        model=model,
        backend=backend,
        workers=workers,
        progress=progress,
    )


def _simulate_and_measure(kappa, x0, y0, t_need, model, backend, workers, progress):
    """Group the points by record length, integrate each group once, measure."""
    order = np.argsort(t_need)
    results: list[Modulation | None] = [None] * len(t_need)
    i = 0
    while i < len(order):
        # one group: record lengths within a factor 1.5 of the group's shortest
        j = i
        while j < len(order) and t_need[order[j]] <= 1.5 * t_need[order[i]]:
            j += 1
        idx = order[i:j]
        t_group = float(max(t_need[k] for k in idx))
        trajs = _run_group(
            [(kappa[k], x0[k], y0[k]) for k in idx], t_group, model, backend, workers, progress
        )
        for k, tr in zip(idx, _bar(trajs, progress, "measuring"), strict=True):
            results[k] = _measure(tr, t_need[k])
        i = j
    return results


def _bar(items, enabled: bool, desc: str):
    """``items``, wrapped in a tqdm progress bar if asked for and available."""
    if not enabled:
        return items
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover
        return items
    return tqdm(items, desc=desc, unit="point")


def sweep(
    kappa,
    x0,
    y0,
    *,
    parameter: str = "point",
    values=None,
    theories: Sequence[str | Predictor] | str | Predictor = ("multiscale",),
    n_periods: float = 10,
    model: str = "reduced",
    backend: str = "auto",
    t_min: float = T_MIN,
    t_cap: float = T_CAP,
    workers: int | None = None,
    progress: bool = False,
) -> SweepTable:
    """Numerics and theories over a list of parameter points.

    ``kappa``, ``x0`` and ``y0`` broadcast against each other. Each point is
    released from rest and integrated with :func:`pendulum.simulate_many`;
    its record length is ``n_periods`` predicted modulation periods (the
    first theory's ``period``, else ``π/(κ/2)``), clipped to
    ``[t_min, t_cap]``. A point whose measured period shows that its record
    was too short is re-run with ``n_periods`` measured periods (up to
    :data:`MAX_PASSES` runs in all).

    Parameters
    ----------
    kappa, x0, y0 : float or array_like
        Coupling coefficient and release point of each point.
    parameter : str
        Name of the swept parameter (for the table and the plots).
    values : array_like, optional
        Its values; default the flattened ``kappa`` if that varies, else
        ``x0``.
    theories : sequence of str or callable
        Theories to tabulate next to the numerics: names for
        :func:`theory`, or callables ``f(kappa, x0, y0) -> Modulation``.
        A theory that raises ``ValueError`` or ``ArithmeticError`` at a point
        (e.g. ``NoPhysicalRoot``) has no record there.
    n_periods : float
        Modulation periods per record (``>= 4``).
    model : str
        Model to integrate (see :func:`pendulum.simulate`).
    backend : str
        Integration backend (see :func:`pendulum.simulate`).
    t_min, t_cap : float
        Bounds on the record length.
    workers : int, optional
        Threads/processes for :func:`pendulum.simulate_many`.
    progress : bool
        Show tqdm progress bars (integration, then measurement).

    Returns
    -------
    SweepTable
    """
    n_periods = check_finite("n_periods", n_periods)
    if n_periods < 4:
        raise ValueError(f"n_periods must satisfy n_periods >= 4; got {n_periods!r}")
    t_min, t_cap = check_finite("t_min", t_min), check_finite("t_cap", t_cap)
    if not 0 < t_min <= t_cap:
        raise ValueError(f"t_min and t_cap must satisfy 0 < t_min <= t_cap; got {t_min}, {t_cap}")
    kap, a, b = (
        np.asarray(v, dtype=float).ravel()
        for v in np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (kappa, x0, y0)))
    )
    if len(kap) == 0:
        raise ValueError("a sweep needs at least one point; got empty inputs")
    if values is None:
        values = kap if np.ptp(kap) > 0 else a
    values = np.asarray(values, dtype=float).ravel()
    if len(values) != len(kap):
        raise ValueError(f"values must have one entry per point ({len(kap)}); got {len(values)}")
    # validate every point before any work (simulate_many would, later)
    for k, u, v in zip(kap, a, b, strict=True):
        simulate(k, u, v, t_max=1.0, n=2, model=model, backend=backend)

    preds = _predictors(theories)
    records: dict[str, tuple] = {}
    notes: dict[str, tuple] = {}
    for name, fn in preds.items():
        out = [_predict(fn, k, u, v) for k, u, v in zip(kap, a, b, strict=True)]
        records[name] = tuple(r for r, _ in out)
        notes[name] = tuple(n for _, n in out)

    def predicted_period(i):
        for recs in records.values():
            if recs[i] is not None and recs[i].period is not None:
                return recs[i].period
        return None

    t_need = np.array(
        [
            record_length(predicted_period(i), kap[i], n_periods, t_min, t_cap)
            for i in range(len(kap))
        ]
    )
    num = _simulate_and_measure(kap, a, b, t_need, model, backend, workers, progress)
    # further passes: records that hold fewer than n_periods *measured* periods
    for _ in range(MAX_PASSES - 1):
        short = [
            i
            for i, m in enumerate(num)
            if m.period is not None
            and n_periods * m.period > 1.02 * t_need[i]
            and t_need[i] < t_cap
        ]
        if not short:
            break
        idx = np.array(short)
        t_new = np.array(
            [record_length(num[i].period, kap[i], n_periods, t_min, t_cap) for i in idx]
        )
        redo = _simulate_and_measure(
            kap[idx], a[idx], b[idx], t_new, model, backend, workers, progress
        )
        for i, t, m in zip(idx, t_new, redo, strict=True):
            num[i], t_need[i] = m, t
    all_records = {"numerics": tuple(num), **records}
    all_notes = {"numerics": (None,) * len(kap), **notes}
    return SweepTable(
        parameter=parameter,
        values=values,
        kappa=kap,
        x0=a,
        y0=b,
        t_max=t_need,
        records=all_records,
        notes=all_notes,
        model=model,
    )


def sweep_kappa(kappa_values, x0: float, y0: float, **kwargs) -> SweepTable:
    """:func:`sweep` over the coupling coefficient at a fixed release point.

    The paper's ``fig:zetax_kappa`` ... ``fig:deltasigma_kappa`` use
    ``x0 = 0.03``, ``y0 = 0.06`` and ``kappa`` in ``[0.01, 0.1]``.
    """
    k = np.asarray(kappa_values, dtype=float).ravel()
    return sweep(k, x0, y0, parameter="kappa", values=k, **kwargs)


def sweep_alpha(alpha_values, kappa: float, ratio: float = 2.0, **kwargs) -> SweepTable:
    """:func:`sweep` over the release amplitude: ``x0 = α``, ``y0 = ratio·α``.

    The paper's ``fig:zetax_alpha`` ... ``fig:deltasigma_alpha`` use
    ``kappa = 0.01``, ``ratio = 2`` and ``α`` in ``[0.01, 0.06]``.
    """
    al = np.asarray(alpha_values, dtype=float).ravel()
    ratio = check_finite("ratio", ratio)
    return sweep(kappa, al, ratio * al, parameter="alpha", values=al, **kwargs)


# ------------------------------------------------------------- snapshots
@dataclass(frozen=True)
class Snapshot:
    """The short-term motion around one instant (``fig:evolution``).

    Attributes
    ----------
    t : float
        The instant.
    position : ndarray, shape (2,)
        The bob's position ``(x, y)`` at ``t``.
    ellipse : ndarray, shape (2, M)
        The osculating ellipse through the bob: the path the bob would
        trace in one oscillation if the slow evolution stopped at ``t``.
    rotation : int
        ``+1`` counter-clockwise, ``-1`` clockwise (sign of the angular
        momentum ``x v_y − y v_x``), ``0`` planar (axis ratio below
        :data:`PLANAR`).
    tangency : ndarray, shape (2, K)
        Points where the ellipse touches the envelope of the pattern.
    drift : ndarray, shape (2, K)
        Where each tangency point moves to over ``dt_drift``.
    """

    t: float
    position: np.ndarray
    ellipse: np.ndarray
    rotation: int
    tangency: np.ndarray
    drift: np.ndarray


def _interpolants(traj: Trajectory):
    from scipy.interpolate import CubicSpline

    return {k: CubicSpline(traj.t, getattr(traj, k)) for k in ("x", "y", "vx", "vy")}


def _complex_amplitudes(f, t: float, omega: float) -> np.ndarray:
    """``Z = (x − i v_x/ω, y − i v_y/ω)``: ``Re(Z e^{is})`` is the ellipse."""
    return np.array([f["x"](t) - 1j * f["vx"](t) / omega, f["y"](t) - 1j * f["vy"](t) / omega])


def _ellipse(Z: np.ndarray, s: np.ndarray) -> np.ndarray:
    return np.real(Z[:, None] * np.exp(1j * s)[None, :])


def _tangency(f, t: float, omega: float, span: tuple[float, float], n_s: int = 721):
    """Points of the osculating ellipse at ``t`` that lie on the envelope.

    The family of ellipses ``E(s, τ) = Re(Z(τ) e^{is})`` has its envelope
    where ``∂E/∂s`` and ``∂E/∂τ`` are parallel. ``∂E/∂τ`` comes from the
    change of ``Z`` over one period ``P`` (centred where the record allows,
    one-sided at its ends); the fast rotation drops out as ``e^{iωP} = 1``.
    """
    P = 2 * math.pi / omega
    lo, hi = max(t - P, span[0]), min(t + P, span[1])
    if hi - lo < P * (1 - 1e-9):
        raise ValueError("the record must be at least one oscillation long")
    if hi - lo < 2 * P - 1e-9:  # near an end: one period, one side
        lo, hi = (lo, lo + P) if lo == span[0] else (hi - P, hi)
    Z = _complex_amplitudes(f, t, omega)
    dZ = (_complex_amplitudes(f, hi, omega) - _complex_amplitudes(f, lo, omega)) / (hi - lo)
    s = np.linspace(0.0, 2 * math.pi, n_s)
    e = np.exp(1j * s)
    Es = np.real(1j * Z[:, None] * e)
    Et = np.real(dZ[:, None] * e)
    g = Es[0] * Et[1] - Es[1] * Et[0]
    g[np.abs(g) < 1e-14 * np.max(np.abs(g))] = 0.0
    idx = np.flatnonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)
    roots = list(s[idx] - g[idx] * (s[idx + 1] - s[idx]) / (g[idx + 1] - g[idx]))
    roots += list(s[:-1][g[:-1] == 0])  # exact zeros (a planar swing at release)
    return _ellipse(Z, np.unique(np.round(np.array(roots, dtype=float), 9)))


def _ellipticity(f, t: float, omega: float) -> float:
    """Signed ``L / (ω |Z|²) = ab/(a² + b²)`` for semi-axes ``a``, ``b`` (0 when planar)."""
    Z = _complex_amplitudes(f, t, omega)
    lz = float(f["x"](t) * f["vy"](t) - f["y"](t) * f["vx"](t))
    return lz / (omega * float(np.sum(np.abs(Z) ** 2)))


def _rotation(f, t: float, omega: float) -> int:
    e = _ellipticity(f, t, omega)
    return 0 if abs(e) < PLANAR else int(np.sign(e))


def _swing_ends(Z: np.ndarray) -> np.ndarray:
    """The two ends of a (nearly) planar swing: the ellipse's farthest points.

    A planar swing is a degenerate ellipse, a segment; it meets the pattern at
    the pattern's corners, which are the ends of the swing.
    """
    s = np.linspace(0.0, 2 * math.pi, 1441)[:-1]
    e = _ellipse(Z, s)
    k = int(np.argmax(np.hypot(*e)))
    return _ellipse(Z, np.array([s[k], s[k] + math.pi]))


def _main_frequency(traj: Trajectory) -> float:
    p = peaks(traj.y if np.ptp(traj.y) >= np.ptp(traj.x) else traj.x, traj.dt, n=1)
    return float(p.frequency[0])


def evolution_snapshots(
    traj: Trajectory,
    times: Sequence[float],
    *,
    dt_drift: float | None = None,
    n_points: int = 241,
) -> list[Snapshot]:
    """Short-term ellipses and their points of tangency at given instants.

    At each instant the bob's position and velocity define the ellipse
    ``(x, y) = Re(Z e^{is})`` with ``Z = (x − i v_x/ω, y − i v_y/ω)`` and
    ``ω`` the main frequency: the path of one oscillation if the slow
    evolution were frozen. The points of tangency with the envelope are
    where this ellipse moves along itself as it evolves (see ``_tangency``).

    Parameters
    ----------
    traj : Trajectory
        A record covering every instant, and ``dt_drift`` beyond the last.
    times : sequence of float
        The instants, e.g. nine instants spread over ``2T``.
    dt_drift : float, optional
        Time over which the drift of each tangency point is shown; default
        one twentieth of the span of ``times``.
    n_points : int
        Points on each ellipse.

    Returns
    -------
    list of Snapshot
    """
    times = np.asarray(times, dtype=float).ravel()
    if len(times) == 0:
        raise ValueError("times must hold at least one instant")
    omega = _main_frequency(traj)
    P = 2 * math.pi / omega
    if dt_drift is None:
        dt_drift = max(np.ptp(times) / 20, 2 * P)
    lo, hi = traj.t[0], traj.t[-1] - dt_drift
    if times.min() < lo - 1e-9 or times.max() > hi + 1e-9 or hi - lo < P:
        raise ValueError(
            f"times must lie in [{lo:.4g}, {hi:.4g}] (the record, less dt_drift = "
            f"{dt_drift:.4g} at its end); got [{times.min():.4g}, {times.max():.4g}]"
        )
    span = (float(traj.t[0]), float(traj.t[-1]))
    f = _interpolants(traj)
    s = np.linspace(0.0, 2 * math.pi, n_points)
    out = []
    for t in times:
        Z = _complex_amplitudes(f, t, omega)
        rot = _rotation(f, t, omega)
        tan = _tangency(f, t, omega, span) if rot != 0 else _swing_ends(Z)
        later = _tangency(f, t + dt_drift, omega, span)
        if later.shape[1] and tan.shape[1]:
            d = np.linalg.norm(tan[:, :, None] - later[:, None, :], axis=0)
            drift = later[:, np.argmin(d, axis=1)]
        else:
            drift = tan.copy()
        out.append(
            Snapshot(
                t=float(t),
                position=np.array([float(f["x"](t)), float(f["y"](t))]),
                ellipse=_ellipse(Z, s),
                rotation=rot,
                tangency=tan,
                drift=drift,
            )
        )
    return out


def axis_orientation(traj: Trajectory, times) -> tuple[np.ndarray, np.ndarray]:
    """Angle of the short-term ellipse's major axis, and its rate of turning.

    The ellipse ``Re(Z e^{is})`` is farthest from its centre at
    ``s = −arg(Z_x² + Z_y²)/2``; the angle of that point is the axis angle,
    made continuous across the axis' half-turn ambiguity (period ``π``).

    Parameters
    ----------
    traj : Trajectory
    times : array_like
        Increasing instants inside the record, closely spaced (the rate is
        their finite difference).

    Returns
    -------
    angle, rate : ndarray
        Axis angle in radians (counter-clockwise from ``+x``) and
        ``d angle / dt`` in units of ``omega_y``.
    """
    times = np.asarray(times, dtype=float).ravel()
    if len(times) < 3 or np.any(np.diff(times) <= 0):
        raise ValueError("times must be at least three increasing instants")
    if times[0] < traj.t[0] or times[-1] > traj.t[-1]:
        raise ValueError(f"times must lie in [{traj.t[0]:g}, {traj.t[-1]:g}]")
    omega = _main_frequency(traj)
    f = _interpolants(traj)
    ang = []
    for t in times:
        Z = _complex_amplitudes(f, t, omega)
        s_star = -0.5 * np.angle(Z[0] ** 2 + Z[1] ** 2)
        px, py = _ellipse(Z, np.array([s_star]))[:, 0]
        ang.append(math.atan2(py, px))
    angle = np.unwrap(2 * np.array(ang)) / 2  # an axis is defined modulo π
    return angle, np.gradient(angle, times)


def envelope(traj: Trajectory, n: int = 400) -> np.ndarray:
    """Points of the envelope of the pattern, shape ``(2, K)``.

    The envelope is the locus of the points of tangency of the short-term
    ellipses, sampled at ``n`` instants across the record (instants of
    nearly planar swing, axis ratio below about 0.08, are skipped: their
    degenerate ellipse touches the envelope only at its corners).
    """
    omega = _main_frequency(traj)
    f = _interpolants(traj)
    span = (float(traj.t[0]), float(traj.t[-1]))
    ts = np.linspace(traj.t[0], traj.t[-1], n)
    # near-planar instants touch the envelope only at its corners; skip them
    pts = [_tangency(f, t, omega, span) for t in ts if abs(_ellipticity(f, t, omega)) > 0.08]
    return np.concatenate(pts, axis=1) if pts else np.zeros((2, 0))


# ------------------------------------------------------------ analytic paths
@dataclass(frozen=True, eq=False)
class Path:
    """An analytic solution sampled on a time grid, for plotting next to numerics.

    Has the attributes the figure functions read from a
    :class:`~pendulum.records.Trajectory` (``t``, ``x``, ``y``, ``kappa``,
    ``x0``, ``y0``, ``model``) but no velocities or energy.

    Attributes
    ----------
    t, x, y : ndarray
    kappa, x0, y0 : float
    model : str
        The theory that produced it, e.g. ``"multiscale"``.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    kappa: float
    x0: float
    y0: float
    model: str

    @property
    def t_max(self) -> float:
        """Length of the record."""
        return float(self.t[-1])

    @property
    def dt(self) -> float:
        """Sampling interval."""
        return float(self.t[1] - self.t[0])

    def window(self, t_start: float, t_stop: float) -> Path:
        """The part with ``t_start <= t <= t_stop``."""
        m = (self.t >= t_start) & (self.t <= t_stop)
        return Path(self.t[m], self.x[m], self.y[m], self.kappa, self.x0, self.y0, self.model)


def analytical_path(kappa: float, x0: float, y0: float, t, theory: str = "multiscale") -> Path:
    """The analytic ``x(t), y(t)`` of a theory for a release from rest.

    Parameters
    ----------
    kappa, x0, y0 : float
    t : array_like
        Sample times.
    theory : {"multiscale", "slowflow"}
        ``"multiscale"`` is the paper's ``eq:x & y final``
        (:func:`pendulum.multiscale.trajectory`); ``"slowflow"`` the
        resonant slow flow (:func:`pendulum.slowflow.trajectory`).
    """
    if theory not in ("multiscale", "slowflow"):
        raise ValueError(f"theory must be 'multiscale' or 'slowflow'; got {theory!r}")
    if theory == "multiscale":
        from .multiscale import trajectory as path_fn
    else:
        from .slowflow import trajectory as path_fn
    t = np.asarray(t, dtype=float)
    x, y = path_fn(kappa, x0, y0, t)
    return Path(t, np.asarray(x), np.asarray(y), float(kappa), float(x0), float(y0), theory)


@dataclass(frozen=True, eq=False)
class TheoryComparison:
    """Numerics and a theory for one release (one row of ``fig:comparison``).

    Attributes
    ----------
    run : Trajectory
        The long record the modulation is measured from.
    record : Trajectory
        The first ``n_shown`` measured modulation periods, densely sampled.
    path : Path
        The theory's analytic solution on the same grid as ``record``.
    measured, predicted : Modulation
        ``modulation(run)`` and the theory's prediction.
    """

    run: Trajectory
    record: Trajectory
    path: Path
    measured: Modulation
    predicted: Modulation


def theory_comparison(
    kappa: float,
    x0: float,
    y0: float,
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
    theory : {"multiscale", "slowflow"}
    t_max : float
        Length of the record that is measured (several modulation periods).
    n_shown : float
        How many measured modulation periods ``record`` and ``path`` cover.
    samples : int
        Samples of ``record`` and ``path``.
    """
    run = simulate(kappa, x0, y0, t_max=t_max)
    measured = modulation(run)
    predicted = _predictors(theory)[theory](kappa, x0, y0)
    span = n_shown * (measured.period if measured.period is not None else t_max / n_shown)
    record = simulate(kappa, x0, y0, t_max=span, n=samples)
    path = analytical_path(kappa, x0, y0, record.t, theory)
    return TheoryComparison(run, record, path, measured, predicted)


# --------------------------------------------------------- model comparison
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
    models: tuple[str, str] = ("reduced", "rod"),
    n: int | None = None,
    **kwargs,
) -> ModelComparison:
    """Integrate one release in two models and quantify the difference.

    Extra keyword arguments (``gamma``, ``rod_start``, ``backend``...) go to
    :func:`pendulum.simulate`.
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


# ------------------------------------------------- frequencies, precession
def planar_frequencies(
    amplitudes, model: str = "reduced", t_max: float = 2000.0, **kwargs
) -> np.ndarray:
    """Frequency of planar swings of amplitude ``a`` along ``y`` (``kappa = 0``).

    Released from ``(0, a)`` at rest on a rigid support, the swing stays on
    the ``y`` axis; its main line, by NAFF, is returned for each amplitude.
    """
    amps = np.asarray(amplitudes, dtype=float).ravel()
    trajs = simulate_many(0.0, 0.0, amps, t_max=t_max, model=model, **kwargs)
    return np.array([peaks(tr.y, tr.dt, n=1).frequency[0] for tr in trajs])


def precession_rates(a, b, model: str = "reduced", t_max: float | None = None, **kwargs):
    """Precession rate of a nearly elliptical swing, semi-axes ``a``, ``b``.

    Released from ``(a, 0)`` with velocity ``(0, b)`` on a rigid support
    (``kappa = 0``), the bob traces an ellipse of semi-axes about ``a`` and
    ``b`` whose axes turn slowly (Airy's precession), in the sense of the
    bob's rotation. In ``x + iy`` the motion is two counter-rotating circles,
    at ``ω₊`` and ``−ω₋``; the ellipse turns at ``(ω₊ − ω₋)/2``, which is half
    the spacing of the two lines of ``x(t)``. Returned (as a magnitude) for
    each ``(a, b)`` pair.

    Parameters
    ----------
    a, b : float or array_like
        Semi-axes (broadcast).
    model : str
        ``"reduced"`` (particle on a paraboloid) or ``"exact"`` (spherical
        pendulum at ``kappa = 0``).
    t_max : float, optional
        Record length; default 8 expected precession periods ``2π/(ab/2)``,
        clipped to ``[2000, 50000]``.
    """
    a, b = (np.asarray(v, dtype=float).ravel() for v in np.broadcast_arrays(a, b))
    if t_max is None:
        t_max = float(np.ceil(np.clip(8 * 2 * np.pi / np.min(0.5 * np.abs(a * b)), 2000, 5e4)))
    kwargs.setdefault("n", int(2 * t_max) + 1)
    trajs = simulate_many(0.0, a, 0.0, t_max=t_max, vy0=b, model=model, **kwargs)
    out = []
    for tr in trajs:
        stride = max(1, int(round(1.0 / tr.dt)))
        p = peaks(tr.x[::stride], tr.dt * stride, n=2)
        out.append(0.5 * abs(p.frequency[0] - p.frequency[1]))
    return np.array(out)
