"""The static sliders of the built book, in headless Chromium (issue 14, item 4).

Chapter 1's Explorer (κ × α), chapter 3's normal-mode widget (κ) and chapter 6's
validity widget (α). The built book is served on 127.0.0.1; every other request is
aborted and recorded. Moving each range input (keyboard and ``fill``) must change
the image and the numbers shown, and three of each page's frames must match fresh
runs at their grid points. Screenshots of each slider at 1280 px and 390 px go to
``<build>/../screenshots/static-frames-<chapter>-<width>.png`` for a person to look at.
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
PAGES = ("book/01_phenomenon.html", PAGE, "book/06_parameter_studies.html")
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


def _open(browser, server, width=1280, path=PAGE):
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
    page.goto(server + path, wait_until="load")
    return page, context, outside, errors


def _state(page):
    return page.evaluate(
        """() => {
          const box = document.querySelector("[data-frame-slider]");
          const img = box.querySelector("img");
          return {src: img.src, alt: img.alt, width: img.naturalWidth,
                  value: [...box.querySelectorAll("output")].map(o => o.textContent).join(" "),
                  readout: box.querySelector(".frame-slider-readout").textContent,
                  ready: box.dataset.frameSliderReady || ""};
        }"""
    )


def _frames(path):
    markup = (BUILD / path).read_text(encoding="utf-8")
    found = re.findall(
        r'<script type="application/json" class="frame-slider-data">(.*?)</script>', markup, re.S
    )
    assert len(found) == 1, f"{path}: {len(found)} frame sliders, expected 1"
    return json.loads(found[0])


@pytest.mark.parametrize("path", PAGES)
def test_page_is_light(path):
    """The page with the images it loads from files (the frames are in the HTML)."""
    markup = (BUILD / path).read_text(encoding="utf-8")
    files = set(re.findall(r'<img[^>]*\ssrc="(?!data:)([^"]+)"', markup))
    size = (BUILD / path).stat().st_size
    size += sum(((BUILD / path).parent / f).resolve().stat().st_size for f in files)
    assert size < 3e6, f"{path} weighs {size / 1e6:.2f} MB with its {len(files)} image files"
    assert 'src="../_static/frame-slider.js' in markup, "the page does not load the script"
    assert markup.count("data-frame-slider") == 1


#: For each page: the moves made on its sliders (slider index, "key" or a position) and
#: the values the outputs must show at the start and after each move.
MOVES = {
    "book/03_reduction.html": (
        "0.050",
        [((0, "ArrowRight"), "0.070"), ((0, "9"), "0.200"), ((0, "0"), "0.010")],
    ),
    "book/01_phenomenon.html": (
        "0.010 0.03",
        [
            ((0, "ArrowRight"), "0.020 0.03"),
            ((1, "2"), "0.020 0.10"),
            ((0, "0"), "0.000 0.10"),
            ((1, "0"), "0.000 0.01"),
        ],
    ),
    "book/06_parameter_studies.html": (
        "0.03",
        [((0, "ArrowRight"), "0.04"), ((0, "5"), "0.06"), ((0, "0"), "0.01")],
    ),
}


@pytest.mark.parametrize("path", PAGES)
def test_moving_the_control_swaps_frame_and_numbers(server, path):
    _in_own_thread(functools.partial(_move_the_control, server=server, path=path))


def _move_the_control(browser, server, path):
    page, context, outside, errors = _open(browser, server, path=path)
    start, moves = MOVES[path]
    chapter = "ch" + path.split("/")[-1][1]
    try:
        box = page.locator("[data-frame-slider]")
        assert box.count() == 1
        sliders = box.locator("input[type=range]")
        assert sliders.count() == len(start.split())
        first = _state(page)
        assert first["ready"] == "1" and first["width"] > 0 and first["value"] == start
        seen = [first]
        for (k, how), _ in moves:
            if how == "ArrowRight":
                sliders.nth(k).focus()
                page.keyboard.press("ArrowRight")
            else:
                sliders.nth(k).fill(how)
            seen.append(_state(page))
        assert [s["value"] for s in seen] == [start] + [v for _, v in moves]
        assert len({s["src"] for s in seen}) == len(seen), "the image did not change"
        assert len({s["readout"] for s in seen}) == len(seen), "the numbers did not change"
        assert all(s["width"] > 0 for s in seen)
        for s in seen:  # the alt text names the frame's values
            assert all(v in s["alt"] for v in s["value"].split()), (s["value"], s["alt"])
        box.scroll_into_view_if_needed()
        SHOTS.mkdir(parents=True, exist_ok=True)
        box.screenshot(path=str(SHOTS / f"static-frames-{chapter}-1280.png"))
        page.set_viewport_size({"width": 390, "height": 900})
        wide = page.evaluate("document.documentElement.scrollWidth")
        assert wide <= 390, f"the page is {wide} px wide on a 390 px phone"
        box.screenshot(path=str(SHOTS / f"static-frames-{chapter}-390.png"))
        assert not outside, f"requests outside 127.0.0.1: {outside}"
        assert not errors, errors
    finally:
        context.close()


def test_the_script_is_inert_elsewhere(server):
    _in_own_thread(functools.partial(_inert_elsewhere, server=server))


def _inert_elsewhere(browser, server):
    """A page without a slider loads the script (the book loads it everywhere): no error."""
    context = browser.new_context()
    errors = []
    page = context.new_page()
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(server + "book/02_lagrangian.html", wait_until="load")
        assert page.locator('script[src*="frame-slider.js"]').count() == 1
        page.add_script_tag(url=server + "_static/frame-slider.js")  # and twice is harmless
        assert page.locator("[data-frame-slider]").count() == 0
        assert not errors, errors
    finally:
        context.close()


@pytest.mark.simulates
def test_three_explorer_frames_match_fresh_runs():
    """Chapter 1's page at three grid points against a new reduced run and the order-2 slow flow."""
    import pendulum
    from pendulum import slowflow
    from pendulum.interactive.explorer import EXPLORER_TOL

    frames = _frames("book/01_phenomenon.html")
    assert len(frames) == 15
    for f in (frames[2], frames[7], frames[13]):  # (0, 0.1), (0.01, 0.03), (0.1, 0.03)
        k, a = (float(v) for v in f["at"])
        v = f["values"]
        assert v["x0"] == pytest.approx(a, abs=1e-12) and v["y0"] == pytest.approx(2 * a)
        tr = pendulum.simulate(
            k, a, 2 * a, v["t_span"], model="reduced", tol=EXPLORER_TOL["reduced"]
        )
        fresh = pendulum.modulation(tr)
        if k == 0:
            assert v["T_numerics"] is None and fresh.period is None
            assert float(abs(tr.y - 2 * tr.x).max()) < 1e-9  # the swing keeps its plane
            continue
        assert v["T_numerics"] == pytest.approx(fresh.period, rel=1e-9)
        assert v["T_numerics"] == pytest.approx(
            slowflow.predict(k, a, 2 * a, order=2).period, rel=0.01
        )
        assert f"{v['T_numerics']:.4g}" in f["readout"]


@pytest.mark.simulates
def test_three_validity_frames_match_fresh_runs():
    """Chapter 6's page: the paper's error in T at a cut's end, against new reduced runs."""
    import pendulum
    from pendulum import multiscale, slowflow

    frames = _frames("book/06_parameter_studies.html")
    assert len(frames) == 6
    for f in (frames[0], frames[2], frames[5]):
        a = float(f["at"][0])
        k = f["values"]["kappa"][0]
        t_sf = slowflow.period(k, a, 2 * a)
        tr = pendulum.simulate(k, a, 2 * a, 6 * t_sf, model="reduced", tol=1e-12)
        t_num = pendulum.modulation(tr).period
        t_ms = multiscale.predict(k, a, 2 * a).period
        assert f["values"]["error_multiscale"][0] == pytest.approx(abs(t_ms / t_num - 1), abs=2e-4)


@pytest.mark.simulates
def test_three_frames_match_fresh_runs():
    """The page's numbers at three grid points, against a new rod run at each."""
    import pendulum
    from pendulum.simulation import DEFAULT_GAMMA
    from pendulum.spectral import peaks

    frames = _frames(PAGE)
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
