"""The chapter 7 and 8 notebooks read their data wherever a copy of them is opened.

Binder opens a student copy in ``book/exercises/student/``, Colab and a download have
nothing beside the notebook at all. Each notebook that reads data (the exercise
notebooks 7 and 8, instructor and student copies, and chapter 8's page) is copied
alone into an empty temporary folder and run there up to its last cell that reads data:
those cells must run without an error (the data come from ``pendulum.data``).
"""

from __future__ import annotations

import os
import re
import shutil
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
READS = re.compile(r"data\.path\(|load_csv\(|read_text\(|open\(|np\.loadtxt\(")
NOTEBOOKS = [
    "book/exercises/07_your_apparatus.ipynb",
    "book/exercises/08_your_record.ipynb",
    "book/exercises/student/07_your_apparatus.ipynb",
    "book/exercises/student/08_your_record.ipynb",
    "book/08_your_pendulum.md",
]


def _read(path: Path):
    if path.suffix == ".md":
        import jupytext

        return jupytext.read(path)
    return nbformat.read(path, as_version=4)


@pytest.mark.slow
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_cells_that_read_data_run_from_a_copy_in_an_empty_folder(name, tmp_path):
    from nbconvert.preprocessors import ExecutePreprocessor

    source = ROOT / name
    nb = _read(source)
    code = [i for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    reading = [i for i in code if READS.search(nb.cells[i].source)]
    assert reading, f"{name}: no cell reads data (the list above is stale)"
    nb.cells = nb.cells[: reading[-1] + 1]
    folder = tmp_path / "alone"
    folder.mkdir()
    copy = folder / (source.stem + ".ipynb")
    nbformat.write(nb, copy)
    shutil.copystat(source, copy)
    os.environ["PATH"] = os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"]
    ep = ExecutePreprocessor(timeout=300, kernel_name="python3", allow_errors=True)
    ep.preprocess(nb, {"metadata": {"path": str(folder)}})
    errors = {
        i: f"{o.ename}: {o.evalue}"
        for i in code
        if i <= reading[-1]
        for o in nb.cells[i].get("outputs", [])
        if o.output_type == "error"
    }
    assert not [e for e in errors.values() if "FileNotFoundError" in e], errors
    assert not {i: e for i, e in errors.items() if i in reading}, errors
    assert sorted(p.name for p in folder.iterdir()) == [copy.name]  # wrote nothing beside it
