"""Command line: ``python -m pendulum simulate ...``.

Prints the modulation measured from a simulation beside the paper's
multiple-scales prediction and the resonant slow flow. Invalid arguments
give a one-line error and exit code 2.
"""

from __future__ import annotations

import argparse
import math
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


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit code 2) instead of usage dumps."""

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
    return parser


def _predictions(kappa, x0, y0):
    from . import multiscale, slowflow

    out, notes = [], []
    for name, mod in (("multiscale", multiscale), ("slowflow", slowflow)):
        try:
            out.append(mod.predict(kappa, x0, y0))
        except ValueError as exc:  # NoPhysicalRoot and domain limits
            notes.append(f"{name}: {exc}")
    return out, notes


def _simulate(args):
    import pendulum

    from . import slowflow

    t_max = args.t_max
    if t_max is None:
        try:
            T = slowflow.period(args.kappa, args.x0, args.y0)
        except ValueError:
            T = None
        t_max = max(2000.0, 8 * T) if T else 2000.0
        t_max = min(t_max, 2e5)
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
        from .params import check_positive

        g = 9.81
        length = check_positive("--length", args.length)
        scale = math.sqrt(length / g)
        for m in (num, *preds):
            if m.period is not None:
                print(f"T [{m.source}] = {m.period * scale:.4g} s  (l = {length:g} m)")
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
        fig, axes = plots.figure(2, 2, figsize=(11, 8))
        plots.trajectory(traj, ax=axes[0, 0])
        plots.time_series(traj, axes=[axes[0, 1], axes[1, 1]])
        plots.spectrum(traj, ax=axes[1, 0], modulation=num, theory=preds or None)
        fig.savefig(path, dpi=120)


def main(argv=None) -> int:
    """Entry point; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    from .simulation import IntegrationError

    try:
        return _simulate(args)
    except (ValueError, IntegrationError, OSError) as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"pendulum: error: {msg}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
