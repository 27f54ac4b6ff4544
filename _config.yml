# Jupyter Book v1 configuration — https://jupyterbook.org/en/stable/customize/config.html
# Build:  make book   (or: jupyter-book build . -W -n --keep-going)

title: Nonlinear coupling in an asymmetric pendulum
author: The pendulum course contributors
copyright: "2026"
logo: ""

# Only the files listed in _toc.yml are pages; the rest of the repository is not scanned.
only_build_toc_files: true
exclude_patterns:
  - _build
  - README.md
  - CONTRIBUTING.md
  - LICENSE*
  - ".*" # .ci, .git, .venv, .pytest_cache, .ruff_cache, .hypothesis, ...
  - "**/.*"
  - docs
  - scripts
  - tests
  - benchmarks
  - pendulum
  - book/_vendor
  - book/_ext
  - book/exercises/student # committed student copies (launch buttons); not pages
  - "**/node_modules"
  - venv
  - "*.egg-info"

execute:
  # A page runs again when its code or the package changed: the cache is keyed on each
  # page's code cells and on every file of pendulum/ and the lock files (book/_ext/
  # exec_cache.py). BOOK_FORCE=1 (make book-force; make book under CI=true) runs every
  # page on every build, as CI does: the book is a test of the package.
  execute_notebooks: cache
  timeout: 600 # seconds per cell
  raise_on_error: true # a failing cell fails the build
  allow_errors: false
  show_tb: true # print the traceback of a failing cell in the build log
  stderr_output: show

parse:
  # Listing extensions replaces JB1's defaults: dollarmath, amsmath and colon_fence are needed.
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - html_image
    - substitution

bibtex_bibfiles:
  - book/references.bib # JB1 adds sphinxcontrib.bibtex itself when this is set

html:
  favicon: book/_ext/favicon.svg # hand-written SVG; without one every page requests a 404 /favicon.ico
  home_page_in_navbar: true
  use_repository_button: true
  use_issues_button: true
  use_edit_page_button: false
  use_multitoc_numbering: true
  baseurl: ""

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  colab_url: https://colab.research.google.com
  thebe: false

# Placeholder until the course has a public home (see README).
repository:
  url: https://github.com/pendulum-course/asymmetric-pendulum
  path_to_book: ""
  branch: main

sphinx:
  extra_extensions:
    - sphinx_exercise
  local_extensions:
    asset_fixes: book/_ext # duplicate scripts, CDN stylesheet in outputs (see the module)
    exec_cache: book/_ext # cache keyed on the package; executed notebooks with outputs
    student_copies: book/_ext # student copies of the exercise notebooks: download, launch
  config:
    exercise_style: solution_follow_exercise
    bibtex_reference_style: author_year # {cite:t} "Nayfeh and Mook [1995]", {cite:p} "[Nayfeh and Mook, 1995]"
    # Offline book: pinned copies in book/_vendor (made by scripts/vendor_assets.sh) are
    # copied into _build/html/_static/ and used instead of the CDNs. The folder is not
    # a top-level _static/, which JB1 would inject into every page.
    html_static_path:
      - book/_vendor
      - book/_ext/static
    mathjax_path: mathjax/tex-chtml.js
    html_css_files:
      - pendulum-book.css # pendulum.tables boxes that scroll sideways on a phone; phone wrapping
    html_js_files:
      - frame-slider.js # the static sliders of pendulum.interactive.static_frames (inert on other pages)
      - phone.js # scroll cues for wide tables and equations; stacks wide tables on a phone
    nb_ipywidgets_js:
      widgets-setup.js: {} # font path and MathJax 3 shim for the manager (see the file)
      requirejs/require.js: {}
      html-manager/embed-amd.js: {}
    # SymPy output: prefer the typeset LaTeX over PNG renderings (lower = preferred).
    nb_mime_priority_overrides:
      - [html, text/latex, 35]
      - [dirhtml, text/latex, 35]
    # pydata-sphinx-theme logs a console error when no default colour mode is set.
    html_context:
      default_mode: auto
    nb_execution_show_tb: true
    nb_merge_streams: true
