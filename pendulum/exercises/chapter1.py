"""Chapter 1's exercises (the phenomenon): the in-page ones and notebook 1's."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from .common import AU, CH, CODE, FY, HS, MC, NB, NUM, STORED
from .exercise import Exercise
from .kinds import Choice, Function, Mistake, Numeric


def exercises() -> list[Exercise]:
    """Chapter 1's exercises, in its pages and in its exercise notebook."""
    d_omega = 1.01 - 1.0
    beat = 2 * math.pi / d_omega
    T = STORED["T_0.02_0.05_0.1"]

    def linear(t, kappa, x0, y0):
        t = np.asarray(t, float)
        return np.array([x0 * np.cos(math.sqrt(1 - kappa) * t), y0 * np.cos(t)])

    def lin_cases():
        t = np.linspace(0, 60, 601)
        return [((t, 0.05, 0.05, 0.1), {}), ((t, 0.2, 0.1, 0.03), {})]

    def energy(x, y, vx, vy, kappa):
        return (
            0.5 * vx**2 / (1 - kappa)
            + 0.5 * vy**2
            + 0.5 * (x * vx + y * vy) ** 2
            + 0.5 * (x**2 + y**2)
        )

    def energy_cases():
        rng = np.random.default_rng(1)
        return [(tuple(rng.uniform(-0.2, 0.2, (4, 50))) + (k,), {}) for k in (0.05, 0.3)]

    # departure time: a synthetic run that leaves the linear solution at a known rate
    def fake_run(kappa, x0, y0, rate):
        t = np.linspace(0, 200, 2001)
        xl, yl = linear(t, kappa, x0, y0)
        r0 = math.hypot(x0, y0)
        return SimpleNamespace(
            t=t, x=xl + rate * r0 * t, y=yl, kappa=kappa, x0=x0, y0=y0, dt=t[1] - t[0], rate=rate
        )

    def dep_cases():
        return [
            ((fake_run(0.05, 0.05, 0.1, 1e-3),), {}),
            ((fake_run(0.05, 0.05, 0.1, 1e-3), 0.05), {}),
            ((fake_run(0.1, 0.02, 0.01, 4e-3), 0.5), {}),
        ]

    def dep_ref(run, tolerance=0.1):
        return tolerance / run.rate  # distance / r0 = rate * t, by construction

    def dep_no_r0(run, tolerance=0.1):
        d = np.hypot(run.x - linear(run.t, run.kappa, run.x0, run.y0)[0], 0)
        return float(run.t[np.argmax(d > tolerance)])

    def dep_fixed_tol(run, tolerance=0.1):
        return dep_ref(run, 0.1)

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 1.1
    half_beat = Mistake(
        beat / 2, "this is π/Δω, the time from a silence to the loudest moment: half a beat."
    )
    cosine_period = Mistake(
        2 * beat,
        "this is the period of cos(Δω t/2) itself; the beat is "
        "its absolute value, silent at every zero, so it is "
        "twice as short.",
    )
    carrier = "this is the period of the fast oscillation, not of the envelope."
    # 1.2
    twice_T = Mistake(
        2 * T,
        "this is 2π/Δσ; the pattern repeats after half a "
        "beat: the x envelope has a minimum every T.",
    )
    half_T = Mistake(
        T / 2,
        "this is half of T: from a minimum of the x envelope "
        "to the next minimum of the y envelope?",
    )
    # 1.4
    omega_x_1_minus_kappa = Mistake(
        lambda t, k, x0, y0: linear(t, 1 - (1 - k) ** 2, x0, y0),
        "x oscillates at ω_x = 1 − κ; but 1 − κ is ω_x², so ω_x = √(1 − κ).",
    )
    # 1.5
    lagrangian_for_energy = Mistake(
        lambda x, y, vx, vy, k: energy(x, y, vx, vy, k) - (x**2 + y**2),
        "this is L = T − V; the energy is E = T + V.",
    )
    # 1.6
    fixed_tolerance = Mistake(dep_fixed_tol, "use the argument tolerance, not a fixed 0.1.")
    no_r0 = Mistake(
        dep_no_r0,
        "compare the distance with tolerance × r₀, where "
        "r₀ = √(x₀² + y₀²) is the release distance.",
    )
    return [
        Exercise(
            id="1.1",
            chapter=1,
            level=HS,
            kind=NUM,
            title="Two frequencies make a beat",
            where=CH[1],
            label="ex-phen-beat",
            minutes=5,
            reread="chapter 1, 'Amplitude modulation and precession'",
            catches="half a beat (π/Δω); the cosine's period (4π/Δω); the carrier's period",
            checker=Numeric(
                beat,
                0.01,
                "one number: a time in units of 1/ω (here ω₁ = 1)",
                mistakes=[
                    half_beat,
                    cosine_period,
                    Mistake(2 * math.pi / 2.01, carrier),
                    Mistake(2 * math.pi / 1.005, carrier),
                ],
            ),
            solution=beat,
            mistakes=[half_beat, cosine_period],
        ),
        Exercise(
            id="1.2",
            chapter=1,
            level=FY,
            kind=NUM,
            title="Reading the modulation period off a plot",
            where=CH[1],
            label="ex-phen-read",
            minutes=15,
            reread="chapter 1, 'Amplitude modulation and precession'",
            catches="2π/Δσ (twice T); T/2 (x minimum to y minimum); a reading off by >5 %",
            checker=Numeric(
                T,
                0.05,
                "one number: T in units of 1/ω_y, read off the plot to a few per cent",
                mistakes=[
                    twice_T,
                    half_T,
                ],
                mistake_rtol=0.08,
            ),
            solution=T,
            mistakes=[twice_T, half_T],
        ),
        Exercise(
            id="1.3",
            chapter=1,
            level=AU,
            kind=MC,
            title="The rod's share",
            where=CH[1],
            label="ex-phen-soft",
            minutes=10,
            reread="chapter 1, 'The apparatus', and chapter 5's formula for Δσ",
            catches="energy or damping as the cause; the wrong swing slowing",
            checker=Choice(
                {
                    "A": "A softer rod lets the support give way more across the rod, so the "
                    "x swing slows; the mismatch Δσ ≈ κ/2 between the two swings grows "
                    "and T = π/Δσ shrinks.",
                    "B": "A softer rod stores more elastic energy, which speeds up both swings "
                    "and so the exchange between them.",
                    "C": "A softer rod damps the swing more, and damping speeds up the "
                    "exchange of amplitude.",
                    "D": "A softer rod slows the swing along the rod (y), so the y amplitude "
                    "decays faster.",
                },
                "A",
                {
                    "B": "a shift common to both swings does not change their mismatch, "
                    "and the mismatch is what sets the modulation period.",
                    "C": "the model has no damping at all, and its T still shrinks with κ.",
                    "D": "along the rod the support is stiff: σ_y stays near 1; it is the "
                    "x swing, across the rod, that slows.",
                },
            ),
            solution="A",
            mistakes=["B", "D"],
        ),
        Exercise(
            id="1.4",
            chapter=1,
            level=FY,
            kind=CODE,
            title="The linear solution",
            where=NB[1],
            minutes=10,
            reread="section 1 of this notebook, 'The linear model', and chapter 1",
            catches="ω_x = 1 − κ for √(1 − κ); the first-order 1 − κ/2; sine for cosine",
            checker=Function(
                linear,
                lin_cases,
                "a function linear_solution(t, kappa, x0, y0) returning the arrays x(t), y(t)",
                rtol=1e-9,
                atol=1e-12,
                mistakes=[
                    omega_x_1_minus_kappa,
                    Mistake(
                        lambda t, k, x0, y0: np.array(
                            [x0 * np.cos((1 - k / 2) * t), y0 * np.cos(t)]
                        ),
                        "ω_x = 1 − κ/2 is the first-order approximation; the linear "
                        "model has exactly ω_x = √(1 − κ).",
                    ),
                    Mistake(
                        lambda t, k, x0, y0: np.array(
                            [x0 * np.sin(math.sqrt(1 - k) * t), y0 * np.sin(t)]
                        ),
                        "released from rest, each coordinate is a cosine, not a sine.",
                    ),
                ],
            ),
            solution=lambda: linear,
            mistakes=[omega_x_1_minus_kappa],
        ),
        Exercise(
            id="1.5",
            chapter=1,
            level=FY,
            kind=CODE,
            title="The energy of the reduced model",
            where=NB[1],
            minutes=15,
            reread="section 2 of this notebook, 'The energy as a check of the integrator'",
            catches="L for E (T − V); a dropped 1/(1 − κ); the dropped nonlinear kinetic term",
            checker=Function(
                energy,
                energy_cases,
                "a function energy(x, y, vx, vy, kappa) returning E = T + V for arrays",
                array=True,
                rtol=1e-12,
                mistakes=[
                    Mistake(
                        lambda x, y, vx, vy, k: energy(x, y, vx * math.sqrt(1 - k), vy, 0),
                        "the x kinetic term is ẋ²/(2(1 − κ)): keep the 1/(1 − κ).",
                    ),
                    Mistake(
                        lambda x, y, vx, vy, k: (
                            0.5 * vx**2 / (1 - k) + 0.5 * vy**2 + 0.5 * (x**2 + y**2)
                        ),
                        "the kinetic term (xẋ + yẏ)²/2 is missing: it is the bob's "
                        "vertical motion.",
                    ),
                    lagrangian_for_energy,
                ],
            ),
            solution=lambda: energy,
            mistakes=[lagrangian_for_energy],
        ),
        Exercise(
            id="1.6",
            chapter=1,
            level=FY,
            kind=CODE,
            title="How long the Lissajous picture holds",
            where=NB[1],
            minutes=15,
            reread="section 3 of this notebook, 'How long does the Lissajous picture hold?'",
            catches="a distance not divided by r₀; a fixed tolerance",
            checker=Function(
                dep_ref,
                dep_cases,
                "a function departure_time(traj, tolerance=0.1) returning one time",
                rtol=0.0,
                atol=0.11,
                mistakes=[
                    no_r0,
                    fixed_tolerance,
                ],
            ),
            solution=lambda: dep_ref,
            mistakes=[fixed_tolerance, no_r0],
        ),
        Exercise(
            id="1.7",
            chapter=1,
            level=FY,
            kind=MC,
            title="Which term couples the swings",
            where=NB[1],
            minutes=10,
            reread=(
                "section 2 of this notebook and chapter 2, 'Where the nonlinear terms come from'"
            ),
            catches="the potential or the x kinetic term as the coupling; blaming the numerics",
            checker=Choice(
                {
                    "A": "(xẋ + yẏ)²/2 in the kinetic energy",
                    "B": "(x² + y²)/2, the potential energy",
                    "C": "ẋ²/(2(1 − κ)), the kinetic energy of the x swing",
                    "D": "none: the exchange is a numerical error of the integrator",
                },
                "A",
                {
                    "B": "(x² + y²)/2 = x²/2 + y²/2 splits into an x part and a y part: "
                    "it couples nothing.",
                    "C": "this term holds x alone; it sets the x frequency, √(1 − κ).",
                    "D": "the energy is conserved to rounding error, and the exchange is "
                    "the same with every integrator and tolerance.",
                },
            ),
            solution="A",
            mistakes=["B", "D"],
        ),
    ]
