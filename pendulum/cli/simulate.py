"""``python -m pendulum simulate``: one release from rest, its modulation beside the theories.

Prints the modulation measured from a simulation beside the paper's formulas
(method of multiple scales) and the resonant slow flow, both from
:mod:`pendulum.theory`. The default record length follows the package's one
policy, :func:`pendulum.studies.record_length`.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings

from .args import check_outputs, check_writable, finite_float

__all__ = ["add_parser", "run", "EXAMPLES", "THEORIES", "N_PERIODS"]

EXAMPLES = """\
examples:
  python -m pendulum simulate --kappa 0.01 --x0 0.04 --y0 0.08 --t-max 3000
  python -m pendulum simulate --kappa 0.01 --x0 0.1 --y0 0.2 --model exact --plot out.png
  python -m pendulum simulate --kappa 0.02 --x0 0.05 --y0 0.1 --csv traj.csv --length 1.2

All quantities are dimensionless (time in 1/omega_y, lengths in the string
length l), as in the paper; --length converts times to seconds.
"""


def add_parser(sub, parent) -> argparse.ArgumentParser:
    """Register ``simulate`` on the sub-parsers ``sub`` of :func:`pendulum.cli.build_parser`."""
    from ..models import model_names

    sim = sub.add_parser(
        "simulate",
        help="integrate one release from rest and print its modulation",
        description="Integrate one trajectory and print the modulation summary "
        "(sigma_x, sigma_x', sigma_y, sigma_y', delta sigma, zeta_x, zeta_y, T): numerical "
        "beside the paper's multiple-scales prediction and the resonant slow flow.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sim.error = parent.error  # one-line errors for the sub-command too
    sim.add_argument("--kappa", type=finite_float("--kappa"), required=True,
                     help="coupling coefficient m g/(k l), 0 <= kappa < 1")  # fmt: skip
    sim.add_argument("--x0", type=finite_float("--x0"), required=True,
                     help="release point across the rod, units of l")  # fmt: skip
    sim.add_argument("--y0", type=finite_float("--y0"), required=True,
                     help="release point along the rod, units of l")  # fmt: skip
    sim.add_argument("--t-max", type=finite_float("--t-max"), default=None,
                     help="length of the run in 1/omega_y (default: 8 predicted "
                     "modulation periods, at least 2000)")  # fmt: skip
    sim.add_argument("--n", type=int, default=None,
                     help="number of samples (default 4 per unit time)")  # fmt: skip
    sim.add_argument("--model", choices=model_names(), default="reduced",
                     help="equations of motion (default: reduced, the paper's 2-D)")  # fmt: skip
    sim.add_argument("--gamma", type=finite_float("--gamma"), default=0.1,
                     help="rod-to-bob mass ratio M*/m for rod/exact (default 0.1)")  # fmt: skip
    sim.add_argument("--damping", type=finite_float("--damping"), default=0.0,
                     help="viscous damping rate of the bob, 0 <= damping < 0.1")  # fmt: skip
    sim.add_argument("--backend", choices=("auto", "heyoka", "scipy"), default="auto",
                     help="integrator (default: heyoka where it imports)")  # fmt: skip
    sim.add_argument("--length", type=finite_float("--length"), default=None,
                     help="string length in metres: also print T in seconds")  # fmt: skip
    sim.add_argument("--plot", metavar="PNG", default=None,
                     help="save a figure: trajectory, x(t), y(t) and spectrum")  # fmt: skip
    sim.add_argument("--csv", metavar="CSV", default=None,
                     help="save the trajectory as CSV (t, x, y, vx, vy[, X, vX])")  # fmt: skip
    sim.add_argument("--force", action="store_true",
                     help="overwrite --csv and --plot files that exist already")  # fmt: skip
    sim.set_defaults(run=run)
    return sim


#: The theories printed beside the numerics, in their registry names.
THEORIES = ("multiscale", "slowflow")
#: Modulation periods in the default record (the package's record-length policy).
N_PERIODS = 8


def _predictions(kappa, x0, y0):
    from ..theory import get as get_theory

    out, notes = [], []
    for name in THEORIES:
        try:
            out.append(get_theory(name).predict(kappa, x0, y0))
        except (ValueError, ArithmeticError) as exc:  # NoPhysicalRoot and domain limits
            notes.append(f"{name}: {exc}")
    return out, notes


def _check_arguments(args) -> None:
    """Every argument, validated before the run (the package's own messages)."""
    import pendulum

    from ..params import check_positive

    if args.length is not None:
        check_positive("--length", args.length)
    if args.n is not None and args.n < 2:
        raise ValueError(f"--n must be at least 2 samples; got {args.n}")
    if args.t_max is not None:
        check_positive("t_max", args.t_max)
    if args.csv is not None:
        check_writable("--csv", args.csv)
    if args.plot is not None:
        check_writable("--plot", args.plot)
    check_outputs({"--csv": args.csv, "--plot": args.plot}, force=getattr(args, "force", False))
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
    from ..studies.policy import record_length
    from ..theory import get as get_theory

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


def run(args) -> int:
    """The ``simulate`` command; errors propagate to :func:`pendulum.cli.main` (exit 2)."""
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
        from ..params import time_unit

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
    from .. import plots

    with plots.style():
        fig, axes = plots.figure(nrows=2, ncols=2, figsize=(11, 8))
        plots.path(traj, ax=axes[0, 0])
        plots.time_series(traj, axes=[axes[0, 1], axes[1, 1]])
        plots.spectrum(traj, ax=axes[1, 0], modulation=num, theory=preds or None)
        fig.savefig(path, dpi=120)
