"""The command line: summary output, files, one-line errors with exit code 2, Ctrl-C.

The Ctrl-C tests start a long run in a subprocess (the CLI, or a sweep of
:func:`pendulum.studies.sweep`), wait until it is running, send SIGINT and
check that the process ends within 5 s (the CLI with code 130 and one line on
stderr, no traceback) and that no process carrying the run's marker (an
environment variable every child inherits) is left, on each backend.
"""

import math
import os
import re
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

import numpy as np
import pytest
from conftest import requires_heyoka

import pendulum
from pendulum.cli import main


@pytest.mark.simulates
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
                 "400", "--model", "exact", "--csv", str(csv), "--plot", str(png)])  # fmt: skip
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


# ------------------------------------------------------------------ Ctrl-C
STOP_WITHIN = 5.0


def _survivors(token: str) -> list[int]:
    """Pids of live processes whose environment holds ``token``."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            env = (d / "environ").read_bytes()
            state = next(
                (ln for ln in (d / "status").read_text().splitlines() if ln.startswith("State")),
                "",
            )
        except OSError:
            continue
        if token.encode() in env and "Z" not in state.split(":", 1)[-1][:3]:
            out.append(int(d.name))
    return out


def _interrupt(argv, ready: str, timeout: float = 240.0):
    """Run ``argv``, wait for ``ready`` on stdout, send SIGINT; (code, stdout, stderr, secs)."""
    token = f"pendulum-sigint-{uuid.uuid4().hex}"
    env = {**os.environ, "PENDULUM_SIGINT_TEST": token, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
    )
    lines = []
    deadline = time.monotonic() + timeout
    for line in proc.stdout:  # blocks until the run reports it is under way
        lines.append(line)
        if ready in line or time.monotonic() > deadline:
            break
    assert any(ready in ln for ln in lines), f"never got {ready!r}: {lines}"
    time.sleep(1.0)  # well inside the run
    assert proc.poll() is None, "the run ended before it could be interrupted"
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=STOP_WITHIN + 25)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        pytest.fail(f"not stopped {STOP_WITHIN + 25:g} s after SIGINT")
    secs = time.monotonic() - t0
    time.sleep(0.5)
    left = _survivors(token)
    for pid in left:  # do not leave them behind for the next test either
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes left after SIGINT: {left}"
    return proc.returncode, "".join(lines) + out, err, secs


def _cli(backend, t_max):
    return [
        sys.executable, "-m", "pendulum", "simulate", "--kappa", "0.01", "--x0", "0.04",
        "--y0", "0.08", "--t-max", str(t_max), "--n", "2000", "--backend", backend,
    ]  # fmt: skip


@pytest.mark.simulates
@pytest.mark.parametrize(
    "backend, t_max",
    [pytest.param("heyoka", 5e7, marks=requires_heyoka), ("scipy", 2e5)],
)
def test_ctrl_c_stops_the_cli_with_one_line_and_exit_130(backend, t_max):
    code, out, err, secs = _interrupt(_cli(backend, t_max), "integrating")
    assert code == 130, (out, err)
    assert secs < STOP_WITHIN
    assert err.strip().splitlines() == ["pendulum: interrupted"], err
    assert "Traceback" not in out + err


_SWEEP = """
import sys
import pendulum
from pendulum import studies
B, MODEL, KAPPA, T = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
pendulum.simulate(KAPPA, 0.04, 0.08, 1.0, n=2, model=MODEL, backend=B)  # compile first
print("sweeping", flush=True)
try:
    studies.sweep([KAPPA] * 16, 0.04, 0.08, theories=(), model=MODEL, backend=B,
                  t_min=T, t_cap=T, n_periods=4, workers=2)
except KeyboardInterrupt:
    print("stopped", flush=True)
    sys.exit(130)
print("finished", flush=True)
"""


@pytest.mark.simulates
@pytest.mark.parametrize(
    "backend, model, kappa, t",
    [
        pytest.param("heyoka", "exact", 0.001, 2000.0, marks=requires_heyoka),
        ("scipy", "reduced", 0.01, 6000.0),
    ],
)
def test_ctrl_c_stops_a_sweep_and_its_workers(backend, model, kappa, t):
    argv = [sys.executable, "-c", _SWEEP, backend, model, str(kappa), str(t)]
    code, out, err, secs = _interrupt(argv, "sweeping")
    assert "finished" not in out, "the sweep ran to its end despite Ctrl-C"
    assert code == 130 and "stopped" in out, (out, err)
    assert secs < STOP_WITHIN
