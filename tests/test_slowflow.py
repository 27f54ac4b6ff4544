"""The resonant slow flow: invariants, its elliptic period, and the numerics."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import pendulum
from pendulum import slowflow


def _integrate(kappa, x0, y0, t, model="reduced"):
    """The averaged equations integrated numerically (independent of the closed form)."""
    from scipy.integrate import solve_ivp

    delta = slowflow.detuning(kappa)

    def f(_, s):
        dA, dB = slowflow.rhs(s[0] + 1j * s[1], s[2] + 1j * s[3], delta, model=model)
        return [dA.real, dA.imag, dB.real, dB.imag]

    sol = solve_ivp(f, (0, t[-1]), [x0, 0, y0, 0], "DOP853", t_eval=t, rtol=1e-12, atol=1e-15)
    assert sol.status == 0
    return sol.y[0] + 1j * sol.y[1], sol.y[2] + 1j * sol.y[3]


def test_slow_flow_conserves_its_invariants():
    kappa, x0, y0 = 0.01, 0.05, 0.1
    delta = slowflow.detuning(kappa)
    t = np.linspace(0, 3000, 3001)
    A, B = slowflow.solve(kappa, x0, y0, t)
    N = np.abs(A) ** 2 + np.abs(B) ** 2
    H = slowflow.hamiltonian(A, B, delta)
    assert np.max(np.abs(N - N[0])) < 1e-12
    assert np.max(np.abs(H - H[0])) < 1e-13
    # Released from rest: psi(0) = 0, so H = 2 delta p0.
    assert H[0] == pytest.approx(2 * delta * x0**2, rel=1e-14)


def test_detuning_is_the_exact_linear_frequency_gap():
    for kappa in (0.0, 0.01, 0.3):
        assert slowflow.detuning(kappa) == pytest.approx(1 - math.sqrt(1 - kappa), abs=1e-15)
        assert slowflow.detuning(kappa) >= kappa / 2


def test_elliptic_period_equals_the_integrated_return_time():
    """T from 4K(m)/sqrt(2 delta (p1 - p2)) = time for p = |A|^2 to return."""
    kappa, x0, y0 = 0.02, 0.04, 0.09
    T = slowflow.period(kappa, x0, y0)
    t = np.linspace(0, 1.5 * T, 30001)
    A, _ = _integrate(kappa, x0, y0, t)
    p = np.abs(A) ** 2
    # p has its maximum at T/2 and returns to its minimum p0 at T.
    half = t[np.argmax(p[t < T])]
    assert half == pytest.approx(T / 2, abs=2 * (t[1] - t[0]))
    later = (t > 0.75 * T) & (t < 1.25 * T)
    assert t[later][np.argmin(p[later])] == pytest.approx(T, abs=2 * (t[1] - t[0]))


def test_weak_nonlinearity_limit_is_the_papers_period():
    """For x0^2 + y0^2 << kappa the slow flow reduces to eq:T with a = x0, b = y0."""
    kappa, x0, y0 = 0.05, 0.002, 0.004
    paper = 4 * math.pi / (x0**2 - y0**2 + 2 * kappa)
    # Same order of accuracy in kappa: compare with the first-order detuning.
    ratio = slowflow.detuning(kappa) / (kappa / 2)
    assert slowflow.period(kappa, x0, y0) * ratio == pytest.approx(paper, rel=1e-4)


def test_no_modulation_at_kappa_zero_or_on_an_axis():
    assert slowflow.period(0.0, 0.03, 0.06) is None
    m = slowflow.predict(0.0, 0.03, 0.06)
    assert m.period is None and m.delta_sigma == 0 and m.zeta_x == 0
    m = slowflow.predict(0.01, 0.0, 0.06)
    assert m.period is None and m.sigma_x is None


@pytest.mark.parametrize(
    "kappa, alpha",
    [(0.01, 0.01), (0.01, 0.03), (0.01, 0.05), (0.05, 0.03), (0.1, 0.03), (0.001, 0.03),
     (0.0003, 0.02)],
)  # fmt: skip
def test_slow_flow_matches_the_numerical_modulation(kappa, alpha):
    """T within 2 % of the simulation, across kappa -> 0 where the paper fails."""
    pred = slowflow.predict(kappa, alpha, 2 * alpha)
    traj = pendulum.simulate(kappa, alpha, 2 * alpha, 8 * pred.period)
    num = pendulum.modulation(traj)
    assert pred.source == "slowflow"
    assert pred.period == pytest.approx(num.period, rel=0.02)
    assert pred.delta_sigma == pytest.approx(num.delta_sigma, rel=0.02)
    assert pred.sigma_x == pytest.approx(num.sigma_x, abs=1e-4)
    assert pred.sigma_x_side == pytest.approx(num.sigma_x_side, abs=1e-4)
    # zeta: same sign; magnitude to O(kappa) (the x equation's (1 - kappa) factor).
    assert np.sign(pred.zeta_x) == np.sign(num.zeta_x)
    assert pred.zeta_x == pytest.approx(num.zeta_x, rel=0.02 + 1.2 * kappa)


def test_slow_flow_matches_zero_modulation_of_the_numerics_at_kappa_zero():
    num = pendulum.modulation(pendulum.simulate(0.0, 0.03, 0.06, 5000.0))
    pred = slowflow.predict(0.0, 0.03, 0.06)
    assert num.period is None and pred.period is None
    assert pred.sigma_x == pytest.approx(num.sigma_x, abs=1e-5)


def test_slow_flow_trajectory_follows_the_simulation():
    kappa, x0, y0 = 0.01, 0.02, 0.04
    t = np.linspace(0, 1500, 6001)
    xs, ys = slowflow.trajectory(kappa, x0, y0, t)
    traj = pendulum.simulate(kappa, x0, y0, 1500.0, n=6001)
    assert np.max(np.abs(xs - traj.x)) < 0.05 * x0 * 2
    assert np.max(np.abs(ys - traj.y)) < 0.05 * y0


@pytest.mark.parametrize(
    "args, name",
    [((1.2, 0.03, 0.06), "kappa"), ((0.01, math.nan, 0.06), "x0"), ((0.01, 0.3, 0.45), "x0")],
)
def test_slow_flow_bad_input(args, name):
    with pytest.raises(ValueError, match=name):
        slowflow.predict(*args)


@pytest.mark.parametrize("model", slowflow.MODELS)
@pytest.mark.parametrize(
    "kappa, x0, y0",
    [
        (0.01, 0.04, 0.08),
        (0.002, 0.1, 0.05),
        (0.05, 0.15, 0.1),
        (1e-4, 0.01, 0.08),
        (0.01, -0.04, 0.08),
        (0.02, 0.05, -0.03),
        (0.9, -0.1, -0.2),
    ],
)
def test_closed_form_is_the_integrated_slow_flow(model, kappa, x0, y0):
    """A(t), B(t) from the elliptic functions equal the averaged equations integrated."""
    T = slowflow.period(kappa, x0, y0, model=model)
    t = np.linspace(0, 2.3 * T, 2001)
    A, B = slowflow.solve(kappa, x0, y0, t, model=model)
    Ai, Bi = _integrate(kappa, x0, y0, t, model=model)
    scale = math.hypot(x0, y0)
    # The phases drift by the integrator's error over ~2 periods; 1e-7 is far below
    # anything a wrong closed form would give (a sign or a factor shows at 1e-1).
    assert np.max(np.abs(A - Ai)) < 1e-7 * scale
    assert np.max(np.abs(B - Bi)) < 1e-7 * scale


@pytest.mark.parametrize("model", slowflow.MODELS)
def test_mean_rotation_rates(model):
    """omega_b - omega_a = pi/T: psi = 2 (arg B - arg A) advances by 2 pi per period."""
    orb = slowflow.orbit(0.01, 0.04, 0.08, model=model)
    t = np.linspace(0, 6 * orb.period, 60001)
    A, B = _integrate(0.01, 0.04, 0.08, t, model=model)
    # Over whole periods the periodic parts of the phases cancel.
    rate_a = np.unwrap(np.angle(A))[-1] / t[-1]
    rate_b = np.unwrap(np.angle(B))[-1] / t[-1]
    assert rate_a == pytest.approx(orb.omega_a, rel=1e-7)
    assert rate_b - rate_a == pytest.approx(math.pi / orb.period, rel=1e-6)


def test_tiny_kappa_is_the_small_kappa_limit():
    """Fixed cost as kappa -> 0, and continuous: kappa = 1e-12 and 1e-100 give the same lines."""
    a, b = slowflow.predict(1e-12, 0.04, 0.08), slowflow.predict(1e-100, 0.04, 0.08)
    for f in ("sigma_x", "sigma_y", "zeta_x", "zeta_y"):
        assert getattr(a, f) == pytest.approx(getattr(b, f), rel=1e-4, abs=1e-9)
    # T scales like kappa^(-1/2) there.
    assert a.period / b.period == pytest.approx(1e-44, rel=1e-6)


_amp = st.floats(-0.35, 0.35).filter(lambda v: abs(v) > 1e-3)


@settings(max_examples=25, deadline=None)
@given(kappa=st.floats(1e-3, 0.9), x0=_amp, y0=_amp)
def test_closed_form_is_the_integrated_flow_anywhere(kappa, x0, y0):
    assume(x0 * x0 + y0 * y0 < 0.24)
    T = slowflow.period(kappa, x0, y0)
    t = np.linspace(0, 1.1 * T, 301)
    A, B = slowflow.solve(kappa, x0, y0, t)
    Ai, Bi = _integrate(kappa, x0, y0, t)
    scale = math.hypot(x0, y0)
    assert np.max(np.abs(A - Ai)) < 1e-7 * scale and np.max(np.abs(B - Bi)) < 1e-7 * scale


@settings(max_examples=200, deadline=None)
@given(
    log_kappa=st.floats(-300, math.log10(0.99)),
    x0=st.one_of(st.just(0.0), st.floats(-0.35, 0.35)),
    y0=st.one_of(st.just(0.0), st.floats(-0.35, 0.35)),
    model=st.sampled_from(slowflow.MODELS),
)
def test_predict_is_finite_or_says_why(log_kappa, x0, y0, model):
    """Never NaN, never a bare traceback: a finite record or a ValueError naming the input."""
    kappa = 10.0**log_kappa
    try:
        m = slowflow.predict(kappa, x0, y0, model=model)
    except ValueError as exc:
        msg = str(exc)
        assert any(name in msg for name in ("kappa", "x0", "y0")), msg
        assert "np.float" not in msg
        return
    for v in m.as_dict().values():
        assert v is None or math.isfinite(v)
    if m.period is not None:  # T = pi/|delta sigma| (delta sigma may be of either sign)
        assert m.period > 0 and m.period == pytest.approx(math.pi / abs(m.delta_sigma))
