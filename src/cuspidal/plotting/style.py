"""Book style, byte-stable figure files, and what the figures share.

Every figure of the book goes through :func:`save_figure`, which writes
``book/figures/<name>.pdf``, ``.svg`` and ``.png`` (git-ignored, rewritten at
every execution) with metadata stripped, so that the files are byte-stable
between runs.  Call :func:`use_book_style` once at the top of a chapter.
"""
from __future__ import annotations

import functools
from collections.abc import Iterable
from pathlib import Path

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from cuspidal.base import paths
from cuspidal.features.cusps import cusp_points
from cuspidal.features.nodes import node_points
from cuspidal.singular.singularities import critical_curves, singular_curves
from cuspidal.workspace.regions import workspace_regions

__all__ = [
    "BOOK_STYLE",
    "use_book_style",
    "save_figure",
    "F2_COLOURS",
    "F1_COLOUR",
    "ASPECT_PALETTE",
    "CUSP_STYLE",
    "NODE_STYLE",
    "CROSSING_STYLE",
    "F1_POINT_STYLE",
    "ASPECT_LABEL_GID",
    "REGION_LABEL_GID",
]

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


def save_figure(fig: Figure, name: str, formats: Iterable[str] = paths.FIGURE_FORMATS) -> dict[str, Path]:
    """Write ``fig`` to ``book/figures/<name>.<ext>`` for each format.

    ``name`` is a bare file stem such as ``"fig-1-cusp-points"``.  Returns
    ``{ext: path}``.  The figure is left open so that ``plt.show()`` still
    displays it in the notebook.

    Parameters
    ----------
    fig : matplotlib Figure
    name : str
        Bare file stem.
    formats : iterable of str
        File extensions (default :data:`cuspidal.base.paths.FIGURE_FORMATS`).
    """
    written: dict[str, Path] = {}
    with mpl.rc_context({"svg.hashsalt": BOOK_STYLE["svg.hashsalt"]}):
        for ext in formats:
            target = paths.figure_file(name, ext)
            fig.savefig(target, format=ext, metadata=_METADATA.get(ext))
            written[ext] = target
    return written

# Joint-space square and workspace section of one manipulator (paper, Figure 5),
# shared by the chapters on the preliminaries and on the examples.

_PI_TICKS = np.pi * np.array([-1.0, -0.5, 0.0, 0.5, 1.0])
# plain Unicode rather than mathtext: the same glyphs, parsed much faster
_PI_LABELS = ["\u2212\u03c0", "\u2212\u03c0/2", "0", "\u03c0/2", "\u03c0"]
#: Colours of the two F2 curves (joint space) and of their images (section).
F2_COLOURS = ("C0", "C1")
#: Colour of the F1 lines and of the section points they map to.
F1_COLOUR = "C2"
#: Light background colours of the aspects (cycled).
ASPECT_PALETTE = ("#dce9f7", "#fde6d2", "#e0f2dc", "#f3e1f0", "#fdf6c9", "#e6e6e6")
CUSP_STYLE = dict(marker="*", color="C3", markersize=11, markeredgecolor="k",
                  markeredgewidth=0.5, linestyle="none", zorder=6)
NODE_STYLE = dict(marker="o", markerfacecolor="white", markeredgecolor="C4",
                  markeredgewidth=1.6, markersize=7, linestyle="none", zorder=6)
CROSSING_STYLE = dict(marker="s", markerfacecolor="none", markeredgecolor="k",
                      markeredgewidth=1.4, markersize=9, linestyle="none", zorder=6)
F1_POINT_STYLE = dict(marker="D", color=F1_COLOUR, markeredgecolor="k",
                      markeredgewidth=0.6, markersize=6, linestyle="none", zorder=5)
#: ``gid`` of the aspect-label texts drawn by :func:`plot_joint_space`.
ASPECT_LABEL_GID = "aspect-label"
#: ``gid`` of the region-label texts drawn by :func:`plot_section`.
REGION_LABEL_GID = "region-label"


@functools.lru_cache(maxsize=160)
def _computed(m, what: str):
    """``what(m)`` for the library results drawn here, computed once per manipulator
    (room for the five results of 32 manipulators: a chapter's figures and its overview)."""
    fn = {"regions": workspace_regions, "cusps": cusp_points,
          "nodes": node_points, "curves": critical_curves, "singular": singular_curves}[what]
    return fn(m)


def _get_ax(ax):
    if ax is None:
        _, ax = plt.subplots()
    return ax


def _pi_axis(axis) -> None:
    axis.set_ticks(_PI_TICKS)
    axis.set_ticklabels(_PI_LABELS)
