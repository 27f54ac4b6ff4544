"""Tests of pendulum.plots: each figure function draws the expected artists.

The checks are on artists (lines, labels, legends, scales), not on pixels.
"""

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.animation import FuncAnimation

import pendulum
from pendulum import plots, studies, typeset
from pendulum.records import Modulation


@pytest.fixture(autouse=True)
def _no_show_and_close(monkeypatch):
    def fail(*args, **kwargs):
        raise AssertionError("plots must never call plt.show()")

    monkeypatch.setattr(plt, "show", fail)
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def run():
    """The paper's example release over about five modulation periods."""
    return pendulum.simulate(0.01, 0.1, 0.2, t_max=2000.0)


@pytest.fixture(scope="module")
def measured(run):
    return pendulum.modulation(run)


def _labelled(ax):
    assert ax.get_xlabel().strip(), "x axis has no label"
    assert ax.get_ylabel().strip(), "y axis has no label"


def _legend(ax):
    leg = ax.get_legend()
    assert leg is not None, "axes have no legend"
    assert all(t.get_text().strip() for t in leg.get_texts())
    return leg


# ------------------------------------------------------------------ style
def test_palette_is_okabe_ito():
    assert len(plots.PALETTE) == 8
    assert plots.PALETTE["blue"] == "#0072B2" and plots.PALETTE["vermillion"] == "#D55E00"
    assert set(plots.COLORS.values()) <= set(plots.PALETTE.values())


def test_style_context_applies_and_restores():
    before = mpl.rcParams["axes.spines.top"]
    with plots.style():
        assert mpl.rcParams["axes.spines.top"] is False
        cycle = [c["color"] for c in mpl.rcParams["axes.prop_cycle"]]
        assert cycle[0] == plots.PALETTE["blue"]
    assert mpl.rcParams["axes.spines.top"] == before


def test_style_keeps_interactive_mode_switched_on_inside():
    # Jupyter's inline backend turns interactive mode on when the first figure is
    # made; if style() restored it, no later figure would be shown in a notebook.
    was = mpl.is_interactive()
    try:
        mpl.interactive(False)
        with plots.style():
            mpl.interactive(True)
        assert mpl.is_interactive()
    finally:
        mpl.interactive(was)


def test_figure_grid():
    fig, axes = plots.figure(nrows=2, ncols=3)
    assert axes.shape == (2, 3)


def test_apparatus():
    fig, axes = plots.apparatus()
    assert len(axes) == 2
    assert all(not ax.axison for ax in axes)
    texts = " ".join(t.get_text() for ax in axes for t in ax.texts)
    for sym in ("$l$", "$X$", "$y$"):
        assert sym in texts


# ------------------------------------------------------------ time series
def test_time_series(run):
    fig, axes = plots.time_series(run, period=400.0)
    assert len(axes) == 2
    for ax, comp in zip(axes, ("x", "y"), strict=True):
        data = ax.get_lines()[0]
        np.testing.assert_array_equal(data.get_ydata(), getattr(run, comp))
        assert ax.get_ylabel().strip()
        _legend(ax)
    assert axes[-1].get_xlabel().strip()
    # multiples of T inside the record: 400, ..., 2000
    assert sum(1 for ln in axes[0].get_lines() if ln.get_linestyle() == ":") >= 4


def test_time_series_window_and_axes(run):
    fig, ax = plt.subplots()
    fig2, axes = plots.time_series(run, components=("y",), axes=[ax], t_range=(0, 100))
    assert fig2 is fig
    assert ax.get_lines()[0].get_xdata().max() <= 100


def test_time_series_bad_axes(run):
    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="one Axes per component"):
        plots.time_series(run, axes=[ax])


# ------------------------------------------------------------- trajectory
def test_trajectory(run):
    fig, ax = plots.path(run)
    lines = ax.get_lines()
    assert len(lines) == 2  # the path and the release point
    np.testing.assert_array_equal(lines[0].get_xdata(), run.x)
    assert lines[1].get_xdata()[0] == run.x0
    assert ax.get_aspect() == 1.0
    _labelled(ax)
    _legend(ax)


def test_trajectory_into_given_axes(run):
    fig, axes = plots.figure(nrows=1, ncols=2)
    out_fig, out_ax = plots.path(run, ax=axes[1], mark_release=False)
    assert out_fig is fig and out_ax is axes[1]
    assert len(axes[1].get_lines()) == 1


# --------------------------------------------------------------- spectrum
def test_spectrum_labels_measured_lines(run, measured):
    fig, ax = plots.spectrum(run, modulation=measured)
    assert ax.get_yscale() == "log"
    curves = [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 2]
    assert len(curves) == 2
    labels = {t.get_text() for t in ax.texts}
    assert labels == {r"$\sigma_x$", r"$\sigma_x'$", r"$\sigma_y$", r"$\sigma_y'$"}
    lo, hi = ax.get_xlim()
    assert lo < measured.sigma_y_side and measured.sigma_x_side < hi
    _labelled(ax)
    _legend(ax)


def test_spectrum_marks_theory(run, measured):
    theory = Modulation(
        sigma_x=0.98,
        sigma_x_side=1.0,
        sigma_y=0.99,
        sigma_y_side=0.97,
        delta_sigma=0.01,
        zeta_x=-0.3,
        zeta_y=0.4,
        period=314.0,
        source="multiscale",
    )
    fig, ax = plots.spectrum(run, theory=theory, window=None)
    ticks = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == 2]
    assert sorted(ln.get_xdata()[0] for ln in ticks) == sorted([0.98, 1.0, 0.99, 0.97])
    assert ax.get_xlim() == (0.0, 3.5)
    assert any("paper's formulas" in t.get_text() for t in _legend(ax).get_texts())


def test_comparison(run, measured):
    fig, axes = plots.comparison(run, run, measured, predicted=measured)
    assert len(axes) == 3
    assert axes[0].get_title() == "numerical" and axes[1].get_title() == "analytical"
    assert axes[2].get_yscale() == "log"


# -------------------------------------------------------------- evolution
def test_evolution_panels(run, measured):
    T = measured.period
    times = np.linspace(0, 2 * T, 9)
    snaps = studies.evolution_snapshots(run, times)
    env = studies.envelope(run.window(0, 2 * T), n=60)
    fig, axes = plots.evolution(run.window(0, 2 * T), snaps, envelope=env, period=T)
    assert len(axes) == 9
    for ax, snap in zip(axes, snaps, strict=True):
        xs = [ln.get_xdata() for ln in ax.get_lines()]
        assert any(np.array_equal(x, snap.ellipse[0]) for x in xs), "ellipse missing"
        sense = {1: "counter-clockwise", -1: "clockwise", 0: "planar"}[snap.rotation]
        assert ax.get_title().endswith(sense)
    assert len(fig.legends) == 1
    assert len(fig.legends[0].get_texts()) == 5


# ----------------------------------------------------------------- energy
def test_energy(run):
    other = pendulum.simulate(0.01, 0.1, 0.2, t_max=2000.0, model="linear")
    fig, ax = plots.energy([run, other])
    assert ax.get_yscale() == "log"
    assert len(ax.get_lines()) == 3  # two runs and machine epsilon
    _labelled(ax)
    assert len(_legend(ax).get_texts()) == 3


def test_deviation(run):
    other = pendulum.simulate(0.01, 0.1, 0.2, t_max=2000.0, model="linear")
    fig, ax = plots.deviation(run, other)
    d = ax.get_lines()[0].get_ydata()
    expected = np.hypot(other.x - run.x, other.y - run.y) / np.hypot(0.1, 0.2)
    np.testing.assert_allclose(d, np.maximum(expected, 1e-16))
    _labelled(ax)
    _legend(ax)
    short = pendulum.simulate(0.01, 0.1, 0.2, t_max=100.0)
    with pytest.raises(ValueError, match="same time grid"):
        plots.deviation(run, short)


# ----------------------------------------------------------------- sweeps
def _table():
    """A sweep table made by hand: plots must draw what the table holds."""
    k = np.array([0.01, 0.02, 0.03])

    def rec(src, scale):
        return tuple(
            Modulation(
                sigma_x=1 - v,
                sigma_x_side=1 + v,
                sigma_y=1.0,
                sigma_y_side=1 - 2 * v,
                delta_sigma=scale * v,
                zeta_x=-scale * v,
                zeta_y=v,
                period=np.pi / v,
                source=src,
            )
            for v in k
        )

    return studies.SweepTable(
        parameter="kappa",
        values=k,
        kappa=k,
        x0=np.full(3, 0.03),
        y0=np.full(3, 0.06),
        t_max=np.full(3, 2000.0),
        records={"numerics": rec("numerics", 0.5), "multiscale": rec("multiscale", 0.49)},
    )


def test_sweep_one_quantity():
    table = _table()
    fig, ax = plots.sweep(table, "delta_sigma")
    marks, line = ax.get_lines()
    np.testing.assert_allclose(marks.get_ydata(), table.get("delta_sigma"))
    np.testing.assert_allclose(line.get_ydata(), table.get("delta_sigma", source="multiscale"))
    assert marks.get_linestyle() == "None" and line.get_linestyle() == "-"
    _labelled(ax)
    assert [t.get_text() for t in _legend(ax).get_texts()] == [
        "numerics",
        "paper's formulas",
    ]


def test_sweep_absolute_value():
    fig, ax = plots.sweep(_table(), "zeta_x", absolute=True)
    assert np.all(ax.get_lines()[0].get_ydata() > 0)
    assert "|" in ax.get_ylabel()


def test_sweep_panels():
    fig, axes = plots.sweep_panels(_table())
    assert len(axes) == 4
    for ax in axes:
        assert len(ax.get_lines()) == 2
        _labelled(ax)
        _legend(ax)
    assert "x_0=0.03" in fig._suptitle.get_text()


def test_curves_needs_labels():
    with pytest.raises(ValueError, match="xlabel and ylabel"):
        plots.curves([1, 2], measured={"a": [1, 2]})
    fig, ax = plots.curves(
        [1, 2],
        measured={"a": [1, 2]},
        reference={"b": [2, 3]},
        xlabel="$a$ ($l$)",
        ylabel=r"$\omega$ ($\omega_y$)",
    )
    assert len(ax.get_lines()) == 2
    _legend(ax)


# -------------------------------------------------------------- animation
def test_animation(run):
    anim = plots.animation(run, n_frames=5)
    assert isinstance(anim, FuncAnimation)
    anim._draw_frame(4)
    anim._draw_was_started = True  # drawn by hand: no "deleted without rendering" warning
    ax = anim._fig.axes[0]
    past, recent, bob = ax.get_lines()
    assert bob.get_xdata()[0] == run.x[-1]
    assert len(recent.get_xdata()) > 10
    _labelled(ax)
    _legend(ax)
    with pytest.raises(ValueError, match="n_frames"):
        plots.animation(run, n_frames=1)


def test_animation_html_is_small(run):
    html = plots.animation_html(run.window(0, 300), n_frames=4)
    assert "<script" in html and "data:image/jpeg;base64" in html
    assert len(html) < 150_000


def test_animation_frames_keep_the_figure_dpi_under_the_house_style(run):
    """In a kernel the house style sets savefig.dpi = 150; the frames stay at the
    animation's own dpi (80), so its pixel size, not three times the pixels."""
    import base64
    import io
    import re

    from PIL import Image

    with mpl.rc_context({"savefig.dpi": 150}):
        html = plots.animation_html(run.window(0, 300), n_frames=3)
    first = re.search(r'frames\[0\] = "data:image/jpeg;base64,([^"]+)"', html).group(1)
    image = Image.open(io.BytesIO(base64.b64decode(first.replace("\\n", ""))))
    width, height = 3.7, 4.1  # plots.animation's default figsize, at its dpi=80
    assert image.size == (round(width * 80), round(height * 80)), image.size


# ---------------------------------------------------------------- typeset
def test_dot_notation_and_typeset():
    import sympy as sp

    t = sp.Symbol("t")
    x = sp.Function("x")(t)
    expr = sp.diff(x, t, 2) + x * sp.diff(x, t) ** 2
    compact = plots.dot_notation(expr)
    assert not compact.atoms(sp.Derivative) and not compact.atoms(sp.Function)
    tex = plots.typeset({"x": expr}).data
    assert r"\ddot{x}" in tex and r"\dot{x}" in tex and r"\text{x:}" in tex
    assert tex.startswith(r"\begin{aligned}") and "= 0" in tex
    # slow-time derivatives of the multiple-scales method become D operators
    T0, T1 = sp.symbols("T_0 T_1")
    A = sp.Function("A")(T0, T1)
    tex = plots.typeset(sp.Eq(sp.Symbol("f"), sp.diff(A, T0) ** 2 + sp.diff(A, T1, T0))).data
    assert r"\left(\mathrm{D}_{0} A\right)^{2}" in tex and r"\mathrm{D}_{1} \mathrm{D}_{0} A" in tex
    # a matrix as an unevaluated pair, and wrapping of long sums
    tex = plots.typeset([(sp.Symbol("M"), sp.eye(2))]).data
    assert "M &=" in tex and "matrix" in tex
    long = sum(sp.Symbol(f"a_{k}") for k in range(9))
    assert plots.typeset(sp.Eq(sp.Symbol("s"), long), wrap=3).data.count(r"\qquad") == 2


def test_comparison_uses_the_longer_record_for_the_spectrum(run, measured):
    short = run.window(0, 800)
    fig, axes = plots.comparison(short, short, measured, spectrum_of=run)
    assert f"{run.t_max:.0f}" in axes[2].get_title(loc="left")


# ------------------------------------------------- options added to the figures
def test_energy_signed_in_units_of_epsilon(run):
    eps = np.finfo(float).eps
    fig, ax = plots.energy(run, signed=True, unit=eps, unit_label=r"$\varepsilon$")
    assert ax.get_yscale() == "linear"
    e = run.energy()
    (line, zero) = ax.get_lines()  # the run and the dotted zero line, no epsilon line
    np.testing.assert_allclose(line.get_ydata(), (e - e[0]) / abs(e[0]) / eps)
    assert np.all(np.asarray(zero.get_ydata()) == 0.0)
    assert r"units of $\varepsilon$" in ax.get_ylabel()
    # without a unit: the plain signed error
    fig, ax = plots.energy(run, signed=True)
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), (e - e[0]) / abs(e[0]))
    assert "units of" not in ax.get_ylabel()
    for bad in ({"unit": eps}, {"signed": True, "unit": -1.0}, {"signed": True, "unit": 0.0}):
        with pytest.raises(ValueError, match="unit"):
            plots.energy(run, **bad)


@pytest.mark.parametrize("decades", [2.0, 6.5])
def test_deviation_axis_spans_the_stated_decades(run, decades):
    other = pendulum.simulate(0.01, 0.1, 0.2, t_max=2000.0, model="linear")
    fig, ax = plots.deviation(run, other, decades=decades)
    top = (np.hypot(other.x - run.x, other.y - run.y) / np.hypot(0.1, 0.2)).max()
    low, high = ax.get_ylim()
    assert np.isclose(np.log10(top / low), decades)  # `decades` below the largest distance
    assert low < top < high
    with pytest.raises(ValueError, match="decades"):
        plots.deviation(run, other, decades=0)


def test_trajectory_one_swing_in(run):
    k = 10
    fig, ax = plots.path(run, one_swing_in=k)
    path = ax.get_lines()[0]
    x, y = np.asarray(path.get_xdata(), float), np.asarray(path.get_ydata(), float)
    per = round(2 * np.pi / run.dt)  # samples per swing
    gaps = np.isnan(x)
    n_swings = len(range(0, len(run.t) - per, per * k))
    assert gaps.sum() == n_swings and np.array_equal(gaps, np.isnan(y))
    # each piece is a little over one swing of the record, starting every k swings
    pieces = np.split(x, np.flatnonzero(gaps))
    starts = [p[~np.isnan(p)][0] for p in pieces if np.any(~np.isnan(p))]
    np.testing.assert_array_equal(starts, run.x[: n_swings * per * k : per * k])
    assert per < np.count_nonzero(~gaps) / n_swings < 1.2 * per
    assert np.count_nonzero(~gaps) < len(run.t) / (k / 2)  # far fewer points than the record
    assert f"one swing in {k}" in path.get_label()
    for bad in (0, True, 2.5):
        with pytest.raises(ValueError, match="one_swing_in"):
            plots.path(run, one_swing_in=bad)


def test_animation_html_alt_text(run):
    alt = 'The bob traces an ellipse & turns "slowly"'
    html = plots.animation_html(run.window(0, 300), n_frames=3, alt=alt)
    assert '<img alt="The bob traces an ellipse &amp; turns &quot;slowly&quot;" id=' in html
    default = plots.animation_html(run.window(0, 300), n_frames=3)
    assert '<img alt="Animation in 3 frames of the bob' in default


def test_typeset_breaks_a_long_sum_for_a_phone_by_default():
    import sympy as sp

    x = sp.Symbol("x")
    long = sum(sp.Symbol(f"a_{k}") * x**k / sp.Symbol(f"l_{k}") ** 2 for k in range(1, 12))
    assert len(sp.latex(long)) > typeset.PHONE_CHARS
    tex = plots.typeset(sp.Eq(sp.Symbol("s"), long)).data
    body = tex.removeprefix(r"\begin{aligned}").removesuffix(r"\end{aligned}")
    lines = body.split(r" \\ ")
    assert len(lines) >= 2
    assert all(len(line.replace(r"& \qquad", "")) < typeset.PHONE_CHARS + 25 for line in lines)
    assert sum(line.count("a_{") for line in lines) == 11  # no term lost or repeated
    short = sp.Symbol("a") + sp.Symbol("b")
    assert r"\qquad" not in plots.typeset(sp.Eq(sp.Symbol("s"), short)).data
