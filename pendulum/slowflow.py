"""The resonant slow flow: the name the book uses for :mod:`pendulum.theory.slowflow`.

A thin face: every name of that package's ``__all__`` (the first order, and
:func:`predict`, which takes the ``order``), the same objects.
"""

from .theory import slowflow as _impl
from .theory.slowflow import *  # noqa: F403

__all__ = list(_impl.__all__)
