"""Bounds on ``det J`` and its derivatives with an offset ``r3 != 0`` (for :mod:`cuspidal.motion.certify`).

With ``A = d3 + d4 c3``, ``D = d3 s3 - r2 c3``, ``U = A c2 + r3 s2`` and
``V = -A s2 + r3 c2`` (``|U|, |V| <= W_max = sqrt((d3 + d4)^2 + r3^2)``)::

    det J = d4 (A s3 + U D)
    d/dtheta2 = d4 V D
    d/dtheta3 = d4 (-d4 s3^2 + A c3 - d4 s3 c2 D + U (d3 c3 + r2 s3))

With ``|D|, |D'| <= q = sqrt(d3^2 + r2^2)`` the bounds of
:mod:`cuspidal.motion.certify` become those below; at ``r3 = 0`` (``W_max = d3 +
d4``) they are the family's bounds, and :mod:`cuspidal.motion.certify` uses them
for both models.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.validation import real_array
from cuspidal.model.kinematics import Manipulator, check_manipulator

__all__ = ["offset_det_gradient", "offset_lipschitz_bound", "offset_hessian_bound"]


def offset_det_gradient(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """Gradient ``(d/dtheta2, d/dtheta3)`` of ``det J`` with ``r3``, shape ``(..., 2)``."""
    check_manipulator(m)
    t2, t3 = np.broadcast_arrays(real_array("theta2", theta2), real_array("theta3", theta3))
    c2, s2, c3, s3 = np.cos(t2), np.sin(t2), np.cos(t3), np.sin(t3)
    A = m.d3 + m.d4 * c3
    D = m.d3 * s3 - m.r2 * c3
    U = A * c2 + m.r3 * s2
    V = -A * s2 + m.r3 * c2
    g2 = m.d4 * V * D
    g3 = m.d4 * (-m.d4 * s3 * s3 + A * c3 - m.d4 * s3 * c2 * D + U * (m.d3 * c3 + m.r2 * s3))
    return np.stack([g2, g3], axis=-1)


def _w_max(m: Manipulator) -> float:
    return float(np.hypot(m.d3 + m.d4, m.r3))


def offset_lipschitz_bound(m: Manipulator) -> float:
    """An upper bound of ``|grad det J|`` over the torus, with ``r3``.

    ``|d/dtheta2| <= d4 W q`` and ``|d/dtheta3| <= d4 (d4 + (d3 + d4) + d4 q
    + W q)`` (``W = W_max``).
    """
    check_manipulator(m)
    q, w = float(np.hypot(m.d3, m.r2)), _w_max(m)
    g2 = m.d4 * w * q
    g3 = m.d4 * (m.d4 + (m.d3 + m.d4) + m.d4 * q + w * q)
    return float(np.hypot(g2, g3))


def offset_hessian_bound(m: Manipulator) -> float:
    """An upper bound of the norm of the Hessian of ``det J`` on the torus, with ``r3``.

    ``f22 = -d4 U D``, ``f23 = d4 (d4 s2 s3 D + V D')`` and ``f33 = d4 (-d4 c3
    s3 - 2 d4 s3 c3 - A s3 - d4 c3 c2 D - 2 d4 s3 c2 D' - U D)``, bounded term
    by term (Frobenius norm of the bounds).
    """
    check_manipulator(m)
    q, w = float(np.hypot(m.d3, m.r2)), _w_max(m)
    d3, d4 = m.d3, m.d4
    f22 = d4 * w * q
    f23 = d4 * (d4 * q + w * q)
    f33 = d4 * (3.0 * d4 + (d3 + d4) + 3.0 * d4 * q + w * q)
    return float(np.sqrt(f22**2 + 2 * f23**2 + f33**2))
