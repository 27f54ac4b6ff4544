"""The method of multiple scales: the name the book uses for :mod:`pendulum.theory.multiscale`.

A thin face: the numbers (the names of
:mod:`pendulum.theory.multiscale.formulas`' ``__all__``) are here at import,
without SymPy; every other public name of the package (the SymPy symbols,
the derivation steps, the printed forms) is looked up there on first use.
``__all__`` is the package's. See :mod:`pendulum.theory.multiscale` for the
modules and their jobs.
"""

from __future__ import annotations

from .theory import multiscale as _impl
from .theory.multiscale.formulas import *  # noqa: F403  (the numbers, no SymPy)


def __getattr__(name):
    """``__all__`` and the SymPy side, from :mod:`pendulum.theory.multiscale`."""
    if name == "__all__" or not name.startswith("_"):
        value = getattr(_impl, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return dir(_impl)
