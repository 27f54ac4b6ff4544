"""Chapter 7's exercises (beyond the paper): the in-page ones and notebook 7's.

:func:`derivations` holds the shown derivation steps of chapter 7 (registered after
every chapter's :func:`exercises`, in the order the course lists them).
"""

from __future__ import annotations

import math
from types import SimpleNamespace

from .common import AU, CH, CODE, FY, HS, MC, NB, NUM, PN, STORED, SYM, G, named, sym
from .exercise import Exercise
from .kinds import Choice, Custom, Function, Mistake, Numeric, Symbolic, as_numbers


def exercises() -> list[Exercise]:
    """Chapter 7's exercises, in its pages and in its exercise notebook."""
    T_short = STORED["T_s_short_rig"]
    T_rig = STORED["T_s_rig"]
    alpha = STORED["alpha_2000"]
    L, M, HM, DEF = 0.75, 0.25, 0.100, 0.012

    def kappa_rod(m, l, hanging_mass, deflection, g=9.81):
        return m * g / (hanging_mass * g / deflection * l)

    def rod_cases():
        return [
            ((M, L, HM, DEF, G), {}),
            ((0.5, 1.0, 0.2, 0.01), {}),
            ((0.3, 0.6, 0.05, 0.02, 9.8), {}),
        ]

    def kappa_meas(mod, a, b):
        return 2 * mod.delta_sigma - (a**2 - b**2) / 2

    def meas_cases():
        out = []
        for kk, a, b in ((0.03, 0.04, 0.08), (0.01, 0.05, 0.07), (0.02, 0.06, 0.03)):
            ds = (a * a - b * b + 2 * kk) / 4  # the paper's Delta sigma
            out.append(((SimpleNamespace(delta_sigma=ds, source="multiscale"), a, b), {}))
        return out

    def measure_test(rec):
        for attr in ("source", "rotation", "sigma_y", "zeta_x"):
            if not hasattr(rec, attr):
                return f"got a {type(rec).__name__}; expected the Modulation record of analyse."
        if rec.source != "experiment":
            return "use lab.analyse on the track."
        rot = rec.rotation
        if rot is None or abs(rot - math.radians(2.0)) > 0.01:
            if rot is not None and abs(rot - 2.0) < 1e-9:
                return "rotate is in radians: 2° is np.deg2rad(2), not 2."
            return "pass the camera tilt as rotate (in radians)."
        if getattr(rec, "t_release", None) is None:
            return "pass t_release, so that the signs of ζ refer to the release."
        return None

    def theory_test(th):
        keys = ("paper", "slowflow")
        if not isinstance(th, dict) or set(th) != set(keys):
            return "expected a dict with the keys 'paper' and 'slowflow'."
        vals = [float(as_numbers(th[k], (), f"th[{k!r}], a period in seconds")) for k in keys]
        refs = (STORED["T_s_paper_apparatus7"], STORED["T_s_slowflow_apparatus7"])
        if all(abs(v / r - 1) < 2e-3 for v, r in zip(vals, refs, strict=True)):
            return None
        if all(abs(v / r - 1) < 2e-3 for v, r in zip(vals, refs[::-1], strict=True)):
            return "the two periods are swapped: 'paper' is multiscale, 'slowflow' the slow flow."
        if all(abs(v / (r * math.sqrt(G)) - 1) < 2e-3 for v, r in zip(vals, refs, strict=True)):
            return "these look dimensionless (units of 1/ω_y): convert with params.seconds."
        for key, v, r in zip(keys, vals, refs, strict=True):
            if abs(v / r - 1) >= 2e-3:
                theory = "multiscale.predict" if key == "paper" else "slowflow.predict"
                return (
                    f"th[{key!r}] is off: the release point in units of l is "
                    f"factor * x0_m / params.l; then {theory}(params.kappa, x0, y0).period, "
                    "converted with params.seconds."
                )
        return None

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 7.1
    old_rig = Mistake(T_rig, "this is the period of the 80 cm pendulum.")
    old_time_unit = Mistake(
        T_rig / 2,
        "you halved the dimensionless T but kept the old time unit; 1/ω_y = √(l/g) shrinks too.",
    )
    # 7.2
    release_alpha_2alpha = Mistake(STORED["alpha_2000_y0_alpha"], "release at x0 = α, y0 = 2α.")
    # 7.3
    paraboloid_omega = Mistake(
        "1 - b**2/4", "this is the paraboloid's ω; add the sphere's +y⁴/8 potential."
    )
    omega_squared = Mistake("1 - b**2/8", "this is ω²; ω ≈ 1 − (that)/2.")
    # 7.5
    mass_for_weight = Mistake(
        lambda m, l, hm, d, g=9.81: m * g / (hm / d * l),
        "the force on the rod is the weight hanging_mass × g.",
    )
    # 7.9
    undivided_2kappa = Mistake(
        lambda mod, a, b: 4 * mod.delta_sigma - (a**2 - b**2),
        "Δσ = (a² − b² + 2κ)/4: the 2κ is divided by 4 too.",
    )
    return [
        Exercise(
            id="7.1",
            chapter=7,
            level=HS,
            kind=NUM,
            title="Minutes or seconds?",
            where=CH[7],
            label="ex-bey-units",
            minutes=10,
            reread="chapter 7, 'For IYPT students: from dimensionless numbers to seconds'",
            catches="the old rig's T; no conversion; forgetting that 1/ω_y shrinks",
            checker=Numeric(
                T_short,
                0.05,
                "one number: T in seconds for the 40 cm string",
                mistakes=[
                    old_rig,
                    Mistake(
                        STORED["T_short_rig"],
                        "this is T in units of 1/ω_y; convert with Params.seconds.",
                    ),
                    old_time_unit,
                ],
                mistake_rtol=0.06,
            ),
            solution=T_short,
            mistakes=[old_rig, old_time_unit],
        ),
        Exercise(
            id="7.2",
            chapter=7,
            level=FY,
            kind=NUM,
            title="A period from the slow flow",
            where=CH[7],
            label="ex-bey-sf",
            minutes=15,
            reread="chapter 7, 'The resonant slow flow'",
            catches="a release (α, α); the non-resonant theory at κ = 0.002",
            checker=Numeric(
                alpha,
                2e-3,
                "one number: the release amplitude α (units of l)",
                mistakes=[release_alpha_2alpha],
            ),
            solution=alpha,
            mistakes=[release_alpha_2alpha],
        ),
        Exercise(
            id="7.3",
            chapter=7,
            level=AU,
            kind=SYM,
            title="Why a paraboloid slows down more",
            where=CH[7],
            label="ex-bey-para",
            minutes=30,
            reread="chapter 7, 'A paraboloid, not a sphere'",
            catches="the paraboloid's 1 − b²/4; ω² for ω; the sign",
            checker=Symbolic(
                "1 - b**2/16",
                ("b",),
                "the sphere's planar angular frequency to order b², an expression in b",
                mistakes=[
                    paraboloid_omega,
                    omega_squared,
                    Mistake(
                        "1 + b**2/16", "check the sign: the sphere still slows down with amplitude."
                    ),
                    Mistake(
                        "1 - 3*b**2/16",
                        "the potential's projection is +3b³/8 on ω², which adds to −b²/2.",
                    ),
                ],
            ),
            solution=lambda: sym("1 - b**2/16"),
            mistakes=[paraboloid_omega, omega_squared],
        ),
        Exercise(
            id="7.5",
            chapter=7,
            level=HS,
            kind=CODE,
            title="κ from a hanging weight",
            where=NB[7],
            minutes=10,
            reread="section 1 of this notebook, 'The apparatus on the bench'",
            catches="a mass for a force; κ upside down; an argument ignored",
            checker=Function(
                kappa_rod,
                rod_cases,
                "a function kappa_from_rod(m, l, hanging_mass, deflection, g=9.81) returning κ",
                rtol=1e-12,
                mistakes=[
                    mass_for_weight,
                    Mistake(
                        lambda m, l, hm, d, g=9.81: 1 / kappa_rod(m, l, hm, d, g),
                        "κ = mg/(kl), not kl/(mg).",
                    ),
                ],
            ),
            solution=lambda: kappa_rod,
            mistakes=[mass_for_weight],
        ),
        Exercise(
            id="7.6",
            chapter=7,
            level=FY,
            kind=CODE,
            title="Analyse the track",
            where=NB[7],
            minutes=15,
            reread="section 2 of this notebook, 'The measurement'",
            catches="degrees for radians; a missing t_release",
            checker=Custom(measure_test, "the Modulation record returned by your measure(...)"),
            solution=None,
            mistakes=[
                (
                    SimpleNamespace(
                        source="experiment",
                        sigma_y=1.0,
                        zeta_x=-0.03,
                        rotation=2.0,
                        t_release=-1.5,
                    ),
                    "radians",
                ),
                (
                    SimpleNamespace(
                        source="experiment",
                        sigma_y=1.0,
                        zeta_x=0.03,
                        rotation=math.radians(2.0),
                        t_release=None,
                    ),
                    "t_release",
                ),
            ],
        ),
        Exercise(
            id="7.7",
            chapter=7,
            level=FY,
            kind=CODE,
            title="Theory in seconds",
            where=NB[7],
            minutes=15,
            reread="section 3 of this notebook, 'Theory in seconds'",
            catches="dimensionless periods; metres for units of l",
            checker=Custom(
                theory_test, "the dict returned by theory_period_s(apparatus, X0_M, Y0_M)"
            ),
            solution=None,
            mistakes=[
                ({"paper": 135.07, "slowflow": 133.11}, "dimensionless"),
                ({"paper": 31.0, "slowflow": 31.0}, "th['paper'] is off"),
                ({"paper": 42.4987, "slowflow": 43.1243}, "swapped"),
                ({"paper": 43.1243, "slowflow": 38.0}, "th['slowflow'] is off"),
            ],
        ),
        Exercise(
            id="7.9",
            chapter=7,
            level=AU,
            kind=CODE,
            title="κ from the motion",
            where=NB[7],
            minutes=15,
            reread="section 4 of this notebook, 'Turning it around'",
            catches="the sign of a² − b²; a factor 2",
            checker=Function(
                kappa_meas,
                meas_cases,
                "a function kappa_from_measurement(mod, a, b) returning κ",
                rtol=1e-9,
                mistakes=[
                    Mistake(
                        lambda mod, a, b: 2 * mod.delta_sigma + (a**2 - b**2) / 2,
                        "check the sign of the amplitude term: κ = 2Δσ − (a² − b²)/2.",
                    ),
                    undivided_2kappa,
                ],
            ),
            solution=lambda: kappa_meas,
            mistakes=[undivided_2kappa],
        ),
        Exercise(
            id="7.8",
            chapter=7,
            level=HS,
            kind=MC,
            title="Your uncertainty budget",
            where=NB[7],
            minutes=10,
            reread="section 3 of this notebook and chapter 7, 'For IYPT students'",
            catches="l in the measured T; forgetting that κ depends on l",
            checker=Choice(
                {
                    "A": "It moves the measured T and the predicted T in seconds by 0.5 % "
                    "each, through ω_y = √(g/l).",
                    "B": "It moves the predicted T in seconds by about 1.5 % (κ ∝ 1/l and "
                    "the unit √(l/g)), and the measured T not at all.",
                    "C": "It moves nothing: T is dimensionless.",
                    "D": "It moves the measured T by 1 %, because the camera's scale is set by l.",
                },
                "B",
                {
                    "A": "the measured T is read off a clock: no length enters it.",
                    "C": "T in seconds is T times √(l/g), and κ = mg/(kl) depends on l too.",
                    "D": "the scale changes the positions, not the times.",
                },
            ),
            solution="B",
            mistakes=["A"],
        ),
    ]


def derivations() -> list[Exercise]:
    """The shown derivations of chapter 7, checked in the page before the notebook.

    Each asks for one step of a derivation the chapter shows. The references are closed
    forms typed from the by-hand derivation; ``tests/test_exercises.py`` checks each against
    the package's step functions (:mod:`pendulum.theory.slowflow.derivation`)
    and against a second route.
    """

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 7.4
    half_cubic = Mistake(
        "delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))",
        "this is half the expected cubic: dp/dt = −∂H/∂ψ = −½p(N − p) sin ψ; "
        "square it with sin²ψ = u(2 − u), u = 1 − cos ψ.",
    )
    dropped_u_squared = Mistake(
        "2*delta*(p - p_0)*p*(N - p)",
        "this takes sin²ψ ≈ 2u with u = 1 − cos ψ; exactly, sin²ψ = u(2 − u): keep the −u².",
    )
    return [
        Exercise(
            id="7.4",
            chapter=7,
            level=AU,
            kind=SYM,
            title="The slow flow on the release level",
            where=CH[7],
            label="ex-bey-level",
            minutes=20,
            reread="chapter 7, 'Deriving the slow flow: averaging, step by step'",
            catches="half of ṗ²; the sign of the u² term; sin²ψ ≈ 2u",
            checker=Symbolic(
                "2*delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))",
                ("p", "p_0", "N", "delta"),
                "(dp/dt)² on the level H = 2δp₀, an expression in p, p_0, N, δ",
                mistakes=[
                    half_cubic,
                    Mistake(
                        "2*delta*(p - p_0)*(p*(N - p) + 2*delta*(p - p_0))",
                        "sin²ψ = 1 − cos²ψ = u(2 − u) with u = 1 − cos ψ: the u² term enters "
                        "with a minus sign.",
                    ),
                    dropped_u_squared,
                ],
            ),
            solution=lambda: named("2*delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))", PN),
            mistakes=[half_cubic, dropped_u_squared],
        ),
    ]
