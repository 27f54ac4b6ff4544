"""Benchmark: the book's cached rebuild against its full build (issue 21, items 3 and 5).

In a scratch copy of the repository (the files git knows, no ``_build``), with the
cached execution of ``make book`` (``BOOK_FORCE=0``, whatever ``CI`` says):

    (a) the full build from scratch: every page executed, the cache filled;
    (b) one sentence of one chapter edited, rebuilt: no page executed (the page's
        code is unchanged, its outputs come from the cache), that page re-rendered;
    (c) one code cell of that chapter edited (a comment added), rebuilt: that page
        alone executed;
    (d) with ``--package``: one file of ``pendulum/`` edited (a comment added),
        rebuilt: every page executed again (the cache is keyed on the package).

It prints each time, the ratios (b)/(a) and (c)/(a), the pages each build executed
(from the build log), and the load average. It fails only if a build fails or a
rebuild executes other pages than it should (the cache's keying is broken), never on
timing. Goals (issue 21): (a) <= 60 s on a quiet machine, (c) <= 20 s.

The full build takes minutes, so under ``CI=true`` this benchmark is skipped unless
``PENDULUM_BENCH_BOOK=1`` (CI builds the book already, with ``make book-force``).

Run: python benchmarks/bench_book.py [--page book/02_lagrangian.md] [--package] [--keep]
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The chapter edited (a chapter of middling cost) and the package file edited in (d).
PAGE = "book/02_lagrangian.md"
PACKAGE_FILE = "pendulum/labels.py"
SENTENCE = " This sentence was added by the book benchmark."
CODE_COMMENT = "# this comment was added by benchmarks/bench_book.py"
#: make book's command (scripts/build_book.py: jupyter-book without a start-up stall).
BUILD = [sys.executable, "scripts/build_book.py", "build", ".", "-W", "-n", "--keep-going"]
EXECUTED = re.compile(r"(\S+): Executed notebook in ([\d.]+) seconds")


def load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def scratch_copy(dest: Path) -> None:
    """Copy the files git knows (tracked, and untracked ones not ignored) to ``dest``."""
    files = subprocess.run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT, check=True, capture_output=True,
    ).stdout.decode().split("\0")  # fmt: skip
    for name in filter(None, files):
        src = ROOT / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)


def build(repo: Path, label: str) -> tuple[float, dict[str, float]]:
    """Build the book in ``repo``; seconds and the pages executed (name -> seconds)."""
    env = dict(os.environ, PYTHONPATH=str(repo), MPLBACKEND="Agg", BOOK_FORCE="0")
    log = repo / f"bench-{label}.log"
    t0 = time.perf_counter()
    with log.open("w") as out:
        proc = subprocess.run(BUILD, cwd=repo, env=env, stdout=out, stderr=subprocess.STDOUT)
    secs = time.perf_counter() - t0
    text = log.read_text(errors="replace")
    if proc.returncode:
        print(text[-4000:])
        raise SystemExit(f"bench_book: build ({label}) failed (exit {proc.returncode}); log {log}")
    return secs, {
        Path(m[1]).relative_to(repo).as_posix(): float(m[2]) for m in EXECUTED.finditer(text)
    }


def edit_sentence(path: Path) -> None:
    """Append a sentence to the first line of prose after the page's title."""
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    fence, titled = False, False
    for i, line in enumerate(lines):
        if line.startswith("```"):
            fence = not fence
        elif not fence and line.startswith("# "):
            titled = True
        elif not fence and titled and re.match(r"[A-Za-z]", line) and line.rstrip().endswith("."):
            lines[i] = line.rstrip("\n") + SENTENCE + "\n"
            path.write_text("".join(lines), encoding="utf-8")
            return
    raise SystemExit(f"bench_book: no line of prose to edit in {path}")


def edit_code(path: Path) -> None:
    """Add a comment as the last line of the page's first code cell."""
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    start = next(i for i, ln in enumerate(lines) if ln.startswith("```{code-cell}"))
    end = next(i for i in range(start + 1, len(lines)) if lines[i].startswith("```"))
    lines.insert(end, CODE_COMMENT + "\n")
    path.write_text("".join(lines), encoding="utf-8")


def _pages(executed: dict[str, float]) -> str:
    if not executed:
        return "none"
    return ", ".join(f"{Path(p).stem} {s:.0f} s" for p, s in executed.items())


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--page", default=PAGE, help=f"the chapter edited (default {PAGE})")
    ap.add_argument("--package", action="store_true",
                    help=f"also time a rebuild after editing {PACKAGE_FILE} (minutes)")  # fmt: skip
    ap.add_argument("--keep", action="store_true", help="keep the scratch copy")
    args = ap.parse_args(argv)
    if os.environ.get("CI") in ("true", "1") and os.environ.get("PENDULUM_BENCH_BOOK") != "1":
        print("book rebuild: skipped under CI (set PENDULUM_BENCH_BOOK=1 to run it: it builds")
        print("    the book from scratch, minutes; CI's own make book-force is timed in .ci/run)")
        return
    print(f"cpus {os.cpu_count()}, load average {load()}")
    scratch = Path(tempfile.mkdtemp(prefix="bench-book-"))
    try:
        scratch_copy(scratch)
        page = scratch / args.page
        print(f"scratch copy: {scratch}")

        full, ex_full = build(scratch, "full")
        print(f"(a) full build from scratch: {full:.1f} s; {len(ex_full)} pages executed "
              f"({sum(ex_full.values()):.0f} s in kernels)")  # fmt: skip
        print("    " + _pages(dict(sorted(ex_full.items(), key=lambda kv: -kv[1]))))

        edit_sentence(page)
        prose, ex_prose = build(scratch, "prose")
        html = (scratch / "_build" / "html" / args.page).with_suffix(".html")
        assert SENTENCE.strip() in html.read_text(encoding="utf-8"), "the edit is not on the page"
        print(f"(b) one sentence of {page.name} edited: {prose:.1f} s; pages executed: "
              f"{_pages(ex_prose)}; ratio (b)/(a) = {prose / full:.2f}")  # fmt: skip

        edit_code(page)
        code, ex_code = build(scratch, "code")
        print(f"(c) one code cell of {page.name} edited: {code:.1f} s; pages executed: "
              f"{_pages(ex_code)}; ratio (c)/(a) = {code / full:.2f}")  # fmt: skip

        problems = []
        if ex_prose:
            problems.append(f"(b) executed {sorted(ex_prose)}: a prose edit should execute none")
        if sorted(ex_code) != [args.page]:
            problems.append(f"(c) executed {sorted(ex_code)}, not only {args.page}")
        if args.package:
            with (scratch / PACKAGE_FILE).open("a", encoding="utf-8") as f:
                f.write("\n" + CODE_COMMENT + "\n")
            pkg, ex_pkg = build(scratch, "package")
            print(f"(d) {PACKAGE_FILE} edited: {pkg:.1f} s; {len(ex_pkg)} pages executed "
                  f"(of {len(ex_full)}); ratio (d)/(a) = {pkg / full:.2f}")  # fmt: skip
            if sorted(ex_pkg) != sorted(ex_full):
                missing = sorted(set(ex_full) - set(ex_pkg))
                problems.append(f"(d) a package edit left pages unexecuted: {missing}")
        print(f"goals: (a) <= 60 s on a quiet machine, (c) <= 20 s; load average now {load()}")
        if problems:
            raise SystemExit("bench_book: the cache is keyed wrongly:\n  " + "\n  ".join(problems))
    finally:
        if args.keep:
            print(f"scratch copy kept: {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
