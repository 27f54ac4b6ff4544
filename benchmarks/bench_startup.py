"""Benchmark: the first answer (issue 21), as ratios measured in this run.

Every figure is a whole fresh process, so it includes what a user waits for:
interpreter start, imports, heyoka's compile of the integrator, the first
spectral analysis. Each is repeated (``--repeat``, median kept), alternating the
processes compared, so that load on a shared machine hits both alike; the load
average is printed.

    (1) ``python -m pendulum simulate --kappa 0.01 --x0 0.04 --y0 0.08 --t-max 3000``
        against benchmarks/student_script.py (solve_ivp DOP853 rtol 1e-10 + FFT,
        same run). Goal: ratio <= 0.5.
    (2) ``import pendulum`` in a fresh process (in-process time). Goal: < 0.3 s.
    (3) the first ``pendulum.modulation`` in a fresh process against a repeated
        call in the same process. Goal: ratio <= 10 (no compile on first use).
    The book's cached rebuild against its full build: benchmarks/bench_book.py.

Never fails on timing: it prints the ratios and the goals.

Run: python benchmarks/bench_startup.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
CLI = [PY, "-m", "pendulum", "simulate", "--kappa", "0.01", "--x0", "0.04", "--y0", "0.08",
       "--t-max", "3000"]  # fmt: skip
STUDENT = [PY, str(ROOT / "benchmarks" / "student_script.py")]

FIRST_CALL = """
import time, pendulum
traj = pendulum.simulate(0.01, 0.04, 0.08, 3000.0)
t0 = time.perf_counter(); pendulum.modulation(traj); t1 = time.perf_counter()
pendulum.modulation(traj); t2 = time.perf_counter()
print(t1 - t0, t2 - t1)
"""
IMPORT = "import time; t = time.perf_counter(); import pendulum; print(time.perf_counter() - t)"


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH", "")) if p)
    env.setdefault("MPLBACKEND", "Agg")
    return env


def wall(cmd) -> float:
    """Wall-clock seconds of one whole process (its output discarded; it must succeed)."""
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=_env(), cwd=ROOT)
    return time.perf_counter() - t0


def output(code: str) -> list[float]:
    out = subprocess.run([PY, "-c", code], check=True, capture_output=True, text=True,
                         env=_env(), cwd=ROOT).stdout  # fmt: skip
    return [float(v) for v in out.split()]


def load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="runs of each process (median kept)")
    args = ap.parse_args(argv)
    print(f"cpus {os.cpu_count()}, load average {load()}")

    cli, student = [], []
    for _ in range(args.repeat):
        cli.append(wall(CLI))
        student.append(wall(STUDENT))
    c, s = statistics.median(cli), statistics.median(student)
    print(f"(1) CLI simulate, whole process: {c:.2f} s; student's script: {s:.2f} s; "
          f"ratio CLI/student = {c / s:.2f}   (goal <= 0.5)")  # fmt: skip

    imp = statistics.median(output(IMPORT)[0] for _ in range(args.repeat))
    print(f"(2) import pendulum, fresh process: {imp:.3f} s   (goal < 0.3 s)")

    pairs = [output(FIRST_CALL) for _ in range(args.repeat)]
    first = statistics.median(p[0] for p in pairs)
    again = statistics.median(p[1] for p in pairs)
    print(f"(3) modulation, first call in a fresh process: {first * 1e3:.1f} ms; repeated: "
          f"{again * 1e3:.1f} ms; ratio = {first / again:.1f}   (goal <= 10)")  # fmt: skip
    print(f"load average now {load()}")


if __name__ == "__main__":
    main()
