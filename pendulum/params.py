"""Physical parameters, their dimensionless groups, and input validation.

The paper works in dimensionless units: time in ``1/omega_y`` and lengths in
the string length ``l``. :class:`Params` holds the physical quantities of an
apparatus and converts between the two.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Params",
    "plain",
    "check_finite",
    "check_int",
    "check_positive",
    "check_kappa",
    "check_gamma",
]


def plain(value) -> str:
    """``value`` as it should read in a message: ``3.3``, not ``np.float64(3.3)``."""
    if isinstance(value, np.generic) or (isinstance(value, np.ndarray) and value.ndim == 0):
        value = value.item()
    if isinstance(value, float):
        return f"{value:.10g}" if math.isfinite(value) else repr(value)
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    return repr(value)


def check_finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise ``ValueError`` if not a finite real number.

    Python and NumPy scalars (and 0-d arrays) are accepted; booleans, strings,
    complex numbers and arrays of more than one element are refused.
    """
    bad = isinstance(value, (bool, np.bool_, str, bytes, complex, np.complexfloating))
    if not bad and np.ndim(value) != 0:
        bad = True
    if not bad:
        try:
            v = float(value)
        except (TypeError, ValueError):
            bad = True
    if bad or not math.isfinite(v):
        raise ValueError(
            f"{name} must be a finite real number (-inf < {name} < inf); got {plain(value)}"
        )
    return v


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


def check_kappa(kappa, *, allow_zero: bool = True) -> float:
    """Validate the coupling coefficient ``kappa = m g / (k l)``.

    Valid range ``[0, 1)``, or ``(0, 1)`` when ``allow_zero`` is false.
    """
    v = check_finite("kappa", kappa)
    lo_ok = v >= 0 if allow_zero else v > 0
    if not (lo_ok and v < 1):
        rng = "0 <= kappa < 1" if allow_zero else "0 < kappa < 1"
        raise ValueError(f"kappa must satisfy {rng}; got {plain(kappa)}")
    return v


def check_gamma(gamma) -> float:
    """Validate the mass ratio ``gamma = M* / m`` (``gamma > 0``)."""
    v = check_finite("gamma", gamma)
    if v <= 0:
        raise ValueError(
            f"gamma must satisfy gamma > 0 (rod-to-bob mass ratio); got {plain(gamma)}"
        )
    return v


@dataclass(frozen=True)
class Params:
    """An apparatus described by physical quantities (SI units).

    Parameters
    ----------
    l : float
        String length in m.
    m : float
        Bob mass in kg.
    k : float
        Effective stiffness of the rod's end in N/m.
    M_star : float
        Effective mass of the rod in kg (for a uniform cantilever of mass
        ``M``, ``M_star = 33/140 M``).
    g : float, optional
        Gravitational acceleration in m/s², default 9.81.

    Raises
    ------
    ValueError
        If any quantity is not positive and finite, or if ``kappa >= 1``
        (the rod too soft to hold the bob).

    Examples
    --------
    >>> p = Params(l=1.0, m=0.2, k=196.2, M_star=0.02)
    >>> round(p.kappa, 6), round(p.gamma, 6)
    (0.01, 0.1)
    """

    l: float
    m: float
    k: float
    M_star: float
    g: float = 9.81

    def __post_init__(self):
        for name in ("l", "m", "k", "M_star", "g"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        if self.kappa >= 1:
            raise ValueError(
                f"kappa = m g / (k l) must satisfy kappa < 1; got {self.kappa:g} "
                "(stiffen the rod or shorten the string)"
            )

    @classmethod
    def from_dimensionless(
        cls, kappa: float, gamma: float = 0.1, l: float = 1.0, m: float = 1.0, g: float = 9.81
    ) -> Params:
        """Build an apparatus with given ``kappa`` and ``gamma``.

        The rod stiffness and effective mass follow: ``k = m g / (kappa l)``,
        ``M_star = gamma m``. ``kappa`` must be in ``(0, 1)``.
        """
        kappa = check_kappa(kappa, allow_zero=False)
        gamma = check_gamma(gamma)
        m = check_positive("m", m)
        l = check_positive("l", l)
        g = check_positive("g", g)
        return cls(l=l, m=m, k=m * g / (kappa * l), M_star=gamma * m, g=g)

    @property
    def kappa(self) -> float:
        """Coupling coefficient ``kappa = m g / (k l)``."""
        return self.m * self.g / (self.k * self.l)

    @property
    def gamma(self) -> float:
        """Mass ratio ``gamma = M* / m``."""
        return self.M_star / self.m

    @property
    def omega_y(self) -> float:
        """Radial angular frequency ``sqrt(g / l)`` in rad/s (the time unit)."""
        return math.sqrt(self.g / self.l)

    @property
    def omega_X(self) -> float:
        """``sqrt(k / m)`` in rad/s, the paper's ``omega_X``."""
        return math.sqrt(self.k / self.m)

    @property
    def omega_x(self) -> float:
        """Azimuthal angular frequency ``sqrt(1 - kappa) omega_y`` in rad/s."""
        return math.sqrt(1 - self.kappa) * self.omega_y

    def seconds(self, t):
        """Convert dimensionless time (units of ``1/omega_y``) to seconds."""
        return t / self.omega_y

    def dimensionless_time(self, seconds):
        """Convert seconds to dimensionless time."""
        return seconds * self.omega_y

    def hertz(self, sigma):
        """Convert a dimensionless angular frequency to Hz."""
        return sigma * self.omega_y / (2 * math.pi)

    def metres(self, length):
        """Convert a dimensionless length (units of ``l``) to metres."""
        return length * self.l
