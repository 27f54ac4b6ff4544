"""Precomputed numerics: long, deterministic results computed once and shipped.

Some book pages (chapter 7 and section 7.1) ask the package for the same
expensive numerics on every build: a sweep to ``t = 60000`` near the 1:1
resonance, the precession rates of a family of ellipses, dozens of
high-accuracy periods. The functions that compute them
(:func:`pendulum.studies.sweep`, :func:`pendulum.surfaces.precession_rates`,
:func:`pendulum.studies.measured_period`) first look their exact arguments up
here; on a hit they return the stored result, otherwise they compute it as
always. The results live in ``pendulum/data/precomputed.json``, written by
``scripts/make_precomputed.py`` (which runs every request fresh), and
``tests/test_precomputed.py`` checks that the file is current: every request
of the script is stored, and stored results agree with fresh computations.

A key holds every argument that changes the result, the backend and its
tolerance included, so the scipy fallback, another tolerance or another point
never hits a heyoka result. ``PENDULUM_NO_PRECOMPUTED=1`` turns the lookup off.
"""

from __future__ import annotations

import json
import math
import os
import threading
from contextlib import contextmanager
from importlib import resources

__all__ = ["FILE", "lookup", "store", "recording", "key"]

#: The data file, in :mod:`pendulum.data`.
FILE = "precomputed.json"

_TABLE: dict | None = None
_LOCK = threading.Lock()
#: While :func:`recording` is active: the results computed, by kind and key.
_RECORDING: list[dict] = []


def _number(v):
    """A JSON-safe, exact form of one argument (floats by repr: round-trips exactly)."""
    if isinstance(v, bool) or v is None or isinstance(v, str | int):
        return v
    if isinstance(v, float):
        return repr(v)
    if hasattr(v, "tolist"):
        return _number(v.tolist())
    if isinstance(v, list | tuple):
        return [_number(u) for u in v]
    if isinstance(v, dict):
        return {str(k): _number(u) for k, u in sorted(v.items())}
    return repr(v)


def key(**arguments) -> str:
    """The lookup key of one computation: its arguments, exactly, as one string."""
    return json.dumps(_number(arguments), sort_keys=True, separators=(",", ":"))


def _table() -> dict:
    global _TABLE
    if _TABLE is None:
        with _LOCK:
            if _TABLE is None:
                try:
                    text = (resources.files("pendulum.data") / FILE).read_text(encoding="utf-8")
                    _TABLE = json.loads(text).get("entries", {})
                except (FileNotFoundError, ValueError):
                    _TABLE = {}
    return _TABLE


def lookup(kind: str, k: str):
    """The stored result of ``kind`` for key ``k``, or ``None``."""
    if _RECORDING or os.environ.get("PENDULUM_NO_PRECOMPUTED"):
        return None
    return _table().get(kind, {}).get(k)


def store(kind: str, k: str, value) -> None:
    """Hand a freshly computed result to :func:`recording` (no-op otherwise)."""
    if _RECORDING:
        _RECORDING[-1].setdefault(kind, {})[k] = value


@contextmanager
def recording():
    """Compute everything fresh (no lookups) and collect the results, for the script."""
    out: dict = {}
    _RECORDING.append(out)
    try:
        yield out
    finally:
        _RECORDING.pop()


def encode_float(v):
    """``None``/NaN/inf-safe JSON form of a float."""
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else repr(v)


def decode_float(v):
    if v is None:
        return None
    return float(v)
