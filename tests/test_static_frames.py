"""The static book's precomputed frames (issue 14, item 4): chapter 3's normal-mode slider.

Three frames are spot-checked against fresh runs at their grid points: the slow
mode measured from a new ``rod`` simulation (not the explorer's cache), and the
first-order numbers against their closed forms.
"""

from __future__ import annotations

import json
import math
import re
import struct

import pytest

import pendulum
from pendulum import static_frames
from pendulum.simulation import DEFAULT_GAMMA
from pendulum.spectral import peaks

widgets = pytest.importorskip("pendulum.widgets")
pytest.importorskip("ipywidgets")

GRID = static_frames.NORMAL_MODE_KAPPAS


@pytest.fixture(scope="module")
def frames():
    """The frames exactly as chapter 3 records them."""
    return static_frames.record_frames(widgets.normal_mode_widget(kappa=0.05), "kappa", GRID)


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
    assert re.findall(r'src="(?!data:image/png;base64,)([^"]*)"', m) == [static_frames.SCRIPT]
    payload = re.search(r'<script type="application/json"[^>]*>(.*?)</script>', m, re.S).group(1)
    data = json.loads(payload)
    assert [d["value"] for d in data] == [format(k, ".3f") for k in GRID]
    assert data[3]["src"] == frames[3].src and f'src="{frames[3].src}"' in m
    assert "0.010, 0.020" in m  # the grid is stated


def test_bad_input(frames):
    w = widgets.normal_mode_widget(kappa=0.05)
    with pytest.raises(ValueError, match="control must be one of"):
        static_frames.record_frames(w, "gamma", GRID)
    with pytest.raises(ValueError, match=r"outside the control's range \[0.005, 0.2\]"):
        static_frames.record_frames(w, "kappa", [0.3])
    with pytest.raises(ValueError, match="grid must have 1 to 12 values, got 13"):
        static_frames.record_frames(w, "kappa", [0.05] * 13)
    with pytest.raises(ValueError, match="start must be in"):
        static_frames.slider_html(frames, label="κ", alt="a b c", start=len(frames))
    with pytest.raises(ValueError, match="frames must hold"):
        static_frames.slider_html([], label="κ", alt="a b c")
    assert w.controls["kappa"].value == 0.05  # a failed recording leaves the widget as it was
