"""Points drawn inside a cell of the CAD (for :mod:`cuspidal.studies.cellsweep`): the fibres of a cell, seeded draws.

:func:`cell_fibres` gives the extent of a cell's coordinates (cut by the
floating-point positive roots of the CAD's polynomials, an unbounded fibre
truncated by :data:`FIBRE_CAPS`); :func:`draw_samples` draws points
cylindrically inside a cell with a seeded generator.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import sympy as sp

from cuspidal import cad
from cuspidal.base.tolerances import FIBRE_ROOT_IMAG_TOL, SAMPLE_MARGIN, TINY
from cuspidal.model import symbolic_family

__all__ = ["FIBRE_CAPS", "cell_fibres", "draw_samples"]

#: Where an unbounded fibre is truncated for drawing points (``d3``, ``r2``,
#: ``d4``): at ``max(cap, 2 x the interval's lower end)``.
FIBRE_CAPS = (3.0, 3.0, 4.0)


@lru_cache(maxsize=None)
def _stacks():
    """Floating-point evaluators of the CAD's polynomials: ``(zones, level2,
    level3)``, the zone boundaries in ``d3`` and, per level, functions giving
    the coefficients (highest first) in ``r2`` at ``d3``, in ``d4`` at ``(d3, r2)``."""
    c = cad.cad()
    d3, r2, d4 = symbolic_family.SYM.d3, symbolic_family.SYM.r2, symbolic_family.SYM.d4

    def coeff_funs(polys, var, args):
        return tuple(sp.lambdify(args, sp.Poly(sp.expand(e), var).all_coeffs(), "math")
                     for e in polys.values())

    zones = tuple(float(z.value) for z in c.zones)
    return zones, coeff_funs(c.level2, r2, (d3,)), coeff_funs(c.level3, d4, (d3, r2))


def _float_roots(funs, *args) -> np.ndarray:
    """Sorted positive real roots, in floating point, of the polynomials whose
    coefficients ``funs`` give at ``args`` (sampling only: membership of the
    drawn points is decided exactly by :func:`cuspidal.cad.locate_cell`)."""
    roots = []
    for f in funs:
        cs = np.array(f(*args), dtype=float)
        nz = np.flatnonzero(cs)
        if len(nz) == 0 or len(cs) - nz[0] < 2:
            continue
        r = np.roots(cs[nz[0]:])
        r = r[np.abs(r.imag) <= FIBRE_ROOT_IMAG_TOL * (1.0 + np.abs(r))].real
        roots.extend(float(x) for x in r if x > 0.0)
    return np.sort(np.array(roots, dtype=float))


def _interval(roots: np.ndarray, index: int, cap: float) -> tuple[float, float]:
    """The ``index``-th (1-based) open interval of ``(0, inf)`` cut at ``roots``."""
    edges = np.concatenate([[0.0], roots, [math.inf]])
    if not 1 <= index < len(edges):
        raise ValueError(f"no interval number {index} (there are {len(edges) - 1})")
    lo, hi = float(edges[index - 1]), float(edges[index])
    return lo, (hi if math.isfinite(hi) else max(cap, 2.0 * lo))


def cell_fibres(cell: cad.Cell, *, d3: float | None = None, r2: float | None = None,
                caps: tuple[float, float, float] = FIBRE_CAPS) -> dict[str, tuple[float, float]]:
    """The ``d3`` extent of zone ``i``, the ``r2`` fibre of cell ``(i, j)`` over
    ``d3`` and the ``d4`` fibre of cell ``(i, j, k)`` over ``(d3, r2)``.

    The fibres are cut by the floating-point positive roots of the CAD's
    polynomials of each level; an unbounded one is truncated at
    ``max(cap, 2 x its lower end)``.  Defaults: the cell's sample point.
    """
    zones, lev2, lev3 = _stacks()
    d3 = cell.d3 if d3 is None else d3
    r2 = cell.r2 if r2 is None else r2
    return {"d3": _interval(np.array(zones), cell.i, caps[0]),
            "r2": _interval(_float_roots(lev2, d3), cell.j, caps[1]),
            "d4": _interval(_float_roots(lev3, d3, r2), cell.k, caps[2])}


def _uniform(rng: np.random.Generator, lo: float, hi: float, margin: float) -> float:
    pad = margin * max(hi - lo, TINY)
    return float(rng.uniform(lo + pad, hi - pad))


def draw_samples(cell: cad.Cell, n: int, rng: np.random.Generator,
                 caps: tuple[float, float, float] = FIBRE_CAPS,
                 margin: float = SAMPLE_MARGIN) -> np.ndarray:
    """``n`` points drawn cylindrically inside ``cell``, rows ``(d3, r2, d4)``
    (the CAD's order).

    ``d3`` uniform in the extent of zone ``i``, then ``r2`` in the fibre of
    cell ``(i, j)`` over it, then ``d4`` in the fibre of ``(i, j, k)`` over
    ``(d3, r2)`` (:func:`cell_fibres`), each a relative ``margin`` away from
    the ends.  A stack whose number of sections differs from the sample
    point's (floating-point roots merging near the octant's faces) is drawn
    again.  Membership is checked exactly afterwards (see :func:`~cuspidal.studies.cellsweep.sweep`).
    """
    _, lev2, lev3 = _stacks()
    n2 = len(_float_roots(lev2, cell.d3))
    n3 = len(_float_roots(lev3, cell.d3, cell.r2))
    lo3, hi3 = cell_fibres(cell, caps=caps)["d3"]
    out = np.empty((n, 3))
    for s in range(n):
        for _attempt in range(1000):
            d3 = _uniform(rng, lo3, hi3, margin)
            roots2 = _float_roots(lev2, d3)
            if len(roots2) != n2:
                continue
            r2 = _uniform(rng, *_interval(roots2, cell.j, caps[1]), margin)
            roots3 = _float_roots(lev3, d3, r2)
            if len(roots3) != n3:
                continue
            out[s] = (d3, r2, _uniform(rng, *_interval(roots3, cell.k, caps[2]), margin))
            break
        else:  # pragma: no cover
            raise RuntimeError(f"could not draw a point inside cell {cell.label}")
    return out
