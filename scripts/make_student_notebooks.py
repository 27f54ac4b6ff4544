#!/usr/bin/env python3
"""Write student copies of the exercise notebooks: solutions out, stubs in.

The instructor notebooks in ``book/exercises/`` hold the solutions. In a code
cell, a solution sits between two marker lines::

    def energy(x, y, vx, vy, kappa):
        # --- solution: E = T + V with T and V read off the Lagrangian ---
        ...
        # --- end solution ---

In the student copy the lines from the first marker to the second, both
included, become one line at the marker's indentation::

        raise NotImplementedError("Exercise 1.2: E = T + V with T and V ...")

The text after ``solution:`` is the hint; without one (``# --- solution ---``)
the message says "complete this code". The exercise's number comes from the
last markdown heading before the cell that names one (``### Exercise 1.2``).

A whole cell tagged ``solution`` is replaced too: a code cell keeps its leading
comment lines and gets the stub; a markdown cell (a written answer) becomes an
"Your answer" placeholder tagged ``answer``. Stubbed code cells are tagged
``exercise``, so that tests can find them.

Every output is cleared and every execution count removed in the student copy:
outputs after an exercise would give away its result, and students run the
notebook themselves. The book's folding (the tags ``hide-cell``, ``hide-input``,
``hide-output`` and their ``mystnb`` prompts) is dropped, and so are cells tagged
``remove-cell`` (the book's hidden guards). The script checks its own output and
fails (exit status 1) if a marker or a line of solution code is left.

The markdown reads as plain Jupyter markdown: MyST roles become words or links
(``{numref}`` a figure of the notebook becomes "the figure below"/"above",
``{cite:p}`` an author–year citation from ``book/references.bib``, ``{doc}`` a
link), and links to the book's chapters (``../05_multiscale.md``) lead to the
built book's pages, at ``html.baseurl`` of ``_config.yml`` or, where that is
empty, at the GitHub Pages address of ``repository.url`` (:func:`book_url`).
Links to the other notebooks stay relative: their student copies lie beside.

The student copy starts with a note and a code cell (tagged ``install``) that
installs the course's package (distribution ``asymmetric-pendulum-course``) with pip
where it is not installed (Colab, a downloaded copy): this release's tag
(``v`` + the version in ``pyproject.toml``) of the repository ``repository.url`` of the
book's ``_config.yml`` (the one place the repository's address is written, used by the
launch buttons too), constrained by that tag's reader lock ``requirements.txt``. Where a
different package called ``pendulum`` is importable, it stops with one sentence and
the fix instead.

The book's build makes the same copies (``book/_ext/student_copies.py`` calls
:func:`build`) and offers them for download on each exercise page; the
committed copies in ``book/exercises/student/`` (``make exercises``) are what
the launch buttons open, and ``tests/test_student_notebooks.py`` checks that
they are current.

Usage::

    python scripts/make_student_notebooks.py [SRC ...] [-o DST] [--config _config.yml]
    python scripts/make_student_notebooks.py book/exercises book/exercises/student

SRC are notebooks or folders of notebooks (default ``book/exercises``); DST is
the output folder (default ``_build/student``). Without ``-o``, the last of two
or more positional arguments is DST unless it is a notebook.
"""

from __future__ import annotations

import argparse
import copy
import json
import re
import sys
from pathlib import Path

import nbformat

START = re.compile(r"^(?P<indent>[ \t]*)# --- solution(?::[ \t]*(?P<hint>.*?))?[ \t]*---[ \t]*$")
END = re.compile(r"^[ \t]*# --- end solution ---[ \t]*$")
HEADING = re.compile(r"^#+[ \t]+Exercise[ \t]+(?P<label>\d+(?:\.\d+)*)", re.MULTILINE)
MARKER_TEXT = ("# --- solution", "# --- end solution")
NOTE = (
    "> **Student copy.** Made by `scripts/make_student_notebooks.py` from the instructor "
    "notebook. Replace each `raise NotImplementedError(...)` (or `...`) by your code, run "
    "the cell, then run the check below it: `exercises.check` prints a ✓ line for a right "
    "answer and otherwise says what looks wrong."
)
ANSWER = "*Your answer:* …"

DEFAULT_SRC = Path("book/exercises")
DEFAULT_DST = Path("_build/student")
DEFAULT_CONFIG = Path(__file__).resolve().parents[1] / "_config.yml"
INSTALL = """\
# Colab, Binder, a downloaded copy: install the course's package if it is not installed.
# Its import name is `pendulum`, its distribution {dist}. A different
# package called `pendulum` (a date-time library on PyPI) is not it: see the message.
import importlib.metadata
import importlib.util
import pathlib
import subprocess
import sys

try:
    importlib.metadata.distribution({dist_q})
except importlib.metadata.PackageNotFoundError:
    spec = importlib.util.find_spec("pendulum")
    here = pathlib.Path(spec.origin).parent if spec and spec.origin else None
    if here is not None and not (here / "lagrangian.py").is_file():
        raise SystemExit(
            f"The `pendulum` found here ({{here}}) is another package (the date-time library "
            "of the same name), not the course's: run `pip uninstall -y pendulum` in a terminal, "
            "restart the kernel and run this cell again."
        ) from None
    if here is None:
        package = {package}
        lock = {lock}
        pip = [sys.executable, "-m", "pip", "install", "--quiet", "--constraint", lock]
        subprocess.check_call([*pip, package])"""
LINE_LENGTH = 100  # the project's ruff line length: the copies pass `ruff format --check`


def repository_url(config: Path | str = DEFAULT_CONFIG) -> tuple[str, str]:
    """``(url, branch)`` of the course's repository, from the book's ``_config.yml``."""
    import yaml

    with open(config, encoding="utf-8") as fh:
        repo = (yaml.safe_load(fh) or {}).get("repository") or {}
    url = str(repo.get("url", "")).strip().rstrip("/")
    if not url.startswith("https://"):
        raise ValueError(f"repository.url in {config} must be an https URL, got {url!r}")
    return url, str(repo.get("branch", "main")).strip() or "main"


#: The distribution name of the course's package (the import name stays ``pendulum``).
DISTRIBUTION = "asymmetric-pendulum-course"


DEFAULT_PYPROJECT = DEFAULT_CONFIG.with_name("pyproject.toml")


def release_ref(pyproject: Path | str = DEFAULT_PYPROJECT) -> str:
    """The git tag of this release, ``v`` + the package version in ``pyproject.toml``."""
    import tomllib

    with open(pyproject, "rb") as fh:
        return "v" + tomllib.load(fh)["project"]["version"]


def lock_url(url: str, ref: str) -> str:
    """Where the reader lock ``requirements.txt`` of ``ref`` can be downloaded from."""
    host, _, path = url.removeprefix("https://").partition("/")
    if host == "github.com":
        return f"https://raw.githubusercontent.com/{path}/{ref}/requirements.txt"
    return f"{url}/raw/{ref}/requirements.txt"  # GitLab, Gitea and Forgejo lay it out so


def install_cell(url: str, ref: str):
    """The first code cell of a student copy: installs the package when it is missing.

    It installs the release ``ref`` (a tag, not a moving branch) of the repository at
    ``url`` with the ``fast`` extra, constrained by that release's reader lock; it does
    nothing where the course's package is installed, and stops with one sentence and the
    fix where another package called ``pendulum`` would shadow it.
    """
    package = f"{DISTRIBUTION}[fast] @ git+{url}@{ref}"
    source = INSTALL.format(
        dist=DISTRIBUTION,
        dist_q=json.dumps(DISTRIBUTION),
        package=json.dumps(package),
        lock=json.dumps(lock_url(url, ref)),
    )
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["tags"] = ["install"]
    return cell


def book_url(config: Path | str = DEFAULT_CONFIG) -> str:
    """The built book's address, ending in ``/``: ``html.baseurl`` of ``_config.yml``, or the
    GitHub Pages address of ``repository.url`` (``https://github.com/OWNER/REPO`` is served
    at ``https://OWNER.github.io/REPO/``)."""
    import yaml

    with open(config, encoding="utf-8") as fh:
        cfg = yaml.safe_load(fh) or {}
    base = str((cfg.get("html") or {}).get("baseurl") or "").strip()
    if not base:
        url = str((cfg.get("repository") or {}).get("url", "")).strip().rstrip("/")
        m = re.fullmatch(r"https://github\.com/([^/]+)/([^/]+?)(?:\.git)?", url)
        if not m:
            raise ValueError(
                f"html.baseurl in {config} is empty and repository.url is not a GitHub "
                f"repository (https://github.com/OWNER/REPO), got {url!r}: set html.baseurl"
            )
        base = f"https://{m[1].lower()}.github.io/{m[2]}/"
    return base.rstrip("/") + "/"


ROLE = re.compile(r"\{(?P<role>[a-z]+(?::[a-z]+)?)\}`(?P<arg>[^`]*)`")
LINK = re.compile(r"\]\((?P<target>[^)\s]+)\)")
FOLDING = ("hide-cell", "hide-input", "hide-output")


def _citations(bib: Path) -> dict[str, tuple[str, str]]:
    """``{key: (authors, year)}`` from a BibTeX file: "Nayfeh and Mook", "1995"."""
    out = {}
    if not bib.is_file():
        return out
    for m in re.finditer(r"@\w+\{([^,\s]+),(.*?)\n\}", bib.read_text(encoding="utf-8"), re.S):
        body = m.group(2)
        author = re.search(r"\bauthor\s*=\s*\{(.*)\},?\s*$", body, re.M)
        year = re.search(r"\byear\s*=\s*\{?(\d{4})", body)
        names = [a.split(",")[0].strip(" {}") for a in (author[1] if author else "").split(" and ")]
        names = [n for n in names if n]
        who = names[0] if len(names) == 1 else (
            f"{names[0]} and {names[1]}" if len(names) == 2 else f"{names[0]} et al."
        ) if names else m.group(1)  # fmt: skip
        out[m.group(1)] = (who, year[1] if year else "n.d.")
    return out


def _labels_of_figures(nb) -> dict[str, int]:
    """``{label: cell index}`` of the figures the notebook's cells make."""
    out = {}
    for i, cell in enumerate(nb.cells):
        name = (cell.metadata.get("mystnb", {}).get("figure") or {}).get("name")
        if name:
            out[name] = i
    return out


def plain_markdown(text: str, *, here: int, figures: dict[str, int], book: str,
                   page: str = "book/exercises/", bib: dict | None = None) -> str:  # fmt: skip
    """MyST markdown of cell ``here`` as plain (Jupyter) markdown; see the module docstring.

    ``book`` is the built book's address (:func:`book_url`), ``page`` the folder of the
    notebook inside the book (for relative links), ``bib`` from :func:`_citations`.
    """
    bib = bib or {}

    def html_of(target: str) -> str:
        path, _, anchor = target.partition("#")
        parts = []
        for piece in (page.rstrip("/") + "/" + path).split("/"):
            if piece == "..":
                parts.pop()
            elif piece not in ("", "."):
                parts.append(piece)
        stem = "/".join(parts).removesuffix(".md").removesuffix(".ipynb")
        return f"{book}{stem}.html" + (f"#{anchor}" if anchor else "")

    def role(m) -> str:
        name, arg = m["role"], m["arg"]
        text, _, target = arg.partition("<")
        text, target = text.strip(), target.rstrip(">").strip()
        if name in ("numref", "ref", "eq"):
            label = target or text
            if label in figures:
                words = "the figure " + ("below" if figures[label] > here else "above")
                before = m.string[: m.start()].rstrip(" ")
                return words.capitalize() if not before or before[-1] in ".!?\n" else words
            return text if target else f"[{label}]({book}search.html?q={label})"
        if name.startswith("cite"):
            keys = [k.strip() for k in arg.split(",")]
            found = [bib.get(k, (k, "")) for k in keys]
            if name == "cite:t":
                return "; ".join(f"{w} ({y})" for w, y in found)
            return "(" + "; ".join(f"{w}, {y}" if y else w for w, y in found) + ")"
        if name == "doc":
            return f"[{text or target}]({html_of((target or text) + '.md')})"
        if name == "math":
            return f"${arg}$"
        return text or arg

    def link(m) -> str:
        target = m["target"]
        if "://" in target or target.startswith(("#", "mailto:")):
            return m.group(0)
        path = target.partition("#")[0]
        if path.endswith(".ipynb") and "/" not in path:
            return m.group(0)  # a sibling notebook: its student copy lies beside this one
        if path.endswith((".md", ".ipynb")):
            return f"]({html_of(target)})"
        return m.group(0)

    return LINK.sub(link, ROLE.sub(role, text))


class MarkerError(ValueError):
    """Solution markers that do not pair up."""


def _message(label: str | None, hint: str | None) -> str:
    head = f"Exercise {label}" if label else "Exercise"
    text = hint.strip() if hint and hint.strip() else "complete this code"
    return f"{head}: {text}"


def _literal(text: str) -> str:
    """A string literal as ruff format writes it: double quotes unless the text has some."""
    if '"' in text and "'" not in text:
        return "'" + text.replace("\\", "\\\\") + "'"
    return json.dumps(text, ensure_ascii=False)


def _stub(indent: str, label: str | None, hint: str | None) -> str:
    """``raise NotImplementedError("Exercise 4.2: hint")``, wrapped as ruff format would."""
    text = _literal(_message(label, hint))
    line = f"{indent}raise NotImplementedError({text})"
    if len(line) <= LINE_LENGTH:
        return line
    return f"{indent}raise NotImplementedError(\n{indent}    {text}\n{indent})"


def strip_markers(source: str, label: str | None, where: str = "cell") -> tuple[str, list[str]]:
    """Replace every marked solution block in ``source`` by a stub.

    Returns the new source and the removed solution lines (markers excluded).
    Raises :class:`MarkerError` for an unpaired or nested marker.
    """
    out, removed = [], []
    inside = None  # (indent, hint) while in a block
    for n, line in enumerate(source.splitlines(), 1):
        start, end = START.match(line), END.match(line)
        if start:
            if inside is not None:
                raise MarkerError(f"{where}, line {n}: '# --- solution' inside another solution")
            inside = (start["indent"], start["hint"])
            out.append(_stub(inside[0], label, inside[1]))
        elif end:
            if inside is None:
                raise MarkerError(f"{where}, line {n}: '# --- end solution ---' without a start")
            inside = None
        elif inside is not None:
            removed.append(line)
        elif any(m in line for m in MARKER_TEXT):
            raise MarkerError(f"{where}, line {n}: malformed solution marker: {line.strip()!r}")
        else:
            out.append(line)
    if inside is not None:
        raise MarkerError(f"{where}: '# --- solution' without '# --- end solution ---'")
    return "\n".join(out), removed


def _tags(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def _set_tags(cell, tags: list[str]) -> None:
    if tags:
        cell.metadata["tags"] = tags
    else:
        cell.metadata.pop("tags", None)


def make_student_notebook(
    nb,
    name: str = "notebook",
    repository: tuple[str, str] | None = None,
    *,
    book: str | None = None,
    bib: dict | None = None,
):
    """The student copy of an instructor notebook.

    ``repository`` is ``(url, ref)`` for the install cell; default: the URL from
    ``_config.yml`` (:func:`repository_url`) and this release's tag
    (:func:`release_ref`). ``book`` is the built book's address for links (default
    :func:`book_url`), ``bib`` the citations (default: from ``book/references.bib``).
    Returns ``(student_nb, removed_lines, n_stubs)``; the input is not changed.
    """
    url, ref = repository if repository is not None else (repository_url()[0], release_ref())
    nb = _for_jupyter(copy.deepcopy(nb), book, bib)
    label = None
    removed: list[str] = []
    n_stubs = 0
    for i, cell in enumerate(nb.cells):
        where = f"{name}: cell {i}"
        tags = _tags(cell)
        if cell.cell_type == "markdown":
            if "solution" in tags:
                removed.extend(cell.source.splitlines())
                cell.source = ANSWER
                _set_tags(cell, [t for t in tags if t != "solution"] + ["answer"])
            else:
                found = HEADING.findall(cell.source)
                label = found[-1] if found else label
            continue
        if cell.cell_type != "code":
            continue
        if "solution" in tags:
            lines = cell.source.splitlines()
            keep = []
            for line in lines:
                if not line.startswith("#") or any(m in line for m in MARKER_TEXT):
                    break
                keep.append(line)
            removed.extend(lines[len(keep) :])
            cell.source = "\n".join([*keep, _stub("", label, None)])
            stubbed = True
            tags = [t for t in tags if t != "solution"]
        else:
            before = cell.source
            cell.source, gone = strip_markers(before, label, where)
            removed.extend(gone)
            stubbed = cell.source != "\n".join(before.splitlines())
        if stubbed:
            n_stubs += 1
            tags = [*tags, "exercise"] if "exercise" not in tags else tags
        _set_tags(cell, tags)
        cell.outputs = []
        cell.execution_count = None
        cell.metadata.pop("execution", None)
    at = 1 if nb.cells else 0
    note, install = nbformat.v4.new_markdown_cell(NOTE), install_cell(url, ref)
    note.id, install.id = "student-copy-note", "install-package"  # fixed: stable diffs
    nb.cells[at:at] = [note, install]
    return nb, removed, n_stubs


def _for_jupyter(nb, book: str | None, bib: dict | None):
    """Drop the book's hidden cells and folding; MyST markdown as plain markdown."""
    book = book if book is not None else book_url()
    if bib is None:
        bib = _citations(DEFAULT_CONFIG.parent / "book" / "references.bib")
    nb.cells = [c for c in nb.cells if "remove-cell" not in _tags(c)]
    figures = _labels_of_figures(nb)
    for i, cell in enumerate(nb.cells):
        _set_tags(cell, [t for t in _tags(cell) if t not in FOLDING])
        mystnb = cell.metadata.get("mystnb")
        if isinstance(mystnb, dict):
            for key in ("code_prompt_show", "code_prompt_hide"):
                mystnb.pop(key, None)
            if not mystnb:
                cell.metadata.pop("mystnb")
        if cell.cell_type == "markdown":
            cell.source = plain_markdown(cell.source, here=i, figures=figures, book=book, bib=bib)
    return nb


def _code(line: str) -> str:
    return line.split("#", 1)[0].strip()


def leaks(student, removed: list[str], instructor=None) -> list[str]:
    """Markers, or lines of solution code, still present in a student notebook.

    A removed line counts if its code (comment stripped) has 12 characters or
    more and it is not also a line of the instructor notebook outside the
    solutions (a check cell may repeat a call).
    """
    text = "\n".join(c.source for c in student.cells)
    found = [m for m in MARKER_TEXT if m in text]
    lines = {line.strip() for c in student.cells for line in c.source.splitlines()}
    shared: set[str] = set()
    if instructor is not None:
        for c in instructor.cells:
            src = c.source
            if "solution" in _tags(c):
                continue
            if c.cell_type == "code":
                src, _ = strip_markers(src, None)
            shared.update(line.strip() for line in src.splitlines())
    for line in removed:
        s = line.strip()
        if len(_code(s)) >= 12 and s in lines and s not in shared:
            found.append(s)
    return found


def _notebooks(sources: list[Path]) -> list[Path]:
    out = []
    for src in sources:
        if src.is_dir():
            out.extend(sorted(p for p in src.glob("*.ipynb") if not p.name.startswith(".")))
        elif src.suffix == ".ipynb" and src.is_file():
            out.append(src)
        else:
            raise SystemExit(f"make_student_notebooks: no notebook or folder at {src}")
    if not out:
        raise SystemExit(
            f"make_student_notebooks: no .ipynb files in {', '.join(map(str, sources))}"
        )
    return out


def build(sources, dst, *, config: Path | str = DEFAULT_CONFIG, log=print) -> int:
    """Write the student copy of every notebook in ``sources`` into ``dst``.

    Returns 0, or 1 if a notebook has broken markers or leaks a solution (that
    notebook is then not written; the message goes to ``log``).
    """
    repository = (repository_url(config)[0], release_ref(Path(config).with_name("pyproject.toml")))
    book = book_url(config)
    bib = _citations(Path(config).resolve().parent / "book" / "references.bib")
    dst = Path(dst)
    dst.mkdir(parents=True, exist_ok=True)
    status = 0
    for path in _notebooks([Path(s) for s in sources]):
        nb = nbformat.read(path, as_version=4)
        try:
            student, removed, n = make_student_notebook(
                nb, path.name, repository, book=book, bib=bib
            )
        except MarkerError as exc:
            log(f"make_student_notebooks: {exc}")
            status = 1
            continue
        bad = leaks(student, removed, nb)
        if bad:
            log(f"make_student_notebooks: {path}: solution left: {bad}")
            status = 1
            continue
        nbformat.validate(student)
        out = dst / path.name
        nbformat.write(student, out)
        log(f"{out}: {n} exercise cell(s) stubbed")
    return status


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths", nargs="*", type=Path, help="notebooks or folders, then DST")
    parser.add_argument("-o", "--output", type=Path, default=None, help="output folder")
    parser.add_argument(
        "--config", type=Path, default=DEFAULT_CONFIG, help="the book's _config.yml (repository)"
    )
    args = parser.parse_args(argv)
    paths, dst = list(args.paths), args.output
    if dst is None and len(paths) >= 2 and paths[-1].suffix != ".ipynb":
        dst = paths.pop()
    dst = dst or DEFAULT_DST
    sources = paths or [DEFAULT_SRC]

    def log(message):
        stream = sys.stderr if message.startswith("make_student_notebooks:") else sys.stdout
        print(message, file=stream)

    return build(sources, dst, config=args.config, log=log)


if __name__ == "__main__":
    sys.exit(main())
