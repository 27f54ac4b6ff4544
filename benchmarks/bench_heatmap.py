"""Benchmark: the chapter's 30 x 30 error map (kappa x release amplitude) with simulate_many.

Issue 13 asks for the grid in under a minute on this machine. The baseline, measured in
the same run, is one row of the grid (30 points at the smallest kappa, whose records are
the longest) integrated by a serial simulate() loop; the whole grid's time is printed
against 30 times that row (the serial estimate). Prints times and ratios; never fails on
timing.

Run: python benchmarks/bench_heatmap.py
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

import pendulum
from pendulum import lab, slowflow

KAPPA = np.linspace(0.1 / 30, 0.1, 30)
ALPHA = np.linspace(0.01, 0.1, 30)


def main():
    pendulum.simulate(0.01, 0.03, 0.06, 10.0)  # compile once
    k = float(KAPPA[0])
    t_max = float(math.ceil(3.5 * max(slowflow.period(k, a, 2 * a) for a in ALPHA) + 20))
    t0 = time.perf_counter()
    for a in ALPHA:
        lab.envelope_period(pendulum.simulate(k, a, 2 * a, t_max=t_max, n=int(2 * t_max) + 1))
    t_row = time.perf_counter() - t0
    t0 = time.perf_counter()
    em = lab.error_map(KAPPA, ALPHA)
    t_grid = time.perf_counter() - t0
    print(f"30 x 30 error map on {pendulum.available_backends()[0]}, {os.cpu_count()} cores")
    print(f"baseline: one row (kappa = {k:.4f}, t = {t_max:g}) serial : {t_row:8.2f} s")
    print(f"whole grid, error_map (simulate_many)            : {t_grid:8.2f} s "
          f"(simulations {em.seconds:.2f} s)")  # fmt: skip
    print(f"ratio grid / baseline row                        : {t_grid / t_row:8.2f}  "
          "(30 rows; the slowest row is the baseline)")  # fmt: skip
    print(f"goal: grid under 60 s                            : "
          f"{'met' if t_grid < 60 else 'NOT met'}")  # fmt: skip
    print(f"largest |error| of the slow flow                 : "
          f"{np.nanmax(np.abs(em.errors['slowflow'])):.3%}")  # fmt: skip


if __name__ == "__main__":
    main()
