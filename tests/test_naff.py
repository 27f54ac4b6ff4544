"""pendulum.naff against nafflib, the independent implementation it replaces.

nafflib (numba-compiled; in the ``dev`` extra only) is the oracle: on the
spectral test set (the signals of ``tests/test_core_spectrum.py`` and simulated
records) every line that :func:`pendulum.peaks` reports agrees in frequency to
1e-10 (angular, units of omega_y) whichever engine computes it. Lines weaker
than 1e-6 of the strongest are leakage of the window, not lines of the signal,
and are not compared. The NumPy engine must also be free of a first-call
stall (no compile step): checked by construction (no numba import), not timed
(timings are in benchmarks/bench_startup.py).
"""

import math
import subprocess
import sys

import nafflib
import numpy as np
import pytest

import pendulum
from pendulum import naff as naff_module
from pendulum.spectral import peaks

TOL = 1e-10
FLOOR = 1e-6

# The multi-tone signals of tests/test_core_spectrum.py (dt = 0.5, 16000 samples) ...
MULTITONE = [
    ([0.994, 1.0031, 0.9812], [0.1, 0.02, 0.003]),
    ([1.0, 2.9, 0.3 * math.pi], [1.0, 0.5, 0.25]),
    ([0.7071067811865476, 1.4142135623730951], [0.05, 0.05]),
]


def _multitone(freqs, amps, dt=0.5, n=16000):
    phases = np.random.default_rng(1).uniform(-math.pi, math.pi, len(freqs))
    t = np.arange(n) * dt
    return sum(a * np.cos(w * t + p) for w, a, p in zip(freqs, amps, phases, strict=True))


def _two_tone(zeta):
    """... its modulated two-tone record (dt = 0.25, t < 12000) ..."""
    sx, sy = 0.9941, 0.9987
    t = np.arange(0, 12000.0, 0.25)
    return 0.04 * (np.cos(sx * t) + zeta * np.cos((2 * sy - sx) * t))


def _nafflib_engine(z, n_lines):
    return nafflib.naff(np.array(z, dtype=complex), num_harmonics=n_lines)


def _both(monkeypatch, x, dt, n):
    """peaks() with the package's engine, then with nafflib swapped in."""
    ours = peaks(x, dt, n=n)
    with monkeypatch.context() as m:
        m.setattr(naff_module, "naff", _nafflib_engine)
        theirs = peaks(x, dt, n=n)
    return ours, theirs


def _assert_agree(ours, theirs):
    strong = theirs.amplitude >= FLOOR * theirs.amplitude[0]
    mine = ours.amplitude >= FLOOR * ours.amplitude[0]
    assert strong.sum() == mine.sum()
    f1 = np.sort(ours.frequency[mine])
    f2 = np.sort(theirs.frequency[strong])
    assert np.max(np.abs(f1 - f2)) <= TOL, np.abs(f1 - f2)
    # the amplitudes of the real lines agree as well (a looser, relative check)
    a1 = ours.amplitude[mine][np.argsort(ours.frequency[mine])]
    a2 = theirs.amplitude[strong][np.argsort(theirs.frequency[strong])]
    assert np.allclose(a1, a2, rtol=1e-6)


@pytest.mark.parametrize("freqs, amps", MULTITONE)
def test_multitone_lines_agree_with_nafflib(monkeypatch, freqs, amps):
    x = _multitone(freqs, amps)
    _assert_agree(*_both(monkeypatch, x, 0.5, len(freqs)))


@pytest.mark.parametrize("zeta", [0.3, -0.25])
def test_two_tone_lines_agree_with_nafflib(monkeypatch, zeta):
    _assert_agree(*_both(monkeypatch, _two_tone(zeta), 0.25, 6))


@pytest.mark.simulates
@pytest.mark.scipy_slow  # the engine does not depend on the backend: heyoka's records suffice
@pytest.mark.parametrize(
    "kappa, x0, y0, t_max", [(0.01, 0.04, 0.08, 8000.0), (0.02, 0.1, 0.05, 4000.0)]
)
def test_simulated_lines_agree_with_nafflib(monkeypatch, kappa, x0, y0, t_max):
    """Six lines of x and of y of a simulated record, as pendulum.modulation analyses it."""
    traj = pendulum.simulate(kappa, x0, y0, t_max)
    for sig in (traj.x[::4], traj.y[::4]):  # decimated to dt = 1, as modulation() does
        _assert_agree(*_both(monkeypatch, sig, 1.0, 6))


def test_raw_complex_lines_agree_with_nafflib():
    """The engine itself, on a complex signal, line by line in nafflib's order."""
    n = np.arange(6000)
    z = (
        0.9 * np.exp(2j * np.pi * 0.1234567 * n)
        + 0.3j * np.exp(-2j * np.pi * 0.2345678 * n)
        + 0.05 * np.exp(2j * np.pi * 0.0123 * n)
    )
    a1, f1 = naff_module.naff(z, 3)
    a2, f2 = nafflib.naff(z.copy(), num_harmonics=3)
    assert np.max(np.abs(f1 - f2)) <= TOL / (2 * np.pi)  # cycles per sample
    assert np.allclose(a1, a2, rtol=1e-8)
    assert np.allclose(f1, [0.1234567, -0.2345678, 0.0123], rtol=0, atol=1e-12)


def test_the_window_has_mean_one_and_its_order():
    for N in (16, 17, 1000, 1001):
        for p in (1, 2, 3):
            w = naff_module.window(N, order=p)
            assert w.mean() == pytest.approx(1.0, rel=1e-12)
            assert np.allclose(w, nafflib.hann(np.arange(N), order=p), rtol=0, atol=1e-14)


@pytest.mark.parametrize(
    "args, name",
    [
        ((np.ones((4, 4)), 1), "one-dimensional"),
        ((np.ones(8), 1), "16 samples"),
        ((np.r_[np.ones(20), np.inf], 1), "finite"),
        ((np.ones(20), 0), "n_lines"),
    ],
)
def test_engine_bad_input(args, name):
    with pytest.raises(ValueError, match=name):
        naff_module.naff(*args)


def test_a_spectral_analysis_imports_no_numba():
    """No compile step anywhere on the modulation path (the start-up stall of issue 21)."""
    code = (
        "import sys, pendulum\n"
        "t = pendulum.simulate(0.01, 0.04, 0.08, 500.0, backend='scipy')\n"
        "pendulum.modulation(t)\n"
        "bad = sorted(m for m in ('numba', 'nafflib', 'llvmlite', 'pandas') if m in sys.modules)\n"
        "assert not bad, bad\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
