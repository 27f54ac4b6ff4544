"""Property test of the theories' ``validity`` (issue 23, item 3).

Wherever ``theory.get(name).validity(kappa, x0, y0, strict=True)`` says
nothing, the theory's modulation period is within its stated tolerance of a
fresh simulation of its model: ``PERIOD_RTOL`` for the paper's formulas
(:data:`pendulum.theory.multiscale.formulas.PERIOD_RTOL`),
:func:`pendulum.theory.slowflow.period_tolerance` for the slow flows. The
releases are random (a fixed seed) over the theories' declared domain,
``0 <= kappa < 1`` and ``x0**2 + y0**2 < 0.25``, here ``0.005 <= kappa <=
0.6`` (log-uniform: longer records below) and ``0.005 <= r <= 0.45`` in any
quadrant, so that both sides of every flag are sampled.

Heyoka only (about 30 s there; the scipy fallback would take many minutes).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from conftest import requires_heyoka

import pendulum
from pendulum import theory
from pendulum.spectral import ModulationWarning
from pendulum.theory import slowflow
from pendulum.theory.multiscale import formulas as multiscale_formulas

pytestmark = [pytest.mark.simulates, pytest.mark.scipy_slow, requires_heyoka]

N_POINTS = 200
#: The model each theory describes.
MODEL = {"multiscale": "reduced", "slowflow": "reduced", "slowflow-sphere": "sphere"}


def _points():
    rng = np.random.default_rng(20231223)
    kappa = 10 ** rng.uniform(math.log10(0.005), math.log10(0.6), N_POINTS)
    r = 10 ** rng.uniform(math.log10(0.005), math.log10(0.45), N_POINTS)
    angle = rng.uniform(0.03, math.pi / 2 - 0.03, N_POINTS) + rng.integers(0, 4, N_POINTS) * (
        math.pi / 2
    )
    return list(zip(kappa, r * np.cos(angle), r * np.sin(angle), strict=True))


def _tolerance(name, kappa, x0, y0):
    if name == "multiscale":
        return multiscale_formulas.PERIOD_RTOL
    return slowflow.period_tolerance(kappa, x0, y0)


def _measured_period(model, kappa, x0, y0):
    """T of a fresh simulation: six slow-flow periods (the record-length policy)."""
    source = "slowflow" if model == "reduced" else "slowflow-sphere"
    T = theory.get(source).predict(kappa, x0, y0).period
    t_max = float(min(max(6 * T, 500.0), 20000.0))
    traj = pendulum.simulate(kappa, x0, y0, t_max, n=int(t_max) + 1, model=model, backend="heyoka")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModulationWarning)
        return pendulum.modulation(traj).period


@pytest.fixture(scope="module")
def checked():
    """Per theory: ``(kappa, x0, y0, predicted T, measured T)`` where validity says nothing."""
    out = {name: [] for name in theory.names()}
    for kappa, x0, y0 in _points():
        measured = {}
        for name in theory.names():
            th = theory.get(name)
            if th.validity(kappa, x0, y0, strict=True) is not None:
                continue
            model = MODEL[name]
            if model not in measured:
                measured[model] = _measured_period(model, kappa, x0, y0)
            out[name].append((kappa, x0, y0, th.predict(kappa, x0, y0).period, measured[model]))
    return out


def test_the_sample_is_large_enough():
    assert len(_points()) >= 200


@pytest.mark.parametrize("name", theory.names())
def test_where_validity_is_silent_the_period_is_within_tolerance(checked, name):
    rows = checked[name]
    # not vacuous: the flags leave most of the domain to the slow flows, and a
    # good share (where N <= kappa, kappa <= 0.3) to the paper's formulas
    assert len(rows) >= (60 if name == "multiscale" else 190), len(rows)
    bad = []
    for kappa, x0, y0, T, T_num in rows:
        assert T_num is not None, (kappa, x0, y0)
        err = abs(T / T_num - 1)
        if not err <= _tolerance(name, kappa, x0, y0):
            bad.append((kappa, x0, y0, T, T_num, err))
    assert not bad, bad[:5]


def test_the_flags_are_where_the_paper_formulas_fail(checked):
    """Outside the flags the paper's T errs by 80 % at worst: the flags are not decoration."""
    worst = 0.0
    for kappa, x0, y0 in _points()[:60]:
        ms = theory.get("multiscale")
        if (
            ms.validity(kappa, x0, y0, strict=False) is not None
            or ms.validity(kappa, x0, y0, strict=True) is None
        ):
            continue  # no answer at all, or inside the assumptions
        T = ms.predict(kappa, x0, y0).period
        worst = max(worst, abs(T / _measured_period("reduced", kappa, x0, y0) - 1))
    assert worst > multiscale_formulas.PERIOD_RTOL
