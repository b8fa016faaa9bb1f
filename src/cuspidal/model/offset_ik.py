"""Inverse kinematics with an offset ``r3 != 0`` (layer 2).

The functions of :mod:`cuspidal.ik` take the lift and the reach bound from
here when ``m.r3 != 0`` (the real roots are decided, and the section
points solved, by the rule of :mod:`cuspidal.model.quartic_roots`, the same for
every ``r3``).  The IK
equation is still the quartic (4) in ``t = tan(theta3/2)`` (with ``L +
r3^2``, :func:`cuspidal.model.kinematics.quartic_m`): at most four solutions.  A
real root ``theta3`` gives exactly one configuration, since ``W = sqrt(A^2 +
r3^2) > 0`` (:func:`lift_theta2`)::

    K = (R - 1 - W^2 - B^2) / 2 = A cos theta2 + r3 sin theta2
    z = -A sin theta2 + r3 cos theta2
    cos theta2 = (A K + r3 z) / W^2,   sin theta2 = (r3 K - A z) / W^2,

then ``theta1`` from ``(x, y) = Rz(theta1) (1 + A c2 + r3 s2, B)``.  The
lines ``A = 0`` of the paper's family (every ``theta2`` a solution) are gone.

The quartic of ``r3`` at ``(R, Z)`` is the quartic of the same ``(d3, d4,
r2)`` with ``r3 = 0`` at ``(R - r3^2, Z - r3^2)``: the section of the offset
manipulator is the paper's one with ``z^2`` shifted by ``r3^2`` (the points
with ``z^2 < r3^2`` come from the "virtual" points ``Z < 0`` of ``r3 = 0``).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.model.kinematics import Manipulator
from cuspidal.model.offset_chart import check_offset

__all__ = ["lift_theta2", "lift_root", "reach_squared"]


def reach_squared(m: Manipulator) -> float:
    """An upper bound of ``|fk|^2``: ``(1 + sqrt((d3 + d4)^2 + r3^2))^2 + (r2 + d4)^2``.

    ``|fk|^2 = 1 + 2 W cos psi + W^2 + B^2 <= (1 + W)^2 + B^2`` with ``W <=
    sqrt((d3 + d4)^2 + r3^2)`` and ``|B| <= r2 + d4``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    """
    check_offset(m)
    return (1.0 + float(np.hypot(m.d3 + m.d4, m.r3))) ** 2 + (m.r2 + m.d4) ** 2


def lift_theta2(m: Manipulator, theta3: ArrayLike, R: ArrayLike, z: ArrayLike) -> tuple:
    """The lift of a root with ``r3 != 0``: ``theta2`` from ``theta3`` and ``(R, z)``.

    ``cos theta2 = (A K + r3 z) / W^2``, ``sin theta2 = (r3 K - A z) / W^2``
    with ``K = (R - 1 - W^2 - B^2) / 2`` (module docstring).  Defined
    everywhere (``W > 0``), vectorised.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    theta3, R, z : float or ndarray
        Broadcastable; ``R = x^2 + y^2 + z^2``.

    Returns
    -------
    (theta2, A, B)
        ``theta2`` in ``(-pi, pi]``; ``A = d3 + d4 cos theta3``, ``B = r2 +
        d4 sin theta3``.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, r3=0.4)
    >>> p = m.fk([0.0, 1.0, 0.5])
    >>> th2, A, B = lift_theta2(m, 0.5, float(p @ p), p[2])
    >>> round(float(th2), 12)
    1.0
    """
    check_offset(m)
    A = m.d3 + m.d4 * np.cos(theta3)
    B = m.r2 + m.d4 * np.sin(theta3)
    W2 = A * A + m.r3 * m.r3
    K = (np.asarray(R, dtype=float) - 1.0 - W2 - B * B) / 2.0
    z = np.asarray(z, dtype=float)
    return np.arctan2(m.r3 * K - A * z, A * K + m.r3 * z), A, B


def lift_root(m: Manipulator, theta3: float, R: float, z: float) -> tuple:
    """``(theta2, u, B)`` of a root (:func:`lift_theta2`), ``u = 1 + A cos theta2 +
    r3 sin theta2`` and ``B`` the arm-plane coordinates of the end point: the lift
    used by :func:`cuspidal.model.ik.ik` (through :func:`cuspidal.model.quartic_roots.solve_point`)."""
    th2, A, B = lift_theta2(m, theta3, R, z)
    return th2, 1.0 + A * np.cos(th2) + m.r3 * np.sin(th2), B
