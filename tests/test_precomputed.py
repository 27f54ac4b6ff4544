"""pendulum/data/precomputed.json is current: its results agree with fresh computations.

The file (written by scripts/make_precomputed.py from the code of chapter 7 and
section 7.1) serves results that the pages would otherwise recompute on every
build. Here a sample of each kind is recomputed with the lookups off and
compared; a difference means the numerics moved and the script must be run
again. The stored results are heyoka's (their keys name the backend), so the
comparisons need heyoka; the lookup rules are checked everywhere.
"""

import json
import math

import numpy as np
import pytest
from conftest import requires_heyoka

import pendulum
from pendulum import data, precomputed, studies, surfaces
from pendulum.studies.sweeps import SWEEP_DT

ENTRIES = json.loads(data.read_text(precomputed.FILE))["entries"]


def _args(k: str) -> dict:
    """A key's arguments, floats back from their exact repr."""

    def back(v):
        if isinstance(v, list):
            return [back(u) for u in v]
        if isinstance(v, str):
            try:
                return float(v)
            except ValueError:
                return v
        return v

    return {n: back(v) for n, v in json.loads(k).items()}


def test_the_file_holds_what_the_chapters_ask_for():
    assert set(ENTRIES) == {"sweep", "precession_rates", "measured_period"}
    assert len(ENTRIES["sweep"]) >= 1 and len(ENTRIES["precession_rates"]) == 2
    assert len(ENTRIES["measured_period"]) >= 50
    for kind, entries in ENTRIES.items():
        for k in entries:
            assert _args(k)["backend"] == "heyoka", (kind, k)


def test_a_lookup_needs_the_exact_arguments():
    k, v = next(iter(ENTRIES["measured_period"].items()))
    assert precomputed.lookup("measured_period", k) == v
    a = _args(k)
    other = precomputed.key(**{**a, "tol": 1e-14})
    assert precomputed.lookup("measured_period", other) is None
    scipy = precomputed.key(**{**a, "backend": "scipy"})
    assert precomputed.lookup("measured_period", scipy) is None
    with precomputed.recording() as fresh:  # the script's mode: no lookups
        assert precomputed.lookup("measured_period", k) is None
        precomputed.store("measured_period", k, v)
    assert fresh == {"measured_period": {k: v}}


@requires_heyoka
@pytest.mark.simulates
def test_measured_periods_are_current():
    """The three shortest runs, recomputed: T agrees to 1e-9."""
    items = sorted(ENTRIES["measured_period"].items(), key=lambda kv: _args(kv[0])["t_max"])[:3]
    for k, v in items:
        a = _args(k)
        with precomputed.recording():
            T = studies.measured_period(a["kappa"], a["x0"], a["y0"], a["t_max"], tol=a["tol"])
        assert T == pytest.approx(v["period"], rel=1e-9), a


@requires_heyoka
@pytest.mark.simulates
def test_precession_rates_are_current():
    """The widest ellipse of each model, recomputed alone with the stored record length."""
    for k, rates in ENTRIES["precession_rates"].items():
        a = _args(k)
        with precomputed.recording():
            fresh = surfaces.precession_rates(
                a["a"][-1], a["b"][-1], model=a["model"], t_max=a["t_max"], n=a["n"]
            )
        assert fresh[0] == pytest.approx(rates[-1], rel=1e-9), a["model"]


@requires_heyoka
@pytest.mark.simulates
def test_the_sweep_is_current():
    """The sweep's shortest record, simulated and measured again: T and zeta_x to 1e-8."""
    (k, hit), *_ = ENTRIES["sweep"].items()
    a = _args(k)
    i = int(np.argmin(hit["t_need"]))
    t = hit["t_need"][i]
    traj = pendulum.simulate(
        a["kappa"][i], a["x0"][i], a["y0"][i], t, n=int(round(t / SWEEP_DT)) + 1, model=a["model"]
    )
    m = pendulum.modulation(traj)
    stored = hit["records"][i]
    assert m.period == pytest.approx(stored["period"], rel=1e-8)
    assert m.zeta_x == pytest.approx(stored["zeta_x"], rel=1e-8)
    assert all(math.isfinite(float(r["period"])) for r in hit["records"])
