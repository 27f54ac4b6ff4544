"""Cached execution of the book's pages, keyed on each page's code and on the package.

``_config.yml`` asks myst-nb for ``execute_notebooks: cache``: a page is executed only
when no record of the jupyter cache matches its code cells (jupyter-cache hashes their
sources and the kernel), otherwise its outputs come from the cache. This extension
adds the two things the book needs on top of that:

- **The package is part of the key.** Every page imports ``pendulum``, so its outputs
  depend on the package as much as on its own code. The cache lives in
  ``_build/.jupyter_cache/<key>/``, where ``<key>`` hashes every file under
  ``pendulum/`` (code and shipped data) and the lock files (``pyproject.toml``,
  ``requirements*.txt``): a change in any of them opens an empty cache, and since
  ``nb_execution_cache_path`` is a Sphinx setting of the environment, Sphinx reads every
  page again, so every page is executed again. Editing one page re-reads only that
  page; it is executed again only if its code changed (a prose edit reuses its outputs).
  Older caches are removed, the :data:`KEEP` most recently used excepted (switching
  between two branches reuses both).
- **The executed notebooks carry their outputs.** myst-nb 1.x writes
  ``_build/jupyter_execute/<page>.ipynb`` from the notebook it parsed, and on a cache
  hit the outputs went into a merged copy, not into that notebook: the file was written
  without outputs (the HTML checks, which read those files, then failed). Once a page is
  read (``doctree-read``), its executed notebook is written again with the cached
  outputs merged in, through jupyter-cache's own matching (for a page executed just
  now, these are the outputs of that execution).

``BOOK_FORCE=1`` in the environment (``make book-force``; ``make book`` under
``CI=true``) executes every page instead (``force``), without the cache, as CI does.

A build that warned keeps no saved Sphinx environment (``environment.pickle``), so the
next build reads every page again and repeats the warning instead of passing because
the page that warned was not read again (the outputs still come from the cache).
"""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

import nbformat
from sphinx.util import logging

LOGGER = logging.getLogger(__name__)

#: Files, relative to the repository root, whose content is part of every page's key.
KEY_FOLDERS = ("pendulum",)
KEY_FILES = ("pyproject.toml", "requirements.txt", "requirements-dev.txt")
#: Caches kept in ``_build/.jupyter_cache`` (the current one and the most recent others).
KEEP = 3
SKIP_PARTS = {"__pycache__", ".ipynb_checkpoints"}


def package_key(root: str | os.PathLike) -> str:
    """A hash of the package's files and the lock files under ``root`` (16 hex digits)."""
    root = Path(root)
    h = hashlib.sha256()
    files = [root / f for f in KEY_FILES if (root / f).is_file()]
    for folder in KEY_FOLDERS:
        files += [
            p
            for p in (root / folder).rglob("*")
            if p.is_file() and not SKIP_PARTS.intersection(p.parts) and p.suffix != ".pyc"
        ]
    for p in sorted(files, key=lambda p: p.relative_to(root).as_posix()):
        h.update(p.relative_to(root).as_posix().encode() + b"\0")
        h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()[:16]


def forced() -> bool:
    return os.environ.get("BOOK_FORCE", "") not in ("", "0")


def _config_inited(app, config) -> None:
    if forced():
        config.nb_execution_mode = "force"
        LOGGER.info("exec_cache: BOOK_FORCE is set: every page is executed (force)")
        return
    if config.nb_execution_mode != "cache" or config.nb_execution_cache_path:
        return
    caches = Path(app.outdir).parent / ".jupyter_cache"
    key = package_key(app.srcdir)
    here = caches / key
    here.mkdir(parents=True, exist_ok=True)
    os.utime(here)
    config.nb_execution_cache_path = str(here.resolve())
    old = sorted(
        (p for p in caches.iterdir() if p.is_dir() and p != here),
        key=lambda p: p.stat().st_mtime,
        reverse=True,
    )
    for p in old[KEEP - 1 :]:
        shutil.rmtree(p, ignore_errors=True)
    LOGGER.info(f"exec_cache: package key {key} (cache {here})")


def _doctree_read(app, doctree) -> None:
    """Write the page's executed notebook again, with the cached outputs merged in."""
    cfg = getattr(app.env, "mystnb_config", None)
    if cfg is None or cfg.execution_mode != "cache":
        return
    ipynb = Path(cfg.output_folder, *f"{app.env.docname}.ipynb".split("/"))
    if not ipynb.is_file():
        return
    nb = nbformat.read(ipynb, as_version=4)
    if not any(c.cell_type == "code" for c in nb.cells):
        return
    from jupyter_cache import get_cache

    try:
        _, merged = get_cache(cfg.execution_cache_path).merge_match_into_notebook(nb)
    except KeyError:
        return  # not in the cache: the page did not execute (its error is reported)
    ipynb.write_text(nbformat.writes(merged), encoding="utf-8")


def _build_finished(app, exception) -> None:
    if exception is None and not getattr(app, "_warncount", 0):
        return
    from sphinx.application import ENV_PICKLE_FILENAME

    pickle = Path(app.doctreedir) / ENV_PICKLE_FILENAME
    if pickle.is_file():
        pickle.unlink()
        LOGGER.info("exec_cache: the build warned or failed: the next build reads every page")


def setup(app):
    app.connect("config-inited", _config_inited, priority=900)
    app.connect("doctree-read", _doctree_read)
    app.connect("build-finished", _build_finished)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
