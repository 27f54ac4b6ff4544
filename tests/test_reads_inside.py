"""No test reads outside the repository: the audit hook of ``conftest`` sees every open().

The autouse fixture ``_no_read_outside_the_repository`` fails any test that opens a file
beside the clone (such as ``../shared``); only ``conftest.paper_source`` may read the
paper there. These tests check that the hook sees such a read, and that the test sources
name no path outside the repository.
"""

from __future__ import annotations

import re
from pathlib import Path

import conftest
import pytest


def test_an_open_beside_the_clone_is_caught():
    beside = conftest.ROOT.parent / "no-such-file-beside-the-clone.txt"
    with pytest.raises(FileNotFoundError):
        open(beside)  # noqa: SIM115 - the attempt is what the hook must see
    caught = list(conftest._READS_OUTSIDE)
    conftest._READS_OUTSIDE.clear()  # handled here; the autouse check would fail otherwise
    assert str(beside) in caught


def test_reads_inside_the_repository_and_tmp_are_fine(tmp_path):
    (tmp_path / "a.txt").write_text("x")
    assert (tmp_path / "a.txt").read_text() == "x"
    assert (conftest.ROOT / "pyproject.toml").read_text().startswith("[build-system]")
    assert not conftest._READS_OUTSIDE


def test_no_test_source_names_a_path_beside_the_clone():
    bad = re.compile(r"""ROOT\.parent\s*/|parents\[[2-9]\]\s*/\s*["']shared|["']\.\./shared""")
    offenders = []
    for path in Path(__file__).parent.rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        for n, line in enumerate(text.splitlines(), 1):
            if bad.search(line) and path.name not in {"conftest.py", Path(__file__).name}:
                offenders.append(f"{path.name}:{n}: {line.strip()}")
    assert not offenders, offenders
