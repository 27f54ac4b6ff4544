"""Every argument check of the package, and :func:`plain`, in one place.

Each check accepts Python and NumPy numbers alike (``np.float64``,
``np.int64``, 0-d arrays) and raises :class:`ValueError` naming the
parameter, the value as a plain number (``3.3``, never ``np.float64(3.3)``)
and the valid range.

Two wordings exist, and both are kept because messages are part of the
behaviour (the tests and the exercise notebooks read them):

* the core's (simulation, records, spectra, parameters): a float with ten
  significant digits, an array named by its shape, and for κ first "finite",
  then "must satisfy 0 <= kappa < 1";
* the theories' (``exact=True``): every digit of a float, an array by its
  values, and for κ one message stating the whole range
  (``whole_range=True``).
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "plain",
    "check_finite",
    "check_finite_values",
    "check_finite_array",
    "check_positive",
    "check_int",
    "check_kappa",
    "check_kappas",
    "check_gamma",
    "check_release",
]


def plain(value, *, exact: bool = False) -> str:
    """``value`` as a user reads it in a message: ``3.3``, not ``np.float64(3.3)``.

    By default a float shows ten significant digits and an array its shape;
    with ``exact=True`` a float shows every digit (its ``repr``) and an array
    its values (abbreviated beyond six).
    """
    if isinstance(value, np.generic) or (isinstance(value, np.ndarray) and value.ndim == 0):
        value = value.item()
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, np.ndarray):
        if exact:
            return np.array2string(value, threshold=6, separator=", ")
        return f"an array of shape {value.shape}"
    if exact:
        if isinstance(value, numbers.Integral):
            return repr(int(value))
        if isinstance(value, numbers.Real):
            return repr(float(value))
        return repr(value)
    if isinstance(value, float):
        return f"{value:.10g}" if math.isfinite(value) else repr(value)
    return repr(value)


def check_finite(name: str, value, *, valid: str | None = None, exact: bool = False) -> float:
    """Return ``value`` as a float, or raise ``ValueError`` if not a finite real number.

    Python and NumPy scalars (and 0-d arrays) are accepted; booleans, strings,
    complex numbers and arrays of more than one element are refused. ``valid``
    is the range the message states (default ``a finite real number (-inf <
    name < inf)``); ``exact`` is passed to :func:`plain`.
    """
    valid = valid or f"a finite real number (-inf < {name} < inf)"
    bad = isinstance(value, (bool, np.bool_, str, bytes, complex, np.complexfloating))
    if not bad and np.ndim(value) != 0:
        bad = True
    if not bad:
        try:
            v = float(value)
        except (TypeError, ValueError):
            bad = True
    if bad or not math.isfinite(v):
        raise ValueError(f"{name} must be {valid}; got {plain(value, exact=exact)}")
    return v


def check_finite_values(name: str, value):
    """A finite real number (as float) or array of them (as float ndarray); theories' wording."""
    if np.ndim(value) == 0:
        return check_finite(name, value, exact=True)
    msg = (
        f"{name} must be finite real numbers (-inf < {name} < inf); got {plain(value, exact=True)}"
    )
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(msg) from None
    if not np.all(np.isfinite(v)):
        raise ValueError(msg)
    return v


def check_finite_array(name: str, values) -> np.ndarray:
    """Return ``values`` as a float array, or raise naming the first non-finite sample.

    Raises
    ------
    ValueError
        ``"<name> holds a non-finite value (nan) at index 17; ..."``.
    """
    a = np.asarray(values)
    if np.iscomplexobj(a):
        raise ValueError(f"{name} must be real; got a complex array")
    try:
        a = a.astype(float, copy=False)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must hold real numbers; got dtype {a.dtype}") from None
    bad = ~np.isfinite(a)
    if bad.any():
        k = int(np.flatnonzero(bad.ravel())[0])
        raise ValueError(
            f"{name} holds a non-finite value ({a.ravel()[k]}) at index {k} "
            f"(of {a.size}); every sample must be finite"
        )
    return a


def check_positive(name: str, value) -> float:
    """Return ``value`` as a float, or raise unless it is finite and > 0."""
    v = check_finite(name, value)
    if v <= 0:
        raise ValueError(
            f"{name} must be positive and finite (0 < {name} < inf); got {plain(value)}"
        )
    return v


def check_int(name: str, value, *, minimum: int, meaning: str = "") -> int:
    """Return ``value`` as an int ``>= minimum`` (Python or NumPy integer)."""
    what = f" ({meaning})" if meaning else ""
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_))
    if not ok or value < minimum:
        raise ValueError(f"{name}{what} must be an integer {name} >= {minimum}; got {plain(value)}")
    return int(value)


def check_kappa(kappa, *, allow_zero: bool = True, whole_range: bool = False) -> float:
    """Validate the coupling coefficient ``kappa = m g / (k l)``.

    Valid range ``[0, 1)``, or ``(0, 1)`` when ``allow_zero`` is false. The
    message says "must satisfy 0 <= kappa < 1" (after "must be a finite real
    number" for a non-number); with ``whole_range=True`` (the theories' wording)
    every failure gets one message, "must be a finite real number with 0 <=
    kappa < 1", with the value's every digit.
    """
    rng = "0 <= kappa < 1" if allow_zero else "0 < kappa < 1"
    if whole_range:
        valid = f"a finite real number with {rng}"
        v = check_finite("kappa", kappa, valid=valid, exact=True)
    else:
        v = check_finite("kappa", kappa)
    lo_ok = v >= 0 if allow_zero else v > 0
    if not (lo_ok and v < 1):
        if whole_range:
            raise ValueError(f"kappa must be {valid}; got {plain(kappa, exact=True)}")
        raise ValueError(f"kappa must satisfy {rng}; got {plain(kappa)}")
    return v


def check_kappas(value):
    """``kappa`` as a float or an array of them, each ``0 <= kappa < 1`` (theories' wording)."""
    if np.ndim(value) == 0:
        return check_kappa(value, whole_range=True)
    msg = f"kappa must be finite real numbers with 0 <= kappa < 1; got {plain(value, exact=True)}"
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(msg) from None
    if not np.all(np.isfinite(v)) or np.any(v < 0) or np.any(v >= 1):
        raise ValueError(msg)
    return v


def check_gamma(gamma) -> float:
    """Validate the mass ratio ``gamma = M* / m`` (``gamma > 0``)."""
    v = check_finite("gamma", gamma)
    if v <= 0:
        raise ValueError(
            f"gamma must satisfy gamma > 0 (rod-to-bob mass ratio); got {plain(gamma)}"
        )
    return v


def check_release(
    kappa,
    x0,
    y0,
    *,
    r2_max: float = 1.0,
    rule: str = (
        "the release point must lie within one string length of the axis: "
        "x0**2 + y0**2 < 1 (units of l)"
    ),
) -> tuple[float, float, float]:
    """``(kappa, x0, y0)`` of a release as floats, with ``x0**2 + y0**2 < r2_max``.

    Theories' wording (:func:`check_kappa` with ``whole_range=True``). ``rule``
    is the message for a release outside the disc (before ``; got x0=..,
    y0=..``): the paper's formulas keep the default (``r2_max = 1``: within
    one string length), the slow flow (``r2_max = 0.25``) says it is a
    small-amplitude theory.
    """
    kappa = check_kappa(kappa, whole_range=True)
    valid = f"a finite real number with x0**2 + y0**2 < {r2_max:g} (units of the string length l)"
    x0 = check_finite("x0", x0, valid=valid, exact=True)
    y0 = check_finite("y0", y0, valid=valid, exact=True)
    if x0 * x0 + y0 * y0 >= r2_max:
        raise ValueError(f"{rule}; got x0={plain(x0, exact=True)}, y0={plain(y0, exact=True)}")
    return kappa, x0, y0
