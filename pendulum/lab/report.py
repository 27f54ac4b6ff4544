"""The lab's results as tables: HTML in a notebook, aligned text in a terminal.

Presentation only: each function takes a result of
:func:`pendulum.lab.analyse` or :mod:`pendulum.lab` and returns a
:class:`pendulum.tables.Table` (``print`` it, or let a notebook show it).

* :func:`summary` — the result in plain words, with the verdict and the next step.
* :func:`report` — a measurement: κ, T in seconds, damping, Q, the lines, the
  tilt and the release, each ± its error.
* :func:`budget_parts` — κ's error budget, part by part.
* :func:`comparison` — :func:`pendulum.lab.compare` row by row.
* :func:`budget` — :func:`pendulum.lab.error_budget` with each step's share.
"""

from __future__ import annotations

import math

from .. import paper
from ..labels import FIELD_SYMBOLS
from ..tables import Table, format_value, table
from .result import MeasuredModulation
from .verdicts import BUDGET_STEPS, Budget, Comparison

__all__ = ["report", "summary", "budget_parts", "comparison", "budget", "plus_minus", "ADVICE"]


def plus_minus(value, error, *, digits: int = 4, unit: str = "") -> str:
    """``"43.14 ± 0.17 s"``: the value rounded to its error's second significant digit.

    ``"—"`` for a missing value; without an error, ``digits`` significant digits.
    """
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if error is not None and math.isfinite(error) and error > 0 and math.isfinite(value):
        decimals = max(0, 1 - math.floor(math.log10(error)))
        text = f"{value:.{decimals}f} ± {error:.{decimals}f}"
    else:
        text = format_value(value, digits=digits)
    return f"{text} {unit}".rstrip()


def _check(measurement) -> None:
    if not isinstance(measurement, MeasuredModulation):
        raise ValueError(
            "measurement must be the MeasuredModulation that pendulum.lab.analyse "
            f"returns; got {type(measurement).__name__}"
        )


def report(measurement: MeasuredModulation, *, caption: str | None = None) -> Table:
    """A measurement from :func:`pendulum.lab.analyse` as a readable table.

    Rows: κ (and how it was found), the modulation period T in seconds and in
    units of ``1/ω_y``, the damping rate and the quality factor Q, the lines
    σ_x, σ_y, Δσ (dimensionless, units of ``ω_y``), the modulation depths, the
    camera's tilt, the release amplitudes (units of ``l``, as every table of
    the lab), the record's length in modulation periods and the tracking
    noise. Errors are one standard error (``error_method``; κ's from its
    budget, :func:`budget_parts`).
    """
    _check(measurement)
    m = measurement
    err = m.errors
    rows = []

    def add(quantity, value, error=None, unit="", note=""):
        rows.append([quantity, plus_minus(value, error, unit=unit), note])

    add("κ", m.kappa, m.kappa_error, note=m.kappa_note)
    add("T", m.period_s, err.get("period_s"), "s",
        "" if m.n_periods is None else f"{m.n_periods:.1f} periods")  # fmt: skip
    add("T ω_y", m.period, err.get("period"), note="dimensionless")
    d = m.damping
    add("damping", d, err.get("damping"), note="amplitude ∝ exp(−damping ω_y t)")
    q_err = None
    if d and err.get("damping"):
        q_err = err["damping"] / (2 * d * d)
    add("Q", m.quality_factor, q_err, note="1/(2 damping)")
    for k in ("sigma_x", "sigma_y", "delta_sigma"):
        add(FIELD_SYMBOLS[k], getattr(m, k), err.get(k), note="units of ω_y")
    for k in ("zeta_x", "zeta_y"):
        add(FIELD_SYMBOLS[k], getattr(m, k))
    add("camera tilt", math.degrees(m.rotation),
        None if m.rotation_error is None else math.degrees(m.rotation_error), "°",
        m.rotation_method)  # fmt: skip
    for i, c in enumerate(("x0", "y0")):
        add(f"release {c}", m.release[i], m.release_error[i], "l",
            f"{100 * m.release[i] * m.length:.1f} cm; from the first swings")  # fmt: skip
    if m.noise_m:
        add("tracking noise", 1000 * max(m.noise_m.values()), unit="mm", note="from the spectrum")
    cap = caption or (
        f"Measurement: l = {m.length:g} m, g = {m.g:g} m/s², {m.duration_s:.0f} s "
        f"filmed; errors: {m.error_method or '—'}"
    )
    return table(rows, ["quantity", "value ± error", "note"], caption=cap)


def budget_parts(measurement: MeasuredModulation, *, caption: str | None = None) -> Table:
    """κ's error budget (:func:`pendulum.lab.kappa.kappa_budget`) part by part."""
    from .kappa import BUDGET_PARTS

    _check(measurement)
    m = measurement
    rows = []
    total = m.kappa_error or 0.0
    for key, what in BUDGET_PARTS:
        v = m.kappa_budget.get(key)
        if v is None:
            continue
        share = None if not total else f"{100 * (v / total) ** 2:.0f} %"
        rows.append([what, v, None if not m.kappa else f"{100 * v / m.kappa:.2f} %", share])
    rows.append(["total (in quadrature)", m.kappa_error,
                 None if not (m.kappa and total) else f"{100 * total / m.kappa:.2f} %",
                 "100 %"])  # fmt: skip
    cap = caption or "κ's error budget: one standard error per part, added in quadrature"
    return table(rows, ["part", "error in κ", "relative to κ", "share of the variance"],
                 caption=cap, digits=2)  # fmt: skip


#: What to do about the largest part of κ's error, by part.
ADVICE = {
    "noise": "track the bob more precisely (a sharper film, a marker on the bob)",
    "windows": "film longer",
    "release": "film from the moment of release and give the release time (--t-release)",
    "decay": "film longer, so that the decay of the amplitude is measured better",
    "gamma": "weigh the rod and the bob and pass their mass ratio (--gamma)",
    "model": "use a stiffer rod or a smaller release, so that the rod's 3-D motion matters less",
    "fit": "the fit did not converge well: report this record",
}


def _longer_film(m: MeasuredModulation) -> float | None:
    """Extra seconds of film that halve κ's error, if the statistical parts can do it.

    The statistical parts (tracking noise, sub-windows) of a frequency fall
    as the record's length to the power −3/2; the others do not change.
    """
    if not m.kappa_error:
        return None
    stat = sum(m.kappa_budget.get(k, 0.0) ** 2 for k in ("noise", "windows"))
    fixed = m.kappa_error**2 - stat
    target = (m.kappa_error / 2) ** 2
    if stat <= 0 or fixed >= target:
        return None
    factor = (stat / (target - fixed)) ** (1 / 3)  # (D'/D)^3 = stat / remaining
    return (factor - 1) * m.duration_s


def summary(measurement: MeasuredModulation, *, comparison: Comparison | None = None) -> str:
    """The result in plain words: κ ± error, T ± error, whether the film is long enough,
    the verdict against the theories and the next step.

    Parameters
    ----------
    measurement : MeasuredModulation
        From :func:`pendulum.lab.analyse`.
    comparison : Comparison, optional
        From :func:`pendulum.lab.compare`, for the verdict.

    Returns
    -------
    str
        A few short lines for a terminal or a notebook.
    """
    _check(measurement)
    m = measurement
    out = []
    if m.kappa is not None:
        rel = "" if not m.kappa_error else f" ({100 * m.kappa_error / m.kappa:.1f} %)"
        out.append(f"Your pendulum's coupling is κ = {plus_minus(m.kappa, m.kappa_error)}{rel}.")
    else:
        out.append(f"κ could not be measured: {m.kappa_note or 'no modulation seen'}.")
    if m.period_s is not None:
        out.append(
            f"The swing turns from one direction to the other and back every "
            f"T = {plus_minus(m.period_s, m.errors.get('period_s'), unit='s')} "
            f"(the modulation period); your film spans {m.n_periods:.1f} of them."
        )
        if m.n_periods is not None and m.n_periods < 3:
            more = (3 - m.n_periods) * m.period_s / 60
            out.append(
                f"That is short: 3 periods or more give a reliable κ; film about "
                f"{math.ceil(more)} more minute(s)."
            )
        else:
            out.append("That is long enough for a reliable κ (3 periods or more).")
    if comparison is not None:
        verdicts = []
        for r in comparison.rows[1:]:
            if r.relative is None:
                continue
            within = r.n_sigma is not None and abs(r.n_sigma) <= 2
            verdicts.append(f"{r.label} {100 * r.relative:+.1f} % "
                            f"({'agrees' if within else 'outside the error bar'})")  # fmt: skip
        if verdicts:
            out.append(
                "Theories against your T, at your κ and release: "
                + "; ".join(verdicts)
                + ". The paper's formulas hold for small releases only (chapter 8)."
            )
    for flag in m.flags:
        out.append(f"Note: {flag}.")
    if m.kappa_budget:
        extra = _longer_film(m)
        if extra is not None:
            out.append(
                f"Next step: film {math.ceil(extra / 60)} more minute(s) to halve the error."
            )
        else:
            key = max(m.kappa_budget, key=lambda k: m.kappa_budget[k])
            out.append(
                f"Next step: the largest part of the error is the {_part(key)}; to reduce it, "
                f"{ADVICE.get(key, 'see the budget below')}."
            )
    return "\n".join(out)


def _part(key: str) -> str:
    from .kappa import BUDGET_PARTS

    text = dict(BUDGET_PARTS).get(key, key)
    return text[4:] if text.startswith("the ") else text


def comparison(result: Comparison, *, caption: str | None = None) -> Table:
    """:func:`pendulum.lab.compare` as a table: T from each source against the measurement."""
    if not isinstance(result, Comparison):
        raise ValueError(f"result must be a pendulum.lab.Comparison; got {type(result).__name__}")
    rows = []
    for r in result.rows:
        rel = None if r.relative is None else f"{100 * r.relative:+.2f} %"
        ns = None if r.n_sigma is None else f"{r.n_sigma:+.1f}"
        label = r.label
        if r.source == "multiscale":
            label = f"{r.label}, {paper.eq('eq:T')}"
        rows.append([label, r.period_s, rel, ns, r.note])
    a, b = result.amplitudes
    cap = caption or (
        f"T at the fitted κ = {result.kappa:.4g}, amplitudes x0 = {a:.3g}, y0 = {b:.3g} "
        "(units of l, the rms amplitude of the record)"
    )
    return table(
        rows,
        ["source", "T (s)", "(source − measured)/measured", "in error bars", "note"],
        caption=cap,
    )


def budget(result: Budget, *, caption: str | None = None) -> Table:
    """:func:`pendulum.lab.error_budget` as a table: T per step, and each step's share."""
    if not isinstance(result, Budget):
        raise ValueError(f"result must be a pendulum.lab.Budget; got {type(result).__name__}")
    headers = ["κ, x0, y0"]
    for _src, what, _ in BUDGET_STEPS:
        headers.append(f"T: {what}")
    for _src, _, drop in BUDGET_STEPS[1:]:
        headers.append(f"share: {drop}")
    headers.append("T: slow flow on the sphere")
    rows = []
    for r in result.rows:
        row = [f"{r.kappa:g}, {r.x0:g}, {r.y0:g}"]
        row += [r.periods.get(src) for src, _, _ in BUDGET_STEPS]
        row += [
            None if r.shares.get(src) is None else f"{100 * r.shares[src]:+.1f} %"
            for src, _, _ in BUDGET_STEPS[1:]
        ]
        row.append(r.periods.get("slowflow-sphere"))
        rows.append(row)
    cap = caption or (
        f"Modulation period T (units of 1/ω_y) from each step of idealisation, γ = "
        f"{result.gamma:g}; a share is (T after the step − T before it)/T of the exact model"
    )
    return table(rows, headers, caption=cap)
