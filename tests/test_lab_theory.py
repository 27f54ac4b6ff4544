"""The lab's theory side: kappa inference, the error budget and the error maps.

Every check is against an independent number: fresh simulations measured by NAFF
(pendulum.modulation), the linear normal modes of the rod, or the facts of DESIGN.md
("the rod's reduction moves T by about (1 - gamma) kappa"; "the slow flow matches the
numerical modulation period to within about 2 %").
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import pendulum
from pendulum import lab
from pendulum.lab import infer_kappa, kappa_2d_from_kappa, kappa_from_detuning
from pendulum.spectral import peaks


@pytest.mark.parametrize("kappa, gamma", [(0.05, 0.1), (0.1, 0.5), (0.02, 0.01)])
def test_rod_relation_against_the_linear_normal_mode(kappa, gamma):
    tr = pendulum.simulate(kappa, 1e-3, 0.0, 3000.0, n=12001, model="exact", gamma=gamma)
    w = peaks(tr.x, tr.t[1] - tr.t[0], n=2).frequency[0]
    assert kappa_from_detuning(1 - w * w, gamma) == pytest.approx(kappa, rel=1e-4)
    assert kappa_2d_from_kappa(kappa, gamma) == pytest.approx(1 - w * w, rel=1e-4)


@pytest.mark.parametrize("model", ["reduced", "sphere"])
@pytest.mark.parametrize("kappa, x0, y0", [(0.03, 0.05, 0.1), (0.08, 0.08, 0.12)])
def test_infer_kappa_from_simulated_lines(model, kappa, x0, y0):
    T = pendulum.slowflow.period(kappa, x0, y0, model=model)
    tr = pendulum.simulate(kappa, x0, y0, t_max=8 * T, n=int(8 * T) + 1, model=model)
    m = pendulum.modulation(tr)
    got = infer_kappa(m.delta_sigma, m.sigma_y, x0, y0, model=model, gamma=None)
    assert got == pytest.approx(kappa, rel=0.02)
    # the first-order shortcut kappa = 2 delta_sigma is off by much more at these amplitudes
    assert abs(2 * m.delta_sigma / kappa - 1) > 2 * abs(got / kappa - 1)


def test_infer_kappa_refuses_what_no_kappa_gives():
    with pytest.raises(ValueError, match="no kappa"):
        infer_kappa(0.9, 1.0, 0.05, 0.1)
    with pytest.raises(ValueError, match="model must be one of"):
        infer_kappa(0.02, 1.0, 0.05, 0.1, model="exact")


@pytest.mark.parametrize("kappa, a", [(0.01, 0.03), (0.05, 0.08), (0.0033, 0.1), (0.1, 0.01)])
def test_envelope_period_agrees_with_naff(kappa, a):
    T = pendulum.slowflow.period(kappa, a, 2 * a)
    short = pendulum.simulate(kappa, a, 2 * a, t_max=3.5 * T + 20, n=int(7 * T) + 41)
    long = pendulum.simulate(kappa, a, 2 * a, t_max=8 * T, n=int(8 * T) + 1)
    assert lab.envelope_period(short) == pytest.approx(pendulum.modulation(long).period, rel=2e-4)


def test_envelope_period_none_without_exchange():
    planar = pendulum.simulate(0.05, 0.0, 0.1, t_max=500.0, n=2001)
    assert lab.envelope_period(planar) is None


def test_error_map_small_grid():
    em = lab.error_map([0.01, 0.05, 0.1], [0.01, 0.05, 0.1])
    assert em.numerics.shape == (3, 3) and not np.isnan(em.numerics).any()
    # DESIGN: the slow flow within about 2 % over this range (3 % allowed)
    assert np.nanmax(np.abs(em.errors["slowflow"])) < 0.03
    # the paper's formula: about 1 % at kappa = 0.01, small release; worse at large release
    assert abs(em.errors["multiscale"][0, 0]) < 0.015
    assert abs(em.errors["multiscale"][0, 2]) > 0.1
    # the y denominator 2a^2 - b^2 + 4 kappa vanishes near kappa = alpha^2/2 (b = 2a):
    # positive at kappa = 0.01 > 0.05^2/2 and at kappa = 0.05 > 0.1^2/2
    assert em.denominators["y"][0, 1] > 0 and em.denominators["y"][1, 2] > 0
    with pytest.raises(ValueError, match="kappa must be"):
        lab.error_map([0.0], [0.05])


def test_error_budget_shares():
    b = lab.error_budget(points=[(0.01, 0.03, 0.06)], gamma=0.1)
    (row,) = b.rows
    p, s = row.periods, row.shares
    # the rod's reduction: about -(1 - gamma) kappa (DESIGN.md)
    assert s["sphere"] == pytest.approx(-(1 - 0.1) * 0.01, rel=0.3)
    # sphere against paraboloid at (0.01, 0.03, 0.06): the sphere's T is about 2 % shorter
    assert (p["sphere"] - p["reduced"]) / p["reduced"] == pytest.approx(-0.02, abs=0.008)
    # both slow flows within 3 % of their own model's numerics
    assert p["slowflow"] == pytest.approx(p["reduced"], rel=0.03)
    assert p["slowflow-sphere"] == pytest.approx(p["sphere"], rel=0.03)
    # the shares add up to the paper's formula against the exact model
    total = sum(v for v in s.values() if v is not None) - s["slowflow-sphere"]
    assert total == pytest.approx((p["multiscale"] - p["exact"]) / p["exact"], rel=1e-9)
    assert "exact model" in b.verdict
    assert math.isfinite(p["exact"])
