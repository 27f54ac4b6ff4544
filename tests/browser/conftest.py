"""Fixtures for the end-to-end browser tests: a Voilà server and headless Chromium.

The server is a subprocess started on 127.0.0.1 at a free port; the fixture
keeps its PID and stops it (and the kernels it started, which share its
process group) when the tests are done. Chromium is Debian's
``/usr/bin/chromium`` driven by Playwright from PyPI; ``playwright install``
is never needed. Without either, the tests skip and say how to install them.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest
from headless import CHROMIUM, CHROMIUM_FLAGS

REPO = Path(__file__).resolve().parents[2]
NOTEBOOK = "book/explore.ipynb"

#: Screenshots for a person to look at (``_build/`` is ignored by git).
SHOTS = REPO / "_build" / "browser"
INSTALL_HINT = (
    "install them with `apt-get install chromium` (Debian's browser, at /usr/bin/chromium) "
    "and `pip install playwright` (no `playwright install` needed)"
)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _voila_command(port: int, args: list[str]) -> list[str]:
    exe = Path(sys.executable).with_name("voila")
    base = [str(exe)] if exe.exists() else [sys.executable, "-m", "voila"]
    return base + [
        *args,
        "--no-browser",
        f"--port={port}",
        "--Voila.ip=127.0.0.1",
        "--Voila.port_retries=0",
    ]


def _stop(proc: subprocess.Popen) -> None:
    """Stop the server we started, by its PID (its kernels are in its process group)."""
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)  # the group whose leader is our PID
    except ProcessLookupError:
        return
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)


@pytest.fixture(scope="session")
def playwright_chromium():
    """Playwright's sync API and the Chromium executable, or a skip that says what to install."""
    missing = []
    if not (Path(CHROMIUM).exists() or shutil.which(CHROMIUM)):
        missing.append(f"chromium ({CHROMIUM} not found)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        missing.append("the playwright Python package")
    if missing:
        pytest.skip(f"browser test needs {' and '.join(missing)}: {INSTALL_HINT}")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_FLAGS)
        yield browser
        browser.close()


@contextlib.contextmanager
def voila_server(args: list[str], cwd: Path, log_name: str):
    """``voila ARGS`` on 127.0.0.1 at a free port, run in ``cwd``; yields its URL.

    The server's output goes to ``_build/browser/<log_name>``; the server and its
    kernels (its own process group) are stopped on exit.
    """
    SHOTS.mkdir(parents=True, exist_ok=True)
    port = _free_port()
    log_path = SHOTS / log_name
    log = open(log_path, "w")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(
        _voila_command(port, args),
        cwd=cwd,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,  # its own process group, so its kernels stop with it
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    url = f"http://127.0.0.1:{port}/"
    try:
        deadline = time.monotonic() + 90
        while True:
            if proc.poll() is not None:
                log.flush()
                pytest.fail(
                    f"voila exited with code {proc.returncode}; see {log_path}:\n"
                    + log_path.read_text()[-3000:]
                )
            try:
                with urllib.request.urlopen(url + "voila/static/", timeout=2):
                    break
            except urllib.error.HTTPError:
                break  # the server answers (a 404 for a bare static path is fine)
            except (urllib.error.URLError, OSError):
                if time.monotonic() > deadline:
                    pytest.fail(f"voila did not start on {url} within 90 s")
                time.sleep(0.5)
        yield url
    finally:
        _stop(proc)
        log.close()


@pytest.fixture(scope="session")
def voila_url(playwright_chromium):
    """URL of `voila book/explore.ipynb` served on 127.0.0.1 at a free port."""
    with voila_server([NOTEBOOK], REPO, "voila.log") as url:
        yield url


def drag(page, slider, fraction: float) -> None:
    """Drag the handle of an ipywidgets slider (a locator) by ``fraction`` of its track."""
    handle = slider.locator(".noUi-handle")
    handle.scroll_into_view_if_needed()
    box, track = handle.bounding_box(), slider.locator(".noUi-target").bounding_box()
    assert box and track, "the slider has no handle or track on the page"
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + fraction * track["width"], y, steps=8)
    page.mouse.up()


@pytest.fixture
def page(playwright_chromium):
    # tall enough for the whole explorer: Voilà scrolls an inner element, not the page
    context = playwright_chromium.new_context(viewport={"width": 1280, "height": 2000})
    pg = context.new_page()
    yield pg
    context.close()
