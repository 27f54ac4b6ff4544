"""Data files that ship inside the package, found wherever the package is installed.

Chapters, exercise notebooks and tests read their data through this module rather
than through a path relative to a notebook, so the same cell runs in the repository,
on Binder, on Colab and in a downloaded copy of a notebook.

>>> from pendulum import data
>>> data.names()
('lab_coverage.json', 'synthetic_tracker.txt')
>>> data.path("synthetic_tracker.txt").name
'synthetic_tracker.txt'
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

__all__ = ["names", "path", "read_text"]

#: The synthetic Tracker export (``scripts/make_synthetic_tracker.py``): the one record
#: that chapter 8 and exercise notebooks 7 and 8 analyse.
SYNTHETIC_TRACKER = "synthetic_tracker.txt"


def names() -> tuple[str, ...]:
    """The names of the data files shipped with the package, sorted."""
    root = resources.files(__name__)
    return tuple(
        sorted(p.name for p in root.iterdir() if p.is_file() and not p.name.endswith(".py"))
    )


def path(name: str) -> Path:
    """The path of the shipped data file ``name`` on this machine.

    Parameters
    ----------
    name : str
        One of :func:`names`, e.g. ``"synthetic_tracker.txt"`` (:data:`SYNTHETIC_TRACKER`).

    Raises
    ------
    ValueError
        If ``name`` is not a shipped data file; the message lists those that are.
    """
    if not isinstance(name, str) or name not in names():
        raise ValueError(
            f"name={name!r} is not a data file shipped with pendulum; "
            f"choose one of {', '.join(names())}"
        )
    found = resources.files(__name__) / name
    # The package is installed as files (editable or a wheel), never zipped: a real path.
    return Path(str(found))


def read_text(name: str) -> str:
    """The text of the shipped data file ``name`` (UTF-8)."""
    return path(name).read_text(encoding="utf-8")
