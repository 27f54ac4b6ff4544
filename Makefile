# Nonlinear coupling in an asymmetric pendulum: build, test and check the course.
#
#   make book        build the book into _build/html (makes .venv on first use; cached)
#   make book-force  the same, every page executed (what CI runs)
#   make test        every test: unit, core without heyoka, exercise notebooks, browser
#   make check-html  check the built book in headless Chromium (after make book)
#   make bench       benchmarks (print timings and ratios; never fail on timing)
#   make lint        ruff check + ruff format --check + import-linter (the layers)
#   make exercises   student copies of the exercise notebooks in book/exercises/student
#   make install     only create .venv and install the locked environment into it
#   make lock        re-write the lock files from pyproject.toml (keeps every pin it can)
#   make upgrade     re-resolve the lock files to the newest versions that have wheels
#
# Everything runs in the virtual environment $(VENV), created with $(PYTHON) (3.11+)
# and filled from the lock file requirements-dev.txt (exact pins, binary wheels only;
# it contains the reader lock requirements.txt), then this package itself with
# --no-deps, the first time a target needs it and again whenever a lock file or
# pyproject.toml changes. A new upstream release changes nothing until `make lock`.

PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
PY := $(BIN)/python
STAMP := $(VENV)/.installed
JB_FLAGS ?= -W -n --keep-going
PYTEST ?= $(PY) -m pytest
NBVAL_FLAGS ?= --nbval --nbval-current-env
EXERCISES := $(wildcard book/exercises/*.ipynb)
CORE_TESTS := $(wildcard tests/test_core_*.py)
BENCHMARKS := $(wildcard benchmarks/bench_*.py)

# Agg for scripts and tests. Book pages still show their figures: importing
# pendulum.plots in a kernel switches it to the inline backend (tests/test_kernel_figures.py),
# and make check-html fails on a page with fewer images than figure cells.
export MPLBACKEND := Agg
export PYTHONUNBUFFERED := 1

# `pytest` exits 5 when it collects nothing: fine for a suite that is still empty
# (say, no browser test written yet), reported on its own line. $(1): pytest args, $(2): name.
pytest_may_be_empty = $(PYTEST) $(1) || { rc=$$?; if [ $$rc -eq 5 ]; then echo "make: $(2): no tests collected (none written yet)"; else exit $$rc; fi; }

.PHONY: help install book book-force test test-unit test-no-heyoka test-exercises test-browser \
        check-html bench lint format exercises clean distclean

help:
	@sed -n '3,11p' Makefile | sed 's/^# *//'

$(PY):
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 11))' \
	  || { echo "Python 3.11 or newer is needed (PYTHON=$(PYTHON) is $$($(PYTHON) --version 2>&1))"; exit 1; }
	$(PYTHON) -m venv $(VENV)

# Binary wheels only, from the lock. The one exception is nafflib (dev lock only: the
# test oracle of pendulum/naff.py), which PyPI has as a source archive only (pure
# Python; it builds in seconds with setuptools).
PIP_LOCKED := --only-binary=:all: --no-binary=nafflib
$(STAMP): requirements.txt requirements-dev.txt pyproject.toml | $(PY)
	$(PY) -m pip install $(PIP_LOCKED) -r requirements-dev.txt
	$(PY) -m pip install --no-deps --no-build-isolation -e .
	@touch $@

install: $(STAMP)

# The lock files: uv's resolver (one static binary from PyPI, seconds per resolve,
# wheels-only resolution and universal markers). requirements.txt is what a reader
# needs (package + fast + book extras; Binder and the notebooks' install cell use it);
# requirements-dev.txt adds the dev extra, constrained to the reader's pins.
UV_COMPILE = $(BIN)/uv pip compile pyproject.toml --universal --python-version 3.11 \
	--only-binary :all: --no-binary nafflib --quiet --custom-compile-command "make lock"
.PHONY: lock upgrade
lock: $(STAMP)
	$(UV_COMPILE) $(UV_FLAGS) --extra fast --extra book -o requirements.txt
	$(UV_COMPILE) $(UV_FLAGS) --extra fast --extra book --extra dev -c requirements.txt \
	  -o requirements-dev.txt
	@echo "Lock files written. Run 'make test' and 'make book' before committing them."

upgrade:
	$(MAKE) lock UV_FLAGS=--upgrade
	@echo "Upgraded to the newest versions with wheels: run 'make test' and 'make book'"
	@echo "on the new lock (git diff requirements*.txt) before committing it."

# `make book` executes a page only when its code or the package changed: the execution
# cache (_build/.jupyter_cache/<key>/, book/_ext/exec_cache.py) is keyed on each page's
# code cells and on every file of pendulum/ and the lock files, and Sphinx reads again
# only the pages that changed (all of them when the package did). `make book-force`
# executes every page from a fresh kernel and reads every page (--all), without the
# cache; under CI=true `make book` does that too. Either way any warning or failing
# cell fails the build. scripts/build_book.py is the jupyter-book command without a
# start-up stall (see the script).
BOOK_FORCE ?= $(if $(filter true 1,$(CI)),1,)
export BOOK_FORCE
book_forced = $(filter-out 0,$(BOOK_FORCE))

book: $(STAMP)
	@start=$$(date +%s); \
	$(PY) scripts/build_book.py build . $(if $(book_forced),--all) $(JB_FLAGS) || exit $$?; \
	secs=$$(( $$(date +%s) - start )); \
	echo "make book: built in $$secs s ($(if $(book_forced),every page executed: forced,cached: only changed pages executed))"
	@echo
	@echo "The book is in _build/html/: open _build/html/index.html in a browser,"
	@echo "or serve it with: $(PY) -m http.server -d _build/html 8000"

book-force: BOOK_FORCE = 1
book-force: book

# ------------------------------------------------------------------ tests
# The suites run their tests in parallel (pytest-xdist, one worker per core; the files
# are independent, and --dist loadfile keeps each file's module fixtures in one worker,
# computed once). TEST_WORKERS=0 runs everything in one process (for debugging, -x, pdb).
# Every run lists its slowest tests (--durations).
TEST_WORKERS ?= auto
XDIST = $(if $(filter 0,$(TEST_WORKERS)),,-n $(TEST_WORKERS) --dist $(1))
DURATIONS ?= --durations=12

test: test-unit test-no-heyoka test-exercises test-browser

test-unit: $(STAMP)
	$(PYTEST) $(call XDIST,loadfile) $(DURATIONS) -m "not browser and not html" --ignore=tests/html

# The package must work without heyoka: tests/hide_heyoka/heyoka.py shadows it.
# Every test marked `simulates` runs again on the scipy fallback (tests marked
# `scipy_slow` take minutes there and are left out); so do the core tests, marked or not.
NO_HEYOKA := PYTHONPATH=tests/hide_heyoka PENDULUM_HIDE_HEYOKA=1
NO_HEYOKA_MARKS := not browser and not html and not scipy_slow
test-no-heyoka: $(STAMP)
	$(NO_HEYOKA) $(PY) -c \
	  'import pendulum; b = pendulum.available_backends(); assert b == ("scipy",), b; print("heyoka hidden; backends:", b)'
	$(NO_HEYOKA) $(PYTEST) $(call XDIST,loadfile) $(DURATIONS) -p no:cacheprovider \
	  -m "simulates and $(NO_HEYOKA_MARKS)" --ignore=tests/html --ignore=tests/browser tests
ifneq ($(CORE_TESTS),)
	@$(NO_HEYOKA) $(call pytest_may_be_empty,$(call XDIST,loadfile) -p no:cacheprovider -m "not simulates and $(NO_HEYOKA_MARKS)" $(CORE_TESTS),test-no-heyoka (core tests not marked simulates))
endif

test-exercises: $(STAMP)
ifeq ($(EXERCISES),)
	@echo "make: test-exercises: no notebooks in book/exercises/ yet"
else
	$(PYTEST) $(NBVAL_FLAGS) $(call XDIST,loadscope) -p no:cacheprovider \
	  $(if $(wildcard book/exercises/nbval_sanitize.cfg),--nbval-sanitize-with book/exercises/nbval_sanitize.cfg) \
	  $(EXERCISES)
endif

test-browser: $(STAMP)
	@$(call pytest_may_be_empty,-m browser --ignore=tests/html,test-browser)

# ---------------------------------------------------- the built book
check-html: $(STAMP)
	@test -f _build/html/index.html || { echo "make: no built book in _build/html: run make book first"; exit 1; }
	$(PYTEST) tests/html -m html -p no:cacheprovider
	@echo "Screenshots of every page, whole, in tiles: _build/screenshots/1280/ and _build/screenshots/390/"

# ------------------------------------------------------------ the rest
bench: $(STAMP)
	@failed=""; for b in $(BENCHMARKS); do \
	  echo "== $$b"; $(PY) $$b || failed="$$failed $$b"; \
	done; \
	if [ -n "$$failed" ]; then echo "make: benchmarks that crashed:$$failed"; exit 1; fi

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/lint-imports --no-cache pyproject.toml

format: $(STAMP)
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

exercises: $(STAMP)
	$(PY) scripts/make_student_notebooks.py book/exercises book/exercises/student

clean:
	rm -rf _build

distclean: clean
	rm -rf $(VENV) .pytest_cache .ruff_cache .hypothesis
