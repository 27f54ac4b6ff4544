"""The errata list is well formed and every entry points at a test that exists."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from conftest import paper_source

from pendulum import errata

ROOT = Path(__file__).resolve().parent.parent


def _test_names(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    return {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}


@pytest.mark.parametrize("entry", errata.all_entries(), ids=lambda e: f"{e.kind}:{e.label}")
def test_entry_points_at_an_existing_test(entry):
    file, _, name = entry.test.partition("::")
    assert name.startswith("test_")
    assert name in _test_names(ROOT / file), entry.test


@pytest.mark.parametrize("entry", errata.all_entries(), ids=lambda e: f"{e.kind}:{e.label}")
def test_entry_fields(entry):
    assert entry.label.startswith("eq:")
    assert entry.printed and entry.derived and entry.printed != entry.derived
    assert entry.kind in {"error", "omission", "approximation"}
    assert set(entry.as_dict()) == {"label", "printed", "derived", "test", "kind", "note"}


def test_labels_exist_in_the_paper():
    text = paper_source()  # skips without the paper outside CI, fails under CI=true
    for e in errata.all_entries():
        assert f"\\label{{{e.label}}}" in text, e.label


def test_errata_and_approximations_are_separate():
    assert {e.kind for e in errata.ERRATA} <= {"error", "omission"}
    assert {e.kind for e in errata.APPROXIMATIONS} == {"approximation"}


def test_markdown_table():
    md = errata.as_markdown()
    lines = md.splitlines()
    assert lines[0].startswith("| equation |")
    assert len(lines) == 2 + len(errata.ERRATA)
    assert "eq:to solve x3" in md
