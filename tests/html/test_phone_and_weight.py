"""A phone's view of the built book, and what each page weighs (``make check-html``).

At 390 px (a phone), in headless Chromium, on every page:

- no table is cut at the right edge without a cue: a table wider than its box sits in a
  box that scrolls sideways, is marked ``.is-scrollable`` by ``_static/phone.js`` and
  shows the cue (words above the table and an edge shadow); its key column (the first:
  the quantity or the case) stays in view when the box is scrolled to its far right;
- no display equation is cut without a cue (the same edge shadow and mark);
- a figure shown at less than three quarters of the width it was drawn for links to the
  full-size image (tap to open).

Without a browser: no page weighs more than 2 MB of HTML and figures (the theme's and
MathJax's shared files counted once for the whole book, not per page), and only a page
that shows a live widget loads the widget manager or carries widget state.
"""

from __future__ import annotations

import os
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest
from headless import CHROMIUM
from headless import CHROMIUM_FLAGS as CHROMIUM_ARGS

pytestmark = pytest.mark.html

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PENDULUM_BOOK_HTML", ROOT / "_build" / "html")).resolve()
PHONE = 390
#: Per-page budget of HTML and figures.
MAX_PAGE_BYTES = 2_000_000
WIDGET_MANAGER = ("embed-amd.js", "require.js", "widgets-setup.js")
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

if not (BUILD / "index.html").is_file():
    pytest.skip(f"no built book at {BUILD}: run `make book` first", allow_module_level=True)

SKIP_DIRS = {"_static", "_sources", "_images", "_downloads"}
PAGES = sorted(
    p.relative_to(BUILD).as_posix()
    for p in BUILD.rglob("*.html")
    if not SKIP_DIRS.intersection(p.relative_to(BUILD).parts)
)


# ------------------------------------------------------------------ weight (static)
class _Refs(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images: list[str] = []
        self.scripts: list[str] = []
        self.script_types: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img" and a.get("src") and not a["src"].startswith("data:"):
            self.images.append(a["src"])
        if tag == "script":
            self.script_types.append(a.get("type") or "")
            if a.get("src"):
                self.scripts.append(a["src"])


def _refs(page: str) -> _Refs:
    parser = _Refs()
    parser.feed((BUILD / page).read_text(encoding="utf-8"))
    return parser


def _local(page: str, src: str) -> Path | None:
    url = urlsplit(urljoin("http://book/" + page, src))
    if url.netloc != "book":
        return None
    path = BUILD / unquote(url.path).lstrip("/")
    return path if path.is_file() else None


def page_weight(page: str) -> tuple[int, list[tuple[int, str]]]:
    """Bytes of the page's HTML and of the figures it shows, and the figures by size."""
    total = (BUILD / page).stat().st_size
    figures = {}
    for src in _refs(page).images:
        path = _local(page, src)
        if path is not None:
            figures[path] = path.stat().st_size
    total += sum(figures.values())
    return total, sorted(((s, p.name) for p, s in figures.items()), reverse=True)


@pytest.mark.parametrize("page", PAGES)
def test_page_weighs_at_most_2_mb(page):
    total, figures = page_weight(page)
    assert total <= MAX_PAGE_BYTES, (
        f"{page}: {total / 1e6:.2f} MB of HTML and figures (limit {MAX_PAGE_BYTES / 1e6:g} MB); "
        f"HTML {(BUILD / page).stat().st_size / 1e6:.2f} MB, largest figures "
        + ", ".join(f"{n} {s / 1e3:.0f} kB" for s, n in figures[:4])
    )


@pytest.mark.parametrize("page", PAGES)
def test_widget_manager_only_with_a_live_widget(page):
    html = (BUILD / page).read_text(encoding="utf-8")
    if WIDGET_VIEW in html:
        return  # a live widget: it needs the manager
    refs = _refs(page)
    manager = [s for s in refs.scripts if s.rsplit("/", 1)[-1].split("?")[0] in WIDGET_MANAGER]
    assert not manager, f"{page} shows no live widget but loads {manager}"
    assert WIDGET_STATE not in refs.script_types, f"{page}: widget state but no live widget"


def test_figures_are_compressed():
    """No figure of the book is larger than 400 kB (Figs. 5.1/5.2 were 0.8 MB each)."""
    big = sorted((p.stat().st_size, p.name) for p in (BUILD / "_images").glob("*") if p.is_file())[
        ::-1
    ]
    over = [(s, n) for s, n in big if s > 400_000]
    assert not over, ", ".join(f"{n}: {s / 1e3:.0f} kB" for s, n in over)


# ------------------------------------------------------------------ phone (browser)
@pytest.fixture(scope="module")
def phone(server_url):
    if not (Path(CHROMIUM).is_file() and os.access(CHROMIUM, os.X_OK)):
        pytest.skip(f"no Chromium at {CHROMIUM}")
    sync_api = pytest.importorskip("playwright.sync_api")
    local = urlsplit(server_url).netloc
    with sync_api.sync_playwright() as pw:
        chromium = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        context = chromium.new_context(
            viewport={"width": PHONE, "height": 900}, service_workers="block"
        )
        context.route(
            "**/*",
            lambda r: r.continue_() if urlsplit(r.request.url).netloc == local else r.abort(),
        )
        try:
            yield context
        finally:
            context.close()
            chromium.close()


@pytest.fixture(scope="module")
def server_url():
    import functools
    import http.server
    import threading

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, format, *args):  # noqa: A002 - the base class's signature
            pass

    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(BUILD))
    )
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


# Runs in the page at 390 px once MathJax, fonts and images are ready.
_MEASURE = """
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
  }
  await document.fonts.ready;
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
  const out = {tables: [], equations: [], figures: [], scrolled: 0, stacked: 0};
  const right = (b) => b ? b.getBoundingClientRect().right : document.documentElement.clientWidth;
  for (const t of art.querySelectorAll("table")) {
    if (!visible(t)) continue;
    const b = box(t);
    if (b && b.classList.contains("is-stacked")) out.stacked += 1;
    if (t.getBoundingClientRect().right <= right(b) + 1) continue;
    out.scrolled += 1;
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
    if (!cue(m)) out.equations.push(`"${label(m)}": cut with no scroll cue`);
  }
  for (const img of art.querySelectorAll("img.pendulum-figure")) {
    if (!visible(img)) continue;
    const drawn = parseFloat(img.getAttribute("width") || img.style.width || "0");
    const shown = img.getBoundingClientRect().width;
    if (drawn && shown < 0.75 * drawn && !img.closest("a[href]")) {
      out.figures.push(`${img.getAttribute("src")}: shown at ${Math.round(shown)} of ` +
        `${drawn} px, no link to the full size`);
    }
  }
  return out;
}
"""


@pytest.fixture(scope="module")
def measure(phone, server_url):
    cache = {}

    def _measure(page_path):
        if page_path not in cache:
            page = phone.new_page()
            try:
                page.goto(server_url + page_path, wait_until="load", timeout=60_000)
                page.wait_for_load_state("networkidle", timeout=30_000)
                cache[page_path] = page.evaluate(_MEASURE)
            finally:
                page.close()
        return cache[page_path]

    return _measure


ARTICLE_PAGES = [p for p in PAGES if p.startswith("book/")]


@pytest.mark.parametrize("page", ARTICLE_PAGES)
def test_no_table_cut_without_a_cue_on_a_phone(measure, page):
    found = measure(page)
    assert not found["tables"], f"{page} at {PHONE} px:\n  " + "\n  ".join(found["tables"])


@pytest.mark.parametrize("page", ARTICLE_PAGES)
def test_no_equation_cut_without_a_cue_on_a_phone(measure, page):
    found = measure(page)
    assert not found["equations"], f"{page} at {PHONE} px:\n  " + "\n  ".join(found["equations"])


@pytest.mark.parametrize("page", ARTICLE_PAGES)
def test_shrunken_figures_open_full_size(measure, page):
    found = measure(page)
    assert not found["figures"], f"{page} at {PHONE} px:\n  " + "\n  ".join(found["figures"])
