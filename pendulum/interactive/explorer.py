"""The explorer's computation: one setting of the controls, run through the package.

This is the workflow behind :class:`pendulum.interactive.Explorer` and the
chapter widgets; the widgets only draw what these functions return.

:func:`compute`
    Simulate one release, measure its modulation (:func:`pendulum.modulation`)
    and ask every theory of :mod:`pendulum.theory` for its prediction; never
    raises (the error is in the result). Returns an :class:`ExplorerResult`.
:func:`rod_slow_mode`
    The slow (azimuthal) normal-mode frequency of the 3-DOF ``rod`` model,
    measured by NAFF on a short small swing.
:func:`normal_modes`
    The small-oscillation frequencies at one κ and the Lissajous figure of the
    ``linear`` model over one precession period.
:func:`validity_errors`
    ``|q_theory / q_numerics − 1|`` over a grid of κ and α, from
    :func:`pendulum.studies.sweep`.

The record length follows the package's one policy,
:func:`pendulum.studies.record_length`, with the explorer's bounds
:data:`MIN_T_SPAN` and :data:`MAX_T_SPAN` (short enough for an update to be
quick).
"""

from __future__ import annotations

import functools
import math
import time
import warnings
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import spectral as _spectral
from ..params import Params, check_finite, check_positive, time_unit
from ..records import Modulation, Trajectory
from ..simulation import DEFAULT_GAMMA, simulate
from ..spectral import Spectrum, modulation, peaks, spectrum
from ..studies.policy import record_length, reference_period
from ..theory import NoPhysicalRoot
from ..theory import get as get_theory

__all__ = [
    "EXPLORER_MODELS",
    "EXPLORER_TOL",
    "MAX_T_SPAN",
    "MIN_T_SPAN",
    "FALLBACK_PERIOD",
    "NO_MODULATION",
    "BEST_PREDICTION",
    "Prediction",
    "ExplorerResult",
    "compute",
    "time_unit",
    "rod_slow_mode",
    "NormalModes",
    "normal_modes",
    "validity_errors",
]

#: The models the explorer offers, in order of fidelity.
EXPLORER_MODELS = ("linear", "reduced", "exact")
#: Integrator tolerance per model: far below what a picture or NAFF's T needs, and
#: loose enough to be fast. (heyoka's tolerance is absolute as well as relative, so
#: small swings need a tight one to pass simulate's energy-drift check.)
EXPLORER_TOL = {"linear": 1e-12, "reduced": 1e-12, "exact": 1e-9}
#: The explorer's bounds on the record length (units of 1/omega_y), for
#: :func:`pendulum.studies.record_length`: updates stay fast; the readout says
#: when the span was clipped. The exact model carries the rod's fast mode (about
#: 1/sqrt(gamma kappa)), which makes its integration much slower at small kappa.
MAX_T_SPAN = {"linear": 30000.0, "reduced": 30000.0, "exact": 8000.0}
MIN_T_SPAN = 300.0
#: Unit of the time span when no modulation period exists (κ = 0).
FALLBACK_PERIOD = 1000.0
#: :attr:`ExplorerResult.reference` when no theory predicts a modulation (κ = 0).
NO_MODULATION = f"no modulation predicted: a unit of {FALLBACK_PERIOD:g}"
#: The theories whose period is the unit of the time span, best first.
BEST_PREDICTION = ("slowflow", "multiscale")


@dataclass
class Prediction:
    """One theory's prediction and its status for the readout.

    ``status`` is ``"ok"``, ``"outside validity"`` (the paper's formulas have
    no physical root here) or ``"outside its domain (<reason>)"``.
    """

    source: str
    record: Modulation | None = None
    status: str = "ok"

    @property
    def label(self) -> str:
        """The theory's display label (:data:`pendulum.labels.SOURCE_LABELS`)."""
        return get_theory(self.source).label


def _predict(name: str, kappa: float, x0: float, y0: float) -> Prediction:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            rec = get_theory(name).predict(kappa, x0, y0)
    except NoPhysicalRoot:
        return Prediction(name, status="outside validity")
    except (ValueError, ArithmeticError) as exc:
        return Prediction(name, status=f"outside its domain ({exc})")
    return Prediction(name, record=rec)


def _overlay(kappa: float, x0: float, y0: float, t: np.ndarray):
    """The paper's ``x(t), y(t)`` (Eq. (45), ``eq:x & y final``) at ``t``, or None."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            tr = get_theory("multiscale").trajectory(kappa, x0, y0, t)
    except (ValueError, ArithmeticError):
        return None
    x, y = np.asarray(tr.x, float), np.asarray(tr.y, float)
    if x.shape != t.shape or not np.all(np.isfinite(x + y)):
        return None
    return x, y


@dataclass
class ExplorerResult:
    """Everything one explorer update computed (through the package) and shows.

    Attributes
    ----------
    inputs : dict
        The settings it ran with: ``kappa``, ``x0``, ``y0``, ``model``,
        ``n_periods``, ``damping``, ``length``, ``overlays``.
    trajectory : Trajectory or None
        The simulated motion (None when the setting was invalid).
    numerics : Modulation or None
        :func:`pendulum.modulation` of the trajectory.
    predictions : dict of str to Prediction
        ``"slowflow"`` and ``"multiscale"``, each with its record or status.
    spectra : dict of str to Spectrum
        :func:`pendulum.spectrum` of ``x`` and of ``y`` (for the figure).
    overlay : tuple of ndarray or None
        The paper's ``x(t), y(t)`` on the trajectory's times (when asked for
        and available).
    t_span, t_reference : float
        The simulated time and the period it is measured in.
    reference : str
        Which prediction ``t_reference`` came from.
    time_unit : float or None
        Seconds per unit of dimensionless time, ``sqrt(l/g)``.
    error : str or None
        Why the setting could not be run (shown in the widget).
    notes : list of str
        Non-fatal remarks (clipped span, warnings from the analysis...).
    timings : dict
        Seconds spent in each stage.
    """

    inputs: dict[str, Any]
    trajectory: Trajectory | None = None
    numerics: Modulation | None = None
    predictions: dict[str, Prediction] = field(default_factory=dict)
    spectra: dict[str, Spectrum] = field(default_factory=dict)
    overlay: tuple[np.ndarray, np.ndarray] | None = None
    t_span: float | None = None
    t_reference: float | None = None
    reference: str = ""
    time_unit: float | None = None
    error: str | None = None
    notes: list[str] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def modulated(self) -> bool:
        """Whether ``t_reference`` is a predicted modulation period (not κ = 0's time unit)."""
        return self.reference != NO_MODULATION

    def seconds(self, t: float | None) -> float | None:
        """Dimensionless time ``t`` in seconds (``t·sqrt(l/g)``), or None."""
        if t is None or self.time_unit is None:
            return None
        return float(t) * self.time_unit

    def values(self) -> dict[str, Any]:
        """The numbers of the readout, by name (for tests and scripts)."""
        out: dict[str, Any] = {
            "x0": self.inputs["x0"],
            "y0": self.inputs["y0"],
            "t_span": self.t_span,
            "error": self.error,
        }
        recs = {"numerics": self.numerics}
        recs.update({k: p.record for k, p in self.predictions.items()})
        for src, rec in recs.items():
            for name, attr in (
                ("T", "period"),
                ("zeta_x", "zeta_x"),
                ("sigma_x", "sigma_x"),
                ("sigma_y", "sigma_y"),
                ("delta_sigma", "delta_sigma"),
            ):
                out[f"{name}_{src}"] = None if rec is None else getattr(rec, attr)
            out[f"T_{src}_s"] = self.seconds(out[f"T_{src}"])
        for src, p in self.predictions.items():
            out[f"status_{src}"] = p.status
        return out


def _measure(traj: Trajectory, damping: float, res: ExplorerResult) -> Modulation | None:
    """``modulation(traj)``; a damped record too long for it is measured on its usable start.

    :func:`pendulum.modulation` refuses a record over which the amplitude decays
    by more than ``exp(-MAX_DECAY)``; the explorer then measures the first
    ``MAX_DECAY / damping`` of it if that holds two modulation periods, and
    otherwise shows the motion without numerical lines, saying why.
    """
    try:
        return modulation(traj)
    except ValueError as exc:
        if not damping:
            raise
        t_use = getattr(_spectral, "MAX_DECAY", 1.0) / damping
        if t_use < 2 * (res.t_reference or math.inf) or t_use >= traj.t_max:
            res.notes.append(f"numerics: no lines measured ({exc})")
            return None
        res.notes.append(
            f"numerics measured over t = 0 … {t_use:.4g}, where damping β = {damping:g} lets "
            "the amplitude decay by at most a factor e"
        )
        return modulation(traj.window(0.0, t_use))


def _reference(predictions: dict[str, Prediction], kappa: float) -> tuple[float, str]:
    """The unit of the time span: the best predicted T, and where it came from.

    Slow flow, else the paper's formulas, else the small-amplitude estimate of
    :func:`pendulum.studies.reference_period` (the linear normal modes), else
    :data:`FALLBACK_PERIOD` (κ = 0: no modulation).
    """
    for name in BEST_PREDICTION:
        p = predictions.get(name)
        rec = p.record if p is not None else None
        if rec is not None and rec.period is not None and math.isfinite(rec.period):
            return float(rec.period), get_theory(name).label
    ref = reference_period(None, kappa)
    if ref is not None:
        return ref, "linear normal modes"
    return FALLBACK_PERIOD, NO_MODULATION


def compute(
    kappa: float,
    x0: float,
    y0: float,
    *,
    model: str = "reduced",
    n_periods: float = 4.0,
    damping: float = 0.0,
    length: float = 1.0,
    backend: str = "auto",
    tol: float | None = None,
    overlays: bool = True,
) -> ExplorerResult:
    """Run one explorer setting through the package; never raises.

    Parameters
    ----------
    kappa : float
        Coupling coefficient, ``0 <= kappa < 1``.
    x0, y0 : float
        Release point from rest (any point the model accepts: on an axis, or
        with negative coordinates).
    model : {"linear", "reduced", "exact"}
    n_periods : float
        Record length in units of the predicted modulation period.
    damping : float
        Viscous damping rate of the bob.
    length : float
        String length in metres, for the times in seconds.
    backend : str
        Passed to :func:`pendulum.simulate`.
    tol : float, optional
        Integrator tolerance; default :data:`EXPLORER_TOL` of the model.
    overlays : bool
        Also sample the paper's ``x(t), y(t)`` on the record's times.

    Returns
    -------
    ExplorerResult
        Invalid input ends up in ``result.error`` with the package's own message.
    """
    inputs = dict(
        kappa=kappa,
        x0=x0,
        y0=y0,
        model=model,
        n_periods=n_periods,
        damping=damping,
        length=length,
        overlays=overlays,
    )
    res = ExplorerResult(inputs=inputs)
    tick = time.perf_counter()
    try:
        if model not in EXPLORER_MODELS:
            raise ValueError(f"model must be one of {EXPLORER_MODELS}; got {model!r}")
        kappa, x0, y0 = (check_finite(n, v) for n, v in (("kappa", kappa), ("x0", x0), ("y0", y0)))
        n_periods = check_positive("n_periods", n_periods)
        res.time_unit = time_unit(length)
        # validate the release before asking the theories (the model's own message)
        simulate(kappa, x0, y0, 1.0, n=2, model=model, backend=backend, damping=damping)
        res.predictions = {name: _predict(name, kappa, x0, y0) for name in BEST_PREDICTION}
        res.timings["theory"] = time.perf_counter() - tick

        ref, src = _reference(res.predictions, kappa)
        res.t_reference, res.reference = ref, src
        t_cap = MAX_T_SPAN[model]
        span = n_periods * ref
        res.t_span = record_length(ref, kappa, n_periods=n_periods, t_min=MIN_T_SPAN, t_cap=t_cap)
        if span > t_cap:
            res.notes.append(
                f"time span clipped to t = {t_cap:g} ({t_cap / ref:.3g} T) to keep updates fast"
            )
        elif span < MIN_T_SPAN:
            res.notes.append(f"time span raised to t = {MIN_T_SPAN:g} for the spectral analysis")

        tol = EXPLORER_TOL[model] if tol is None else tol
        t0 = time.perf_counter()
        res.trajectory = traj = simulate(
            kappa, x0, y0, res.t_span, model=model, backend=backend, tol=tol, damping=damping
        )
        res.timings["simulate"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            res.numerics = _measure(traj, damping, res)
        res.notes.extend(str(w.message) for w in caught)
        res.timings["modulation"] = time.perf_counter() - t0
        res.spectra = {c: spectrum(traj, component=c) for c in ("x", "y")}
        if overlays:
            res.overlay = _overlay(kappa, x0, y0, traj.t)
        if damping:
            res.notes.append(
                "with damping the predictions (for the conservative equations) are shown "
                "for reference only"
            )
    except Exception as exc:  # shown in the widget; never a traceback
        res.error = str(exc) if isinstance(exc, ValueError) else f"{type(exc).__name__}: {exc}"
    res.timings["compute"] = time.perf_counter() - tick
    return res


# ------------------------------------------------------------ normal modes
#: Release amplitude of :func:`rod_slow_mode`: small, yet large enough for
#: simulate's energy-drift check.
ROD_AMPLITUDE = 0.01


@functools.lru_cache(maxsize=256)
def _rod_slow_mode(kappa: float, gamma: float, t_max: float) -> float:
    tr = simulate(kappa, ROD_AMPLITUDE, 0.0, t_max, model="rod", gamma=gamma, tol=1e-12)
    return float(peaks(tr.x, tr.dt, n=1).frequency[0])


def rod_slow_mode(kappa: float, *, gamma: float = DEFAULT_GAMMA, t_max: float = 300.0) -> float:
    """The slow (azimuthal) mode ``ω_x/ω_y`` of the 3-DOF ``rod`` model, measured.

    NAFF's main line of ``x(t)`` for a small release along ``x``
    (:data:`ROD_AMPLITUDE`) over ``t_max``. Cached per ``(kappa, gamma, t_max)``.
    """
    kappa = round(check_finite("kappa", kappa), 6)
    return _rod_slow_mode(kappa, check_finite("gamma", gamma), check_positive("t_max", t_max))


@dataclass(frozen=True)
class NormalModes:
    """The small-oscillation frequencies at one κ (``eq:two omegas``, units of ``omega_y``).

    Attributes
    ----------
    kappa, gamma : float
    omega_x : float
        The slow azimuthal mode to first order, ``sqrt(1 − κ)``.
    omega_x_measured : float
        The same, measured in the ``rod`` model (:func:`rod_slow_mode`).
    omega_X : float
        The rod's own fast mode ``1/sqrt(κ)``.
    t_precession : float
        ``π/(1 − ω_x)``: the Lissajous figure returns mirrored after it.
    t_precession_s : float
        The same in seconds for a 1 m string.
    lissajous : Trajectory
        The ``linear`` model released from ``(a, a)``, ``a`` =
        :data:`ROD_AMPLITUDE`, over ``t_precession``.
    """

    kappa: float
    gamma: float
    omega_x: float
    omega_x_measured: float
    omega_X: float
    t_precession: float
    t_precession_s: float
    lissajous: Trajectory


def normal_modes(kappa: float, *, gamma: float = DEFAULT_GAMMA) -> NormalModes:
    """The normal modes at ``kappa`` (``0 < kappa < 1``), first order and measured."""
    p = Params.from_dimensionless(kappa, gamma=gamma)
    wx = p.omega_x / p.omega_y
    t_prec = math.pi / (1 - wx)
    n = int(min(max(20 * t_prec, 400), 40000))  # smooth curves at any κ
    amp = ROD_AMPLITUDE
    tr = simulate(kappa, amp, amp, t_prec, n=n, model="linear", tol=EXPLORER_TOL["linear"])
    return NormalModes(
        kappa=float(kappa),
        gamma=float(gamma),
        omega_x=wx,
        omega_x_measured=rod_slow_mode(kappa, gamma=gamma),
        omega_X=p.omega_X / p.omega_y,
        t_precession=t_prec,
        t_precession_s=float(p.seconds(t_prec)),
        lissajous=tr,
    )


# ---------------------------------------------------------------- validity
def validity_errors(
    kappas, alphas, *, ratio: float = 2.0, quantity: str = "period", n_periods: float = 6.0
):
    """``|q_theory / q_numerics − 1|`` of each theory at the points ``(κ, α)``.

    The release is ``x0 = α``, ``y0 = ratio·α`` in the reduced model;
    ``kappas`` and ``alphas`` broadcast. Every number comes from
    :func:`pendulum.studies.sweep`.

    Returns
    -------
    errors : dict of str to ndarray
        ``"multiscale"`` and ``"slowflow"``, of the broadcast shape; NaN where
        the theory has no prediction.
    table : SweepTable
    """
    from ..studies import sweep

    k, a = np.broadcast_arrays(np.asarray(kappas, float), np.asarray(alphas, float))
    table = sweep(
        k.ravel(), a.ravel(), ratio * a.ravel(), theories=BEST_PREDICTION[::-1], n_periods=n_periods
    )
    errors = {
        src: np.abs(table.relative_error(quantity, src)).reshape(k.shape)
        for src in BEST_PREDICTION[::-1]
    }
    return errors, table
