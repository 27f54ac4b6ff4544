"""The paper's method of multiple scales, derived step by step in SymPy.

Each function performs one step of the paper's section III B on the
equations of :func:`pendulum.lagrangian.reduced_equations` and returns SymPy
objects, so that chapter 5 of the book can run the derivation live. The
paper's printed form of each step is in
:mod:`pendulum.theory.multiscale.printed`; the tests
(``tests/test_multiscale.py``) show ``derived - printed`` is zero, or record
the difference in :mod:`pendulum.errata`.

====================================  =========================================
step                                  paper label
====================================  =========================================
:func:`time_derivative`               ``eq:derivitive expansion``
:func:`expansion`                     ``eq:x expansion``
:func:`order_equations`               ``eq:1 order equation`` ... ``eq:3 order equation``
:func:`first_order_solution`          ``eq:1 order solution``
:func:`second_order_forcing`          ``eq:2 order equation No.2``
:func:`second_order_secular`          ``eq:D_1AB``
:func:`third_order_forcing`           ``eq:to solve x3``
:func:`secular_condition`             ``eq:solve A``
:func:`polar_solution`                ``eq:A``, ``eq:B``
:func:`slow_frequencies`              ``sigma_x``, ``sigma_y`` (after ``eq:full x3``)
:func:`particular_solution`           ``eq:full x3``
:func:`short_particular_solution`     ``eq:short x3``
:func:`final_solution`                ``eq:x & y final``
:func:`modulation_period`             ``eq:T``
:func:`release_equations`             ``eq:x0 & y0``
:func:`modulation_depths`             ``zeta_x`` (and ``zeta_y``)
====================================  =========================================

The frequency of the first-order ``x`` motion is kept exact,
``omega = sqrt(1 - kappa)``; the paper writes ``1 - kappa/2``. Where the paper
then truncates at first order in ``kappa`` the tests show the two agree to
that order (:data:`pendulum.errata.APPROXIMATIONS`).

The numbers (the formulas evaluated, the release equations solved) are in
:mod:`pendulum.theory.multiscale.formulas` and
:mod:`pendulum.theory.multiscale.roots`, which do not import SymPy.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from ... import lagrangian as _lag
from .symbols import (
    OMEGA_TO_KAPPA,
    SLOW_TIMES,
    T0,
    T1,
    T2,
    A,
    Abar,
    B,
    Bbar,
    a,
    a0,
    b,
    b0,
    eps,
    kappa,
    omega,
    phi0,
    sigma_x_sym,
    sigma_y_sym,
    t,
    theta0,
    x_n,
    y_n,
)

__all__ = [
    "time_derivative",
    "expansion",
    "order_equations",
    "first_order_solution",
    "second_order_forcing",
    "second_order_secular",
    "harmonics",
    "third_order_forcing",
    "secular_condition",
    "polar_solution",
    "slow_frequencies",
    "particular_solution",
    "short_particular_solution",
    "denominator_sizes",
    "final_solution",
    "initial_phases",
    "modulation_period",
    "release_equations",
    "modulation_depths",
    "side_frequencies",
    "secular_terms",
    "secular_contributions",
    "cross_phase_coefficient",
    "side_line_denominator",
    "depth_pole",
    "to_kappa",
    "first_order_in",
    "Step",
    "derivation",
]

_cached = _lag.cached  # memoise derivations, copying dict results


def to_kappa(expr):
    """Rewrite ``omega`` as ``sqrt(1 - kappa)`` (even powers become polynomials)."""
    return sp.expand(sp.sympify(expr).subs(OMEGA_TO_KAPPA))


def first_order_in(expr, *, small=(kappa,), order: int = 1):
    """Truncate ``expr`` at first order in the ``small`` quantities.

    Each symbol in ``small`` is scaled by a bookkeeping parameter ``delta``
    (squared amplitudes count as one order: pass ``a`` to scale ``a**2``
    by ``delta``, i.e. ``a -> sqrt(delta) a``), the result is expanded in
    ``delta`` to ``delta**order`` and ``delta`` set to one.
    """
    delta = sp.Dummy("delta", positive=True)
    rule = {}
    for s in small:
        rule[s] = delta * s if s in (kappa,) else sp.sqrt(delta) * s
    series = sp.series(sp.sympify(expr).subs(rule), delta, 0, order + 1).removeO()
    return sp.expand(series.subs(delta, 1))


def time_derivative(f, *, n: int = 1):
    """``d/dt = D_0 + eps D_1 + eps**2 D_2`` applied ``n`` times (``eq:derivitive expansion``)."""
    for _ in range(n):
        f = sp.diff(f, T0) + eps * sp.diff(f, T1) + eps**2 * sp.diff(f, T2)
    return f


def expansion(var: str):
    """``eq:x expansion`` with ``m = 2``: ``eps x_1 + eps**2 x_2 + eps**3 x_3``."""
    fs = x_n if var == "x" else y_n
    return sum(eps ** (n + 1) * fs[n](*SLOW_TIMES) for n in range(3))


def _truncated_expand(expr, order: int):
    """Expand a polynomial in ``eps``, dropping powers above ``order`` as it goes."""

    def trunc(e):
        e = sp.expand(e)
        return sp.Add(*[u for u in sp.Add.make_args(e) if sp.degree(u, eps) <= order])

    def go(e):
        if e.is_Add:
            return sp.Add(*[go(u) for u in e.args])
        if e.is_Mul:
            out = sp.S.One
            for u in e.args:
                out = trunc(out * go(u))
            return out
        if e.is_Pow and e.exp.is_Integer and e.exp > 0:
            base, out = go(e.base), sp.S.One
            for _ in range(int(e.exp)):
                out = trunc(out * base)
            return out
        return e

    return go(expr)


@_cached
def order_equations() -> dict[int, dict[str, sp.Eq]]:
    """Orders ``eps**1``, ``eps**2``, ``eps**3`` of ``eq:simplified equations``.

    Substitutes :func:`expansion` and :func:`time_derivative` into the
    equations derived in :func:`pendulum.lagrangian.reduced_equations`,
    expands in ``eps`` and collects each power.

    Returns
    -------
    dict
        ``{n: {"x": Eq(D0**2 x_n + (1-kappa) x_n, rhs), "y": ...}}`` for
        ``n = 1, 2, 3`` (``eq:1 order equation``, ``eq:2 order equation``,
        ``eq:3 order equation``).
    """
    lx, ly, tt = _lag.x, _lag.y, _lag.t
    X_, Y_ = expansion("x"), expansion("y")
    rule = {
        sp.diff(lx, tt, 2): time_derivative(X_, n=2),
        sp.diff(lx, tt): time_derivative(X_),
        lx: X_,
        sp.diff(ly, tt, 2): time_derivative(Y_, n=2),
        sp.diff(ly, tt): time_derivative(Y_),
        ly: Y_,
    }
    out: dict[int, dict[str, sp.Eq]] = {1: {}, 2: {}, 3: {}}
    for var, expr in _lag.reduced_equations().items():
        res = expr.xreplace(rule)
        atoms = sorted(res.atoms(sp.Derivative) | res.atoms(sp.core.function.AppliedUndef), key=str)
        fw = {u: sp.Dummy() for u in atoms}
        bw = {v: u for u, v in fw.items()}
        ser = _truncated_expand(res.xreplace(fw), 3)
        for n in (1, 2, 3):
            coeff = sp.expand(ser.coeff(eps, n).xreplace(bw))
            fn = (x_n if var == "x" else y_n)[n - 1](*SLOW_TIMES)
            stiff = (1 - kappa) if var == "x" else 1
            lhs = sp.diff(fn, T0, 2) + stiff * fn
            out[n][var] = sp.Eq(lhs, sp.expand(lhs - coeff))
    return out


def harmonics(expr, *, var=T0) -> dict[sp.Expr, sp.Expr]:
    """Split ``expr`` into ``sum_k c_k exp(i Omega_k var)``.

    Returns ``{Omega_k: c_k}``. Phases independent of ``var`` stay in the
    coefficients. Works on expanded sums of products of exponentials.
    """
    out: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        freq, coeff = sp.S.Zero, sp.S.One
        for f in sp.Mul.make_args(term):
            if isinstance(f, sp.exp):
                arg = sp.expand(f.args[0])
                w = arg.coeff(var)
                freq += sp.expand(w / sp.I)
                rest = sp.expand(arg - w * var)
                if rest != 0:
                    coeff *= sp.exp(rest)
            else:
                coeff *= f
        out[freq] = out.get(freq, 0) + coeff
    return {k: sp.expand(v) for k, v in out.items() if sp.expand(v) != 0}


def _positive(freq) -> bool:
    """Whether a frequency in ``omega``/``sigma`` is positive for small ``kappa``."""
    val = sp.sympify(freq).subs({omega: 1, sigma_x_sym: 1, sigma_y_sym: 1})
    return bool(val > 0)


def first_order_solution(*, slow=(T1, T2)) -> dict[str, sp.Expr]:
    """``eq:1 order solution`` with the exact frequency ``omega = sqrt(1-kappa)``.

    ``x_1 = A e^{i omega T0} + cc``, ``y_1 = B e^{i T0} + cc``; ``A`` and
    ``B`` (and their conjugates ``Abar``, ``Bbar``) are functions of the slow
    times ``slow``.
    """
    return {
        "x": A(*slow) * sp.exp(sp.I * omega * T0) + Abar(*slow) * sp.exp(-sp.I * omega * T0),
        "y": B(*slow) * sp.exp(sp.I * T0) + Bbar(*slow) * sp.exp(-sp.I * T0),
    }


def _substitute(expr, sol: dict[str, sp.Expr], order2_zero: bool = True):
    """Put the first-order solution (and ``x_2 = y_2 = 0``) into an order equation."""
    rule = {x_n[0](*SLOW_TIMES): sol["x"], y_n[0](*SLOW_TIMES): sol["y"]}
    if order2_zero:
        rule.update({x_n[1](*SLOW_TIMES): 0, y_n[1](*SLOW_TIMES): 0})
    out = expr.subs(rule).doit()
    return sp.expand(out.subs(kappa, 1 - omega**2))


@_cached
def second_order_forcing() -> dict[str, sp.Expr]:
    """Right-hand sides of the ``eps**2`` equations with ``x_1, y_1`` substituted.

    ``eq:2 order equation No.2``: ``-2 i omega D_1 A e^{i omega T0} + cc``
    and ``-2 i D_1 B e^{i T0} + cc``.
    """
    eq2 = order_equations()[2]
    sol = first_order_solution()
    return {v: _substitute(eq2[v].rhs, sol, order2_zero=False) for v in ("x", "y")}


@_cached
def second_order_secular() -> dict[str, sp.Expr]:
    """``eq:D_1AB``: removing the secular terms of order ``eps**2`` gives ``D_1 A = D_1 B = 0``.

    Returns the solved values ``{"D1A": 0, "D1B": 0}`` (SymPy zeros), found
    by solving "coefficient of the resonant harmonic = 0".
    """
    f = second_order_forcing()
    cx = harmonics(f["x"])[omega]
    cy = harmonics(f["y"])[sp.S.One]
    d1a, d1b = sp.diff(A(T1, T2), T1), sp.diff(B(T1, T2), T1)
    return {"D1A": sp.solve(cx, d1a)[0], "D1B": sp.solve(cy, d1b)[0]}


@_cached
def third_order_forcing(var: str, *, positive_only: bool = True) -> dict[sp.Expr, sp.Expr]:
    """Harmonics of the ``eps**3`` right-hand side (``eq:to solve x3`` for ``x``).

    Substitutes ``x_1, y_1`` with amplitudes depending on ``T_2`` only
    (``eq:D_1AB``) and ``x_2 = y_2 = 0`` (``eq:2 order solution``) into
    :func:`order_equations` ``[3]``, with ``kappa = 1 - omega**2``.

    Returns
    -------
    dict
        ``{Omega: coefficient}`` of ``e^{i Omega T0}``; with
        ``positive_only`` the complex-conjugate half (negative frequencies)
        is left out, as the paper's ``+ cc``.
    """
    rhs = order_equations()[3][var].rhs
    forcing = _substitute(rhs, first_order_solution(slow=(T2,)))
    h = harmonics(forcing)
    return {k: v for k, v in h.items() if _positive(k)} if positive_only else h


@_cached
def secular_condition(var: str) -> sp.Eq:
    """``eq:solve A`` (``x``) or its ``y`` analogue: the resonant coefficient, halved, ``= 0``.

    ``-i omega D_2 A + omega**4 A**2 Abar = 0`` and
    ``-i D_2 B + B**2 Bbar = 0``.
    """
    res = omega if var == "x" else sp.S.One
    return sp.Eq(sp.expand(third_order_forcing(var)[res] / 2), 0)


@_cached
def polar_solution(var: str) -> dict[str, sp.Expr]:
    """Polar form ``A = a e^{i theta}/2`` of the secular condition, separated and solved.

    Substitutes ``A = a(T2) e^{i theta(T2)}/2``, ``Abar = a e^{-i theta}/2``
    into :func:`secular_condition`, multiplies by ``e^{-i theta}`` and sets
    real and imaginary parts to zero.

    Returns
    -------
    dict
        ``"D2a"`` (0), ``"D2theta"`` (``-omega**3 a**2/4`` for ``x``,
        ``-b**2/4`` for ``y``), and ``"amplitude"``: ``A(t)`` of ``eq:A``
        (``B(t)`` of ``eq:B``) with ``a = a_0``, ``theta = D2theta T2 +
        theta_0`` and ``T2 = eps**2 t``.
    """
    amp_f, ph_f = sp.Function("a", real=True)(T2), sp.Function("theta", real=True)(T2)
    F, Fb = (A, Abar) if var == "x" else (B, Bbar)
    amp0, ph0 = (a0, theta0) if var == "x" else (b0, phi0)
    da, dth = sp.symbols("Da Dtheta", real=True)
    ar = sp.Symbol("a_r", positive=True)
    lhs = secular_condition(var).lhs
    rule = {
        F(T2): amp_f * sp.exp(sp.I * ph_f) / 2,
        Fb(T2): amp_f * sp.exp(-sp.I * ph_f) / 2,
    }
    expr = sp.expand(lhs.subs(rule).doit() * sp.exp(-sp.I * ph_f))
    expr = expr.xreplace({sp.diff(amp_f, T2): da, sp.diff(ph_f, T2): dth}).xreplace({amp_f: ar})
    expr = sp.expand(sp.powsimp(expr))
    re_part, im_part = sp.re(expr), sp.im(expr)
    sol = sp.solve([re_part, im_part], [da, dth], dict=True)[0]
    rate = sol[dth].subs(ar, amp0)
    amplitude = amp0 / 2 * sp.exp(sp.I * (rate * eps**2 * t + ph0))
    return {"D2a": sol[da].subs(ar, amp0), "D2theta": rate, "amplitude": amplitude}


@_cached
def slow_frequencies() -> dict[str, sp.Expr]:
    """``sigma_x = omega + eps**2 D_2 theta`` and ``sigma_y = 1 + eps**2 D_2 phi``.

    In ``kappa``: ``sigma_x = sqrt(1-kappa) - (1-kappa)**(3/2) eps**2 a0**2/4``,
    ``sigma_y = 1 - eps**2 b0**2/4``. Also returns ``"sigma_x_first_order"``:
    ``sigma_x`` truncated at first order in ``kappa`` and ``a**2``
    (the paper's ``1 - a**2/4 - kappa/2``), with ``a = eps a0``.
    """
    sx = omega + eps**2 * polar_solution("x")["D2theta"]
    sy = 1 + eps**2 * polar_solution("y")["D2theta"]
    sxk = to_kappa(sx).subs(a0, a / eps)
    return {
        "sigma_x": sx,
        "sigma_y": sy,
        "sigma_x_kappa": to_kappa(sx),
        "sigma_x_first_order": first_order_in(sxk, small=(kappa, a)),
        "sigma_y_first_order": first_order_in(sy.subs(b0, b / eps), small=(b,)),
    }


def _slow_amplitudes():
    """``A, Abar, B, Bbar`` of ``eq:A``/``eq:B`` written with ``sigma_x``, ``sigma_y``.

    ``A e^{i omega T0} = a0/2 e^{i(sigma_x t + theta0)}`` defines ``sigma_x``.
    """
    ea = sp.exp(sp.I * ((sigma_x_sym - omega) * t + theta0))
    eb = sp.exp(sp.I * ((sigma_y_sym - 1) * t + phi0))
    return {
        A(T2): a0 / 2 * ea,
        Abar(T2): a0 / 2 / ea,
        B(T2): b0 / 2 * eb,
        Bbar(T2): b0 / 2 / eb,
    }


@_cached
def particular_solution(var: str) -> dict[sp.Expr, sp.Expr]:
    """``eq:full x3`` (and the ``y_3`` analogue): the response to the non-secular forcing.

    Each harmonic ``C e^{i Omega_0 T0}`` of :func:`third_order_forcing`
    becomes, with the amplitudes of :func:`polar_solution` and ``T0 = t``,
    ``C e^{i Omega t}``, where ``Omega`` is a combination of ``sigma_x``
    and ``sigma_y``. Following the paper, the response of
    ``x_3'' + (1-kappa) x_3`` (``y_3'' + y_3``) is
    ``C/(1 - kappa - Omega**2) e^{i Omega t}`` and the homogeneous part is 0.

    Returns
    -------
    dict
        ``{Omega: amplitude}`` (positive frequencies; ``+ cc``), in ``kappa``.
    """
    res = omega if var == "x" else sp.S.One
    stiff = omega**2 if var == "x" else sp.S.One
    forcing = third_order_forcing(var)
    total = sp.S.Zero
    for freq, coeff in forcing.items():
        if freq == res:
            continue  # removed by the secular condition
        total += coeff * sp.exp(sp.I * freq * T0)
    total = sp.expand(sp.powsimp(sp.expand(total.subs(_slow_amplitudes()).subs(T0, t))))
    out = {}
    for freq, coeff in harmonics(total, var=t).items():
        out[freq] = sp.powsimp(sp.factor(to_kappa(coeff))) / to_kappa(stiff - freq**2)
    return out


def denominator_sizes(var: str) -> dict[sp.Expr, sp.Expr]:
    """Denominators of :func:`particular_solution` at zero amplitude and ``kappa = 0``.

    ``sigma_x = sigma_y = 1`` there. Two are ``-8``; the one at
    ``2 sigma_y - sigma_x`` (``2 sigma_x - sigma_y`` for ``y``) vanishes,
    which is why the paper keeps only that term (``eq:short x3``).
    """
    stiff = (1 - kappa) if var == "x" else 1
    return {
        f: sp.simplify((stiff - f**2).subs({sigma_x_sym: 1, sigma_y_sym: 1, kappa: 0}))
        for f in particular_solution(var)
    }


def _side_frequency(var: str):
    return 2 * sigma_y_sym - sigma_x_sym if var == "x" else 2 * sigma_x_sym - sigma_y_sym


def short_particular_solution(var: str) -> dict[sp.Expr, sp.Expr]:
    """``eq:short x3``: the term of :func:`particular_solution` with the small denominator."""
    f = _side_frequency(var)
    return {f: particular_solution(var)[f]}


def _split_phase(coeff):
    """``|c| e^{i phase}`` -> ``(|c|, phase)`` for a product with one exponential."""
    mag, phase = sp.S.One, sp.S.Zero
    for f in sp.Mul.make_args(sp.powsimp(sp.factor(coeff))):
        if isinstance(f, sp.exp):
            phase += sp.expand(f.args[0] / sp.I)
        else:
            mag *= f
    return mag, phase


def _real_form(positive: dict, var=t):
    """``sum_k c_k e^{i Omega_k var} + cc`` as cosines, for ``c_k = |c_k| e^{i phase}``."""
    total = sp.S.Zero
    for freq, coeff in positive.items():
        mag, phase = _split_phase(coeff)
        total += 2 * mag * sp.cos(freq * var + phase)
    return total


@_cached
def _final_parts(var: str, linearised: bool):
    """``(main amp., main frequency, side amp., side frequency)`` of the final solution."""
    main_amp, main_freq = (a, sigma_x_sym) if var == "x" else (b, sigma_y_sym)
    ((side_freq, side),) = short_particular_solution(var).items()
    mag, _ = _split_phase(side)  # phase 2 phi0 - theta0 (x) or 2 theta0 - phi0 (y): 0
    side_amp = sp.factor(sp.expand(2 * eps**3 * mag.subs({a0: a / eps, b0: b / eps})))
    if linearised:
        num, den = sp.fraction(side_amp)
        sf = slow_frequencies()
        sigmas = {
            sigma_x_sym: sf["sigma_x_kappa"].subs(a0, a / eps),
            sigma_y_sym: sf["sigma_y"].subs(b0, b / eps),
        }
        den = first_order_in(den.subs(sigmas), small=(kappa, a, b))
        side_amp = num / sp.factor(den)
    return main_amp, main_freq, side_amp, side_freq


@_cached
def final_solution(*, linearised: bool = True) -> dict[str, sp.Expr]:
    """``eq:x & y final``: ``eps x_1 + eps**3 x_3`` with the short ``x_3``.

    The amplitudes are ``a = eps a0``, ``b = eps b0`` and the phases
    ``theta0 = phi0 = 0`` (release from rest, :func:`initial_phases`). With
    ``linearised`` the side-line denominator ``2(1 - kappa - (2 sigma_y -
    sigma_x)**2)`` is truncated at first order in ``kappa, a**2, b**2``,
    with ``sigma_x, sigma_y`` from :func:`slow_frequencies`; this gives
    ``2 b**2 - a**2 - 4 kappa`` (and ``2 a**2 - b**2 + 4 kappa`` for ``y``).

    Returns
    -------
    dict
        ``{"x": x(t), "y": y(t)}`` in ``a, b, kappa, sigma_x, sigma_y, t``.
    """
    out = {}
    for var in ("x", "y"):
        ma, mf, sa, sf = _final_parts(var, linearised)
        out[var] = ma * sp.cos(mf * t) + sa * sp.cos(sf * t)
    return out


def initial_phases() -> dict[str, sp.Expr]:
    """``x'(0)`` and ``y'(0)`` of ``eps x_1 + eps**3 x_3`` with general phases.

    Both vanish at ``theta0 = phi0 = 0``, the paper's choice for release from rest.
    """
    out = {}
    for var, amp, main in (("x", a0, sigma_x_sym), ("y", b0, sigma_y_sym)):
        ph = theta0 if var == "x" else phi0
        expr = eps * _real_form({main: amp / 2 * sp.exp(sp.I * ph)}) + eps**3 * _real_form(
            short_particular_solution(var)
        )
        out[var] = sp.diff(expr, t).subs(t, 0)
    return out


def modulation_period() -> dict[str, sp.Expr]:
    """``eq:T``: ``T = 2 pi/(2 Delta sigma)`` with ``Delta sigma = sigma_y - sigma_x``.

    ``Delta sigma`` from :func:`slow_frequencies`, truncated at first order
    in ``kappa, a**2, b**2``.

    Returns
    -------
    dict
        ``"delta_sigma"`` (exact in ``kappa``), ``"delta_sigma_first_order"``
        and ``"T"`` (from the first-order ``Delta sigma``).
    """
    sf = slow_frequencies()
    ds = sp.expand((sf["sigma_y"] - sf["sigma_x_kappa"]).subs({a0: a / eps, b0: b / eps}))
    ds1 = first_order_in(ds, small=(kappa, a, b))
    return {"delta_sigma": ds, "delta_sigma_first_order": ds1, "T": 2 * sp.pi / (2 * ds1)}


def release_equations() -> dict[str, sp.Expr]:
    """``eq:x0 & y0``: the final solution at ``t = 0`` (``x0 = x(0)``, ``y0 = y(0)``)."""
    fin = final_solution()
    return {"x0": fin["x"].subs(t, 0), "y0": fin["y"].subs(t, 0)}


def modulation_depths() -> dict[str, sp.Expr]:
    """``zeta_x`` and ``zeta_y``: side-line over main-line coefficient of :func:`final_solution`."""
    out = {}
    for var in ("x", "y"):
        ma, _, sa, _ = _final_parts(var, True)
        out[var] = sp.cancel(sa / ma)
    return out


def side_frequencies() -> dict[str, sp.Expr]:
    """``sigma_x' = 2 sigma_y - sigma_x`` and ``sigma_y' = 2 sigma_x - sigma_y``."""
    return {"x": _side_frequency("x"), "y": _side_frequency("y")}


@dataclass(frozen=True)
class Step:
    """One step of the derivation, for display.

    Attributes
    ----------
    label : str
        The paper's equation label.
    title : str
        What the step does.
    derived : Any
        The SymPy result of this module.
    printed : Any
        The paper's equation as transcribed (``None`` if it prints none).
    note : str
        How the two compare; see :mod:`pendulum.errata`.
    """

    label: str
    title: str
    derived: Any
    printed: Any = None
    note: str = ""


def derivation() -> list[Step]:
    """The whole derivation, step by step (runs the SymPy work; a few seconds).

    Each :class:`Step` pairs the derived result with the paper's printed form
    from :mod:`pendulum.theory.multiscale.printed`.
    """
    from .printed import (
        paper_final_solution,
        paper_first_order_solution,
        paper_modulation_period,
        paper_order_equations,
        paper_particular_solution,
        paper_polar_solution,
        paper_release_equations,
        paper_second_order_forcing,
        paper_secular_condition,
        paper_short_particular_solution,
        paper_third_order_forcing,
    )

    orders = order_equations()
    paper_orders = paper_order_equations()
    return [
        Step(
            "eq:derivitive expansion",
            "time derivative on three time scales",
            time_derivative(sp.Function("f")(*SLOW_TIMES)),
        ),
        Step("eq:x expansion", "expansion of the solution (m = 2)", expansion("x")),
        Step(
            "eq:1 order equation",
            "order eps",
            orders[1],
            paper_orders[1],
            "agrees",
        ),
        Step("eq:2 order equation", "order eps^2", orders[2], paper_orders[2], "agrees"),
        Step("eq:3 order equation", "order eps^3", orders[3], paper_orders[3], "agrees"),
        Step(
            "eq:1 order solution",
            "first-order solution",
            first_order_solution(),
            paper_first_order_solution(),
            "printed frequency 1 - kappa/2 is sqrt(1 - kappa) to first order",
        ),
        Step(
            "eq:2 order equation No.2",
            "second-order forcing",
            second_order_forcing(),
            paper_second_order_forcing(),
            "printed without + cc",
        ),
        Step("eq:D_1AB", "no secular terms at order eps^2", second_order_secular()),
        Step(
            "eq:to solve x3",
            "third-order forcing of x (harmonics)",
            third_order_forcing("x"),
            paper_third_order_forcing(),
            "erratum: the non-secular terms carry a factor 2",
        ),
        Step(
            "eq:solve A",
            "solvability condition",
            secular_condition("x"),
            paper_secular_condition(),
            "agrees to first order in kappa",
        ),
        Step(
            "eq:A",
            "polar solution for A",
            polar_solution("x"),
            paper_polar_solution(),
            "(1 - kappa)^(3/2) = 1 - 3 kappa/2 to first order",
        ),
        Step("eq:B", "polar solution for B", polar_solution("y"), paper_polar_solution()),
        Step(
            "eq:full x3",
            "particular solution x3",
            particular_solution("x"),
            paper_particular_solution(),
            "agrees",
        ),
        Step(
            "eq:short x3",
            "keep the near-resonant term",
            short_particular_solution("x"),
            paper_short_particular_solution(),
            "agrees",
        ),
        Step(
            "eq:x & y final",
            "final solution",
            final_solution(),
            paper_final_solution(),
            "agrees (denominators at first order)",
        ),
        Step(
            "eq:T",
            "modulation period",
            modulation_period()["T"],
            paper_modulation_period(),
            "agrees",
        ),
        Step(
            "eq:x0 & y0",
            "release point",
            release_equations(),
            paper_release_equations(),
            "agrees",
        ),
    ]


# ============================================ small steps the chapters show
def secular_terms(var: str) -> sp.Expr:
    """The secular part of the ``eps**3`` forcing: the coefficient of ``e^{i omega T0}``.

    For ``x`` the resonant harmonic is ``e^{i omega T0}`` (``e^{i T0}`` for
    ``y``); its coefficient, ``-2 i omega D_2 A + 2 omega**4 A**2 Abar`` for
    ``x``, must vanish (the solvability condition, :func:`secular_condition`).
    """
    res = omega if var == "x" else sp.S.One
    return third_order_forcing(var)[res]


@_cached
def secular_contributions(var: str) -> dict[sp.Expr, sp.Expr]:
    """What each term of the ``eps**3`` right-hand side gives to :func:`secular_terms`.

    Returns ``{term: its coefficient of the resonant harmonic}`` (terms with
    none are left out). Summed, they are :func:`secular_terms`. It shows why
    the paper's ``sigma_x`` has no ``b**2``: the ``A B Bbar`` contributions of
    ``x y'^2`` and ``x y y''`` cancel (:func:`cross_phase_coefficient`).
    """
    res = omega if var == "x" else sp.S.One
    sol = first_order_solution(slow=(T2,))
    unknowns = [f(*SLOW_TIMES) for f in (*x_n, *y_n)]
    grouped: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(sp.expand(order_equations()[3][var].rhs)):
        coeff, part = term.as_independent(*unknowns, as_Add=False)
        grouped[part] = grouped.get(part, 0) + coeff
    out: dict[sp.Expr, sp.Expr] = {}
    for part, coeff in grouped.items():
        term = sp.factor(coeff) * part
        contribution = sp.factor(to_kappa(harmonics(_substitute(term, sol)).get(res, 0)))
        if contribution != 0:
            out[term] = contribution
    return out


def cross_phase_coefficient(var: str) -> sp.Expr:
    """The coefficient of ``A B Bbar`` (``B A Abar`` for ``y``) in :func:`secular_terms`: zero.

    A non-zero value would put ``b**2`` into ``sigma_x``; it cancels between
    the kinetic terms of the vertical motion.
    """
    own, own_bar, other, other_bar = (A, Abar, B, Bbar) if var == "x" else (B, Bbar, A, Abar)
    expr = secular_terms(var)
    return sp.expand(expr).coeff(own(T2)).coeff(other(T2)).coeff(other_bar(T2)).subs(own_bar(T2), 0)


def side_line_denominator(var: str) -> dict[str, sp.Expr]:
    """The near-resonant denominator of the side line, exact and at first order.

    The side-line term of ``x_3`` is forced at ``2 sigma_y - sigma_x``, close
    to the free frequency ``omega``; its response is divided by
    ``1 - kappa - (2 sigma_y - sigma_x)**2``. With :func:`slow_frequencies`
    and at first order in ``kappa, a**2, b**2`` this is
    ``(2 b**2 - a**2 - 4 kappa)/2`` (``(2 a**2 - b**2 + 4 kappa)/2`` for ``y``):
    of the order of the amplitudes squared, not of one.

    Returns
    -------
    dict
        ``"exact"`` (in ``sigma_x, sigma_y, kappa``) and ``"first_order"``
        (in ``a, b, kappa``).
    """
    stiff = (1 - kappa) if var == "x" else sp.S.One
    f = _side_frequency(var)
    exact = stiff - f**2
    sf = slow_frequencies()
    sigmas = {
        sigma_x_sym: sf["sigma_x_kappa"].subs(a0, a / eps),
        sigma_y_sym: sf["sigma_y"].subs(b0, b / eps),
    }
    return {"exact": exact, "first_order": first_order_in(exact.subs(sigmas), small=(kappa, a, b))}


def depth_pole(ratio):
    """The amplitude ``a`` where ``zeta_x`` has its pole on the line ``b = ratio * a``.

    ``2 b**2 - a**2 - 4 kappa = 0`` with ``b = ratio a`` gives
    ``a**2 = 4 kappa/(2 ratio**2 - 1)``; for the paper's releases
    ``y0 = 2 x0`` that is ``7 a**2 = 4 kappa`` (``a = 0.0756`` at ``kappa = 0.01``),
    between its comparison releases and its main example ``(0.1, 0.2)``.
    """
    ratio = sp.sympify(ratio)
    return sp.sqrt(4 * kappa / (2 * ratio**2 - 1))
