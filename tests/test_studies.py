"""Tests of pendulum.studies against independent computations.

A sweep must give, point by point, what a single ``simulate`` + ``modulation``
(and a direct call of the theory) give; snapshots must agree with the
trajectory they come from.
"""

import math

import numpy as np
import pytest
from conftest import requires_heyoka

import pendulum
from pendulum import studies
from pendulum.records import MODULATION_FIELDS, Modulation

#: The tests marked `simulates` run again on the scipy fallback (make test-no-heyoka).
simulates = pytest.mark.simulates


def _modulation(**fields):
    """A Modulation built by keyword, the fields not given None."""
    blank = dict.fromkeys(MODULATION_FIELDS)
    return Modulation(**{**blank, **fields})


def _independent(kappa, x0, y0, t_max):
    """One simulate + modulation, sampled on the analysis grid of the sweep."""
    run = pendulum.simulate(kappa, x0, y0, t_max=t_max, n=int(round(2 * t_max)) + 1)
    return pendulum.modulation(run)


# ------------------------------------------------------------ record length
def test_record_length():
    assert studies.record_length(500.0, 0.01, n_periods=10) == 5000.0
    assert studies.record_length(50.0, 0.1, n_periods=10) == studies.T_MIN
    assert studies.record_length(1e6, 0.01, n_periods=10) == studies.T_CAP
    # no prediction: the small-amplitude estimate T = π/(κ/2)
    assert studies.record_length(None, 0.01, n_periods=8) == math.ceil(8 * 2 * math.pi / 0.01)
    assert studies.record_length(None, 0.0) == studies.T_CAP


# ------------------------------------------------------------------ sweeps
@requires_heyoka
def test_sweep_kappa_matches_single_runs():
    kappas = [0.02, 0.06]
    table = studies.sweep_kappa(kappas, 0.03, 0.06)
    assert table.parameter == "kappa" and len(table) == 2
    np.testing.assert_array_equal(table.values, kappas)
    assert table.sources == ("numerics", "multiscale")
    from pendulum import multiscale

    for i, k in enumerate(kappas):
        ref = _independent(k, 0.03, 0.06, table.t_max[i])
        got = table.records["numerics"][i]
        for name in ("sigma_x", "sigma_y", "sigma_x_side", "delta_sigma", "zeta_x"):
            assert getattr(got, name) == pytest.approx(getattr(ref, name), rel=1e-9, abs=1e-12)
        pred = multiscale.predict(k, 0.03, 0.06)
        assert table.get("period", source="multiscale")[i] == pytest.approx(pred.period, rel=1e-12)
        # the record holds the requested number of measured periods (or the minimum length)
        assert table.t_max[i] >= min(10 * got.period * 0.98, studies.T_CAP) or table.t_max[
            i
        ] == pytest.approx(studies.T_MIN)


@requires_heyoka
def test_sweep_alpha_release_points_and_frame():
    table = studies.sweep_alpha([0.02, 0.04], kappa=0.01, ratio=2.0, n_periods=6)
    np.testing.assert_allclose(table.x0, [0.02, 0.04])
    np.testing.assert_allclose(table.y0, [0.04, 0.08])
    np.testing.assert_allclose(table.kappa, 0.01)
    df = table.frame()
    assert list(df["alpha"]) == [0.02, 0.04]
    for col in ("delta_sigma_numerics", "delta_sigma_multiscale", "zeta_x_numerics", "t_max"):
        assert col in df.columns
    np.testing.assert_allclose(df["delta_sigma_numerics"], table.get("delta_sigma"))
    rel = table.relative_error("delta_sigma", "multiscale")
    expected = (
        table.get("delta_sigma", source="multiscale") - table.get("delta_sigma")
    ) / table.get("delta_sigma")
    np.testing.assert_allclose(rel, expected)


@requires_heyoka
def test_record_is_rerun_when_prediction_is_too_short():
    # A theory that predicts a modulation ten times too fast: the first record is far
    # too short, and the sweep must notice from the measured period and re-run.
    def hasty(kappa, x0, y0):
        return _modulation(period=20.0, source="hasty")

    table = studies.sweep([0.01], 0.03, 0.06, theories=[hasty], n_periods=6, t_min=200)
    got = table.records["numerics"][0]
    assert table.t_max[0] >= 6 * got.period * 0.999
    ref = _independent(0.01, 0.03, 0.06, table.t_max[0])
    assert got.delta_sigma == pytest.approx(ref.delta_sigma, rel=1e-9)
    assert table.sources == ("numerics", "hasty")


def test_theory_without_answer_is_recorded_as_missing():
    def picky(kappa, x0, y0):
        if kappa < 0.05:
            raise ValueError("no root here")
        return Modulation(
            sigma_x=0.9,
            sigma_x_side=1.1,
            sigma_y=1.0,
            sigma_y_side=0.9,
            delta_sigma=0.05,
            zeta_x=-0.01,
            zeta_y=0.01,
            period=math.pi / 0.05,
            source="picky",
        )

    table = studies.sweep([0.03, 0.08], 0.01, 0.02, theories=[picky], n_periods=4, t_cap=3000)
    assert table.records["picky"][0] is None
    assert "no root here" in table.notes["picky"][0]
    assert np.isnan(table.get("delta_sigma", source="picky")[0])
    assert table.get("delta_sigma", source="picky")[1] == 0.05


@simulates
def test_two_theory_callables_give_two_columns():
    # multiscale.predict and slowflow.predict share a __name__: both must be kept
    from pendulum import multiscale, slowflow

    table = studies.sweep(
        [0.05], 0.03, 0.06, theories=(multiscale.predict, slowflow.predict), n_periods=4
    )
    assert table.sources == ("numerics", "multiscale", "slowflow")
    assert (
        table.get("period", source="multiscale")[0] == multiscale.predict(0.05, 0.03, 0.06).period
    )
    assert table.get("period", source="slowflow")[0] == slowflow.predict(0.05, 0.03, 0.06).period


def test_two_theories_with_one_name_are_refused():
    def predict(kappa, x0, y0):
        return _modulation(period=100.0, source="mine")

    other = lambda kappa, x0, y0: _modulation(period=200.0, source="other")  # noqa: E731
    other.__name__ = "predict"
    with pytest.raises(ValueError, match="distinct names"):
        studies.sweep([0.05], 0.03, 0.06, theories=(predict, other))


@simulates
def test_a_record_too_short_for_its_period_is_noted():
    # t_cap = 100 holds well under one modulation period (T is about 130 at κ = 0.05)
    table = studies.sweep([0.05], 0.03, 0.06, theories=(), t_min=100, t_cap=100)
    m = table.records["numerics"][0]
    assert table.t_max[0] == 100
    note = table.notes["numerics"][0]
    assert note is not None and "record too short" in note and "t_cap" in note
    # a long enough record carries no note
    ok = studies.sweep([0.05], 0.03, 0.06, theories=(), n_periods=4)
    assert ok.notes["numerics"] == (None,)
    assert m.period is None or m.period > 0


@simulates
def test_kappa_zero_has_no_modulation():
    table = studies.sweep([0.0], 0.02, 0.04, theories=(), t_cap=2500)
    m = table.records["numerics"][0]
    assert m.period is None and abs(m.delta_sigma) < 1e-9
    assert table.t_max[0] == 2500


def test_sweep_rejects_bad_input():
    with pytest.raises(ValueError, match="n_periods"):
        studies.sweep([0.01], 0.03, 0.06, n_periods=2)
    with pytest.raises(ValueError, match="values"):
        studies.sweep([0.01, 0.02], 0.03, 0.06, values=[1.0])
    with pytest.raises(ValueError, match="theory"):
        studies.sweep([0.01], 0.03, 0.06, theories=("astrology",))
    with pytest.raises(ValueError, match="kappa"):
        studies.sweep([1.5], 0.03, 0.06)

    def numerics(kappa, x0, y0):  # a theory may not pose as the numerics
        return None

    with pytest.raises(ValueError, match="reserved"):
        studies.sweep([0.01], 0.03, 0.06, theories=[numerics])


def test_table_get_rejects_unknown_names():
    table = studies.SweepTable(
        "kappa",
        np.array([0.01]),
        np.array([0.01]),
        np.array([0.03]),
        np.array([0.06]),
        np.array([2000.0]),
        {"numerics": (None,)},
    )
    assert np.isnan(table.get("period"))
    with pytest.raises(ValueError, match="name"):
        table.get("frequency")
    with pytest.raises(ValueError, match="source"):
        table.get("period", source="slowflow")


# --------------------------------------------------------------- snapshots
@pytest.fixture(scope="module")
def example():
    run = pendulum.simulate(0.01, 0.1, 0.2, t_max=1000.0, n=16001)
    return run, pendulum.modulation(run).period


@simulates
def test_snapshot_ellipse_passes_through_the_bob(example):
    run, T = example
    snaps = studies.evolution_snapshots(run, [0.0, T / 4, T, 1.5 * T])
    for snap in snaps:
        if snap.t > 0:  # integrate independently up to exactly this instant
            end = pendulum.simulate(0.01, 0.1, 0.2, t_max=snap.t, n=2)
            np.testing.assert_allclose(snap.position, [end.x[-1], end.y[-1]], atol=1e-6)
        np.testing.assert_allclose(snap.ellipse[:, 0], snap.position, atol=1e-12)


def test_snapshot_sense_of_rotation_follows_angular_momentum(example):
    run, T = example
    times = [T / 4, T / 2, 1.25 * T, 1.5 * T]
    snaps = studies.evolution_snapshots(run, times)
    for t, snap in zip(times, snaps, strict=True):
        # average the angular momentum over one swing around t, independently
        m = (run.t > t - math.pi) & (run.t < t + math.pi)
        assert snap.rotation == np.sign(np.mean(run.angular_momentum()[m]))
    # the paper's fig:evolution: clockwise before T, counter-clockwise after
    assert [s.rotation for s in snaps] == [-1, -1, 1, 1]


def test_release_is_planar_with_tangency_at_the_ends(example):
    run, T = example
    (snap,) = studies.evolution_snapshots(run, [0.0])
    assert snap.rotation == 0
    ends = sorted(map(tuple, np.round(snap.tangency.T, 6)))
    assert ends == [(-0.1, -0.2), (0.1, 0.2)]


def test_tangency_points_lie_on_the_outer_edge_of_the_pattern(example):
    run, T = example
    snaps = studies.evolution_snapshots(run, [T / 4, T / 2, 0.75 * T])
    theta = np.arctan2(run.y, run.x)
    r = np.hypot(run.x, run.y)
    for snap in snaps:
        assert snap.tangency.shape[1] == 4
        for p in snap.tangency.T:
            ang = math.atan2(p[1], p[0])
            sector = np.abs(np.angle(np.exp(1j * (theta - ang)))) < 0.01
            assert np.hypot(*p) == pytest.approx(r[sector].max(), rel=0.03)


def test_envelope_encloses_the_pattern(example):
    run, T = example
    env = studies.envelope(run, n=80)
    assert env.shape[0] == 2 and env.shape[1] > 100
    assert np.hypot(*env).max() <= np.hypot(run.x, run.y).max() * 1.001


def test_snapshot_times_must_be_inside_the_record(example):
    run, T = example
    with pytest.raises(ValueError, match="times must lie"):
        studies.evolution_snapshots(run, [run.t_max])


# ---------------------------------------------------------- other studies
def test_compare_models_rod_against_reduced():
    cmp = studies.compare_models(0.01, 0.04, 0.08, t_max=1600.0, models=("reduced", "rod"))
    ref, rod = cmp.trajectories
    assert (ref.model, rod.model) == ("reduced", "rod")
    expected = np.max(np.hypot(rod.x - ref.x, rod.y - ref.y))
    assert cmp.max_deviation == pytest.approx(expected)
    assert cmp.relative_deviation == pytest.approx(expected / math.hypot(0.04, 0.08))
    assert cmp.relative_deviation < 0.05


def test_planar_frequencies_against_single_runs_and_small_amplitude_limits():
    amps = np.array([0.05, 0.1])
    w = studies.planar_frequencies(amps, model="reduced", t_max=1000.0)
    run = pendulum.simulate(0.0, 0.0, 0.1, t_max=1000.0)
    assert w[1] == pytest.approx(pendulum.peaks(run.y, run.dt, n=1).frequency[0], rel=1e-12)
    # paraboloid 1 - a²/4, sphere 1 - a²/16, to leading order
    np.testing.assert_allclose((1 - w) / amps**2, 0.25, rtol=0.01)
    ws = studies.planar_frequencies(amps, model="exact", t_max=1000.0)
    np.testing.assert_allclose((1 - ws) / amps**2, 1 / 16, rtol=0.01)


@requires_heyoka
def test_precession_rates_airy():
    a = np.array([0.1])
    rate_p = studies.precession_rates(a, 0.05, model="reduced")
    rate_s = studies.precession_rates(a, 0.05, model="exact")
    assert rate_p[0] / (a[0] * 0.05) == pytest.approx(0.5, rel=0.01)
    assert rate_s[0] / (a[0] * 0.05) == pytest.approx(3 / 8, rel=0.01)


# ----------------------------------------------------------- analytic paths
def test_analytical_path_is_the_theory_sampled():
    from pendulum import theory

    t = np.linspace(0, 500, 1001)
    path = studies.analytical_path(0.01, 0.04, 0.08, t)
    direct = theory.get("multiscale").trajectory(0.01, 0.04, 0.08, t)
    np.testing.assert_array_equal(path.x, direct.x)
    np.testing.assert_array_equal(path.y, direct.y)
    assert isinstance(path, pendulum.Trajectory)
    assert path.model == "multiscale" and path.t_max == 500 and path.dt == 0.5
    # it starts at the release point, at rest
    assert (path.x[0], path.y[0]) == pytest.approx((0.04, 0.08))
    part = path.window(100, 200)
    assert part.t[0] >= 100 and part.t[-1] <= 200 and len(part.x) == len(part.t)
    with pytest.raises(ValueError, match="theor"):
        studies.analytical_path(0.01, 0.04, 0.08, t, theory="guess")


def test_theory_comparison_matches_its_parts():
    from pendulum import multiscale

    c = studies.theory_comparison(0.01, 0.04, 0.08, t_max=4000, samples=5001)
    assert c.measured.period == pytest.approx(
        pendulum.modulation(pendulum.simulate(0.01, 0.04, 0.08, t_max=4000)).period
    )
    assert c.predicted.period == multiscale.predict(0.01, 0.04, 0.08).period
    assert c.record.t_max == pytest.approx(2 * c.measured.period)
    np.testing.assert_array_equal(c.path.t, c.record.t)
    # both start at the release point
    assert (c.record.x[0], c.record.y[0]) == (0.04, 0.08)
    assert c.path.x[0] == pytest.approx(0.04) and c.path.y[0] == pytest.approx(0.08)


def test_progress_bars_do_not_change_the_result(capsys):
    quiet = studies.sweep([0.05], 0.03, 0.06, n_periods=4)
    loud = studies.sweep([0.05], 0.03, 0.06, n_periods=4, progress=True)
    assert loud.get("delta_sigma")[0] == quiet.get("delta_sigma")[0]
    assert "measuring" in capsys.readouterr().err
