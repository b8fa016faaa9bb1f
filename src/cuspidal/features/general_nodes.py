"""The nodes of the critical curves of any 3R (a model of :mod:`cuspidal.features.nodes`).

A node is a point of the section reached by two distinct singular points (two
double roots of the IK quartic): a crossing of the images of two halves of
the singular set (:func:`cuspidal.singular.general_set.half_point`), or of
one half with itself.  Found in doubles: each half is sampled at
:data:`~cuspidal.base.tolerances.GENERAL_NODE_SAMPLES` values of ``theta3``
(cosine spacing, dense at the folds), the crossings of the polylines'
segments interior to both are the candidates, and each is polished by
Newton's method on ``image_i(s) = image_j(u)`` (a candidate that does not
converge to :data:`~cuspidal.base.tolerances.GENERAL_NODE_TOL` raises; one
that converges to a single singular point, a fold where two halves of an arc
meet, is no node).  Two
crossings closer than the sampling (a near-tangency of two critical curves)
may be missed: the region sweep, which takes these levels, then finds the
crossing itself (its safety net), and :mod:`cuspidal.workspace.general_regions`
checks every region's count.
"""
from __future__ import annotations

import numpy as np

from cuspidal.base.numerics import wrap
from cuspidal.base.tolerances import (
    GENERAL_NODE_DECIMALS,
    GENERAL_NODE_FD_STEP,
    GENERAL_NODE_SAMPLES,
    GENERAL_NODE_TOL,
    GENERAL_SAME_POINT_TOL,
    POLISH_ITERATIONS,
)
from cuspidal.features.sextic import CuspPoints
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular.general_set import half_point, halves
from cuspidal.singular.offset_arcs import arc_theta3

__all__ = ["general_node_points"]


def _segment_crossings(P: np.ndarray, Q: np.ndarray, same: bool) -> tuple:
    """Indices ``(i, j)`` and parameters ``(s, u)`` of crossings of segments of ``P`` and ``Q``."""
    a, b = P[:-1, None, :], P[1:, None, :]
    c, d = Q[None, :-1, :], Q[None, 1:, :]
    r, e = b - a, d - c
    den = r[..., 0] * e[..., 1] - r[..., 1] * e[..., 0]
    w = c - a
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (w[..., 0] * e[..., 1] - w[..., 1] * e[..., 0]) / den
        u = (w[..., 0] * r[..., 1] - w[..., 1] * r[..., 0]) / den
    ok = (s > 0) & (s < 1) & (u > 0) & (u < 1)
    if same:
        i, j = np.indices(ok.shape)
        ok &= j > i + 1
    i, j = np.nonzero(ok)
    return i, j, s[i, j], u[i, j]


def _polish(m: Manipulator, hi, hj, x, y) -> tuple:
    """Newton on ``image_i(x) - image_j(y) = 0`` (central differences)."""
    (_, _, si), (_, _, sj) = hi, hj
    h = GENERAL_NODE_FD_STEP
    for _ in range(2 * POLISH_ITERATIONS):
        pi = np.array(half_point(m, [x - h, x, x + h], si)[:2])
        pj = np.array(half_point(m, [y - h, y, y + h], sj)[:2])
        f = pi[:, 1] - pj[:, 1]
        J = np.column_stack([(pi[:, 2] - pi[:, 0]) / (2 * h), -(pj[:, 2] - pj[:, 0]) / (2 * h)])
        try:
            dx, dy = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            break
        x, y = x + dx, y + dy
    pi = np.array(half_point(m, x, si)[:2])
    pj = np.array(half_point(m, y, sj)[:2])
    return x, y, pi, float(np.max(np.abs(pi - pj)))


def general_node_points(m: Manipulator, tol: float | None = None) -> CuspPoints:
    """The nodes of the critical curves of ``m`` (module docstring), as :class:`CuspPoints`.

    ``tol`` is accepted for the signature of :func:`cuspidal.features.nodes.node_points`
    and not used.  Works for every model (the general formulas).

    Raises
    ------
    RuntimeError
        If a crossing of the polylines does not polish to a node.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> len(general_node_points(Manipulator(2, 1.5, 1)))    # paper, Figure 1: no node
    0
    """
    del tol
    check_manipulator(m)
    hs = halves(m)
    s = arc_theta3(0.0, 1.0, np.linspace(0.0, 1.0, GENERAL_NODE_SAMPLES))
    th3 = [lo + (hi - lo) * s for lo, hi, _ in hs]
    poly = [np.column_stack(half_point(m, t, sg)[:2]) for t, (_, _, sg) in zip(th3, hs)]
    found = []
    for i in range(len(hs)):
        for j in range(i, len(hs)):
            for a, b, sa, ub in zip(*_segment_crossings(poly[i], poly[j], i == j)):
                x = th3[i][a] + sa * (th3[i][a + 1] - th3[i][a])
                y = th3[j][b] + ub * (th3[j][b + 1] - th3[j][b])
                x, y, p, err = _polish(m, hs[i], hs[j], x, y)
                if not err <= GENERAL_NODE_TOL * (1.0 + np.abs(p).max()):
                    raise RuntimeError(f"a crossing of the critical curves of {m} near {p} did not "
                                       "polish to a node")
                pair = [(0.0, float(half_point(m, t3, sg)[2]), float(t3))
                        for t3, sg in ((x, hs[i][2]), (y, hs[j][2]))]
                if np.max(np.abs(wrap(np.subtract(pair[0], pair[1])))) < GENERAL_SAME_POINT_TOL:
                    continue  # one singular point (a fold where two halves meet): no node
                found.append((p, pair))
    if not found:
        return CuspPoints(np.empty((0, 2)), np.empty((0, 2, 3)))
    pts = np.array([f[0] for f in found])
    key = np.round(pts, GENERAL_NODE_DECIMALS)
    _, keep = np.unique(key, axis=0, return_index=True)
    pts, theta = pts[keep], np.array([found[k][1] for k in keep])
    order = np.lexsort((pts[:, 0], pts[:, 1]))
    return CuspPoints(pts[order], theta[order])
