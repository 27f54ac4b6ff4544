"""The theory registry: one lookup, one interface for every theory."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from pendulum import labels, theory
from pendulum.records import Modulation, Trajectory


def test_names_are_the_registered_theories_in_order():
    assert theory.names()[:2] == ("multiscale", "slowflow")
    assert len(set(theory.names())) == len(theory.names())


@pytest.mark.parametrize("name", theory.names())
def test_each_theory_has_name_label_and_the_interface(name):
    th = theory.get(name)
    assert th.name == name
    assert th.label == labels.SOURCE_LABELS[name]
    m = th.predict(0.01, 0.03, 0.06)
    assert isinstance(m, Modulation) and m.source == name
    assert m.period is not None and m.period > 0
    t = np.linspace(0.0, 50.0, 11)
    traj = th.trajectory(0.01, 0.03, 0.06, t)
    assert isinstance(traj, Trajectory) and traj.model == name
    # Released from rest at (x0, y0): the theory's trajectory starts there.
    assert traj.x[0] == pytest.approx(0.03, rel=1e-12)
    assert traj.y[0] == pytest.approx(0.06, rel=1e-12)
    assert abs(traj.vx[0]) < 1e-12 and abs(traj.vy[0]) < 1e-12
    assert th.validity(0.01, 0.03, 0.06) is None


@pytest.mark.parametrize("name", theory.names())
def test_velocities_are_the_time_derivative_of_the_positions(name):
    th = theory.get(name)
    t = np.linspace(0.0, 20.0, 4001)
    traj = th.trajectory(0.01, 0.03, 0.06, t)
    dt = t[1] - t[0]
    # Central differences, error ~ dt^2/6 |x'''| = 1e-5 relative.
    vx = np.gradient(traj.x, dt)[2:-2]
    vy = np.gradient(traj.y, dt)[2:-2]
    assert np.max(np.abs(vx - traj.vx[2:-2])) < 1e-4 * 0.03
    assert np.max(np.abs(vy - traj.vy[2:-2])) < 1e-4 * 0.06


def test_unknown_name_lists_the_valid_names():
    with pytest.raises(ValueError) as info:
        theory.get("wkb")
    msg = str(info.value)
    assert "'wkb'" in msg
    for name in theory.names():
        assert repr(name) in msg


def test_predict_is_the_module_function():
    from pendulum import multiscale, slowflow

    assert theory.get("multiscale").predict(0.01, 0.03, 0.06) == multiscale.predict(
        0.01, 0.03, 0.06
    )
    assert theory.get("slowflow").predict(0.01, 0.03, 0.06) == slowflow.predict(0.01, 0.03, 0.06)


def test_validity_gives_a_reason_where_a_theory_has_no_answer():
    ms = theory.get("multiscale")
    # kappa = 0 with both amplitudes nonzero: the paper's expansion is resonant.
    reason = ms.validity(0.0, 0.03, 0.06)
    assert isinstance(reason, str) and "no physical root" in reason
    with pytest.raises(theory.NoPhysicalRoot):
        ms.predict(0.0, 0.03, 0.06)
    # The slow flow has an answer there (no modulation).
    sf = theory.get("slowflow")
    assert sf.validity(0.0, 0.03, 0.06) is None
    assert sf.predict(0.0, 0.03, 0.06).period is None
    for th in (ms, sf):
        assert "kappa" in th.validity(1.5, 0.03, 0.06)
        assert "rest" in th.validity(0.01, 0.0, 0.0)


def test_no_physical_root_is_one_class_everywhere():
    import pendulum
    from pendulum import multiscale

    assert theory.NoPhysicalRoot is multiscale.NoPhysicalRoot is pendulum.NoPhysicalRoot
    assert issubclass(theory.NoPhysicalRoot, ValueError)


def _run(code: str) -> str:
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    )
    return out.stdout.strip()


def test_numeric_theories_work_without_sympy():
    """With SymPy made unimportable, the numbers of both theories still work."""
    code = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name == 'sympy' or name.startswith('sympy.'):\n"
        "            raise ImportError('sympy blocked')\n"
        "sys.meta_path.insert(0, Block())\n"
        "import pendulum.multiscale as ms, pendulum.slowflow as sf\n"
        "from pendulum import theory\n"
        "print(ms.predict(0.01, 0.03, 0.06).period, sf.period(0.01, 0.03, 0.06))\n"
        "print('sympy' in sys.modules)\n"
    )
    first, second = _run(code).splitlines()
    T_ms, T_sf = map(float, first.split())
    # Eq. (40) at the root of the release equations; checked against the paper's formula.
    assert 700 < T_ms < 720 and T_sf > 0
    assert second == "False"


def test_import_multiscale_does_not_load_sympy():
    """``import pendulum.multiscale`` (numbers) loads no SymPy of its own.

    heyoka imports SymPy when it is importable, so the check runs with heyoka
    hidden (``tests/hide_heyoka``) to see what the package itself loads.
    """
    from pathlib import Path

    hide = Path(__file__).resolve().parent / "hide_heyoka"
    code = (
        f"import sys; sys.path.insert(0, {str(hide)!r})\n"
        "import pendulum.multiscale, pendulum.slowflow, pendulum.theory\n"
        "pendulum.multiscale.predict(0.01, 0.03, 0.06)\n"
        "pendulum.theory.get('multiscale').validity(0.01, 0.03, 0.06)\n"
        "print('sympy' in sys.modules)\n"
        "pendulum.multiscale.final_solution\n"
        "print('sympy' in sys.modules)\n"
    )
    assert _run(code).splitlines() == ["False", "True"]


def test_the_symbolic_side_is_reachable_under_the_old_names():
    from pendulum import multiscale

    assert "paper_final_solution" in dir(multiscale)
    sol = multiscale.final_solution()
    assert multiscale.kappa in sol["x"].free_symbols
    with pytest.raises(AttributeError):
        multiscale.no_such_name  # noqa: B018
    assert math.isfinite(multiscale.period(0.01, 0.03, 0.06))


def test_the_facade_lists_every_public_name_of_the_theory_modules():
    """pendulum.multiscale's names are its modules' ``__all__``: none is missing."""
    from pendulum import multiscale
    from pendulum.theory.multiscale import formulas, printed, steps, symbols

    public = set()
    for module in (symbols, steps, printed, formulas):
        public |= set(module.__all__)
    assert public <= set(multiscale.__all__), sorted(public - set(multiscale.__all__))
    for name in multiscale.__all__:
        assert getattr(multiscale, name) is not None, name


@pytest.mark.parametrize("model", ["reduced", "sphere"])
def test_order_two_is_a_registry_entry(model):
    """``slowflow.predict(order=2)`` answers through the registry too, under its own name."""
    from pendulum import slowflow
    from pendulum.theory.slowflow import order2

    name = "slowflow-order2" if model == "reduced" else "slowflow-order2-sphere"
    th = theory.get(name)
    assert th.label == labels.SOURCE_LABELS[name]
    assert name not in theory.names()  # no motion of its own: not listed
    m = th.predict(0.01, 0.03, 0.06)
    direct = slowflow.predict(0.01, 0.03, 0.06, model=model, order=2)
    assert m.source == name and direct.source != name
    assert m.period == direct.period == order2.period(0.01, 0.03, 0.06, model=model)
    assert m.meta["order"] == 2
    assert th.validity(0.01, 0.03, 0.06) is None
    assert "invalid input" in th.validity(1.5, 0.03, 0.06)
    with pytest.raises(ValueError, match="no motion of its own"):
        th.trajectory(0.01, 0.03, 0.06, [0.0, 1.0])


def test_the_faces_are_the_theory_packages():
    """pendulum.multiscale / pendulum.slowflow hand out the packages' own objects."""
    import pendulum.multiscale as ms
    import pendulum.slowflow as sf
    from pendulum.theory import multiscale, slowflow
    from pendulum.theory.multiscale import formulas
    from pendulum.theory.slowflow import first_order

    assert sf.__all__ == slowflow.__all__ == first_order.__all__
    for name in sf.__all__:
        assert getattr(sf, name) is getattr(slowflow, name), name
    for name in formulas.__all__:
        assert getattr(ms, name) is getattr(multiscale, name) is getattr(formulas, name), name
    assert ms.final_solution is multiscale.final_solution
    assert set(ms.__all__) == set(multiscale.__all__)
