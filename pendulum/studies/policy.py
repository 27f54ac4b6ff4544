"""The package's one record-length policy: how long to simulate for a modulation.

A record must hold several modulation periods for NAFF to separate the main
line from the side line ``2|Δσ|`` away. Every workflow that picks a record
length (the sweeps, the explorer, the command line) calls
:func:`record_length`, each with its own number of periods and bounds:

=================  ===========  ==================  =========================
caller             n_periods    t_min               t_cap
=================  ===========  ==================  =========================
``studies.sweep``  10           :data:`T_MIN`       :data:`T_CAP`
``explorer``       the slider   300                 30000 (8000 ``exact``)
command line       8            :data:`T_MIN`       :data:`T_CAP`
=================  ===========  ==================  =========================
"""

from __future__ import annotations

import math

from .._checks import check_finite

__all__ = ["T_MIN", "T_CAP", "reference_period", "record_length"]

#: Shortest and longest record a sweep or the command line uses (units of ``1/omega_y``).
T_MIN, T_CAP = 2000.0, 2.0e5


def reference_period(period: float | None, kappa: float) -> float | None:
    """The modulation period a record length is counted in.

    ``period`` (a predicted modulation period) when it is finite and positive;
    else the small-amplitude estimate of the linear normal modes,
    ``T ≈ π/(κ/2)``; ``None`` at ``κ = 0`` (no modulation at all).
    """
    if period is not None and math.isfinite(period) and period > 0:
        return float(period)
    kappa = check_finite("kappa", kappa)
    return 2 * math.pi / kappa if kappa > 0 else None


def record_length(
    period: float | None,
    kappa: float,
    *,
    n_periods: float = 10,
    t_min: float = T_MIN,
    t_cap: float = T_CAP,
) -> float:
    """A record length holding ``n_periods`` modulation periods.

    Parameters
    ----------
    period : float or None
        A predicted modulation period; see :func:`reference_period` for what
        is used without one (``t_cap`` at ``κ = 0``).
    kappa : float
        Coupling coefficient.
    n_periods : float
        Periods the record should hold.
    t_min, t_cap : float
        Bounds on the result.

    Returns
    -------
    float
        In ``[t_min, t_cap]``; a whole number unless it is ``t_cap``.
    """
    ref = reference_period(period, kappa)
    if ref is None:
        ref = t_cap
    return float(min(math.ceil(max(n_periods * ref, t_min)), t_cap))
