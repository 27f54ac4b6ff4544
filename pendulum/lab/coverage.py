"""Do the lab's error bars cover the truth? A coverage study on seeded synthetic records.

Each record is made with :func:`pendulum.lab.synthetic_measurement`
from the ``exact`` model (3-D rod on the sphere) — the records students film:
κ from 0.005 to 0.05, releases up to ``(0.1, 0.2)`` of the length, amplitudes
that e-fold in 10 to 60 minutes, films of 6 to 20 minutes, camera tilts of
either sign up to 5°, 0.5 to 2 mm of tracking noise, a rod mass ratio γ the
analysis does not know — and analysed by :func:`pendulum.lab.analyse`
with its defaults, as a student would. The study reports, per record, the
found κ, its error bar and the *pull* ``(κ_found − κ_true) / error``.

The issue's targets (:data:`TARGETS`): the truth within 2 error bars in at
least 90 % of the records, within 3 in all; where a record spans at least 3
modulation periods, an error bar at most 8 % of κ.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass

import numpy as np

from .analysis import analyse
from .synthetic import synthetic_measurement

__all__ = [
    "RANGES",
    "TARGETS",
    "STORED",
    "CoverageRecord",
    "Coverage",
    "draw_records",
    "coverage",
    "summarise",
    "stored",
]

#: The ranges the records are drawn from (uniform unless said otherwise).
RANGES = {
    "kappa": (0.005, 0.05),  # log-uniform
    "x0": (0.03, 0.1),  # units of l
    "y0_over_x0": (1.5, 2.0),  # so y0 <= 0.2
    "efold_min": (10.0, 60.0),  # amplitude e-folding time, minutes
    "film_min": (6.0, 20.0),
    "tilt_deg": (-5.0, 5.0),
    "noise_mm": (0.5, 2.0),
    "length_m": (0.7, 1.5),
    "gamma": (0.02, 0.3),  # the rod's true mass ratio, not told to the analysis
}
#: The pass marks: fraction within 2σ, whether all within 3σ, largest relative
#: error bar where a record spans at least 3 modulation periods.
TARGETS = {"within_2": 0.9, "within_3": 1.0, "max_error_3_periods": 0.08}
#: Fewest modulation periods a drawn record must span (the analysis needs 2).
MIN_DRAWN_PERIODS = 2.5
#: Frame rate of the synthetic films.
FPS = 30.0
#: The full study as computed by ``benchmarks/bench_lab_coverage.py --write`` and shipped
#: in :mod:`pendulum.data` (chapter 8 draws it; a test recomputes its first records).
STORED = "lab_coverage.json"


@dataclass(frozen=True)
class CoverageRecord:
    """One synthetic record and what the analysis found.

    Attributes
    ----------
    settings : dict
        What :func:`draw_records` drew (the truth).
    kappa, kappa_error : float or None
        The analysis's κ and error bar (None if it gave none).
    n_periods : float or None
        Modulation periods the record spans.
    pull : float or None
        ``(kappa − settings["kappa"]) / kappa_error``.
    relative_error : float or None
        ``kappa_error / settings["kappa"]``.
    budget : dict
        The error budget's parts.
    note : str
        Why a value is missing.
    """

    settings: dict
    kappa: float | None
    kappa_error: float | None
    n_periods: float | None
    pull: float | None
    relative_error: float | None
    budget: dict
    note: str = ""


@dataclass(frozen=True)
class Coverage:
    """The result of :func:`coverage`.

    Attributes
    ----------
    records : tuple of CoverageRecord
    within_2, within_3 : float
        Fraction of the records whose truth lies within 2 (3) error bars (a
        record without an error bar counts as outside).
    max_error_3_periods : float or None
        Largest ``kappa_error / kappa`` among the records spanning at least 3
        modulation periods.
    passed : bool
        Whether every target of :data:`TARGETS` is met.
    seconds : float
        Wall time.
    """

    records: tuple[CoverageRecord, ...]
    within_2: float
    within_3: float
    max_error_3_periods: float | None
    passed: bool
    seconds: float

    def to_json(self) -> dict:
        """The study as plain JSON-ready data (:func:`stored` reads it back)."""
        return {
            "records": [
                {
                    "settings": r.settings,
                    "kappa": r.kappa,
                    "kappa_error": r.kappa_error,
                    "n_periods": r.n_periods,
                    "pull": r.pull,
                    "relative_error": r.relative_error,
                    "budget": r.budget,
                    "note": r.note,
                }
                for r in self.records
            ],  # fmt: skip
            "seconds": self.seconds,
        }


def _expected_periods(kappa, x0, y0, film_s, length, g=9.81):
    from ..theory import get

    try:
        T = get("slowflow-sphere").predict(kappa, x0, y0).period
    except (ValueError, ArithmeticError):
        return 0.0
    return 0.0 if not T else film_s * math.sqrt(g / length) / T


def draw_records(n_records: int, *, seed: int = 2026) -> list[dict]:
    """``n_records`` record settings drawn from :data:`RANGES` by a seeded generator.

    A draw whose record would span fewer than :data:`MIN_DRAWN_PERIODS`
    modulation periods (by the sphere's slow flow at the release) is drawn
    again; the sequence depends only on ``seed``, so record ``k`` of a study
    of ``n_records`` is record ``k`` of any longer one.
    """
    if isinstance(n_records, bool) or not isinstance(n_records, (int, np.integer)) or n_records < 1:
        raise ValueError(f"n_records must be an integer >= 1; got {n_records!r}")
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n_records:
        lo, hi = RANGES["kappa"]
        kappa = float(math.exp(rng.uniform(math.log(lo), math.log(hi))))
        x0 = float(rng.uniform(*RANGES["x0"]))
        y0 = float(x0 * rng.uniform(*RANGES["y0_over_x0"]))
        efold = float(rng.uniform(*RANGES["efold_min"]))
        film = float(rng.uniform(*RANGES["film_min"]))
        tilt = float(rng.uniform(*RANGES["tilt_deg"]))
        noise = float(rng.uniform(*RANGES["noise_mm"]))
        length = float(rng.uniform(*RANGES["length_m"]))
        gamma = float(rng.uniform(*RANGES["gamma"]))
        rec_seed = int(rng.integers(0, 2**31))
        if _expected_periods(kappa, x0, y0, 60 * film, length) < MIN_DRAWN_PERIODS:
            continue
        out.append(dict(kappa=kappa, x0=x0, y0=y0, efold_min=efold, film_min=film,
                        tilt_deg=tilt, noise_mm=noise, length_m=length, gamma=gamma,
                        seed=rec_seed))  # fmt: skip
    return out


def _one(s: dict) -> CoverageRecord:
    omega_y = math.sqrt(9.81 / s["length_m"])
    m = synthetic_measurement(
        s["kappa"], s["x0"], s["y0"], length=s["length_m"], duration_s=60 * s["film_min"],
        fps=FPS, noise=1e-3 * s["noise_mm"], damping=1 / (60 * s["efold_min"] * omega_y),
        seed=s["seed"], rotate=math.radians(s["tilt_deg"]), model="exact", gamma=s["gamma"],
    )  # fmt: skip
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            mod = analyse(m.t, m.x, m.y, length=s["length_m"], t_release=m.t_release)
    except ValueError as exc:
        return CoverageRecord(s, None, None, None, None, None, {}, str(exc))
    if mod.kappa is None or not mod.kappa_error:
        return CoverageRecord(s, mod.kappa, mod.kappa_error, mod.n_periods, None, None,
                              dict(mod.kappa_budget), mod.kappa_note)  # fmt: skip
    pull = (mod.kappa - s["kappa"]) / mod.kappa_error
    return CoverageRecord(s, mod.kappa, mod.kappa_error, mod.n_periods, float(pull),
                          mod.kappa_error / s["kappa"], dict(mod.kappa_budget))  # fmt: skip


def coverage(*, n_records: int = 30, seed: int = 2026, progress: bool = False) -> Coverage:
    """Analyse ``n_records`` seeded synthetic records and count how often the error bar covers κ.

    Parameters
    ----------
    n_records : int
        Records (the first ``n_records`` of :func:`draw_records` with ``seed``).
    seed : int
        Seed of the draw.
    progress : bool
        Show a progress bar (each record takes several seconds).

    Returns
    -------
    Coverage
    """
    from ..progress import track

    start = time.perf_counter()
    records = tuple(_one(s) for s in track(draw_records(n_records, seed=seed), enabled=progress,
                                            desc="coverage study", unit="record"))  # fmt: skip
    return summarise(records, seconds=time.perf_counter() - start)


def summarise(records, *, seconds: float = 0.0) -> Coverage:
    """The :class:`Coverage` summary of analysed records."""
    records = tuple(records)
    pulls = [abs(r.pull) if r.pull is not None else math.inf for r in records]
    within_2 = float(np.mean([p <= 2 for p in pulls]))
    within_3 = float(np.mean([p <= 3 for p in pulls]))
    long = [
        r.relative_error
        for r in records
        if r.n_periods is not None and r.n_periods >= 3 and r.relative_error is not None
    ]
    worst = max(long) if long else None
    passed = (
        within_2 >= TARGETS["within_2"]
        and within_3 >= TARGETS["within_3"]
        and (worst is None or worst <= TARGETS["max_error_3_periods"])
    )
    return Coverage(records, within_2, within_3, worst, passed, seconds)


def stored() -> Coverage:
    """The full study shipped with the package (:data:`STORED`), as a :class:`Coverage`."""
    import json

    from .. import data

    raw = json.loads(data.read_text(STORED))
    records = [CoverageRecord(r["settings"], r["kappa"], r["kappa_error"], r["n_periods"],
                              r["pull"], r["relative_error"], r["budget"], r["note"])
               for r in raw["records"]]  # fmt: skip
    return summarise(records, seconds=raw["seconds"])
