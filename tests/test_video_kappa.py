"""From a rendered video to κ (issue 25, "Done when"): ``track`` then ``analyse``, and
``analyse VIDEO`` directly, recover the κ the video was rendered with, within the error bar.

The video: the exact model (3-D rod, sphere, γ = 0.1) at κ = 0.05 released at
(0.03, 0.06) l, l = 1 m, 180 s (4.3 modulation periods) at 15 frames/s with a jittered
(variable) frame rate, 2 mm per pixel, motion blur, sensor noise, a lighting drift and the
string in view. The regime is one where the analysis itself is honest: analysed from the
true positions at the same frames, κ lies within its error bar too (checked here, so a
failure tells the tracker's error from the analysis's).
"""

from __future__ import annotations

import warnings

import pytest

pytest.importorskip("av")

from pendulum import cli  # noqa: E402
from pendulum.lab import analyse, load_csv  # noqa: E402
from pendulum.lab.video_render import render_pendulum  # noqa: E402

KAPPA, X0, Y0, SCALE = 0.05, 0.03, 0.06, 2e-3

pytestmark = [pytest.mark.slow, pytest.mark.simulates]


@pytest.fixture(scope="module")
def video(tmp_path_factory):
    path = tmp_path_factory.mktemp("kappa") / "rendered.mp4"
    return render_pendulum(
        path, KAPPA, X0, Y0, length=1.0, duration_s=180.0, fps=15.0, scale=SCALE,
        width=128, height=96, blur=0.5, noise=3.0, drift=0.1, string_px=1.0, jitter=0.2,
        seed=3,
    )  # fmt: skip


def _quiet_analyse(t, x, y):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return analyse(t, x, y, length=1.0)


def test_the_analysis_is_honest_on_the_true_positions(video):
    m = _quiet_analyse(video.t, video.x, video.y)
    assert abs(m.kappa - KAPPA) <= m.kappa_error


def test_track_then_analyse_and_analyse_video(video, tmp_path, capsys, monkeypatch):
    out = tmp_path / "rendered.txt"
    argv = ["track", video.path, "--scale", str(SCALE), "--out", str(out), "--no-progress"]
    assert cli.main(argv) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # not one frame lost
        tr = load_csv(out)
    m = _quiet_analyse(tr.t, tr.x, tr.y)
    k, err = m.kappa, m.kappa_error
    assert err is not None and err < 0.01 * KAPPA
    assert abs(k - KAPPA) <= err, (k, err)
    truth = _quiet_analyse(video.t, video.x, video.y).kappa
    assert abs(k - truth) <= err  # the tracker adds less than the error bar

    # analyse VIDEO: the same numbers without the file in between
    from pendulum.lab import analysis

    seen = []
    real = analysis.analyse

    def spy(*args, **kw):
        seen.append(real(*args, **kw))
        return seen[-1]

    monkeypatch.setattr(analysis, "analyse", spy)
    capsys.readouterr()
    code = cli.main(["analyse", video.path, "--length", "1", "--scale", str(SCALE), "--no-exact"])
    assert code == 0, capsys.readouterr().err
    direct = seen[0]
    assert abs(direct.kappa - KAPPA) <= direct.kappa_error
    assert direct.kappa == pytest.approx(k, rel=1e-4)  # only the file's rounding differs
