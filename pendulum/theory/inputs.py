"""Input checks shared by the theories: one wording, plain numbers in every message.

Every check accepts Python and NumPy numbers alike (``np.float64``,
``np.int64``, 0-d arrays) and raises :class:`ValueError` naming the
parameter, the value as a plain number (``3.3``, never ``np.float64(3.3)``)
and the valid range.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["plain", "real", "kappa_value", "kappa_values", "real_values"]


def plain(value) -> str:
    """``value`` as a user reads it: numbers as plain numbers, anything else by ``repr``."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)):
        return repr(bool(value))
    if isinstance(value, numbers.Integral):
        return repr(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, np.ndarray):
        return np.array2string(value, threshold=6, separator=", ")
    return repr(value)


def real(name: str, value, valid: str | None = None) -> float:
    """``value`` as a finite float; ``valid`` is the range stated in the message."""
    valid = valid or f"a finite real number (-inf < {name} < inf)"
    msg = f"{name} must be {valid}; got {plain(value)}"
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise ValueError(msg)
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(msg) from None
    if not math.isfinite(v):
        raise ValueError(msg)
    return v


def kappa_value(value) -> float:
    """The coupling coefficient as a float with ``0 <= kappa < 1``."""
    valid = "a finite real number with 0 <= kappa < 1"
    v = real("kappa", value, valid)
    if not 0 <= v < 1:
        raise ValueError(f"kappa must be {valid}; got {plain(value)}")
    return v


def real_values(name: str, value):
    """A finite real number (as float) or array (as float ndarray)."""
    if np.ndim(value) == 0:
        return real(name, value)
    msg = f"{name} must be finite real numbers (-inf < {name} < inf); got {plain(value)}"
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(msg) from None
    if not np.all(np.isfinite(v)):
        raise ValueError(msg)
    return v


def kappa_values(value):
    """``kappa`` as a float, or as an array of them, each with ``0 <= kappa < 1``."""
    if np.ndim(value) == 0:
        return kappa_value(value)
    msg = f"kappa must be finite real numbers with 0 <= kappa < 1; got {plain(value)}"
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(msg) from None
    if not np.all(np.isfinite(v)) or np.any(v < 0) or np.any(v >= 1):
        raise ValueError(msg)
    return v
