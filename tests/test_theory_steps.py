"""The derivation steps the chapters show, each against the full derivation.

Every step is a small SymPy function in :mod:`pendulum.theory`; each test
shows ``sympy.simplify(step - full) == 0`` where ``full`` is the package's
whole derivation (:mod:`pendulum.lagrangian`, the multiple-scales derivation,
the slow flow's averaging), or the step's stated closed form.
"""

from __future__ import annotations

import math

import pytest
import sympy as sp

from pendulum import lagrangian as L
from pendulum import slowflow
from pendulum.theory import normal_modes as NM
from pendulum.theory.multiscale import steps as M
from pendulum.theory.slowflow import derivation as D


def zero(expr) -> bool:
    return sp.simplify(expr) == 0


# ------------------------------------------- chapter 3: gamma cancels
def test_characteristic_quadratic_is_the_printed_one():
    q = NM.characteristic_quadratic()
    k, g = L.kappa, L.gamma
    assert zero(q["A"] - g * k) and zero(q["B"] - (1 + (1 + g) * k)) and q["C"] == 1


def test_naive_root_depends_on_gamma_and_the_next_term_cancels_it():
    full = sp.expand(L.characteristic_roots(order=1)["minus"] / L.omega_y**2)
    naive, corr = NM.naive_slow_root(), NM.slow_root_correction()
    assert zero(naive - full - L.gamma * L.kappa)  # the naive root is off by gamma kappa
    assert zero(corr + L.gamma * L.kappa)
    assert zero(naive + corr - full)  # ... which the next term cancels: 1 - kappa
    assert zero(full + 1 - L.kappa)


def test_slow_root_series_to_second_order():
    full = sp.expand(L.characteristic_roots(order=2)["minus"] / L.omega_y**2)
    assert zero(NM.slow_root(order=2) - full)
    assert zero(
        NM.slow_root(order=1) - sp.expand(L.characteristic_roots(order=1)["minus"] / L.omega_y**2)
    )


# ---------------------------------------- chapter 5: secular terms, poles
@pytest.mark.parametrize("var", ["x", "y"])
def test_secular_terms_are_the_sum_of_the_contributions(var):
    total = sum(M.secular_contributions(var).values())
    assert zero(M.to_kappa(total) - M.to_kappa(M.secular_terms(var)))
    # ... and half of them is the solvability condition.
    assert zero(M.secular_terms(var) / 2 - M.secular_condition(var).lhs)


@pytest.mark.parametrize("var", ["x", "y"])
def test_cross_phase_terms_cancel(var):
    """sigma_x has no b^2: two kinetic terms give +-2(1 - kappa) A B Bbar."""
    assert M.cross_phase_coefficient(var) == 0
    own, other, other_bar = (M.A, M.B, M.Bbar) if var == "x" else (M.B, M.A, M.Abar)
    mono = own(M.T2) * other(M.T2) * other_bar(M.T2)
    parts = [
        sp.expand(c).coeff(mono)
        for c in M.secular_contributions(var).values()
        if sp.expand(c).coeff(mono) != 0
    ]
    assert len(parts) == 2 and zero(parts[0] + parts[1]) and not zero(parts[0])


@pytest.mark.parametrize("var", ["x", "y"])
def test_side_line_denominator_gives_the_modulation_depth(var):
    den = M.side_line_denominator(var)["first_order"]
    printed = 2 * M.b**2 - M.a**2 - 4 * M.kappa if var == "x" else 2 * M.a**2 - M.b**2 + 4 * M.kappa
    assert zero(den - printed / 2)
    amp = M.b**2 if var == "x" else M.a**2
    assert zero(M.modulation_depths()[var] - (1 - M.kappa) * amp / (2 * den))
    # The exact denominator vanishes at zero amplitude and kappa = 0: near-resonant.
    exact = M.side_line_denominator(var)["exact"]
    assert exact.subs({M.sigma_x_sym: 1, M.sigma_y_sym: 1, M.kappa: 0}) == 0


def test_depth_pole_on_the_papers_line():
    a_pole = M.depth_pole(2)
    den = sp.fraction(sp.together(M.modulation_depths()["x"]))[1]
    assert zero(den.subs(M.b, 2 * M.a).subs(M.a, a_pole))
    assert float(a_pole.subs(M.kappa, 0.01)) == pytest.approx(math.sqrt(0.04 / 7), rel=1e-15)
    # between the paper's comparison releases (x0 <= 0.04) and its example x0 = 0.1
    assert 0.04 < float(a_pole.subs(M.kappa, 0.01)) < 0.1


# ---------------------------------------------- chapter 7: the slow flow
@pytest.mark.parametrize("model", D.MODELS)
def test_conserved_quantities(model):
    for name, value in D.conserved_quantities(model=model).items():
        assert D.time_derivative(value, model=model) == 0, name


@pytest.mark.parametrize("model", D.MODELS)
def test_polar_equations_are_hamiltons_equations_of_H_p_psi(model):
    pe = D.polar_equations(model=model)
    H = D.hamiltonian_p_psi(model=model)
    on_N = {D.q: D.N - D.p}
    assert zero(pe["dp"].subs(on_N) + sp.diff(H, D.psi))
    assert zero(pe["dpsi"].subs(on_N) - sp.diff(H, D.p))
    assert zero(pe["dp"] + pe["dq"])  # N = p + q is conserved
    # H is 2K of the whole slow Hamiltonian, less a constant.
    assert zero(H - 2 * D.reduced_hamiltonian(model=model).subs(on_N))


@pytest.mark.parametrize("model", D.MODELS)
def test_p_velocity_squared_is_the_cubic(model):
    g = D.coefficients(model=model)["coupling"]
    k = D.delta / (2 * g)
    expected = -8 * g * D.delta * (D.p - D.p0) * (D.p**2 - (D.N - k) * D.p - k * D.p0)
    assert zero(D.p_velocity_squared(model=model) - expected)
    # the same from Hamilton's equations: (dp/dt)^2 with cos psi from H = 2 delta p0
    pe = D.polar_equations(model=model)
    H = D.hamiltonian_p_psi(model=model)
    c = sp.Symbol("c")
    cos_level = sp.solve(sp.Eq(H.subs(sp.cos(D.psi), c), 2 * D.delta * D.p0), c)[0]
    dp2 = (pe["dp"].subs(D.q, D.N - D.p) ** 2).subs(sp.sin(D.psi) ** 2, 1 - c**2)
    assert zero(dp2.subs(c, cos_level) - expected)


@pytest.mark.parametrize("model", D.MODELS)
def test_period_integrand_and_elliptic_period(model):
    g = D.coefficients(model=model)["coupling"]
    m = (D.p1 - D.p0) / (D.p1 - D.p2)
    expected = 4 / (8 * g * D.delta * (D.p1 - D.p2) * (1 - m * sp.sin(D.phi) ** 2))
    assert zero(D.period_integrand(model=model) - expected)
    # The closed form, evaluated by SymPy/mpmath, is the package's period.
    kappa, x0, y0 = 0.01, 0.04, 0.08
    delta = slowflow.detuning(kappa)
    k = delta / (2 * float(g))
    N = x0**2 + y0**2
    disc = math.sqrt((N - k) ** 2 + 4 * k * x0**2)
    r1, r2 = ((N - k) + disc) / 2, ((N - k) - disc) / 2
    T = D.elliptic_period(model=model).subs({D.delta: delta, D.p0: x0**2, D.p1: r1, D.p2: r2})
    assert float(T) == pytest.approx(slowflow.period(kappa, x0, y0, model=model), rel=1e-12)
