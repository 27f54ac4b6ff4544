"""Chapter 6's exercises (parameter studies): the in-page ones and notebook 6's."""

from __future__ import annotations

import math

import numpy as np

from .common import AU, CH, CODE, FY, HS, MC, NB, NUM, STORED, G
from .exercise import Exercise
from .kinds import Choice, Mistake, Numeric


def exercises() -> list[Exercise]:
    """Chapter 6's exercises, in its pages and in its exercise notebook."""
    ds = STORED["ds_0.05125_0.03_0.06"]
    T_s = math.pi / ds / math.sqrt(G)
    sweep = STORED["ds_alpha_sweep"]
    s = 0.95 / 1.05
    k5 = 1 - s * s  # (1 - sqrt(1-k))/(1 + sqrt(1-k)) = 0.05
    T_half = math.pi / 0.0045 * math.sqrt(0.5 / G)

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 6.1
    dimensionless_T = Mistake(
        T_s * math.sqrt(G), "this is T in units of 1/ω_y; divide by ω_y = √(g/l) for seconds."
    )
    # 6.4
    periods = Mistake(np.pi / np.asarray(sweep), "these are periods π/Δσ; give Δσ.")
    # 6.5
    leading_order = Mistake(
        0.2, "this is the leading-order estimate κ/4 = 0.05; solve the exact ratio."
    )
    # 6.6
    dimensionless_T_half = Mistake(
        math.pi / 0.0045, "this is T in units of 1/ω_y; multiply by √(l/g) for seconds."
    )
    return [
        Exercise(
            id="6.1",
            chapter=6,
            level=HS,
            kind=NUM,
            title="Reading the sweep",
            where=CH[6],
            label="ex-par-read",
            minutes=10,
            reread="chapter 6, 'Against the coupling κ'",
            catches="dimensionless T for seconds; 2π/Δσ; multiplying by ω_y",
            checker=Numeric(
                T_s,
                0.05,
                "one number: T in seconds for l = 1 m",
                mistakes=[
                    dimensionless_T,
                    Mistake(T_s * G, "this is T times √(g/l); the unit of time is 1/ω_y = √(l/g)."),
                ],
                mistake_rtol=0.08,
            ),
            solution=T_s,
            mistakes=[dimensionless_T, (2 * T_s, "twice")],
        ),
        Exercise(
            id="6.2",
            chapter=6,
            level=FY,
            kind=MC,
            title="Another aspect ratio",
            where=CH[6],
            label="ex-par-ratio",
            minutes=15,
            reread="chapter 6, 'Against the release amplitude'",
            catches="the sign of a² − b²; a minimum set by κ",
            checker=Choice(
                {
                    "A": "No: with x0 = 2 y0, a² − b² > 0, so Δσ ≈ (a² − b² + 2κ)/4 only "
                    "grows with α.",
                    "B": "Yes, at the same α as for ratio = 2, because the minimum is set by κ "
                    "alone.",
                    "C": "Yes, at a smaller α, because the amplitude exchange is stronger.",
                    "D": "No: Δσ falls steadily with α.",
                },
                "A",
                {
                    "B": "the minimum comes from a² − b² < 0 competing with the exchange; with "
                    "x0 > y0 the sign of a² − b² changes.",
                    "C": "with a² − b² > 0 nothing lowers Δσ: there is no minimum to move.",
                    "D": "a² − b² > 0 raises Δσ as α grows.",
                },
            ),
            solution="A",
            mistakes=["D"],
        ),
        Exercise(
            id="6.3",
            chapter=6,
            level=AU,
            kind=MC,
            title="Beyond the weak coupling",
            where=CH[6],
            label="ex-par-large",
            minutes=25,
            reread="chapter 6, 'Against the coupling κ', and chapter 3, 'Does the reduction work?'",
            catches="trusting the reduced model at large κ; blaming the numerics",
            checker=Choice(
                {
                    "A": "The theory holds up to κ = 0.3: with √(1 − κ) it follows the "
                    "numerics within a fraction of a per cent.",
                    "B": "The printed 1 − κ/2 for √(1 − κ) makes the first-order Δσ drift away "
                    "from the reduced model beyond κ ≈ 0.2; with √(1 − κ) it follows the "
                    "reduced model, but the reduced model itself is some 30 % off the "
                    "rod model in T at κ = 0.3.",
                    "C": "The numerics are unreliable at κ = 0.3, so nothing can be concluded.",
                    "D": "The amplitude terms a²/4 dominate at large κ and cause the error.",
                },
                "B",
                {
                    "A": "the sweep compares with the reduced model, which is itself about "
                    "(1 − γ)κ off a real pendulum: agreement with it at κ = 0.3 says "
                    "nothing about the rod.",
                    "C": "the integration conserves energy to rounding error at every κ: the "
                    "numbers are right for the model they solve.",
                    "D": "the amplitudes are the same at every κ of the sweep; the growing "
                    "error comes from the κ² terms.",
                },
            ),
            solution="B",
            mistakes=["A"],
        ),
        Exercise(
            id="6.4",
            chapter=6,
            level=FY,
            kind=CODE,
            title="Your own amplitude sweep",
            where=NB[6],
            minutes=25,
            reread="chapter 6, 'How a sweep works'",
            catches="periods for Δσ; a release (α, α); too short a record",
            checker=Numeric(
                sweep,
                2e-3,
                "six numbers: Δσ at α = 0.01, 0.02, …, 0.06 (κ = 0.01, release (α, 2α))",
                mistakes=[periods],
            ),
            solution=sweep,
            mistakes=[periods],
        ),
        Exercise(
            id="6.5",
            chapter=6,
            level=AU,
            kind=NUM,
            title="When 1 − κ/2 is not good enough",
            where=NB[6],
            minutes=15,
            reread="chapter 6, 'Against the coupling κ', and exercise 6.3",
            catches="the estimate κ/4 for the exact ratio",
            checker=Numeric(
                k5,
                1e-3,
                "one number: κ",
                mistakes=[leading_order],
                mistake_rtol=1e-3,
            ),
            solution=k5,
            mistakes=[leading_order],
        ),
        Exercise(
            id="6.6",
            chapter=6,
            level=HS,
            kind=NUM,
            title="A period in seconds",
            where=NB[6],
            minutes=5,
            reread="chapter 6, 'Against the coupling κ'",
            catches="no conversion; √(g/l) for √(l/g); 2π/Δσ",
            checker=Numeric(
                T_half,
                0.01,
                "one number: T in seconds",
                mistakes=[
                    dimensionless_T_half,
                    Mistake(
                        math.pi / 0.0045 * math.sqrt(G / 0.5),
                        "the unit of time is √(l/g), not √(g/l).",
                    ),
                ],
            ),
            solution=T_half,
            mistakes=[dimensionless_T_half, (2 * T_half, "twice")],
        ),
    ]
