"""The second-order resonant slow flow: the modulation period one order further.

The first-order slow flow (:mod:`pendulum.theory.slowflow`) averages the
quartic Lagrangian; its error in the modulation period grows like the
amplitude squared. This module evaluates the Lie-series normal form of
:mod:`pendulum.theory.slowflow.order2_derivation`, which keeps the sextic
Hamiltonian terms, the second-order bracket ``(1/2){H1 + K1, W1}`` and the
near-identity transformation of the release point, with the detuning and the
``kappa`` dependence of every coefficient exact (``c = sqrt(1 - kappa)``).

With ``P = |a|^2``, ``Q = |b|^2`` (complex normal coordinates, ``x = sqrt(2 c)
Re a`` to leading order) the slow Hamiltonian is
``K = F(P, Q) + 2 g(P, Q) P Q cos chi``; ``N = P + Q`` and ``K`` are
conserved, and on the release's level ``K = E``

    (dP/dt)^2 = R(P) = 16 g^2 P^2 Q^2 - 4 (E - F)^2,
    T = 2 int_{P_a}^{P_b} dP / sqrt(R(P)),

``P_a < P_0 < P_b`` the roots of ``R`` that bracket the slow variables of
the release. ``T`` is evaluated by quadrature (``P = P_a + (P_b - P_a)
sin^2 theta`` removes the end singularities). SymPy is imported (and the
derivation run, about a second) on the first call.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache

import numpy as np

from ..._checks import plain
from ...records import Modulation
from . import first_order
from .common import MODELS, check_release, coefficients, detuning

__all__ = [
    "MODELS",
    "slow_release",
    "hamiltonian",
    "rhs",
    "period",
    "predict",
    "validity",
    "KAPPA_MIN",
    "CORRECTION_MAX",
]

#: Smallest share ``min(|zeta_a|^2, |zeta_b|^2)/N`` of the action the quadrature
#: resolves: nearer an axis the turning points are lost in round-off.
_SHARE_MIN = 1e-9


@cache
def _compiled(model):
    import sympy as sp

    from . import order2_derivation as d

    if model not in d.MODELS:
        raise ValueError(f"model must be one of {', '.join(map(repr, MODELS))}; got {model!r}")
    parts = d.reduced_parts(model=model)
    K = d.normal_form(model=model)
    v = (d.a, d.abar, d.b, d.bbar, d.c)
    sv = d.slow_variables(model=model)

    def table(expr):
        poly = sp.Poly(expr, d.P, d.Q)
        return [(k, m, sp.lambdify(d.c, co, "math")) for (k, m), co in poly.terms()]

    return {
        "F": table(parts["F"]),
        "g": table(parts["g"]),
        "K": sp.lambdify(v, K, "numpy"),
        "dA": sp.lambdify(v, -sp.I * sp.diff(K, d.abar), "numpy"),
        "dB": sp.lambdify(v, -sp.I * sp.diff(K, d.bbar), "numpy"),
        "za": sp.lambdify(v, sv["a"], "numpy"),
        "zb": sp.lambdify(v, sv["b"], "numpy"),
    }


def _model(model):
    coefficients(model=model)  # the ValueError naming the valid models
    return _compiled(model)


def slow_release(kappa: float, x0: float, y0: float, *, model: str = "reduced"):
    """The slow variables ``(zeta_a, zeta_b)`` of a release from rest at ``(x0, y0)``.

    The release in normal coordinates is ``a = x0/sqrt(2 c)``, ``b = y0/sqrt(2)``
    (real: at rest), mapped by ``zeta = z - {z, W1}``.
    """
    f = _model(model)
    kappa, x0, y0 = check_release(kappa, x0, y0)
    cc = math.sqrt(1 - kappa)
    a0 = x0 / math.sqrt(2 * cc)
    b0 = y0 / math.sqrt(2)
    args = (complex(a0), complex(a0), complex(b0), complex(b0), cc)
    return complex(f["za"](*args)), complex(f["zb"](*args))


def hamiltonian(A, B, kappa: float, *, model: str = "reduced"):
    """The slow Hamiltonian ``K`` (without ``H0``) at normal-form amplitudes ``A, B``."""
    f = _model(model)
    cc = math.sqrt(1 - kappa)
    A, B = np.asarray(A, dtype=complex), np.asarray(B, dtype=complex)
    return np.real(f["K"](A, np.conj(A), B, np.conj(B), cc))


def rhs(A, B, kappa: float, *, model: str = "reduced"):
    """``(dA/dt, dB/dt) = (-i dK/dAbar, -i dK/dBbar)``: the second-order slow flow."""
    f = _model(model)
    cc = math.sqrt(1 - kappa)
    A, B = np.asarray(A, dtype=complex), np.asarray(B, dtype=complex)
    args = (A, np.conj(A), B, np.conj(B), cc)
    return f["dA"](*args), f["dB"](*args)


def _poly(table, cc, N, shift):
    """``sum C_km(c) N^(k+m-shift) u^k (1-u)^m`` as a numpy Polynomial in ``u = P/N``."""
    from numpy.polynomial import Polynomial as Pol

    u, w = Pol([0.0, 1.0]), Pol([1.0, -1.0])
    out = Pol([0.0])
    for k, m, fn in table:
        out = out + fn(cc) * N ** (k + m - shift) * u**k * w**m
    return out


def period(kappa: float, x0: float, y0: float, *, model: str = "reduced") -> float | None:
    """Modulation period of the second-order slow flow (quadrature).

    ``None`` when there is no modulation (``kappa = 0`` or a release on an axis).
    For amplitudes so small that ``N < 1e-17 min(1, delta)`` the second-order
    terms are below the round-off of ``T`` and the first-order period is returned.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point from rest, ``x0**2 + y0**2 < 0.25``.
    model : {"reduced", "sphere"}
        The model whose Hamiltonian is normalised.

    Returns
    -------
    float or None
        ``T`` in units of ``1/omega_y``.

    Raises
    ------
    ValueError
        For invalid input, and for a release so close to an axis (the smaller
        share of the action below ``1e-9``) that the quadrature's turning
        points are lost in round-off; the message gives the usable range.
    """
    from numpy.polynomial import Polynomial as Pol
    from scipy.integrate import quad

    f = _model(model)
    kappa, x0, y0 = check_release(kappa, x0, y0)
    if kappa == 0 or x0 == 0 or y0 == 0:
        return None
    cc = math.sqrt(1 - kappa)
    delta = detuning(kappa)
    if 0.5 * (x0 * x0 / cc + y0 * y0) < 1e-17 * min(1.0, delta):
        # The second-order terms change T by a relative O(N (1 + N/delta)): below the
        # round-off of T here, where the quadrature's polynomial would overflow.
        return first_order.period(kappa, x0, y0, model=model)
    za, zb = slow_release(kappa, x0, y0, model=model)
    N = abs(za) ** 2 + abs(zb) ** 2
    u0 = abs(za) ** 2 / N
    share = min(u0, 1 - u0)
    if share < _SHARE_MIN:
        name, big = ("x0", y0) if u0 < 0.5 else ("y0", x0)
        raise ValueError(
            f"the release x0={plain(x0, exact=True)}, y0={plain(y0, exact=True)} is too close "
            "to an axis for the "
            f"second-order quadrature in double precision: the smaller share of the action "
            f"is {share:.3g}, below {_SHARE_MIN:g} (use |{name}| >= "
            f"{abs(big) * math.sqrt(_SHARE_MIN):.2g}, or order=1)"
        )
    Fp = _poly(f["F"], cc, N, 2)  # F / N^2
    gp = _poly(f["g"], cc, N, 0) * Pol([0.0, 1.0]) * Pol([1.0, -1.0])  # g P Q / N^2
    chi = np.conj(za) ** 2 * zb**2
    E = Fp(u0) + gp(u0) * 2 * chi.real / (abs(za) ** 2 * abs(zb) ** 2)
    # (dP/dt)^2 / N^4 = (4 g P Q - 2 (E - F)) (4 g P Q + 2 (E - F)): the roots of the two
    # cubic factors separately (better conditioned than those of the product).
    Rm, Rp = 4 * gp - 2 * (E - Fp), 4 * gp + 2 * (E - Fp)
    R = Rm * Rp
    roots = np.concatenate([Rm.roots(), Rp.roots()])
    real = np.sort(roots[np.abs(roots.imag) <= 1e-9 * (1 + np.abs(roots.real))].real)
    # A release from rest maps to real slow variables (chi = 0): u0 is then itself a root
    # of the first factor, which the root finder returns only to about 1e-9 when the
    # other roots are large (tiny kappa); put it back exactly.
    if len(real):
        near = int(np.argmin(np.abs(real - u0)))
        if abs(real[near] - u0) < 1e-6 and abs(Rm(u0)) <= 1e-9 * np.max(np.abs(Rm.coef)):
            real[near] = u0
    tol = 1e-12
    # The orbit runs between two consecutive roots around u0 with R > 0 between them
    # (u0 is itself a root when the slow variables are real, chi = 0).
    pairs = [
        (lo, hi)
        for lo, hi in zip(real[:-1], real[1:], strict=True)
        if lo <= u0 + tol and hi >= u0 - tol and hi - lo > tol and R((lo + hi) / 2) > 0
    ]
    if not pairs:  # pragma: no cover - no bounded orbit
        raise ValueError(
            f"the second-order slow flow has no bounded orbit at kappa={plain(kappa, exact=True)}, "
            f"x0={plain(x0, exact=True)}, y0={plain(y0, exact=True)}"
        )
    ua, ub = pairs[0]
    S, _ = divmod(R, Pol([-ua, 1.0]) * Pol([ub, -1.0]))

    def integrand(theta):
        u = ua + (ub - ua) * math.sin(theta) ** 2
        value = S(u)
        if not value > 0:  # pragma: no cover - round-off beyond the guards above
            raise ValueError(
                f"the second-order period is not resolved in double precision at "
                f"kappa={plain(kappa, exact=True)}, x0={plain(x0, exact=True)}, "
                f"y0={plain(y0, exact=True)}; use order=1"
            )
        return 2.0 / math.sqrt(value)

    val, _err = quad(integrand, 0.0, math.pi / 2, limit=200, epsabs=0, epsrel=1e-12)
    return 2 * val / N


#: Below this κ the order-2 period is not evaluated: the detuning ``1 - sqrt(1 - kappa)``
#: inside its coefficients then carries a relative round-off of ``1e-16/kappa >= 1e-7``,
#: which the quadrature's root finding amplifies into refusals and wrong periods
#: (892 times the first order's on the sphere at kappa = 1e-17).
KAPPA_MIN = 1e-9
#: The second-order correction to T is of the order of the action ``N = x0**2 + y0**2``
#: (about 0.38 N on the paraboloid, 0.03 N on the sphere); a correction larger than
#: ``CORRECTION_MAX * N`` is round-off, not the series, and is not returned.
CORRECTION_MAX = 1.0


def _second_order_period(kappa, x0, y0, model, first_period):
    """``(T, None)``, or ``(None, why the order-2 series lost precision here)``."""
    if kappa < KAPPA_MIN:
        return None, (
            f"kappa = {kappa:.3g} is below KAPPA_MIN = {KAPPA_MIN:g}, where the order-2 "
            "coefficients lose their precision (the detuning 1 - sqrt(1 - kappa) carries a "
            f"relative round-off of about {1e-16 / kappa:.1g})"
        )
    try:
        T = period(kappa, x0, y0, model=model)
    except ValueError as exc:
        if "no bounded orbit" not in str(exc):
            raise  # a release too close to an axis: refused, the message says what to do
        return None, (
            "the order-2 quadrature found no bounded orbit, which a release from rest always "
            "has: its roots are lost in round-off here"
        )
    n = x0 * x0 + y0 * y0
    if not abs(T / first_period - 1) <= CORRECTION_MAX * n:
        return None, (
            f"the order-2 correction to T ({T / first_period - 1:.3g}, relative) exceeds its own "
            f"order CORRECTION_MAX * (x0**2 + y0**2) = {CORRECTION_MAX * n:.3g}: round-off, "
            "not the series"
        )
    return T, None


def predict(kappa: float, x0: float, y0: float, *, model: str = "reduced") -> Modulation:
    """The second-order slow flow's :class:`Modulation` (``slowflow.predict(order=2)``).

    ``period`` and ``delta_sigma = ±pi/T`` (sign of the first order's) are of
    second order; the line frequencies σ and the ratios ζ are the first-order
    values of :func:`pendulum.theory.slowflow.predict` (``meta["order"] = 2``,
    ``meta["second_order_fields"] = ("period", "delta_sigma")``).

    Where the order-2 series loses its precision (``kappa < KAPPA_MIN``, a
    quadrature whose roots are lost in round-off, or a correction larger than
    its own order, see :data:`CORRECTION_MAX`) the first order's record is
    returned instead, with ``meta["order"] = 1`` and the reason in
    ``meta["order2_fallback"]``; a release too close to an axis is refused.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point from rest, ``x0**2 + y0**2 < 0.25``.
    model : {"reduced", "sphere"}
        The model.

    Returns
    -------
    Modulation
        ``source`` as for the first order (``"slowflow"``, ``"slowflow-sphere"``).

    Raises
    ------
    ValueError
        For invalid input and a release too close to an axis (see :func:`period`).
    """
    first = first_order.predict(kappa, x0, y0, model=model)
    meta = dict(first.meta)
    meta.update(order=2, second_order_fields=("period", "delta_sigma"))
    if first.period is None:
        return dataclasses.replace(first, meta=meta)
    T, why = _second_order_period(first.meta["kappa"], first.meta["x0"], first.meta["y0"],
                                  model, first.period)  # fmt: skip
    if T is None:
        meta.update(order=1, second_order_fields=(), order2_fallback=f"order 1 returned: {why}")
        return dataclasses.replace(first, meta=meta)
    ds = math.copysign(math.pi / T, first.delta_sigma)
    return dataclasses.replace(first, period=float(T), delta_sigma=float(ds), meta=meta)


def validity(kappa, x0, y0, *, model: str = "reduced", strict: bool = False) -> str | None:
    """``None`` where :func:`predict` has an answer, else the short reason.

    With ``strict=True`` also the first order's strict reasons
    (:func:`pendulum.theory.slowflow.validity`) and where :func:`predict`
    falls back to the first order.
    """
    reason = first_order.validity(kappa, x0, y0, model=model, strict=strict)
    if reason is not None:
        return reason
    try:
        m = predict(kappa, x0, y0, model=model)
    except ValueError as exc:
        return f"invalid input: {exc}"
    if strict and "order2_fallback" in m.meta:
        return m.meta["order2_fallback"]
    return None
