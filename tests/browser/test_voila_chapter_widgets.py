"""The chapters' live widgets as Voilà web apps, driven in headless Chromium (issue 14).

Chapters 1, 3 and 6 show a live cell (tagged ``skip-execution``, so the static page shows
only its code) that a reader runs in Jupyter: the Explorer, ``normal_mode_widget`` and
``validity_widget``. This test takes exactly those cells from the chapters' sources, serves
each as a notebook with Voilà, drags the widget's slider with the mouse and checks that the
figure and the numbers change, with no error message. Screenshots go to
``_build/browser/``.
"""

from __future__ import annotations

import pytest

from .conftest import REPO, SHOTS, drag, voila_server

pytestmark = pytest.mark.browser

#: Kernel start, compiling the integrator and the first NAFF call; the validity map.
FIRST_RENDER_MS = 240_000
UPDATE_MS = 120_000

#: chapter source -> the slider the test drags (its ``pendulum-<name>`` class)
CHAPTERS = {
    "01_phenomenon": "kappa",
    "03_reduction": "kappa",
    "06_parameter_studies": "alpha",
}


def _live_cell(chapter: str) -> str:
    """The chapter's one live widget cell, as the reader runs it."""
    import jupytext

    nb = jupytext.read(REPO / "book" / f"{chapter}.md")
    cells = [
        c.source
        for c in nb.cells
        if c.cell_type == "code"
        and "skip-execution" in c.metadata.get("tags", [])
        and "from pendulum.interactive import" in c.source
    ]
    assert len(cells) == 1, f"{chapter}: {len(cells)} live widget cells, expected 1"
    return cells[0]


@pytest.fixture(scope="module")
def chapter_server(playwright_chromium, tmp_path_factory):
    """Voilà serving one notebook per chapter (its live cell) from a temporary folder."""
    import nbformat

    root = tmp_path_factory.mktemp("chapter_widgets")
    for chapter in CHAPTERS:
        nb = nbformat.v4.new_notebook()
        nb.cells = [nbformat.v4.new_code_cell(_live_cell(chapter))]
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
        nbformat.write(nb, root / f"{chapter}.ipynb")
    with voila_server([], root, "voila_chapters.log") as url:  # serves the folder
        yield url


def _text(page) -> str:
    return page.locator("body").inner_text()


@pytest.mark.parametrize("chapter", list(CHAPTERS))
def test_live_widget_of_the_chapter_responds(page, chapter_server, chapter):
    control = CHAPTERS[chapter]
    page.goto(
        f"{chapter_server}voila/render/{chapter}.ipynb",
        wait_until="domcontentloaded",
        timeout=FIRST_RENDER_MS,
    )
    slider = page.locator(f".pendulum-{control}").first
    slider.wait_for(timeout=FIRST_RENDER_MS)
    image = page.locator(".widget-image").first
    page.wait_for_function(
        "() => { const i = document.querySelector('.widget-image');"
        " return i && i.getAttribute('src') && i.naturalWidth > 0; }",
        timeout=FIRST_RENDER_MS,
    )
    assert "from pendulum.interactive import" not in page.content()  # a web app: no code
    before_src, before_text = image.get_attribute("src"), _text(page)
    readout = slider.locator(".widget-readout").inner_text()

    drag(page, slider, 0.2)

    page.wait_for_function(
        "([old]) => { const i = document.querySelector('.widget-image');"
        " return i && i.getAttribute('src') !== old; }",
        arg=[before_src],
        timeout=UPDATE_MS,
    )
    assert slider.locator(".widget-readout").inner_text() != readout, "the slider did not move"
    page.wait_for_function(
        "([old]) => document.body.innerText !== old", arg=[before_text], timeout=UPDATE_MS
    )
    assert page.locator(".pendulum-error").count() == 0
    assert "Traceback" not in page.content()
    page.screenshot(path=str(SHOTS / f"voila_{chapter}.png"), full_page=True)
