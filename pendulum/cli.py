"""Command line: ``python -m pendulum simulate ...``.

Prints the modulation measured from a simulation beside the paper's
formulas (method of multiple scales) and the resonant slow flow, both from
:mod:`pendulum.theory`. Every argument is validated before the run; any error
is one line on stderr with exit code 2, never a traceback; Ctrl-C prints one
line and exits with code 130. The default record length follows the
package's one policy, :func:`pendulum.studies.record_length`.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
import warnings

EXAMPLES = """\
examples:
  python -m pendulum simulate --kappa 0.01 --x0 0.04 --y0 0.08 --t-max 3000
  python -m pendulum simulate --kappa 0.01 --x0 0.1 --y0 0.2 --model exact --plot out.png
  python -m pendulum simulate --kappa 0.02 --x0 0.05 --y0 0.1 --csv traj.csv --length 1.2

All quantities are dimensionless (time in 1/omega_y, lengths in the string
length l), as in the paper; --length converts times to seconds.
"""


#: What argparse should read as a negative number, not as an option: also the
#: exponent form (``--x0 -4e-2``) and ``-inf``, which argparse alone takes for
#: unknown options ("expected one argument").
_NEGATIVE_NUMBER = re.compile(
    r"^-(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf|infinity|nan)$", re.IGNORECASE
)


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit code 2) instead of usage dumps.

    Negative numbers in every form (``-0.04``, ``-4e-2``, ``-inf``) are
    values, never options.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message):  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _float(name):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number; got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite; got {text!r}")
        return v

    return parse


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for the documentation and tests)."""
    from .models import model_names

    parser = _Parser(
        prog="pendulum",
        description="Nonlinear coupling in an asymmetric pendulum: simulate and compare "
        "with theory.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sim = sub.add_parser(
        "simulate",
        help="integrate one release from rest and print its modulation",
        description="Integrate one trajectory and print the modulation summary "
        "(sigma_x, sigma_x', sigma_y, sigma_y', delta sigma, zeta_x, zeta_y, T): numerical "
        "beside the paper's multiple-scales prediction and the resonant slow flow.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sim.error = parser.error  # one-line errors for the sub-command too
    sim.add_argument("--kappa", type=_float("--kappa"), required=True,
                     help="coupling coefficient m g/(k l), 0 <= kappa < 1")  # fmt: skip
    sim.add_argument("--x0", type=_float("--x0"), required=True,
                     help="release point across the rod, units of l")  # fmt: skip
    sim.add_argument("--y0", type=_float("--y0"), required=True,
                     help="release point along the rod, units of l")  # fmt: skip
    sim.add_argument("--t-max", type=_float("--t-max"), default=None,
                     help="length of the run in 1/omega_y (default: 8 predicted "
                     "modulation periods, at least 2000)")  # fmt: skip
    sim.add_argument("--n", type=int, default=None,
                     help="number of samples (default 4 per unit time)")  # fmt: skip
    sim.add_argument("--model", choices=model_names(), default="reduced",
                     help="equations of motion (default: reduced, the paper's 2-D)")  # fmt: skip
    sim.add_argument("--gamma", type=_float("--gamma"), default=0.1,
                     help="rod-to-bob mass ratio M*/m for rod/exact (default 0.1)")  # fmt: skip
    sim.add_argument("--damping", type=_float("--damping"), default=0.0,
                     help="viscous damping rate of the bob, 0 <= damping < 0.1")  # fmt: skip
    sim.add_argument("--backend", choices=("auto", "heyoka", "scipy"), default="auto",
                     help="integrator (default: heyoka where it imports)")  # fmt: skip
    sim.add_argument("--length", type=_float("--length"), default=None,
                     help="string length in metres: also print T in seconds")  # fmt: skip
    sim.add_argument("--plot", metavar="PNG", default=None,
                     help="save a figure: trajectory, x(t), y(t) and spectrum")  # fmt: skip
    sim.add_argument("--csv", metavar="CSV", default=None,
                     help="save the trajectory as CSV (t, x, y, vx, vy[, X, vX])")  # fmt: skip
    sim.add_argument("--force", action="store_true",
                     help="overwrite --csv and --plot files that exist already")  # fmt: skip
    from .cli_analyse import add_parser as _add_analyse

    _add_analyse(sub, parser)  # python -m pendulum analyse FILE --length L
    from .cli_track import add_parser as _add_track

    _add_track(sub, parser)  # python -m pendulum track VIDEO
    return parser


#: The theories printed beside the numerics, in their registry names.
THEORIES = ("multiscale", "slowflow")
#: Modulation periods in the default record (the package's record-length policy).
N_PERIODS = 8


def _predictions(kappa, x0, y0):
    from .theory import get as get_theory

    out, notes = [], []
    for name in THEORIES:
        try:
            out.append(get_theory(name).predict(kappa, x0, y0))
        except (ValueError, ArithmeticError) as exc:  # NoPhysicalRoot and domain limits
            notes.append(f"{name}: {exc}")
    return out, notes


def _writable(option: str, path: str) -> None:
    """Refuse, before any work, a path that cannot be written."""
    if not path:
        raise ValueError(f"{option} needs a file name; got an empty one")
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise ValueError(f"{option} {path!r} is a folder; give a file name")
    if not os.path.isdir(folder):
        raise ValueError(f"{option} {path!r}: the folder {folder!r} does not exist")
    if not os.access(folder, os.W_OK):
        raise ValueError(f"{option} {path!r}: the folder {folder!r} is not writable")


def _outputs(named: dict, force: bool, inputs: dict | None = None) -> None:
    """Refuse two outputs (or an output and an input) that are one file, and a
    file that exists unless ``force``; ``named`` maps option to path (or None)."""
    seen = dict(inputs or {})
    for option, path in named.items():
        if path is None:
            continue
        key = os.path.realpath(path)
        for other, other_path in seen.items():
            if os.path.realpath(other_path) == key:
                raise ValueError(
                    f"{option} and {other} name the same file {path!r}: one would replace "
                    "the other; give them different names"
                )
        seen[option] = path
    for option, path in named.items():
        if path is not None and os.path.exists(path) and not force:
            raise ValueError(
                f"{option} {path!r} exists already: pass --force to overwrite it, or give "
                "another name"
            )


def _check_arguments(args) -> None:
    """Every argument, validated before the run (the package's own messages)."""
    import pendulum

    from .params import check_positive

    if args.length is not None:
        check_positive("--length", args.length)
    if args.n is not None and args.n < 2:
        raise ValueError(f"--n must be at least 2 samples; got {args.n}")
    if args.t_max is not None:
        check_positive("t_max", args.t_max)
    if args.csv is not None:
        _writable("--csv", args.csv)
    if args.plot is not None:
        _writable("--plot", args.plot)
    _outputs({"--csv": args.csv, "--plot": args.plot}, getattr(args, "force", False))
    if args.plot is not None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        kinds = FigureCanvasAgg.get_supported_filetypes()
        ext = os.path.splitext(args.plot)[1].lstrip(".").lower()
        if ext not in kinds:
            raise ValueError(
                f"--plot {args.plot!r}: the file type must be one of {', '.join(sorted(kinds))}"
            )
    if args.x0 == 0 and args.y0 == 0:
        raise ValueError(
            "the bob never moves (x0 = y0 = 0, released from rest): nothing to analyse; "
            "give --x0 or --y0 non-zero"
        )
    # the release, model, gamma, damping and backend: a one-step run
    pendulum.simulate(
        args.kappa, args.x0, args.y0, 1.0, n=2, model=args.model, gamma=args.gamma,
        backend=args.backend, damping=args.damping,
    )  # fmt: skip


def _record_length(args) -> float:
    from .studies.policy import record_length
    from .theory import get as get_theory

    if args.t_max is not None:
        return args.t_max
    try:
        T = get_theory("slowflow").predict(args.kappa, args.x0, args.y0).period
    except (ValueError, ArithmeticError):
        T = None
    return record_length(T, args.kappa, n_periods=N_PERIODS)


def _heyoka_without_sympy(backend: str) -> None:
    """Import heyoka before the package does, without its optional SymPy bridge.

    heyoka imports SymPy, when it can, for ``heyoka.from_sympy``/``to_sympy``, which
    this package never calls; nothing else on the command line's path needs SymPy, and
    importing it is a third of heyoka's import time, about 0.3 s of every run. The
    package's own import of heyoka (``pendulum.simulation``) then finds the module
    loaded. SymPy itself stays importable afterwards.
    """
    if backend == "scipy" or "heyoka" in sys.modules or "sympy" in sys.modules:
        return
    sys.modules["sympy"] = None  # an import of sympy raises ImportError meanwhile
    try:
        import heyoka  # noqa: F401
    except Exception:  # not installed or hidden: simulation reports it as usual
        pass
    finally:
        del sys.modules["sympy"]


def _simulate(args):
    import pendulum

    _heyoka_without_sympy(args.backend)
    _check_arguments(args)
    t_max = _record_length(args)
    print(f"pendulum: integrating to t_max={t_max:g} (Ctrl-C stops)", flush=True)
    traj = pendulum.simulate(
        args.kappa, args.x0, args.y0, t_max, n=args.n, model=args.model, gamma=args.gamma,
        backend=args.backend, damping=args.damping,
    )  # fmt: skip
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        num = pendulum.modulation(traj)
    preds, notes = _predictions(args.kappa, args.x0, args.y0)
    print(
        f"pendulum: model={traj.model} kappa={traj.kappa:g} x0={traj.x0:g} y0={traj.y0:g} "
        f"t_max={traj.t_max:g} n={len(traj.t)} backend={traj.backend}"
    )
    print(num.table(*preds))
    for w in caught:
        print(f"warning: {w.message}")
    for note in notes:
        print(f"note: {note}")
    if args.length is not None:
        from .interactive.explorer import time_unit

        scale = time_unit(args.length)
        for m in (num, *preds):
            if m.period is not None:
                secs = m.period * scale
                print(f"T [{m.source}] = {m.period:.6g} ({secs:.4g} s at l = {args.length:g} m)")
    if args.csv:
        traj.to_csv(args.csv)
        print(f"wrote {args.csv}")
    if args.plot:
        _plot(traj, num, preds, args.plot)
        print(f"wrote {args.plot}")
    return 0


def _plot(traj, num, preds, path):
    import matplotlib

    matplotlib.use("Agg")
    from . import plots

    with plots.style():
        fig, axes = plots.figure(nrows=2, ncols=2, figsize=(11, 8))
        plots.path(traj, ax=axes[0, 0])
        plots.time_series(traj, axes=[axes[0, 1], axes[1, 1]])
        plots.spectrum(traj, ax=axes[1, 0], modulation=num, theory=preds or None)
        fig.savefig(path, dpi=120)


_NUMPY_SCALAR = re.compile(r"np\.(?:float|int|uint|bool_?)\d*\(([^()]*)\)")


def _plain_numbers(text: str) -> str:
    """``np.float64(0.0)`` as ``0.0``: every number in a message as a plain number."""
    return _NUMPY_SCALAR.sub(lambda m: m.group(1), text)


def _one_line(exc: BaseException) -> str:
    """An exception as one line: its message's first line, or its type."""
    if isinstance(exc, MemoryError):
        return (
            "not enough memory for this run; shorten --t-max or lower --n "
            "(each sample holds 5 to 7 numbers of 8 bytes)"
        )
    text = _plain_numbers(str(exc).strip())
    first = text.splitlines()[0] if text else ""
    if isinstance(exc, ValueError | OSError) and first:
        return first
    return f"{type(exc).__name__}: {first}" if first else type(exc).__name__


def _run(args) -> int:
    """Run the command in a worker thread; Ctrl-C in the main thread stops it at once.

    The integrators spend long stretches in compiled code that never returns
    to Python, where a ``KeyboardInterrupt`` could be raised; the main thread
    only waits, so it sees Ctrl-C immediately, prints one line and ends the
    process (exit code 130), worker included.
    """
    import threading

    result: dict = {}

    def work():
        try:
            result["code"] = getattr(args, "run", _simulate)(args)
        except BaseException as exc:  # reported by the main thread, never a traceback
            result["error"] = exc

    worker = threading.Thread(target=work, name="pendulum-cli", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(0.1)
    if "error" in result:
        print(f"pendulum: error: {_one_line(result['error'])}", file=sys.stderr)
        return 2
    return result.get("code", 0)


def _interrupted() -> None:
    sys.stdout.flush()
    print("pendulum: interrupted", file=sys.stderr, flush=True)
    os._exit(130)  # also ends a worker thread stuck in compiled code


def main(argv=None) -> int:
    """Entry point; returns the exit code (0, 2 for any error; 130 after Ctrl-C)."""
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return 0
        return _run(args)
    except KeyboardInterrupt:
        _interrupted()
    return 130  # pragma: no cover - _interrupted does not return


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
