"""The static data of the book's explorer page (``book/11_explorer.ipynb``).

Everything the page shows is computed here, once, by the library's public API,
and written as small deterministic data scripts (:func:`write_data`) under
``book/explorer/``
(committed; the Makefile copies them into the built site's
``_static/explorer/``, with plotly.js from the plotly wheel):

* ``slice_d3-<v>.js``: for each of the five ``d3`` slices of the atlas
  chapter (one per zone of the CAD), the points ``(r2, d4)`` of a grid that
  crosses every cell of the slice (:func:`slice_points`: a regular grid plus
  the midpoint of every interval cut by the CAD's curves, so the thin cells of
  zone 1 are met too), and at each point the classification, the exact cell
  label (:func:`cuspidal.cad.locate_cell`) and the geometry the page draws:
  singular curves, crossings, aspect samples and cusp configurations in the
  joint space; critical curves, region samples with their numbers of IK
  solutions, cusps and nodes in the workspace section.  Polylines are
  simplified (Douglas-Peucker, :data:`SIMPLIFY_JOINT`, :data:`SIMPLIFY_SECTION`)
  and quantised to :data:`QUANTUM`, delta-coded.
* ``index.js``: the slices, the CAD curves of each slice (for the map), the
  class legend.
* ``space3d.js``: the separating surfaces of the CAD in ``(d3, r2, d4)``,
  the 105 cell samples and the eight examples of the paper's Table 4.
* ``key.js``: the book's names (HTML) and colours of everything the page
  draws (:func:`page_key`), read by ``explorer.js``.
* ``sweep_zone4.mp4`` and ``sweep_zone4.js``: the animation of one stack of
  seven cells (:func:`write_sweep`).

Run ``python -m cuspidal.explorer`` (``make explorer``) to regenerate them.
"""
from __future__ import annotations

from cuspidal.base.lazy import attach

#: module -> the names this face re-exports from it, imported on first use
#: (:mod:`cuspidal.base.lazy`; ``tests/test_layers.py`` reads it as imports)
_LAZY: dict[str, tuple[str, ...]] = {
    ".command": ("main",),
    ".data": ("JS_GLOBAL", "out_dir", "read_data", "write_data"),
    ".key": ("SHORT", "change_words", "event_table", "page_key", "write_key"),
    ".polylines": (
        "QUANTUM",
        "SIMPLIFY_JOINT",
        "SIMPLIFY_SECTION",
        "decode_polyline",
        "encode_polyline",
        "round4",
        "simplify",
        "wrap_angle",
    ),
    ".record": ("point_record",),
    ".slices": (
        "D4_MAX",
        "N_D4",
        "N_R2",
        "R2_MAX",
        "SLICE_D3",
        "map_curves",
        "slice_points",
        "write_slices",
    ),
    ".sweep": (
        "SWEEP_D3",
        "SWEEP_R2",
        "in_cad",
        "named_roots",
        "sweep_events",
        "sweep_state",
        "sweep_values",
    ),
    ".sweep_video": ("write_sweep",),
    ".view3d": ("space3d", "write_space3d"),
}
__getattr__, __dir__ = attach(__name__, _LAZY)

__all__ = [
    "SLICE_D3",
    "QUANTUM",
    "slice_points",
    "point_record",
    "encode_polyline",
    "decode_polyline",
    "simplify",
    "write_slices",
    "write_space3d",
    "write_sweep",
    "main",
    "R2_MAX",
    "D4_MAX",
    "N_R2",
    "N_D4",
    "SIMPLIFY_JOINT",
    "SIMPLIFY_SECTION",
    "JS_GLOBAL",
    "write_data",
    "read_data",
    "out_dir",
    "round4",
    "wrap_angle",
    "map_curves",
    "space3d",
    "SWEEP_D3",
    "SWEEP_R2",
    "named_roots",
    "sweep_values",
    "sweep_state",
    "sweep_events",
    "SHORT",
    "in_cad",
    "page_key",
    "write_key",
    "change_words",
    "event_table",
]
