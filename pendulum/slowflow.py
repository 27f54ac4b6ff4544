"""The resonant slow flow: the name the book uses for :mod:`pendulum.theory.slowflow`.

``pendulum.slowflow`` *is* that module (the same object), so every name,
private ones included, is reachable here.
"""

import sys

from .theory import slowflow as _impl

sys.modules[__name__] = _impl
