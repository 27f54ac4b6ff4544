"""Chapter 4's exercises (the numerics): the in-page ones and notebook 4's."""

from __future__ import annotations

import math

import numpy as np

from .common import AU, CH, CODE, FY, HS, MC, NB, NUM, G
from .exercise import Exercise
from .kinds import Choice, Function, Mistake, Numeric


def exercises() -> list[Exercise]:
    """Chapter 4's exercises, in its pages and in its exercise notebook."""
    T = 408.0
    swings, seconds = 2 * T / (2 * math.pi), 2 * T / math.sqrt(G)

    def rk4_matrix_step(A, s, h):
        A, s = np.asarray(A, float), np.asarray(s, float)
        M = np.eye(len(s))
        term = np.eye(len(s))
        for n in range(1, 5):
            term = term @ A * h / n
            M = M + term
        return M @ s

    def step_ref(f, t, state, dt):
        kind = getattr(f, "case", None)
        if kind is not None and kind[0] == "linear":
            return rk4_matrix_step(kind[1], state, dt)
        # dy/dt = cos t: RK4 is Simpson's rule on [t, t + dt]
        return np.asarray(state, float) + dt / 6 * (
            math.cos(t) + 4 * math.cos(t + dt / 2) + math.cos(t + dt)
        )

    def _case(kind):
        if kind[0] == "linear":
            A = np.asarray(kind[1], float)

            def f(t, s):
                return A @ np.asarray(s, float)
        else:

            def f(t, s):
                return np.array([math.cos(t)])

        f.case = kind
        return f

    def step_cases():
        osc = _case(("linear", [[0.0, 1.0], [-1.0, 0.0]]))
        damp = _case(("linear", [[0.0, 1.0], [-2.0, -0.3]]))
        forced = _case(("time",))
        return [
            ((osc, 0.0, np.array([1.0, 0.0]), 0.1), {}),
            ((damp, 1.0, np.array([0.3, -0.2]), 0.25), {}),
            ((forced, 0.7, np.array([0.5]), 0.3), {}),
        ]

    def euler(f, t, state, dt):
        return np.asarray(state, float) + dt * np.asarray(f(t, state), float)

    def rk4_no_t(f, t, state, dt):
        return (
            step_ref(_case(("time",)), 0.0, state, dt)
            if getattr(f, "case", ("",))[0] == "time"
            else step_ref(f, t, state, dt)
        )

    h, n = 0.1, 1000
    z = 1j * h
    R = 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24
    drift = abs(R) ** (2 * n) - 1  # E_n / E_0 - 1 for x'' = -x

    def dominant(signal, dt):  # reference: the known frequency of the test signal
        return signal.omega

    class Signal(np.ndarray):
        pass

    def freq_cases():
        out = []
        for omega, dt, t_max in ((0.97, 0.5, 3000.0), (1.3, 0.2, 2000.0), (0.5, 1.0, 4000.0)):
            t = np.arange(0, t_max, dt)
            s = (np.cos(omega * t + 0.4) + 0.3 * np.cos(1.7 * omega * t)).view(Signal)
            s.omega = omega
            out.append(((s, dt), {}))
        return out

    nyq = math.pi / 0.5

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 4.1
    one_pattern_is_2T = Mistake((swings / 2, seconds / 2), "one full pattern lasts 2T, not T.")
    g_over_l = Mistake((np.nan, 2 * T / G), "ω_y = √(g/l), not g/l.")
    # 4.2
    units_of_ds = Mistake((0.0, 2.0, -2.0, 4.0), "these are offsets in units of Δσ; divide by 2Δσ.")
    # 4.4
    euler_step = Mistake(
        euler, "this is an Euler step, state + dt f(t, state); RK4 averages four slopes."
    )
    # 4.6
    cycles = Mistake(
        lambda s, dt: s.omega / (2 * math.pi),
        "this is the frequency in cycles per unit time; the angular frequency is ω = 2πf.",
    )
    # 4.7
    sampling_frequency = Mistake(
        2 * math.pi / 0.5,
        "this is the sampling frequency itself; a record holds lines up to half of it.",
    )
    return [
        Exercise(
            id="4.1",
            chapter=4,
            level=HS,
            kind=NUM,
            title="How many swings in a cycle?",
            where=CH[4],
            label="ex-num-swings",
            minutes=5,
            reread="chapter 4, 'The trajectory over 2T'",
            catches="T for 2T; g/l for √(g/l); multiplying by ω_y",
            checker=Numeric(
                (swings, seconds),
                0.03,
                "a pair (swings, seconds): the number of swings in 2T and 2T in seconds "
                "for l = 1 m",
                mistakes=[
                    one_pattern_is_2T,
                    g_over_l,
                    Mistake(
                        (np.nan, 2 * T * math.sqrt(G)),
                        "the unit of time is 1/ω_y: divide by ω_y to get seconds.",
                    ),
                ],
            ),
            solution=(swings, seconds),
            mistakes=[one_pattern_is_2T, ((swings, 2 * T / G), g_over_l.message)],
        ),
        Exercise(
            id="4.2",
            chapter=4,
            level=FY,
            kind=NUM,
            title="Lines of a beat",
            where=CH[4],
            label="ex-num-lines",
            minutes=15,
            reread="chapter 4, 'The spectrum'",
            catches="offsets in units of Δσ; raw frequencies instead of offsets",
            checker=Numeric(
                (0.0, 1.0, -1.0, 2.0),
                0.0,
                "four numbers: the offsets (σ − σ_x)/(2Δσ) of the four strongest lines "
                "of x, any order",
                atol=0.02,
                sort=True,
                mistakes=[units_of_ds],
            ),
            solution=(0.0, 1.0, -1.0, 2.0),
            mistakes=[((0, 2, -2, 4), units_of_ds.message)],
        ),
        Exercise(
            id="4.3",
            chapter=4,
            level=AU,
            kind=MC,
            title="A sloppy integrator",
            where=CH[4],
            label="ex-num-tol",
            minutes=15,
            reread="chapter 4, 'Is the integration right? Energy'",
            catches="trusting a plot; a parameter error for a result check",
            checker=Choice(
                {
                    "A": "It refuses the run with an IntegrationError, because the energy "
                    "drifts by more than 10⁻⁶; at tol = 1e-8 the energy error is small "
                    "and Δσ barely moves, so the energy exposes errors a plot hides.",
                    "B": "It returns the run, and since its plot looks like the good one, the "
                    "run is fine.",
                    "C": "It raises a ValueError, because tol must be below 1e-10.",
                    "D": "It returns the run; Δσ is then off in the third digit at both "
                    "tolerances.",
                },
                "A",
                {
                    "B": "simulate checks the conserved energy of every undamped run: look "
                    "at what it raises.",
                    "C": "the tolerance is accepted; what fails is a check of the result.",
                    "D": "compare Δσ at tol = 1e-8 with the default run: the spectral lines "
                    "are robust.",
                },
            ),
            solution="A",
            mistakes=["B"],
        ),
        Exercise(
            id="4.4",
            chapter=4,
            level=FY,
            kind=CODE,
            title="Your own Runge–Kutta step",
            where=NB[4],
            minutes=20,
            reread="section 1 of this notebook, 'One step of RK4'",
            catches="an Euler step; slopes evaluated at the wrong times",
            checker=Function(
                step_ref,
                step_cases,
                "a function rk4_step(f, t, state, dt) returning the new state (an array)",
                array=True,
                rtol=1e-12,
                atol=1e-14,
                mistakes=[
                    euler_step,
                    Mistake(
                        rk4_no_t,
                        "the slopes must be evaluated at t, t + dt/2 and "
                        "t + dt: pass the time to f.",
                    ),
                ],
            ),
            solution=lambda: step_ref,
            mistakes=[euler_step],
        ),
        Exercise(
            id="4.5",
            chapter=4,
            level=AU,
            kind=CODE,
            title="The energy error of RK4",
            where=NB[4],
            minutes=20,
            reread="section 2 of this notebook, 'A loop over many steps'",
            catches="an absolute error for the relative one; the sign; too few steps",
            checker=Numeric(
                drift,
                1e-4,
                "one number: E_end/E_0 − 1 after 1000 steps of dt = 0.1 from x = 1, "
                "v = 0 (a signed fraction)",
            ),
            solution=drift,
            mistakes=[(-drift, "sign"), (drift / 2, "half")],
        ),
        Exercise(
            id="4.6",
            chapter=4,
            level=FY,
            kind=CODE,
            title="The strongest line",
            where=NB[4],
            minutes=20,
            reread="section 3 of this notebook, 'Finding a frequency'",
            catches="cycles for radians; the wrong peak; a coarse bin without refinement",
            checker=Function(
                dominant,
                freq_cases,
                "a function dominant_frequency(signal, dt) returning the angular "
                "frequency of the strongest line",
                rtol=1e-3,
                mistakes=[
                    cycles,
                    Mistake(
                        lambda s, dt: 1.7 * s.omega,
                        "this is the weaker line: take the largest peak.",
                    ),
                ],
            ),
            solution=lambda: _dominant_solution,
            mistakes=[cycles],
        ),
        Exercise(
            id="4.7",
            chapter=4,
            level=HS,
            kind=NUM,
            title="The fastest line a record can hold",
            where=NB[4],
            minutes=5,
            reread="section 3 of this notebook, 'Finding a frequency'",
            catches="cycles for radians; the sampling frequency for the Nyquist frequency",
            checker=Numeric(
                nyq,
                0.01,
                "one number: an angular frequency in units of ω_y",
                mistakes=[
                    Mistake(
                        1 / (2 * 0.5),
                        "this is in cycles per unit time; in angular frequency multiply by 2π.",
                    ),
                    sampling_frequency,
                ],
            ),
            solution=nyq,
            mistakes=[(2 * nyq, sampling_frequency.message)],
        ),
    ]


def _dominant_solution(signal, dt):
    """A solution of exercise 4.6 (windowed FFT + parabolic refinement), for the tests."""
    s = np.asarray(signal, float)
    w = np.hanning(len(s))
    amp = np.abs(np.fft.rfft((s - s.mean()) * w))
    k = int(np.argmax(amp[1:-1])) + 1
    a, b, c = np.log(amp[k - 1 : k + 2])
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    return 2 * math.pi * (k + shift) / (len(s) * dt)
