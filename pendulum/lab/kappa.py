"""κ of a filmed pendulum: from a slow flow, from the record's own model, and its error budget.

:func:`pendulum.lab.analyse` measures the lines of a filmed record. Two ways turn
them into κ:

* :func:`infer_kappa` inverts a resonant slow flow evaluated at one amplitude
  (the record's rms amplitude); :func:`kappa_from_detuning` and
  :func:`kappa_2d_from_kappa` convert between the 2-D models' κ and the rod's.
  That is good only while the amplitude hardly changes; on the records
  students film (releases of 0.1–0.2 of the length, amplitudes that decay over
  tens of minutes) it is biased by 10–20 %. It is the first guess, and the
  quick look of ``windows=0``.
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
coverage study (:mod:`pendulum.lab.coverage`) checks the whole on
seeded synthetic records.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..params import check_finite, check_positive
from ..simulation import DEFAULT_GAMMA
from .lines import estimate_rotation, measure_lines, release_amplitudes, rms_decay, turn

__all__ = [
    "KAPPA_MODELS",
    "KAPPA_MAX",
    "infer_kappa",
    "kappa_from_detuning",
    "kappa_2d_from_kappa",
    "slowflow_predict",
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


#: Slow flows :func:`infer_kappa` can correct the frequencies with: the model's
#: name and the theory registry's name of its resonant slow flow.
KAPPA_MODELS = {"sphere": "slowflow-sphere", "reduced": "slowflow"}
#: Largest κ :func:`infer_kappa` searches.
KAPPA_MAX = 0.5


def slowflow_predict(model: str):
    """The predict function of a model's resonant slow flow, from the theory registry."""
    from .. import theory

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
    predict = slowflow_predict(model)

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
    from ..simulation import simulate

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
    num = measure_lines(tau, x - x.mean(), y - y.mean(), n_lines, method, float(tau[1] - tau[0]))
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
        As in :func:`pendulum.lab.analyse`.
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
    (:func:`pendulum.lab.lines.estimate_rotation` when the tilt was
    estimated, then :func:`pendulum.lab.lines.release_amplitudes`); the
    difference between what they give and ``release`` is the pipeline's bias,
    and the returned release is ``release + (measured − what the model gives)``.

    Returns ``(release, tilt_bias)``: the refined release and the tilt the
    estimator finds on the untilted model (radians; 0 when the tilt was given),
    to be taken off the record's estimated tilt.
    """
    tau, x, y = _simulate_record(fit.kappa, release, damping, shift, duration, fit.model, gamma)
    x, y = x - x.mean(), y - y.mean()
    rot = 0.0
    if auto_rotation:
        rot, _ = estimate_rotation(tau, x, y, damping=damping, n_lines=n_lines, method=method)
        x, y = turn(x, y, rot)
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
    rms = rms_decay(damping, shift, shift + duration)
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
    ``gamma_range`` at the measured detuning (:func:`kappa_from_detuning`);
    the ``model`` part is the change of κ if the rod is reduced to 2-D (one
    simulation of the 2-D surface model at the rod's detuning); ``noise`` is the
    parametric bootstrap.

    Returns
    -------
    (dict, float, float)
        The parts (absolute, in κ; missing parts are absent), their sum in
        quadrature, and the bootstrap's standard error of the modulation
        period T (units of ``1/ω_y``; NaN if it failed).
    """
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
