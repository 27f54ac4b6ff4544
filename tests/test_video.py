"""Tracking the bob in a video (issue 25), checked on rendered videos of known truth.

The videos are rendered at test time (:mod:`pendulum.lab.video_render`: a shaded sphere on a
cluttered floor, the string, motion blur, sensor noise, a lighting drift, H.264 in MP4)
from positions we choose, so the truth is independent of the tracker: the time stamps
written, and the bob's centre in pixels. Targets: 0.3 px rms on the clean render, 1 px
with blur and noise; lost frames are gaps; bad files give one line and exit code 2.
"""

from __future__ import annotations

import math
import subprocess
import sys
import warnings

import numpy as np
import pytest

av = pytest.importorskip("av")

from pendulum import cli  # noqa: E402
from pendulum.lab.tracker import load_csv  # noqa: E402
from pendulum.lab.video import frames, probe, scale_from_ruler, track_video  # noqa: E402
from pendulum.lab.video_render import render_pendulum, render_video  # noqa: E402

#: A short swing: kappa 0.05, released at (0.05, 0.1) l, l = 1 m, 2 mm per pixel.
SWING = dict(kappa=0.05, x0=0.05, y0=0.1)


def _rms_px(tr, rv) -> float:
    e = np.hypot(tr.col - rv.col, tr.row - rv.row)
    return float(np.sqrt(np.mean(e**2)))


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    path = tmp_path_factory.mktemp("video") / "clean.mp4"
    return render_pendulum(path, **SWING, duration_s=4.0, fps=30.0, seed=1)


@pytest.fixture(scope="module")
def rough(tmp_path_factory):
    path = tmp_path_factory.mktemp("video") / "rough.mp4"
    return render_pendulum(
        path, **SWING, duration_s=4.0, fps=30.0, seed=2, blur=1.0, noise=6.0, drift=0.2,
        string_px=1.5, jitter=0.4,
    )  # fmt: skip


def test_time_stamps_are_each_frames_own(tmp_path):
    """A variable frame rate: the times read are the (uneven) times written, not k/fps."""
    rng = np.random.default_rng(5)
    t = np.cumsum(np.r_[0.0, rng.uniform(0.02, 0.05, 40)])
    col = 30 + 10 * np.sin(t * 6)
    row = np.full_like(t, 24.0)
    path = render_video(tmp_path / "vfr.mp4", t, col, row, width=64, height=48, radius_px=4)
    got = np.array([tt for tt, _ in frames(path)])
    assert len(got) == len(t)
    np.testing.assert_allclose(got, t - t[0], atol=2 / 90000)
    assert np.ptp(np.diff(got)) > 0.02  # really uneven: a nominal rate would be wrong


def test_clean_render_within_0_3_px(clean):
    tr = track_video(clean.path, progress=False)
    assert tr.found.all()
    assert _rms_px(tr, clean) <= 0.3
    assert tr.radius_px == pytest.approx(0.02 / 2e-3, rel=0.1)
    assert tr.polarity == -1


def test_blur_noise_drift_string_within_1_px(rough):
    tr = track_video(rough.path, progress=False)
    assert tr.found.all()
    np.testing.assert_allclose(tr.t, rough.t - rough.t[0], atol=2 / 90000)
    assert _rms_px(tr, rough) <= 1.0


def test_start_picks_the_bob(clean):
    """--start near the bob gives the same track as the automatic choice."""
    auto = track_video(clean.path, progress=False)
    given = track_video(clean.path, start=(clean.col[0] + 3, clean.row[0] - 2), progress=False)
    np.testing.assert_allclose(given.col, auto.col, atol=1e-9)


def test_track_cli_writes_the_tracker_layout(clean, tmp_path, capsys):
    """Default output next to the video; pixels unless calibrated; a ruler gives the scale."""
    import shutil

    video = tmp_path / "swing.mp4"
    shutil.copy(clean.path, video)
    assert cli.main(["track", str(video), "--no-progress"]) == 0
    txt = tmp_path / "swing.txt"
    text = txt.read_text()
    assert "x and y in px" in text and "NOT calibrated" in text
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no lost frames: no skipped rows
        px = load_csv(txt)
    np.testing.assert_allclose(px.x, clean.col, atol=0.3)
    np.testing.assert_allclose(px.y, -clean.row, atol=0.3)
    # a ruler 250 px long standing for 0.5 m: 2 mm per pixel, metres in the file
    out = tmp_path / "metres.txt"
    argv = ["track", str(video), "--ruler", "10,20,160,220", "--ruler-length", "0.5",
            "--out", str(out), "--no-progress"]  # fmt: skip
    assert cli.main(argv) == 0
    assert scale_from_ruler((10, 20), (160, 220), 0.5) == pytest.approx(0.5 / 250)
    m = load_csv(out)
    assert "x and y in m" in out.read_text()
    np.testing.assert_allclose(m.x - m.x.mean(), clean.x - clean.x.mean(), atol=0.3 * 2e-3)
    np.testing.assert_allclose(m.y - m.y.mean(), clean.y - clean.y.mean(), atol=0.3 * 2e-3)
    assert "wrote" in capsys.readouterr().out


def test_lost_frames_are_gaps(tmp_path):
    """The bob hidden for a few frames: empty cells there, never filled in."""
    t = np.arange(60) / 30.0
    col = 40 + 15 * np.sin(2 * np.pi * t)
    row = 32 + 8 * np.cos(2 * np.pi * t)
    hidden = (t > 0.8) & (t < 0.95)
    col_r = np.where(hidden, -100.0, col)  # drawn off the frame: not in the picture
    path = render_video(tmp_path / "gap.mp4", t, col_r, row, width=96, height=64,
                        radius_px=5, noise=2.0)  # fmt: skip
    tr = track_video(path, progress=False)
    np.testing.assert_array_equal(~tr.found, hidden)
    assert np.all(tr.quality[hidden] == 0)
    ok = tr.found
    assert np.sqrt(np.mean((tr.col[ok] - col[ok]) ** 2 + (tr.row[ok] - row[ok]) ** 2)) < 0.3
    tr.to_tracker(tmp_path / "gap.txt")
    with pytest.warns(UserWarning, match=f"{hidden.sum()} row"):
        back = load_csv(tmp_path / "gap.txt")
    assert len(back.t) == ok.sum()


# ------------------------------------------------------------------ bad files
def _audio_only(path):
    with av.open(str(path), "w") as c:
        s = c.add_stream("aac", rate=8000)
        samples = np.zeros((1, 1024), dtype=np.float32)
        for _ in range(8):
            fr = av.AudioFrame.from_ndarray(samples, format="fltp", layout="mono")
            fr.sample_rate = 8000
            for p in s.encode(fr):
                c.mux(p)
        for p in s.encode():
            c.mux(p)
    return path


def _bad(kind, tmp_path, clean):
    if kind == "no bob":  # the floor only: the bob is drawn far outside the frame
        t = np.arange(40) / 20
        return render_video(tmp_path / "empty.mp4", t, np.full(40, -500.0),
                            np.full(40, -500.0), width=96, height=64, radius_px=5,
                            noise=2.0)  # fmt: skip
    if kind == "bob leaves the frame":
        t = np.arange(90) / 30
        col = 30 + 60 * t  # walks out through the right edge after about 1 s
        return render_video(tmp_path / "leaves.mp4", t, col, 32 + 4 * np.sin(6 * t),
                            width=96, height=64, radius_px=5)  # fmt: skip
    if kind == "corrupt":
        raw = bytearray(open(clean.path, "rb").read())
        rng = np.random.default_rng(0)
        raw[64:] = rng.integers(0, 256, len(raw) - 64, dtype=np.uint8).tobytes()
        p = tmp_path / "corrupt.mp4"
        p.write_bytes(bytes(raw))
        return p
    if kind == "not a video":
        p = tmp_path / "garbage.mp4"
        p.write_bytes(np.random.default_rng(1).integers(0, 256, 5000, dtype=np.uint8).tobytes())
        return p
    if kind == "still image":
        import matplotlib.pyplot as plt

        p = tmp_path / "photo.png"
        plt.imsave(p, np.random.default_rng(2).random((48, 64)), cmap="gray")
        return p
    if kind == "audio only":
        return _audio_only(tmp_path / "sound.mp4")
    if kind == "empty":
        p = tmp_path / "zero.mp4"
        p.write_bytes(b"")
        return p
    raise AssertionError(kind)


BAD = {
    "no bob": "no bob found",
    "bob leaves the frame": "lost in .* of the frames",
    "corrupt": "corrupt|not a video",
    "not a video": "not a video",
    "still image": "still image",
    "audio only": "audio only",
    "empty": "empty",
}


@pytest.mark.parametrize("kind", list(BAD))
def test_bad_files_one_line_exit_2(kind, tmp_path, clean, capsys):
    import re

    path = _bad(kind, tmp_path, clean)
    code = cli.main(["track", str(path), "--no-progress", "--out", str(tmp_path / "o.txt")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and err[0].startswith("pendulum: error:"), err
    assert re.search(BAD[kind], err[0]), err[0]
    assert "Traceback" not in err[0]
    with pytest.raises(ValueError, match=BAD[kind]):
        track_video(path, progress=False)


@pytest.mark.parametrize(
    "argv, match",
    [
        (["--scale", "-1"], "--scale"),
        (["--ruler", "1,2,3"], "--ruler must be 4 numbers"),
        (["--ruler", "1,2,3,4"], "--ruler .* and --ruler-length M go together"),
        (["--ruler", "5,5,5,5", "--ruler-length", "1"], "at least 1 pixel apart"),
        (["--scale", "1e-3", "--ruler", "1,2,30,4", "--ruler-length", "1"], "not both"),
        (["--start", "9999,1"], "outside the"),
        (["--max-lost", "1.5"], "--max-lost"),
    ],
)
def test_bad_arguments_one_line(argv, match, clean, tmp_path, capsys):
    import re

    try:
        code = cli.main(["track", clean.path, "--no-progress", "--out",
                         str(tmp_path / "o.txt"), *argv])  # fmt: skip
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and re.search(match, err[0]), err


def test_analyse_a_video_needs_a_scale(clean, capsys):
    code = cli.main(["analyse", clean.path, "--length", "1"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--scale" in err[0]


def test_module_runs_as_a_command(clean, tmp_path):
    """``python -m pendulum track`` in a fresh process, as a student types it."""
    out = tmp_path / "r.txt"
    res = subprocess.run(
        [sys.executable, "-m", "pendulum", "track", clean.path, "--scale", "0.002", "--out",
         str(out), "--no-progress"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert f"wrote {out}" in res.stdout
    info = probe(clean.path)
    assert (info.width, info.height) == (160, 128)
    assert math.isclose(info.fps, 30.0, rel_tol=0.01)
