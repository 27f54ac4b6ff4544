"""Execute the book's pages on every core, into the execution cache, before the build.

``make book`` runs this before ``jupyter-book build``. Every page of ``_toc.yml``
that is a notebook (a ``.ipynb``, or MyST Markdown with a ``kernelspec``) and
has no up-to-date record in the jupyter cache (``_build/.jupyter_cache``, the
one myst-nb's ``execute_notebooks: cache`` reads) is executed here, each in its
own kernel, ``BOOK_JOBS`` at a time (default: one per core), the longest pages
first. The build then takes every page's outputs from the cache, so a full
execution costs about the sum over the pages divided by the cores instead of
the sum. Pages read with myst-nb's own reader, so their cache keys are the
ones the build looks up.

A page that fails here is left out of the cache: the build executes it again
itself and reports the failing cell as always (``raise_on_error``). This script
never fails a build on a page's error.

Run: python scripts/execute_book.py   (from the repository root)
"""

from __future__ import annotations

import json
import multiprocessing
import os
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "_build" / ".jupyter_cache"
MD_READER = {"name": "myst_nb_md", "type": "plugin"}  # myst-nb's jcache reader
NB_READER = {"name": "nbformat", "type": "plugin"}


def toc_files(node) -> list[str]:
    """Every ``root``/``file`` entry of a table of contents, in order."""
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            if k in ("root", "file") and isinstance(v, str):
                out.append(v)
            else:
                out += toc_files(v)
    elif isinstance(node, list):
        for v in node:
            out += toc_files(v)
    return out


def notebook_pages() -> list[Path]:
    pages = []
    for name in toc_files(yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))):
        for ext in (".md", ".ipynb"):
            p = ROOT / f"{name}{ext}"
            if p.exists():
                if ext == ".ipynb" or _is_myst_notebook(p):
                    pages.append(p)
                break
    return pages


def _is_myst_notebook(p: Path) -> bool:
    text = p.read_text(encoding="utf-8")
    head = text.split("\n---", 2)[0] if text.startswith("---") else ""
    return "kernelspec:" in head


def _weight(p: Path) -> int:
    """A guess at a page's cost, to start the longest first: its amount of code."""
    text = p.read_text(encoding="utf-8")
    return text.count("{code-cell}") * 20 + len(text) // 1000 + (1000 if p.suffix == ".md" else 0)


#: Pages found cached by the last run, with their size and mtime: unchanged ones are
#: not read again (reading them and importing jupyter-cache costs seconds).
MANIFEST = CACHE / "execute_book.json"


def _stat(p: Path) -> list[int]:
    st = p.stat()
    return [st.st_size, st.st_mtime_ns]


def _manifest() -> dict:
    try:
        return json.loads(MANIFEST.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}


def main() -> int:
    pages = notebook_pages()
    known = _manifest()
    todo = [p for p in pages if known.get(str(p)) != _stat(p)]
    if not todo:
        print("execute_book: every page is cached (none changed since the last build)")
        return 0

    from jupyter_cache import get_cache
    from jupyter_cache.executors.basic import ExecutionWorkerLocalMProc, ProcessData

    timeout = int(
        (yaml.safe_load((ROOT / "_config.yml").read_text()).get("execute") or {}).get(
            "timeout", 600
        )
    )
    jobs = int(os.environ.get("BOOK_JOBS") or os.cpu_count() or 1)
    cache = get_cache(str(CACHE))
    stale = []
    for page in todo:
        rec = cache.add_nb_to_project(str(page), read_data=MD_READER if page.suffix == ".md"
                                      else NB_READER)  # fmt: skip
        if cache.get_cached_project_nb(rec.pk) is None:
            stale.append((page, rec))
    if not stale:
        _write_manifest(pages, [])
        print("execute_book: every page is cached")
        return 0
    stale.sort(key=lambda pr: -_weight(pr[0]))
    print(f"execute_book: executing {len(stale)} page(s), {jobs} at a time", flush=True)
    t0 = time.perf_counter()
    work = [ProcessData(rec.pk, rec.uri, cache, timeout, False) for _, rec in stale]
    failed = []
    with multiprocessing.get_context("spawn").Pool(jobs) as pool:
        for code, uri in pool.imap_unordered(ExecutionWorkerLocalMProc(), work, chunksize=1):
            name = Path(uri).relative_to(ROOT)
            print(f"  [{time.perf_counter() - t0:5.0f} s] {name}: "
                  f"{'done' if code == 0 else 'FAILED (the build will run it again)'}",
                  flush=True)  # fmt: skip
            if code:
                failed.append(Path(uri))
    print(f"execute_book: {len(stale) - len(failed)} of {len(stale)} page(s) in "
          f"{time.perf_counter() - t0:.0f} s", flush=True)  # fmt: skip
    _write_manifest(pages, failed)
    return 0


def _write_manifest(pages, failed) -> None:
    bad = {Path(f).resolve() for f in failed}
    entries = {str(p): _stat(p) for p in pages if p.resolve() not in bad}
    MANIFEST.write_text(json.dumps(entries, indent=0), encoding="utf-8")


if __name__ == "__main__":
    sys.exit(main())
