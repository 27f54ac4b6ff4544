"""The course's exercises, assembled from one module per chapter.

Each ``chapterN`` module defines its chapter's exercises (:func:`exercises`, and for chapters
3, 5 and 7 the shown derivation steps, :func:`derivations`); the numbers that need a
simulation are :data:`STORED` (in :mod:`.common`), recomputed by ``tests/test_exercises.py``.
"""

from __future__ import annotations

from . import chapter1, chapter2, chapter3, chapter4, chapter5, chapter6, chapter7, chapter8
from .common import STORED

__all__ = ["EXERCISES", "STORED"]

#: Every exercise, chapter by chapter, then the shown derivations.
EXERCISES = [
    *chapter1.exercises(),
    *chapter2.exercises(),
    *chapter3.exercises(),
    *chapter4.exercises(),
    *chapter5.exercises(),
    *chapter6.exercises(),
    *chapter7.exercises(),
    *chapter8.exercises(),
    *chapter3.derivations(),
    *chapter5.derivations(),
    *chapter7.derivations(),
]
