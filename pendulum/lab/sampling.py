"""The first steps of :func:`pendulum.lab.analyse`: a tracked record checked and evenly sampled.

* :func:`check_record` validates the times, positions and settings, naming the
  parameter and its valid range;
* :func:`check_units` refuses a length or a scale that the data contradict (pixels
  read as metres, a length in centimetres);
* :func:`resample_even` puts the record on an even grid: times within
  :data:`UNIFORM_TOLERANCE` of a frame interval of one are taken as even,
  otherwise cubic splines interpolate (gaps over :data:`MAX_GAP` are refused), and
  records longer than :data:`MAX_SAMPLES` are decimated by block means.
"""

from __future__ import annotations

import math

import numpy as np

from ..params import check_finite, check_positive, plain

__all__ = [
    "as_array",
    "check_record",
    "check_units",
    "resample_even",
    "MIN_SAMPLES",
    "UNIFORM_TOLERANCE",
    "MAX_GAP",
    "LENGTH_TOLERANCE",
    "LENGTH_FLAG",
    "MAX_AMPLITUDE",
    "MAX_SAMPLES",
]

#: Fewest samples :func:`~pendulum.lab.analyse` accepts.
MIN_SAMPLES = 64
#: Sample times within this fraction of a frame interval of an even grid count
#: as evenly sampled (times printed with few digits, e.g. 0.033, 0.067 s).
UNIFORM_TOLERANCE = 0.05
#: Largest gap between samples that resampling may bridge, in units of
#: ``1/ω_y`` (a quarter of a swing is ``π/2``).
MAX_GAP = 0.5 * math.pi
#: The swing frequency seen in the data may differ from ``sqrt(g/l)`` by at most
#: this fraction before :func:`~pendulum.lab.analyse` refuses the length.
LENGTH_TOLERANCE = 0.2
#: The same, for a flag in the result (not a refusal).
LENGTH_FLAG = 0.03
#: Largest swing amplitude, in units of ``l``, that :func:`~pendulum.lab.analyse` accepts.
MAX_AMPLITUDE = 0.5
#: Longest even grid :func:`~pendulum.lab.analyse` resamples onto; longer records are decimated.
MAX_SAMPLES = 40_000


def as_array(name: str, value) -> np.ndarray:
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


def check_record(t, x, y, length, g, scale, rotate, t_release, min_periods):
    t, x, y = as_array("t", t), as_array("x", x), as_array("y", y)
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
            f"{plain(t[k + 1])} <= t[{k}] = {plain(t[k])}. Sort the rows and drop duplicate frames."
        )
    length = check_positive("length", length)
    g = check_positive("g", g)
    scale = check_positive("scale", scale)
    if isinstance(rotate, str):
        if rotate != "auto":
            raise ValueError(f"rotate must be 'auto' or an angle in radians; got {rotate!r}")
    else:
        rotate = check_finite("rotate", rotate)
        if not -2 * math.pi <= rotate <= 2 * math.pi:
            raise ValueError(
                f"rotate is in radians and must satisfy |rotate| <= 2π; got {rotate!r}"
            )
    if t_release is not None:
        t_release = check_finite("t_release", t_release)
        if t_release > t[0]:
            raise ValueError(
                f"t_release (the release time, on the clock of t) must satisfy "
                f"t_release <= t[0] = {plain(t[0])}; got {plain(t_release)}"
            )
    min_periods = check_finite("min_periods", min_periods)
    if min_periods < 1:
        raise ValueError(f"min_periods must satisfy min_periods >= 1; got {min_periods!r}")
    return t, x, y, length, g, scale, rotate, t_release, min_periods


def _swing_frequency(t: np.ndarray, x: np.ndarray, y: np.ndarray) -> float | None:
    """The strongest frequency of the swing (rad/s), from a quick spectrum of the data."""
    n = min(len(t), 1 << 16)
    grid = np.linspace(t[0], t[-1], n)
    found = []
    for v in (x, y):
        u = np.interp(grid, t, v)
        u = (u - u.mean()) * np.hanning(n)
        amp = np.abs(np.fft.rfft(u))
        amp[0] = 0.0
        k = int(np.argmax(amp))
        if amp[k] > 20 * float(np.median(amp)):  # a line, not the noise's largest bin
            found.append((float(amp[k]), 2 * math.pi * k / (grid[-1] - grid[0])))
    strong = [f for a, f in found if a >= 0.1 * max(a for a, _ in found)]
    # the higher of the two main lines is σ_y ≈ ω_y (the rod lowers σ_x); a component
    # without a swing (a planar swing's other axis) only shows its noise, and is ignored
    return max(strong) if strong else None


def check_units(t, x, y, length, g, scale):
    """Refuse a length or a scale that the data contradict; return a flag or None."""
    xs, ys = x * scale, y * scale
    size = max(1.0, float(np.max(np.abs(xs))), float(np.max(np.abs(ys))))
    if max(float(np.ptp(xs)), float(np.ptp(ys))) <= 1e-9 * size:
        return None  # constant: refused below, with its own message
    amplitude = max(float(np.percentile(np.abs(v - np.median(v)), 99.5)) for v in (xs, ys))
    if amplitude > MAX_AMPLITUDE * length:
        raise ValueError(
            f"the bob swings by {amplitude:.4g} m on a {length:g} m pendulum (more than "
            f"{MAX_AMPLITUDE:g} of its length): are x and y in pixels or centimetres? Pass the "
            "metres per unit as --scale on the command line (scale= in Python), and the length "
            "in metres (--length)"
        )
    omega = _swing_frequency(t, x, y)
    if omega is None:
        return None
    expected = math.sqrt(g / length)
    seen_length = g / (omega * omega)
    if abs(omega / expected - 1) > LENGTH_TOLERANCE:
        raise ValueError(
            f"the bob swings every {2 * math.pi / omega:.4g} s, which means a pendulum about "
            f"{seen_length:.3g} m long; the length given is {length:g} m (a swing of "
            f"{2 * math.pi / expected:.4g} s). Is the length in metres? Pass it as --length on "
            "the command line (length= in Python), from the suspension to the bob's centre"
        )
    if abs(omega / expected - 1) > LENGTH_FLAG:
        return (
            f"the swings suggest a length of {seen_length:.3g} m, not {length:g} m: check "
            "--length (κ depends on it only weakly, T in seconds not at all)"
        )
    return None


def _decimate(t, x, y, note):
    """Block means of ``k`` samples, so that at most :data:`MAX_SAMPLES` remain."""
    k = int(math.ceil(len(t) / MAX_SAMPLES))
    if k <= 1:
        return t, x, y, note
    m = (len(t) // k) * k
    dt = float(t[1] - t[0])

    def block(v):
        return v[:m].reshape(-1, k).mean(axis=1)

    grid = t[0] + (k - 1) * dt / 2 + k * dt * np.arange(m // k)
    note = dict(note)
    note["sampling"] += (
        f"; decimated by block means of {k} samples to {m // k} samples at dt = {k * dt:.6g} s"
    )
    return grid, block(x), block(y), note


def resample_even(t: np.ndarray, x: np.ndarray, y: np.ndarray, omega_y: float):
    """Return the record on an even grid (at most :data:`MAX_SAMPLES` samples), and a note."""
    grid, xs, ys, dt, note = _even(t, x, y, omega_y)
    if len(grid) > MAX_SAMPLES:
        grid, xs, ys, note = _decimate(grid, xs, ys, note)
        dt = float(grid[1] - grid[0])
    return grid, xs, ys, dt, note


def _even(t: np.ndarray, x: np.ndarray, y: np.ndarray, omega_y: float):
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
    # The grid is never finer than MAX_SAMPLES over the record (a file of 1e-7 s steps
    # would otherwise ask for gigabytes); the lines need only dt <= 1/ω_y.
    dt = max(dt, (t[-1] - t[0]) / (MAX_SAMPLES - 1))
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
