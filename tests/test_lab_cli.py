"""Bad input to the lab pipeline: clear errors from the API, exit 2 and one line from the CLI.

Also the command of issue 13's "Done when": ``python -m pendulum analyse
pendulum/data/synthetic_tracker.txt --length 1`` prints kappa, T and the comparison.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import warnings

import numpy as np
import pytest

from pendulum import cli, data, lab
from pendulum.lab import analyse, load_csv, report, write_tracker

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATASET = data.path("synthetic_tracker.txt")


@pytest.fixture(scope="module")
def track():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return load_csv(DATASET)


def _cli(capsys, *argv):
    try:
        code = cli.main(["analyse", *map(str, argv)])
    except SystemExit as exc:  # argparse's own errors exit from the parser
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _bad_files(tmp_path, track):
    t, x, y = track
    files = {}
    p = tmp_path / "missing_column.txt"
    p.write_text(
        "mass A\nt\tx\n" + "".join(f"{a:.4f}\t{b:.5f}\n" for a, b in zip(t, x, strict=True))
    )
    files["missing_column"] = (p, r"\('t', 'x', 'y'\)")
    t2 = t.copy()
    t2[100], t2[101] = t2[101], t2[100]
    p = tmp_path / "non_monotonic.txt"
    write_tracker(p, t2, x, y)
    files["non_monotonic"] = (p, "strictly increasing")
    t3 = t.copy()
    t3[200] = t3[199]
    p = tmp_path / "duplicated.txt"
    write_tracker(p, t3, x, y)
    files["duplicated"] = (p, "strictly increasing.*duplicate")
    keep = t < 60.0  # 30 swings, but under 1.5 modulation periods of 43 s
    p = tmp_path / "short.txt"
    write_tracker(p, t[keep], x[keep], y[keep])
    files["short"] = (p, r"modulation periods.*film for at least \d+(\.\d+)? s")
    p = tmp_path / "constant.txt"
    write_tracker(p, t, np.full_like(x, 0.01), np.full_like(y, -0.4))
    files["constant"] = (p, "constant")
    p = tmp_path / "clip.mp4"
    p.write_bytes(bytes(range(256)) * 40)
    files["binary"] = (p, r"clip\.mp4 is a binary file")
    p = tmp_path / "empty.txt"
    p.write_text("")
    files["empty"] = (p, r"empty\.txt is empty")
    files["directory"] = (tmp_path, "is a directory")
    return files


CASES = ["missing_column", "non_monotonic", "duplicated", "short", "constant", "binary",
         "empty", "directory"]  # fmt: skip


@pytest.mark.parametrize("case", CASES)
def test_bad_input_clear_error(tmp_path, track, case):
    path, phrase = _bad_files(tmp_path, track)[case]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        with pytest.raises(ValueError, match=phrase):
            tr = load_csv(path)
            analyse(tr.t, tr.x, tr.y, length=1.0, windows=0)


@pytest.mark.parametrize("case", CASES)
def test_bad_input_cli_exit_2_one_line(tmp_path, track, capsys, case):
    path, phrase = _bad_files(tmp_path, track)[case]
    code, out, err = _cli(capsys, path, "--length", 1, "--no-exact")
    assert code == 2
    assert "Traceback" not in err + out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("pendulum: error: ")


@pytest.mark.parametrize(
    "argv, phrase",
    [
        (["--length", "-1"], "--length"),
        (["--length", "1", "--rotate", "left"], "--rotate must be 'auto' or an angle"),
        (["--length", "1", "--plot", "/no/such/folder/a.png"], "does not exist"),
        (["--length", "1", "--columns", "t,x"], "--columns"),
        ([], "--length"),
    ],
)
def test_bad_arguments(capsys, argv, phrase):
    code, out, err = _cli(capsys, DATASET, *argv)
    assert code == 2 and phrase in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_missing_file(capsys, tmp_path):
    code, _, err = _cli(capsys, tmp_path / "nope.txt", "--length", 1)
    assert code == 2 and "no such file" in err


def test_done_when_command(tmp_path):
    """The issue's command, in a fresh interpreter, with the figure."""
    png = tmp_path / "out.png"
    proc = subprocess.run(
        [sys.executable, "-m", "pendulum", "analyse", str(DATASET), "--length", "1",
         "--plot", str(png)],
        capture_output=True, text=True, timeout=300, cwd=tmp_path,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    for phrase in ("κ", "T ", " s ", "camera tilt", "paper's formulas, Eq. (40)",
                   "slow flow on the sphere", "exact model", "in error bars"):  # fmt: skip
        assert phrase in out, phrase
    assert png.stat().st_size > 20_000


def test_report_and_tables_render(track):
    mod = analyse(track.t, track.x, track.y, length=1.0, windows=0)
    rep = report.report(mod)
    html = rep._repr_html_()
    assert "<thead>" in html and "κ" in html and "camera tilt" in str(rep)
    cmp = lab.compare(mod, exact=False)
    assert [r.source for r in cmp.rows] == ["experiment", "multiscale", "slowflow",
                                            "slowflow-sphere"]  # fmt: skip
    text = str(report.comparison(cmp))
    assert "no error bar" in text  # windows=0: said, not hidden
    with pytest.raises(ValueError, match="source must be one of"):
        cmp.row("numerics")
    with pytest.raises(ValueError, match="analyse returns"):
        lab.compare(cmp.rows[0])
