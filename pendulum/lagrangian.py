"""The symbolic truth: Lagrangians and equations of motion, derived with SymPy.

Every equation of the paper's section II is *derived* here from the
coordinates of the bob, never typed in as a result. Each derivation has a
``paper_*`` companion that transcribes the printed equation, so that a test
(``tests/test_lagrangian.py``) can show ``derived - printed == 0``.

Contents, in the order of the paper
-----------------------------------
:func:`coordinates`, :func:`lagrangian`
    The bob's coordinates ``x_c = X + x``, ``y_c = y``, ``z_c`` and the
    Lagrangian ``eq:Lxy`` (``z_c`` truncated, ``eq:coordinate_zc``) or the
    exact one (``z_c = l - sqrt(l**2 - x**2 - y**2)``).
:func:`equations_of_motion`
    The Euler-Lagrange equations, written like ``eq:3D equations``.
:func:`generating_system`, :func:`characteristic_equation`,
:func:`characteristic_roots`, :func:`amplitude_ratios`
    The linear (generating) system ``eq:generating equations``, its
    characteristic equation in ``lambda``, the first-order roots
    ``eq:two omegas`` and the mode shapes ``eq:lambda+- cases``.
:func:`reduced_equations`
    The reduction ``X = kappa/(1-kappa) x`` (``eq:equivalent X``) that gives
    the two-dimensional model ``eq:simplified equations``.
:func:`model_lagrangian`, :func:`model_equations`, :func:`lambdify_rhs`
    The dimensionless Lagrangians of the four numerical models of
    :mod:`pendulum.models` and their equations solved for the
    accelerations, compiled with :func:`sympy.lambdify`. The tests compare
    them with the hand-written right-hand sides at random states.

Units
-----
The dimensional expressions use ``m, M^*, k, g, l``. :func:`dimensionless`
measures mass in ``m``, length in ``l`` and time in ``1/omega_y``; then
``g = 1``, ``k = 1/kappa`` (because ``kappa = m g/(k l) = omega_y**2/omega_X**2``)
and ``M^* = gamma``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache, wraps

import sympy as sp

__all__ = [
    # symbols
    "t",
    "m",
    "M_star",
    "k",
    "g",
    "l",
    "kappa",
    "gamma",
    "omega_y",
    "omega_X",
    "lam",
    "x",
    "y",
    "X",
    "STATE_SYMBOLS",
    # derivations
    "coordinates",
    "kinetic_energy",
    "potential_energy",
    "lagrangian",
    "dimensionless",
    "euler_lagrange",
    "equations_of_motion",
    "vertical_kinetic_terms",
    "generating_system",
    "trial_solution_matrix",
    "characteristic_equation",
    "characteristic_roots",
    "amplitude_ratio",
    "amplitude_ratios",
    "reduced_equations",
    "reduced_lagrangian",
    "sphere_lagrangian",
    "model_lagrangian",
    "model_equations",
    "model_accelerations",
    "lambdify_rhs",
    "MODEL_COORDINATES",
    # printed equations
    "paper_lagrangian",
    "paper_3d_equations",
    "paper_generating_system",
    "paper_characteristic_equation",
    "paper_two_omegas",
    "paper_amplitude_ratios",
    "paper_simplified_equations",
]

# ------------------------------------------------------------------ symbols
t = sp.Symbol("t", real=True)
m, M_star, k, g, l = sp.symbols("m M^* k g l", positive=True)
kappa, gamma = sp.symbols("kappa gamma", positive=True)
omega_y, omega_X = sp.symbols("omega_y omega_X", positive=True)
lam = sp.Symbol("lambda")
#: Amplitudes of the trial solution ``eq:trial``.
x_amp, X_amp = sp.symbols("x_0 X_0")

x = sp.Function("x", real=True)(t)
y = sp.Function("y", real=True)(t)
X = sp.Function("X", real=True)(t)

#: Plain symbols for a state ``(x, y, X, vx, vy, vX)``, as in :mod:`pendulum.models`.
STATE_SYMBOLS = dict(
    zip(("x", "y", "X", "vx", "vy", "vX"), sp.symbols("x y X v_x v_y v_X", real=True), strict=True)
)

#: Generalised coordinates of each model, in the order of ``Model.variables``.
MODEL_COORDINATES = {
    "linear": (x, y),
    "reduced": (x, y),
    "sphere": (x, y),
    "rod": (x, y, X),
    "exact": (x, y, X),
}


def _d(f, n=1):
    return sp.diff(f, t, n)


def cached(func):
    """Memoise a derivation; dict results are copied so callers may mutate them."""
    inner = lru_cache(maxsize=None)(func)

    @wraps(func)
    def wrapper(*args, **kwargs):
        out = inner(*args, **kwargs)
        if isinstance(out, dict):
            return {k: dict(v) if isinstance(v, dict) else v for k, v in out.items()}
        return out

    wrapper.cache_clear = inner.cache_clear
    return wrapper


# -------------------------------------------------------------- Lagrangians
def coordinates(*, exact: bool = False) -> dict[str, sp.Expr]:
    """The bob's Cartesian coordinates with respect to ``O``.

    Implements ``x_c = X + x``, ``y_c = y`` and ``eq:coordinate_zc``.

    Parameters
    ----------
    exact : bool
        If true, ``z_c = l - sqrt(l**2 - (x**2 + y**2))``; otherwise the
        paper's truncation ``z_c = (x**2 + y**2)/(2 l)``.

    Returns
    -------
    dict
        ``{"x_c": ..., "y_c": ..., "z_c": ...}`` as functions of ``t``.
    """
    if exact:
        z_c = l - sp.sqrt(l**2 - (x**2 + y**2))
    else:
        z_c = (x**2 + y**2) / (2 * l)
    return {"x_c": X + x, "y_c": y, "z_c": z_c}


def kinetic_energy(*, exact: bool = False) -> sp.Expr:
    """``T = m (xc'^2 + yc'^2 + zc'^2)/2 + M* X'^2/2`` (rod as effective mass)."""
    c = coordinates(exact=exact)
    return (
        sp.Rational(1, 2) * m * (_d(c["x_c"]) ** 2 + _d(c["y_c"]) ** 2 + _d(c["z_c"]) ** 2)
        + sp.Rational(1, 2) * M_star * _d(X) ** 2
    )


def potential_energy(*, exact: bool = False) -> sp.Expr:
    """``V = m g z_c + k X^2/2`` (rod as effective spring)."""
    return m * g * coordinates(exact=exact)["z_c"] + sp.Rational(1, 2) * k * X**2


def lagrangian(*, exact: bool = False) -> sp.Expr:
    """The Lagrangian ``L = T - V`` built from the coordinates.

    With ``exact=False`` this is ``eq:Lxy``; with ``exact=True`` nothing is
    truncated (the string geometry is exact).
    """
    return kinetic_energy(exact=exact) - potential_energy(exact=exact)


def paper_lagrangian() -> sp.Expr:
    """``eq:Lxy`` as printed."""
    h = sp.Rational(1, 2)
    return (
        h * m * ((_d(x) + _d(X)) ** 2 + _d(y) ** 2)
        + h * M_star * _d(X) ** 2
        - h * k * X**2
        - m * g / (2 * l) * (x**2 + y**2)
        + m / (2 * l**2) * (x * _d(x) + y * _d(y)) ** 2
    )


def dimensionless(expr: sp.Expr) -> sp.Expr:
    """Measure mass in ``m``, length in ``l`` and time in ``1/omega_y``.

    Substitutes ``m = l = g = 1``, ``k = 1/kappa``, ``M* = gamma``,
    ``omega_y = 1``, ``omega_X = 1/sqrt(kappa)``. A Lagrangian becomes
    ``L/(m l^2 omega_y^2)``.
    """
    return expr.subs(
        {m: 1, l: 1, g: 1, k: 1 / kappa, M_star: gamma, omega_y: 1, omega_X: 1 / sp.sqrt(kappa)}
    )


# ------------------------------------------------------- Euler-Lagrange
def euler_lagrange(L: sp.Expr, coords: Sequence[sp.Expr]) -> list[sp.Expr]:
    """Euler-Lagrange expressions ``d/dt dL/dq' - dL/dq`` (each ``= 0``)."""
    return [sp.expand(_d(sp.diff(L, _d(q))) - sp.diff(L, q)) for q in coords]


def _to_frequencies(expr: sp.Expr) -> sp.Expr:
    """Rewrite ``g/l`` and ``k/m`` as ``omega_y**2``, ``omega_X**2``, ``M*/m`` as gamma."""
    return sp.expand(expr.subs({g: omega_y**2 * l, k: omega_X**2 * m, M_star: gamma * m}))


@cached
def equations_of_motion(*, exact: bool = False) -> dict[str, sp.Expr]:
    """Euler-Lagrange equations of ``eq:Lxy`` (or the exact Lagrangian).

    Divided by ``m`` and written with ``omega_y**2 = g/l``,
    ``omega_X**2 = k/m``, ``gamma = M*/m``, as in ``eq:3D equations``.

    Returns
    -------
    dict
        ``{"x": ..., "y": ..., "X": ...}``; each expression equals zero.
    """
    el = euler_lagrange(lagrangian(exact=exact), (x, y, X))
    return {name: _to_frequencies(e / m) for name, e in zip(("x", "y", "X"), el, strict=True)}


def paper_3d_equations() -> dict[str, sp.Expr]:
    """``eq:3D equations`` as printed (left-hand sides; each ``= 0``)."""
    red_x = (x * _d(x) ** 2 + x * _d(y) ** 2 + x * y * _d(y, 2) + x**2 * _d(x, 2)) / l**2
    red_y = (y * _d(x) ** 2 + y * _d(y) ** 2 + x * y * _d(x, 2) + y**2 * _d(y, 2)) / l**2
    return {
        "x": _d(X, 2) + _d(x, 2) + omega_y**2 * x + red_x,
        "y": _d(y, 2) + omega_y**2 * y + red_y,
        "X": (1 + gamma) * _d(X, 2) + _d(x, 2) + omega_X**2 * X,
    }


def vertical_kinetic_terms() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """The highlighted (red) terms of ``eq:3D equations`` two ways.

    Returns, for ``x`` and ``y``, the pair ``(printed red terms,
    d/dt d(v_z^2/2)/dq' - d(v_z^2/2)/dq)`` with ``v_z = dz_c/dt``; the
    paper's rearranged form says they are equal.
    """
    vz2 = _d(coordinates()["z_c"]) ** 2 / 2
    pr = paper_3d_equations()
    out = {}
    for name, q in (("x", x), ("y", y)):
        linear = {"x": _d(X, 2) + _d(x, 2) + omega_y**2 * x, "y": _d(y, 2) + omega_y**2 * y}[name]
        out[name] = (
            sp.expand(pr[name] - linear),
            sp.expand(_d(sp.diff(vz2, _d(q))) - sp.diff(vz2, q)),
        )
    return out


# ------------------------------------------------------ generating system
def _linear_part(expr: sp.Expr, coords: Sequence[sp.Expr]) -> sp.Expr:
    """Terms of first degree in the coordinates and their derivatives."""
    delta = sp.Dummy("delta")
    scale = {}
    for q in coords:
        for n in (2, 1):
            scale[_d(q, n)] = delta * _d(q, n)
        scale[q] = delta * q
    scaled = sp.expand(expr.xreplace(scale))
    return sp.expand(scaled.coeff(delta, 1))


@cached
def generating_system() -> dict[str, sp.Expr]:
    """``eq:generating equations``: ``eq:3D equations`` with the nonlinear terms dropped."""
    return {n: _linear_part(e, (x, y, X)) for n, e in equations_of_motion().items()}


def paper_generating_system() -> dict[str, sp.Expr]:
    """``eq:generating equations`` as printed."""
    return {
        "x": (_d(X, 2) + _d(x, 2)) + omega_y**2 * x,
        "y": _d(y, 2) + omega_y**2 * y,
        "X": (1 + gamma) * _d(X, 2) + _d(x, 2) + omega_X**2 * X,
    }


@cached
def trial_solution_matrix() -> sp.Matrix:
    """Coefficient matrix of ``(X_0, x_0)`` after the trial solution ``eq:trial``.

    Substitutes ``x = x_0 e^{lambda t}``, ``X = X_0 e^{lambda t}`` into the
    ``x`` and ``X`` equations of :func:`generating_system` and divides by
    ``e^{lambda t}``. Rows: the ``x`` equation, the ``X`` equation;
    columns: ``X_0``, ``x_0`` (the paper's layout).
    """
    gen = generating_system()
    e = sp.exp(lam * t)
    sub = {x: x_amp * e, X: X_amp * e}
    rows = []
    for name in ("x", "X"):
        expr = sp.expand(gen[name].subs(sub).doit().xreplace({e: 1}))
        rows.append([expr.coeff(X_amp), expr.coeff(x_amp)])
    return sp.Matrix(rows)


def characteristic_equation() -> sp.Expr:
    """Determinant of :func:`trial_solution_matrix`, a polynomial in ``lambda``."""
    return sp.expand(trial_solution_matrix().det())


def paper_characteristic_equation() -> sp.Expr:
    """The printed characteristic polynomial (``= 0``)."""
    return (
        gamma * lam**4 + (omega_X**2 + (1 + gamma) * omega_y**2) * lam**2 + omega_X**2 * omega_y**2
    )


@cached
def characteristic_roots(*, order: int = 1) -> dict[str, sp.Expr]:
    """The roots ``lambda**2`` of the characteristic equation, expanded in ``kappa``.

    The quadratic in ``lambda**2`` is solved exactly, with
    ``omega_X**2 = omega_y**2/kappa``; the slow root ``lambda_-**2/omega_y**2``
    and the fast root ``lambda_+**2/omega_X**2`` are then expanded in
    ``kappa`` at fixed ``gamma`` and truncated after ``kappa**order``
    (``order=1`` is ``eq:two omegas``).

    Returns
    -------
    dict
        ``{"minus": lambda_-**2, "plus": lambda_+**2}`` in terms of
        ``omega_y``, ``omega_X``, ``kappa`` and ``gamma``; also the exact
        roots under ``"minus_exact"`` and ``"plus_exact"``.
    """
    L2 = sp.Symbol("Lambda")  # lambda**2 / omega_y**2
    poly = sp.expand(characteristic_equation().subs(lam, sp.sqrt(L2) * omega_y))
    poly = sp.expand(poly.subs(omega_X, omega_y / sp.sqrt(kappa)) * kappa / omega_y**4)
    if poly.coeff(L2, 2).could_extract_minus_sign():
        poly = -poly  # the determinant is minus the printed polynomial
    qa, qb, qc = (poly.coeff(L2, n) for n in (2, 1, 0))
    # All three coefficients are positive, so -qb + sqrt(...) is the root of
    # smaller magnitude: the slow root, finite as kappa -> 0. The other
    # diverges like 1/kappa.
    disc = sp.sqrt(qb**2 - 4 * qa * qc)
    slow, fast = (-qb + disc) / (2 * qa), (-qb - disc) / (2 * qa)
    assert sp.expand(qa * slow**2 + qb * slow + qc) == 0
    minus = sp.series(slow, kappa, 0, order + 1).removeO()
    plus = sp.series(sp.expand(fast * kappa), kappa, 0, order + 1).removeO()
    return {
        "minus": sp.expand(minus) * omega_y**2,
        "plus": sp.expand(plus) * omega_X**2,
        "minus_exact": slow * omega_y**2,
        "plus_exact": fast * omega_y**2,
    }


def paper_two_omegas() -> dict[str, sp.Expr]:
    """``eq:two omegas`` as printed: ``lambda_-**2`` and ``lambda_+**2``."""
    return {"minus": -(1 - kappa) * omega_y**2, "plus": -(1 + kappa) * omega_X**2 / gamma}


def amplitude_ratio(lambda_squared: sp.Expr) -> sp.Expr:
    """``X_0/x_0`` for a root ``lambda**2``, from the ``x`` row of the trial system."""
    row = trial_solution_matrix().row(0)
    ratio = sp.solve(row[0] * X_amp + row[1] * x_amp, X_amp)[0] / x_amp
    return ratio.subs(lam**2, lambda_squared)


@cached
def amplitude_ratios() -> dict[str, sp.Expr]:
    """``eq:lambda+- cases``: ``X_0/x_0`` at the first-order roots.

    Uses ``omega_X**2 = omega_y**2/kappa``.
    """
    roots = characteristic_roots(order=1)
    out = {}
    for name in ("minus", "plus"):
        r = amplitude_ratio(roots[name]).subs(omega_X, omega_y / sp.sqrt(kappa))
        out[name] = sp.simplify(r)
    return out


def paper_amplitude_ratios() -> dict[str, sp.Expr]:
    """``eq:lambda+- cases`` as printed."""
    return {"minus": kappa / (1 - kappa), "plus": kappa / (1 + kappa) * gamma - 1}


# --------------------------------------------------------------- reduction
@cached
def reduced_equations() -> dict[str, sp.Expr]:
    """The two-dimensional model ``eq:simplified equations``, derived.

    Substitutes the slow mode ``X = kappa/(1-kappa) x`` (``eq:equivalent X``)
    into the dimensionless ``x`` and ``y`` equations of
    :func:`equations_of_motion` and multiplies the ``x`` equation by
    ``1 - kappa``. Time is in ``1/omega_y``, lengths in ``l``.

    Returns
    -------
    dict
        ``{"x": ..., "y": ...}``, each ``= 0``, in the paper's arrangement
        ``x'' + (1-kappa) x + (1-kappa)(...)``.
    """
    eom = {n: dimensionless(e) for n, e in equations_of_motion().items()}
    sub = {X: kappa / (1 - kappa) * x}
    ex = sp.expand(sp.cancel(sp.expand(eom["x"].subs(sub).doit()) * (1 - kappa)))
    ey = sp.expand(eom["y"].subs(sub).doit())
    return {"x": ex, "y": ey}


def paper_simplified_equations() -> dict[str, sp.Expr]:
    """``eq:simplified equations`` as printed, as ``lhs - rhs``."""
    nx = x * _d(x) ** 2 + x * _d(y) ** 2 + x * y * _d(y, 2) + x**2 * _d(x, 2)
    ny = y * _d(y) ** 2 + y * _d(x) ** 2 + x * y * _d(x, 2) + y**2 * _d(y, 2)
    return {
        "x": _d(x, 2) + (1 - kappa) * x + (1 - kappa) * nx,
        "y": _d(y, 2) + y + ny,
    }


def reduced_lagrangian() -> sp.Expr:
    """A Lagrangian of the two-dimensional model (dimensionless).

    ``L = x'^2/(2(1-kappa)) + y'^2/2 + (x x' + y y')^2/2 - (x^2 + y^2)/2``:
    the bob's kinetic energy with the ``x`` inertia raised by the rod's slow
    mode (``1 + X/x = 1/(1-kappa)``), the vertical kinetic energy of
    ``eq:Lxy`` and the gravitational potential. Its Euler-Lagrange equations
    are ``eq:simplified equations`` (the ``x`` one divided by ``1-kappa``);
    ``tests/test_lagrangian.py`` shows it.
    """
    h = sp.Rational(1, 2)
    return (
        h * _d(x) ** 2 / (1 - kappa)
        + h * _d(y) ** 2
        + h * (x * _d(x) + y * _d(y)) ** 2
        - h * (x**2 + y**2)
    )


def sphere_lagrangian() -> sp.Expr:
    """Lagrangian of the ``sphere`` model (dimensionless).

    :func:`reduced_lagrangian` with the exact spherical height
    ``z_c = 1 - sqrt(1 - x^2 - y^2)`` of the paper's Eq. (3)
    (``eq:coordinate_zc``) kept whole in both the vertical kinetic energy and
    the potential:
    ``L = x'^2/(2(1-kappa)) + y'^2/2 + (x x' + y y')^2/(2 w) - (1 - sqrt(w))``,
    ``w = 1 - x^2 - y^2``.
    """
    h = sp.Rational(1, 2)
    w = 1 - x**2 - y**2
    return (
        h * _d(x) ** 2 / (1 - kappa)
        + h * _d(y) ** 2
        + h * (x * _d(x) + y * _d(y)) ** 2 / w
        - (1 - sp.sqrt(w))
    )


def _quadratic_part(L: sp.Expr, coords) -> sp.Expr:
    delta = sp.Dummy("delta")
    scale = {}
    for q in coords:
        scale[_d(q)] = delta * _d(q)
        scale[q] = delta * q
    return sp.expand(L.xreplace(scale)).coeff(delta, 2)


def model_lagrangian(name: str, *, rigid: bool = False) -> sp.Expr:
    """Dimensionless Lagrangian of a numerical model of :mod:`pendulum.models`.

    Parameters
    ----------
    name : {"linear", "reduced", "sphere", "rod", "exact"}
        ``linear`` is the quadratic part of :func:`reduced_lagrangian`;
        ``reduced`` is :func:`reduced_lagrangian`; ``sphere`` is
        :func:`sphere_lagrangian`; ``rod`` is ``eq:Lxy`` and
        ``exact`` the untruncated Lagrangian, both made dimensionless.
    rigid : bool
        ``rod``/``exact`` only: the rigid support ``kappa = 0``, i.e.
        ``X = 0`` and no rod energy (the ``exact`` model then is the
        spherical pendulum, the ``rod`` model the reduced one at ``kappa=0``).
    """
    if name == "reduced":
        return reduced_lagrangian()
    if name == "sphere":
        return sphere_lagrangian()
    if name == "linear":
        return _quadratic_part(reduced_lagrangian(), (x, y))
    if name not in ("rod", "exact"):
        raise ValueError(
            f"name must be one of 'linear', 'reduced', 'sphere', 'rod', 'exact'; got {name!r}"
        )
    L = dimensionless(lagrangian(exact=(name == "exact")))
    if rigid:
        # The rod's energy X'**2 gamma/2 + X**2/(2 kappa) vanishes with X = 0.
        L = L.subs(X, 0).doit()
    return L


def _symbolise(exprs, coords):
    """Replace ``q(t)``, ``q'``, ``q''`` with plain state / acceleration symbols."""
    names = {x: "x", y: "y", X: "X"}
    acc = {}
    rule = {}
    for q in coords:
        n = names[q]
        a = sp.Symbol(f"a_{n}", real=True)
        acc[q] = a
        rule[_d(q, 2)] = a
        rule[_d(q, 1)] = STATE_SYMBOLS["v" + n]
        rule[q] = STATE_SYMBOLS[n]
    return [sp.expand(e.xreplace(rule)) for e in exprs], [acc[q] for q in coords]


@cached
def model_equations(name: str, *, rigid: bool = False):
    """Euler-Lagrange equations of a model in mass-matrix form ``M a = f``.

    Returns
    -------
    coords : tuple
        The generalised coordinates (functions of ``t``).
    M : sympy.Matrix
        Mass matrix, in the plain symbols of :data:`STATE_SYMBOLS`.
    f : sympy.Matrix
        Generalised forces (everything but the accelerations, moved right).
    accelerations : list of sympy.Symbol
        The unknowns ``a_x, a_y[, a_X]``.
    """
    coords = MODEL_COORDINATES[name]
    if rigid:
        coords = (x, y)
    el = euler_lagrange(model_lagrangian(name, rigid=rigid), coords)
    exprs, acc = _symbolise(el, coords)
    M, f = sp.linear_eq_to_matrix(exprs, acc)
    return coords, M, f, acc


@cached
def model_accelerations(name: str, *, rigid: bool = False) -> list[sp.Expr]:
    """The accelerations solved from :func:`model_equations` (``M.LUsolve(f)``)."""
    _, M, f, _ = model_equations(name, rigid=rigid)
    return list(M.LUsolve(f))


def lambdify_rhs(name: str, *, rigid: bool = False) -> Callable:
    """Compile the derived equations into a first-order right-hand side.

    Returns
    -------
    callable
        ``rhs(state, kappa, gamma) -> list`` with ``state`` and the result
        in the order of ``pendulum.models.get_model(name).variables``
        (positions, then velocities).
    """
    coords = MODEL_COORDINATES[name] if not rigid else (x, y)
    names = {x: "x", y: "y", X: "X"}
    pos = [STATE_SYMBOLS[names[q]] for q in coords]
    vel = [STATE_SYMBOLS["v" + names[q]] for q in coords]
    acc = model_accelerations(name, rigid=rigid)
    f = sp.lambdify([*pos, *vel, kappa, gamma], [*vel, *acc], modules="math", cse=True)

    def rhs(state, kappa_value, gamma_value):
        return f(*state, kappa_value, gamma_value)

    return rhs
