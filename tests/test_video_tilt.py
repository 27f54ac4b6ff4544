"""A camera not square to the plane of motion (issue 25, "Calibration"): what its tilt does.

The statement of :mod:`pendulum.lab.video` (*Camera tilt*): a tilt β maps the plane onto the
image by a constant linear map (scales differing by cos β) plus a keystone of relative size
(r/D) tan β (checked against the expansion of the pinhole camera, done independently
here); the errors it causes in κ and T are of order 1 − cos β ≈ β²/2. Checked on an
exact-model record (no video needed: the camera is applied to the positions).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import pendulum
from pendulum.lab import analyse
from pendulum.lab.video import tilted_camera

KAPPA, X0, Y0, LENGTH, FPS, DURATION = 0.05, 0.03, 0.06, 1.0, 15.0, 180.0


def test_square_camera_is_the_identity():
    x, y = np.array([0.1, -0.02, 0.0]), np.array([0.03, 0.05, -0.07])
    u, v = tilted_camera(x, y, 0.0, axis=0.7)
    np.testing.assert_allclose((u, v), (x, y), atol=1e-15)


@pytest.mark.parametrize("beta", [math.radians(5), math.radians(15)])
def test_tilt_is_linear_plus_keystone(beta):
    """Against the first two orders of the expansion (a along the tilt axis, b across);

    the keystone term is about 1e-3 here, the next order about 1e-5."""
    D = 2.0
    a = np.linspace(-0.1, 0.1, 7)
    b = np.linspace(0.08, -0.08, 7)
    u, v = tilted_camera(a, b, beta, axis=0.0, distance=D)
    t = math.tan(beta)
    np.testing.assert_allclose(u, a / math.cos(beta) * (1 + b / D * t), atol=5e-5)
    np.testing.assert_allclose(v, b / math.cos(beta) ** 2 * (1 + b / D * t), atol=5e-5)


@pytest.fixture(scope="module")
def record():
    omega = math.sqrt(9.81 / LENGTH)
    n = int(DURATION * FPS) + 1
    traj = pendulum.simulate(KAPPA, X0, Y0, t_max=(n - 1) / FPS * omega, n=n, model="exact",
                             gamma=0.1)  # fmt: skip
    return traj.t / omega, traj.x * LENGTH, traj.y * LENGTH


def _analyse(t, x, y):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return analyse(t, x, y, length=LENGTH)


@pytest.mark.slow
@pytest.mark.simulates
def test_a_tilted_phone_moves_kappa_and_T_by_order_beta_squared(record):
    """The module's statement: δκ, δT ∝ 1 − cos β; none in T for a tilt about a rod axis.

    A linear map in the rod's own axes keeps every line's frequency (T to 1e-6); about a
    skew axis (30°), the errors of κ and T grow as β² (10° against 5°: four times) and
    stay below 0.1 % at 5° (the advice: keep the phone level within 5°).
    """
    t, x, y = record
    square = _analyse(t, x, y)
    k0, T0 = square.kappa, square.period_s

    def moved(beta_deg, axis_deg):
        u, v = tilted_camera(x, y, math.radians(beta_deg), axis=math.radians(axis_deg),
                             distance=1.5)  # fmt: skip
        m = _analyse(t, u, v)
        return (m.kappa - k0) / k0, (m.period_s - T0) / T0

    _, dT_aligned = moved(10, 0)
    assert abs(dT_aligned) < 1e-6
    dk5, dT5 = moved(5, 30)
    dk10, dT10 = moved(10, 30)
    assert abs(dk5) < 1e-3 and abs(dT5) < 1e-3
    ratio = (1 - math.cos(math.radians(10))) / (1 - math.cos(math.radians(5)))  # 3.99
    assert dk10 / dk5 == pytest.approx(ratio, rel=0.1)
    assert dT10 / dT5 == pytest.approx(ratio, rel=0.1)
