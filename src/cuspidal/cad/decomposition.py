"""The open CAD of the positive octant (order ``d3``, ``r2``, ``d4``) and its cells.

Projection in the order ``d4``, then ``r2`` (:func:`.projection.project`) of
the surfaces of :func:`.projection.elimination`; the critical values of
``d3`` are the positive roots of level 1, the spurious ones are certified
(:func:`.certificates.certify_spurious`) and dropped, the others bound the
zones.  Over a rational sample of each zone the ``(d3, r2)`` stack
(:func:`r2_sections`), over a rational sample of each ``r2``-cell the ``d4``
stack (:func:`d4_sections`); each open cell gets the simplest rational
sample point.  Labels ``(i, j, k)`` are 1-based, in increasing order.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

from cuspidal.singular import surfaces

from .certificates import certify_spurious
from .flintpoly import to_sympy, univariate
from .projection import elimination, project
from .roots import Root, positive_roots, samples, simplest_between, stack

__all__ = [
    "CAD",
    "Cell",
    "CriticalValue",
    "PAPER_NAMES",
    "cad",
    "cells",
    "r2_sections",
    "d4_sections",
    "separating_surfaces",
    "other_surfaces",
]

#: Names of the paper's printed surfaces (Section 3) among ours.
PAPER_NAMES = {s.name: s.paper_name for s in surfaces.CATALOGUE if s.paper_name}


@dataclass(frozen=True)
class CriticalValue:
    """A critical value of ``d3`` (a root of a level-1 projection factor)."""

    root: Root
    spurious: bool
    certificate: str


@dataclass(frozen=True)
class CAD:
    """The result of :func:`cad`."""

    level3: dict  # name -> sympy expr in d3, r2, d4 (the surfaces of elimination)
    level2: dict  # name -> sympy expr in d3, r2
    level1: dict  # name -> sympy expr in d3
    dropped: dict  # name -> (sympy expr, reason) : factors with no zero in the orthant
    critical_values: tuple  # CriticalValue, every positive root of level1, sorted
    zones: tuple  # non-spurious critical values (Root), sorted
    cells: tuple  # Cell
    level3_flint: dict
    level2_flint: dict
    level1_flint: dict


@dataclass(frozen=True)
class Cell:
    """An open cell of the CAD with its rational sample point.

    ``*_lo``/``*_hi`` are the bounding roots (float values, the defining
    polynomial's name; ``0.0``/'octant' for a face of the octant,
    ``inf``/'' for no bound).  The ``r2`` bounds are evaluated at the sample
    ``d3``, the ``d4`` bounds at the sample ``(d3, r2)``.
    """

    i: int
    j: int
    k: int
    d3: float
    r2: float
    d4: float
    d3_exact: Fraction
    r2_exact: Fraction
    d4_exact: Fraction
    d3_lo: float
    d3_lo_poly: str
    d3_hi: float
    d3_hi_poly: str
    r2_lo: float
    r2_lo_poly: str
    r2_hi: float
    r2_hi_poly: str
    d4_lo: float
    d4_lo_poly: str
    d4_hi: float
    d4_hi_poly: str

    @property
    def label(self) -> tuple:
        """``(i, j, k)``."""
        return (self.i, self.j, self.k)


def _levels() -> tuple[dict, dict, dict, dict]:
    """The flint polynomials of levels 3, 2, 1 (by name) and the dropped factors."""
    elim = elimination()
    level3 = {f.name: f.poly for f in elim["factors"] if f.kept}
    dropped = {f.name: (f.expr, f.reason) for f in elim["factors"] if not f.kept}
    p2 = project(level3, "d4")
    level2 = {n: e["poly"] for n, e in p2.items() if e["kept"]}
    dropped.update({n: (to_sympy(e["poly"]), e["reason"]) for n, e in p2.items() if not e["kept"]})
    level1 = {}
    for n, e in project(level2, "r2").items():
        if e["kept"]:
            level1[str(to_sympy(e["poly"]))] = e["poly"]
        else:
            dropped[n] = (to_sympy(e["poly"]), e["reason"])
    return level3, level2, level1, dropped


def _critical_values(level2: dict, level1: dict) -> tuple[list, tuple]:
    """Every positive root of level 1 (certified spurious or not), and the zone boundaries."""
    crit = positive_roots({n: univariate(f, "d3") for n, f in level1.items()}, "d3")
    between = samples(crit)
    cvs = []
    for idx, c in enumerate(crit):
        spurious, cert = certify_spurious(level2, c, between[idx], between[idx + 1])
        cvs.append(CriticalValue(c, spurious, cert))
    return cvs, tuple(cv.root for cv in cvs if not cv.spurious)


def _zone_samples(zones, crit) -> list:
    """Simplest rational in each zone, avoiding the spurious critical values."""
    out = []
    lo = Fraction(0)
    bounds = list(zones) + [None]
    spur = [c for c in crit if c not in zones]
    for z in bounds:
        hi = z.lo if z is not None else math.inf
        x = simplest_between(lo, hi)
        # step past a spurious value if the simplest rational lies in its interval
        for c in spur:
            if c.lo <= x <= c.hi:
                x = simplest_between(c.hi, hi)
        out.append(x)
        lo = z.hi if z is not None else lo
    return out


def _bound(root, lower: bool):
    if root is None:
        return (0.0, "octant") if lower else (math.inf, "")
    return (root.value, root.name)


def _neighbours(roots: list, n: int) -> tuple:
    """The roots below and above the ``n``-th (1-based) interval they cut out."""
    return (roots[n - 2] if n >= 2 else None), (roots[n - 1] if n - 1 < len(roots) else None)


def _cells(level3: dict, level2: dict, zones: tuple, zone_samples: list) -> tuple:
    out = []
    for i, d3s in enumerate(zone_samples, start=1):
        d3_lo, d3_hi = _neighbours(list(zones), i)
        s2 = stack(level2, "r2", {"d3": d3s})
        for j, r2s in enumerate(samples(s2), start=1):
            r2_lo, r2_hi = _neighbours(s2, j)
            s3 = stack(level3, "d4", {"d3": d3s, "r2": r2s})
            for k, d4s in enumerate(samples(s3), start=1):
                d4_lo, d4_hi = _neighbours(s3, k)
                out.append(Cell(
                    i, j, k, float(d3s), float(r2s), float(d4s), d3s, r2s, d4s,
                    *_bound(d3_lo, True), *_bound(d3_hi, False),
                    *_bound(r2_lo, True), *_bound(r2_hi, False),
                    *_bound(d4_lo, True), *_bound(d4_hi, False),
                ))
    return tuple(out)


@lru_cache(maxsize=None)
def cad() -> CAD:
    """Compute the open CAD of the positive octant (order d3, r2, d4) from scratch.

    Returns
    -------
    CAD
        Polynomials of the three levels (by name), the dropped factors, the
        critical values of ``d3`` (spurious or not, with certificates), the
        zones and the cells.
    """
    level3_f, level2_f, level1_f, dropped = _levels()
    cvs, zones = _critical_values(level2_f, level1_f)
    zone_samples = _zone_samples(zones, [cv.root for cv in cvs])
    out = _cells(level3_f, level2_f, zones, zone_samples)
    return CAD({n: to_sympy(f) for n, f in level3_f.items()},
               {n: to_sympy(f) for n, f in level2_f.items()},
               {n: to_sympy(f) for n, f in level1_f.items()},
               dropped, tuple(cvs), zones, out, level3_f, level2_f, level1_f)


def cells() -> tuple:
    """The open cells, sorted by label ``(i, j, k)``."""
    return cad().cells


def r2_sections(d3) -> tuple[Root, ...]:
    """The sections of the ``(d3, r2)`` stack over ``d3``: positive roots in ``r2``.

    The roots of the level-2 polynomials at the exact value ``d3`` (a float
    is taken as ``Fraction(d3)``), sorted, each named by its polynomial.

    Raises
    ------
    ValueError
        If ``d3`` is not generic for the stack (a leading coefficient or a
        value at ``r2 = 0`` vanishes, or two sections meet).
    """
    return tuple(stack(cad().level2_flint, "r2", {"d3": Fraction(d3)}))


def d4_sections(*, d3, r2) -> tuple[Root, ...]:
    """The sections over ``(d3, r2)``: positive roots in ``d4`` of the level-3 surfaces.

    Keyword-only (the CAD's order); exact values as in :func:`r2_sections`.
    """
    return tuple(stack(cad().level3_flint, "d4", {"d3": Fraction(d3), "r2": Fraction(r2)}))


def separating_surfaces() -> dict:
    """Every polynomial the CAD uses, ``name -> sympy expr`` in ``d3, d4, r2``.

    Level 3 (the five surfaces of :func:`.projection.elimination`), level 2
    (cylinders over curves of the ``(d3, r2)`` plane) and the non-spurious
    level-1 factors (planes ``d3 = c``), in that order, under the CAD's
    names (a polynomial of two levels appears twice).  The same polynomials
    are the CAD entries of :data:`cuspidal.singular.surfaces.CATALOGUE`.
    """
    c = cad()
    out = dict(c.level3)
    out.update(c.level2)
    used = {z.name for z in c.zones}
    out.update({n: e for n, e in c.level1.items() if n in used})
    return out


def other_surfaces() -> dict:
    """The surfaces of :data:`cuspidal.singular.surfaces.CATALOGUE` that are not the CAD's, as before.

    ``d4_eq_d3`` (``d4 - d3``, the lines ``d3 + d4 cos theta3 = 0`` of
    singular points appear) and ``lines_tangent``, ``(d4^2 - d3^2)(1 - d3)^2
    - r2^2 d3^2``: the tangency of these lines with the curves F2, which is
    the CAD's ``cusp_on_z0_minus`` with the opposite sign (kept for
    ``data/atlas_surfaces.json``).
    """
    return {
        "d4_eq_d3": surfaces.surface("d4_eq_d3").polynomial,
        "lines_tangent": -surfaces.surface("lines_tangent").polynomial,
    }
