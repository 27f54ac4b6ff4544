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
(``damping``). NAFF on the raw decaying signal still finds the lines:
the record then measures the modulation *at the amplitude it has in the middle
of the record*, about ``exp(-damping t_mid)`` times the release amplitude
(``amplitude_factor_mid``). Compare with a theory evaluated at the
release point scaled by that factor (``tests/test_experiment.py`` checks this
against undamped simulations). κ does not rely on that approximation: it is
fitted by simulating the decaying record itself (:mod:`pendulum.lab_kappa`).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from .lab_kappa import GAMMA_RANGE
from .lab_result import MeasuredModulation
from .params import check_finite, check_positive, plain
from .records import Modulation, Trajectory
from .simulation import DEFAULT_GAMMA
from .spectral import ModulationWarning, modulation
from .tracker import Track, load_csv

__all__ = [
    "analyse",
    "infer_kappa",
    "estimate_rotation",
    "record",
    "amplitude_envelope",
    "release_amplitudes",
    "kappa_from_detuning",
    "kappa_2d_from_kappa",
    "KAPPA_MODELS",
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


#: The swing frequency seen in the data may differ from ``sqrt(g/l)`` by at most
#: this fraction before :func:`analyse` refuses the length.
LENGTH_TOLERANCE = 0.2
#: The same, for a flag in the result (not a refusal).
LENGTH_FLAG = 0.03
#: Largest swing amplitude, in units of ``l``, that :func:`analyse` accepts.
MAX_AMPLITUDE = 0.5
#: Longest even grid :func:`analyse` resamples onto; longer records are decimated.
MAX_SAMPLES = 40_000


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


def _check_units(t, x, y, length, g, scale):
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


def _uniform(t: np.ndarray, x: np.ndarray, y: np.ndarray, omega_y: float):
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


# ================================================================ the lab
#: Slow flows :func:`infer_kappa` can correct the frequencies with: the model's
#: name and the theory registry's name of its resonant slow flow.
KAPPA_MODELS = {"sphere": "slowflow-sphere", "reduced": "slowflow"}
#: Largest κ :func:`infer_kappa` searches.
KAPPA_MAX = 0.5
#: Length of the start of the record that :func:`release_amplitudes` fits, in swings.
RELEASE_SWINGS = 3


def _turn(x: np.ndarray, y: np.ndarray, angle: float) -> tuple[np.ndarray, np.ndarray]:
    """Turn ``(x, y)`` counter-clockwise by ``angle`` (the convention of ``rotate``)."""
    c, s = math.cos(angle), math.sin(angle)
    return c * x - s * y, s * x + c * y


def _measure(tau, xd, yd, n_lines, method):
    """Lines and fields of a dimensionless record in the rod's axes, noise-checked."""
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
    return num, values, dropped_lines, floor


def _two_main_lines(tau, x, y, n_lines, method):
    """The two strongest distinct lines of the pair ``x, y``: ``(low, high)`` or None."""
    num = _lines(tau, x, y, n_lines, method, float(tau[1] - tau[0]))
    cand = []
    for c in ("x", "y"):
        lines = num.meta.get(f"lines_{c}")
        if lines is not None:
            cand += list(zip(lines.frequency.tolist(), lines.amplitude.tolist(), strict=True))
    cand.sort(key=lambda fa: -fa[1])
    if not cand:
        return None
    resolution = 2 * math.pi / float(tau[-1])
    f1, a1 = cand[0]
    noise = max(
        _noise_line_amplitude(x, tau[1] - tau[0]), _noise_line_amplitude(y, tau[1] - tau[0])
    )
    for f2, a2 in cand[1:]:
        if abs(f2 - f1) > 0.3 * resolution and abs(f2 - f1) < 0.2:
            if a2 < SIGNIFICANCE * noise:
                return None
            return tuple(sorted((f1, f2)))
    return None


def estimate_rotation(
    tau, x, y, *, damping: float = 0.0, n_lines: int = 6, method="naff", lines=None
):
    """The camera's tilt from the data: the angle that turns them onto the rod's axes.

    In the rod's axes the x spectrum holds the lines ``σ_x + 2kΔσ`` and the y
    spectrum the lines ``σ_y + 2kΔσ`` (the resonant slow flow's structure;
    the two sets never meet). So the σ_x line swings along the rod's x axis
    only and the σ_y line along y only, whatever the modulation. A least-squares
    fit of both camera components with the lines ``σ_x + 2kΔσ`` and
    ``σ_y + 2kΔσ``, ``|k| <= 3`` (decaying as ``exp(-damping t)``) gives each
    line's 2×2 matrix of cosine and sine coefficients; its leading singular
    vector is the direction the line swings in. The two directions (the σ_y
    line's turned back by 90°) are averaged as doubled angles, weighted by the
    lines' amplitudes.

    Parameters
    ----------
    tau : ndarray
        Evenly spaced dimensionless times (units of ``1/ω_y``).
    x, y : ndarray
        Positions in the camera's axes (any unit), mean removed.
    damping : float
        Dimensionless amplitude decay rate (keyword-only, like the rest).
    n_lines, method
        As in :func:`analyse`.
    lines : (float, float), optional
        The frequencies of the two main lines, if known (then no spectrum is
        taken).

    Returns
    -------
    (float, str)
        The angle in radians, in ``(−π/2, π/2]``, with the convention of
        ``rotate`` in :func:`analyse` (data turned counter-clockwise by it lie
        in the rod's axes; the lower-frequency line is x), and how it was
        found. With fewer than two significant lines, ``0.0`` and a note.
    """
    if lines is None:
        pair = _two_main_lines(tau, x, y, min(n_lines, 4), method)
        if pair is None:
            return 0.0, "none: a single spectral line (a swing along one axis); rotation 0 used"
        # In the camera's axes each component holds both close main lines, which
        # biases their frequencies; measured again in the nearly turned axes they
        # are clean, and the second fit is exact to the record's accuracy.
        first, _ = estimate_rotation(tau, x, y, damping=damping, lines=pair)
        again = _lines(tau, *_turn(x, y, first), 2, method, float(tau[1] - tau[0]))
        if again.sigma_x is not None and again.sigma_y is not None:
            pair = (again.sigma_x, again.sigma_y)
    lo, hi = sorted(lines if lines is not None else pair)
    d = hi - lo
    # The x lines sigma_x + 2k dsigma and the y lines sigma_y + 2k dsigma, |k| <= 3:
    # fitting their neighbours keeps them from leaking into the two main lines.
    freqs = [lo + 2 * k * d for k in range(-3, 4)] + [hi + 2 * k * d for k in range(-3, 4)]
    env = np.exp(-damping * tau)
    cols = [np.ones_like(tau)]
    for f in freqs:
        cols += [env * np.cos(f * tau), env * np.sin(f * tau)]
    A = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(A, np.column_stack([x, y]), rcond=None)
    angles, weights = [], []
    for k, turn in ((3, 0.0), (10, math.pi / 2)):  # sigma_x line along x; sigma_y along y
        M = coef[1 + 2 * k : 3 + 2 * k, :].T  # rows: camera x, y; columns: cos, sin
        u, sv, _ = np.linalg.svd(M)
        angles.append(math.atan2(u[1, 0], u[0, 0]) - turn)
        weights.append(sv[0])
    c = sum(w * math.cos(2 * a) for a, w in zip(angles, weights, strict=True))
    s = sum(w * math.sin(2 * a) for a, w in zip(angles, weights, strict=True))
    theta = 0.5 * math.atan2(s, c)  # the rod's x axis, seen in the camera's axes
    rotation = -theta
    if rotation <= -math.pi / 2:
        rotation += math.pi
    return float(rotation), "auto: directions of the sigma_x and sigma_y lines"


def release_amplitudes(tau, x, y, num: Modulation, *, damping=0.0, shift=0.0,
                       swings=RELEASE_SWINGS):  # fmt: skip
    """Release amplitudes ``(x0, y0)``, from the first swings of the record.

    Fits ``exp(-damping t) (a cos σt + b sin σt) + c`` to each component over its
    first ``swings`` (default :data:`RELEASE_SWINGS`) swings (σ = its main line) and takes the
    amplitude ``sqrt(a² + b²)``, undoing the decay since release (``shift``,
    in ``1/ω_y``, when the release time is known). Over a few swings the slow
    flow hardly moves the amplitudes (released from rest they start at a
    turning point of the exchange), so this is the release point if filming
    began soon after release. Returns magnitudes in units of ``l`` (0 for a
    component with no line).
    """
    out = []
    span = swings * 2 * math.pi
    m = tau <= tau[0] + span
    tt = tau[m] - tau[0]
    env = np.exp(-damping * tt)
    for c, sig in (("x", x), ("y", y)):
        f = getattr(num, f"sigma_{c}")
        if f is None:
            out.append(0.0)
            continue
        A = np.column_stack([np.ones_like(tt), env * np.cos(f * tt), env * np.sin(f * tt)])
        coef, *_ = np.linalg.lstsq(A, sig[m], rcond=None)
        out.append(float(math.hypot(coef[1], coef[2]) * math.exp(damping * (shift + tau[0]))))
    return tuple(out)


def release_errors(tau, x, y, num: Modulation, release, *, damping=0.0, shift=0.0,
                   rotation_error=None, noise=(0.0, 0.0)):  # fmt: skip
    """Standard errors of :func:`release_amplitudes` ``(x0, y0)``, units of ``l``.

    Three parts in quadrature: the fit's bias from the exchange of energy
    during the fitted swings (it grows as the square of the fitted span, so a
    third of the difference between fits over :data:`RELEASE_SWINGS` and
    twice that estimates it); the tracking noise (``noise`` in units of ``l``,
    ``s sqrt(2/N)`` over the ``N`` fitted samples); and the tilt's error,
    which moves ``y0 δθ`` into x and ``x0 δθ`` into y.
    """
    dt = float(tau[1] - tau[0])
    n_fit = max(3.0, RELEASE_SWINGS * 2 * math.pi / dt)
    longer = release_amplitudes(tau, x, y, num, damping=damping, shift=shift,
                                swings=2 * RELEASE_SWINGS)  # fmt: skip
    out = []
    other = (release[1], release[0])
    for i in (0, 1):
        bias = abs(longer[i] - release[i]) / 3
        stat = float(noise[i]) * math.sqrt(2 / n_fit)
        tilt = 0.0 if rotation_error is None else abs(other[i]) * float(rotation_error)
        out.append(math.sqrt(bias * bias + stat * stat + tilt * tilt))
    return tuple(out)


def _rms_decay(damping: float, t0: float, t1: float) -> float:
    """``sqrt(mean(exp(-2 damping t)))`` over ``[t0, t1]``: the amplitude a record measures.

    The amplitude-dependent frequency shifts go as the amplitude squared, so a
    decaying record measures them at the rms amplitude over its span.
    """
    if damping == 0 or t1 <= t0:
        return math.exp(-damping * t0)
    k = 2 * damping
    return math.sqrt((math.exp(-k * t0) - math.exp(-k * t1)) / (k * (t1 - t0)))


def _slow_flow(model: str):
    """The predict function of a model's resonant slow flow, from the theory registry."""
    from . import theory

    return theory.get(KAPPA_MODELS[model]).predict


def kappa_from_detuning(kappa_2d: float, gamma: float | None) -> float:
    """κ of the 3-D rod with the linear detuning of a 2-D model's ``kappa_2d``.

    The 2-D models have ``ω_x² = 1 − κ``. The rod (models ``rod`` and ``exact``,
    rod-to-bob mass ratio γ) has ``γκω⁴ − (1 + κ + γκ)ω² + 1 = 0``, so the same
    ``ω_x`` means ``κ = (1 − ω²) / (ω² (1 + γ (1 − ω²)))``. ``gamma=None``
    returns ``kappa_2d``.
    """
    if gamma is None:
        return float(kappa_2d)
    w2 = 1 - kappa_2d
    return float(kappa_2d / (w2 * (1 + gamma * kappa_2d)))


def kappa_2d_from_kappa(kappa: float, gamma: float | None) -> float:
    """Inverse of :func:`kappa_from_detuning`: the 2-D κ with the rod's ``ω_x``."""
    if gamma is None or kappa == 0:
        return float(kappa)
    a, b = gamma * kappa, -(1 + kappa + gamma * kappa)
    w2 = 2 / (-b + math.sqrt(b * b - 4 * a)) if a > 0 else -1 / b
    return float(1 - w2)


def infer_kappa(delta_sigma, sigma_y, x0, y0, *, model="sphere", gamma=DEFAULT_GAMMA) -> float:
    """κ from measured frequencies, corrected by a resonant slow flow.

    Finds the 2-D κ for which the slow flow of ``model``, released at
    ``(x0, y0)``, has the measured ratio ``Δσ/σ_y`` (a ratio of measured
    frequencies, so an error in the length or in ``g`` cancels), then turns
    it into the rod's κ with :func:`kappa_from_detuning`. The slow flow holds
    the amplitude-dependent shifts of both lines, which a first-order formula
    such as the paper's Eq. (40) gets wrong at the amplitudes of a real
    experiment.

    Parameters
    ----------
    delta_sigma, sigma_y : float
        Measured ``σ_y − σ_x`` and ``σ_y`` (any common unit), ``Δσ > 0``.
    x0, y0 : float
        Release amplitudes in units of ``l`` (at the amplitude the record
        measures: the release times the rms decay factor), both ``> 0``.
    model : {"sphere", "reduced"}
        Whose slow flow (keyword-only).
    gamma : float or None
        See :func:`kappa_from_detuning`.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If no κ in ``[0, KAPPA_MAX]`` gives the measured ratio.
    """
    from scipy.optimize import brentq

    if model not in KAPPA_MODELS:
        raise ValueError(
            f"model must be one of {', '.join(map(repr, KAPPA_MODELS))}; got {model!r}"
        )
    delta_sigma, sigma_y = (
        check_finite("delta_sigma", delta_sigma),
        check_positive("sigma_y", sigma_y),
    )
    x0, y0 = check_positive("x0", abs(x0)), check_positive("y0", abs(y0))
    target = abs(delta_sigma) / sigma_y
    predict = _slow_flow(model)

    def gap(k2):
        m = predict(k2, x0, y0)
        return abs(m.delta_sigma) / m.sigma_y - target

    start = min(2 * target, 0.4 * KAPPA_MAX)  # kappa ≈ 2 Δσ at small amplitude
    k2 = _secant(gap, start, 1.05 * start, target)
    if k2 is None:
        lo, hi = 1e-7, KAPPA_MAX
        if gap(lo) > 0 or gap(hi) < 0:
            raise ValueError(
                f"no kappa in [0, {KAPPA_MAX:g}] gives the measured Δσ/σ_y = {target:.4g} with "
                f"the {model} slow flow released at ({x0:.3g}, {y0:.3g}); check the length and "
                "that the record holds the two main lines"
            )
        k2 = brentq(gap, lo, hi, xtol=1e-10, rtol=1e-10)
    return kappa_from_detuning(k2, gamma)


def _secant(f, a, b, scale, tol=1e-9, max_iter=12):
    """Root of ``f`` by the secant method from ``a, b``; None if it leaves ``(0, KAPPA_MAX)``.

    The slow flow's Δσ is nearly linear in κ, so a few steps suffice; each step is
    one slow-flow prediction, far fewer than bisection needs.
    """
    fa, fb = f(a), f(b)
    for _ in range(max_iter):
        if fb == fa:
            return None
        a, fa, b = b, fb, b - fb * (b - a) / (fb - fa)
        if not 0 < b < KAPPA_MAX:
            return None
        fb = f(b)
        if abs(fb) <= tol * scale or abs(b - a) <= 1e-12:
            return b
    return None


def _kappa_or_none(num, release, rms, model, gamma):
    if num.delta_sigma is None or num.sigma_y is None or min(release) <= 0:
        return None, "no modulation: κ needs both lines"
    a, b = release[0] * rms, release[1] * rms
    if a * a + b * b >= 0.25:
        return None, "release too large for the slow flow (x0² + y0² >= 0.25)"
    try:
        return infer_kappa(num.delta_sigma, num.sigma_y, a, b, model=model, gamma=gamma), (
            f"{model} slow flow at the rms amplitude of the record"
            + ("" if gamma is None else f", rod relation with gamma = {gamma:g}")
        )
    except ValueError as exc:
        return None, str(exc)


def _window_errors(tau, xc, yc, rotate, rotation, windows, n_lines, method, model, gamma,
                   shift, release, num_full, omega_y, damping, damping_err, kappa,
                   rms_full, windows_out=None):  # fmt: skip
    """Standard errors from the scatter over overlapping sub-windows of the record.

    Each window is measured as the whole record is (its own damping, tilt and
    lines); its κ comes from the slow flow linearised about the whole record's
    solution in the two things that change between windows, the ratio
    ``Δσ/σ_y`` and the rms amplitude.
    """
    period = num_full.period
    if windows == 0:
        return {"damping": damping_err}, "none (windows=0)"
    D = float(tau[-1])
    w = 0.4 * D if period is None else max(0.4 * D, 2.5 * period)
    if w > 0.8 * D:
        need = "" if period is None else f" (about {2.5 * period / 0.8 / omega_y:.0f} s)"
        return {"damping": damping_err}, f"none: record too short for sub-windows{need}"
    lin = None
    if kappa is not None:
        predict = _slow_flow(model)
        k2 = kappa_2d_from_kappa(kappa, gamma)
        a, b = release[0] * rms_full, release[1] * rms_full

        def ratio(k, f=1.0):
            m = predict(k, a * f, b * f)
            return abs(m.delta_sigma) / m.sigma_y

        r0 = ratio(k2)
        lin = (k2, r0, (ratio(k2 * 1.01) - r0) / (0.01 * k2), (ratio(k2, 1.01) - r0) / 0.01)
    pair = None
    if num_full.sigma_x is not None and num_full.sigma_y is not None:
        pair = (num_full.sigma_x, num_full.sigma_y)
    starts = np.linspace(0.0, D - w, windows)
    rows: dict[str, list[float]] = {}
    for t0 in starts:
        m = (tau >= t0) & (tau <= t0 + w)
        tt, xw, yw = tau[m] - tau[m][0], xc[m], yc[m]
        try:
            dmp, _ = _damping_rate(tt, xw, yw, 2 * math.pi)
            dmp = 0.0 if not math.isfinite(dmp) else dmp
            rot = rotation
            if rotate == "auto" and pair is not None:
                rot = estimate_rotation(tt, xw, yw, damping=dmp, lines=pair)[0]
            num, values, _, _ = _measure(tt, *_turn(xw, yw, rot), min(n_lines, 4), method)
        except ValueError:
            continue
        kw = None
        if lin is not None and num.delta_sigma is not None and num.sigma_y is not None:
            rms = _rms_decay(damping, shift + tau[m][0], shift + tau[m][-1])
            k2, r0, r_k, r_s = lin
            r = abs(num.delta_sigma) / num.sigma_y
            kw = kappa_from_detuning(k2 + (r - r0 - r_s * (rms / rms_full - 1)) / r_k, gamma)
        vals = {**{k: values[k] for k in ("sigma_x", "sigma_y", "delta_sigma", "period")},
                "damping": dmp, "kappa": kw, "rotation": rot}  # fmt: skip
        for k, v in vals.items():
            if v is not None:
                rows.setdefault(k, []).append(float(v))
        if windows_out is not None:
            windows_out.append({"t0": float(tau[m][0]), "t1": float(tau[m][-1]), **vals})
    scale = math.sqrt(w / D)
    errors = {k: float(np.std(v, ddof=1) * scale) for k, v in rows.items() if len(v) >= 2}
    if "period" in errors:
        errors["period_s"] = errors["period"] / omega_y
    if math.isfinite(damping_err):
        errors["damping"] = max(errors.get("damping", 0.0), damping_err)
    if rotate != "auto":
        errors.pop("rotation", None)
    return errors, (
        f"scatter over {windows} overlapping sub-windows of {w / omega_y:.0f} s, scaled by "
        f"sqrt(window/record) = {scale:.2f}"
    )


# =================================================================== analyse
def analyse(
    t,
    x,
    y,
    length: float,
    g: float = 9.81,
    *,
    scale: float = 1.0,
    rotate: float | str = "auto",
    t_release: float | None = None,
    n_lines: int = 6,
    method: str = "naff",
    min_periods: float = 2.0,
    model: str = "sphere",
    gamma: float | None = DEFAULT_GAMMA,
    gamma_range: tuple[float, float] | None = GAMMA_RANGE,
    windows: int = 4,
) -> MeasuredModulation:
    """Measure a filmed pendulum: its coupling κ and modulation period, with honest errors.

    In plain words: give the times and positions of the bob (from Tracker)
    and the pendulum's length. The analysis finds how fast the swing turns
    between the two directions (the modulation period T, in seconds), how
    fast it dies away (the damping), and the coupling κ of the rod: it
    simulates your own pendulum — released where yours was, decaying as yours
    does, on a sphere, with the rod — and adjusts κ until the simulation's
    lines match the film's. Every number comes with an error bar that counts
    the tracking noise, the film's length, the release and decay estimates
    and what is not known about the rod (see ``kappa_budget``).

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
    rotate : float or "auto"
        Angle in radians, ``|rotate| <= 2π``, by which the data are turned
        counter-clockwise (in the camera's ``x, y`` plane) onto the rod's
        axes: ``x' = x cos(rotate) − y sin(rotate)``,
        ``y' = x sin(rotate) + y cos(rotate)``. If the camera's axes are turned
        by ``θ`` counter-clockwise from the rod's, pass ``rotate=θ``. This is
        the one sign convention of the result's ``rotation``. ``"auto"`` (the
        default) estimates the angle from the data: the σ_x line oscillates
        along the rod's x axis only and the σ_y line along y only, so the
        directions in which the two main lines swing give the rod's axes (see
        :func:`estimate_rotation`); the lower-frequency line is x. With one
        line only (a swing along an axis) the angle cannot be told from the
        data: then 0 is used and ``rotation_method`` says so.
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
        (``>= 1``); a shorter one raises ``ValueError`` that says how long a
        record is needed.
    model : {"sphere", "reduced"}
        Whose resonant slow flow corrects the measured frequencies for their
        amplitude-dependent shifts when κ is inferred (:func:`infer_kappa`):
        ``"sphere"`` (a real bob on a string, the default) or ``"reduced"``
        (the paper's paraboloid).
    gamma : float or None
        Rod-to-bob mass ratio, ``>= 0``: the record's model is then the 3-D
        rod on the surface (``exact`` on the sphere, ``rod`` on the
        paraboloid). ``None`` says there is no rod (a 2-D apparatus): the
        2-D ``sphere`` or ``reduced`` model, ``ω_x² = 1 − κ``. γ moves κ by a
        relative ``O(γκ)`` only.
    gamma_range : (float, float) or None
        The range of γ whose spread of κ enters the error budget when γ is
        not known (default :data:`pendulum.lab_kappa.GAMMA_RANGE`); pass
        ``None`` when γ was measured (weighed).
    windows : int
        Number of overlapping sub-windows of the record whose scatter, against
        the fitted model, gives the statistical errors (``>= 2``), or 0 for a
        quick look: no fit by simulation and no error bars (κ from the slow
        flow at the rms amplitude).

    Returns
    -------
    MeasuredModulation
        A :class:`~pendulum.records.Modulation` (``source="experiment"``,
        fields dimensionless exactly as in :func:`pendulum.modulation`) with
        the lab's results as named fields: ``kappa`` ± ``kappa_error`` and its
        ``kappa_budget``, ``period_s``, ``n_periods``, ``damping``,
        ``quality_factor``, ``rotation`` ± ``rotation_error``, ``release`` ±
        ``release_error``, ``errors`` (one standard error per quantity) and the
        record's settings; see :class:`~pendulum.lab_result.MeasuredModulation`.
        ``meta`` holds the spectral line tables only.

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
    ``sampling`` says so; gaps over a quarter swing are refused;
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
    >>> round(mod.period_s)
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
    t_release_given = t_release
    if t_release is not None:  # an absolute clock (t ≈ 1.7e9 s): work from the first frame
        t_release = t_release - t[0]
    t = t - t[0]
    length_flag = _check_units(t, x, y, length, g, scale)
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

    if model not in KAPPA_MODELS:
        raise ValueError(
            f"model must be one of {', '.join(map(repr, KAPPA_MODELS))}; got {model!r}"
        )
    if gamma is not None:
        gamma = check_finite("gamma", gamma)
        if gamma < 0:
            raise ValueError(
                f"gamma (rod-to-bob mass ratio) must satisfy gamma >= 0; got {gamma!r}"
            )
    if (
        isinstance(windows, bool)
        or not isinstance(windows, (int, np.integer))
        or windows == 1
        or windows < 0
    ):
        raise ValueError(f"windows must be 0 or an integer >= 2; got {windows!r}")

    grid, xs, ys, dt_s, note = _uniform(t, x, y, omega_y)
    xs, ys = xs * scale, ys * scale
    offset = (float(np.mean(xs)), float(np.mean(ys)))
    size = max(1.0, float(np.max(np.abs(xs))), float(np.max(np.abs(ys))))
    if max(float(np.ptp(xs)), float(np.ptp(ys))) <= 1e-9 * size:
        raise ValueError("x and y are constant: the bob never moves, nothing to analyse")
    xs, ys = xs - offset[0], ys - offset[1]
    tau = (grid - grid[0]) * omega_y
    dt = float(tau[1] - tau[0])
    xc, yc = xs / length, ys / length  # camera axes, dimensionless
    # Damping is the same in every frame of axes: x² + y² does not see a rotation.
    damping, damping_err = _damping_rate(tau, xc, yc, 2 * math.pi)
    if not math.isfinite(damping):
        damping, damping_err = 0.0, float("nan")
    if rotate == "auto":
        rotation, rotation_method = estimate_rotation(
            tau, xc, yc, damping=damping, n_lines=n_lines, method=method
        )
    else:
        rotation, rotation_method = rotate, "given"
    xd, yd = _turn(xc, yc, rotation)
    xs, ys = xd * length, yd * length

    try:
        num, values, dropped_lines, floor = _measure(tau, xd, yd, n_lines, method)
    except (IndexError, ZeroDivisionError, FloatingPointError) as exc:  # e.g. a chirp
        raise ValueError(
            f"the record's spectrum has no clear lines ({type(exc).__name__}: {exc}): is it a "
            "pendulum swinging freely? Check the track (--track, --columns) and the units"
        ) from None
    bad = [k for k, v in values.items() if v is not None and not math.isfinite(v)]
    if bad:
        raise ValueError(
            f"the record's spectrum gives non-finite {', '.join(bad)}: no clear lines; check the "
            "track (--track, --columns) and that the bob swings freely"
        )
    duration = float(tau[-1])
    if num.period is not None and duration < min_periods * num.period:
        raise ValueError(
            f"the record spans {duration_s:.4g} s, {duration / num.period:.2g} modulation "
            f"periods (T ≈ {num.period / omega_y:.4g} s); at least min_periods = "
            f"{min_periods:g} are needed (about 6 for per-mille frequencies): film for at "
            f"least {min_periods * num.period / omega_y:.4g} s"
        )

    shift = 0.0 if t_release is None else (t[0] - t_release) * omega_y
    if shift:
        zx, zy = _rephase(num, shift)
        values["zeta_x"] = None if values["zeta_x"] is None else zx
        values["zeta_y"] = None if values["zeta_y"] is None else zy
    t_mid = shift + duration / 2
    release = release_amplitudes(tau, xd, yd, num, damping=damping, shift=shift)
    rms = _rms_decay(damping, shift, shift + duration)
    kappa_sf, kappa_note = _kappa_or_none(num, release, rms, model, gamma)
    noise_m = {c: floor[c] * math.sqrt(len(tau) / 6) * length for c in ("x", "y")}
    errors, error_method = _window_errors(
        tau, xc, yc, rotate, rotation, windows, n_lines, method, model, gamma, shift, release,
        num, omega_y, damping, damping_err, kappa_sf, rms, windows_out=(window_rows := []),
    )  # fmt: skip
    flags = [] if length_flag is None else [length_flag]
    if error_method.startswith("none: record too short"):
        flags.append(
            "the record is too short for sub-windows: the statistical error comes from a "
            "parametric bootstrap only"
        )
    rotation_error = errors.get("rotation")
    release_err = release_errors(
        tau, xd, yd, num, release, damping=damping, shift=shift,
        rotation_error=rotation_error if rotate == "auto" else None,
        noise=(noise_m["x"] / length, noise_m["y"] / length),
    )  # fmt: skip
    kappa = kappa_error = None
    budget: dict[str, float] = {}
    kappa_method = ""
    ratio = None
    if num.delta_sigma is not None and num.sigma_y is not None and min(release) > 0:
        ratio = abs(num.delta_sigma) / num.sigma_y
    if ratio is not None and windows != 0:
        from .lab_kappa import fit_kappa, kappa_budget, refine_release

        try:
            fit = fit_kappa(ratio, release, max(0.0, damping), shift, duration,
                            start=kappa_sf, model=model, gamma=gamma, n_lines=n_lines,
                            method=method)  # fmt: skip
            measured_release = release
            release, tilt_bias = refine_release(fit, release, measured_release,
                                     damping=max(0.0, damping),
                                     shift=shift, duration=duration, gamma=gamma,
                                     auto_rotation=rotate == "auto", n_lines=n_lines,
                                     method=method)  # fmt: skip
            fit = fit_kappa(ratio, release, max(0.0, damping), shift, duration,
                            start=fit.kappa, slope=fit.slope, model=model, gamma=gamma,
                            n_lines=n_lines, method=method)  # fmt: skip
        except ValueError as exc:
            kappa_note = f"no kappa: {exc}"
        else:
            kappa = fit.kappa
            if rotate == "auto" and tilt_bias:
                # the estimator's lean on this record's own model, taken off the tilt
                rotation = float(rotation - tilt_bias)
                if rotation_error is not None:
                    rotation_error = math.hypot(rotation_error, 0.3 * tilt_bias)
                    errors["rotation"] = rotation_error
                rotation_method += "; corrected by the estimator's lean on the fitted model"
            if window_rows:
                from .lab_kappa import window_scatter

                against = window_scatter(fit, window_rows, release=release,
                                         damping=max(0.0, damping), shift=shift,
                                         duration=duration, gamma=gamma, n_lines=n_lines,
                                         method=method)  # fmt: skip
                errors.update(against)
                if "period" in against:
                    errors["period_s"] = against["period"] / omega_y
                error_method += "; each window against the same window of the fitted model"
            budget, kappa_error, period_sd = kappa_budget(
                fit, release=release, release_error=release_err, damping=max(0.0, damping),
                damping_error=damping_err, shift=shift, duration=duration, dt=dt, model=model,
                gamma=gamma, gamma_range=gamma_range, noise=(noise_m["x"] / length,
                noise_m["y"] / length), window_error=errors.get("kappa"), n_lines=n_lines,
                method=method,
            )  # fmt: skip
            if "period" not in errors and math.isfinite(period_sd):
                errors["period"] = period_sd
                errors["period_s"] = period_sd / omega_y
            errors["kappa"] = kappa_error
            kappa_method = (
                f"direct simulation of the {fit.model} model (released from rest at the "
                f"measured release, with the measured damping, over the filmed frames), "
                f"analysed like the record; {fit.evaluations} simulations, fit converged to "
                f"{fit.step:.1g}"
            )
            kappa_note = "fitted by simulating the record's own model"
    elif ratio is not None:
        kappa = kappa_sf  # windows=0: the quick estimate, no fit and no error bar
        kappa_method = "slow flow at the rms amplitude (windows=0: no fit, no error bar)"
    lines_meta = {
        k: num.meta[k] for k in ("lines_x", "lines_y", "h_x", "h_y", "h_x_side", "h_y_side")
        if k in num.meta
    }  # fmt: skip
    return MeasuredModulation(
        **values,
        source="experiment",
        meta=lines_meta,
        kappa=kappa,
        kappa_error=kappa_error,
        kappa_budget=budget,
        kappa_method=kappa_method,
        kappa_note=kappa_note,
        kappa_slowflow=kappa_sf,
        period_s=None if num.period is None else num.period / omega_y,
        n_periods=None if num.period is None else duration / num.period,
        errors=errors,
        error_method=error_method,
        length=length,
        g=g,
        omega_y=omega_y,
        scale=scale,
        rotate=rotate,
        rotation=float(rotation),
        rotation_error=rotation_error if rotate == "auto" else None,
        rotation_method=rotation_method,
        offset_m=offset,
        sampling=note["sampling"],
        resampled=note["resampled"],
        max_gap_s=note.get("max_gap_s"),
        n_input=len(t),
        n_samples=len(tau),
        max_step_s=max_step,
        dt=dt,
        dt_s=float(dt_s),
        duration=duration,
        duration_s=duration / omega_y,
        t_release=t_release_given,
        since_release_s=shift / omega_y,
        phase_reference="release" if t_release is not None else "first frame",
        frequencies_hz={
            k: (None if values[k] is None else values[k] * omega_y / (2 * math.pi))
            for k in ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side", "delta_sigma")
        },
        damping=damping,
        damping_error=damping_err,
        damping_per_s=damping * omega_y,
        decay_time_s=(1 / (damping * omega_y)) if damping > 0 else math.inf,
        quality_factor=(1 / (2 * damping)) if damping > 0 else math.inf,
        amplitude_factor_mid=math.exp(-damping * t_mid),
        amplitude_factor_rms=rms,
        release=release,
        release_error=release_err,
        model=model,
        gamma=gamma,
        gamma_range=None if gamma is None else gamma_range,
        noise_m=noise_m,
        insignificant=dropped_lines,
        method=method,
        flags=tuple(flags),
    )


def record(t, x, y, measurement: MeasuredModulation) -> Trajectory:
    """The measured record as :func:`analyse` saw it, as a :class:`Trajectory`.

    The same steps as :func:`analyse` with the measurement's settings (its
    fields: length, g, scale, the rotation it used): even sampling, offset
    removed, turned onto the rod's axes, dimensionless. Velocities are
    central differences; ``kappa`` is the fitted κ and ``x0, y0`` the estimated
    release amplitudes. For figures (:func:`pendulum.plots.time_series`,
    :func:`pendulum.plots.spectrum`) and for :func:`amplitude_envelope`.
    """
    m = measurement
    t, x, y = _array("t", t), _array("x", x), _array("y", y)
    omega_y = m.omega_y
    grid, xs, ys, _, _ = _uniform(t, x, y, omega_y)
    xs, ys = xs * m.scale - m.offset_m[0], ys * m.scale - m.offset_m[1]
    xd, yd = _turn(xs / m.length, ys / m.length, m.rotation)
    tau = (grid - grid[0]) * omega_y
    return Trajectory(
        t=tau, x=xd, y=yd, vx=np.gradient(xd, tau), vy=np.gradient(yd, tau), X=None, vX=None,
        model="measured", kappa=float(m.kappa or 0.0), gamma=0.0,
        x0=float(m.release[0]), y0=float(m.release[1]), vx0=0.0, vy0=0.0,
        backend="experiment", tol=0.0,
    )  # fmt: skip


def amplitude_envelope(traj: Trajectory, *, swings: float = 1.0):
    """Amplitudes of x and y over time: ``sqrt(2 <x²>)`` over ``swings`` swings.

    Returns ``(t, ax, ay)``, the times at the windows' centres (units of
    ``1/ω_y``) and the two amplitudes (units of ``l``). Their exchange shows the
    modulation, their common decay the damping.
    """
    dt = float(traj.t[1] - traj.t[0])
    w = max(2, int(round(swings * 2 * math.pi / dt)))
    n = len(traj.t) // w
    if n < 2:
        raise ValueError(f"the record holds fewer than 2 windows of {swings:g} swings")
    sl = slice(0, n * w)

    def amp(v):
        return np.sqrt(2 * (v[sl] ** 2).reshape(n, w).mean(axis=1))

    tc = traj.t[sl].reshape(n, w).mean(axis=1)
    return tc, amp(traj.x), amp(traj.y)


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
    n_full = len(full.t)
    for k, v in kw.items():  # every per-sample array: t, x, y, vx, vy, X, vX, ...
        if isinstance(v, np.ndarray) and v.ndim >= 1 and len(v) == n_full:
            kw[k] = v[keep]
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
