"""Degeneracy of a manipulator with an offset ``r3 != 0``: near-coincident events.

For ``r3 = 0`` the separating surfaces of parameter space are known in
closed form (:mod:`cuspidal.singular.surfaces`) and a manipulator is degenerate within
:data:`~cuspidal.base.tolerances.DEGENERACY_TOL` of one of them.  For the
four-parameter family they are not (except the family
``d4^2 = d3^2 + r2^2`` where a whole line ``theta3 = const`` is singular,
:func:`cuspidal.singular.offset.singular_line`).  So a manipulator with ``r3 != 0`` is
called degenerate when the events that change the classification on a
separating surface nearly coincide in its own critical curves, each
measured where it is computed (:func:`offset_events`):

* ``d4^2 = d3^2 + r2^2`` within ``DEGENERACY_TOL`` (normalised distance);
* two folds about to merge (the first-order distance in parameter space to
  the manipulators where a critical value of ``F`` vanishes,
  :func:`cuspidal.workspace.offset_pieces.fold_gap`): the singular curves touch, the
  aspects and the critical curves change;
* a node near ``z = 0`` (a node and its mirror merge: two critical curves
  cross the axis at one point, the images of two folds coincide);
* two nodes (or three curves) near one point: a tangency or a triple point
  of the critical curves;
* two cusps with nearly the same ``theta3`` (a swallowtail is born or dies;
  measured along the arc, as the cusps' images may be close without that);
* a cusp near another piece of the critical curves (a cusp crosses a curve).

The point events (the first, second, third and last) are compared with
:data:`~cuspidal.base.tolerances.DEGENERACY_TOL` (they move linearly with the
parameters), the pair events with
:data:`~cuspidal.base.tolerances.OFFSET_MERGE_TOL` (two points merging separate
like the square root of the distance to the surface).  This is a check of
the manipulator's own geometry, not a distance to a known surface: it flags
manipulators whose counts a float sweep could get wrong, and the sweep's own
consistency checks (:func:`cuspidal.workspace.regions.workspace_regions`) remain.
"""
from __future__ import annotations

import numpy as np

from cuspidal.base.tolerances import (
    DEGENERACY_TOL,
    OFFSET_CUSP_LEVEL_TOL,
    OFFSET_FLOAT_SWEEP_MAX_R3,
    OFFSET_MERGE_TOL,
)
from cuspidal.features.cusps import cusp_points
from cuspidal.model.kinematics import Manipulator
from cuspidal.workspace.float_pieces import level_crossings, monotone_pieces
from cuspidal.workspace.offset_crossings import piece_crossings
from cuspidal.workspace.offset_pieces import arcs, fold_gap, section_point

__all__ = ["offset_events", "LINE_FAMILY", "FOLD_MERGE", "NODE_ON_AXIS", "NODES_MERGE",
           "CUSPS_MERGE", "CUSP_ON_CURVE"]

LINE_FAMILY = "d4^2 = d3^2 + r2^2 (a singular line theta3 = const, r3 != 0)"
FOLD_MERGE = "tangency of singular curves (two folds merge, r3 != 0)"
NODE_ON_AXIS = "a node on z = 0 (r3 != 0)"
NODES_MERGE = "two nodes merge (a tangency or a triple point of the critical curves, r3 != 0)"
CUSPS_MERGE = "two cusps merge (r3 != 0)"
CUSP_ON_CURVE = "a cusp on a critical curve (r3 != 0)"


def _line_distance(m: Manipulator) -> float:
    """Normalised distance ``|p| / |grad p|`` to ``p = d4^2 - d3^2 - r2^2 = 0``."""
    p = m.d4 * m.d4 - m.d3 * m.d3 - m.r2 * m.r2
    return abs(p) / (2.0 * float(np.sqrt(m.d3 * m.d3 + m.d4 * m.d4 + m.r2 * m.r2)))


def _measured(m: Manipulator, P: np.ndarray, height: float) -> tuple[np.ndarray, float]:
    """Points ``(rho, z)`` in the coordinates where their events are measured, and the scale.

    Up to ``|r3| = OFFSET_FLOAT_SWEEP_MAX_R3``: the section itself, relative to its
    height.  Beyond it the section is a shell of radius ``|r3|`` in which the
    critical curves' features are ``1 / |r3|`` apart in ``(rho, z)`` without being
    near an event (the images of the folds next to ``D = 0`` lie at ``rho ~ |r3 -+ 1|
    + B^2 / 2|r3|``): they are measured in ``(R0, Z0) = (rho^2 + z^2 - r3^2, z^2 -
    r3^2)``, the coordinates of the quartic of ``r3 = 0`` (the offset's quartic at
    ``(R, Z)`` is the family's at ``(R0, Z0)``), where the critical curves do not
    depend on ``r3`` (``Z0 = A^2 (1 - s3^2 / D^2)``), relative to the arm's size
    ``(1 + d3 + d4 + r2)^2``.
    """
    if abs(m.r3) <= OFFSET_FLOAT_SWEEP_MAX_R3:
        return P, height
    rho, z = P[:, 0], P[:, 1]
    a = abs(m.r3)
    Z0 = (z - a) * (z + a)
    return np.column_stack([rho * rho + Z0, Z0]), (1.0 + m.d3 + m.d4 + m.r2) ** 2


def _close_pairs(P: np.ndarray, tol: float) -> bool:
    if len(P) < 2:
        return False
    d = np.linalg.norm(P[:, None, :] - P[None, :, :], axis=-1)
    d[np.diag_indices(len(P))] = np.inf
    return bool(np.min(d) < tol)


def offset_events(m: Manipulator) -> tuple[str, ...]:
    """The near-coincident events of ``m`` (``r3 != 0``), as labels; empty if none.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    tuple of str
        Among :data:`LINE_FAMILY`, :data:`FOLD_MERGE`, :data:`NODE_ON_AXIS`,
        :data:`NODES_MERGE`, :data:`CUSPS_MERGE`, :data:`CUSP_ON_CURVE`, in
        this order.

    Raises
    ------
    ValueError
        If ``m.r3 == 0`` (use :func:`cuspidal.classification.classify.surfaces_on`).
    """
    if m.r3 == 0.0:
        raise ValueError("r3 must be != 0 here; for r3 = 0 the separating surfaces are "
                         "cuspidal.classification.classify.surfaces_on")
    out = []
    if _line_distance(m) < DEGENERACY_TOL:
        return (LINE_FAMILY,)  # no arcs to look at
    if fold_gap(m) < DEGENERACY_TOL:
        out.append(FOLD_MERGE)
    pieces = monotone_pieces(m)
    height = max(1.0, max((p.zhi for p in pieces), default=1.0))
    nodes = piece_crossings(m)
    # a node on z = 0: two curves cross the axis at one point, i.e. the images of
    # two folds coincide (a node just above the axis is also looked at)
    ends = np.array([e for lo_hi in arcs(m) for e in lo_hi])
    rho_ends = section_point(m, ends)[0]
    axis, scale = _measured(m, np.column_stack([rho_ends, np.zeros_like(rho_ends)]), height)
    near_axis = _close_pairs(axis, DEGENERACY_TOL * scale)
    node_pts, _ = _measured(m, nodes, height) if len(nodes) else (nodes, scale)
    off_axis = node_pts[:, 1] - axis[0, 1] if len(nodes) else node_pts[:, 1]  # Z0 + r3^2 = z^2
    if near_axis or (len(nodes) and float(np.min(off_axis)) < DEGENERACY_TOL * scale):
        out.append(NODE_ON_AXIS)
    if _close_pairs(node_pts, OFFSET_MERGE_TOL * scale):
        out.append(NODES_MERGE)
    cp = cusp_points(m)
    upper = cp.points[:, 1] >= 0.0 if len(cp) else np.zeros(0, dtype=bool)
    cusps = cp.points[upper] if len(cp) else np.empty((0, 2))
    if len(cusps) > 1:
        # two cusps merge where their theta3 along the arc meet (their images may be
        # close without that: a small swallowtail)
        t3 = cp.theta[upper][:, 2]
        gap = np.abs(np.angle(np.exp(1j * (t3[:, None] - t3[None, :]))))
        gap[np.diag_indices(len(t3))] = np.inf
        if np.min(gap) < OFFSET_MERGE_TOL:
            out.append(CUSPS_MERGE)
    # the other pieces spanning each cusp's level (not the two ending at the cusp), in one call
    eps = OFFSET_CUSP_LEVEL_TOL * height
    which = [(c, p) for c, (_, z_c) in enumerate(cusps) for p in pieces
             if p.zlo + eps < z_c < p.zhi - eps]
    if which:
        z_c = np.array([cusps[c, 1] for c, _ in which])
        r = level_crossings(m, [p for _, p in which], z_c)
        a, _ = _measured(m, np.column_stack([r, z_c]), height)
        b, _ = _measured(m, np.column_stack([[cusps[c, 0] for c, _ in which], z_c]), height)
        if np.any(np.abs(a[:, 0] - b[:, 0]) < DEGENERACY_TOL * scale):
            out.append(CUSP_ON_CURVE)
    return tuple(out)
