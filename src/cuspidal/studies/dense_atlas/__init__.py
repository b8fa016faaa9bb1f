"""A dense atlas of the parameter box, classified point by point on dask.distributed.

The slices of the atlas chapter classify eight planes; this module classifies a
regular ``N x N x N`` grid of the whole box

    ``0 < d3 <= 2.4``,  ``0 < r2 <= 1.2``,  ``0 < d4 <= 3``

(the box of the paper's Figure 4 in ``(d3, r2)``, the ``d4`` range of the
chapter's slices) with the full :func:`cuspidal.classify` at every grid point
(cell midpoints, so that no point lies on a face of the octant).

* The grid is cut into chunks of :data:`CHUNK` points; every chunk is one
  dask task.  By default the tasks run on a ``LocalCluster`` of this machine;
  ``--scheduler ADDRESS`` sends the same tasks to an existing cluster (its
  workers need ``cuspidal`` installed).  The tasks *return* their rows and the
  client writes them, so the workers need no shared file system.
* A finished chunk is written at once to ``<out>.parts/chunk_XXXXX.parquet``
  (through a temporary file and a rename, so a killed run leaves no half
  file); a run started again skips the chunks already on disk.
* When every chunk is there, they are joined into one zstd-compressed parquet
  file ``<out>`` (default ``data/dense_atlas/atlas_N<N>.parquet``, not
  committed: ignored by git) and a summary (:func:`summarise`) is written as
  JSON beside it.

Every point is classified inside its own ``try``: :class:`UnresolvedError`
(the region sweep could not resolve a point very near a separating surface)
and any other exception become a ``status`` column, never a crash.

Each row also carries the CAD cell ``(i, j, k)`` of the point, exactly:
:func:`cuspidal.cad.locate_cells` (float roots with certified error bounds,
the exact :func:`cuspidal.cad.locate_cell` near a boundary); a point on a
cell boundary gets label 0.  ``tests/test_dense_atlas.py`` checks the labels
against :func:`cuspidal.cad.locate_cell`.

The package's modules: :mod:`~cuspidal.studies.dense_atlas.grid` (the box, the grid,
its chunks), :mod:`~cuspidal.studies.dense_atlas.labels` (CAD cell labels),
:mod:`~cuspidal.studies.dense_atlas.rows` (the classified rows of one task),
:mod:`~cuspidal.studies.dense_atlas.dask_run` (the dask run, restart, parquet),
:mod:`~cuspidal.studies.dense_atlas.summary` (the findings) and
:mod:`~cuspidal.studies.dense_atlas.command` (the command line below).

Command line::

    python -m cuspidal.studies.dense_atlas --n 20              # 8,000 points
    python -m cuspidal.studies.dense_atlas --n 100 --workers 2 # 10^6 points
    python -m cuspidal.studies.dense_atlas --n 100 --scheduler tcp://host:8786
"""
from __future__ import annotations

from cuspidal.base.lazy import attach

#: module -> the names this face re-exports from it, imported on first use
#: (:mod:`cuspidal.base.lazy`; ``tests/test_layers.py`` reads it as imports)
_LAZY: dict[str, tuple[str, ...]] = {
    ".command": ("main",),
    ".dask_run": ("default_output", "read", "run"),
    ".grid": ("BOX", "CHUNK", "Grid"),
    ".labels": ("label_points", "load_surfaces", "positive_real_roots"),
    ".rows": ("COLUMNS", "classify_rows", "grid_task", "single_process_rate"),
    ".summary": ("PROPERTIES", "family", "summarise", "write_downsampled", "write_summary"),
}
__getattr__, __dir__ = attach(__name__, _LAZY)

__all__ = [
    "BOX",
    "CHUNK",
    "COLUMNS",
    "Grid",
    "classify_rows",
    "label_points",
    "run",
    "read",
    "summarise",
    "main",
    "default_output",
    "load_surfaces",
    "positive_real_roots",
    "grid_task",
    "single_process_rate",
    "PROPERTIES",
    "family",
    "write_summary",
    "write_downsampled",
]
