"""Benchmark and study: do the lab's error bars cover the truth? (issue 22)

Analyses the 30 seeded synthetic records of :mod:`pendulum.lab.coverage`
(the exact model, κ 0.005–0.05, releases up to (0.1, 0.2), amplitudes e-folding
in 10–60 min, films of 6–20 min, tilts up to ±5°, 0.5–2 mm of noise) and prints
the fraction within 2 and 3 error bars, the largest relative error bar on
records of at least 3 modulation periods, and the time per record. Never fails
on timing; prints whether the study's targets are met.

Run: python benchmarks/bench_lab_coverage.py [N] [--write]
Under CI (``CI=true``) without N it analyses the first 8 records only, to keep CI
short; the full study is the default elsewhere, and the slow test
``PENDULUM_FULL_COVERAGE=1 pytest tests/test_lab_truth.py`` runs it too.
``--write`` stores the study in pendulum/data/lab_coverage.json (chapter 8's figure).
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

from pendulum.lab.coverage import STORED, TARGETS, coverage


def main(argv):
    in_ci = os.environ.get("CI", "").lower() in {"true", "1", "yes"}
    n = int(next((a for a in argv if a.isdigit()), 8 if in_ci else 30))
    if n < 30:
        print(f"a subset: the first {n} of the 30 records (the full study: N = 30)")
    c = coverage(n_records=n, progress=True)
    print(f"{n} records in {c.seconds:.0f} s ({c.seconds / n:.1f} s per record)")
    print(f"truth within 2 error bars: {100 * c.within_2:.0f} %  (target >= "
          f"{100 * TARGETS['within_2']:.0f} %)")  # fmt: skip
    print(f"truth within 3 error bars: {100 * c.within_3:.0f} %  (target 100 %)")
    worst = c.max_error_3_periods
    print(f"largest error bar, >= 3 periods: "
          f"{'—' if worst is None else f'{100 * worst:.2f} %'}  (target <= 8 %)")  # fmt: skip
    pulls = [r.pull for r in c.records if r.pull is not None]
    if pulls:
        rms = (sum(p * p for p in pulls) / len(pulls)) ** 0.5
        print(f"rms pull: {rms:.2f} (1 for error bars of the right size; below 1: conservative)")
    print(f"targets met: {'yes' if c.passed else 'NO'}")
    if "--write" in argv:
        out = Path(__file__).resolve().parents[1] / "pendulum" / "data" / STORED
        out.write_text(json.dumps(c.to_json(), indent=1) + "\n", encoding="utf-8")
        print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
