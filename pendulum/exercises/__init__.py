"""Checked exercises: ``check(exercise_id, answer)`` and ``catalog()``.

Every exercise of the course, in the chapters and in the exercise notebooks, is registered
here under its number ("4.2": chapter 4, exercise 2).

>>> from pendulum import exercises
>>> exercises.check("1.1", 628.3)          # doctest: +SKIP
✓ Exercise 1.1: correct
>>> exercises.check("1.1", 314.2)          # doctest: +SKIP
AssertionError: Exercise 1.1, not yet: this is the time from a silence to the loudest ...

A wrong answer raises ``AssertionError`` (:class:`NotYet`). Its message says what kind of
answer was expected (a number and its units, a shape, a choice, a function), names the likely
mistake when it recognises it and says which section to reread. It never contains the
expected value. ``None``, NaN, a wrong type or a wrong shape are rejected the same way. In
Jupyter the error shows as its message alone, without the frames of this package. A function
of the student's is stopped after :data:`~pendulum.exercises.kinds.TIME_LIMIT` seconds per
test case.

Nothing public hands out a reference value: an :class:`Exercise` shows its number, title,
level, kind and page, and keeps its check and solution private (``_checker``,
``_solution``, for the tests and the instructors).

Reference values come from an independent route: a closed form written here, or a stored
number that ``tests/test_exercises.py`` recomputes by a second method (a simulation, a
root search). They are never taken from the package function an exercise asks for.
"""

from __future__ import annotations

from .exercise import KINDS, LEVELS, Exercise
from .kinds import Wrong

__all__ = ["check", "catalog", "get", "options", "Exercise", "NotYet", "LEVELS", "KINDS"]


class _Short:
    """An error that Jupyter shows as its message alone (IPython's ``_render_traceback_``):
    a student sees what is wrong, not the frames of this package."""

    def _render_traceback_(self) -> list[str]:
        base = next(c for c in type(self).__mro__ if c.__module__ == "builtins")
        return [f"\x1b[0;31m{base.__name__}\x1b[0m: {self}"]


class NotYet(_Short, AssertionError):
    """A wrong answer (an ``AssertionError``): the message says what looks wrong."""


class _Unanswered(_Short, NotImplementedError):
    """An answer cell still holding its placeholder ``...``. Named ``NotImplementedError``,
    as the stubs of a student copy raise it, so that a grader counts both alike."""


_Unanswered.__name__ = _Unanswered.__qualname__ = "NotImplementedError"


class UnknownExercise(_Short, ValueError):
    """An exercise id that is not a string or not a number of the course."""


def _registry() -> dict[str, Exercise]:
    from .registry import EXERCISES

    return {e.id: e for e in EXERCISES}


_CACHE: dict[str, Exercise] = {}


def _all() -> dict[str, Exercise]:
    if not _CACHE:
        _CACHE.update(_registry())
    return _CACHE


def get(exercise_id) -> Exercise:
    """The :class:`Exercise` with this id (a string, ``"5.10"``).

    Raises ``ValueError`` (:class:`UnknownExercise`) for an id that is not a string (the
    number ``5.10`` is ``5.1``) or not a number of the course, naming the valid ids.
    """
    __tracebackhide__ = True
    table = _all()
    if not isinstance(exercise_id, str):
        hint = ""
        if isinstance(exercise_id, float):
            hint = (
                f"; as a number {exercise_id!r} could mean more than one exercise "
                f"({exercise_id!r} and {exercise_id!r}0 are the same float)"
            )
        raise UnknownExercise(
            f'exercise_id must be a string such as "4.2", in quotes, got {exercise_id!r}{hint}'
        )
    key = exercise_id.strip()
    if key not in table:
        raise UnknownExercise(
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
        For an unknown ``exercise_id``, or one that is not a string.
    NotImplementedError
        For the placeholder ``...`` of an answer cell not yet filled in, or a function of
        yours that still raises it (the stub of a student copy).
    """
    __tracebackhide__ = True  # pytest and IPython: the frames of this package are not shown
    ex = get(exercise_id)
    if answer is Ellipsis:
        raise _Unanswered(f"Exercise {ex.id}: replace ... by your answer")
    try:
        ex._checker(answer)
    except Wrong as wrong:
        raise NotYet(f"Exercise {ex.id}, not yet: {wrong} (Reread {ex.reread}.)") from None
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
        self.id = ex.id
        self.options = dict(ex._checker.options)

    def __repr__(self) -> str:
        return "\n".join(f"{k}. {v}" for k, v in self.options.items())

    def _repr_html_(self) -> str:
        import html

        items = "".join(
            f"<li><strong>{k}.</strong> {html.escape(v)}</li>" for k, v in self.options.items()
        )
        return (
            f'<ul class="exercise-options" data-exercise="{self.id}" '
            f'style="list-style: none">{items}</ul>'
        )


def options(exercise_id) -> Options:
    """The options of a multiple-choice exercise (displays as a lettered list)."""
    __tracebackhide__ = True
    ex = get(exercise_id)
    if ex.kind != "multiple choice":
        raise ValueError(
            f"exercise_id must name a multiple-choice exercise, got {exercise_id!r} ({ex.kind})"
        )
    return Options(ex)
