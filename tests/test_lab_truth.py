"""Issue 22: the lab tells the truth on the records students film.

* κ from the record's own model: a damped κ ≈ 0.01 record released at
  (0.1, 0.2) and filmed for 10 minutes, through the command line, gives κ
  within 5 % and within its error bar, with a plain-language first paragraph
  (the issue's "Done when"); the truth is the generator's input.
* The coverage study's CI subset (the full study: benchmarks/bench_lab_coverage.py).
* The typed result, ``--json``, ``--gamma none``.
* The bad-input table: each row one clear line and exit 2 from the command line.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

from pendulum import cli, data, lab
from pendulum.lab import (
    MAX_SAMPLES,
    MeasuredModulation,
    analyse,
    load_csv,
    synthetic_measurement,
    write_tracker,
)

DATASET = data.path("synthetic_tracker.txt")
L = 1.0
OMEGA = math.sqrt(9.81 / L)


def _cli(capsys, *argv):
    try:
        code = cli.main(["analyse", *map(str, argv)])
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module")
def track():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return load_csv(DATASET)


# ------------------------------------------------------------ the Done-when
def test_done_when_damped_large_release(tmp_path):
    """κ = 0.01 at (0.1, 0.2), amplitude e-folding in 30 min, 10 min of film, a rod of
    γ = 0.15 the analysis is not told: κ within 5 % and within its error bar."""
    truth = 0.01
    m = synthetic_measurement(truth, 0.1, 0.2, length=L, duration_s=600, noise=1e-3,
                              damping=1 / (1800 * OMEGA), seed=22, model="exact",
                              gamma=0.15, rotate=math.radians(1.5))  # fmt: skip
    path = tmp_path / "damped.txt"
    write_tracker(path, m.t, m.x, m.y)
    out_json = tmp_path / "result.json"
    proc = subprocess.run(
        [sys.executable, "-m", "pendulum", "analyse", str(path), "--length", "1",
         "--json", str(out_json)],
        capture_output=True, text=True, timeout=600, cwd=tmp_path,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    res = json.loads(out_json.read_text())
    kappa = res["quantities"]["kappa"]["value"]
    err = res["quantities"]["kappa"]["error"]
    assert abs(kappa / truth - 1) < 0.05
    assert abs(kappa - truth) <= err
    assert err <= 0.08 * truth
    # the plain-language paragraph comes first
    first = proc.stdout.split("\n\n")[1]
    assert first.startswith("Your pendulum's coupling is κ = ")
    for phrase in ("T = ", " s ", "your film spans", "Next step"):
        assert phrase in first, phrase
    # the old estimate (the slow flow at the rms amplitude) was off by more than 10 %
    assert res["settings"]["kappa_slowflow"] / truth - 1 > 0.1
    # every number carries an error and a unit
    for name in ("kappa", "period_s", "damping", "rotation", "release_x0"):
        q = res["quantities"][name]
        assert q["value"] is not None and q["error"] is not None and q["unit"], name


def test_coverage_subset():
    """The first records of the seeded coverage study: the truth within 2σ (3σ in all) and
    error bars of at most 8 % where a record spans 3 modulation periods."""
    from pendulum.lab.coverage import TARGETS, coverage, stored

    c = coverage(n_records=3)
    # the copy chapter 8 draws is what the code computes (its first records, again)
    kept = stored().records[:3]
    assert [r.settings for r in kept] == [r.settings for r in c.records]
    for a, b in zip(kept, c.records, strict=True):
        assert b.kappa == pytest.approx(a.kappa, rel=1e-4)
        assert b.kappa_error == pytest.approx(a.kappa_error, rel=0.05)
    assert all(r.pull is not None for r in c.records), [r.note for r in c.records]
    assert all(abs(r.pull) <= 2 for r in c.records), [r.pull for r in c.records]
    assert c.max_error_3_periods is None or c.max_error_3_periods <= TARGETS["max_error_3_periods"]
    assert c.passed


@pytest.mark.slow
def test_coverage_full():
    """The whole study (30 records, several minutes)."""
    from pendulum.lab.coverage import coverage

    if os.environ.get("PENDULUM_FULL_COVERAGE") != "1":
        pytest.skip("set PENDULUM_FULL_COVERAGE=1 (or run benchmarks/bench_lab_coverage.py)")
    c = coverage(n_records=30)
    assert c.within_2 >= 0.9 and c.within_3 == 1.0 and c.passed


# ---------------------------------------------------------- typed result, CLI
def test_result_is_typed_and_every_reader_uses_fields(track):
    mod = analyse(track.t, track.x, track.y, length=1.0, windows=0)
    assert isinstance(mod, MeasuredModulation)
    assert set(mod.meta) <= {"lines_x", "lines_y", "h_x", "h_y", "h_x_side", "h_y_side"}
    assert mod.period_s == pytest.approx(mod.period / mod.omega_y)
    assert mod.omega_y == pytest.approx(OMEGA)
    cmp = lab.compare(mod, exact=False)
    assert cmp.kappa == mod.kappa


def test_gamma_none_is_a_2d_apparatus(capsys, tmp_path):
    m = synthetic_measurement(0.03, 0.05, 0.1, length=L, duration_s=300, seed=3, model="sphere")
    path = tmp_path / "flat.txt"
    write_tracker(path, m.t, m.x, m.y)
    code, out, err = _cli(capsys, path, "--length", 1, "--gamma", "none", "--json", "-",
                          "--no-exact")  # fmt: skip
    assert code == 0, err
    res = json.loads(out)
    assert res["settings"]["gamma"] is None and res["settings"]["gamma_range"] is None
    assert "gamma" not in res["kappa_budget"] and "model" not in res["kappa_budget"]
    kappa, e = res["quantities"]["kappa"]["value"], res["quantities"]["kappa"]["error"]
    assert abs(kappa - 0.03) <= 2 * e and abs(kappa / 0.03 - 1) < 0.02


def test_gamma_given_drops_its_part(track):
    known = analyse(track.t, track.x, track.y, length=1.0, gamma=0.1, gamma_range=None)
    assert "gamma" not in known.kappa_budget and known.gamma_range is None


# ------------------------------------------------------------- bad input
def _bad(tmp_path, track):
    """(file, extra CLI arguments, phrase of the error) for each bad input."""
    t, x, y = track
    rows = {}
    p = tmp_path / "same_names.txt"
    lines = ["#multi:", "mass A\t\t\tmass A\t\t", "t\tx\ty\tt\tx\ty"]
    rows3 = zip(t, x, y, strict=True)
    lines += [f"{a:.4f}\t{b:.5f}\t{c:.5f}\t{a:.4f}\t{b:.5f}\t{c:.5f}" for a, b, c in rows3]
    p.write_text("\n".join(lines) + "\n")
    rows["same_track_names"] = (p, [], "several tracks named 'mass A'")
    p = tmp_path / "pipe"
    os.mkfifo(p)
    rows["named_pipe"] = (p, [], "not a regular file")
    p = tmp_path / "cm.txt"
    write_tracker(p, t, x, y)
    rows["length_in_cm"] = (p, ["--length", "120"], "Is the length in metres")
    rows["length_way_off"] = (p, ["--length", "1200"], "Is the length in metres")
    p = tmp_path / "pixels.txt"
    write_tracker(p, t, x / 5e-4, y / 5e-4)
    rows["pixels_without_scale"] = (p, [], "pixels or centimetres.*--scale")
    p = tmp_path / "frames.txt"
    pairs = enumerate(zip(x, y, strict=True))
    p.write_text("frame\tx\ty\n" + "".join(f"{k}\t{b:.5f}\t{c:.5f}\n" for k, (b, c) in pairs))
    rows["frames_need_fps"] = (p, [], "--fps")
    return rows


BAD = ["same_track_names", "named_pipe", "length_in_cm", "length_way_off",
       "pixels_without_scale", "frames_need_fps"]  # fmt: skip


@pytest.mark.parametrize("case", BAD)
def test_bad_input_one_line_exit_2(tmp_path, track, capsys, case):
    path, extra, phrase = _bad(tmp_path, track)[case]
    argv = [path, *(extra or ["--length", "1"]), "--no-exact"]
    if "--length" not in argv:
        argv = [path, "--length", "1", *extra, "--no-exact"]
    code, out, err = _cli(capsys, *argv)
    assert code == 2, out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("pendulum: error: "), err
    import re

    assert re.search(phrase, lines[0]), lines[0]
    assert "Traceback" not in err + out


def _same(track, tr):
    t, x, y = track
    return np.allclose(tr.t, t, atol=1e-4) and np.allclose(tr.x, x, atol=1e-5)


@pytest.mark.parametrize("newline", ["\r", "\r\n"])
def test_universal_newlines(tmp_path, track, newline):
    t, x, y = track
    p = tmp_path / "mac.txt"
    body = "".join(f"{a:.4f}\t{b:.5f}\t{c:.5f}{newline}" for a, b, c in zip(t, x, y, strict=True))
    p.write_bytes(f"mass A{newline}t\tx\ty{newline}{body}".encode())
    assert _same(track, load_csv(p))


def test_quoted_cells_and_long_lines(tmp_path, track):
    t, x, y = track
    p = tmp_path / "quoted.csv"
    body = "".join(f'"{a:.4f}","{b:.5f}","{c:.5f}"\n' for a, b, c in zip(t, x, y, strict=True))
    p.write_text(f'"mass A"\n"t","x","y"\n{body}')
    assert _same(track, load_csv(p))
    p = tmp_path / "long.txt"
    body = "".join(f"{a:.4f},{b:.5f},{c:.5f}\n" for a, b, c in zip(t, x, y, strict=True))
    p.write_text("# " + "n" * 200_000 + "\nmass A\nt,x,y\n" + body)
    assert _same(track, load_csv(p))


def test_absolute_clock(track):
    t, x, y = track
    a = analyse(t, x, y, length=1.0, windows=0)
    b = analyse(t + 1.7e9, x, y, length=1.0, windows=0)
    assert b.period_s == pytest.approx(a.period_s, rel=1e-6)


def test_resampling_grid_is_bounded(track):
    """Bursts of 1e-7 s steps would ask for an unbounded grid; it is capped."""
    t, x, y = (np.asarray(v) for v in track)
    extra = t[100] + 1e-7 * np.arange(1, 2000)
    tt = np.concatenate([t[:101], extra, t[101:]])
    xx, yy = np.interp(tt, t, x), np.interp(tt, t, y)
    mod = analyse(tt, xx, yy, length=1.0, windows=0)
    assert mod.resampled and mod.n_samples <= MAX_SAMPLES


def test_long_record_is_decimated(track):
    t, x, y = (np.asarray(v) for v in track)
    fine = np.linspace(t[0], t[-1], 5 * len(t))
    mod = analyse(fine, np.interp(fine, t, x), np.interp(fine, t, y), length=1.0, windows=0)
    ref = analyse(t, x, y, length=1.0, windows=0)
    assert mod.n_samples <= MAX_SAMPLES and "decimated" in mod.sampling
    assert mod.period_s == pytest.approx(ref.period_s, rel=1e-3)


def test_chirp_never_an_internal_error():
    t = np.arange(0, 300, 1 / 30)
    ph = OMEGA * (0.9 * t + 0.2 * t * t / 600)
    try:
        mod = analyse(t, 0.05 * np.cos(ph), 0.1 * np.cos(1.02 * ph), length=1.0, windows=0)
    except ValueError:
        return
    assert all(v is None or math.isfinite(v) for v in mod.as_dict().values())


@pytest.mark.parametrize(
    "points, phrase",
    [([(0.0, 0.03, 0.06)], "0 < kappa < 1"), ([(0.01, 0.4, 0.4)], "x0² \\+ y0² < 0.25"),
     ([], "non-empty"), ([(0.01, 0.03)], "non-empty sequence of \\(kappa")],
)  # fmt: skip
def test_error_budget_validates(points, phrase):
    with pytest.raises(ValueError, match=phrase):
        lab.error_budget(points=points)
