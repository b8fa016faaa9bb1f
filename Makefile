# cuspidal: the two commands a newcomer needs are `make book` and `make test`.
SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help

# An inherited non-interactive backend (e.g. MPLBACKEND=Agg) silently drops
# every inline figure of the notebooks: never pass it on.
unexport MPLBACKEND
# Every kernel start would otherwise recompile the imported modules (~5 s).
unexport PYTHONDONTWRITEBYTECODE
export PYTHONHASHSEED := 0
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# The venv's own kernelspec ("python3") wins over any user-level one.
export JUPYTER_PATH := $(CURDIR)/.venv/share/jupyter

PYTHON3 ?= python3
VENV    := .venv
PY      := $(VENV)/bin/python
UV      := $(VENV)/bin/uv
UV_VERSION := 0.13.15
STAMP   := $(VENV)/.cuspidal-installed
MATHJAX := book/_static_vendor/_static/mathjax/tex-chtml.js
NOTEBOOKS := $(sort $(wildcard book/*.ipynb))
SANITIZE := book/sanitize.cfg
BUILD   := _build
INDEX   := $(BUILD)/html/index.html

.PHONY: help venv vendor book test test-slow lint unit nbval notebooks data lock browser bench clean pdf tex atlas explorer

help:
	@echo "make book       build the HTML book (notebooks executed on 2 workers, cached) -> $(INDEX)"
	@echo "make test       ruff, unit tests (tests/, slow ones excluded) and nbval over book/*.ipynb (unchanged notebooks skipped; FULL=1 runs all)"
	@echo "make test-slow  the slow unit tests (CI runs them too)"
	@echo "make notebooks  re-execute book/*.ipynb in place (commit the outputs)"
	@echo "make browser    headless-chromium check of the built book (after make book)"
	@echo "make pdf        the whole book as one PDF -> $(PDF) (reuses make book's executions; installs TeX Live with apt if missing)"
	@echo "make data       recompute data/ (CAD cells, Table 4, the cell sweep, the atlas, the split cells; ~10 min)"
	@echo "make bench      time the library's hot paths (classify, classify_many, count_cusps, locate_cells, classify with r3), with ratios to BENCH_BASE=HEAD~1"
	@echo "make atlas      dense atlas of the parameter box on dask (ATLAS_N=100: 10^6 points, about 2.5 min on 2 loaded cores)"
	@echo "make explorer   recompute the explorer page's static data in book/explorer (~5 min)"
	@echo "make lock       recompile requirements.txt from pyproject.toml"
	@echo "make clean      remove build products (keeps .venv)"

# --- environment -----------------------------------------------------------
$(PY):
	$(PYTHON3) -m venv $(VENV)

$(UV): | $(PY)
	$(PY) -m pip install --quiet --disable-pip-version-check "uv==$(UV_VERSION)"

$(STAMP): requirements.txt pyproject.toml | $(UV)
	$(UV) pip install --python $(PY) --compile-bytecode --quiet -r requirements.txt
	$(UV) pip install --python $(PY) --compile-bytecode --quiet --no-deps -e .
	$(PY) -m compileall -q -j 2 $(VENV)/lib > /dev/null || true
	touch $@

venv: $(STAMP)

lock: | $(UV)
	$(UV) pip compile pyproject.toml --extra book --extra test --python-version 3.11 \
	    --custom-compile-command "make lock" -o requirements.txt --quiet

# --- MathJax served from the site itself -------------------------------------
node_modules/mathjax/es5/tex-chtml.js: package.json package-lock.json
	npm ci --ignore-scripts --no-audit --no-fund --loglevel=error
	touch $@

$(MATHJAX): node_modules/mathjax/es5/tex-chtml.js
	rm -rf book/_static_vendor/_static/mathjax
	mkdir -p book/_static_vendor/_static
	cp -R node_modules/mathjax/es5 book/_static_vendor/_static/mathjax
	touch $@

vendor: $(MATHJAX)

# --- the book ----------------------------------------------------------------
# The book's extension book/_ext/cuspidal_execute.py executes the notebooks
# two at a time (cuspidal_execution_workers in _config.yml) into a jupyter-cache,
# _build/.jupyter_cache/<digest of src/, data/, the lock>; the HTML and the PDF
# builds take their outputs from it. A notebook is executed again when its code
# changes, every notebook when anything under src/ or data/ or the lock changes
# (a new digest), or when book/figures is not what the cached runs wrote.
book: $(STAMP) $(MATHJAX)
	$(VENV)/bin/jupyter-book build . -W --keep-going --builder html
	@echo
	@echo "Book built. Open: file://$(CURDIR)/$(INDEX)"

# --- the PDF edition -----------------------------------------------------------
# Jupyter Book's LaTeX builder with xelatex (the outputs' Unicode) and Debian's
# TeX Live, installed with apt when missing (about 95 MB to download, 1.4 GB on
# disk, 2-3 min). After `make book` it executes nothing (the same cache and
# _build/.doctrees); from a fresh clone it executes the notebooks as `make book`
# does. The HTML is then built again: the PDF is copied into it and the front
# page links it (only then: a plain `make book` has no PDF and no link).
PDF := $(BUILD)/latex/cuspidal.pdf
TEX_PACKAGES := latexmk texlive-latex-extra texlive-xetex texlive-fonts-recommended \
                lmodern fonts-freefont-otf

tex:
	@if command -v xelatex >/dev/null && command -v latexmk >/dev/null \
	    && kpsewhich fncychap.sty changepage.sty pgfplots.sty >/dev/null \
	    && fc-list : family | grep -c FreeSerif >/dev/null; then exit 0; fi; \
	SUDO=""; [ "$$(id -u)" -eq 0 ] || SUDO="sudo -n"; \
	echo "installing TeX Live with apt: $(TEX_PACKAGES)"; \
	$$SUDO apt-get update -qq; \
	DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $(TEX_PACKAGES)

# The PDF's dates (and its /ID) are the release's, not the build's: the same
# sources give the same bytes.
RELEASE_DATE := $(shell sed -n 's/^date-released: *"\{0,1\}\([0-9-]*\)"\{0,1\}.*/\1/p' CITATION.cff)

pdf: $(STAMP) tex
	@# html_extra_path must exist even for LaTeX (MathJax is for the HTML only)
	mkdir -p book/_static_vendor
	SOURCE_DATE_EPOCH=$$(date -u -d "$(RELEASE_DATE)" +%s) FORCE_SOURCE_DATE=1 \
	    $(VENV)/bin/jupyter-book build . -W --keep-going --builder pdflatex
	@# the HTML again (no notebook is executed): the front page gains its link
	@# to the PDF, which the extension copies into the HTML
	$(MAKE) book
	@echo
	@echo "PDF built: $(CURDIR)/$(PDF) ($$(du -k $(PDF) | cut -f1) kB)"

# --- tests -------------------------------------------------------------------
# `make test`: ruff, then the unit tests (all but the slow ones) and nbval over
# every notebook, in one pytest run on two workers (one notebook per worker:
# --dist loadfile keeps a notebook's cells in order in one kernel).
# `make test-slow`: the slow tests; CI (.ci/run) runs both.
# pytest exits 5 when it collects nothing: that is reported as a failure.
# Warm loop: `make test` does not re-execute a notebook whose inputs (the
# notebook, the rest of book/, src/ and the installed package, data/, the lock,
# the installed versions; see conftest.py) are unchanged since it last passed
# nbval on this machine (stamps in .cache/nbval, git-ignored), and prints one
# line for each. `make test FULL=1`, CI=true (.ci/run) and a fresh clone run
# every notebook.
XDIST := -n 2 --dist loadfile
NBVAL := --nbval --nbval-current-env --sanitize-with $(SANITIZE)
NBVAL_WARM := $(if $(or $(FULL),$(filter true 1,$(CI))),,--nbval-skip-unchanged)

test: lint $(STAMP)
	$(call pytest,$(XDIST) -m "not slow and not browser and not pdf" $(NBVAL) $(NBVAL_WARM) tests book)

# run pytest, turning its exit code 5 ("no tests collected") into a loud error
define pytest
	rc=0; $(VENV)/bin/pytest -p no:randomly $(1) || rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "ERROR: pytest $(1): no tests were collected" >&2; fi; \
	exit $$rc
endef

test-slow: $(STAMP)
	$(call pytest,$(XDIST) -m slow tests)

unit: $(STAMP)
	$(call pytest,$(XDIST) -m "not browser and not pdf" tests)

nbval: $(STAMP)
	$(call pytest,$(XDIST) $(NBVAL) -o addopts= book)

lint: $(STAMP)
	$(VENV)/bin/ruff check src tests benchmarks conftest.py

browser: $(STAMP)
	$(call pytest,-m browser -o addopts= tests/test_browser.py tests/test_explorer_browser.py tests/test_reader_lint.py)

# Everything in data/ that code computes (the paper's transcribed tables are
# not touched). Run it after a change under src/, then `make notebooks`.
data: $(STAMP)
	$(PY) -m cuspidal data all --workers 2

# The figures of this tree against BENCH_BASE (default HEAD~1), measured in
# one run, alternately, in a temporary git worktree (benchmarks/compare.py).
BENCH_BASE ?= HEAD~1
BENCH_ROUNDS ?= 3
bench: $(STAMP)
	$(PY) benchmarks/bench_library.py
	$(PY) benchmarks/bench_offset.py
	$(PY) benchmarks/bench_locate.py
	$(PY) benchmarks/bench_many.py
	$(PY) benchmarks/compare.py --base $(BENCH_BASE) --rounds $(BENCH_ROUNDS)

# --- notebooks executed in place -------------------------------------------
# Stream outputs are merged after execution: how a kernel splits its stdout
# into chunks varies from run to run, and the committed files must not.
notebooks: $(STAMP)
	@for nb in $(NOTEBOOKS); do \
	    echo "executing $$nb"; \
	    (cd book && ../$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
	        --ExecutePreprocessor.kernel_name=python3 \
	        --ExecutePreprocessor.timeout=600 \
	        --ExecutePreprocessor.record_timing=False \
	        --KernelManager.transport_encryption=auto \
	        '--Exporter.preprocessors=["nbconvert.preprocessors.CoalesceStreamsPreprocessor"]' \
	        --log-level=WARN "$$(basename $$nb)"); \
	done

clean:
	rm -rf $(BUILD) book/figures book/_static_vendor .pytest_cache .hypothesis .cache/nbval
	find . -path ./.venv -prune -o -name __pycache__ -type d -print | xargs rm -rf

# --- the dense atlas (dask.distributed) and the explorer page ------------------
# `make atlas` classifies ATLAS_N^3 points of the box on a LocalCluster of
# ATLAS_WORKERS processes (ATLAS_SCHEDULER=tcp://host:8786 for an existing
# cluster). Finished chunks are kept in data/dense_atlas/*.parts: a killed run
# resumes where it stopped. The parquet file is not committed; its summary and
# a downsampled copy (every ATLAS_EVERY-th point per axis) are.
ATLAS_N ?= 100
ATLAS_WORKERS ?= 2
ATLAS_EVERY ?= 5
ATLAS_SCHEDULER ?=
atlas: $(STAMP)
	$(PY) -m cuspidal.studies.dense_atlas --n $(ATLAS_N) --workers $(ATLAS_WORKERS) \
	    --downsample $(ATLAS_EVERY) $(if $(ATLAS_SCHEDULER),--scheduler $(ATLAS_SCHEDULER),)

# The explorer's static files (committed; deterministic): slice data, the 3D
# view, the d4-sweep video. plotly.js (the basic bundle for the explorer, the
# gl3d bundle for the 3D view) comes from npm, like MathJax, and is copied into
# the vendored static folder at build time (never from a CDN).
PLOTLY_JS := book/_static_vendor/_static/explorer/plotly-basic.min.js \
             book/_static_vendor/_static/explorer/plotly-gl3d.min.js
book/_static_vendor/_static/explorer/plotly-%.min.js: node_modules/mathjax/es5/tex-chtml.js
	mkdir -p $(dir $@)
	cp node_modules/plotly.js-$*-dist-min/plotly-$*.min.js $@

# the committed sources of the page's static files, copied beside plotly.js
EXPLORER_SRC := $(wildcard book/explorer/*.js book/explorer/*.css book/explorer/*.mp4)
EXPLORER_DST := $(patsubst book/explorer/%,book/_static_vendor/_static/explorer/%,$(EXPLORER_SRC))
book/_static_vendor/_static/explorer/%: book/explorer/%
	mkdir -p $(dir $@)
	cp $< $@

vendor: $(PLOTLY_JS) $(EXPLORER_DST)
book: $(PLOTLY_JS) $(EXPLORER_DST)

explorer: $(STAMP)
	$(PY) -m cuspidal.explorer --workers 2
