"""The node equations on the two spheres, written once for every arithmetic (layer 1).

A node of the section is a point where the IK quartic (4) is ``P = a (t^2 +
p t + q)^2`` with two distinct real double roots (:mod:`cuspidal.nodes`).
Its points lie on the spheres ``R = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 +
1)^2 + r2^2))`` (:func:`node_spheres`); on a sphere ``e b^2 = a d^2`` is
linear in ``Z = z^2`` (:func:`node_equation`), and the pair of double roots
follows (:func:`double_root_pair`).  The functions take the number type of
their arguments (floats, ``flint.arb`` balls, ``mpmath.mpf``): the float
route of :func:`cuspidal.nodes.node_points`, its certified ``arb`` route near
``z = 0``, the raised-precision sweep (:mod:`cuspidal.precise_sweep`) and the
offset ``r3 != 0`` (:mod:`cuspidal.offset_features`, whose nodes are those of
the paper's quartic at ``Z0 = z^2 - r3^2``) all call them.
"""
from __future__ import annotations

from .kinematics import quartic_from_terms, quartic_terms

__all__ = ["node_spheres", "node_equation", "double_root_pair"]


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
