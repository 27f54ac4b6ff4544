"""model="sphere": the reduced model with the exact spherical height.

Checked against independent values only: conservation of its energy, the
spherical pendulum's known small-amplitude laws (planar frequency
1 - a**2/16, Airy's precession (3/8) a b), the SymPy Euler-Lagrange
derivation of its Lagrangian, and the 3-D ``exact`` model at small kappa.
"""

import math

import numpy as np
import pytest
import sympy as sp
from conftest import DEFAULT_BACKEND, requires_heyoka

import pendulum
from pendulum import lagrangian as L
from pendulum import peaks, simulate
from pendulum.models import get_model

#: Every test here integrates: run again on the scipy fallback (make test-no-heyoka).
pytestmark = pytest.mark.simulates

BACKENDS = pendulum.available_backends()


# ------------------------------------------------------------- registry
def test_sphere_is_a_public_two_dimensional_model():
    assert "sphere" in pendulum.model_names()
    m = get_model("sphere")
    assert m.variables == ("x", "y", "vx", "vy")
    assert m.parameters == ("kappa", "gamma")
    assert not m.has_rod
    assert get_model("sphere", kappa=0) is m  # no rigid variant needed


def test_sphere_refuses_a_release_above_the_suspension():
    with pytest.raises(ValueError, match=r"x0\*\*2 \+ y0\*\*2 < 1"):
        simulate(0.01, 0.8, 0.7, 10.0, model="sphere")


# ------------------------------------------------------ energy conservation
@pytest.mark.parametrize("backend", BACKENDS)
def test_sphere_energy_is_conserved_to_1e_10_over_1e4(backend):
    # scipy at its tightest rtol; heyoka at its default (machine epsilon).
    tol = 1e-13 if backend == "scipy" else None
    traj = simulate(0.01, 0.1, 0.2, 1e4, model="sphere", backend=backend, tol=tol)
    assert traj.t_max == 1e4
    assert traj.energy_drift() < 1e-10


def test_sphere_energy_formula_is_that_of_the_lagrangian():
    """E = sum q' dL/dq' - L of the SymPy Lagrangian equals models' energy."""
    Lg = L.sphere_lagrangian()
    coords = (L.x, L.y)
    E = sum(sp.diff(q, L.t) * sp.diff(Lg, sp.diff(q, L.t)) for q in coords) - Lg
    (expr,), _ = L._symbolise([E], coords)
    S = L.STATE_SYMBOLS
    f = sp.lambdify([S["x"], S["y"], S["vx"], S["vy"], L.kappa], expr, modules="math")
    rng = np.random.default_rng(7)
    model = get_model("sphere")
    for _ in range(40):
        k = rng.uniform(0.0, 0.9)
        s = [*rng.uniform(-0.6, 0.6, 2), *rng.uniform(-2, 2, 2)]
        assert float(model.energy(s, k, 0.1)) == pytest.approx(f(*s, k), rel=1e-12, abs=1e-14)


# ------------------------------------------------ symbolic right-hand side
def _independent_sphere_rhs():
    """Euler-Lagrange equations of the sphere Lagrangian, derived here from scratch."""
    t = sp.Symbol("t")
    k = sp.Symbol("k")
    xf, yf = sp.Function("x")(t), sp.Function("y")(t)
    xd, yd = xf.diff(t), yf.diff(t)
    w = 1 - xf**2 - yf**2
    lag = xd**2 / (2 * (1 - k)) + yd**2 / 2 + (xf * xd + yf * yd) ** 2 / (2 * w) - (1 - sp.sqrt(w))
    eqs = [sp.diff(lag.diff(q.diff(t)), t) - lag.diff(q) for q in (xf, yf)]
    X, Y, U, V, AX, AY = sp.symbols("X Y U V AX AY")
    rule = {xf.diff(t, 2): AX, yf.diff(t, 2): AY, xd: U, yd: V}
    eqs = [e.subs(rule).subs({xf: X, yf: Y}) for e in eqs]
    sol = sp.solve(eqs, [AX, AY], dict=True)[0]
    return sp.lambdify([X, Y, U, V, k], [U, V, sol[AX], sol[AY]], modules="math")


def test_sphere_rhs_equals_lambdify_of_the_euler_lagrange_derivation():
    own = _independent_sphere_rhs()
    package = L.lambdify_rhs("sphere")  # pendulum.lagrangian's derivation
    model = get_model("sphere")
    rng = np.random.default_rng(11)
    for _ in range(100):
        k = rng.uniform(0.0, 0.95)
        s = [*rng.uniform(-0.6, 0.6, 2), *rng.uniform(-2, 2, 2)]
        got = np.array(model.rhs(s, k, 0.1, math.sqrt))
        tol = 1e-10 * (1 + np.max(np.abs(got)))
        assert np.max(np.abs(got - np.array(own(*s, k), float))) < tol
        assert np.max(np.abs(got - np.array(package(s, k, 0.1), float))) < tol


def test_sphere_lagrangian_is_the_reduced_one_plus_r4_over_8_at_fourth_order():
    """To fourth order in the amplitude the sphere adds only the potential r**4/8."""
    eps = sp.Symbol("epsilon")
    scale = {L.x: eps * L.x, L.y: eps * L.y}
    diff = (L.sphere_lagrangian() - L.reduced_lagrangian()).subs(scale).doit()
    series = sp.series(diff, eps, 0, 5).removeO()
    r2 = L.x**2 + L.y**2
    assert sp.simplify(series - (-(eps**4) * r2**2 / 8)) == 0


def test_sphere_at_kappa_zero_is_the_spherical_pendulum():
    rigid = get_model("exact", kappa=0)  # exact model with a rigid support
    rng = np.random.default_rng(5)
    for _ in range(50):
        s = [*rng.uniform(-0.6, 0.6, 2), *rng.uniform(-2, 2, 2)]
        a = get_model("sphere").rhs(s, 0.0, 0.1, math.sqrt)
        b = rigid.rhs(s, 0.0, 0.1, math.sqrt)
        assert np.allclose(a, b, rtol=1e-12, atol=1e-14)


# ---------------------------------- spherical-pendulum laws at kappa = 0
@pytest.mark.parametrize("backend", BACKENDS)
def test_planar_frequency_shift_is_a2_over_16(backend):
    """A planar swing of amplitude a: omega = 1 - a**2/16 (against 1 - a**2/4)."""
    a = 0.05
    traj = simulate(0.0, 0.0, a, 3000.0, model="sphere", backend=backend)
    assert np.max(np.abs(traj.x)) == 0  # stays planar
    line = peaks(traj.y[::4], 4 * traj.dt, n=2)
    shift = 1 - line.frequency[0]
    assert shift == pytest.approx(a**2 / 16, rel=0.02)
    # and the paraboloid (reduced model) shifts four times as much
    par = simulate(0.0, 0.0, a, 3000.0, model="reduced", backend=backend)
    shift_par = 1 - peaks(par.y[::4], 4 * par.dt, n=2).frequency[0]
    assert shift_par == pytest.approx(a**2 / 4, rel=0.02)


@pytest.mark.parametrize("backend", BACKENDS)
def test_precession_is_airys_three_eighths_ab(backend):
    """An ellipse of semi-axes a, b precesses at Airy's rate (3/8) a b.

    x + i y = A e^{i w1 t} + B e^{-i w2 t}: the strongest two lines of x are
    w1 and w2, and the ellipse turns at (w1 - w2)/2.
    """
    a, b = 0.06, 0.04  # lines 2 (3/8) a b apart: 7 FFT bins over the record
    traj = simulate(0.0, a, 0.0, 1.2e4, model="sphere", vy0=b, backend=backend)
    lines = peaks(traj.x[::4], 4 * traj.dt, n=4)
    w1, w2 = lines.frequency[np.argsort(-lines.amplitude)[:2]]
    rate = abs(w1 - w2) / 2
    assert rate == pytest.approx(3 / 8 * a * b, rel=0.02)
    assert abs(rate - 0.5 * a * b) > 0.2 * rate  # not the paraboloid's a b / 2


# ------------------------------------------ against the 3-D exact model
def _relative_period_difference(kappa, x0=0.03, y0=0.06, t_max=2e4):
    s = pendulum.modulation(simulate(kappa, x0, y0, t_max, model="sphere"))
    e = pendulum.modulation(simulate(kappa, x0, y0, t_max, model="exact"))
    return abs(e.period - s.period) / s.period


@requires_heyoka
@pytest.mark.slow
def test_sphere_agrees_with_exact_to_order_kappa():
    """Same geometry, with and without the rod: T differs by O(kappa).

    Doubling kappa twice multiplies the relative difference by about four
    (log-log slope 1), so it is first order in kappa, not merely small.
    """
    kappas = np.array([0.005, 0.01, 0.02])
    d = np.array([_relative_period_difference(k) for k in kappas])
    slope = np.polyfit(np.log(kappas), np.log(d), 1)[0]
    assert 0.85 < slope < 1.15, (d, slope)
    assert np.all(d / kappas < 1.5)  # about (1 - gamma) kappa, gamma = 0.1


@pytest.mark.parametrize("kappa", [0.01])
def test_sphere_and_exact_coincide_as_kappa_vanishes(kappa):
    """Over a short record the two trajectories differ by O(kappa) or less."""
    t_max = 60.0
    d = []
    for k in (kappa, kappa / 2):
        s = simulate(k, 0.1, 0.2, t_max, model="sphere", backend=DEFAULT_BACKEND)
        e = simulate(k, 0.1, 0.2, t_max, model="exact", backend=DEFAULT_BACKEND)
        d.append(np.max(np.hypot(s.x - e.x, s.y - e.y)))
    assert d[0] < kappa * 0.2  # amplitude 0.2: a per-cent-of-kappa effect
    assert d[1] < 0.55 * d[0]  # halving kappa at least halves the difference
