"""End to end: the explorer as a Voilà web app, driven in headless Chromium.

Moves the κ slider with the mouse, as a person would, and checks that the
readout's T and the figure (the <img> of the ipywidgets Image) change, and
that raising κ shortens T. Screenshots go to ``_build/browser/`` for a
person to look at.
"""

from __future__ import annotations

import re

import pytest

from .conftest import SHOTS, drag

pytestmark = pytest.mark.browser

#: Kernel start, compiling the integrator and the first NAFF call take a while.
FIRST_RENDER_MS = 240_000
UPDATE_MS = 120_000


def _number(text: str) -> float:
    m = re.search(r"[−-]?\d+(?:\.\d+)?(?:e[−-]?\d+)?", text)
    assert m, f"no number in {text!r}"
    return float(m.group(0).replace("−", "-"))


def _wait_explorer(page, url):
    page.goto(url, wait_until="domcontentloaded", timeout=FIRST_RENDER_MS)
    page.wait_for_selector(".pendulum-T-numerics", timeout=FIRST_RENDER_MS)
    page.wait_for_selector("img.pendulum-figure", timeout=UPDATE_MS)


def _state(page):
    return {
        "T": page.locator(".pendulum-T-numerics").inner_text(),
        "src": page.locator("img.pendulum-figure").get_attribute("src"),
        "kappa": page.locator(".pendulum-kappa .widget-readout").inner_text(),
    }


def _changed(page, before, key_selector=".pendulum-T-numerics"):
    page.wait_for_function(
        "([sel, old]) => { const e = document.querySelector(sel);"
        " return e && e.innerText !== old; }",
        arg=[key_selector, before],
        timeout=UPDATE_MS,
    )


def test_moving_the_kappa_slider_updates_T_and_the_figure(page, voila_url):
    _wait_explorer(page, voila_url)
    # a web app: no code is shown
    assert page.locator(".jp-InputArea-editor").count() == 0
    assert "from pendulum.interactive import" not in page.content()
    page.screenshot(path=str(SHOTS / "voila_explorer_initial.png"), full_page=True)
    before = _state(page)
    assert before["src"], "the figure has no image source"

    # drag the κ handle to the right with the mouse
    drag(page, page.locator(".pendulum-kappa"), 0.25)

    _changed(page, before["T"])
    page.wait_for_function(
        "([old]) => { const i = document.querySelector('img.pendulum-figure');"
        " return i && i.getAttribute('src') !== old; }",
        arg=[before["src"]],
        timeout=UPDATE_MS,
    )
    after = _state(page)
    assert _number(after["kappa"]) > _number(before["kappa"])
    assert _number(after["T"]) < _number(before["T"]), (before, after)  # raising κ shortens T
    assert after["src"] != before["src"]
    assert page.locator(".pendulum-error").count() == 0
    page.screenshot(path=str(SHOTS / "voila_explorer_page.png"), full_page=True)
    page.locator(".pendulum-explorer").screenshot(path=str(SHOTS / "voila_explorer.png"))


def test_an_invalid_setting_shows_a_message_and_the_app_recovers(page, voila_url):
    _wait_explorer(page, voila_url)
    page.get_by_role("button", name="exact").click()
    page.wait_for_function(
        "() => document.querySelector('.pendulum-table') &&"
        " document.querySelector('.pendulum-table').innerText.includes('numerics (exact)')",
        timeout=UPDATE_MS,
    )
    # type an amplitude the exact model refuses into the α slider's readout
    readout = page.locator(".pendulum-alpha .widget-readout")
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type("0.5")
    page.keyboard.press("Enter")
    page.wait_for_selector(".pendulum-error", timeout=UPDATE_MS)
    text = page.locator(".pendulum-error").inner_text()
    assert "cannot be shown" in text and "x0**2 + y0**2 < 1" in text
    assert "Traceback" not in page.content()
    page.locator(".pendulum-explorer").screenshot(path=str(SHOTS / "voila_invalid.png"))

    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type("0.03")
    page.keyboard.press("Enter")
    page.wait_for_selector(".pendulum-error", state="detached", timeout=UPDATE_MS)
    assert _number(page.locator(".pendulum-T-numerics").inner_text()) > 0
