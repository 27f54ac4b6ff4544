"""The SymPy symbols of the paper's multiple-scales derivation (section III B).

Shared by :mod:`pendulum.theory.multiscale.steps` (the steps) and
:mod:`pendulum.theory.multiscale.printed` (the paper's printed equations), so
that both are written in the same symbols and ``derived - printed`` can be
simplified to zero. Importing this module imports SymPy.
"""

from __future__ import annotations

import sympy as sp

from ... import lagrangian as _lag

__all__ = [
    "eps",
    "kappa",
    "omega",
    "T0",
    "T1",
    "T2",
    "t",
    "a0",
    "b0",
    "a",
    "b",
    "theta0",
    "phi0",
    "sigma_x_sym",
    "sigma_y_sym",
    "A",
    "Abar",
    "B",
    "Bbar",
    "x_n",
    "y_n",
    "SLOW_TIMES",
    "OMEGA_TO_KAPPA",
]

#: Bookkeeping small parameter of the expansion (amplitudes are ``eps a0``, ``eps b0``).
eps = sp.Symbol("varepsilon", positive=True)
#: The coupling coefficient (the symbol of :mod:`pendulum.lagrangian`).
kappa = _lag.kappa
#: Frequency of the first-order x motion, ``omega**2 = 1 - kappa``.
omega = sp.Symbol("omega", positive=True)
T0, T1, T2 = sp.symbols("T_0 T_1 T_2", real=True)
t = _lag.t
a0, b0 = sp.symbols("a_0 b_0", positive=True)
a, b = sp.symbols("a b", positive=True)
theta0, phi0 = sp.symbols("theta_0 phi_0", real=True)
sigma_x_sym, sigma_y_sym = sp.symbols("sigma_x sigma_y", positive=True)

A = sp.Function("A")
Abar = sp.Function(r"\bar{A}")
B = sp.Function("B")
Bbar = sp.Function(r"\bar{B}")
#: The unknowns of orders 1, 2, 3 of the expansion, functions of the slow times.
x_n = [sp.Function(f"x_{n}") for n in (1, 2, 3)]
y_n = [sp.Function(f"y_{n}") for n in (1, 2, 3)]
#: The time scales ``T0 = t``, ``T1 = eps t``, ``T2 = eps**2 t``.
SLOW_TIMES = (T0, T1, T2)

#: ``omega`` back to ``kappa``.
OMEGA_TO_KAPPA = {omega: sp.sqrt(1 - kappa)}
