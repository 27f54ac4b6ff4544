"""The course's exercises and their reference answers.

Closed forms are computed here (with ``math``/NumPy, never with the package function the
exercise is about). Numbers that need a simulation are stored in :data:`STORED`;
``tests/test_exercises.py`` recomputes every one of them by a second route.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from . import Exercise
from .kinds import Choice, Custom, Function, Numeric, Property, Symbolic, describe

G = 9.81
HS, FY, AU = "high school", "first-year", "advanced undergraduate"
NUM, SYM, MC, CODE = "numeric", "symbolic", "multiple choice", "code"

CH = {
    1: "book/01_phenomenon",
    2: "book/02_lagrangian",
    3: "book/03_reduction",
    4: "book/04_numerics",
    5: "book/05_multiscale",
    6: "book/06_parameter_studies",
    7: "book/07_beyond",
    8: "book/08_your_pendulum",
}
NB = {
    1: "book/exercises/01_lissajous_and_energy",
    2: "book/exercises/02_equations_of_motion",
    3: "book/exercises/03_rod_and_modes",
    4: "book/exercises/04_your_integrator",
    5: "book/exercises/05_modulation_period",
    6: "book/exercises/06_sweeps",
    7: "book/exercises/07_your_apparatus",
    8: "book/exercises/08_your_record",
}

# Numbers that need a simulation or a root search; tests/test_exercises.py recomputes each.
STORED = {
    # T of (0.02, 0.05, 0.1), reduced model (NAFF on a long run)
    "T_0.02_0.05_0.1": 360.858,
    # T of (0.01, 0.03, 0.06), reduced model
    "T_0.01_0.03_0.06": 704.52,
    # the paper's T at (0.01, 0.04, 0.08), at its physical root (a, b)
    "T_paper_0.01_0.04_0.08": 752.529,
    # the physical root (a, b) of the paper's release equations at (0.01, 0.04, 0.08)
    "root_0.01_0.04_0.08": (0.0488805, 0.0754351),
    "other_roots_0.01_0.04_0.08": ((0.0203598, 0.2037272), (0.0202699, -0.2027644)),
    # Delta sigma of (0.05125, 0.03, 0.06) (chapter 6's sweep point nearest 0.05), reduced
    "ds_0.05125_0.03_0.06": 0.025286,
    # T in seconds of chapter 7's rig with l = 0.40 m (exact model, same release angles)
    "T_s_short_rig": 73.02,
    "T_s_rig": 189.82,
    "T_short_rig": 361.63,
    # alpha with slow-flow T = 2000 at kappa = 0.002, release (alpha, 2 alpha)
    "alpha_2000": 0.0446429,
    "alpha_2000_y0_alpha": 0.0532354,
    # |T_reduced / T_rod - 1| at (0.02, 0.04, 0.08), gamma = 0.1
    "rod_error_0.02": 0.020324,
    # Delta sigma at kappa = 0.01, release (alpha, 2 alpha), alpha = 0.01 ... 0.06
    "ds_alpha_sweep": (0.0049382, 0.0047301, 0.0044592, 0.0043149, 0.0045037, 0.0049830),
    # the camera tilt (degrees) written into pendulum/data/synthetic_tracker.txt's truth line
    "synthetic_tilt_deg": 2.0,
    # period_table([0.01, 0.05], 0.03, 0.06) of exercise 5.8: the measured T (NAFF on six
    # slow-flow periods), the paper's T (Eq. (40) at the root of Eq. (41)), the slow flow's T
    "table_numerics_0.03_0.06": (704.528, 127.471),
    "table_paper_0.03_0.06": (709.888, 129.066),
    "table_slowflow_0.03_0.06": (703.773, 127.384),
    # exercise 7.7: T in seconds for notebook 7's apparatus (l = 1 m, kappa = 0.05), release
    # (0.05, 0.10): the paper's and the slow flow's
    "T_s_paper_apparatus7": 43.1243,
    "T_s_slowflow_apparatus7": 42.4987,
}


def _ex(*args, **kwargs):
    return Exercise(*args, **kwargs)


# =================================================================== chapter 1
def _ch1():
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

    return [
        _ex(
            "1.1",
            1,
            HS,
            NUM,
            "Two frequencies make a beat",
            "chapter 1, 'Amplitude modulation and precession'",
            Numeric(
                beat,
                0.01,
                "one number: a time in units of 1/ω (here ω₁ = 1)",
                mistakes=[
                    (
                        beat / 2,
                        "this is π/Δω, the time from a silence to the loudest moment: half a beat.",
                    ),
                    (
                        2 * beat,
                        "this is the period of cos(Δω t/2) itself; the beat is "
                        "its absolute value, silent at every zero, so it is "
                        "twice as short.",
                    ),
                    (
                        2 * math.pi / 2.01,
                        "this is the period of the fast oscillation, not of the envelope.",
                    ),
                    (
                        2 * math.pi / 1.005,
                        "this is the period of the fast oscillation, not of the envelope.",
                    ),
                ],
            ),  # fmt: skip
            CH[1],
            label="ex-phen-beat",
            minutes=5,
            solution=beat,
            catches="half a beat (π/Δω); the cosine's period (4π/Δω); the carrier's period",
            mistakes=((beat / 2, "half a beat"), (2 * beat, "absolute value")),
        ),  # fmt: skip
        _ex(
            "1.2",
            1,
            FY,
            NUM,
            "Reading the modulation period off a plot",
            "chapter 1, 'Amplitude modulation and precession'",
            Numeric(
                T,
                0.05,
                "one number: T in units of 1/ω_y, read off the plot to a few per cent",
                mistakes=[
                    (
                        2 * T,
                        "this is 2π/Δσ; the pattern repeats after half a "
                        "beat: the x envelope has a minimum every T.",
                    ),
                    (
                        T / 2,
                        "this is half of T: from a minimum of the x envelope "
                        "to the next minimum of the y envelope?",
                    ),
                ],
                mistake_rtol=0.08,
            ),  # fmt: skip
            CH[1],
            label="ex-phen-read",
            minutes=15,
            solution=T,
            catches="2π/Δσ (twice T); T/2 (x minimum to y minimum); a reading off by >5 %",
            mistakes=((2 * T, "2π/Δσ"), (T / 2, "half of T")),
        ),  # fmt: skip
        _ex(
            "1.3",
            1,
            AU,
            MC,
            "The rod's share",
            "chapter 1, 'The apparatus', and chapter 5's formula for Δσ",
            Choice(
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
            ),  # fmt: skip
            CH[1],
            label="ex-phen-soft",
            minutes=10,
            solution="A",
            catches="energy or damping as the cause; the wrong swing slowing",
            mistakes=(("B", "common to both"), ("D", "along the rod")),
        ),  # fmt: skip
        _ex(
            "1.4",
            1,
            FY,
            CODE,
            "The linear solution",
            "section 1 of this notebook, 'The linear model', and chapter 1",
            Function(
                linear,
                lin_cases,
                "a function linear_solution(t, kappa, x0, y0) returning the arrays x(t), y(t)",
                rtol=1e-9,
                atol=1e-12,
                mistakes=[
                    (
                        lambda t, k, x0, y0: linear(t, 1 - (1 - k) ** 2, x0, y0),
                        "x oscillates at ω_x = 1 − κ; but 1 − κ is ω_x², so ω_x = √(1 − κ).",
                    ),
                    (
                        lambda t, k, x0, y0: np.array(
                            [x0 * np.cos((1 - k / 2) * t), y0 * np.cos(t)]
                        ),
                        "ω_x = 1 − κ/2 is the first-order approximation; the linear "
                        "model has exactly ω_x = √(1 − κ).",
                    ),
                    (
                        lambda t, k, x0, y0: np.array(
                            [x0 * np.sin(math.sqrt(1 - k) * t), y0 * np.sin(t)]
                        ),
                        "released from rest, each coordinate is a cosine, not a sine.",
                    ),
                ],
            ),  # fmt: skip
            NB[1],
            minutes=10,
            solution=lambda: linear,
            catches="ω_x = 1 − κ for √(1 − κ); the first-order 1 − κ/2; sine for cosine",
            mistakes=((lambda t, k, x0, y0: linear(t, 1 - (1 - k) ** 2, x0, y0), "√(1 − κ)"),),
        ),  # fmt: skip
        _ex(
            "1.5",
            1,
            FY,
            CODE,
            "The energy of the reduced model",
            "section 2 of this notebook, 'The energy as a check of the integrator'",
            Function(
                energy,
                energy_cases,
                "a function energy(x, y, vx, vy, kappa) returning E = T + V for arrays",
                array=True,
                rtol=1e-12,
                mistakes=[
                    (
                        lambda x, y, vx, vy, k: energy(x, y, vx * math.sqrt(1 - k), vy, 0),
                        "the x kinetic term is ẋ²/(2(1 − κ)): keep the 1/(1 − κ).",
                    ),
                    (
                        lambda x, y, vx, vy, k: (
                            0.5 * vx**2 / (1 - k) + 0.5 * vy**2 + 0.5 * (x**2 + y**2)
                        ),
                        "the kinetic term (xẋ + yẏ)²/2 is missing: it is the bob's "
                        "vertical motion.",
                    ),
                    (
                        lambda x, y, vx, vy, k: energy(x, y, vx, vy, k) - (x**2 + y**2),
                        "this is L = T − V; the energy is E = T + V.",
                    ),
                ],
            ),  # fmt: skip
            NB[1],
            minutes=15,
            solution=lambda: energy,
            catches="L for E (T − V); a dropped 1/(1 − κ); the dropped nonlinear kinetic term",
            mistakes=(
                (lambda x, y, vx, vy, k: energy(x, y, vx, vy, k) - (x**2 + y**2), "L = T − V"),
            ),
        ),  # fmt: skip
        _ex(
            "1.6",
            1,
            FY,
            CODE,
            "How long the Lissajous picture holds",
            "section 3 of this notebook, 'How long does the Lissajous picture hold?'",
            Function(
                dep_ref,
                dep_cases,
                "a function departure_time(traj, tolerance=0.1) returning one time",
                rtol=0.0,
                atol=0.11,
                mistakes=[
                    (
                        dep_no_r0,
                        "compare the distance with tolerance × r₀, where "
                        "r₀ = √(x₀² + y₀²) is the release distance.",
                    ),
                    (dep_fixed_tol, "use the argument tolerance, not a fixed 0.1."),
                ],
            ),  # fmt: skip
            NB[1],
            minutes=15,
            solution=lambda: dep_ref,
            catches="a distance not divided by r₀; a fixed tolerance",
            mistakes=((dep_fixed_tol, "tolerance"), (dep_no_r0, "r₀")),
        ),  # fmt: skip
        _ex(
            "1.7",
            1,
            FY,
            MC,
            "Which term couples the swings",
            "section 2 of this notebook and chapter 2, 'Where the nonlinear terms come from'",
            Choice(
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
            ),  # fmt: skip
            NB[1],
            minutes=10,
            solution="A",
            catches="the potential or the x kinetic term as the coupling; blaming the numerics",
            mistakes=(("B", "couples nothing"), ("D", "rounding")),
        ),  # fmt: skip
    ]


# =================================================================== chapter 2
def _ch2():
    k = 0.5 / 0.01
    kappa = 0.1 * G / (k * 1.0)
    rig_kappa = 0.25 * G / (300.0 * 0.80)

    def e_sphere(x, y, vx, vy, kappa):
        r2 = x**2 + y**2
        return (
            0.5 * vx**2 / (1 - kappa)
            + 0.5 * vy**2
            + 0.5 * (x * vx + y * vy) ** 2 / (1 - r2)
            + 1
            - np.sqrt(1 - r2)
        )

    def e_para(x, y, vx, vy, kappa):
        return (
            0.5 * vx**2 / (1 - kappa)
            + 0.5 * vy**2
            + 0.5 * (x * vx + y * vy) ** 2
            + 0.5 * (x**2 + y**2)
        )

    def sphere_cases():
        rng = np.random.default_rng(2)
        return [(tuple(rng.uniform(-0.4, 0.4, (4, 40))) + (kk,), {}) for kk in (0.02, 0.2)]

    return [
        _ex(
            "2.1",
            2,
            HS,
            NUM,
            "How stiff is the rod?",
            "chapter 2, 'The rod as a spring and a mass'",
            Numeric(
                (k, kappa),
                0.02,
                "a pair (k, kappa): k in N/m and κ (dimensionless)",
                mistakes=[
                    ((np.nan, 1 / kappa), "κ = mg/(kl), not kl/(mg): it is small for a stiff rod."),
                    (
                        (np.nan, 0.1 / (k * 1.0)),
                        "κ = mg/(kl) needs the bob's weight mg in newtons, not its mass.",
                    ),
                    ((0.5 / 1.0, np.nan), "k = F/X with X in metres (1 cm = 0.01 m)."),
                    ((0.5 / 0.01 * 100, np.nan), "k = F/X with X in metres (1 cm = 0.01 m)."),
                ],
            ),  # fmt: skip
            CH[2],
            label="ex-lag-stiff",
            minutes=5,
            solution=(k, kappa),
            catches="κ upside down; mass for weight; the deflection in cm",
            mistakes=(((k, 1 / kappa), "mg/(kl)"), ((0.5, kappa), "metres")),
        ),  # fmt: skip
        _ex(
            "2.2",
            2,
            FY,
            SYM,
            "The simple pendulum with SymPy",
            "chapter 2, 'The equations of motion'",
            Symbolic(
                "m*l**2*theta_d2 + m*g*l*sin(theta)",
                ("m", "l", "g", "t", "theta", "theta_d1", "theta_d2"),
                "the equation of motion as an expression equal to zero (or an sp.Eq), "
                "in θ(t) and m, l, g",
                equation=True,
                state=("t", "theta", "theta_d1", "theta_d2"),
                mistakes=[
                    (
                        "m*l**2*theta_d2 - m*g*l*sin(theta)",
                        "the gravity term has the wrong sign: it must pull θ back to 0. "
                        "Check the sign of the potential in L = T − V.",
                    ),
                    (
                        "m*l**2*theta_d2 + m*g*l*theta",
                        "this is the small-angle (linear) equation: keep sin θ.",
                    ),
                    ("m*l**2*theta_d2 + m*g*l*cos(theta)", "∂/∂θ of cos θ is −sin θ, not cos θ."),
                ],
            ),  # fmt: skip
            CH[2],
            label="ex-lag-simple",
            minutes=10,
            solution=lambda: _simple_pendulum_solution(),
            catches="the sign of the potential; the linearised sin θ ≈ θ; a wrong derivative",
            mistakes=((lambda: _simple_pendulum_solution(sign=-1), "sign"),),
        ),  # fmt: skip
        _ex(
            "2.3",
            2,
            AU,
            SYM,
            "The next term of the height",
            "chapter 2, 'Where the nonlinear terms come from', and chapter 7, "
            "'A paraboloid, not a sphere'",
            Symbolic(
                "r**4/8",
                ("r",),
                "the extra dimensionless potential energy, an expression in r",
                mistakes=[
                    (
                        "r**4/4",
                        "check the coefficient: √(1 − u) = 1 − u/2 − u²/8 − …, with u = r².",
                    ),
                    (
                        "-r**4/8",
                        "check the sign: z = 1 − √(1 − r²), and −√(1 − u) contributes +u²/8.",
                    ),
                    (
                        "r**2/2",
                        "r²/2 is the paraboloid's term that the paper keeps; give the next one.",
                    ),
                    (
                        "r**2/2 + r**4/8",
                        "this is the whole height to fourth order; give only the extra term.",
                    ),
                ],
            ),  # fmt: skip
            CH[2],
            label="ex-lag-quartic",
            minutes=15,
            solution=lambda: _sym("r**4/8"),
            catches="the coefficient 1/4 for 1/8; the sign; the whole series for the extra term",
            mistakes=((lambda: _sym("r**4/4"), "coefficient"), (lambda: _sym("-r**4/8"), "sign")),
        ),  # fmt: skip
        _ex(
            "2.4",
            2,
            HS,
            NUM,
            "κ of a real rig",
            "chapter 2, 'The rod as a spring and a mass'",
            Numeric(
                rig_kappa,
                0.01,
                "one number: κ (dimensionless)",
                mistakes=[
                    (1 / rig_kappa, "κ = mg/(kl), not kl/(mg)."),
                    (0.25 / (300 * 0.8), "κ = mg/(kl): multiply the mass by g."),
                    (rig_kappa / 80, "the length in metres, not centimetres."),
                ],
            ),
            NB[2],
            minutes=5,
            solution=rig_kappa,
            catches="κ upside down; mass for weight; the length in cm",
            mistakes=((1 / rig_kappa, "kl/(mg)"),),
        ),  # fmt: skip
        _ex(
            "2.5",
            2,
            FY,
            SYM,
            "Euler–Lagrange on the paraboloid",
            "chapter 2, 'The equations of motion'",
            Symbolic(
                "y_d2*(1 + y**2) + y*y_d1**2 + y",
                ("t", "y", "y_d1", "y_d2"),
                "the equation of motion as an expression equal to zero (or an sp.Eq), in y(t)",
                equation=True,
                state=("t", "y", "y_d1", "y_d2"),
                mistakes=[
                    (
                        "y_d2*(1 + y**2) + y",
                        "d/dt [ẏ(1 + y²)] = ÿ(1 + y²) + 2yẏ², and ∂L/∂y = yẏ² − y: a yẏ² "
                        "term is left.",
                    ),
                    (
                        "y_d2*(1 + y**2) + 2*y*y_d1**2 + y",
                        "∂L/∂y has a yẏ² term too; it cancels half of the 2yẏ².",
                    ),
                    ("y_d2 + y", "this is the linear oscillator; keep the terms from ẏ²y²/2."),
                ],
            ),  # fmt: skip
            NB[2],
            minutes=15,
            solution=lambda: _sym(
                "Derivative(y(t), t, 2)*(1 + y(t)**2) + y(t)*Derivative(y(t), t)**2 + y(t)", "y"
            ),
            catches="a forgotten term of d/dt ∂L/∂ẏ or of ∂L/∂y; the linear equation",
            mistakes=((lambda: _sym("Derivative(y(t), t, 2)*(1 + y(t)**2) + y(t)", "y"), "yẏ²"),),
        ),  # fmt: skip
        _ex(
            "2.6",
            2,
            AU,
            MC,
            "Why large swings on a sphere slow down less",
            "chapter 7, 'A paraboloid, not a sphere'",
            Choice(
                {
                    "A": "The sphere's potential has the extra term +r⁴/8: its bowl is "
                    "steeper, the restoring force stiffer; the kinetic energies of sphere "
                    "and paraboloid are the same at this order.",
                    "B": "On the sphere the bob has extra vertical kinetic energy, which "
                    "slows the swing less than on the paraboloid.",
                    "C": "The sphere is shallower than the paraboloid at large r, so the bob "
                    "rises less.",
                    "D": "Only the rod's coupling κ differs between the two surfaces.",
                },
                "A",
                {
                    "B": "at the order that sets the frequency shift (a²), the kinetic terms "
                    "of sphere and paraboloid are identical; their first difference is "
                    "of sixth order in the amplitude.",
                    "C": "1 − √(1 − r²) = r²/2 + r⁴/8 + … lies above r²/2: the sphere is "
                    "steeper, not shallower.",
                    "D": "the comparison holds at κ = 0 too: it is about the surface, not the rod.",
                },
            ),  # fmt: skip
            NB[2],
            minutes=10,
            solution="A",
            catches="the kinetic-energy explanation (wrong at O(a²)); which surface is steeper",
            mistakes=(("B", "identical"),),
        ),  # fmt: skip
        _ex(
            "2.7",
            2,
            AU,
            CODE,
            "The energy on the sphere",
            "chapter 7, 'A paraboloid, not a sphere', and this notebook's "
            "'Sphere against paraboloid'",
            Function(
                e_sphere,
                sphere_cases,
                "a function energy_sphere(x, y, vx, vy, kappa) returning E = T + V for arrays",
                array=True,
                rtol=1e-12,
                mistakes=[
                    (
                        e_para,
                        "this is the paraboloid's energy: on the sphere the "
                        "height is 1 − √(1 − r²), and ż = (xẋ + yẏ)/√(1 − r²).",
                    ),
                    (
                        lambda x, y, vx, vy, k: (
                            e_para(x, y, vx, vy, k)
                            - 0.5 * (x**2 + y**2)
                            + 1
                            - np.sqrt(1 - x**2 - y**2)
                        ),
                        "the kinetic term: ż = (xẋ + yẏ)/√(1 − r²), so ż²/2 has a 1/(1 − r²).",
                    ),
                    (
                        lambda x, y, vx, vy, k: (
                            e_sphere(x, y, vx, vy, k)
                            - 0.5 * (x * vx + y * vy) ** 2 / (1 - x**2 - y**2)
                            + 0.5 * (x * vx + y * vy) ** 2
                        ),
                        "the potential: the height on the sphere is 1 − √(1 − r²), not r²/2.",
                    ),
                ],
            ),  # fmt: skip
            NB[2],
            minutes=20,
            solution=lambda: e_sphere,
            catches="the paraboloid's energy; the 1/(1 − r²) of ż²; the potential r²/2",
            mistakes=((e_para, "paraboloid"),),
        ),  # fmt: skip
    ]


def _sym(text, *functions):
    """``text`` as SymPy, with ``functions`` (names) as functions of t."""
    import sympy as sp

    loc = {"t": sp.Symbol("t"), **{f: sp.Function(f) for f in functions}}
    return sp.sympify(text, locals=loc)


def _simple_pendulum_solution(sign=1):
    import sympy as sp

    t, m, l, g = sp.symbols("t m l g", positive=True)
    th = sp.Function("theta")(t)
    L = m * l**2 * sp.diff(th, t) ** 2 / 2 + sign * m * g * l * sp.cos(th)
    return sp.Eq(sp.diff(sp.diff(L, sp.diff(th, t)), t) - sp.diff(L, th), 0)


# =================================================================== chapter 3
def _ch3():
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
    return [
        _ex(
            "3.1",
            3,
            HS,
            NUM,
            "How far does the rod's end move?",
            "chapter 3, 'Normal modes of bob and rod'",
            Numeric(
                X_mm,
                0.03,
                "one number: the rod's displacement in millimetres",
                mistakes=[
                    (
                        x_amp * 1000,
                        "this is the bob's own amplitude; the rod's end "
                        "moves κ/(1 − κ) times as far.",
                    ),
                    (X_mm / 1000, "this looks like metres; give millimetres."),
                    (X_mm / 10, "this looks like centimetres; give millimetres."),
                ],
            ),
            CH[3],
            label="ex-red-X",
            minutes=5,
            solution=X_mm,
            catches="the bob's amplitude for the rod's; metres or centimetres for mm",
            mistakes=((X_mm / 1000, "metres"),),
        ),  # fmt: skip
        _ex(
            "3.2",
            3,
            FY,
            NUM,
            "Two coupled oscillators",
            "chapter 3, 'Normal modes of bob and rod'",
            Numeric(
                w,
                1e-6,
                "the two angular frequencies ω (in units of ω_y), any order",
                sort=True,
                mistakes=[
                    (
                        [x * x for x in w],
                        "these look like ω²: the roots are λ² = −ω², so ω = √(−λ²).",
                    ),
                    (
                        first,
                        "these are the first-order formulas; give the exact roots "
                        "of the characteristic equation.",
                    ),
                ],
                mistake_rtol=1e-6,
            ),  # fmt: skip
            CH[3],
            label="ex-red-modes",
            minutes=15,
            solution=w,
            catches="ω² for ω; the first-order formulas instead of the exact roots",
            mistakes=(([x * x for x in w], "ω²"), (first, "first-order")),
        ),  # fmt: skip
        _ex(
            "3.3",
            3,
            AU,
            MC,
            "A softer rod",
            "chapter 3, 'Does the reduction work? A numerical check'",
            Choice(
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
            ),  # fmt: skip
            CH[3],
            label="ex-red-kappa",
            minutes=15,
            solution="A",
            catches="κ² (forgetting to divide by Δσ); no dependence; the fast mode's scaling",
            mistakes=(("B", "κ²/κ"),),
        ),  # fmt: skip
        _ex(
            "3.5",
            3,
            HS,
            NUM,
            "The slower swing in seconds",
            "chapter 3, 'The two-dimensional model'",
            Numeric(
                T_x,
                0.002,
                "one number: the period of the x swing in seconds",
                mistakes=[
                    (
                        2 * math.pi / math.sqrt(G),
                        "this is the period along the rod (y); across it, ω_x = √(1 − κ) ω_y.",
                    ),
                    (
                        2 * math.pi / ((1 - 0.04) * math.sqrt(G)),
                        "ω_x² = (1 − κ) g/l: take the square root of 1 − κ.",
                    ),
                    (1 / T_x, "this is the frequency in hertz; give the period."),
                ],
                mistake_rtol=0.001,
            ),  # fmt: skip
            NB[3],
            minutes=5,
            solution=T_x,
            catches="the y period; 1 − κ for √(1 − κ); hertz for seconds",
            mistakes=((2 * math.pi / math.sqrt(G), "along the rod"),),
        ),  # fmt: skip
        _ex(
            "3.6",
            3,
            FY,
            CODE,
            "Measure the reduction's error",
            "chapter 3, 'Does the reduction work? A numerical check'",
            Numeric(
                err,
                0.05,
                "one number: |T_reduced/T_rod − 1|, a fraction (not per cent)",
                mistakes=[
                    (0.9 * 0.02, "this is the estimate (1 − γ)κ; measure it with two simulations.")
                ],
                mistake_rtol=0.02,
            ),  # fmt: skip
            NB[3],
            minutes=25,
            solution=err,
            catches="the estimate instead of a measurement; per cent for a fraction",
            mistakes=((100 * err, "per cent"), (0.018, "estimate")),
        ),  # fmt: skip
        _ex(
            "3.7",
            3,
            AU,
            MC,
            "Why the fast mode can be dropped",
            "chapter 3, 'Why the fast mode is dropped'",
            Choice(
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
            ),  # fmt: skip
            NB[3],
            minutes=10,
            solution="A",
            catches="a massless rod; friction; a wrong direction of the mode",
            mistakes=(("C", "friction"),),
        ),  # fmt: skip
    ]


# =================================================================== chapter 4
def _ch4():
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
    return [
        _ex(
            "4.1",
            4,
            HS,
            NUM,
            "How many swings in a cycle?",
            "chapter 4, 'The trajectory over 2T'",
            Numeric(
                (swings, seconds),
                0.03,
                "a pair (swings, seconds): the number of swings in 2T and 2T in seconds "
                "for l = 1 m",
                mistakes=[
                    ((swings / 2, seconds / 2), "one full pattern lasts 2T, not T."),
                    ((np.nan, 2 * T / G), "ω_y = √(g/l), not g/l."),
                    (
                        (np.nan, 2 * T * math.sqrt(G)),
                        "the unit of time is 1/ω_y: divide by ω_y to get seconds.",
                    ),
                ],
            ),  # fmt: skip
            CH[4],
            label="ex-num-swings",
            minutes=5,
            solution=(swings, seconds),
            catches="T for 2T; g/l for √(g/l); multiplying by ω_y",
            mistakes=(((swings / 2, seconds / 2), "2T"), ((swings, 2 * T / G), "√(g/l)")),
        ),  # fmt: skip
        _ex(
            "4.2",
            4,
            FY,
            NUM,
            "Lines of a beat",
            "chapter 4, 'The spectrum'",
            Numeric(
                (0.0, 1.0, -1.0, 2.0),
                0.0,
                "four numbers: the offsets (σ − σ_x)/(2Δσ) of the four strongest lines "
                "of x, any order",
                atol=0.02,
                sort=True,
                mistakes=[
                    ((0.0, 2.0, -2.0, 4.0), "these are offsets in units of Δσ; divide by 2Δσ.")
                ],
            ),  # fmt: skip
            CH[4],
            label="ex-num-lines",
            minutes=15,
            solution=(0.0, 1.0, -1.0, 2.0),
            catches="offsets in units of Δσ; raw frequencies instead of offsets",
            mistakes=(((0, 2, -2, 4), "units of Δσ"),),
        ),  # fmt: skip
        _ex(
            "4.3",
            4,
            AU,
            MC,
            "A sloppy integrator",
            "chapter 4, 'Is the integration right? Energy'",
            Choice(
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
            ),  # fmt: skip
            CH[4],
            label="ex-num-tol",
            minutes=15,
            solution="A",
            catches="trusting a plot; a parameter error for a result check",
            mistakes=(("B", "energy"),),
        ),  # fmt: skip
        _ex(
            "4.4",
            4,
            FY,
            CODE,
            "Your own Runge–Kutta step",
            "section 1 of this notebook, 'One step of RK4'",
            Function(
                step_ref,
                step_cases,
                "a function rk4_step(f, t, state, dt) returning the new state (an array)",
                array=True,
                rtol=1e-12,
                atol=1e-14,
                mistakes=[
                    (
                        euler,
                        "this is an Euler step, state + dt f(t, state); RK4 averages four slopes.",
                    ),
                    (
                        rk4_no_t,
                        "the slopes must be evaluated at t, t + dt/2 and "
                        "t + dt: pass the time to f.",
                    ),
                ],
            ),  # fmt: skip
            NB[4],
            minutes=20,
            solution=lambda: step_ref,
            catches="an Euler step; slopes evaluated at the wrong times",
            mistakes=((euler, "Euler"),),
        ),  # fmt: skip
        _ex(
            "4.5",
            4,
            AU,
            CODE,
            "The energy error of RK4",
            "section 2 of this notebook, 'A loop over many steps'",
            Numeric(
                drift,
                1e-4,
                "one number: E_end/E_0 − 1 after 1000 steps of dt = 0.1 from x = 1, "
                "v = 0 (a signed fraction)",
            ),
            NB[4],
            minutes=20,
            solution=drift,
            catches="an absolute error for the relative one; the sign; too few steps",
            mistakes=((-drift, "sign"), (drift / 2, "half")),
        ),  # fmt: skip
        _ex(
            "4.6",
            4,
            FY,
            CODE,
            "The strongest line",
            "section 3 of this notebook, 'Finding a frequency'",
            Function(
                dominant,
                freq_cases,
                "a function dominant_frequency(signal, dt) returning the angular "
                "frequency of the strongest line",
                rtol=1e-3,
                mistakes=[
                    (
                        lambda s, dt: s.omega / (2 * math.pi),
                        "this is the frequency in cycles per unit time; the angular "
                        "frequency is ω = 2πf.",
                    ),
                    (
                        lambda s, dt: 1.7 * s.omega,
                        "this is the weaker line: take the largest peak.",
                    ),
                ],
            ),
            NB[4],
            minutes=20,
            solution=lambda: _dominant_solution,
            catches="cycles for radians; the wrong peak; a coarse bin without refinement",
            mistakes=((lambda s, dt: s.omega / (2 * math.pi), "cycles"),),
        ),  # fmt: skip
        _ex(
            "4.7",
            4,
            HS,
            NUM,
            "The fastest line a record can hold",
            "section 3 of this notebook, 'Finding a frequency'",
            Numeric(
                nyq,
                0.01,
                "one number: an angular frequency in units of ω_y",
                mistakes=[
                    (
                        1 / (2 * 0.5),
                        "this is in cycles per unit time; in angular frequency multiply by 2π.",
                    ),
                    (
                        2 * math.pi / 0.5,
                        "this is the sampling frequency itself; "
                        "a record holds lines up to half of it.",
                    ),
                ],
            ),
            NB[4],
            minutes=5,
            solution=nyq,
            catches="cycles for radians; the sampling frequency for the Nyquist frequency",
            mistakes=((2 * nyq, "half of it"),),
        ),  # fmt: skip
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


# =================================================================== chapter 5
def _ch5():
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
            return ("this solves u'' + u = 0: it is a solution of the homogeneous equation, "
                    "not a particular solution of u'' + u = cos t.")  # fmt: skip
        if not expr.has(t) or not any(
            isinstance(f, sp.Mul) and t in f.args for f in sp.Add.make_args(sp.expand(expr))
        ):
            return ("u'' + u − cos t is not zero. At resonance the particular solution "
                    "grows: try t times a sine or a cosine.")  # fmt: skip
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
            (({"kappa": k, "numerics": one, "paper": np.array([np.nan, 1.5, 1.05, 0.95])},),
             {"tolerance": 0.01}),
            (({"kappa": k, "numerics": one, "paper": np.array([np.nan, 1.0, 1.0, 1.0])},), {}),
            (({"kappa": k, "numerics": one, "paper": one},), {}),
            (({"kappa": k[::-1], "numerics": one, "paper": np.array([1, 1.2, 1, 1.0])},), {}),
        ]  # fmt: skip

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
            return (f"got {describe(table)}; expected a dict with the keys "
                    "'kappa', 'numerics', 'paper', 'slowflow'.")  # fmt: skip
        if set(table) != set(keys):
            return (
                f"the keys are {sorted(table)}; expected 'kappa', 'numerics', 'paper', 'slowflow'."
            )
        lists = [k for k in keys if not isinstance(table[k], np.ndarray)]
        if lists:
            return (f"table[{lists[0]!r}] is {describe(table[lists[0]])}; the next cells divide "
                    "the columns, so every value must be a NumPy array (np.asarray).")  # fmt: skip
        from .kinds import as_numbers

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
                return (f"the measured T at kappa = {k} is off: simulate six modulation periods "
                        "and use pendulum.modulation(run).period.")  # fmt: skip
            release = 4 * math.pi / abs(0.03**2 - 0.06**2 + 2 * k)
            if abs(paper / ref[1] - 1) > 1e-4 and abs(paper / release - 1) < 2e-4:
                return (f"the paper's T at kappa = {k} is Eq. (40) evaluated at a = x0, b = y0; "
                        "but a and b are line amplitudes, a root of Eq. (41): use "
                        "multiscale.predict(kappa, x0, y0).period.")  # fmt: skip
            if abs(paper / ref[1] - 1) > 1e-4:
                return (f"the paper's T at kappa = {k} is off: use "
                        "multiscale.predict(kappa, x0, y0).period.")  # fmt: skip
            if abs(slow / ref[2] - 1) > 1e-4:
                return (f"the slow flow's T at kappa = {k} is off: use "
                        "slowflow.period(kappa, x0, y0).")  # fmt: skip
        return None

    return [
        _ex(
            "5.1",
            5,
            HS,
            NUM,
            "Beats from two lines",
            "chapter 5, 'The particular solution and the near-resonant term'",
            Numeric(
                T,
                1e-3,
                "one number: the beat's duration in units of 1/ω_y",
                mistakes=[
                    (T / 2, "this is π/(σ_x′ − σ_x): the beat of two lines lasts 2π/(σ_x′ − σ_x)."),
                    (
                        2 * T,
                        "this is 2π/Δσ; the pattern repeats after half a beat: σ_x′ − σ_x = 2Δσ.",
                    ),
                ],
            ),  # fmt: skip
            CH[5],
            label="ex-ms-beat",
            minutes=10,
            solution=T,
            catches="π for 2π; Δσ for σ_x′ − σ_x = 2Δσ",
            mistakes=((2 * T, "2π/Δσ"), (T / 2, "π/(σ_x′")),
        ),  # fmt: skip
        _ex(
            "5.2",
            5,
            FY,
            SYM,
            "A secular term by hand",
            "chapter 5, 'Third order: the solvability condition'",
            Property(
                secular, ("t",), "a particular solution u(t) of u'' + u = cos t, an expression in t"
            ),
            CH[5],
            label="ex-ms-secular",
            minutes=15,
            solution=lambda: _sym("t*sin(t)/2"),
            catches="a homogeneous solution; a bounded guess at resonance; a wrong coefficient",
            mistakes=((lambda: _sym("sin(t)"), "homogeneous"), (lambda: _sym("1/2"), "grows")),
        ),  # fmt: skip
        _ex(
            "5.3",
            5,
            AU,
            NUM,
            "Which root?",
            "chapter 5, 'From the release point to a and b'",
            Numeric(
                root,
                1e-3,
                "a pair (a, b): the line amplitudes of the physical root",
                mistakes=[
                    (
                        others[0],
                        "this root carries almost all the amplitude in y: "
                        "it describes a different motion.",
                    ),
                    (
                        others[1],
                        "this root carries almost all the amplitude in y: "
                        "it describes a different motion.",
                    ),
                    (
                        (0.04, 0.08),
                        "these are the release amplitudes x0, y0; a and "
                        "b are the line amplitudes, a root of the "
                        "release equations.",
                    ),
                ],
            ),  # fmt: skip
            CH[5],
            label="ex-ms-roots",
            minutes=20,
            solution=root,
            catches="a non-physical root; the release point taken for (a, b)",
            mistakes=((others[0], "different motion"), ((0.04, 0.08), "release amplitudes")),
        ),  # fmt: skip
        _ex(
            "5.6",
            5,
            FY,
            CODE,
            "T from the envelope",
            "section 1 of this notebook, 'Measuring T in two ways'",
            Numeric(
                T_num,
                0.005,
                "one number: period_from_envelope(traj), T in units of 1/ω_y",
                mistakes=[
                    (
                        2 * T_num,
                        "twice T: y² + ẏ² has a maximum every T; count the "
                        "upward crossings only once.",
                    ),
                    (T_num / 2, "half of T: count only upward crossings."),
                ],
                mistake_rtol=0.02,
            ),  # fmt: skip
            NB[5],
            minutes=25,
            solution=T_num,
            catches="counting up- and down-crossings; 2T; no smoothing",
            mistakes=((T_num / 2, "upward"),),
        ),  # fmt: skip
        _ex(
            "5.7",
            5,
            FY,
            CODE,
            "The paper's formula",
            "section 2 of this notebook, 'The paper's formula'",
            Function(
                paper_period,
                pp_cases,
                "a function paper_period(kappa, a, b) = 4π/|a² − b² + 2κ| that accepts arrays",
                rtol=1e-12,
                mistakes=[
                    (
                        lambda k, a, b: paper_period(k, a, b) / 2,
                        "the paper's numerator is 4π, not 2π.",
                    ),
                    (
                        lambda k, a, b: (
                            4
                            * np.pi
                            / (np.asarray(a) ** 2 - np.asarray(b) ** 2 + 2 * np.asarray(k))
                        ),
                        "the sign of a² − b² + 2κ only says which line is the faster one; "
                        "the modulation period is π/|Δσ|: take the absolute value.",
                    ),
                ],
            ),  # fmt: skip
            NB[5],
            minutes=10,
            solution=lambda: paper_period,
            catches="2π for 4π; a missing absolute value; scalars only",
            mistakes=((lambda k, a, b: paper_period(k, a, b) / 2, "4π"),),
        ),  # fmt: skip
        _ex(
            "5.8",
            5,
            AU,
            CODE,
            "A sweep over κ",
            "section 3 of this notebook, 'Where the paper fails'",
            Custom(table_test, "the dict returned by period_table([0.01, 0.05], X0, Y0)"),
            NB[5],
            minutes=30,
            solution=None,
            catches="the release point for (a, b); 2π/Δσ; too short a record",
            mistakes=(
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
            ),
        ),  # fmt: skip
        _ex(
            "5.9",
            5,
            AU,
            CODE,
            "Where the formula fails",
            "section 3 of this notebook, 'Where the paper fails'",
            Function(
                failure,
                fail_cases,
                "a function failure_kappa(table, tolerance=0.1) returning a kappa or None",
                compare=same,
                mistakes=[
                    (fail_smallest, "return the largest failing κ, not the smallest."),
                    (
                        fail_no_nan,
                        "a missing prediction (NaN) counts as a failure: "
                        "np.nan > tolerance is False.",
                    ),
                ],
            ),  # fmt: skip
            NB[5],
            minutes=15,
            solution=lambda: failure,
            catches="the smallest κ; NaN rows dropped; a fixed tolerance",
            mistakes=((fail_smallest, "largest"), (fail_no_nan, "NaN")),
        ),  # fmt: skip
        _ex(
            "5.10",
            5,
            AU,
            MC,
            "What the expansion assumes",
            "chapter 7, 'Where the non-resonant theory fails: small κ'",
            Choice(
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
            ),  # fmt: skip
            NB[5],
            minutes=15,
            solution="A",
            catches="the regime of validity upside down; blaming the numerics",
            mistakes=(("B", "opposite"),),
        ),  # fmt: skip
    ]


# =================================================================== chapter 6
def _ch6():
    ds = STORED["ds_0.05125_0.03_0.06"]
    T_s = math.pi / ds / math.sqrt(G)
    sweep = STORED["ds_alpha_sweep"]
    s = 0.95 / 1.05
    k5 = 1 - s * s  # (1 - sqrt(1-k))/(1 + sqrt(1-k)) = 0.05
    T_half = math.pi / 0.0045 * math.sqrt(0.5 / G)
    return [
        _ex(
            "6.1",
            6,
            HS,
            NUM,
            "Reading the sweep",
            "chapter 6, 'Against the coupling κ'",
            Numeric(
                T_s,
                0.05,
                "one number: T in seconds for l = 1 m",
                mistakes=[
                    (
                        T_s * math.sqrt(G),
                        "this is T in units of 1/ω_y; divide by ω_y = √(g/l) for seconds.",
                    ),
                    (T_s * G, "this is T times √(g/l); the unit of time is 1/ω_y = √(l/g)."),
                ],
                mistake_rtol=0.08,
            ),  # fmt: skip
            CH[6],
            label="ex-par-read",
            minutes=10,
            solution=T_s,
            catches="dimensionless T for seconds; 2π/Δσ; multiplying by ω_y",
            mistakes=((T_s * math.sqrt(G), "1/ω_y"), (2 * T_s, "twice")),
        ),  # fmt: skip
        _ex(
            "6.2",
            6,
            FY,
            MC,
            "Another aspect ratio",
            "chapter 6, 'Against the release amplitude'",
            Choice(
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
            ),  # fmt: skip
            CH[6],
            label="ex-par-ratio",
            minutes=15,
            solution="A",
            catches="the sign of a² − b²; a minimum set by κ",
            mistakes=(("D", "raises"),),
        ),  # fmt: skip
        _ex(
            "6.3",
            6,
            AU,
            MC,
            "Beyond the weak coupling",
            "chapter 6, 'Against the coupling κ', and chapter 3, 'Does the reduction work?'",
            Choice(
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
            ),  # fmt: skip
            CH[6],
            label="ex-par-large",
            minutes=25,
            solution="B",
            catches="trusting the reduced model at large κ; blaming the numerics",
            mistakes=(("A", "says nothing"),),
        ),  # fmt: skip
        _ex(
            "6.4",
            6,
            FY,
            CODE,
            "Your own amplitude sweep",
            "chapter 6, 'How a sweep works'",
            Numeric(
                sweep,
                2e-3,
                "six numbers: Δσ at α = 0.01, 0.02, …, 0.06 (κ = 0.01, release (α, 2α))",
                mistakes=[(np.pi / np.asarray(sweep), "these are periods π/Δσ; give Δσ.")],
            ),
            NB[6],
            minutes=25,
            solution=sweep,
            catches="periods for Δσ; a release (α, α); too short a record",
            mistakes=((np.pi / np.asarray(sweep), "periods"),),
        ),  # fmt: skip
        _ex(
            "6.5",
            6,
            AU,
            NUM,
            "When 1 − κ/2 is not good enough",
            "chapter 6, 'Against the coupling κ', and exercise 6.3",
            Numeric(
                k5,
                1e-3,
                "one number: κ",
                mistakes=[
                    (0.2, "this is the leading-order estimate κ/4 = 0.05; solve the exact ratio.")
                ],
                mistake_rtol=1e-3,
            ),  # fmt: skip
            NB[6],
            minutes=15,
            solution=k5,
            catches="the estimate κ/4 for the exact ratio",
            mistakes=((0.2, "leading-order"),),
        ),  # fmt: skip
        _ex(
            "6.6",
            6,
            HS,
            NUM,
            "A period in seconds",
            "chapter 6, 'Against the coupling κ'",
            Numeric(
                T_half,
                0.01,
                "one number: T in seconds",
                mistakes=[
                    (
                        math.pi / 0.0045,
                        "this is T in units of 1/ω_y; multiply by √(l/g) for seconds.",
                    ),
                    (
                        math.pi / 0.0045 * math.sqrt(G / 0.5),
                        "the unit of time is √(l/g), not √(g/l).",
                    ),
                ],
            ),
            NB[6],
            minutes=5,
            solution=T_half,
            catches="no conversion; √(g/l) for √(l/g); 2π/Δσ",
            mistakes=((math.pi / 0.0045, "1/ω_y"), (2 * T_half, "twice")),
        ),  # fmt: skip
    ]


# =================================================================== chapter 7
def _ch7():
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
            return "use experiment.analyse on the track."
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
        from .kinds import as_numbers

        vals = [float(as_numbers(th[k], (), f"th[{k!r}], a period in seconds")) for k in keys]
        refs = (STORED["T_s_paper_apparatus7"], STORED["T_s_slowflow_apparatus7"])
        if all(abs(v / r - 1) < 2e-3 for v, r in zip(vals, refs, strict=True)):
            return None
        if all(abs(v / r - 1) < 2e-3 for v, r in zip(vals, refs[::-1], strict=True)):
            return "the two periods are swapped: 'paper' is multiscale, 'slowflow' the slow flow."
        if all(abs(v / (r * math.sqrt(G)) - 1) < 2e-3 for v, r in zip(vals, refs, strict=True)):
            return ("these look dimensionless (units of 1/ω_y): convert with "
                    "params.seconds.")  # fmt: skip
        for key, v, r in zip(keys, vals, refs, strict=True):
            if abs(v / r - 1) >= 2e-3:
                theory = "multiscale.predict" if key == "paper" else "slowflow.predict"
                return (f"th[{key!r}] is off: the release point in units of l is "
                        f"factor * x0_m / params.l; then {theory}(params.kappa, x0, y0).period, "
                        "converted with params.seconds.")  # fmt: skip
        return None

    return [
        _ex(
            "7.1",
            7,
            HS,
            NUM,
            "Minutes or seconds?",
            "chapter 7, 'For IYPT students: from dimensionless numbers to seconds'",
            Numeric(
                T_short,
                0.05,
                "one number: T in seconds for the 40 cm string",
                mistakes=[
                    (T_rig, "this is the period of the 80 cm pendulum."),
                    (
                        STORED["T_short_rig"],
                        "this is T in units of 1/ω_y; convert with Params.seconds.",
                    ),
                    (
                        T_rig / 2,
                        "you halved the dimensionless T but kept the old "
                        "time unit; 1/ω_y = √(l/g) shrinks too.",
                    ),
                ],
                mistake_rtol=0.06,
            ),  # fmt: skip
            CH[7],
            label="ex-bey-units",
            minutes=10,
            solution=T_short,
            catches="the old rig's T; no conversion; forgetting that 1/ω_y shrinks",
            mistakes=((T_rig, "80 cm"), (T_rig / 2, "halved")),
        ),  # fmt: skip
        _ex(
            "7.2",
            7,
            FY,
            NUM,
            "A period from the slow flow",
            "chapter 7, 'The resonant slow flow'",
            Numeric(
                alpha,
                2e-3,
                "one number: the release amplitude α (units of l)",
                mistakes=[(STORED["alpha_2000_y0_alpha"], "release at x0 = α, y0 = 2α.")],
            ),
            CH[7],
            label="ex-bey-sf",
            minutes=15,
            solution=alpha,
            catches="a release (α, α); the non-resonant theory at κ = 0.002",
            mistakes=((STORED["alpha_2000_y0_alpha"], "2α"),),
        ),  # fmt: skip
        _ex(
            "7.3",
            7,
            AU,
            SYM,
            "Why a paraboloid slows down more",
            "chapter 7, 'A paraboloid, not a sphere'",
            Symbolic(
                "1 - b**2/16",
                ("b",),
                "the sphere's planar angular frequency to order b², an expression in b",
                mistakes=[
                    ("1 - b**2/4", "this is the paraboloid's ω; add the sphere's +y⁴/8 potential."),
                    ("1 - b**2/8", "this is ω²; ω ≈ 1 − (that)/2."),
                    ("1 + b**2/16", "check the sign: the sphere still slows down with amplitude."),
                    (
                        "1 - 3*b**2/16",
                        "the potential's projection is +3b³/8 on ω², which adds to −b²/2.",
                    ),
                ],
            ),  # fmt: skip
            CH[7],
            label="ex-bey-para",
            minutes=30,
            solution=lambda: _sym("1 - b**2/16"),
            catches="the paraboloid's 1 − b²/4; ω² for ω; the sign",
            mistakes=(
                (lambda: _sym("1 - b**2/4"), "paraboloid"),
                (lambda: _sym("1 - b**2/8"), "ω²"),
            ),
        ),  # fmt: skip
        _ex(
            "7.5",
            7,
            HS,
            CODE,
            "κ from a hanging weight",
            "section 1 of this notebook, 'The apparatus on the bench'",
            Function(
                kappa_rod,
                rod_cases,
                "a function kappa_from_rod(m, l, hanging_mass, deflection, g=9.81) returning κ",
                rtol=1e-12,
                mistakes=[
                    (
                        lambda m, l, hm, d, g=9.81: m * g / (hm / d * l),
                        "the force on the rod is the weight hanging_mass × g.",
                    ),
                    (
                        lambda m, l, hm, d, g=9.81: 1 / kappa_rod(m, l, hm, d, g),
                        "κ = mg/(kl), not kl/(mg).",
                    ),
                ],
            ),  # fmt: skip
            NB[7],
            minutes=10,
            solution=lambda: kappa_rod,
            catches="a mass for a force; κ upside down; an argument ignored",
            mistakes=((lambda m, l, hm, d, g=9.81: m * g / (hm / d * l), "weight"),),
        ),  # fmt: skip
        _ex(
            "7.6",
            7,
            FY,
            CODE,
            "Analyse the track",
            "section 2 of this notebook, 'The measurement'",
            Custom(measure_test, "the Modulation record returned by your measure(...)"),
            NB[7],
            minutes=15,
            solution=None,
            catches="degrees for radians; a missing t_release",
            mistakes=(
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
            ),  # fmt: skip
        ),  # fmt: skip
        _ex(
            "7.7",
            7,
            FY,
            CODE,
            "Theory in seconds",
            "section 3 of this notebook, 'Theory in seconds'",
            Custom(theory_test, "the dict returned by theory_period_s(apparatus, X0_M, Y0_M)"),
            NB[7],
            minutes=15,
            solution=None,
            catches="dimensionless periods; metres for units of l",
            mistakes=(
                ({"paper": 135.07, "slowflow": 133.11}, "dimensionless"),
                ({"paper": 31.0, "slowflow": 31.0}, "th['paper'] is off"),
                ({"paper": 42.4987, "slowflow": 43.1243}, "swapped"),
                ({"paper": 43.1243, "slowflow": 38.0}, "th['slowflow'] is off"),
            ),
        ),  # fmt: skip
        _ex(
            "7.9",
            7,
            AU,
            CODE,
            "κ from the motion",
            "section 4 of this notebook, 'Turning it around'",
            Function(
                kappa_meas,
                meas_cases,
                "a function kappa_from_measurement(mod, a, b) returning κ",
                rtol=1e-9,
                mistakes=[
                    (
                        lambda mod, a, b: 2 * mod.delta_sigma + (a**2 - b**2) / 2,
                        "check the sign of the amplitude term: κ = 2Δσ − (a² − b²)/2.",
                    ),
                    (
                        lambda mod, a, b: 4 * mod.delta_sigma - (a**2 - b**2),
                        "Δσ = (a² − b² + 2κ)/4: the 2κ is divided by 4 too.",
                    ),
                ],
            ),
            NB[7],
            minutes=15,
            solution=lambda: kappa_meas,
            catches="the sign of a² − b²; a factor 2",
            mistakes=((lambda mod, a, b: 4 * mod.delta_sigma - (a**2 - b**2), "2κ"),),
        ),  # fmt: skip
        _ex(
            "7.8",
            7,
            HS,
            MC,
            "Your uncertainty budget",
            "section 3 of this notebook and chapter 7, 'For IYPT students'",
            Choice(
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
            ),  # fmt: skip
            NB[7],
            minutes=10,
            solution="B",
            catches="l in the measured T; forgetting that κ depends on l",
            mistakes=(("A", "clock"),),
        ),  # fmt: skip
    ]


# =================================================================== chapter 8
def _ch8():
    T_s = 135.1 * math.sqrt(1.00 / G)
    omega = math.sqrt(G / 1.00)
    half = math.log(2) / (3e-4 * omega)
    tilt = STORED["synthetic_tilt_deg"] + 3.0  # the record's own tilt plus the 3° turned in
    kappa, gamma = 0.05, 0.3  # the apparatus of exercise 8.3
    rod = -(1 - gamma) * kappa  # the rod's share of T, -(1 - gamma) kappa
    return [
        _ex(
            "8.1",
            8,
            FY,
            MC,
            "How long must you film?",
            "chapter 8, 'The analysis'",
            Choice(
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
            ),  # fmt: skip
            CH[8],
            label="ex-ch8-length",
            minutes=15,
            solution="A",
            catches="guessing instead of running; trusting a value without its error bar",
            mistakes=(("C", "2Δσ"),),
        ),  # fmt: skip
        _ex(
            "8.2",
            8,
            AU,
            NUM,
            "A tilt left uncorrected",
            "chapter 8, 'The analysis'",
            Numeric(
                tilt,
                0.02,
                "one number: the total camera tilt that rotate='auto' finds, in degrees",
                mistakes=[
                    (3.0, "this is only the tilt you added; the camera was already turned."),
                    (
                        STORED["synthetic_tilt_deg"],
                        "this is the record's own tilt: did you analyse the turned data?",
                    ),
                    (
                        STORED["synthetic_tilt_deg"] - 3.0,
                        "you turned the data the other way: x' = x cos θ + y sin θ.",
                    ),
                    (math.radians(tilt), "rotation is in radians; give degrees."),
                ],
                mistake_rtol=0.08,
            ),  # fmt: skip
            CH[8],
            label="ex-ch8-tilt",
            minutes=10,
            solution=tilt,
            catches="the added 3° alone; the other sense of rotation; radians",
            mistakes=((3.0, "only the tilt you added"), (math.radians(tilt), "radians")),
        ),  # fmt: skip
        _ex(
            "8.3",
            8,
            HS,
            NUM,
            "Which model for your apparatus?",
            "chapter 8, 'An error budget'",
            Numeric(
                rod,
                0.05,
                "one number: the relative change of T, as a fraction (not in per cent)",
                mistakes=[
                    (-kappa, "this is −κ: only the rod's share 1 − γ of the mass moves T."),
                    (-gamma * kappa, "this is −γκ; the share is 1 − γ, not γ."),
                    (
                        -rod,
                        "check the sign: the rod slows the exchange, so dropping it (the 2-D "
                        "theory) makes T shorter than measured.",
                    ),
                    (100 * rod, "give a fraction, not per cent."),
                ],
            ),  # fmt: skip
            CH[8],
            label="ex-ch8-model",
            minutes=10,
            solution=rod,
            catches="−κ for −(1 − γ)κ; γ for 1 − γ; the sign; per cent",
            mistakes=((-kappa, "−κ"), (-gamma * kappa, "γκ"), (-rod, "sign")),
        ),  # fmt: skip
        _ex(
            "8.4",
            8,
            HS,
            NUM,
            "Seconds",
            "section 1 of this notebook and chapter 7, 'For IYPT students'",
            Numeric(
                T_s,
                0.005,
                "one number: T in seconds",
                mistakes=[
                    (
                        135.1 * omega,
                        "the unit of time is 1/ω_y = √(l/g): divide by ω_y, do not multiply.",
                    ),
                    (135.1 / G, "ω_y = √(g/l), not g/l."),
                ],
            ),  # fmt: skip
            NB[8],
            minutes=5,
            solution=T_s,
            catches="multiplying by ω_y; g/l for √(g/l)",
            mistakes=((135.1 * omega, "divide"),),
        ),  # fmt: skip
        _ex(
            "8.5",
            8,
            FY,
            NUM,
            "The damping's half-life",
            "section 2 of this notebook and chapter 8, 'The analysis'",
            Numeric(
                half,
                0.005,
                "one number: a time in seconds",
                mistakes=[
                    (1 / (3e-4 * omega), "this is the 1/e time; for a half, multiply by ln 2."),
                    (math.log(2) / 3e-4, "this is in units of 1/ω_y; divide by ω_y for seconds."),
                ],
            ),  # fmt: skip
            NB[8],
            minutes=10,
            solution=half,
            catches="the 1/e time for the half-life; dimensionless time",
            mistakes=((1 / (3e-4 * omega), "1/e"),),
        ),  # fmt: skip
        _ex(
            "8.6",
            8,
            AU,
            MC,
            "A period that drifts",
            "section 3 of this notebook and chapter 5's formula for Δσ",
            Choice(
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
            ),  # fmt: skip
            NB[8],
            minutes=15,
            solution="A",
            catches="noise, tilt or sampling blamed for an amplitude effect",
            mistakes=(("C", "tilt"),),
        ),  # fmt: skip
    ]


# ======================= the shown derivations (chapters 3, 5 and 7: in-page, before the notebooks)
# Each asks for one step of a derivation the chapter shows. The references are closed forms
# typed from the by-hand derivation; tests/test_exercises.py checks each against the
# package's step functions (pendulum.theory.normal_modes, multiscale_derivation,
# slowflow_derivation) and against a second route (the exact root, a root search).
def _named(text, names):
    """``text`` as SymPy with ``names`` as plain symbols (so ``gamma``, ``N`` are not functions)."""
    import sympy as sp

    return sp.sympify(text, locals={n: sp.Symbol(n) for n in names})


_ABK, _PN = ("a", "b", "kappa"), ("p", "p_0", "N", "delta")


def _derivations():
    a_pole = math.sqrt(4 * 0.01 / 7)  # 2 b^2 - a^2 - 4 kappa = 0 on b = 2a, kappa = 0.01
    return [
        _ex(
            "3.4",
            3,
            FY,
            SYM,
            "The rod's mass cancels",
            "chapter 3, 'Why the rod's mass drops out of the slow root'",
            Symbolic(
                "-(1 - kappa)",
                ("kappa", "gamma"),
                "the slow root Λ = λ²/ω_y² to first order in κ, an expression in κ (and γ)",
                mistakes=[
                    (
                        "-1 + (1 + gamma)*kappa",
                        "this is the naive root −C/B alone: add the next term −AC²/B³, "
                        "which is also of first order in κ.",
                    ),
                    (
                        "1 - kappa",
                        "this is ω_x², with the wrong sign: Λ = λ²/ω_y² = −ω², negative.",
                    ),
                    (
                        "-1 + (1 + 2*gamma)*kappa",
                        "the next term −AC²/B³ enters with a minus sign: it subtracts γκ.",
                    ),
                ],
            ),  # fmt: skip
            CH[3],
            label="ex-red-cancel",
            minutes=15,
            solution=lambda: _named("kappa - 1", ("kappa", "gamma")),
            catches="the naive root −C/B with its γ; ω² for Λ = −ω²; the correction's sign",
            mistakes=(
                (lambda: _named("-1 + (1 + gamma)*kappa", ("kappa", "gamma")), "naive root"),
                (lambda: _named("1 - kappa", ("kappa", "gamma")), "wrong sign"),
            ),
        ),  # fmt: skip
        _ex(
            "5.4",
            5,
            FY,
            SYM,
            "The side line's small denominator",
            "chapter 5, 'The ordering assumption, and where the side line's formula has a pole'",
            Symbolic(
                "(2*b**2 - a**2 - 4*kappa)/2",
                ("a", "b", "kappa"),
                "the denominator D = 1 − κ − ν² at ν = 2σ_y − σ_x, to first order in "
                "κ, a², b²: an expression in a, b, κ",
                mistakes=[
                    (
                        "2*b**2 - a**2 - 4*kappa",
                        "this is twice D: ν² ≈ 1 + κ + a²/2 − b², so check the factor 1/2.",
                    ),
                    (
                        "(a**2 - 2*b**2 + 4*kappa)/2",
                        "this is −D: the denominator is 1 − κ − ν², not ν² − (1 − κ).",
                    ),
                    (
                        "(2*b**2 - a**2 - 2*kappa)/2",
                        "the stiffness of x is 1 − κ, not 1: keep its −κ as well as the κ of ν².",
                    ),
                ],
            ),  # fmt: skip
            CH[5],
            label="ex-ms-denominator",
            minutes=15,
            solution=lambda: _named("(2*b**2 - a**2 - 4*kappa)/2", _ABK),
            catches="the factor 1/2; the sign of 1 − κ − ν²; the stiffness 1 for 1 − κ",
            mistakes=(
                (lambda: _named("2*b**2 - a**2 - 4*kappa", _ABK), "twice D"),
                (lambda: _named("(a**2 - 2*b**2 + 4*kappa)/2", _ABK), "−D"),
            ),
        ),  # fmt: skip
        _ex(
            "5.5",
            5,
            HS,
            NUM,
            "Where the depth formula has its pole",
            "chapter 5, 'The ordering assumption, and where the side line's formula has a pole'",
            Numeric(
                a_pole,
                0.002,
                "one number: the amplitude a (dimensionless) where D = 0 on b = 2a",
                mistakes=[
                    (4 * 0.01 / 7, "this is a²: take the square root."),
                    (2 * a_pole, "this is b = 2a at the pole; give a."),
                    (math.sqrt(4 * 0.01 / 3), "with b = 2a, 2b² = 8a², not 4a²."),
                    (math.sqrt(2 * 0.01 / 7), "D = 0 means 7a² = 4κ: check the factor of κ."),
                ],
                mistake_rtol=0.002,
            ),  # fmt: skip
            CH[5],
            label="ex-ms-pole",
            minutes=5,
            solution=a_pole,
            catches="a² for a; b for a; 2b² read as b²; the factor of κ",
            mistakes=((4 * 0.01 / 7, "a²"), (2 * a_pole, "b = 2a")),
        ),  # fmt: skip
        _ex(
            "7.4",
            7,
            AU,
            SYM,
            "The slow flow on the release level",
            "chapter 7, 'Deriving the slow flow: averaging, step by step'",
            Symbolic(
                "2*delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))",
                ("p", "p_0", "N", "delta"),
                "(dp/dt)² on the level H = 2δp₀, an expression in p, p_0, N, δ",
                mistakes=[
                    (
                        "delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))",
                        "this is half the expected cubic: dp/dt = −∂H/∂ψ = −½p(N − p) sin ψ; "
                        "square it with sin²ψ = u(2 − u), u = 1 − cos ψ.",
                    ),
                    (
                        "2*delta*(p - p_0)*(p*(N - p) + 2*delta*(p - p_0))",
                        "sin²ψ = 1 − cos²ψ = u(2 − u) with u = 1 − cos ψ: the u² term enters "
                        "with a minus sign.",
                    ),
                    (
                        "2*delta*(p - p_0)*p*(N - p)",
                        "this takes sin²ψ ≈ 2u with u = 1 − cos ψ; exactly, sin²ψ = u(2 − u): "
                        "keep the −u².",
                    ),
                ],
            ),  # fmt: skip
            CH[7],
            label="ex-bey-level",
            minutes=20,
            solution=lambda: _named("2*delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))", _PN),
            catches="half of ṗ²; the sign of the u² term; sin²ψ ≈ 2u",
            mistakes=(
                (lambda: _named("delta*(p - p_0)*(p*(N - p) - 2*delta*(p - p_0))", _PN), "half"),
                (lambda: _named("2*delta*(p - p_0)*p*(N - p)", _PN), "keep the −u²"),
            ),
        ),  # fmt: skip
    ]


EXERCISES = [*_ch1(), *_ch2(), *_ch3(), *_ch4(), *_ch5(), *_ch6(), *_ch7(), *_ch8(),
             *_derivations()]  # fmt: skip
