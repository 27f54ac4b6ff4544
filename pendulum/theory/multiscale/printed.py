"""The paper's printed equations of the multiple-scales solution, transcribed.

Each ``paper_*`` function returns, in the symbols of
:mod:`pendulum.theory.multiscale.symbols`, an equation as the paper prints
it, to set beside the step of :mod:`pendulum.theory.multiscale.steps`
that derives it. Where the two differ, :mod:`pendulum.errata` records why.
Importing this module imports SymPy.
"""

from __future__ import annotations

import sympy as sp

from .symbols import (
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
    phi0,
    sigma_x_sym,
    sigma_y_sym,
    t,
    theta0,
    x_n,
    y_n,
)

__all__ = [
    "paper_order_equations",
    "paper_first_order_solution",
    "paper_second_order_forcing",
    "paper_third_order_forcing",
    "paper_secular_condition",
    "paper_polar_solution",
    "paper_slow_frequencies",
    "paper_particular_solution",
    "paper_short_particular_solution",
    "paper_final_solution",
    "paper_modulation_period",
    "paper_release_equations",
    "paper_modulation_depths",
]


def paper_order_equations() -> dict[int, dict[str, sp.Eq]]:
    """``eq:1 order equation``, ``eq:2 order equation``, ``eq:3 order equation`` as printed."""
    x1, x2, x3 = (f(*SLOW_TIMES) for f in x_n)
    y1, y2, y3 = (f(*SLOW_TIMES) for f in y_n)

    def D(f, *ts):
        return sp.diff(f, *ts)

    c = 1 - kappa
    return {
        1: {
            "x": sp.Eq(D(x1, T0, 2) + c * x1, 0),
            "y": sp.Eq(D(y1, T0, 2) + y1, 0),
        },
        2: {
            "x": sp.Eq(D(x2, T0, 2) + c * x2, -2 * D(x1, T0, T1)),
            "y": sp.Eq(D(y2, T0, 2) + y2, -2 * D(y1, T0, T1)),
        },
        3: {
            "x": sp.Eq(
                D(x3, T0, 2) + c * x3,
                -2 * D(x1, T0, T2)
                - 2 * D(x2, T0, T1)
                - D(x1, T1, 2)
                - c
                * (
                    x1 * D(x1, T0) ** 2
                    + x1 * D(y1, T0) ** 2
                    + x1 * y1 * D(y1, T0, 2)
                    + x1**2 * D(x1, T0, 2)
                ),
            ),
            "y": sp.Eq(
                D(y3, T0, 2) + y3,
                -2 * D(y1, T0, T2)
                - 2 * D(y2, T0, T1)
                - D(y1, T1, 2)
                - (
                    y1 * D(y1, T0) ** 2
                    + y1 * D(x1, T0) ** 2
                    + y1 * x1 * D(x1, T0, 2)
                    + y1**2 * D(y1, T0, 2)
                ),
            ),
        },
    }


def paper_first_order_solution() -> dict[str, sp.Expr]:
    """``eq:1 order solution`` as printed (frequency ``1 - kappa/2``)."""
    w = 1 - kappa / 2
    return {
        "x": A(T1, T2) * sp.exp(sp.I * w * T0) + Abar(T1, T2) * sp.exp(-sp.I * w * T0),
        "y": B(T1, T2) * sp.exp(sp.I * T0) + Bbar(T1, T2) * sp.exp(-sp.I * T0),
    }


def paper_second_order_forcing() -> dict[str, sp.Expr]:
    """``eq:2 order equation No.2`` as printed (no ``+ cc``; frequency ``1 - kappa/2``)."""
    w = 1 - kappa / 2
    return {
        "x": -2 * sp.I * w * sp.diff(A(T1, T2), T1) * sp.exp(sp.I * w * T0),
        "y": -2 * sp.I * sp.diff(B(T1, T2), T1) * sp.exp(sp.I * T0),
    }


def paper_third_order_forcing() -> dict[sp.Expr, sp.Expr]:
    """``eq:to solve x3`` as printed: ``{frequency: coefficient}`` (in ``kappa``)."""
    c = 1 - kappa
    A_, Ab, B_ = A(T2), Abar(T2), B(T2)
    return {
        1 - kappa / 2: -2 * sp.I * (1 - kappa / 2) * sp.diff(A_, T2)
        + 2 * (1 - 2 * kappa) * A_**2 * Ab,
        3 - 3 * kappa / 2: c * c * A_**3,
        3 - kappa / 2: c * A_ * B_**2,
        1 + kappa / 2: c * Ab * B_**2,
    }


def paper_secular_condition() -> sp.Eq:
    """``eq:solve A`` as printed."""
    return sp.Eq(
        -sp.I * (1 - kappa / 2) * sp.diff(A(T2), T2) + (1 - 2 * kappa) * A(T2) ** 2 * Abar(T2), 0
    )


def paper_polar_solution() -> dict[str, sp.Expr]:
    """The printed ``D_2 theta`` and ``eq:A``, ``eq:B``."""
    rate_x = -sp.Rational(1, 4) * a0**2 * (1 - sp.Rational(3, 2) * kappa)
    rate_y = -sp.Rational(1, 4) * b0**2
    return {
        "D2theta": rate_x,
        "A": a0 / 2 * sp.exp(sp.I * (-(1 - 3 * kappa / 2) / 4 * eps**2 * a0**2 * t + theta0)),
        "B": b0 / 2 * sp.exp(sp.I * (-sp.Rational(1, 4) * eps**2 * b0**2 * t + phi0)),
        "D2phi": rate_y,
    }


def paper_slow_frequencies() -> dict[str, sp.Expr]:
    """The printed ``sigma_x`` (both forms) and ``sigma_y``."""
    return {
        "sigma_x": (1 - kappa / 2) - (1 - 3 * kappa / 2) / 4 * eps**2 * a0**2,
        "sigma_x_first_order": 1 - eps**2 * a0**2 / 4 - kappa / 2,
        "sigma_y": 1 - eps**2 * b0**2 / 4,
    }


def paper_particular_solution() -> dict[sp.Expr, sp.Expr]:
    """``eq:full x3`` as printed, as ``{frequency: amplitude}``."""
    c = 1 - kappa
    sx, sy = sigma_x_sym, sigma_y_sym
    pre = c / 4
    return {
        3 * sx: pre * c * a0**3 / (c - 9 * sx**2) * sp.exp(3 * sp.I * theta0),
        sx + 2 * sy: pre
        * a0
        * b0**2
        / (c - (sx + 2 * sy) ** 2)
        * sp.exp(sp.I * (theta0 + 2 * phi0)),
        2 * sy - sx: pre
        * a0
        * b0**2
        / (c - (2 * sy - sx) ** 2)
        * sp.exp(sp.I * (2 * phi0 - theta0)),
    }


def paper_short_particular_solution() -> dict[sp.Expr, sp.Expr]:
    """``eq:short x3`` as printed."""
    c = 1 - kappa
    f = 2 * sigma_y_sym - sigma_x_sym
    return {f: c * a0 * b0**2 / (4 * (c - f**2)) * sp.exp(sp.I * (2 * phi0 - theta0))}


def paper_final_solution() -> dict[str, sp.Expr]:
    """``eq:x & y final`` as printed."""
    c = 1 - kappa
    sx, sy = sigma_x_sym, sigma_y_sym
    return {
        "x": a * sp.cos(sx * t)
        + c * a * b**2 / (2 * b**2 - a**2 - 4 * kappa) * sp.cos((2 * sy - sx) * t),
        "y": b * sp.cos(sy * t)
        + c * a**2 * b / (2 * a**2 - b**2 + 4 * kappa) * sp.cos((2 * sx - sy) * t),
    }


def paper_modulation_period() -> sp.Expr:
    """``eq:T`` as printed (its right-hand form)."""
    return 4 * sp.pi / (a**2 - b**2 + 2 * kappa)


def paper_release_equations() -> dict[str, sp.Expr]:
    """``eq:x0 & y0`` as printed."""
    c = 1 - kappa
    return {
        "x0": a + c * a * b**2 / (2 * b**2 - a**2 - 4 * kappa),
        "y0": b + c * a**2 * b / (2 * a**2 - b**2 + 4 * kappa),
    }


def paper_modulation_depths() -> dict[str, sp.Expr]:
    """The printed ``zeta_x`` (``zeta_y`` is its ``x <-> y`` analogue, not printed)."""
    return {"x": (1 - kappa) * b**2 / (2 * b**2 - a**2 - 4 * kappa)}
