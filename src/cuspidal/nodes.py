"""Nodes of the critical-value curves: points with two distinct real double roots.

A node is a point of the section where the IK quartic (4) is
``P = a (t^2 + p t + q)^2`` with two distinct real roots.  The coefficients
of ``P`` are linear in ``R`` and ``u = m0``; eliminating ``p, q`` gives
``e b^2 = a d^2`` and ``4 a b c = b^3 + 8 a^2 d``, whose resultant in ``u``
vanishes, apart from spurious factors, on the two spheres
``R = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 + 1)^2 + r2^2))``.
"""
from __future__ import annotations

import flint
import numpy as np

from . import offset_features
from .cusps import CuspPoints
from .ik import lift_theta2
from .kinematics import Manipulator, check_manipulator, quartic_coefficients
from .tolerances import NODE_EQUATION_TOL, NODE_TOL, NODE_Z_PREC_BITS
from .validation import validate_tolerance

__all__ = ["node_points"]


def _node_z_sign(m: Manipulator, sphere: int) -> int:
    """Sign of ``Z = z^2`` of the node on the sphere ``R = d4^2 + sphere * root``,
    certified by interval arithmetic (python-flint ``arb``), or 0 if the ball
    of ``Z`` contains 0.

    The same formulas as :func:`cuspidal.kinematics.quartic_m` and (4), with
    the parameters taken exactly (a float is a dyadic rational) and every
    operation rounded outwards.  Called only where the floating-point ``Z`` is
    within the clamping band of :data:`~cuspidal.tolerances.NODE_TOL`, whose
    sign rounding cannot decide (e.g. manipulators of size 1e-4).
    """
    old = flint.ctx.prec
    flint.ctx.prec = NODE_Z_PREC_BITS
    try:
        d3, d4, r2 = (flint.arb(float(v)) for v in (m.d3, m.d4, m.r2))
        root = (((d3 - 1) ** 2 + r2**2) * ((d3 + 1) ** 2 + r2**2)).sqrt()
        R = d4 * d4 + sphere * root
        L = d3 * d3 + d4 * d4 + r2 * r2
        m0 = -R + r2 * r2 + (R + 1 - L) ** 2 / 4
        m1 = (L - R + 1) * d4 * r2
        m2 = (L - R - 1) * d4 * d3
        m3 = 2 * r2 * d3 * d4 * d4
        m5 = d3 * d3 * d4 * d4
        a0, b, dd, e0 = m5 - m2 + m0, -2 * m3 + 2 * m1, 2 * m3 + 2 * m1, m5 + m2 + m0
        num, den = a0 * dd * dd - e0 * b * b, b * b - dd * dd
        if 0 in den:
            return 0
        Z = num / den
        return 0 if 0 in Z else (1 if Z > 0 else -1)
    finally:
        flint.ctx.prec = old


def _precise_double_roots(m: Manipulator, tol: float, sphere: int):
    """:func:`_double_roots` evaluated in ``arb`` at :data:`NODE_Z_PREC_BITS`.

    For a node inside the clamping band of ``Z`` (next to ``z = 0``), where
    the quartic's coefficients themselves cancel in doubles (a manipulator of
    size 1e-3 next to ``lead_S``: the leading coefficient is ~1e-29 while its
    float value is ~1e-17): ``Z``, the node equation and the two double roots
    from the same formulas with every operation rounded outwards.  Returns
    ``(Z, t)`` (floats) or None; None also when the ball of ``Z`` is negative.
    """
    old = flint.ctx.prec
    flint.ctx.prec = NODE_Z_PREC_BITS
    try:
        d3, d4, r2 = (flint.arb(float(v)) for v in (m.d3, m.d4, m.r2))
        root = (((d3 - 1) ** 2 + r2**2) * ((d3 + 1) ** 2 + r2**2)).sqrt()
        R = d4 * d4 + sphere * root
        L = d3 * d3 + d4 * d4 + r2 * r2
        m0 = -R + r2 * r2 + (R + 1 - L) ** 2 / 4
        m1 = (L - R + 1) * d4 * r2
        m2 = (L - R - 1) * d4 * d3
        m3, m4, m5 = 2 * r2 * d3 * d4 * d4, d4 * d4 * (r2 * r2 + 1), d3 * d3 * d4 * d4
        a0, b, dd, e0 = m5 - m2 + m0, -2 * m3 + 2 * m1, 2 * m3 + 2 * m1, m5 + m2 + m0
        c0 = -2 * m5 + 4 * m4 + 2 * m0
        den = b * b - dd * dd
        if 0 in den:
            return None
        Z = (a0 * dd * dd - e0 * b * b) / den
        if Z < 0 or (R - Z) < 0:
            return None
        if 0 in Z:
            Z = flint.arb(0)
        a, c, e = a0 + Z, c0 + 2 * Z, e0 + Z
        scale = max(abs(float(v.mid())) for v in (a, b, c, dd, e)) ** 3
        if abs(float((4 * a * b * c - b**3 - 8 * a * a * dd).mid())) > NODE_EQUATION_TOL * scale:
            return None
        if 0 in a or 0 in b:
            return None
        p, q = b / (2 * a), dd / b
        disc = p * p - 4 * q
        if not disc > tol * max(1.0, float((p * p).mid())):
            return None
        sq = disc.sqrt()
        return float(Z.mid()), np.array([float(((-p + sq) / 2).mid()), float(((-p - sq) / 2).mid())])
    finally:
        flint.ctx.prec = old


def _double_roots(m: Manipulator, R: float, tol: float, sphere: int):
    """``Z`` and the two double roots ``t`` of a node on the sphere ``R``, or None."""
    co0 = quartic_coefficients(m, R, 0.0)  # a, c, e grow with Z: a0 + Z, c0 + 2Z, e0 + Z
    a0, b, c0, dd, e0 = co0
    den = b * b - dd * dd
    if den == 0.0:
        return None
    # e b^2 = a d^2 with a = a0 + Z, e = e0 + Z
    Z = float((a0 * dd * dd - e0 * b * b) / den)
    if Z < -tol * max(1.0, R):
        return None
    if abs(Z) <= tol * max(1.0, R):
        if _node_z_sign(m, sphere) < 0:
            return None  # rounding put a node that does not exist at z = 0
        precise = _precise_double_roots(m, tol, sphere)
        if precise is not None:  # a node next to z = 0, resolved in arb
            return precise
    Z = max(Z, 0.0)
    if R - Z <= 0.0:
        return None
    a, c, e = a0 + Z, c0 + 2.0 * Z, e0 + Z
    scale = max(abs(a), abs(b), abs(c), abs(dd), abs(e)) ** 3
    if abs(4 * a * b * c - b**3 - 8 * a * a * dd) > NODE_EQUATION_TOL * scale:
        return None
    if a == 0.0 or b == 0.0:  # no pair of double roots t^2 + p t + q (p, q undefined)
        return None
    p, q = b / (2.0 * a), dd / b
    disc = p * p - 4.0 * q
    if disc <= tol * max(1.0, p * p):
        return None
    return Z, np.array([(-p + np.sqrt(disc)) / 2.0, (-p - np.sqrt(disc)) / 2.0])


def node_points(m: Manipulator, tol: float = NODE_TOL) -> CuspPoints:
    """Nodes of the critical curves: points with two distinct real double roots.

    Solved exactly on the spheres ``R = d4^2 +- sqrt(((d3-1)^2 + r2^2)
    ((d3+1)^2 + r2^2))``: there ``u = m0`` follows linearly from
    ``e b^2 = a d^2``, then ``Z = z^2``; the point is kept when
    ``4 a b c = b^3 + 8 a^2 d`` holds, ``Z >= 0``, ``rho^2 > 0`` and the
    double roots ``t^2 + p t + q`` (``p = b / 2a``, ``q = d / b``) are real and
    distinct.  Each double root is lifted to a configuration by
    :func:`cuspidal.ik.lift_theta2`.

    Parameters
    ----------
    m : Manipulator
    tol : float
        See :data:`cuspidal.tolerances.NODE_TOL`.

    Returns
    -------
    CuspPoints
        ``points`` of shape (n, 2) and ``theta`` of shape (n, 2, 3): the two
        configurations (one per branch) reaching each node.

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator, or ``tol`` is not a real number.
    ValueError
        If ``tol`` is NaN, infinite or negative.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> len(node_points(Manipulator(2, 1.5, 1)))    # paper, Figure 1: no node
    0
    """
    check_manipulator(m)
    if m.r3 != 0.0:
        return offset_features.node_points(m, tol)
    tol = validate_tolerance("tol", tol)
    d3, d4, r2 = m.d3, m.d4, m.r2
    root = np.sqrt(((d3 - 1.0) ** 2 + r2**2) * ((d3 + 1.0) ** 2 + r2**2))
    pts, ths = [], []
    for sphere in (1, -1):
        R = d4 * d4 + sphere * root
        if R <= 0.0:
            continue
        found = _double_roots(m, R, tol, sphere)
        if found is None:
            continue
        Z, tt = found
        z = np.sqrt(Z)
        for zs in ([z, -z] if z > 0 else [0.0]):
            pair = []
            for ti in tt:
                th3 = 2.0 * np.arctan(ti)
                th2, _, _ = lift_theta2(m, th3, R, zs)
                pair.append((0.0, th2, th3))
            pts.append((np.sqrt(R - Z), zs))
            ths.append(pair)
    P = np.array(pts, dtype=float).reshape(-1, 2)
    T = np.array(ths, dtype=float).reshape(-1, 2, 3)
    order = np.lexsort((P[:, 0], P[:, 1])) if len(P) else np.empty(0, int)
    return CuspPoints(P[order], T[order])
