"""Shared fixtures for the test suite."""

import os
import sys
import tempfile
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

import pendulum  # noqa: E402

HAS_HEYOKA = "heyoka" in pendulum.available_backends()
DEFAULT_BACKEND = pendulum.available_backends()[0]

requires_heyoka = pytest.mark.skipif(
    not HAS_HEYOKA, reason="heyoka is not importable here (Linux wheels only): scipy fallback run"
)


def pytest_report_header(config):
    hidden = os.environ.get("PENDULUM_HIDE_HEYOKA")
    return f"pendulum backends: {pendulum.available_backends()}" + (
        " (heyoka hidden)" if hidden else ""
    )


# ------------------------------------------------ nothing outside the repository
#: The repository this test run belongs to.
ROOT = Path(__file__).resolve().parent.parent

#: The paper's LaTeX source. CI lays ``shared/`` beside the clone; a newcomer's clone has
#: nothing beside it, and the tests that recount the paper then skip (outside CI) or fail
#: (under ``CI=true``). ``PENDULUM_PAPER`` names another copy.
PAPER = Path(
    os.environ.get("PENDULUM_PAPER") or ROOT.parent / "shared" / "seed" / "000_90c7821bae5492c5.txt"
).resolve()

_READS_OUTSIDE: list[str] = []

#: The Python environment running the tests (a venv may sit beside the clone): its own
#: files (modules, bytecode, data of installed packages) are not data beside the clone.
_ENVIRONMENT = tuple({Path(p).resolve() for p in (sys.prefix, sys.base_prefix, sys.exec_prefix)})
_PAPER_READ_ALLOWED = [False]

#: Scratch files are not beside the clone even when the clone itself sits in the temporary
#: directory: pytest's ``tmp_path`` tree and the files ``tempfile`` creates (``tmp*``,
#: such as a kernel's connection file).
_TEMP = Path(tempfile.gettempdir()).resolve()


def _scratch(path: Path) -> bool:
    if not path.is_relative_to(_TEMP) or path == _TEMP:
        return False
    first = path.relative_to(_TEMP).parts[0]
    return first.startswith(("pytest-of-", "tmp"))


def _audit(event, args):
    # Opening a file in the repository's neighbourhood (a sibling of the clone, such as
    # ../shared) is an outside read: only paper_source() may do it, for the paper itself.
    if event != "open" or not args or not isinstance(args[0], str | Path):
        return
    try:
        path = Path(os.fspath(args[0]))
        if not path.is_absolute():
            path = Path.cwd() / path
        path = Path(os.path.normpath(path))
    except (TypeError, ValueError, OSError):
        return
    if path.is_relative_to(ROOT.parent) and not path.is_relative_to(ROOT):
        if any(path.is_relative_to(env) for env in _ENVIRONMENT) or _scratch(path):
            return
        if _PAPER_READ_ALLOWED[0] and path == PAPER:
            return
        _READS_OUTSIDE.append(str(path))


sys.addaudithook(_audit)


@pytest.fixture(autouse=True)
def _no_read_outside_the_repository():
    """Every test: fail if it opened a file beside the clone (outside the repository)."""
    start = len(_READS_OUTSIDE)
    yield
    outside = _READS_OUTSIDE[start:]
    del _READS_OUTSIDE[start:]
    assert not outside, f"this test opened files outside the repository: {sorted(set(outside))}"


def in_ci() -> bool:
    """True under CI (``CI=true``, as ``.ci/run`` is started)."""
    return os.environ.get("CI", "").strip().lower() in {"true", "1", "yes"}


def paper_source() -> str:
    """The paper's LaTeX source; skips the test without it, or fails it under CI."""
    if not PAPER.is_file():
        what = (
            f"the paper's LaTeX source is not at {PAPER} (CI lays shared/ beside the clone; "
            "set PENDULUM_PAPER to a copy to run the paper-number tests)"
        )
        if in_ci():
            pytest.fail(f"CI=true but {what}")
        pytest.skip(what)
    _PAPER_READ_ALLOWED[0] = True
    try:
        return PAPER.read_text(encoding="utf-8")
    finally:
        _PAPER_READ_ALLOWED[0] = False
