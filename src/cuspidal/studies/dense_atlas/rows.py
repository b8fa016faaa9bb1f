"""The unit of work of the dense atlas: classified rows of grid points (one dask task).

The points are classified at once by :func:`cuspidal.classify_many`; an
``UnresolvedError`` of a point it hands to ``classify`` becomes the point's
``status`` (``unresolved``), never a crash.
"""
from __future__ import annotations

import time

import numpy as np

from cuspidal.classification.batch import classify_many

from .grid import BOX, Grid

__all__ = ["COLUMNS", "classify_rows", "grid_task", "single_process_rate"]


#: The columns of the atlas, in order, with their arrow types (as strings).
COLUMNS = {
    "idx": "int64", "d3": "float64", "r2": "float64", "d4": "float64",
    "i": "int8", "j": "int8", "k": "int8",
    "status": "string",  # ok, degenerate, unresolved, error
    "n_cusps": "int8", "n_ik_max": "int8", "generic": "int8",  # -1 when unknown
    "n_aspects": "int8", "n_aspects_merged": "int8", "n_nodes": "int8",
    "n_regions": "int8", "void": "int8",
    "homotopy": "string", "region_counts": "string", "degenerate": "string",
    "message": "string",
}


#: The integer columns and the field of ``classify_many`` they hold (-1 where unknown).
_INT_COLUMNS = ("n_cusps", "n_ik_max", "generic", "n_aspects", "n_aspects_merged", "n_nodes",
                "n_regions", "void")


def classify_rows(idx, points) -> dict:
    """Classify ``points`` (rows ``(d3, r2, d4)``, flat grid indices ``idx``): columnar dict.

    The unit of work of a dask task: one call of :func:`cuspidal.classify_many`
    (``regions="domain"``: ``n_regions`` and ``region_counts`` are those of the
    point's topology domain, not the extra regions the sweep of ``classify``
    reports next to three surfaces; every other column is ``classify``'s), an
    unresolved point marked (status ``unresolved``, its message kept), never a
    crash; the CAD cell labels are those of :func:`cuspidal.cad.locate_cells`
    (``(0, 0, 0)`` on a boundary).  Returns ``{column: list}`` with the columns
    of :data:`COLUMNS` (labels included).
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    c = classify_many(pts[:, 0], pts[:, 2], pts[:, 1], regions="domain", unresolved="mark", cell=True)
    unresolved = np.array([m is not None for m in c["unresolved"]], dtype=bool)
    degenerate = np.array([d is not None for d in c["degenerate"]], dtype=bool)
    status = np.where(unresolved, "unresolved", np.where(degenerate, "degenerate", "ok"))
    cols = {"idx": [int(i) for i in idx], "d3": pts[:, 0].tolist(), "r2": pts[:, 1].tolist(),
            "d4": pts[:, 2].tolist(), "status": status.tolist(),
            "homotopy": [h or "" for h in c["homotopy"]],
            "region_counts": [r or "" for r in c["region_counts"]],
            "degenerate": [d or "" for d in c["degenerate"]],
            "message": [f"UnresolvedError: {m}"[:300] if m else "" for m in c["unresolved"]]}
    for name in _INT_COLUMNS:
        cols[name] = np.where(unresolved, -1, c[name].astype(np.int64)).tolist()
    labels = c["cell"]
    cols["i"], cols["j"], cols["k"] = (labels[:, 0].tolist(), labels[:, 1].tolist(),
                                       labels[:, 2].tolist())
    return {name: cols[name] for name in COLUMNS}


def grid_task(n: int, start: int, stop: int) -> dict:
    """:func:`classify_rows` of the flat indices ``start:stop`` of ``Grid(n)`` (the dask task)."""
    g = Grid(n)
    idx = np.arange(start, stop)
    return classify_rows(idx, g.points(idx))


def single_process_rate(n_points: int = 200, seed: int = 0) -> float:
    """Manipulators per second of :func:`classify_rows` in this process (seeded points of the box)."""
    rng = np.random.default_rng(seed)
    lo = [BOX[k][0] for k in ("d3", "r2", "d4")]
    hi = [BOX[k][1] for k in ("d3", "r2", "d4")]
    pts = rng.uniform(lo, hi, (n_points, 3))
    classify_rows(range(5), pts[:5])  # warm up (imports, caches)
    t0 = time.perf_counter()
    classify_rows(range(n_points), pts)
    return n_points / (time.perf_counter() - t0)
