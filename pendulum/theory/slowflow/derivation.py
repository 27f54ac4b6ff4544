"""The resonant slow flow, derived in SymPy by averaging a model's equations of motion.

The steps, each a function the book can call and show:

1. :func:`quartic_lagrangian` — the model's Lagrangian expanded to quartic
   order in the amplitude (bookkeeping ``x -> eps x``, ``y -> eps y``).
2. :func:`cubic_forcing` — its Euler–Lagrange equations solved for the
   accelerations and written as ``x'' + x = F_x``, ``y'' + y = F_y`` with
   ``F`` linear in ``kappa`` plus cubic in the amplitude (``kappa eps^2``
   cross terms dropped: they are of the next order).
3. :func:`averaged_equations` — with ``x = Re(A e^{it})``,
   ``y = Re(B e^{it})`` and ``A, B`` slow, variation of parameters gives
   ``dA/dt = -i <F_x e^{-it}>`` (average over one fast period), likewise ``B``.
4. :func:`coefficients` — the averaged equations have the form
   ``dA/dt = -i [(kappa/2) A + s |A|^2 A + c |B|^2 A + g Abar B^2]`` and
   ``dB/dt = -i [s |B|^2 B + c |A|^2 B + g Bbar A^2]``; this returns
   ``(s, c, g)`` as exact rationals.
5. :func:`slow_hamiltonian` — ``K`` with ``dA/dt = -i dK/dAbar``; with
   ``p = |A|^2``, ``q = |B|^2``, ``psi = 2 (arg B - arg A)`` and
   ``N = p + q`` conserved it is, up to a constant,
   ``K = delta p - g p q (1 - cos psi)`` because ``s - c = g`` for both
   models (:func:`reduced_hamiltonian`).

For the reduced (paraboloid) model ``(s, c, g) = (1/4, 0, 1/4)``; for the
sphere ``(1/16, -1/8, 3/16)``. So the sphere's reduced Hamiltonian is ``3/4``
of the paraboloid's with the detuning scaled by ``4/3``:
``K_sphere(delta) = (3/4) K_paraboloid(4 delta / 3)``, and the sphere's
modulation period is ``T_sphere(kappa) = (4/3) T_paraboloid`` at detuning
``4 delta/3``. The main-line frequencies do *not* scale that way: the
sphere's self- and cross-phase terms ``s, c`` differ (its planar frequency is
``1 - a^2/16`` against ``1 - a^2/4``).

The numbers (:mod:`pendulum.theory.slowflow`) use the table
:data:`pendulum.theory.slowflow.COEFFICIENTS`; the tests check that it is
this derivation's result. Importing this module imports SymPy.
"""

from __future__ import annotations

import sympy as sp

from ... import lagrangian as _lag

__all__ = [
    "eps",
    "A",
    "Abar",
    "B",
    "Bbar",
    "p",
    "q",
    "psi",
    "delta",
    "MODELS",
    "model_lagrangian",
    "quartic_lagrangian",
    "cubic_forcing",
    "averaged_equations",
    "coefficients",
    "slow_hamiltonian",
    "reduced_hamiltonian",
    "N",
    "p0",
    "p1",
    "p2",
    "phi",
    "time_derivative",
    "conserved_quantities",
    "polar_equations",
    "hamiltonian_p_psi",
    "p_velocity_squared",
    "period_integrand",
    "elliptic_period",
]

#: Bookkeeping amplitude parameter.
eps = sp.Symbol("varepsilon", positive=True)
#: Slow complex amplitudes and their conjugates (independent symbols).
A, Abar, B, Bbar = sp.symbols(r"A \bar{A} B \bar{B}")
#: ``p = |A|^2``, ``q = |B|^2``, ``psi = 2 (arg B - arg A)``.
p, q = sp.symbols("p q", nonnegative=True)
psi = sp.Symbol("psi", real=True)
#: Linear detuning (``kappa/2`` to first order; the numbers use ``1 - sqrt(1 - kappa)``).
delta = sp.Symbol("delta", positive=True)

#: Models this module averages.
MODELS = ("reduced", "sphere")

_z = sp.Symbol("z")  # e^{it}
_cached = _lag.cached


def _check(model):
    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(map(repr, MODELS))}; got {model!r}")


def model_lagrangian(*, model: str = "reduced") -> sp.Expr:
    """The model's whole Lagrangian (dimensionless): :func:`pendulum.lagrangian.model_lagrangian`.

    ``reduced``: ``x'^2/(2(1-kappa)) + y'^2/2 + (x x' + y y')^2/2 - (x^2 + y^2)/2``
    (the paraboloid); ``sphere``: the same with the spherical height kept
    whole, ``... + (x x' + y y')^2/(2(1 - r^2)) - (1 - sqrt(1 - r^2))``.
    """
    _check(model)
    return _lag.model_lagrangian(model)


def _orders(expr, order) -> dict[int, sp.Expr]:
    """``expr`` with ``x, y -> eps x, eps y``, as ``{n: coefficient of eps**n}`` up to ``order``."""
    x, y, t = _lag.x, _lag.y, _lag.t
    X, Y, Xd, Yd, Xdd, Ydd = sp.symbols("X Y Xd Yd Xdd Ydd")
    fw = {
        sp.diff(x, t, 2): Xdd,
        sp.diff(y, t, 2): Ydd,
        sp.diff(x, t): Xd,
        sp.diff(y, t): Yd,
    }
    e = expr.subs(fw).subs({x: X, y: Y})
    e = e.subs({v: eps * v for v in (X, Y, Xd, Yd, Xdd, Ydd)}, simultaneous=True)
    e = sp.expand(sp.series(e, eps, 0, order + 1).removeO())
    bw = {X: x, Y: y, Xd: sp.diff(x, t), Yd: sp.diff(y, t), Xdd: sp.diff(x, t, 2)}
    bw[Ydd] = sp.diff(y, t, 2)
    return {n: sp.expand(e.coeff(eps, n).subs(bw)) for n in range(order + 1)}


def _scaled(expr, order):
    """``expr`` expanded to order ``order`` in the amplitude."""
    return sp.Add(*_orders(expr, order).values())


@_cached
def quartic_lagrangian(*, model: str = "reduced") -> sp.Expr:
    """Step 1: :func:`model_lagrangian` to quartic order in the amplitude."""
    return _scaled(model_lagrangian(model=model), 4)


@_cached
def cubic_forcing(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 2: ``F_x = x'' + x`` and ``F_y = y'' + y`` on solutions, to cubic order.

    The Euler–Lagrange equations of :func:`quartic_lagrangian` are solved for
    the accelerations; the accelerations inside the cubic terms are replaced
    by their linear values (``x'' = -x``, ``y'' = -y``: the difference is of
    fifth order) and the ``kappa`` dependence of the cubic terms is dropped
    (it is of order ``kappa eps^2``, the next order of the slow flow). The
    linear part ``kappa x`` of ``F_x`` is kept: it is the detuning.
    """
    x, y, t, kappa = _lag.x, _lag.y, _lag.t, _lag.kappa
    L = quartic_lagrangian(model=model)
    xdd, ydd = sp.diff(x, t, 2), sp.diff(y, t, 2)
    eqs = [sp.expand(sp.diff(sp.diff(L, sp.diff(c, t)), t) - sp.diff(L, c)) for c in (x, y)]
    ax, ay = sp.symbols("a_x a_y")
    lin = [e.subs({xdd: ax, ydd: ay}) for e in eqs]
    sol = sp.solve(lin, [ax, ay], dict=True)[0]
    out = {}
    for name, acc, coord in (("x", ax, x), ("y", ay, y)):
        orders = _orders(sol[acc] + coord, 3)
        if orders[0] != 0 or orders[2] != 0:  # pragma: no cover - symmetric models
            raise ValueError(f"the {model!r} equations have even-order terms")
        linear = sp.series(orders[1], kappa, 0, 2).removeO()
        cubic = orders[3].subs({xdd: -x, ydd: -y}).subs(kappa, 0)
        out[name] = sp.expand(linear + cubic)
    return out


@_cached
def averaged_equations(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 3: ``dA/dt`` and ``dB/dt``, averaged over the fast phase.

    With ``x = (A z + Abar/z)/2``, ``x' = i (A z - Abar/z)/2`` and ``z = e^{it}``
    (likewise ``y`` with ``B``), the coefficient of ``z`` in ``F_x`` is the
    average ``<F_x e^{-it}>``; ``dA/dt = -i`` times it.
    """
    x, y, t = _lag.x, _lag.y, _lag.t
    F = cubic_forcing(model=model)
    rule = {
        sp.diff(x, t): sp.I * (A * _z - Abar / _z) / 2,
        sp.diff(y, t): sp.I * (B * _z - Bbar / _z) / 2,
    }
    rule2 = {x: (A * _z + Abar / _z) / 2, y: (B * _z + Bbar / _z) / 2}
    out = {}
    for name, key in (("A", "x"), ("B", "y")):
        e = sp.expand(F[key].subs(rule).subs(rule2))
        out[name] = sp.expand(-sp.I * e.coeff(_z, 1))
    return out


@_cached
def coefficients(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 4: the averaged equations' coefficients, exact.

    Returns
    -------
    dict
        ``"detuning"`` (the coefficient of ``A`` in ``i dA/dt``: ``kappa/2``),
        ``"self"`` (``s``), ``"cross"`` (``c``) and ``"coupling"`` (``g``), with
        ``dA/dt = -i [detuning A + s A^2 Abar + c A B Bbar + g Abar B^2]``.
    """
    eA = sp.expand(sp.I * averaged_equations(model=model)["A"])
    eB = sp.expand(sp.I * averaged_equations(model=model)["B"])
    poly = sp.Poly(eA, A, Abar, B, Bbar)
    out = {
        "detuning": poly.coeff_monomial(A),
        "self": poly.coeff_monomial(A**2 * Abar),
        "cross": poly.coeff_monomial(A * B * Bbar),
        "coupling": poly.coeff_monomial(Abar * B**2),
    }
    rest = sp.expand(
        eA
        - out["detuning"] * A
        - out["self"] * A**2 * Abar
        - out["cross"] * A * B * Bbar
        - out["coupling"] * Abar * B**2
    )
    if rest != 0:  # pragma: no cover - a model outside this form
        raise ValueError(f"the averaged equations of {model!r} have other terms: {rest}")
    # The y equation is the x equation's mirror (without the detuning).
    mirror = sp.expand(
        out["self"] * B**2 * Bbar + out["cross"] * B * A * Abar + out["coupling"] * Bbar * A**2
    )
    if sp.expand(eB - mirror) != 0:  # pragma: no cover
        raise ValueError(f"the averaged y equation of {model!r} is not the mirror of x")
    return out


def slow_hamiltonian(*, model: str = "reduced") -> sp.Expr:
    """Step 5a: ``K(A, Abar, B, Bbar)`` with ``dA/dt = -i dK/dAbar``, ``dB/dt = -i dK/dBbar``.

    ``K = delta A Abar + (s/2)(|A|^4 + |B|^4) + c |A|^2 |B|^2 + (g/2)(Abar^2 B^2 + A^2 Bbar^2)``,
    with the detuning written as the symbol ``delta``.
    """
    c = coefficients(model=model)
    s, cr, g = c["self"], c["cross"], c["coupling"]
    return (
        delta * A * Abar
        + s / 2 * (A**2 * Abar**2 + B**2 * Bbar**2)
        + cr * A * Abar * B * Bbar
        + g / 2 * (Abar**2 * B**2 + A**2 * Bbar**2)
    )


def reduced_hamiltonian(*, model: str = "reduced") -> sp.Expr:
    """Step 5b: :func:`slow_hamiltonian` in ``p, q, psi``, less its constant ``(s/2) N^2``.

    ``K = delta p + (s/2)(p^2 + q^2) + c p q + g p q cos psi``; with
    ``p^2 + q^2 = N^2 - 2 p q`` this is ``delta p - (s - c) p q + g p q cos psi``
    plus a constant. Returned without the constant and with ``s - c``
    simplified; for both models ``s - c = g``, so it reads
    ``delta p - g p q (1 - cos psi)``.
    """
    c = coefficients(model=model)
    s, cr, g = c["self"], c["cross"], c["coupling"]
    return delta * p - (s - cr) * p * q + g * p * q * sp.cos(psi)


# ============================================ small steps the chapters show
#: Symbols of the reduction to one degree of freedom.
N = sp.Symbol("N", positive=True)
p0, p1, p2 = sp.symbols("p_0 p_1 p_2", real=True)
phi = sp.Symbol("phi", real=True)
alpha, beta = sp.symbols("alpha beta", real=True)


def _conjugate(expr):
    """The complex conjugate of an expression in ``A, Abar, B, Bbar`` (real coefficients)."""
    swap = {A: Abar, Abar: A, B: Bbar, Bbar: B}
    return sp.expand(
        sp.conjugate(expr.xreplace(swap))
        .xreplace({sp.conjugate(v): v for v in (A, Abar, B, Bbar)})
        .subs({sp.conjugate(delta): delta})
    )


def _flow(model):
    """``dA/dt, dAbar/dt, dB/dt, dBbar/dt`` from :func:`averaged_equations` (with ``delta``)."""
    eq = averaged_equations(model=model)
    kappa = _lag.kappa
    dA = sp.expand(eq["A"].subs(kappa, 2 * delta))
    dB = sp.expand(eq["B"].subs(kappa, 2 * delta))
    return {A: dA, Abar: _conjugate(dA), B: dB, Bbar: _conjugate(dB)}


def time_derivative(expr, *, model: str = "reduced") -> sp.Expr:
    """``d expr/dt`` along the averaged flow (``expr`` in ``A, Abar, B, Bbar``)."""
    flow = _flow(model)
    return sp.expand(sum(sp.diff(expr, v) * dv for v, dv in flow.items()))


def conserved_quantities(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Two conserved quantities of the averaged flow: ``N = |A|^2 + |B|^2`` and ``K``.

    ``N`` is the total action (the energy of the linear motion); ``K`` is
    :func:`slow_hamiltonian`. Their :func:`time_derivative` is zero.
    """
    return {"N": A * Abar + B * Bbar, "K": slow_hamiltonian(model=model)}


def polar_equations(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """The averaged flow in ``p = |A|^2``, ``q = |B|^2`` and the phases ``alpha, beta``.

    With ``A = sqrt(p) e^{i alpha}``, ``B = sqrt(q) e^{i beta}`` and
    ``psi = 2 (beta - alpha)``: ``dp/dt = 2 Re(Abar dA/dt)``,
    ``d alpha/dt = Im(dA/dt / A)``, likewise ``q, beta``; ``dpsi/dt = 2 (beta' - alpha')``.
    The phases enter only through ``psi``: one degree of freedom once ``N`` is fixed.
    """
    flow = _flow(model)
    rule = {
        A: sp.sqrt(p) * sp.exp(sp.I * alpha),
        Abar: sp.sqrt(p) * sp.exp(-sp.I * alpha),
        B: sp.sqrt(q) * sp.exp(sp.I * beta),
        Bbar: sp.sqrt(q) * sp.exp(-sp.I * beta),
    }

    def real_imag(z):
        z = sp.expand(z)
        return sp.simplify((z + _star(z)) / 2), sp.simplify((z - _star(z)) / (2 * sp.I))

    def _star(z):
        return z.subs(sp.I, -sp.I)

    dA = sp.expand(flow[A].subs(rule))
    dB = sp.expand(flow[B].subs(rule))
    ea, eb = sp.exp(-sp.I * alpha), sp.exp(-sp.I * beta)
    ra, ia = real_imag(sp.expand(dA * ea / sp.sqrt(p)))  # (dA/A) = ra + i ia
    rb, ib = real_imag(sp.expand(dB * eb / sp.sqrt(q)))
    to_psi = {beta: alpha + psi / 2}
    out = {
        "dp": sp.simplify(sp.expand(2 * p * ra).subs(to_psi)),
        "dq": sp.simplify(sp.expand(2 * q * rb).subs(to_psi)),
        "dalpha": sp.simplify(sp.expand(ia).subs(to_psi)),
        "dbeta": sp.simplify(sp.expand(ib).subs(to_psi)),
    }
    out["dpsi"] = sp.simplify(2 * (out["dbeta"] - out["dalpha"]))
    return {k: sp.simplify(sp.expand(sp.expand_trig(v.rewrite(sp.cos)))) for k, v in out.items()}


def hamiltonian_p_psi(*, model: str = "reduced") -> sp.Expr:
    """``H(p, psi) = 2 K`` with ``q = N - p``: ``dpsi/dt = dH/dp``, ``dp/dt = -dH/dpsi``.

    For both models ``H = 2 delta p - 2 g p (N - p)(1 - cos psi)`` (the reduced
    model's ``g = 1/4`` gives the course's ``H = 2 delta p - p q (1 - cos psi)/2``).
    """
    return sp.expand(2 * reduced_hamiltonian(model=model).subs(q, N - p))


def p_velocity_squared(*, model: str = "reduced") -> sp.Expr:
    """``(dp/dt)^2`` on the release's level ``H = H(p0, 0) = 2 delta p0``, as a cubic in ``p``.

    ``(dp/dt)^2 = (dH/dpsi)^2 = (2 g p q sin psi)^2`` with ``cos psi`` from
    ``H = 2 delta p0``; this is ``8 g delta (p - p0)(p1 - p)(p - p2)`` where
    ``p1, p2`` are the roots of ``p^2 - (N - k) p - k p0``, ``k = delta/(2 g)``.
    """
    g = coefficients(model=model)["coupling"]
    H = hamiltonian_p_psi(model=model)
    cos_psi = sp.solve(sp.Eq(H.subs(sp.cos(psi), sp.Symbol("c")), 2 * delta * p0), "c")[0]
    qq = N - p
    sin2 = 1 - cos_psi**2
    return sp.factor(sp.expand((2 * g * p * qq) ** 2 * sin2))


def period_integrand(*, model: str = "reduced") -> sp.Expr:
    """``(dt/dphi)^2`` with ``p = p1 - (p1 - p0) sin^2 phi``: the period as an elliptic integral.

    Returns ``4/(8 g delta (p1 - p2)(1 - m sin^2 phi))`` with
    ``m = (p1 - p0)/(p1 - p2)``: so a half period is
    ``int_0^{pi/2} 2 dphi/sqrt(8 g delta (p1 - p2)(1 - m sin^2 phi))`` and
    ``T = 4 K(m)/sqrt(8 g delta (p1 - p2))``.
    """
    g = coefficients(model=model)["coupling"]
    pp = p1 - (p1 - p0) * sp.sin(phi) ** 2
    dp_dphi = sp.diff(pp, phi)
    cubic = 8 * g * delta * (pp - p0) * (p1 - pp) * (pp - p2)
    return sp.simplify(sp.factor(dp_dphi**2 / cubic))


def elliptic_period(*, model: str = "reduced") -> sp.Expr:
    """The period ``T = 4 K(m)/sqrt(8 g delta (p1 - p2))``, ``m = (p1 - p0)/(p1 - p2)``.

    ``K`` is SymPy's ``elliptic_k`` (argument the parameter ``m``).
    """
    g = coefficients(model=model)["coupling"]
    m = (p1 - p0) / (p1 - p2)
    return 4 * sp.elliptic_k(m) / sp.sqrt(8 * g * delta * (p1 - p2))
