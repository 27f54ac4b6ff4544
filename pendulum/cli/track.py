"""Command line: ``python -m pendulum track VIDEO``.

Tracks the bob through a video (:func:`pendulum.lab.video.track_video`) and
writes the record in the Tracker text layout that ``python -m pendulum
analyse`` and :func:`pendulum.lab.load_csv` read: by default next to the
video with the ending ``.txt``. Calibrated with ``--scale`` or a ruler in the
frame (``--ruler`` and ``--ruler-length``), the positions are metres, else
pixels (the file's header says which). ``analyse VIDEO --scale S`` calls
:func:`for_analyse` to do the same without writing a file. Bad input exits
with code 2 and one line (through :func:`pendulum.cli.main`).
"""

from __future__ import annotations

import argparse
import math
import os
import sys

from .args import check_writable, finite_float

EXAMPLES = """\
examples:
  python -m pendulum track swing.mp4 --scale 0.0012
  python -m pendulum track swing.mov --ruler 102,655,1180,640 --ruler-length 0.5
  python -m pendulum track swing.mp4 --start 640,360 --out run1.txt
  python -m pendulum analyse swing.txt --length 1.0        # then the analysis
  python -m pendulum analyse swing.mp4 --length 1.0 --scale 0.0012   # both at once

Film from below (or above), square to the plane of the swing, the whole swing in
view, with a ruler lying at the bob's height. X,Y are pixels: column from the
left, row from the top of the frame.
"""


def _numbers(name: str, count: int):
    def parse(text):
        parts = text.replace(";", ",").split(",")
        try:
            vals = [float(p) for p in parts]
        except ValueError:
            vals = []
        if len(vals) != count or not all(math.isfinite(v) for v in vals):
            shape = ",".join(["X", "Y"] * (count // 2))
            raise argparse.ArgumentTypeError(
                f"{name} must be {count} numbers {shape} (pixels); got {text!r}"
            )
        return tuple(vals)

    return parse


def add_parser(sub, parent) -> argparse.ArgumentParser:
    """Register ``track`` on the sub-parsers ``sub`` of :func:`pendulum.cli.build_parser`."""
    p = sub.add_parser(
        "track",
        help="track the bob in a video: a Tracker-layout record for analyse",
        description="Find the bob in every frame of a video (H.264/H.265 in MP4 or MOV; "
        "each frame's own time stamp), with sub-pixel centroids and lost frames left as "
        "gaps, and write t, x, y and the detection quality in the Tracker text layout.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.error = parent.error  # one-line errors for the sub-command too
    p.add_argument("video", metavar="VIDEO", help="the video file (MP4, MOV, ...)")
    p.add_argument("--scale", type=finite_float("--scale"), default=None,
                   help="metres per pixel in the plane of the bob (default: pixels)")  # fmt: skip
    p.add_argument("--ruler", type=_numbers("--ruler", 4), default=None,
                   metavar="X1,Y1,X2,Y2",
                   help="two points (pixels) on a ruler in the frame")  # fmt: skip
    p.add_argument("--ruler-length", type=finite_float("--ruler-length"), default=None,
                   metavar="M", help="distance between the --ruler points in metres")  # fmt: skip
    p.add_argument("--start", type=_numbers("--start", 2), default=None, metavar="X,Y",
                   help="the bob's position (pixels) in the first frame, if ambiguous")  # fmt: skip
    p.add_argument("--out", metavar="FILE", default=None,
                   help="output file (default: next to the video, ending .txt)")  # fmt: skip
    p.add_argument("--max-lost", type=finite_float("--max-lost"), default=None,
                   help="most frames the bob may be lost in, a fraction (default 0.2)")  # fmt: skip
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(run=run)
    return p


def _scale(args) -> float | None:
    from ..lab.video import scale_from_ruler
    from ..params import check_positive

    if args.scale is not None and args.ruler is not None:
        raise ValueError("give either --scale or --ruler with --ruler-length, not both")
    if (args.ruler is None) != (args.ruler_length is None):
        raise ValueError("--ruler X1,Y1,X2,Y2 and --ruler-length M go together; give both")
    if args.scale is not None:
        return check_positive("--scale", args.scale)
    if args.ruler is not None:
        x1, y1, x2, y2 = args.ruler
        return scale_from_ruler((x1, y1), (x2, y2), args.ruler_length)
    return None


def _out_path(args) -> str:
    out = args.out
    if out is None:
        out = os.path.splitext(args.video)[0] + ".txt"
    if os.path.abspath(out) == os.path.abspath(args.video):
        raise ValueError(f"--out {out!r} is the video itself; give another file name")
    check_writable("--out", out)
    return out


def run(args) -> int:
    """The ``track`` command; errors propagate to :func:`pendulum.cli.main` (exit 2)."""
    from ..lab.video import MAX_LOST, probe, track_video

    scale = _scale(args)
    out = _out_path(args)
    max_lost = MAX_LOST if args.max_lost is None else args.max_lost
    if not 0 <= max_lost < 1:
        raise ValueError(f"--max-lost must satisfy 0 <= --max-lost < 1; got {max_lost:g}")
    info = probe(args.video)
    print(
        f"pendulum track: {args.video}: {info.width}x{info.height} {info.codec}, "
        f"{info.duration_s or float('nan'):.1f} s (Ctrl-C stops)",
        flush=True,
    )
    tr = track_video(args.video, start=args.start, max_lost=max_lost,
                     progress=not args.no_progress)  # fmt: skip
    tr.to_tracker(out, scale=scale)
    dt = [b - a for a, b in zip(tr.t[:-1], tr.t[1:], strict=True)]
    lost = int((~tr.found).sum())
    print(
        f"{len(tr.t)} frames over {tr.t[-1]:.2f} s (frame interval {min(dt) * 1e3:.1f} to "
        f"{max(dt) * 1e3:.1f} ms); bob radius {tr.radius_px:.1f} px; lost in {lost} frames "
        f"({tr.lost_fraction:.1%}); median quality {_median(tr.quality[tr.found]):.2f}"
    )
    unit = f"metres ({scale:.6g} m per pixel)" if scale is not None else "pixels (no calibration)"
    print(f"wrote {out}: t, x, y in {unit}, quality")
    hint = "" if scale is not None else " --scale M_PER_PX"
    print(f"next: python -m pendulum analyse {out} --length L{hint}")
    return 0


def _median(values) -> float:
    import numpy as np

    return float(np.median(values)) if len(values) else 0.0


def for_analyse(args):
    """``analyse VIDEO``: track the video (no file written) and return a Track in pixels.

    ``analyse``'s ``--scale`` (metres per pixel) is then required: its default 1
    would read pixels as metres.
    """
    import warnings

    from ..lab.tracker import Track
    from ..lab.video import track_video

    if args.scale == 1.0:
        raise ValueError(
            f"analyse {args.file}: a video needs --scale M_PER_PX (metres per pixel at the "
            "bob's height, e.g. from a ruler in the frame: python -m pendulum track --help)"
        )
    tr = track_video(args.file, progress=sys.stderr.isatty())
    keep = tr.found
    if not keep.all():
        warnings.warn(
            f"the bob was lost in {int((~keep).sum())} frame(s) of {args.file}; they are gaps",
            UserWarning,
            stacklevel=2,
        )
    x, y = tr.xy()
    return Track(tr.t[keep], x[keep], y[keep])
