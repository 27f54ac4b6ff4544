# ruff: noqa: E501  (the tables keep one row per line)
"""Bad and edge input for the core: simulate, simulate_many, modulation, spectrum, peaks.

A table: each row is an input and its expected outcome, either a right answer
checked against an independent value (an analytic solution, an undamped run,
a second method) or an exception type with a phrase of its message. Every
refusal must also show plain numbers (``3.3``, never ``np.float64(3.3)``).
Then: Ctrl-C in ``simulate_many`` on each backend (a subprocess), and memory
that is refused before it is allocated.
"""

import math
import os
import signal
import subprocess
import sys
import textwrap
import time
import tracemalloc
import warnings

import numpy as np
import pytest
from conftest import HAS_HEYOKA

import pendulum
from pendulum import Params, Trajectory, modulation, peaks, simulate, simulate_many, spectrum
from pendulum.params import check_kappa
from pendulum.simulation import IntegrationError
from pendulum.spectral import MAX_DECAY, modulation_of

pytestmark = pytest.mark.simulates

BACKEND = pendulum.available_backends()[0]


def _traj(kappa=0.01, x0=0.04, y0=0.08, t_max=3000.0, **kw):
    return simulate(kappa, x0, y0, t_max, **kw)


def _with(traj, name, index, value):
    """A copy of the record with one sample of one array replaced (arrays are mutable)."""
    arr = getattr(traj, name).copy()
    arr[index] = value
    kw = {f: getattr(traj, f) for f in traj.__dataclass_fields__}
    out = Trajectory(**kw)
    object.__setattr__(out, name, arr)  # bypass the constructor's check, as a user's edit does
    return out


def _tone(w=0.7, a=1.0, n=4000, dt=0.5, offset=0.0):
    t = np.arange(n) * dt
    return a * np.cos(w * t + 0.3) + offset


def _fake(t, x, y, **kw):
    z = np.zeros_like(t)
    args = dict(
        t=t, x=x, y=y, vx=z, vy=z, X=None, vX=None, model="reduced", kappa=0.01, gamma=0.1,
        x0=0.0, y0=0.0, vx0=0.0, vy0=0.0, backend="synthetic", tol=0.0,
    )  # fmt: skip
    args.update(kw)
    return Trajectory(**args)


# ------------------------------------------------------------ right answers
def _linear_numpy_scalars():
    """numpy scalars everywhere; the linear model is a pair of cosines."""
    k, a = np.float64(0.01), np.float64(0.05)
    tr = simulate(k, a, np.float64(0.0), np.int64(100), n=np.int64(401), model="linear")
    assert len(tr.t) == 401 and isinstance(tr.kappa, float)
    exact = 0.05 * np.cos(math.sqrt(0.99) * tr.t)
    assert np.max(np.abs(tr.x - exact)) < 1e-9


def _damped_linear_matches_the_analytic_decay():
    """x'' + 2 d x' + x = 0 along y: x = a e^{-dt} (cos w t + d/w sin w t), w = sqrt(1-d^2)."""
    d, a = 0.01, 0.05
    tr = simulate(0.01, 0.0, a, 200.0, model="linear", damping=d)
    w = math.sqrt(1 - d * d)
    y = a * np.exp(-d * tr.t) * (np.cos(w * tr.t) + d / w * np.sin(w * tr.t))
    assert np.max(np.abs(tr.y - y)) < 1e-9
    # E = (y'^2 + y^2)/2 with y' = -a e^{-dt} sin(w t)/w
    e_exact = (
        0.5
        * (a * np.exp(-d * tr.t)) ** 2
        * ((np.cos(w * tr.t) + d / w * np.sin(w * tr.t)) ** 2 + (np.sin(w * tr.t) / w) ** 2)
    )
    assert np.max(np.abs(tr.dissipated - (e_exact[0] - e_exact))) < 1e-10
    assert tr.energy_drift() < 1e-10  # energy + dissipated work is conserved


def _damped_record_measures_the_mid_record_amplitude():
    """damping * t_record = 0.75 <= MAX_DECAY: T is that of an undamped run at the mid amplitude."""
    d, t_max = 5e-4, 1500.0
    m = modulation(_traj(0.03, 0.03, 0.06, t_max, damping=d))
    f = math.exp(-d * t_max / 2)
    assert m.meta["amplitude_factor_mid"] == pytest.approx(f)
    ref = modulation(_traj(0.03, 0.03 * f, 0.06 * f, t_max))
    assert m.period == pytest.approx(ref.period, rel=5e-3)


def _simulate_many_matches_serial_runs():
    runs = simulate_many(np.array([0.01, 0.02]), np.float64(0.04), 0.08, 50.0, workers=1)
    for k, tr in zip((0.01, 0.02), runs, strict=True):
        assert np.array_equal(tr.x, simulate(k, 0.04, 0.08, 50.0).x)


def _peaks_of_a_huge_tone():
    p = peaks(_tone(a=1e300), 0.5, n=1)
    assert p.frequency[0] == pytest.approx(0.7, abs=1e-9)
    assert p.amplitude[0] == pytest.approx(1e300, rel=1e-8)


def _peaks_of_a_tiny_tone():
    p = peaks(_tone(a=1e-300), 0.5, n=1)
    assert p.frequency[0] == pytest.approx(0.7, abs=1e-9)
    assert p.amplitude[0] == pytest.approx(1e-300, rel=1e-8)


def _peaks_counts_the_mean_once():
    """A tone of amplitude 1 on a mean of 0.5: the mean is a line at 0 of amplitude 0.5."""
    p = peaks(_tone(offset=0.5), 0.5, n=np.int64(2))
    assert p.frequency[0] == pytest.approx(0.7, abs=1e-9) and p.amplitude[0] == pytest.approx(1.0)
    assert p.frequency[1] == 0.0 and p.amplitude[1] == pytest.approx(0.5, rel=1e-6)


def _modulation_of_arrays():
    """Bare arrays: a known two-tone record, x = a(cos sx t + z cos(2sy - sx)t)."""
    sx, sy, t = 0.9941, 0.9987, np.arange(0, 12000.0, 0.5)
    x = 0.04 * (np.cos(sx * t) + 0.3 * np.cos((2 * sy - sx) * t))
    y = 0.08 * (np.cos(sy * t) - 0.2 * np.cos((2 * sx - sy) * t))
    m = modulation_of(x, y, 0.5, n_lines=np.int64(6))
    assert m.delta_sigma == pytest.approx(sy - sx, abs=1e-9)
    assert m.zeta_x == pytest.approx(0.3, rel=1e-6) and m.zeta_y == pytest.approx(-0.2, rel=1e-6)


def _modulation_accepts_numpy_integers():
    tr = _traj()
    a, b = modulation(tr, n_lines=np.int64(6)), modulation(tr, n_lines=6)
    assert a.period == b.period


def _spectrum_accepts_numpy_integers():
    tr = _traj(t_max=500.0)
    s = spectrum(tr, component="y", pad=np.int64(2))
    assert s.omega[np.argmax(s.amplitude)] == pytest.approx(1 - 0.08**2 / 4, abs=0.01)


def _window_keeps_the_energy_balance_of_a_damped_run():
    tr = _traj(t_max=300.0, damping=0.01).window(100.0, 200.0)
    assert tr.t[0] >= 100.0 and tr.energy_drift() < 1e-10


def _empty_sweep():
    assert simulate_many([], 0.04, 0.08, 10.0) == []


RIGHT = [
    ("numpy scalars; linear model = cosines", _linear_numpy_scalars),
    ("damped linear model = analytic decay, with its dissipated work", _damped_linear_matches_the_analytic_decay),
    ("damped record: T of the undamped run at the mid amplitude", _damped_record_measures_the_mid_record_amplitude),
    ("simulate_many of numpy inputs = serial simulate", _simulate_many_matches_serial_runs),
    ("peaks of a 1e300 tone", _peaks_of_a_huge_tone),
    ("peaks of a 1e-300 tone", _peaks_of_a_tiny_tone),
    ("peaks: the mean is one line at 0", _peaks_counts_the_mean_once),
    ("modulation_of bare arrays", _modulation_of_arrays),
    ("modulation with n_lines = np.int64", _modulation_accepts_numpy_integers),
    ("spectrum with pad = np.int64", _spectrum_accepts_numpy_integers),
    ("window of a damped run keeps E + W", _window_keeps_the_energy_balance_of_a_damped_run),
    ("empty sweep", _empty_sweep),
]  # fmt: skip


@pytest.mark.parametrize("check", [r[1] for r in RIGHT], ids=[r[0] for r in RIGHT])
def test_right_answer(check):
    check()


# ----------------------------------------------------------------- refusals
def _nan_y():  # the repro, at an index the decimation would skip
    return modulation(_with(_traj(), "y", 1235, np.nan))


REFUSED = [
    # simulate: values and ranges, plain numbers
    ("kappa np.float64(1.5)", lambda: simulate(np.float64(1.5), 0.04, 0.08, 10.0), ValueError, "kappa must satisfy 0 <= kappa < 1; got 1.5"),
    ("x0 nan", lambda: simulate(0.01, np.nan, 0.08, 10.0), ValueError, "x0 must be a finite"),
    ("vx0 inf", lambda: simulate(0.01, 0.04, 0.08, 10.0, vx0=np.inf), ValueError, "vx0 must be a finite"),
    ("t_max True", lambda: simulate(0.01, 0.04, 0.08, True), ValueError, "t_max must be a finite real number"),
    ("t_max '100'", lambda: simulate(0.01, 0.04, 0.08, "100"), ValueError, "got '100'"),
    ("t_max array", lambda: simulate(0.01, 0.04, 0.08, np.array([1.0, 2.0])), ValueError, "t_max must be"),
    ("t_max 0", lambda: simulate(0.01, 0.04, 0.08, 0.0), ValueError, "t_max > 0"),
    ("n 1", lambda: simulate(0.01, 0.04, 0.08, 10.0, n=1), ValueError, "n >= 2; got 1"),
    ("n 100.0", lambda: simulate(0.01, 0.04, 0.08, 10.0, n=100.0), ValueError, "must be an integer"),
    ("n 1e9: memory", lambda: simulate(0.01, 0.04, 0.08, 10.0, n=10**9), ValueError, "GiB"),
    ("t_max 1e12: memory", lambda: simulate(0.01, 0.04, 0.08, 1e12), ValueError, "MAX_RECORD_BYTES"),
    ("t_max 1e12 with n 100: cost", lambda: simulate(0.01, 0.04, 0.08, 1e12, n=100), ValueError, "MAX_ESTIMATED_SECONDS"),
    ("rod at kappa 1e-10", lambda: simulate(1e-10, 0.04, 0.08, 100.0, model="rod"), ValueError, "MAX_ROD_PERIODS"),
    ("exact at kappa 1e-12", lambda: simulate(1e-12, 0.04, 0.08, 100.0, model="exact"), ValueError, "model='reduced' or model='sphere'"),
    ("damping np.float64(0.2)", lambda: simulate(0.01, 0.04, 0.08, 10.0, damping=np.float64(0.2)), ValueError, "damping < 0.1; got 0.2"),
    ("damping -0.01", lambda: simulate(0.01, 0.04, 0.08, 10.0, damping=-0.01), ValueError, "0 <= damping"),
    ("tol 1e-2", lambda: simulate(0.01, 0.04, 0.08, 10.0, tol=1e-2), ValueError, "tol must satisfy"),
    ("backend gpu", lambda: simulate(0.01, 0.04, 0.08, 10.0, backend="gpu"), ValueError, "backend must be one of"),
    ("model cone", lambda: simulate(0.01, 0.04, 0.08, 10.0, model="cone"), ValueError, "'sphere'"),
    ("gamma 0", lambda: simulate(0.01, 0.04, 0.08, 10.0, model="rod", gamma=0), ValueError, "gamma > 0"),
    ("sphere above the suspension", lambda: simulate(0.01, 0.8, 0.7, 10.0, model="sphere"), ValueError, "x0**2 + y0**2 < 1"),
    ("options are keyword-only", lambda: simulate(0.01, 0.04, 0.08, 10.0, 41), TypeError, "positional"),
    # the damped energy check is never skipped (the issue: 3 % off at damping 1e-12)
    ("damped run that lost accuracy", lambda: simulate(0.01, 0.0, 0.0, 100.0, model="exact", vy0=2.0, damping=1e-12), IntegrationError, ""),
    # simulate_many
    ("sweep: bad point named", lambda: simulate_many([0.01, 1.5], 0.04, 0.08, 10.0), ValueError, "point 1 of the sweep"),
    ("sweep: shapes", lambda: simulate_many([0.01, 0.02], [0.1, 0.2, 0.3], 0.08, 10.0), ValueError, "broadcast"),
    ("sweep: workers 0", lambda: simulate_many([0.01], 0.04, 0.08, 10.0, workers=0), ValueError, "workers"),
    ("sweep: failing point named", lambda: simulate_many([0.0, 0.0], [0.04, 0.9], 0.0, 50.0, model="exact", vx0=[0.0, 5.0], workers=1), IntegrationError, "point 1 of the sweep"),
    # modulation: non-finite data, damped records, empty windows
    ("modulation: nan in y", _nan_y, ValueError, "traj.y holds a non-finite value (nan) at index 1235"),
    ("modulation: inf in x", lambda: modulation(_with(_traj(), "x", 7, np.inf)), ValueError, "traj.x holds a non-finite value (inf) at index 7"),
    ("modulation: damping 0.01 over 3000", lambda: modulation(_traj(damping=0.01)), ValueError, f"at most MAX_DECAY / damping = {MAX_DECAY / 0.01:.4g}"),
    ("modulation: damping 0.05 over 3000 (was IndexError)", lambda: modulation(_traj(damping=0.05)), ValueError, "usable window"),
    ("modulation: n_lines 1", lambda: modulation(_traj(t_max=200.0), n_lines=1), ValueError, "n_lines"),
    ("modulation: n_lines keyword-only", lambda: modulation(_traj(t_max=200.0), 6), TypeError, "positional"),
    ("modulation: not a Trajectory", lambda: modulation(np.zeros(100)), ValueError, "got ndarray"),
    ("modulation_of: lengths differ", lambda: modulation_of(np.ones(100), np.ones(99), 0.5), ValueError, "one length"),
    ("modulation_of: dt 2 (Nyquist)", lambda: modulation_of(_tone(), _tone(), 2.0), ValueError, "Nyquist"),
    ("modulation_of: nan", lambda: modulation_of(_tone(), np.r_[np.nan, _tone()[1:]], 0.5), ValueError, "y holds a non-finite value (nan) at index 0"),
    ("empty window", lambda: _traj(t_max=100.0).window(500.0, 600.0), ValueError, "holds 0 sample(s)"),
    ("one-sample Trajectory", lambda: _fake(np.zeros(1), np.zeros(1), np.zeros(1)), ValueError, "at least 2 samples"),
    ("Trajectory: nan in vx", lambda: _fake(np.arange(5.0), np.ones(5), np.ones(5), vx=np.r_[0, 0, np.nan, 0, 0]), ValueError, "Trajectory.vx holds a non-finite value (nan) at index 2"),
    ("Trajectory: lengths differ", lambda: _fake(np.arange(5.0), np.ones(4), np.ones(5)), ValueError, "same length"),
    ("Trajectory: t not increasing", lambda: _fake(np.array([0.0, 1, 1, 2]), np.ones(4), np.ones(4)), ValueError, "strictly increasing"),
    # spectrum, peaks
    ("spectrum: nan", lambda: spectrum(_with(_traj(t_max=100.0), "x", 3, np.nan), component="x"), ValueError, "traj.x holds a non-finite value (nan) at index 3"),
    ("spectrum: component z", lambda: spectrum(_traj(t_max=100.0), component="z"), ValueError, "component must be"),
    ("peaks of a constant", lambda: peaks(np.ones(100), 1.0), ValueError, "constant (every sample is 1)"),
    ("peaks of zeros", lambda: peaks(np.zeros(100), 1.0), ValueError, "constant"),
    ("peaks: nan at 17", lambda: peaks(np.r_[np.ones(17), np.nan, np.ones(30)], 1.0), ValueError, "signal holds a non-finite value (nan) at index 17"),
    ("peaks: dt np.float64(0)", lambda: peaks(_tone(), np.float64(0.0)), ValueError, "dt > 0; got 0"),
    ("peaks: n np.int64(0)", lambda: peaks(_tone(), 0.5, n=np.int64(0)), ValueError, "n >= 1; got 0"),
    # parameters
    ("check_kappa np.float64(3.3)", lambda: check_kappa(np.float64(3.3)), ValueError, "got 3.3"),
    ("Params l np.float64(-1)", lambda: Params(l=np.float64(-1.0), m=0.2, k=196.2, M_star=0.02), ValueError, "got -1"),
]  # fmt: skip


@pytest.mark.parametrize("call, exc, phrase", [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_refused(call, exc, phrase):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", pendulum.ModulationWarning)
        with pytest.raises(exc) as info:
            call()
    msg = str(info.value)
    assert phrase in msg, msg
    assert "np.float64" not in msg and "np.int64" not in msg, msg  # plain numbers


def test_the_table_has_enough_rows():
    assert len(RIGHT) + len(REFUSED) >= 30


# -------------------------------------------------------------- refused early
def test_too_many_samples_are_refused_before_any_allocation():
    tracemalloc.start()
    try:
        for kw in (dict(t_max=10.0, n=10**9), dict(t_max=1e12), dict(t_max=1e15, n=10**12)):
            with pytest.raises(ValueError, match="GiB"):
                simulate(0.01, 0.04, 0.08, model="exact", **kw)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 2**20  # under a megabyte; the runs would have needed gigabytes


def test_tiny_kappa_is_refused_before_any_work():
    t0 = time.perf_counter()
    for model in ("rod", "exact"):
        with pytest.raises(ValueError, match=r"t_max <= [0-9.e+-]+ at this kappa"):
            simulate(1e-12, 0.04, 0.08, 100.0, model=model)
    assert time.perf_counter() - t0 < 1.0  # refused, not attempted (it took ~115 s)


# -------------------------------------------------------------------- Ctrl-C
# The child says "integrating" once the sweep's first point has finished (a progress
# bar that prints on its first update): a positive signal, not a guess of how long
# imports and start-up take on a loaded machine.
_CHILD = textwrap.dedent(
    """
    import contextlib, sys
    import pendulum
    from pendulum import batch

    @contextlib.contextmanager
    def announcing_bar(total, **kwargs):
        class Bar:
            said = False
            def update(self, n=1):
                if not self.said:
                    self.said = True
                    print("integrating", flush=True)
            def __getattr__(self, name):
                return lambda *a, **k: None
        yield Bar()

    batch.progress_bar = announcing_bar
    print("ready", flush=True)
    try:
        pendulum.simulate_many([0.01] * 400, 0.04, 0.08, float(sys.argv[2]),
                               backend=sys.argv[1], workers=2, progress=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(130)
    print("finished", flush=True)
    """
)


def _children(pid):
    """PIDs of the direct children of ``pid`` (Linux /proc)."""
    kids = set()
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            with open(f"/proc/{pid}/task/{task}/children") as f:
                kids.update(int(k) for k in f.read().split())
        except FileNotFoundError:
            pass
    return kids


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"  # zombies are dead
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("backend", ["heyoka", "scipy"])
def test_ctrl_c_stops_simulate_many_promptly_and_leaves_no_worker(backend):
    if backend == "heyoka" and not HAS_HEYOKA:
        pytest.skip("heyoka is not importable here")
    t_max = "20000" if backend == "heyoka" else "2000"  # 400 runs: minutes in all
    proc = subprocess.Popen(
        [sys.executable, "-c", _CHILD, backend, t_max],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert proc.stdout.readline().strip() == "ready"
        line = proc.stdout.readline().strip()  # blocks until the first point is done
        assert line == "integrating", (line, proc.stderr.read() if proc.poll() else "")
        assert proc.poll() is None, proc.stderr.read()
        kids = _children(proc.pid)
        if backend == "scipy":
            assert len(kids) == 2  # the worker processes
        t0 = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=5)
        elapsed = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, err
    assert "interrupted" in out and "finished" not in out
    assert elapsed < 5
    time.sleep(0.2)
    assert not [k for k in kids if _alive(k)], "worker processes left behind"


def test_ctrl_c_during_heyokas_first_import_is_not_cached_as_unavailable(monkeypatch):
    """A KeyboardInterrupt in the first ``import heyoka`` propagates and caches nothing."""
    from pendulum import simulation

    class Interrupting:
        def find_spec(self, name, path=None, target=None):
            if name == "heyoka":
                raise KeyboardInterrupt
            return None

    monkeypatch.setattr(simulation, "_HEYOKA", [])
    for name in [m for m in sys.modules if m == "heyoka" or m.startswith("heyoka.")]:
        monkeypatch.delitem(sys.modules, name)
    finder = Interrupting()
    sys.meta_path.insert(0, finder)
    try:
        with pytest.raises(KeyboardInterrupt):
            simulation.available_backends()
        assert simulation._HEYOKA == []  # nothing cached: the next call imports again
    finally:
        sys.meta_path.remove(finder)
    assert simulation.available_backends() == (("heyoka", "scipy") if HAS_HEYOKA else ("scipy",))


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="POSIX signals")
def test_a_real_sigint_in_the_first_import_leaves_heyoka_available():
    """SIGINT while the child imports heyoka for the first time, or just after: either way
    the child catches one KeyboardInterrupt and then finds the same backends as a
    process that was never interrupted (the flake of issue 19)."""
    if not HAS_HEYOKA:
        pytest.skip("heyoka is not importable here")
    child = textwrap.dedent(
        """
        import time
        from pendulum import simulation
        try:
            print("importing", flush=True)
            simulation.available_backends()
            time.sleep(60)  # the signal lands here if the import was quicker
        except KeyboardInterrupt:
            print("interrupted", flush=True)
        print(",".join(simulation.available_backends()), flush=True)
        """
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", child], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        assert proc.stdout.readline().strip() == "importing"
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert out.split() == ["interrupted", "heyoka,scipy"], (out, err)
