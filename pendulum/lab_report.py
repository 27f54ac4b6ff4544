"""The lab's results as tables: HTML in a notebook, aligned text in a terminal.

Presentation only: each function takes a result of
:func:`pendulum.experiment.analyse` or :mod:`pendulum.lab` and returns a
:class:`pendulum.tables.Table` (``print`` it, or let a notebook show it).

* :func:`report` — a measurement: κ, T in seconds, damping, Q, the lines, the
  tilt and the release, each ± its error.
* :func:`comparison` — :func:`pendulum.lab.compare` row by row.
* :func:`budget` — :func:`pendulum.lab.error_budget` with each step's share.
"""

from __future__ import annotations

import math

from . import paper
from .lab import BUDGET_STEPS, Budget, Comparison
from .labels import FIELD_SYMBOLS
from .records import Modulation
from .tables import Table, format_value, table

__all__ = ["report", "comparison", "budget", "plus_minus"]


def plus_minus(value, error, digits: int = 4, unit: str = "") -> str:
    """``"43.14 ± 0.17 s"``: the value rounded to its error's second significant digit.

    ``"—"`` for a missing value; without an error, ``digits`` significant digits.
    """
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if error is not None and math.isfinite(error) and error > 0 and math.isfinite(value):
        decimals = max(0, 1 - math.floor(math.log10(error)))
        text = f"{value:.{decimals}f} ± {error:.{decimals}f}"
    else:
        text = format_value(value, digits)
    return f"{text} {unit}".rstrip()


def report(measurement: Modulation, *, caption: str | None = None) -> Table:
    """A measurement from :func:`pendulum.experiment.analyse` as a readable table.

    Rows: κ (with the slow flow that corrected it), the modulation period T in
    seconds and in units of ``1/ω_y``, the damping rate and the quality factor
    Q, the lines σ_x, σ_y, Δσ (dimensionless, units of ``ω_y``), the modulation
    depths, the camera's tilt, the release amplitudes, the record's length in
    modulation periods and the tracking noise. Errors are one standard error
    from the record itself (``meta["error_method"]``).
    """
    if not isinstance(measurement, Modulation) or measurement.source != "experiment":
        raise ValueError(
            "measurement must be the Modulation that pendulum.experiment.analyse returns; got "
            f"{type(measurement).__name__}"
        )
    m = measurement.meta
    err = m.get("errors", {})
    rows = []

    def add(quantity, value, error=None, unit="", note=""):
        rows.append([quantity, plus_minus(value, error, unit=unit), note])

    add("κ", m.get("kappa"), m.get("kappa_error"), note=m.get("kappa_note", ""))
    add("T", m.get("period_s"), err.get("period_s"), "s", f"{m.get('n_periods', 0):.1f} periods")
    add("T ω_y", measurement.period, err.get("period"), note="dimensionless")
    d = m.get("damping")
    add("damping", d, m.get("errors", {}).get("damping"), note="amplitude ∝ exp(−damping ω_y t)")
    q_err = None
    if d and err.get("damping"):
        q_err = err["damping"] / (2 * d * d)
    add("Q", m.get("quality_factor"), q_err, note="1/(2 damping)")
    for k in ("sigma_x", "sigma_y", "delta_sigma"):
        add(FIELD_SYMBOLS[k], getattr(measurement, k), err.get(k), note="units of ω_y")
    for k in ("zeta_x", "zeta_y"):
        add(FIELD_SYMBOLS[k], getattr(measurement, k))
    rot = m.get("rotation")
    rot_err = m.get("rotation_error")
    add("camera tilt", None if rot is None else math.degrees(rot),
        None if rot_err is None else math.degrees(rot_err), "°",
        m.get("rotation_method", ""))  # fmt: skip
    rel = m.get("release") or (None, None)
    add("release x0", None if rel[0] is None else rel[0] * m["length"], unit="m",
        note="from the first swings")  # fmt: skip
    add("release y0", None if rel[1] is None else rel[1] * m["length"], unit="m")
    noise = m.get("noise_m", {})
    if noise:
        add("tracking noise", 1000 * max(noise.values()), unit="mm", note="from the spectrum")
    cap = caption or (
        f"Measurement: l = {m['length']:g} m, g = {m['g']:g} m/s², {m['duration_s']:.0f} s "
        f"filmed; errors: {m.get('error_method', '—')}"
    )
    return table(rows, ["quantity", "value ± error", "note"], caption=cap)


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
        ["source", "T (s)", "vs measured", "in error bars", "note"],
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
