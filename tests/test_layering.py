"""Imports point downwards only: the layers of CONTRIBUTING.md, checked with ``ast``.

Every ``import`` of a pendulum module is checked, lazy ones inside functions
included. A module may import its own layer or a lower one, never a higher one.
"""

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "pendulum"

#: Layer of each top-level module or subpackage (see CONTRIBUTING.md).
LAYERS = {
    **dict.fromkeys(("records", "params", "models", "lagrangian", "labels", "paper"), 0),
    **dict.fromkeys(("progress", "errata", "data", "naff", "precomputed", "_checks"), 0),
    **dict.fromkeys(("simulation", "spectral", "batch"), 1),
    **dict.fromkeys(("theory", "multiscale", "slowflow", "surfaces"), 2),
    **dict.fromkeys(("studies", "exercises"), 3),
    **dict.fromkeys(("plots", "tables", "typeset"), 4),
    "lab": 5,
    "interactive": 6,
    **dict.fromkeys(("cli", "__main__"), 7),
}


def _unit(path: Path) -> str:
    """The top-level name a file belongs to: ``theory`` for ``pendulum/theory/x.py``."""
    return path.relative_to(PKG).parts[0].removesuffix(".py")


def _imports(path: Path):
    """``(line, top-level pendulum name)`` of every import in the file, lazy ones too."""
    parts = path.relative_to(PKG).with_suffix("").parts
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "pendulum" and "." in alias.name:
                    yield node.lineno, alias.name.split(".")[1]
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                mod = (node.module or "").split(".")
                if mod[0] != "pendulum":
                    continue
                rest = mod[1:]
            else:  # relative: resolve against the importing file's package
                base = list(parts[:-1]) if path.name != "__init__.py" else list(parts[:-1])
                base = base[: len(base) - (node.level - 1)]
                rest = base + (node.module.split(".") if node.module else [])
            if rest:
                yield node.lineno, rest[0]
            else:  # from pendulum import x, y / from . import x
                for alias in node.names:
                    yield node.lineno, alias.name


FILES = sorted(p for p in PKG.rglob("*.py") if p.name != "__init__.py" or p.parent != PKG)


def test_every_module_has_a_layer():
    missing = sorted({_unit(p) for p in FILES} - set(LAYERS))
    assert not missing, f"add these to LAYERS and to CONTRIBUTING.md: {missing}"


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(PKG)))
def test_no_upward_import(path):
    own = LAYERS[_unit(path)]
    upward = [
        f"line {line}: imports {name} (layer {LAYERS[name]})"
        for line, name in _imports(path)
        if name in LAYERS and LAYERS[name] > own
    ]
    assert not upward, f"{path.name} is in layer {own}: " + "; ".join(upward)


def test_lazy_imports_are_seen():
    # explorer.validity_errors imports the sweeps inside the function body
    lazy = [name for line, name in _imports(PKG / "interactive" / "explorer.py") if line > 40]
    assert "studies" in lazy
    # and a relative import two levels up resolves to the top-level module
    assert "labels" in {name for _, name in _imports(PKG / "theory" / "__init__.py")}
