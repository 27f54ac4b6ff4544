"""The book's execution cache is keyed on the package (book/_ext/exec_cache.py).

A page's outputs depend on its code and on the package it imports, so the cache key
must change with every file of ``pendulum/`` (code and shipped data) and the lock
files, and with nothing else: a page's prose, the tests, bytecode.
"""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _module():
    spec = importlib.util.spec_from_file_location("exec_cache", ROOT / "book/_ext/exec_cache.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


exec_cache = _module()
key = exec_cache.package_key


@pytest.fixture
def repo(tmp_path):
    """A small tree shaped like the repository."""
    (tmp_path / "pendulum" / "data").mkdir(parents=True)
    (tmp_path / "pendulum" / "__init__.py").write_text("x = 1\n")
    (tmp_path / "pendulum" / "theory.py").write_text("y = 2\n")
    (tmp_path / "pendulum" / "data" / "grid.json").write_text('{"a": 1}\n')
    (tmp_path / "pyproject.toml").write_text("[project]\nname = 'p'\n")
    (tmp_path / "requirements.txt").write_text("numpy==2.0\n")
    (tmp_path / "book").mkdir()
    (tmp_path / "book" / "01.md").write_text("# One\n\nProse.\n")
    (tmp_path / "tests").mkdir()
    (tmp_path / "tests" / "test_x.py").write_text("def test(): pass\n")
    return tmp_path


def test_the_key_is_stable(repo):
    k = key(repo)
    assert k == key(repo)
    assert len(k) == 16 and int(k, 16) >= 0


def test_the_repository_has_a_key():
    assert key(ROOT) != key(ROOT / "book")  # the real package is hashed, not nothing


@pytest.mark.parametrize(
    "edit",
    [
        "pendulum/theory.py",  # the package's code
        "pendulum/data/grid.json",  # its shipped data (pendulum.data.path)
        "pyproject.toml",
        "requirements.txt",
    ],
)
def test_a_change_in_the_package_or_the_pins_changes_the_key(repo, edit):
    before = key(repo)
    with (repo / edit).open("a") as f:
        f.write("\n# edited\n")
    assert key(repo) != before


def test_new_renamed_and_removed_files_change_the_key(repo):
    k0 = key(repo)
    (repo / "pendulum" / "new.py").write_text("")
    k1 = key(repo)
    shutil.move(repo / "pendulum" / "new.py", repo / "pendulum" / "renamed.py")
    k2 = key(repo)
    (repo / "pendulum" / "renamed.py").unlink()
    assert len({k0, k1, k2}) == 3
    assert key(repo) == k0


def test_a_new_lock_file_changes_the_key(repo):
    before = key(repo)
    (repo / "requirements-dev.txt").write_text("pytest==8\n")
    assert key(repo) != before


def test_pages_tests_and_bytecode_leave_the_key_alone(repo):
    before = key(repo)
    (repo / "book" / "01.md").write_text("# One\n\nOther prose.\n")
    (repo / "tests" / "test_x.py").write_text("def test(): assert True\n")
    (repo / "pendulum" / "__pycache__").mkdir()
    (repo / "pendulum" / "__pycache__" / "theory.cpython-311.pyc").write_bytes(b"\0\1")
    (repo / "pendulum" / "stray.pyc").write_bytes(b"\2")
    assert key(repo) == before


def test_the_same_content_elsewhere_gives_the_same_key(repo, tmp_path_factory):
    """The key depends on the files, not on where the clone is (a scratch copy reuses it)."""
    other = tmp_path_factory.mktemp("clone") / "repo"
    shutil.copytree(repo, other)
    assert key(other) == key(repo)
