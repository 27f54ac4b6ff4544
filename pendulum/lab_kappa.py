"""κ from the record's own model, and an error budget that covers the truth.

:func:`pendulum.experiment.analyse` measures the lines of a filmed record.
A slow flow evaluated at one amplitude (the record's rms amplitude) turns
them into κ well only while the amplitude hardly changes; on the records
students film (releases of 0.1–0.2 of the length, amplitudes that decay over
tens of minutes) it is biased by 10–20 %. This module fits κ by **direct
simulation** instead:

* :func:`fit_kappa` simulates the record's own model — released from rest at
  the measured release amplitudes, with the measured damping, on the chosen
  surface (the sphere by default) and with the rod (the ``exact`` model, 3-D
  rod on the sphere) — over the frames the record covers, measures the
  simulation with the same spectral analysis as the data, and adjusts κ (by
  the secant method) until the simulated ratio ``Δσ/σ_y`` equals the measured
  one. Whatever the analysis does to a decaying, large-amplitude record it does
  to the simulation too, so its bias cancels; the ratio of two measured
  frequencies does not depend on the length or on ``g``.
* :func:`kappa_budget` gives κ's error as a budget of independent parts, each
  propagated through the model: the tracking noise (a parametric bootstrap:
  the fitted simulation with the measured noise added, analysed again), the
  scatter over sub-windows where the record is long enough, the release
  estimate, the decay rate, the rod's mass ratio γ over :data:`GAMMA_RANGE`
  unless it is given, the reduction of the rod to 2-D, and the fit's own
  convergence.

The accuracy of the fit itself is that of the simulation and of the secant
iteration (:data:`FIT_RTOL`), far below the budget's other parts; the
coverage study (:mod:`pendulum.studies.lab_coverage`) checks the whole on
seeded synthetic records.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "GAMMA_RANGE",
    "BOOTSTRAP",
    "FIT_RTOL",
    "KappaFit",
    "fit_kappa",
    "record_model",
    "kappa_budget",
    "window_scatter",
    "refine_release",
    "BUDGET_PARTS",
]

#: Range of the rod-to-bob mass ratio γ assumed when the user does not give it.
GAMMA_RANGE = (0.0, 0.3)
#: Realisations of the parametric bootstrap (the tracking-noise part).
BOOTSTRAP = 6
#: Relative tolerance on κ of the secant iteration of :func:`fit_kappa`.
FIT_RTOL = 1e-4
#: Samples per unit time (``1/ω_y``) of the simulations of the fit: NAFF's
#: frequencies of a clean signal do not depend on the sampling once the lines
#: are resolved.
_FIT_SAMPLING = 4.0
#: Integrator tolerance of the fit's simulations.
_FIT_TOL = 1e-12
#: The budget's parts, in the order they are reported: (key, what it is).
BUDGET_PARTS = (
    ("noise", "tracking noise (parametric bootstrap)"),
    ("windows", "scatter over sub-windows of the record"),
    ("release", "release amplitudes estimated from the first swings"),
    ("decay", "decay rate of the amplitude"),
    ("gamma", "rod-to-bob mass ratio γ not given"),
    ("model", "the rod in 3-D against its 2-D reduction"),
    ("fit", "convergence of the fit"),
)


def record_model(model: str, gamma: float | None) -> str:
    """The simulation model of a record: the surface ``model`` with or without the rod.

    ``"sphere"`` with a rod (``gamma`` a number) is ``"exact"`` (3-D rod on
    the sphere), without it (``gamma=None``) the 2-D ``"sphere"``; likewise
    ``"reduced"`` is ``"rod"`` or ``"reduced"`` (the paraboloid).
    """
    if gamma is None:
        return model
    return {"sphere": "exact", "reduced": "rod"}[model]


@dataclass(frozen=True)
class KappaFit:
    """The result of :func:`fit_kappa`.

    Attributes
    ----------
    kappa : float
        κ of the record's model (the rod's κ when there is a rod).
    ratio : float
        The measured ``|Δσ|/σ_y`` that the simulation reproduces.
    slope : float
        ``d(ratio)/dκ`` of the model at the fitted κ (from the last secant step).
    model : str
        The simulation model (:func:`record_model`).
    evaluations : int
        Simulations run.
    step : float
        Size of the last secant step in κ: the fit's convergence.
    """

    kappa: float
    ratio: float
    slope: float
    model: str
    evaluations: int
    step: float


def _simulate_record(kappa, release, damping, shift, duration, model, gamma, dt=None):
    """The model's record over the filmed span: ``(tau, x, y)`` from the first frame.

    The last few runs are cached (the budget's parts reuse the fitted run);
    the arrays are read-only.
    """
    key = (float(kappa), tuple(map(float, release)), float(damping), float(shift),
           float(duration), model, None if gamma is None else float(gamma), dt)  # fmt: skip
    if key in _RUNS:
        return _RUNS[key]
    out = _run(*key)
    for a in out:
        a.flags.writeable = False
    _RUNS[key] = out
    while len(_RUNS) > 4:
        _RUNS.pop(next(iter(_RUNS)))
    return out


_RUNS: dict = {}


def _run(kappa, release, damping, shift, duration, model, gamma, dt):
    from .simulation import simulate

    step = 1.0 / _FIT_SAMPLING if dt is None else dt
    t_max = shift + duration
    n = int(math.ceil(t_max / step)) + 1
    kw = {} if gamma is None else {"gamma": max(float(gamma), 1e-6)}
    tr = simulate(kappa, release[0], release[1], t_max=t_max, n=n, model=model,
                  damping=damping, tol=_FIT_TOL, **kw)  # fmt: skip
    keep = tr.t >= shift - 1e-9
    tau = tr.t[keep] - tr.t[keep][0]
    return tau, tr.x[keep], tr.y[keep]


def _ratio(tau, x, y, n_lines, method):
    from .experiment import _lines

    num = _lines(tau, x - x.mean(), y - y.mean(), n_lines, method, float(tau[1] - tau[0]))
    if num.delta_sigma is None or num.sigma_y is None:
        return None, num
    return abs(num.delta_sigma) / num.sigma_y, num


def fit_kappa(ratio, release, damping, shift, duration, *, start, model="sphere",
              gamma=0.1, n_lines=6, method="naff", slope=None) -> KappaFit:  # fmt: skip
    """κ for which the record's model has the measured ``|Δσ|/σ_y``.

    Parameters
    ----------
    ratio : float
        Measured ``|Δσ|/σ_y`` of the record (``> 0``).
    release : (float, float)
        Release amplitudes ``(x0, y0)``, units of ``l``.
    damping : float
        Dimensionless amplitude decay rate (as in :func:`pendulum.simulate`).
    shift, duration : float
        Time from release to the first frame and the record's span, units of
        ``1/ω_y``.
    start : float
        First guess of κ (the slow flow at the rms amplitude is a good one).
    model : {"sphere", "reduced"}
        The surface; with ``gamma`` a number the 3-D rod is simulated too.
    gamma : float or None
        Rod-to-bob mass ratio, or None for a 2-D apparatus.
    n_lines, method
        As in :func:`pendulum.experiment.analyse`.
    slope : float, optional
        ``d(ratio)/dκ`` if known (a refit after :func:`refine_release`): the
        first step is then a Newton step.

    Returns
    -------
    KappaFit

    Raises
    ------
    ValueError
        If the model shows no modulation near the guess or the iteration
        leaves ``0 < κ < 0.5``.
    """
    sim_model = record_model(model, gamma)

    def f(k):
        r, _ = _ratio(*_simulate_record(k, release, damping, shift, duration, sim_model, gamma),
                      n_lines, method)  # fmt: skip
        if r is None:
            raise ValueError(
                f"the {sim_model} model released at ({release[0]:.3g}, {release[1]:.3g}) shows "
                f"no modulation at kappa = {k:.4g}: kappa cannot be fitted"
            )
        return r - ratio

    a = float(start) if start and start > 0 else 2 * ratio
    fa = f(a)
    if slope is not None and math.isfinite(slope) and slope > 0:
        step = fa / slope  # a Newton step with a known slope
        if abs(step) <= FIT_RTOL * a:
            return KappaFit(float(a), float(ratio), float(slope), sim_model, 1,
                            abs(step))  # fmt: skip
        b = a - step
    else:
        b = 1.03 * a
    fb = f(b)
    evaluations = 2
    for _ in range(10):
        if fb == fa:
            break
        c = b - fb * (b - a) / (fb - fa)
        if not 0 < c < 0.5:
            raise ValueError(
                f"the fit of kappa left 0 < kappa < 0.5 (at {c:.4g}): the {sim_model} model "
                f"does not reproduce the measured Δσ/σ_y = {ratio:.4g}; check --length and the "
                "release"
            )
        a, fa, b = b, fb, c
        fb = f(b)
        evaluations += 1
        if abs(b - a) <= FIT_RTOL * abs(b):
            break
    slope = (fb - fa) / (b - a) if b != a else float("nan")
    return KappaFit(float(b), float(ratio), float(slope), sim_model, evaluations, abs(b - a))


def refine_release(fit, release, measured, *, damping, shift, duration, gamma, auto_rotation,
                   n_lines=6, method="naff") -> tuple[tuple[float, float], float]:  # fmt: skip
    """Release amplitudes that the record's pipeline would measure as ``measured``.

    The release is read off the first swings of the record after turning it
    by the estimated tilt; both steps have small biases on a record that
    exchanges energy and decays (a line's side line beats within the fitted
    swings; the tilt estimate leans with the decay). The fitted model, released
    at ``release`` with no tilt, is put through the same steps
    (:func:`pendulum.experiment.estimate_rotation` when the tilt was
    estimated, then :func:`pendulum.experiment.release_amplitudes`); the
    difference between what they give and ``release`` is the pipeline's bias,
    and the returned release is ``release + (measured − what the model gives)``.

    Returns ``(release, tilt_bias)``: the refined release and the tilt the
    estimator finds on the untilted model (radians; 0 when the tilt was given),
    to be taken off the record's estimated tilt.
    """
    from .experiment import _turn, estimate_rotation, release_amplitudes

    tau, x, y = _simulate_record(fit.kappa, release, damping, shift, duration, fit.model, gamma)
    x, y = x - x.mean(), y - y.mean()
    rot = 0.0
    if auto_rotation:
        rot, _ = estimate_rotation(tau, x, y, damping=damping, n_lines=n_lines, method=method)
        x, y = _turn(x, y, rot)
    _, num = _ratio(tau, x, y, n_lines, method)
    seen = release_amplitudes(tau, x, y, num, damping=damping, shift=shift)
    out = tuple(float(r + (m - s)) for r, m, s in zip(release, measured, seen, strict=True))
    return out, float(rot)


def _bootstrap(fit, release, damping, shift, duration, dt, gamma, noise, n_lines, method, seed):
    """Scatter of κ and T over the fitted model with the measured noise added."""
    tau, x, y = _simulate_record(fit.kappa, release, damping, shift, duration, fit.model, gamma)
    r0, num0 = _ratio(tau, x, y, n_lines, method)
    rng = np.random.default_rng(seed)
    # White noise of deviation s on N samples gives a line the same error as
    # s sqrt(N'/N) on N' samples: the run at the fit's sampling stands for the record.
    thin = math.sqrt((tau[1] - tau[0]) / dt)
    ks, ts = [], []
    for _ in range(BOOTSTRAP):
        xb = x + rng.normal(0.0, noise[0] * thin, len(x))
        yb = y + rng.normal(0.0, noise[1] * thin, len(y))
        r, num = _ratio(tau, xb, yb, n_lines, method)
        if r is None or r0 is None:
            continue
        ks.append(fit.kappa + (r - r0) / fit.slope)
        ts.append(num.period)
    if len(ks) < 2:
        return float("nan"), float("nan")
    return float(np.std(ks, ddof=1)), float(np.std(ts, ddof=1))


def window_scatter(fit, rows, *, release, damping, shift, duration, gamma, n_lines=6,
                   method="naff") -> dict[str, float]:  # fmt: skip
    """Standard errors from the sub-windows, measured against the fitted model.

    On a decaying record the lines drift from window to window as the
    amplitude falls; that drift is the model's, not an error. Each window of
    the record (``rows``: its span ``t0, t1`` in ``1/ω_y`` from the first frame
    and its measured ``sigma_x``, ``sigma_y``, ``delta_sigma``, ``period``) is
    compared with the same window of the fitted simulation; the scatter of
    the differences, times ``sqrt(window/record)``, is the standard error of
    the whole record's value. κ's is the scatter of ``Δratio / slope``.
    """
    if len(rows) < 2:
        return {}
    tau, x, y = _simulate_record(fit.kappa, release, damping, shift, duration, fit.model, gamma)
    diffs: dict[str, list[float]] = {}
    width = float(np.mean([r["t1"] - r["t0"] for r in rows]))
    for r in rows:
        m = (tau >= r["t0"]) & (tau <= r["t1"])
        if m.sum() < 16:
            continue
        ratio_sim, num = _ratio(tau[m] - tau[m][0], x[m], y[m], min(n_lines, 4), method)
        for k in ("sigma_x", "sigma_y", "delta_sigma", "period"):
            v, ref = r.get(k), getattr(num, k)
            if v is not None and ref is not None:
                diffs.setdefault(k, []).append(float(v) - float(ref))
        if ratio_sim is not None and r.get("delta_sigma") and r.get("sigma_y"):
            ratio = abs(r["delta_sigma"]) / r["sigma_y"]
            diffs.setdefault("kappa", []).append((ratio - ratio_sim) / fit.slope)
    scale = math.sqrt(width / duration)
    return {k: float(np.std(v, ddof=1) * scale) for k, v in diffs.items() if len(v) >= 2}


def _slowflow_kappa(ratio, release, damping, shift, duration, model, gamma):
    """κ from the slow flow at the record's rms amplitude (the old estimate; for slopes)."""
    from .experiment import _rms_decay, infer_kappa

    rms = _rms_decay(damping, shift, shift + duration)
    return infer_kappa(ratio, 1.0, release[0] * rms, release[1] * rms, model=model,
                       gamma=gamma)  # fmt: skip


def kappa_budget(fit, *, release, release_error, damping, damping_error, shift, duration, dt,
                 model, gamma, gamma_range, noise, window_error, n_lines=6, method="naff",
                 seed=0) -> tuple[dict[str, float], float, float]:  # fmt: skip
    """κ's error budget: one standard error per part of :data:`BUDGET_PARTS`.

    The parts are independent and add in quadrature. The release and decay
    parts use the slopes of the slow flow at the record's rms amplitude
    (``∂κ/∂x0``, ``∂κ/∂y0``, ``∂κ/∂damping``, by finite differences), which
    carry the fitted model's dependence on those inputs to a few per cent of
    the slopes themselves; the ``gamma`` part is half the spread of κ over
    ``gamma_range`` at the measured detuning (:func:`pendulum.experiment.
    kappa_from_detuning`); the ``model`` part is the change of κ if the rod
    is reduced to 2-D (one simulation of the 2-D surface model at the rod's
    detuning); ``noise`` is the parametric bootstrap.

    Returns
    -------
    (dict, float, float)
        The parts (absolute, in κ; missing parts are absent), their sum in
        quadrature, and the bootstrap's standard error of the modulation
        period T (units of ``1/ω_y``; NaN if it failed).
    """
    from .experiment import kappa_2d_from_kappa, kappa_from_detuning

    parts: dict[str, float] = {}
    sd, period_sd = _bootstrap(fit, release, damping, shift, duration, dt, gamma, noise, n_lines,
                       method, seed)  # fmt: skip
    if math.isfinite(sd):
        parts["noise"] = sd
    if window_error is not None and math.isfinite(window_error):
        parts["windows"] = float(window_error)
    try:
        base = _slowflow_kappa(fit.ratio, release, damping, shift, duration, model, gamma)
        scale = fit.kappa / base  # the slow flow's slopes, scaled to the fitted κ
        rel = 0.0
        for i in (0, 1):
            h = 0.01 * release[i]
            moved = list(release)
            moved[i] += h
            dk = (_slowflow_kappa(fit.ratio, moved, damping, shift, duration, model, gamma)
                  - base) / h * scale  # fmt: skip
            rel += (dk * release_error[i]) ** 2
        parts["release"] = math.sqrt(rel)
        if math.isfinite(damping_error) and damping_error > 0:
            h = max(0.05 * abs(damping), 1e-6)
            dk = (_slowflow_kappa(fit.ratio, release, damping + h, shift, duration, model, gamma)
                  - base) / h * scale  # fmt: skip
            parts["decay"] = abs(dk) * damping_error
    except ValueError:
        pass
    if gamma is not None and gamma_range is not None:
        k2 = kappa_2d_from_kappa(fit.kappa, gamma)
        lo, hi = (kappa_from_detuning(k2, g) for g in gamma_range)
        parts["gamma"] = abs(hi - lo) / 2
    if gamma is not None:
        k2 = kappa_2d_from_kappa(fit.kappa, gamma)
        r2, _ = _ratio(*_simulate_record(k2, release, damping, shift, duration, model, None),
                       n_lines, method)  # fmt: skip
        if r2 is not None and math.isfinite(fit.slope) and fit.slope:
            parts["model"] = abs(r2 - fit.ratio) / abs(fit.slope)
    parts["fit"] = fit.step
    total = math.sqrt(sum(v * v for v in parts.values()))
    return parts, total, period_sd
