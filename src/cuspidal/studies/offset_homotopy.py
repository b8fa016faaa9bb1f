"""Homotopy classes and genericity of a seeded sample with an offset ``r3`` (``data/offset_homotopy.csv``).

The table of chapter 10 ("Relaxing r3 = 0") that counts the homotopy classes
(paper, Section 2.4) of random manipulators as the offset grows: the points of
:func:`sample_points` (one seed, uniform in ``[0.1, 2.5]^3`` for ``(d3, d4,
r2)``), each at every offset of :data:`OFFSETS` (``-0.3`` for the mirror
``(r3, theta2) -> (-r3, -theta2)``), classified by
:func:`~cuspidal.singular.torus_curves.homotopy_class` of
:func:`~cuspidal.singular.singularities.singular_curves` (``n =``
:data:`CURVE_POINTS`) and by :func:`~cuspidal.singular.singularities.is_generic`.
``make data`` writes the file (``cuspidal data homotopy``); the chapter reads
it; the tests recompute a seeded subset of its rows.
"""
from __future__ import annotations

import multiprocessing as mp

import numpy as np

from cuspidal.base import paths, tables
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import is_generic, singular_curves
from cuspidal.singular.torus_curves import homotopy_class

__all__ = ["HOMOTOPY_FILE", "HOMOTOPY_COLUMNS", "SEED", "N_POINTS", "BOUNDS", "OFFSETS",
           "CURVE_POINTS", "sample_points", "homotopy_row", "homotopy_rows",
           "write_offset_homotopy", "read_offset_homotopy"]

#: The file of ``data/``.
HOMOTOPY_FILE = "offset_homotopy.csv"
#: The seed of :func:`sample_points`.
SEED = 2027
#: The number of points.
N_POINTS = 300
#: The lengths ``d3, d4, r2`` are uniform in this interval.
BOUNDS = (0.1, 2.5)
#: The offsets: ``r3 = 0``, the three of the chapter's maps, and ``-0.3`` (the mirror of ``0.3``).
OFFSETS = (0.0, 0.05, 0.3, 1.0, -0.3)
#: Points per singular curve (:func:`~cuspidal.singular.singularities.singular_curves`).
CURVE_POINTS = 181
#: Columns of the file; ``idx`` is the index of the point in :func:`sample_points`.
HOMOTOPY_COLUMNS = ("idx", "d3", "d4", "r2", "r3", "homotopy", "generic")


def sample_points(seed: int = SEED, n: int = N_POINTS) -> np.ndarray:
    """The points ``(d3, d4, r2)``, shape ``(n, 3)``, uniform in :data:`BOUNDS` (``default_rng(seed)``).

    Examples
    --------
    >>> sample_points().shape
    (300, 3)
    """
    return np.random.default_rng(seed).uniform(*BOUNDS, (n, 3))


def homotopy_row(item: tuple) -> dict[str, object]:
    """The row of one ``(idx, d3, d4, r2, r3)``: its homotopy class and genericity."""
    idx, d3, d4, r2, r3 = item
    m = Manipulator(d3, d4, r2, r3=r3)
    return {"idx": idx, "d3": d3, "d4": d4, "r2": r2, "r3": r3,
            "homotopy": homotopy_class(singular_curves(m, n=CURVE_POINTS)),
            "generic": is_generic(m)}


def homotopy_rows(workers: int = 2, seed: int = SEED) -> list[dict[str, object]]:
    """:func:`homotopy_row` of every point at every offset, offset by offset (ordered map over
    ``workers`` processes: the rows do not depend on ``workers``)."""
    pts = sample_points(seed)
    items = [(i, *map(float, p), r3) for r3 in OFFSETS for i, p in enumerate(pts)]
    if workers == 1:
        return [homotopy_row(it) for it in items]
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    with ctx.Pool(workers) as pool:
        return list(pool.imap(homotopy_row, items, chunksize=16))


def write_offset_homotopy(workers: int = 2) -> str:
    """Write ``data/offset_homotopy.csv`` (:func:`homotopy_rows`); returns its path."""
    return tables.write_csv(paths.data_file(HOMOTOPY_FILE), homotopy_rows(workers),
                            HOMOTOPY_COLUMNS)


def read_offset_homotopy() -> dict[float, dict[str, object]]:
    """The file as ``{r3: {"points": (n, 3) array, "homotopy": [str], "generic": bool array}}``,
    the rows of each offset in the order of :func:`sample_points`."""
    out: dict[float, dict[str, list]] = {}
    for r in tables.read_csv(paths.data_file(HOMOTOPY_FILE)):
        d = out.setdefault(float(r["r3"]), {"points": [], "homotopy": [], "generic": []})
        d["points"].append([float(r[c]) for c in ("d3", "d4", "r2")])
        d["homotopy"].append(r["homotopy"])
        d["generic"].append(r["generic"] == tables.FULL.true)
    return {r3: {"points": np.array(d["points"]), "homotopy": d["homotopy"],
                 "generic": np.array(d["generic"], dtype=bool)} for r3, d in out.items()}
