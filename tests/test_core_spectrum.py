"""Spectra: NAFF on synthetic signals, modulation() on known two-tone records."""

import math

import numpy as np
import pytest

import pendulum
from pendulum import Modulation, Trajectory, modulation, peaks, spectrum
from pendulum.spectral import ModulationWarning

#: Every test here integrates: run again on the scipy fallback (make test-no-heyoka).
pytestmark = pytest.mark.simulates


def _signal(freqs, amps, phases, dt=0.5, n=16000):
    t = np.arange(n) * dt
    x = sum(a * np.cos(w * t + p) for w, a, p in zip(freqs, amps, phases, strict=True))
    return t, x


def _fake_trajectory(t, x, y):
    z = np.zeros_like(t)
    return Trajectory(
        t=t, x=x, y=y, vx=z, vy=z, X=None, vX=None, model="reduced", kappa=0.01,
        gamma=0.1, x0=float(x[0]), y0=float(y[0]), vx0=0.0, vy0=0.0, backend="synthetic",
        tol=0.0,
    )  # fmt: skip


# -------------------------------------------------------------------- NAFF


@pytest.mark.parametrize(
    "freqs, amps",
    [
        ([0.994, 1.0031, 0.9812], [0.1, 0.02, 0.003]),
        ([1.0, 2.9, 0.3 * math.pi], [1.0, 0.5, 0.25]),
        ([0.7071067811865476, 1.4142135623730951], [0.05, 0.05]),
    ],
)
def test_naff_recovers_multitone_frequencies_to_1e9(freqs, amps):
    rng = np.random.default_rng(1)
    phases = rng.uniform(-math.pi, math.pi, len(freqs))
    _, x = _signal(freqs, amps, phases)
    p = peaks(x, 0.5, n=len(freqs))
    order = np.argsort(-np.asarray(amps))
    assert np.allclose(p.frequency, np.asarray(freqs)[order], rtol=0, atol=1e-9)
    assert np.allclose(p.amplitude, np.asarray(amps)[order], rtol=1e-6)
    dphi = np.angle(np.exp(1j * (p.phase - phases[order])))
    assert np.allclose(dphi, 0, atol=1e-5)


def test_fft_fallback_is_coarser_but_close():
    freqs, amps = [0.994, 1.10], [0.1, 0.03]
    _, x = _signal(freqs, amps, [0.3, -1.0])
    p = peaks(x, 0.5, n=2, method="fft")
    resolution = 2 * math.pi / (16000 * 0.5)
    assert np.allclose(p.frequency, freqs, atol=0.1 * resolution)
    assert np.allclose(p.amplitude, amps, rtol=0.05)  # documented: a few per cent
    naff = peaks(x, 0.5, n=2)
    assert np.max(np.abs(naff.frequency - freqs)) < 1e-3 * np.max(np.abs(p.frequency - freqs))


def test_spectrum_peaks_at_the_tone():
    t, x = _signal([1.0], [0.2], [0.0], dt=0.25, n=40000)
    traj = _fake_trajectory(t, x, x)
    s = spectrum(traj, component="x")
    k = np.argmax(s.amplitude)
    assert s.omega[k] == pytest.approx(1.0, abs=2 * math.pi / (4 * 40000 * 0.25))
    assert s.amplitude[k] == pytest.approx(0.2, rel=0.02)
    assert s.component == "x"


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(signal=np.ones((4, 4))), "one-dimensional"),
        (dict(signal=np.ones(10)), "16 samples"),
        (dict(signal=np.full(100, np.nan)), "finite"),
        (dict(dt=0.0), "dt"),
        (dict(dt=-1.0), "dt"),
        (dict(n=0), "n"),
        (dict(method="wavelet"), "method"),
    ],
)
def test_peaks_bad_input(kwargs, name):
    args = dict(signal=np.cos(np.arange(100.0)), dt=0.5, n=2)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        peaks(**args)


# -------------------------------------------------------------- modulation


@pytest.mark.parametrize("zeta_x, zeta_y", [(0.3, -0.2), (-0.25, 0.15)])
def test_modulation_recovers_a_known_two_tone_signal(zeta_x, zeta_y):
    """x = a cos(sx t) + zeta_x a cos((2 sy - sx) t), and the same for y."""
    sx, sy, a, b = 0.9941, 0.9987, 0.04, 0.08
    t = np.arange(0, 12000.0, 0.25)
    x = a * (np.cos(sx * t) + zeta_x * np.cos((2 * sy - sx) * t))
    y = b * (np.cos(sy * t) + zeta_y * np.cos((2 * sx - sy) * t))
    m = modulation(_fake_trajectory(t, x, y))
    assert isinstance(m, Modulation) and m.source == "numerics"
    assert m.sigma_x == pytest.approx(sx, abs=1e-9)
    assert m.sigma_y == pytest.approx(sy, abs=1e-9)
    assert m.sigma_x_side == pytest.approx(2 * sy - sx, abs=1e-9)
    assert m.sigma_y_side == pytest.approx(2 * sx - sy, abs=1e-9)
    assert m.delta_sigma == pytest.approx(sy - sx, abs=1e-9)
    assert m.zeta_x == pytest.approx(zeta_x, rel=1e-6)  # sign included
    assert m.zeta_y == pytest.approx(zeta_y, rel=1e-6)
    assert m.period == pytest.approx(math.pi / (sy - sx), rel=1e-6)


def test_modulation_of_a_simulation_is_self_consistent():
    traj = pendulum.simulate(0.01, 0.04, 0.08, 8000.0)
    m = modulation(traj)
    # The side lines sit where eq:x & y final puts them: sigma +- 2 delta sigma.
    assert m.sigma_x_side == pytest.approx(m.sigma_x + 2 * m.delta_sigma, abs=1e-6)
    assert m.sigma_y_side == pytest.approx(m.sigma_y - 2 * m.delta_sigma, abs=1e-6)
    # The envelope of x really repeats with period T: compare |x| maxima.
    env = np.abs(traj.x)
    T = m.period
    first = env[(traj.t > 0) & (traj.t < 0.1 * T)].max()
    later = env[(traj.t > 5 * T) & (traj.t < 5.1 * T)].max()
    assert later == pytest.approx(first, rel=0.02)


def test_modulation_of_a_planar_axis_swing_has_missing_fields():
    traj = pendulum.simulate(0.01, 0.0, 0.1, 3000.0)  # x stays exactly 0
    m = modulation(traj)
    assert m.sigma_x is None and m.period is None and m.delta_sigma is None
    assert m.sigma_y == pytest.approx(1 - 0.1**2 / 4, abs=2e-4)


def test_modulation_warns_on_a_short_record():
    traj = pendulum.simulate(0.01, 0.04, 0.08, 600.0)  # T is about 730
    with pytest.warns(ModulationWarning, match="fewer than two"):
        modulation(traj)


def test_modulation_bad_input():
    with pytest.raises(ValueError, match="Trajectory"):
        modulation(np.zeros(10))
    traj = pendulum.simulate(0.01, 0.04, 0.08, 30.0)
    with pytest.raises(ValueError, match="too short"):
        modulation(traj)
    with pytest.raises(ValueError, match="never moves"):
        modulation(pendulum.simulate(0.01, 0.0, 0.0, 1000.0))
    with pytest.raises(ValueError, match="n_lines"):
        modulation(pendulum.simulate(0.01, 0.04, 0.08, 1000.0), n_lines=1)


def test_modulation_table_and_errors_compare_by_field():
    a = Modulation(
        sigma_x=1.0,
        sigma_x_side=1.1,
        sigma_y=1.05,
        sigma_y_side=0.95,
        delta_sigma=0.05,
        zeta_x=0.2,
        zeta_y=0.1,
        period=math.pi / 0.05,
        source="a",
    )
    b = Modulation(
        sigma_x=1.0,
        sigma_x_side=1.1,
        sigma_y=1.04,
        sigma_y_side=0.96,
        delta_sigma=0.04,
        zeta_x=0.25,
        zeta_y=None,
        period=math.pi / 0.04,
        source="b",
    )
    err = a.relative_error(b)
    assert err["delta_sigma"] == pytest.approx(0.25)
    assert err["zeta_y"] is None
    text = a.table(b)
    assert "Δσ" in text and "—" in text and text.splitlines()[0].split()[1:] == ["a", "b"]
