"""Imports point downwards only: the layers of ``pyproject.toml``, checked a second way.

``make lint`` runs import-linter on the contracts in ``pyproject.toml``
(``[tool.importlinter]``). This file reads the same table and checks it independently,
with ``ast``: every ``import`` of a pendulum module, lazy ones inside functions
included, points to its own layer or a lower one, never to a higher one nor to an
independent sibling (``a | b``). It also checks that the table covers the tree (a new
module must be given a layer), that no module imports another module's private
names, that no file is over 900 lines, and that CONTRIBUTING.md's map is the table.
"""

import ast
import re
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "pendulum"


def _contract():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    (layers,) = [c for c in config["tool"]["importlinter"]["contracts"] if c["id"] == "layers"]
    return layers["layers"]


#: The layers, top first: each a list of sibling groups' top-level names.
TABLE = [[name.strip().removeprefix("pendulum.") for name in row.split("|")] for row in _contract()]
#: top-level name -> (layer index, 0 = top)
LAYER = {name: i for i, row in enumerate(TABLE) for name in row}


def _unit(path: Path) -> str:
    """The top-level name a file belongs to: ``theory`` for ``pendulum/theory/x.py``."""
    return path.relative_to(PKG).parts[0].removesuffix(".py")


def _module_of(path: Path) -> list[str]:
    parts = list(path.relative_to(PKG).with_suffix("").parts)
    return parts[:-1] if parts[-1] == "__init__" else parts


def _imports(path: Path):
    """``(line, dotted target below pendulum, imported names)`` of every import in a file."""
    parts = _module_of(path)
    package = parts if path.name == "__init__.py" else parts[:-1]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("pendulum."):
                    yield node.lineno, alias.name.split(".")[1:], []
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                mod = (node.module or "").split(".")
                if mod[0] != "pendulum":
                    continue
                target = mod[1:]
            else:
                base = package[: len(package) - (node.level - 1)]
                target = base + (node.module.split(".") if node.module else [])
            names = [a.name for a in node.names]
            if target:
                yield node.lineno, target, names
            else:  # from pendulum import x, y / from . import x
                for name in names:
                    yield node.lineno, [name], []


FILES = sorted(p for p in PKG.rglob("*.py") if p != PKG / "__init__.py")


def test_the_table_covers_the_tree():
    units = {_unit(p) for p in FILES}
    assert not units - set(LAYER), (
        f"give these a layer in pyproject.toml: {sorted(units - set(LAYER))}"
    )
    assert not set(LAYER) - units, f"layers name modules that do not exist: {set(LAYER) - units}"


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(PKG)))
def test_no_upward_or_sideways_import(path):
    own = _unit(path)
    bad = []
    for line, target, _ in _imports(path):
        other = target[0]
        if other == own or other not in LAYER:
            continue
        if LAYER[other] < LAYER[own]:
            bad.append(f"line {line}: imports {other} (a higher layer)")
        elif LAYER[other] == LAYER[own]:
            bad.append(f"line {line}: imports {other} (an independent sibling)")
    assert not bad, f"{path.relative_to(PKG)} is in layer {TABLE[LAYER[own]]}: " + "; ".join(bad)


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(PKG)))
def test_no_private_name_of_another_module(path):
    own = _module_of(path)
    bad = [
        f"line {line}: {'.'.join(target)}.{name}"
        for line, target, names in _imports(path)
        for name in names
        if name.startswith("_") and not name.startswith("__") and target != own
    ]
    assert not bad, f"{path.relative_to(PKG)} imports private names: " + "; ".join(bad)


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(PKG)))
def test_no_file_over_900_lines(path):
    n = len(path.read_text(encoding="utf-8").splitlines())
    assert n <= 900, f"{path.relative_to(PKG)} has {n} lines: split it by job"


def test_contributing_shows_the_table():
    text = (ROOT / "CONTRIBUTING.md").read_text(encoding="utf-8")
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    rows = [r for r in section.splitlines() if re.match(r"\|\s*\d+\s*\|", r)]
    shown = [sorted(re.findall(r"`([\w.]+)/?`", r.split(" | ")[1])) for r in rows]
    assert shown == [sorted(row) for row in TABLE], (
        "CONTRIBUTING.md's layer map differs from pyproject.toml's [tool.importlinter] layers"
    )


def test_the_checks_can_fail(tmp_path):
    # an upward import, a sideways one and a private name, written where ast must see them
    f = tmp_path / "x.py"
    f.write_text(
        "def f():\n    from pendulum.cli import main\n    from pendulum.plots import _private\n"
    )
    seen = [(t, n) for _, t, n in _imports_at(f)]
    assert (["cli"], ["main"]) in seen and (["plots"], ["_private"]) in seen
    assert LAYER["cli"] < LAYER["simulation"] and LAYER["plots"] == LAYER["tables"]


def _imports_at(path):
    global PKG
    keep, PKG = PKG, path.parent
    try:
        return list(_imports(path))
    finally:
        PKG = keep
