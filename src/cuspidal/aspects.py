"""Aspects: connected components of the joint torus minus the singular set.

Every singular curve of this family is a graph over ``theta2`` (see
:mod:`cuspidal.singularities`): the two ``F2`` curves and, for ``d4 > d3``,
the two ``F1`` lines ``theta3 = +-arccos(-d3/d4)``.  Between two consecutive
values of ``theta2`` at which curves cross, the curves keep their cyclic order
along ``theta3``, and the torus is cut into bands, one above each curve.  At a
crossing the two curves swap and the band between them is pinched to a point;
all other bands go on.  The aspects are the classes of bands joined across the
crossings (a union-find over the arrangement; exact, no sampling grid).

Two counts are returned:

``n_aspects``
    The definition (paper, Section 2.1): components of the torus minus the
    singular set.  A pinched band is cut at the crossing point.
``n_aspects_merged``
    Regions that touch only at a crossing point are taken as one (the pinched
    band is joined through the crossing).  These are the components of the
    closure of ``{det J > 0}`` and ``{det J < 0}`` glued at crossings, which
    is what a sign plot of ``det J`` shows.

Which one the paper uses: it gives 4 aspects for every non-generic cell.  A
non-generic manipulator of this family has an F1 line crossing an F2 curve at
two points ``theta2 = +-phi``; the band between them is pinched twice, into
two lens-shaped regions, so the definition gives 5 aspects and the merged
count 4 (e.g. Table 4 (e), ``d3 = 0.75, d4 = 0.85, r2 = 0.52``).  The paper's
4 is therefore the merged count: regions of one sign of ``det J`` that touch
at a crossing point were taken as one aspect, as a sign plot suggests.  The
Analysis chapter compares both counts with its tables.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .kinematics import Manipulator
from .singularities import crossing_points, f1_theta3, f2_theta3, wrap

__all__ = ["Aspects", "aspects", "count_aspects"]


@dataclass(frozen=True)
class Aspects:
    """Result of the aspect computation.

    Attributes
    ----------
    n_aspects : int
        Components of the torus minus the singular set (the definition).
    n_aspects_merged : int
        The same, regions touching only at a crossing taken as one.
    crossings : ndarray, shape (n, 2)
        The crossing points ``(theta2, theta3)`` of singular curves.
    samples : ndarray, shape (n_aspects, 2)
        One interior point ``(theta2, theta3)`` per aspect.
    tangency : bool
        True if two curves touch without crossing (a degenerate manipulator).
    """

    n_aspects: int
    n_aspects_merged: int
    crossings: np.ndarray
    samples: np.ndarray
    tangency: bool


def _curve_values(m: Manipulator, theta2: float) -> np.ndarray:
    vals = [f2_theta3(m, theta2, 0), f2_theta3(m, theta2, 1)]
    vals += list(f1_theta3(m))
    return wrap(np.array(vals, dtype=float))


def _cyclic_order(vals: np.ndarray) -> list[int]:
    return [int(i) for i in np.argsort(vals, kind="stable")]


def _gap_sample(vals: np.ndarray, order: list[int], pos: int) -> float:
    lo = vals[order[pos]]
    hi = vals[order[(pos + 1) % len(order)]]
    if pos + 1 == len(order):
        hi = hi + 2.0 * np.pi
    return float(wrap(0.5 * (lo + hi)))


def aspects(m: Manipulator) -> Aspects:
    """Aspects of ``m`` with both counting conventions (see module doc).

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> a = aspects(Manipulator(2, 1.5, 1))     # paper, Figure 1: d4 < d3
    >>> a.n_aspects, a.n_aspects_merged
    (2, 2)
    """
    ncurves = 2 + len(f1_theta3(m))
    cross = crossing_points(m)
    if len(cross) == 0:
        vals = _curve_values(m, 0.0)
        order = _cyclic_order(vals)
        samples = np.array([(0.0, _gap_sample(vals, order, p)) for p in range(ncurves)])
        tangency = m.d3 == m.d4
        return Aspects(ncurves, ncurves, cross, samples, tangency)
    c2s = np.unique(np.round(cross[:, 0], 13))
    tangency = len(c2s) < len(cross)
    n = len(c2s)
    # interval j = (c2s[j], c2s[j+1]) cyclically
    mids = [
        0.5 * (c2s[j] + (c2s[j + 1] if j + 1 < n else c2s[0] + 2.0 * np.pi)) for j in range(n)
    ]
    vals = [_curve_values(m, float(wrap(t))) for t in mids]
    orders = [_cyclic_order(v) for v in vals]
    parent = list(range(n * ncurves))
    parent_m = list(range(n * ncurves))

    def find(p, x):
        while p[x] != x:
            p[x] = p[p[x]]
            x = p[x]
        return x

    def union(p, a, b):
        ra, rb = find(p, a), find(p, b)
        if ra != rb:
            p[rb] = ra

    for j in range(n):
        jn = (j + 1) % n
        left, right = orders[j], orders[jn]
        # the curves meeting at this crossing, adjacent in the cyclic order
        v = _curve_values(m, float(c2s[jn]))
        pinched = set()
        for pos in range(ncurves):
            a, b = left[pos], left[(pos + 1) % ncurves]
            if abs(float(wrap(v[a] - v[b]))) < 1e-9:
                pinched.add(pos)
        if not pinched:
            raise RuntimeError(f"cannot follow the singular curves of {m} across a crossing")
        swapped = list(left)
        for pos in pinched:
            q = (pos + 1) % ncurves
            swapped[pos], swapped[q] = swapped[q], swapped[pos]
        rot = None
        for target in (swapped, list(left)):  # crossing, else touching (tangency)
            for k in range(ncurves):
                if right[k:] + right[:k] == target:
                    rot = k
                    break
            if rot is not None:
                if target is not swapped:
                    tangency = True
                break
        if rot is None:
            raise RuntimeError(f"cannot follow the singular curves of {m} across a crossing")
        for pos in range(ncurves):
            a, b = j * ncurves + pos, jn * ncurves + (pos + rot) % ncurves
            union(parent_m, a, b)
            if pos not in pinched:
                union(parent, a, b)
    roots: dict[int, tuple[float, float]] = {}
    for j in range(n):
        for pos in range(ncurves):
            rt = find(parent, j * ncurves + pos)
            if rt not in roots:
                roots[rt] = (float(wrap(mids[j])), _gap_sample(vals[j], orders[j], pos))
    n_merged = len({find(parent_m, x) for x in range(n * ncurves)})
    samples = np.array(sorted(roots.values()))
    return Aspects(len(roots), n_merged, cross, samples, tangency)


def count_aspects(m: Manipulator) -> int:
    """Number of aspects by the definition (see :func:`aspects`)."""
    return aspects(m).n_aspects
