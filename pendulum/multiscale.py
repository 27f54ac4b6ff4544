"""The method of multiple scales: the paper's analytic solution, derived and as numbers.

The name the book and the exercises use. It gathers four modules of
:mod:`pendulum.theory`, one job each:

==============================================  ===========================================
:mod:`pendulum.theory.multiscale_derivation`    the SymPy derivation, step by step
:mod:`pendulum.theory.multiscale_printed`       the paper's printed equations (``paper_*``)
:mod:`pendulum.theory.multiscale_formulas`      the formulas as numbers, :func:`predict`
:mod:`pendulum.theory.multiscale_roots`         the release equations' roots
==============================================  ===========================================

``import pendulum.multiscale`` loads only the numbers (no SymPy):
:func:`predict`, :func:`predict_from_amplitudes`, :func:`trajectory`,
:func:`sigma_x`, :func:`sigma_y`, :func:`delta_sigma`, :func:`period`,
:func:`zeta_x`, :func:`zeta_y`, :func:`amplitudes`, :func:`amplitude_roots`,
:class:`NoPhysicalRoot`. The SymPy symbols (``kappa``, ``a``, ``b``, ``t``,
...), the derivation steps (``order_equations``, ``final_solution``, ...)
and the printed forms (``paper_*``) load on first use, with SymPy.

Symbolic layer
--------------
See :mod:`pendulum.theory.multiscale_derivation` for the table of steps and
the paper's equation each one derives.

Numeric layer
-------------
:func:`sigma_x`, :func:`sigma_y`, :func:`delta_sigma`, :func:`period`,
:func:`zeta_x`, :func:`zeta_y` evaluate the paper's formulas at amplitudes
``(a, b)``; :func:`amplitudes` solves Eq. (41) (``eq:x0 & y0``) for them
(see *Root selection* there); :func:`trajectory` is the analytic
``x(t), y(t)`` and :func:`predict` returns the same
:class:`~pendulum.records.Modulation` record that :func:`pendulum.modulation`
measures from a simulation.
"""

from __future__ import annotations

import importlib

from .theory import multiscale_formulas as _formulas

# The numbers, re-exported under their own names (no SymPy): the formulas module's
# __all__ is the one list of them.
globals().update({name: getattr(_formulas, name) for name in _formulas.__all__})

#: Names that load SymPy on first use, by the module that holds them.
_SYMBOLIC_MODULES = (
    "pendulum.theory.multiscale_symbols",
    "pendulum.theory.multiscale_derivation",
    "pendulum.theory.multiscale_printed",
)

_SYMBOLS = (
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
)
_STEPS = (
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
)
_PRINTED = (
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
)
_NUMBERS = tuple(_formulas.__all__)

__all__ = [*_SYMBOLS, *_STEPS, *_PRINTED, *_NUMBERS]

#: What ``__getattr__`` loads (the tests also reach the expansion's unknowns).
_LAZY = frozenset((*_SYMBOLS, *_STEPS, *_PRINTED, "_SLOW", "_xn", "_yn", "_OMEGA_TO_KAPPA"))


def __getattr__(name):
    """Load the SymPy side (symbols, derivation steps, printed forms) on first use."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    for modname in _SYMBOLIC_MODULES:
        mod = importlib.import_module(modname)
        if hasattr(mod, name):
            value = getattr(mod, name)
            globals()[name] = value
            return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
