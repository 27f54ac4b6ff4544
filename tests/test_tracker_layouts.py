"""Tracker's real export layouts (tests/fixtures/tracker, by hand) load to the same numbers."""

from __future__ import annotations

import pathlib
import warnings

import numpy as np
import pytest

from pendulum.lab import load_csv as load_from_lab
from pendulum.lab.tracker import load_csv

FIXTURES = pathlib.Path(__file__).parent / "fixtures" / "tracker"

# The numbers every fixture holds for track "mass A" (the third frame is unmarked).
T = [0.0, 0.0333, 0.1, 0.1333]
X = [0.0123, 0.0125, 0.0131, 0.0134]
Y = [-0.0456, -0.0450, -0.0431, -0.0419]

LAYOUTS = {
    "tab_old_form.txt": {},
    "comma.csv": {},
    "semicolon_decimal_comma.csv": {},
    "tab_decimal_comma.txt": {},
    "multi_new_form.txt": {"track": "mass A"},
    "multi_shared_time.txt": {"track": "mass A"},
    "semicolon_in_name_line.csv": {},
    "frame_and_time.txt": {},
    "frame_only.txt": {"fps": 30.0},
    "latin1_crlf.txt": {},
}


def test_every_fixture_is_listed():
    assert sorted(p.name for p in FIXTURES.iterdir()) == sorted(LAYOUTS)


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_layout_loads_to_the_same_numbers(name):
    with pytest.warns(UserWarning, match="1 row"):  # the unmarked frame, said aloud
        tr = load_csv(FIXTURES / name, **LAYOUTS[name])
    np.testing.assert_allclose(tr.t, T, atol=1e-4 if name == "frame_only.txt" else 0)
    np.testing.assert_array_equal(tr.x, X)
    np.testing.assert_array_equal(tr.y, Y)


def test_lab_reexports_the_loader():
    assert load_from_lab is load_csv


@pytest.mark.parametrize("name", ["multi_new_form.txt", "multi_shared_time.txt"])
def test_several_tracks_need_a_name(name):
    with pytest.raises(ValueError, match=r"2 tracks \('mass .', 'mass .'\).*track="):
        load_csv(FIXTURES / name)
    with pytest.raises(ValueError, match="track must be one of 'mass ."):
        load_csv(FIXTURES / name, track="mass C")


def test_other_track_of_a_multi_export():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # track B has every frame
        tr = load_csv(FIXTURES / "multi_new_form.txt", track="mass B")
    assert len(tr.t) == 5 and set(tr.x) == {0.5} and set(tr.y) == {0.6}


def test_single_track_named_wrongly():
    with pytest.raises(ValueError, match="one track"):
        load_csv(FIXTURES / "comma.csv", track="mass B")


def test_frame_column_without_time_needs_fps():
    with pytest.raises(
        ValueError,
        match="frame column but no time column: pass the frame rate, --fps on the command line",
    ):
        load_csv(FIXTURES / "frame_only.txt")


# ------------------------------------------------------------------ bad files
def test_directory_refused(tmp_path):
    with pytest.raises(ValueError, match="is a directory"):
        load_csv(tmp_path)


@pytest.mark.parametrize("path", [0, 1, True, None, 2.5])
def test_file_descriptors_and_non_paths_refused(path):
    with pytest.raises(ValueError, match="path must be a file name"):
        load_csv(path)


def test_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError):
        load_csv(tmp_path / "nope.txt")


@pytest.mark.parametrize("content", [b"", b"\n\n  \n"])
def test_empty_file_named(tmp_path, content):
    p = tmp_path / "empty.txt"
    p.write_bytes(content)
    with pytest.raises(ValueError, match=r"empty\.txt is empty"):
        load_csv(p)


def test_binary_file_named(tmp_path):
    p = tmp_path / "video.mp4"
    p.write_bytes(bytes(range(256)) * 8)
    with pytest.raises(ValueError, match=r"video\.mp4 is a binary file"):
        load_csv(p)


def test_missing_column_named(tmp_path):
    p = tmp_path / "two_columns.txt"
    p.write_text("mass A\nt\tx\n0\t1\n1\t2\n")
    with pytest.raises(ValueError, match=r"two_columns\.txt.*\('t', 'x', 'y'\)"):
        load_csv(p)


def test_decimal_commas_keep_every_row(tmp_path):
    p = tmp_path / "de.csv"
    p.write_text("t;x;y\n" + "".join(f"{k},5;{k},25;-{k},125\n" for k in range(50)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tr = load_csv(p)
    assert len(tr.t) == 50
    np.testing.assert_array_equal(tr.t, np.arange(50) + 0.5)
    np.testing.assert_array_equal(tr.y, -(np.arange(50) + 0.125))


def test_semicolon_name_line_does_not_fool_the_sniffer(tmp_path):
    p = tmp_path / "c.csv"
    p.write_text(
        "track; mass A; run 2\nt,x,y\n" + "".join(f"{k},{2 * k},{3 * k}\n" for k in range(9))
    )
    tr = load_csv(p)
    np.testing.assert_array_equal(tr.y, 3 * np.arange(9))
