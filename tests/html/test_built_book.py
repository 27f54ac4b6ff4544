"""Checks of the built book in a real browser (``make check-html``, after ``make book``).

Every page of ``_build/html`` is served from a local HTTP server on 127.0.0.1 and
opened in headless Debian Chromium through Playwright. Every request that does not
go to that server is aborted and recorded as a failure, so these tests also prove
that the book works with no network. Per page they check that

- it loads with no console errors, page errors or failed local requests;
- it makes no request outside the local server;
- its math is typeset by MathJax (no raw ``$$``, no MathJax error node, an
  ``mjx-container`` in every math element);
- every ``<img>`` loads (``naturalWidth > 0``);
- every internal link points at a built file and every ``#anchor`` exists there.

Each page is also screenshotted whole, scrolled in viewport tiles 1600 px high, at 1280 px
and at 390 px (a phone) wide: ``_build/screenshots/<width>/<page>-NN.png``. At 390 px no
element may push the page wider than the screen (wide tables and equations scroll in
their own box), no table and no display equation is cut at the edge of its box without a
cue (``_static/phone.js`` marks it ``.is-scrollable``; the stylesheet draws an edge shadow
and, above a table, says "scroll sideways"), a table's key column (the first) stays in
view when its box is scrolled to the far right, and a figure shown at less than three
quarters of the width it was drawn for links to its full size (tap to open). Look at the
tiles: a check cannot tell whether a page teaches.

Environment: ``PENDULUM_BOOK_HTML`` (default ``_build/html``) and
``PENDULUM_CHROMIUM`` (default ``/usr/bin/chromium``).
"""

from __future__ import annotations

import functools
import hashlib
import http.server
import os
import re
import shutil
import threading
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest
from headless import CHROMIUM
from headless import CHROMIUM_FLAGS as CHROMIUM_ARGS

pytestmark = pytest.mark.html

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PENDULUM_BOOK_HTML", ROOT / "_build" / "html")).resolve()
SCREENSHOTS = BUILD.parent / "screenshots"
VENDOR = ROOT / "book" / "_vendor"
#: Screenshot widths (desktop, phone) and the height of one tile.
WIDTHS = (1280, 390)
TILE_HEIGHT = 1600
VIEWPORT = {"width": WIDTHS[0], "height": TILE_HEIGHT}
LOCAL_HOST = "127.0.0.1"

if not (BUILD / "index.html").is_file():
    pytest.skip(
        f"no built book at {BUILD}: run `make book` first (these checks run after the build)",
        allow_module_level=True,
    )


def _pages() -> list[str]:
    skip = {"_static", "_sources", "_images", "_downloads"}
    return sorted(
        p.relative_to(BUILD).as_posix()
        for p in BUILD.rglob("*.html")
        if not skip.intersection(p.relative_to(BUILD).parts)
    )


PAGES = _pages()


# ----------------------------------------------------------------- fixtures
class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - signature of the base class
        pass


@pytest.fixture(scope="session")
def server():
    """Serve BUILD on 127.0.0.1 at a free port; stopped at teardown."""
    handler = functools.partial(_QuietHandler, directory=str(BUILD))
    httpd = http.server.ThreadingHTTPServer((LOCAL_HOST, 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://{LOCAL_HOST}:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


@pytest.fixture(scope="session")
def browser():
    if not (Path(CHROMIUM).is_file() and os.access(CHROMIUM, os.X_OK)):
        pytest.skip(
            f"no Chromium at {CHROMIUM}: install Debian's (`apt-get install -y chromium`) "
            "or set PENDULUM_CHROMIUM; never `playwright install`"
        )
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="playwright missing: pip install -r requirements.txt"
    )
    with sync_api.sync_playwright() as pw:
        chromium = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            yield chromium
        finally:
            chromium.close()


@dataclass
class PageReport:
    """What one visit to a page showed."""

    url: str
    console_errors: list[str] = field(default_factory=list)
    external_requests: list[str] = field(default_factory=list)
    failed_requests: list[str] = field(default_factory=list)
    math: dict = field(default_factory=dict)
    images: list[dict] = field(default_factory=list)
    links: list[str] = field(default_factory=list)
    #: Per screenshot width: the page's height and the tiles saved.
    heights: dict = field(default_factory=dict)
    tiles: dict = field(default_factory=dict)  # width -> [(scroll offset, path), ...]
    sticky: dict = field(default_factory=dict)  # width -> height of a sticky header
    #: Elements that make the page wider than a 390 px screen.
    phone_overflow: list[str] = field(default_factory=list)
    #: At 390 px: tables, equations cut without a cue; shrunken figures without a link.
    phone_cuts: dict = field(default_factory=dict)
    #: At 1280 px: tables wider than the text column, tables stacked into cards.
    desktop_tables: dict = field(default_factory=dict)


# Runs in the page once it has loaded: waits for MathJax and images, then reports.
_INSPECT = """
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
  }
  const imgs = [...document.images];
  imgs.forEach((img) => { img.loading = "eager"; });
  await Promise.all(imgs.map((img) => img.complete ? null : new Promise((done) => {
    img.addEventListener("load", done);
    img.addEventListener("error", done);
  })));
  await document.fonts.ready;
  const prose = document.body.cloneNode(true);
  prose.querySelectorAll("pre, code, script, style, textarea, .highlight, mjx-container")
       .forEach((n) => n.remove());
  const text = prose.textContent;
  return {
    math: {
      elements: document.querySelectorAll(".math").length,
      unrendered: [...document.querySelectorAll(".math")]
        .filter((n) => !n.querySelector("mjx-container"))
        .map((n) => n.textContent.trim().slice(0, 80)),
      containers: document.querySelectorAll("mjx-container").length,
      errors: [...document.querySelectorAll("mjx-merror, [data-mjx-error]")]
        .map((n) => n.getAttribute("data-mjx-error") || n.textContent.slice(0, 80)),
      raw: ["$$", "\\\\begin{", "\\\\[", "\\\\("].filter((s) => text.includes(s)).concat(
        // $x$ left as text (e.g. in a Markdown output, which gets no dollarmath), \\omega...
        (text.match(/\\$[^$\\s][^$\\n]{0,80}\\$/g) || []).slice(0, 5),
        (text.match(/\\\\(?:omega|sigma|kappa|zeta|Delta|alpha|frac|sqrt|mathrm)\\b/g) || [])
          .slice(0, 5)),
    },
    images: imgs.map((img) => ({
      src: img.currentSrc || img.src, width: img.naturalWidth, complete: img.complete,
    })),
    links: [...document.querySelectorAll("a[href]")].map((a) => a.href),
  };
}
"""


@pytest.fixture(scope="session")
def visit(browser, server):
    """``visit(page) -> PageReport``, one browser visit per page, cached."""
    cache: dict[str, PageReport] = {}
    shutil.rmtree(SCREENSHOTS, ignore_errors=True)
    SCREENSHOTS.mkdir(parents=True)
    local = urlsplit(server).netloc

    def _visit(page_path: str) -> PageReport:
        if page_path in cache:
            return cache[page_path]
        report = PageReport(url=server + page_path)
        context = browser.new_context(viewport=VIEWPORT, service_workers="block")

        def route(r):
            if urlsplit(r.request.url).netloc == local:
                r.continue_()
            else:
                report.external_requests.append(r.request.url)
                r.abort()

        context.route("**/*", route)
        page = context.new_page()
        page.on("websocket", lambda ws: report.external_requests.append(ws.url))
        page.on(
            "console",
            lambda m: (
                m.type == "error" and report.console_errors.append(f"{m.text} ({m.location})")
            ),
        )
        page.on("pageerror", lambda e: report.console_errors.append(f"uncaught: {e}"))

        def on_response(resp):
            if resp.status >= 400 and urlsplit(resp.url).netloc == local:
                report.failed_requests.append(f"{resp.status} {resp.url}")

        page.on("response", on_response)
        page.on(
            "requestfailed",
            lambda req: (
                urlsplit(req.url).netloc == local
                and report.failed_requests.append(f"{req.failure} {req.url}")
            ),
        )
        try:
            page.goto(report.url, wait_until="load", timeout=60_000)
            page.wait_for_load_state("networkidle", timeout=30_000)
            found = page.evaluate(_INSPECT)
            report.math, report.images, report.links = (
                found["math"],
                found["images"],
                found["links"],
            )
            page.wait_for_load_state("networkidle", timeout=30_000)
            report.desktop_tables = page.evaluate(_DESKTOP_TABLES)
            _tiles(page, page_path, WIDTHS[0], report)
        finally:
            context.close()
        _phone_visit(page_path, report)
        cache[page_path] = report
        return report

    def _phone_visit(page_path: str, report: PageReport) -> None:
        width = WIDTHS[1]
        context = browser.new_context(
            viewport={"width": width, "height": TILE_HEIGHT}, service_workers="block"
        )
        context.route(
            "**/*",
            lambda r: r.continue_() if urlsplit(r.request.url).netloc == local else r.abort(),
        )
        page = context.new_page()
        try:
            page.goto(report.url, wait_until="load", timeout=60_000)
            page.wait_for_load_state("networkidle", timeout=30_000)
            page.evaluate(_SETTLE)
            report.phone_overflow = page.evaluate(_OVERFLOW)
            report.phone_cuts = page.evaluate(_PHONE_CUTS)
            _tiles(page, page_path, width, report)
        finally:
            context.close()

    return _visit


def _shot_name(page_path: str) -> str:
    return page_path.removesuffix(".html").replace("/", "__")


def _tiles(page, page_path: str, width: int, report: PageReport) -> None:
    """Screenshot the whole page, top to bottom, in viewport tiles of TILE_HEIGHT px.

    The page is scrolled tile by tile (a full-page capture shifted the layout and
    left animations blank). A sticky header covers the top of every tile after the
    first, so consecutive tiles overlap by its height: every line is seen once whole.
    """
    folder = SCREENSHOTS / str(width)
    folder.mkdir(parents=True, exist_ok=True)
    height = int(page.evaluate("() => document.documentElement.scrollHeight"))
    sticky = int(page.evaluate(_STICKY_TOP))
    step = TILE_HEIGHT - sticky
    last = max(0, height - TILE_HEIGHT)
    tops = list(range(0, last, step)) + [last]
    saved = []
    for k, top in enumerate(tops):
        page.evaluate(f"() => window.scrollTo(0, {top})")
        page.wait_for_timeout(120)
        scrolled = int(page.evaluate("() => Math.round(window.scrollY)"))
        assert abs(scrolled - top) <= 2, f"{page_path}: scrolled to {scrolled}, not {top}"
        path = folder / f"{_shot_name(page_path)}-{k + 1:02d}.png"
        page.screenshot(path=str(path))
        saved.append(path)
    page.evaluate("() => window.scrollTo(0, 0)")
    report.heights[width] = height
    report.tiles[width] = list(zip(tops, saved, strict=True))
    report.sticky[width] = sticky


# Height of a header bar that stays at the top of the screen when the page scrolls.
_STICKY_TOP = """
() => {
  const probe = Math.min(800, document.documentElement.scrollHeight - innerHeight);
  if (probe <= 0) return 0;
  window.scrollTo(0, probe);
  let bottom = 0;
  for (const el of document.querySelectorAll("body *")) {
    const s = getComputedStyle(el);
    if (s.position !== "sticky" && s.position !== "fixed") continue;
    const r = el.getBoundingClientRect();
    if (r.top <= 1 && r.bottom > 0 && r.width > innerWidth / 2 && r.height < innerHeight / 3) {
      bottom = Math.max(bottom, r.bottom);
    }
  }
  window.scrollTo(0, 0);
  return Math.ceil(bottom);
}
"""


# Waits for MathJax, fonts and images (loaded eagerly) on a page.
_SETTLE = """
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
  }
  const imgs = [...document.images];
  imgs.forEach((img) => { img.loading = "eager"; });
  await Promise.all(imgs.map((img) => img.complete ? null : new Promise((done) => {
    img.addEventListener("load", done);
    img.addEventListener("error", done);
  })));
  await document.fonts.ready;
}
"""

# Elements that stick out of a phone's screen without a scrolling box around them.
_OVERFLOW = """
() => {
  const w = document.documentElement.clientWidth;
  if (document.documentElement.scrollWidth <= w + 1) return [];
  const scrolls = (el) => {
    for (let p = el.parentElement; p; p = p.parentElement) {
      const s = getComputedStyle(p);
      if (["auto", "scroll", "hidden", "clip"].includes(s.overflowX) && p.clientWidth <= w) {
        return true;
      }
    }
    return false;
  };
  const out = [];
  for (const el of document.querySelectorAll("body *")) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.right <= w + 1 || scrolls(el)) continue;
    const s = getComputedStyle(el);
    if (s.position === "fixed" || s.visibility === "hidden") continue;
    const name = el.tagName.toLowerCase() + (el.id ? "#" + el.id : "") +
      (el.className && typeof el.className === "string"
        ? "." + el.className.trim().split(/\\s+/).join(".") : "");
    out.push(`${name} (right edge ${Math.round(r.right)} px)`);
    if (out.length >= 8) break;
  }
  if (out.length) return out;
  // Nothing sticks out on its own: name what reaches furthest right, scrolling box or not.
  const far = [...document.querySelectorAll("body *")]
    .map((el) => [el, el.getBoundingClientRect().right])
    .filter(([, right]) => right > w + 1)
    .sort((a, b) => b[1] - a[1]).slice(0, 5)
    .map(([el, right]) => `${el.tagName.toLowerCase()}.${String(el.className).trim()
      .split(/\\s+/).join(".")} (right edge ${Math.round(right)} px)`);
  return [`page ${document.documentElement.scrollWidth} px wide`, ...far];
}
"""


# At 1280 px: tables that do not fit the text column (cut, spilling or scrolling in their
# box) and tables shown as stacked cards (phone.js stacks only on a narrow screen).
_DESKTOP_TABLES = """
async () => {
  window.dispatchEvent(new Event("resize"));  // phone.js re-marks the boxes
  await new Promise((done) => setTimeout(done, 250));
  const art = document.querySelector("article.bd-article") || document.body;
  const column = art.getBoundingClientRect();
  const label = (t) => ((t.querySelector("caption, th, td") || t).textContent || "")
    .replace(/\\s+/g, " ").trim().slice(0, 70);
  const out = {tables: 0, wide: [], stacked: []};
  for (const t of art.querySelectorAll("table")) {
    if (!t.getClientRects().length) continue;
    out.tables += 1;
    const box = t.closest(
      ".pendulum-table, .pst-scrollable-table-container, .frame-slider-readout");
    const r = t.getBoundingClientRect();
    const over = Math.max(r.right - column.right, box ? box.scrollWidth - box.clientWidth : 0);
    if (over > 1) out.wide.push(`"${label(t)}": ${Math.round(over)} px wider than the column`);
    if (box && box.classList.contains("is-stacked")) out.stacked.push(`"${label(t)}"`);
  }
  return out;
}
"""


# At 390 px, once the page has settled: what is cut at the edge of its box without a cue.
_PHONE_CUTS = """
async () => {
  window.dispatchEvent(new Event("resize"));  // phone.js re-marks the boxes
  await new Promise((done) => setTimeout(done, 250));
  const art = document.querySelector("article.bd-article") || document.body;
  const visible = (el) => el.getClientRects().length > 0 &&
    getComputedStyle(el).visibility !== "hidden";
  const box = (el) => {
    for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
      if (["auto", "scroll"].includes(getComputedStyle(p).overflowX)) return p;
    }
    return null;
  };
  const cue = (b) => b && b.classList.contains("is-scrollable") &&
    getComputedStyle(b).backgroundImage.includes("gradient");
  const label = (el) => {
    const t = el.querySelector("caption, th, td, mjx-assistive-mml") || el;
    return (t.textContent || "").replace(/\\s+/g, " ").trim().slice(0, 70);
  };
  const right = (b) => b ? b.getBoundingClientRect().right
                         : document.documentElement.clientWidth;
  const out = {tables: [], equations: [], figures: [], scrolling: 0, scrolling_equations: []};
  for (const t of art.querySelectorAll("table")) {
    if (!visible(t)) continue;
    const b = box(t);
    if (t.getBoundingClientRect().right <= right(b) + 1) continue;
    out.scrolling += 1;
    if (!cue(b)) { out.tables.push(`"${label(t)}": cut with no scroll cue`); continue; }
    const before = b.scrollLeft;
    b.scrollLeft = b.scrollWidth;
    const br = b.getBoundingClientRect();
    const lost = [...t.rows].map((r) => r.cells[0]).filter((c) => c).some((c) => {
      const r = c.getBoundingClientRect();
      return r.left < br.left - 1 || r.right > br.right + 1;
    });
    b.scrollLeft = before;
    if (lost) out.tables.push(`"${label(t)}": the key column leaves the screen when scrolled`);
  }
  for (const m of art.querySelectorAll('mjx-container[display="true"]')) {
    if (!visible(m)) continue;
    const fits = m.getBoundingClientRect().right <= right(box(m)) + 1;
    if (m.scrollWidth <= m.clientWidth + 1 && fits) continue;
    out.scrolling += 1;
    out.scrolling_equations.push(`"${label(m)}": ${Math.round(m.scrollWidth)} px in a ` +
      `${Math.round(m.clientWidth)} px box`);
    if (!cue(m)) out.equations.push(`"${label(m)}": cut with no scroll cue`);
  }
  for (const img of art.querySelectorAll("img.pendulum-figure")) {
    if (!visible(img)) continue;
    const drawn = parseFloat(img.style.width || img.getAttribute("width") || "0");
    const shown = img.getBoundingClientRect().width;
    if (drawn && shown < 0.75 * drawn && !img.closest("a[href]")) {
      out.figures.push(`${img.getAttribute("src")}: shown at ${Math.round(shown)} of ` +
        `${drawn} px, no link to the full size`);
    }
  }
  return out;
}
"""


# ------------------------------------------------------------ static helpers
class _Anchors(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key == "id" or (tag == "a" and key == "name"):
                self.ids.add(value)


@functools.cache
def _anchors(path: Path) -> frozenset[str]:
    parser = _Anchors()
    parser.feed(path.read_text(encoding="utf-8", errors="replace"))
    return frozenset(parser.ids)


def _target(url_path: str) -> Path:
    rel = unquote(url_path).lstrip("/")
    target = BUILD / rel
    if url_path.endswith("/") or target.is_dir():
        target = target / "index.html"
    return target


# -------------------------------------------------------------------- tests
def test_book_has_pages():
    expected = {"index.html", "book/intro.html", "genindex.html", "search.html"}
    assert expected <= set(PAGES), f"built pages: {PAGES}"


@pytest.mark.parametrize("page_path", PAGES)
def test_loads_without_console_errors(visit, page_path):
    report = visit(page_path)
    assert not report.console_errors, "\n".join(report.console_errors)
    assert not report.failed_requests, "\n".join(report.failed_requests)


@pytest.mark.parametrize("page_path", PAGES)
def test_no_request_leaves_the_local_server(visit, page_path):
    report = visit(page_path)
    assert not report.external_requests, (
        "requests outside the local server (pin a copy in book/_vendor instead):\n"
        + "\n".join(report.external_requests)
    )


@pytest.mark.parametrize("page_path", PAGES)
def test_math_is_rendered(visit, page_path):
    math = visit(page_path).math
    assert not math["raw"], f"raw TeX delimiters in the text: {math['raw']}"
    assert not math["errors"], f"MathJax errors: {math['errors']}"
    assert not math["unrendered"], f"math elements MathJax did not typeset: {math['unrendered']}"
    if math["elements"]:
        assert math["containers"] >= math["elements"]


@pytest.mark.parametrize("page_path", PAGES)
def test_images_load(visit, page_path):
    broken = [img["src"] for img in visit(page_path).images if not img["width"]]
    assert not broken, f"images that did not load: {broken}"


@pytest.mark.parametrize("page_path", PAGES)
def test_internal_links_and_anchors_resolve(visit, server, page_path):
    report = visit(page_path)
    local = urlsplit(server).netloc
    broken = []
    for href in report.links:
        url = urlsplit(urljoin(report.url, href))
        if url.scheme not in ("http", "https") or url.netloc != local:
            continue  # external links are not requests; they are not followed here
        target = _target(url.path)
        if not target.is_file():
            broken.append(f"{href}: no file {target.relative_to(BUILD)}")
        elif url.fragment and target.suffix == ".html":
            if unquote(url.fragment) not in _anchors(target):
                broken.append(f"{href}: no #{url.fragment} in {target.relative_to(BUILD)}")
    assert not broken, "\n".join(broken)


def test_no_page_references_a_cdn():
    """Static check of every built page, including code paths a visit may not run."""
    asset = re.compile(
        r"<(?:script|link|img|iframe)\b[^>]*?\b(?:src|href)\s*=\s*[\"'](?:https?:)?//[^\"']*", re.I
    )
    offenders = []
    for page_path in PAGES:
        html = (BUILD / page_path).read_text(encoding="utf-8")
        for tag in asset.finditer(html):
            if 'rel="canonical"' not in tag.group(0):
                offenders.append(f"{page_path}: {' '.join(tag.group(0).split())[:160]}")
    assert not offenders, "\n".join(offenders)


def test_vendored_assets_match_manifest():
    """book/_vendor is what scripts/vendor_assets.sh fetched, and the build copied it."""
    manifest = (VENDOR / "MANIFEST.sha256").read_text().split("\n")
    entries = [line.split(maxsplit=1) for line in manifest if line.strip()]
    assert entries, "empty MANIFEST.sha256"
    for digest, name in entries:
        data = (VENDOR / name).read_bytes()
        assert hashlib.sha256(data).hexdigest() == digest, f"book/_vendor/{name} was modified"
        assert (BUILD / "_static" / name).read_bytes() == data, f"_static/{name} is stale"


@pytest.mark.parametrize("page_path", PAGES)
def test_page_fits_a_phone_screen(visit, page_path):
    overflow = visit(page_path).phone_overflow
    assert not overflow, (
        f"at {WIDTHS[1]} px the page is wider than the screen (put it in a scrolling box):\n  "
        + "\n  ".join(overflow)
    )


@pytest.mark.parametrize("page_path", PAGES)
def test_screenshots_cover_the_whole_page(visit, page_path):
    report = visit(page_path)
    for width in WIDTHS:
        height = report.heights.get(width)
        tiles = report.tiles.get(width, [])
        assert height and tiles, f"no screenshots at {width} px"
        tops = [top for top, _ in tiles]
        assert tops[0] == 0, tops
        hidden = report.sticky[width]
        gaps = [b for a, b in zip(tops, tops[1:], strict=False) if b - a > TILE_HEIGHT - hidden]
        assert not gaps, f"tiles at {width} px leave lines unseen before offsets {gaps}"
        assert tops[-1] + TILE_HEIGHT >= height, f"the last {height - tops[-1]} px not shot"
        missing = [p.name for _, p in tiles if not p.is_file() or p.stat().st_size == 0]
        assert not missing, f"screenshot tiles not written: {missing}"


@pytest.mark.parametrize("page_path", PAGES)
def test_no_table_cut_without_a_cue_on_a_phone(visit, page_path):
    cuts = visit(page_path).phone_cuts
    assert not cuts["tables"], f"at {WIDTHS[1]} px:\n  " + "\n  ".join(cuts["tables"])


@pytest.mark.parametrize("page_path", PAGES)
def test_no_equation_cut_without_a_cue_on_a_phone(visit, page_path):
    cuts = visit(page_path).phone_cuts
    assert not cuts["equations"], f"at {WIDTHS[1]} px:\n  " + "\n  ".join(cuts["equations"])


@pytest.mark.parametrize("page_path", PAGES)
def test_shrunken_figures_open_full_size_on_a_phone(visit, page_path):
    cuts = visit(page_path).phone_cuts
    assert not cuts["figures"], f"at {WIDTHS[1]} px:\n  " + "\n  ".join(cuts["figures"])


@pytest.mark.parametrize("page_path", PAGES)
def test_no_equation_scrolls_on_a_phone(visit, page_path):
    """Stricter than the cue: every display is written on lines that fit 390 px."""
    scrolling = visit(page_path).phone_cuts["scrolling_equations"]
    assert not scrolling, (
        f"at {WIDTHS[1]} px these displays scroll sideways (break them into lines):\n  "
        + "\n  ".join(scrolling)
    )


@pytest.mark.parametrize("page_path", PAGES)
def test_no_table_wider_than_the_column_on_a_laptop(visit, page_path):
    wide = visit(page_path).desktop_tables["wide"]
    assert not wide, f"at {WIDTHS[0]} px:\n  " + "\n  ".join(wide)


@pytest.mark.parametrize("page_path", PAGES)
def test_tables_stack_into_cards_only_on_a_phone(visit, page_path):
    stacked = visit(page_path).desktop_tables["stacked"]
    assert not stacked, (
        f"at {WIDTHS[0]} px these tables are stacked into cards (phone.js: only at 600 px "
        "or less):\n  " + "\n  ".join(stacked)
    )


def test_the_laptop_table_check_sees_tables(visit):
    """The two checks above count something: chapter 8 and the instructors' page have tables."""
    counts = {
        p: visit(p).desktop_tables["tables"]
        for p in ("book/08_your_pendulum.html", "book/instructors.html")
    }
    # Chapter 8: prerequisites, truth, report, comparison, kappa's budget, the error budget;
    # the instructors' page: the learning paths and the catalogue.
    assert counts["book/08_your_pendulum.html"] >= 5 and counts["book/instructors.html"] >= 2, (
        counts
    )
