"""What each page of the built book weighs (``make check-html``; no browser needed).

No page weighs more than 2 MB of HTML and figures (the theme's and MathJax's shared
files counted once for the whole book, not per page), no figure is larger than 400 kB,
and only a page that shows a live widget loads the widget manager or carries widget
state. The phone checks (tables and equations cut without a cue, figures that open full
size) are in ``test_built_book.py``, on its visit of each page at 390 px.
"""

from __future__ import annotations

import os
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest

pytestmark = pytest.mark.html

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PENDULUM_BOOK_HTML", ROOT / "_build" / "html")).resolve()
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
