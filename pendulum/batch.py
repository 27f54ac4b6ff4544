"""Many runs at once: :func:`simulate_many` and the record of a run that failed.

A sweep integrates one problem per point, in parallel: heyoka's ensemble
propagation in threads, or the scipy fallback in worker processes. Every point is
checked exactly as :func:`pendulum.simulate` checks one run (same tolerance, same
energy check), so a sweep's results are those of ``simulate`` called point by point.
"""

from __future__ import annotations

import copy
import multiprocessing
import os
import signal
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from . import simulation as sim
from ._checks import check_int, plain
from .progress import progress_bar
from .records import Trajectory
from .simulation import DEFAULT_GAMMA, IntegrationError

__all__ = ["simulate_many", "FailedRun"]


# ------------------------------------------------------------------ sweeps
@dataclass(frozen=True)
class FailedRun:
    """A point of :func:`simulate_many` whose integration failed (``keep_failures=True``).

    Attributes
    ----------
    index : int
        Its place in the (flattened, C-order) sweep.
    point : dict
        ``model, kappa, gamma, x0, y0, vx0, vy0, t_max`` of the point.
    error : Exception
        The :class:`IntegrationError` (or ``ValueError``) it raised; its message
        starts with ``point i of the sweep (...)``.
    """

    index: int
    point: dict
    error: Exception

    @property
    def message(self) -> str:
        """The error's message."""
        return str(self.error)


def _failed_run(i: int, run: sim.Run, exc: Exception) -> FailedRun:
    point = {
        "model": run.name, "kappa": run.kappa, "gamma": run.gamma, "x0": run.x0,
        "y0": run.y0, "vx0": run.vx0, "vy0": run.vy0, "t_max": run.t_max,
    }  # fmt: skip
    return FailedRun(index=i, point=point, error=_failed_point(i, run, exc))


def _failed_point(i: int, run: sim.Run, exc: Exception) -> Exception:
    """The same error, saying which point of the sweep failed."""
    new = type(exc)(f"point {i} of the sweep ({run.where}): {exc}")
    new.__cause__ = exc
    return new


def _ignore_sigint():  # pragma: no cover - runs in the worker processes
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _integrate_indexed(item):  # pragma: no cover - runs in the worker processes
    i, run = item
    try:
        return i, sim.integrate(run), None
    except (IntegrationError, ValueError) as exc:
        return i, None, exc


def _sweep_heyoka(runs: list[sim.Run], workers: int, bar, keep: bool = False) -> list[Trajectory]:
    local = threading.local()
    stop = threading.Event()

    def work(i):
        run = runs[i]
        cache = getattr(local, "cache", None)
        if cache is None:
            cache = local.cache = {}
        key = sim.ta_key(run.model, run.tol, run.damped)
        if key not in cache:
            ta, lock = sim.compiled(run.model, run.tol, damped=run.damped)
            with lock:
                cache[key] = copy.deepcopy(ta)
        try:
            return sim.check_energy(
                sim.to_trajectory(sim.run_heyoka(cache[key], run, stop=stop), run)
            )
        except (IntegrationError, ValueError) as exc:
            if keep:
                return _failed_run(i, run, exc)
            raise _failed_point(i, run, exc) from exc

    results: list[Trajectory] = [None] * len(runs)  # type: ignore[list-item]
    pool = ThreadPoolExecutor(max_workers=workers)
    try:
        futures = [pool.submit(work, i) for i in range(len(runs))]
        for i, f in enumerate(futures):
            results[i] = f.result()
            bar.update(1)
    except BaseException:  # Ctrl-C or a failing point: stop everything now
        stop.set()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return results


def _sweep_scipy(runs: list[sim.Run], workers: int, bar, keep: bool = False) -> list[Trajectory]:
    results: list[Trajectory] = [None] * len(runs)  # type: ignore[list-item]
    if workers == 1 or len(runs) == 1:
        for i, run in enumerate(runs):
            try:
                results[i] = sim.integrate(run)
            except (IntegrationError, ValueError) as exc:
                if not keep:
                    raise _failed_point(i, run, exc) from exc
                results[i] = _failed_run(i, run, exc)
            bar.update(1)
        return results
    # Workers ignore SIGINT: Ctrl-C reaches the parent, which terminates them.
    # At most ``window`` runs are queued at a time (each pickles to a few
    # hundred bytes), so the pool's task pipe never fills and terminate()
    # cannot block on it.
    procs = min(workers, len(runs))
    window = 2 * procs
    pool = multiprocessing.Pool(procs, initializer=_ignore_sigint)
    try:
        pending = {}
        queued = 0
        for i in range(len(runs)):
            while queued < len(runs) and queued < i + window:
                pending[queued] = pool.apply_async(_integrate_indexed, ((queued, runs[queued]),))
                queued += 1
            _, traj, exc = pending.pop(i).get()
            if exc is not None and not keep:
                raise _failed_point(i, runs[i], exc) from exc
            results[i] = traj if exc is None else _failed_run(i, runs[i], exc)
            bar.update(1)
    except BaseException:
        pool.terminate()
        pool.join()
        raise
    pool.close()
    pool.join()
    return results


def simulate_many(
    kappa,
    x0,
    y0,
    t_max: float,
    *,
    n: int | None = None,
    model: str = "reduced",
    gamma=DEFAULT_GAMMA,
    vx0=0.0,
    vy0=0.0,
    backend: str = "auto",
    rod_start: str = "slow",
    tol: float | None = None,
    damping: float = 0.0,
    workers: int | None = None,
    progress: bool = False,
    keep_failures: bool = False,
) -> list[Trajectory]:
    """Integrate a sweep of trajectories in parallel.

    ``kappa``, ``x0``, ``y0``, ``gamma``, ``vx0`` and ``vy0`` broadcast
    against each other; ``t_max`` and ``n`` are shared. The heyoka backend
    runs copies of the sim.compiled integrator on a thread pool (heyoka releases
    the GIL); the scipy backend uses a process pool. Every point is validated
    (and its cost checked) before any work starts.

    Ctrl-C stops the sweep within a fraction of a second on both backends:
    running integrations stop, pending ones are cancelled, worker processes
    are terminated, and ``KeyboardInterrupt`` propagates.

    Parameters
    ----------
    workers : int, optional
        Number of threads/processes, default ``os.cpu_count()``.
    progress : bool
        Show a progress bar (:func:`pendulum.progress.progress_bar`) while
        the sweep runs.
    keep_failures : bool
        ``False`` (default): the first point whose integration fails stops
        the sweep with its error. ``True``: every point runs, and a failed
        one is a :class:`FailedRun` (the point, the error) in its place in
        the list, beside the finished trajectories. Invalid input is refused
        up front either way.

    Returns
    -------
    list of Trajectory (and FailedRun with ``keep_failures=True``)
        In the (flattened, C-order) order of the broadcast inputs.

    Raises
    ------
    ValueError, IntegrationError
        As :func:`simulate`; for a failing point, the message starts with
        ``point i of the sweep (model=..., kappa=..., x0=..., y0=...)``.

    See Also
    --------
    simulate : the meaning of every other parameter.
    """
    try:
        arrays = np.broadcast_arrays(
            *(np.asarray(v, dtype=float) for v in (kappa, x0, y0, gamma, vx0, vy0))
        )
    except (TypeError, ValueError) as exc:
        raise ValueError(
            f"kappa, x0, y0, gamma, vx0 and vy0 must be numbers or arrays that broadcast "
            f"together ({exc})"
        ) from None
    if workers is not None:
        workers = check_int("workers", workers, minimum=1)
    if not isinstance(keep_failures, (bool, np.bool_)):
        raise ValueError(f"keep_failures must be True or False; got {plain(keep_failures)}")
    points = list(zip(*(arr.ravel() for arr in arrays), strict=True))
    runs = []
    for i, (k, a, b, g, u, v) in enumerate(points):  # validate everything before any work
        try:
            runs.append(
                sim.prepare(
                    k,
                    a,
                    b,
                    t_max,
                    n=n,
                    model=model,
                    gamma=g,
                    vx0=u,
                    vy0=v,
                    backend=backend,
                    rod_start=rod_start,
                    damping=damping,
                    tol=tol,
                )  # fmt: skip
            )
        except ValueError as exc:
            if len(points) == 1:
                raise
            raise ValueError(
                f"point {i} of the sweep (kappa={plain(k)}, x0={plain(a)}, y0={plain(b)}): {exc}"
            ) from None
    if not runs:
        return []
    workers = workers or os.cpu_count() or 1
    with progress_bar(len(runs), enabled=progress, desc="simulating") as bar:
        if runs[0].backend == "heyoka":
            return _sweep_heyoka(runs, workers, bar, bool(keep_failures))
        return _sweep_scipy(runs, workers, bar, bool(keep_failures))
