"""Bad and edge input to the workflow layer: the CLI, the studies and the Explorer.

One row per input: what is called, and the expected outcome, either a right
answer (checked against an independent value: a symmetry, a limit, a second
call of the package) or an exception type with a phrase of its message. For
the CLI the outcome is the exit code and one line on stderr, never a
traceback. Every row is fast: validation happens before any long run.
"""

import math

import numpy as np
import pytest

from pendulum import studies
from pendulum.cli import main
from pendulum.interactive.explorer import compute

pytestmark = pytest.mark.simulates

RELEASE = ["--kappa", "0.01", "--x0", "0.04", "--y0", "0.08"]


def _cli(capsys, *argv):
    """``(exit code, stdout, stderr)`` of the CLI run in-process."""
    try:
        code = main(["simulate", *argv])
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


# ----------------------------------------------------------------- the CLI
CLI_ROWS = [
    # (id, arguments, phrase of the one-line error); each must fail before the run
    ("length zero", [*RELEASE, "--length", "0"], "--length"),
    ("length negative", [*RELEASE, "--length", "-1.5"], "--length"),
    ("length not a number", [*RELEASE, "--length", "one"], "--length"),
    ("csv folder missing", [*RELEASE, "--csv", "/no/such/folder/t.csv"], "does not exist"),
    ("csv is a folder", [*RELEASE, "--csv", "/tmp"], "is a folder"),
    ("plot of unknown type", [*RELEASE, "--plot", "figure.xyz"], "file type"),
    ("one sample", [*RELEASE, "--n", "1"], "--n"),
    ("samples not an integer", [*RELEASE, "--n", "many"], "--n"),
    ("kappa too large", ["--kappa", "1.5", "--x0", "0.04", "--y0", "0.08"], "kappa"),
    ("x0 infinite", ["--kappa", "0.01", "--x0", "inf", "--y0", "0.08"], "--x0"),
    (
        "outside the sphere",
        ["--kappa", "0.01", "--x0", "0.8", "--y0", "0.7", "--model", "exact"],
        "x0",
    ),  # fmt: skip
    ("bob at rest", ["--kappa", "0.01", "--x0", "0", "--y0", "0"], "never moves"),
    ("negative damping", [*RELEASE, "--damping", "-0.1"], "damping"),
    ("unknown backend", [*RELEASE, "--backend", "fortran"], "--backend"),
]


@pytest.mark.parametrize("argv, phrase", [r[1:] for r in CLI_ROWS], ids=[r[0] for r in CLI_ROWS])
def test_cli_refuses_before_running(capsys, argv, phrase):
    code, out, err = _cli(capsys, *argv)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0] and phrase in lines[0], err
    assert "integrating" not in out  # refused before the run
    assert "Traceback" not in out + err


def test_cli_huge_record_is_one_line_not_a_traceback(capsys):
    # 4e12 samples: refused up front, or a MemoryError turned into one line
    code, out, err = _cli(capsys, *RELEASE, "--t-max", "1e12")
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0], err
    assert "Traceback" not in out + err


def test_cli_damped_run_never_prints_a_traceback(capsys):
    # formerly an IndexError traceback: now a result or one line with exit 2
    code, out, err = _cli(capsys, *RELEASE, "--damping", "0.05", "--t-max", "3000", "--n",
                          "6001")  # fmt: skip
    assert code in (0, 2)
    assert "Traceback" not in out + err
    if code == 2:
        assert len(err.strip().splitlines()) == 1


def test_cli_writes_nothing_when_refused(capsys, tmp_path):
    target = tmp_path / "t.csv"
    code, _, _ = _cli(capsys, *RELEASE, "--length", "0", "--csv", str(target))
    assert code == 2 and not target.exists()


# ------------------------------------------------------------- the studies
def _planar_swing_precession():
    return studies.precession_rates(0.05, 0.0)


STUDY_ROWS = [
    # (id, call, expected exception or None, phrase or checker)
    ("precession of a planar swing is 0", _planar_swing_precession, None,
     lambda r: r.shape == (1,) and r[0] == 0.0),  # by symmetry: a segment does not turn
    ("precession along y is 0", lambda: studies.precession_rates(0.0, 0.03), None,
     lambda r: r[0] == 0.0),
    ("precession at rest", lambda: studies.precession_rates(0, 0), ValueError, "rests"),
    ("precession of nan", lambda: studies.precession_rates(np.nan, 0.1), ValueError, "a[0]"),
    ("precession of nothing", lambda: studies.precession_rates([], []), ValueError,
     "at least one"),
    ("planar frequency at zero amplitude", lambda: studies.planar_frequencies([0.0]),
     ValueError, "amplitudes[0] = 0"),
    ("planar frequency of nothing", lambda: studies.planar_frequencies([]), ValueError,
     "at least one"),
    ("planar frequency of inf", lambda: studies.planar_frequencies([0.1, np.inf]), ValueError,
     "amplitudes[1]"),
    ("sweep of no points", lambda: studies.sweep([], 0.03, 0.06), ValueError, "at least one"),
    ("sweep of two periods", lambda: studies.sweep([0.01], 0.03, 0.06, n_periods=2),
     ValueError, "n_periods"),
    ("sweep with t_min above t_cap",
     lambda: studies.sweep([0.01], 0.03, 0.06, t_min=5000, t_cap=4000), ValueError, "t_cap"),
    ("sweep with an unknown theory",
     lambda: studies.sweep([0.01], 0.03, 0.06, theories=("astrology",)), ValueError,
     "astrology"),
    ("sweep outside the sphere",
     lambda: studies.sweep([0.01], 0.8, 0.7, model="exact"), ValueError, "x0"),
    ("record length at kappa 0", lambda: studies.record_length(None, 0.0, t_cap=500.0), None,
     lambda t: t == 500.0),
    ("record length of a nan period",
     lambda: studies.record_length(float("nan"), 0.01, n_periods=8), None,
     lambda t: t == math.ceil(8 * 2 * math.pi / 0.01)),  # the small-amplitude T = π/(κ/2)
    ("record length of a nan kappa", lambda: studies.record_length(None, float("nan")),
     ValueError, "kappa"),
    ("comparison with an unknown theory",
     lambda: studies.analytical_path(0.01, 0.04, 0.08, [0.0, 1.0], theory="guess"),
     ValueError, "guess"),
]  # fmt: skip


@pytest.mark.parametrize(
    "call, exc, expect", [r[1:] for r in STUDY_ROWS], ids=[r[0] for r in STUDY_ROWS]
)
def test_studies_answer_right_or_refuse_clearly(call, exc, expect):
    if exc is None:
        assert expect(call())
    else:
        with pytest.raises(exc, match=expect.replace("[", r"\[").replace("]", r"\]")) as info:
            call()
        assert "np.float64" not in str(info.value)


def test_a_too_short_sweep_record_is_noted_in_the_table():
    table = studies.sweep([0.05], 0.03, 0.06, theories=(), t_min=100, t_cap=100)
    assert "record too short" in table.notes["numerics"][0]


# ------------------------------------------------------------ the explorer
def _period(res):
    return res.values()["T_numerics"]


EXPLORER_ROWS = [
    ("release on the y axis", dict(x0=0.0, y0=0.08),
     lambda r: r.error is None and (r.trajectory.x0, r.trajectory.y0) == (0.0, 0.08)
     and np.ptp(r.trajectory.y) > 0.15),  # it swings through ±0.08
    ("negative x0 mirrors positive x0", dict(x0=-0.03, y0=0.06),
     lambda r: _period(r) == pytest.approx(_period(compute(0.03, 0.03, 0.06, n_periods=3.0)),
                                           rel=1e-6)),  # x -> -x symmetry of the equations
    ("both coordinates negative", dict(x0=-0.03, y0=-0.06),
     lambda r: _period(r) == pytest.approx(_period(compute(0.03, 0.03, 0.06, n_periods=3.0)),
                                           rel=1e-6)),  # (x, y) -> (-x, -y)
    ("seconds on a rigid support", dict(kappa=0.0, x0=0.03, y0=0.06),
     lambda r: r.error is None and r.seconds(100.0) == pytest.approx(100 * math.sqrt(1 / 9.81))),
    ("unknown model", dict(model="rod"), lambda r: "model must be one of" in r.error),
    ("x0 not finite", dict(x0=float("nan")), lambda r: r.error and "x0" in r.error),
    ("string length negative", dict(length=-1.0), lambda r: r.error and "length" in r.error),
    ("periods zero", dict(n_periods=0.0), lambda r: r.error and "n_periods" in r.error),
    ("bob at rest", dict(x0=0.0, y0=0.0), lambda r: r.error is not None),
]  # fmt: skip


@pytest.mark.parametrize(
    "kwargs, check", [r[1:] for r in EXPLORER_ROWS], ids=[r[0] for r in EXPLORER_ROWS]
)
def test_explorer_computation(kwargs, check):
    args = dict(kappa=0.03, x0=0.03, y0=0.06, n_periods=3.0)
    args.update(kwargs)
    kappa, x0, y0 = args.pop("kappa"), args.pop("x0"), args.pop("y0")
    res = compute(kappa, x0, y0, **args)
    assert check(res), (res.error, res.notes)
    assert "Traceback" not in (res.error or "")


def test_explorer_options_are_keyword_only():
    with pytest.raises(TypeError):
        compute(0.03, 0.03, 0.06, "reduced")


def test_explorer_widget_keeps_any_release_and_reports_out_of_range():
    pytest.importorskip("ipywidgets")
    from pendulum.interactive import Explorer

    ex = Explorer(kappa=0.03, x0=0, y0=0.08, n_periods=3.0)
    assert ex.release_point == (0.0, 0.08) and ex.result.error is None
    ex.set(x0=-0.03, y0=0.06)
    assert ex.release_point == pytest.approx((-0.03, 0.06))
    ex.set(damping=0.01)  # beyond the slider's 0.002
    assert ex.result.inputs["damping"] == 0.01
    assert "outside the slider" in ex.readout.value
    with pytest.raises(ValueError, match="unknown control"):
        ex.set(speed=2)
