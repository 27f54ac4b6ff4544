"""Chapter 5's exercises (multiple scales): the in-page ones and notebook 5's.

:func:`derivations` holds the shown derivation steps of chapter 5 (registered after
every chapter's :func:`exercises`, in the order the course lists them).
"""

from __future__ import annotations

import math

import numpy as np

from .common import ABK, AU, CH, CODE, FY, HS, MC, NB, NUM, STORED, SYM, named, sym
from .exercise import Exercise
from .kinds import (
    Choice,
    Custom,
    Function,
    Mistake,
    Numeric,
    Property,
    Symbolic,
    as_numbers,
    describe,
)


def exercises() -> list[Exercise]:
    """Chapter 5's exercises, in its pages and in its exercise notebook."""
    T = STORED["T_paper_0.01_0.04_0.08"]
    root = STORED["root_0.01_0.04_0.08"]
    others = STORED["other_roots_0.01_0.04_0.08"]
    T_num = STORED["T_0.01_0.03_0.06"]
    T_table = {
        "numerics": STORED["table_numerics_0.03_0.06"],
        "paper": STORED["table_paper_0.03_0.06"],
        "slowflow": STORED["table_slowflow_0.03_0.06"],
    }

    def secular(expr):
        import sympy as sp

        t = sp.Symbol("t")
        res = sp.simplify(sp.diff(expr, t, 2) + expr - sp.cos(t))
        if res == 0:
            return None
        if sp.simplify(res + sp.cos(t)) == 0:
            return (
                "this solves u'' + u = 0: it is a solution of the homogeneous equation, "
                "not a particular solution of u'' + u = cos t."
            )
        if not expr.has(t) or not any(
            isinstance(f, sp.Mul) and t in f.args for f in sp.Add.make_args(sp.expand(expr))
        ):
            return (
                "u'' + u − cos t is not zero. At resonance the particular solution "
                "grows: try t times a sine or a cosine."
            )
        return "u'' + u − cos t is not zero: check the coefficient and sine against cosine."

    def paper_period(kappa, a, b):
        return 4 * np.pi / np.abs(np.asarray(a) ** 2 - np.asarray(b) ** 2 + 2 * np.asarray(kappa))

    def pp_cases():
        return [
            ((0.01, 0.03, 0.06), {}),
            ((0.0, 0.03, 0.06), {}),
            ((np.array([0.01, 0.02, 0.0005]), 0.03, 0.06), {}),
        ]

    def failure(table, tolerance=0.1):
        err = np.abs(table["paper"] / table["numerics"] - 1)
        bad = np.isnan(err) | (err > tolerance)
        return float(np.max(table["kappa"][bad])) if bad.any() else None

    def fail_cases():
        k = np.array([0.1, 0.2, 0.3, 0.4])
        one = np.ones(4)
        return [
            (({"kappa": k, "numerics": one, "paper": np.array([np.nan, 1.5, 1.05, 0.95])},), {}),
            (
                ({"kappa": k, "numerics": one, "paper": np.array([np.nan, 1.5, 1.05, 0.95])},),
                {"tolerance": 0.01},
            ),
            (({"kappa": k, "numerics": one, "paper": np.array([np.nan, 1.0, 1.0, 1.0])},), {}),
            (({"kappa": k, "numerics": one, "paper": one},), {}),
            (({"kappa": k[::-1], "numerics": one, "paper": np.array([1, 1.2, 1, 1.0])},), {}),
        ]

    def same(got, want):
        if want is None:
            return got is None
        return isinstance(got, (int, float, np.floating)) and math.isclose(got, want)

    def fail_smallest(table, tolerance=0.1):
        err = np.abs(table["paper"] / table["numerics"] - 1)
        bad = np.isnan(err) | (err > tolerance)
        return float(np.min(table["kappa"][bad])) if bad.any() else None

    def fail_no_nan(table, tolerance=0.1):
        err = np.abs(table["paper"] / table["numerics"] - 1)
        bad = err > tolerance
        return float(np.max(table["kappa"][bad])) if bad.any() else None

    def table_test(table):
        keys = ("kappa", "numerics", "paper", "slowflow")
        if not isinstance(table, dict):
            return (
                f"got {describe(table)}; expected a dict with the keys "
                "'kappa', 'numerics', 'paper', 'slowflow'."
            )
        if set(table) != set(keys):
            return (
                f"the keys are {sorted(table)}; expected 'kappa', 'numerics', 'paper', 'slowflow'."
            )
        lists = [k for k in keys if not isinstance(table[k], np.ndarray)]
        if lists:
            return (
                f"table[{lists[0]!r}] is {describe(table[lists[0]])}; the next cells divide "
                "the columns, so every value must be a NumPy array (np.asarray)."
            )
        kap = as_numbers(table["kappa"], (2,), "two values of kappa, 0.01 and 0.05")
        if not np.allclose(kap, [0.01, 0.05]):
            return "call period_table([0.01, 0.05], X0, Y0) for this check."
        cols = {k: as_numbers(table[k], (2,), f"table[{k!r}]: one T per kappa") for k in keys[1:]}
        for i, k in enumerate((0.01, 0.05)):
            num, paper, slow = (cols[c][i] for c in keys[1:])
            ref = [T_table[c][i] for c in keys[1:]]
            if abs(num / ref[0] - 1) > 2e-3:
                if abs(num / (2 * ref[0]) - 1) < 0.01:
                    return "the measured T is twice too long: T = π/|Δσ|, not 2π/|Δσ|."
                return (
                    f"the measured T at kappa = {k} is off: simulate six modulation periods "
                    "and use pendulum.modulation(run).period."
                )
            release = 4 * math.pi / abs(0.03**2 - 0.06**2 + 2 * k)
            if abs(paper / ref[1] - 1) > 1e-4 and abs(paper / release - 1) < 2e-4:
                return (
                    f"the paper's T at kappa = {k} is Eq. (40) evaluated at a = x0, b = y0; "
                    "but a and b are line amplitudes, a root of Eq. (41): use "
                    "multiscale.predict(kappa, x0, y0).period."
                )
            if abs(paper / ref[1] - 1) > 1e-4:
                return (
                    f"the paper's T at kappa = {k} is off: use "
                    "multiscale.predict(kappa, x0, y0).period."
                )
            if abs(slow / ref[2] - 1) > 1e-4:
                return (
                    f"the slow flow's T at kappa = {k} is off: use slowflow.period(kappa, x0, y0)."
                )
        return None

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 5.1
    twice_T = Mistake(
        2 * T, "this is 2π/Δσ; the pattern repeats after half a beat: σ_x′ − σ_x = 2Δσ."
    )
    half_T = Mistake(T / 2, "this is π/(σ_x′ − σ_x): the beat of two lines lasts 2π/(σ_x′ − σ_x).")
    # 5.3
    different_motion = Mistake(
        others[0],
        "this root carries almost all the amplitude in y: it describes a different motion.",
    )
    release_amplitudes = Mistake(
        (0.04, 0.08),
        "these are the release amplitudes x0, y0; a and "
        "b are the line amplitudes, a root of the "
        "release equations.",
    )
    # 5.6
    both_crossings = Mistake(T_num / 2, "half of T: count only upward crossings.")
    # 5.7
    numerator_2pi = Mistake(
        lambda k, a, b: paper_period(k, a, b) / 2, "the paper's numerator is 4π, not 2π."
    )
    # 5.9
    smallest_kappa = Mistake(fail_smallest, "return the largest failing κ, not the smallest.")
    nan_passes = Mistake(
        fail_no_nan, "a missing prediction (NaN) counts as a failure: np.nan > tolerance is False."
    )
    return [
        Exercise(
            id="5.1",
            chapter=5,
            level=HS,
            kind=NUM,
            title="Beats from two lines",
            where=CH[5],
            label="ex-ms-beat",
            minutes=10,
            reread="chapter 5, 'The particular solution and the near-resonant term'",
            catches="π for 2π; Δσ for σ_x′ − σ_x = 2Δσ",
            checker=Numeric(
                T,
                1e-3,
                "one number: the beat's duration in units of 1/ω_y",
                mistakes=[
                    half_T,
                    twice_T,
                ],
            ),
            solution=T,
            mistakes=[twice_T, half_T],
        ),
        Exercise(
            id="5.2",
            chapter=5,
            level=FY,
            kind=SYM,
            title="A secular term by hand",
            where=CH[5],
            label="ex-ms-secular",
            minutes=15,
            reread="chapter 5, 'Third order: the solvability condition'",
            catches="a homogeneous solution; a bounded guess at resonance; a wrong coefficient",
            checker=Property(
                secular, ("t",), "a particular solution u(t) of u'' + u = cos t, an expression in t"
            ),
            solution=lambda: sym("t*sin(t)/2"),
            mistakes=[(lambda: sym("sin(t)"), "homogeneous"), (lambda: sym("1/2"), "grows")],
        ),
        Exercise(
            id="5.3",
            chapter=5,
            level=AU,
            kind=NUM,
            title="Which root?",
            where=CH[5],
            label="ex-ms-roots",
            minutes=20,
            reread="chapter 5, 'From the release point to a and b'",
            catches="a non-physical root; the release point taken for (a, b)",
            checker=Numeric(
                root,
                1e-3,
                "a pair (a, b): the line amplitudes of the physical root",
                mistakes=[
                    different_motion,
                    Mistake(others[1], different_motion.message),
                    release_amplitudes,
                ],
            ),
            solution=root,
            mistakes=[different_motion, release_amplitudes],
        ),
        Exercise(
            id="5.6",
            chapter=5,
            level=FY,
            kind=CODE,
            title="T from the envelope",
            where=NB[5],
            minutes=25,
            reread="section 1 of this notebook, 'Measuring T in two ways'",
            catches="counting up- and down-crossings; 2T; no smoothing",
            checker=Numeric(
                T_num,
                0.005,
                "one number: period_from_envelope(traj), T in units of 1/ω_y",
                mistakes=[
                    Mistake(
                        2 * T_num,
                        "twice T: y² + ẏ² has a maximum every T; count the "
                        "upward crossings only once.",
                    ),
                    both_crossings,
                ],
                mistake_rtol=0.02,
            ),
            solution=T_num,
            mistakes=[both_crossings],
        ),
        Exercise(
            id="5.7",
            chapter=5,
            level=FY,
            kind=CODE,
            title="The paper's formula",
            where=NB[5],
            minutes=10,
            reread="section 2 of this notebook, 'The paper's formula'",
            catches="2π for 4π; a missing absolute value; scalars only",
            checker=Function(
                paper_period,
                pp_cases,
                "a function paper_period(kappa, a, b) = 4π/|a² − b² + 2κ| that accepts arrays",
                rtol=1e-12,
                mistakes=[
                    numerator_2pi,
                    Mistake(
                        lambda k, a, b: (
                            4
                            * np.pi
                            / (np.asarray(a) ** 2 - np.asarray(b) ** 2 + 2 * np.asarray(k))
                        ),
                        "the sign of a² − b² + 2κ only says which line is the faster one; "
                        "the modulation period is π/|Δσ|: take the absolute value.",
                    ),
                ],
            ),
            solution=lambda: paper_period,
            mistakes=[numerator_2pi],
        ),
        Exercise(
            id="5.8",
            chapter=5,
            level=AU,
            kind=CODE,
            title="A sweep over κ",
            where=NB[5],
            minutes=30,
            reread="section 3 of this notebook, 'Where the paper fails'",
            catches="the release point for (a, b); 2π/Δσ; too short a record",
            checker=Custom(table_test, "the dict returned by period_table([0.01, 0.05], X0, Y0)"),
            solution=None,
            mistakes=[
                (
                    {
                        "kappa": np.array([0.01, 0.05]),
                        "numerics": np.array([T_num, 127.5]),
                        "paper": np.array([726.4, 4 * math.pi / (0.03**2 - 0.06**2 + 0.1)]),
                        "slowflow": np.array([703.8, 127.4]),
                    },
                    "line amplitudes",
                ),
                (
                    {
                        "kappa": np.array([0.01, 0.05]),
                        "numerics": np.array([2 * T_num, 255.0]),
                        "paper": np.array([709.9, 129.1]),
                        "slowflow": np.array([703.8, 127.4]),
                    },
                    "twice too long",
                ),
                (
                    {
                        "kappa": np.array([0.01, 0.05]),
                        "numerics": np.array([T_num, 1.0]),
                        "paper": np.array([709.888, 1.0]),
                        "slowflow": np.array([703.773, 1.0]),
                    },
                    "at kappa = 0.05 is off",
                ),
                (
                    {
                        "kappa": [0.01, 0.05],
                        "numerics": [T_num, 127.471],
                        "paper": [709.888, 129.066],
                        "slowflow": [703.773, 127.384],
                    },
                    "NumPy array",
                ),
            ],
        ),
        Exercise(
            id="5.9",
            chapter=5,
            level=AU,
            kind=CODE,
            title="Where the formula fails",
            where=NB[5],
            minutes=15,
            reread="section 3 of this notebook, 'Where the paper fails'",
            catches="the smallest κ; NaN rows dropped; a fixed tolerance",
            checker=Function(
                failure,
                fail_cases,
                "a function failure_kappa(table, tolerance=0.1) returning a kappa or None",
                compare=same,
                mistakes=[
                    smallest_kappa,
                    nan_passes,
                ],
            ),
            solution=lambda: failure,
            mistakes=[smallest_kappa, nan_passes],
        ),
        Exercise(
            id="5.10",
            chapter=5,
            level=AU,
            kind=MC,
            title="What the expansion assumes",
            where=NB[5],
            minutes=15,
            reread="chapter 7, 'Where the non-resonant theory fails: small κ'",
            catches="the regime of validity upside down; blaming the numerics",
            checker=Choice(
                {
                    "A": "κ ≫ a², b²: the detuning κ/2 is large against the nonlinear "
                    "frequency shifts, so x and y are treated as non-resonant.",
                    "B": "κ ≪ a², b²: the rod is so stiff that the swings hardly couple.",
                    "C": "κ ≈ a² − b²: the expansion is made around the resonance.",
                    "D": "Nothing about κ: it fails at small κ because the numerics become "
                    "inaccurate there.",
                },
                "A",
                {
                    "B": "then the denominators 2b² − a² − 4κ are not small compared with "
                    "κ, and the paper works; it is the opposite regime that fails.",
                    "C": "an expansion around the resonance is the slow flow, not the paper's "
                    "non-resonant solution.",
                    "D": "the numerics conserve energy to 1e-15 at every κ; it is the theory "
                    "that fails.",
                },
            ),
            solution="A",
            mistakes=["B"],
        ),
    ]


_ORDERING_SECTION = (
    "chapter 5, 'The ordering assumption, and where the side line's formula has a pole'"
)


def derivations() -> list[Exercise]:
    """The shown derivations of chapter 5, checked in the page before the notebook.

    Each asks for one step of a derivation the chapter shows. The references are closed
    forms typed from the by-hand derivation; ``tests/test_exercises.py`` checks each against
    the package's step functions (:mod:`pendulum.theory.multiscale.steps`)
    and against a second route.
    """
    a_pole = math.sqrt(4 * 0.01 / 7)  # 2 b^2 - a^2 - 4 kappa = 0 on b = 2a, kappa = 0.01

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 5.4
    twice_D = Mistake(
        "2*b**2 - a**2 - 4*kappa",
        "this is twice D: ν² ≈ 1 + κ + a²/2 − b², so check the factor 1/2.",
    )
    minus_D = Mistake(
        "(a**2 - 2*b**2 + 4*kappa)/2",
        "this is −D: the denominator is 1 − κ − ν², not ν² − (1 − κ).",
    )
    # 5.5
    a_squared = Mistake(4 * 0.01 / 7, "this is a²: take the square root.")
    b_for_a = Mistake(2 * a_pole, "this is b = 2a at the pole; give a.")
    return [
        Exercise(
            id="5.4",
            chapter=5,
            level=FY,
            kind=SYM,
            title="The side line's small denominator",
            where=CH[5],
            label="ex-ms-denominator",
            minutes=15,
            reread=_ORDERING_SECTION,
            catches="the factor 1/2; the sign of 1 − κ − ν²; the stiffness 1 for 1 − κ",
            checker=Symbolic(
                "(2*b**2 - a**2 - 4*kappa)/2",
                ("a", "b", "kappa"),
                "the denominator D = 1 − κ − ν² at ν = 2σ_y − σ_x, to first order in "
                "κ, a², b²: an expression in a, b, κ",
                mistakes=[
                    twice_D,
                    minus_D,
                    Mistake(
                        "(2*b**2 - a**2 - 2*kappa)/2",
                        "the stiffness of x is 1 − κ, not 1: keep its −κ as well as the κ of ν².",
                    ),
                ],
            ),
            solution=lambda: named("(2*b**2 - a**2 - 4*kappa)/2", ABK),
            mistakes=[twice_D, minus_D],
        ),
        Exercise(
            id="5.5",
            chapter=5,
            level=HS,
            kind=NUM,
            title="Where the depth formula has its pole",
            where=CH[5],
            label="ex-ms-pole",
            minutes=5,
            reread=_ORDERING_SECTION,
            catches="a² for a; b for a; 2b² read as b²; the factor of κ",
            checker=Numeric(
                a_pole,
                0.002,
                "one number: the amplitude a (dimensionless) where D = 0 on b = 2a",
                mistakes=[
                    a_squared,
                    b_for_a,
                    Mistake(math.sqrt(4 * 0.01 / 3), "with b = 2a, 2b² = 8a², not 4a²."),
                    Mistake(
                        math.sqrt(2 * 0.01 / 7), "D = 0 means 7a² = 4κ: check the factor of κ."
                    ),
                ],
                mistake_rtol=0.002,
            ),
            solution=a_pole,
            mistakes=[a_squared, b_for_a],
        ),
    ]
