"""The singular set of the paper's family ``r3 = 0`` (a model of
:mod:`cuspidal.singular.singularities`).

With ``c_i = cos(theta_i)`` and ``s_i = sin(theta_i)`` the Jacobian
determinant factorises (see :func:`cuspidal.model.kinematics.det_jacobian`) as::

    det J = d4 * F1(theta3) * F2(theta2, theta3)
    F1 = d3 + d4 c3                       (end point on the axis of joint 2)
    F2 = s3 + c2 (d3 s3 - r2 c3)

* ``F2 = 0`` is always two disjoint closed curves, each a graph over
  ``theta2``: ``theta3 = atan2(r2 c2, 1 + d3 c2) + k pi`` (``k = 0, 1``), since
  the vector ``(1 + d3 c2, r2 c2)`` never vanishes for ``r2 > 0``.  Both wind
  once along the ``theta2`` generator: homotopy class ``(1, 0)``.
* ``F1 = 0`` is empty for ``d4 < d3``, the double line ``theta3 = pi`` for
  ``d4 = d3`` and the two lines ``theta3 = +-arccos(-d3/d4)`` for ``d4 > d3``.
  Each such line maps to a single point of the section (the end point lies on
  the axis of joint 2, so ``theta2`` does not move it).

The images of the ``F2`` curves in the half-plane section
``(rho, z) = (sqrt(x^2 + y^2), z)`` are the critical-value curves.  On them
``cos theta2 = -s3 / (d3 s3 - r2 c3)``.

The protocol functions :func:`curves`, :func:`images`, :func:`point_images`,
:func:`non_smooth_points` and :func:`is_generic` are this model's part of
:class:`cuspidal.singular.singularities.SingularSetModel`; the formulas
:func:`f2_theta3`, :func:`f1_theta3`, :func:`f2_cos_theta2` and
:func:`arc_point` are the paper's and refuse ``r3 != 0``.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import wrap
from cuspidal.model.choice import Model, model_of
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.torus_curves import SingularCurve

__all__ = [
    "f2_theta3",
    "f1_theta3",
    "f2_cos_theta2",
    "arc_point",
    "curves",
    "images",
    "point_images",
    "non_smooth_points",
    "is_generic",
]


def f2_theta3(m: Manipulator, theta2: ArrayLike, branch: int = 0) -> np.ndarray:
    """``theta3`` on the ``F2 = 0`` curve number ``branch`` (0 or 1), unwrapped.

    Branch 0 passes through ``theta3 = 0`` at ``theta2 = +-pi/2``; branch 1 is
    branch 0 shifted by ``pi``.

    Parameters
    ----------
    m : Manipulator
    theta2 : array_like
        Values of ``theta2`` (radians).
    branch : int
        0 or 1.
    """
    _refuse_offset(m, "f2_theta3")
    c2 = np.cos(theta2)
    return np.arctan2(m.r2 * c2, 1.0 + m.d3 * c2) + branch * np.pi


def _refuse_offset(m: Manipulator, name: str) -> None:
    """Raise :class:`ValueError` for ``r3 != 0`` in a formula of the paper's family."""
    if model_of(m) is not Model.FAMILY:
        raise ValueError(f"{name} is a formula of the paper's family r3 = 0 (factors F1, F2); "
                         f"{m!r} has r3 != 0: use cuspidal.singular.offset (the singular arcs)")


def f1_theta3(m: Manipulator) -> np.ndarray:
    """The values of ``theta3`` of the ``F1 = 0`` lines (empty if ``d4 < d3``).

    ``d3 + d4 cos theta3 = 0``: ``theta3 = +-arccos(-d3/d4)``.

    Raises
    ------
    ValueError
        If ``m.r3 != 0`` (no ``F1`` line then).

    Examples
    --------
    For ``d3 = 1, d4 = 2`` the lines are ``theta3 = +-2 pi / 3``:

    >>> f1_theta3(Manipulator(1.0, 2.0, 0.5)) / np.pi
    array([ 0.66666667, -0.66666667])
    >>> f1_theta3(Manipulator(2.0, 1.5, 1.0)).size
    0
    """
    _refuse_offset(m, "f1_theta3")
    if m.d4 < m.d3:
        return np.empty(0)
    if m.d4 == m.d3:
        return np.array([np.pi])
    a = np.arccos(-m.d3 / m.d4)
    return np.array([a, -a])


def f2_cos_theta2(m: Manipulator, theta3: float) -> float | None:
    """``cos theta2`` of the point of the ``F2`` curves at height ``theta3``.

    ``F2 = s3 + c2 (d3 s3 - r2 c3) = 0`` is linear in ``c2``:
    ``cos theta2 = sin theta3 / (r2 cos theta3 - d3 sin theta3)``.  On an
    ``F1`` line (``theta3 = +-arccos(-d3/d4)``) this is the crossing
    condition of F1 and F2: they meet when the value is in ``[-1, 1]``.

    Parameters
    ----------
    m : Manipulator
    theta3 : float
        A value of ``theta3`` (radians).

    Returns
    -------
    float or None
        None when the denominator vanishes (no point of F2 at that height).

    Raises
    ------
    ValueError
        If ``m.r3 != 0`` (see :func:`cuspidal.singular.offset.singular_cos_psi`).
    """
    _refuse_offset(m, "f2_cos_theta2")
    den = m.r2 * np.cos(theta3) - m.d3 * np.sin(theta3)
    if den == 0.0:
        return None
    return np.sin(theta3) / den


def arc_point(m: Manipulator, theta2: ArrayLike, branch: int | np.ndarray):
    """Image of the point of ``F2`` curve ``branch`` above ``theta2``.

    Returns ``(rho, z, theta3)`` with ``z = -A sin theta2``.  For
    ``theta2 in [0, pi]`` and both branches, ``(rho, |z|)`` sweeps the upper
    half of the critical curves, each branch once.

    Parameters
    ----------
    m : Manipulator
    theta2 : array_like
        Values of ``theta2`` (radians).
    branch : int or ndarray of int
        F2 branch (0 or 1), broadcast with ``theta2``.

    Raises
    ------
    ValueError
        If ``m.r3 != 0``: the arcs are then parametrised by ``theta3``
        (:func:`cuspidal.singular.offset.arc_point`).
    """
    _refuse_offset(m, "arc_point")
    th2 = np.asarray(theta2, dtype=float)
    th3 = f2_theta3(m, th2, branch)
    c2, s2 = np.cos(th2), np.sin(th2)
    A = m.d3 + m.d4 * np.cos(th3)
    B = m.r2 + m.d4 * np.sin(th3)
    rho = np.hypot(1.0 + A * c2, B)
    return rho, -A * s2, th3


def curves(m: Manipulator, n: int) -> list[SingularCurve]:
    """The two ``F2`` curves, then the ``F1`` lines (none if ``d4 < d3``), ``n``
    points each over ``theta2 in [-pi, pi]``."""
    th2 = np.linspace(-np.pi, np.pi, n)
    curves = []
    for k in (0, 1):
        th3 = np.unwrap(f2_theta3(m, th2, k))
        curves.append(SingularCurve("F2", k, np.column_stack([th2, th3])))
    for k, a in enumerate(f1_theta3(m)):
        curves.append(SingularCurve("F1", k, np.column_stack([th2, np.full(n, a)])))
    return curves


def images(m: Manipulator, n: int) -> list[np.ndarray]:
    """The images of the two ``F2`` curves in the section, ``n`` points each."""
    th2 = np.linspace(-np.pi, np.pi, n)
    out = []
    for k in (0, 1):
        rho, z, _ = arc_point(m, th2, k)
        out.append(np.column_stack([rho, z]))
    return out


def point_images(m: Manipulator) -> np.ndarray:
    """The section points ``(rho, 0)`` onto which a whole ``F1`` line maps."""
    a = f1_theta3(m)
    B = m.r2 + m.d4 * np.sin(a)
    return np.column_stack([np.hypot(1.0, B), np.zeros_like(B)])


def non_smooth_points(m: Manipulator) -> np.ndarray:
    """The points where an ``F1`` line meets an ``F2`` curve.

    On the line ``theta3 = a`` (``cos a = -d3/d4``) the ``F2`` equation reads
    ``cos theta2 = sin a / (r2 cos a - d3 sin a)``; a tangency
    (``|cos theta2| = 1``) gives one point.
    """
    pts = []
    for a in f1_theta3(m):
        c2 = f2_cos_theta2(m, a)
        if c2 is not None and abs(c2) <= 1.0:
            t2 = np.arccos(c2)
            for th2 in {t2, -t2}:
                pts.append((float(wrap(th2)), float(wrap(a))))
    return np.array(pts, dtype=float).reshape(-1, 2)


def is_generic(m: Manipulator) -> bool:
    """No crossing of ``F1`` and ``F2`` and no double line.

    Conditions (1) and (2) of the paper fail exactly at the points of
    :func:`non_smooth_points` and, for ``d4 = d3``, on the double line
    ``theta3 = pi`` (where ``F1`` and its gradient vanish).  ``F2`` alone is
    always regular: on ``F2 = 0``, ``dF2/dtheta3 = +-|(1 + d3 c2, r2 c2)|``.
    """
    return m.d4 != m.d3 and len(non_smooth_points(m)) == 0
