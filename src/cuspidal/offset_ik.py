"""Inverse kinematics with an offset ``r3 != 0`` (layer 2).

The functions of :mod:`cuspidal.ik` take the lift and the reach bound from
here when ``m.r3 != 0`` (the real roots are decided by the rule of
:mod:`cuspidal.quartic_roots`, the same for every ``r3``), and
:func:`cuspidal.ik.section_ik` dispatches to :func:`section_ik`.  The IK
equation is still the quartic (4) in ``t = tan(theta3/2)`` (with ``L +
r3^2``, :func:`cuspidal.kinematics.quartic_m`): at most four solutions.  A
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

from .kinematics import Manipulator, fk, quartic_coefficients
from .numerics import wrap
from .offset import check_offset
from .quartic_roots import beyond_reach, exact_real_roots, newton_batch, root_table
from .tolerances import IK_RESIDUAL_TOL, REAL_ROOT_TOL
from .validation import real_array

__all__ = ["lift_theta2", "lift_root", "reach_squared", "section_ik"]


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


def _section(rho: object, z: object) -> tuple[np.ndarray, np.ndarray]:
    rho = real_array("rho", rho)
    z = real_array("z", z)
    try:
        return tuple(np.broadcast_arrays(rho, z))
    except ValueError as exc:
        raise ValueError(f"rho and z must broadcast; got shapes {rho.shape}, {z.shape}") from exc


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
    used by :func:`cuspidal.ik.ik` (through :func:`cuspidal.quartic_roots.solve_point`)."""
    th2, A, B = lift_theta2(m, theta3, R, z)
    return th2, 1.0 + A * np.cos(th2) + m.r3 * np.sin(th2), B


def section_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike, tol: float = IK_RESIDUAL_TOL) -> np.ndarray:
    """All IK solutions of many section points ``(rho, 0, z)`` (``r3 != 0``).

    The real roots of the quartic by the rule of :func:`cuspidal.n_ik`
    (:func:`cuspidal.quartic_roots.root_table`) lifted by :func:`lift_theta2`,
    polished by Newton steps on the forward kinematics and kept when
    ``|fk(theta) - p| <= tol (1 + |p|)``.  A quartic with a near double root
    takes the roots isolated exactly (not polished, never merged), so the
    number of solutions of a row is :func:`cuspidal.n_ik`'s.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    rho, z : array_like
        Broadcastable section coordinates (finite reals).
    tol : float
        Relative residual below which a configuration is kept.

    Returns
    -------
    ndarray, shape (k, 4, 3)
        Joint angles wrapped to ``[-pi, pi)``, sorted by ``theta3`` (NaN
        rows, for missing solutions, last).
    """
    check_offset(m)
    rho, z = _section(rho, z)
    rho, z = np.atleast_1d(rho).ravel(), np.atleast_1d(z).ravel()
    k = len(rho)
    out = np.full((k, 4, 3), np.nan)
    with np.errstate(over="ignore"):
        R = rho * rho + z * z
    inside = ~beyond_reach(R, reach_squared(m))
    if not np.any(inside):
        return out
    R, Zs, rr, zz = R[inside], z[inside] ** 2, rho[inside], z[inside]
    th3, real, exact = _theta3_table(m, quartic_coefficients(m, R, Zs), rr, zz)
    th2, A, B = lift_theta2(m, th3, R[:, None], zz[:, None])
    u = 1.0 + A * np.cos(th2) + m.r3 * np.sin(th2)
    th1 = -np.arctan2(B, u)
    th = np.stack([th1, th2, th3], axis=-1)
    p = np.broadcast_to(np.stack([rr, np.zeros_like(rr), zz], axis=-1)[:, None, :], th.shape)
    th = np.where(real[..., None], th, 0.0)
    polished = newton_batch(m, th, p, iters=4)
    th = np.where(exact[:, None, None], th, polished)  # exact roots: not polished
    err = np.linalg.norm(fk(m, th) - p, axis=-1)
    ok = real & (err <= tol * (1.0 + np.linalg.norm(p, axis=-1)))
    sols = np.where(ok[..., None], wrap(th), np.nan)
    key = np.where(np.isnan(sols[..., 2]), np.inf, sols[..., 2])
    order = np.argsort(key, axis=1, kind="stable")
    out[inside] = np.take_along_axis(sols, order[..., None], axis=1)
    return out


def _theta3_table(m: Manipulator, co: np.ndarray, rho: np.ndarray, z: np.ndarray) -> tuple:
    """``theta3`` of the real roots of quartics (rows), the rule of
    :func:`cuspidal.quartic_roots.root_table`: ``(theta3, real, exact)`` of
    shapes (k, 4), (k, 4), (k,); rows with a near double root (``exact``) take
    the roots isolated exactly at ``(rho, 0, z)``."""
    _, roots, lead0, ambiguous = root_table(co)
    with np.errstate(invalid="ignore"):
        real = np.abs(roots.imag) <= REAL_ROOT_TOL * (1.0 + np.abs(roots))
    th3 = 2.0 * np.arctan(np.nan_to_num(roots.real))
    th3[lead0, 3], real[lead0, 3] = np.pi, True  # the root t = inf
    for j in np.flatnonzero(ambiguous):
        ts, at_inf = exact_real_roots(m, np.array([rho[j], 0.0, z[j]]))
        vals = [np.pi] * at_inf + [2.0 * np.arctan(t) for t in ts]
        th3[j], real[j] = 0.0, False
        th3[j, :len(vals)], real[j, :len(vals)] = vals, True
    return th3, real, ambiguous
