"""Chapter 2's exercises (the Lagrangian): the in-page ones and notebook 2's."""

from __future__ import annotations

import numpy as np

from .common import AU, CH, CODE, FY, HS, MC, NB, NUM, SYM, G, sym
from .exercise import Exercise
from .kinds import Choice, Function, Mistake, Numeric, Symbolic


def exercises() -> list[Exercise]:
    """Chapter 2's exercises, in its pages and in its exercise notebook."""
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

    # likely mistakes: each stated once, named by the check and tried by the tests
    # 2.1
    kappa_upside_down = Mistake(
        (np.nan, 1 / kappa), "κ = mg/(kl), not kl/(mg): it is small for a stiff rod."
    )
    cm_as_metres = Mistake((0.5 / 1.0, np.nan), "k = F/X with X in metres (1 cm = 0.01 m).")
    # 2.2
    gravity_sign = Mistake(
        "m*l**2*theta_d2 - m*g*l*sin(theta)",
        "the gravity term has the wrong sign: it must pull θ back to 0. "
        "Check the sign of the potential in L = T − V.",
    )
    # 2.3
    quartic_coefficient = Mistake(
        "r**4/4", "check the coefficient: √(1 − u) = 1 − u/2 − u²/8 − …, with u = r²."
    )
    quartic_sign = Mistake(
        "-r**4/8", "check the sign: z = 1 − √(1 − r²), and −√(1 − u) contributes +u²/8."
    )
    # 2.4
    rig_upside_down = Mistake(1 / rig_kappa, "κ = mg/(kl), not kl/(mg).")
    # 2.5
    lost_y_ydot2 = Mistake(
        "y_d2*(1 + y**2) + y",
        "d/dt [ẏ(1 + y²)] = ÿ(1 + y²) + 2yẏ², and ∂L/∂y = yẏ² − y: a yẏ² term is left.",
    )
    # 2.7
    paraboloid_energy = Mistake(
        e_para,
        "this is the paraboloid's energy: on the sphere the "
        "height is 1 − √(1 − r²), and ż = (xẋ + yẏ)/√(1 − r²).",
    )
    return [
        Exercise(
            id="2.1",
            chapter=2,
            level=HS,
            kind=NUM,
            title="How stiff is the rod?",
            where=CH[2],
            label="ex-lag-stiff",
            minutes=5,
            reread="chapter 2, 'The rod as a spring and a mass'",
            catches="κ upside down; mass for weight; the deflection in cm",
            checker=Numeric(
                (k, kappa),
                0.02,
                "a pair (k, kappa): k in N/m and κ (dimensionless)",
                mistakes=[
                    kappa_upside_down,
                    Mistake(
                        (np.nan, 0.1 / (k * 1.0)),
                        "κ = mg/(kl) needs the bob's weight mg in newtons, not its mass.",
                    ),
                    cm_as_metres,
                    Mistake((0.5 / 0.01 * 100, np.nan), cm_as_metres.message),
                ],
            ),
            solution=(k, kappa),
            mistakes=[
                ((k, 1 / kappa), kappa_upside_down.message),
                ((0.5, kappa), cm_as_metres.message),
            ],
        ),
        Exercise(
            id="2.2",
            chapter=2,
            level=FY,
            kind=SYM,
            title="The simple pendulum with SymPy",
            where=CH[2],
            label="ex-lag-simple",
            minutes=10,
            reread="chapter 2, 'The equations of motion'",
            catches="the sign of the potential; the linearised sin θ ≈ θ; a wrong derivative",
            checker=Symbolic(
                "m*l**2*theta_d2 + m*g*l*sin(theta)",
                ("m", "l", "g", "t", "theta", "theta_d1", "theta_d2"),
                "the equation of motion as an expression equal to zero (or an sp.Eq), "
                "in θ(t) and m, l, g",
                equation=True,
                state=("t", "theta", "theta_d1", "theta_d2"),
                mistakes=[
                    gravity_sign,
                    Mistake(
                        "m*l**2*theta_d2 + m*g*l*theta",
                        "this is the small-angle (linear) equation: keep sin θ.",
                    ),
                    Mistake(
                        "m*l**2*theta_d2 + m*g*l*cos(theta)", "∂/∂θ of cos θ is −sin θ, not cos θ."
                    ),
                ],
            ),
            solution=lambda: _simple_pendulum_solution(),
            mistakes=[(lambda: _simple_pendulum_solution(sign=-1), gravity_sign.message)],
        ),
        Exercise(
            id="2.3",
            chapter=2,
            level=AU,
            kind=SYM,
            title="The next term of the height",
            where=CH[2],
            label="ex-lag-quartic",
            minutes=15,
            reread="chapter 2, 'Where the nonlinear terms come from', and chapter 7, "
            "'A paraboloid, not a sphere'",
            catches="the coefficient 1/4 for 1/8; the sign; the whole series for the extra term",
            checker=Symbolic(
                "r**4/8",
                ("r",),
                "the extra dimensionless potential energy, an expression in r",
                mistakes=[
                    quartic_coefficient,
                    quartic_sign,
                    Mistake(
                        "r**2/2",
                        "r²/2 is the paraboloid's term that the paper keeps; give the next one.",
                    ),
                    Mistake(
                        "r**2/2 + r**4/8",
                        "this is the whole height to fourth order; give only the extra term.",
                    ),
                ],
            ),
            solution=lambda: sym("r**4/8"),
            mistakes=[quartic_coefficient, quartic_sign],
        ),
        Exercise(
            id="2.4",
            chapter=2,
            level=HS,
            kind=NUM,
            title="κ of a real rig",
            where=NB[2],
            minutes=5,
            reread="chapter 2, 'The rod as a spring and a mass'",
            catches="κ upside down; mass for weight; the length in cm",
            checker=Numeric(
                rig_kappa,
                0.01,
                "one number: κ (dimensionless)",
                mistakes=[
                    rig_upside_down,
                    Mistake(0.25 / (300 * 0.8), "κ = mg/(kl): multiply the mass by g."),
                    Mistake(rig_kappa / 80, "the length in metres, not centimetres."),
                ],
            ),
            solution=rig_kappa,
            mistakes=[rig_upside_down],
        ),
        Exercise(
            id="2.5",
            chapter=2,
            level=FY,
            kind=SYM,
            title="Euler–Lagrange on the paraboloid",
            where=NB[2],
            minutes=15,
            reread="chapter 2, 'The equations of motion'",
            catches="a forgotten term of d/dt ∂L/∂ẏ or of ∂L/∂y; the linear equation",
            checker=Symbolic(
                "y_d2*(1 + y**2) + y*y_d1**2 + y",
                ("t", "y", "y_d1", "y_d2"),
                "the equation of motion as an expression equal to zero (or an sp.Eq), in y(t)",
                equation=True,
                state=("t", "y", "y_d1", "y_d2"),
                mistakes=[
                    lost_y_ydot2,
                    Mistake(
                        "y_d2*(1 + y**2) + 2*y*y_d1**2 + y",
                        "∂L/∂y has a yẏ² term too; it cancels half of the 2yẏ².",
                    ),
                    Mistake(
                        "y_d2 + y", "this is the linear oscillator; keep the terms from ẏ²y²/2."
                    ),
                ],
            ),
            solution=lambda: sym(
                "Derivative(y(t), t, 2)*(1 + y(t)**2) + y(t)*Derivative(y(t), t)**2 + y(t)", "y"
            ),
            mistakes=[
                (
                    lambda: sym("Derivative(y(t), t, 2)*(1 + y(t)**2) + y(t)", "y"),
                    lost_y_ydot2.message,
                )
            ],
        ),
        Exercise(
            id="2.6",
            chapter=2,
            level=AU,
            kind=MC,
            title="Why large swings on a sphere slow down less",
            where=NB[2],
            minutes=10,
            reread="chapter 7, 'A paraboloid, not a sphere'",
            catches="the kinetic-energy explanation (wrong at O(a²)); which surface is steeper",
            checker=Choice(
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
            ),
            solution="A",
            mistakes=["B"],
        ),
        Exercise(
            id="2.7",
            chapter=2,
            level=AU,
            kind=CODE,
            title="The energy on the sphere",
            where=NB[2],
            minutes=20,
            reread="chapter 7, 'A paraboloid, not a sphere', and this notebook's "
            "'Sphere against paraboloid'",
            catches="the paraboloid's energy; the 1/(1 − r²) of ż²; the potential r²/2",
            checker=Function(
                e_sphere,
                sphere_cases,
                "a function energy_sphere(x, y, vx, vy, kappa) returning E = T + V for arrays",
                array=True,
                rtol=1e-12,
                mistakes=[
                    paraboloid_energy,
                    Mistake(
                        lambda x, y, vx, vy, k: (
                            e_para(x, y, vx, vy, k)
                            - 0.5 * (x**2 + y**2)
                            + 1
                            - np.sqrt(1 - x**2 - y**2)
                        ),
                        "the kinetic term: ż = (xẋ + yẏ)/√(1 − r²), so ż²/2 has a 1/(1 − r²).",
                    ),
                    Mistake(
                        lambda x, y, vx, vy, k: (
                            e_sphere(x, y, vx, vy, k)
                            - 0.5 * (x * vx + y * vy) ** 2 / (1 - x**2 - y**2)
                            + 0.5 * (x * vx + y * vy) ** 2
                        ),
                        "the potential: the height on the sphere is 1 − √(1 − r²), not r²/2.",
                    ),
                ],
            ),
            solution=lambda: e_sphere,
            mistakes=[paraboloid_energy],
        ),
    ]


def _simple_pendulum_solution(sign=1):
    import sympy as sp

    t, m, l, g = sp.symbols("t m l g", positive=True)
    th = sp.Function("theta")(t)
    L = m * l**2 * sp.diff(th, t) ** 2 / 2 + sign * m * g * l * sp.cos(th)
    return sp.Eq(sp.diff(sp.diff(L, sp.diff(th, t)), t) - sp.diff(L, th), 0)
