"""Measured data: from a filmed pendulum to the paper's quantities.

For students who build the apparatus (IYPT 2018 Problem 11, "Azimuthal-radial
pendulum"), film it and track the bob, for instance with Tracker. The result
is a table of times in seconds and positions ``x, y`` in metres (or in pixels
with a scale). :func:`analyse` turns it into the same
:class:`~pendulum.records.Modulation` record that :func:`pendulum.modulation`
measures from a simulation and that the theories predict
(:func:`pendulum.multiscale.predict`, :func:`pendulum.slowflow.predict`), so
that a measurement compares with them field by field.

* :func:`load_csv` reads a Tracker-like CSV export.
* :func:`analyse` validates the data, resamples uneven sampling, removes the
  camera's offset, rotates the camera's axes onto the rod's, converts to the
  paper's dimensionless units, estimates the damping and measures the lines.
* :func:`synthetic_measurement` makes realistic fake data from
  :func:`pendulum.simulate` (damping, camera offset and tilt, tracking noise,
  pixel quantisation, dropped frames), for exercises and tests.

Axes
----
As everywhere in the package, ``x`` is azimuthal (across the rod) and ``y``
radial (along the rod); the rod's end is the origin. A camera under or above
the pendulum sees the horizontal plane. If its axes are turned from the rod's,
pass the angle as ``rotate`` (see :func:`analyse`). The sign of an axis (image
``y`` often points down) changes no field of the record.

Damping
-------
A real pendulum decays; :func:`pendulum.simulate` models that as viscous
damping, amplitude ``∝ exp(-damping t)``. :func:`analyse` estimates that rate
(``meta["damping"]``). NAFF on the raw decaying signal still finds the lines:
the record then measures the modulation *at the amplitude it has in the middle
of the record*, about ``exp(-damping t_mid)`` times the release amplitude
(``meta["amplitude_factor_mid"]``). Compare with a theory evaluated at the
release point scaled by that factor (``tests/test_experiment.py`` checks this
against undamped simulations).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from .params import check_finite, check_positive
from .records import Modulation, Trajectory
from .spectral import ModulationWarning, modulation
from .tracker import Track, load_csv

__all__ = [
    "analyse",
    "load_csv",
    "synthetic_measurement",
    "Track",
    "Measurement",
    "MIN_SAMPLES",
    "MIN_SWINGS",
    "UNIFORM_TOLERANCE",
    "MAX_GAP",
    "SIGNIFICANCE",
]

#: Fewest samples :func:`analyse` accepts.
MIN_SAMPLES = 64
#: Fewest swings (periods ``2π/ω_y``) a record must span before any analysis.
MIN_SWINGS = 20
#: Sample times within this fraction of a frame interval of an even grid count
#: as evenly sampled (times printed with few digits, e.g. 0.033, 0.067 s).
UNIFORM_TOLERANCE = 0.05
#: Largest gap between samples that resampling may bridge, in units of
#: ``1/ω_y`` (a quarter of a swing is ``π/2``).
MAX_GAP = 0.5 * math.pi
#: Window of the running power average used for the damping estimate, in swings.
_DAMPING_WINDOW_SWINGS = 4
#: A spectral line counts only if its amplitude exceeds this many times the rms
#: amplitude the record's own noise gives a line (see :func:`_noise_line_amplitude`).
SIGNIFICANCE = 5.0


# ====================================================================== input
def _array(name: str, value) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a 1-D array of real numbers; got {type(value)}") from None
    if a.ndim != 1:
        raise ValueError(
            f"{name} must be one-dimensional (one value per frame); got shape {a.shape}"
        )
    if not np.all(np.isfinite(a)):
        bad = np.flatnonzero(~np.isfinite(a))
        raise ValueError(
            f"{name} must be finite; it has {len(bad)} NaN or inf value(s), the first at index "
            f"{bad[0]}. Remove the frames where tracking failed (load_csv drops empty rows)."
        )
    return a


def _check_inputs(t, x, y, length, g, scale, rotate, t_release, min_periods):
    t, x, y = _array("t", t), _array("x", x), _array("y", y)
    if not len(t) == len(x) == len(y):
        raise ValueError(
            f"t, x and y must have the same length (one value per frame); "
            f"got len(t)={len(t)}, len(x)={len(x)}, len(y)={len(y)}"
        )
    if len(t) < MIN_SAMPLES:
        raise ValueError(f"t, x, y must hold at least {MIN_SAMPLES} samples (frames); got {len(t)}")
    dt = np.diff(t)
    if not np.all(dt > 0):
        k = int(np.flatnonzero(dt <= 0)[0])
        raise ValueError(
            f"t must be strictly increasing (seconds, one value per frame); t[{k + 1}] = "
            f"{t[k + 1]!r} <= t[{k}] = {t[k]!r}. Sort the rows and drop duplicate frames."
        )
    length = check_positive("length", length)
    g = check_positive("g", g)
    scale = check_positive("scale", scale)
    rotate = check_finite("rotate", rotate)
    if not -2 * math.pi <= rotate <= 2 * math.pi:
        raise ValueError(f"rotate is in radians and must satisfy |rotate| <= 2π; got {rotate!r}")
    if t_release is not None:
        t_release = check_finite("t_release", t_release)
        if t_release > t[0]:
            raise ValueError(
                f"t_release (the release time, on the clock of t) must satisfy "
                f"t_release <= t[0] = {t[0]!r}; got {t_release!r}"
            )
    min_periods = check_finite("min_periods", min_periods)
    if min_periods < 1:
        raise ValueError(f"min_periods must satisfy min_periods >= 1; got {min_periods!r}")
    return t, x, y, length, g, scale, rotate, t_release, min_periods


def _uniform(t: np.ndarray, x: np.ndarray, y: np.ndarray, omega_y: float):
    """Return the record on an even grid, and a note on what was done."""
    n = len(t)
    dt_even = (t[-1] - t[0]) / (n - 1)
    deviation = np.max(np.abs(t - (t[0] + dt_even * np.arange(n))))
    if deviation <= UNIFORM_TOLERANCE * dt_even:
        note = {
            "resampled": False,
            "sampling": (
                "even" if deviation <= 1e-9 * dt_even else "even within rounding of the times"
            ),
        }
        return t[0] + dt_even * np.arange(n), x, y, dt_even, note
    from scipy.interpolate import CubicSpline

    steps = np.diff(t)
    dt = float(np.median(steps))
    k = int(np.argmax(steps))
    if steps[k] * omega_y > MAX_GAP:
        raise ValueError(
            f"t has a gap of {steps[k]:.4g} s after t = {t[k]:.6g} s, longer than a quarter "
            f"swing ({MAX_GAP / omega_y:.4g} s): interpolation cannot bridge it. Re-track those "
            "frames, or analyse the parts before and after the gap separately."
        )
    m = int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    grid = t[0] + dt * np.arange(m)
    xs, ys = CubicSpline(t, x)(grid), CubicSpline(t, y)(grid)
    note = {
        "resampled": True,
        "sampling": (
            f"uneven input (steps {steps.min():.4g} to {steps.max():.4g} s) resampled by cubic "
            f"spline interpolation onto an even grid of {m} samples at dt = {dt:.6g} s "
            "(the median step)"
        ),
        "max_gap_s": float(steps.max()),
    }
    return grid, xs, ys, dt, note


def _damping_rate(tau: np.ndarray, x: np.ndarray, y: np.ndarray, swing: float):
    """Exponential decay rate of the amplitude, from the running mean of ``x² + y²``.

    Over a few swings ``<x² + y²>`` is half the squared amplitude ``|A|² + |B|²``,
    which the (undamped) slow flow conserves while energy moves between x and y.
    With damping it decays as ``exp(-2 damping t)``: a straight line in ``log``.
    Returns ``(damping, standard_error)``.
    """
    dt = tau[1] - tau[0]
    w = max(2, int(round(_DAMPING_WINDOW_SWINGS * swing / dt)))
    nwin = len(tau) // w
    if nwin < 3:
        return float("nan"), float("nan")
    p = (x[: nwin * w] ** 2 + y[: nwin * w] ** 2).reshape(nwin, w).mean(axis=1)
    tc = tau[: nwin * w].reshape(nwin, w).mean(axis=1)
    if np.any(p <= 0):
        return float("nan"), float("nan")
    A = np.column_stack([np.ones_like(tc), tc])
    coef, *_ = np.linalg.lstsq(A, np.log(p), rcond=None)
    resid = np.log(p) - A @ coef
    dof = max(1, nwin - 2)
    cov = np.linalg.inv(A.T @ A) * float(resid @ resid) / dof
    return float(-coef[1] / 2), float(math.sqrt(cov[1, 1]) / 2)


def _noise_line_amplitude(sig: np.ndarray, dt: float) -> float:
    """RMS amplitude that the record's (white) noise gives a spectral line.

    For white noise of standard deviation ``s`` over ``N`` samples, a line's
    amplitude in the Hann-windowed spectrum (normalised so that ``A cos(ωt)``
    peaks at ``A``) has rms ``s sqrt(6/N)``, and the spectrum's median is
    ``sqrt(ln 2)`` times that (a Rayleigh distribution). The median is taken
    away from the pendulum's lines: ``ω > 0.3``, ``|ω − 1| > 0.5`` and
    ``|ω − 3| > 0.3`` (units of ``ω_y``). Returns 0 if that band is too narrow.
    """
    n = len(sig)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    amp = np.abs(np.fft.rfft((sig - sig.mean()) * w)) * 2 / w.sum()
    omega = 2 * np.pi * np.fft.rfftfreq(n, d=dt)
    band = (omega > 0.3) & (np.abs(omega - 1) > 0.5) & (np.abs(omega - 3) > 0.3)
    if band.sum() < 16:
        return 0.0
    return float(np.median(amp[band]) / math.sqrt(math.log(2)))


def _rephase(mod: Modulation, shift: float) -> tuple[float | None, float | None]:
    """ζ signs with the line phases referred to ``shift`` before the first sample."""
    out = []
    for comp in ("x", "y"):
        lines = mod.meta.get(f"lines_{comp}")
        zeta, side = getattr(mod, f"zeta_{comp}"), getattr(mod, f"sigma_{comp}_side")
        if lines is None or zeta is None or side is None:
            out.append(zeta)
            continue
        ks = int(np.argmin(np.abs(lines.frequency - side)))
        dphi = (lines.phase[ks] - lines.phase[0]) - (
            lines.frequency[ks] - lines.frequency[0]
        ) * shift
        out.append(math.copysign(abs(zeta), 1.0 if math.cos(dphi) >= 0 else -1.0))
    return out[0], out[1]


def _lines(tau, x, y, n_lines, method, dt) -> Modulation:
    """:func:`pendulum.modulation` of a dimensionless record, without decimation."""
    zero = np.zeros_like(tau)
    record = Trajectory(
        t=tau, x=x, y=y, vx=zero, vy=zero, X=None, vX=None, model="measured", kappa=0.0,
        gamma=0.0, x0=float(x[0]), y0=float(y[0]), vx0=0.0, vy0=0.0, backend="experiment",
        tol=0.0,
    )  # fmt: skip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModulationWarning)  # analyse checks min_periods
        return modulation(record, n_lines=n_lines, method=method, analysis_dt=dt)


# =================================================================== analyse
def analyse(
    t,
    x,
    y,
    length: float,
    g: float = 9.81,
    *,
    scale: float = 1.0,
    rotate: float = 0.0,
    t_release: float | None = None,
    n_lines: int = 6,
    method: str = "naff",
    min_periods: float = 2.0,
) -> Modulation:
    """Measure the modulation of a tracked pendulum, in the paper's units.

    Parameters
    ----------
    t : array_like
        Frame times in seconds, strictly increasing, 1-D. Uneven sampling
        (a phone's variable frame rate, dropped frames) is resampled; see
        *Notes*.
    x, y : array_like
        The bob's position in the camera's axes, same length as ``t``, in
        metres, or in any unit with ``scale`` metres per unit (pixels with a
        calibration). Camera ``x`` should run across the rod (azimuthal) and
        ``y`` along it (radial), up to ``rotate``. The origin may be anywhere:
        the mean position is removed.
    length : float
        The pendulum's length ``l`` in metres (suspension to the bob's centre),
        ``> 0``. Sets the units: time in ``1/ω_y`` with ``ω_y = sqrt(g/l)``
        and lengths in ``l``.
    g : float
        Gravitational acceleration in m/s², ``> 0``.
    scale : float
        Metres per unit of ``x`` and ``y`` (e.g. metres per pixel), ``> 0``.
    rotate : float
        Angle in radians, ``|rotate| <= 2π``, by which the data are turned
        counter-clockwise (in the camera's ``x, y`` plane) onto the rod's
        axes: ``x' = x cos(rotate) − y sin(rotate)``,
        ``y' = x sin(rotate) + y cos(rotate)``. If the camera's axes are turned
        by ``θ`` counter-clockwise from the rod's, pass ``rotate=θ``.
    t_release : float, optional
        Time of release from rest on the clock of ``t`` (``<= t[0]``). The
        sign of ζ refers to the relative phase of the lines at this time,
        which makes it comparable with the paper's formula. Default: the
        first frame (then only ``|ζ|`` is comparable unless filming began at
        release).
    n_lines : int
        Spectral lines extracted per component (``>= 2``).
    method : {"naff", "fft"}
        See :func:`pendulum.peaks`.
    min_periods : float
        The record must span at least this many modulation periods ``T``
        (``>= 1``); a shorter one raises ``ValueError``.

    Returns
    -------
    Modulation
        ``source="experiment"``, fields dimensionless exactly as in
        :func:`pendulum.modulation`. ``meta`` holds, among others:
        ``omega_y`` (rad/s), ``period_s``, ``frequencies_hz`` (each σ in Hz),
        ``offset_m`` (the mean position removed, camera axes), ``sampling``
        and ``resampled``, ``dt`` and ``dt_s``, ``duration`` and
        ``duration_s``, ``n_periods`` (record length over ``T``),
        ``damping`` (dimensionless, as in :func:`pendulum.simulate`) with
        ``damping_error``, ``damping_per_s``, ``decay_time_s`` (amplitude
        ``1/e`` time), ``quality_factor`` (``1/(2 damping)``),
        ``amplitude_factor_mid`` (see the module's *Damping*), ``noise_m``
        (the tracking noise of x and y estimated from the spectrum, m),
        ``insignificant`` (components or side lines dropped as noise), and
        the line tables ``lines_x``, ``lines_y``.

    Raises
    ------
    ValueError
        For invalid input, naming the parameter and its valid range; for a
        record too short or too coarsely sampled, saying what to film.

    Notes
    -----
    Steps: (1) validation; (2) even sampling: times within
    :data:`UNIFORM_TOLERANCE` of a frame interval of an even grid are taken
    as even (printed times are rounded); otherwise both coordinates are
    interpolated by cubic splines onto an even grid at the median step, and
    ``meta["sampling"]`` says so; gaps over a quarter swing are refused;
    (3) ``x, y`` times ``scale``, minus their means, rotated by ``rotate``;
    (4) dimensionless: ``t ω_y``, ``x/l``, ``y/l``; (5) the damping rate from
    the running mean of ``x² + y²`` over :data:`_DAMPING_WINDOW_SWINGS`
    swings; (6) the lines and fields by :func:`pendulum.modulation` at the
    record's own sampling (no decimation, which would fold noise in);
    (7) significance: the noise level of each component is read off its
    spectrum away from the pendulum's lines; a component whose main line is
    not :data:`SIGNIFICANCE` times above it is not swinging (a planar swing
    seen with tracking noise) and is analysed as zero, as
    :func:`pendulum.modulation` does for motion along an axis; a side line
    below it gives ``None`` for that side line and its ζ.

    Tracking noise adds its variance to ``x² + y²``; at a millimetre on a
    metre-long pendulum swinging by centimetres the bias of the damping
    estimate is negligible.

    Examples
    --------
    >>> from pendulum.experiment import analyse, synthetic_measurement
    >>> m = synthetic_measurement(0.05, 0.05, 0.1, length=1.0, duration_s=300, seed=1)
    >>> mod = analyse(m.t, m.x, m.y, length=1.0)
    >>> round(mod.meta["period_s"])
    43
    """
    t, x, y, length, g, scale, rotate, t_release, min_periods = _check_inputs(
        t, x, y, length, g, scale, rotate, t_release, min_periods
    )
    if method not in ("naff", "fft"):
        raise ValueError(f"method must be 'naff' or 'fft'; got {method!r}")
    if isinstance(n_lines, bool) or not isinstance(n_lines, (int, np.integer)) or n_lines < 2:
        raise ValueError(f"n_lines must be an integer >= 2; got {n_lines!r}")
    n_lines = int(n_lines)
    omega_y = math.sqrt(g / length)
    swing_s = 2 * math.pi / omega_y

    duration_s = float(t[-1] - t[0])
    if duration_s < MIN_SWINGS * swing_s:
        raise ValueError(
            f"t spans {duration_s:.4g} s, fewer than {MIN_SWINGS} swings of a "
            f"{length:g} m pendulum ({MIN_SWINGS * swing_s:.4g} s); a modulation analysis needs "
            "several modulation periods: film for minutes, not seconds"
        )
    max_step = float(np.max(np.diff(t)))
    if np.median(np.diff(t)) * omega_y > 1.0:
        raise ValueError(
            f"the frame interval ({np.median(np.diff(t)):.4g} s) is too long for a "
            f"{length:g} m pendulum: it must satisfy dt <= 1/ω_y = {1 / omega_y:.4g} s "
            f"(film at {omega_y:.3g} frames per second or more)"
        )

    grid, xs, ys, dt_s, note = _uniform(t, x, y, omega_y)
    xs, ys = xs * scale, ys * scale
    offset = (float(np.mean(xs)), float(np.mean(ys)))
    xs, ys = xs - offset[0], ys - offset[1]
    c, s = math.cos(rotate), math.sin(rotate)
    xs, ys = c * xs - s * ys, s * xs + c * ys
    if max(np.max(np.abs(xs)), np.max(np.abs(ys))) == 0:
        raise ValueError("x and y are constant: the bob never moves, nothing to analyse")

    tau = (grid - grid[0]) * omega_y
    xd, yd = xs / length, ys / length
    dt = float(tau[1] - tau[0])
    floor = {"x": _noise_line_amplitude(xd, dt), "y": _noise_line_amplitude(yd, dt)}
    num = _lines(tau, xd, yd, n_lines, method, dt)
    # A component whose main line does not stand out of its noise is not swinging
    # (a planar swing seen with tracking noise): analyse it as identically zero.
    quiet = [
        c
        for c in ("x", "y")
        if num.meta[f"lines_{c}"] is not None
        and num.meta[f"lines_{c}"].amplitude[0] < SIGNIFICANCE * floor[c]
    ]
    if len(quiet) == 2:
        raise ValueError(
            "neither x nor y shows a swing above the tracking noise: nothing to analyse "
            "(check the track, the scale and the units of x and y)"
        )
    if quiet:
        zero = np.zeros_like(tau)
        num = _lines(tau, zero if "x" in quiet else xd, zero if "y" in quiet else yd,
                     n_lines, method, dt)  # fmt: skip
    values = num.as_dict()
    dropped_lines = list(quiet)
    for c in ("x", "y"):  # side lines lost in the noise: no modulation depth
        side = num.meta.get(f"h_{c}_side")
        if side is not None and side < SIGNIFICANCE * floor[c]:
            values[f"sigma_{c}_side"] = values[f"zeta_{c}"] = None
            dropped_lines.append(f"sigma_{c}_side")

    duration = float(tau[-1])
    if num.period is not None and duration < min_periods * num.period:
        raise ValueError(
            f"the record spans {duration_s:.4g} s, {duration / num.period:.2g} modulation "
            f"periods (T ≈ {num.period / omega_y:.4g} s); at least min_periods = "
            f"{min_periods:g} are needed (about 6 for per-mille frequencies): film for at "
            f"least {min_periods * num.period / omega_y:.4g} s"
        )

    sigma_main = [v for v in (num.sigma_x, num.sigma_y) if v is not None]
    damping, damping_err = _damping_rate(tau, xd, yd, 2 * math.pi / float(np.mean(sigma_main)))
    shift = 0.0 if t_release is None else (t[0] - t_release) * omega_y
    if shift:
        zx, zy = _rephase(num, shift)
        values["zeta_x"] = None if values["zeta_x"] is None else zx
        values["zeta_y"] = None if values["zeta_y"] is None else zy
    t_mid = shift + duration / 2
    meta: dict[str, Any] = {
        "length": length,
        "g": g,
        "omega_y": omega_y,
        "scale": scale,
        "rotate": rotate,
        "offset_m": offset,
        **note,
        "n_input": len(t),
        "n_samples": len(tau),
        "max_step_s": max_step,
        "dt": dt,
        "dt_s": float(dt_s),
        "duration": duration,
        "duration_s": duration / omega_y,
        "t_release": t_release,
        "phase_reference": "release" if t_release is not None else "first frame",
        "n_periods": None if num.period is None else duration / num.period,
        "period_s": None if num.period is None else num.period / omega_y,
        "frequencies_hz": {
            k: (None if values[k] is None else values[k] * omega_y / (2 * math.pi))
            for k in ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side", "delta_sigma")
        },
        "damping": damping,
        "damping_error": damping_err,
        "damping_per_s": damping * omega_y,
        "decay_time_s": (1 / (damping * omega_y)) if damping > 0 else math.inf,
        "quality_factor": (1 / (2 * damping)) if damping > 0 else math.inf,
        "amplitude_factor_mid": math.exp(-damping * t_mid) if math.isfinite(damping) else 1.0,
        "noise_m": {c: floor[c] * math.sqrt(len(tau) / 6) * length for c in ("x", "y")},
        "insignificant": dropped_lines,
        "method": method,
    }
    for k in ("lines_x", "lines_y", "h_x", "h_y", "h_x_side", "h_y_side"):
        if k in num.meta:
            meta[k] = num.meta[k]
    return Modulation(**values, source="experiment", meta=meta)


# ===================================================== synthetic measurements
@dataclass(frozen=True, eq=False)
class Measurement:
    """Fake tracking data, as a camera and Tracker would give them.

    Attributes
    ----------
    t : ndarray
        Frame times in seconds; the clock starts at 0 at the first frame.
    x, y : ndarray
        Tracked position in metres, in the camera's axes.
    length, g : float
        The pendulum's length (m) and gravity (m/s²).
    fps : float
        Nominal frame rate.
    t_release : float
        Release time on the clock of ``t`` (``-start_s``).
    truth : Trajectory
        The dimensionless simulation sampled at the frames that were kept.
    settings : dict
        Every argument of :func:`synthetic_measurement`.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    length: float
    g: float
    fps: float
    t_release: float
    truth: Trajectory
    settings: dict[str, Any] = field(default_factory=dict)

    def to_csv(self, path, name: str = "mass A") -> None:
        """Write a Tracker-like export: a name line, ``t,x,y``, then one row per frame."""
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(f"{name}\nt,x,y\n")
            for row in zip(self.t, self.x, self.y, strict=True):
                fh.write("{:.6f},{:.6g},{:.6g}\n".format(*row))


def synthetic_measurement(
    kappa: float,
    x0: float,
    y0: float,
    length: float,
    duration_s: float,
    fps: float = 30.0,
    noise: float = 5e-4,
    damping: float = 0.0,
    seed: int | None = None,
    *,
    g: float = 9.81,
    pixel: float = 5e-4,
    offset: tuple[float, float] = (0.0, 0.0),
    rotate: float = 0.0,
    start_s: float = 0.0,
    dropped: float = 0.0,
    model: str = "reduced",
    gamma: float = 0.1,
) -> Measurement:
    """Realistic fake tracking data from :func:`pendulum.simulate`.

    The pendulum is released from rest at ``(x0, y0)`` (units of ``l``); the
    camera films from ``start_s`` after release for ``duration_s`` at ``fps``.
    Then the camera's view is applied: positions in metres, turned by
    ``-rotate`` (so that ``analyse(..., rotate=rotate)`` turns them back),
    shifted by ``offset``, plus Gaussian tracking noise, rounded to the pixel
    grid; a fraction ``dropped`` of the frames is removed at random (uneven
    sampling).

    Parameters
    ----------
    kappa : float
        Coupling coefficient, ``0 <= kappa < 1``.
    x0, y0 : float
        Release point in units of ``l``.
    length : float
        Pendulum length in m, ``> 0``.
    duration_s : float
        Length of the film in s, ``> 0``.
    fps : float
        Frame rate, ``> 0``.
    noise : float
        Standard deviation of the tracking error in m, ``>= 0``.
    damping : float
        Dimensionless viscous damping as in :func:`pendulum.simulate`
        (``0 <= damping < 0.1``); the amplitude decays as
        ``exp(-damping ω_y t)`` in seconds. A heavy bob on a thin string has
        a quality factor ``Q = 1/(2 damping)`` of order 1000.
    seed : int, optional
        Seed of the random generator (noise and dropped frames).
    g : float
        Gravity in m/s², ``> 0``.
    pixel : float
        Size of one pixel in m (positions are rounded to it), ``>= 0``; 0
        turns the quantisation off.
    offset : (float, float)
        Position of the equilibrium in the camera's axes, m.
    rotate : float
        Angle (radians) of the camera's axes from the rod's; see :func:`analyse`.
    start_s : float
        Time from release to the first frame in s, ``>= 0``.
    dropped : float
        Fraction of frames dropped at random, ``0 <= dropped < 0.5``; the
        first and last frames are kept.
    model, gamma
        As in :func:`pendulum.simulate`.

    Returns
    -------
    Measurement
    """
    from .simulation import simulate

    length = check_positive("length", length)
    duration_s = check_positive("duration_s", duration_s)
    fps = check_positive("fps", fps)
    g = check_positive("g", g)
    noise = check_finite("noise", noise)
    if noise < 0:
        raise ValueError(f"noise (tracking error in m) must satisfy noise >= 0; got {noise!r}")
    pixel = check_finite("pixel", pixel)
    if pixel < 0:
        raise ValueError(f"pixel (pixel size in m) must satisfy pixel >= 0; got {pixel!r}")
    start_s = check_finite("start_s", start_s)
    if start_s < 0:
        raise ValueError(f"start_s must satisfy start_s >= 0; got {start_s!r}")
    dropped = check_finite("dropped", dropped)
    if not 0 <= dropped < 0.5:
        raise ValueError(f"dropped must satisfy 0 <= dropped < 0.5; got {dropped!r}")
    rotate = check_finite("rotate", rotate)
    try:
        ox, oy = (check_finite("offset", v) for v in offset)
    except TypeError:
        raise ValueError(f"offset must be a pair of numbers (metres); got {offset!r}") from None

    omega_y = math.sqrt(g / length)
    k0 = int(math.ceil(start_s * fps - 1e-9))
    n = int(math.floor(duration_s * fps + 1e-9)) + 1
    k_last = k0 + n - 1
    if k_last < 1:
        raise ValueError(f"duration_s * fps must be >= 1 frame; got {duration_s * fps!r}")
    full = simulate(
        kappa, x0, y0, t_max=k_last / fps * omega_y, n=k_last + 1, model=model, gamma=gamma,
        damping=damping,
    )  # fmt: skip
    rng = np.random.default_rng(seed)
    keep = np.arange(k0, k_last + 1)
    if dropped > 0 and len(keep) > 2:
        inner = keep[1:-1]
        mask = rng.random(len(inner)) >= dropped
        keep = np.concatenate([keep[:1], inner[mask], keep[-1:]])
    kw = {f.name: getattr(full, f.name) for f in fields(full)}
    for k in ("t", "x", "y", "vx", "vy", "X", "vX"):
        if kw[k] is not None:
            kw[k] = kw[k][keep]
    truth = Trajectory(**kw)
    c, s = math.cos(rotate), math.sin(rotate)
    xm, ym = truth.x * length, truth.y * length
    xc, yc = c * xm + s * ym, -s * xm + c * ym  # turned by -rotate
    xc, yc = xc + ox, yc + oy
    if noise > 0:
        xc = xc + rng.normal(0.0, noise, len(xc))
        yc = yc + rng.normal(0.0, noise, len(yc))
    if pixel > 0:
        xc, yc = np.round(xc / pixel) * pixel, np.round(yc / pixel) * pixel
    t = (keep - k0) / fps
    settings = dict(
        kappa=kappa, x0=x0, y0=y0, length=length, duration_s=duration_s, fps=fps,
        noise=noise, damping=damping, seed=seed, g=g, pixel=pixel, offset=(ox, oy),
        rotate=rotate, start_s=start_s, dropped=dropped, model=model, gamma=gamma,
    )  # fmt: skip
    return Measurement(
        t=t, x=xc, y=yc, length=length, g=g, fps=fps, t_release=-k0 / fps, truth=truth,
        settings=settings,
    )  # fmt: skip
