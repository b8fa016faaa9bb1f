"""Plotting helpers shared by the book's chapters (layer 8).

:mod:`.style` holds the book style and :func:`save_figure` (every figure of
the book goes through it: ``book/figures/<name>.pdf``, ``.svg`` and ``.png``
with metadata stripped, byte-stable between runs); :mod:`.joint` draws the
joint-space square, :mod:`.section` the workspace section of one
manipulator (paper, Figure 5) and :mod:`.robot` the manipulator itself (Figure 3); :mod:`.legibility` measures a
figure's smallest text as the book's column shows it.  Every public name is importable from
``cuspidal.plotting``.
"""
from __future__ import annotations

from cuspidal.base.lazy import attach

#: module -> the names this face re-exports from it, imported on first use
#: (:mod:`cuspidal.base.lazy`; ``tests/test_layers.py`` reads it as imports)
_LAZY: dict[str, tuple[str, ...]] = {
    ".joint": ("aspect_grid", "plot_joint_space"),
    ".legibility": ("MIN_TEXT_PX", "TextRecord", "displayed_text_px", "text_record"),
    ".robot": ("DEFAULT_POSE", "link_frames", "plot_architecture"),
    ".section": (
        "INSET_CANDIDATES",
        "auto_inset",
        "param_text",
        "plot_manipulator",
        "plot_section",
        "region_extent",
    ),
    ".style": (
        "ASPECT_LABEL_GID",
        "ASPECT_PALETTE",
        "BOOK_STYLE",
        "CLASS_COLOURS",
        "COLUMN_WIDTH",
        "CROSSING_STYLE",
        "CUSP_COLOURS",
        "CUSP_STYLE",
        "F1_COLOUR",
        "F1_POINT_STYLE",
        "F2_COLOURS",
        "IK_COLOURS",
        "MIN_FONT_PT",
        "NODE_STYLE",
        "REGION_LABEL_GID",
        "SURFACE_COLOURS",
        "count_cmap",
        "count_patches",
        "fix_layout",
        "grid_legend",
        "panel_grid",
        "save_figure",
        "use_book_style",
    ),
}
__getattr__, __dir__ = attach(__name__, _LAZY)

__all__ = [
    "COLUMN_WIDTH",
    "CUSP_COLOURS",
    "IK_COLOURS",
    "MIN_FONT_PT",
    "MIN_TEXT_PX",
    "TextRecord",
    "count_cmap",
    "count_patches",
    "fix_layout",
    "grid_legend",
    "panel_grid",
    "displayed_text_px",
    "text_record",
    "ASPECT_LABEL_GID",
    "ASPECT_PALETTE",
    "BOOK_STYLE",
    "CLASS_COLOURS",
    "CROSSING_STYLE",
    "CUSP_STYLE",
    "DEFAULT_POSE",
    "F1_COLOUR",
    "F1_POINT_STYLE",
    "F2_COLOURS",
    "INSET_CANDIDATES",
    "NODE_STYLE",
    "REGION_LABEL_GID",
    "SURFACE_COLOURS",
    "aspect_grid",
    "auto_inset",
    "link_frames",
    "plot_architecture",
    "param_text",
    "plot_joint_space",
    "plot_manipulator",
    "plot_section",
    "region_extent",
    "save_figure",
    "use_book_style",
]
