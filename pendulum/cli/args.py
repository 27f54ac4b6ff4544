"""What every command of the command line shares: the parser, argument checks, one-line errors.

* :class:`Parser` — argparse with one-line errors (exit code 2) and negative numbers in
  every form read as values;
* :func:`finite_float` — an argument type for a finite number, named in its error;
* :func:`check_writable` and :func:`check_outputs` — refuse, before any work, an output
  that cannot be written, that would replace another output or an input, or that
  exists already;
* :func:`one_line` — any exception as the one line the command prints.
"""

from __future__ import annotations

import argparse
import math
import os
import re

__all__ = [
    "Parser",
    "NEGATIVE_NUMBER",
    "finite_float",
    "check_writable",
    "check_outputs",
    "plain_numbers",
    "one_line",
]

#: What argparse should read as a negative number, not as an option: also the
#: exponent form (``--x0 -4e-2``) and ``-inf``, which argparse alone takes for
#: unknown options ("expected one argument").
NEGATIVE_NUMBER = re.compile(
    r"^-(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf|infinity|nan)$", re.IGNORECASE
)


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit code 2) instead of usage dumps.

    Negative numbers in every form (``-0.04``, ``-4e-2``, ``-inf``) are
    values, never options.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message):  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def finite_float(name):
    """An argparse ``type``: a finite number, or an error naming the option ``name``."""

    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number; got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite; got {text!r}")
        return v

    return parse


def check_writable(option: str, path: str) -> None:
    """Refuse, before any work, a path that cannot be written."""
    if not path:
        raise ValueError(f"{option} needs a file name; got an empty one")
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise ValueError(f"{option} {path!r} is a folder; give a file name")
    if not os.path.isdir(folder):
        raise ValueError(f"{option} {path!r}: the folder {folder!r} does not exist")
    if not os.access(folder, os.W_OK):
        raise ValueError(f"{option} {path!r}: the folder {folder!r} is not writable")


def check_outputs(named: dict, *, force: bool, inputs: dict | None = None) -> None:
    """Refuse two outputs (or an output and an input) that are one file, and a
    file that exists unless ``force``; ``named`` maps option to path (or None)."""
    seen = dict(inputs or {})
    for option, path in named.items():
        if path is None:
            continue
        key = os.path.realpath(path)
        for other, other_path in seen.items():
            if os.path.realpath(other_path) == key:
                raise ValueError(
                    f"{option} and {other} name the same file {path!r}: one would replace "
                    "the other; give them different names"
                )
        seen[option] = path
    for option, path in named.items():
        if path is not None and os.path.exists(path) and not force:
            raise ValueError(
                f"{option} {path!r} exists already: pass --force to overwrite it, or give "
                "another name"
            )


_NUMPY_SCALAR = re.compile(r"np\.(?:float|int|uint|bool_?)\d*\(([^()]*)\)")


def plain_numbers(text: str) -> str:
    """``np.float64(0.0)`` as ``0.0``: every number in a message as a plain number."""
    return _NUMPY_SCALAR.sub(lambda m: m.group(1), text)


def one_line(exc: BaseException) -> str:
    """An exception as one line: its message's first line, or its type."""
    if isinstance(exc, MemoryError):
        return (
            "not enough memory for this run; shorten --t-max or lower --n "
            "(each sample holds 5 to 7 numbers of 8 bytes)"
        )
    text = plain_numbers(str(exc).strip())
    first = text.splitlines()[0] if text else ""
    if isinstance(exc, ValueError | OSError) and first:
        return first
    return f"{type(exc).__name__}: {first}" if first else type(exc).__name__
