"""Write pendulum/data/precomputed.json: the long numerics of chapter 7 and section 7.1.

Runs the code cells of book/07_beyond.md and book/07b_one_order_further.md, in
order, in one IPython shell, with the lookups of :mod:`pendulum.precomputed` off
(every result is computed fresh), and stores every result those pages asked for:
the near-resonance sweep (studies.sweep), the precession rates
(surfaces.precession_rates) and the high-accuracy periods
(studies.measured_period). The pages then read them instead of recomputing
them on every build; tests/test_precomputed.py checks that the file is current.

Run it after a change that moves these numbers (an integrator, the NAFF engine,
the record-length policy, a chapter's parameters), with heyoka installed (the
stored results are keyed on the backend; the scipy fallback computes its own):

    PYTHONPATH=. MPLBACKEND=Agg python scripts/make_precomputed.py
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGES = ("book/07_beyond.md", "book/07b_one_order_further.md")
OUT = ROOT / "pendulum" / "data" / "precomputed.json"


def run_page(shell, page: Path) -> None:
    import jupytext

    nb = jupytext.read(page)
    cwd = os.getcwd()
    os.chdir(page.parent)  # as the book runs it
    try:
        for cell in nb.cells:
            tags = cell.metadata.get("tags", [])
            if cell.cell_type == "code" and "skip-execution" not in tags:
                result = shell.run_cell(cell.source, silent=True)
                if not result.success and "raises-exception" not in tags:
                    raise SystemExit(f"{page.name}: a cell failed: {result.error_in_exec!r}")
    finally:
        os.chdir(cwd)


def main() -> None:
    os.environ.setdefault("MPLBACKEND", "Agg")
    sys.path.insert(0, str(ROOT))
    from IPython.core.interactiveshell import InteractiveShell

    import pendulum
    from pendulum import precomputed

    if "heyoka" not in pendulum.available_backends():
        raise SystemExit("heyoka is not importable: the book's results are heyoka's; install it")
    shell = InteractiveShell.instance()
    t0 = time.perf_counter()
    with precomputed.recording() as entries:
        for page in PAGES:
            run_page(shell, ROOT / page)
    text = json.dumps(
        {
            "about": "written by scripts/make_precomputed.py; see pendulum/precomputed.py",
            "entries": {kind: dict(sorted(v.items())) for kind, v in sorted(entries.items())},
        },
        indent=1,
        sort_keys=False,
    )
    OUT.write_text(text + "\n", encoding="utf-8")
    counts = ", ".join(f"{len(v)} {kind}" for kind, v in sorted(entries.items()))
    print(f"wrote {OUT.relative_to(ROOT)} ({counts}) in {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
