"""The slow normal mode of the rod and bob, step by step: why gamma drops out.

With the trial solution of the paper's linear system (the generating system
of :mod:`pendulum.lagrangian`), the characteristic equation is a quadratic in
``Lambda = lambda**2/omega_y**2``; with ``omega_X**2 = omega_y**2/kappa`` it is

    gamma kappa Lambda**2 + (1 + (1 + gamma) kappa) Lambda + 1 = 0.

Its small root is the slow (bob) mode. Dropping the ``Lambda**2`` term, the
naive root ``-C/B = -1/(1 + (1 + gamma) kappa)`` gives the frequency squared
``1 - (1 + gamma) kappa``: wrong, it depends on the rod's mass. The next term
of the small root, ``-A C**2/B**3 = -gamma kappa + O(kappa**2)``, cancels the
``gamma kappa`` exactly, leaving ``1 - kappa``: the paper's "kappa does not
depend on M*". A student working by hand who keeps only ``-C/B`` gets it wrong.

Each function is one step; ``tests/test_theory_steps.py`` checks them against
:func:`pendulum.lagrangian.characteristic_roots`. Importing this module
imports SymPy.
"""

from __future__ import annotations

import sympy as sp

from .. import lagrangian as _lag

__all__ = [
    "Lambda",
    "characteristic_quadratic",
    "naive_slow_root",
    "slow_root_correction",
    "slow_root",
]

#: ``lambda**2 / omega_y**2``.
Lambda = sp.Symbol("Lambda")


def characteristic_quadratic() -> dict[str, sp.Expr]:
    """The characteristic equation as ``A Lambda**2 + B Lambda + C`` (``C = 1``).

    From :func:`pendulum.lagrangian.characteristic_equation` with
    ``lambda = sqrt(Lambda) omega_y`` and ``omega_X**2 = omega_y**2/kappa``,
    scaled so that ``C = 1``: ``A = gamma kappa``, ``B = 1 + (1 + gamma) kappa``.
    """
    lam, wy, wX, kappa = _lag.lam, _lag.omega_y, _lag.omega_X, _lag.kappa
    poly = sp.expand(_lag.characteristic_equation().subs(lam, sp.sqrt(Lambda) * wy))
    poly = sp.expand(poly.subs(wX, wy / sp.sqrt(kappa)) * kappa / wy**4)
    c = poly.coeff(Lambda, 0)
    return {k: sp.expand(poly.coeff(Lambda, n) / c) for k, n in (("A", 2), ("B", 1), ("C", 0))}


def _first_order(expr, order=1):
    return sp.expand(sp.series(expr, _lag.kappa, 0, order + 1).removeO())


def naive_slow_root(*, order: int = 1) -> sp.Expr:
    """Step 1: drop ``A Lambda**2``: ``Lambda = -C/B``, expanded to ``kappa**order``.

    ``-1 + (1 + gamma) kappa`` at first order: a slow frequency that depends on gamma.
    """
    q = characteristic_quadratic()
    return _first_order(-q["C"] / q["B"], order)


def slow_root_correction(*, order: int = 1) -> sp.Expr:
    """Step 2: the next term of the small root, ``-A C**2/B**3``, to ``kappa**order``.

    ``-gamma kappa`` at first order: it cancels the gamma of :func:`naive_slow_root`.
    """
    q = characteristic_quadratic()
    return _first_order(-q["A"] * q["C"] ** 2 / q["B"] ** 3, order)


def slow_root(*, order: int = 1) -> sp.Expr:
    """Step 3: the small root as the series ``-C/B - A C^2/B^3 - 2 A^2 C^3/B^5 - ...``.

    Every term of order ``A**j`` is ``O(kappa**j)``, so ``order + 1`` terms give
    the root to ``kappa**order``: ``-(1 - kappa)`` at first order, gamma gone.
    """
    q = characteristic_quadratic()
    A, B, C = q["A"], q["B"], q["C"]
    total = sp.S.Zero
    for j in range(order + 1):
        catalan = sp.binomial(2 * j, j) / (j + 1)
        total += -catalan * A**j * C ** (j + 1) / B ** (2 * j + 1)
    return _first_order(total, order)
