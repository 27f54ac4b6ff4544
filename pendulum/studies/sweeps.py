"""Sweeps: numerics and theories over a list of parameter points.

:func:`sweep` (and its two spellings :func:`sweep_kappa`, :func:`sweep_alpha`)
runs the numerics for a list of parameter points with
:func:`pendulum.simulate_many`, measures each with :func:`pendulum.modulation`
and asks each theory (:mod:`pendulum.theory`) for its
:class:`~pendulum.records.Modulation`. The result is a :class:`SweepTable`:
numerical and analytical fields side by side.

The record length of each point follows the package's one policy,
:func:`pendulum.studies.record_length`: ``n_periods`` predicted modulation
periods, checked against the measured period afterwards. A point whose
record turned out to hold fewer than ``n_periods`` measured periods is re-run
with a longer record, until it holds enough or reaches ``t_cap``; a point
still too short at ``t_cap`` carries a note in the table. NAFF then
separates the main line from the side line, ``2|Δσ|`` away, with room to
spare.
"""

from __future__ import annotations

import math
import sys
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .. import precomputed
from .._checks import check_finite, plain
from ..batch import FailedRun, simulate_many
from ..records import MODULATION_FIELDS, Modulation, Trajectory
from ..simulation import IntegrationError, default_backend, simulate
from ..spectral import ModulationWarning, modulation
from ..theory import get as get_theory
from ..theory import names as theory_names
from .policy import T_CAP, T_MIN, record_length

__all__ = ["SweepTable", "sweep", "sweep_kappa", "sweep_alpha", "SWEEP_DT", "MAX_PASSES"]

#: Sampling interval of the sweep records (``modulation`` analyses at dt = 1).
SWEEP_DT = 0.5

#: Passes of the record-length check (the first run included).
MAX_PASSES = 4

Predictor = Callable[[float, float, float], Modulation]


# ------------------------------------------------------------------ theories
def _predictors(theories) -> dict[str, Predictor]:
    """Name -> ``predict(kappa, x0, y0)``, from registry names or callables.

    A callable is named by its ``source`` attribute, else by its registry name
    if it is a registered theory's ``predict`` (``multiscale.predict`` is
    ``"multiscale"``), else by its ``__name__``. Two theories with one name
    are refused, never merged.
    """
    if isinstance(theories, str) or callable(theories):
        theories = (theories,)
    out: dict[str, Predictor] = {}
    for th in theories:
        if callable(th):
            name = getattr(th, "source", None) or _registry_name(th) or th.__name__
            fn = th
        else:
            name, fn = th, get_theory(th).predict
        if name == "numerics":
            raise ValueError("'numerics' is reserved for the measured records; rename the theory")
        if name in out:
            raise ValueError(
                f"theories must have distinct names; {name!r} appears twice "
                "(give a callable a `source` attribute to name its column)"
            )
        out[name] = fn
    return out


def _registry_name(fn) -> str | None:
    """The registry name of a theory whose module-level ``predict`` is ``fn``."""
    where = (getattr(fn, "__module__", None), getattr(fn, "__name__", None))
    for name in theory_names():
        th = get_theory(name)
        if not th.options and where == (th.module.__name__, "predict"):
            return name
    return None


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

    def get(self, name: str, *, source: str = "numerics") -> np.ndarray:
        """One field of :class:`~pendulum.records.Modulation` as an array.

        Missing values (no record, or a ``None`` field) are NaN.
        """
        if name not in MODULATION_FIELDS:
            raise ValueError(f"name must be one of {MODULATION_FIELDS}; got {name!r}")
        if source not in self.records:
            raise ValueError(f"source must be one of {self.sources}; got {source!r}")
        return np.array([_value(m, name) for m in self.records[source]])

    def relative_error(self, name: str, source: str, *, reference: str = "numerics"):
        """``(source − reference) / |reference|`` for one field, per point."""
        ref = self.get(name, source=reference)
        return (self.get(name, source=source) - ref) / np.abs(ref)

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
                cols[f"{name}_{src}"] = self.get(name, source=src)
        return pd.DataFrame(cols)


# -------------------------------------------------------------- the sweeps
def _measure(traj: Trajectory, t_need: float) -> Modulation:
    rec = traj if traj.t_max <= t_need else traj.window(0.0, t_need)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModulationWarning)  # short records are re-run
        return modulation(rec)


def _run_group(points, t_group, model, backend, workers, progress, keep=False):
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
        keep_failures=keep,
    )


def _where(kappa, x0, y0) -> str:
    return f"kappa={plain(kappa)}, x0={plain(x0)}, y0={plain(y0)}"


def _simulate_and_measure(
    kappa, x0, y0, t_need, model, backend, workers, progress, keep=False, index=None
):
    """Group the points by record length, integrate each group once, measure.

    Returns the records and, per point, why it failed (``None`` where it did not).
    Without ``keep`` the first failure raises, naming the point (its ``index``
    in the whole sweep).
    """
    index = np.arange(len(t_need)) if index is None else index
    order = np.argsort(t_need)
    results: list[Modulation | None] = [None] * len(t_need)
    failures: list[str | None] = [None] * len(t_need)
    i = 0
    while i < len(order):
        # one group: record lengths within a factor 1.5 of the group's shortest
        j = i
        while j < len(order) and t_need[order[j]] <= 1.5 * t_need[order[i]]:
            j += 1
        idx = order[i:j]
        t_group = float(max(t_need[k] for k in idx))
        try:
            trajs = _run_group(
                [(kappa[k], x0[k], y0[k]) for k in idx], t_group, model, backend, workers,
                progress, keep,
            )  # fmt: skip
        except (IntegrationError, ValueError) as exc:
            # simulate_many numbers the points of its group: say which point of the sweep
            k = _group_point(str(exc), idx)
            if k is None:
                raise
            rest = str(exc).split("): ", 1)[-1]
            where = _where(kappa[k], x0[k], y0[k])
            raise type(exc)(f"point {index[k]} of the sweep ({where}): {rest}") from exc
        for k, tr in zip(idx, _bar(trajs, progress, "measuring"), strict=True):
            if isinstance(tr, FailedRun):  # numbered within its group: renumber
                rest = tr.message.split("): ", 1)[-1]
                where = _where(kappa[k], x0[k], y0[k])
                failures[k] = (
                    f"{type(tr.error).__name__}: point {index[k]} of the sweep ({where}): {rest}"
                )
                continue
            try:
                results[k] = _measure(tr, t_need[k])
            except ValueError as exc:
                why = f"point {index[k]} of the sweep ({_where(kappa[k], x0[k], y0[k])}): {exc}"
                if not keep:
                    raise ValueError(why) from exc
                failures[k] = f"ValueError: {why}"
        i = j
    return results, failures


def _group_point(message: str, idx) -> int | None:
    """The sweep index of ``point i of the sweep`` in a group's error, if it names one."""
    head = "point "
    if not message.startswith(head):
        return None
    number = message[len(head) :].split(" ", 1)[0]
    return int(idx[int(number)]) if number.isdigit() and int(number) < len(idx) else None


def _bar(items, enabled: bool, desc: str):
    """``items``, counted by the package's progress bar (:mod:`pendulum.progress`)."""
    if not enabled:
        return items
    from ..progress import track

    return track(items, enabled=enabled, desc=desc, unit="point")


#: A sweep of at least this many points shows its progress by default (in a terminal).
LONG_SWEEP = 20


def _show_progress(progress: bool | None, n_points: int) -> bool:
    """``progress``, or for ``None``: a long sweep run from a terminal."""
    if progress is not None:
        return bool(progress)
    return n_points >= LONG_SWEEP and bool(getattr(sys.stderr, "isatty", lambda: False)())


def _numerics(
    kap, a, b, t_need, n_periods, model, backend, workers, progress, t_min, t_cap, keep=False
):
    """Simulate and measure every point; re-run those whose records are short.

    Returns ``(records, t_need, failures)``; see :func:`_simulate_and_measure` for ``keep``.
    """
    t_need = np.array(t_need, dtype=float)
    num, failed = _simulate_and_measure(kap, a, b, t_need, model, backend, workers, progress, keep)
    # further passes: records that hold fewer than n_periods *measured* periods
    for _ in range(MAX_PASSES - 1):
        short = [
            i
            for i, m in enumerate(num)
            if m is not None
            and m.period is not None
            and n_periods * m.period > 1.02 * t_need[i]
            and t_need[i] < t_cap
        ]
        if not short:
            break
        idx = np.array(short)
        t_new = np.array(
            [
                record_length(num[i].period, kap[i], n_periods=n_periods, t_min=t_min, t_cap=t_cap)
                for i in idx
            ]
        )
        redo, redo_failed = _simulate_and_measure(
            kap[idx], a[idx], b[idx], t_new, model, backend, workers, progress, keep, idx
        )
        for i, t, m, f in zip(idx, t_new, redo, redo_failed, strict=True):
            num[i], t_need[i], failed[i] = m, t, f
    return num, t_need, failed


#: The fields of a numerical Modulation that a shipped sweep keeps (its line tables are
#: not shipped: meta holds the record's t_max and a "precomputed" flag only).
_SHIPPED = ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side", "delta_sigma", "zeta_x",
            "zeta_y", "period")  # fmt: skip


def _encode_numerics(num, t_need):
    from ..precomputed import encode_float

    return {
        "t_need": [float(t) for t in t_need],
        "records": [{f: encode_float(getattr(m, f)) for f in _SHIPPED} for m in num],
    }


def _decode_numerics(hit):
    from ..precomputed import decode_float

    t_need = np.array(hit["t_need"], dtype=float)
    num = [
        Modulation(
            **{f: decode_float(r[f]) for f in _SHIPPED},
            source="numerics",
            meta={"t_max": float(t), "precomputed": True},
        )
        for r, t in zip(hit["records"], t_need, strict=True)
    ]
    return num, t_need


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
    progress: bool | None = None,
    keep_failures: bool = False,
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
        Theories to tabulate next to the numerics: names of
        :func:`pendulum.theory.names`, or callables
        ``f(kappa, x0, y0) -> Modulation`` (named by their ``source``
        attribute, else ``"module.function"``). A theory that raises
        ``ValueError`` or ``ArithmeticError`` at a point (e.g.
        ``NoPhysicalRoot``) has no record there.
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
    progress : bool, optional
        Show progress bars (integration, then measurement). Default: shown
        for a long sweep (:data:`LONG_SWEEP` points or more) run from a
        terminal; pass ``True`` in a notebook.
    keep_failures : bool
        ``False`` (default): a point whose integration or measurement fails
        stops the sweep, with an error that names the point. ``True``: the
        sweep runs every point; a failed one has no numerics record (``None``)
        and its error in ``notes["numerics"]``, beside the finished points.

    Returns
    -------
    SweepTable

    Raises
    ------
    ValueError, IntegrationError
        For invalid input, and (without ``keep_failures``) for a failing
        point; the message starts with ``point i of the sweep (kappa=...,
        x0=..., y0=...)``.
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
    if not isinstance(keep_failures, (bool, np.bool_)):
        raise ValueError(f"keep_failures must be True or False; got {plain(keep_failures)}")
    keep = bool(keep_failures)
    # validate every point before any work (simulate_many would, later)
    for i, (k, u, v) in enumerate(zip(kap, a, b, strict=True)):
        try:
            simulate(k, u, v, t_max=1.0, n=2, model=model, backend=backend)
        except (ValueError, IntegrationError) as exc:
            if keep and isinstance(exc, IntegrationError):
                continue  # its run fails again below, and is kept as a failure
            prefix = f"point {i} of the sweep ({_where(k, u, v)}): " if len(kap) > 1 else ""
            raise type(exc)(prefix + str(exc)) from exc

    progress = _show_progress(progress, len(kap))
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
            record_length(
                predicted_period(i), kap[i], n_periods=n_periods, t_min=t_min, t_cap=t_cap
            )
            for i in range(len(kap))
        ]
    )
    # the numerics of a sweep computed once and shipped (pendulum.precomputed); a sweep
    # that keeps its failures is never looked up (only sweeps without failures are shipped)
    k = precomputed.key(
        kappa=kap, x0=a, y0=b, t_need=t_need, n_periods=n_periods, model=model, t_min=t_min,
        t_cap=t_cap, backend=default_backend() if backend == "auto" else backend,
    )  # fmt: skip
    hit = None if keep else precomputed.lookup("sweep", k)
    if hit is not None:
        num, t_need = _decode_numerics(hit)
        failed = [None] * len(num)
    else:
        num, t_need, failed = _numerics(
            kap, a, b, t_need, n_periods, model, backend, workers, progress, t_min, t_cap, keep
        )
        if not any(failed):
            precomputed.store("sweep", k, _encode_numerics(num, t_need))
    all_records = {"numerics": tuple(num), **records}
    all_notes = {
        "numerics": tuple(
            f if m is None else _short_note(m, t, n_periods, t_cap)
            for m, t, f in zip(num, t_need, failed, strict=True)
        ),
        **notes,
    }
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


def _short_note(m: Modulation, t: float, n_periods: float, t_cap: float) -> str | None:
    """Why a measured record is less trustworthy than asked for, or None."""
    if m.period is None or n_periods * m.period <= 1.02 * t:
        return None
    return (
        f"record too short: t_max = {t:g} holds {t / m.period:.3g} measured periods "
        f"T = {m.period:.4g}, fewer than n_periods = {n_periods:g} (t_cap = {t_cap:g}; "
        "raise t_cap for a reliable T)"
    )


def sweep_kappa(kappa_values, x0: float, y0: float, **kwargs) -> SweepTable:
    """:func:`sweep` over the coupling coefficient at a fixed release point.

    The paper's ``fig:zetax_kappa`` ... ``fig:deltasigma_kappa`` use
    ``x0 = 0.03``, ``y0 = 0.06`` and ``kappa`` in ``[0.01, 0.1]``.
    """
    k = np.asarray(kappa_values, dtype=float).ravel()
    return sweep(k, x0, y0, parameter="kappa", values=k, **kwargs)


def sweep_alpha(alpha_values, kappa: float, *, ratio: float = 2.0, **kwargs) -> SweepTable:
    """:func:`sweep` over the release amplitude: ``x0 = α``, ``y0 = ratio·α``.

    The paper's ``fig:zetax_alpha`` ... ``fig:deltasigma_alpha`` use
    ``kappa = 0.01``, ``ratio = 2`` and ``α`` in ``[0.01, 0.06]``.
    """
    al = np.asarray(alpha_values, dtype=float).ravel()
    ratio = check_finite("ratio", ratio)
    return sweep(kappa, al, ratio * al, parameter="alpha", values=al, **kwargs)


def measured_period(
    kappa: float, x0: float, y0: float, t_max: float, *, tol: float | None = None
) -> float | None:
    """The modulation period measured (by NAFF) on one release from rest of the reduced model.

    ``pendulum.modulation(pendulum.simulate(kappa, x0, y0, t_max, tol=tol)).period``,
    served from :mod:`pendulum.precomputed` when this exact run was computed before
    (section 7.1 measures dozens at tolerance 1e-15).

    Parameters
    ----------
    kappa, x0, y0, t_max : float
        As in :func:`pendulum.simulate`.
    tol : float, optional
        Integrator tolerance (default: the backend's).

    Returns
    -------
    float or None
        ``T = π/|Δσ|`` (Eq. (40), ``eq:T``), ``None`` when there is no modulation.
    """
    k = precomputed.key(
        kappa=float(kappa), x0=float(x0), y0=float(y0), t_max=float(t_max), tol=tol,
        backend=default_backend(),
    )  # fmt: skip
    hit = precomputed.lookup("measured_period", k)
    if hit is not None:
        return precomputed.decode_float(hit["period"])
    T = modulation(simulate(kappa, x0, y0, t_max, tol=tol)).period
    precomputed.store("measured_period", k, {"period": precomputed.encode_float(T)})
    return T
