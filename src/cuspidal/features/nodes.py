"""Nodes of the critical-value curves: points with two distinct real double roots.

A node is a point of the section where the IK quartic (4) is
``P = a (t^2 + p t + q)^2`` with two distinct real roots.  The coefficients
of ``P`` are linear in ``R`` and ``u = m0``; eliminating ``p, q`` gives
``e b^2 = a d^2`` and ``4 a b c = b^3 + 8 a^2 d``, whose resultant in ``u``
vanishes, apart from spurious factors, on the two spheres
``R = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 + 1)^2 + r2^2))``.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import flint
import numpy as np

from cuspidal.base.tolerances import NODE_EQUATION_TOL, NODE_TOL, NODE_Z_PREC_BITS
from cuspidal.base.validation import validate_tolerance
from cuspidal.features import offset_features
from cuspidal.features.general_nodes import general_node_points
from cuspidal.features.node_equations import (
    arb_node_equation,
    double_root_pair,
    lifted_nodes,
    node_equation,
    node_set,
    node_spheres,
    node_z_sign,
)
from cuspidal.features.sextic import CuspPoints
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.kinematics import Manipulator, check_manipulator

__all__ = ["node_points"]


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
        R, (a0, b, c0, dd, e0), num, den = arb_node_equation(m, sphere)
        if 0 in den:
            return None
        Z = num / den
        if Z < 0 or (R - Z) < 0:
            return None
        if 0 in Z:
            Z = flint.arb(0)
        pair = double_root_pair((a0, b, c0, dd, e0), Z, tol, NODE_EQUATION_TOL,
                                lambda v: v.sqrt(), mid=lambda v: float(v.mid()))
        if pair is None:
            return None
        return float(Z.mid()), np.array([float(t.mid()) for t in pair])
    finally:
        flint.ctx.prec = old


def _double_roots(m: Manipulator, R: float, tol: float, sphere: int):
    """``Z`` and the two double roots ``t`` of a node on the sphere ``R``, or None."""
    (a0, b, c0, dd, e0), num, den = node_equation(m.d3, m.d4, m.r2, R)
    if den == 0.0:
        return None
    Z = float(num / den)
    if Z < -tol * max(1.0, R):
        return None
    if abs(Z) <= tol * max(1.0, R):
        if node_z_sign(m, sphere) < 0:
            return None  # rounding put a node that does not exist at z = 0
        precise = _precise_double_roots(m, tol, sphere)
        if precise is not None:  # a node next to z = 0, resolved in arb
            return precise
    Z = max(Z, 0.0)
    if R - Z <= 0.0:
        return None
    pair = double_root_pair((a0, b, c0, dd, e0), Z, tol, NODE_EQUATION_TOL, np.sqrt)
    return None if pair is None else (Z, np.array(pair))


def node_points(m: Manipulator, tol: float = NODE_TOL) -> CuspPoints:
    """Nodes of the critical curves: points with two distinct real double roots.

    Solved exactly on the spheres ``R = d4^2 +- sqrt(((d3-1)^2 + r2^2)
    ((d3+1)^2 + r2^2))``: there ``u = m0`` follows linearly from
    ``e b^2 = a d^2``, then ``Z = z^2``; the point is kept when
    ``4 a b c = b^3 + 8 a^2 d`` holds, ``Z >= 0``, ``rho^2 > 0`` and the
    double roots ``t^2 + p t + q`` (``p = b / 2a``, ``q = d / b``) are real and
    distinct.  Each double root is lifted to a configuration by
    :func:`cuspidal.model.ik.lift_theta2`.

    Parameters
    ----------
    m : Manipulator
    tol : float
        See :data:`cuspidal.base.tolerances.NODE_TOL`.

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
    return MODELS[model_of(m)].points(m, tol)


def _family_node_points(m: Manipulator, tol: float = NODE_TOL) -> CuspPoints:
    """:func:`node_points` for the paper's family ``r3 = 0``."""
    tol = validate_tolerance("tol", tol)
    nodes = []
    for sphere, R in zip((1, -1), node_spheres(m.d3, m.d4, m.r2, np.sqrt)):
        if R <= 0.0:
            continue
        found = _double_roots(m, R, tol, sphere)
        if found is None:
            continue
        Z, tt = found
        nodes += lifted_nodes(m, tt, R, Z, np.sqrt(R - Z))
    return node_set(nodes)


@dataclass(frozen=True)
class NodeModel:
    """What a model provides for the nodes of its critical curves: their points."""

    points: Callable


#: The implementation of :class:`NodeModel` for each model of the library.
MODELS: dict[Model, NodeModel] = ModelTable("the node points", {
    Model.FAMILY: NodeModel(_family_node_points),
    Model.OFFSET: NodeModel(offset_features.node_points),
    Model.GENERAL: NodeModel(general_node_points),
})
