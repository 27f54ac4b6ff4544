"""Measured data: from a filmed pendulum to the paper's quantities.

For students who build the apparatus (IYPT 2018 Problem 11, "Azimuthal-radial
pendulum"), film it and track the bob, for instance with Tracker. The result
is a table of times in seconds and positions ``x, y`` in metres (or in pixels
with a scale). :func:`analyse` turns it into the same
:class:`~pendulum.records.Modulation` record that :func:`pendulum.modulation`
measures from a simulation and that the theories predict
(:func:`pendulum.multiscale.predict`, :func:`pendulum.slowflow.predict`), so
that a measurement compares with them field by field.

:func:`analyse` runs named steps, each in the module that owns it: the record
checked and evenly sampled (:mod:`pendulum.lab.sampling`); the camera's offset
removed, its tilt estimated and undone, the damping and the lines measured
(:mod:`pendulum.lab.lines`); κ fitted by simulating the record's own model, with
its error budget (:mod:`pendulum.lab.kappa`); the statistical errors from
sub-windows of the record (here). :func:`record` gives the record as the analysis
saw it, :func:`amplitude_envelope` its amplitudes over time. Tracker files load
with :func:`pendulum.lab.load_csv`; fake records come from
:func:`pendulum.lab.synthetic_measurement`.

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
fitted by simulating the decaying record itself (:mod:`pendulum.lab.kappa`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..params import check_finite
from ..records import Modulation, Trajectory
from ..simulation import DEFAULT_GAMMA
from .kappa import (
    GAMMA_RANGE,
    KAPPA_MODELS,
    fit_kappa,
    infer_kappa,
    kappa_2d_from_kappa,
    kappa_budget,
    kappa_from_detuning,
    refine_release,
    slowflow_predict,
    window_scatter,
)
from .lines import (
    damping_rate,
    estimate_rotation,
    release_amplitudes,
    release_errors,
    rephase,
    rms_decay,
    significant_lines,
    turn,
)
from .result import MeasuredModulation
from .sampling import as_array, check_record, check_units, resample_even

__all__ = ["analyse", "record", "amplitude_envelope", "MIN_SWINGS"]

#: Fewest swings (periods ``2π/ω_y``) a record must span before any analysis.
MIN_SWINGS = 20


# =================================================================== analyse
def analyse(
    t,
    x,
    y,
    length: float,
    *,
    g: float = 9.81,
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
        :func:`~pendulum.lab.lines.estimate_rotation`); the lower-frequency line is x. With one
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
        amplitude-dependent shifts when κ is inferred (:func:`~pendulum.lab.kappa.infer_kappa`):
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
        not known (default :data:`pendulum.lab.kappa.GAMMA_RANGE`); pass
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
        record's settings; see :class:`~pendulum.lab.MeasuredModulation`.
        ``meta`` holds the spectral line tables only.

    Raises
    ------
    ValueError
        For invalid input, naming the parameter and its valid range; for a
        record too short or too coarsely sampled, saying what to film.

    Notes
    -----
    Steps: (1) validation; (2) even sampling: times within
    :data:`~pendulum.lab.sampling.UNIFORM_TOLERANCE` of a frame interval of an even grid are taken
    as even (printed times are rounded); otherwise both coordinates are
    interpolated by cubic splines onto an even grid at the median step, and
    ``sampling`` says so; gaps over a quarter swing are refused;
    (3) ``x, y`` times ``scale``, minus their means, rotated by ``rotate``;
    (4) dimensionless: ``t ω_y``, ``x/l``, ``y/l``; (5) the damping rate from
    the running mean of ``x² + y²`` over :data:`~pendulum.lab.lines.DAMPING_WINDOW_SWINGS`
    swings; (6) the lines and fields by :func:`pendulum.modulation` at the
    record's own sampling (no decimation, which would fold noise in);
    (7) significance: the noise level of each component is read off its
    spectrum away from the pendulum's lines; a component whose main line is
    not :data:`~pendulum.lab.lines.SIGNIFICANCE` times above it is not swinging (a planar swing
    seen with tracking noise) and is analysed as zero, as
    :func:`pendulum.modulation` does for motion along an axis; a side line
    below it gives ``None`` for that side line and its ζ.

    Tracking noise adds its variance to ``x² + y²``; at a millimetre on a
    metre-long pendulum swinging by centimetres the bias of the damping
    estimate is negligible.


    Examples
    --------
    >>> from pendulum.lab import analyse, synthetic_measurement
    >>> m = synthetic_measurement(0.05, 0.05, 0.1, length=1.0, duration_s=300, seed=1)
    >>> mod = analyse(m.t, m.x, m.y, length=1.0)
    >>> round(mod.period_s)
    43
    """
    t, x, y, length, g, scale, rotate, t_release, min_periods = check_record(
        t, x, y, length, g, scale, rotate, t_release, min_periods
    )
    n_lines = _check_lines(method, n_lines)
    w = _Work(length=length, g=g, scale=scale, rotate=rotate, t_release=t_release,
              n_lines=n_lines, method=method, model=model, windows=windows,
              gamma_range=gamma_range, n_input=len(t))  # fmt: skip
    t = _from_first_frame(w, t)
    _check_film(w, t, x, y)
    w.gamma = _check_model(model, gamma, windows)
    _camera_record(w, t, x, y)
    _damping_and_tilt(w)
    _lines_and_length(w, min_periods)
    _release_and_first_kappa(w, t)
    _window_statistics(w)
    _kappa_by_simulation(w)
    return _result(w)


@dataclass
class _Work:
    """What the steps of :func:`analyse` hand on to each other (one record's analysis).

    The settings come first; each step fills in the fields after them.
    """

    length: float
    g: float
    scale: float
    rotate: float | str
    t_release: float | None  # as given, on the clock of t
    n_lines: int
    method: str
    model: str
    windows: int
    gamma_range: tuple[float, float] | None
    n_input: int
    gamma: float | None = None
    since_first: float | None = None  # the release time from the first frame (s)
    length_flag: str | None = None
    omega_y: float = math.nan
    duration_s: float = math.nan
    max_step: float = math.nan
    # the camera's record, evenly sampled and dimensionless
    tau: np.ndarray | None = None
    xc: np.ndarray | None = None
    yc: np.ndarray | None = None
    dt: float = math.nan
    dt_s: float = math.nan
    note: dict = field(default_factory=dict)
    offset: tuple[float, float] = (0.0, 0.0)
    # in the rod's axes
    damping: float = 0.0
    damping_err: float = math.nan
    rotation: float = 0.0
    rotation_method: str = ""
    rotation_error: float | None = None
    xd: np.ndarray | None = None
    yd: np.ndarray | None = None
    num: Modulation | None = None
    values: dict = field(default_factory=dict)
    dropped_lines: list = field(default_factory=list)
    floor: dict = field(default_factory=dict)
    duration: float = math.nan
    # release, errors and κ
    shift: float = 0.0
    t_mid: float = 0.0
    release: tuple[float, float] = (0.0, 0.0)
    release_err: tuple[float, float] = (0.0, 0.0)
    rms: float = 1.0
    noise_m: dict = field(default_factory=dict)
    kappa_sf: float | None = None
    kappa_note: str = ""
    errors: dict = field(default_factory=dict)
    error_method: str = ""
    window_rows: list = field(default_factory=list)
    flags: list = field(default_factory=list)
    kappa: float | None = None
    kappa_error: float | None = None
    budget: dict = field(default_factory=dict)
    kappa_method: str = ""


def _check_lines(method, n_lines) -> int:
    if method not in ("naff", "fft"):
        raise ValueError(f"method must be 'naff' or 'fft'; got {method!r}")
    if isinstance(n_lines, bool) or not isinstance(n_lines, (int, np.integer)) or n_lines < 2:
        raise ValueError(f"n_lines must be an integer >= 2; got {n_lines!r}")
    return int(n_lines)


def _from_first_frame(w: _Work, t: np.ndarray) -> np.ndarray:
    """Times from the first frame (an absolute clock, t ≈ 1.7e9 s, loses no digits)."""
    if w.t_release is not None:
        w.since_first = w.t_release - t[0]
    return t - t[0]


def _check_film(w: _Work, t, x, y) -> None:
    """Refuse a film too short or too coarsely sampled for its pendulum, saying what to film."""
    length = w.length
    w.length_flag = check_units(t, x, y, length, w.g, w.scale)
    omega_y = w.omega_y = math.sqrt(w.g / length)
    swing_s = 2 * math.pi / omega_y

    duration_s = w.duration_s = float(t[-1] - t[0])
    if duration_s < MIN_SWINGS * swing_s:
        raise ValueError(
            f"t spans {duration_s:.4g} s, fewer than {MIN_SWINGS} swings of a "
            f"{length:g} m pendulum ({MIN_SWINGS * swing_s:.4g} s); a modulation analysis needs "
            "several modulation periods: film for minutes, not seconds"
        )
    w.max_step = float(np.max(np.diff(t)))
    if np.median(np.diff(t)) * omega_y > 1.0:
        raise ValueError(
            f"the frame interval ({np.median(np.diff(t)):.4g} s) is too long for a "
            f"{length:g} m pendulum: it must satisfy dt <= 1/ω_y = {1 / omega_y:.4g} s "
            f"(film at {omega_y:.3g} frames per second or more)"
        )


def _check_model(model, gamma, windows) -> float | None:
    """The κ model's options: the surface, the rod's mass ratio, the sub-windows."""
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
    return gamma


def _camera_record(w: _Work, t, x, y) -> None:
    """Even sampling, metres, the offset removed, dimensionless: still in the camera's axes."""
    grid, xs, ys, w.dt_s, w.note = resample_even(t, x, y, w.omega_y)
    xs, ys = xs * w.scale, ys * w.scale
    w.offset = (float(np.mean(xs)), float(np.mean(ys)))
    size = max(1.0, float(np.max(np.abs(xs))), float(np.max(np.abs(ys))))
    if max(float(np.ptp(xs)), float(np.ptp(ys))) <= 1e-9 * size:
        raise ValueError("x and y are constant: the bob never moves, nothing to analyse")
    xs, ys = xs - w.offset[0], ys - w.offset[1]
    w.tau = (grid - grid[0]) * w.omega_y
    w.dt = float(w.tau[1] - w.tau[0])
    w.xc, w.yc = xs / w.length, ys / w.length  # camera axes, dimensionless


def _damping_and_tilt(w: _Work) -> None:
    """The decay rate (the same in every frame of axes), then the turn onto the rod's axes."""
    w.damping, w.damping_err = damping_rate(w.tau, w.xc, w.yc, 2 * math.pi)
    if not math.isfinite(w.damping):
        w.damping, w.damping_err = 0.0, float("nan")
    if w.rotate == "auto":
        w.rotation, w.rotation_method = estimate_rotation(
            w.tau, w.xc, w.yc, damping=w.damping, n_lines=w.n_lines, method=w.method
        )
    else:
        w.rotation, w.rotation_method = w.rotate, "given"
    w.xd, w.yd = turn(w.xc, w.yc, w.rotation)


def _lines_and_length(w: _Work, min_periods: float) -> None:
    """The record's significant lines, and a refusal if it spans too few periods."""
    try:
        w.num, w.values, w.dropped_lines, w.floor = significant_lines(
            w.tau, w.xd, w.yd, w.n_lines, w.method
        )
    except (IndexError, ZeroDivisionError, FloatingPointError) as exc:  # e.g. a chirp
        raise ValueError(
            f"the record's spectrum has no clear lines ({type(exc).__name__}: {exc}): is it a "
            "pendulum swinging freely? Check the track (--track, --columns) and the units"
        ) from None
    bad = [k for k, v in w.values.items() if v is not None and not math.isfinite(v)]
    if bad:
        raise ValueError(
            f"the record's spectrum gives non-finite {', '.join(bad)}: no clear lines; check the "
            "track (--track, --columns) and that the bob swings freely"
        )
    num, omega_y = w.num, w.omega_y
    duration = w.duration = float(w.tau[-1])
    if num.period is not None and duration < min_periods * num.period:
        raise ValueError(
            f"the record spans {w.duration_s:.4g} s, {duration / num.period:.2g} modulation "
            f"periods (T ≈ {num.period / omega_y:.4g} s); at least min_periods = "
            f"{min_periods:g} are needed (about 6 for per-mille frequencies): film for at "
            f"least {min_periods * num.period / omega_y:.4g} s"
        )


def _release_and_first_kappa(w: _Work, t) -> None:
    """ζ's sign referred to the release, the release amplitudes, κ from the slow flow."""
    w.shift = 0.0 if w.since_first is None else (t[0] - w.since_first) * w.omega_y
    if w.shift:
        zx, zy = rephase(w.num, w.shift)
        w.values["zeta_x"] = None if w.values["zeta_x"] is None else zx
        w.values["zeta_y"] = None if w.values["zeta_y"] is None else zy
    w.t_mid = w.shift + w.duration / 2
    w.release = release_amplitudes(w.tau, w.xd, w.yd, w.num, damping=w.damping, shift=w.shift)
    w.rms = rms_decay(w.damping, w.shift, w.shift + w.duration)
    w.kappa_sf, w.kappa_note = _kappa_or_none(w.num, w.release, w.rms, w.model, w.gamma)
    w.noise_m = {c: w.floor[c] * math.sqrt(len(w.tau) / 6) * w.length for c in ("x", "y")}


def _window_statistics(w: _Work) -> None:
    """Statistical errors from sub-windows of the record, and the release's errors."""
    w.errors, w.error_method = _window_errors(
        w.tau, w.xc, w.yc, w.rotate, w.rotation, w.windows, w.n_lines, w.method, w.model,
        w.gamma, w.shift, w.release, w.num, w.omega_y, w.damping, w.damping_err, w.kappa_sf,
        w.rms, windows_out=w.window_rows,
    )  # fmt: skip
    w.flags = [] if w.length_flag is None else [w.length_flag]
    if w.error_method.startswith("none: record too short"):
        w.flags.append(
            "the record is too short for sub-windows: the statistical error comes from a "
            "parametric bootstrap only"
        )
    w.rotation_error = w.errors.get("rotation")
    w.release_err = release_errors(
        w.tau, w.xd, w.yd, w.num, w.release, damping=w.damping, shift=w.shift,
        rotation_error=w.rotation_error if w.rotate == "auto" else None,
        noise=(w.noise_m["x"] / w.length, w.noise_m["y"] / w.length),
    )  # fmt: skip


def _kappa_by_simulation(w: _Work) -> None:
    """κ fitted by simulating the record's own model, and its error budget.

    With ``windows=0`` κ is the slow flow's quick estimate, with no error bar.
    """
    num = w.num
    ratio = None
    if num.delta_sigma is not None and num.sigma_y is not None and min(w.release) > 0:
        ratio = abs(num.delta_sigma) / num.sigma_y
    if ratio is None:
        return
    if w.windows == 0:
        w.kappa = w.kappa_sf  # windows=0: the quick estimate, no fit and no error bar
        w.kappa_method = "slow flow at the rms amplitude (windows=0: no fit, no error bar)"
        return
    damping = max(0.0, w.damping)
    common = {"gamma": w.gamma, "n_lines": w.n_lines, "method": w.method}
    span = {"damping": damping, "shift": w.shift, "duration": w.duration}
    try:
        fit = fit_kappa(ratio, w.release, damping, w.shift, w.duration, start=w.kappa_sf,
                        model=w.model, **common)  # fmt: skip
        measured_release = w.release
        w.release, tilt_bias = refine_release(fit, w.release, measured_release, **span,
                                              auto_rotation=w.rotate == "auto",
                                              **common)  # fmt: skip
        fit = fit_kappa(ratio, w.release, damping, w.shift, w.duration, start=fit.kappa,
                        slope=fit.slope, model=w.model, **common)  # fmt: skip
    except ValueError as exc:
        w.kappa_note = f"no kappa: {exc}"
        return
    w.kappa = fit.kappa
    if w.rotate == "auto" and tilt_bias:
        # the estimator's lean on this record's own model, taken off the tilt
        w.rotation = float(w.rotation - tilt_bias)
        if w.rotation_error is not None:
            w.rotation_error = math.hypot(w.rotation_error, 0.3 * tilt_bias)
            w.errors["rotation"] = w.rotation_error
        w.rotation_method += "; corrected by the estimator's lean on the fitted model"
    if w.window_rows:
        against = window_scatter(fit, w.window_rows, release=w.release, **span, **common)
        w.errors.update(against)
        if "period" in against:
            w.errors["period_s"] = against["period"] / w.omega_y
        w.error_method += "; each window against the same window of the fitted model"
    w.budget, w.kappa_error, period_sd = kappa_budget(
        fit, release=w.release, release_error=w.release_err, damping_error=w.damping_err,
        dt=w.dt, model=w.model, gamma_range=w.gamma_range,
        noise=(w.noise_m["x"] / w.length, w.noise_m["y"] / w.length),
        window_error=w.errors.get("kappa"), **span, **common,
    )  # fmt: skip
    if "period" not in w.errors and math.isfinite(period_sd):
        w.errors["period"] = period_sd
        w.errors["period_s"] = period_sd / w.omega_y
    w.errors["kappa"] = w.kappa_error
    w.kappa_method = (
        f"direct simulation of the {fit.model} model (released from rest at the "
        f"measured release, with the measured damping, over the filmed frames), "
        f"analysed like the record; {fit.evaluations} simulations, fit converged to "
        f"{fit.step:.1g}"
    )
    w.kappa_note = "fitted by simulating the record's own model"


def _result(w: _Work) -> MeasuredModulation:
    """The typed result: the fields of :func:`pendulum.modulation` and the lab's own."""
    num, values, omega_y, damping = w.num, w.values, w.omega_y, w.damping
    lines_meta = {
        k: num.meta[k] for k in ("lines_x", "lines_y", "h_x", "h_y", "h_x_side", "h_y_side")
        if k in num.meta
    }  # fmt: skip
    return MeasuredModulation(
        **values,
        source="experiment",
        meta=lines_meta,
        kappa=w.kappa,
        kappa_error=w.kappa_error,
        kappa_budget=w.budget,
        kappa_method=w.kappa_method,
        kappa_note=w.kappa_note,
        kappa_slowflow=w.kappa_sf,
        period_s=None if num.period is None else num.period / omega_y,
        n_periods=None if num.period is None else w.duration / num.period,
        errors=w.errors,
        error_method=w.error_method,
        length=w.length,
        g=w.g,
        omega_y=omega_y,
        scale=w.scale,
        rotate=w.rotate,
        rotation=float(w.rotation),
        rotation_error=w.rotation_error if w.rotate == "auto" else None,
        rotation_method=w.rotation_method,
        offset_m=w.offset,
        sampling=w.note["sampling"],
        resampled=w.note["resampled"],
        max_gap_s=w.note.get("max_gap_s"),
        n_input=w.n_input,
        n_samples=len(w.tau),
        max_step_s=w.max_step,
        dt=w.dt,
        dt_s=float(w.dt_s),
        duration=w.duration,
        duration_s=w.duration / omega_y,
        t_release=w.t_release,
        since_release_s=w.shift / omega_y,
        phase_reference="release" if w.since_first is not None else "first frame",
        frequencies_hz={
            k: (None if values[k] is None else values[k] * omega_y / (2 * math.pi))
            for k in ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side", "delta_sigma")
        },
        damping=damping,
        damping_error=w.damping_err,
        damping_per_s=damping * omega_y,
        decay_time_s=(1 / (damping * omega_y)) if damping > 0 else math.inf,
        quality_factor=(1 / (2 * damping)) if damping > 0 else math.inf,
        amplitude_factor_mid=math.exp(-damping * w.t_mid),
        amplitude_factor_rms=w.rms,
        release=w.release,
        release_error=w.release_err,
        model=w.model,
        gamma=w.gamma,
        gamma_range=None if w.gamma is None else w.gamma_range,
        noise_m=w.noise_m,
        insignificant=w.dropped_lines,
        method=w.method,
        flags=tuple(w.flags),
    )


# ============================================================ the steps' helpers
def _kappa_or_none(num, release, rms, model, gamma):
    """κ from the slow flow at the record's rms amplitude, or None and why not."""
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
        predict = slowflow_predict(model)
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
            dmp, _ = damping_rate(tt, xw, yw, 2 * math.pi)
            dmp = 0.0 if not math.isfinite(dmp) else dmp
            rot = rotation
            if rotate == "auto" and pair is not None:
                rot = estimate_rotation(tt, xw, yw, damping=dmp, lines=pair)[0]
            num, values, _, _ = significant_lines(tt, *turn(xw, yw, rot), min(n_lines, 4), method)
        except ValueError:
            continue
        kw = None
        if lin is not None and num.delta_sigma is not None and num.sigma_y is not None:
            rms = rms_decay(damping, shift + tau[m][0], shift + tau[m][-1])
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
    t, x, y = as_array("t", t), as_array("x", x), as_array("y", y)
    omega_y = m.omega_y
    grid, xs, ys, _, _ = resample_even(t, x, y, omega_y)
    xs, ys = xs * m.scale - m.offset_m[0], ys * m.scale - m.offset_m[1]
    xd, yd = turn(xs / m.length, ys / m.length, m.rotation)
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
