"""Benchmark: tracking a 720p phone video against its own duration (issue 25, "Speed").

Goal: a 10-minute 720p video (1280x720, 30 frames/s, 18 000 frames) tracks in at most
its own duration on the course's 2-core machine, i.e. at >= 30 frames/s.

Rendering a 10-minute 720p test video would cost far more than tracking it, so this
benchmark renders a shorter 720p clip (default 10 s, 300 frames: a 1 m pendulum filmed
at 0.5 mm per pixel, a bob of 2 cm radius = 40 px, blur, noise, drift, the string) and
measures, in the same run:

    (a) decoding alone (PyAV, the luma plane), frames/s
    (b) the background (median of 25 frames over the first 20 s), s: paid once per video
    (c) tracking (decode + detection + centroid), frames/s, excluding (b)

and prints the real-time factor (c) / 30 fps and the time a 10-minute video would take,
(b) + 18 000 / (c), against its 600 s, from wall-clock time and from this process's CPU
time (on a shared machine the wall time includes other jobs; the CPU time is what the
tracking costs: the decoder's threads included). Also the tracking error in px.
This script never fails on timing: it prints the ratios.

Run: python benchmarks/bench_video.py [--seconds S]
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from pendulum.lab import video
from pendulum.lab.video_render import render_pendulum

FPS = 30.0
TEN_MINUTES = 600.0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0, help="length of the 720p clip")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "clip720.mp4"
        t0 = time.perf_counter()
        rv = render_pendulum(
            path, 0.05, 0.05, 0.1, length=1.0, duration_s=args.seconds, fps=FPS, scale=5e-4,
            width=1280, height=720, radius_m=0.02, blur=0.5, noise=2.0, drift=0.1,
            string_px=2.0, crf=20,
        )  # fmt: skip
        t_render = time.perf_counter() - t0
        n = len(rv.t)
        info = video.probe(path)
        print(
            f"clip: {info.width}x{info.height} {info.codec}, {n} frames, {args.seconds:g} s "
            f"at {FPS:g} fps, {path.stat().st_size / 1e6:.1f} MB; rendered in {t_render:.1f} s"
        )

        def timed(fn):
            w0, c0 = time.perf_counter(), time.process_time()
            out = fn()
            return out, time.perf_counter() - w0, time.process_time() - c0

        k, w_dec, c_dec = timed(lambda: sum(1 for _ in video.frames(path)))
        assert k == n
        _, w_bg, c_bg = timed(lambda: video._background(path, n=25, span_s=20.0))
        tr, w_tr, c_tr = timed(lambda: video.track_video(path, progress=False))
        w_tr, c_tr = w_tr - w_bg, c_tr - c_bg  # track_video computes the background too
    err = np.hypot(tr.col - rv.col, tr.row - rv.row)
    rms = math.sqrt(float(np.nanmean(err**2)))
    load = os.getloadavg()[0]
    print(
        f"machine: {os.cpu_count()} cores, load average {load:.1f} (wall times include "
        "other jobs; CPU time is this process's own, all its threads)"
    )
    print(f"{'step':<42}{'wall [s]':>9}{'CPU [s]':>9}{'fps wall':>10}{'fps CPU':>10}")
    rows = [("(a) decode only", w_dec, c_dec), ("(b) background (once per video)", w_bg, c_bg),
            ("(c) track (decode + detect + centroid)", w_tr, c_tr)]  # fmt: skip
    for name, w, c in rows:
        rate = "" if name.startswith("(b)") else f"{n / w:>10.1f}{n / c:>10.1f}"
        print(f"{name:<42}{w:>9.2f}{c:>9.2f}{rate}")
    print(f"tracking error: {rms:.3f} px rms, lost in {tr.lost_fraction:.1%} of the frames")
    # the background decodes the first 20 s: the whole of a shorter clip, so scale it up
    bg_scale = 20.0 / min(20.0, args.seconds)
    for label, t_bg, t_tr in (("wall", w_bg, w_tr), ("CPU", c_bg, c_tr)):
        fps_track = n / t_tr
        ten = t_bg * bg_scale + TEN_MINUTES * FPS / fps_track
        print(
            f"[{label}] real-time factor (c) / {FPS:g} fps = {fps_track / FPS:.2f}x (goal >= 1x); "
            f"a 10-minute 720p video: {ten:.0f} s, {ten / TEN_MINUTES:.2f} of its "
            f"{TEN_MINUTES:.0f} s (extrapolated: (b) over 20 s + 18000 frames / (c))"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
