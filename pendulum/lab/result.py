"""The typed result of :func:`pendulum.lab.analyse`.

A :class:`MeasuredModulation` *is* a :class:`~pendulum.records.Modulation`
(the paper's fields σ_x, σ_y, Δσ, ζ, T compare field by field with every
theory), plus the lab's own results as named, documented fields: κ and its
error budget, T in seconds, the damping, the tilt, the release, the record's
sampling. ``meta`` holds only the spectral line tables of
:func:`pendulum.modulation` (``lines_x``, ``lines_y``, ``h_*``), as for any
measured record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any

from ..records import MODULATION_FIELDS, Modulation

__all__ = ["MeasuredModulation", "UNITS"]

#: Unit of each numeric field, for :meth:`MeasuredModulation.to_json`.
UNITS = {
    "sigma_x": "omega_y", "sigma_x_side": "omega_y", "sigma_y": "omega_y",
    "sigma_y_side": "omega_y", "delta_sigma": "omega_y", "zeta_x": "1", "zeta_y": "1",
    "period": "1/omega_y", "period_s": "s", "kappa": "1", "length": "m", "g": "m/s^2",
    "omega_y": "rad/s", "scale": "m per unit", "rotation": "rad", "release": "l",
    "damping": "omega_y", "damping_per_s": "1/s", "decay_time_s": "s", "quality_factor": "1",
    "duration_s": "s", "dt_s": "s", "duration": "1/omega_y", "dt": "1/omega_y",
    "since_release_s": "s", "n_periods": "1", "noise_m": "m", "offset_m": "m",
    "amplitude_factor_mid": "1", "amplitude_factor_rms": "1", "gamma": "1",
    "max_step_s": "s", "frequencies_hz": "Hz",
}  # fmt: skip


@dataclass(frozen=True, kw_only=True)
class MeasuredModulation(Modulation):
    """A filmed record measured by :func:`pendulum.lab.analyse`.

    The :class:`~pendulum.records.Modulation` fields are dimensionless (units
    of ``ω_y``, periods of ``1/ω_y``). The rest:

    Attributes
    ----------
    kappa, kappa_error : float or None
        κ of the record's model (the rod's κ with a rod, the 2-D κ with
        ``gamma=None``), fitted by direct simulation
        (:func:`pendulum.lab.kappa.fit_kappa`), and its standard error: the
        parts of ``kappa_budget`` in quadrature.
    kappa_budget : dict
        κ's error by part (absolute), keys of :data:`pendulum.lab.kappa.BUDGET_PARTS`.
    kappa_method, kappa_note : str
        How κ was found; why it is missing, if it is.
    kappa_slowflow : float or None
        κ from the slow flow at the record's rms amplitude (the first guess
        of the fit; biased on decaying large-amplitude records).
    period_s : float or None
        The modulation period T in seconds; its error is ``errors["period_s"]``.
    n_periods : float or None
        The record's span in modulation periods.
    errors : dict
        One standard error per quantity (``sigma_x``, ``sigma_y``,
        ``delta_sigma``, ``period``, ``period_s``, ``damping``, ``kappa``,
        ``rotation``...), with ``error_method`` saying how.
    error_method : str
    length, g, omega_y, scale : float
        The pendulum's length (m), gravity (m/s²), ``ω_y = sqrt(g/l)`` (rad/s)
        and the metres per unit of the data.
    rotate : float or str
        What was asked (an angle, radians, or ``"auto"``).
    rotation, rotation_error : float, float or None
        The tilt used (radians, the convention of ``rotate``) and its error.
    rotation_method : str
    offset_m : (float, float)
        The mean position removed (camera axes, m).
    sampling : str
    resampled : bool
    max_gap_s : float or None
        The longest step of an uneven input that was resampled.
    n_input, n_samples : int
        Frames read and samples analysed.
    max_step_s, dt, dt_s, duration, duration_s : float
        Longest input step (s); the analysis step and span in ``1/ω_y`` and s.
    t_release : float or None
        The release time given, on the file's clock (s).
    since_release_s : float
        Release to the first frame (s); 0 when the release time is not given.
    phase_reference : str
    frequencies_hz : dict
        Each σ in Hz.
    damping, damping_error : float
        Dimensionless amplitude decay rate (amplitude ``∝ exp(−damping ω_y t)``).
    damping_per_s, decay_time_s, quality_factor : float
        The same per second, the amplitude's ``1/e`` time (s) and
        ``Q = 1/(2 damping)``.
    amplitude_factor_mid, amplitude_factor_rms : float
        The decay factor at the middle of the record and its rms over the record.
    release, release_error : (float, float)
        Release amplitudes ``(x0, y0)`` in units of ``l`` from the first swings,
        and their errors.
    model : str
        The surface (``"sphere"`` or ``"reduced"``).
    gamma : float or None
        The rod-to-bob mass ratio used (None: no rod).
    gamma_range : (float, float) or None
        The range of γ whose spread enters κ's budget (None when γ was given).
    noise_m : dict
        Tracking noise of x and y estimated from the spectrum (m).
    insignificant : list of str
        Components or side lines dropped as noise.
    method : str
        ``"naff"`` or ``"fft"``.
    flags : tuple of str
        Warnings about the input (units that look wrong, a record too short
        for sub-windows...), each a sentence that says what to do.
    """

    kappa: float | None = None
    kappa_error: float | None = None
    kappa_budget: dict[str, float] = field(default_factory=dict)
    kappa_method: str = ""
    kappa_note: str = ""
    kappa_slowflow: float | None = None
    period_s: float | None = None
    n_periods: float | None = None
    errors: dict[str, float] = field(default_factory=dict)
    error_method: str = ""
    length: float = 1.0
    g: float = 9.81
    omega_y: float = math.sqrt(9.81)
    scale: float = 1.0
    rotate: float | str = "auto"
    rotation: float = 0.0
    rotation_error: float | None = None
    rotation_method: str = ""
    offset_m: tuple[float, float] = (0.0, 0.0)
    sampling: str = ""
    resampled: bool = False
    max_gap_s: float | None = None
    n_input: int = 0
    n_samples: int = 0
    max_step_s: float = 0.0
    dt: float = 0.0
    dt_s: float = 0.0
    duration: float = 0.0
    duration_s: float = 0.0
    t_release: float | None = None
    since_release_s: float = 0.0
    phase_reference: str = "first frame"
    frequencies_hz: dict[str, float | None] = field(default_factory=dict)
    damping: float = 0.0
    damping_error: float = float("nan")
    damping_per_s: float = 0.0
    decay_time_s: float = math.inf
    quality_factor: float = math.inf
    amplitude_factor_mid: float = 1.0
    amplitude_factor_rms: float = 1.0
    release: tuple[float, float] = (0.0, 0.0)
    release_error: tuple[float, float] = (0.0, 0.0)
    model: str = "sphere"
    gamma: float | None = None
    gamma_range: tuple[float, float] | None = None
    noise_m: dict[str, float] = field(default_factory=dict)
    insignificant: list[str] = field(default_factory=list)
    method: str = "naff"
    flags: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        """Every number with its error and unit, as plain JSON-ready data.

        ``{"quantities": {name: {"value": v, "error": e, "unit": u}}, ...}``:
        the paper's fields, κ, T in seconds, the damping, the tilt and the
        release, then the budget, the settings and the flags. Infinite values
        become None.
        """

        def clean(v):
            if isinstance(v, float) and not math.isfinite(v):
                return None
            if isinstance(v, dict):
                return {k: clean(w) for k, w in v.items()}
            if isinstance(v, (list, tuple)):
                return [clean(w) for w in v]
            return v

        err = dict(self.errors)
        err.update(kappa=self.kappa_error, rotation=self.rotation_error,
                   damping=err.get("damping", self.damping_error))  # fmt: skip
        quantities = {}
        for name in (*MODULATION_FIELDS, "period_s", "kappa", "damping", "damping_per_s",
                     "quality_factor", "decay_time_s", "rotation"):  # fmt: skip
            quantities[name] = {
                "value": clean(getattr(self, name)),
                "error": clean(err.get(name)),
                "unit": UNITS.get(name, "1"),
            }
        for i, c in enumerate(("x0", "y0")):
            quantities[f"release_{c}"] = {
                "value": clean(self.release[i]),
                "error": clean(self.release_error[i]),
                "unit": "l",
            }
        settings = {}
        skip = {*MODULATION_FIELDS, *quantities, "meta", "errors", "kappa_error",
                "kappa_budget", "rotation_error", "release", "release_error", "flags"}  # fmt: skip
        for f in fields(self):
            if f.name not in skip:
                settings[f.name] = clean(getattr(self, f.name))
        return {
            "quantities": quantities,
            "kappa_budget": {k: clean(v) for k, v in self.kappa_budget.items()},
            "settings": settings,
            "units": {k: UNITS.get(k, "") for k in settings if k in UNITS},
            "flags": list(self.flags),
        }
