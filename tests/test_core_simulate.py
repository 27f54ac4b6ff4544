"""simulate(): conservation laws, symmetries, analytic limits, backends, bad input."""

import math

import numpy as np
import pytest
from conftest import DEFAULT_BACKEND, HAS_HEYOKA, requires_heyoka

import pendulum
from pendulum import simulate, simulate_many
from pendulum.simulation import IntegrationError

#: Every test here integrates: run again on the scipy fallback (make test-no-heyoka).
pytestmark = pytest.mark.simulates

# ---------------------------------------------------------------- energy


ON_SCIPY = DEFAULT_BACKEND == "scipy"
#: The 3-DOF models carry the fast rod mode (omega' ~ 30): on the scipy
#: fallback they take minutes per 1e4 time units, so fallback runs use
#: shorter horizons and skip the long rod comparisons (which the heyoka run
#: and the backend-agreement tests cover).
slow_on_scipy = pytest.mark.skipif(
    ON_SCIPY, reason="long rod-model run: minutes on the scipy fallback (covered with heyoka)"
)


def _horizon(model, heyoka, scipy_3dof, scipy_2d=None):
    if not ON_SCIPY:
        return heyoka
    return scipy_3dof if model in ("rod", "exact") else (scipy_2d or heyoka)


@pytest.mark.parametrize("model", ["linear", "reduced", "rod", "exact"])
def test_energy_is_conserved(model):
    """Relative energy drift below 1e-10 over t = 1e4 on heyoka.

    Measured over 1e4: heyoka ~1e-14 for every model. The scipy fallback
    (DOP853, rtol 1e-12) drifts ~1e-11 (reduced) to ~1e-10 (linear) over 1e4
    and ~1e-12 for rod/exact over 300: it is held to 5e-10.
    """
    traj = simulate(0.01, 0.1, 0.2, _horizon(model, 1e4, 300.0), model=model)
    assert traj.energy_drift() < (5e-10 if ON_SCIPY else 1e-10)


def test_energy_is_not_conserved_with_damping():
    traj = simulate(0.01, 0.1, 0.2, 200.0, damping=0.01)
    e = traj.energy()
    assert e[-1] < 0.05 * e[0]  # ~ exp(-2 * 0.01 * 200) = 0.018
    assert np.all(np.diff(e) <= 1e-15)  # dissipation never adds energy


# ------------------------------------------------------------- backends


@requires_heyoka
@pytest.mark.parametrize("model", ["reduced", "linear"])
def test_heyoka_and_scipy_agree(model):
    """Both backends give the same trajectory to 1e-8 over t = 2000."""
    a = simulate(0.01, 0.1, 0.2, 2000.0, model=model, backend="heyoka")
    b = simulate(0.01, 0.1, 0.2, 2000.0, model=model, backend="scipy")
    assert a.backend == "heyoka" and b.backend == "scipy"
    for k in ("x", "y", "vx", "vy"):
        assert np.max(np.abs(getattr(a, k) - getattr(b, k))) < 1e-8


@requires_heyoka
@pytest.mark.parametrize("model", ["rod", "exact"])
def test_heyoka_and_scipy_agree_with_rod(model):
    a = simulate(0.02, 0.1, 0.2, 150.0, model=model, backend="heyoka")
    b = simulate(0.02, 0.1, 0.2, 150.0, model=model, backend="scipy")
    for k in ("x", "y", "X"):
        assert np.max(np.abs(getattr(a, k) - getattr(b, k))) < 1e-9


@requires_heyoka
def test_each_model_is_compiled_once():

    from pendulum.simulation import _TA_CACHE

    simulate(0.01, 0.04, 0.08, 10.0)
    before = dict(_TA_CACHE)
    simulate(0.05, 0.03, 0.01, 20.0)  # other parameters: same integrator
    assert _TA_CACHE.keys() == before.keys()
    assert all(_TA_CACHE[k] is before[k] for k in before)


def test_simulate_many_matches_simulate():
    kappas = [0.01, 0.03, 0.05]
    many = simulate_many(kappas, 0.04, 0.08, 300.0, workers=2)
    assert [t.kappa for t in many] == kappas
    for k, tm in zip(kappas, many, strict=True):
        single = simulate(k, 0.04, 0.08, 300.0)
        assert np.max(np.abs(tm.x - single.x)) < 1e-13
        assert np.max(np.abs(tm.y - single.y)) < 1e-13


def test_simulate_many_broadcasts():
    many = simulate_many(0.02, [0.01, 0.02], [[0.02], [0.04]], 50.0)
    assert len(many) == 4
    assert [(t.x0, t.y0) for t in many] == [
        (0.01, 0.02),
        (0.02, 0.02),
        (0.01, 0.04),
        (0.02, 0.04),
    ]


# ----------------------------------------------------------- symmetries


@pytest.mark.parametrize("model", ["reduced", "rod", "exact"])
def test_mirror_symmetry_in_x(model):
    """x0 -> -x0 mirrors x (and X) and leaves y unchanged."""
    t_max = _horizon(model, 500.0, 100.0)
    a = simulate(0.02, 0.08, 0.15, t_max, model=model)
    b = simulate(0.02, -0.08, 0.15, t_max, model=model)
    assert np.max(np.abs(a.x + b.x)) < 1e-12
    assert np.max(np.abs(a.y - b.y)) < 1e-12
    if a.X is not None:
        assert np.max(np.abs(a.X + b.X)) < 1e-12


def test_mirror_symmetry_in_y():
    a = simulate(0.02, 0.08, 0.15, 500.0)
    b = simulate(0.02, 0.08, -0.15, 500.0)
    assert np.max(np.abs(a.x - b.x)) < 1e-12
    assert np.max(np.abs(a.y + b.y)) < 1e-12


# ---------------------------------------------------------------- kappa = 0


@pytest.mark.parametrize("model", ["reduced", "exact", "rod"])
def test_kappa_zero_released_from_rest_stays_planar(model):
    traj = simulate(0.0, 0.05, 0.1, _horizon(model, 1e4, 1000.0, 3000.0), model=model)
    assert np.max(np.abs(traj.angular_momentum())) < 1e-10
    mod = pendulum.modulation(traj)
    assert mod.period is None
    assert abs(mod.delta_sigma) < 1e-9
    assert mod.sigma_x_side is None and mod.sigma_y_side is None


# ------------------------------------------------------------ analytic limits


def test_linear_model_matches_cosines():
    kappa, x0, y0 = 0.05, 0.3, -0.2
    traj = simulate(kappa, x0, y0, 500.0, model="linear")
    w = math.sqrt(1 - kappa)
    assert np.max(np.abs(traj.x - x0 * np.cos(w * traj.t))) < 1e-10
    assert np.max(np.abs(traj.y - y0 * np.cos(traj.t))) < 1e-10
    assert np.max(np.abs(traj.vx + x0 * w * np.sin(w * traj.t))) < 1e-10


def test_linear_model_with_initial_velocity():
    traj = simulate(0.0, 0.0, 0.0, 100.0, model="linear", vx0=0.1, vy0=0.2)
    assert np.max(np.abs(traj.x - 0.1 * np.sin(traj.t))) < 1e-11
    assert np.max(np.abs(traj.y - 0.2 * np.sin(traj.t))) < 1e-11


def test_reduced_model_small_amplitude_frequency():
    """Planar x-oscillation of tiny amplitude runs at sqrt(1 - kappa)."""
    kappa = 0.04
    traj = simulate(kappa, 1e-4, 0.0, 2000.0)
    lines = pendulum.peaks(traj.x, traj.dt, n=1)
    assert lines.frequency[0] == pytest.approx(math.sqrt(1 - kappa), abs=1e-8)


def test_exact_model_at_kappa_zero_is_the_spherical_pendulum():
    """Planar swing of the exact model is a plane pendulum: compare its
    period with the complete elliptic integral T = 4 K(sin^2(theta0/2))."""
    from scipy.special import ellipk

    a = 0.5  # x = sin(theta) for a planar swing in the exact geometry
    theta0 = math.asin(a)
    period = 4 * ellipk(math.sin(theta0 / 2) ** 2)
    traj = simulate(0.0, a, 0.0, 40 * period, n=40001, model="exact")
    lines = pendulum.peaks(traj.x, traj.dt, n=1)
    assert lines.frequency[0] == pytest.approx(2 * math.pi / period, rel=1e-9)


# ------------------------------------------------------------------- rod


@slow_on_scipy
def test_rod_follows_the_slow_manifold():
    """X = kappa/(1-kappa) x (eq:equivalent X) when started on it.

    At small amplitude the residual is about 2 % of the rod's swing: half a
    faintly rung fast mode, half the O(kappa) error of the first-order ratio.
    The nonlinear terms add a part that grows as the amplitude squared
    (the rod deflects as -kappa times the bob's full acceleration).
    """
    kappa = 0.01
    ratio = kappa / (1 - kappa)

    def residual(alpha):
        traj = simulate(kappa, alpha, 2 * alpha, 2000.0, model="rod")
        return np.max(np.abs(traj.X - ratio * traj.x)) / (ratio * np.max(np.abs(traj.x)))

    small, large = residual(0.01), residual(0.1)
    assert small < 0.03
    # Growth with amplitude is quadratic: 10x the amplitude adds ~100x a^2 term.
    assert 0.02 < large - small < 0.08


@slow_on_scipy
def test_rod_linear_frequency_is_the_slow_root_of_the_characteristic_equation():
    """Small-amplitude x-frequency of the rod model = sqrt(-lambda_-^2), the exact
    slow root of gamma kappa L^2 + (1 + kappa + kappa gamma) L + 1 = 0
    (L = lambda^2, dimensionless form of the paper's characteristic equation)."""
    a = 1e-3
    for kappa, gamma in [(0.01, 0.05), (0.02, 0.2)]:
        traj = simulate(kappa, a, 0.0, 3000.0, model="rod", gamma=gamma)
        A, B = gamma * kappa, 1 + kappa + kappa * gamma
        slow = math.sqrt(-(-B + math.sqrt(B * B - 4 * A)) / (2 * A))
        measured = pendulum.peaks(traj.x, traj.dt, n=1).frequency[0]
        # Residual: the amplitude shift of the frequency, about a^2/4 = 2.5e-7.
        assert measured == pytest.approx(slow, abs=5e-7)


@slow_on_scipy
def test_rod_model_agrees_with_reduced():
    """'No observable difference' (the paper): the modulation agrees to ~2 %.

    The reduced model's azimuthal frequency sqrt(1 - kappa) is the first-order
    root; the rod model's differs at O(kappa^2), which shifts sigma_x by
    ~0.45 kappa^2 and T = pi/|delta sigma| by a couple of per cent.
    """
    kappa = 0.01
    rod = simulate(kappa, 0.1, 0.2, 5000.0, model="rod")
    red = simulate(kappa, 0.1, 0.2, 5000.0)
    m_rod, m_red = pendulum.modulation(rod), pendulum.modulation(red)
    # Second order in kappa (measured ~1.1 kappa^2 at this amplitude).
    assert abs(m_rod.sigma_x - m_red.sigma_x) < 2 * kappa**2
    assert abs(m_rod.sigma_y - m_red.sigma_y) < 2 * kappa**2
    assert m_rod.period == pytest.approx(m_red.period, rel=0.03)
    assert m_rod.zeta_x == pytest.approx(m_red.zeta_x, rel=0.03)
    # Over the first modulation period the paths differ by under 5 % of the swing.
    first = rod.t < m_red.period
    assert np.max(np.abs(rod.x - red.x)[first]) < 0.05 * 0.2


@slow_on_scipy
def test_rod_and_reduced_differ_at_second_order_in_kappa():
    """sigma_x(rod) - sigma_x(reduced) scales as kappa^2 (independent of amplitude)."""
    diffs = []
    for kappa in (0.005, 0.02):
        a = simulate(kappa, 1e-3, 0.0, 3000.0, model="rod", gamma=0.1)
        b = simulate(kappa, 1e-3, 0.0, 3000.0)
        fa = pendulum.peaks(a.x, a.dt, n=1).frequency[0]
        fb = pendulum.peaks(b.x, b.dt, n=1).frequency[0]
        diffs.append((fa - fb) / kappa**2)
    assert diffs[0] == pytest.approx(diffs[1], rel=0.05)


def test_rod_started_at_rest_rings_the_fast_mode():
    kappa, gamma = 0.01, 0.1
    slow = simulate(kappa, 0.01, 0.02, 50.0, n=20001, model="rod", gamma=gamma)
    rest = simulate(kappa, 0.01, 0.02, 50.0, n=20001, model="rod", gamma=gamma, rod_start="rest")
    assert rest.X[0] == 0.0
    ratio = kappa / (1 - kappa)
    dev_slow = np.max(np.abs(slow.X - ratio * slow.x))
    dev_rest = np.max(np.abs(rest.X - ratio * rest.x))
    assert dev_rest > 10 * dev_slow
    # ... at the fast frequency omega' of eq:two omegas (lambda_+).
    fast = pendulum.peaks(rest.X - ratio * rest.x, rest.dt, n=1).frequency[0]
    assert fast == pytest.approx(math.sqrt((1 + kappa) / (gamma * kappa)), rel=0.05)


# ------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(kappa=-0.1), "kappa"),
        (dict(kappa=1.0), "kappa"),
        (dict(kappa=math.nan), "kappa"),
        (dict(x0=math.inf), "x0"),
        (dict(y0=math.nan), "y0"),
        (dict(vx0=math.nan), "vx0"),
        (dict(t_max=0.0), "t_max"),
        (dict(t_max=-5.0), "t_max"),
        (dict(t_max=math.inf), "t_max"),
        (dict(n=1), "n"),
        (dict(n=2.5), "n"),
        (dict(model="cone"), "model"),
        (dict(backend="fortran"), "backend"),
        (dict(gamma=0.0, model="rod"), "gamma"),
        (dict(model="exact", x0=0.8, y0=0.6), "x0"),
        (dict(damping=-0.01), "damping"),
        (dict(rod_start="bent"), "rod_start"),
    ],
)
def test_bad_input_raises_value_error_naming_the_parameter(kwargs, name):
    args = dict(kappa=0.01, x0=0.04, y0=0.08, t_max=10.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name) as info:
        simulate(**args)
    # The message states what would be valid.
    assert any(s in str(info.value) for s in ("<", ">", "one of"))


def test_simulate_many_validates_before_running():
    with pytest.raises(ValueError, match="kappa"):
        simulate_many([0.01, 1.5], 0.04, 0.08, 10.0)


@pytest.mark.skipif(HAS_HEYOKA, reason="only meaningful with heyoka hidden")
def test_heyoka_backend_requested_but_missing_says_what_to_do():
    with pytest.raises(ValueError, match="scipy"):
        simulate(0.01, 0.04, 0.08, 10.0, backend="heyoka")


# -------------------------------------------------------- early stopping


@pytest.mark.parametrize("backend", ["heyoka", "scipy"])
def test_integrator_that_leaves_the_domain_raises(backend):
    """Thrown over the top, the exact model hits r = 1 (w = 0): no silent data."""
    if backend == "heyoka" and not HAS_HEYOKA:
        pytest.skip("heyoka is not importable here")
    with pytest.raises(IntegrationError, match=r"x\*\*2 \+ y\*\*2 = 1|left the model"):
        simulate(0.0, 0.9, 0.0, 50.0, model="exact", vx0=5.0, backend=backend)


@requires_heyoka
def test_heyoka_outcome_other_than_time_limit_raises(monkeypatch):
    import heyoka as hy

    from pendulum.simulation import _TA_CACHE

    simulate(0.01, 0.04, 0.08, 1.0)  # make sure the integrator exists
    ta = next(v for k, v in _TA_CACHE.items() if k[0] == "reduced" and not k[3])

    class Fake:
        def __init__(self, real):
            self._real = real

        def __getattr__(self, name):
            return getattr(self._real, name)

        def __setattr__(self, name, value):
            if name == "_real":
                object.__setattr__(self, name, value)
            else:
                setattr(self._real, name, value)

        def propagate_grid(self, grid, **kw):
            out = self._real.propagate_grid(grid[:3], **kw)
            return (hy.taylor_outcome.err_nf_state, *out[1:])

    key = next(k for k in _TA_CACHE if _TA_CACHE[k] is ta)
    monkeypatch.setitem(_TA_CACHE, key, Fake(ta))
    with pytest.raises(IntegrationError, match="err_nf_state"):
        simulate(0.01, 0.04, 0.08, 10.0)


def test_scipy_failure_status_raises(monkeypatch):
    import scipy.integrate

    class Failed:
        status = -1
        message = "Required step size is less than spacing between numbers."
        y = np.zeros((4, 3))

    monkeypatch.setattr(scipy.integrate, "solve_ivp", lambda *a, **k: Failed())
    with pytest.raises(IntegrationError, match="stopped early"):
        simulate(0.01, 0.04, 0.08, 10.0, backend="scipy")


# ---------------------------------------------------------- trajectory API


def test_trajectory_records_what_it_ran_with(tmp_path):
    traj = simulate(0.02, 0.05, 0.1, 100.0, n=401, model="rod", gamma=0.2)
    p = traj.params
    assert (p["kappa"], p["gamma"], p["x0"], p["y0"], p["n"]) == (0.02, 0.2, 0.05, 0.1, 401)
    assert traj.t[0] == 0.0 and traj.t[-1] == 100.0 and len(traj.t) == 401
    assert traj.X is not None and traj.X[0] == pytest.approx(0.02 / 0.98 * 0.05)
    path = tmp_path / "traj.csv"
    traj.to_csv(path)
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    assert data.shape == (401, 7)
    assert np.array_equal(data[:, 1], traj.x)
    assert open(path).readline().strip() == "t,x,y,vx,vy,X,vX"


def test_heyoka_is_imported_on_first_use_only():
    """``import pendulum`` and the numeric theories load neither heyoka nor SymPy.

    heyoka takes seconds to import and brings SymPy with it; the package imports it
    only when a run needs it (or ``available_backends()`` asks).
    """
    import subprocess
    import sys

    code = (
        "import sys, pendulum, pendulum.multiscale, pendulum.slowflow\n"
        "pendulum.multiscale.predict(0.01, 0.03, 0.06)\n"
        "pendulum.slowflow.predict(0.01, 0.03, 0.06)\n"
        "print('heyoka' in sys.modules, 'sympy' in sys.modules)\n"
        "b = pendulum.available_backends()\n"
        "print(('heyoka' in b) == ('heyoka' in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False", "True"], out.stdout + out.stderr
