# Jupyter Book 1.x configuration (Sphinx based). Built from the repository root:
#   jupyter-book build . -W --keep-going      (see the Makefile: `make book`)
title: "cuspidal: one family of 3R manipulators, re-derived"
author: The cuspidal contributors
copyright: "2026"
only_build_toc_files: true
exclude_patterns:
  - .venv
  - .venv/**
  - node_modules
  - node_modules/**
  - _build
  - _build/**
  - "**/.ipynb_checkpoints"
  - ".*"
  - ".*/**"
  - "**/.*"
  - LICENSE
  - CITATION.cff
  - book/_static_vendor/**
  - book/figures/**
  - data/**
  - tests/**
  - src/**
  - README.md

# Notebook outputs come from a jupyter-cache that book/_ext/cuspidal_execute.py
# fills first, two notebooks at a time, in _build/.jupyter_cache/<digest of
# src/, data/ and the lock>: the HTML and the PDF builds share it, and a change
# of a notebook's code or of the library means a fresh execution.
execute:
  execute_notebooks: cache
  timeout: 600
  raise_on_error: true
  stderr_output: show
  allow_errors: false

bibtex_bibfiles:
  - book/references.bib

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    # {{ version }} and {{ release_date }}, set by book/_ext/cuspidal_cite.py
    - substitution

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  thebe: false

# The PDF edition (`make pdf`): xelatex for the Unicode of the outputs
# (θ, −, ✓), one book with numbered chapters, figures, tables and equations.
latex:
  latex_engine: xelatex
  use_jupyterbook_latex: true
  latex_documents:
    targetname: cuspidal.tex

sphinx:
  # the version on the front page and in the PDF, the "Cite this" blocks, the
  # {cite-list} of the page "How to cite"
  local_extensions:
    cuspidal_cite: book/_ext
    # kernels over CurveZMQ-encrypted sockets (no "running over TCP without encryption")
    cuspidal_kernel: book/_ext
    # output layout: 100-character lines fit the column, no sideways scrolling
    cuspidal_layout: book/_ext
    # the notebooks executed on two workers into a cache keyed by the library
    cuspidal_execute: book/_ext
  config:
    # PDF edition: no xindy (the book has no index), Debian's FreeFont for xelatex
    latex_use_xindy: false
    latex_additional_files:
      - book/_ext/latex/bbm.sty
    latex_show_urls: "no"
    latex_elements:
      papersize: a4paper
      pointsize: 10pt
      printindex: ""
    # MathJax 3 from the built site itself (vendored from npm by `make vendor`):
    # book/_static_vendor/_static/mathjax is copied to _build/html/_static/mathjax
    html_extra_path:
      - book/_static_vendor
    mathjax_path: mathjax/tex-chtml.js
    # no require.js / widget bundles from a CDN
    nb_ipywidgets_js: {}
    # the book's own numbering must not be mistaken for the paper's "Figure 1"
    numfig_format:
      figure: "Book fig. %s"
      table: "Book table %s"
      code-block: "Listing %s"
      section: "Section %s"
    html_theme_options:
      use_download_button: true
      use_fullscreen_button: true
      navigation_with_keys: false
    nb_merge_streams: true
    # text/markdown outputs (e.g. the status table) rendered with tables
    nb_render_markdown_format: myst
    nb_execution_show_tb: true
    # processes that execute the notebooks (book/_ext/cuspidal_execute.py)
    cuspidal_execution_workers: 2
    # started first when no earlier build recorded the times (a fresh clone):
    # the longest notebooks, so that none is left to run alone at the end
    cuspidal_execution_first:
      - book/10_relaxing_r3.ipynb
      - book/05_examples.ipynb
      - book/07_parameter_atlas.ipynb
      - book/09_after_the_paper.ipynb
      - book/02_preliminaries.ipynb
    # what the notebooks write beside their outputs (the figures the captions
    # link): checked against the cache, which is emptied when they differ
    cuspidal_execution_artifacts:
      - book/figures
