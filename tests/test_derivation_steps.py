"""The by-hand steps and the portrait's formula the chapters show, against the full derivations.

:mod:`tests.test_theory_steps` checks the package's step functions; here the
steps the chapters' "by hand" dropdowns and the phase portrait write out are
redone in SymPy and compared with the full derivation
(``sympy.simplify(a - b) == 0``).
"""

from __future__ import annotations

import sympy as sp

from pendulum import lagrangian as L
from pendulum.theory.multiscale import steps as M
from pendulum.theory.slowflow import derivation as D
from pendulum.theory.slowflow import portrait as P


def zero(expr) -> bool:
    return sp.simplify(expr) == 0


def test_ch3_by_hand_iteration_gives_the_slow_root():
    """Lambda = -C/B - A Lambda^2/B, iterated once, to first order in kappa."""
    k, g = L.kappa, L.gamma
    A_, B_, C_ = g * k, 1 + (1 + g) * k, 1
    once = -C_ / B_ - A_ * C_**2 / B_**3
    first = sp.series(once, k, 0, 2).removeO()
    full = sp.expand(L.characteristic_roots(order=1)["minus"] / L.omega_y**2)
    assert zero(first - full)
    assert zero(first - (k - 1))  # free of gamma
    naive = sp.series(-C_ / B_, k, 0, 2).removeO()
    assert zero(naive - (k - 1) - g * k)  # the naive root keeps gamma kappa


def test_ch5_by_hand_near_resonant_denominator():
    k, a, b = M.kappa, sp.Symbol("a", positive=True), sp.Symbol("b", positive=True)
    sx, sy = 1 - k / 2 - a**2 / 4, 1 - b**2 / 4
    nu = 2 * sy - sx
    by_hand = 1 - k - nu**2
    eps = sp.Symbol("e")
    scaled = by_hand.subs({k: eps**2 * k, a: eps * a, b: eps * b})
    first = sp.series(scaled, eps, 0, 3).removeO().subs(eps, 1)
    assert zero(first - M.side_line_denominator("x")["first_order"])
    assert zero(first - (2 * b**2 - a**2 - 4 * k) / 2)


def test_ch5_by_hand_sigma_x_from_the_solvability_condition():
    amp, th, da, dth = sp.symbols("a theta Da Dtheta", real=True)
    cond = M.secular_condition("x").lhs
    ph = sp.exp(sp.I * th)
    expr = cond.subs(sp.Derivative(M.A(M.T2), M.T2), (da + sp.I * amp * dth) * ph / 2)
    expr = expr.subs({M.A(M.T2): amp * ph / 2, M.Abar(M.T2): amp / ph / 2})
    expr = sp.expand(sp.simplify(expr / (ph / 2)))
    re, im = (sp.simplify(part) for part in expr.as_real_imag())
    # imaginary part: -omega D2 a = 0; real part: omega a D2 theta + omega^4 a^3/4 = 0
    assert zero(im + M.omega * da)
    assert zero(re - (M.omega * amp * dth + M.omega**4 * amp**3 / 4))
    d2theta = sp.solve(re, dth)[0]
    assert zero(d2theta.subs(amp, M.a0) - M.polar_solution("x")["D2theta"])


def test_ch7_by_hand_self_term_of_the_average():
    t_ = sp.Symbol("t", real=True)
    A_, Ab = D.A, D.Abar
    e = sp.exp(sp.I * t_)
    x = (A_ * e + Ab / e) / 2
    xd = sp.I * (A_ * e - Ab / e) / 2
    forcing = sp.Symbol("kappa") * x + x**3 - x * xd**2

    def average(expr):
        return sp.integrate(sp.expand(expr * sp.exp(-sp.I * t_)), (t_, 0, 2 * sp.pi)) / (2 * sp.pi)

    shares = [average(x**3), average(-x * xd**2)]
    assert zero(shares[0] - sp.Rational(3, 8) * A_**2 * Ab)
    assert zero(shares[1] + sp.Rational(1, 8) * A_**2 * Ab)
    by_hand = -sp.I * average(forcing)
    full_x_only = D.averaged_equations()["A"].subs(D.B, 0)
    assert zero(
        by_hand.subs(sp.Symbol("kappa"), L.kappa) - full_x_only.subs(sp.Symbol("kappa"), L.kappa)
    )


def test_ch7_portrait_level_is_the_derived_hamiltonian():
    """h(P, psi) = H(p, psi)/(2 g N^2) with P = p/N and mu = delta/(g N), both models."""
    Ps, mu = sp.symbols("P mu", positive=True)
    for model in D.MODELS:
        g = D.coefficients(model=model)["coupling"]
        H = D.hamiltonian_p_psi(model=model)
        h_from_H = (H / (2 * g * D.N**2)).subs(D.p, Ps * D.N).subs(D.delta, mu * g * D.N)
        h_portrait = mu * Ps - Ps * (1 - Ps) * (1 - sp.cos(D.psi))
        assert zero(h_from_H - h_portrait), model
    # the numeric level is the formula
    import numpy as np

    Pv, psiv, muv = 0.3, 1.1, 0.4
    assert abs(P.level(Pv, psiv, muv) - (muv * Pv - Pv * (1 - Pv) * (1 - np.cos(psiv)))) < 1e-15


def test_ch7_separatrix_is_the_zero_level_through_p_zero():
    Ps, mu = sp.symbols("P mu", positive=True)
    h = mu * Ps - Ps * (1 - Ps) * (1 - sp.cos(D.psi))
    sep = 1 - mu / (1 - sp.cos(D.psi))
    assert zero(h.subs(Ps, sep))
    # the release level mu P0 lies above it: h at psi = 0 is mu P
    assert zero(h.subs(D.psi, 0) - mu * Ps)
