"""The command line: summary output, files, one-line errors with exit code 2."""

import math
import re
import subprocess
import sys

import numpy as np
import pytest

import pendulum
from pendulum.cli import main


def test_simulate_prints_numerics_beside_predictions(capsys):
    code = main(["simulate", "--kappa", "0.01", "--x0", "0.04", "--y0", "0.08",
                 "--t-max", "3000", "--length", "1.0"])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0
    header = [line for line in out.splitlines() if line.startswith("quantity")][0]
    assert header.split()[1:] == ["numerics", "multiscale", "slowflow"]
    # The printed numerical T is what the library measures for the same run.
    expected = pendulum.modulation(pendulum.simulate(0.01, 0.04, 0.08, 3000.0)).period
    row = [line for line in out.splitlines() if line.startswith("T ")][0]
    assert float(row.split()[1]) == pytest.approx(expected, rel=1e-5)
    # a dimensionless T is never written equal to seconds: "T = 703.8 (224.7 s at l = 1 m)"
    m = re.search(r"^T \[numerics\] = (\S+) \((\S+) s at l = 1 m\)$", out, re.MULTILINE)
    assert m, out
    assert float(m.group(1)) == pytest.approx(expected, rel=1e-5)
    assert float(m.group(2)) == pytest.approx(expected * math.sqrt(1.0 / 9.81), rel=1e-3)


def test_simulate_writes_csv_and_plot(tmp_path, capsys):
    csv, png = tmp_path / "t.csv", tmp_path / "t.png"
    code = main(["simulate", "--kappa", "0.02", "--x0", "0.05", "--y0", "0.1", "--t-max",
                 "2500", "--model", "exact", "--csv", str(csv), "--plot", str(png)])  # fmt: skip
    assert code == 0
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert data.shape[1] == 7 and data[0, 1] == 0.05
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["simulate", "--kappa", "1.5", "--x0", "0.04", "--y0", "0.08"], "kappa"),
        (["simulate", "--kappa", "x", "--x0", "0.04", "--y0", "0.08"], "--kappa"),
        (["simulate", "--kappa", "0.01", "--x0", "nan", "--y0", "0.08"], "--x0"),
        (["simulate", "--kappa", "0.01", "--x0", "0.04"], "--y0"),
        (["simulate", "--kappa", "0.01", "--x0", "0.04", "--y0", "0.08", "--model", "x"],
         "--model"),
        (["simulate", "--kappa", "0.01", "--x0", "0.04", "--y0", "0.08", "--t-max", "-1"],
         "t_max"),
        (["simulate", "--kappa", "0.01", "--x0", "0.8", "--y0", "0.7", "--model", "exact"],
         "x0"),
        (["frobnicate"], "invalid choice"),
    ],
)  # fmt: skip
def test_invalid_arguments_give_one_line_errors_and_exit_2(argv, fragment):
    proc = subprocess.run(
        [sys.executable, "-m", "pendulum", *argv], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "error" in lines[0] and fragment in lines[0]
    assert "Traceback" not in proc.stderr


def test_help_documents_every_option():
    proc = subprocess.run(
        [sys.executable, "-m", "pendulum", "simulate", "--help"],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert proc.returncode == 0
    for opt in ("--kappa", "--x0", "--y0", "--t-max", "--model", "--plot", "--csv",
                "--backend", "--length", "--damping", "--gamma"):  # fmt: skip
        assert opt in proc.stdout
    top = subprocess.run([sys.executable, "-m", "pendulum", "--help"], capture_output=True,
                         text=True, timeout=60)  # fmt: skip
    assert top.returncode == 0 and "simulate" in top.stdout and "examples" in top.stdout
