"""No silent wrong answer at the edges (issue 23): one row per failure found.

Each row is a call and what it must do: raise an exception of a type with a
phrase in its message, or return a value that passes a check against an
independent one (an invariance, a conservation law, a closed-form limit, a
second computation on other input). The property test of the theories'
``validity`` is in ``tests/test_theory_edges.py``.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

import pendulum
from pendulum import simulation, studies, theory
from pendulum.batch import FailedRun
from pendulum.records import Trajectory
from pendulum.simulation import IntegrationError
from pendulum.spectral import ModulationWarning
from pendulum.theory import slowflow
from pendulum.theory.slowflow import order2 as slowflow_order2

pytestmark = pytest.mark.simulates

RELEASE = (0.01, 0.04, 0.08)


def _record():
    return pendulum.simulate(*RELEASE, 3000.0)


def _quiet(fn, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModulationWarning)
        return fn(*args, **kwargs)


# ------------------------------------------------ 1. measured data: offsets
@pytest.mark.parametrize("offset", [0.05, 0.1, -0.3, 2.0])
def test_an_offset_changes_no_line(offset):
    """The camera's origin is not the pendulum's: x + c, y + c measure as x, y."""
    tr = _record()
    x, y = tr.x[::4], tr.y[::4]  # dt = 1
    clean = pendulum.modulation_of(x, y, 1.0)
    shifted = pendulum.modulation_of(x + offset, y + offset, 1.0)
    assert shifted.sigma_x > 0.5 and shifted.sigma_y > 0.5  # never the mean at 0
    for name in ("sigma_x", "sigma_y", "period", "zeta_x", "zeta_y"):
        assert getattr(shifted, name) == pytest.approx(getattr(clean, name), rel=1e-6)


def test_a_drift_is_no_line():
    """A slow sag (a drift, not the pendulum's motion) is never taken as σ."""
    tr = _record()
    t, x, y = tr.t[::4], tr.x[::4], tr.y[::4]
    drift = 0.2 * t / t[-1]  # five times the swing, over the record
    m = pendulum.modulation_of(x + drift, y, 1.0)
    ref = pendulum.modulation_of(x, y, 1.0)
    assert m.sigma_x == pytest.approx(ref.sigma_x, rel=1e-3)


def test_an_offset_alone_has_no_line():
    t = np.arange(256.0)
    with pytest.raises(ValueError, match="never moves"):
        pendulum.modulation_of(np.full_like(t, 0.3), np.full_like(t, -0.1), 1.0)


# ------------------------------------------------------- 2. one clock
def _uneven(kind):
    rng = np.random.default_rng(0)
    if kind == "random":
        t = np.sort(rng.uniform(0, 3000, 12001))
        t[0] = 0.0
    else:  # geometric
        t = np.geomspace(1.0, 3001.0, 12001) - 1.0
    return theory.get("slowflow").trajectory(*RELEASE, t)


@pytest.mark.parametrize("kind", ["random", "geometric"])
@pytest.mark.parametrize(
    "call",
    [pendulum.modulation, lambda tr: tr.dt, lambda tr: pendulum.spectral.spectrum(tr)],
    ids=["modulation", "dt", "spectrum"],
)
def test_an_uneven_clock_is_refused_and_says_resample(kind, call):
    tr = _uneven(kind)
    assert not tr.evenly_sampled
    with pytest.raises(ValueError, match="uneven") as info:
        call(tr)
    assert "resample" in str(info.value)


def test_a_resampled_record_measures_as_an_even_one():
    """Resampled onto an even grid, an uneven record gives the even record's T."""
    rng = np.random.default_rng(1)
    t = np.sort(np.concatenate([[0.0, 3000.0], rng.uniform(0, 3000, 29998)]))
    sf = theory.get("slowflow")
    uneven = sf.trajectory(*RELEASE, t)
    even = sf.trajectory(*RELEASE, np.linspace(0.0, 3000.0, 3001))
    m = _quiet(pendulum.modulation, uneven.resample(1.0))
    ref = _quiet(pendulum.modulation, even)
    assert m.period == pytest.approx(ref.period, rel=1e-4)


def test_simulations_and_their_windows_are_evenly_sampled():
    tr = _record()
    assert tr.evenly_sampled and tr.window(100.0, 900.0).evenly_sampled
    assert tr.dt == pytest.approx(0.25)


def test_a_trajectory_states_its_clock():
    t = np.array([0.0, 1.0, 3.0])
    z = np.zeros(3)
    tr = Trajectory(t=t, x=z, y=z, vx=z, vy=z, X=None, vX=None, model="m", kappa=0.0,
                    gamma=0.0, x0=0.0, y0=0.0, vx0=0.0, vy0=0.0, backend="b", tol=0.0)  # fmt: skip
    assert tr.mean_dt == 1.5 and tr.clock_deviation == pytest.approx(0.5 / 1.5)


# ---------------------------------------- 3. theories that know their edges
@pytest.mark.parametrize("model", ["reduced", "sphere"])
@pytest.mark.parametrize("kappa", [1e-10, 1e-12, 1e-15, 1e-17, 1e-18])
def test_order_two_at_vanishing_kappa_never_answers_wrong(model, kappa):
    """Order 2 corrects T by less than its own order N (about 0.38 N, 0.03 N): never 892 times."""
    x0, y0 = 0.04, 0.08
    first = slowflow.predict(kappa, x0, y0, model=model)
    second = slowflow.predict(kappa, x0, y0, model=model, order=2)  # never raises here
    n = x0 * x0 + y0 * y0
    assert abs(second.period / first.period - 1) <= n
    if kappa < slowflow_order2.KAPPA_MIN:
        assert second.meta["order"] == 1 and "order 1 returned" in second.meta["order2_fallback"]
        reason = slowflow_order2.validity(kappa, x0, y0, model=model, strict=True)
        assert "KAPPA_MIN" in reason


def test_order_two_keeps_its_correction_where_it_holds():
    m = slowflow.predict(0.01, 0.04, 0.08, order=2)
    assert m.meta["order"] == 2 and "order2_fallback" not in m.meta
    assert slowflow_order2.validity(0.01, 0.04, 0.08, strict=True) is None


def test_order_two_near_the_separatrix_refuses():
    """A release almost on the y axis: refused with a way out, never a number."""
    with pytest.raises(ValueError, match="too close to an axis"):
        slowflow.predict(0.01, 1e-7, 0.2, order=2)


@pytest.mark.parametrize(
    "release, phrase",
    [
        ((0.01, 0.001, 0.3), "ordering assumption"),  # T 209 against 1150; root 284x away
        ((0.01, 0.005, 0.09), "root of the release equations"),  # N < kappa, root 50 % away
        ((0.5, 0.03, 0.06), "KAPPA_MAX"),
    ],
)
def test_the_paper_formulas_flag_their_assumptions(release, phrase):
    ms = theory.get("multiscale")
    assert ms.validity(*release, strict=False) is None  # they answer ...
    assert phrase in ms.validity(*release)  # ... and by default validity says they fail here


def test_the_paper_formulas_beyond_their_ordering_are_far_off():
    """The flagged release of the issue: the paper's T is off by a factor of about 5."""
    kappa, x0, y0 = 0.01, 0.001, 0.3
    T = theory.get("multiscale").predict(kappa, x0, y0).period
    num = pendulum.modulation(pendulum.simulate(kappa, x0, y0, 8000.0))
    assert not abs(T / num.period - 1) < 0.5


def test_the_paper_release_is_inside_the_assumptions():
    assert theory.get("multiscale").validity(*RELEASE, strict=True) is None


# -------------------------------------------- precession at the circular limit
def test_precession_of_a_near_circle_is_airys():
    a, b = 0.05, 0.0495
    measured = studies.precession_rates(a, b, t_max=10000.0)  # 2.5 precession periods
    assert measured[0] == pytest.approx(0.5 * a * b, rel=0.02)  # ab/2 on the paraboloid


def test_precession_of_a_circle_is_refused():
    """The paraboloid's circle (a = b) is exact: no second line, no rate, no round-off answer."""
    with pytest.raises(ValueError, match="circle") as info:
        studies.precession_rates([0.05, 0.05], [0.0495, 0.05], t_max=10000.0)
    assert "a[1], b[1]" in str(info.value)


# --------------------------------------------- 4. costs that are bounded
@pytest.mark.parametrize("tol", [1e-300, 1e-50, 1e-17])
def test_a_tolerance_below_machine_precision_is_refused(tol):
    backend = pendulum.available_backends()[0]
    with pytest.raises(ValueError, match="tol must satisfy tol >=") as info:
        pendulum.simulate(0.01, 0.04, 0.08, 10.0, tol=tol, backend=backend)
    assert "double precision" in str(info.value)


def test_the_scipy_floor_is_its_tightest_tolerance():
    with pytest.raises(ValueError, match="1e-13"):
        pendulum.simulate(0.01, 0.04, 0.08, 10.0, tol=1e-14, backend="scipy")


@pytest.mark.parametrize(
    "kappa, model", [(1 - 1e-12, "exact"), (1 - 1e-12, "rod"), (0.99, "exact")]
)
def test_a_rod_far_off_its_rest_is_refused_up_front_with_the_rest_hint(kappa, model):
    with pytest.raises(ValueError, match="rod_start='rest'"):
        pendulum.simulate(kappa, 0.04, 0.08, 50.0, model=model)


def test_the_rest_start_at_kappa_099_runs_and_conserves_energy():
    tr = pendulum.simulate(0.99, 0.04, 0.08, 50.0, model="exact", rod_start="rest")
    assert tr.energy_drift() < 1e-10 and tr.X[0] == 0.0


@pytest.mark.parametrize("backend", pendulum.available_backends())
def test_a_run_beyond_its_budget_stops_and_says_why(monkeypatch, backend):
    monkeypatch.setattr(simulation, "STEP_FACTOR", 1e-9)
    monkeypatch.setattr(simulation, "_MIN_STEPS", 10)
    monkeypatch.setattr(simulation, "_SCIPY_MIN_BUDGET", 0.0)
    with pytest.raises(IntegrationError, match="STEP_FACTOR"):
        pendulum.simulate(0.01, 0.04, 0.08, 2000.0, backend=backend)


def test_the_cost_estimate_counts_steps():
    est = simulation.estimate_cost("reduced", 0.01, 0.1, 1000.0, "heyoka")
    assert est["steps"] == pytest.approx(1000.0 * 4.0)


# ----------------------------------------------- 5. sweeps keep their results
POINTS = ([0.01, 0.01, 0.01], [0.03, 0.05, 0.04], [0.06, 0.1, 0.08])


@pytest.fixture
def one_point_fails(monkeypatch):
    """The point x0 = 0.05 fails its accuracy check (its run, not its validation)."""
    real = simulation.check_energy

    def check(traj):
        if traj.x0 == 0.05 and traj.t_max > 1:
            raise IntegrationError("synthetic accuracy failure")
        return real(traj)

    monkeypatch.setattr(simulation, "check_energy", check)


def test_simulate_many_stops_at_a_failure_by_default(one_point_fails):
    with pytest.raises(IntegrationError, match=r"point 1 of the sweep \(model='reduced'"):
        pendulum.simulate_many(*POINTS, 100.0, workers=1)


@pytest.mark.parametrize("workers", [1, 2])
def test_simulate_many_keeps_failures_beside_the_results(one_point_fails, workers):
    out = pendulum.simulate_many(*POINTS, 100.0, keep_failures=True, workers=workers)
    assert isinstance(out[1], FailedRun) and out[1].index == 1
    assert out[1].point["x0"] == 0.05 and "point 1 of the sweep" in out[1].message
    for i in (0, 2):  # the finished points are what simulate() gives
        one = pendulum.simulate(POINTS[0][i], POINTS[1][i], POINTS[2][i], 100.0)
        assert np.array_equal(out[i].x, one.x)


def test_a_sweep_error_names_its_point(one_point_fails):
    with pytest.raises(IntegrationError, match=r"point 1 of the sweep \(kappa=0.01, x0=0.05"):
        studies.sweep(*POINTS, theories="slowflow")


def test_a_sweep_keeps_its_results(one_point_fails):
    table = studies.sweep(*POINTS, theories="slowflow", keep_failures=True)
    T = table.get("period")
    assert math.isnan(T[1]) and table.records["numerics"][1] is None
    assert "point 1 of the sweep (kappa=0.01, x0=0.05" in table.notes["numerics"][1]
    # the finished points agree with the slow flow (independent of the sweep)
    assert np.allclose(T[[0, 2]], table.get("period", source="slowflow")[[0, 2]], rtol=0.01)


def test_a_sweep_refused_at_validation_names_its_point():
    with pytest.raises(ValueError, match=r"point 1 of the sweep \(kappa=0.99") as info:
        studies.sweep([0.01, 0.99], 0.04, 0.08, model="exact")
    assert "rod_start='rest'" in str(info.value)


# ------------------------------------------------------ 6. the command line
def _cli(*argv, cwd=None):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.run([sys.executable, "-m", "pendulum", *argv], capture_output=True,
                          text=True, timeout=180, cwd=cwd, env=env)  # fmt: skip


SHORT = ["simulate", "--kappa", "0.05", "--x0", "0.04", "--y0", "0.08", "--t-max", "300"]


def test_two_outputs_on_one_path_are_refused(tmp_path):
    same = tmp_path / "same.png"
    proc = _cli(*SHORT, "--csv", str(same), "--plot", str(same), "--force")
    assert proc.returncode == 2 and "same file" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and not same.exists()


def test_an_existing_output_is_kept_without_force(tmp_path):
    csv = tmp_path / "t.csv"
    csv.write_text("precious\n")
    proc = _cli(*SHORT, "--csv", str(csv))
    assert proc.returncode == 2 and "--force" in proc.stderr
    assert csv.read_text() == "precious\n"
    proc = _cli(*SHORT, "--csv", str(csv), "--force")
    assert proc.returncode == 0 and csv.read_text().startswith("t,x,y")


@pytest.mark.parametrize("text, value", [("-4e-2", -0.04), ("-.04", -0.04), ("-4E-2", -0.04)])
def test_negative_numbers_in_every_form_parse(text, value):
    from pendulum.cli import build_parser

    args = build_parser().parse_args(["simulate", "--kappa", "0.01", "--x0", text, "--y0", "0.08"])
    assert args.x0 == value


def test_numbers_in_messages_print_plainly(tmp_path):
    """A NumPy scalar in a message (a Tracker file with a repeated time) reads as a number."""
    t = np.arange(2000) / 30.0
    t[5] = t[4]
    rows = "\n".join(f"{a:.6f},{0.01 * math.sin(a):.6f},{0.02 * math.cos(a):.6f}" for a in t)
    data = tmp_path / "track.csv"
    data.write_text("mass A\nt,x,y\n" + rows + "\n")
    proc = _cli("analyse", str(data), "--length", "1.0")
    assert proc.returncode == 2 and "np.float" not in proc.stderr
    assert "t[5] = 0.1333" in proc.stderr


def test_the_plain_number_filter():
    from pendulum.cli.args import plain_numbers

    assert plain_numbers("got np.float64(0.0) and np.int64(3)") == "got 0.0 and 3"
