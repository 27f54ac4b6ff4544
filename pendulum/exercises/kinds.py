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
import re
import signal
import sys
import threading
import time
import traceback
from collections.abc import Callable, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

#: Seconds a function of the student's may take on one test case before the check gives up.
TIME_LIMIT = 30.0


class Wrong(Exception):
    """A wrong answer; the message is for the student."""


class Mistake(NamedTuple):
    """A likely wrong answer and the message that names it, stated once.

    A checker's ``mistakes`` hold them (``answer``: a value, a function, an expression's
    text); an :class:`~pendulum.exercises.Exercise` lists the same objects as the mistakes
    its tests try (:meth:`_Checker.example` turns one into an answer a student could give).
    A plain ``(answer, message)`` pair works wherever a Mistake does.
    """

    answer: Any
    message: str


class _Checker:
    """Checkers show what they expect, never the reference itself (``exercises.get`` shows
    an Exercise, and a student may print it)."""

    def __repr__(self) -> str:
        what = getattr(self, "what", "")
        name = type(self).__name__
        return f"<{name} check: {what}>" if what else f"<{name} check>"

    def example(self, mistake) -> tuple[Any, str]:
        """``mistake`` as the tests try it: ``(an answer a student could give, its message)``."""
        return mistake


def describe(obj) -> str:
    """What ``obj`` is, for a message: "None", "True", "an int", "a list", "a SymPy expression"."""
    if obj is None or isinstance(obj, (bool, np.bool_)):
        return str(bool(obj)) if obj is not None else "None"
    sp = sys.modules.get("sympy")
    if sp is not None and isinstance(obj, sp.Basic):
        if isinstance(obj, sp.Equality):
            return "a SymPy equation"
        return "a SymPy number" if obj.is_number else "a SymPy expression"
    if isinstance(obj, np.ndarray):
        return "a NumPy array"
    if callable(obj) and not isinstance(obj, type):
        return "a function"
    name = type(obj).__name__
    return ("an " if name[:1].lower() in "aeiou" else "a ") + name


def _from_sympy(answer, what: str):
    """SymPy numbers (and lists of them) as floats; SymPy only if it is already imported."""
    sp = sys.modules.get("sympy")
    if sp is None:
        return answer

    def conv(v):
        if isinstance(v, sp.MatrixBase):
            return [conv(x) for x in v.tolist()]
        if isinstance(v, (list, tuple)):
            return [conv(x) for x in v]
        if isinstance(v, np.ndarray) and v.dtype == object:
            return [conv(x) for x in v.tolist()]
        if not isinstance(v, sp.Basic):
            return v
        if isinstance(v, (sp.Equality, sp.logic.boolalg.Boolean)):
            raise Wrong(f"got {describe(v)}; expected {what}.")
        if v.has(sp.Order):
            v = v.removeO()
        if v.free_symbols:
            names = ", ".join(sorted(str(x) for x in v.free_symbols))
            raise Wrong(
                f"got a SymPy expression that still holds {names}; expected {what}. "
                "Substitute the numbers (.subs) first."
            )
        z = complex(sp.N(v, 17))
        if abs(z.imag) > 1e-12 * max(1.0, abs(z.real)):
            return z
        return z.real

    return conv(answer)


# ------------------------------------------------------------------ numbers
def as_numbers(
    answer, shape: tuple[int, ...], what: str, *, got: str = "got", array: bool = False
) -> np.ndarray:
    """``answer`` as a float array of ``shape``, or :class:`Wrong` saying what was expected.

    SymPy numbers (``sp.sqrt(7)/35``, ``200*sp.pi``, with or without ``O(…)``) count as numbers.
    ``got`` starts the message ("your function returned"); ``array=True`` refuses a list or
    a tuple where the next cell computes with a NumPy array.
    """
    if answer is None:
        raise Wrong(f"{got} None; expected {what}. Did the cell that computes it run?")
    if callable(answer) and not isinstance(answer, np.ndarray):
        raise Wrong(f"{got} a function; expected {what}. Call it and pass its result.")
    if isinstance(answer, (str, bytes)):
        raise Wrong(f"{got} the text {answer!r}; expected {what}, not a string.")
    if isinstance(answer, bool) or isinstance(answer, np.bool_):
        raise Wrong(f"{got} {answer}; expected {what}, not True or False.")
    if isinstance(answer, dict):
        raise Wrong(f"{got} a dict; expected {what}.")
    if array and shape != () and isinstance(answer, (list, tuple)):
        raise Wrong(
            f"{got} {describe(answer)}; expected {what} as a NumPy array: the next cells compute "
            "with it (np.asarray turns a list into one)."
        )
    original = answer
    answer = _from_sympy(answer, what)
    try:
        arr = np.asarray(answer)
    except Exception:  # ragged lists and other oddities
        raise Wrong(f"{got} {describe(original)}; expected {what}.") from None
    if arr.dtype == object or arr.dtype.kind in "USVbMm":
        raise Wrong(f"{got} {describe(original)} that is not made of numbers; expected {what}.")
    if arr.dtype.kind == "c":
        raise Wrong(f"{got} a complex number; expected {what} (real).")
    if arr.shape != shape:
        want = "one number" if shape == () else f"shape {shape}"
        have = "one number" if arr.shape == () else f"shape {arr.shape}"
        raise Wrong(f"{got} {have}; expected {what} ({want}).")
    arr = arr.astype(float)
    if not np.all(np.isfinite(arr)):
        raise Wrong(f"{got} NaN or infinity; expected {what}. Look for a 0/0 or an empty array.")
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


@dataclass(repr=False)
class Numeric(_Checker):
    """A number (or a fixed-shape array) with a relative tolerance.

    ``mistakes`` are :class:`Mistake` ``(value, message)``, matched within ``mistake_rtol``;
    a NaN in a mistake value matches anything in that component. ``sort=True`` compares
    sorted values.
    """

    value: Any
    rtol: float
    what: str
    atol: float = 0.0
    mistakes: Sequence[Mistake] = ()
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
@dataclass(repr=False)
class Choice(_Checker):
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
            raise Wrong(f"got {describe(answer)}; expected {self.what} (a string, in quotes).")
        key = answer.strip().strip("()").upper()
        if key not in self.options:
            raise Wrong(f"got {answer!r}; expected {self.what}.")
        if key != self.correct:
            raise Wrong(f"not option {key}: {self.notes[key]}")

    def example(self, mistake) -> tuple[Any, str]:
        """A wrong letter (``"B"``) and its note."""
        if isinstance(mistake, str):
            return Mistake(mistake, self.notes[mistake])
        return mistake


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
        raise Wrong(f"got {describe(expr)}; expected {what} (a SymPy expression).")
    if expr.has(sp.Order):  # a truncated series: its O(...) is not part of the answer
        expr = expr.xreplace({o: sp.S.Zero for o in expr.atoms(sp.Order)})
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


def _numerically_equal(a, b, names: Sequence[str]) -> bool:
    """a == b at random points (every symbol varies)."""
    import sympy as sp

    rng = np.random.default_rng(12)
    syms = [sp.Symbol(n) for n in names]
    fa, fb = sp.lambdify(syms, a, "numpy"), sp.lambdify(syms, b, "numpy")
    for _ in range(15):
        pt = rng.uniform(0.2, 0.9, len(syms))
        with np.errstate(all="ignore"):
            va, vb = complex(fa(*pt)), complex(fb(*pt))
        if not (np.isfinite(va) and np.isfinite(vb)):
            continue
        if abs(va - vb) > 1e-9 * (1 + abs(vb)):
            return False
    return True


_DERIVATIVE = re.compile(r"^(?P<f>.+)_d(?P<n>\d+)$")


def _same_equation(a, b, names: Sequence[str], state: Sequence[str]) -> bool:
    """``a = 0`` and ``b = 0`` are the same equation of motion.

    ``b`` (the reference) is linear in the highest derivative ``q`` (``theta_d2``):
    ``b = A q + B``. At random states, of both signs and over a wide range
    (``state``; the parameters are positive), ``a`` must vanish at ``q = −B/A`` and only
    there (probed at four other values of ``q``). So a nonzero factor, ``sp.Eq(θ'', …)``
    solved for the highest derivative, or both sides moved are all accepted; ``sin|θ|``,
    ``|y| ẏ²`` or ``√(sin²θ)``, which agree with the right terms for positive values only,
    are not.
    """
    import sympy as sp

    tops = [(int(m["n"]), n) for n in state if (m := _DERIVATIVE.match(n))]
    top = max(tops)[1]
    q = sp.Symbol(top)
    A, B = sp.diff(b, q), b.subs(q, 0)
    syms = [sp.Symbol(n) for n in names]
    fa = sp.lambdify(syms, a, "numpy")
    fA, fB = sp.lambdify(syms, A, "numpy"), sp.lambdify(syms, B, "numpy")
    i_top = list(names).index(top)
    is_state = np.array([n in state for n in names], dtype=bool)
    rng = np.random.default_rng(12)
    good = 0
    for _ in range(24):
        pt = np.where(is_state, rng.uniform(-2.5, 2.5, len(syms)), rng.uniform(0.3, 2.0, len(syms)))
        pt[i_top] = 0.0
        with np.errstate(all="ignore"):
            A_, B_ = complex(fA(*pt)), complex(fB(*pt))
            if not (np.isfinite(A_) and np.isfinite(B_)) or abs(A_) < 1e-9:
                continue
            root = (-B_ / A_).real
            probes = [root - 0.7, root + 0.9, root + 2.3] + ([0.0] if abs(root) > 0.2 else [])
            values = []
            for value in [root, *probes]:
                pt[i_top] = value
                values.append(complex(fa(*pt)))
        if not all(np.isfinite(v) for v in values):
            continue
        at_root, others = abs(values[0]), [abs(v) for v in values[1:]]
        scale = max(others)
        if scale == 0 or min(others) <= 1e-6 * scale or at_root > 1e-9 * scale:
            return False
        good += 1
    return good >= 8


@dataclass(repr=False)
class Symbolic(_Checker):
    """A SymPy expression equal to ``reference`` (or, for an equation, an equivalent one).

    ``names`` are the symbols (and functions of t, whose derivatives are named
    ``f_d1``, ``f_d2``) the expression may use; they are matched by name, so any
    assumptions (``positive=True``) are fine. A truncated series may keep its ``O(…)``.
    ``mistakes`` are :class:`Mistake` ``(expression's text, message)``. For
    ``equation=True`` the answer is an equation of motion (an expression equal to zero,
    or an ``sp.Eq``) in the ``state`` symbols: any form with the same solution for the
    highest derivative passes (:func:`_same_equation`).
    """

    reference: str
    names: Sequence[str]
    what: str
    equation: bool = False
    state: Sequence[str] = ()
    mistakes: Sequence[Mistake] = ()

    def _sym(self, text: str):
        import sympy as sp

        return sp.sympify(text, locals={n: sp.Symbol(n) for n in self.names})

    def _same(self, expr, ref) -> bool:
        import sympy as sp

        if self.equation:
            return _same_equation(expr, ref, self.names, self.state)
        return _numerically_equal(expr, ref, self.names) and sp.simplify(expr - ref) == 0

    def example(self, mistake) -> tuple[Any, str]:
        """A Mistake whose answer is an expression's text, as the SymPy expression a student
        would pass (built when the test calls it: SymPy is imported only then)."""
        if isinstance(mistake, Mistake) and isinstance(mistake.answer, str):
            text = mistake.answer
            return (lambda: self._sym(text)), mistake.message
        return mistake

    def __call__(self, answer):
        expr = _plain(answer, self.names, self.what)
        if self._same(expr, self._sym(self.reference)):
            return
        for text, message in self.mistakes:
            if self._same(expr, self._sym(text)):
                raise Wrong(message)
        raise Wrong(f"not equal to the expected expression; expected {self.what}.")


@dataclass(repr=False)
class Property(_Checker):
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
class _TimeUp(BaseException):
    """Raised inside a student's function when it runs too long (a BaseException, so that
    an ``except Exception`` in the student's code does not swallow it)."""


@contextmanager
def time_limit(seconds: float | None):
    """Stop the code in the ``with`` block after ``seconds`` (raises ``_TimeUp`` in it).

    SIGALRM where there is one (Linux, macOS) and the check runs in the main thread, as in
    a Jupyter kernel; elsewhere a timer interrupts the main thread. Code running in another
    thread is not limited. A long call into compiled code is stopped when it returns.
    """
    main = threading.current_thread() is threading.main_thread()
    if not seconds or not main:
        yield
        return
    if hasattr(signal, "SIGALRM"):

        def alarm(signum, frame):
            raise _TimeUp

        previous = signal.signal(signal.SIGALRM, alarm)
        outer = signal.setitimer(signal.ITIMER_REAL, seconds)[0]
        start = time.monotonic()
        try:
            yield
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
            if outer:  # someone else's alarm was pending: give it back what is left
                signal.setitimer(signal.ITIMER_REAL, max(outer - (time.monotonic() - start), 1e-3))
        return
    import _thread

    fired = threading.Event()

    def interrupt():
        fired.set()
        _thread.interrupt_main()

    timer = threading.Timer(seconds, interrupt)
    timer.start()
    try:
        yield
    except KeyboardInterrupt:
        if fired.is_set():
            raise _TimeUp from None
        raise
    finally:
        timer.cancel()


@dataclass(repr=False)
class Function(_Checker):
    """A function the student writes, called on ``cases`` and compared with ``reference``.

    ``cases`` is a callable returning a list of ``(args, kwargs)``; ``reference(*args,
    **kwargs)`` is an independent implementation (a closed form). ``mistakes`` are
    :class:`Mistake` ``(mistaken_function, message)``: if the answer agrees with one on
    every case, its message is given. The result must have the reference's shape (and be
    a NumPy array if ``array``). Each call is stopped after ``time_limit`` seconds
    (:func:`time_limit`).
    """

    reference: Callable
    cases: Callable[[], list]
    what: str
    rtol: float = 1e-9
    atol: float = 0.0
    mistakes: Sequence[Mistake] = ()
    compare: Callable | None = None  # (result, expected) -> bool, instead of allclose
    array: bool = False  # the result must be a NumPy array (the next cell computes with it)
    time_limit: float = TIME_LIMIT  # seconds per test case

    def _run(self, fn, args, kwargs):
        __tracebackhide__ = True  # a stub's NotImplementedError: show the student's frame only
        try:
            with time_limit(self.time_limit):
                return fn(*args, **kwargs)
        except NotImplementedError:
            raise  # not answered yet: the stub's own message says which exercise
        except _TimeUp:
            raise Wrong(
                f"your function ran for more than {self.time_limit:g} s on one test case and "
                "was stopped: look for a loop that never ends (or far too many steps). "
                f"Expected {self.what}."
            ) from None
        except Exception as exc:  # shown as a message, never as a bare traceback
            where = ""
            frames = [f for f in traceback.extract_tb(exc.__traceback__) if f.line]
            if frames and "pendulum" not in frames[-1].filename.replace("\\", "/").split("/"):
                where = f" in the line `{frames[-1].line.strip()}`"
            raise Wrong(
                f"your function raised {type(exc).__name__}: {exc}{where}. Expected {self.what}."
            ) from None

    def _equal(self, got, want) -> bool:
        if self.compare is not None:
            return bool(self.compare(got, want))
        return _close(np.asarray(got, float), np.asarray(want, float), self.rtol, self.atol)

    def __call__(self, answer):
        __tracebackhide__ = True
        if not callable(answer):
            raise Wrong(f"got {describe(answer)}; expected {self.what}. Pass the function itself.")
        cases = self.cases()
        results = []
        for args, kwargs in cases:
            want = self.reference(*args, **kwargs)
            got = self._run(answer, args, kwargs)
            if self.compare is None:
                got = as_numbers(
                    got, np.shape(want), self.what, got="your function returned", array=self.array
                )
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


@dataclass(repr=False)
class Custom(_Checker):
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
