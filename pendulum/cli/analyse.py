"""Command line: ``python -m pendulum analyse FILE --length L``.

Reads a Tracker export (:func:`pendulum.lab.load_csv`), analyses it
(:func:`pendulum.lab.analyse`: κ, T, damping, the lines, the camera's
tilt), prints the result in plain words (:func:`pendulum.lab.report.summary`),
the report, κ's error budget and the comparison with the theories
(:func:`pendulum.lab.compare`); ``--json`` writes every number with its error
and unit; with ``--plot`` it writes a figure of the
record, its spectrum with the lines marked and the amplitude envelope. Bad
input exits with code 2 and a one-line message (through :func:`pendulum.cli.main`).
"""

from __future__ import annotations

import argparse
import math
import os
import warnings

from .args import check_outputs, check_writable, finite_float
from .track import for_analyse

EXAMPLES = """\
examples:
  python -m pendulum analyse pendulum/data/synthetic_tracker.txt --length 1
  python -m pendulum analyse run2.txt --length 0.82 --rotate 3.5 --plot run2.png
  python -m pendulum analyse two_tracks.txt --length 1 --track "mass B" --scale 0.0005
  python -m pendulum analyse flat.txt --length 1 --gamma none --json result.json

The first lines say the result in plain words; the expert tables follow. --json FILE
writes every number with its error and unit (--json - prints the JSON alone).

The tilt (--rotate) is estimated from the data by default ("auto"); pass an angle in
degrees to impose one: the data are turned counter-clockwise by it onto the rod's axes.
"""


def _rotate(text: str):
    if text.strip().lower() == "auto":
        return "auto"
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--rotate must be 'auto' or an angle in degrees; got {text!r}"
        ) from None
    if not math.isfinite(v) or abs(v) > 360:
        raise argparse.ArgumentTypeError(f"--rotate must be within ±360 degrees; got {text!r}")
    return math.radians(v)


class _NotGiven:
    def __repr__(self) -> str:
        return "not given"


#: The default of --gamma: not measured (0.1, with GAMMA_RANGE in the error bar).
GAMMA_NOT_GIVEN = _NotGiven()


def _gamma(text: str):
    if text.strip().lower() in ("none", "no", "0-d", "2d", "2-d"):
        return None
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--gamma must be a number >= 0 (the rod-to-bob mass ratio) or 'none' for an "
            f"apparatus without a rod; got {text!r}"
        ) from None
    if not math.isfinite(v) or v < 0:
        raise argparse.ArgumentTypeError(f"--gamma must be a number >= 0 or 'none'; got {text!r}")
    return v


def add_parser(sub, parent) -> argparse.ArgumentParser:
    """Register ``analyse`` on the sub-parsers ``sub`` of :func:`pendulum.cli.build_parser`."""
    p = sub.add_parser(
        "analyse",
        help="analyse a tracked pendulum (Tracker export): kappa, T and the comparison",
        description="Analyse a Tracker export of a filmed pendulum: the modulation period, "
        "the damping, the lines, kappa (fitted by simulating the record's own model: the "
        "measured release and damping, the sphere, the rod) and the camera's tilt, each with "
        "its error and kappa's error budget; then the comparison with the paper's formulas, "
        "the slow flows and an exact-model simulation at the fitted kappa. The first lines "
        "say the result in plain words.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.error = parent.error  # one-line errors for the sub-command too
    p.add_argument("file", metavar="FILE", help="Tracker text export, or a video (MP4, MOV)")
    p.add_argument("--length", type=finite_float("--length"), required=True,
                   help="pendulum length in metres, suspension to the bob's centre")  # fmt: skip
    p.add_argument("--g", type=finite_float("--g"), default=9.81,
                   help="gravitational acceleration in m/s² (default 9.81)")  # fmt: skip
    p.add_argument("--rotate", type=_rotate, default="auto",
                   help="camera tilt: 'auto' (default) or an angle in degrees")  # fmt: skip
    p.add_argument("--scale", type=finite_float("--scale"), default=1.0,
                   help="metres per unit of x and y (e.g. per pixel; default 1)")  # fmt: skip
    p.add_argument("--track", default=None, help="track name when the file holds several")
    p.add_argument("--columns", default="t,x,y",
                   help="names of the time and position columns (default t,x,y)")  # fmt: skip
    p.add_argument("--fps", type=finite_float("--fps"), default=None,
                   help="frame rate, if the file has frame numbers but no times")  # fmt: skip
    p.add_argument("--t-release", type=finite_float("--t-release"), default=None,
                   help="release time on the file's clock (default: the first frame)")  # fmt: skip
    p.add_argument("--model", choices=("sphere", "reduced"), default="sphere",
                   help="slow flow correcting kappa for amplitude (default sphere)")  # fmt: skip
    p.add_argument("--gamma", type=_gamma, default=GAMMA_NOT_GIVEN,
                   help="rod-to-bob mass ratio if you weighed them, or 'none' for no rod "
                   "(default: 0.1, with 0 to 0.3 counted in the error bar)")  # fmt: skip
    p.add_argument("--no-exact", action="store_true",
                   help="skip the exact-model simulation in the comparison")  # fmt: skip
    p.add_argument(
        "--json",
        metavar="FILE",
        default=None,
        help="write every number with its error and unit as JSON ('-': print it)",
    )
    p.add_argument("--plot", metavar="PNG", default=None,
                   help="save a figure: record, spectrum with the lines, envelope")  # fmt: skip
    p.add_argument("--force", action="store_true",
                   help="overwrite a --plot file that exists already")  # fmt: skip
    p.set_defaults(run=run)
    return p


def _check(args) -> None:
    """Every argument, before any work."""
    from ..params import check_positive

    check_positive("--length", args.length)
    check_positive("--g", args.g)
    check_positive("--scale", args.scale)
    if args.fps is not None:
        check_positive("--fps", args.fps)
    cols = tuple(c.strip() for c in args.columns.split(","))
    if len(cols) != 3 or not all(cols):
        raise ValueError(f"--columns must name three columns, e.g. t,x,y; got {args.columns!r}")
    if not os.path.exists(args.file):
        raise ValueError(f"{args.file}: no such file")
    if args.json is not None and args.json != "-":
        check_writable("--json", args.json)
    if args.plot is not None:
        check_writable("--plot", args.plot)
        if not args.plot.lower().endswith((".png", ".pdf", ".svg")):
            raise ValueError(f"--plot {args.plot!r}: the file type must be png, pdf or svg")
        check_outputs({"--plot": args.plot}, force=args.force, inputs={"FILE": args.file})


def run(args) -> int:
    """The ``analyse`` command; errors propagate to :func:`pendulum.cli.main` (exit 2)."""
    import json

    from ..lab import analysis, report, verdicts
    from ..lab.kappa import GAMMA_RANGE
    from ..lab.tracker import load_csv
    from ..lab.video import is_video
    from ..simulation import DEFAULT_GAMMA

    _check(args)
    cols = tuple(c.strip() for c in args.columns.split(","))
    gamma, gamma_range = args.gamma, None
    if gamma is GAMMA_NOT_GIVEN:
        gamma, gamma_range = DEFAULT_GAMMA, GAMMA_RANGE
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if is_video(args.file):  # a video: track it first, then as with a Tracker file
            track = for_analyse(args)
        else:
            track = load_csv(args.file, columns=cols, track=args.track, fps=args.fps)
        mod = analysis.analyse(
            track.t, track.x, track.y, length=args.length, g=args.g, scale=args.scale,
            rotate=args.rotate, t_release=args.t_release, model=args.model, gamma=gamma,
            gamma_range=gamma_range,
        )  # fmt: skip
        comparison = None
        if mod.kappa is not None:
            comparison = verdicts.compare(mod, exact=not args.no_exact)
    notes = [str(w.message).splitlines()[0] for w in caught]
    if args.json is not None:
        data = mod.to_json()
        data["file"] = args.file
        data["notes"] = notes
        if comparison is not None:
            data["comparison"] = [
                {"source": r.source, "label": r.label, "period_s": r.period_s,
                 "relative": r.relative, "n_sigma": r.n_sigma, "note": r.note}
                for r in comparison.rows
            ]  # fmt: skip
        text = json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False)
        if args.json == "-":
            print(text)
            return 0
        with open(args.json, "w", encoding="utf-8") as fh:
            fh.write(text + "\n")
    print(f"pendulum analyse: {args.file} ({len(track.t)} frames)")
    print()
    print(report.summary(mod, comparison=comparison))
    print()
    print(report.report(mod))
    if mod.kappa_budget:
        print()
        print(report.budget_parts(mod))
    for note in notes:
        print(f"note: {note}")
    if comparison is not None:
        print()
        print(report.comparison(comparison))
    else:
        print(f"note: no comparison: {mod.kappa_note}")
    if args.json not in (None, "-"):
        print(f"wrote {args.json}")
    if args.plot:
        _plot(track, mod, args.plot)
        print(f"wrote {args.plot}")
    return 0


def _plot(track, mod, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    from .. import plots
    from ..lab import figures
    from ..lab.analysis import record

    rec = record(track.t, track.x, track.y, mod)
    with plots.style():
        fig, axes = plots.figure(nrows=2, ncols=2, figsize=(11, 8))
        plots.time_series(rec, axes=[axes[0, 0], axes[1, 0]])
        plots.spectrum(rec, ax=axes[0, 1], modulation=mod)
        figures.envelope(rec, mod, ax=axes[1, 1])
        fig.savefig(path, dpi=110)
