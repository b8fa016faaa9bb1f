"""The number of cusps over the twist angles ``(alpha2, alpha3)`` at fixed lengths (``data/twist_map.csv``).

The map of the chapter "Any 3R" (``book/12_any_3r``): for each set of lengths of :data:`LENGTHS`
(lengths over ``d2``, ``r3 = r4 = 0``), the exact number of cusp points
(:func:`~cuspidal.features.cusps.cusp_points`, the general model of
:mod:`~cuspidal.features.general_cusps`) at the centres of an ``N x N`` grid
of the quarter ``0 < alpha2, alpha3 < pi/2``.  The quarter is a fundamental
domain: the IK polynomial ``P(t; R, z)`` of ``(alpha2, alpha3)`` is that of
``(-alpha2, alpha3)``, of ``(alpha2, -alpha3)`` at ``-t``, of ``(pi -
alpha2, alpha3)`` at ``-z`` and, when ``r3 + r4 = 0``, of ``(alpha2, pi -
alpha3)`` at ``-t`` (derived in that chapter; the tests check it on the
counts), so :func:`unfold` gives the whole square ``[-pi, pi]^2`` from the
quarter.  A point whose count the exact route cannot decide (a degenerate
design) is written ``-1``.  ``make data`` writes the file (``cuspidal data
twists``); the chapter reads it; the tests recompute a seeded subset of its
rows.
"""
from __future__ import annotations

import multiprocessing as mp

import numpy as np

from cuspidal.base import paths, tables
from cuspidal.features.cusps import cusp_points
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.kinematics import Manipulator

__all__ = ["TWIST_FILE", "TWIST_COLUMNS", "LENGTHS", "N", "UNDECIDED", "grid_angles",
           "twist_items", "twist_row", "twist_rows", "write_twist_map", "read_twist_map",
           "unfold"]

#: The file of ``data/``.
TWIST_FILE = "twist_map.csv"
#: The lengths ``(d3, d4, r2)`` of the maps: the paper's Figure 1 and Table 4 (e).
LENGTHS = {"fig1": (2.0, 1.5, 1.0), "e": (0.75, 0.85, 0.52)}
#: Grid points per twist angle over ``(0, pi/2)`` (cell centres: no point on a line
#: ``alpha = 0`` or ``pi/2``).
N = 40
#: The count written where the exact route cannot decide (``ModelNotAvailable``).
UNDECIDED = -1
#: Columns of the file; ``i, j`` index ``alpha2, alpha3`` in :func:`grid_angles`.
TWIST_COLUMNS = ("lengths", "d3", "d4", "r2", "i", "j", "alpha2", "alpha3", "n_cusps")


def grid_angles(n: int = N) -> np.ndarray:
    """The centres ``(k + 1/2) pi / (2 n)``, ``k = 0 .. n-1``, of the quarter's cells.

    Examples
    --------
    >>> a = grid_angles(4)
    >>> bool(a[0] > 0 and a[-1] < np.pi / 2), len(a)
    (True, 4)
    """
    return (np.arange(n) + 0.5) * (np.pi / 2) / n


def twist_items(n: int = N) -> list[tuple]:
    """``(name, d3, d4, r2, i, j, alpha2, alpha3)`` of every grid point, lengths by lengths."""
    a = grid_angles(n)
    return [(name, *p, i, j, float(a[i]), float(a[j]))
            for name, p in LENGTHS.items() for i in range(n) for j in range(n)]


def twist_row(item: tuple) -> dict[str, object]:
    """The row of one item of :func:`twist_items`: its exact number of cusps."""
    name, d3, d4, r2, i, j, a2, a3 = item
    m = Manipulator.from_dh(alpha2=a2, alpha3=a3, d3=d3, d4=d4, r2=r2)
    try:
        count = len(cusp_points(m))
    except ModelNotAvailable:
        count = UNDECIDED
    return {"lengths": name, "d3": d3, "d4": d4, "r2": r2, "i": i, "j": j,
            "alpha2": a2, "alpha3": a3, "n_cusps": count}


def twist_rows(workers: int = 2, n: int = N) -> list[dict[str, object]]:
    """:func:`twist_row` of every item (ordered map over ``workers`` processes: the rows
    do not depend on ``workers``)."""
    items = twist_items(n)
    if workers == 1:
        return [twist_row(it) for it in items]
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    with ctx.Pool(workers) as pool:
        return list(pool.imap(twist_row, items, chunksize=32))


def write_twist_map(workers: int = 2) -> str:
    """Write ``data/twist_map.csv`` (:func:`twist_rows`); returns its path."""
    return tables.write_csv(paths.data_file(TWIST_FILE), twist_rows(workers), TWIST_COLUMNS)


def read_twist_map() -> dict[str, dict[str, object]]:
    """The file as ``{name: {"lengths": (d3, d4, r2), "angles": (n,) array, "n_cusps": (n, n)
    int array}}``, ``n_cusps[i, j]`` at ``(alpha2, alpha3) = (angles[i], angles[j])``."""
    rows: dict[str, list] = {}
    for r in tables.read_csv(paths.data_file(TWIST_FILE)):
        rows.setdefault(r["lengths"], []).append(r)
    out = {}
    for name, rs in rows.items():
        n = max(int(r["i"]) for r in rs) + 1
        counts = np.full((n, n), UNDECIDED, dtype=int)
        angles = np.zeros(n)
        for r in rs:
            i, j = int(r["i"]), int(r["j"])
            counts[i, j] = int(r["n_cusps"])
            angles[i] = float(r["alpha2"])
        out[name] = {"lengths": tuple(float(rs[0][c]) for c in ("d3", "d4", "r2")),
                     "angles": angles, "n_cusps": counts}
    return out


def unfold(quarter: np.ndarray) -> np.ndarray:
    """The ``(4n, 4n)`` map of ``[-pi, pi]^2`` from the ``(n, n)`` quarter ``(0, pi/2)^2``.

    By the reflections ``alpha -> -alpha`` and ``alpha -> pi - alpha`` of each
    twist (module docstring; ``r3 + r4 = 0``): the cell centres of the square
    are ``-pi + (k + 1/2) pi / (2 n)``, ``k = 0 .. 4n-1``, along each axis.

    Examples
    --------
    >>> q = np.arange(4).reshape(2, 2)
    >>> full = unfold(q)
    >>> full.shape, int(full[4, 4]), int(full[3, 3]), int(full[4, 6]), int(full[6, 0])
    ((8, 8), 0, 0, 1, 2)
    """
    q = np.asarray(quarter)
    half = np.concatenate([q, q[::-1]], axis=0)  # alpha2 in (0, pi): pi - alpha2 mirrors
    half = np.concatenate([half, half[:, ::-1]], axis=1)  # alpha3 in (0, pi)
    full = np.concatenate([half[::-1], half], axis=0)  # -alpha2
    return np.concatenate([full[:, ::-1], full], axis=1)  # -alpha3
