"""One exercise of the course: what it is, where it lives, how it is checked.

The chapter modules build them; :mod:`pendulum.exercises` looks them up and checks answers.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

LEVELS = ("high school", "first-year", "advanced undergraduate")
KINDS = ("numeric", "symbolic", "multiple choice", "code")

__all__ = ["Exercise", "LEVELS", "KINDS"]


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
    where : str
        The page that holds it: a chapter (``book/04_numerics``) or a notebook.
    label : str or None
        The ``{exercise}`` label of an in-chapter exercise.
    minutes : int
        Time a student typically needs.
    catches : str
        What the check catches (for the instructors' page).

    The check (``checker``: ``checker(answer)`` returns None or raises
    :class:`~pendulum.exercises.kinds.Wrong`), a right answer (``solution``; a callable
    ``solution()`` is called first) and the likely wrong answers the tests try
    (``mistakes``) are constructor arguments kept private as ``_checker``, ``_solution`` and
    ``_mistakes``: the tests and the instructors read them, the repr does not show them.
    Each of ``mistakes`` is a :class:`~pendulum.exercises.kinds.Mistake` the checker holds
    (the same object, so that the mistake is stated once), a wrong letter of a
    multiple-choice exercise (its note is the message), or an ``(answer, words the message
    must contain)`` pair for a message the check composes itself. ``_mistakes`` holds them
    all as ``(answer, words)`` pairs, each made by the checker's ``example`` into an answer
    a student could pass (a Symbolic mistake's text becomes a SymPy expression).
    """

    __slots__ = (
        "id",
        "chapter",
        "level",
        "kind",
        "title",
        "reread",
        "where",
        "label",
        "minutes",
        "catches",
        "_checker",
        "_solution",
        "_mistakes",
    )

    def __init__(
        self,
        *,
        id: str,
        chapter: int,
        level: str,
        kind: str,
        title: str,
        reread: str,
        checker: Any,
        where: str,
        label: str | None = None,
        minutes: int = 10,
        catches: str = "",
        solution: Any = None,
        mistakes: Sequence = (),
    ):
        assert level in LEVELS, level
        assert kind in KINDS, kind
        assert id.split(".")[0] == str(chapter), id
        self.id, self.chapter, self.level, self.kind, self.title = id, chapter, level, kind, title
        self.reread, self.where, self.label = reread, where, label
        self.minutes, self.catches = minutes, catches
        self._checker, self._solution = checker, solution
        self._mistakes = tuple(checker.example(m) for m in mistakes)

    @property
    def number(self) -> int:
        return int(self.id.split(".")[1])

    def __repr__(self) -> str:
        return (
            f"<Exercise {self.id}: {self.title} ({self.kind}, {self.level}; "
            f"{self.where.rsplit('/', 1)[-1]})>"
        )
