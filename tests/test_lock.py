"""The lock files are complete and consistent with pyproject.toml, and install from wheels.

``requirements.txt`` (reader) and ``requirements-dev.txt`` (dev) are written by
``make lock`` from the ranges in ``pyproject.toml``. Here: every requirement of the
project and of its extras is pinned, each pin satisfies its range, the two locks agree,
and pip resolves the dev lock from binary wheels only (``--dry-run``: nothing is
installed), even when a newer, source-only release of a dependency is on offer.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from conftest import in_ci
from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
READER, DEV = ROOT / "requirements.txt", ROOT / "requirements-dev.txt"
SELF = canonicalize_name(PYPROJECT["project"]["name"])


def _pins(path: Path) -> dict[str, Version]:
    """``name -> pinned version`` for this interpreter and platform (markers evaluated)."""
    pins: dict[str, Version] = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or line.startswith("-"):
            continue
        req = Requirement(line)
        if req.marker is not None and not req.marker.evaluate():
            continue
        (spec,) = req.specifier
        assert spec.operator == "==", f"{path.name}: {line} is not an exact pin"
        name = canonicalize_name(req.name)
        assert name not in pins, f"{path.name}: {req.name} pinned twice for this platform"
        pins[name] = Version(spec.version)
    return pins


def _ranges(extras: tuple[str, ...]) -> list[Requirement]:
    reqs = [Requirement(r) for r in PYPROJECT["project"]["dependencies"]]
    for extra in extras:
        reqs += [Requirement(r) for r in PYPROJECT["project"]["optional-dependencies"][extra]]
    env = default_environment()
    return [r for r in reqs if r.marker is None or r.marker.evaluate(env)]


READER_EXTRAS = ("fast", "book")
DEV_EXTRAS = tuple(PYPROJECT["project"]["optional-dependencies"])


@pytest.mark.parametrize(
    ("lock", "extras"), [(READER, READER_EXTRAS), (DEV, DEV_EXTRAS)], ids=["reader", "dev"]
)
def test_every_range_is_pinned_and_every_pin_satisfies_its_range(lock, extras):
    pins = _pins(lock)
    for req in _ranges(extras):
        name = canonicalize_name(req.name)
        assert name in pins, f"{req} from pyproject.toml is not pinned in {lock.name}"
        assert req.specifier.contains(pins[name], prereleases=True), (
            f"{lock.name} pins {req.name}=={pins[name]}, outside pyproject.toml's {req}"
        )
    assert SELF not in pins, "the lock pins the package itself (it is installed --no-deps)"


def test_the_locks_agree_and_the_reader_lock_has_no_test_tools():
    reader, dev = _pins(READER), _pins(DEV)
    assert {n: v for n, v in dev.items() if n in reader} == reader
    # nafflib, published as source only, is the dev-only oracle of pendulum/naff.py:
    # the reader lock (Binder, the notebooks' install cell) is wheels only, no exception
    assert "nafflib" not in reader and "nafflib" in dev
    for tool in ("pytest", "hypothesis", "playwright", "ruff"):
        assert tool not in reader, f"{tool} is a dev tool: students should not pay for it"
        assert tool in dev


def test_the_locks_were_written_by_make_lock():
    for lock in (READER, DEV):
        head = lock.read_text().splitlines()[:2]
        assert head[1].strip() == "#    make lock", f"{lock.name} was not written by make lock"
    makefile = (ROOT / "Makefile").read_text()
    assert "--only-binary=:all:" in makefile and "-r requirements-dev.txt" in makefile
    binder = (ROOT / "binder" / "requirements.txt").read_text()
    assert "-r ../requirements.txt" in binder and "--only-binary=:all:" in binder


def _registry_reachable() -> bool:
    import urllib.request

    try:
        urllib.request.urlopen("https://pypi.org/simple/pip/", timeout=10).close()
    except OSError:
        return False
    return True


@pytest.mark.registry
def test_the_dev_lock_resolves_from_wheels_only_despite_a_newer_sdist(tmp_path):
    """``pip install --dry-run --only-binary=:all:`` of the lock, with a newer release of a
    locked dependency offered as source only: pip picks the pins, all of them wheels."""
    if not _registry_reachable():
        if in_ci():
            pytest.fail("CI=true but the package index is not reachable")
        pytest.skip("the package index is not reachable from here")
    offered = tmp_path / "offered"
    offered.mkdir()
    # a newer, source-only release of a dependency (as heyoka 7.15.0 was for Python 3.11)
    (offered / "sympy-99.0.tar.gz").write_bytes(b"not a real archive")
    report = tmp_path / "report.json"
    run = subprocess.run(
        [
            sys.executable, "-m", "pip", "install", "--dry-run", "--ignore-installed",
            "--only-binary=:all:", "--no-binary=nafflib", "--find-links", str(offered),
            "--report", str(report), "--quiet", "-r", str(DEV),
        ],
        capture_output=True, text=True, timeout=900, env={**os.environ, "PIP_NO_INPUT": "1"},
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-3000:]
    chosen = {
        canonicalize_name(item["metadata"]["name"]): Version(item["metadata"]["version"])
        for item in json.loads(report.read_text())["install"]
    }
    assert chosen == _pins(DEV), "pip's choice differs from the lock"
    assert chosen[canonicalize_name("sympy")] < Version("99")
    sdists = [
        item["download_info"]["url"]
        for item in json.loads(report.read_text())["install"]
        if not re.search(r"\.whl(#|$)", item["download_info"]["url"])
    ]
    assert all("nafflib" in url for url in sdists), sdists
