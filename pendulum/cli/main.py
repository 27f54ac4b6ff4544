"""Command line: ``python -m pendulum simulate | analyse | track ...``.

The parser and the dispatch; each command lives in its own module
(:mod:`~pendulum.cli.simulate`, :mod:`~pendulum.cli.analyse`,
:mod:`~pendulum.cli.track`) and shares the argument helpers of
:mod:`~pendulum.cli.args`. Every argument is validated before the run; any error
is one line on stderr with exit code 2, never a traceback; Ctrl-C prints one
line and exits with code 130.
"""

from __future__ import annotations

import argparse
import os
import sys

from . import analyse, simulate, track
from .args import Parser, one_line

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for the documentation and tests)."""
    parser = Parser(
        prog="pendulum",
        description="Nonlinear coupling in an asymmetric pendulum: simulate and compare "
        "with theory.",
        epilog=simulate.EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    simulate.add_parser(sub, parser)  # python -m pendulum simulate --kappa K --x0 X --y0 Y
    analyse.add_parser(sub, parser)  # python -m pendulum analyse FILE --length L
    track.add_parser(sub, parser)  # python -m pendulum track VIDEO
    return parser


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
            result["code"] = getattr(args, "run", simulate.run)(args)
        except BaseException as exc:  # reported by the main thread, never a traceback
            result["error"] = exc

    worker = threading.Thread(target=work, name="pendulum-cli", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(0.1)
    if "error" in result:
        print(f"pendulum: error: {one_line(result['error'])}", file=sys.stderr)
        return 2
    return result.get("code", 0)


def _interrupted() -> None:
    sys.stdout.flush()
    print("pendulum: interrupted", file=sys.stderr, flush=True)
    os._exit(130)  # also ends a worker thread stuck in compiled code


def main(argv=None, /) -> int:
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
