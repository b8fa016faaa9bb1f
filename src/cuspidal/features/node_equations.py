"""The node equations on the two spheres, written once for every arithmetic (layer 1).

A node of the section is a point where the IK quartic (4) is ``P = a (t^2 +
p t + q)^2`` with two distinct real double roots (:mod:`cuspidal.features.nodes`).
Its points lie on the spheres ``R = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 +
1)^2 + r2^2))`` (:func:`node_spheres`); on a sphere ``e b^2 = a d^2`` is
linear in ``Z = z^2`` (:func:`node_equation`), and the pair of double roots
follows (:func:`double_root_pair`).  The functions take the number type of
their arguments (floats, ``flint.arb`` balls, ``mpmath.mpf``): the float
route of :func:`cuspidal.features.nodes.node_points`, its certified ``arb`` route near
``z = 0``, the raised-precision sweep (:mod:`cuspidal.workspace.precise_sweep`) and the
offset ``r3 != 0`` (:mod:`cuspidal.features.offset_features`, whose nodes are those of
the paper's quartic at ``Z0 = z^2 - r3^2``) all call them.
"""
from __future__ import annotations

import flint
import numpy as np

from cuspidal.base.tolerances import NODE_Z_PREC_BITS
from cuspidal.features.sextic import CuspPoints
from cuspidal.model.ik import lift_theta2
from cuspidal.model.kinematics import Manipulator, quartic_from_terms, quartic_terms

__all__ = ["node_spheres", "node_equation", "double_root_pair", "arb_node_equation", "node_z_sign",
           "lifted_nodes", "node_set"]


def node_spheres(d3, d4, r2, sqrt) -> tuple:
    """The two spheres ``R = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 + 1)^2 + r2^2))``,
    ``(R of sphere +1, R of sphere -1)``, in the arithmetic of the arguments and
    of ``sqrt``.

    Examples
    --------
    >>> import math
    >>> [round(R, 6) for R in node_spheres(2.0, 1.5, 1.0, math.sqrt)]   # d4^2 +- sqrt(20)
    [6.722136, -2.222136]
    """
    root = sqrt(((d3 - 1) ** 2 + r2**2) * ((d3 + 1) ** 2 + r2**2))
    return d4 * d4 + root, d4 * d4 - root


def node_equation(d3, d4, r2, R) -> tuple:
    """A node on the sphere ``R`` of the paper's quartic (``r3 = 0`` terms).

    With ``(a0, b, c0, d, e0)`` the quartic (4) at ``Z = 0`` (``a``, ``c``,
    ``e`` grow with ``Z`` as ``a0 + Z``, ``c0 + 2Z``, ``e0 + Z``), a node has
    ``e b^2 = a d^2``, so ``Z = num / den`` with ``num = a0 d^2 - e0 b^2``
    and ``den = b^2 - d^2``.  Returns ``((a0, b, c0, d, e0), num, den)``; the
    caller decides whether ``den`` vanishes (for a ball: contains 0).  With an
    offset ``r3`` the node of the offset arm has ``z^2 = Z + r3^2``.
    """
    co = quartic_from_terms(*quartic_terms(d3, d4, r2, d3 * d3 + d4 * d4 + r2 * r2, R, 0))
    a0, b, _, dd, e0 = co
    return co, a0 * dd * dd - e0 * b * b, b * b - dd * dd


def double_root_pair(co0: tuple, Z, tol: float, equation_tol: float, sqrt, mid=float):
    """The two double roots ``t`` of a node at height ``Z``, or None.

    ``co0`` is the quartic at ``Z = 0`` (:func:`node_equation`).  The node is
    kept when ``4 a b c = b^3 + 8 a^2 d`` holds to ``equation_tol`` (relative
    to the coefficients' size cubed), ``a, b != 0`` and the double roots of
    ``t^2 + p t + q`` (``p = b / 2a``, ``q = d / b``) are real and distinct
    (discriminant above ``tol max(1, p^2)``).  ``mid`` turns a number of the
    arithmetic into a float for the size tests (``float``, or the midpoint of
    a ball).  Returns ``(t1, t2)`` in the arithmetic of the arguments.
    """
    a0, b, c0, dd, e0 = co0
    a, c, e = a0 + Z, c0 + 2 * Z, e0 + Z
    scale = max(abs(mid(v)) for v in (a, b, c, dd, e)) ** 3
    if abs(mid(4 * a * b * c - b**3 - 8 * a * a * dd)) > equation_tol * scale:
        return None
    if _contains_zero(a) or _contains_zero(b):  # no pair t^2 + p t + q (p, q undefined)
        return None
    p, q = b / (2 * a), dd / b
    disc = p * p - 4 * q
    if not disc > tol * max(1.0, mid(p * p)):
        return None
    sq = sqrt(disc)
    return (-p + sq) / 2, (-p - sq) / 2


def _contains_zero(v) -> bool:
    """``v == 0`` for a number, ``0 in v`` for a ball."""
    return (0 in v) if hasattr(v, "rad") else v == 0


def arb_node_equation(m: Manipulator, sphere: int) -> tuple:
    """``(R, quartic at Z = 0, num, den)`` of :func:`node_equation` on the sphere
    ``sphere`` (+1 or -1), in ``arb`` balls of the exact parameters ``(d3, d4,
    r2)`` (a float is a dyadic rational), at the caller's precision."""
    d3, d4, r2 = (flint.arb(float(v)) for v in m.params)
    R = node_spheres(d3, d4, r2, lambda v: v.sqrt())[0 if sphere > 0 else 1]
    return (R, *node_equation(d3, d4, r2, R))


def node_z_sign(m: Manipulator, sphere: int) -> int:
    """The sign of ``z^2 = Z + r3^2`` of the node on the sphere ``sphere``, certified.

    :func:`arb_node_equation` at :data:`~cuspidal.base.tolerances.NODE_Z_PREC_BITS`
    bits, every operation rounded outwards; 0 if the ball contains 0.  For
    every ``r3`` (``r3 = 0``: the sign of ``Z``).  Called where the float
    ``z^2`` is within the clamping band of :data:`~cuspidal.base.tolerances.NODE_TOL`,
    whose sign rounding cannot decide (e.g. manipulators of size 1e-4).
    """
    old = flint.ctx.prec
    flint.ctx.prec = NODE_Z_PREC_BITS
    try:
        _, _, num, den = arb_node_equation(m, sphere)
        if 0 in den:
            return 0
        r3 = flint.arb(float(m.r3))
        Z = num / den + r3 * r3
        return 0 if 0 in Z else (1 if Z > 0 else -1)
    finally:
        flint.ctx.prec = old


def lifted_nodes(m: Manipulator, tt, R: float, Z: float, rho: float) -> list[tuple]:
    """The nodes over one pair ``tt`` of double roots (``t = tan(theta3 / 2)``),
    with their configurations: ``[((rho, z), ((0, theta2, theta3), (0, theta2,
    theta3))), ...]`` at ``z = +-sqrt(Z)`` (one node at ``z = 0``), ``theta2``
    lifted on the sphere ``|p|^2 = R`` (:func:`cuspidal.model.ik.lift_theta2`).
    The float route of both models (:func:`cuspidal.features.nodes.node_points`).

    >>> from cuspidal.model.kinematics import Manipulator
    >>> [p for p, _ in lifted_nodes(Manipulator(2, 1.5, 1), (0.5, -0.5), 5.0, 4.0, 1.0)]
    [(1.0, 2.0), (1.0, -2.0)]
    """
    z = np.sqrt(Z)
    out = []
    for zs in ([z, -z] if z > 0 else [0.0]):
        pair = []
        for ti in tt:
            th3 = 2.0 * np.arctan(ti)
            th2, _, _ = lift_theta2(m, th3, R, zs)
            pair.append((0.0, float(th2), th3))
        out.append(((rho, float(zs)), tuple(pair)))
    return out


def node_set(nodes: list[tuple]) -> CuspPoints:
    """The nodes of :func:`lifted_nodes` as :class:`~cuspidal.features.sextic.CuspPoints`,
    sorted by ``z`` then ``rho``."""
    P = np.array([p for p, _ in nodes], dtype=float).reshape(-1, 2)
    T = np.array([c for _, c in nodes], dtype=float).reshape(-1, 2, 3)
    order = np.lexsort((P[:, 0], P[:, 1])) if len(P) else np.empty(0, int)
    return CuspPoints(P[order], T[order])
