"""The lab pipeline recovers the truth of synthetic Tracker exports (issue 13, "Recovery").

The dataset in pendulum/data is simulated with the exact model (3-D rod, sphere) and damping,
then seen by a tilted camera with tracking noise, pixel rounding and dropped frames; its
truth is stored in its first lines. The analysis (load_csv, then analyse with rotate="auto"
and the sphere's slow flow) must give kappa within 5 %, T within 2 % and the tilt within
0.5 degrees. T is checked against an independent number: an undamped exact-model
simulation released at the amplitude the record measures (the release times the rms decay
factor over the filmed span, computed here from the truth).
"""

from __future__ import annotations

import importlib.util
import math
import pathlib
import warnings

import numpy as np
import pytest

import pendulum
from pendulum import data
from pendulum.lab import analyse, load_csv

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATASET = data.path("synthetic_tracker.txt")


def _script():
    spec = importlib.util.spec_from_file_location(
        "make_synthetic_tracker", ROOT / "scripts" / "make_synthetic_tracker.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _true_period_s(truth: dict) -> float:
    omega = math.sqrt(truth["g"] / truth["length"])
    d = truth["damping"]
    t0, t1 = truth["start_s"] * omega, (truth["start_s"] + truth["duration_s"]) * omega
    rms = math.sqrt((math.exp(-2 * d * t0) - math.exp(-2 * d * t1)) / (2 * d * (t1 - t0)))
    sim = pendulum.simulate(
        truth["kappa"], truth["x0"] * rms, truth["y0"] * rms, t_max=1200.0, n=4801,
        model="exact", gamma=truth["gamma"],
    )  # fmt: skip
    return pendulum.modulation(sim).period / omega


def _analyse(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # dropped frames are resampled
        tr = load_csv(path)
    truth = _script().truth(path)
    return analyse(tr.t, tr.x, tr.y, length=truth["length"], g=truth["g"]), truth


def _check(mod, truth):
    m = mod
    assert m.kappa == pytest.approx(truth["kappa"], rel=0.05)
    assert m.period_s == pytest.approx(_true_period_s(truth), rel=0.02)
    assert abs(math.degrees(m.rotation - truth["rotate"])) < 0.5
    # the record's own error bars exist and are small against the tolerances
    for k in ("kappa", "period_s", "rotation", "damping"):
        assert 0 < m.errors[k] < math.inf, k
    assert m.kappa_error < 0.05 * truth["kappa"]
    # the release point is read off the first swings
    assert m.release[0] == pytest.approx(truth["x0"], rel=0.1)
    assert m.release[1] == pytest.approx(truth["y0"], rel=0.1)
    # the damping: amplitude exp(-damping t)
    assert m.damping == pytest.approx(truth["damping"], rel=0.1)


def test_committed_dataset_is_labelled_synthetic_and_small():
    head = DATASET.read_text(encoding="utf-8").splitlines()[:2]
    assert "SYNTHETIC" in head[0]
    assert DATASET.stat().st_size < 500_000


def test_recovery_on_the_committed_dataset():
    mod, truth = _analyse(DATASET)
    assert truth["model"] == "exact" and truth["damping"] > 0 and truth["rotate"] > 0
    _check(mod, truth)


def test_recovery_on_regenerated_data(tmp_path):
    """Another noise seed, 5 % dropped frames and a tilt of the other sign."""
    truth0 = _script().truth(DATASET)
    path = _script().make(
        tmp_path / "again.txt", seed=99, dropped=0.05, rotate=-1.5 * truth0["rotate"]
    )
    mod, truth = _analyse(path)
    assert truth["rotate"] < 0 and truth["dropped"] == 0.05 and truth["seed"] == 99
    assert mod.resampled
    _check(mod, truth)


def test_the_rod_relation_moves_kappa_by_order_kappa():
    """gamma=None (2-D relation omega_x^2 = 1 - kappa) gives a kappa lower by about kappa."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        tr = load_csv(DATASET)
    rod = analyse(tr.t, tr.x, tr.y, length=1.0, windows=0).kappa
    flat = analyse(tr.t, tr.x, tr.y, length=1.0, windows=0, gamma=None).kappa
    # kappa_rod = kappa_2d / ((1 - kappa_2d)(1 + gamma kappa_2d)), gamma = 0.1
    assert rod == pytest.approx(flat / ((1 - flat) * (1 + 0.1 * flat)), rel=1e-9)
    assert rod / flat - 1 == pytest.approx(0.9 * flat, rel=0.1)
    assert np.isfinite(rod)
