"""The method of multiple scales: the paper's analytic solution, derived and as numbers.

Five modules, one job each:

===============================================  ===========================================
:mod:`pendulum.theory.multiscale.symbols`        the SymPy symbols of the expansion
:mod:`pendulum.theory.multiscale.steps`          the SymPy derivation, step by step
:mod:`pendulum.theory.multiscale.printed`        the paper's printed equations (``paper_*``)
:mod:`pendulum.theory.multiscale.formulas`       the formulas as numbers, :func:`predict`
:mod:`pendulum.theory.multiscale.roots`          the release equations' roots
===============================================  ===========================================

This package is their face (and :mod:`pendulum.multiscale`, the name the book
uses, is this face again). Importing it loads only the numbers (no SymPy):
every name of :mod:`~pendulum.theory.multiscale.formulas`' ``__all__``. The
SymPy symbols (``kappa``, ``a``, ``b``, ``t``, ...), the derivation steps
(``order_equations``, ``final_solution``, ...) and the printed forms
(``paper_*``) load on first use, with SymPy; ``__all__`` is the union of the
five modules' ``__all__`` (asking for it loads SymPy too).

The derivation lives in ``steps`` (not ``derivation``): one of its steps is the
function :func:`~pendulum.theory.multiscale.steps.derivation`, which a
submodule of that name would hide.
"""

from __future__ import annotations

from . import formulas
from .formulas import *  # noqa: F403  (the numbers: formulas.__all__)

#: The package's own modules: never looked up in the SymPy side (``from . import x`` asks).
_SUBMODULES = ("formulas", "roots", "symbols", "steps", "printed")


def symbolic_modules():
    """The modules of the SymPy side, in lookup order (importing them loads SymPy)."""
    from . import printed, steps, symbols

    return (symbols, steps, printed)


def _public_names() -> list[str]:
    names = [name for mod in symbolic_modules() for name in mod.__all__]
    return [*names, *formulas.__all__]


def __getattr__(name):
    """Load the SymPy side (symbols, derivation steps, printed forms) on first use."""
    if name == "__all__":
        value = _public_names()
        globals()[name] = value
        return value
    if not name.startswith("_") and name not in _SUBMODULES:
        for mod in symbolic_modules():
            if name in mod.__all__:
                value = getattr(mod, name)
                globals()[name] = value
                return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_public_names()))
