"""The offset ``r3`` on the slices of the atlas: cusp maps and the break of the cells.

The cusp polynomial does not depend on ``r3`` (:mod:`cuspidal.features.cusps`): a real
root ``t`` of the sextic gives two cusps when ``H(t) = H0(t) + r3^2 K(t) > 0``,
with ``H0`` the admissibility of ``r3 = 0`` and ``K = Dt^2 (1 + t^2)^2 >= 0``
(:func:`cuspidal.features.cusps.cusp_admissibility`).  So each root has a *threshold*
(:func:`cusp_thresholds`)::

    r3*(t) = 0                    if H0(t) > 0 (a cusp pair already at r3 = 0)
    r3*(t) = sqrt(-H0(t) / K(t))  otherwise,

and the number of cusps of ``(d3, d4, r2, r3)`` is twice the number of real
roots with ``r3*(t) <= |r3|`` (:func:`count_from_thresholds`): a step function
of ``|r3|``, never decreasing, computed for every ``r3`` at once from one root
computation.  ``-H0 / K`` is ``-Z0(t)``, the (negative) ``z^2`` of the ``r3 =
0`` critical curve continued past ``z = 0``: the offset lifts the
critical-value picture by ``r3^2`` in ``z^2``.

:func:`cusp_maps` evaluates the counts on the grids of the atlas slices
(:data:`cuspidal.studies.atlas.SLICES`) for several ``r3``; :func:`cell_breaks` reads
the CAD cell of every grid point of ``data/atlas_*.csv`` and finds, per cell,
the smallest ``|r3|`` at which its grid points stop having one number of
cusps.

The other properties need the region sweep of :func:`cuspidal.classify`
(tens of milliseconds per manipulator), too slow for a chapter: they are
precomputed on coarser grids by :func:`write_types` (``python -m
cuspidal.studies.offset_atlas``) into ``data/offset_atlas_types.csv`` and read back by
:func:`read_types`.
"""
from __future__ import annotations

import argparse
import multiprocessing as mp
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base import paths, tables
from cuspidal.base.numerics import batch_roots
from cuspidal.base.tolerances import CUSP_LEAD_ZERO_TOL, CUSP_REAL_ROOT_TOL
from cuspidal.base.validation import positive_array, real_array
from cuspidal.classification.classify import classify
from cuspidal.features.cusps import count_cusps
from cuspidal.features.sextic import cusp_admissibility, cusp_sextic
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import is_generic
from cuspidal.studies import atlas

__all__ = [
    "cusp_thresholds",
    "count_from_thresholds",
    "cusp_maps",
    "CellBreak",
    "cell_breaks",
    "TYPE_COLUMNS",
    "TYPES_FILE",
    "TYPE_OFFSETS",
    "TYPE_GRID",
    "type_row",
    "type_rows",
    "write_types",
    "read_types",
]


def cusp_thresholds(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike) -> np.ndarray:
    """The offsets ``|r3|`` at which the cusp pairs appear, shape ``(..., 6)``.

    One entry per root of the sextic: ``0`` for a root that gives two cusps
    at ``r3 = 0``, ``sqrt(-H0 / K) > 0`` for a real root that gives them
    once ``|r3|`` exceeds it, ``inf`` for a non-real root (or ``rho = 0``).
    The root ``t = inf`` of ``lead_S`` (``theta3 = pi``) is not counted.

    Parameters
    ----------
    d3, d4, r2 : array_like
        Broadcastable lengths (finite reals > 0).

    Raises
    ------
    TypeError, ValueError
        As :func:`cuspidal.count_cusps` for the lengths.
    """
    d3, d4, r2 = (positive_array(n, v) for n, v in (("d3", d3), ("d4", d4), ("r2", r2)))
    d3, d4, r2 = np.broadcast_arrays(d3, d4, r2)
    shape = d3.shape
    d3, d4, r2 = d3.ravel(), d4.ravel(), r2.ravel()
    c = cusp_sextic(d3, d4, r2)
    lead0 = np.abs(c[:, 0]) <= CUSP_LEAD_ZERO_TOL * np.max(np.abs(c), axis=-1)
    roots = np.full((len(d3), 6), np.nan + 1j * np.nan)
    if np.any(~lead0):
        roots[~lead0] = batch_roots(c[~lead0])
    if np.any(lead0):
        roots[lead0, :5] = batch_roots(c[lead0][:, 1:])
    real = np.abs(roots.imag) <= CUSP_REAL_ROOT_TOL * (1.0 + np.abs(roots))
    t = np.where(real, roots.real, 0.0)
    h0 = cusp_admissibility(d3, d4, r2, 0.0)
    one = np.ones_like(d3)
    k = cusp_admissibility(d3, d4, r2, one) - h0  # the coefficients of K
    H0 = np.zeros_like(t)
    K = np.zeros_like(t)
    for j in range(9):  # Horner, per row and root
        H0 = H0 * t + h0[:, j:j + 1]
        K = K * t + k[:, j:j + 1]
    # rho^2 = (1 - A s3 / D)^2 + B^2 on the curve does not depend on r3
    th3 = 2.0 * np.arctan(t)
    s3, c3 = np.sin(th3), np.cos(th3)
    A = d3[:, None] + d4[:, None] * c3
    B = r2[:, None] + d4[:, None] * s3
    D = d3[:, None] * s3 - r2[:, None] * c3
    with np.errstate(divide="ignore", invalid="ignore"):
        rho2 = (1.0 - A * s3 / D) ** 2 + B * B
        thr = np.where(H0 > 0.0, 0.0, np.sqrt(np.maximum(-H0, 0.0) / K))
    ok = real & np.isfinite(thr) & (rho2 > 0.0)
    thr = np.where(ok, thr, np.inf)
    return np.sort(thr, axis=-1).reshape(shape + (6,))


def count_from_thresholds(thresholds: np.ndarray, r3: ArrayLike) -> np.ndarray:
    """Number of cusps at offset ``r3`` from :func:`cusp_thresholds`.

    ``2 * #{roots: threshold == 0 or threshold < |r3|}``; ``r3`` broadcasts
    against ``thresholds[..., 0]``.

    Parameters
    ----------
    thresholds : ndarray, shape (..., 6)
    r3 : array_like
        Offsets (finite reals).
    """
    r3 = np.abs(real_array("r3", r3, "finite real numbers (offsets divided by d2)"))
    thr = np.asarray(thresholds, dtype=float)
    live = (thr == 0.0) | (thr < r3[..., None])
    return 2 * live.sum(axis=-1)


def cusp_maps(r3_values: ArrayLike, names: list[str] | None = None, n: int = 160) -> dict:
    """Cusp counts on ``n x n`` grids of the atlas slices, for several ``r3``.

    Parameters
    ----------
    r3_values : array_like
        The offsets (``0`` included if wanted).
    names : list of str, optional
        Slices of :data:`cuspidal.studies.atlas.SLICES` (default: all of them).
    n : int
        Grid size (cell midpoints of the slice's rectangle).

    Returns
    -------
    dict
        ``{name: {"grid": Slice.grid(n), "thresholds": (n, n, 6), "counts":
        {r3: (n, n) int array}}}``.
    """
    r3s = [float(v) for v in np.atleast_1d(real_array("r3_values", r3_values))]
    names = list(atlas.SLICES) if names is None else names
    out = {}
    for name in names:
        if name not in atlas.SLICES:
            raise ValueError(f"names must be slices of cuspidal.studies.atlas.SLICES {sorted(atlas.SLICES)}; "
                             f"got {name!r}")
        g = atlas.SLICES[name].grid(n)
        thr = cusp_thresholds(g["d3"], g["d4"], g["r2"])
        out[name] = {"grid": g, "thresholds": thr,
                     "counts": {r3: count_from_thresholds(thr, r3) for r3 in r3s}}
    return out


@dataclass(frozen=True)
class CellBreak:
    """How the cusp count of one CAD cell behaves with ``r3``, on the atlas grids.

    Attributes
    ----------
    cell : tuple of int
        The label ``(i, j, k)`` of the cell (:mod:`cuspidal.cad`).
    n_points : int
        Grid points of ``data/atlas_*.csv`` in the cell.
    count0 : int
        Their number of cusps at ``r3 = 0`` (one value: the count is constant
        on the cells).
    first_break : float
        The smallest ``|r3|`` past which the grid points of the cell no
        longer share one number of cusps (``inf``: never, on the grid).
    counts : dict
        ``{r3: sorted tuple of the counts found}`` for the requested ``r3``.
    """

    cell: tuple
    n_points: int
    count0: int
    first_break: float
    counts: dict


def cell_breaks(r3_values: ArrayLike = (0.05, 0.3, 1.0)) -> list[CellBreak]:
    """The cells of the atlas grids and the offset at which their cusp count splits.

    For each cell hit by the grids of ``data/atlas_*.csv`` (labels ``(i, j,
    k)`` with no zero), the count of each grid point as a function of
    ``|r3|`` is the step function of :func:`cusp_thresholds`; the cell stays
    homogeneous while every point has the same count.  Its first break is the
    smallest threshold at which that fails (exact for the grid points).

    Returns
    -------
    list of CellBreak
        Sorted by ``first_break``, then by cell.

    Raises
    ------
    ValueError
        If the grid points of a cell do not share one count at ``r3 = 0``.
    """
    r3s = [float(v) for v in np.atleast_1d(real_array("r3_values", r3_values))]
    groups: dict[tuple, list[np.ndarray]] = {}
    for name in atlas.SLICES:
        d = atlas.read_slice(name)
        thr = cusp_thresholds(d["d3"].ravel(), d["d4"].ravel(), d["r2"].ravel())
        labels = np.column_stack([d[c].ravel() for c in ("i", "j", "k")])
        for lab, row in zip(map(tuple, labels.tolist()), thr):
            if 0 in lab:
                continue
            groups.setdefault(lab, []).append(row)
    out = []
    for cell, rows in groups.items():
        thr = np.array(rows)
        c0 = count_from_thresholds(thr, 0.0)
        if len(set(c0.tolist())) != 1:
            raise ValueError(f"the grid points of cell {cell} have several cusp counts at r3 = 0: "
                             f"{sorted(set(c0.tolist()))}")
        steps = np.unique(thr[np.isfinite(thr) & (thr > 0.0)])
        first = np.inf
        for s in steps:  # the count just above each step
            if len(set(count_from_thresholds(thr, np.nextafter(s, np.inf)).tolist())) > 1:
                first = float(s)
                break
        counts = {r3: tuple(sorted(set(count_from_thresholds(thr, r3).tolist()))) for r3 in r3s}
        out.append(CellBreak(cell, len(rows), int(c0[0]), first, counts))
    out.sort(key=lambda b: (b.first_break, b.cell))
    return out


# ---------------------------------------------------------------------------
# the full classification on coarse grids (precomputed)
# ---------------------------------------------------------------------------
#: Columns of ``data/offset_atlas_types.csv``: the slice, the offset, the
#: point, the label ``(i, j, k)`` of the CAD cell of ``r3 = 0`` holding it
#: (:func:`cuspidal.studies.atlas.cell_labels`, exact), and the fields of :func:`cuspidal.classify` read by the chapter;
#: ``status`` is ``''``, ``'degenerate'`` (classify names a near-coincident
#: event) or ``'sweep-failed'`` (the sweep raised; ``n_ik_max`` is ``-1``).
TYPE_COLUMNS = ("slice", "r3", "d3", "r2", "d4", "i", "j", "k", "n_cusps", "n_ik_max", "generic", "homotopy",
                "status")
#: The file, in ``data/``.
TYPES_FILE = "offset_atlas_types.csv"
#: Grid coordinates are rounded to this many decimals so that the CSV text
#: reads back to the same floats (as in :mod:`cuspidal.studies.atlas`; not a tolerance).
GRID_DECIMALS = 10


def type_row(d3: float, d4: float, r2: float, r3: float) -> dict:
    """The fields of :data:`TYPE_COLUMNS` (without slice and point) of one manipulator."""
    m = Manipulator(d3, d4, r2, r3)
    try:
        c = classify(m)
    except RuntimeError:
        return {"n_cusps": int(count_cusps(d3, d4, r2, r3)), "n_ik_max": -1,
                "generic": bool(is_generic(m)), "homotopy": "", "status": "sweep-failed"}
    return {"n_cusps": c.n_cusps, "n_ik_max": c.n_ik_max, "generic": c.generic,
            "homotopy": c.homotopy or "", "status": "degenerate" if c.degenerate else ""}


def _row(args) -> dict:
    return type_row(*args)


def _labels(pts: list[tuple]) -> np.ndarray:
    """CAD labels of the points ``(d3, d4, r2)``; ``(0, 0, 0)`` where the
    exact isolation refuses the point (a polynomial vanishing on a face)."""
    arr = np.array(pts, dtype=float).reshape(-1, 3)
    try:
        return atlas.cell_labels(d3=arr[:, 0], d4=arr[:, 1], r2=arr[:, 2])
    except ValueError:
        out = np.zeros((len(arr), 3), dtype=int)
        for n, (a, b, c) in enumerate(arr):
            try:
                out[n] = atlas.cell_labels(d3=np.array([a]), d4=np.array([b]), r2=np.array([c]))[0]
            except ValueError:
                pass
        return out


def type_rows(name: str, r3: float, n: int, workers: int = 1) -> list[dict]:
    """Rows of :data:`TYPE_COLUMNS` on the ``n x n`` midpoint grid of slice ``name`` at offset ``r3``."""
    if name not in atlas.SLICES:
        raise ValueError(f"name must be a slice of cuspidal.studies.atlas.SLICES {sorted(atlas.SLICES)}; got {name!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1; got {workers!r}")
    g = atlas.SLICES[name].grid(n)
    pts = [tuple(float(np.round(g[k].ravel()[i], GRID_DECIMALS)) for k in ("d3", "d4", "r2"))
           for i in range(n * n)]
    args = [(*p, float(r3)) for p in pts]
    labels = _labels(pts)
    if workers > 1:
        with mp.get_context("fork").Pool(workers) as pool:
            res = pool.map(_row, args, chunksize=16)
    else:
        res = [_row(a) for a in args]
    return [{"slice": name, "r3": float(r3), "d3": p[0], "r2": p[2], "d4": p[1],
             "i": int(lab[0]), "j": int(lab[1]), "k": int(lab[2]), **r}
            for p, lab, r in zip(pts, labels, res)]


#: The offsets and the grid size of the committed ``data/offset_atlas_types.csv``.
TYPE_OFFSETS = (0.0, 0.05, 0.3, 1.0)
TYPE_GRID = 24


def write_types(r3_values: ArrayLike = TYPE_OFFSETS, n: int = TYPE_GRID, workers: int = 1,
                names: list[str] | None = None):
    """Classify the ``n x n`` grids of the slices for each ``r3``; write :data:`TYPES_FILE`.

    About 20 minutes with the defaults (18,432 calls of :func:`cuspidal.classify`).
    """
    names = list(atlas.SLICES) if names is None else names
    rows = []
    for r3 in np.atleast_1d(real_array("r3_values", r3_values)):
        for name in names:
            rows += type_rows(name, float(r3), n, workers)
    return tables.write_csv(paths.data_file(TYPES_FILE), rows, TYPE_COLUMNS, tables.DIGITS10)


def read_types() -> dict:
    """``data/offset_atlas_types.csv`` as ``{(slice, r3): {column: (n, n) array}}``.

    Rows are in the order of :meth:`cuspidal.studies.atlas.Slice.grid` (``x``
    fastest); each block also holds ``'slice'`` (the :class:`~cuspidal.studies.atlas.Slice`)
    and ``'n'``.
    """
    rows = tables.read_csv(paths.data_file(TYPES_FILE))
    blocks: dict = {}
    for r in rows:
        blocks.setdefault((r["slice"], float(r["r3"])), []).append(r)
    out = {}
    for key, rs in blocks.items():
        n = int(round(len(rs) ** 0.5))
        if n * n != len(rs):
            raise ValueError(f"{TYPES_FILE}: block {key} has {len(rs)} rows, not a square grid")
        d: dict = {"slice": atlas.SLICES[key[0]], "n": n}
        for c in TYPE_COLUMNS[2:]:
            d[c] = atlas.column_array(c, [r[c] for r in rs]).reshape(n, n)
        out[key] = d
    return out


def main(argv: list[str] | None = None) -> None:
    """``python -m cuspidal.studies.offset_atlas [--n N] [--workers W]``: write :data:`TYPES_FILE`."""
    ap = argparse.ArgumentParser(prog="python -m cuspidal.studies.offset_atlas",
                                 description="classify the atlas slices with an offset r3")
    ap.add_argument("--n", type=int, default=TYPE_GRID, help=f"grid size per slice (default {TYPE_GRID})")
    ap.add_argument("--workers", type=int, default=1, help="processes (default 1)")
    args = ap.parse_args(argv)
    print(write_types(n=args.n, workers=args.workers))


if __name__ == "__main__":  # pragma: no cover
    main()
