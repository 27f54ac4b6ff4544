"""Chapter 3's exercises (the reduction): the in-page ones and notebook 3's.

:func:`derivations` holds the shown derivation steps of chapter 3 (registered after
every chapter's :func:`exercises`, in the order the course lists them).
"""

from __future__ import annotations

import math

from .common import AU, CH, CODE, FY, HS, MC, NB, NUM, STORED, SYM, G, named
from .exercise import Exercise
from .kinds import Choice, Mistake, Numeric, Symbolic


def exercises() -> list[Exercise]:
    """Chapter 3's exercises, in its pages and in its exercise notebook."""
    kappa, x_amp = 0.01, 0.10  # m
    X_mm = kappa * x_amp / (1 - kappa) * 1000

    def modes(k, g):
        # gamma L^2 + (1/kappa + 1 + gamma) L + 1/kappa = 0 by the quadratic formula
        B = 1 / k + 1 + g
        disc = math.sqrt(B * B - 4 * g / k)
        L1, L2 = (-B - disc) / (2 * g), (-B + disc) / (2 * g)
        return sorted((math.sqrt(-L1), math.sqrt(-L2)))

    w = modes(0.01, 0.1)
    first = sorted((math.sqrt((1 + 0.01) / (0.01 * 0.1)), math.sqrt(1 - 0.01)))
    T_x = 2 * math.pi / (math.sqrt(1 - 0.04) * math.sqrt(G / 1.0))
    err = STORED["rod_error_0.02"]

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 3.1
    in_metres = Mistake(X_mm / 1000, "this looks like metres; give millimetres.")
    # 3.2
    omega_squared = Mistake(
        [x * x for x in w], "these look like ω²: the roots are λ² = −ω², so ω = √(−λ²)."
    )
    first_order = Mistake(
        first,
        "these are the first-order formulas; give the exact roots of the characteristic equation.",
    )
    # 3.5
    y_period = Mistake(
        2 * math.pi / math.sqrt(G),
        "this is the period along the rod (y); across it, ω_x = √(1 − κ) ω_y.",
    )
    # 3.6
    estimate = Mistake(
        0.9 * 0.02, "this is the estimate (1 − γ)κ; measure it with two simulations."
    )
    return [
        Exercise(
            id="3.1",
            chapter=3,
            level=HS,
            kind=NUM,
            title="How far does the rod's end move?",
            where=CH[3],
            label="ex-red-X",
            minutes=5,
            reread="chapter 3, 'Normal modes of bob and rod'",
            catches="the bob's amplitude for the rod's; metres or centimetres for mm",
            checker=Numeric(
                X_mm,
                0.03,
                "one number: the rod's displacement in millimetres",
                mistakes=[
                    Mistake(
                        x_amp * 1000,
                        "this is the bob's own amplitude; the rod's end "
                        "moves κ/(1 − κ) times as far.",
                    ),
                    in_metres,
                    Mistake(X_mm / 10, "this looks like centimetres; give millimetres."),
                ],
            ),
            solution=X_mm,
            mistakes=[in_metres],
        ),
        Exercise(
            id="3.2",
            chapter=3,
            level=FY,
            kind=NUM,
            title="Two coupled oscillators",
            where=CH[3],
            label="ex-red-modes",
            minutes=15,
            reread="chapter 3, 'Normal modes of bob and rod'",
            catches="ω² for ω; the first-order formulas instead of the exact roots",
            checker=Numeric(
                w,
                1e-6,
                "the two angular frequencies ω (in units of ω_y), any order",
                sort=True,
                mistakes=[
                    omega_squared,
                    first_order,
                ],
                mistake_rtol=1e-6,
            ),
            solution=w,
            mistakes=[omega_squared, first_order],
        ),
        Exercise(
            id="3.3",
            chapter=3,
            level=AU,
            kind=MC,
            title="A softer rod",
            where=CH[3],
            label="ex-red-kappa",
            minutes=15,
            reread="chapter 3, 'Does the reduction work? A numerical check'",
            catches="κ² (forgetting to divide by Δσ); no dependence; the fast mode's scaling",
            checker=Choice(
                {
                    "A": "In proportion to κ: about (1 − γ)κ, four times larger at κ = 0.04 "
                    "than at κ = 0.01.",
                    "B": "In proportion to κ²: sixteen times larger at κ = 0.04.",
                    "C": "Not at all: the error of the reduction does not depend on κ.",
                    "D": "As κ^(−1/2): a softer rod makes the reduction more accurate.",
                },
                "A",
                {
                    "B": "the neglected term is of order κ², but it is compared with "
                    "Δσ ≈ κ/2: the relative error of T is κ²/κ ∝ κ.",
                    "C": "the reduction drops terms of order κ²: at κ → 0 it is exact, so "
                    "the error must grow with κ.",
                    "D": "κ^(−1/2) is how the fast mode's frequency scales, not the error.",
                },
            ),
            solution="A",
            mistakes=["B"],
        ),
        Exercise(
            id="3.5",
            chapter=3,
            level=HS,
            kind=NUM,
            title="The slower swing in seconds",
            where=NB[3],
            minutes=5,
            reread="chapter 3, 'The two-dimensional model'",
            catches="the y period; 1 − κ for √(1 − κ); hertz for seconds",
            checker=Numeric(
                T_x,
                0.002,
                "one number: the period of the x swing in seconds",
                mistakes=[
                    y_period,
                    Mistake(
                        2 * math.pi / ((1 - 0.04) * math.sqrt(G)),
                        "ω_x² = (1 − κ) g/l: take the square root of 1 − κ.",
                    ),
                    Mistake(1 / T_x, "this is the frequency in hertz; give the period."),
                ],
                mistake_rtol=0.001,
            ),
            solution=T_x,
            mistakes=[y_period],
        ),
        Exercise(
            id="3.6",
            chapter=3,
            level=FY,
            kind=CODE,
            title="Measure the reduction's error",
            where=NB[3],
            minutes=25,
            reread="chapter 3, 'Does the reduction work? A numerical check'",
            catches="the estimate instead of a measurement; per cent for a fraction",
            checker=Numeric(
                err,
                0.05,
                "one number: |T_reduced/T_rod − 1|, a fraction (not per cent)",
                mistakes=[estimate],
                mistake_rtol=0.02,
            ),
            solution=err,
            mistakes=[(100 * err, "per cent"), (0.018, estimate.message)],
        ),
        Exercise(
            id="3.7",
            chapter=3,
            level=AU,
            kind=MC,
            title="Why the fast mode can be dropped",
            where=NB[3],
            minutes=10,
            reread="chapter 3, 'Why the fast mode is dropped'",
            catches="a massless rod; friction; a wrong direction of the mode",
            checker=Choice(
                {
                    "A": "Its frequency, about 1/√(κγ), is far above the swing's: the rod "
                    "follows the bob adiabatically, and a release from rest hardly "
                    "excites it.",
                    "B": "Because the rod is massless, the fast mode does not exist.",
                    "C": "Because friction damps it within a few swings.",
                    "D": "Because it oscillates along z, which the 2-D model does not have.",
                },
                "A",
                {
                    "B": "the rod has an effective mass M* (γ = M*/m): the mode exists, "
                    "with a large but finite frequency.",
                    "C": "the model has no friction, and the reduction is made without it.",
                    "D": "the fast mode is the rod's end moving across (X), in the "
                    "horizontal plane.",
                },
            ),
            solution="A",
            mistakes=["C"],
        ),
    ]


def derivations() -> list[Exercise]:
    """The shown derivations of chapter 3, checked in the page before the notebook.

    Each asks for one step of a derivation the chapter shows. The references are closed
    forms typed from the by-hand derivation; ``tests/test_exercises.py`` checks each against
    the package's step functions (:mod:`pendulum.theory.normal_modes`) and against a second route.
    """

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 3.4
    naive_root = Mistake(
        "-1 + (1 + gamma)*kappa",
        "this is the naive root −C/B alone: add the next term −AC²/B³, "
        "which is also of first order in κ.",
    )
    positive_root = Mistake(
        "1 - kappa", "this is ω_x², with the wrong sign: Λ = λ²/ω_y² = −ω², negative."
    )
    return [
        Exercise(
            id="3.4",
            chapter=3,
            level=FY,
            kind=SYM,
            title="The rod's mass cancels",
            where=CH[3],
            label="ex-red-cancel",
            minutes=15,
            reread="chapter 3, 'Why the rod's mass drops out of the slow root'",
            catches="the naive root −C/B with its γ; ω² for Λ = −ω²; the correction's sign",
            checker=Symbolic(
                "-(1 - kappa)",
                ("kappa", "gamma"),
                "the slow root Λ = λ²/ω_y² to first order in κ, an expression in κ (and γ)",
                mistakes=[
                    naive_root,
                    positive_root,
                    Mistake(
                        "-1 + (1 + 2*gamma)*kappa",
                        "the next term −AC²/B³ enters with a minus sign: it subtracts γκ.",
                    ),
                ],
            ),
            solution=lambda: named("kappa - 1", ("kappa", "gamma")),
            mistakes=[naive_root, positive_root],
        ),
    ]
