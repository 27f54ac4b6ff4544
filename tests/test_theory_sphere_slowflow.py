"""The slow flow of the bob on a sphere: derived by averaging, checked against the sphere model.

Issue 13 asks to check the claim "the sphere's coupling is 3/4 of the
paraboloid's, with the detuning scaled by 4/3". It holds for the reduced
(one degree of freedom) Hamiltonian, hence for the modulation period and the
exchange of energy between x and y; it does not hold for the main-line
frequencies, whose common shift differs by a constant -N^2/16 in the slow
Hamiltonian (the sphere's planar frequency is 1 - a^2/16, the paraboloid's
1 - a^2/4). Both statements are tested here.
"""

from __future__ import annotations

import math

import pytest
import sympy as sp
from conftest import requires_heyoka

import pendulum
from pendulum import slowflow, theory
from pendulum.theory.slowflow import derivation as D


# ------------------------------------------------------------------ derivation
@pytest.mark.parametrize("model", D.MODELS)
def test_the_numeric_coefficients_are_the_derived_ones(model):
    c = D.coefficients(model=model)
    table = slowflow.COEFFICIENTS[model]
    assert c["detuning"] == D._lag.kappa / 2
    assert float(c["self"]) == table.self_phase
    assert float(c["cross"]) == table.cross_phase
    assert float(c["coupling"]) == table.coupling
    # The closed form needs s - c = g; the derivation gives it for both models.
    assert sp.simplify(c["self"] - c["cross"] - c["coupling"]) == 0


def test_the_paraboloid_slow_flow_is_the_one_the_course_states():
    """Averaging the reduced model gives dA/dt = -(i/4)(2 kappa A + |A|^2 A + Abar B^2)."""
    k = D._lag.kappa
    eq = D.averaged_equations(model="reduced")
    A, Ab, B, Bb = D.A, D.Abar, D.B, D.Bbar
    assert sp.expand(eq["A"] + sp.I / 4 * (2 * k * A + A**2 * Ab + Ab * B**2)) == 0
    assert sp.expand(eq["B"] + sp.I / 4 * (B**2 * Bb + Bb * A**2)) == 0


def test_the_sphere_averaging_by_hand():
    """The sphere adds the potential r^4/8: force -(r^2/2) x, averaged by hand.

    <x^3 e^{-it}> = 3|A|^2 A/8 and <x y^2 e^{-it}> = (2|B|^2 A + Abar B^2)/8, so
    dA/dt gains (i/16)(3|A|^2 A + 2|B|^2 A + Abar B^2) over the paraboloid.
    """
    A, Ab, B, Bb = D.A, D.Abar, D.B, D.Bbar
    extra = sp.I / 16 * (3 * A**2 * Ab + 2 * A * B * Bb + Ab * B**2)
    diff = sp.expand(
        D.averaged_equations(model="sphere")["A"] - D.averaged_equations(model="reduced")["A"]
    )
    assert sp.expand(diff - extra) == 0


def test_sphere_reduced_hamiltonian_is_three_quarters_of_the_paraboloids():
    """K_sphere(delta) = (3/4) K_paraboloid(4 delta/3) in (p, q, psi): the claim holds here."""
    Ks = D.reduced_hamiltonian(model="sphere")
    Kp = D.reduced_hamiltonian(model="reduced")
    assert sp.simplify(Ks - sp.Rational(3, 4) * Kp.subs(D.delta, 4 * D.delta / 3)) == 0
    c_s, c_p = D.coefficients(model="sphere"), D.coefficients(model="reduced")
    assert c_s["coupling"] / c_p["coupling"] == sp.Rational(3, 4)


def test_the_full_slow_hamiltonians_differ_by_a_function_of_N_only():
    """... but not in the whole slow Hamiltonian: the difference is -N^2/16 (shifts both lines)."""
    p, q, psi = D.p, D.q, D.psi
    rule = {  # A = sqrt(p), B = sqrt(q) e^{i psi/2}
        D.A: sp.sqrt(p),
        D.Abar: sp.sqrt(p),
        D.B: sp.sqrt(q) * sp.exp(sp.I * psi / 2),
        D.Bbar: sp.sqrt(q) * sp.exp(-sp.I * psi / 2),
    }
    Ks = D.slow_hamiltonian(model="sphere").subs(rule)
    Kp = D.slow_hamiltonian(model="reduced").subs(rule).subs(D.delta, 4 * D.delta / 3)
    diff = sp.simplify(sp.expand(Ks - sp.Rational(3, 4) * Kp).rewrite(sp.cos))
    assert sp.simplify(diff + (p + q) ** 2 / 16) == 0


@pytest.mark.parametrize("kappa, x0, y0", [(0.01, 0.04, 0.08), (0.002, 0.1, 0.2), (0.1, 0.15, 0.1)])
def test_sphere_period_is_four_thirds_of_the_paraboloids_at_four_thirds_detuning(kappa, x0, y0):
    delta = slowflow.detuning(kappa)
    kappa_p = 1 - (1 - 4 * delta / 3) ** 2  # detuning(kappa_p) = 4 delta / 3
    assert slowflow.detuning(kappa_p) == pytest.approx(4 * delta / 3, rel=1e-13)
    T_s = slowflow.period(kappa, x0, y0, model="sphere")
    T_p = slowflow.period(kappa_p, x0, y0, model="reduced")
    assert T_s == pytest.approx(4 / 3 * T_p, rel=1e-12)


# ---------------------------------------------------------------- numerics
def test_the_registry_entry():
    th = theory.get("slowflow-sphere")
    m = th.predict(0.01, 0.04, 0.08)
    assert m.source == "slowflow-sphere"
    assert m == slowflow.predict(0.01, 0.04, 0.08, model="sphere")
    assert th.trajectory(0.01, 0.04, 0.08, [0.0, 1.0]).model == "slowflow-sphere"


GRID = [
    (0.002, 0.02, 0.04),
    (0.002, 0.1, 0.2),
    (0.005, 0.05, 0.1),
    (0.01, 0.1, 0.2),
    (0.01, 0.15, 0.1),
    (0.02, 0.1, 0.1),
    (0.05, 0.2, 0.1),
    (0.1, 0.1, 0.2),
]


@requires_heyoka
@pytest.mark.parametrize("kappa, x0, y0", GRID)
def test_sphere_slow_flow_period_within_3_percent_of_the_sphere_model(kappa, x0, y0):
    pred = slowflow.predict(kappa, x0, y0, model="sphere")
    traj = pendulum.simulate(kappa, x0, y0, 8 * pred.period, model="sphere", tol=1e-12)
    num = pendulum.modulation(traj)
    assert pred.period == pytest.approx(num.period, rel=0.03)
    assert pred.sigma_x == pytest.approx(num.sigma_x, abs=1e-3)
    assert math.copysign(1, pred.zeta_x) == math.copysign(1, num.zeta_x)


@requires_heyoka
def test_the_paraboloids_slow_flow_misses_the_sphere_where_the_sphere_one_does_not():
    """At the paper's large example (0.01, 0.1, 0.2) the sphere matters: ~13 % in T."""
    pred_s = slowflow.predict(0.01, 0.1, 0.2, model="sphere")
    pred_p = slowflow.predict(0.01, 0.1, 0.2)
    num = pendulum.modulation(
        pendulum.simulate(0.01, 0.1, 0.2, 8 * pred_s.period, model="sphere", tol=1e-12)
    )
    assert abs(pred_p.period / num.period - 1) > 0.1
    assert abs(pred_s.period / num.period - 1) < 0.01


@requires_heyoka
def test_no_modulation_at_kappa_zero():
    pred = slowflow.predict(0.0, 0.03, 0.06, model="sphere")
    assert pred.period is None and pred.delta_sigma == 0 and pred.zeta_x == 0
    num = pendulum.modulation(pendulum.simulate(0.0, 0.03, 0.06, 5000.0, model="sphere", tol=1e-12))
    assert num.period is None
    assert pred.sigma_x == pytest.approx(num.sigma_x, abs=1e-5)


@requires_heyoka
def test_planar_sphere_frequency_is_one_minus_a_squared_over_16():
    """A swing along y on the sphere: sigma_y = 1 - b^2/16 (the paraboloid: 1 - b^2/4).

    At kappa = 0 the swing is a simple pendulum of angle asin(b): its exact
    frequency pi/(2 K(sin^2(theta0/2))) is the independent reference; the slow
    flow is right to its order, the error is of order b^4.
    """
    import mpmath

    b = 0.1
    pred = slowflow.predict(0.0, 0.0, b, model="sphere")
    assert pred.sigma_y == pytest.approx(1 - b**2 / 16, abs=1e-15)
    theta0 = mpmath.asin(b)
    exact = float(mpmath.pi / (2 * mpmath.ellipk(mpmath.sin(theta0 / 2) ** 2)))
    num = pendulum.modulation(pendulum.simulate(0.0, 0.0, b, 3000.0, model="sphere", tol=1e-12))
    assert num.sigma_y == pytest.approx(exact, abs=1e-9)
    assert abs(pred.sigma_y - exact) < b**4 / 32
