"""Physical parameters, their dimensionless groups, and input validation.

The paper works in dimensionless units: time in ``1/omega_y`` and lengths in
the string length ``l``. :class:`Params` holds the physical quantities of an
apparatus and converts between the two.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

# The checks live in pendulum._checks; imported here for the modules that still
# reach them as ``pendulum.params.check_*``.
from ._checks import (  # noqa: F401
    check_finite,
    check_gamma,
    check_int,
    check_kappa,
    check_positive,
    plain,
)

__all__ = ["Params", "time_unit"]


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
        cls, kappa: float, *, gamma: float = 0.1, l: float = 1.0, m: float = 1.0, g: float = 9.81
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


def time_unit(length: float, *, g: float = 9.81) -> float:
    """The time unit ``1/omega_y = sqrt(l/g)`` in seconds, for a string ``length`` in m.

    It does not depend on κ, so it exists for the rigid support (κ = 0) too.
    """
    return math.sqrt(check_positive("length", length) / check_positive("g", g))
