"""Chapter 3's static normal-mode slider in the built book, in headless Chromium.

The built book is served on 127.0.0.1; every other request is aborted and
recorded. Moving the range input (keyboard and ``fill``) must change the image
and the numbers shown, and three of the page's frames must match fresh rod runs
at their grid points. Screenshots of the section at 1280 px and 390 px go to
``<build>/../screenshots/static-frames-<width>.png`` for a person to look at.
"""

from __future__ import annotations

import concurrent.futures
import functools
import http.server
import json
import math
import os
import re
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from headless import CHROMIUM, CHROMIUM_FLAGS

pytestmark = pytest.mark.html

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PENDULUM_BOOK_HTML", ROOT / "_build" / "html")).resolve()
PAGE = "book/03_reduction.html"
SHOTS = BUILD.parent / "screenshots"

if not (BUILD / "index.html").is_file():
    pytest.skip(f"no built book at {BUILD}: run `make book` first", allow_module_level=True)


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - signature of the base class
        pass


@pytest.fixture(scope="module")
def server():
    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(_Quiet, directory=str(BUILD))
    )
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


def _in_own_thread(fn):
    """Run ``fn(browser)`` with a Chromium of its own, in a thread of its own.

    Playwright's sync API refuses to start inside a running asyncio loop, which
    another browser test of the same session (test_built_book's) keeps open in
    the main thread; a new thread has none.
    """
    if not (Path(CHROMIUM).is_file() and os.access(CHROMIUM, os.X_OK)):
        pytest.skip(f"no Chromium at {CHROMIUM}: install Debian's; never `playwright install`")
    sync_api = pytest.importorskip("playwright.sync_api", reason="pip install playwright")

    def run():
        with sync_api.sync_playwright() as pw:
            chromium = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
            try:
                return fn(chromium)
            finally:
                chromium.close()

    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(run).result(timeout=120)


def _open(browser, server, width=1280):
    """The chapter in a new page; returns (page, context, outside requests, errors)."""
    context = browser.new_context(viewport={"width": width, "height": 900})
    outside, errors = [], []
    local = urlsplit(server).netloc

    def route(r):
        u = urlsplit(r.request.url)
        if u.scheme in ("data", "blob") or u.netloc == local:
            r.continue_()
        else:
            outside.append(r.request.url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.goto(server + PAGE, wait_until="load")
    return page, context, outside, errors


def _state(page):
    return page.evaluate(
        """() => {
          const box = document.querySelector("[data-frame-slider]");
          const img = box.querySelector("img");
          return {src: img.src, alt: img.alt, width: img.naturalWidth,
                  value: box.querySelector("output").textContent,
                  readout: box.querySelector(".frame-slider-readout").textContent,
                  ready: box.dataset.frameSliderReady || ""};
        }"""
    )


def test_page_is_light():
    """The page with the images it loads from files (the frames are in the HTML)."""
    markup = (BUILD / PAGE).read_text(encoding="utf-8")
    files = set(re.findall(r'<img[^>]*\ssrc="(?!data:)([^"]+)"', markup))
    size = (BUILD / PAGE).stat().st_size
    size += sum(((BUILD / PAGE).parent / f).resolve().stat().st_size for f in files)
    assert size < 3e6, f"{PAGE} weighs {size / 1e6:.2f} MB with its {len(files)} image files"


def test_moving_the_control_swaps_frame_and_numbers(server):
    _in_own_thread(functools.partial(_move_the_control, server=server))


def _move_the_control(browser, server):
    page, context, outside, errors = _open(browser, server)
    try:
        box = page.locator("[data-frame-slider]")
        assert box.count() == 1
        slider = box.locator("input[type=range]")
        first = _state(page)
        assert first["ready"] == "1" and first["width"] > 0 and first["value"] == "0.050"
        seen = [first]
        slider.focus()
        page.keyboard.press("ArrowRight")
        seen.append(_state(page))
        slider.fill("9")
        seen.append(_state(page))
        slider.fill("0")
        seen.append(_state(page))
        assert [s["value"] for s in seen] == ["0.050", "0.070", "0.200", "0.010"]
        assert len({s["src"] for s in seen}) == 4, "the image did not change"
        assert len({s["readout"] for s in seen}) == 4, "the numbers did not change"
        assert all(s["width"] > 0 for s in seen)
        assert "0.200" in seen[2]["alt"]
        box.scroll_into_view_if_needed()
        SHOTS.mkdir(parents=True, exist_ok=True)
        slider.fill("3")
        box.screenshot(path=str(SHOTS / "static-frames-1280.png"))
        page.set_viewport_size({"width": 390, "height": 900})
        wide = page.evaluate("document.documentElement.scrollWidth")
        assert wide <= 390, f"the page is {wide} px wide on a 390 px phone"
        box.screenshot(path=str(SHOTS / "static-frames-390.png"))
        assert not outside, f"requests outside 127.0.0.1: {outside}"
        assert not errors, errors
    finally:
        context.close()


def test_the_script_is_inert_elsewhere(server):
    _in_own_thread(functools.partial(_inert_elsewhere, server=server))


def _inert_elsewhere(browser, server):
    context = browser.new_context()
    errors = []
    page = context.new_page()
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(server + "book/01_phenomenon.html", wait_until="load")
        page.add_script_tag(url=server + "_static/frame-slider.js")
        assert page.locator("[data-frame-slider]").count() == 0
        assert not errors, errors
    finally:
        context.close()


@pytest.mark.simulates
def test_three_frames_match_fresh_runs():
    """The page's numbers at three grid points, against a new rod run at each."""
    import pendulum
    from pendulum.simulation import DEFAULT_GAMMA
    from pendulum.spectral import peaks

    markup = (BUILD / PAGE).read_text(encoding="utf-8")
    found = re.search(
        r'<script type="application/json" class="frame-slider-data">(.*?)</script>', markup, re.S
    )
    assert found, "no frame data on the page"
    frames = json.loads(found.group(1))
    assert 3 <= len(frames) <= 12
    for f in (frames[0], frames[len(frames) // 2], frames[-1]):
        k = f["values"]["kappa"]
        assert f["value"] == f"{k:.3f}"
        tr = pendulum.simulate(k, 0.01, 0.0, 300.0, model="rod", gamma=DEFAULT_GAMMA, tol=1e-12)
        fresh = float(peaks(tr.x, tr.dt, n=1).frequency[0])
        assert f["values"]["omega_x_measured"] == pytest.approx(fresh, rel=1e-10)
        assert f["values"]["omega_x"] == pytest.approx(math.sqrt(1 - k), rel=1e-12)
        assert f["values"]["omega_X"] == pytest.approx(1 / math.sqrt(k), rel=1e-12)
        assert f"{fresh:.5f}" in f["readout"]
