"""What the chapters' exercise modules share: the levels and kinds, the pages, the stored numbers.

Closed forms are computed in the chapter modules (with ``math``/NumPy, never with the
package function the exercise is about). Numbers that need a simulation are stored in
:data:`STORED`; ``tests/test_exercises.py`` recomputes every one of them by a second route.
"""

from __future__ import annotations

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


def sym(text, *functions):
    """``text`` as SymPy, with ``functions`` (names) as functions of t."""
    import sympy as sp

    loc = {"t": sp.Symbol("t"), **{f: sp.Function(f) for f in functions}}
    return sp.sympify(text, locals=loc)


def named(text, names):
    """``text`` as SymPy with ``names`` as plain symbols (so ``gamma``, ``N`` are not functions)."""
    import sympy as sp

    return sp.sympify(text, locals={n: sp.Symbol(n) for n in names})


ABK, PN = ("a", "b", "kappa"), ("p", "p_0", "N", "delta")
