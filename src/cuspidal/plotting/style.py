"""Book style, byte-stable figure files, and what the figures share.

Every figure of the book goes through :func:`save_figure`, which writes
``book/figures/<name>.pdf``, ``.svg`` and ``.png`` (git-ignored, rewritten at
every execution) with metadata stripped, so that the files are byte-stable
between runs; the PNG carries the figure's smallest font size and its width
(:mod:`.legibility`), which the browser check of the book turns into pixels
as displayed.  Call :func:`use_book_style` once at the top of a chapter.

The style is made for the column of the HTML book: a figure :data:`COLUMN_WIDTH`
inches wide is shown at its natural size (100 dpi), and its smallest text
(:data:`MIN_FONT_PT`) is then 11 px high.  The one colour key of the book,
:data:`CUSP_COLOURS` (number of cusp points), :data:`CLASS_COLOURS` (the
classes of Table 4) and :data:`IK_COLOURS` (number of inverse kinematic
solutions), is defined here; the explorer's page uses the same colours for the
same classes (checked by the tests).
"""
from __future__ import annotations

import functools
from collections.abc import Iterable
from pathlib import Path

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from cuspidal.base import paths
from cuspidal.base.budgets import LAYOUT_MAX_PASSES
from cuspidal.base.tolerances import LAYOUT_SETTLED_PX
from cuspidal.features.cusps import cusp_points
from cuspidal.features.nodes import node_points
from cuspidal.singular.singularities import critical_curves, singular_curves
from cuspidal.workspace.regions import workspace_regions

from .legibility import text_record

__all__ = [
    "COLUMN_WIDTH",
    "MIN_FONT_PT",
    "CUSP_COLOURS",
    "IK_COLOURS",
    "CLASS_COLOURS",
    "SURFACE_COLOURS",
    "count_cmap",
    "count_patches",
    "panel_grid",
    "grid_legend",
    "BOOK_STYLE",
    "use_book_style",
    "save_figure",
    "fix_layout",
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

#: Width of a figure of the book (inches): at the inline 100 dpi, 650 px, inside
#: the 676 px column of the HTML (:data:`.legibility.COLUMN_PX`), so not scaled.
COLUMN_WIDTH = 6.5
#: The smallest font size of the style (tick labels, legends; points): 11 px
#: at 100 dpi, and at least 9 px for any figure up to 8.3 in wide.
MIN_FONT_PT = 8.0

#: The colour key of the number of cusp points (blue, orange, green, ... as in
#: the explorer's families: 0 cusps blue, 2 orange, 4 green), light enough for
#: the curves drawn over the maps.
CUSP_COLOURS: dict[int, str] = {0: "#9ecae1", 2: "#fdae6b", 4: "#a1d99b",
                                6: "#bcbddc", 8: "#fa9fb5"}
#: The colour key of the classes ``(cusps, IK solutions at most, generic)`` of the
#: paper's Table 4 and of the explorer's map (its ``FAMILY_COLORS``, the same
#: colours): the hue of the number of cusps, darker when generic with 4 cusps
#: or quaternary with none.
CLASS_COLOURS: dict[tuple[int, int, bool], str] = {
    (0, 2, True): "#9ecae1", (0, 4, True): "#3182bd", (2, 4, False): "#fdae6b",
    (4, 4, True): "#31a354", (4, 4, False): "#a1d99b"}
#: Colours of the level-3 surfaces of the CAD drawn over those maps (keys: the
#: names of :mod:`cuspidal.surfaces`): dark, and of other hues than the fills.
SURFACE_COLOURS: dict[str, str] = {
    "disc_S": "#6a3d9a", "lead_S": "#8c510a", "cusp_on_z0_plus": "#01665e",
    "cusp_on_z0_minus": "#d7301f", "A_zero": "#08306b"}
#: The colour key of the number of inverse kinematic solutions (light to dark grey-purple).
IK_COLOURS: dict[int, str] = {0: "#ffffff", 2: "#dadaeb", 4: "#9e9ac8",
                              6: "#6a51a3", 8: "#3f007d"}


def count_cmap(key: dict[int, str], counts: Iterable[int]) -> tuple[ListedColormap, BoundaryNorm]:
    """Colour map and norm that paint each of ``counts`` in its colour of ``key``.

    ``counts`` are the values a map shows (e.g. ``(0, 2, 4)`` cusps); use the
    pair as ``pcolormesh(..., cmap=cmap, norm=norm)``.

    >>> cmap, norm = count_cmap(CUSP_COLOURS, (0, 2, 4))
    >>> [int(norm(v)) for v in (0, 2, 4)], cmap.N
    ([0, 1, 2], 3)
    """
    values = sorted(int(v) for v in counts)
    unknown = [v for v in values if v not in key]
    if not values or unknown:
        raise ValueError(f"counts must be keys of the colour key {sorted(key)}; got {values}")
    bounds = [values[0] - 0.5] + [(a + b) / 2 for a, b in zip(values, values[1:])] + [values[-1] + 0.5]
    cmap = ListedColormap([key[v] for v in values])
    return cmap, BoundaryNorm(bounds, cmap.N)


def count_patches(key: dict[int, str], counts: Iterable[int], unit: str) -> list[Patch]:
    """Legend patches ``"<n> <unit>"`` for ``counts`` in the colours of ``key``.

    >>> [p.get_label() for p in count_patches(CUSP_COLOURS, (0, 2), "cusps")]
    ['0 cusps', '2 cusps']
    """
    return [Patch(facecolor=key[int(v)], edgecolor="0.5", linewidth=0.5, label=f"{int(v)} {unit}")
            for v in counts]


def panel_grid(n: int, *, ncols: int = 2, panel_height: float = 2.7,
               **subplots_kw) -> tuple[Figure, list, object | None]:
    """``n`` panels on a grid ``ncols`` wide, the figure as wide as the column.

    Multi-panel maps are laid out in rows of ``ncols`` (rather than one row
    wider than the column, whose text the page would shrink).  Returns the
    figure, the ``n`` axes and the first spare cell of the grid (its axis off,
    for :func:`grid_legend`), or ``None`` when the grid is full.

    >>> fig, axes, spare = panel_grid(3)
    >>> len(axes), spare is not None, fig.get_size_inches().tolist()
    (3, True, [6.5, 5.4])
    >>> plt.close(fig)
    """
    if n < 1 or ncols < 1:
        raise ValueError(f"n and ncols must be >= 1; got n={n}, ncols={ncols}")
    rows = -(-n // ncols)
    fig, grid = plt.subplots(rows, ncols, figsize=(COLUMN_WIDTH, rows * panel_height),
                             layout="constrained", squeeze=False, **subplots_kw)
    cells = list(grid.ravel())
    for spare in cells[n:]:
        spare.set_axis_off()
    return fig, cells[:n], (cells[n] if len(cells) > n else None)


def grid_legend(fig: Figure, handles: list, spare=None, *, ncol: int = 2, **kw):
    """One legend for the panels of :func:`panel_grid`: in the spare cell, else below."""
    if spare is not None:
        return spare.legend(handles=handles, loc="center", frameon=False, **kw)
    return fig.legend(handles=handles, loc="outside lower center", ncol=ncol,
                      frameon=False, **kw)


#: rcParams applied by :func:`use_book_style`.
BOOK_STYLE: dict[str, object] = {
    "figure.figsize": (COLUMN_WIDTH, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "font.size": 9,
    "axes.titlesize": 9.5,
    "axes.labelsize": 9,
    "xtick.labelsize": MIN_FONT_PT,
    "ytick.labelsize": MIN_FONT_PT,
    "legend.fontsize": MIN_FONT_PT,
    "legend.title_fontsize": 9,
    "figure.titlesize": 10,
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


def fix_layout(fig: Figure) -> int:
    """Run ``fig``'s layout engine until the layout has settled, then fix it.

    Constrained layout moves the panels of a figure again at every draw, by
    less and less (a panel of fixed aspect: 28, 5, 2.4, 1.1 px, ...).  The
    engine is run until no axes moves by more than
    :data:`~cuspidal.base.tolerances.LAYOUT_SETTLED_PX` (at most
    :data:`~cuspidal.base.budgets.LAYOUT_MAX_PASSES` passes), and then
    removed from the figure, so that every later draw (each file of
    :func:`save_figure`, the inline image) shows that same layout, and none
    runs the engine again.  Returns the number of passes (0 for a figure
    without a layout engine).

    >>> fig, axes, spare = panel_grid(3)
    >>> fix_layout(fig) >= 1, fig.get_layout_engine() is None, fix_layout(fig)
    (True, True, 0)
    >>> plt.close(fig)
    """
    engine = fig.get_layout_engine()
    if engine is None or not fig.axes:
        return 0
    scale = float(max(fig.get_size_inches())) * fig.dpi  # figure fraction -> pixels
    before = np.array([ax.get_position().bounds for ax in fig.axes])
    passes = 0
    for passes in range(1, LAYOUT_MAX_PASSES + 1):
        engine.execute(fig)
        after = np.array([ax.get_position().bounds for ax in fig.axes])
        moved = float(np.abs(after - before).max()) * scale
        before = after
        if moved <= LAYOUT_SETTLED_PX:
            break
    with mpl.rc_context({"figure.autolayout": False, "figure.constrained_layout.use": False}):
        fig.set_layout_engine(None)  # None, not "none": no draw runs a layout pass any more
    return passes


def save_figure(fig: Figure, name: str, formats: Iterable[str] = paths.FIGURE_FORMATS) -> dict[str, Path]:
    """Write ``fig`` to ``book/figures/<name>.<ext>`` for each format.

    ``name`` is a bare file stem such as ``"fig-1-cusp-points"``.  Returns
    ``{ext: path}``.  The figure is left open so that ``plt.show()`` still
    displays it in the notebook.  The PNG records the smallest visible font
    size and the saved width (:func:`.legibility.text_record`, text chunks
    :data:`.legibility.PNG_KEYS`).

    The layout is computed once (:func:`fix_layout`) and the saved area
    (``bbox_inches="tight"`` with ``savefig.pad_inches``) measured once: each
    format then draws the figure once, and the files and the inline image
    show the same layout.

    Parameters
    ----------
    fig : matplotlib Figure
    name : str
        Bare file stem.
    formats : iterable of str
        File extensions (default :data:`cuspidal.paths.FIGURE_FORMATS`).
    """
    targets = {ext: paths.figure_file(name, ext) for ext in formats}
    fix_layout(fig)
    record = text_record(fig)  # one draw at the figure's dpi, the layout fixed
    pad = float(mpl.rcParams["savefig.pad_inches"])
    area = fig.get_tightbbox(fig.canvas.get_renderer()).padded(pad)  # inches
    written: dict[str, Path] = {}
    with mpl.rc_context({"svg.hashsalt": BOOK_STYLE["svg.hashsalt"]}):
        for ext, target in targets.items():
            meta = _METADATA.get(ext)
            if ext == "png":
                meta = {**meta, **record.as_png_text()}
            fig.savefig(target, format=ext, metadata=meta, bbox_inches=area)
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
