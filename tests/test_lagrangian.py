"""The symbolic derivation of section II against the printed equations and the numerics.

Each symbolic test computes ``derived - printed`` and asserts it is zero
(``sympy.expand``/``cancel`` on small expressions, no blind ``simplify``).
The property tests compare ``lambdify`` of the derived equations with the
hand-written right-hand sides and energies of :mod:`pendulum.models`.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from pendulum import lagrangian as L
from pendulum.models import get_model

x, y, X, t = L.x, L.y, L.X, L.t
kappa, gamma = L.kappa, L.gamma


def zero(expr) -> bool:
    return sp.expand(sp.cancel(sp.expand(expr))) == 0


# ------------------------------------------------------------ Lagrangians
def test_lagrangian_eq_Lxy():
    """eq:Lxy follows from x_c = X + x, y_c = y, z_c = (x^2+y^2)/(2l) (eq:coordinate_zc)."""
    assert zero(L.lagrangian() - L.paper_lagrangian())


def test_exact_lagrangian_differs_by_the_spherical_term():
    """Untruncated z_c: to fourth order in the amplitudes the only change to eq:Lxy is
    the potential term -m g (x^2+y^2)^2/(8 l^3) (a sphere instead of a paraboloid)."""
    d = sp.Symbol("delta", positive=True)
    scale = {x: d * x, y: d * y}
    diff = (L.lagrangian(exact=True) - L.lagrangian()).subs(scale).doit()
    series = sp.series(diff, d, 0, 6).removeO()
    expected = -L.m * L.g * (x**2 + y**2) ** 2 / (8 * L.l**3) * d**4
    assert zero(series - expected)


# ------------------------------------------------------ equations of motion
@pytest.mark.parametrize("name", ["x", "y", "X"])
def test_euler_lagrange_eq_3D_equations(name):
    derived = L.equations_of_motion()[name]
    printed = L.paper_3d_equations()[name]
    assert zero(derived - printed)


@pytest.mark.parametrize("name", ["x", "y"])
def test_highlighted_terms_come_from_vertical_motion(name):
    """The red terms equal d/dt d(v_z^2/2)/dq' - d(v_z^2/2)/dq."""
    printed, from_vz = L.vertical_kinetic_terms()[name]
    assert zero(printed - from_vz)


@pytest.mark.parametrize("name", ["x", "y", "X"])
def test_generating_system(name):
    assert zero(L.generating_system()[name] - L.paper_generating_system()[name])


def test_trial_matrix_is_the_printed_determinant():
    lam, wy, wX = L.lam, L.omega_y, L.omega_X
    printed = sp.Matrix([[lam**2, lam**2 + wy**2], [(1 + gamma) * lam**2 + wX**2, lam**2]])
    assert (L.trial_solution_matrix() - printed).applyfunc(sp.expand) == sp.zeros(2, 2)


def test_characteristic_equation():
    """det = 0 is the printed quartic (the determinant is minus the printed polynomial)."""
    assert zero(L.characteristic_equation() + L.paper_characteristic_equation())


def test_two_omegas_first_order_roots():
    """eq:two omegas: the exact roots, expanded to first order in kappa."""
    r, p = L.characteristic_roots(order=1), L.paper_two_omegas()
    assert zero(r["minus"] - p["minus"])
    assert zero(r["plus"] - p["plus"])
    # the exact roots solve the printed quartic
    lam2 = sp.Symbol("L2")
    quartic = L.paper_characteristic_equation().subs(L.lam**2, lam2)
    quartic = quartic.subs({L.lam: sp.sqrt(lam2), L.omega_X: L.omega_y / sp.sqrt(kappa)})
    for key in ("minus_exact", "plus_exact"):
        val = quartic.subs(lam2, r[key])
        for kv, gv in ((sp.Rational(1, 100), sp.Rational(1, 10)), (sp.Rational(1, 5), 2)):
            num = complex(
                val.subs({kappa: kv, gamma: gv, L.omega_y: sp.Rational(13, 10)}).evalf(50)
            )
            assert abs(num) < 1e-30
    # and the first-order form is off by O(kappa^2) only
    for kv in (1e-2, 1e-3):
        exact = float(r["minus_exact"].subs({kappa: kv, gamma: 0.1, L.omega_y: 1}))
        assert abs(exact - (-(1 - kv))) < 2 * kv**2


def test_amplitude_ratios_eq_lambda_cases():
    r, p = L.amplitude_ratios(), L.paper_amplitude_ratios()
    assert zero(r["minus"] - p["minus"])
    assert zero(r["plus"] - p["plus"])


# --------------------------------------------------------------- reduction
@pytest.mark.parametrize("name", ["x", "y"])
def test_reduction_eq_simplified_equations(name):
    """X = kappa/(1-kappa) x in eq:3D equations gives eq:simplified equations."""
    assert zero(L.reduced_equations()[name] - L.paper_simplified_equations()[name])


def test_reduced_lagrangian_generates_simplified_equations():
    ex, ey = L.euler_lagrange(L.reduced_lagrangian(), (x, y))
    printed = L.paper_simplified_equations()
    assert zero(ex * (1 - kappa) - printed["x"])
    assert zero(ey - printed["y"])


def test_linear_model_is_the_reduced_generating_system():
    ex, ey = L.euler_lagrange(L.model_lagrangian("linear"), (x, y))
    assert zero(ex * (1 - kappa) - (sp.diff(x, t, 2) + (1 - kappa) * x))
    assert zero(ey - (sp.diff(y, t, 2) + y))


def test_rod_model_lagrangian_is_dimensionless_eq_Lxy():
    """L/(m l^2 omega_y^2) of eq:Lxy, with omega_X^2/omega_y^2 = 1/kappa."""
    h = sp.Rational(1, 2)
    d = sp.diff
    expected = (
        h * ((d(x, t) + d(X, t)) ** 2 + d(y, t) ** 2)
        + h * gamma * d(X, t) ** 2
        - X**2 / (2 * kappa)
        - h * (x**2 + y**2)
        + h * (x * d(x, t) + y * d(y, t)) ** 2
    )
    assert zero(L.model_lagrangian("rod") - expected)


# --------------------------------------------- tie to the numerical models
_rhs_cache: dict = {}


def _derived_rhs(name, rigid=False):
    key = (name, rigid)
    if key not in _rhs_cache:
        _rhs_cache[key] = L.lambdify_rhs(name, rigid=rigid)
    return _rhs_cache[key]


coord = st.floats(-0.6, 0.6, allow_nan=False)
rod = st.floats(-0.05, 0.05, allow_nan=False)
vel = st.floats(-2.0, 2.0, allow_nan=False)
kap = st.floats(1e-3, 0.95, allow_nan=False)
gam = st.floats(1e-2, 5.0, allow_nan=False)


def _close(derived, model, scale=1.0):
    derived, model = np.asarray(derived, float), np.asarray(model, float)
    tol = 1e-9 * (1 + np.max(np.abs(model))) * scale
    assert np.max(np.abs(derived - model)) <= tol, (derived, model)


@pytest.mark.parametrize("name", ["linear", "reduced"])
@settings(max_examples=150, deadline=None)
@given(xv=coord, yv=coord, vx=vel, vy=vel, k=kap, g=gam)
def test_planar_models_rhs_equal_lambdified_derivation(name, xv, yv, vx, vy, k, g):
    state = [xv, yv, vx, vy]
    model = get_model(name).rhs(state, k, g, math.sqrt)
    _close(_derived_rhs(name)(state, k, g), model)


@pytest.mark.parametrize("name", ["rod", "exact"])
@settings(max_examples=150, deadline=None)
@given(xv=coord, yv=coord, Xv=rod, vx=vel, vy=vel, vX=vel, k=kap, g=gam)
def test_rod_models_rhs_equal_lambdified_derivation(name, xv, yv, Xv, vx, vy, vX, k, g):
    state = [xv, yv, Xv, vx, vy, vX]
    model = get_model(name).rhs(state, k, g, math.sqrt)
    _close(_derived_rhs(name)(state, k, g), model)


@pytest.mark.parametrize("name", ["rod", "exact"])
@settings(max_examples=100, deadline=None)
@given(xv=coord, yv=coord, vx=vel, vy=vel, g=gam)
def test_rigid_variants_equal_lambdified_derivation(name, xv, yv, vx, vy, g):
    """kappa = 0: rod -> reduced model at kappa = 0, exact -> spherical pendulum."""
    state = [xv, yv, vx, vy]
    model = get_model(name, kappa=0).rhs(state, 0.0, g, math.sqrt)
    _close(_derived_rhs(name, rigid=True)(state, 0.0, g), model)


def _jacobi_integral(name, rigid=False):
    """E = sum q' dL/dq' - L of the derived Lagrangian, lambdified."""
    Lg = L.model_lagrangian(name, rigid=rigid)
    coords = (x, y) if (rigid or name in ("linear", "reduced")) else (x, y, X)
    E = sum(sp.diff(q, t) * sp.diff(Lg, sp.diff(q, t)) for q in coords) - Lg
    exprs, _ = L._symbolise([E], coords)
    names = {x: "x", y: "y", X: "X"}
    args = [L.STATE_SYMBOLS[names[q]] for q in coords]
    args += [L.STATE_SYMBOLS["v" + names[q]] for q in coords]
    return sp.lambdify([*args, kappa, gamma], exprs[0], modules="math")


@pytest.mark.parametrize("name", ["linear", "reduced", "rod", "exact"])
def test_model_energies_are_jacobi_integrals(name):
    """models.energy is the conserved energy of the derived Lagrangian."""
    rng = np.random.default_rng(3)
    f = _jacobi_integral(name)
    model = get_model(name)
    for _ in range(50):
        k, g = rng.uniform(0.01, 0.9), rng.uniform(0.05, 3)
        if model.dim == 4:
            s = [*rng.uniform(-0.6, 0.6, 2), *rng.uniform(-2, 2, 2)]
        else:
            s = [*rng.uniform(-0.6, 0.6, 2), rng.uniform(-0.05, 0.05), *rng.uniform(-2, 2, 3)]
        e_model = float(model.energy([np.float64(v) for v in s], k, g))
        assert e_model == pytest.approx(f(*s, k, g), rel=1e-12, abs=1e-14)
