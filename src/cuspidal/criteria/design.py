"""Performance criteria of Baili's thesis, by sampling."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cuspidal.base.tolerances import SINGULAR_RATIO
from cuspidal.model.kinematics import Manipulator, jacobian, quartic_coefficients

__all__ = ["DesignCriteria", "design_criteria", "n_real_roots_quartic"]


@dataclass(frozen=True)
class DesignCriteria:
    """Performance criteria of one manipulator.

    Attributes
    ----------
    four_share : float
        Volume of the workspace reached with 4 IK solutions over the
        workspace volume.
    volume_ratio : float
        Workspace volume over the volume of the sphere of radius the reach.
    inv_cond_mean, inv_cond_max : float
        Mean and maximum over the joint torus (uniform in ``theta2, theta3``)
        of ``1/kappa``, ``kappa`` the condition number of the Jacobian (the
        maximum of ``kappa`` itself is infinite: every workspace contains
        singular points).
    """

    four_share: float
    volume_ratio: float
    inv_cond_mean: float
    inv_cond_max: float


def n_real_roots_quartic(coeffs) -> np.ndarray:
    """Number of distinct real roots of quartics from the signs of their invariants.

    ``coeffs`` ``(..., 5)``, highest power first, ``a != 0``.  With the
    discriminant ``Delta``, ``P = 8ac - 3b^2`` and ``D = 64a^3 e - 16a^2 c^2
    + 16ab^2 c - 16a^2 bd - 3b^4``: ``Delta < 0`` two real roots; ``Delta > 0``
    four if ``P < 0`` and ``D < 0``, else none.  (Points with ``Delta = 0`` are
    on a critical curve, a null set for the volumes of :func:`design_criteria`.)
    """
    c = np.asarray(coeffs, dtype=float)
    c = c / np.max(np.abs(c), axis=-1, keepdims=True)
    a, b, cc, d, e = np.moveaxis(c, -1, 0)
    disc = (
        256 * a**3 * e**3 - 192 * a**2 * b * d * e**2 - 128 * a**2 * cc**2 * e**2
        + 144 * a**2 * cc * d**2 * e - 27 * a**2 * d**4 + 144 * a * b**2 * cc * e**2
        - 6 * a * b**2 * d**2 * e - 80 * a * b * cc**2 * d * e + 18 * a * b * cc * d**3
        + 16 * a * cc**4 * e - 4 * a * cc**3 * d**2 - 27 * b**4 * e**2 + 18 * b**3 * cc * d * e
        - 4 * b**3 * d**3 - 4 * b**2 * cc**3 * e + b**2 * cc**2 * d**2
    )
    P = 8 * a * cc - 3 * b**2
    D = 64 * a**3 * e - 16 * a**2 * cc**2 + 16 * a * b**2 * cc - 16 * a**2 * b * d - 3 * b**4
    four = (disc > 0) & (P < 0) & (D < 0)
    return np.where(disc < 0, 2, np.where(four, 4, 0))


def design_criteria(m: Manipulator | tuple, n: int = 64) -> DesignCriteria:
    """The thesis's criteria, by sampling (``n`` is the grid resolution).

    Volumes are integrals over the half section ``(rho, z)`` of ``2 pi rho``
    times the indicator of ``n_ik > 0`` (resp. ``= 4``; counted by
    :func:`n_real_roots_quartic`), on an ``n x 2n``
    midpoint grid of ``[0, reach] x [-reach, reach]``; the reach is
    ``max |p|`` over the joint grid.  Midpoint sampling: the error is of the
    order of the grid step over the reach.
    """
    if not isinstance(m, Manipulator):
        m = Manipulator(*m)
    th = (np.arange(n) + 0.5) / n * 2 * np.pi - np.pi
    T2, T3 = np.meshgrid(th, th, indexing="ij")
    theta = np.stack([np.zeros_like(T2), T2, T3], axis=-1).reshape(-1, 3)
    J = jacobian(m, theta)
    ev = np.linalg.eigvalsh(np.einsum("nki,nkj->nij", J, J))  # squared singular values
    ev = np.clip(ev, 0.0, None)
    inv = np.where(ev[:, 0] > SINGULAR_RATIO**2 * ev[:, -1], np.sqrt(ev[:, 0] / ev[:, -1]), 0.0)
    A = m.d3 + m.d4 * np.cos(T3)
    B = m.r2 + m.d4 * np.sin(T3)
    reach = float(np.sqrt(np.max((1 + np.abs(A)) ** 2 + B * B)))
    h = reach / n
    rho = (np.arange(n) + 0.5) * h
    z = (np.arange(2 * n) + 0.5) * h - reach
    RH, ZZ = np.meshgrid(rho, z, indexing="ij")
    R = RH * RH + ZZ * ZZ
    k = n_real_roots_quartic(quartic_coefficients(m, R, ZZ * ZZ))
    wgt = 2 * np.pi * RH * h * h
    vol = float(np.sum(wgt * (k > 0)))
    v4 = float(np.sum(wgt * (k == 4)))
    return DesignCriteria(
        four_share=v4 / vol if vol > 0 else 0.0,
        volume_ratio=vol / (4.0 / 3.0 * np.pi * reach**3),
        inv_cond_mean=float(inv.mean()),
        inv_cond_max=float(inv.max()),
    )
