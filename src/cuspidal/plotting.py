"""Plotting helpers shared by the book's chapters.

Every figure of the book goes through :func:`save_figure`, which writes
``book/figures/<name>.pdf``, ``.svg`` and ``.png`` (git-ignored, rewritten at
every execution) with metadata stripped, so that the files are byte-stable
between runs.  Call :func:`use_book_style` once at the top of a chapter.

Chapter-specific plotting functions go below the "Figures" marker, one
function per figure family, each returning the ``Figure`` it draws.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib as mpl

from . import paths

__all__ = ["BOOK_STYLE", "use_book_style", "save_figure"]

#: rcParams applied by :func:`use_book_style`.
BOOK_STYLE: dict[str, object] = {
    "figure.figsize": (6.4, 4.8),
    "figure.dpi": 100,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "font.size": 11,
    "axes.titlesize": 12,
    "axes.labelsize": 11,
    "legend.fontsize": 9,
    "axes.grid": False,
    "lines.linewidth": 1.5,
    "image.cmap": "viridis",
    # deterministic files: fixed SVG ids, no embedded dates
    "svg.hashsalt": "cuspidal",
    "svg.fonttype": "path",
    "pdf.fonttype": 42,
}

# Per-format metadata that would otherwise embed a date or a version string.
_METADATA: dict[str, dict[str, object]] = {
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
    "svg": {"Date": None, "Creator": None},
    "png": {"Software": None},
}


def use_book_style() -> None:
    """Apply the book's matplotlib style (idempotent)."""
    mpl.rcParams.update(BOOK_STYLE)


def save_figure(fig, name: str, formats=paths.FIGURE_FORMATS) -> dict[str, Path]:
    """Write ``fig`` to ``book/figures/<name>.<ext>`` for each format.

    ``name`` is a bare file stem such as ``"fig-1-cusp-points"``.  Returns
    ``{ext: path}``.  The figure is left open so that ``plt.show()`` still
    displays it in the notebook.
    """
    written: dict[str, Path] = {}
    with mpl.rc_context({"svg.hashsalt": BOOK_STYLE["svg.hashsalt"]}):
        for ext in formats:
            target = paths.figure_file(name, ext)
            fig.savefig(target, format=ext, metadata=_METADATA.get(ext))
            written[ext] = target
    return written


# ---------------------------------------------------------------------------
# Figures (chapter plotting functions go below)
# ---------------------------------------------------------------------------
