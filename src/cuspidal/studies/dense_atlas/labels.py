"""CAD cell labels of grid points, and the CAD's polynomials in floats (``data/atlas_surfaces.json``).

:func:`label_points` labels the points by :func:`cuspidal.cad.locate_cells`
(float roots with certified error bounds, the exact
:func:`cuspidal.cad.locate_cell` near a boundary): the labels are exact, a
point on a cell boundary gets label 0.  :func:`load_surfaces` and
:func:`positive_real_roots` give the CAD's polynomials and their roots in
floats (for the explorer's slices).
"""
from __future__ import annotations

import functools
import json

import numpy as np

from cuspidal.base import paths
from cuspidal.base.tolerances import IMAG_TOL
from cuspidal.cad import locate_cells

__all__ = ["load_surfaces", "positive_real_roots", "label_points"]


@functools.lru_cache(maxsize=1)
def load_surfaces():
    """Zones, and the coefficient functions of the level-2 (in r2) and level-3 (in d4) polynomials."""
    import sympy as sp

    raw = json.loads(paths.data_file("atlas_surfaces.json").read_text(encoding="utf-8"))
    d3, r2, d4 = sp.symbols("d3 r2 d4")
    loc = {"d3": d3, "r2": r2, "d4": d4}

    def coeff_funcs(exprs, var, args):
        out = []
        for e in exprs:
            p = sp.Poly(sp.sympify(e, locals=loc), var)
            if p.degree() < 1:
                continue  # no root in this variable (e.g. a factor of d3 only)
            out.append([sp.lambdify(args, c, "numpy") for c in p.all_coeffs()])
        return out

    zones = np.sort(np.array(list(raw["zones"].values()), dtype=float))
    lvl2 = tuple(coeff_funcs(raw["level2"].values(), r2, (d3,)))
    lvl3 = tuple(coeff_funcs(raw["level3"].values(), d4, (d3, r2)))
    return zones, lvl2, lvl3


def positive_real_roots(coeff_sets, args) -> np.ndarray:
    """Sorted distinct positive real roots of the polynomials ``coeff_sets`` at ``args``.

    ``coeff_sets`` holds, per polynomial, its coefficient functions (highest
    degree first, as :func:`load_surfaces` gives them); leading zeros are dropped.
    """
    roots = []
    for funcs in coeff_sets:
        c = np.array([float(f(*args)) for f in funcs])
        nz = np.flatnonzero(np.abs(c) > 0)
        if nz.size == 0:
            continue
        c = c[nz[0]:]
        if c.size < 2:
            continue
        r = np.roots(c)
        real = r[np.abs(r.imag) <= IMAG_TOL * (1 + np.abs(r.real))].real
        roots.extend(real[real > 0])
    return np.unique(np.array(roots, dtype=float))


def label_points(points) -> np.ndarray:
    """CAD labels ``(i, j, k)`` of rows ``(d3, r2, d4)``; 0 where a point is on a boundary.

    ``i`` counts the zones below ``d3``, ``j`` the positive roots in ``r2`` of
    the CAD's level-2 polynomials at ``d3``, ``k`` those in ``d4`` of its
    level-3 polynomials at ``(d3, r2)`` (each plus one), exactly:
    :func:`cuspidal.cad.locate_cells` with ``on_boundary="mark"`` (whose
    boundary row is ``(0, 0, 0)``; roots
    computed once per distinct ``d3`` and per distinct ``(d3, r2)``).
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    labels = locate_cells(d3=pts[:, 0], r2=pts[:, 1], d4=pts[:, 2], on_boundary="mark")
    return labels.astype(np.int8)
