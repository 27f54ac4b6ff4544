"""Tests of pendulum.interactive's widgets, driving the widgets from Python as a user would.

Each test sets control values (``widget.value = ...``, which fires the same
observers a slider release fires in the browser) and checks that the data
plotted and the numbers in the readout change consistently, and agree with
the package called directly. Nothing here is timed: update times are
measured by ``benchmarks/bench_explorer.py``.
"""

import io
import math

import numpy as np
import pytest

ipywidgets = pytest.importorskip("ipywidgets")

import pendulum  # noqa: E402
from pendulum import interactive as widgets  # noqa: E402
from pendulum.interactive import Explorer  # noqa: E402
from pendulum.interactive.explorer import FALLBACK_PERIOD, compute  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"
#: Short modulation periods (T ≈ 130-250) keep every update quick, on either backend.
FAST = dict(kappa=0.03, alpha=0.03, ratio=2.0, n_periods=3.0)


@pytest.fixture
def ex():
    return Explorer(**FAST)


def _ydata(line):
    return np.asarray(line.get_ydata(), dtype=float).copy()


def _band(coll):
    return np.concatenate([p.vertices.ravel() for p in coll.get_paths()]).copy()


# ------------------------------------------------------------- structure
def test_explorer_has_every_control_and_panel(ex):
    assert set(ex.controls) == {
        "kappa",
        "alpha",
        "ratio",
        "model",
        "n_periods",
        "damping",
        "length",
        "overlays",
    }
    assert list(ex.controls["model"].options) == ["linear", "reduced", "exact"]
    assert set(ex.axes) == {"xy", "spectrum", "x", "y"}
    assert ex.image.value[:8] == PNG
    assert ex.result.error is None
    assert "pendulum-error" not in ex.message.value
    html = ex.readout.value
    for text in ("T (modulation period", "T in seconds", "ζ_x", "numerics (reduced)"):
        assert text in html
    # the widget displays as the ipywidgets box
    assert "application/vnd.jupyter.widget-view+json" in ex._repr_mimebundle_()


def test_sliders_do_not_update_continuously(ex):
    for name, w in ex.controls.items():
        if isinstance(w, ipywidgets.widgets.widget_float._Float):
            assert w.continuous_update is False, name


def test_figure_is_updated_in_place(ex):
    fig, axes, image, lines = ex.figure, dict(ex.axes), ex.image, dict(ex.lines)
    n_artists = [len(ax.get_children()) for ax in fig.axes]
    before = bytes(image.value)
    ex.controls["kappa"].value = 0.05
    assert ex.figure is fig and ex.axes == axes and ex.image is image
    assert all(ex.lines[k] is lines[k] for k in lines)
    assert [len(ax.get_children()) for ax in fig.axes] == n_artists
    assert bytes(image.value) != before


def test_cached_panels_match_a_full_draw(ex):
    ex.set(kappa=0.05, alpha=0.04)  # draws over cached panels
    fast = np.asarray(_decode(ex.png()), dtype=int)
    buf = io.BytesIO()
    ex.figure.savefig(buf, format="png")  # a full draw of the same figure
    full = np.asarray(_decode(buf.getvalue()), dtype=int)
    assert fast.shape == full.shape
    differ = np.abs(fast - full).sum(axis=-1) > 60
    # only where data lines cross an axis frame (drawn in a different order)
    assert differ.mean() < 2e-4


def _decode(png):
    from PIL import Image

    return Image.open(io.BytesIO(png)).convert("RGB")


# ------------------------------------------------------ consistent changes
@pytest.mark.simulates  # the explorer on the scipy fallback too
def test_raising_kappa_shortens_T_as_the_package_predicts(ex):
    t_low = ex.values
    x_before = _band(ex.lines["x_band"]) if ex.lines["x_band"].get_visible() else None
    img_before = bytes(ex.image.value)
    ex.controls["kappa"].value = 0.06
    t_high = ex.values
    assert t_high["T_numerics"] < t_low["T_numerics"]
    for src in ("multiscale", "slowflow"):
        if t_low[f"status_{src}"] == "ok" and t_high[f"status_{src}"] == "ok":
            assert t_high[f"T_{src}"] < t_low[f"T_{src}"]
    # the package, called directly, gives the same numbers
    tr = ex.result.trajectory
    direct = pendulum.modulation(
        pendulum.simulate(0.06, 0.03, 0.06, tr.t_max, model="reduced", tol=tr.tol)
    )
    assert t_high["T_numerics"] == pytest.approx(direct.period, rel=1e-9)
    assert t_high["zeta_x_numerics"] == pytest.approx(direct.zeta_x, rel=1e-6)
    # and the picture changed
    assert bytes(ex.image.value) != img_before
    if x_before is not None and ex.lines["x_band"].get_visible():
        assert not np.array_equal(_band(ex.lines["x_band"]), x_before)


def test_readout_shows_the_papers_formula_and_seconds():
    from pendulum import multiscale

    ex = Explorer(**FAST, length=2.0)
    v = ex.values
    pred = multiscale.predict(0.03, 0.03, 0.06)
    assert v["T_multiscale"] == pytest.approx(pred.period)
    assert v["zeta_x_multiscale"] == pytest.approx(pred.zeta_x)
    p = pendulum.Params.from_dimensionless(0.03, l=2.0)
    assert v["T_multiscale_s"] == pytest.approx(p.seconds(pred.period))
    assert v["T_numerics_s"] == pytest.approx(p.seconds(v["T_numerics"]))
    assert f"{pred.period:.4g}" in ex.readout.value
    # a dimensionless T is never written equal to seconds: "T = 703.8 (224.7 s at l = 2 m)"
    title = ex.suptitle.get_text()
    T = ex.result.t_reference
    assert f"T = {T:.4g} ({p.seconds(T):.4g} s at l = 2 m)" in title
    assert f"= {p.seconds(T):.4g} s" not in title


def test_seconds_are_shown_on_a_rigid_support():
    # Params refuses kappa = 0, but the time unit sqrt(l/g) does not need kappa
    ex = Explorer(kappa=0.0, alpha=0.03, ratio=2.0, n_periods=1.0, length=1.0)
    assert ex.result.error is None
    t = ex.result.t_span
    assert ex.result.seconds(t) == pytest.approx(t * math.sqrt(1.0 / 9.81))
    assert f"({ex.result.seconds(t):.4g} s)" in ex.readout.value.replace("−", "-")


def test_rigid_support_says_no_modulation_and_redraws_the_time_axes():
    """κ = 0: no period is predicted, so the title and the time axes name a unit τ, not T;
    the cached panels are redrawn when their labels change, and match a full draw."""
    ex = Explorer(kappa=0.0, alpha=0.03, ratio=2.0, n_periods=1.0)
    assert not ex.result.modulated and ex.result.t_reference == FALLBACK_PERIOD
    title = ex.suptitle.get_text()
    assert "no modulation predicted; τ = 1000" in title and "T =" not in title
    assert all(ex.axes[k].get_xlabel().startswith("t / τ") for k in ("x", "y"))
    assert "= 1 τ, τ = 1000 (a time unit: no modulation predicted)" in ex.readout.value
    # the numerics' Δσ of two equal lines is round-off; the readout shows 0, not 1e−16
    assert abs(ex.values["delta_sigma_numerics"]) < 1e-12
    assert "e−1" not in ex.readout.value and "e-1" not in ex.readout.value
    ex.set(kappa=0.002)
    assert ex.result.modulated and "T = " in ex.suptitle.get_text()
    assert all(ex.axes[k].get_xlabel().startswith("t / T") for k in ("x", "y"))
    ex.set(kappa=0.0)
    fast = np.asarray(_decode(ex.png()), dtype=int)
    buf = io.BytesIO()
    ex.figure.savefig(buf, format="png")
    full = np.asarray(_decode(buf.getvalue()), dtype=int)
    assert (np.abs(fast - full).sum(axis=-1) > 60).mean() < 2e-4


def test_readout_shows_the_slow_flow(ex):
    from pendulum import slowflow

    assert ex.values["T_slowflow"] == pytest.approx(slowflow.predict(0.03, 0.03, 0.06).period)
    assert ex.result.reference == "slow flow"  # the unit of the time span


def test_string_length_changes_seconds_only(ex):
    v1 = ex.values
    ex.controls["length"].value = 0.25
    v2 = ex.values
    assert v2["T_numerics"] == pytest.approx(v1["T_numerics"], rel=1e-12)
    assert v2["T_numerics_s"] == pytest.approx(v1["T_numerics_s"] * math.sqrt(0.25))


def test_time_span_is_in_units_of_the_predicted_period(ex):
    ex.controls["n_periods"].value = 5.0
    r = ex.result
    # the package's one record-length policy: a whole number of time units
    assert r.t_span == math.ceil(5.0 * r.t_reference)
    assert r.trajectory.t_max == pytest.approx(r.t_span)
    assert ex.axes["x"].get_xlim() == pytest.approx((0.0, r.t_span / r.t_reference))


def test_alpha_and_ratio_set_the_release_point(ex):
    ex.set(alpha=0.04, ratio=1.5)
    assert ex.release_point == pytest.approx((0.04, 0.06))
    tr = ex.result.trajectory
    assert (tr.x0, tr.y0) == pytest.approx((0.04, 0.06))
    assert ex.lines["xy0"].get_xdata()[0] == pytest.approx(0.04)
    ex2 = Explorer(kappa=0.03, x0=0.02, y0=0.05, n_periods=3.0)
    assert ex2.release_point == pytest.approx((0.02, 0.05))


def test_a_release_on_the_y_axis_is_a_real_release():
    ex = Explorer(kappa=0.03, x0=0, y0=0.08, n_periods=3.0)
    assert ex.release_point == (0.0, 0.08)
    tr = ex.result.trajectory
    assert ex.result.error is None and (tr.x0, tr.y0) == (0.0, 0.08)
    assert np.max(np.abs(tr.y)) == pytest.approx(0.08, rel=1e-3)  # it swings
    assert "set directly" in ex.readout.value
    # moving α returns to the sliders
    ex.controls["alpha"].value = 0.02
    assert ex.release_point == pytest.approx((0.02, 0.02 * ex.controls["ratio"].value))
    assert "set directly" not in ex.readout.value


def test_a_release_with_a_negative_coordinate_is_a_real_release(ex):
    ex.set(x0=-0.03, y0=0.06)
    assert ex.release_point == pytest.approx((-0.03, 0.06))
    tr = ex.result.trajectory
    assert (tr.x0, tr.y0) == pytest.approx((-0.03, 0.06))
    # mirror symmetry x -> -x of the equations: the same modulation period
    mirrored = pendulum.modulation(
        pendulum.simulate(0.03, 0.03, 0.06, tr.t_max, model="reduced", tol=tr.tol)
    )
    assert ex.values["T_numerics"] == pytest.approx(mirrored.period, rel=1e-6)


def test_a_value_outside_a_slider_is_reported_not_clipped(ex):
    ex.set(kappa=0.15)
    assert ex.controls["kappa"].value == 0.15
    assert ex.result.inputs["kappa"] == 0.15
    assert "outside the slider" in ex.readout.value and "0.15" in ex.readout.value


def test_model_switch_changes_the_numerics_not_the_predictions(ex):
    v_red = ex.values
    ex.controls["model"].value = "linear"
    v_lin = ex.values
    assert ex.result.trajectory.model == "linear"
    assert "numerics (linear)" in ex.readout.value
    zeta = v_lin["zeta_x_numerics"]
    assert zeta is None or abs(zeta) < 1e-6  # no coupling, no side line (bar round-off)
    assert v_lin["T_numerics"] != pytest.approx(v_red["T_numerics"], rel=1e-3)
    assert v_lin.get("T_multiscale") == v_red.get("T_multiscale")
    ex.controls["model"].value = "exact"
    assert ex.result.error is None and ex.result.trajectory.model == "exact"


def test_set_batches_controls_into_one_update(ex):
    n = ex.update_count
    ex.set(kappa=0.04, alpha=0.02, ratio=2.5, model="linear")
    assert ex.update_count == n + 1
    with pytest.raises(ValueError, match="unknown control"):
        ex.set(bogus=1)


def test_overlays_can_be_switched_off(ex):
    ex.controls["overlays"].value = False
    assert len(ex.lines["xy_ms"].get_xdata()) == 0
    assert len(ex.lines["sp_ms"].get_xdata()) == 0
    assert ex.values["T_numerics"] is not None


def test_formula_overlay_is_drawn(ex):
    assert len(ex.lines["xy_ms"].get_xdata()) > 10
    assert len(ex.lines["x_ms_hi"].get_xdata()) > 10
    assert len(ex.lines["sp_ms"].get_xdata()) >= 2


def test_damping_control():
    ex = Explorer(**FAST)
    undamped = ex.result.trajectory
    ex.controls["damping"].value = 0.001
    tr = ex.result.trajectory
    assert ex.result.error is None and tr.damping == pytest.approx(0.001)
    late = tr.t > 0.8 * tr.t_max
    assert np.max(np.abs(tr.y[late])) < 0.8 * np.max(np.abs(undamped.y[late]))
    assert "for reference only" in ex.message.value


# --------------------------------------------------------- invalid input
def test_exact_model_outside_its_domain_shows_a_message(ex):
    good = bytes(ex.image.value)
    ex.set(model="exact", alpha=0.5, ratio=2.0)  # x0² + y0² = 1.25 > 1
    assert ex.result.error is not None
    msg = ex.message.value
    assert "cannot be shown" in msg and "x0**2 + y0**2 &lt; 1" in msg
    assert "Traceback" not in msg + ex.readout.value
    assert bytes(ex.image.value) == good  # the last valid picture stays, dimmed
    assert "pendulum-stale" in ex.image._dom_classes
    # still usable
    ex.controls["alpha"].value = 0.03
    assert ex.result.error is None
    assert "pendulum-error" not in ex.message.value
    assert "pendulum-stale" not in ex.image._dom_classes
    assert bytes(ex.image.value) != good


def test_bob_at_rest_shows_a_message(ex):
    ex.controls["alpha"].value = 0.0
    assert "never moves" in ex.message.value or "both zero" in ex.message.value
    assert "pendulum-error" in ex.message.value


def test_formula_without_a_physical_root_is_not_an_error():
    ex = Explorer(kappa=0.0, alpha=0.03, ratio=2.0, n_periods=1.0)
    assert ex.result.error is None
    assert ex.values["status_multiscale"] == "outside validity"
    assert "paper&#x27;s formulas: outside validity" in ex.readout.value
    assert ex.values["T_numerics"] is None  # κ = 0 released from rest: planar, no modulation


def test_a_failing_drawing_is_contained(ex, monkeypatch):
    def broken(res):
        raise RuntimeError("boom")

    monkeypatch.setattr(ex.plot, "draw", broken)  # the figure (plots.explorer) fails
    ex.controls["kappa"].value = 0.04  # must not raise
    assert "could not draw" in ex.message.value and "boom" in ex.message.value


def test_an_unexpected_failure_is_contained(ex, monkeypatch):
    def broken(res):
        raise KeyError("readout")

    monkeypatch.setattr(ex, "_readout_html", broken)
    ex.controls["kappa"].value = 0.04  # must not raise
    assert "Unexpected problem" in ex.message.value
    monkeypatch.undo()
    ex.controls["kappa"].value = 0.05
    assert "pendulum-error" not in ex.message.value


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(kappa=float("nan")), "kappa"),
        (dict(kappa=1.5), "kappa"),
        (dict(model="spherical"), "model"),
        (dict(damping=0.5), "damping"),
        (dict(n_periods=-1.0), "n_periods"),
        (dict(length=0.0), "length"),
    ],
)
def test_compute_never_raises(kwargs, needle):
    args = dict(kappa=0.03, x0=0.03, y0=0.06, n_periods=3.0)
    args.update(kwargs)
    res = compute(**args)
    assert res.error is not None and needle in res.error


# ------------------------------------------------------- chapter widgets
def test_normal_mode_widget_follows_kappa():
    w = widgets.normal_mode_widget(kappa=0.02)
    v1 = dict(w.values)
    assert w.image.value[:8] == PNG
    assert v1["omega_x"] == pytest.approx(math.sqrt(1 - 0.02))
    # the 3-DOF rod model agrees with the first-order frequency at small κ
    assert v1["omega_x_measured"] == pytest.approx(v1["omega_x"], abs=2e-3)
    w.controls["kappa"].value = 0.1
    v2 = w.values
    assert v2["omega_x"] < v1["omega_x"] and v2["T_precession"] < v1["T_precession"]
    assert v2["omega_X"] == pytest.approx(1 / math.sqrt(0.1))


@pytest.mark.slow
def test_validity_widget_moves_its_cut():
    w = widgets.validity_widget(alpha=0.02, kappas=[0.02, 0.06], alphas=[0.02, 0.04], n_periods=4)
    assert len(w.table) == 4 and w.image.value[:8] == PNG
    before = w.values
    w.controls["alpha"].value = 0.04
    after = w.values
    assert after["alpha"] == pytest.approx(0.04) and before["alpha"] == pytest.approx(0.02)
    for src in ("multiscale", "slowflow"):
        e1, e2 = before[f"error_{src}"], after[f"error_{src}"]
        assert np.all(np.isfinite(e1)) and not np.allclose(e1, e2)


def test_in_voila_reads_the_environment(monkeypatch):
    for k in list(__import__("os").environ):
        if k.startswith("VOILA_"):
            monkeypatch.delenv(k)
    assert not widgets.in_voila()
    monkeypatch.setenv("VOILA_KERNEL_ID", "x")
    assert widgets.in_voila()
