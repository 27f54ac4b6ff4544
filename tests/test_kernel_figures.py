"""Figures reach the notebook outputs whatever MPLBACKEND the environment exports.

ipykernel selects its inline backend only when ``MPLBACKEND`` is unset. The Makefile
and CI export ``MPLBACKEND=Agg``, and with it every figure cell of the book ran and
displayed nothing: the built book had no figures and every check passed. Importing
:mod:`pendulum.plots` in a kernel switches a non-interactive backend to inline
(``pendulum.plots.style.show_figures_in_kernels``).

These tests execute tiny notebooks in a real kernel with nbclient, as myst-nb does
when it builds the book, and look for ``image/png`` outputs. The first test is the
control: without the package import, ``MPLBACKEND=Agg`` does drop the figure here, so
the others can fail.
"""

import os
import sys

import nbformat
import pytest
from nbclient import NotebookClient

PNG = "image/png"

FIGURE = "import matplotlib.pyplot as plt\nfig, ax = plt.subplots()\nax.plot([0, 1], [1, 0]);"


def _run(cells, *, mplbackend):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(c) for c in cells]
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    if mplbackend is not None:
        env["MPLBACKEND"] = mplbackend
    client = NotebookClient(
        nb,
        timeout=120,
        kernel_name="python3",
        allow_errors=False,
        resources={"metadata": {"path": os.getcwd()}},
    )
    # The kernel inherits this process's environment (nbclient passes **kw to the
    # kernel manager's start_kernel).
    client.execute(env=env)
    return nb


def _images(cell):
    return [o for o in cell.get("outputs", []) if PNG in o.get("data", {})]


def test_control_agg_drops_figures_without_the_package():
    nb = _run(
        ["import sys; assert 'pendulum' not in sys.modules; print(sys.executable)", FIGURE],
        mplbackend="Agg",
    )
    # The python3 kernel is this environment's (it imports the package under test).
    out = "".join(o.get("text", "") for o in nb.cells[0].outputs)
    assert os.path.realpath(out.strip()) == os.path.realpath(sys.executable), out
    assert _images(nb.cells[1]) == [], "MPLBACKEND=Agg no longer drops figures: test is moot"


@pytest.mark.parametrize("backend", ["Agg", "pdf", None])
def test_figure_shows_after_importing_pendulum_plots(backend):
    nb = _run(["from pendulum import plots", FIGURE], mplbackend=backend)
    assert len(_images(nb.cells[1])) == 1, f"no image/png output with MPLBACKEND={backend}"


def test_pyplot_imported_before_the_package():
    """A page that imports pyplot first (backend already resolved to Agg) still shows."""
    cells = [
        "import matplotlib.pyplot as plt\nplt.figure(); plt.close('all')",
        "import pendulum\nfrom pendulum import plots",
        FIGURE,
    ]
    nb = _run(cells, mplbackend="Agg")
    assert len(_images(nb.cells[2])) == 1


def test_a_pendulum_plots_figure_function():
    cells = [
        "import pendulum\nfrom pendulum import plots",
        "r = pendulum.simulate(0.01, 0.1, 0.2, t_max=200.0)\nplots.time_series(r);",
    ]
    nb = _run(cells, mplbackend="Agg")
    assert len(_images(nb.cells[1])) == 1
