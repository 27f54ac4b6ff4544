"""Spectral analysis: windowed FFT for plots, NAFF for precise lines.

* :func:`spectrum` — a Hann-windowed FFT amplitude spectrum, for figures.
* :func:`peaks` — precise line frequencies, amplitudes and phases by the
  Numerical Analysis of Fundamental Frequencies (NAFF, Laskar's method, in
  :mod:`pendulum.naff`), with an FFT fallback (``method="fft"``).
* :func:`modulation` — the paper's quantities σ_x, σ_x′, σ_y, σ_y′, Δσ, ζ_x,
  ζ_y and T from a trajectory, as a :class:`~pendulum.records.Modulation`.
* :func:`modulation_of` — the same from bare arrays ``x``, ``y`` sampled every
  ``dt`` (measured data, a record that is not a simulation);
  :func:`modulation` is a thin wrapper over it.

All frequencies are angular (rad per unit time); for a trajectory that is
units of ``omega_y``.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ._checks import check_finite, check_finite_array, check_int, plain
from .records import Modulation, Trajectory

__all__ = [
    "Spectrum",
    "Peaks",
    "spectrum",
    "peaks",
    "modulation",
    "modulation_of",
    "hann",
    "ModulationWarning",
    "ANALYSIS_DT",
    "ZERO_DELTA_SIGMA",
    "MAX_DECAY",
    "ZERO_LINE_BINS",
]

#: Sampling interval that :func:`modulation` decimates to (Nyquist π > 3σ).
ANALYSIS_DT = 1.0
#: A line within this many frequency resolutions ``2π/t_record`` of zero is
#: the mean or a drift of the record (a camera's origin, a slow sag), never
#: one of the pendulum's lines, which lie near ``1`` (units of ``omega_y``):
#: :func:`modulation` and :func:`modulation_of` never take it as a line.
ZERO_LINE_BINS = 2.0

#: ``|Δσ|`` below this is "no modulation": far above NAFF's round-off
#: (about 1e-13 on clean records) and far below any physical Δσ here
#: (Δσ ≈ κ/2 for small amplitudes).
ZERO_DELTA_SIGMA = 1e-9
#: A damped record is measured only while ``damping * t_record`` stays below
#: this (the amplitude falls by at most 63 %). With the decay divided out its
#: lines then give the modulation at the mid-record amplitude to within the
#: accuracy of an undamped record of the same length (checked against
#: undamped runs in ``tests/test_bad_input_core.py``). Longer records are
#: refused with the usable window.
MAX_DECAY = 1.0


class ModulationWarning(UserWarning):
    """The record is too short for a reliable modulation analysis."""


@dataclass(frozen=True)
class Spectrum:
    """An amplitude spectrum.

    Attributes
    ----------
    omega : ndarray
        Angular frequencies (rad per unit time), ``>= 0``.
    amplitude : ndarray
        Amplitude, normalised so that ``A cos(w t)`` peaks at about ``A``.
    component : str
        Which signal it is the spectrum of.
    """

    omega: np.ndarray
    amplitude: np.ndarray
    component: str


@dataclass(frozen=True)
class Peaks:
    """Spectral lines of a real signal ``sum_k A_k cos(omega_k t + phi_k)``.

    Attributes
    ----------
    frequency : ndarray
        Angular frequencies ``omega_k`` (``>= 0``), strongest line first.
    amplitude : ndarray
        Amplitudes ``A_k >= 0``.
    phase : ndarray
        Phases ``phi_k`` in ``(-pi, pi]`` at the first sample.
    method : str
        ``"naff"`` or ``"fft"``.
    """

    frequency: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    method: str

    def __len__(self) -> int:
        return len(self.frequency)

    def nearest(self, omega: float) -> int:
        """Index of the line nearest to ``omega``."""
        return int(np.argmin(np.abs(self.frequency - omega)))


def _check_signal(signal, dt, n, name="signal"):
    x = np.asarray(signal)
    if x.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional; got shape {x.shape}")
    if np.iscomplexobj(x):
        raise ValueError(f"{name} must be real")
    if len(x) < 16:
        raise ValueError(f"{name} must have at least 16 samples; got {len(x)}")
    x = check_finite_array(name, x)
    dt = check_finite("dt", dt)
    if dt <= 0:
        raise ValueError(f"dt must satisfy dt > 0; got {plain(dt)}")
    n = check_int("n", n, minimum=1, meaning="number of lines")
    return x, dt, n


def hann(N: int) -> np.ndarray:
    """The periodic Hann window of ``N`` samples (peak 1, mean 1/2)."""
    return 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(N) / N)


def spectrum(traj: Trajectory, *, component: str = "x", pad: int = 4) -> Spectrum:
    """Hann-windowed FFT amplitude spectrum of one component, for plots.

    Parameters
    ----------
    traj : Trajectory
    component : {"x", "y", "X"}
    pad : int
        Zero-padding factor (smooths the plotted curve; adds no resolution).

    Returns
    -------
    Spectrum
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(
            f"traj must be a Trajectory (from pendulum.simulate); got {type(traj).__name__}"
        )
    if component not in ("x", "y", "X"):
        raise ValueError(f"component must be 'x', 'y' or 'X'; got {plain(component)}")
    sig = getattr(traj, component)
    traj.check_clock(what="pendulum.spectrum")
    if sig is None:
        raise ValueError(f"component 'X' needs the 'rod' or 'exact' model; got {traj.model!r}")
    pad = check_int("pad", pad, minimum=1)
    x, dt, _ = _check_signal(sig, traj.dt, 1, name=f"traj.{component}")
    w = hann(len(x))
    nfft = pad * len(x)
    amp = np.abs(np.fft.rfft((x - x.mean()) * w, n=nfft)) * 2 / w.sum()
    omega = 2 * np.pi * np.fft.rfftfreq(nfft, d=dt)
    return Spectrum(omega=omega, amplitude=amp, component=component)


def _naff_lines(x: np.ndarray, n: int):
    from . import naff as _naff  # looked up per call: tests swap in the nafflib oracle

    # Scale to unit peak first: NAFF squares the signal, which overflows for
    # amplitudes near 1e300 and loses precision near 1e-300.
    scale = float(np.max(np.abs(x)))
    # Complex NAFF on the real signal finds the +/- pairs; combine them.
    amps, freqs = _naff.naff((x / scale).astype(complex), 2 * n + 1)
    amps, freqs = np.asarray(amps) * scale, np.asarray(freqs)
    dc = 0.01 / len(x)  # far below the resolution 1/N (cycles per sample)
    out_f, out_c = [], []
    used = np.zeros(len(freqs), bool)
    for i in np.argsort(-np.abs(amps)):
        if used[i]:
            continue
        if abs(freqs[i]) < dc:  # the mean: one line at frequency 0, no partner
            used[i] = True
            out_f.append(0.0)
            out_c.append(amps[i])
        elif freqs[i] > 0:
            used[i] = True
            partner = np.flatnonzero(~used & (np.abs(freqs + freqs[i]) < 1e-6))
            c = amps[i] + (np.conj(amps[partner[0]]) if len(partner) else np.conj(amps[i]))
            if len(partner):
                used[partner[0]] = True
            out_f.append(freqs[i])
            out_c.append(c)
        if len(out_f) == n:
            break
    return np.array(out_f), np.array(out_c)


def _fft_lines(x: np.ndarray, n: int):
    # Hann window, local maxima, parabolic interpolation of log amplitude.
    N = len(x)
    w = hann(N)
    X = np.fft.rfft((x - x.mean()) * w)
    mag = np.abs(X)
    idx = np.flatnonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] >= mag[2:])) + 1
    idx = idx[np.argsort(-mag[idx])][:n]
    f, c = [], []
    for k in idx:
        a, b, g = np.log(mag[k - 1 : k + 2] + 1e-300)
        p = 0.5 * (a - g) / (a - 2 * b + g)
        f.append((k + p) / N)
        amp = np.exp(b - 0.25 * (a - g) * p) * 2 / w.sum()
        # Phase at t = 0: remove the window's linear phase at the true bin.
        ph = np.angle(X[k]) - np.pi * p * (N - 1) / N
        c.append(amp * np.exp(1j * ph))
    return np.array(f), np.array(c)


def peaks(signal, dt: float, *, n: int = 4, method: str = "naff") -> Peaks:
    """Precise spectral lines of a real, evenly sampled signal.

    Parameters
    ----------
    signal : array_like
        Real samples ``s(t_0 + k dt)``; phases refer to the first sample.
    dt : float
        Sampling interval, ``> 0``.
    n : int
        Number of lines to return (strongest first), ``>= 1``.
    method : {"naff", "fft"}
        ``"naff"`` (default) uses :func:`pendulum.naff.naff`: a Hann window of order 2 and
        Newton refinement of each line, subtracting it before seeking the next.
        For well separated lines over a record of ``N`` samples the frequency
        error falls far below the FFT's resolution ``2π/(N dt)``: about
        1e-10 on clean multi-tone signals. ``"fft"`` is the documented
        fallback: Hann-windowed FFT with parabolic interpolation of the log
        amplitude. Frequencies to a few per cent of ``2π/(N dt)``, amplitudes
        to a few per cent, phases to about 0.05 rad; lines closer than about
        two bins are not separated.

    Returns
    -------
    Peaks
        Lines sorted by decreasing amplitude (amplitudes equal to within 1e-12
        of the strongest by increasing frequency), frequencies in ``[0, π/dt]``.
        A non-zero mean is a line at frequency 0 with the mean's magnitude
        (NAFF; the FFT method removes the mean).

    Raises
    ------
    ValueError
        For a signal that is not one-dimensional, real and finite (naming
        the first bad index), has fewer than 16 samples, or is constant (a
        constant has no lines to measure).
    """
    x, dt, n = _check_signal(signal, dt, n)
    if method not in ("naff", "fft"):
        raise ValueError(f"method must be 'naff' or 'fft'; got {plain(method)}")
    if np.ptp(x) == 0:
        raise ValueError(
            f"signal is constant (every sample is {plain(float(x[0]))}): it has no "
            "oscillating lines to measure"
        )
    if method == "naff":
        q, c = _naff_lines(x, n)
    elif method == "fft":
        q, c = _fft_lines(x, n)
    else:
        raise ValueError(f"method must be 'naff' or 'fft'; got {method!r}")
    # Strongest first. Amplitudes equal to 1e-12 of the strongest line cannot be ranked
    # at NAFF's precision (their order would hang on round-off): those go by frequency.
    amp = np.abs(c)
    top = amp.max() if amp.size else 1.0
    order = np.lexsort((q, -np.round((amp / (top if top > 0 else 1.0)) * 1e12)))
    q, c = q[order], c[order]
    return Peaks(
        frequency=2 * np.pi * q / dt, amplitude=np.abs(c), phase=np.angle(c), method=method
    )


def _side(p: Peaks, main: int, target: float, spacing: float):
    """Index of the line nearest ``target``, if within a quarter spacing."""
    best, dist = None, math.inf
    for k in range(len(p)):
        if k == main:
            continue
        d = abs(p.frequency[k] - target)
        if d < dist:
            best, dist = k, d
    if best is None or dist > 0.25 * spacing:
        return None
    return best


def _oscillating(p: Peaks, low: float, name: str) -> Peaks:
    """``p`` without the lines below ``low`` (an offset or a drift, not the pendulum's)."""
    keep = p.frequency >= low
    if not np.any(keep):
        raise ValueError(
            f"{name} has no oscillating line: every line found lies below {low:.3g} (within "
            f"{ZERO_LINE_BINS:g} frequency resolutions of zero), i.e. {name} only drifts; "
            "check the record, or use a longer one"
        )
    if np.all(keep):
        return p
    return Peaks(
        frequency=p.frequency[keep], amplitude=p.amplitude[keep], phase=p.phase[keep],
        method=p.method,
    )  # fmt: skip


def _signed_ratio(p: Peaks, side: int, main: int) -> float:
    sign = 1.0 if math.cos(p.phase[side] - p.phase[main]) >= 0 else -1.0
    return sign * float(p.amplitude[side] / p.amplitude[main])


def modulation(
    traj: Trajectory,
    *,
    n_lines: int = 6,
    method: str = "naff",
    analysis_dt: float = ANALYSIS_DT,
) -> Modulation:
    """Measure the modulation of a trajectory from its spectral lines.

    σ_x and σ_y are the strongest lines of x and y. The side lines are those
    nearest ``σ_x′ = 2σ_y − σ_x`` and ``σ_y′ = 2σ_x − σ_y`` (the paper's
    Eq. (39), ``eq:x & y final``); a line counts only if it lies within a
    quarter of the line spacing ``2|Δσ|`` of that target. ``ζ`` is the side
    amplitude over the main amplitude, negative when the two are in antiphase
    at ``t = 0`` (so, for release from rest, comparable in sign with the
    paper's ``ζ_x``). ``T = π/|Δσ|`` (Eq. (40), ``eq:T``).

    When ``|Δσ| < ZERO_DELTA_SIGMA`` there is no modulation (for instance
    ``kappa = 0`` released from rest, which stays planar): ``period`` and the
    side lines are ``None``, ζ is 0. When one component is identically zero
    (release on an axis) its fields are ``None``.

    A damped record (``traj.damping > 0``) is measured with the decay
    ``exp(-damping t)`` divided out, and describes the motion at the
    amplitude it has in the middle of the record (``meta["amplitude_factor_mid"]``
    is that factor); it must be short against the decay time,
    ``damping * t_record <= MAX_DECAY``, or the call refuses and says which
    window is usable.

    Parameters
    ----------
    traj : Trajectory
    n_lines : int
        Lines extracted per component (``>= 2``).
    method : {"naff", "fft"}
        See :func:`peaks`.
    analysis_dt : float
        The record is decimated to about this sampling interval first.

    Returns
    -------
    Modulation
        With ``source="numerics"``; ``meta`` holds the line tables.

    Raises
    ------
    ValueError
        For a non-finite sample (naming the array and index), a record too
        short, a bob that never moves, a damped record too long, or a record
        whose sample times are not evenly spaced
        (:meth:`~pendulum.records.Trajectory.check_clock`: resample it first).

    Warns
    -----
    ModulationWarning
        If the record holds fewer than two modulation periods.

    Notes
    -----
    The mean of each coordinate is removed first, and no line within
    :data:`ZERO_LINE_BINS` frequency resolutions of zero is taken as a line
    (see :func:`modulation_of`).

    See Also
    --------
    modulation_of : the same measurement on bare arrays.
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(
            f"traj must be a Trajectory (from pendulum.simulate); got {type(traj).__name__}"
        )
    analysis_dt = check_finite("analysis_dt", analysis_dt)
    if not 0 < analysis_dt <= 1.0:
        raise ValueError(
            f"analysis_dt must satisfy 0 < analysis_dt <= 1 (Nyquist); got {plain(analysis_dt)}"
        )
    x = check_finite_array("traj.x", traj.x)  # the whole record, before decimation
    y = check_finite_array("traj.y", traj.y)
    traj.check_clock(what="pendulum.modulation")  # a spectrum needs one sampling interval
    stride = max(1, int(round(analysis_dt / traj.dt)))
    meta = dict(traj.params)
    return _measure(
        x[::stride],
        y[::stride],
        traj.dt * stride,
        n_lines=n_lines,
        method=method,
        damping=traj.damping,
        t0=float(traj.t[0]),
        meta=meta,
        stacklevel=3,
    )


def modulation_of(
    x,
    y,
    dt: float,
    *,
    n_lines: int = 6,
    method: str = "naff",
    damping: float = 0.0,
    t0: float = 0.0,
) -> Modulation:
    """Measure the modulation of bare arrays ``x``, ``y`` sampled every ``dt``.

    The array-level core of :func:`modulation`, for records that are not a
    :class:`~pendulum.records.Trajectory` (measured data). The arrays are
    analysed as given (no decimation), so ``dt`` must resolve the lines:
    ``0 < dt <= 1`` (Nyquist ``π/dt`` above the third harmonic).

    Measured positions carry an offset (the camera's origin is not the
    pendulum's rest point): the mean of each array is removed first, and a
    line within :data:`ZERO_LINE_BINS` frequency resolutions ``2π/t_record``
    of zero (what is left of an offset or a slow drift) is never taken as a
    line, so ``modulation_of(x + c, y + c, dt)`` measures what
    ``modulation_of(x, y, dt)`` does. The samples must be evenly spaced by
    ``dt``: resample a record with an uneven clock first (e.g.
    :meth:`pendulum.records.Trajectory.resample`).

    Parameters
    ----------
    x, y : array_like
        Evenly sampled, finite, one-dimensional, of one length (``>= 64``).
    dt : float
        Sampling interval (units of ``1/omega_y``).
    n_lines, method
        As in :func:`modulation`.
    damping : float
        Known amplitude decay rate (``>= 0``): divided out as in
        :func:`modulation`, with the same :data:`MAX_DECAY` limit. Default 0
        analyses the arrays as they are.
    t0 : float
        Time of the first sample (phases refer to it; the decay is divided
        out from it).

    Returns
    -------
    Modulation
        With ``source="numerics"``.
    """
    x = check_finite_array("x", x)
    y = check_finite_array("y", y)
    if x.ndim != 1 or y.ndim != 1 or len(x) != len(y):
        raise ValueError(
            f"x and y must be one-dimensional arrays of one length; got shapes {x.shape} "
            f"and {y.shape}"
        )
    dt = check_finite("dt", dt)
    if not 0 < dt <= 1.0:
        raise ValueError(f"dt must satisfy 0 < dt <= 1 (Nyquist); got {plain(dt)}")
    damping = check_finite("damping", damping)
    if damping < 0:
        raise ValueError(f"damping must satisfy damping >= 0; got {plain(damping)}")
    t0 = check_finite("t0", t0)
    meta = {"t_max": t0 + (len(x) - 1) * dt, "damping": damping}
    return _measure(
        x, y, dt, n_lines=n_lines, method=method, damping=damping, t0=t0, meta=meta, stacklevel=3
    )


def _measure(x, y, dt, *, n_lines, method, damping, t0, meta, stacklevel) -> Modulation:
    """The measurement behind :func:`modulation` and :func:`modulation_of`."""
    n_lines = check_int("n_lines", n_lines, minimum=2)
    if method not in ("naff", "fft"):
        raise ValueError(f"method must be 'naff' or 'fft'; got {plain(method)}")
    t_record = (len(x) - 1) * dt
    if len(x) < 64:
        raise ValueError(
            f"the record is too short for a spectral analysis: {len(x)} samples at "
            f"dt = {dt:g} (t_record = {t_record:g}); use at least 64 samples, and a "
            "record of at least a few modulation periods (thousands of time units)"
        )
    meta.update(method=method, dt_analysis=dt, t_record=t_record)
    # An offset (the mean) is no line of the pendulum: remove it before anything else,
    # before the decay is divided out (the offset does not decay).
    meta.update(offset_x=float(np.mean(x)), offset_y=float(np.mean(y)))
    x, y = x - meta["offset_x"], y - meta["offset_y"]
    if damping > 0:
        if damping * t_record > MAX_DECAY:
            raise ValueError(
                f"the record decays too much to measure its lines: damping * t_record = "
                f"{damping:g} * {t_record:g} = {damping * t_record:.3g} exceeds MAX_DECAY = "
                f"{MAX_DECAY:g} (the amplitude falls by {1 - math.exp(-damping * t_record):.0%}"
                f" and the frequencies drift with it). A usable window is at most "
                f"MAX_DECAY / damping = {MAX_DECAY / damping:.4g} time units long, e.g. "
                f"traj.window(0, {MAX_DECAY / damping:.4g}); it must also hold a few "
                "modulation periods, or use pendulum.lab.analyse for decaying data"
            )
        undo = np.exp(damping * np.arange(len(x)) * dt)  # from the record's first sample
        x, y = x * undo, y * undo
        meta["amplitude_factor_mid"] = math.exp(-damping * (t0 + t_record / 2))
    scale = max(np.max(np.abs(x)), np.max(np.abs(y)))
    if scale == 0 or (np.ptp(x) == 0 and np.ptp(y) == 0):  # at rest, perhaps off the origin
        raise ValueError("the bob never moves (x0 = y0 = 0 and no velocity): nothing to analyse")
    moves_x = np.ptp(x) > 1e-12 * scale
    moves_y = np.ptp(y) > 1e-12 * scale
    low = ZERO_LINE_BINS * 2 * math.pi / t_record
    px = _oscillating(peaks(x, dt, n=n_lines, method=method), low, "x") if moves_x else None
    py = _oscillating(peaks(y, dt, n=n_lines, method=method), low, "y") if moves_y else None
    meta.update(lines_x=px, lines_y=py)
    if px is None or py is None:  # planar motion along an axis
        return Modulation(
            sigma_x=None if px is None else float(px.frequency[0]),
            sigma_x_side=None,
            sigma_y=None if py is None else float(py.frequency[0]),
            sigma_y_side=None,
            delta_sigma=None,
            zeta_x=None if px is None else 0.0,
            zeta_y=None if py is None else 0.0,
            period=None,
            source="numerics",
            meta=meta,
        )
    sx, sy = float(px.frequency[0]), float(py.frequency[0])
    ds = sy - sx
    meta.update(h_x=float(px.amplitude[0]), h_y=float(py.amplitude[0]))
    if abs(ds) < ZERO_DELTA_SIGMA:
        return Modulation(
            sigma_x=sx,
            sigma_x_side=None,
            sigma_y=sy,
            sigma_y_side=None,
            delta_sigma=ds,
            zeta_x=0.0,
            zeta_y=0.0,
            period=None,
            source="numerics",
            meta=meta,
        )
    period = math.pi / abs(ds)
    if t_record < 2 * period:
        warnings.warn(
            f"the record (t_max = {t_record:g}) holds fewer than two modulation periods "
            f"(T ≈ {period:.4g}); side lines may be unresolved. Use t_max >= {6 * period:.4g}.",
            ModulationWarning,
            stacklevel=stacklevel,
        )
    spacing = 2 * abs(ds)
    kx = _side(px, 0, 2 * sy - sx, spacing)
    ky = _side(py, 0, 2 * sx - sy, spacing)
    zx = None if kx is None else _signed_ratio(px, kx, 0)
    zy = None if ky is None else _signed_ratio(py, ky, 0)
    if kx is not None:
        meta["h_x_side"] = float(px.amplitude[kx])
    if ky is not None:
        meta["h_y_side"] = float(py.amplitude[ky])
    return Modulation(
        sigma_x=sx,
        sigma_x_side=None if kx is None else float(px.frequency[kx]),
        sigma_y=sy,
        sigma_y_side=None if ky is None else float(py.frequency[ky]),
        delta_sigma=ds,
        zeta_x=zx,
        zeta_y=zy,
        period=period,
        source="numerics",
        meta=meta,
    )
