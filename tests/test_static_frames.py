"""The static book's precomputed frames (issue 14, item 4): chapter 3's normal-mode slider,
chapter 1's Explorer on a κ × α grid and chapter 6's validity widget.

For each, three frames are spot-checked against fresh runs at their grid points (new
simulations, not the widgets' caches) and against closed forms or a second theory; the
palette the frames are stored with is measured against the live widget's own PNG.
"""

from __future__ import annotations

import json
import math
import re
import struct

import numpy as np
import pytest

import pendulum
from pendulum.interactive import static_frames
from pendulum.simulation import DEFAULT_GAMMA
from pendulum.spectral import peaks

pytest.importorskip("ipywidgets")
from pendulum import interactive as widgets  # noqa: E402
from pendulum.interactive.explorer_widget import readout_number  # noqa: E402

GRID = static_frames.NORMAL_MODE_KAPPAS


@pytest.fixture(scope="module")
def frames():
    """The frames exactly as chapter 3 records them."""
    return static_frames.record_frames(
        widgets.normal_mode_widget(kappa=0.05), "kappa", GRID, n_colors=static_frames.N_COLORS
    )


def _fresh_slow_mode(kappa: float) -> float:
    """ω_x/ω_y of a new rod run at ``kappa`` (no cache): NAFF's main line of x(t)."""
    tr = pendulum.simulate(kappa, 0.01, 0.0, 300.0, model="rod", gamma=DEFAULT_GAMMA, tol=1e-12)
    return float(peaks(tr.x, tr.dt, n=1).frequency[0])


def test_grid_is_small_and_on_the_live_slider():
    assert 3 <= len(GRID) <= 12
    assert list(GRID) == sorted(set(GRID))
    w = widgets.normal_mode_widget(kappa=0.05)
    s = w.controls["kappa"]
    assert s.min <= GRID[0] and GRID[-1] <= s.max
    for k in GRID:  # on the slider's step, so the live widget can show the same κ
        assert abs(round(k / s.step) * s.step - k) < 1e-12


@pytest.mark.simulates
@pytest.mark.parametrize("index", [0, len(GRID) // 2, len(GRID) - 1])
def test_frame_matches_a_fresh_run(frames, index):
    f = frames[index]
    k = GRID[index]
    assert f.value == k and f.values["kappa"] == k
    # first order, closed forms (units of ω_y)
    assert f.values["omega_x"] == pytest.approx(math.sqrt(1 - k), rel=1e-12)
    assert f.values["omega_X"] == pytest.approx(1 / math.sqrt(k), rel=1e-12)
    assert f.values["T_precession"] == pytest.approx(math.pi / (1 - math.sqrt(1 - k)), rel=1e-12)
    # measured: a new rod simulation at this κ (not the explorer's cached one)
    measured = f.values["omega_x_measured"]
    assert measured == pytest.approx(_fresh_slow_mode(k), rel=1e-10)
    # and it is the slow mode: first order is right up to terms of order κ²
    assert abs(measured - math.sqrt(1 - k)) < k**2
    # and it shows: the readout prints the numbers of this frame
    assert f"{f.values['omega_x']:.5f}" in f.readout
    assert f"{f.values['omega_x_measured']:.5f}" in f.readout


def test_frames_are_distinct_pngs(frames):
    for f in frames:
        assert f.png[:8] == b"\x89PNG\r\n\x1a\n"
        width, height = struct.unpack(">II", f.png[16:24])
        assert (width, height) == (960, 416)  # the live widget's figure at dpi 80
    assert len({f.png for f in frames}) == len(frames)
    assert len({f.readout for f in frames}) == len(frames)


def test_slider_html(frames):
    s = static_frames.slider_html(frames, label="κ", alt="the figure at κ = {value}", start=3)
    m = s._repr_html_()
    assert len(m.encode()) < 2.5e6  # the page stays under 3 MB with its other figures
    assert f'max="{len(GRID) - 1}"' in m and 'value="3"' in m
    assert m.count("<img") == 1 and 'alt="the figure at κ = 0.050"' in m
    assert not re.search(r'(?:src|href)="(?:https?:)?//', m)  # nothing from the network
    assert re.findall(r'src="(?!data:image/png;base64,)([^"]*)"', m) == []  # the book loads the JS
    with_script = static_frames.slider_html(frames, label="κ", alt="{value}", script="s.js")
    assert with_script.markup.count('<script src="s.js"></script>') == 1
    payload = re.search(r'<script type="application/json"[^>]*>(.*?)</script>', m, re.S).group(1)
    data = json.loads(payload)
    assert [d["value"] for d in data] == [format(k, ".3f") for k in GRID]
    assert [d["at"] for d in data] == [[format(k, ".3f")] for k in GRID]
    assert data[3]["src"] == frames[3].src and f'src="{frames[3].src}"' in m
    assert "0.010, 0.020" in m  # the grid is stated


def test_bad_input(frames):
    w = widgets.normal_mode_widget(kappa=0.05)
    with pytest.raises(ValueError, match="control must be one of"):
        static_frames.record_frames(w, "gamma", GRID)
    with pytest.raises(ValueError, match=r"outside the control's range \[0.005, 0.2\]"):
        static_frames.record_frames(w, "kappa", [0.3])
    with pytest.raises(ValueError, match="grid of kappa must have 1 to 12 values, got 13"):
        static_frames.record_frames(w, "kappa", [0.05] * 13)
    with pytest.raises(ValueError, match="start must be an index in"):
        static_frames.slider_html(frames, label="κ", alt="a b c", start=len(frames))
    with pytest.raises(ValueError, match="frames must hold"):
        static_frames.slider_html([], label="κ", alt="a b c")
    assert w.controls["kappa"].value == 0.05  # a failed recording leaves the widget as it was


def test_palette_is_close_to_the_live_picture():
    """The stored frame differs from the live widget's PNG by a few grey levels at most."""
    w = widgets.normal_mode_widget(kappa=0.05)
    live = static_frames.record_frames(w, "kappa", (0.05,))[0]
    stored = static_frames.record_frames(w, "kappa", (0.05,), n_colors=static_frames.N_COLORS)[0]
    worst, mean = static_frames.palette_deviation(live.png, stored.png)
    assert worst <= 32 and mean < 3, (worst, mean)
    assert len(stored.png) < len(live.png) / 2
    assert stored.readout == live.readout and stored.values == live.values


# ------------------------------------------------------- chapter 1: the Explorer, κ × α
EXPLORER_GRID = static_frames.EXPLORER_GRID


@pytest.fixture(scope="module")
def explorer():
    return widgets.Explorer(kappa=0.01, alpha=0.03)


@pytest.fixture(scope="module")
def explorer_frames(explorer):
    """The frames exactly as chapter 1 records them."""
    return static_frames.record_grid(explorer, EXPLORER_GRID, n_colors=static_frames.N_COLORS)


def test_explorer_grid_is_on_the_live_sliders(explorer):
    assert list(EXPLORER_GRID) == ["kappa", "alpha"]
    n = math.prod(len(v) for v in EXPLORER_GRID.values())
    assert 3 <= n <= static_frames.MAX_FRAMES
    for name, grid in EXPLORER_GRID.items():
        s = explorer.controls[name]
        assert list(grid) == sorted(set(grid)) and s.min <= grid[0] and grid[-1] <= s.max
        for v in grid:
            assert abs(round(v / s.step) * s.step - v) < 1e-12, (name, v)
    # the points chapter 1's Think! prompts ask about
    assert 0.0 in EXPLORER_GRID["kappa"] and {0.01, 0.02} <= set(EXPLORER_GRID["kappa"])
    assert {0.01, 0.03, 0.1} <= set(EXPLORER_GRID["alpha"])


def test_explorer_frames_are_row_major_and_restore_the_widget(explorer, explorer_frames):
    g = explorer_frames
    assert g.names == ("kappa", "alpha") and len(g.frames) == 15
    combos = [(k, a) for k in EXPLORER_GRID["kappa"] for a in EXPLORER_GRID["alpha"]]
    assert [f.value for f in g.frames] == combos
    for f in g.frames:
        k, a = f.value
        assert f.values["x0"] == a and f.values["y0"] == pytest.approx(2 * a, rel=1e-12)
        assert f.values["error"] is None
    assert len({f.png for f in g.frames}) == len(g.frames)
    assert len({f.readout for f in g.frames}) == len(g.frames)
    # the live widget is back where it was
    assert explorer.controls["kappa"].value == 0.01 and explorer.controls["alpha"].value == 0.03
    assert g.frame(kappa=0.05, alpha=0.1) is g.frames[3 * 3 + 2]


@pytest.mark.simulates
@pytest.mark.scipy_slow  # its fixture records 15 Explorer frames: minutes on scipy
@pytest.mark.parametrize("at", [(0.01, 0.1), (0.05, 0.03), (0.1, 0.01)])
def test_explorer_frame_matches_a_fresh_run(explorer_frames, at):
    """T and ζ_x of the frame against a new simulation, and against the order-2 slow flow."""
    from pendulum import slowflow
    from pendulum.interactive.explorer import EXPLORER_TOL

    k, a = at
    f = explorer_frames.frame(kappa=k, alpha=a)
    v = f.values
    tr = pendulum.simulate(k, a, 2 * a, v["t_span"], model="reduced", tol=EXPLORER_TOL["reduced"])
    fresh = pendulum.modulation(tr)
    assert v["T_numerics"] == pytest.approx(fresh.period, rel=1e-9)
    assert v["zeta_x_numerics"] == pytest.approx(fresh.zeta_x, rel=1e-9, abs=1e-12)
    # an independent theory: the second-order slow flow (within 0.1 % on this range)
    assert v["T_numerics"] == pytest.approx(slowflow.predict(k, a, 2 * a, order=2).period, rel=0.01)
    assert v["T_slowflow"] == pytest.approx(slowflow.period(k, a, 2 * a), rel=1e-12)
    # the span is four predicted periods (rounded up; at least 300), as the live cell's default
    need = max(300.0, 4 * v["T_slowflow"])
    assert need <= v["t_span"] <= 1.01 * need
    # and the readout shows this frame's numbers
    assert readout_number(v["T_numerics"]) in f.readout


@pytest.mark.simulates
@pytest.mark.scipy_slow  # its fixture records 15 Explorer frames: minutes on scipy
def test_explorer_frame_at_kappa_zero_is_an_unmodulated_line(explorer_frames):
    """κ = 0: a fresh run keeps its plane (y = 2x at all times) and has no modulation."""
    f = explorer_frames.frame(kappa=0.0, alpha=0.03)
    tr = pendulum.simulate(0.0, 0.03, 0.06, f.values["t_span"], model="reduced", tol=1e-12)
    assert np.max(np.abs(tr.y - 2 * tr.x)) < 1e-9
    assert f.values["T_numerics"] is None and f.values["T_slowflow"] is None
    assert abs(f.values["zeta_x_numerics"]) < 1e-6
    assert "no modulation" in f.readout or "—" in f.readout


@pytest.mark.parametrize("at", [(0.0, 0.01), (0.02, 0.03), (0.1, 0.1)])
def test_explorer_palette_is_close_to_the_live_picture(explorer, explorer_frames, at):
    k, a = at
    live = static_frames.record_grid(explorer, {"kappa": (k,), "alpha": (a,)}).frames[0]
    stored = explorer_frames.frame(kappa=k, alpha=a)
    worst, mean = static_frames.palette_deviation(live.png, stored.png)
    assert worst <= 32 and mean < 3, (at, worst, mean)
    assert stored.values == live.values


def test_explorer_slider_html(explorer_frames):
    s = static_frames.slider_html(
        explorer_frames,
        label={"kappa": "κ", "alpha": "α"},
        fmt={"kappa": ".3f", "alpha": ".2f"},
        start={"kappa": 0.01, "alpha": 0.03},
        alt="at κ = {kappa}, α = {alpha}",
        fixed="Fixed: the reduced model.",
    )
    m = s.markup
    assert len(m.encode()) < 1.75e6  # chapter 1 (about 1.2 MB without it) stays under 3 MB
    assert m.count('type="range"') == 2
    assert 'max="4" step="1" value="1"' in m and 'max="2" step="1" value="1"' in m
    assert m.count("<img") == 1 and 'alt="at κ = 0.010, α = 0.03"' in m
    payload = re.search(r'<script type="application/json"[^>]*>(.*?)</script>', m, re.S).group(1)
    data = json.loads(payload)
    assert [d["at"] for d in data] == [
        [format(k, ".3f"), format(a, ".2f")]
        for k in EXPLORER_GRID["kappa"]
        for a in EXPLORER_GRID["alpha"]
    ]
    assert "value" not in data[0]  # several controls: "at" only
    assert data[4]["src"] == explorer_frames.frames[4].src  # row-major, as the script reads it
    assert "κ = 0.000, 0.010, 0.020, 0.050, 0.100; α = 0.01, 0.03, 0.10" in m
    assert "Every combination is a frame. Fixed: the reduced model." in m
    assert data[0]["values"]["T_numerics"] is None  # κ = 0: JSON null, not NaN
    json.loads(payload, parse_constant=lambda c: pytest.fail(f"{c} in the page's JSON"))


# ------------------------------------------------------- chapter 6: the validity widget
@pytest.fixture(scope="module")
def validity_frames():
    """The frames exactly as chapter 6 records them."""
    w = widgets.validity_widget(alpha=0.03)
    grid = static_frames.VALIDITY_ALPHAS
    return static_frames.record_frames(w, "alpha", grid, n_colors=static_frames.N_COLORS)


def test_validity_grid_is_the_maps_rows():
    w = widgets.validity_widget(
        alpha=0.03, kappas=[0.05, 0.1], alphas=static_frames.VALIDITY_ALPHAS
    )
    s = w.controls["alpha"]
    grid = static_frames.VALIDITY_ALPHAS
    assert grid[0] == s.min and grid[-1] == s.max  # the default map's α range
    for v in grid:
        assert abs(round(v / s.step) * s.step - v) < 1e-12


@pytest.mark.simulates
@pytest.mark.scipy_slow  # its fixture computes a 48-point map and 60 cut points
@pytest.mark.parametrize("index", [0, 2, 5])
def test_validity_frame_matches_fresh_runs(validity_frames, index):
    """The cut's errors at its ends against new simulations and the theories' own periods."""
    from pendulum import multiscale, slowflow

    f = validity_frames[index]
    a = static_frames.VALIDITY_ALPHAS[index]
    assert f.value == a and f.values["alpha"] == a
    kk = f.values["kappa"]
    for i in (0, len(kk) - 1):
        k = float(kk[i])
        t_sf = slowflow.period(k, a, 2 * a)
        tr = pendulum.simulate(k, a, 2 * a, 6 * t_sf, model="reduced", tol=1e-12)
        t_num = pendulum.modulation(tr).period
        t_ms = multiscale.predict(k, a, 2 * a).period
        assert f.values["error_multiscale"][i] == pytest.approx(abs(t_ms / t_num - 1), abs=2e-4)
        assert f.values["error_slowflow"][i] == pytest.approx(abs(t_sf / t_num - 1), abs=2e-4)
    assert f"α = {a:g}" in f.readout or "within 1%" in f.readout


def test_validity_frames_differ(validity_frames):
    assert len({f.png for f in validity_frames}) == len(validity_frames)
    assert len({f.readout for f in validity_frames}) >= 2


# ------------------------------------------------------- bad input
def test_grid_bad_input(explorer):
    grid = static_frames.record_grid
    with pytest.raises(ValueError, match="control must be one of"):
        grid(explorer, {"gamma": (0.1,)})
    with pytest.raises(ValueError, match="at most 30 keep the page light"):
        grid(explorer, {"kappa": [i * 0.005 for i in range(1, 12)], "alpha": (0.01, 0.02, 0.03)})
    with pytest.raises(ValueError, match="kappa = 0.0105 is not on the control's step 0.001"):
        grid(explorer, {"kappa": (0.0105,)})
    with pytest.raises(ValueError, match=r"outside the control's range \[0, 0.1\]"):
        grid(explorer, {"kappa": (0.2,)})
    with pytest.raises(ValueError, match="repeats a value"):
        grid(explorer, {"kappa": (0.01, 0.01)})
    with pytest.raises(ValueError, match="must be finite"):
        grid(explorer, {"kappa": (math.nan,)})
    with pytest.raises(ValueError, match=r"n_colors must be None or an integer in \[2, 256\]"):
        grid(explorer, {"kappa": (0.01,)}, n_colors=1)
    with pytest.raises(ValueError, match="1 to 3 control names"):
        grid(explorer, {})
    g = grid(explorer, {"kappa": (0.01,), "alpha": (0.03,)})
    with pytest.raises(ValueError, match="not on the grid"):
        g.frame(kappa=0.02, alpha=0.03)
    with pytest.raises(ValueError, match="give a value for each of"):
        g.frame(kappa=0.01)
    with pytest.raises(ValueError, match="must name every control"):
        static_frames.slider_html(g, label={"kappa": "κ"}, alt="", start={"kappa": 0.01})
    with pytest.raises(ValueError, match="the images differ in size"):
        static_frames.palette_deviation(g.frames[0].png, PNG_1x1)


PNG_1x1 = bytes.fromhex(
    "89504e470d0a1a0a0000000d4948445200000001000000010802000000907753de"
    "0000000c4944415408d763f8ffff3f0005fe02fea7d605ba0000000049454e44ae426082"
)
