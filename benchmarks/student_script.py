"""What a student writes first for one run: solve_ivp (DOP853, rtol 1e-10) and an FFT.

The baseline of benchmarks/bench_startup.py, run there as a whole process (imports
included) against ``python -m pendulum simulate`` for the same run: kappa = 0.01,
release (0.04, 0.08) from rest, t_max = 3000, the reduced model's equations with the
2x2 mass matrix solved by NumPy at every step, then the FFT peak of x and y
(Hann window, 8x zero padding, parabolic interpolation).
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

KAPPA, X0, Y0, T_MAX = 0.01, 0.04, 0.08, 3000.0


def rhs(t, s):
    x, y, vx, vy = s
    mass = np.array([[1 / (1 - KAPPA) + x * x, x * y], [x * y, 1 + y * y]])
    force = -(1 + vx * vx + vy * vy) * np.array([x, y])
    ax, ay = np.linalg.solve(mass, force)
    return [vx, vy, ax, ay]


dt = 0.25
t = np.arange(0, T_MAX + dt / 2, dt)
sol = solve_ivp(rhs, (0, T_MAX), [X0, Y0, 0, 0], "DOP853", t_eval=t, rtol=1e-10)
x, y = sol.y[0], sol.y[1]


def fft_peak(sig):
    w = np.hanning(len(sig))
    spec = np.abs(np.fft.rfft(sig * w, n=8 * len(sig)))
    k = int(np.argmax(spec))
    a, b, c = np.log(spec[k - 1 : k + 2])
    p = 0.5 * (a - c) / (a - 2 * b + c)
    return 2 * math.pi * (k + p) / (8 * len(sig) * dt)


sx, sy = fft_peak(x), fft_peak(y)
print(sx, sy, sy - sx)
