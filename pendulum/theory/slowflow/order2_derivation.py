"""The second-order resonant slow flow, derived in SymPy by a Lie-series normal form.

The steps, each a function the book can call and show:

1. :func:`hamiltonian` — the model's Hamiltonian ``H(x, y, P_x, P_y)`` to
   sextic order in the amplitude, exact in ``kappa``. The Legendre transform
   is done in closed form: the mass matrix is ``D + alpha r r^T`` with
   ``D = diag(1/(1 - kappa), 1)`` (``alpha = 1`` for the paraboloid,
   ``1/(1 - r^2)`` for the sphere), so Sherman–Morrison gives
   ``H = (1/2) P^T D^-1 P - u^2 / (2 (1/alpha + s)) + V`` with
   ``u = (1 - kappa) x P_x + y P_y`` and ``s = (1 - kappa) x^2 + y^2``.
2. :func:`complex_hamiltonian` — in the complex normal coordinates
   ``z = (X + i P_X)/sqrt(2)`` of the two linear oscillators (``X`` the
   coordinate scaled so that the x oscillator reads ``c (X^2 + P_X^2)/2``,
   ``c = sqrt(1 - kappa)``), split into ``H0 = |a|^2 + |b|^2`` (both
   oscillators at frequency 1: the 1:1 resonance), the detuning
   ``D = (c - 1)|a|^2 = -delta |a|^2``, and the quartic and sextic parts.
   The bracket is ``{a, abar} = -i``; ``da/dt = -i dH/dabar``.
3. :func:`first_order` — ``K1 = D + <H4>`` (``<.>`` keeps the monomials that
   commute with ``H0``: as many ``a, b`` as ``abar, bbar``) and the generator
   ``W1`` with ``{H0, W1} = K1 - H1``, ``H1 = D + H4``.
4. :func:`second_order` — ``K2 = <H6 + (1/2){H1 + K1, W1}>`` (Deprit's
   second order with ``K = exp(ad_W) H``, ``ad_W f = {f, W}``).
5. :func:`normal_form` — ``K1 + K2`` without ``H0`` (which only rotates both
   amplitudes at the carrier frequency), written as
   ``F(P, Q) + g(P, Q) (abar^2 b^2 + a^2 bbar^2)`` with ``P = |a|^2``,
   ``Q = |b|^2`` (:func:`reduced_parts`). ``N = P + Q`` and ``K`` are conserved.
6. :func:`slow_variables` — the near-identity transformation
   ``zeta = z - {z, W1}`` from the release point to the slow variables.
7. :func:`period_polynomial` — on a level ``K = E``,
   ``(dP/dt)^2 = 16 g^2 P^2 Q^2 - 4 (E - F)^2``: the period is the quadrature
   ``T = 2 int dP / sqrt(...)`` between the two roots that bracket the
   release (:mod:`pendulum.theory.slowflow.order2` evaluates it).

:func:`first_order_identity` is the symbolic consistency check: ``K1`` at
leading order in ``kappa`` is ``-1/2`` of the first-order slow Hamiltonian of
:mod:`pendulum.theory.slowflow.derivation` under ``A = sqrt(2) abar`` (the
course's ``x = Re(A e^{it})`` against ``x = sqrt(2) Re(a)``). Importing this
module imports SymPy.
"""

from __future__ import annotations

import sympy as sp

from ... import lagrangian as _lag

__all__ = [
    "MODELS",
    "eps",
    "c",
    "kappa",
    "a",
    "abar",
    "b",
    "bbar",
    "P",
    "Q",
    "E",
    "hamiltonian",
    "complex_hamiltonian",
    "bracket",
    "average",
    "first_order",
    "second_order",
    "normal_form",
    "reduced_parts",
    "slow_variables",
    "period_polynomial",
    "first_order_identity",
]

MODELS = ("reduced", "sphere")

#: Bookkeeping amplitude parameter.
eps = sp.Symbol("varepsilon", positive=True)
#: ``c = sqrt(1 - kappa)``, the x oscillator's linear frequency.
c = sp.Symbol("c", positive=True)
kappa = _lag.kappa
#: Complex normal coordinates and their conjugates (independent symbols).
a, abar, b, bbar = sp.symbols(r"a \bar{a} b \bar{b}")
#: ``P = |a|^2``, ``Q = |b|^2`` and the level ``E`` of the normal form.
P, Q, E = sp.symbols("P Q E", real=True)
_x, _y, _px, _py = sp.symbols("x y P_x P_y", real=True)
_X, _Y, _PX, _PY = sp.symbols("X Y P_X P_Y", real=True)
_cached = _lag.cached
_VARS = (a, abar, b, bbar)


def _check(model):
    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(map(repr, MODELS))}; got {model!r}")


@_cached
def hamiltonian(*, model: str = "reduced", exact: bool = False) -> sp.Expr:
    """Step 1: ``H(x, y, P_x, P_y)``, to sextic order in the amplitude (``exact=False``).

    ``reduced``: ``H = ((1 - kappa) P_x^2 + P_y^2)/2 - u^2/(2(1 + s)) + r^2/2``;
    ``sphere``: ``... - u^2/(2(1 - r^2 + s)) + 1 - sqrt(1 - r^2)``, with
    ``u = (1 - kappa) x P_x + y P_y``, ``s = (1 - kappa) x^2 + y^2``,
    ``r^2 = x^2 + y^2``. ``exact=True`` returns it unexpanded.
    """
    _check(model)
    u = (1 - kappa) * _x * _px + _y * _py
    s = (1 - kappa) * _x**2 + _y**2
    r2 = _x**2 + _y**2
    kin = ((1 - kappa) * _px**2 + _py**2) / 2
    if model == "reduced":
        H = kin - u**2 / (2 * (1 + s)) + r2 / 2
    else:
        H = kin - u**2 / (2 * (1 - r2 + s)) + 1 - sp.sqrt(1 - r2)
    if exact:
        return H
    e = H.subs({v: eps * v for v in (_x, _y, _px, _py)}, simultaneous=True)
    return sp.expand(sp.series(e, eps, 0, 7).removeO().subs(eps, 1))


@_cached
def complex_hamiltonian(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 2: ``H`` in ``a, abar, b, bbar``, split as ``{"H0", "D", "H4", "H6"}``.

    ``x = sqrt(c) X``, ``P_x = P_X/sqrt(c)`` makes the x oscillator
    ``c (X^2 + P_X^2)/2``; ``X = (a + abar)/sqrt(2)``,
    ``P_X = -i (a - abar)/sqrt(2)``, likewise ``y, b``. The coefficients are
    polynomials in ``c = sqrt(1 - kappa)`` (``kappa = 1 - c^2``), exact.
    """
    H = hamiltonian(model=model)
    sc = sp.sqrt(c)
    H = H.subs({kappa: 1 - c**2}).subs(
        {_x: sc * _X, _px: _PX / sc, _y: _Y, _py: _PY}, simultaneous=True
    )
    r2 = sp.sqrt(2)
    H = H.subs(
        {
            _X: (a + abar) / r2,
            _PX: -sp.I * (a - abar) / r2,
            _Y: (b + bbar) / r2,
            _PY: -sp.I * (b - bbar) / r2,
        },
        simultaneous=True,
    )
    poly = sp.Poly(sp.expand(H), *_VARS)
    parts = {2: 0, 4: 0, 6: 0}
    for monom, coeff in poly.terms():
        parts[sum(monom)] += sp.factor(sp.expand(coeff)) * sp.Mul(
            *(v**k for v, k in zip(_VARS, monom, strict=True))
        )
    H2 = sp.expand(parts[2])
    H0 = a * abar + b * bbar
    D = sp.expand(H2 - H0)
    if sp.simplify(D - (c - 1) * a * abar) != 0:  # pragma: no cover
        raise ValueError(f"unexpected quadratic part of {model!r}: {H2}")
    return {"H0": H0, "D": (c - 1) * a * abar, "H4": parts[4], "H6": parts[6]}


def bracket(f: sp.Expr, g: sp.Expr) -> sp.Expr:
    """Poisson bracket ``{f, g} = -i sum (f_z g_zbar - f_zbar g_z)`` (``{a, abar} = -i``)."""
    out = 0
    for z, zb in ((a, abar), (b, bbar)):
        out += sp.diff(f, z) * sp.diff(g, zb) - sp.diff(f, zb) * sp.diff(g, z)
    return sp.expand(-sp.I * out)


def _terms(expr):
    return sp.Poly(sp.expand(expr), *_VARS).terms()


def _mono(m):
    return sp.Mul(*(v**k for v, k in zip(_VARS, m, strict=True)))


def average(expr: sp.Expr) -> sp.Expr:
    """``<expr>``: the monomials ``a^k abar^l b^m bbar^n`` with ``k + m = l + n``.

    They are the ones that commute with ``H0``: ``{H0, mono} = i (k + m - l - n) mono``.
    """
    return sp.Add(*(co * _mono(m) for m, co in _terms(expr) if m[0] + m[2] == m[1] + m[3]))


def _solve_homological(rhs):
    """``W`` with ``{H0, W} = rhs`` for a non-resonant ``rhs`` (no resonant monomials)."""
    out = 0
    for m, co in _terms(rhs):
        k = m[0] + m[2] - m[1] - m[3]
        if k == 0:  # pragma: no cover - the caller removes them
            raise ValueError("resonant term in the homological equation")
        out += co / (sp.I * k) * _mono(m)
    return sp.expand(out)


@_cached
def first_order(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 3: ``K1 = D + <H4>`` and the generator ``W1`` (``{H0, W1} = <H4> - H4``)."""
    h = complex_hamiltonian(model=model)
    H4avg = average(h["H4"])
    W1 = _solve_homological(sp.expand(H4avg - h["H4"]))
    return {"K1": sp.expand(h["D"] + H4avg), "W1": W1}


@_cached
def second_order(*, model: str = "reduced") -> sp.Expr:
    """Step 4: ``K2 = <H6 + (1/2){H1 + K1, W1}>``, ``H1 = D + H4``."""
    h = complex_hamiltonian(model=model)
    fo = first_order(model=model)
    H1 = h["D"] + h["H4"]
    inner = sp.expand(h["H6"] + bracket(H1 + fo["K1"], fo["W1"]) / 2)
    return sp.expand(average(inner))


@_cached
def normal_form(*, model: str = "reduced") -> sp.Expr:
    """Step 5a: the slow Hamiltonian ``K1 + K2`` (``H0`` left out), coefficients in ``c``."""
    K = sp.expand(first_order(model=model)["K1"] + second_order(model=model))
    return sp.Add(*(sp.factor(co) * _mono(m) for m, co in _terms(K)))


@_cached
def reduced_parts(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 5b: ``F(P, Q)`` and ``g(P, Q)`` with ``K = F + g (abar^2 b^2 + a^2 bbar^2)``.

    Every monomial of :func:`normal_form` is ``P^k Q^m`` or
    ``P^k Q^m abar^2 b^2`` (or its conjugate, with the same real
    coefficient): the reflections ``a -> -a`` and time reversal leave no
    other. With ``abar^2 b^2 = P Q e^{i chi}``, ``K = F + 2 g P Q cos chi``.
    """
    F = 0
    G = 0
    Gc = 0
    for (k, l, m, n), co in _terms(normal_form(model=model)):
        if k == l and m == n:
            F += co * P**k * Q**m
        elif l == k + 2 and m == n + 2:
            G += co * P**k * Q**n
        elif k == l + 2 and n == m + 2:
            Gc += co * P**l * Q**m
        else:  # pragma: no cover
            raise ValueError(f"unexpected resonant monomial {(k, l, m, n)} in {model!r}")
    if sp.simplify(G - Gc) != 0 or sp.simplify(sp.im(sp.expand(G))) != 0:  # pragma: no cover
        raise ValueError("the coupling coefficient is not real")
    return {"F": sp.expand(F), "g": sp.expand(G)}


@_cached
def slow_variables(*, model: str = "reduced") -> dict[str, sp.Expr]:
    """Step 6: ``zeta = z - {z, W1}`` (``z = a, b``), the slow variables of a phase point.

    ``K = exp(ad_W) H`` means ``H(z) = K(zeta)`` with ``z = zeta + {zeta, W} + ...``;
    inverted to first order in ``W1`` (the error is of the next order).
    """
    W1 = first_order(model=model)["W1"]
    return {"a": sp.expand(a - bracket(a, W1)), "b": sp.expand(b - bracket(b, W1))}


def period_polynomial(*, model: str = "reduced") -> sp.Expr:
    """Step 7: ``(dP/dt)^2 = 16 g^2 P^2 Q^2 - 4 (E - F)^2`` on the level ``K = E``.

    ``dP/dt = 2 Im(abar dK/dabar) = 4 g P Q sin chi``; ``cos chi`` from ``K = E``.
    """
    r = reduced_parts(model=model)
    return sp.expand(16 * r["g"] ** 2 * P**2 * Q**2 - 4 * (E - r["F"]) ** 2)


def first_order_identity(*, model: str = "reduced") -> sp.Expr:
    """``K1`` at leading order against the first-order slow flow: returns 0 when they agree.

    ``K1`` with ``a -> eps a`` etc., ``c -> sqrt(1 - eps^2 kappa)``, to order
    ``eps^4``, minus ``-(1/2) K_1st(A = sqrt(2) abar, B = sqrt(2) bbar)`` from
    :func:`pendulum.theory.slowflow.derivation.slow_hamiltonian` with its
    detuning ``delta = kappa/2`` (also scaled by ``eps^2``).
    """
    from . import derivation as sd

    K1 = first_order(model=model)["K1"]
    e = K1.subs({v: eps * v for v in _VARS}, simultaneous=True)
    e = e.subs(c, sp.sqrt(1 - eps**2 * kappa))
    e = sp.expand(sp.series(e, eps, 0, 5).removeO())
    r2 = sp.sqrt(2)
    K_first = sd.slow_hamiltonian(model=model).subs(
        {sd.A: r2 * abar, sd.Abar: r2 * a, sd.B: r2 * bbar, sd.Bbar: r2 * b}, simultaneous=True
    )
    K_first = K_first.subs(sd.delta, kappa / 2)
    K_first = K_first.subs({v: eps * v for v in _VARS}, simultaneous=True).subs(
        kappa, eps**2 * kappa
    )
    e = e.subs(kappa, kappa)  # kappa in K1 enters only through c
    return sp.expand(e - (-K_first / 2))
