"""Integrating the models: a fast heyoka backend and a portable scipy one.

:func:`simulate` integrates one trajectory; :func:`pendulum.batch.simulate_many` runs a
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

Limits
------
Every run is checked before any work starts: its record must fit in
:data:`MAX_RECORD_BYTES`, a 3-DOF run may span at most
:data:`MAX_ROD_PERIODS` periods of the fast rod mode (whose frequency grows
like ``kappa**-0.5``), and no run may be estimated to take longer than
:data:`MAX_ESTIMATED_SECONDS`. Every run is checked after it ends: the energy
balance, including the work done by damping, must hold to
:data:`MAX_ENERGY_DRIFT`. Ctrl-C stops :func:`simulate` and
:func:`simulate_many` on both backends within a fraction of a second.
"""

from __future__ import annotations

import math
import sys
import threading
import time
from dataclasses import dataclass

import numpy as np

from ._checks import check_finite, check_gamma, check_int, check_kappa, plain
from .models import Model, damped_rhs, float_rhs, get_model, model_names
from .records import Trajectory

__all__ = [
    "simulate",
    "available_backends",
    "default_backend",
    "estimate_cost",
    "rod_frequency",
    "IntegrationError",
    "DEFAULT_GAMMA",
    "TOL_MIN",
    "STEP_FACTOR",
    "MAX_ROD_START",
    "SAMPLES_PER_UNIT_TIME",
    "MAX_RECORD_BYTES",
    "MAX_ROD_PERIODS",
    "MAX_ESTIMATED_SECONDS",
    "MAX_ENERGY_DRIFT",
]

#: Default rod-to-bob mass ratio ``gamma = M*/m`` for the ``rod``/``exact`` models.
DEFAULT_GAMMA = 0.1
#: Default sampling density: ``n = ceil(4 t_max) + 1`` (25 samples per period).
SAMPLES_PER_UNIT_TIME = 4
#: Default scipy tolerances.
SCIPY_RTOL = 1e-12
SCIPY_ATOL = 1e-14
#: A run whose arrays would take more memory than this (bytes) is refused
#: before anything is allocated.
MAX_RECORD_BYTES = 2**30
#: A 3-DOF run may span at most this many periods of the fast rod mode.
MAX_ROD_PERIODS = 2e6
#: A run estimated (by :func:`estimate_cost`) to take longer is refused.
MAX_ESTIMATED_SECONDS = 600.0
#: A run whose relative energy balance (energy plus the work dissipated by
#: damping) is off by more than this is rejected. Healthy runs drift by
#: ~1e-14 (heyoka) or ~1e-11 (scipy).
MAX_ENERGY_DRIFT = 1e-6
#: Smallest ``tol`` accepted, by backend. heyoka: machine epsilon, its default;
#: a smaller tolerance cannot be honoured in double precision, and heyoka raises
#: the Taylor order with it (about 350 at 1e-300: minutes for ten time units).
#: scipy: ``1e-13``, the tightest relative tolerance DOP853 holds in double
#: precision here (scipy itself raises ``rtol`` below ``100 eps``).
TOL_MIN = {"heyoka": float(np.finfo(float).eps), "scipy": 1e-13}
#: A run stops with an :class:`IntegrationError` when it takes more than this
#: many times its estimated cost: Taylor steps on heyoka (:func:`estimate_cost`'s
#: ``steps``; the step count is what the seconds follow), wall-clock seconds on
#: scipy (at least :data:`_SCIPY_MIN_BUDGET` seconds).
STEP_FACTOR = 20.0
#: ``rod_start="slow"`` starts the rod's end at ``X0 = kappa/(1 - kappa) x0``; a
#: start at ``|X0| >= MAX_ROD_START`` string lengths (``kappa`` near 1) is
#: refused: it is far outside the small deflections of the rod's linear spring,
#: and such runs ran for minutes before failing.
MAX_ROD_START = 1.0

_BACKENDS = ("auto", "heyoka", "scipy")
#: Models whose height is the exact sphere, singular at x**2 + y**2 = 1; scipy
#: stops when 1 - x**2 - y**2 falls below _SINGULAR_W.
_SPHERICAL = ("exact", "sphere")
_SINGULAR_W = 1e-6
_ROD_STARTS = ("slow", "rest")
#: Measured cost on an idle 2-core machine: seconds per unit of time (2-D
#: models) and per period of the fast rod mode (3-DOF models).
_SECONDS_PER_TIME = {"heyoka": 2e-6, "scipy": 5e-4}
_SECONDS_PER_ROD_PERIOD = {"heyoka": 2e-6, "scipy": 2e-3}
#: Measured heyoka steps (tol = eps) per unit of time (2-D: 0.8 to 3.2; 3-DOF: 10
#: to 26 besides those of the rod mode) and per period of the fast rod mode (3 to
#: 4), with margin; and the smallest step budget of any run.
_STEPS_PER_TIME = {False: 4.0, True: 30.0}
_STEPS_PER_ROD_PERIOD = 5.0
_MIN_STEPS = 100_000
#: The smallest wall-clock budget of a scipy run (seconds).
_SCIPY_MIN_BUDGET = 30.0
#: heyoka runs estimated to take longer than this check for Ctrl-C between steps.
_CALLBACK_SECONDS = 0.05

#: heyoka is optional (Linux wheels only) and imported on first use: importing
#: it takes seconds and loads SymPy, which ``import pendulum`` and the numeric
#: theories should not pay for. ``[module or None, error message or None]``.
_HEYOKA: list = []


def _heyoka_module():
    """The heyoka module, imported once on first use; ``None`` where it does not import.

    A Ctrl-C (or any other ``BaseException`` that is not an ``Exception``) during the
    first import is not an answer about heyoka: nothing is cached, the modules that the
    interrupted import left half-initialised (heyoka's, SymPy's) are dropped from
    ``sys.modules``, and the ``KeyboardInterrupt`` propagates; the next call imports again.
    """
    if not _HEYOKA:
        with _HEYOKA_LOCK:
            if not _HEYOKA:
                before = set(sys.modules)
                try:
                    import heyoka

                    _HEYOKA[:] = [heyoka, None]
                except Exception as exc:  # pragma: no cover - exercised with heyoka hidden
                    _HEYOKA[:] = [None, f"{type(exc).__name__}: {exc}"]
                except BaseException:
                    for name in set(sys.modules) - before:
                        sys.modules.pop(name, None)
                    raise
    return _HEYOKA[0]


_HEYOKA_LOCK = threading.Lock()


class IntegrationError(RuntimeError):
    """The integrator stopped before reaching ``t_max``, or lost accuracy.

    Raised instead of returning truncated or inaccurate data.
    """


def available_backends() -> tuple[str, ...]:
    """Backends that work in this process, fastest first.

    ``("heyoka", "scipy")`` where heyoka imports (the optional extra ``fast``: heyoka has
    wheels for Linux only), ``("scipy",)`` elsewhere: every function then runs on the
    ``scipy.integrate.solve_ivp`` fallback, with the same results to the tolerance asked for.
    """
    return ("heyoka", "scipy") if _heyoka_module() is not None else ("scipy",)


def default_backend() -> str:
    """The backend ``backend="auto"`` resolves to."""
    return available_backends()[0]


# --------------------------------------------------------- the problem
@dataclass(frozen=True)
class Run:
    """One validated integration problem: everything a backend needs."""

    name: str  # public model name
    model: Model  # the variant integrated (rigid support at kappa = 0)
    kappa: float
    gamma: float
    damping: float
    x0: float
    y0: float
    vx0: float
    vy0: float
    t_max: float
    n: int
    state0: list
    backend: str
    tol: float

    @property
    def grid(self) -> np.ndarray:
        """The ``n`` sample times on ``[0, t_max]`` (built on demand: a run pickles small)."""
        return np.linspace(0.0, self.t_max, self.n)

    @property
    def damped(self) -> bool:
        return self.damping != 0

    @property
    def where(self) -> str:
        """The point, for messages."""
        return (
            f"model={self.name!r}, kappa={plain(self.kappa)}, x0={plain(self.x0)}, "
            f"y0={plain(self.y0)}"
        )


def _resolve_backend(backend) -> str:
    if not isinstance(backend, str) or backend not in _BACKENDS:
        raise ValueError(
            f"backend must be one of {', '.join(map(repr, _BACKENDS))}; got {plain(backend)}"
        )
    if backend == "auto":
        return default_backend()
    if backend == "heyoka" and _heyoka_module() is None:
        raise ValueError(
            f"backend='heyoka' is not available here ({_HEYOKA[1]}); "
            "use backend='scipy' or backend='auto'"
        )
    return backend


def _tol(backend: str, tol) -> float:
    if tol is None:
        return float(np.finfo(float).eps) if backend == "heyoka" else SCIPY_RTOL
    tol = check_finite("tol", tol)
    if not 0 < tol < 1e-3:
        raise ValueError(f"tol must satisfy 0 < tol < 1e-3; got {plain(tol)}")
    if tol < TOL_MIN[backend]:
        why = (
            "machine epsilon: a tighter tolerance cannot be met in double precision, and "
            "heyoka would raise its Taylor order (about 350 at 1e-300) and run for minutes"
            if backend == "heyoka"
            else "the tightest relative tolerance DOP853 holds in double precision"
        )
        raise ValueError(
            f"tol must satisfy tol >= {TOL_MIN[backend]:.3g} on the {backend} backend ({why}); "
            f"got {plain(tol)}. Leave tol=None for the backend's most accurate default"
        )
    return tol


def rod_frequency(kappa: float, gamma: float) -> float:
    """Angular frequency of the fast rod mode of the linearised 3-DOF model.

    The larger root of ``gamma w**4 - (1/kappa + 1 + gamma) w**2 + 1/kappa = 0``
    (the characteristic equation of the paper's Eq. (9), ``eq:generating
    equations``), about ``1/sqrt(gamma kappa)`` at small ``kappa``.
    """
    b = 1 / kappa + 1 + gamma
    disc = math.sqrt(max(b * b - 4 * gamma / kappa, 0.0))
    return math.sqrt((b + disc) / (2 * gamma))


def estimate_cost(model: str, kappa: float, gamma: float, t_max: float, backend: str) -> dict:
    """Estimated cost of one run: fast rod periods, seconds.

    The seconds are measured rates on an idle two-core machine, so only an
    order of magnitude; the limits :data:`MAX_ROD_PERIODS` and
    :data:`MAX_ESTIMATED_SECONDS` are applied to these numbers.
    """
    m = get_model(model, kappa=kappa)
    periods = t_max * rod_frequency(kappa, gamma) / (2 * math.pi) if m.has_rod else 0.0
    seconds = t_max * _SECONDS_PER_TIME[backend] + periods * _SECONDS_PER_ROD_PERIOD[backend]
    steps = t_max * _STEPS_PER_TIME[m.has_rod] + periods * _STEPS_PER_ROD_PERIOD
    return {"rod_periods": periods, "seconds": seconds, "steps": steps}


def _step_budget(run) -> int:
    """Most heyoka steps a run may take: :data:`STEP_FACTOR` times the estimate."""
    steps = estimate_cost(run.name, run.kappa, run.gamma, run.t_max, "heyoka")["steps"]
    return int(min(max(STEP_FACTOR * steps, _MIN_STEPS), 2**62))


def _check_cost(name, m: Model, kappa, gamma, t_max, n, backend, damped):
    """Refuse, before any allocation, runs too large or too long to finish."""
    dim = m.dim + (1 if damped else 0)
    nbytes = 8 * n * (2 * dim + 2)  # grid, integrator output and its copy, Trajectory
    if nbytes > MAX_RECORD_BYTES:
        raise ValueError(
            f"n = {n} samples of the {name} model need about {nbytes / 2**30:.3g} GiB, more "
            f"than the limit MAX_RECORD_BYTES = {MAX_RECORD_BYTES / 2**30:.3g} GiB: pass a "
            f"smaller n (at most {MAX_RECORD_BYTES // (8 * (2 * dim + 2))}) or a shorter t_max"
        )
    cost = estimate_cost(name, kappa, gamma, t_max, backend)
    if cost["rod_periods"] > MAX_ROD_PERIODS:
        w = rod_frequency(kappa, gamma)
        t_ok = MAX_ROD_PERIODS * 2 * math.pi / w
        raise ValueError(
            f"model={name!r} at kappa = {plain(kappa)} carries a fast rod mode of frequency "
            f"{w:.3g} (about 1/sqrt(gamma kappa)): t_max = {plain(t_max)} spans "
            f"{cost['rod_periods']:.3g} of its periods, estimated {cost['seconds']:.3g} s on "
            f"{backend}; the limit is MAX_ROD_PERIODS = {MAX_ROD_PERIODS:.3g} periods "
            f"(t_max <= {t_ok:.4g} at this kappa). At small kappa the rod follows the bob: use "
            "model='reduced' or model='sphere', whose error is O(kappa)"
        )
    if cost["seconds"] > MAX_ESTIMATED_SECONDS:
        raise ValueError(
            f"model={name!r} to t_max = {plain(t_max)} on {backend} is estimated to take "
            f"{cost['seconds']:.3g} s, more than the limit MAX_ESTIMATED_SECONDS = "
            f"{MAX_ESTIMATED_SECONDS:g} s: use a shorter t_max"
            + (" or backend='heyoka'" if backend == "scipy" else "")
        )


def prepare(
    kappa, x0, y0, t_max, *, n, model, gamma, vx0, vy0, backend, rod_start, damping, tol
) -> Run:
    """Validate every input, check the cost, and bundle what the integrators need."""
    names = model_names()
    if not isinstance(model, str) or model not in names:
        raise ValueError(f"model must be one of {', '.join(map(repr, names))}; got {plain(model)}")
    kappa = check_kappa(kappa)
    gamma = check_gamma(gamma)
    x0, y0 = check_finite("x0", x0), check_finite("y0", y0)
    vx0, vy0 = check_finite("vx0", vx0), check_finite("vy0", vy0)
    damping = check_finite("damping", damping)
    if not 0 <= damping < 0.1:
        raise ValueError(f"damping must satisfy 0 <= damping < 0.1; got {plain(damping)}")
    t_max = check_finite("t_max", t_max)
    if t_max <= 0:
        raise ValueError(f"t_max must satisfy t_max > 0; got {plain(t_max)}")
    if n is None:
        n_float = SAMPLES_PER_UNIT_TIME * t_max
        n = int(math.ceil(n_float)) + 1 if n_float < 2**62 else 2**62
    else:
        n = check_int("n", n, minimum=2, meaning="number of samples")
    if rod_start not in _ROD_STARTS:
        raise ValueError(f"rod_start must be one of {_ROD_STARTS}; got {plain(rod_start)}")
    if model in ("exact", "sphere") and x0 * x0 + y0 * y0 >= 1:
        raise ValueError(
            f"the {model} model needs the bob below the suspension: x0**2 + y0**2 < 1; "
            f"got x0={plain(x0)}, y0={plain(y0)}"
        )
    backend = _resolve_backend(backend)
    tol = _tol(backend, tol)
    m = get_model(model, kappa=kappa)
    _check_cost(model, m, kappa, gamma, t_max, n, backend, damping != 0)
    if m.has_rod:
        r = kappa / (1 - kappa) if rod_start == "slow" else 0.0
        if max(abs(r * x0), abs(r * vx0)) >= MAX_ROD_START:
            raise ValueError(
                f"rod_start='slow' would start the rod's end at X0 = kappa/(1 - kappa) x0 = "
                f"{r * x0:.3g} (velocity {r * vx0:.3g}) at kappa = {float(kappa)!r}: "
                f"|X0| >= MAX_ROD_START = {MAX_ROD_START:g} string lengths, far outside the "
                "rod's small deflections. Use rod_start='rest' (the rod starts undeflected), "
                "or a smaller x0 or kappa"
            )
        state0 = [x0, y0, r * x0, vx0, vy0, r * vx0]
    else:
        state0 = [x0, y0, vx0, vy0]
    if damping != 0:
        state0.append(0.0)  # the dissipated work W
    return Run(
        name=model,
        model=m,
        kappa=kappa,
        gamma=gamma,
        damping=damping,
        x0=x0,
        y0=y0,
        vx0=vx0,
        vy0=vy0,
        t_max=t_max,
        n=n,
        state0=state0,
        backend=backend,
        tol=tol,
    )


# ------------------------------------------------------------------ heyoka
_TA_CACHE: dict[tuple, object] = {}
_TA_LOCKS: dict[tuple, threading.Lock] = {}
_CACHE_LOCK = threading.Lock()


def ta_key(model: Model, tol: float, damped: bool) -> tuple:
    return (model.name, model.variables[2], tol, damped)  # variables tell rigid variants


def compiled(model: Model, tol: float, *, damped: bool = False):
    """The heyoka integrator for ``model``, compiled once per process.

    ``kappa``, ``gamma`` (and ``damping`` for the damped variant, whose state
    carries the dissipated work last) are runtime parameters ``par[0]``,
    ``par[1]``, ``par[2]``.
    """
    key = ta_key(model, tol, damped)
    with _CACHE_LOCK:
        ta = _TA_CACHE.get(key)
        if ta is None:
            _hy = _heyoka_module()
            names = model.variables + (("W",) if damped else ())
            syms = list(_hy.make_vars(*names))
            if damped:
                rhs = damped_rhs(model, syms, _hy.par[0], _hy.par[1], _hy.par[2], _hy.sqrt)
            else:
                rhs = model.rhs(syms, _hy.par[0], _hy.par[1], _hy.sqrt)
            ta = _hy.taylor_adaptive(list(zip(syms, rhs, strict=True)), [0.0] * len(syms), tol=tol)
            _TA_CACHE[key] = ta
            _TA_LOCKS[key] = threading.Lock()
        return ta, _TA_LOCKS[key]


class _Interrupted(Exception):
    """A sweep was stopped (Ctrl-C) while this run was integrating."""


def run_heyoka(ta, run: Run, *, stop: threading.Event | None = None):
    ta.time = 0.0
    ta.state[:] = run.state0
    ta.pars[:] = [run.kappa, run.gamma, run.damping][: len(ta.pars)]
    # A callback runs between Taylor steps: in the main thread it lets Python
    # raise KeyboardInterrupt; in a sweep's worker it stops on ``stop``. It
    # costs 10-25 % of the run, so only runs that may take a while get one;
    # shorter ones end before Ctrl-C could matter.
    kw = {}
    if (
        estimate_cost(run.name, run.kappa, run.gamma, run.t_max, "heyoka")["seconds"]
        > _CALLBACK_SECONDS
    ):
        if stop is None:
            kw["callback"] = lambda _ta: True
        else:
            kw["callback"] = lambda _ta: not stop.is_set()
    budget = _step_budget(run)
    res = ta.propagate_grid(run.grid, max_steps=budget, **kw)
    outcome, out = res[0], res[-1]
    if stop is not None and stop.is_set():
        raise _Interrupted
    if outcome == _heyoka_module().taylor_outcome.step_limit:
        raise IntegrationError(
            f"heyoka stopped at t = {ta.time:.6g} of {run.t_max:.6g} after {budget} steps, "
            f"STEP_FACTOR = {STEP_FACTOR:g} times the steps estimated for this run: the motion "
            "is far stiffer than the model's usual motion (a release near the edge of the "
            "model's domain, or kappa near 1)" + _rod_hint(run)
        )
    if outcome != _heyoka_module().taylor_outcome.time_limit:
        raise IntegrationError(
            f"heyoka stopped at t = {ta.time:.6g} of {run.t_max:.6g} with outcome {outcome}; "
            "the initial condition may leave the model's domain" + _rod_hint(run)
        )
    out = np.array(out, copy=True)
    if out.shape[0] != run.n or not np.all(np.isfinite(out)):
        raise IntegrationError("heyoka returned a truncated or non-finite trajectory")
    return out


def _rod_hint(run: Run) -> str:
    """For a rod started on its slow manifold: the hint that a start at rest may work."""
    if not run.model.has_rod or run.state0[2] == 0:
        return ""
    return (
        f". The rod started on its slow manifold (rod_start='slow', X0 = {run.state0[2]:.3g}); "
        "rod_start='rest' starts it undeflected and may stay in the domain"
    )


def _heyoka(run: Run):
    ta, lock = compiled(run.model, run.tol, damped=run.damped)
    with lock:
        return run_heyoka(ta, run)


# ------------------------------------------------------------------- scipy
class _OverBudget(Exception):
    """A scipy run exceeded its wall-clock budget (``args[0]`` is the time reached)."""


def _scipy(run: Run):
    from scipy.integrate import solve_ivp

    rtol = max(run.tol, 1e-13)
    grid = run.grid
    events = None
    if run.name in _SPHERICAL:
        # Stop at the singular chart r = 1 instead of creeping towards it with
        # ever smaller steps (that took tens of seconds before failing).
        def singular(t, s):
            return 1.0 - s[0] * s[0] - s[1] * s[1] - _SINGULAR_W

        singular.terminal = True
        events = singular
    f = float_rhs(run.model, run.kappa, run.gamma, damping=run.damping)
    budget = max(
        _SCIPY_MIN_BUDGET,
        STEP_FACTOR * estimate_cost(run.name, run.kappa, run.gamma, run.t_max, "scipy")["seconds"],
    )
    deadline = time.monotonic() + budget
    calls = [0]

    def rhs(t, s):
        calls[0] += 1
        if calls[0] % 4096 == 0 and time.monotonic() > deadline:
            raise _OverBudget(t)
        return f(t, s)

    try:
        sol = solve_ivp(
            rhs,
            (0.0, float(grid[-1])),
            np.asarray(run.state0, dtype=float),
            method="DOP853",
            t_eval=grid,
            rtol=rtol,
            atol=SCIPY_ATOL,
            events=events,
        )
    except _OverBudget as exc:
        raise IntegrationError(
            f"solve_ivp stopped at t = {exc.args[0]:.6g} of {run.t_max:.6g} after {budget:.3g} s, "
            f"STEP_FACTOR = {STEP_FACTOR:g} times the time estimated for this run: the motion "
            "is far stiffer than the model's usual motion (a release near the edge of the "
            "model's domain, or kappa near 1)" + _rod_hint(run)
        ) from None
    except (ZeroDivisionError, ValueError, OverflowError) as exc:  # math domain errors
        raise IntegrationError(
            f"solve_ivp failed ({type(exc).__name__}: {exc}); "
            "the trajectory left the model's domain"
        ) from None
    if sol.status == 1 and events is not None:
        raise IntegrationError(
            f"the bob reached x**2 + y**2 = 1 - {_SINGULAR_W:g} at t = {sol.t_events[0][0]:.6g}, "
            f"where the {run.name} model's coordinates are singular: the trajectory left the "
            "model's domain. Use smaller release amplitudes or velocities."
        )
    if sol.status != 0 or sol.y.shape[1] != len(grid):
        raise IntegrationError(
            f"solve_ivp stopped early (status {sol.status}): {sol.message}; "
            "the initial condition may leave the model's domain" + _rod_hint(run)
        )
    out = sol.y.T
    if not np.all(np.isfinite(out)):
        raise IntegrationError("solve_ivp returned a non-finite trajectory")
    return out


# --------------------------------------------------------------- interface
def to_trajectory(out: np.ndarray, run: Run) -> Trajectory:
    m = run.model
    cols = out.T
    dissipated = cols[m.dim] if run.damped else None
    if m.has_rod:
        x, y, X, vx, vy, vX = cols[: m.dim]
    else:
        x, y, vx, vy = cols[: m.dim]
        X = vX = np.zeros_like(x) if run.name in ("rod", "exact") else None
    return Trajectory(
        t=run.grid,
        x=x,
        y=y,
        vx=vx,
        vy=vy,
        X=X,
        vX=vX,
        model=run.name,
        kappa=run.kappa,
        gamma=run.gamma,
        x0=run.x0,
        y0=run.y0,
        vx0=run.vx0,
        vy0=run.vy0,
        backend=run.backend,
        tol=run.tol,
        damping=run.damping,
        dissipated=dissipated,
    )


def check_energy(traj: Trajectory) -> Trajectory:
    """Reject a run that silently lost accuracy (e.g. a singular chart).

    For a damped run the balance includes the work the damping dissipated
    (integrated alongside the state), so the check is never skipped.
    """
    drift = traj.energy_drift()
    if not drift < MAX_ENERGY_DRIFT:
        r2 = float(np.max(traj.x**2 + traj.y**2))
        hint = (
            f"; the bob came within {1 - r2:.1e} of x**2 + y**2 = 1, where the {traj.model} "
            "model's coordinates are singular"
            if traj.model in ("exact", "sphere") and r2 > 0.99
            else ""
        )
        what = "energy balance (with the dissipated work)" if traj.damping else "energy drift"
        raise IntegrationError(
            f"the integration lost accuracy: relative {what} {drift:.1e} exceeds "
            f"{MAX_ENERGY_DRIFT:.0e}{hint}. Use smaller release amplitudes or velocities."
        )
    return traj


def integrate(run: Run) -> Trajectory:
    out = _heyoka(run) if run.backend == "heyoka" else _scipy(run)
    return check_energy(to_trajectory(out, run))


def simulate(
    kappa: float,
    x0: float,
    y0: float,
    t_max: float,
    *,
    n: int | None = None,
    model: str = "reduced",
    gamma: float = DEFAULT_GAMMA,
    vx0: float = 0.0,
    vy0: float = 0.0,
    backend: str = "auto",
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
        Default ``ceil(4 t_max) + 1``. Keyword-only, like every option below.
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
        manifold ``X0 = kappa/(1-kappa) x0`` (the paper's Eq. (16),
        ``eq:equivalent X``) so that the fast rod mode is not rung; ``"rest"``
        starts it undeflected.
    tol : float, optional
        Integrator tolerance (heyoka ``tol`` or scipy ``rtol``).
    damping : float
        Linear viscous damping rate of the bob, ``0 <= damping < 0.1``: adds
        ``-2 damping (vx, vy)`` to the accelerations, so a small oscillation
        decays as ``exp(-damping t)``. Default 0 (the paper's conservative
        models). With damping the integrator also integrates the dissipated
        work (``Trajectory.dissipated``), and the accuracy check holds the
        energy plus that work constant.

    Returns
    -------
    Trajectory

    Raises
    ------
    ValueError
        For any invalid input (the message names the parameter and its
        range), and, before any work, for a run beyond the limits
        :data:`MAX_RECORD_BYTES`, :data:`MAX_ROD_PERIODS` (tiny ``kappa`` in
        the 3-DOF models) or :data:`MAX_ESTIMATED_SECONDS`.
    IntegrationError
        If the integrator stops before ``t_max`` or the energy balance is
        off by more than :data:`MAX_ENERGY_DRIFT`.

    Examples
    --------
    >>> import pendulum
    >>> traj = pendulum.simulate(0.01, 0.04, 0.08, t_max=100.0)
    >>> traj.x[0], traj.y[0]
    (0.04, 0.08)
    """
    run = prepare(
        kappa,
        x0,
        y0,
        t_max,
        n=n,
        model=model,
        gamma=gamma,
        vx0=vx0,
        vy0=vy0,
        backend=backend,
        rod_start=rod_start,
        damping=damping,
        tol=tol,
    )
    return integrate(run)
