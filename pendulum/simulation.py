"""Integrating the models: a fast heyoka backend and a portable scipy one.

:func:`simulate` integrates one trajectory; :func:`simulate_many` runs a
sweep on all cores. Both return :class:`~pendulum.records.Trajectory`.

Backends
--------
``heyoka``
    A Taylor integrator compiled through LLVM (PyPI wheels for Linux only).
    Each model is compiled once per process, with ``kappa`` and ``gamma`` as
    runtime parameters, and reused. Default tolerance: machine epsilon.
``scipy``
    ``scipy.integrate.solve_ivp`` with DOP853 at ``rtol = 1e-12``,
    ``atol = 1e-14`` on a closed-form right-hand side. Portable and about a
    hundred times slower.

The two agree to about ``1e-8`` in ``x`` and ``y`` over ``t = 2000``
(``tests/test_core_simulate.py`` shows it).
"""

from __future__ import annotations

import copy
import math
import os
import threading
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np

from .models import Model, float_rhs, get_model, model_names, with_damping
from .params import check_finite, check_gamma, check_kappa
from .records import Trajectory

__all__ = [
    "simulate",
    "simulate_many",
    "available_backends",
    "default_backend",
    "IntegrationError",
    "DEFAULT_GAMMA",
    "SAMPLES_PER_UNIT_TIME",
]

#: Default rod-to-bob mass ratio ``gamma = M*/m`` for the ``rod``/``exact`` models.
DEFAULT_GAMMA = 0.1
#: Default sampling density: ``n = ceil(4 t_max) + 1`` (25 samples per period).
SAMPLES_PER_UNIT_TIME = 4
#: Default scipy tolerances.
SCIPY_RTOL = 1e-12
SCIPY_ATOL = 1e-14
_BACKENDS = ("auto", "heyoka", "scipy")
_ROD_STARTS = ("slow", "rest")

try:  # heyoka is optional: Linux wheels only.
    import heyoka as _hy

    _HEYOKA_ERROR: str | None = None
except Exception as exc:  # pragma: no cover - exercised with heyoka hidden
    _hy = None
    _HEYOKA_ERROR = f"{type(exc).__name__}: {exc}"


class IntegrationError(RuntimeError):
    """The integrator stopped before reaching ``t_max``.

    Raised instead of returning truncated data.
    """


def available_backends() -> tuple[str, ...]:
    """Backends that work in this process, fastest first."""
    return ("heyoka", "scipy") if _hy is not None else ("scipy",)


def default_backend() -> str:
    """The backend ``backend="auto"`` resolves to."""
    return available_backends()[0]


# ------------------------------------------------------------------ heyoka
_TA_CACHE: dict[tuple[str, str, float], object] = {}
_TA_LOCKS: dict[tuple[str, str, float], threading.Lock] = {}
_CACHE_LOCK = threading.Lock()


def _ta_key(model: Model, tol: float, damped: bool) -> tuple:
    return (model.name, model.variables[2], tol, damped)  # variables tell rigid variants


def _compiled(model: Model, tol: float, damped: bool = False):
    """The heyoka integrator for ``model``, compiled once per process.

    ``kappa``, ``gamma`` (and ``damping`` for the damped variant) are runtime
    parameters ``par[0]``, ``par[1]``, ``par[2]``.
    """
    key = _ta_key(model, tol, damped)
    with _CACHE_LOCK:
        ta = _TA_CACHE.get(key)
        if ta is None:
            syms = _hy.make_vars(*model.variables)
            rhs = model.rhs(list(syms), _hy.par[0], _hy.par[1], _hy.sqrt)
            if damped:
                rhs = with_damping(model, rhs, list(syms), _hy.par[2])
            ta = _hy.taylor_adaptive(list(zip(syms, rhs, strict=True)), [0.0] * model.dim, tol=tol)
            _TA_CACHE[key] = ta
            _TA_LOCKS[key] = threading.Lock()
        return ta, _TA_LOCKS[key]


def _run_heyoka(ta, state0, kappa, gamma, damping, grid):
    ta.time = 0.0
    ta.state[:] = state0
    ta.pars[:] = [kappa, gamma, damping][: len(ta.pars)]
    res = ta.propagate_grid(grid)
    outcome, out = res[0], res[-1]
    if outcome != _hy.taylor_outcome.time_limit:
        raise IntegrationError(
            f"heyoka stopped at t = {ta.time:.6g} of {grid[-1]:.6g} with outcome {outcome}; "
            "the initial condition may leave the model's domain"
        )
    out = np.array(out, copy=True)
    if out.shape[0] != len(grid) or not np.all(np.isfinite(out)):
        raise IntegrationError("heyoka returned a truncated or non-finite trajectory")
    return out


def _heyoka(model, state0, kappa, gamma, damping, grid, tol):
    ta, lock = _compiled(model, tol, damping != 0)
    with lock:
        return _run_heyoka(ta, state0, kappa, gamma, damping, grid)


# ------------------------------------------------------------------- scipy
def _scipy(model, state0, kappa, gamma, damping, grid, tol):
    from scipy.integrate import solve_ivp

    rtol = SCIPY_RTOL if tol is None else max(tol, 1e-13)
    try:
        sol = solve_ivp(
            float_rhs(model, kappa, gamma, damping),
            (0.0, float(grid[-1])),
            np.asarray(state0, dtype=float),
            method="DOP853",
            t_eval=grid,
            rtol=rtol,
            atol=SCIPY_ATOL,
        )
    except (ZeroDivisionError, ValueError, OverflowError) as exc:  # math domain errors
        raise IntegrationError(
            f"solve_ivp failed ({type(exc).__name__}: {exc}); "
            "the trajectory left the model's domain"
        ) from None
    if sol.status != 0 or sol.y.shape[1] != len(grid):
        raise IntegrationError(
            f"solve_ivp stopped early (status {sol.status}): {sol.message}; "
            "the initial condition may leave the model's domain"
        )
    out = sol.y.T
    if not np.all(np.isfinite(out)):
        raise IntegrationError("solve_ivp returned a non-finite trajectory")
    return out


# --------------------------------------------------------------- interface
def _resolve_backend(backend) -> str:
    if backend not in _BACKENDS:
        raise ValueError(
            f"backend must be one of {', '.join(map(repr, _BACKENDS))}; got {backend!r}"
        )
    if backend == "auto":
        return default_backend()
    if backend == "heyoka" and _hy is None:
        raise ValueError(
            f"backend='heyoka' is not available here ({_HEYOKA_ERROR}); "
            "use backend='scipy' or backend='auto'"
        )
    return backend


def _prepare(kappa, x0, y0, t_max, n, model, gamma, vx0, vy0, backend, rod_start, damping):
    """Validate every input and return what the integrators need."""
    names = model_names()
    if not isinstance(model, str) or model not in names:
        raise ValueError(f"model must be one of {', '.join(map(repr, names))}; got {model!r}")
    kappa = check_kappa(kappa)
    gamma = check_gamma(gamma)
    x0, y0 = check_finite("x0", x0), check_finite("y0", y0)
    vx0, vy0 = check_finite("vx0", vx0), check_finite("vy0", vy0)
    damping = check_finite("damping", damping)
    if not 0 <= damping < 0.1:
        raise ValueError(f"damping must satisfy 0 <= damping < 0.1; got {damping!r}")
    t_max = check_finite("t_max", t_max)
    if t_max <= 0:
        raise ValueError(f"t_max must satisfy t_max > 0; got {t_max!r}")
    if n is None:
        n = int(math.ceil(SAMPLES_PER_UNIT_TIME * t_max)) + 1
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"n (number of samples) must be an integer n >= 2; got {n!r}")
    if n < 2:
        raise ValueError(f"n (number of samples) must be an integer n >= 2; got {n!r}")
    if rod_start not in _ROD_STARTS:
        raise ValueError(f"rod_start must be one of {_ROD_STARTS}; got {rod_start!r}")
    if model in ("exact", "sphere") and x0 * x0 + y0 * y0 >= 1:
        raise ValueError(
            f"the {model} model needs the bob below the suspension: x0**2 + y0**2 < 1; "
            f"got x0={x0!r}, y0={y0!r}"
        )
    backend = _resolve_backend(backend)
    m = get_model(model, kappa)
    if m.has_rod:
        r = kappa / (1 - kappa) if rod_start == "slow" else 0.0
        state0 = [x0, y0, r * x0, vx0, vy0, r * vx0]
    else:
        state0 = [x0, y0, vx0, vy0]
    grid = np.linspace(0.0, t_max, int(n))
    return m, kappa, gamma, damping, x0, y0, vx0, vy0, grid, state0, backend


def _trajectory(out, m, model, kappa, gamma, damping, x0, y0, vx0, vy0, grid, backend, tol):
    if m.has_rod:
        x, y, X, vx, vy, vX = out.T
    else:
        x, y, vx, vy = out.T
        X = vX = np.zeros_like(x) if model in ("rod", "exact") else None
    return Trajectory(
        t=grid,
        x=x,
        y=y,
        vx=vx,
        vy=vy,
        X=X,
        vX=vX,
        model=model,
        kappa=kappa,
        gamma=gamma,
        x0=x0,
        y0=y0,
        vx0=vx0,
        vy0=vy0,
        backend=backend,
        tol=tol,
        damping=damping,
    )


def _tol(backend, tol):
    if tol is None:
        return float(np.finfo(float).eps) if backend == "heyoka" else SCIPY_RTOL
    tol = check_finite("tol", tol)
    if not 0 < tol < 1e-3:
        raise ValueError(f"tol must satisfy 0 < tol < 1e-3; got {tol!r}")
    return tol


def simulate(
    kappa: float,
    x0: float,
    y0: float,
    t_max: float,
    n: int | None = None,
    model: str = "reduced",
    gamma: float = DEFAULT_GAMMA,
    vx0: float = 0.0,
    vy0: float = 0.0,
    backend: str = "auto",
    *,
    rod_start: str = "slow",
    tol: float | None = None,
    damping: float = 0.0,
) -> Trajectory:
    """Integrate one trajectory of a pendulum model.

    Parameters
    ----------
    kappa : float
        Coupling coefficient ``m g / (k l)``, ``0 <= kappa < 1``.
    x0, y0 : float
        Release point (units of ``l``); ``x`` is azimuthal (across the rod),
        ``y`` radial (along it).
    t_max : float
        Length of the run in units of ``1/omega_y``, ``t_max > 0``.
    n : int, optional
        Number of evenly spaced samples on ``[0, t_max]`` (``n >= 2``).
        Default ``ceil(4 t_max) + 1``.
    model : {"reduced", "linear", "sphere", "rod", "exact"}
        See :mod:`pendulum.models`.
    gamma : float
        Rod-to-bob mass ratio ``M*/m`` (``rod`` and ``exact``), ``> 0``.
    vx0, vy0 : float
        Initial velocity; the default is release from rest.
    backend : {"auto", "heyoka", "scipy"}
        ``"auto"`` picks heyoka where it imports.
    rod_start : {"slow", "rest"}
        ``rod`` and ``exact`` only. ``"slow"`` starts the rod on the slow
        manifold ``X0 = kappa/(1-kappa) x0`` (``eq:equivalent X``) so that the
        fast rod mode is not rung; ``"rest"`` starts it undeflected.
    tol : float, optional
        Integrator tolerance (heyoka ``tol`` or scipy ``rtol``).
    damping : float
        Linear viscous damping rate of the bob, ``0 <= damping < 0.1``: adds
        ``-2 damping (vx, vy)`` to the accelerations, so a small oscillation
        decays as ``exp(-damping t)``. Default 0 (the paper's conservative
        models); with damping the energy is no longer conserved.

    Returns
    -------
    Trajectory

    Raises
    ------
    ValueError
        For any invalid input; the message names the parameter and its range.
    IntegrationError
        If the integrator stops before ``t_max``.

    Examples
    --------
    >>> import pendulum
    >>> traj = pendulum.simulate(0.01, 0.04, 0.08, t_max=100.0)
    >>> traj.x[0], traj.y[0]
    (0.04, 0.08)
    """
    m, kappa, gamma, damping, x0, y0, vx0, vy0, grid, state0, backend = _prepare(
        kappa, x0, y0, t_max, n, model, gamma, vx0, vy0, backend, rod_start, damping
    )
    tol = _tol(backend, tol)
    run = _heyoka if backend == "heyoka" else _scipy
    out = run(m, state0, kappa, gamma, damping, grid, tol)
    traj = _trajectory(out, m, model, kappa, gamma, damping, x0, y0, vx0, vy0, grid, backend, tol)
    return _check_energy(traj)


#: An undamped run whose relative energy drift exceeds this is rejected.
#: Healthy runs drift by ~1e-14 (heyoka) or ~1e-11 (scipy).
MAX_ENERGY_DRIFT = 1e-6


def _check_energy(traj: Trajectory) -> Trajectory:
    """Reject a run that silently lost accuracy (e.g. a singular chart)."""
    if traj.damping != 0:
        return traj
    drift = traj.energy_drift()
    if not drift < MAX_ENERGY_DRIFT:
        r2 = float(np.max(traj.x**2 + traj.y**2))
        hint = (
            f"; the bob came within {1 - r2:.1e} of x**2 + y**2 = 1, where the exact "
            "model's coordinates are singular"
            if traj.model == "exact" and r2 > 0.99
            else ""
        )
        raise IntegrationError(
            f"the integration lost accuracy: relative energy drift {drift:.1e} exceeds "
            f"{MAX_ENERGY_DRIFT:.0e}{hint}. Use smaller release amplitudes or velocities."
        )
    return traj


def _simulate_kw(kw):
    return simulate(**kw)


def simulate_many(
    kappa,
    x0,
    y0,
    t_max: float,
    n: int | None = None,
    model: str = "reduced",
    gamma=DEFAULT_GAMMA,
    vx0=0.0,
    vy0=0.0,
    backend: str = "auto",
    *,
    rod_start: str = "slow",
    tol: float | None = None,
    damping: float = 0.0,
    workers: int | None = None,
    progress: bool = False,
) -> list[Trajectory]:
    """Integrate a sweep of trajectories in parallel.

    ``kappa``, ``x0``, ``y0``, ``gamma``, ``vx0`` and ``vy0`` broadcast
    against each other; ``t_max`` and ``n`` are shared. The heyoka backend
    runs copies of the compiled integrator on a thread pool (heyoka releases
    the GIL); the scipy backend uses a process pool.

    Parameters
    ----------
    workers : int, optional
        Number of threads/processes, default ``os.cpu_count()``.
    progress : bool
        Show a progress bar (tqdm) while the sweep runs.

    Returns
    -------
    list of Trajectory
        In the (flattened, C-order) order of the broadcast inputs.

    See Also
    --------
    simulate : the meaning of every other parameter.
    """
    arrays = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (kappa, x0, y0, gamma, vx0, vy0))
    )
    cases = [
        dict(
            kappa=float(k),
            x0=float(a),
            y0=float(b),
            t_max=t_max,
            n=n,
            model=model,
            gamma=float(g),
            vx0=float(u),
            vy0=float(v),
            backend=backend,
            rod_start=rod_start,
            tol=tol,
            damping=damping,
        )
        for k, a, b, g, u, v in zip(*(arr.ravel() for arr in arrays), strict=True)
    ]
    if not cases:
        return []
    prepared = [
        _prepare(
            c["kappa"],
            c["x0"],
            c["y0"],
            t_max,
            n,
            model,
            c["gamma"],
            c["vx0"],
            c["vy0"],
            backend,
            rod_start,
            damping,
        )
        for c in cases
    ]  # validate everything before starting any work
    resolved = prepared[0][-1]
    workers = workers or os.cpu_count() or 1
    bar = _progress_bar(len(cases), progress)
    results: list[Trajectory] = [None] * len(cases)  # type: ignore[list-item]
    if resolved == "heyoka":
        tol_ = _tol("heyoka", tol)
        local = threading.local()

        def work(i):
            m, kap, gam, dam, a, b, u, v, grid, state0, _ = prepared[i]
            cache = getattr(local, "cache", None)
            if cache is None:
                cache = local.cache = {}
            key = _ta_key(m, tol_, dam != 0)
            if key not in cache:
                ta, lock = _compiled(m, tol_, dam != 0)
                with lock:
                    cache[key] = copy.deepcopy(ta)
            out = _run_heyoka(cache[key], state0, kap, gam, dam, grid)
            return _check_energy(
                _trajectory(out, m, model, kap, gam, dam, a, b, u, v, grid, "heyoka", tol_)
            )

        with ThreadPoolExecutor(max_workers=workers) as pool:
            futures = [pool.submit(work, i) for i in range(len(cases))]
            for i, f in enumerate(futures):
                results[i] = f.result()
                bar.update(1)
    else:
        if workers == 1 or len(cases) == 1:
            for i, c in enumerate(cases):
                results[i] = simulate(**c)
                bar.update(1)
        else:
            with ProcessPoolExecutor(max_workers=workers) as pool:
                for i, traj in enumerate(pool.map(_simulate_kw, cases)):
                    results[i] = traj
                    bar.update(1)
    bar.close()
    return results


class _NoBar:
    def update(self, k):
        pass

    def close(self):
        pass


def _progress_bar(total, enabled):
    if not enabled:
        return _NoBar()
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover
        return _NoBar()
    return tqdm(total=total, desc="simulating", unit="run")
