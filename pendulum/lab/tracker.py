"""Reading a Tracker export: the bob's times and positions from a text table.

`Tracker <https://physlets.org/tracker/>`_ exports a track's data table as
text. Its real files vary with the version, the locale and the options:

* the delimiter is a tab by default, or a comma or a semicolon;
* an optional first line ``#multi:`` marks an export of several tracks;
* a row of track names may stand over the column row, either as a single
  cell (old form: ``mass A``) or with each name over the first column of its
  track and blank cells over the rest (new form: ``mass A<TAB><TAB>mass B``);
* lines may end with a trailing delimiter;
* cells are blank for frames the track has no mark in;
* some locales write decimal commas (``0,0123``), then with ``;`` or a tab
  between cells;
* a ``frame`` column may come with or instead of ``t``.

:func:`load_csv` reads all of these and returns a :class:`Track`. Every error
names the file.
"""

from __future__ import annotations

import csv
import math
import os
import re
import stat
import warnings
from typing import NamedTuple

import numpy as np

__all__ = ["Track", "load_csv", "write_tracker", "DELIMITERS"]

#: Delimiters :func:`load_csv` tries, in this order of precedence.
DELIMITERS = ("\t", ";", ",")
#: Largest file :func:`load_csv` reads (bytes).
MAX_FILE_BYTES = 200_000_000

_DATA_ROW = re.compile(r'^[-+0-9.,;\teE "\r]*$')
_DECIMAL_COMMA = re.compile(r"^\s*[-+]?\d*,\d+([eE][-+]?\d+)?\s*$")


class Track(NamedTuple):
    """Times (s) and positions of a tracked bob, as read by :func:`load_csv`."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray


def _read_text(path) -> str:
    if isinstance(path, (bool, int)) or not isinstance(path, (str, bytes, os.PathLike)):
        raise ValueError(
            f"path must be a file name (str or path-like); got {path!r}. load_csv does not "
            "read from file descriptors or standard input"
        )
    name = os.fsdecode(path)
    if os.path.isdir(path):
        raise ValueError(f"{name} is a directory; pass the exported data file")
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise
    except OSError as exc:
        raise ValueError(f"{name} cannot be read: {exc.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        raise ValueError(
            f"{name} is not a regular file (a device, a pipe or a socket): save the export "
            "to a file and pass its name"
        )
    if info.st_size > MAX_FILE_BYTES:
        raise ValueError(
            f"{name} is {info.st_size / 1e6:.0f} MB, more than {MAX_FILE_BYTES / 1e6:.0f} MB: "
            "export only the track's t, x, y columns, or a shorter part of the film"
        )
    with open(path, "rb") as fh:
        raw = fh.read(MAX_FILE_BYTES + 1)
    if not raw.strip():
        raise ValueError(f"{name} is empty: export the track's data table from Tracker")
    if b"\x00" in raw[:4096] or sum(b < 9 or 13 < b < 32 for b in raw[:4096]) > 8:
        raise ValueError(
            f"{name} is a binary file, not a text table: export the data from Tracker as text "
            "(File > Export > Data), not the video or the .trk project"
        )
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        pass
    try:  # older Windows exports: Latin-1 (ISO 8859-1 / cp1252)
        return raw.decode("cp1252")
    except UnicodeDecodeError:
        raise ValueError(
            f"{name} is neither UTF-8 nor Latin-1 text; save it as UTF-8 and try again"
        ) from None


#: Lines parsed to find the header row before the whole file is.
_HEAD_LINES = 200


def _fast_body(lines, d, idx):
    """The wanted columns of clean numeric rows, or None if any row is not (then the
    row-by-row reader takes over, skipping frames without a mark)."""
    if len(lines) < 2:
        return None
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            arr = np.loadtxt(lines, delimiter=d, usecols=idx, ndmin=2, dtype=float)
    except (ValueError, IndexError):
        return None
    if arr.shape != (len(lines), 3) or not np.all(np.isfinite(arr)):
        return None
    return arr


class _field_limit:
    """Let the csv module read cells as long as the file (it refuses 128 kB by default)."""

    def __init__(self, n: int):
        self.n = max(n + 1, csv.field_size_limit())

    def __enter__(self):
        self.old = csv.field_size_limit(self.n)

    def __exit__(self, *exc):
        csv.field_size_limit(self.old)


def _sniff(lines: list[str]) -> str | None:
    """Delimiter from the data rows (the last lines), not from a name line."""
    tail = lines[-200:]  # the data rows are at the end; a long file needs no more
    data = [ln for ln in tail if _DATA_ROW.match(ln) and any(c.isdigit() for c in ln)][-30:]
    for d in DELIMITERS:
        if data and all(d in ln for ln in data):
            return d
    return None  # whitespace


def _norm(cell: str) -> str:
    return cell.split("(")[0].split("[")[0].strip().strip('"').strip().lower()


def load_csv(
    path,
    *,
    columns=("t", "x", "y"),
    delimiter: str | None = None,
    track: str | None = None,
    fps: float | None = None,
) -> Track:
    """Read a Tracker export: optional name lines, a column row, then numbers.

    Parameters
    ----------
    path : str or path-like
        The file (not a file descriptor: ``load_csv(0)`` is refused).
    columns : tuple of 3 str
        Names of the time and the two position columns, compared
        case-insensitively and ignoring units in brackets (``"t (s)"``
        matches ``"t"``).
    delimiter : str, optional
        Field separator; default: the first of tab, ``;``, ``,`` that every
        one of the last data rows holds, else whitespace.
    track : str, optional
        The track to read when the file holds several (its name as in the
        name row, e.g. ``"mass A"``). Required then; the error lists them.
    fps : float, optional
        Frame rate; used only when the file has a ``frame`` column but no time
        column: ``t = frame / fps``.

    Returns
    -------
    Track
        ``(t, x, y)`` float arrays in the file's units; pass ``scale`` to
        :func:`pendulum.lab.analyse` if ``x, y`` are pixels. Rows with
        a blank or non-numeric cell in the wanted columns (frames the track
        has no mark in) are skipped, with a :class:`UserWarning` saying how
        many.

    Raises
    ------
    ValueError
        Naming the file: not a file name, a directory, empty, binary, not
        text; no column row with all of ``columns``; several tracks and no
        (or an unknown) ``track``; fewer than two numeric rows.
    FileNotFoundError
        If the file does not exist.

    Examples
    --------
    A two-track export with decimal commas (the layout of a German locale):

    >>> import tempfile, pathlib
    >>> text = ("#multi:\\nmass A;;;mass B;;\\nt;x;y;t;x;y\\n"
    ...         "0;0,1;0,2;0;1;2\\n0,5;0,3;0,4;0,5;3;4\\n")
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "two.txt"
    >>> _ = p.write_text(text)
    >>> load_csv(p, track="mass A").x.tolist()
    [0.1, 0.3]
    """
    if (
        isinstance(columns, str)
        or len(columns) != 3
        or not all(isinstance(c, str) for c in columns)
    ):
        raise ValueError(f"columns must be three column names (time, x, y); got {columns!r}")
    if fps is not None and not (isinstance(fps, (int, float)) and math.isfinite(fps) and fps > 0):
        raise ValueError(f"fps must be a positive number (frames per second); got {fps!r}")
    text = _read_text(path)
    name = os.fsdecode(path)
    lines = text.splitlines()  # universal newlines: \n, \r\n and old Macs' \r
    d = delimiter if delimiter is not None else _sniff(lines)

    def parse(part):
        if d is None:
            return [line.split() for line in part]
        try:
            with _field_limit(len(text)):
                return list(csv.reader(part, delimiter=d))
        except csv.Error as exc:
            raise ValueError(f"{name} is not a readable table: {exc}") from None

    # The header is near the top: parse the first lines, and the rest only if needed.
    rows = parse(lines[:_HEAD_LINES])
    wanted = [c.lower() for c in columns]
    frame_ok = fps is not None

    def has_columns(row):
        names = set(map(_norm, row))
        return all(w in names for w in wanted[1:]) and (
            wanted[0] in names or ("frame" in names and frame_ok)
        )

    header = next((h for h, row in enumerate(rows) if has_columns(row)), None)
    if header is None and len(lines) > _HEAD_LINES:
        rows = parse(lines)
        header = next((h for h, row in enumerate(rows) if has_columns(row)), None)
    if header is None:
        frame = any("frame" in map(_norm, row) for row in rows[:20])
        hint = (
            "; it has a frame column but no time column: pass the frame rate, --fps on the "
            "command line (fps= in Python)"
            if frame and fps is None
            else "; pass the file's column names as columns=(time, x, y)"
        )
        raise ValueError(
            f"no header (column) row in {name} names all of the columns {columns!r}{hint}"
        )
    names = [_norm(c) for c in rows[header]]

    # Tracks: a name row over the column row, each name over its first column.
    above = rows[header - 1] if header > 0 else []
    starts = [(i, cell.strip()) for i, cell in enumerate(above) if cell.strip()]
    starts = [(i, s) for i, s in starts if not s.startswith("#")]
    groups: list[tuple[str, list[int]]] = []
    if len(starts) > 1:
        bounds = [i for i, _ in starts] + [len(names)]
        groups = [(s, list(range(bounds[k], bounds[k + 1]))) for k, (_, s) in enumerate(starts)]
    tracks = [
        (s, cols) for s, cols in groups if all(w in [names[c] for c in cols] for w in wanted[1:])
    ]
    if len(tracks) > 1:
        labels = [s for s, _ in tracks]
        twice = sorted({s for s in labels if labels.count(s) > 1})
        if twice and (track is None or track in twice):
            raise ValueError(
                f"{name} holds several tracks named {', '.join(map(repr, twice))}: rename them "
                "in Tracker so that each name is unique, then pass --track (track= in Python)"
            )
        if track is None:
            raise ValueError(
                f"{name} holds {len(tracks)} tracks ({', '.join(map(repr, labels))}); pass "
                "one of them as --track on the command line (track= in Python)"
            )
        if track not in labels:
            raise ValueError(
                f"track must be one of {', '.join(map(repr, labels))} in {name}; got {track!r}"
            )
        cols = dict(tracks)[track]
    else:
        if track is not None:
            label = tracks[0][0] if tracks else (starts[0][1] if starts else None)
            if label != track:
                raise ValueError(
                    f"track must be the one track of {name} ({label!r}); got {track!r}"
                )
        cols = list(range(len(names)))

    def find(w):
        own = [c for c in cols if names[c] == w]
        if own:
            return own[0]
        shared = [c for c, n in enumerate(names) if n == w]  # e.g. one t for all tracks
        return shared[0] if shared else None

    it = find(wanted[0])
    use_frame = it is None
    if use_frame:
        it = find("frame")
    idx = [it, find(wanted[1]), find(wanted[2])]

    body_lines = [ln for ln in lines[header + 1 :] if ln.strip()]
    first = [r for r in parse(body_lines[:200]) if any(cell.strip() for cell in r)]
    decimal_comma = d != "," and any(
        _DECIMAL_COMMA.match(r[i]) for r in first for i in idx if i < len(r)
    )
    arr = None
    if not decimal_comma and not any('"' in ln for ln in body_lines[:200]):
        arr = _fast_body(body_lines, d, idx)  # numpy's C parser: millions of rows in seconds
    if arr is not None:
        t = arr[:, 0] / fps if use_frame else arr[:, 0]
        return Track(t, arr[:, 1], arr[:, 2])
    body = [r for r in parse(body_lines) if any(cell.strip() for cell in r)]
    data, skipped = [], 0
    for row in body:
        try:
            cells = [row[i].strip() for i in idx]
            if decimal_comma:
                cells = [c.replace(",", ".") for c in cells]
            vals = [float(c) for c in cells]
        except (IndexError, ValueError):
            skipped += 1
            continue
        if not all(math.isfinite(v) for v in vals):
            skipped += 1
            continue
        data.append(vals)
    if skipped:
        warnings.warn(
            f"{skipped} row(s) of {name} had a blank or non-numeric cell in {columns!r} "
            "and were skipped (frames without a mark)",
            UserWarning,
            stacklevel=2,
        )
    if len(data) < 2:
        raise ValueError(f"{name} holds {len(data)} numeric row(s) under its header; need >= 2")
    arr = np.array(data, dtype=float)
    t = arr[:, 0] / fps if use_frame else arr[:, 0]
    return Track(t, arr[:, 1], arr[:, 2])


def write_tracker(path, t, x, y, *, name: str = "mass A", comments=(), delimiter: str = "\t"):
    """Write ``t, x, y`` as Tracker's default text export (tab-separated).

    The layout :func:`load_csv` reads: optional comment lines (each written
    with a leading ``#``), the track's name, the column row ``t, x, y`` and one
    row per frame, each line ending with a trailing delimiter as Tracker's do.
    Times get 4 decimals (0.1 ms), positions 5 significant decimals (10 µm).

    Parameters
    ----------
    path : str or path-like
        The file to write (UTF-8).
    t, x, y : array_like
        Frame times (s) and positions (m), equal lengths.
    name : str
        The track's name, Tracker's first line.
    comments : sequence of str
        Lines written first, each prefixed with ``"# "``.
    delimiter : str
        Tab (Tracker's default), ``","`` or ``";"``.
    """
    if delimiter not in DELIMITERS:
        raise ValueError(f"delimiter must be one of {DELIMITERS!r}; got {delimiter!r}")
    t, x, y = (np.asarray(v, dtype=float) for v in (t, x, y))
    if not (t.ndim == x.ndim == y.ndim == 1 and len(t) == len(x) == len(y)):
        raise ValueError("t, x and y must be 1-D arrays of equal length")
    d = delimiter
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        for line in comments:
            fh.write(f"# {line}\n")
        fh.write(f"{name}\n")
        fh.write(f"t{d}x{d}y{d}\n")
        for row in zip(t, x, y, strict=True):
            fh.write(f"{row[0]:.4f}{d}{row[1]:.5f}{d}{row[2]:.5f}{d}\n")
