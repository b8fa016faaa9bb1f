"""The five ``d3`` slices of the explorer: their points, the map's curves, their files."""
from __future__ import annotations

import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from cuspidal.base import paths
from cuspidal.base.tolerances import IMAG_TOL, LABEL_GAP, MIN_GAP
from cuspidal.studies.dense_atlas.labels import load_surfaces, positive_real_roots

from .data import write_data
from .polylines import QUANTUM, round4
from .record import record

__all__ = ["SLICE_D3", "R2_MAX", "D4_MAX", "N_R2", "N_D4", "slice_points", "map_curves",
           "write_slices"]

#: The ``d3`` of the five slices (one per zone; the values of Table 4).
SLICE_D3 = (0.21, 0.75, 1.11, 1.36, 1.97)
#: The slice rectangle ``0 < r2 <= R2_MAX``, ``0 < d4 <= D4_MAX``.
R2_MAX, D4_MAX = 1.2, 3.0
#: Regular grid of each slice (midpoints), before the cells' midpoints are added.
N_R2, N_D4 = 12, 20


def _midpoints(cuts: np.ndarray, top: float) -> list[float]:
    edges = np.concatenate([[0.0], np.sort(cuts[(cuts > 0) & (cuts < top)]), [top]])
    return [0.5 * (a + b) for a, b in zip(edges[:-1], edges[1:]) if b - a > MIN_GAP]


def slice_points(d3: float) -> list[tuple[float, float]]:
    """Points ``(r2, d4)`` of the slice at ``d3``, sorted by ``r2`` then ``d4``.

    The ``r2`` values: :data:`N_R2` midpoints of a regular subdivision of
    ``(0, R2_MAX]`` and the midpoint of every interval between consecutive
    roots in ``r2`` of the CAD's level-2 polynomials at ``d3``.  In each such
    column, the ``d4`` values: :data:`N_D4` regular midpoints and the midpoint
    of every interval between consecutive roots in ``d4`` of the level-3
    polynomials, so that every cell the column crosses has a point.
    Values are rounded to 6 digits (the page shows them).
    """
    _, lvl2, lvl3 = load_surfaces()
    reg_r2 = (np.arange(N_R2) + 0.5) * R2_MAX / N_R2
    r2s = sorted(set(np.round(np.concatenate(
        [reg_r2, _midpoints(positive_real_roots(lvl2, (d3,)), R2_MAX)]), 6)))
    reg_d4 = (np.arange(N_D4) + 0.5) * D4_MAX / N_D4
    out = []
    for r2 in r2s:
        cuts = positive_real_roots(lvl3, (d3, r2))
        d4s = sorted(set(np.round(np.concatenate([reg_d4, _midpoints(cuts, D4_MAX)]), 6)))
        # a rounded point must not fall on a cut
        d4s = [v for v in d4s if not (cuts.size and np.min(np.abs(cuts - v)) < LABEL_GAP)]
        out.extend((float(r2), float(v)) for v in d4s)
    return out


def map_curves(d3: float, n: int = 241) -> list[dict]:
    """The CAD's level-3 curves on the slice at ``d3``: ``[{name, r2: [...], d4: [...]}]``.

    For each polynomial, its positive roots in ``d4`` on ``n`` values of
    ``r2``, sorted, one polyline per root rank (``null`` where the rank has no
    root), plus vertical lines at the level-2 roots in ``r2``.
    """
    import sympy as sp

    raw = json.loads(paths.data_file("atlas_surfaces.json").read_text(encoding="utf-8"))
    s3, s2, s4 = sp.symbols("d3 r2 d4")
    r2s = (np.arange(n) + 0.5) * R2_MAX / n
    curves = []
    for name, e in sorted(raw["level3"].items()):
        p = sp.Poly(sp.sympify(e, locals={"d3": s3, "r2": s2, "d4": s4}).subs(s3, d3), s4)
        cf = [sp.lambdify(s2, c, "numpy") for c in p.all_coeffs()]
        rows = []
        for r2 in r2s:
            c = np.array([float(f(r2)) for f in cf])
            c = c[np.flatnonzero(np.abs(c) > 0)[0]:] if np.any(c) else c
            rt = np.roots(c) if c.size > 1 else np.array([])
            real = np.sort(rt[np.abs(rt.imag) <= IMAG_TOL * (1 + np.abs(rt.real))].real)
            rows.append(real[(real > 0) & (real < D4_MAX * 1.05)])
        for rank in range(max(len(r) for r in rows)):
            d4 = [(round4(r[rank]) if len(r) > rank else None) for r in rows]
            if any(v is not None for v in d4):
                curves.append({"name": name, "r2": [round4(v) for v in r2s], "d4": d4})
    _, lvl2, _ = load_surfaces()
    for v in positive_real_roots(lvl2, (d3,)):
        if v < R2_MAX:
            curves.append({"name": "level 2", "r2": [round4(v), round4(v)], "d4": [0, D4_MAX]})
    return curves


def write_slices(workers: int = 2, d3s=SLICE_D3, progress: bool = True) -> list[Path]:
    """Compute and write ``slice_d3-*.json`` and ``index.json``; returns the paths."""
    from tqdm.auto import tqdm

    written = []
    index = {"slices": [], "quantum": QUANTUM, "r2_max": R2_MAX, "d4_max": D4_MAX}
    for d3 in d3s:
        pts = slice_points(d3)
        args = [(d3, r2, d4) for r2, d4 in pts]
        with ProcessPoolExecutor(max_workers=workers) as ex:
            it = ex.map(record, args, chunksize=8)
            recs = list(tqdm(it, total=len(args), desc=f"d3={d3}", disable=not progress))
        name = f"slice_d3-{d3:g}"
        written.append(write_data(name, {"d3": d3, "points": recs}))
        index["slices"].append({"d3": d3, "file": name + ".js", "n_points": len(recs),
                                "curves": map_curves(d3)})
    written.append(write_data("index", index))
    return written
