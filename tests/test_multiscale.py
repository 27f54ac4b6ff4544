"""The method of multiple scales: derivation vs the printed paper, formulas, roots, numerics.

Symbolic tests: ``derived - printed`` is zero, or (for the entries of
:mod:`pendulum.errata`) the difference is exactly the recorded one.
Numeric tests: hand-computed formula values, an independent root finder
(SymPy resultant) for the root-selection rule, and fresh simulations for
the analytic-vs-numeric agreement the paper claims.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from pendulum import modulation, simulate
from pendulum import multiscale as M
from pendulum.records import MODULATION_FIELDS, Modulation

kappa, omega, eps, t = M.kappa, M.omega, M.eps, M.t
T0, T1, T2 = M.T0, M.T1, M.T2
A, Abar, B, Bbar = M.A, M.Abar, M.B, M.Bbar
a, b, a0, b0 = M.a, M.b, M.a0, M.b0
sx, sy, th0, ph0 = M.sigma_x_sym, M.sigma_y_sym, M.theta0, M.phi0
I = sp.I


def zero(expr) -> bool:
    return sp.expand(sp.cancel(sp.expand(expr))) == 0


def first_order_zero(expr, small=(kappa,)) -> bool:
    return zero(M.first_order_in(expr, small=small))


def kappa_key(freq):
    """A derived frequency (in omega) at first order in kappa, like the printed ones."""
    return M.first_order_in(M.to_kappa(freq), small=(kappa,))


def conj(expr, args=(T2,)):
    """Complex conjugate for amplitudes A, B of ``args`` (swap with the barred ones)."""
    rule = {
        A(*args): Abar(*args),
        Abar(*args): A(*args),
        B(*args): Bbar(*args),
        Bbar(*args): B(*args),
        I: -I,
    }
    return expr.xreplace(rule)


# =========================================================== expansions
def test_derivative_expansion_and_x_expansion():
    """eq:derivitive expansion applied twice; eq:x expansion with m = 2."""
    f = sp.Function("f")(T0, T1, T2)
    d2 = sp.expand(M.time_derivative(f, n=2))
    assert zero(d2.coeff(eps, 0) - sp.diff(f, T0, 2))
    assert zero(d2.coeff(eps, 1) - 2 * sp.diff(f, T0, T1))
    assert zero(d2.coeff(eps, 2) - (sp.diff(f, T1, 2) + 2 * sp.diff(f, T0, T2)))
    xs = [sp.Function(f"x_{n}")(T0, T1, T2) for n in (1, 2, 3)]
    assert zero(M.expansion("x") - (eps * xs[0] + eps**2 * xs[1] + eps**3 * xs[2]))


@pytest.mark.parametrize("order", [1, 2, 3])
@pytest.mark.parametrize("var", ["x", "y"])
def test_order_equations(order, var):
    """eq:1 order equation, eq:2 order equation, eq:3 order equation."""
    d, p = M.order_equations()[order][var], M.paper_order_equations()[order][var]
    assert zero(d.lhs - p.lhs)
    assert zero(d.rhs - p.rhs)


def _x1_y1():
    return M.x_n[0](*M.SLOW_TIMES), M.y_n[0](*M.SLOW_TIMES)


def test_first_order_solution():
    """eq:1 order solution solves eq:1 order equation exactly with omega = sqrt(1-kappa);
    the printed frequency 1 - kappa/2 leaves the residual -kappa^2/4 A e^{...}."""
    x1, y1 = _x1_y1()
    eqs = M.order_equations()[1]
    sol = M.first_order_solution()
    for var, f in (("x", x1), ("y", y1)):
        res = (eqs[var].lhs - eqs[var].rhs).subs(f, sol[var]).doit()
        assert zero(res.subs(kappa, 1 - omega**2))
    pr = M.paper_first_order_solution()
    res = (eqs["x"].lhs - eqs["x"].rhs).subs(x1, pr["x"]).doit()
    assert zero(res + kappa**2 / 4 * pr["x"])
    assert zero(M.to_kappa(sol["y"]) - pr["y"])


# ========================================================= second order
def test_second_order_forcing():
    """eq:2 order equation No.2, positive-frequency half."""
    d = M.second_order_forcing()
    p = M.paper_second_order_forcing()
    hx, hy = M.harmonics(d["x"]), M.harmonics(d["y"])
    w = 1 - kappa / 2
    assert zero(hx[omega].subs(omega, w) - M.harmonics(p["x"])[w])
    assert zero(hy[sp.S.One] - M.harmonics(p["y"])[sp.S.One])


def test_erratum_second_order_forcing_drops_cc():
    """Erratum: eq:2 order equation No.2 is printed without its '+ cc'."""
    d = M.harmonics(M.second_order_forcing()["x"])
    p = M.harmonics(M.paper_second_order_forcing()["x"])
    assert set(d) == {omega, -omega}
    assert set(p) == {1 - kappa / 2}
    assert zero(d[-omega] - conj(d[omega], (T1, T2)))


def test_second_order_secular_eq_D1AB():
    assert M.second_order_secular() == {"D1A": 0, "D1B": 0}


# ========================================================== third order
def test_third_order_forcing_x_hand_derived():
    """The eps^3 forcing of x, harmonic by harmonic, as derived by hand.

    x1 (D0 x1)^2 + x1^2 D0^2 x1 gives -2 omega^2 A^2 Abar and -2 omega^2 A^3; the cross
    terms x1 (D0 y1)^2 + x1 y1 D0^2 y1 give -2 A B^2, -2 Abar B^2 and cancel at e^{i omega}.
    """
    A_, Ab, B_ = A(T2), Abar(T2), B(T2)
    expected = {
        omega: 2 * omega**4 * A_**2 * Ab - 2 * I * omega * sp.diff(A_, T2),
        3 * omega: 2 * omega**4 * A_**3,
        omega + 2: 2 * omega**2 * A_ * B_**2,
        2 - omega: 2 * omega**2 * Ab * B_**2,
    }
    got = M.third_order_forcing("x")
    assert set(got) == set(expected)
    for f, c in expected.items():
        assert zero(got[f] - c)


def test_third_order_forcing_y_hand_derived():
    A_, B_, Bb = A(T2), B(T2), Bbar(T2)
    expected = {
        sp.S.One: 2 * B_**2 * Bb - 2 * I * sp.diff(B_, T2),
        sp.S(3): 2 * B_**3,
        2 * omega + 1: 2 * omega**2 * A_**2 * B_,
        2 * omega - 1: 2 * omega**2 * A_**2 * Bb,
    }
    got = M.third_order_forcing("y")
    assert set(got) == set(expected)
    for f, c in expected.items():
        assert zero(got[f] - c)


@pytest.mark.parametrize("var", ["x", "y"])
def test_third_order_forcing_is_real(var):
    """Negative-frequency harmonics are the complex conjugates (the '+ cc')."""
    full = M.third_order_forcing(var, positive_only=False)
    for f, c in full.items():
        assert -f in full
        assert zero(full[-f] - conj(c))


def test_erratum_to_solve_x3_factor_two():
    """Erratum: the non-secular forcing in eq:to solve x3 is twice the printed one."""
    derived = {kappa_key(f): M.to_kappa(c) for f, c in M.third_order_forcing("x").items()}
    printed = M.paper_third_order_forcing()
    assert set(derived) == set(printed)
    for f in printed:
        if f == 1 - kappa / 2:
            continue  # secular term: see test_third_order_secular_coefficient
        assert zero(derived[f] - 2 * printed[f])
        assert not zero(derived[f] - printed[f])


def test_erratum_to_solve_x3_is_a_misprint_only():
    """eq:full x3's prefactor (1-kappa)/4 is the *derived* forcing 2(1-kappa) A Bbar^2-type
    coefficient with A = a0/2, B = b0/2; the printed forcing would give (1-kappa)/8."""
    side = 2 * sy - sx
    full = M.paper_particular_solution()[side]
    printed_forcing = M.paper_third_order_forcing()[1 + kappa / 2]
    from_print = printed_forcing.subs({Abar(T2): a0 / 2, B(T2): b0 / 2})
    response_print = from_print / ((1 - kappa) - side**2) * sp.exp(I * (2 * ph0 - th0))
    assert zero(full - 2 * response_print)


def test_third_order_secular_coefficient():
    """Approximation: the resonant coefficient of eq:to solve x3 agrees to first order in kappa."""
    derived = M.to_kappa(M.third_order_forcing("x")[omega])
    printed = M.paper_third_order_forcing()[1 - kappa / 2]
    assert first_order_zero(derived - printed)
    assert not zero(derived - printed)
    # no |B|^2 A term: sigma_x does not depend on b at this order
    assert sp.diff(derived, B(T2)) == 0 and sp.diff(derived, Bbar(T2)) == 0


def test_secular_condition_eq_solve_A():
    d = M.to_kappa(M.secular_condition("x").lhs)
    p = M.paper_secular_condition().lhs
    assert first_order_zero(d - p)
    assert not zero(d - p)
    dy = M.secular_condition("y").lhs
    assert zero(dy - (-I * sp.diff(B(T2), T2) + B(T2) ** 2 * Bbar(T2)))


def test_polar_solution_eq_A():
    ps, pp = M.polar_solution("x"), M.paper_polar_solution()
    assert ps["D2a"] == 0
    assert zero(ps["D2theta"] + omega**3 * a0**2 / 4)
    assert first_order_zero(M.to_kappa(ps["D2theta"]) - pp["D2theta"])
    arg_d = sp.log(M.to_kappa(ps["amplitude"]) / (a0 / 2)).expand(force=True)
    arg_p = sp.log(pp["A"] / (a0 / 2)).expand(force=True)
    assert first_order_zero(arg_d - arg_p)
    # independent check: A(T2) = a0/2 exp(i(rate T2 + theta0)) solves the secular condition
    rate = ps["D2theta"]
    sol = {
        A(T2): a0 / 2 * sp.exp(I * (rate * T2 + th0)),
        Abar(T2): a0 / 2 * sp.exp(-I * (rate * T2 + th0)),
    }
    res = M.secular_condition("x").lhs.subs(sol).doit()
    assert zero(sp.powsimp(sp.expand(res)))


def test_polar_solution_eq_B():
    ps, pp = M.polar_solution("y"), M.paper_polar_solution()
    assert ps["D2a"] == 0
    assert zero(ps["D2theta"] - pp["D2phi"])
    assert zero(ps["amplitude"] - pp["B"])


def test_slow_frequencies():
    """sigma_x, sigma_y under eq:full x3."""
    d, p = M.slow_frequencies(), M.paper_slow_frequencies()
    assert first_order_zero(d["sigma_x_kappa"] - p["sigma_x"], (kappa, a0))
    assert not zero(d["sigma_x_kappa"] - p["sigma_x"])
    assert first_order_zero(p["sigma_x"] - p["sigma_x_first_order"], (kappa, a0))
    assert zero(d["sigma_x_first_order"] - (1 - a**2 / 4 - kappa / 2))
    assert zero(d["sigma_y"] - p["sigma_y"])


# =================================================== particular solution
def test_full_x3_eq_full_x3():
    d, p = M.particular_solution("x"), M.paper_particular_solution()
    assert set(d) == set(p)
    for f in p:
        assert zero(d[f] - p[f])


def test_y3_particular_solution_hand_derived():
    c = 1 - kappa
    expected = {
        3 * sy: b0**3 / 4 * sp.exp(3 * I * ph0) / (1 - 9 * sy**2),
        2 * sx + sy: c * a0**2 * b0 / 4 * sp.exp(I * (2 * th0 + ph0)) / (1 - (2 * sx + sy) ** 2),
        2 * sx - sy: c * a0**2 * b0 / 4 * sp.exp(I * (2 * th0 - ph0)) / (1 - (2 * sx - sy) ** 2),
    }
    d = M.particular_solution("y")
    assert set(d) == set(expected)
    for f in expected:
        assert zero(d[f] - expected[f])


@pytest.mark.parametrize("var", ["x", "y"])
def test_only_the_side_term_has_a_small_denominator(var):
    sizes = sorted(M.denominator_sizes(var).values())
    assert sizes == [-8, -8, 0]


def test_short_x3_eq_short_x3():
    d, p = M.short_particular_solution("x"), M.paper_short_particular_solution()
    assert set(d) == set(p)
    for f in p:
        assert zero(d[f] - p[f])


def test_final_solution_eq_x_y_final():
    """eq:x & y final: exact side denominators, and their first-order truncation = print."""
    d, p = M.final_solution(), M.paper_final_solution()
    for var in ("x", "y"):
        assert zero(d[var] - p[var])
    raw = M.final_solution(linearised=False)
    c = 1 - kappa
    expected_x = a * sp.cos(sx * t) + c * a * b**2 / (2 * (c - (2 * sy - sx) ** 2)) * sp.cos(
        (2 * sy - sx) * t
    )
    expected_y = b * sp.cos(sy * t) + c * a**2 * b / (2 * (1 - (2 * sx - sy) ** 2)) * sp.cos(
        (2 * sx - sy) * t
    )
    assert zero(raw["x"] - expected_x)
    assert zero(raw["y"] - expected_y)
    # the printed denominator 2b^2 - a^2 - 4 kappa is the first-order part of 2(1-k-(2sy-sx)^2)
    sig = {sx: 1 - a**2 / 4 - kappa / 2, sy: 1 - b**2 / 4}
    den = (2 * (c - (2 * sy - sx) ** 2)).subs(sig)
    assert zero(M.first_order_in(den, small=(kappa, a, b)) - (2 * b**2 - a**2 - 4 * kappa))


def test_initial_phases_release_from_rest():
    v = M.initial_phases()
    for var in ("x", "y"):
        assert v[var].subs({th0: 0, ph0: 0}) == 0
        assert v[var].subs({th0: sp.Rational(3, 10), ph0: 0}) != 0


def test_modulation_period_eq_T():
    d = M.modulation_period()
    assert zero(d["delta_sigma_first_order"] - (a**2 - b**2 + 2 * kappa) / 4)
    assert zero(d["T"] - M.paper_modulation_period())
    assert not zero(d["delta_sigma"] - d["delta_sigma_first_order"])


def test_release_equations_eq_x0_y0():
    d, p = M.release_equations(), M.paper_release_equations()
    assert zero(d["x0"] - p["x0"])
    assert zero(d["y0"] - p["y0"])


def test_modulation_depths_zeta():
    d = M.modulation_depths()
    assert zero(d["x"] - M.paper_modulation_depths()["x"])
    assert zero(d["y"] - (1 - kappa) * a**2 / (2 * a**2 - b**2 + 4 * kappa))


def test_side_frequencies():
    sf = M.side_frequencies()
    ds = sy - sx
    assert zero(sf["x"] - (sx + 2 * ds))
    assert zero(sf["y"] - (sy - 2 * ds))


def test_derivation_covers_every_listed_equation():
    labels = {s.label for s in M.derivation()}
    listed = {
        "eq:derivitive expansion",
        "eq:x expansion",
        "eq:1 order equation",
        "eq:2 order equation",
        "eq:3 order equation",
        "eq:to solve x3",
        "eq:solve A",
        "eq:A",
        "eq:B",
        "eq:full x3",
        "eq:short x3",
        "eq:x & y final",
        "eq:T",
        "eq:x0 & y0",
    }
    assert listed <= labels


# ============================================================ formulas
def test_formula_values_hand_computed():
    """kappa = 0.01, a = 0.03, b = 0.06, by hand."""
    k, av, bv = 0.01, 0.03, 0.06
    assert M.sigma_x(k, av, b=bv) == pytest.approx(0.994775, abs=1e-15)  # 1 - .000225 - .005
    assert M.sigma_x(k, av, b=bv, form="printed") == pytest.approx(0.994778375, abs=1e-15)
    assert M.sigma_x(k, av, b=bv, form="exact-kappa") == pytest.approx(0.994765803655005, abs=1e-14)
    assert M.sigma_y(k, av, bv) == pytest.approx(0.9991, abs=1e-15)  # 1 - .0009
    assert M.delta_sigma(k, av, bv) == pytest.approx(0.004325, abs=1e-15)
    assert M.period(k, av, bv) == pytest.approx(4 * math.pi / 0.0173, rel=1e-13)
    assert M.zeta_x(k, av, bv) == pytest.approx(-0.003564 / 0.0337, rel=1e-13)
    assert M.zeta_y(k, av, bv) == pytest.approx(0.000891 / 0.0382, rel=1e-13)


def test_formula_functions_match_the_derivation():
    """The numeric formulas are the lambdified symbolic results."""
    sf, mp, md = M.slow_frequencies(), M.modulation_period(), M.modulation_depths()
    sigx = sp.lambdify((kappa, a), sf["sigma_x_kappa"].subs(a0, a / eps))
    sigx1 = sp.lambdify((kappa, a), sf["sigma_x_first_order"])
    per = sp.lambdify((kappa, a, b), mp["T"])
    zx, zy = (sp.lambdify((kappa, a, b), md[v]) for v in ("x", "y"))
    rng = np.random.default_rng(1)
    for _ in range(40):
        k, av, bv = rng.uniform(0.005, 0.5), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)
        assert M.sigma_x(k, av, b=bv, form="exact-kappa") == pytest.approx(sigx(k, abs(av)), 1e-13)
        assert M.sigma_x(k, av, b=bv) == pytest.approx(sigx1(k, abs(av)), rel=1e-13)
        assert M.period(k, av, bv) == pytest.approx(abs(per(k, abs(av), abs(bv))), rel=1e-12)
        assert M.zeta_x(k, av, bv) == pytest.approx(zx(k, abs(av), abs(bv)), rel=1e-12)
        assert M.zeta_y(k, av, bv) == pytest.approx(zy(k, abs(av), abs(bv)), rel=1e-12)


def test_formulas_vectorise():
    k = np.array([0.01, 0.05, 0.1])
    got = M.sigma_x(k, 0.03, b=0.06)
    assert isinstance(got, np.ndarray) and got.shape == (3,)
    assert got == pytest.approx(1 - 0.03**2 / 4 - k / 2)
    assert M.period(0.01, np.array([0.03, 0.04]), 0.06).shape == (2,)


def test_period_at_kappa_zero_is_finite_as_printed():
    """Known fact (DESIGN.md): eq:T is finite at kappa = 0 ..."""
    assert M.period(0.0, 0.03, 0.06) == pytest.approx(4 * math.pi / 0.0027)


def test_kappa_zero_numerics_show_no_modulation_while_eq_T_is_finite():
    """... while a release from rest at kappa = 0 shows no modulation at all."""
    pred = M.predict_from_amplitudes(0.0, 0.03, 0.06)
    num = modulation(simulate(0.0, 0.03, 0.06, t_max=4000))
    assert pred.period is not None and math.isfinite(pred.period)
    assert num.period is None


# ======================================================= root selection
def _independent_roots(kv, x0, y0, precise=False):
    """All real roots of eq:x0 & y0 along the ray (s x0, s y0), via a SymPy resultant.

    Independent of pendulum.multiscale: clears the denominators, eliminates b
    with sympy.resultant and returns a function ``roots(s) -> list of (a, b)``.
    With ``precise`` the resultant's roots are found with mpmath at 50 digits
    (needed for the near-double roots next to the pole 2a^2 - b^2 + 4 kappa = 0).
    """
    av, bv, s = sp.symbols("a b s")
    k, X0, Y0 = (sp.nsimplify(v) for v in (kv, x0, y0))
    c = 1 - k
    dx, dy = 2 * bv**2 - av**2 - 4 * k, 2 * av**2 - bv**2 + 4 * k
    p1 = sp.expand(av * (dx + c * bv**2) - s * X0 * dx)
    p2 = sp.expand(bv * (dy + c * av**2) - s * Y0 * dy)
    res = sp.Poly(sp.resultant(p1, p2, bv), av)
    mods = "mpmath" if precise else "numpy"
    coeffs = [sp.lambdify(s, cf, modules=mods) for cf in res.all_coeffs()]
    p1c = [sp.lambdify((av, s), cf, modules=mods) for cf in sp.Poly(p1, bv).all_coeffs()]
    p2f = sp.lambdify((av, bv, s), p2, modules=mods)
    dxf = sp.lambdify((av, bv), dx, modules=mods)
    dyf = sp.lambdify((av, bv), dy, modules=mods)

    def polyroots(cs):
        if not precise:
            return [complex(r) for r in np.roots([float(q) for q in cs])]
        with mpmath.workdps(50):
            return [complex(r) for r in mpmath.polyroots(cs, maxsteps=400, extraprec=400)]

    def roots(sv):
        if precise:
            sv = mpmath.mpf(sv)
        with mpmath.workdps(50):
            out = []
            for ar in polyroots([f(sv) for f in coeffs]):
                if abs(ar.imag) > (1e-20 if precise else 1e-9):
                    continue
                ar = mpmath.mpf(ar.real) if precise else ar.real
                cands = [r.real for r in polyroots([f(ar, sv) for f in p1c]) if abs(r.imag) < 1e-9]
                if not cands:
                    continue
                br = min(cands, key=lambda q: abs(p2f(ar, q, sv)))
                if precise:
                    br = mpmath.findroot(lambda q, ar=ar: p2f(ar, q, sv), br)
                dxv, dyv = dxf(ar, br), dyf(ar, br)
                if abs(dxv) < 1e-12 or abs(dyv) < 1e-12:
                    continue
                # residuals of the cleared (polynomial) equations: well conditioned near poles
                r1 = ar * (dxv + (1 - kv) * br**2) - sv * x0 * dxv
                r2 = br * (dyv + (1 - kv) * ar**2) - sv * y0 * dyv
                if abs(r1) < 1e-12 and abs(r2) < 1e-12:
                    ar, br = float(ar), float(br)
                    if not any(abs(ar - p) + abs(br - q) < 1e-8 for p, q in out):
                        out.append((ar, br))
        return out

    return roots


def _track_from_small_amplitude(kv, x0, y0, n=400):
    """Follow the root that starts at (s x0, s y0) for small s, by nearest neighbour."""
    roots = _independent_roots(kv, x0, y0)
    s_grid = np.linspace(1e-3, 1.0, n)
    start = roots(s_grid[0])
    cur = min(start, key=lambda r: math.hypot(r[0] - s_grid[0] * x0, r[1] - s_grid[0] * y0))
    assert math.hypot(cur[0] / (s_grid[0] * x0) - 1, cur[1] / (s_grid[0] * y0) - 1) < 1e-3
    for sv in s_grid[1:]:
        rs = sorted(roots(sv), key=lambda r: math.hypot(r[0] - cur[0], r[1] - cur[1]))
        d0 = math.hypot(rs[0][0] - cur[0], rs[0][1] - cur[1])
        if len(rs) > 1:  # the continuation is unambiguous at this resolution
            d1 = math.hypot(rs[1][0] - cur[0], rs[1][1] - cur[1])
            assert d0 < 0.2 * d1
        cur = rs[0]
    return cur, roots(1.0)


def test_root_selection_unique_small_amplitude_root():
    """kappa = 0.01, (0.03, 0.06): one root of the size of the release point.

    eq:x0 & y0 always has two more real roots, near b = +-2 sqrt(kappa) whatever
    the release point (they sit next to the pole 2a^2 - b^2 + 4 kappa = 0); as
    the release shrinks they stay there while the small-amplitude root -> 0.
    """
    roots = _independent_roots(0.01, 0.03, 0.06, precise=True)
    for sv in (1e-3, 1.0):
        rs = roots(sv)
        small = [r for r in rs if abs(r[0]) < 2 * sv * 0.03 and abs(r[1]) < 2 * sv * 0.06]
        assert len(small) == 1
        others = [r for r in rs if r not in small]
        assert len(others) == 2
        for r in others:
            assert abs(abs(r[1]) - 0.2) < (1e-3 if sv < 1 else 0.01)
    assert M.amplitudes(0.01, 0.03, 0.06) == pytest.approx(small[0], rel=1e-10)
    assert np.allclose(sorted(M.amplitude_roots(0.01, 0.03, 0.06)), sorted(rs), rtol=1e-7)


@pytest.mark.parametrize("x0, y0", [(0.04, 0.08), (0.1, 0.2)])
def test_root_selection_picks_the_continuous_root(x0, y0):
    """Several real roots; the rule returns the one connected to the small-amplitude limit.

    (0.04, 0.08) is the paper's comparison case (2 real roots); at (0.1, 0.2),
    its large-amplitude example, there are 5 and the connected root is not the
    one nearest to (x0, y0): the rule is continuity, not proximity.
    """
    tracked, all_roots = _track_from_small_amplitude(0.01, x0, y0)
    assert len(all_roots) >= 2
    got = M.amplitudes(0.01, x0, y0)
    assert got == pytest.approx(tracked, rel=1e-8)
    assert np.allclose(sorted(M.amplitude_roots(0.01, x0, y0)), sorted(all_roots), rtol=1e-7)
    if (x0, y0) == (0.1, 0.2):
        nearest = min(all_roots, key=lambda r: math.hypot(r[0] - x0, r[1] - y0))
        assert nearest != pytest.approx(got, rel=1e-3)


def test_root_selection_signs_follow_the_release_point():
    av, bv = M.amplitudes(0.01, 0.03, 0.06)
    assert M.amplitudes(0.01, -0.03, 0.06) == pytest.approx((-av, bv), rel=1e-12)
    assert M.amplitudes(0.01, 0.03, -0.06) == pytest.approx((av, -bv), rel=1e-12)


@settings(max_examples=200, deadline=None)
@given(
    kv=st.floats(1e-4, 0.95),
    x0=st.floats(-0.6, 0.6).filter(lambda v: abs(v) > 1e-6),
    y0=st.floats(-0.6, 0.6).filter(lambda v: abs(v) > 1e-6),
)
def test_branch_reaches_every_release_point_when_kappa_positive(kv, x0, y0):
    """For kappa > 0 and x0 y0 != 0 the continuation never ends: the returned root solves
    eq:x0 & y0, keeps the signs of (x0, y0) and the denominators' small-amplitude signs."""
    av, bv = M.amplitudes(kv, x0, y0)
    dx, dy = 2 * bv**2 - av**2 - 4 * kv, 2 * av**2 - bv**2 + 4 * kv
    assert dx < 0 < dy
    assert av * x0 > 0 and bv * y0 > 0
    scale = max(abs(x0), abs(y0))
    assert abs(av + (1 - kv) * av * bv**2 / dx - x0) <= 1e-12 * scale
    assert abs(bv + (1 - kv) * av**2 * bv / dy - y0) <= 1e-12 * scale


def test_small_release_amplitudes_are_the_line_amplitudes():
    av, bv = M.amplitudes(0.05, 1e-4, 2e-4)
    assert av == pytest.approx(1e-4, rel=1e-6) and bv == pytest.approx(2e-4, rel=1e-6)


def test_release_on_an_axis():
    assert M.amplitudes(0.01, 0.05, 0.0) == (0.05, 0.0)
    assert M.amplitudes(0.01, 0.0, 0.1) == (0.0, 0.1)


def test_no_physical_root_at_kappa_zero():
    """kappa = 0: the roots scale with the release point, none tends to (x0, y0)."""
    roots = _independent_roots(0.0, 0.03, 0.06)
    small, full = roots(1e-3), roots(1.0)
    assert len(small) == len(full) > 0
    for r in full:  # homogeneous: every root at s is s times a root at s = 1
        assert any(abs(1e-3 * r[0] - p) + abs(1e-3 * r[1] - q) < 1e-9 for p, q in small)
        assert abs(r[0] / 0.03 - 1) + abs(r[1] / 0.06 - 1) > 0.1
    with pytest.raises(M.NoPhysicalRoot, match="outside the validity of the non-resonant"):
        M.amplitudes(0.0, 0.03, 0.06)
    with pytest.raises(M.NoPhysicalRoot):
        M.predict(0.0, 0.03, 0.06)


def test_no_physical_root_where_a_denominator_crosses_zero():
    """On the y axis the branch (0, s y0) reaches 2b^2 - a^2 - 4 kappa = 0 at y0^2 = 2 kappa."""
    with pytest.raises(M.NoPhysicalRoot) as info:
        M.amplitudes(0.01, 0.0, 0.2)
    msg = str(info.value)
    assert isinstance(info.value, ValueError)
    assert "2b^2 - a^2 - 4kappa" in msg
    assert "release amplitudes are outside the validity of the non-resonant expansion" in msg


def test_amplitudes_solve_eq_x0_y0():
    rel = M.paper_release_equations()
    fx, fy = (sp.lambdify((kappa, a, b), rel[v]) for v in ("x0", "y0"))
    for kv, x0, y0 in [(0.01, 0.03, 0.06), (0.1, 0.03, 0.06), (0.01, 0.06, 0.12), (0.3, 0.2, 0.1)]:
        av, bv = M.amplitudes(kv, x0, y0)
        assert fx(kv, av, bv) == pytest.approx(x0, abs=1e-14)
        assert fy(kv, av, bv) == pytest.approx(y0, abs=1e-14)


# ============================================================ bad input
@pytest.mark.parametrize("bad", [-0.1, 1.0, 1.5, float("nan"), float("inf")])
@pytest.mark.parametrize(
    "call",
    [
        lambda k: M.amplitudes(k, 0.03, 0.06),
        lambda k: M.predict(k, 0.03, 0.06),
        lambda k: M.trajectory(k, 0.03, 0.06, [0.0, 1.0]),
        lambda k: M.sigma_x(k, 0.03, b=0.06),
        lambda k: M.sigma_y(k, 0.03, 0.06),
        lambda k: M.period(k, 0.03, 0.06),
        lambda k: M.zeta_x(k, 0.03, 0.06),
        lambda k: M.zeta_y(k, 0.03, 0.06),
        lambda k: M.predict_from_amplitudes(k, 0.03, 0.06),
    ],
)
def test_bad_kappa(call, bad):
    with pytest.raises(ValueError) as info:
        call(bad)
    msg = str(info.value)
    assert "kappa" in msg and "0 <= kappa < 1" in msg and repr(bad) in msg


@pytest.mark.parametrize("name", ["x0", "y0"])
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_bad_release_point(name, bad):
    kw = {"x0": 0.03, "y0": 0.06, name: bad}
    for f in (M.amplitudes, M.predict):
        with pytest.raises(ValueError) as info:
            f(0.01, **kw)
        msg = str(info.value)
        assert name in msg and repr(bad) in msg and "x0**2 + y0**2 < 1" in msg


def test_release_point_outside_the_string_length():
    with pytest.raises(ValueError, match=r"x0\*\*2 \+ y0\*\*2 < 1"):
        M.predict(0.01, 0.8, 0.8)


@pytest.mark.parametrize("name", ["a", "b"])
def test_bad_amplitude(name):
    kw = {"a": 0.03, "b": 0.06, name: float("nan")}
    with pytest.raises(ValueError, match=rf"{name} must be a finite real number \(-inf < {name}"):
        M.zeta_x(0.01, **kw)


def test_bad_form_and_rest():
    with pytest.raises(ValueError, match="form must be one of"):
        M.sigma_x(0.01, 0.03, form="second-order")
    with pytest.raises(ValueError, match="at rest"):
        M.predict(0.01, 0.0, 0.0)


# ============================================== analytic vs numeric
def _fresh(kv, x0, y0):
    pred = M.predict(kv, x0, y0)
    num = modulation(simulate(kv, x0, y0, t_max=10 * pred.period))
    return pred, num, M.predict(kv, x0, y0, form="exact-kappa")


@pytest.fixture(scope="module")
def alpha_sweep():
    """kappa = 0.01, x0 = alpha, y0 = 2 alpha: the range where the paper says they agree."""
    return {al: _fresh(0.01, al, 2 * al) for al in (0.01, 0.02, 0.03)}


@pytest.fixture(scope="module")
def kappa_sweep():
    """x0 = 0.03, y0 = 0.06, kappa from 0.01 to 0.1 (the paper's Fig. zetax_kappa range)."""
    return {kv: _fresh(kv, 0.03, 0.06) for kv in (0.01, 0.02, 0.05, 0.1)}


def test_predict_and_modulation_are_the_same_record(alpha_sweep):
    pred, num, _ = alpha_sweep[0.02]
    assert type(pred) is type(num) is Modulation
    assert pred.source == "multiscale" and num.source == "numerics"
    for f in MODULATION_FIELDS:  # the same fields are present, with the same signs
        p, n = getattr(pred, f), getattr(num, f)
        assert (p is None) == (n is None), f
        assert math.copysign(1, p) == math.copysign(1, n), f
    assert {"a", "b", "kappa", "x0", "y0"} <= set(pred.meta)


def test_alpha_sweep_delta_sigma_within_2_percent(alpha_sweep):
    for al, (pred, num, _) in alpha_sweep.items():
        assert abs(pred.delta_sigma / num.delta_sigma - 1) <= 0.02, al
        assert abs(pred.period / num.period - 1) <= 0.02, al


def test_alpha_sweep_sigma_x_within_1e_4(alpha_sweep):
    for al, (pred, num, _) in alpha_sweep.items():
        assert abs(pred.sigma_x - num.sigma_x) <= 1e-4, al
        assert abs(pred.sigma_x_side - num.sigma_x_side) <= 1e-4, al


def test_alpha_sweep_sigma_y_within_1e_4(alpha_sweep):
    """The issue's sigma_x tolerance, applied to the y lines."""
    for al, (pred, num, _) in alpha_sweep.items():
        assert abs(pred.sigma_y - num.sigma_y) <= 1e-4, al
        assert abs(pred.sigma_y_side - num.sigma_y_side) <= 1e-4, al


def _zeta_checks(pred, num, label):
    """Same sign, and within 20% (the paper prints no tolerance for zeta; 20% is a
    sanity bound on 'the analytical solutions are consistent with numerical solutions')."""
    for f in ("zeta_x", "zeta_y"):
        p, n = getattr(pred, f), getattr(num, f)
        assert p * n > 0, (label, f)
        assert abs(p / n - 1) <= 0.2, (label, f, p, n)


def test_alpha_sweep_zeta(alpha_sweep):
    for al, (pred, num, _) in alpha_sweep.items():
        _zeta_checks(pred, num, al)
    # the analytic depths converge to the numerical ones as the amplitude shrinks:
    # the relative error at alpha = 0.01 is at most a third of that at alpha = 0.03
    for f in ("zeta_x", "zeta_y"):
        err = {al: abs(getattr(p, f) / getattr(n, f) - 1) for al, (p, n, _) in alpha_sweep.items()}
        assert err[0.01] <= err[0.03] / 3, (f, err)


def test_kappa_sweep_against_numerics(kappa_sweep):
    """x0 = 0.03, y0 = 0.06: Delta sigma within 3% for kappa in [0.01, 0.1].

    The sigma lines of the paper's (first-order) form may be off by its known
    truncation error |1 - kappa/2 - sqrt(1-kappa)| per sigma_x they contain,
    plus the 1e-4 of the alpha sweep; the 'exact-kappa' form is held to 1e-4.
    """
    weight = {"sigma_x": 1, "sigma_x_side": 1, "sigma_y": 0, "sigma_y_side": 2}
    for kv, (pred, num, exact) in kappa_sweep.items():
        assert abs(pred.delta_sigma / num.delta_sigma - 1) <= 0.03, kv
        assert abs(pred.period / num.period - 1) <= 0.03, kv
        trunc = abs(1 - kv / 2 - math.sqrt(1 - kv))
        for f, w in weight.items():
            assert abs(getattr(pred, f) - getattr(num, f)) <= w * trunc + 1e-4, (kv, f)
            assert abs(getattr(exact, f) - getattr(num, f)) <= 1e-4, (kv, f)
        assert abs(exact.delta_sigma / num.delta_sigma - 1) <= 0.03, kv
        _zeta_checks(pred, num, kv)


def test_axis_release_has_the_same_missing_fields_as_numerics():
    pred = M.predict(0.01, 0.0, 0.05)
    num = modulation(simulate(0.01, 0.0, 0.05, t_max=3000))
    for f in MODULATION_FIELDS:
        assert (getattr(pred, f) is None) == (getattr(num, f) is None), f
    assert pred.sigma_y == pytest.approx(num.sigma_y, abs=1e-4)


def test_trajectory_release_point_and_agreement():
    """x(0) = x0, y(0) = y0, x'(0) = y'(0) = 0; and within 2% of the release amplitude
    of a fresh simulation over one modulation period at kappa = 0.01, (0.02, 0.04)."""
    kv, x0, y0 = 0.01, 0.02, 0.04
    xa, ya = M.trajectory(kv, x0, y0, [0.0, 1e-6])
    assert xa[0] == pytest.approx(x0, abs=1e-15) and ya[0] == pytest.approx(y0, abs=1e-15)
    assert abs(xa[1] - xa[0]) < 1e-12 and abs(ya[1] - ya[0]) < 1e-12
    T = M.predict(kv, x0, y0).period
    traj = simulate(kv, x0, y0, t_max=T)
    xa, ya = M.trajectory(kv, x0, y0, traj.t)
    assert np.max(np.abs(xa - traj.x)) <= 0.02 * y0
    assert np.max(np.abs(ya - traj.y)) <= 0.02 * y0
