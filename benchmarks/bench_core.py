"""Benchmark: simulate + modulation against a straightforward student baseline.

Case: kappa = 0.01, x0 = 0.04, y0 = 0.08, t_max = 8000 (about 11 modulation
periods). Prints wall times, the speed-up ratio, and each method's error in
sigma_x and delta sigma against a reference run at tolerance 1e-15.

    (a) pendulum.simulate + pendulum.modulation on the default backend
    (b) solve_ivp(DOP853, rtol=1e-11, atol=1e-13) with a Python right-hand side
        (2x2 mass matrix solved by numpy), then a Hann-windowed FFT peak search
    (c) the scipy fallback of (a): simulate(backend="scipy") + modulation
    (d) model="sphere" on the default backend (same case), against (a)
    (e) heyoka only: the cost of the per-step callback that makes Ctrl-C work,
        propagate_grid with and without it

Goals: (a) at least 100x faster than (b) at equal or better accuracy; (c) no
slower than (b). This script never fails on timing: it prints the ratios.

Run: python benchmarks/bench_core.py [--repeat N]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

import pendulum

KAPPA, X0, Y0, T_MAX = 0.01, 0.04, 0.08, 8000.0


def baseline():
    """What a student writes first: solve_ivp + np.linalg.solve + FFT peaks."""
    from scipy.integrate import solve_ivp

    def rhs(t, s):
        x, y, vx, vy = s
        mass = np.array([[1 / (1 - KAPPA) + x * x, x * y], [x * y, 1 + y * y]])
        force = -(1 + vx * vx + vy * vy) * np.array([x, y])
        ax, ay = np.linalg.solve(mass, force)
        return [vx, vy, ax, ay]

    dt = 0.5
    t = np.arange(0, T_MAX + dt / 2, dt)
    sol = solve_ivp(rhs, (0, T_MAX), [X0, Y0, 0, 0], "DOP853", t_eval=t, rtol=1e-11, atol=1e-13)
    x, y = sol.y[0], sol.y[1]

    def fft_peak(sig):
        w = np.hanning(len(sig))
        spec = np.abs(np.fft.rfft(sig * w, n=8 * len(sig)))
        k = int(np.argmax(spec))
        a, b, c = np.log(spec[k - 1 : k + 2])
        p = 0.5 * (a - c) / (a - 2 * b + c)
        return 2 * math.pi * (k + p) / (8 * len(sig) * dt)

    sx, sy = fft_peak(x), fft_peak(y)
    return sx, sy - sx


def ours(backend):
    traj = pendulum.simulate(KAPPA, X0, Y0, T_MAX, backend=backend)
    m = pendulum.modulation(traj)
    return m.sigma_x, m.delta_sigma


def timed(fn, repeat):
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="repetitions of (a); best is kept")
    args = ap.parse_args(argv)

    backend = pendulum.available_backends()[0]
    # Reference: tolerance 1e-15 (heyoka) or the tightest scipy run, long record.
    if backend == "heyoka":
        ref_traj = pendulum.simulate(KAPPA, X0, Y0, T_MAX, tol=1e-15)
    else:
        ref_traj = pendulum.simulate(KAPPA, X0, Y0, T_MAX, backend="scipy", tol=1e-13)
    ref = pendulum.modulation(ref_traj)
    ours(backend)  # warm-up: compile the heyoka integrator once

    t_a, (sx_a, ds_a) = timed(lambda: ours(backend), args.repeat)
    t_b, (sx_b, ds_b) = timed(baseline, 1)
    t_c, (sx_c, ds_c) = timed(lambda: ours("scipy"), 1)

    def err(sx, ds):
        return abs(sx - ref.sigma_x), abs(ds - ref.delta_sigma) / abs(ref.delta_sigma)

    print(f"case: kappa={KAPPA}, x0={X0}, y0={Y0}, t_max={T_MAX:g}; default backend: {backend}")
    print(f"reference: sigma_x={ref.sigma_x:.12f}  delta_sigma={ref.delta_sigma:.10f}")
    print(f"{'method':<44}{'time [s]':>10}{'|err sigma_x|':>16}{'rel err dsigma':>16}")
    rows = [
        (f"(a) simulate+modulation [{backend}]", t_a, *err(sx_a, ds_a)),
        ("(b) baseline solve_ivp + FFT peaks", t_b, *err(sx_b, ds_b)),
        ("(c) simulate+modulation [scipy fallback]", t_c, *err(sx_c, ds_c)),
    ]
    for name, t, e1, e2 in rows:
        print(f"{name:<44}{t:>10.4f}{e1:>16.2e}{e2:>16.2e}")
    print(f"ratio (b)/(a) = {t_b / t_a:.1f}x   (goal >= 100x)")
    print(f"ratio (b)/(c) = {t_b / t_c:.2f}x   (goal >= 1x)")
    acc = rows[0][2] <= rows[1][2] and rows[0][3] <= rows[1][3]
    print(f"accuracy of (a) equal or better than (b): {'yes' if acc else 'NO'}")

    sphere = lambda: pendulum.simulate(KAPPA, X0, Y0, T_MAX, model="sphere", backend=backend)
    sphere()
    t_d, _ = timed(sphere, args.repeat)
    t_r, _ = timed(lambda: pendulum.simulate(KAPPA, X0, Y0, T_MAX, backend=backend), args.repeat)
    print(
        f"(d) simulate model='sphere' [{backend}]: {t_d:.4f} s, {t_d / t_r:.2f}x the reduced model"
    )
    if backend == "heyoka":
        print(f"(e) per-step callback (Ctrl-C): {callback_overhead(args.repeat):.1%} extra time")


def callback_overhead(repeat):
    """Relative extra time of propagate_grid with the always-true callback simulate uses."""
    from pendulum import simulation

    m = pendulum.get_model("reduced")
    ta, _ = simulation.compiled(m, float(np.finfo(float).eps))
    grid = np.linspace(0.0, T_MAX, 4 * int(T_MAX) + 1)

    def run(**kw):
        ta.time = 0.0
        ta.state[:] = [X0, Y0, 0.0, 0.0]
        ta.pars[:] = [KAPPA][: len(ta.pars)]
        ta.propagate_grid(grid, **kw)

    bare, _ = timed(run, repeat)
    with_cb, _ = timed(lambda: run(callback=lambda _ta: True), repeat)
    return with_cb / bare - 1


if __name__ == "__main__":
    main()
