"""pendulum.lab.analyse: measured data in seconds and metres back to the paper's units.

The reference is always :func:`pendulum.modulation` of a simulation, measured in the
dimensionless units directly; the data handed to :func:`analyse` are that simulation
converted to seconds and metres (or pixels) here, in the test, and then spoiled the
way a camera spoils them (offset, tilt, uneven frames, noise, damping).
"""

import functools
import math
import warnings

import numpy as np
import pytest

import pendulum
from pendulum import slowflow
from pendulum.lab import Measurement, load_csv, synthetic_measurement
from pendulum.lab import analyse as _analyse

# The lines and fields, without the sub-window error bars (tests/test_lab_recovery.py
# checks those): a quarter of the cost.
analyse = functools.partial(_analyse, windows=0)

KAPPA, X0, Y0 = 0.05, 0.05, 0.1  # T ≈ 133 (dimensionless): 7.5 periods in t = 1000
T_MAX = 1000.0
L, G = 0.8, 9.79  # a bench-top pendulum, and not quite the default g
OMEGA = math.sqrt(G / L)
FREQUENCIES = ("sigma_x", "sigma_x_side", "sigma_y", "sigma_y_side")


@pytest.fixture(scope="module")
def traj():
    """Released from rest, sampled at 30 frames per second of the real pendulum."""
    n = int(T_MAX / OMEGA * 30) + 1
    return pendulum.simulate(KAPPA, X0, Y0, t_max=T_MAX, n=n)


@pytest.fixture(scope="module")
def reference(traj):
    return pendulum.modulation(traj)


def _si(traj):
    """The trajectory as a camera would give it: seconds and metres."""
    return traj.t / OMEGA, traj.x * L, traj.y * L


def _close(mod, ref, freq=1e-7, zeta=1e-4):
    """Agreement to NAFF's accuracy over 7.5 modulation periods (the reference is
    decimated to dt ≈ 1 by pendulum.modulation; analyse keeps the frame rate)."""
    for k in FREQUENCIES:
        assert getattr(mod, k) == pytest.approx(getattr(ref, k), rel=freq), k
    assert mod.delta_sigma == pytest.approx(ref.delta_sigma, rel=100 * freq)
    assert mod.period == pytest.approx(ref.period, rel=100 * freq)
    assert mod.zeta_x == pytest.approx(ref.zeta_x, rel=zeta)
    assert mod.zeta_y == pytest.approx(ref.zeta_y, rel=zeta)


# ------------------------------------------------------------- units
def test_analyse_in_seconds_and_metres_recovers_numerical_modulation(traj, reference):
    t, x, y = _si(traj)
    mod = analyse(t, x, y, length=L, g=G)
    assert mod.source == "experiment"
    _close(mod, reference)
    # The SI readouts, converted independently through Params.
    p = pendulum.Params(l=L, m=0.2, k=0.2 * G / (KAPPA * L), M_star=0.02, g=G)
    assert mod.omega_y == pytest.approx(p.omega_y, rel=1e-14)
    assert mod.period_s == pytest.approx(p.seconds(reference.period), rel=1e-7)
    assert mod.frequencies_hz["sigma_y"] == pytest.approx(p.hertz(reference.sigma_y), rel=1e-8)
    assert mod.duration_s == pytest.approx(t[-1], rel=1e-12)
    assert mod.resampled is False
    assert mod.n_periods == pytest.approx(T_MAX / reference.period, rel=1e-6)


def test_same_sampling_gives_the_same_numbers_to_rounding(traj):
    """Without decimation on either side, only the units differ: any slip in ω_y,
    2π or the length shows at 1e-10."""
    ref = pendulum.modulation(traj, analysis_dt=traj.dt)
    t, x, y = _si(traj)
    mod = analyse(t, x, y, length=L, g=G, rotate=0.0)  # auto finds ~1e-5 rad of nothing
    _close(mod, ref, freq=1e-11, zeta=1e-9)


def test_analyse_fields_compare_with_theories_field_by_field(traj):
    t, x, y = _si(traj)
    mod = analyse(t, x, y, length=L, g=G)
    slow = slowflow.predict(KAPPA, X0, Y0)
    err = mod.relative_error(slow)
    assert set(err) == set(pendulum.records.MODULATION_FIELDS)
    assert abs(err["period"]) < 0.02  # the slow flow's documented accuracy
    assert abs(err["sigma_x"]) < 1e-3


def test_pixels_with_a_scale_equal_metres(traj, reference):
    t, x, y = _si(traj)
    metres_per_pixel = 0.8 / 1920
    mod = analyse(t, x / metres_per_pixel, y / metres_per_pixel, length=L, g=G,
                  scale=metres_per_pixel)  # fmt: skip
    _close(mod, reference)


def test_clock_origin_does_not_matter(traj, reference):
    t, x, y = _si(traj)
    mod = analyse(t + 1234.5, x, y, length=L, g=G)
    _close(mod, reference)


# ------------------------------------------------ the camera's view
def test_offset_of_the_camera_origin_is_removed(traj, reference):
    t, x, y = _si(traj)
    mod = analyse(t, x + 0.31, y - 0.12, length=L, g=G)
    _close(mod, reference)
    ox, oy = mod.offset_m
    assert ox == pytest.approx(0.31, abs=2e-3) and oy == pytest.approx(-0.12, abs=2e-3)


@pytest.mark.parametrize("theta", [0.3, -1.2, math.pi / 2])
def test_rotate_undoes_a_turned_camera(traj, reference, theta):
    t, x, y = _si(traj)
    # Camera axes turned by theta counter-clockwise from the rod's axes:
    xc = x * math.cos(theta) + y * math.sin(theta)
    yc = -x * math.sin(theta) + y * math.cos(theta)
    mod = analyse(t, xc, yc, length=L, g=G, rotate=theta)
    _close(mod, reference)


def test_an_uncorrected_tilt_is_visible(traj, reference):
    t, x, y = _si(traj)
    theta = 0.3
    xc = x * math.cos(theta) + y * math.sin(theta)
    yc = -x * math.sin(theta) + y * math.cos(theta)
    mod = analyse(t, xc, yc, length=L, g=G, rotate=0.0)
    assert abs(mod.meta["h_x"] / reference.meta["h_x"] - 1) > 0.01  # the test can fail


@pytest.mark.parametrize("theta", [0.3, -0.05, 1.2])
def test_auto_rotation_finds_the_tilt(traj, reference, theta):
    """rotate="auto" (the default) turns the camera's axes back onto the rod's."""
    t, x, y = _si(traj)
    xc = x * math.cos(theta) + y * math.sin(theta)  # camera turned by theta
    yc = -x * math.sin(theta) + y * math.cos(theta)
    mod = analyse(t, xc, yc, length=L, g=G)
    assert mod.rotation_method.startswith("auto")
    assert mod.rotation == pytest.approx(theta, abs=1e-4)
    _close(mod, reference)


def test_flipped_image_axis_changes_no_field(traj, reference):
    t, x, y = _si(traj)
    mod = analyse(t, x, -y, length=L, g=G)  # image y points down
    _close(mod, reference)


def test_planar_swing_has_no_modulation_and_is_not_refused():
    planar = pendulum.simulate(KAPPA, 0.0, Y0, t_max=400, n=4001)  # along the rod only
    t, x, y = _si(planar)
    rng = np.random.default_rng(8)
    mod = analyse(t, x + rng.normal(0, 1e-4, len(x)), y, length=L, g=G, n_lines=np.int64(4))
    ref = pendulum.modulation(planar)
    assert ref.sigma_x is None and ref.period is None
    assert mod.period is None and mod.delta_sigma is None and mod.n_periods is None
    assert mod.sigma_x is None and mod.insignificant == ["x"]
    assert mod.sigma_y == pytest.approx(ref.sigma_y, rel=1e-7)


# ------------------------------------------------------- sampling
def test_uneven_sampling_is_resampled_and_said_so():
    # The truth on a fine even grid; the "camera" keeps irregularly spaced frames.
    n_fine = int(T_MAX / OMEGA * 240) + 1
    fine = pendulum.simulate(KAPPA, X0, Y0, t_max=T_MAX, n=n_fine)
    ref = pendulum.modulation(fine)
    rng = np.random.default_rng(7)
    steps = rng.integers(4, 13, size=n_fine // 4)  # 20 to 60 frames per second
    idx = np.cumsum(np.concatenate([[0], steps]))
    idx = idx[idx < n_fine]
    t, x, y = _si(fine)
    mod = analyse(t[idx], x[idx], y[idx], length=L, g=G)
    assert mod.resampled is True
    assert "resampled" in mod.sampling and "spline" in mod.sampling
    assert mod.n_input == len(idx)
    _close(mod, ref, freq=1e-6, zeta=1e-3)


def test_times_printed_with_few_digits_count_as_even(traj, reference):
    t, x, y = _si(traj)
    mod = analyse(np.round(t, 3), x, y, length=L, g=G)
    assert mod.resampled is False
    assert "rounding" in mod.sampling
    _close(mod, reference, freq=3e-6, zeta=1e-4)  # t rounded to 1 ms: dt to 1.5e-6


def test_a_gap_too_long_to_bridge_is_refused(traj):
    t, x, y = _si(traj)
    keep = np.ones(len(t), bool)
    keep[3000:3040] = False  # 1.3 s missing: more than a quarter swing (0.45 s)
    with pytest.raises(ValueError, match="gap"):
        analyse(t[keep], x[keep], y[keep], length=L, g=G)


# ------------------------------------------------ noise and damping
def test_noise_and_pixels_leave_the_fields_nearly_unchanged():
    clean = synthetic_measurement(KAPPA, X0, Y0, L, 320, noise=0, pixel=0, g=G)
    noisy = synthetic_measurement(KAPPA, X0, Y0, L, 320, noise=1e-3, pixel=1e-3, g=G, seed=3)
    a = analyse(clean.t, clean.x, clean.y, length=L, g=G)
    b = analyse(noisy.t, noisy.x, noisy.y, length=L, g=G)
    # A line of amplitude A in white noise s over N samples and a record of length
    # t_rec: frequency error ~ 3 s / (A sqrt(N) t_rec) ~ 2e-6 for the main lines
    # (A ≈ 4-8 cm), ~5e-5 for the side lines (A ≈ 1-2 mm).
    for k in ("sigma_x", "sigma_y"):
        assert getattr(b, k) == pytest.approx(getattr(a, k), rel=2e-5), k
    for k in ("sigma_x_side", "sigma_y_side"):
        assert getattr(b, k) == pytest.approx(getattr(a, k), rel=3e-4), k
    assert b.period == pytest.approx(a.period, rel=2e-3)
    assert b.zeta_x == pytest.approx(a.zeta_x, rel=0.1)
    assert b.zeta_y == pytest.approx(a.zeta_y, rel=0.1)


def test_tracking_noise_is_estimated():
    m = synthetic_measurement(KAPPA, X0, Y0, L, 320, noise=1e-3, pixel=0, g=G, seed=9)
    mod = analyse(m.t, m.x, m.y, length=L, g=G)
    assert mod.noise_m["x"] == pytest.approx(1e-3, rel=0.15)
    assert mod.noise_m["y"] == pytest.approx(1e-3, rel=0.15)
    assert mod.insignificant == []


def test_side_lines_lost_in_noise_give_no_zeta():
    # kappa = 0.2, small release: zeta_x ~ 1.5e-3, side line ~ 25 µm; noise 1 mm.
    traj = pendulum.simulate(0.2, 0.02, 0.04, t_max=600)
    t, x, y = _si(traj)
    rng = np.random.default_rng(10)
    clean = analyse(t, x, y, length=L, g=G)
    assert clean.zeta_x is not None and abs(clean.zeta_x) < 0.01
    noisy = analyse(t, x + rng.normal(0, 1e-3, len(t)), y + rng.normal(0, 1e-3, len(t)),
                    length=L, g=G)  # fmt: skip
    # Either no line near 2σ_y − σ_x is found, or the one found is not significant:
    assert noisy.zeta_x is None and noisy.sigma_x_side is None
    assert noisy.zeta_y is None and noisy.sigma_y_side is None
    assert noisy.period == pytest.approx(clean.period, rel=0.01)  # main lines stand out


@pytest.mark.parametrize("times_floor, kept", [(4.5, False), (12, True)])
def test_side_line_significance_threshold(times_floor, kept):
    """Two tones in x and one in y (not a pendulum): the side line of x, at
    2σ_y − σ_x, is kept only if it stands SIGNIFICANCE times above the noise."""
    n, dt = 9600, 0.1  # dimensionless; L = 1 m and g = 1 m/s² make seconds = units
    tau = np.arange(n) * dt
    sx, sy, noise = 0.98, 0.99, 1e-3
    floor = noise * math.sqrt(6 / n)  # rms line amplitude of white noise (Hann window)
    rng = np.random.default_rng(12)
    x = 0.05 * np.cos(sx * tau) + times_floor * floor * np.cos((2 * sy - sx) * tau)
    y = 0.1 * np.cos(sy * tau)
    mod = analyse(tau, x + rng.normal(0, noise, n), y, length=1.0, g=1.0)
    lines = mod.meta["lines_x"]  # NAFF finds the side line either way (above the noise peaks)
    assert np.min(np.abs(lines.frequency - (2 * sy - sx))) < 1e-3
    assert mod.noise_m["x"] == pytest.approx(noise, rel=0.1)
    assert mod.period == pytest.approx(math.pi / (sy - sx), rel=1e-3)
    if kept:
        assert mod.sigma_x_side == pytest.approx(2 * sy - sx, abs=1e-3)
        assert mod.zeta_x == pytest.approx(times_floor * floor / 0.05, rel=0.2)
    else:
        assert mod.sigma_x_side is None and mod.zeta_x is None
        assert mod.insignificant == ["sigma_x_side"]


def test_pure_noise_is_refused(good):
    rng = np.random.default_rng(11)
    noise = _with(
        good, x=rng.normal(0, 1e-3, len(good["t"])), y=rng.normal(0, 1e-3, len(good["t"]))
    )
    with pytest.raises(ValueError, match="noise"):
        analyse(**noise)


def test_damping_rate_is_recovered():
    truth = 3e-4  # amplitude 1/e time of 1/(3e-4 ω_y) ≈ 15 min: a heavy bob
    m = synthetic_measurement(KAPPA, X0, Y0, L, 320, damping=truth, g=G, seed=4)
    mod = analyse(m.t, m.x, m.y, length=L, g=G)
    assert mod.damping == pytest.approx(truth, rel=0.03)
    assert mod.damping_error < 0.05 * truth
    assert mod.damping_per_s == pytest.approx(truth * OMEGA, rel=0.03)
    assert mod.quality_factor == pytest.approx(1 / (2 * truth), rel=0.03)


def test_undamped_record_reports_no_damping(traj):
    t, x, y = _si(traj)
    mod = analyse(t, x, y, length=L, g=G)
    assert abs(mod.damping) < 1e-5
    assert mod.amplitude_factor_mid == pytest.approx(1, abs=5e-3)


@pytest.mark.parametrize("damping", [1e-4, 4e-4])
def test_damped_record_measures_the_modulation_at_its_mid_amplitude(damping):
    """NAFF on the raw decaying signal: the fields are those of an undamped pendulum
    released at the amplitude the damped one has in the middle of the record."""
    damped = pendulum.simulate(KAPPA, X0, Y0, t_max=T_MAX, damping=damping)
    t, x, y = _si(damped)
    mod = analyse(t, x, y, length=L, g=G)
    f = mod.amplitude_factor_mid
    assert f == pytest.approx(math.exp(-damping * T_MAX / 2), rel=0.01)
    mid = pendulum.modulation(pendulum.simulate(KAPPA, f * X0, f * Y0, t_max=T_MAX))
    for k in FREQUENCIES:
        assert getattr(mod, k) == pytest.approx(getattr(mid, k), rel=2e-4), k
    assert mod.period == pytest.approx(mid.period, rel=0.005)
    assert mod.zeta_x == pytest.approx(mid.zeta_x, rel=0.05)
    # ... and not those at the release amplitude, once the decay is noticeable:
    start = pendulum.modulation(pendulum.simulate(KAPPA, X0, Y0, t_max=T_MAX))
    if damping > 2e-4:
        assert abs(mod.zeta_x / start.zeta_x - 1) > 0.1


def test_t_release_refers_the_sign_of_zeta_to_the_release(reference):
    # Filming starts half a modulation period after release: the relative phase of
    # main and side lines has turned by 2 Δσ (T/2) = π.
    start_s = reference.period / 2 / OMEGA
    m = synthetic_measurement(KAPPA, X0, Y0, L, 320, start_s=start_s, noise=0, pixel=0, g=G)
    assert m.t_release == pytest.approx(-start_s, abs=1 / 30)
    at_release = analyse(m.t, m.x, m.y, length=L, g=G, t_release=m.t_release)
    at_first = analyse(m.t, m.x, m.y, length=L, g=G)
    assert at_release.phase_reference == "release"
    assert np.sign(at_release.zeta_x) == np.sign(reference.zeta_x) == -np.sign(at_first.zeta_x)
    assert np.sign(at_release.zeta_y) == np.sign(reference.zeta_y) == -np.sign(at_first.zeta_y)
    assert abs(at_release.zeta_x) == pytest.approx(abs(at_first.zeta_x), rel=1e-12)


# -------------------------------------------------- synthetic data
def test_synthetic_measurement_is_the_simulation_in_camera_units():
    m = synthetic_measurement(KAPPA, X0, Y0, L, 60, fps=25, noise=0, pixel=0, g=G,
                              offset=(0.1, 0.2), rotate=0.25)  # fmt: skip
    assert isinstance(m, Measurement)
    assert len(m.t) == 60 * 25 + 1 and m.t[1] == pytest.approx(1 / 25)
    assert np.allclose(m.truth.t, m.t * OMEGA)
    th = 0.25  # undo by hand: the camera's axes are turned by +th
    xr, yr = m.x - 0.1, m.y - 0.2
    x = (xr * math.cos(th) - yr * math.sin(th)) / L
    y = (xr * math.sin(th) + yr * math.cos(th)) / L
    direct = pendulum.simulate(KAPPA, X0, Y0, t_max=60 * OMEGA, n=60 * 25 + 1)
    assert np.allclose(x, direct.x, atol=1e-12) and np.allclose(y, direct.y, atol=1e-12)


def test_synthetic_noise_pixels_and_dropped_frames():
    m = synthetic_measurement(KAPPA, X0, Y0, L, 60, noise=1e-3, pixel=2e-3, dropped=0.2,
                              seed=5, g=G)  # fmt: skip
    assert np.allclose(m.x / 2e-3, np.round(m.x / 2e-3))
    assert 0.75 < len(m.t) / (60 * 30 + 1) < 0.85
    assert m.t[0] == 0 and m.t[-1] == pytest.approx(60)
    resid = m.x - m.truth.x * L
    assert 0.7e-3 < np.std(resid) < 1.4e-3
    again = synthetic_measurement(KAPPA, X0, Y0, L, 60, noise=1e-3, pixel=2e-3, dropped=0.2,
                                  seed=5, g=G)  # fmt: skip
    assert np.array_equal(m.x, again.x)


@pytest.mark.parametrize(
    "kw, name",
    [
        (dict(noise=-1e-3), "noise"),
        (dict(pixel=-1), "pixel"),
        (dict(dropped=0.5), "dropped"),
        (dict(fps=0), "fps"),
        (dict(damping=0.2), "damping"),
        (dict(start_s=-1), "start_s"),
        (dict(offset=(0.0, math.nan)), "offset"),
    ],
)
def test_synthetic_bad_input(kw, name):
    with pytest.raises(ValueError, match=name):
        synthetic_measurement(KAPPA, X0, Y0, L, 10, **kw)


# -------------------------------------------------------- CSV files
def test_csv_round_trip_with_tracker_header(tmp_path):
    m = synthetic_measurement(KAPPA, X0, Y0, L, 320, g=G, seed=6)
    path = tmp_path / "track.csv"
    m.to_csv(path)
    assert path.read_text().splitlines()[:2] == ["mass A", "t,x,y"]
    t, x, y = load_csv(path)
    assert np.allclose(t, m.t, atol=1e-6) and np.allclose(x, m.x, rtol=1e-5)
    a = analyse(t, x, y, length=L, g=G)
    b = analyse(m.t, m.x, m.y, length=L, g=G)
    assert a.period == pytest.approx(b.period, rel=1e-4)


def test_load_csv_tab_separated_with_units_extra_columns_and_gaps(tmp_path):
    path = tmp_path / "tracker.txt"
    rows = ["mass A", "t (s)\tx (px)\ty (px)\tv_{x}"]
    rows += [f"{0.1 * k:.3f}\t{k}\t{2 * k}\t0" for k in range(10)]
    rows.insert(5, "0.350\t\t7\t0")  # tracking failed in this frame
    path.write_text("\n".join(rows) + "\n")
    with pytest.warns(UserWarning, match="1 row"):
        tr = load_csv(path)
    assert len(tr.t) == 10 and tr.x[3] == 3 and tr.y[9] == 18


def test_load_csv_other_column_names_and_semicolons(tmp_path):
    path = tmp_path / "export.csv"
    path.write_text("time;X;Y\n0;1;2\n1;3;4\n")
    tr = load_csv(path, columns=("time", "x", "y"))
    assert list(tr.t) == [0, 1] and list(tr.y) == [2, 4]
    with pytest.raises(ValueError, match="header"):
        load_csv(path)


# -------------------------------------------------------- bad input
@pytest.fixture(scope="module")
def good(traj):
    t, x, y = _si(traj)
    return dict(t=t, x=x, y=y, length=L, g=G)


def _with(good, **kw):
    return {**good, **kw}


@pytest.mark.parametrize(
    "change, match",
    [
        (lambda d: _with(d, x=d["x"][:-1]), "same length"),
        (lambda d: _with(d, t=np.stack([d["t"], d["t"]])), "one-dimensional"),
        (lambda d: _with(d, y=np.where(np.arange(len(d["y"])) == 9, np.nan, d["y"])), "finite"),
        (lambda d: _with(d, t=d["t"][::-1].copy()), "strictly increasing"),
        (lambda d: _with(d, t=np.r_[d["t"][:5], d["t"][4], d["t"][6:]]), "strictly increasing"),
        (lambda d: _with(d, t=d["t"][:50], x=d["x"][:50], y=d["y"][:50]), "at least 64"),
        (lambda d: _with(d, t=d["t"][:900], x=d["x"][:900], y=d["y"][:900]), "swings"),
        (lambda d: _with(d, length=0.0), "length"),
        (lambda d: _with(d, length=-1), "length"),
        (lambda d: _with(d, g=math.inf), "g"),
        (lambda d: _with(d, scale=0), "scale"),
        (lambda d: _with(d, rotate=30.0), "rotate"),
        (lambda d: _with(d, t_release=1.0), "t_release"),
        (lambda d: _with(d, method="fourier"), "method"),
        (lambda d: _with(d, n_lines=1), "n_lines"),
        (lambda d: _with(d, min_periods=0.5), "min_periods"),
        (lambda d: _with(d, x=np.zeros_like(d["x"]) + 1, y=np.zeros_like(d["y"])), "never"),
        (lambda d: _with(d, t=d["t"][::12], x=d["x"][::12], y=d["y"][::12]), "frame interval"),
        (lambda d: _with(d, x=["a"] * len(d["x"])), "real numbers"),
    ],
)
def test_bad_input_names_the_parameter(good, change, match):
    with pytest.raises(ValueError, match=match):
        analyse(**change(good))


def test_record_shorter_than_min_periods_is_refused(good, reference):
    n = int(1.5 * reference.period / OMEGA * 30)  # 1.5 modulation periods
    short = _with(good, t=good["t"][:n], x=good["x"][:n], y=good["y"][:n])
    with pytest.raises(ValueError, match="min_periods"):
        analyse(**short)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mod = analyse(**short, min_periods=1)
    assert mod.period == pytest.approx(reference.period, rel=0.05)
