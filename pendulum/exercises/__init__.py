"""Checked exercises: ``check(exercise_id, answer)`` and ``catalog()``.

Every exercise of the course, in the chapters and in the exercise notebooks, is registered
here under its number ("4.2": chapter 4, exercise 2).

>>> from pendulum import exercises
>>> exercises.check("1.1", 628.3)          # doctest: +SKIP
✓ Exercise 1.1: correct
>>> exercises.check("1.1", 314.2)          # doctest: +SKIP
AssertionError: Exercise 1.1, not yet: this is the time from a silence to the loudest ...

A wrong answer raises ``AssertionError``. Its message says what kind of answer was expected
(a number and its units, a shape, a choice, a function), names the likely mistake when it
recognises it and says which section to reread. It never contains the expected value.
``None``, NaN, a wrong type or a wrong shape are rejected the same way.

Reference values come from an independent route: a closed form written here, or a stored
number that ``tests/test_exercises.py`` recomputes by a second method (a simulation, a
root search). They are never taken from the package function an exercise asks for.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .kinds import Wrong

LEVELS = ("high school", "first-year", "advanced undergraduate")
KINDS = ("numeric", "symbolic", "multiple choice", "code")

__all__ = ["check", "catalog", "get", "options", "Exercise", "LEVELS", "KINDS"]


@dataclass(frozen=True)
class Exercise:
    """One exercise: what it is, where it lives, how it is checked.

    Attributes
    ----------
    id : str
        "chapter.number", e.g. "4.2".
    chapter : int
    level : str
        One of :data:`LEVELS`.
    kind : str
        One of :data:`KINDS`.
    title : str
    reread : str
        The section a student should reread after a wrong answer.
    checker : callable
        ``checker(answer)`` returns None or raises :class:`~pendulum.exercises.kinds.Wrong`.
    where : str
        The page that holds it: a chapter (``book/04_numerics``) or a notebook.
    label : str or None
        The ``{exercise}`` label of an in-chapter exercise.
    minutes : int
        Time a student typically needs.
    catches : str
        What the check catches (for the instructors' page).
    solution : object
        A right answer (for the tests); a callable ``solution()`` is called first.
    mistakes : tuple
        Likely wrong answers, each ``(answer, words the message must contain)`` (for tests).
    """

    id: str
    chapter: int
    level: str
    kind: str
    title: str
    reread: str
    checker: Any
    where: str
    label: str | None = None
    minutes: int = 10
    catches: str = ""
    solution: Any = None
    mistakes: tuple = field(default=(), repr=False)

    def __post_init__(self):
        assert self.level in LEVELS, self.level
        assert self.kind in KINDS, self.kind
        assert self.id.split(".")[0] == str(self.chapter), self.id

    @property
    def number(self) -> int:
        return int(self.id.split(".")[1])


def _registry() -> dict[str, Exercise]:
    from .registry import EXERCISES

    return {e.id: e for e in EXERCISES}


_CACHE: dict[str, Exercise] = {}


def _all() -> dict[str, Exercise]:
    if not _CACHE:
        _CACHE.update(_registry())
    return _CACHE


def get(exercise_id) -> Exercise:
    """The :class:`Exercise` with this id; ``ValueError`` naming the valid ids otherwise."""
    key = str(exercise_id).strip()
    table = _all()
    if key not in table:
        raise ValueError(
            f"exercise_id must be one of the course's exercises ({', '.join(table)}), "
            f"got {exercise_id!r}"
        )
    return table[key]


def check(exercise_id, answer) -> None:
    """Check an answer; print one line if it is right, raise ``AssertionError`` if not.

    Parameters
    ----------
    exercise_id : str
        The exercise's number, e.g. ``"4.2"``.
    answer : object
        A number or array (numeric exercises), a SymPy expression (symbolic), a letter
        (multiple choice) or the function or result you wrote (code).

    Raises
    ------
    AssertionError
        For a wrong answer (including None, NaN, a wrong type or shape), with a message that
        says what was expected and where to reread, without the expected value.
    ValueError
        For an unknown ``exercise_id``.
    NotImplementedError
        For the placeholder ``...`` of an answer cell not yet filled in, or a function of
        yours that still raises it (the stub of a student copy).
    """
    ex = get(exercise_id)
    if answer is Ellipsis:
        raise NotImplementedError(f"Exercise {ex.id}: replace ... by your answer")
    try:
        ex.checker(answer)
    except Wrong as wrong:
        raise AssertionError(f"Exercise {ex.id}, not yet: {wrong} (Reread {ex.reread}.)") from None
    print(f"✓ Exercise {ex.id}: correct")


def catalog() -> list[dict]:
    """Every exercise as a dict: id, chapter, level, kind, title (and where, minutes).

    Sorted by chapter and number.
    """
    rows = sorted(_all().values(), key=lambda e: (e.chapter, e.number))
    return [
        {
            "id": e.id,
            "chapter": e.chapter,
            "level": e.level,
            "kind": e.kind,
            "title": e.title,
            "where": e.where,
            "minutes": e.minutes,
            "catches": e.catches,
        }
        for e in rows
    ]


class Options:
    """The options of a multiple-choice exercise, shown as a lettered list."""

    def __init__(self, ex: Exercise):
        self.exercise = ex
        self.options = ex.checker.options

    def __repr__(self) -> str:
        return "\n".join(f"{k}. {v}" for k, v in self.options.items())

    def _repr_html_(self) -> str:
        import html

        items = "".join(
            f"<li><strong>{k}.</strong> {html.escape(v)}</li>" for k, v in self.options.items()
        )
        return (
            f'<ul class="exercise-options" data-exercise="{self.exercise.id}" '
            f'style="list-style: none">{items}</ul>'
        )


def options(exercise_id) -> Options:
    """The options of a multiple-choice exercise (displays as a lettered list)."""
    ex = get(exercise_id)
    if ex.kind != "multiple choice":
        raise ValueError(
            f"exercise_id must name a multiple-choice exercise, got {exercise_id!r} ({ex.kind})"
        )
    return Options(ex)
