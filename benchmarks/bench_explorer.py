"""Benchmark: how long one update of the explorer takes (issue 5: < 0.3 s, fast backend).

Run:  python benchmarks/bench_explorer.py [--repeat N]

For each model it moves one control at a time through the paper's ranges and
prints the wall-clock and CPU time per update, the median time of each stage
(theory, simulate, modulation, draw = updating the artists, render = drawing
and PNG encoding) and in how many updates ("redrawn") at least one panel's
cached frame (axes whose limits or labels changed) had to be redrawn.

CPU time is this process's own time: on a shared machine it is the better
estimate of what an idle one would show, so both are printed, with the load
average. This is a benchmark, not a test: it asserts nothing.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import pendulum
from pendulum.interactive import Explorer
from pendulum.interactive.explorer import EXPLORER_MODELS

BUDGET = 0.3  # seconds per update

#: One control moved at a time, from the default setting (κ=0.01, α=0.03, ratio 2, 4 T).
MOVES = {
    "kappa": [0.012, 0.015, 0.02, 0.03, 0.04, 0.05, 0.07, 0.1],
    "alpha": [0.01, 0.02, 0.025, 0.035, 0.04, 0.05, 0.06],
    "ratio": [1.0, 1.5, 2.5, 3.0],
    "n_periods": [2.0, 6.0, 8.0],
    "length": [0.5, 2.0],
    "damping": [0.0002, 0.0005],
}
DEFAULTS = dict(kappa=0.01, alpha=0.03, ratio=2.0, n_periods=4.0, length=1.0, damping=0.0)
STAGES = ("theory", "simulate", "modulation", "draw", "render")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1, help="passes over the moves (default 1)")
    args = ap.parse_args()

    print(f"pendulum {pendulum.__version__}, backends {pendulum.available_backends()}")
    print(f"cpus {os.cpu_count()}, load average {os.getloadavg()}")
    w0, c0 = time.perf_counter(), time.process_time()
    ex = Explorer()
    print(
        f"first Explorer() (compiles the integrator): "
        f"wall {time.perf_counter() - w0:.2f} s, cpu {time.process_time() - c0:.2f} s"
    )
    print()
    print(
        f"{'model':<8} {'control':<8} {'n':>3} {'wall med':>9} {'wall max':>9} {'cpu med':>8} "
        f"{'cpu max':>8} {'redrawn':>8}   median by stage: " + " ".join(f"{s:>6}" for s in STAGES)
    )
    all_cpu, all_wall = [], []
    for model in EXPLORER_MODELS:
        w0 = time.perf_counter()
        ex.set(model=model, **DEFAULTS)  # first use of this model compiles it
        first = time.perf_counter() - w0
        for control, values in MOVES.items():
            walls, cpus, parts = [], [], {s: [] for s in STAGES}
            redrawn = 0  # updates that redrew at least one cached panel
            for _ in range(args.repeat):
                ex.set(**DEFAULTS)
                for v in values:
                    r0 = ex.redraws
                    w0, c0 = time.perf_counter(), time.process_time()
                    ex.set(**{control: v})
                    walls.append(time.perf_counter() - w0)
                    cpus.append(time.process_time() - c0)
                    redrawn += ex.redraws > r0
                    assert ex.result.error is None, ex.result.error
                    for s in STAGES:
                        parts[s].append(ex.result.timings.get(s, 0.0))
            all_cpu += cpus
            all_wall += walls
            med = " ".join(f"{statistics.median(parts[s]):>6.3f}" for s in STAGES)
            print(
                f"{model:<8} {control:<8} {len(walls):>3} {statistics.median(walls):>9.3f} "
                f"{max(walls):>9.3f} {statistics.median(cpus):>8.3f} {max(cpus):>8.3f} "
                f"{redrawn:>4}/{len(walls):<3}                     {med}"
            )
        print(f"{model:<8} first update with this model (compiles it): {first:.2f} s")
    print()
    n_cpu = sum(c < BUDGET for c in all_cpu)
    n_wall = sum(w < BUDGET for w in all_wall)
    print(
        f"all {len(all_cpu)} updates: median wall {statistics.median(all_wall):.3f} s, "
        f"median cpu {statistics.median(all_cpu):.3f} s; under {BUDGET} s: "
        f"{n_wall} by wall clock, {n_cpu} by cpu time"
    )
    print(f"load average now {os.getloadavg()}")


if __name__ == "__main__":
    main()
