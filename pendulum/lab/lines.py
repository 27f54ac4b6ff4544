"""The lines of a dimensionless record, and what they tell: tilt, release, decay.

The steps of :func:`pendulum.lab.analyse` that read the record's spectrum, shared
with the fit of κ (:mod:`pendulum.lab.kappa`), which puts its simulations through
the same steps:

* :func:`measure_lines` — :func:`pendulum.modulation` of a dimensionless record at
  its own sampling; :func:`significant_lines` drops what the record's noise
  (:func:`noise_line_amplitude`) could have made;
* :func:`estimate_rotation` — the camera's tilt from the directions the two main
  lines swing in; :func:`turn` applies an angle;
* :func:`release_amplitudes` and :func:`release_errors` — the release from the
  first swings;
* :func:`damping_rate` and :func:`rms_decay` — the decay of the amplitude and the
  amplitude a decaying record measures; :func:`rephase` refers ζ's sign to the
  release.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..records import Modulation, Trajectory
from ..spectral import ModulationWarning, modulation

__all__ = [
    "measure_lines",
    "significant_lines",
    "noise_line_amplitude",
    "estimate_rotation",
    "turn",
    "release_amplitudes",
    "release_errors",
    "damping_rate",
    "rms_decay",
    "rephase",
    "SIGNIFICANCE",
    "RELEASE_SWINGS",
    "DAMPING_WINDOW_SWINGS",
]

#: Window of the running power average used for the damping estimate, in swings.
DAMPING_WINDOW_SWINGS = 4
#: A spectral line counts only if its amplitude exceeds this many times the rms
#: amplitude the record's own noise gives a line (see :func:`noise_line_amplitude`).
SIGNIFICANCE = 5.0
#: Length of the start of the record that :func:`release_amplitudes` fits, in swings.
RELEASE_SWINGS = 3


def damping_rate(tau: np.ndarray, x: np.ndarray, y: np.ndarray, swing: float):
    """Exponential decay rate of the amplitude, from the running mean of ``x² + y²``.

    Over a few swings ``<x² + y²>`` is half the squared amplitude ``|A|² + |B|²``,
    which the (undamped) slow flow conserves while energy moves between x and y.
    With damping it decays as ``exp(-2 damping t)``: a straight line in ``log``.
    Returns ``(damping, standard_error)``.
    """
    dt = tau[1] - tau[0]
    w = max(2, int(round(DAMPING_WINDOW_SWINGS * swing / dt)))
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


def noise_line_amplitude(sig: np.ndarray, dt: float) -> float:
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


def rephase(mod: Modulation, shift: float) -> tuple[float | None, float | None]:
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


def measure_lines(tau, x, y, n_lines, method, dt) -> Modulation:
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


def turn(x: np.ndarray, y: np.ndarray, angle: float) -> tuple[np.ndarray, np.ndarray]:
    """Turn ``(x, y)`` counter-clockwise by ``angle`` (the convention of ``rotate``)."""
    c, s = math.cos(angle), math.sin(angle)
    return c * x - s * y, s * x + c * y


def significant_lines(tau, xd, yd, n_lines, method):
    """Lines and fields of a dimensionless record in the rod's axes, noise-checked."""
    dt = float(tau[1] - tau[0])
    floor = {"x": noise_line_amplitude(xd, dt), "y": noise_line_amplitude(yd, dt)}
    num = measure_lines(tau, xd, yd, n_lines, method, dt)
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
        num = measure_lines(tau, zero if "x" in quiet else xd, zero if "y" in quiet else yd,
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
    num = measure_lines(tau, x, y, n_lines, method, float(tau[1] - tau[0]))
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
    noise = max(noise_line_amplitude(x, tau[1] - tau[0]), noise_line_amplitude(y, tau[1] - tau[0]))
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
        As in :func:`~pendulum.lab.analyse`.
    lines : (float, float), optional
        The frequencies of the two main lines, if known (then no spectrum is
        taken).

    Returns
    -------
    (float, str)
        The angle in radians, in ``(−π/2, π/2]``, with the convention of
        ``rotate`` in :func:`~pendulum.lab.analyse` (data turned counter-clockwise by it lie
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
        again = measure_lines(tau, *turn(x, y, first), 2, method, float(tau[1] - tau[0]))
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
    for k, quarter in ((3, 0.0), (10, math.pi / 2)):  # sigma_x line along x; sigma_y along y
        M = coef[1 + 2 * k : 3 + 2 * k, :].T  # rows: camera x, y; columns: cos, sin
        u, sv, _ = np.linalg.svd(M)
        angles.append(math.atan2(u[1, 0], u[0, 0]) - quarter)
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


def rms_decay(damping: float, t0: float, t1: float) -> float:
    """``sqrt(mean(exp(-2 damping t)))`` over ``[t0, t1]``: the amplitude a record measures.

    The amplitude-dependent frequency shifts go as the amplitude squared, so a
    decaying record measures them at the rms amplitude over its span.
    """
    if damping == 0 or t1 <= t0:
        return math.exp(-damping * t0)
    k = 2 * damping
    return math.sqrt((math.exp(-k * t0) - math.exp(-k * t1)) / (k * (t1 - t0)))
