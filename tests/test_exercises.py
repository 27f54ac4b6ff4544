"""pendulum.exercises: every solution passes its check, every likely mistake is caught.

Reference values that need a simulation are stored in the registry; here each is
recomputed by a second route (a fresh simulation, a root search, a closed form).
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import pendulum
from pendulum import data, exercises
from pendulum.exercises import LEVELS, kinds, registry

ROOT = Path(__file__).resolve().parents[1]
CATALOG = exercises.catalog()
IDS = [row["id"] for row in CATALOG]


def _solution(ex):
    sol = ex._solution
    if callable(sol) and getattr(sol, "__name__", "") == "<lambda>":
        return sol()
    return sol


def _answer(value):
    return value() if callable(value) and getattr(value, "__name__", "") == "<lambda>" and (
        value.__code__.co_argcount == 0
    ) else value  # fmt: skip


# ------------------------------------------------------------------ the catalog
def test_catalog_covers_the_course():
    assert len(CATALOG) >= 36
    assert len(set(IDS)) == len(IDS)
    for row in CATALOG:
        assert set(row) >= {"id", "chapter", "level", "kind", "title"}
        assert row["level"] in LEVELS and row["kind"] in exercises.KINDS
        assert "(" not in row["title"], "titles without parentheses (they nest in the book)"
    for chapter in range(1, 9):
        levels = {r["level"] for r in CATALOG if r["chapter"] == chapter}
        assert levels == set(LEVELS), (chapter, levels)
        numbers = [int(r["id"].split(".")[1]) for r in CATALOG if r["chapter"] == chapter]
        assert numbers == list(range(1, 1 + len(numbers))), (chapter, numbers)
    assert sum(r["kind"] == "code" for r in CATALOG) >= 5


def test_every_exercise_sits_on_its_page_with_a_check():
    """Each id is checked on the page the registry names; no page checks an unknown id."""
    pages = {}
    for row in CATALOG:
        where = ROOT / row["where"]
        path = where.with_suffix(".md") if where.with_suffix(".md").exists() else None
        path = path or where.with_suffix(".ipynb")
        assert path.exists(), path
        text = pages.setdefault(path, path.read_text())
        assert f'exercises.check(\\"{row["id"]}\\"' in text or (
            f'exercises.check("{row["id"]}"' in text
        ), f"{row['id']} not checked in {path.name}"  # fmt: skip
    for path, text in pages.items():
        found = set(re.findall(r'exercises\.check\(\\?"(\d+\.\d+)\\?"', text))
        assert found <= set(IDS), (path.name, found - set(IDS))


def test_chapter_exercise_directives_are_registered():
    """Every {exercise} in a chapter's Exercises section has a registry entry with its label."""
    labels = {exercises.get(i).label: i for i in IDS if exercises.get(i).label}
    for row in CATALOG:
        ex = exercises.get(row["id"])
        if ex.where.startswith("book/0") and not ex.where.startswith("book/exercises"):
            assert ex.label, ex.id
    for path in sorted((ROOT / "book").glob("0[1-8]_*.md")):
        text = path.read_text()
        section = text[text.index("\n## Exercises\n") :]
        found = re.findall(r"^:label: (ex-[\w-]+)$", section, re.MULTILINE)
        assert found, path.name
        for label in found:
            assert label in labels, (path.name, label)
            assert labels[label].split(".")[0] == str(int(path.name[:2]))
        titles = re.findall(r"^```\{exercise\} (.+)$", section, re.MULTILINE)
        assert titles and all("(" not in t for t in titles), titles


def test_unknown_ids_and_placeholders():
    with pytest.raises(ValueError, match=r"exercise_id must be one of .*1\.1"):
        exercises.check("11", 1.0)
    with pytest.raises(NotImplementedError, match="Exercise 1.1"):
        exercises.check("1.1", ...)
    with pytest.raises(ValueError, match="multiple-choice"):
        exercises.options("1.1")
    assert (
        "A." in repr(exercises.options("1.3")) and "<ul" in exercises.options("1.3")._repr_html_()
    )


def test_importing_exercises_does_not_import_sympy():
    """The registry and catalog() need no SymPy (only a symbolic check imports it)."""
    code = (
        "import sys, pendulum; before = 'sympy' in sys.modules; import pendulum.exercises; "
        "pendulum.exercises.catalog(); print(before or 'sympy' not in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "True"


# ------------------------------------------------------------- right answers
@pytest.mark.parametrize("exercise_id", IDS)
def test_solution_passes(exercise_id, capsys, custom_answers):
    ex = exercises.get(exercise_id)
    answer = custom_answers.get(exercise_id, _solution(ex))
    assert answer is not None, f"{exercise_id}: no solution to test"
    exercises.check(exercise_id, answer)
    assert capsys.readouterr().out == f"✓ Exercise {exercise_id}: correct\n"


@pytest.fixture(scope="module")
def custom_answers():
    """Right answers that need a computation (the exercises whose answer is a record)."""
    from pendulum import lab, multiscale, slowflow

    out = {}
    # 5.6: period_table([0.01, 0.05], 0.03, 0.06), written here independently
    ks = np.array([0.01, 0.05])
    num = [pendulum.modulation(pendulum.simulate(k, 0.03, 0.06, t_max=6 * 720 / (k / 0.01))).period
           for k in ks]  # fmt: skip
    out["5.8"] = {
        "kappa": ks,
        "numerics": np.array(num),
        "paper": np.array([multiscale.predict(k, 0.03, 0.06).period for k in ks]),
        "slowflow": np.array([slowflow.predict(k, 0.03, 0.06).period for k in ks]),
    }
    track = lab.load_csv(data.path("synthetic_tracker.txt"))
    out["7.6"] = lab.analyse(
        track.t, track.x, track.y, length=1.0, g=9.81, rotate=math.radians(2.0), t_release=-1.5
    )
    rig = pendulum.Params(l=1.0, m=0.25, k=0.1 * 9.81 / 0.02, M_star=0.025)
    out["7.7"] = {
        "paper": rig.seconds(multiscale.predict(rig.kappa, 0.05, 0.10).period),
        "slowflow": rig.seconds(slowflow.predict(rig.kappa, 0.05, 0.10).period),
    }
    return out


# ------------------------------------------------------------- wrong answers
def _expected_strings(ex) -> list[str]:
    """How the expected value could show up in a message."""
    chk = ex._checker
    out = []
    if isinstance(chk, kinds.Numeric):
        for v in np.ravel(chk.value):
            if v == 0 or (abs(v) < 10 and float(v).is_integer()):
                continue
            out += [f"{v:.3g}", f"{v:.4g}", f"{abs(v):.3g}"]
            if abs(v) >= 10:
                out.append(f"{v:.0f}")
    elif isinstance(chk, kinds.Symbolic):
        import sympy as sp

        ref = chk._sym(chk.reference)
        out += [chk.reference.replace(" ", ""), str(ref), sp.pretty(ref, use_unicode=True)]
    elif isinstance(chk, kinds.Choice):
        out += [f"option {chk.correct}", chk.options[chk.correct][:40]]
    return [s for s in out if len(s.replace(".", "").replace("-", "")) >= 2]


def _rejected(ex, answer) -> str:
    with pytest.raises(AssertionError) as info:
        exercises.check(ex.id, answer)
    message = str(info.value)
    assert message.startswith(f"Exercise {ex.id}, not yet: ") and "Reread " in message
    for s in _expected_strings(ex):
        assert s not in message, f"{ex.id}: the message gives the expected value away ({s})"
    return message


@pytest.mark.parametrize("exercise_id", IDS)
def test_none_nan_and_wrong_types_are_rejected(exercise_id):
    ex = exercises.get(exercise_id)
    for answer in (None, float("nan"), np.array([np.nan, np.nan]), "42", {"a": 1}, True):
        if ex.kind == "multiple choice" and isinstance(answer, str):
            continue  # a string: checked below as an unknown letter
        _rejected(ex, answer)
    if ex.kind == "multiple choice":
        assert "one letter" in _rejected(ex, "Z")
        assert "one letter" in _rejected(ex, 1)
    if isinstance(ex._checker, kinds.Numeric):
        shape = ex._checker.shape
        msg = _rejected(ex, np.zeros(shape + (2,)))
        assert "shape" in msg
        assert "NaN" in _rejected(ex, np.full(shape, np.inf))
    if isinstance(ex._checker, kinds.Function):
        assert "function" in _rejected(ex, 1.0)
        nan_fn = _rejected(ex, lambda *a, **k: float("nan"))
        assert "NaN" in nan_fn or "wrong result" in nan_fn or "shape" in nan_fn

        def broken(*a, **k):
            raise ZeroDivisionError("division by zero")

        assert "ZeroDivisionError" in _rejected(ex, broken)


@pytest.mark.parametrize("exercise_id", IDS)
def test_likely_mistakes_are_named(exercise_id):
    ex = exercises.get(exercise_id)
    assert ex._mistakes, f"{exercise_id}: no likely mistake to test"
    for answer, words in ex._mistakes:
        msg = _rejected(ex, _answer(answer))
        assert words in msg, f"{exercise_id}: expected the note {words!r} in {msg!r}"


def test_a_stub_is_not_a_wrong_answer():
    def stub(*args, **kwargs):
        raise NotImplementedError("Exercise 1.4: return x0 cos(omega_x t) ...")

    with pytest.raises(NotImplementedError, match="Exercise 1.4"):
        exercises.check("1.4", stub)


def test_symbolic_answers_in_any_form():
    import sympy as sp

    r = sp.Symbol("r", positive=True)
    exercises.check("2.3", sp.Rational(1, 8) * r**4)
    exercises.check("2.3", (r**2) ** 2 / 8)
    b = sp.Symbol("b", real=True)
    exercises.check("7.3", sp.sqrt(1 - b**2 / 8).series(b, 0, 3).removeO())
    t, m, g, l = sp.symbols("t m g l")
    th = sp.Function("theta")(t)
    eq = sp.Eq(sp.diff(th, t, 2), -g / l * sp.sin(th))  # divided by m l^2, rearranged
    exercises.check("2.2", eq)
    exercises.check("5.2", t * sp.sin(t) / 2 + 3 * sp.cos(t))  # plus a homogeneous solution
    with pytest.raises(AssertionError, match="uses x"):
        exercises.check("2.3", sp.Symbol("x") ** 4 / 8)


# ------------------------------------------- stored references, recomputed here
S = registry.STORED


def _T(kappa, x0, y0, t_max, **kw):
    return pendulum.modulation(pendulum.simulate(kappa, x0, y0, t_max=t_max, **kw))


def test_stored_periods_by_fresh_simulations():
    assert math.isclose(_T(0.02, 0.05, 0.1, 6000).period, S["T_0.02_0.05_0.1"], rel_tol=1e-4)
    assert math.isclose(_T(0.01, 0.03, 0.06, 6000).period, S["T_0.01_0.03_0.06"], rel_tol=1e-4)
    ds = _T(0.05125, 0.03, 0.06, 3000).delta_sigma
    assert math.isclose(ds, S["ds_0.05125_0.03_0.06"], rel_tol=1e-4)
    sweep = [_T(0.01, a, 2 * a, 8000).delta_sigma for a in np.linspace(0.01, 0.06, 6)]
    assert np.allclose(sweep, S["ds_alpha_sweep"], rtol=1e-4)


def test_stored_rod_error_by_two_models():
    red = _T(0.02, 0.04, 0.08, 4000).period
    rod = _T(0.02, 0.04, 0.08, 4000, model="rod", gamma=0.1).period
    assert math.isclose(abs(red / rod - 1), S["rod_error_0.02"], rel_tol=1e-3)
    assert 0.7 < S["rod_error_0.02"] / (0.9 * 0.02) < 1.3  # the estimate (1 - gamma) kappa


def test_stored_rig_periods_by_the_exact_model():
    rig = pendulum.Params(l=0.80, m=0.25, k=300.0, M_star=0.015)
    short = pendulum.Params(l=0.40, m=0.25, k=300.0, M_star=0.015)
    x0, y0 = 0.05 / 0.80, 0.10 / 0.80
    T_rig = _T(rig.kappa, x0, y0, 8000, model="exact", gamma=rig.gamma).period
    T_short = _T(short.kappa, x0, y0, 8000, model="exact", gamma=short.gamma).period
    assert math.isclose(rig.seconds(T_rig), S["T_s_rig"], rel_tol=1e-3)
    assert math.isclose(short.seconds(T_short), S["T_s_short_rig"], rel_tol=1e-3)
    assert math.isclose(T_short, S["T_short_rig"], rel_tol=1e-3)
    # independent of Params: T in seconds is T / sqrt(g / l)
    assert math.isclose(S["T_s_short_rig"], S["T_short_rig"] / math.sqrt(9.81 / 0.40), rel_tol=2e-3)


def test_stored_alpha_by_root_search_and_simulation():
    from scipy.optimize import brentq

    from pendulum import slowflow

    alpha = brentq(lambda a: slowflow.predict(0.002, a, 2 * a).period - 2000, 0.01, 0.2)
    assert math.isclose(alpha, S["alpha_2000"], rel_tol=1e-5)
    alpha1 = brentq(lambda a: slowflow.predict(0.002, a, a).period - 2000, 0.01, 0.3)
    assert math.isclose(alpha1, S["alpha_2000_y0_alpha"], rel_tol=1e-5)
    assert abs(_T(0.002, alpha, 2 * alpha, 20_000).period / 2000 - 1) < 0.02


def test_stored_roots_and_the_papers_period():
    from pendulum import multiscale

    roots = multiscale.amplitude_roots(0.01, 0.04, 0.08)
    for stored in (S["root_0.01_0.04_0.08"], *S["other_roots_0.01_0.04_0.08"]):
        assert any(np.allclose(stored, r, rtol=1e-5) for r in roots), stored
    a, b = S["root_0.01_0.04_0.08"]
    assert np.allclose((a, b), multiscale.amplitudes(0.01, 0.04, 0.08), rtol=1e-5)
    closed = 4 * math.pi / (a * a - b * b + 2 * 0.01)  # the paper's Eq. (40) by hand
    assert math.isclose(closed, S["T_paper_0.01_0.04_0.08"], rel_tol=1e-5)
    # the physical root is the one whose T is nearest the numerics
    T_num = _T(0.01, 0.04, 0.08, 8000).period
    periods = [4 * math.pi / abs(x * x - y * y + 0.02) for x, y in roots]
    assert np.allclose(roots[int(np.argmin(np.abs(np.array(periods) - T_num)))], (a, b))


def test_stored_tilt_is_the_synthetic_records_truth():
    """8.2's reference: the tilt the generator wrote into the record, and analyse finds it."""
    import json

    from pendulum import lab

    path = data.path("synthetic_tracker.txt")
    line = next(x for x in path.read_text().splitlines() if x.startswith("# truth: "))
    truth = json.loads(line.removeprefix("# truth: "))
    assert math.isclose(math.degrees(truth["rotate"]), S["synthetic_tilt_deg"], rel_tol=1e-9)
    track = lab.load_csv(path)
    found = lab.analyse(track.t, track.x, track.y, length=1.0, windows=0)
    assert abs(math.degrees(found.rotation) - S["synthetic_tilt_deg"]) < 0.1


def test_closed_form_references():
    """A few reference values against their textbook form, computed another way."""
    e = {ex.id: ex for ex in map(exercises.get, IDS)}
    assert math.isclose(float(e["1.1"]._checker.value), 200 * math.pi, rel_tol=1e-9)
    w = np.sort(np.sqrt(-np.roots([0.1, 1 / 0.01 + 1 + 0.1, 1 / 0.01])))
    assert np.allclose(e["3.2"]._checker.value, w, rtol=1e-10)
    # RK4 on x'' = -x: the drift from a direct RK4 loop
    s, h = np.array([1.0, 0.0]), 0.1
    for _ in range(1000):
        k1 = np.array([s[1], -s[0]])
        k2 = np.array([s[1] + h / 2 * k1[1], -(s[0] + h / 2 * k1[0])])
        k3 = np.array([s[1] + h / 2 * k2[1], -(s[0] + h / 2 * k2[0])])
        k4 = np.array([s[1] + h * k3[1], -(s[0] + h * k3[0])])
        s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    assert math.isclose(s @ s - 1, float(e["4.5"]._checker.value), rel_tol=1e-6)
    from scipy.optimize import brentq

    k5 = brentq(lambda k: (1 - k / 2 - math.sqrt(1 - k)) / (k / 2) - 0.05, 0.01, 0.9)
    assert math.isclose(k5, float(e["6.5"]._checker.value), rel_tol=1e-9)
    assert math.isclose(float(e["2.4"]._checker.value), 0.25 * 9.81 / 240, rel_tol=1e-12)


def test_energy_references_are_conserved_by_the_models():
    """The closed-form energies of 1.5 and 2.7 stay constant along the package's own runs."""
    for eid, model in (("1.5", "reduced"), ("2.7", "sphere")):
        ref = exercises.get(eid)._checker.reference
        run = pendulum.simulate(0.02, 0.1, 0.2, t_max=500, model=model)
        E = ref(run.x, run.y, run.vx, run.vy, 0.02)
        assert np.max(np.abs(E - E[0])) / E[0] < 1e-9, eid


def test_departure_reference_on_a_real_run():
    """1.6's synthetic cases aside, its definition matches the notebook's reading."""
    ref = exercises.get("1.6")._checker.reference
    run = SimpleNamespace(
        t=np.linspace(0, 100, 1001), kappa=0.05, x0=0.05, y0=0.1, rate=2e-3, dt=0.1
    )
    assert math.isclose(ref(run, 0.1), 50.0)


def test_derivation_exercise_references_match_the_package_steps():
    """3.4, 5.4, 5.5, 7.4: the typed references are the package's derivation steps, and a
    second route (the exact root, a root search) agrees."""
    import sympy as sp
    from scipy.optimize import brentq

    from pendulum.theory import normal_modes as nm
    from pendulum.theory.multiscale import steps as msd
    from pendulum.theory.slowflow import derivation as sfd

    def ref(eid):
        chk = exercises.get(eid)._checker
        return chk._sym(chk.reference), chk

    # 3.4: the first-order slow root, and the naive mistake is the package's naive step
    r37, c37 = ref("3.4")
    assert sp.simplify(kinds._plain(nm.slow_root(order=1), c37.names, "") - r37) == 0
    naive = kinds._plain(nm.naive_slow_root(order=1), c37.names, "")
    assert sp.simplify(naive - c37._sym(c37.mistakes[0][0])) == 0
    # ... and the exact small root of gamma kappa L^2 + (1 + (1 + gamma) kappa) L + 1 = 0
    k, g = sp.symbols("kappa gamma", positive=True)
    Bq = 1 + (1 + g) * k
    exact = (-Bq + sp.sqrt(Bq**2 - 4 * g * k)) / (2 * g * k)
    first = sp.series(exact, k, 0, 2).removeO()
    assert sp.simplify(kinds._plain(first, c37.names, "") - r37) == 0
    # 5.4: the side line's first-order denominator
    r59, c59 = ref("5.4")
    d = kinds._plain(msd.side_line_denominator("x")["first_order"], c59.names, "")
    assert sp.simplify(d - r59) == 0
    # 5.5: the pole by a root search on the package's denominator, and depth_pole
    a_, b_, k_ = sp.symbols("a b kappa")
    f = sp.lambdify(a_, r59.subs({b_: 2 * a_, k_: 0.01}))
    a_root = brentq(f, 0.01, 0.5)
    value = float(exercises.get("5.5")._checker.value)
    assert math.isclose(a_root, value, rel_tol=1e-9)
    assert math.isclose(float(msd.depth_pole(2).subs(msd.kappa, 0.01)), value, rel_tol=1e-12)
    # 7.4: (dp/dt)^2 on the release level, the package's cubic with its roots p1, p2
    r79, c79 = ref("7.4")
    pv = sfd.p_velocity_squared()
    assert sp.simplify(kinds._plain(pv, c79.names, "") - r79) == 0
    # ... and (dH/dpsi)^2 along a level, at a point: H(p, psi) = 2 delta p0 fixes cos(psi)
    H = sfd.hamiltonian_p_psi()
    vals = {sfd.delta: 0.004, sfd.N: 0.05, sfd.p: 0.02}
    psi0 = 1.1
    p0_val = float((H.subs(vals).subs(sfd.psi, psi0)) / (2 * 0.004))
    dH = float(sp.diff(H, sfd.psi).subs(vals).subs(sfd.psi, psi0))
    here = {sp.Symbol("delta"): 0.004, sp.Symbol("N"): 0.05, sp.Symbol("p"): 0.02,
            sp.Symbol("p_0"): p0_val}  # fmt: skip
    assert math.isclose(float(r79.subs(here)), dH**2, rel_tol=1e-9)


# ------------------------------------------- fair checks (issue: checks that are unfair)
def _message(exercise_id, answer) -> str:
    return _rejected(exercises.get(exercise_id), answer)


def test_sympy_numbers_are_numbers():
    """A right number written in SymPy passes in three forms; its mistakes keep their notes."""
    import sympy as sp

    for answer in (sp.sqrt(7) / 35, sp.Float(0.0756), sp.sqrt(sp.Rational(4, 700))):
        exercises.check("5.5", answer)  # a = sqrt(4 kappa / 7) at kappa = 0.01
    for answer in (200 * sp.pi, sp.N(200 * sp.pi), 2 * sp.pi / sp.Rational(1, 100)):
        exercises.check("1.1", answer)
    k = sp.Symbol("kappa")
    exercises.check("5.5", sp.sqrt(4 * k / 7).subs(k, sp.Rational(1, 100)))
    exercises.check("2.1", (sp.Integer(50), sp.Float(0.0196)))  # a pair, each a SymPy number
    assert "a²" in _message("5.5", sp.Rational(4, 700))
    assert "half a beat" in _message("1.1", 100 * sp.pi)
    msg = _message("5.5", sp.sqrt(4 * k / 7))
    assert "still holds kappa" in msg and ".subs" in msg


def test_truncated_series_keep_their_order_term():
    """An expression with O(...) is judged without it (no PrintMethodNotImplementedError)."""
    import sympy as sp

    r = sp.Symbol("r", positive=True)
    z = 1 - sp.sqrt(1 - r**2)
    for answer in (z.series(r, 0, 6) - r**2 / 2, sp.series(z - r**2 / 2, r, 0, 6),
                   (z.series(r, 0, 6) - r**2 / 2).removeO()):  # fmt: skip
        exercises.check("2.3", answer)
    assert "whole height" in _message("2.3", z.series(r, 0, 6))
    assert "coefficient" in _message("2.3", r**4 / 4 + sp.O(r**6))
    b = sp.Symbol("b")
    exercises.check("7.3", sp.sqrt(1 - b**2 / 8).series(b, 0, 3))
    assert "ω²" in _message("7.3", (1 - b**2 / 8 + sp.O(b**4)))
    kappa, gamma = sp.symbols("kappa gamma", positive=True)
    exercises.check("3.4", (kappa - 1 + sp.O(kappa**2)))
    a_, b_ = sp.symbols("a b")
    exercises.check("5.4", (2 * b_**2 - a_**2 - 4 * kappa) / 2 + sp.O(kappa**2))


def test_equations_of_motion_in_every_equivalent_form():
    """2.2 and 2.5: solved for the highest derivative, multiplied by a nonzero factor, both
    sides of an Eq; and forms right only for positive values are refused."""
    import sympy as sp

    t = sp.Symbol("t")
    m, l, g = sp.symbols("m l g", positive=True)
    th = sp.Function("theta")(t)
    dd = sp.diff(th, t, 2)
    for answer in (
        sp.Eq(dd, -g / l * sp.sin(th)),
        -(m * l**2 * dd + m * g * l * sp.sin(th)) / (m * l**2),
        sp.Eq(m * l**2 * dd, -m * g * l * sp.sin(th)),
        (dd + g / l * sp.sin(th)) * (2 + sp.cos(th)),  # a factor that depends on the state
    ):
        exercises.check("2.2", answer)
    assert "sign" in _message("2.2", sp.Eq(dd, g / l * sp.sin(th)))
    assert "small-angle" in _message("2.2", dd + g / l * th)
    for wrong in (dd + g / l * sp.sin(sp.Abs(th)), dd + g / l * sp.sqrt(sp.sin(th) ** 2),
                  (dd + g / l * sp.sin(th)) * dd):  # fmt: skip
        assert "not equal" in _message("2.2", wrong)

    y = sp.Function("y")(t)
    yd, ydd = sp.diff(y, t), sp.diff(y, t, 2)
    for answer in (
        sp.Eq(ydd, -(y * yd**2 + y) / (1 + y**2)),
        ydd * (1 + y**2) + y * yd**2 + y,
        sp.Eq(ydd + y**2 * ydd, -y - y * yd**2),
    ):
        exercises.check("2.5", answer)
    assert "not equal" in _message("2.5", ydd * (1 + y**2) + sp.Abs(y) * yd**2 + y)
    assert "yẏ²" in _message("2.5", sp.Eq(ydd, -y / (1 + y**2)))
    assert "linear oscillator" in _message("2.5", ydd + y)


def test_structured_answers_compare_every_entry(custom_answers):
    """7.7 and 5.8: each entry against its reference; lists refused where arrays are needed."""
    right = custom_answers["7.7"]
    for answer in (right, {k: np.float64(v) for k, v in right.items()},
                   {k: np.array(round(v, 3)) for k, v in right.items()}):  # fmt: skip
        exercises.check("7.7", answer)
    assert "th['paper'] is off" in _message("7.7", {"paper": 31, "slowflow": 31})
    assert "th['slowflow'] is off" in _message("7.7", {**right, "slowflow": 31.0})
    assert "swapped" in _message("7.7", {"paper": right["slowflow"], "slowflow": right["paper"]})
    table = custom_answers["5.8"]
    for answer in (table, {k: v.copy() for k, v in table.items()},
                   {k: np.asarray(v, dtype=np.float32) for k, v in table.items()}):  # fmt: skip
        exercises.check("5.8", answer)
    for column in ("numerics", "paper", "slowflow"):
        broken = {k: v.copy() for k, v in table.items()}
        broken[column][1] = 1.0
        assert "at kappa = 0.05 is off" in _message("5.8", broken), column
    lists = {k: list(v) for k, v in table.items()}
    assert "NumPy array" in _message("5.8", lists)
    # a function whose result the next cell computes with must return an array
    energy = exercises.get("1.5")._checker.reference
    assert "NumPy array" in _message("1.5", lambda *args: list(energy(*args)))


def test_ids_must_be_strings():
    """check(5.10, ...) would check 5.1 (5.10 == 5.1): numbers are refused."""
    exercises.check("5.10", "A")
    for bad in (5.10, 5.1, 5, None):
        with pytest.raises(ValueError, match=r'exercise_id must be a string such as "4\.2"'):
            exercises.check(bad, "A")
    with pytest.raises(ValueError, match=r"5\.1 and 5\.10 are the same float"):
        exercises.get(5.10)


def test_messages_read_well():
    """No "got a int", no shape said twice."""
    assert "got an int" in _message("1.3", 1)
    assert "got a float" in _message("1.3", 1.5)
    msg = _message("1.5", lambda x, y, vx, vy, kappa: np.zeros((2,) + np.shape(x)))
    assert msg.count("shape") == 2 and "returned shape (2, 50)" in msg and "(shape (50,))" in msg
    assert "got a SymPy expression" in _message("1.3", __import__("sympy").Symbol("A"))


def test_wrong_answers_show_the_message_without_the_packages_frames(capsys):
    """In IPython (Jupyter) a wrong answer shows its message alone."""
    from IPython.core.interactiveshell import InteractiveShell

    shell = InteractiveShell.instance()
    try:
        shell.run_cell("from pendulum import exercises\nexercises.check('1.1', 314.2)")
        shell.run_cell("exercises.check('1.1', ...)")
        shell.run_cell("exercises.check(5.10, 'A')")
        out = capsys.readouterr().out
        shell.run_cell(
            "def stub(*args):\n    raise NotImplementedError('Exercise 1.5: E = T + V')\n"
            "exercises.check('1.5', stub)"
        )
        stub = capsys.readouterr().out
    finally:
        InteractiveShell.clear_instance()
    assert "Exercise 1.1, not yet: this is π/Δω" in out
    assert "replace ... by your answer" in out and "must be a string" in out
    assert "pendulum/exercises" not in out and "kinds.py" not in out and "Traceback" not in out
    # a stub of the student's own: its frame is shown, the package's three are skipped
    assert "Exercise 1.5: E = T + V" in stub and "skipping hidden 3 frame" in stub
    assert "kinds.py" not in stub and "pendulum/exercises" not in stub
    error = pytest.raises(AssertionError, exercises.check, "1.1", 314.2).value
    assert len(error._render_traceback_()) == 1


def test_nothing_public_hands_out_a_reference():
    """The repr of an Exercise, of its check and of its options shows no reference value."""
    for eid in ("5.6", "1.3", "2.3", "1.4", "7.7"):
        ex = exercises.get(eid)
        text = repr(ex) + repr(ex._checker) + str(exercises.catalog())
        for s in _expected_strings(ex):
            assert s not in text, (eid, s)
        assert "solution=" not in repr(ex) and "correct=" not in repr(ex)
        public = [n for n in dir(ex) if not n.startswith("_")]
        assert not {"checker", "solution", "mistakes"} & set(public), public
    assert "704" not in repr(exercises.get("5.6")) and "704" not in repr(
        exercises.get("5.6")._checker
    )
    opts = exercises.options("1.3")
    assert not [n for n in vars(opts) if n not in ("id", "options")]


def test_student_functions_run_with_a_time_limit(monkeypatch):
    import time

    checker = exercises.get("1.5")._checker
    monkeypatch.setattr(checker, "time_limit", 0.5)

    def endless(*args):
        while True:
            try:
                time.sleep(0.01)
            except Exception:  # a student's broad except does not swallow the limit
                pass

    start = time.monotonic()
    msg = _message("1.5", endless)
    assert "more than 0.5 s" in msg and "loop" in msg
    assert time.monotonic() - start < 5
    exercises.check("1.5", checker.reference)  # the limit is lifted again


def test_stored_table_and_apparatus_periods_by_a_second_route():
    """5.8's and 7.7's stored references: the measured T by fresh simulations; the paper's T
    by Eq. (40) at the root of Eq. (41), written out here; the slow flow's T by the package
    and, independently, within 1 % of the simulations."""
    from pendulum import multiscale, slowflow
    from pendulum.studies import record_length

    for i, k in enumerate((0.01, 0.05)):
        t_slow = slowflow.period(k, 0.03, 0.06)
        T_num = _T(k, 0.03, 0.06, record_length(t_slow, k, n_periods=6)).period
        assert math.isclose(T_num, S["table_numerics_0.03_0.06"][i], rel_tol=5e-5)
        a, b = multiscale.amplitudes(k, 0.03, 0.06)
        assert math.isclose(4 * math.pi / abs(a * a - b * b + 2 * k),
                            S["table_paper_0.03_0.06"][i], rel_tol=1e-5)  # fmt: skip
        assert math.isclose(t_slow, S["table_slowflow_0.03_0.06"][i], rel_tol=1e-5)
        assert abs(S["table_slowflow_0.03_0.06"][i] / T_num - 1) < 0.01
    # notebook 7's apparatus: l = 1 m, so T in seconds is T / sqrt(g)
    rig = pendulum.Params(l=1.0, m=0.25, k=0.1 * 9.81 / 0.02, M_star=0.025)
    assert math.isclose(rig.kappa, 0.05, rel_tol=1e-12)
    a, b = multiscale.amplitudes(0.05, 0.05, 0.10)
    paper_s = 4 * math.pi / abs(a * a - b * b + 0.1) / math.sqrt(9.81)
    assert math.isclose(paper_s, S["T_s_paper_apparatus7"], rel_tol=1e-5)
    slow_s = slowflow.predict(0.05, 0.05, 0.10).period / math.sqrt(9.81)
    assert math.isclose(slow_s, S["T_s_slowflow_apparatus7"], rel_tol=1e-5)
    T_num_s = _T(0.05, 0.05, 0.10, 1200).period / math.sqrt(9.81)
    assert abs(S["T_s_slowflow_apparatus7"] / T_num_s - 1) < 0.01


def test_dropping_the_rod_makes_T_shorter():
    """8.3's sign: the 2-D sphere without the rod has a shorter T than the exact model, by
    about (1 - gamma) kappa (exercise 8.3's apparatus)."""
    sphere = _T(0.05, 0.05, 0.10, 1200, model="sphere").period
    exact = _T(0.05, 0.05, 0.10, 1200, model="exact", gamma=0.3).period
    share = sphere / exact - 1
    assert share < 0
    assert abs(share / (-(1 - 0.3) * 0.05) - 1) < 0.3
    assert "makes T shorter" in _message("8.3", -share)
