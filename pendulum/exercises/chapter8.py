"""Chapter 8's exercises (your pendulum): the in-page ones and notebook 8's."""

from __future__ import annotations

import math

from .common import AU, CH, FY, HS, MC, NB, NUM, STORED, G
from .exercise import Exercise
from .kinds import Choice, Mistake, Numeric


def exercises() -> list[Exercise]:
    """Chapter 8's exercises, in its pages and in its exercise notebook."""
    T_s = 135.1 * math.sqrt(1.00 / G)
    omega = math.sqrt(G / 1.00)
    half = math.log(2) / (3e-4 * omega)
    tilt = STORED["synthetic_tilt_deg"] + 3.0  # the record's own tilt plus the 3° turned in
    kappa, gamma = 0.05, 0.3  # the apparatus of exercise 8.3
    rod = -(1 - gamma) * kappa  # the rod's share of T, -(1 - gamma) kappa

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 8.2
    added_tilt_only = Mistake(
        3.0, "this is only the tilt you added; the camera was already turned."
    )
    in_radians = Mistake(math.radians(tilt), "rotation is in radians; give degrees.")
    # 8.3
    whole_kappa = Mistake(-kappa, "this is −κ: only the rod's share 1 − γ of the mass moves T.")
    gamma_share = Mistake(-gamma * kappa, "this is −γκ; the share is 1 − γ, not γ.")
    rod_sign = Mistake(
        -rod,
        "check the sign: the rod slows the exchange, so dropping it (the 2-D "
        "theory) makes T shorter than measured.",
    )
    # 8.4
    times_omega = Mistake(
        135.1 * omega, "the unit of time is 1/ω_y = √(l/g): divide by ω_y, do not multiply."
    )
    # 8.5
    e_folding_time = Mistake(
        1 / (3e-4 * omega), "this is the 1/e time; for a half, multiply by ln 2."
    )
    return [
        Exercise(
            id="8.1",
            chapter=8,
            level=FY,
            kind=MC,
            title="How long must you film?",
            where=CH[8],
            label="ex-ch8-length",
            minutes=15,
            reread="chapter 8, 'The analysis'",
            catches="guessing instead of running; trusting a value without its error bar",
            checker=Choice(
                {
                    "A": "At 120 s κ and T stay close to the full record's, but there are no "
                    "error bars (too short for sub-windows); 60 s is refused with a "
                    "ValueError that says how long to film.",
                    "B": "At 120 s the error bars grow by √(300/120); at 60 s κ and T come "
                    "out about ten per cent off, without a warning.",
                    "C": "Nothing changes: the spectral lines are as sharp in 60 s as in 300 s.",
                    "D": "At 120 s κ is off by half; at 60 s analyse returns NaN.",
                },
                "A",
                {
                    "B": "run it: analyse never returns a silently wrong number; it says "
                    "when a record is too short, and why a value has no error bar.",
                    "C": "a line's width is about 2π over the record's length, and the two "
                    "lines are only 2Δσ apart: a short record cannot separate them.",
                    "D": "run it: κ over 120 s is within a per cent, and a record too short "
                    "raises a ValueError, never NaN.",
                },
            ),
            solution="A",
            mistakes=["C"],
        ),
        Exercise(
            id="8.2",
            chapter=8,
            level=AU,
            kind=NUM,
            title="A tilt left uncorrected",
            where=CH[8],
            label="ex-ch8-tilt",
            minutes=10,
            reread="chapter 8, 'The analysis'",
            catches="the added 3° alone; the other sense of rotation; radians",
            checker=Numeric(
                tilt,
                0.02,
                "one number: the total camera tilt that rotate='auto' finds, in degrees",
                mistakes=[
                    added_tilt_only,
                    Mistake(
                        STORED["synthetic_tilt_deg"],
                        "this is the record's own tilt: did you analyse the turned data?",
                    ),
                    Mistake(
                        STORED["synthetic_tilt_deg"] - 3.0,
                        "you turned the data the other way: x' = x cos θ + y sin θ.",
                    ),
                    in_radians,
                ],
                mistake_rtol=0.08,
            ),
            solution=tilt,
            mistakes=[added_tilt_only, in_radians],
        ),
        Exercise(
            id="8.3",
            chapter=8,
            level=HS,
            kind=NUM,
            title="Which model for your apparatus?",
            where=CH[8],
            label="ex-ch8-model",
            minutes=10,
            reread="chapter 8, 'An error budget'",
            catches="−κ for −(1 − γ)κ; γ for 1 − γ; the sign; per cent",
            checker=Numeric(
                rod,
                0.05,
                "one number: the relative change of T, as a fraction (not in per cent)",
                mistakes=[
                    whole_kappa,
                    gamma_share,
                    rod_sign,
                    Mistake(100 * rod, "give a fraction, not per cent."),
                ],
            ),
            solution=rod,
            mistakes=[whole_kappa, gamma_share, rod_sign],
        ),
        Exercise(
            id="8.4",
            chapter=8,
            level=HS,
            kind=NUM,
            title="Seconds",
            where=NB[8],
            minutes=5,
            reread="section 1 of this notebook and chapter 7, 'For IYPT students'",
            catches="multiplying by ω_y; g/l for √(g/l)",
            checker=Numeric(
                T_s,
                0.005,
                "one number: T in seconds",
                mistakes=[
                    times_omega,
                    Mistake(135.1 / G, "ω_y = √(g/l), not g/l."),
                ],
            ),
            solution=T_s,
            mistakes=[times_omega],
        ),
        Exercise(
            id="8.5",
            chapter=8,
            level=FY,
            kind=NUM,
            title="The damping's half-life",
            where=NB[8],
            minutes=10,
            reread="section 2 of this notebook and chapter 8, 'The analysis'",
            catches="the 1/e time for the half-life; dimensionless time",
            checker=Numeric(
                half,
                0.005,
                "one number: a time in seconds",
                mistakes=[
                    e_folding_time,
                    Mistake(
                        math.log(2) / 3e-4, "this is in units of 1/ω_y; divide by ω_y for seconds."
                    ),
                ],
            ),
            solution=half,
            mistakes=[e_folding_time],
        ),
        Exercise(
            id="8.6",
            chapter=8,
            level=AU,
            kind=MC,
            title="A period that drifts",
            where=NB[8],
            minutes=15,
            reread="section 3 of this notebook and chapter 5's formula for Δσ",
            catches="noise, tilt or sampling blamed for an amplitude effect",
            checker=Choice(
                {
                    "A": "The damping: both amplitudes decay, so a² − b² (negative here) "
                    "shrinks towards zero, Δσ grows towards κ/2 and T = π/Δσ shortens.",
                    "B": "Tracking noise, which is larger in the later frames.",
                    "C": "The camera's tilt, which mixes x and y more as the swing decays.",
                    "D": "The frame rate, which cannot resolve the slower late swings.",
                },
                "A",
                {
                    "B": "the noise is the same in every frame; it blurs the lines, it does "
                    "not shift them one way.",
                    "C": "a tilt mixes the axes; it does not move the frequencies, and so not T.",
                    "D": "30 frames per second resolve a 2 s swing easily at any amplitude.",
                },
            ),
            solution="A",
            mistakes=["C"],
        ),
    ]
