"""How an answer is judged: numbers, SymPy expressions, choices and functions.

Each checker is an object with ``__call__(answer)``; it returns ``None`` for a right answer
and raises :class:`Wrong` (with a message for the student) otherwise. The messages say what
kind of answer is expected and name a recognised mistake; they never contain the expected
value. :mod:`pendulum.exercises` turns :class:`Wrong` into an ``AssertionError``.

SymPy is imported only when a symbolic answer is checked.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np


class Wrong(Exception):
    """A wrong answer; the message is for the student."""


# ------------------------------------------------------------------ numbers
def as_numbers(answer, shape: tuple[int, ...], what: str) -> np.ndarray:
    """``answer`` as a float array of ``shape``, or :class:`Wrong` saying what was expected."""
    if answer is None:
        raise Wrong(f"got None; expected {what}. Did the cell that computes it run?")
    if callable(answer) and not isinstance(answer, np.ndarray):
        raise Wrong(f"got a function; expected {what}. Call it and pass its result.")
    if isinstance(answer, (str, bytes)):
        raise Wrong(f"got the text {answer!r}; expected {what}, not a string.")
    if isinstance(answer, bool) or isinstance(answer, np.bool_):
        raise Wrong(f"got {answer}; expected {what}, not True or False.")
    if isinstance(answer, dict):
        raise Wrong(f"got a dict; expected {what}.")
    try:
        arr = np.asarray(answer)
    except Exception:  # ragged lists and other oddities
        raise Wrong(f"got a {type(answer).__name__}; expected {what}.") from None
    if arr.dtype == object or arr.dtype.kind in "USVbMm":
        raise Wrong(f"got a {type(answer).__name__} that is not made of numbers; expected {what}.")
    if arr.dtype.kind == "c":
        raise Wrong(f"got a complex number; expected {what} (real).")
    if arr.shape != shape:
        if shape == ():
            raise Wrong(f"got an array of shape {arr.shape}; expected {what}: one number.")
        raise Wrong(f"got shape {arr.shape}; expected {what}: shape {shape}.")
    arr = arr.astype(float)
    if not np.all(np.isfinite(arr)):
        raise Wrong(f"got NaN or infinity; expected {what}. Look for a 0/0 or an empty array.")
    return arr


def _close(a: np.ndarray, b: np.ndarray, rtol: float, atol: float) -> bool:
    mask = ~np.isnan(b)  # NaN in a mistake pattern: that component can be anything
    return bool(np.all(np.abs(a[mask] - b[mask]) <= rtol * np.abs(b[mask]) + atol))


# Factors that turn a right answer into a typical slip. The message names the factor only.
FACTORS = (
    (2.0, "about twice the expected value"),
    (0.5, "about half the expected value"),
    (2 * math.pi, "about 2π times the expected value (radians and cycles?)"),
    (1 / (2 * math.pi), "about 1/(2π) of the expected value (cycles and radians?)"),
    (-1.0, "the expected size with the wrong sign"),
    (10.0, "about 10 times the expected value (units?)"),
    (0.1, "about a tenth of the expected value (units?)"),
    (100.0, "about 100 times the expected value (per cent, or centimetres?)"),
    (0.01, "about a hundredth of the expected value (per cent, or centimetres?)"),
    (1000.0, "about 1000 times the expected value (units?)"),
    (0.001, "about a thousandth of the expected value (units?)"),
)


@dataclass
class Numeric:
    """A number (or a fixed-shape array) with a relative tolerance.

    ``mistakes`` are ``(value, message)`` pairs, matched within ``mistake_rtol``; a NaN in a
    mistake value matches anything in that component. ``sort=True`` compares sorted values.
    """

    value: Any
    rtol: float
    what: str
    atol: float = 0.0
    mistakes: Sequence[tuple[Any, str]] = ()
    mistake_rtol: float | None = None
    sort: bool = False

    def __post_init__(self):
        self.value = np.asarray(self.value, dtype=float)
        self.shape = self.value.shape

    def _prepare(self, arr):
        return np.sort(arr.ravel()) if self.sort else arr

    def __call__(self, answer):
        arr = self._prepare(as_numbers(answer, self.shape, self.what))
        ref = self._prepare(self.value)
        if _close(arr, ref, self.rtol, self.atol):
            return
        mrtol = self.rtol if self.mistake_rtol is None else self.mistake_rtol
        for value, message in self.mistakes:
            if _close(arr, self._prepare(np.asarray(value, dtype=float)), mrtol, self.atol):
                raise Wrong(message)
        for factor, message in FACTORS:
            if _close(arr, factor * ref, max(self.rtol, 0.02), self.atol):
                raise Wrong(f"your answer is {message}.")
        close = f"within {self.rtol:.0%} of" if self.rtol >= 0.01 else "close enough to"
        raise Wrong(f"not {close} the expected value; expected {self.what}.")


# ------------------------------------------------------------------ choices
@dataclass
class Choice:
    """One letter out of ``options``; ``notes`` say why a wrong option is wrong."""

    options: dict[str, str]
    correct: str
    notes: dict[str, str] = field(default_factory=dict)

    def __post_init__(self):
        assert self.correct in self.options
        assert set(self.notes) == set(self.options) - {self.correct}, "a note per wrong option"

    @property
    def what(self) -> str:
        return "one letter, " + ", ".join(f'"{k}"' for k in self.options)

    def __call__(self, answer):
        if not isinstance(answer, str):
            got = "None" if answer is None else f"a {type(answer).__name__}"
            raise Wrong(f"got {got}; expected {self.what} (a string).")
        key = answer.strip().strip("()").upper()
        if key not in self.options:
            raise Wrong(f"got {answer!r}; expected {self.what}.")
        if key != self.correct:
            raise Wrong(f"not option {key}: {self.notes[key]}")


# --------------------------------------------------------- SymPy expressions
def _plain(expr, allowed: Sequence[str], what: str):
    """``expr`` with symbols and functions of t made plain symbols matched by name."""
    import sympy as sp

    if isinstance(expr, sp.Equality):
        expr = expr.lhs - expr.rhs
    if isinstance(expr, (list, tuple)) and len(expr) == 1:
        expr = expr[0]
    if isinstance(expr, sp.Equality):
        expr = expr.lhs - expr.rhs
    if isinstance(expr, numbers.Number) and not isinstance(expr, bool):
        expr = sp.sympify(expr)
    if not isinstance(expr, sp.Basic) or isinstance(expr, sp.logic.boolalg.Boolean):
        got = "None" if expr is None else f"a {type(expr).__name__}"
        raise Wrong(f"got {got}; expected {what} (a SymPy expression).")
    # derivatives of f(t) -> f_d1, f_d2, ...; then f(t) -> f; then symbols by name
    reps = {}
    for d in sorted(expr.atoms(sp.Derivative), key=lambda d: -d.derivative_count):
        fn = d.expr
        if isinstance(fn, sp.core.function.AppliedUndef):
            reps[d] = sp.Symbol(f"{fn.func.__name__}_d{d.derivative_count}")
    expr = expr.subs(reps)
    expr = expr.subs(
        {f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef)}
    )
    expr = expr.xreplace({s: sp.Symbol(s.name) for s in expr.free_symbols})
    if expr.atoms(sp.Derivative):
        raise Wrong(f"the expression still holds unevaluated derivatives; expected {what}.")
    unknown = sorted(s.name for s in expr.free_symbols if s.name not in allowed)
    if unknown:
        raise Wrong(
            f"the expression uses {', '.join(unknown)}; expected {what}, written with "
            f"{', '.join(allowed)} only."
        )
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise Wrong(f"the expression holds NaN or infinity; expected {what}.")
    return expr


def _numerically_equal(a, b, names: Sequence[str], proportional: bool = False, state=()) -> bool:
    """a == b at random points; or, if ``proportional``, a = c b with c != 0 not depending on
    the ``state`` symbols (c may depend on the parameters: m l² θ'' + ... and θ'' + ...)."""
    import sympy as sp

    rng = np.random.default_rng(12)
    syms = [sp.Symbol(n) for n in names]
    fa, fb = sp.lambdify(syms, a, "numpy"), sp.lambdify(syms, b, "numpy")
    is_state = np.array([n in state for n in names], dtype=bool)
    for _ in range(3):
        params = rng.uniform(0.2, 0.9, len(syms))
        ratios = []
        for _ in range(5):
            pt = np.where(is_state, rng.uniform(0.2, 0.9, len(syms)), params)
            if not proportional:
                params = rng.uniform(0.2, 0.9, len(syms))  # every symbol varies
            with np.errstate(all="ignore"):
                va, vb = complex(fa(*pt)), complex(fb(*pt))
            if not (np.isfinite(va) and np.isfinite(vb)):
                continue
            if proportional:
                if abs(vb) < 1e-300:
                    continue
                ratios.append(va / vb)
            elif abs(va - vb) > 1e-9 * (1 + abs(vb)):
                return False
        if proportional:
            if not ratios or abs(ratios[0]) < 1e-12:
                return False
            if not all(abs(r - ratios[0]) <= 1e-9 * abs(ratios[0]) for r in ratios):
                return False
    return True


@dataclass
class Symbolic:
    """A SymPy expression equal to ``reference`` (or proportional to it, for an equation).

    ``names`` are the symbols (and functions of t, whose derivatives are named
    ``f_d1``, ``f_d2``) the expression may use; they are matched by name, so any
    assumptions (``positive=True``) are fine. ``mistakes`` are ``(expression, message)``.
    For ``proportional=True`` the constant may hold any symbol except those in ``state``.
    """

    reference: str
    names: Sequence[str]
    what: str
    proportional: bool = False
    state: Sequence[str] = ()
    mistakes: Sequence[tuple[str, str]] = ()

    def _sym(self, text: str):
        import sympy as sp

        return sp.sympify(text, locals={n: sp.Symbol(n) for n in self.names})

    def _same(self, expr, ref) -> bool:
        import sympy as sp

        if self.proportional:
            return _numerically_equal(expr, ref, self.names, proportional=True, state=self.state)
        return _numerically_equal(expr, ref, self.names) and sp.simplify(expr - ref) == 0

    def __call__(self, answer):
        expr = _plain(answer, self.names, self.what)
        if self._same(expr, self._sym(self.reference)):
            return
        for text, message in self.mistakes:
            if self._same(expr, self._sym(text)):
                raise Wrong(message)
        raise Wrong(f"not equal to the expected expression; expected {self.what}.")


@dataclass
class Property:
    """A SymPy expression that passes ``test(expr) -> None | str`` (a message when wrong)."""

    test: Callable
    names: Sequence[str]
    what: str

    def __call__(self, answer):
        expr = _plain(answer, self.names, self.what)
        message = self.test(expr)
        if message:
            raise Wrong(message)


# ------------------------------------------------------------------ functions
@dataclass
class Function:
    """A function the student writes, called on ``cases`` and compared with ``reference``.

    ``cases`` is a callable returning a list of ``(args, kwargs)``; ``reference(*args,
    **kwargs)`` is an independent implementation (a closed form). ``mistakes`` are
    ``(mistaken_function, message)``: if the answer agrees with one on every case, its
    message is given. ``shape`` is the expected result's shape, or a callable of the case.
    """

    reference: Callable
    cases: Callable[[], list]
    what: str
    rtol: float = 1e-9
    atol: float = 0.0
    mistakes: Sequence[tuple[Callable, str]] = ()
    compare: Callable | None = None  # (result, expected) -> bool, instead of allclose

    def _run(self, fn, args, kwargs):
        try:
            return fn(*args, **kwargs)
        except NotImplementedError:
            raise  # not answered yet: the stub's own message says which exercise
        except Exception as exc:  # shown as a message, never as a bare traceback
            raise Wrong(
                f"your function raised {type(exc).__name__}: {exc}. Expected {self.what}."
            ) from None

    def _equal(self, got, want) -> bool:
        if self.compare is not None:
            return bool(self.compare(got, want))
        return _close(np.asarray(got, float), np.asarray(want, float), self.rtol, self.atol)

    def __call__(self, answer):
        if not callable(answer):
            got = "None" if answer is None else f"a {type(answer).__name__}"
            raise Wrong(f"got {got}; expected {self.what}. Pass the function itself.")
        cases = self.cases()
        results = []
        for args, kwargs in cases:
            want = self.reference(*args, **kwargs)
            got = self._run(answer, args, kwargs)
            if self.compare is None:
                shape = np.shape(want)
                got = as_numbers(got, shape, f"{self.what}, returning shape {shape}")
            results.append((got, want, args, kwargs))
        if all(self._equal(g, w) for g, w, *_ in results):
            return
        for mistaken, message in self.mistakes:
            try:
                same = all(self._equal(g, mistaken(*a, **k)) for g, _, a, k in results)
            except Exception:
                same = False
            if same:
                raise Wrong(message)
        raise Wrong(f"your function gives a wrong result on a test case; expected {self.what}.")


@dataclass
class Custom:
    """Anything else: ``test(answer) -> None | str`` (a message when wrong)."""

    test: Callable
    what: str

    def __call__(self, answer):
        if answer is None:
            raise Wrong(f"got None; expected {self.what}.")
        try:
            message = self.test(answer)
        except Wrong:
            raise
        except Exception as exc:
            raise Wrong(
                f"could not read your answer ({type(exc).__name__}: {exc}); expected {self.what}."
            ) from None
        if message:
            raise Wrong(message)
