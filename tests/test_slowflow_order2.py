"""The second-order resonant slow flow: SymPy consistency, invariants, limits, the numerics.

The reference periods are fresh simulations of the reduced model (heyoka, or
scipy where heyoka is missing, at tol 1e-15) measured by NAFF
(:func:`pendulum.modulation`) over 12–20 modulation periods: long enough
that the measurement's own error (below 1e-7, checked against longer records
while writing this) is far under the differences tested.
"""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum
from pendulum import slowflow
from pendulum.theory.slowflow import order2 as s2
from pendulum.theory.slowflow import order2_derivation as d


def _tol():
    return 1e-15 if "heyoka" in pendulum.available_backends() else 1e-13


def _numerical_period(kappa, x0, y0, periods=12):
    T = s2.period(kappa, x0, y0)
    traj = pendulum.simulate(kappa, x0, y0, periods * T, tol=_tol())
    return pendulum.modulation(traj).period


# ------------------------------------------------------------------ symbolic
@pytest.mark.parametrize("model", d.MODELS)
def test_order_two_truncated_at_order_one_is_the_first_order_slow_flow(model):
    """K1 to leading order is -1/2 of the first-order slow Hamiltonian (A = sqrt(2) abar)."""
    assert d.first_order_identity(model=model) == 0


@pytest.mark.parametrize("model", d.MODELS)
def test_hamiltonian_gives_the_models_equations_of_motion(model):
    """Hamilton's equations of the closed-form Legendre transform equal the model's rhs."""
    x, y, px, py = d._x, d._y, d._px, d._py
    H = d.hamiltonian(model=model, exact=True)
    kappa = 0.07
    state = {x: 0.13, y: -0.21, px: 0.05, py: 0.11}
    Hk = H.subs(d.kappa, kappa)
    dx, dy = (float(sp.diff(Hk, p).subs(state)) for p in (px, py))
    dpx, dpy = (float(-sp.diff(Hk, q).subs(state)) for q in (x, y))
    # The velocities are dH/dP; with the model's accelerations at (x, y, vx, vy),
    # d(M v)/dt must equal -dH/dx.
    m = pendulum.models.get_model(model)
    s0 = [0.13, -0.21, dx, dy]
    ax, ay = m.rhs(s0, kappa, 1.0, math.sqrt)[2:]
    # P = M v with M = D + alpha r r^T: dP/dt = dM/dt v + M a.
    r2 = 0.13**2 + 0.21**2
    alpha = 1.0 if model == "reduced" else 1 / (1 - r2)
    rv = 0.13 * dx - 0.21 * dy
    ra = 0.13 * ax - 0.21 * ay
    dalpha = 0.0 if model == "reduced" else 2 * rv / (1 - r2) ** 2
    vel = np.array([dx, dy])
    r = np.array([0.13, -0.21])
    # d/dt (alpha r (r.v)) = alpha' r (r.v) + alpha v (r.v) + alpha r (v.v + r.a)
    dP = np.array([ax / (1 - kappa), ay]) + (
        dalpha * r * rv + alpha * vel * rv + alpha * r * (vel @ vel + ra)
    )
    assert [dpx, dpy] == pytest.approx(list(dP), rel=1e-12, abs=1e-14)
    # and P itself is M v
    Pm = np.array([dx / (1 - kappa), dy]) + alpha * r * rv
    assert [state[px], state[py]] == pytest.approx(list(Pm), rel=1e-12)


def test_normal_form_has_only_resonant_monomials():
    K = d.normal_form(model="reduced")
    for (k, l, m, n), _ in sp.Poly(K, d.a, d.abar, d.b, d.bbar).terms():
        assert k + m == l + n
    # The conserved action N commutes with K.
    assert sp.expand(d.bracket(d.a * d.abar + d.b * d.bbar, K)) == 0


# ------------------------------------------------------------------ invariants
@pytest.mark.parametrize("model", s2.MODELS)
def test_invariants_conserved_and_quadrature_is_the_return_time(model):
    from scipy.integrate import solve_ivp

    kappa, x0, y0 = 0.01, 0.07, 0.14
    T = s2.period(kappa, x0, y0, model=model)
    A0, B0 = s2.slow_release(kappa, x0, y0, model=model)

    def f(_, s):
        dA, dB = s2.rhs(s[0] + 1j * s[1], s[2] + 1j * s[3], kappa, model=model)
        return [dA.real, dA.imag, dB.real, dB.imag]

    t = np.linspace(0, 2.5 * T, 25001)
    sol = solve_ivp(
        f, (0, t[-1]), [A0.real, A0.imag, B0.real, B0.imag], "DOP853", t_eval=t,
        rtol=1e-13, atol=1e-16,
    )  # fmt: skip
    assert sol.status == 0
    A, B = sol.y[0] + 1j * sol.y[1], sol.y[2] + 1j * sol.y[3]
    N = np.abs(A) ** 2 + np.abs(B) ** 2
    K = s2.hamiltonian(A, B, kappa, model=model)
    assert np.max(np.abs(N - N[0])) < 1e-10 * N[0]
    assert np.max(np.abs(K - K[0])) < 1e-10 * abs(K[0])
    # |A|^2 returns to its starting value (a turning point: the slow release is real) at T.
    Pa = np.abs(A) ** 2
    near = (t > 0.8 * T) & (t < 1.2 * T)
    assert t[near][np.argmin(Pa[near])] == pytest.approx(T, abs=2 * (t[1] - t[0]))
    assert Pa[np.argmin(np.abs(t - T))] == pytest.approx(Pa[0], rel=1e-6)


# ------------------------------------------------------------------ limits
def test_no_modulation_at_kappa_zero():
    from scipy.integrate import solve_ivp

    assert s2.period(0.0, 0.05, 0.1) is None
    m = slowflow.predict(0.0, 0.05, 0.1, order=2)
    assert m.period is None and m.delta_sigma == 0
    # The slow release is an equilibrium of |A|^2 in the kappa = 0 normal form.
    A0, B0 = s2.slow_release(0.0, 0.05, 0.1)

    def f(_, s):
        dA, dB = s2.rhs(s[0] + 1j * s[1], s[2] + 1j * s[3], 0.0)
        return [dA.real, dA.imag, dB.real, dB.imag]

    sol = solve_ivp(f, (0, 5000), [A0.real, 0, B0.real, 0], "DOP853", rtol=1e-12, atol=1e-16)
    P = sol.y[0] ** 2 + sol.y[1] ** 2
    assert np.max(np.abs(P - P[0])) < 1e-9 * P[0]


def test_order_two_tends_to_order_one_at_small_amplitude():
    gaps = []
    for a in (1e-2, 1e-3, 1e-4):
        T1 = slowflow.predict(0.01, a, 2 * a).period
        T2 = s2.period(0.01, a, 2 * a)
        gaps.append(abs(T2 / T1 - 1))
    assert gaps[-1] < 1e-7
    # The gap is of the order of the amplitude squared.
    assert gaps[0] / gaps[1] == pytest.approx(100, rel=0.2)
    assert gaps[1] / gaps[2] == pytest.approx(100, rel=0.2)


# ------------------------------------------------------------------ numerics
# Subset of the grid (the page shows all of it: amplitudes 0.05, 0.1, 0.15, 0.2):
# every kappa, both shapes, the largest amplitude 0.2 and 0.1.
_GRID = [
    (kappa, amp / 2 if shape == "y=2x" else amp, amp)
    for kappa in (0.002, 0.005, 0.01, 0.02, 0.05, 0.1)
    for shape in ("y=2x", "x=y")
    for amp in (0.1, 0.2)
]


@pytest.mark.parametrize("kappa, x0, y0", _GRID)
def test_order_two_period_within_half_a_percent_and_better_than_order_one(kappa, x0, y0):
    Tn = _numerical_period(kappa, x0, y0)
    T1 = slowflow.predict(kappa, x0, y0).period
    m2 = slowflow.predict(kappa, x0, y0, order=2)
    assert m2.meta["order"] == 2
    assert m2.period == pytest.approx(s2.period(kappa, x0, y0), rel=1e-15)
    assert m2.period == pytest.approx(math.pi / abs(m2.delta_sigma), rel=1e-14)
    e1, e2 = abs(T1 / Tn - 1), abs(m2.period / Tn - 1)
    assert e2 < 0.005
    assert e2 < e1


@pytest.mark.parametrize("kappa, x0, y0", [(0.002, 0.1, 0.2), (0.01, 0.1, 0.2), (0.05, 0.2, 0.2)])
def test_sphere_order_two_within_half_a_percent_and_better_than_order_one(kappa, x0, y0):
    T2 = s2.period(kappa, x0, y0, model="sphere")
    traj = pendulum.simulate(kappa, x0, y0, 12 * T2, model="sphere", tol=_tol())
    Tn = pendulum.modulation(traj).period
    T1 = slowflow.predict(kappa, x0, y0, model="sphere").period
    m2 = slowflow.predict(kappa, x0, y0, model="sphere", order=2)
    assert m2.source == "slowflow-sphere" and m2.period == pytest.approx(T2, rel=1e-15)
    e1, e2 = abs(T1 / Tn - 1), abs(T2 / Tn - 1)
    assert e2 < 0.005
    assert e2 < e1


def test_convergence_orders():
    """Along kappa = 0.04 s^2, (x0, y0) = (0.1, 0.2) s: order 1 ~ s^2, order 2 ~ s^4.

    The distinguished limit of the 1:1 resonance (detuning ~ amplitude squared).
    """
    s = np.array([1.0, 0.8, 0.6, 0.45])
    e1, e2 = [], []
    for si in s:
        kappa, x0, y0 = 0.04 * si * si, 0.1 * si, 0.2 * si
        Tn = _numerical_period(kappa, x0, y0, periods=20)
        e1.append(abs(slowflow.predict(kappa, x0, y0).period / Tn - 1))
        e2.append(abs(s2.period(kappa, x0, y0) / Tn - 1))
    slope1 = np.polyfit(np.log(s), np.log(e1), 1)[0]
    slope2 = np.polyfit(np.log(s), np.log(e2), 1)[0]
    assert 1.5 <= slope1 <= 2.5
    assert 3.5 <= slope2 <= 4.5


# ------------------------------------------------------------------ interface
def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="kappa"):
        slowflow.predict(1.5, 0.05, 0.1, order=2)
    with pytest.raises(ValueError, match="x0"):
        slowflow.predict(0.01, 0.4, 0.4, order=2)
    with pytest.raises(ValueError, match="model"):
        slowflow.predict(0.01, 0.05, 0.1, order=2, model="rod")
    with pytest.raises(ValueError, match="order"):
        slowflow.predict(0.01, 0.05, 0.1, order=3)


def test_release_too_near_an_axis_is_refused_with_the_usable_range():
    with pytest.raises(ValueError, match=r"x0=1e-07.*\|x0\| >= "):
        slowflow.predict(0.01, 1e-7, 0.2, order=2)
    assert "too close to an axis" in s2.validity(0.01, 1e-7, 0.2)
    assert s2.validity(0.01, 1e-4, 0.2) is None


def test_release_on_an_axis_has_no_modulation():
    m = slowflow.predict(0.01, 0.0, 0.1, order=2)
    assert m.period is None and m.sigma_x is None


@settings(max_examples=60, deadline=None)
@given(
    log_kappa=st.floats(-12, math.log10(0.95)),
    x0=st.one_of(st.just(0.0), st.floats(-0.35, 0.35)),
    y0=st.one_of(st.just(0.0), st.floats(-0.35, 0.35)),
    model=st.sampled_from(s2.MODELS),
)
def test_order_two_is_finite_or_says_why(log_kappa, x0, y0, model):
    """Never NaN, never a bare traceback; where it answers, T is near the first order's."""
    kappa = 10.0**log_kappa
    try:
        m = slowflow.predict(kappa, x0, y0, model=model, order=2)
    except ValueError as exc:
        msg = str(exc)
        assert any(name in msg for name in ("kappa", "x0", "y0")), msg
        assert "np.float" not in msg
        return
    for v in m.as_dict().values():
        assert v is None or math.isfinite(v)
    if m.period is not None:
        T1 = slowflow.period(kappa, x0, y0, model=model)
        assert 0 < m.period and abs(m.period / T1 - 1) < 0.3
