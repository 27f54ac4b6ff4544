"""Exercise notebooks: instructor copies run clean; student copies hold stubs only.

The instructor notebooks in ``book/exercises/`` carry their solutions between
``# --- solution ... ---`` and ``# --- end solution ---`` lines (or in cells
tagged ``solution``) and their executed outputs (for ``pytest --nbval``).
``scripts/make_student_notebooks.py`` writes the student copies. Here we check,
independently of the script's own parsing, that no solution code is left in
them, that every stub raises ``NotImplementedError`` and that nothing else
fails when a student copy is run as it is (the instructor notebooks run under
nbval, ``make test-exercises``), that the install cell uses the repository URL of
``_config.yml``, and that the committed copies in ``book/exercises/student/``
(which the launch buttons open) are those the script makes now.
"""

from __future__ import annotations

import importlib.util
import multiprocessing
import os
import re
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
EXERCISES = ROOT / "book" / "exercises"
SCRIPT = ROOT / "scripts" / "make_student_notebooks.py"
COMMITTED = EXERCISES / "student"
NOTEBOOKS = sorted(EXERCISES.glob("*.ipynb"))
NAMES = [p.name for p in NOTEBOOKS]
LEVELS = ("high school", "first-year", "advanced undergraduate")
TIMEOUT = 300  # seconds per cell

# The test's own reading of the markers (not the script's regular expressions).
_START = "# --- solution"
_END = "# --- end solution ---"


def _solution_lines(nb) -> tuple[list[str], set[str]]:
    """Lines inside solutions, and every line outside them."""
    inside, outside = [], set()
    for cell in nb.cells:
        tagged = "solution" in cell.metadata.get("tags", [])
        in_block = False
        for line in cell.source.splitlines():
            s = line.strip()
            if s.startswith(_END):
                in_block = False
            elif s.startswith(_START):
                in_block = True
            elif in_block or tagged:
                inside.append(s)
            else:
                outside.add(s)
    return inside, outside


def _n_blocks(nb) -> int:
    n = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        if "solution" in cell.metadata.get("tags", []):
            n += 1
        elif any(line.strip().startswith(_START) for line in cell.source.splitlines()):
            n += 1
    return n


def _execute(path: str, allow_errors: bool) -> dict:
    """Run a notebook in a fresh kernel of this interpreter; return it as a dict."""
    from nbconvert.preprocessors import ExecutePreprocessor

    # The python3 kernelspec runs "python": make that this interpreter.
    os.environ["PATH"] = os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"]
    nb = nbformat.read(path, as_version=4)
    ep = ExecutePreprocessor(timeout=TIMEOUT, kernel_name="python3", allow_errors=allow_errors)
    ep.preprocess(nb, {"metadata": {"path": str(EXERCISES)}})
    return nb


@pytest.fixture(scope="module")
def student_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("student")
    run = subprocess.run(
        [sys.executable, str(SCRIPT), str(EXERCISES), "-o", str(out)],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert run.returncode == 0, run.stderr
    return out


@pytest.fixture(scope="module")
def executed(student_dir):
    """Every student notebook executed (errors allowed and recorded), two kernels at a time.

    Keys ``("student", name)``. The instructor notebooks are executed by nbval
    (``make test-exercises``), which also compares their outputs.
    """
    jobs = {("student", n): (str(student_dir / n), True) for n in NAMES}
    # "spawn": no fork of a process that holds threads (heyoka, matplotlib).
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        futures = {k: pool.submit(_execute, *args) for k, args in jobs.items()}
        out = {}
        for k, f in futures.items():
            try:
                out[k] = f.result()
            except Exception as exc:  # reported by the test of that notebook
                out[k] = exc
    return out


# --------------------------------------------------------- the instructor copies
def test_there_are_exercise_notebooks():
    """One notebook beside each chapter 1-7, named after it."""
    assert len(NOTEBOOKS) >= 7, NAMES
    assert [n[:2] for n in NAMES[:7]] == [f"0{i}" for i in range(1, 8)], NAMES


@pytest.mark.parametrize("name", NAMES)
def test_page_skeleton_and_level(name):
    nb = nbformat.read(EXERCISES / name, as_version=4)
    md = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    assert nb.cells[0].cell_type == "markdown" and nb.cells[0].source.startswith("# ")
    level = re.search(r"\*\*Level: ([^*]+)\*\*", nb.cells[0].source)
    assert level and any(lv in level.group(1) for lv in LEVELS), "mark the level"
    heads = [h.lower() for h in re.findall(r"^## +(.+)$", md, re.MULTILINE)]
    for a, b in [("learning goals", "prerequisites"), ("prerequisites", "summary")]:
        assert a in heads and b in heads and heads.index(a) < heads.index(b), heads
    assert _n_blocks(nb) >= 3, "at least three exercises"
    checks = [c for c in nb.cells if "check" in c.metadata.get("tags", [])]
    assert len(checks) >= 3, "checks"
    for c in checks:
        assert re.search(r'exercises\.check\("\d+\.\d+"', c.source), c.source
    chapter = int(name[:2])
    ids = re.findall(r'exercises\.check\("(\d+)\.\d+"', "\n".join(c.source for c in checks))
    assert ids and all(int(i) == chapter for i in ids), "a notebook's exercises are its chapter's"
    heads = re.findall(r"^### Exercise (\d+)\.(\d+)", md, re.MULTILINE)
    assert all(int(c) == chapter for c, _ in heads), heads
    assert [int(n) for _, n in heads] == sorted(int(n) for _, n in heads), "numbered in order"


@pytest.mark.parametrize("name", NAMES)
def test_committed_outputs_are_complete_and_clean(name):
    """nbval compares against these outputs: all cells executed, in order, no errors."""
    nb = nbformat.read(EXERCISES / name, as_version=4)
    assert nb.metadata["kernelspec"]["name"] == "python3"
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert [c.execution_count for c in code] == list(range(1, len(code) + 1))
    for c in code:
        assert all(o.output_type != "error" for o in c.outputs), c.source[:60]
        assert all(getattr(o, "name", "") != "stderr" for o in c.outputs), c.source[:60]
        text = "".join(
            o.get("text", "") + o.get("data", {}).get("text/plain", "") for o in c.outputs
        )
        assert not re.search(r"0x[0-9a-f]{6,}", text), "memory address in an output"
        assert "execution" not in c.metadata, "timing metadata changes every run"


# ------------------------------------------------------------ the student copies
def test_script_writes_one_copy_per_notebook(student_dir):
    assert sorted(p.name for p in student_dir.glob("*.ipynb")) == NAMES


@pytest.mark.parametrize("name", NAMES)
def test_no_solution_code_left(student_dir, name):
    instructor = nbformat.read(EXERCISES / name, as_version=4)
    student = nbformat.read(student_dir / name, as_version=4)
    text = "\n".join(c.source for c in student.cells)
    assert _START not in text and "end solution" not in text
    inside, outside = _solution_lines(instructor)
    assert inside, "the instructor notebook has solutions"
    student_lines = {line.strip() for line in text.splitlines()}
    for line in inside:
        code = line.split("#", 1)[0].strip()
        if len(code) < 8 or line in outside:  # brackets; or a line repeated in a check
            continue
        assert line not in student_lines, f"solution line left in the student copy: {line}"
    for c in instructor.cells:  # written answers
        if c.cell_type == "markdown" and "solution" in c.metadata.get("tags", []):
            assert c.source not in text


@pytest.mark.parametrize("name", NAMES)
def test_every_exercise_is_a_stub_and_outputs_are_cleared(student_dir, name):
    instructor = nbformat.read(EXERCISES / name, as_version=4)
    student = nbformat.read(student_dir / name, as_version=4)
    stubs = [c for c in student.cells if "exercise" in c.metadata.get("tags", [])]
    assert len(stubs) == _n_blocks(instructor)
    stub = re.compile(r"""raise NotImplementedError\(\s*(["'])Exercise [\d.]+: .+\1\s*\)""")
    for c in stubs:
        assert stub.search(c.source), c.source
    for c in student.cells:
        if c.cell_type == "code":
            assert c.outputs == [] and c.execution_count is None
    # Every cell survives, in order (solutions become stubs or answer placeholders),
    # plus the note and the install cell at the top; the book's hidden guards are dropped.
    kept = [c for c in instructor.cells if "remove-cell" not in c.metadata.get("tags", [])]
    assert len(student.cells) == len(kept) + 2
    assert student.cells[0].source.splitlines()[0] == instructor.cells[0].source.splitlines()[0]
    assert [c.cell_type for c in student.cells[3:]] == [c.cell_type for c in kept[1:]]


def _config_repository():
    import yaml

    repo = yaml.safe_load((ROOT / "_config.yml").read_text())["repository"]
    return repo["url"].rstrip("/"), repo.get("branch", "main")


def _release_tag():
    import tomllib

    return "v" + tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]


@pytest.mark.parametrize("name", NAMES)
def test_install_cell_uses_the_configured_repository(student_dir, name):
    """The first code cell installs this release (a tag, not a branch) of the repository set
    in _config.yml (and only there), by the distribution name, with the reader lock."""
    url, _ = _config_repository()
    student = nbformat.read(student_dir / name, as_version=4)
    first = next(c for c in student.cells if c.cell_type == "code")
    assert "install" in first.metadata.get("tags", [])
    tag = _release_tag()
    assert f'"asymmetric-pendulum-course[fast] @ git+{url}@{tag}"' in first.source
    assert f"/{tag}/requirements.txt" in first.source and "--constraint" in first.source
    assert 'find_spec("pendulum") is None' not in first.source  # the name alone proves nothing
    instructor = (EXERCISES / name).read_text()
    assert url not in instructor, "the URL is written once, in _config.yml"


def _run_install_cell(source: str, tmp_path, *, path_dirs=(), isolated=False):
    """Run an install cell in a fresh interpreter whose pip call is replaced by a recorder."""
    record = tmp_path / "pip-calls.txt"
    guard = (
        "import subprocess\n"
        "def _no_pip(args, **kw):\n"
        f"    open({str(record)!r}, 'a').write(' '.join(map(str, args)) + '\\n')\n"
        "subprocess.check_call = _no_pip\n"
    )
    script = tmp_path / "cell.py"
    script.write_text(guard + source)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    if path_dirs:
        env["PYTHONPATH"] = os.pathsep.join(map(str, path_dirs))
    argv = [sys.executable, *(["-S"] if isolated else []), str(script)]
    run = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    return run, (record.read_text().splitlines() if record.exists() else [])


def test_install_cell_stops_with_one_sentence_where_another_pendulum_shadows_it(script, tmp_path):
    """The date-time library `pendulum` importable, the course's package not installed."""
    other = tmp_path / "site"
    (other / "pendulum").mkdir(parents=True)
    (other / "pendulum" / "__init__.py").write_text("__version__ = '3.3.0'  # dates\n")
    dist = other / "pendulum-3.3.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: pendulum\nVersion: 3.3.0\n")
    cell = script.install_cell("https://github.com/o/r", "v9.9.9")
    run, pip_calls = _run_install_cell(cell.source, tmp_path, path_dirs=[other], isolated=True)
    assert run.returncode != 0 and not pip_calls  # it stops, and installs nothing
    message = run.stderr.strip().splitlines()[-1]
    assert "another package (the date-time library" in message
    assert "pip uninstall -y pendulum" in message and "restart the kernel" in message
    assert "Traceback" not in run.stderr  # one sentence, no frames


def test_install_cell_does_nothing_where_this_package_is_installed(script, tmp_path):
    from importlib.metadata import distribution

    distribution("asymmetric-pendulum-course")  # installed here (make install: -e .)
    cell = script.install_cell("https://github.com/o/r", "v9.9.9")
    run, pip_calls = _run_install_cell(cell.source, tmp_path)
    assert run.returncode == 0, run.stderr
    assert (run.stdout, run.stderr, pip_calls) == ("", "", [])


def test_install_cell_installs_the_tag_with_the_lock_where_nothing_is_there(script, tmp_path):
    cell = script.install_cell("https://github.com/o/r", "v9.9.9")
    run, pip_calls = _run_install_cell(cell.source, tmp_path, isolated=True)
    assert run.returncode == 0, run.stderr
    assert len(pip_calls) == 1
    call = pip_calls[0]
    assert "-m pip install --quiet --constraint" in call
    assert "https://raw.githubusercontent.com/o/r/v9.9.9/requirements.txt" in call
    assert call.endswith("asymmetric-pendulum-course[fast] @ git+https://github.com/o/r@v9.9.9")


@pytest.mark.parametrize("name", NAMES)
def test_committed_student_copies_are_current(student_dir, name):
    """book/exercises/student/ (opened by the launch buttons) is what the script makes now."""
    fresh = nbformat.read(student_dir / name, as_version=4)
    path = COMMITTED / name
    assert path.exists(), f"run `make exercises` to write {path.relative_to(ROOT)}"
    committed = nbformat.read(path, as_version=4)
    assert [(c.cell_type, c.source, c.metadata.get("tags", [])) for c in committed.cells] == [
        (c.cell_type, c.source, c.metadata.get("tags", [])) for c in fresh.cells
    ], f"{path.relative_to(ROOT)} is out of date: run `make exercises`"


def _book_url():
    """The built book's address, read here from _config.yml independently of the script."""
    import yaml

    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    base = (cfg.get("html") or {}).get("baseurl") or ""
    if not base:
        owner, repo = _config_repository()[0].removeprefix("https://github.com/").split("/")[:2]
        base = f"https://{owner.lower()}.github.io/{repo}/"
    return base.rstrip("/") + "/"


@pytest.mark.parametrize("name", NAMES)
def test_student_copies_read_as_plain_jupyter_markdown(student_dir, name):
    """No MyST role is left, and a link to a chapter leads to the built book's page."""
    student = nbformat.read(student_dir / name, as_version=4)
    md = "\n".join(c.source for c in student.cells if c.cell_type == "markdown")
    assert not re.search(r"\{[a-z]+(:[a-z]+)?\}`", md), re.findall(r"\{[a-z:]+\}`[^`]*`", md)
    assert not re.search(r"```\{|:::\{", md), "a MyST directive in a student copy"
    targets = re.findall(r"\]\(([^)\s]+)\)", md)
    assert targets, "the notebooks link to their chapters"
    for target in targets:
        if target.endswith(".ipynb"):  # a sibling notebook: its student copy lies beside
            assert "/" not in target and (COMMITTED / target).name in NAMES, target
        else:
            assert target.startswith(_book_url() + "book/") and ".html" in target, target
            page = target.removeprefix(_book_url()).split(".html")[0]
            assert (ROOT / f"{page}.md").exists() or (ROOT / f"{page}.ipynb").exists(), page
    for cell in student.cells:  # the book's folding is not carried into Jupyter
        assert not {"hide-cell", "hide-input", "hide-output", "remove-cell"} & set(
            cell.metadata.get("tags", [])
        )
        assert "code_prompt_show" not in cell.metadata.get("mystnb", {})


@pytest.mark.parametrize("name", NAMES)
def test_the_book_folds_every_worked_answer(name):
    """On the web every solution cell (code and output) and every check's output is folded,
    and a written model answer sits in a dropdown."""
    nb = nbformat.read(EXERCISES / name, as_version=4)
    for cell in nb.cells:
        tags = cell.metadata.get("tags", [])
        solution = "solution" in tags or _START in cell.source
        if cell.cell_type == "code" and solution:
            assert "hide-cell" in tags, cell.source[:80]
        elif cell.cell_type == "code" and "check" in tags:
            assert "hide-output" in tags or "hide-cell" in tags, cell.source[:80]
        elif cell.cell_type == "markdown" and solution:
            src = cell.source.strip()
            assert src.startswith("<details>") and src.endswith("</details>"), src[:80]


def test_no_stray_student_copies():
    assert sorted(p.name for p in COMMITTED.glob("*.ipynb")) == NAMES


@pytest.mark.slow  # runs every notebook in a fresh kernel (two at a time)
@pytest.mark.parametrize("name", NAMES)
def test_student_copy_raises_only_not_implemented_error(executed, name):
    """Run top to bottom, a student copy fails only with its stubs' NotImplementedError.

    A stub raises in its own cell, or (a function whose body is the stub) in the next
    code cell, the check that calls it; the message names an exercise (its own, or an
    earlier one whose function the cell calls first). Nothing fails before the first stub.
    """
    result = executed[("student", name)]
    if isinstance(result, Exception):
        pytest.fail(f"the student copy of {name} failed to run: {result}")
    code = [(i, c) for i, c in enumerate(result.cells) if c.cell_type == "code"]
    errors = {i: [o for o in c.outputs if o.output_type == "error"] for i, c in code}
    other = [
        (i, o.ename) for i, outs in errors.items() for o in outs if o.ename != "NotImplementedError"
    ]
    assert not other, f"errors other than NotImplementedError (cell, name): {other}"
    stubs = [k for k, (i, c) in enumerate(code) if "exercise" in c.metadata.get("tags", [])]
    first = code[stubs[0]][0]
    assert not any(errors[i] for i, _ in code if i < first), "an error before the first stub"
    for k in stubs:
        i, cell = code[k]
        raised = errors[i] or (errors[code[k + 1][0]] if k + 1 < len(code) else [])
        assert raised, f"stub cell {i} raises NotImplementedError neither itself nor in its check"
        # its own stub, or an earlier one whose function it calls first
        assert all(o.evalue.startswith("Exercise ") for o in raised), [o.evalue for o in raised]


# --------------------------------------------------------------- the script itself
@pytest.fixture(scope="module")
def script():
    spec = importlib.util.spec_from_file_location("make_student_notebooks", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


REPO = ("https://example.org/course", "main")


def test_install_cell_and_config(script, tmp_path):
    cfg = tmp_path / "_config.yml"
    cfg.write_text("repository:\n  url: https://github.com/o/r/\n  branch: dev\n")
    assert script.repository_url(cfg) == ("https://github.com/o/r", "dev")
    cfg.write_text("repository:\n  url: ''\n")
    with pytest.raises(ValueError, match="repository.url"):
        script.repository_url(cfg)
    (tmp_path / "pyproject.toml").write_text('[project]\nname = "x"\nversion = "1.2.3"\n')
    assert script.release_ref(tmp_path / "pyproject.toml") == "v1.2.3"
    assert script.lock_url("https://gitlab.com/o/r", "v1") == (
        "https://gitlab.com/o/r/raw/v1/requirements.txt"
    )
    nb = _nb(nbformat.v4.new_markdown_cell("# Title"))
    student, _, _ = script.make_student_notebook(nb, repository=("https://github.com/o/r", "v2"))
    assert student.cells[2].metadata["tags"] == ["install"]
    assert "asymmetric-pendulum-course[fast] @ git+https://github.com/o/r@v2" in (
        student.cells[2].source
    )
    compile(student.cells[2].source, "install", "exec")


def _nb(*cells):
    nb = nbformat.v4.new_notebook()
    nb.cells = list(cells)
    return nb


def test_stub_keeps_indentation_hint_and_exercise_number(script):
    nb = _nb(
        nbformat.v4.new_markdown_cell("# Title"),
        nbformat.v4.new_markdown_cell("### Exercise 4.2\nDo it."),
        nbformat.v4.new_code_cell(
            "def f(x):\n    # --- solution: square it ---\n    y = x * x\n    return y\n"
            "    # --- end solution ---\n\nprint(f(2))"
        ),
    )
    student, removed, n = script.make_student_notebook(nb, repository=REPO)
    assert n == 1 and removed == ["    y = x * x", "    return y"]
    src = student.cells[-1].source
    assert src.splitlines()[1] == '    raise NotImplementedError("Exercise 4.2: square it")'
    assert src.endswith("print(f(2))")
    ns = {}
    exec(src.split("\n\nprint")[0], ns)
    with pytest.raises(NotImplementedError, match="Exercise 4.2"):
        ns["f"](2)


def test_whole_cells_tagged_solution(script):
    nb = _nb(
        nbformat.v4.new_markdown_cell("### Exercise 1"),
        nbformat.v4.new_code_cell("# Plot x(t).\nplt.plot(t, x)", metadata={"tags": ["solution"]}),
        nbformat.v4.new_markdown_cell("The answer is 42.", metadata={"tags": ["solution"]}),
    )
    student, removed, n = script.make_student_notebook(nb, repository=REPO)
    code, answer = student.cells[3], student.cells[4]
    assert (
        code.source == '# Plot x(t).\nraise NotImplementedError("Exercise 1: complete this code")'
    )
    assert code.metadata["tags"] == ["exercise"] and n == 1
    assert "42" not in answer.source and answer.metadata["tags"] == ["answer"]
    assert "plt.plot(t, x)" in removed


@pytest.mark.parametrize(
    "source, match",
    [
        ("# --- solution ---\nx = 1\n", "without"),
        ("x = 1\n# --- end solution ---\n", "without a start"),
        ("# --- solution ---\n# --- solution ---\n# --- end solution ---\n", "inside another"),
        ("# --- solution\nx = 1\n", "malformed"),
    ],
)
def test_unpaired_markers_are_errors(script, source, match):
    with pytest.raises(script.MarkerError, match=match):
        script.make_student_notebook(_nb(nbformat.v4.new_code_cell(source)), repository=REPO)


def test_cli_fails_on_a_broken_notebook(tmp_path):
    nb = _nb(nbformat.v4.new_code_cell("# --- solution ---\nx = 1\n"))
    nbformat.write(nb, tmp_path / "broken.ipynb")
    run = subprocess.run(
        [sys.executable, str(SCRIPT), str(tmp_path / "broken.ipynb"), str(tmp_path / "out")],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 1 and "without" in run.stderr
    assert not (tmp_path / "out" / "broken.ipynb").exists()


def test_markdown_for_jupyter(script, tmp_path):
    """Roles become words, chapter links the book's pages, at the configured address."""
    cfg = tmp_path / "_config.yml"
    cfg.write_text("repository:\n  url: https://github.com/Some-Org/the-course\n")
    assert script.book_url(cfg) == "https://some-org.github.io/the-course/"
    cfg.write_text("html:\n  baseurl: https://course.example.org/pendulum\nrepository:\n  url: x\n")
    assert script.book_url(cfg) == "https://course.example.org/pendulum/"
    cfg.write_text("repository:\n  url: https://gitlab.com/o/r\n")
    with pytest.raises(ValueError, match="html.baseurl"):
        script.book_url(cfg)
    book = "https://o.github.io/r/"
    text = (
        "{numref}`fig-a` shows it, as in [chapter 5](../05_multiscale.md#the-ordering) and "
        "[Exercises 1](01_lissajous_and_energy.ipynb) ({numref}`fig-b`), after "
        "{cite:p}`Jia2020,Nayfeh` and {cite:t}`Jia2020`; see {doc}`the errata <../errata>`."
    )
    bib = {"Jia2020": ("Jia et al.", "2020")}
    out = script.plain_markdown(text, here=3, figures={"fig-a": 1, "fig-b": 5}, book=book, bib=bib)
    assert out == (
        "The figure above shows it, as in [chapter 5](https://o.github.io/r/book/"
        "05_multiscale.html#the-ordering) and [Exercises 1](01_lissajous_and_energy.ipynb) "
        "(the figure below), after (Jia et al., 2020; Nayfeh) and Jia et al. (2020); see "
        "[the errata](https://o.github.io/r/book/errata.html)."
    )
    cites = script._citations(ROOT / "book" / "references.bib")
    assert cites["Jia2020"] == ("Jia et al.", "2020")


def test_folding_and_hidden_cells_are_dropped(script):
    nb = _nb(
        nbformat.v4.new_markdown_cell("# Title"),
        nbformat.v4.new_code_cell("assert True  # a guard", metadata={"tags": ["remove-cell"]}),
        nbformat.v4.new_code_cell(
            'exercises.check("1.1", x)',
            metadata={"tags": ["check", "hide-output"], "mystnb": {"code_prompt_show": "S"}},
        ),
    )
    student, _, _ = script.make_student_notebook(nb, repository=REPO, book="https://b/")
    assert [c.source for c in student.cells][3:] == ['exercises.check("1.1", x)']
    assert student.cells[3].metadata == {"tags": ["check"]}
