"""Inverse kinematics with an offset ``r3 != 0`` (layer 2).

The functions of :mod:`cuspidal.ik` dispatch here when ``m.r3 != 0``.  The IK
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

import flint
import numpy as np
from numpy.typing import ArrayLike

from .kinematics import Manipulator, fk, jacobian, quartic_coefficients
from .numerics import batch_roots, wrap
from .offset import check_offset
from .tolerances import (
    BATCH_NEWTON_MAX_STEP,
    COUNT_LEAD_ZERO_TOL,
    IK_CANDIDATE_TOL,
    IK_DUPLICATE_TOL,
    IK_LEAD_ZERO_TOL,
    IK_RESIDUAL_TOL,
    NEWTON_DET_TOL,
    REACH_MARGIN,
    REAL_ROOT_TOL,
)
from .validation import check_shape, real_array

__all__ = ["lift_theta2", "reach_squared", "n_ik", "exact_n_ik", "section_ik", "ik"]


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


def _beyond_reach(m: Manipulator, R: np.ndarray) -> np.ndarray:
    return np.asarray(R) > (1.0 + REACH_MARGIN) * reach_squared(m)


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


def _count_real_roots(c: np.ndarray) -> np.ndarray:
    """Real roots of quartics (rows), a root at infinity included.

    The rule of :func:`cuspidal.ik.count_real_roots`: a leading coefficient
    below ``COUNT_LEAD_ZERO_TOL`` times the largest is a root ``t = inf``;
    a root is real when ``|Im r| <= REAL_ROOT_TOL (1 + |r|)``.
    """
    scale = np.max(np.abs(c), axis=-1)
    lead0 = np.abs(c[..., 0]) <= COUNT_LEAD_ZERO_TOL * scale
    out = np.zeros(c.shape[:-1], dtype=int)
    for rows, cols, extra in ((~lead0, slice(None), 0), (lead0, slice(1, None), 1)):
        if np.any(rows):
            r = batch_roots(c[rows][..., cols])
            out[rows] = extra + np.sum(np.abs(r.imag) <= REAL_ROOT_TOL * (1.0 + np.abs(r)), axis=-1)
    return out


def n_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike) -> np.ndarray:
    """Number of real IK solutions at section points ``(rho, z)`` (``r3 != 0``), vectorised.

    The real roots of the quartic (4) (with ``L + r3^2``), counted as
    :func:`cuspidal.ik.n_ik` does; 0 beyond :func:`reach_squared`.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    rho, z : array_like
        Broadcastable coordinates of the section (finite reals).

    Returns
    -------
    ndarray of int
        Shape ``np.broadcast(rho, z).shape``.
    """
    check_offset(m)
    rho, z = _section(rho, z)
    with np.errstate(over="ignore"):
        R = rho * rho + z * z
    inside = ~_beyond_reach(m, R)
    out = np.zeros(rho.shape, dtype=int)
    if np.any(inside):
        co = quartic_coefficients(m, R[inside], z[inside] ** 2)
        out[inside] = _count_real_roots(co.reshape(-1, 5))
    return out


def _fmpq(v: float) -> flint.fmpq:
    return flint.fmpq(*float(v).as_integer_ratio())


def exact_n_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike) -> np.ndarray:
    """:func:`n_ik` counted exactly (``r3 != 0``): distinct real roots, certified.

    As :func:`cuspidal.ik.exact_n_ik`, with ``L = d3^2 + d4^2 + r2^2 + r3^2``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    rho, z : array_like
        Broadcastable coordinates of the section (finite reals).

    Returns
    -------
    ndarray of int
    """
    check_offset(m)
    rho, z = _section(rho, z)
    d3, d4, r2, r3 = (_fmpq(v) for v in m.params4)
    L = d3 * d3 + d4 * d4 + r2 * r2 + r3 * r3
    m3, m4, m5 = 2 * r2 * d3 * d4 * d4, d4 * d4 * (r2 * r2 + 1), d3 * d3 * d4 * d4
    out = np.zeros(rho.shape, dtype=int)
    for idx in np.ndindex(rho.shape):
        rq, zq = _fmpq(rho[idx]), _fmpq(z[idx])
        Z = zq * zq
        R = rq * rq + Z
        m0 = -(R - Z) + r2 * r2 + (R + 1 - L) ** 2 / 4
        m1 = (L - R + 1) * d4 * r2
        m2 = (L - R - 1) * d4 * d3
        co = [m5 - m2 + m0, -2 * m3 + 2 * m1, -2 * m5 + 4 * m4 + 2 * m0, 2 * m3 + 2 * m1, m5 + m2 + m0]
        poly = flint.fmpq_poly(co[::-1]).numer()
        n = 1 if co[0] == 0 else 0
        if poly.degree() > 0:
            n += sum(1 for r, _ in poly.complex_roots() if r.imag == 0)
        out[idx] = n
    return out


def _theta3_candidates(co: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``theta3`` of the (nearly) real roots of quartics (rows), and a mask, shape (k, 4).

    A leading coefficient below ``IK_LEAD_ZERO_TOL`` times the largest gives
    the root ``theta3 = pi`` and the roots of the cubic.
    """
    k = co.shape[0]
    roots = np.full((k, 4), np.nan + 0j)
    lead0 = np.abs(co[:, 0]) <= IK_LEAD_ZERO_TOL * np.max(np.abs(co), axis=-1)
    if np.any(~lead0):
        roots[~lead0] = batch_roots(co[~lead0])
    if np.any(lead0):
        sub = co[lead0][:, 1:]
        cubic = np.abs(sub[:, 0]) > 0.0
        r = np.full((len(sub), 3), np.nan + 0j)
        if np.any(cubic):
            r[cubic] = batch_roots(sub[cubic])
        roots[lead0] = np.column_stack([r, np.full(len(sub), np.inf + 0j)])
    real = np.isfinite(roots.imag) & (
        np.abs(roots.imag) <= IK_CANDIDATE_TOL * (1.0 + np.abs(np.nan_to_num(roots, posinf=0.0))))
    real |= np.isinf(roots.real)
    th3 = np.where(np.isinf(roots.real), np.pi, 2.0 * np.arctan(np.nan_to_num(roots.real)))
    return th3, real


def _newton_batch(m: Manipulator, th: np.ndarray, p: np.ndarray, iters: int = 4) -> np.ndarray:
    """Full Newton steps on ``fk(theta) = p`` (the rule of :mod:`cuspidal.ik`)."""
    for _ in range(iters):
        J = jacobian(m, th)
        res = p - fk(m, th)
        good = np.abs(np.linalg.det(J)) > NEWTON_DET_TOL
        Js = np.where(good[..., None, None], J, np.eye(3))
        step = np.linalg.solve(Js, res[..., None])[..., 0]
        ok = good & (np.linalg.norm(step, axis=-1) < BATCH_NEWTON_MAX_STEP)
        th = th + np.where(ok[..., None], step, 0.0)
    return th


def section_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike, tol: float = IK_RESIDUAL_TOL) -> np.ndarray:
    """All IK solutions of many section points ``(rho, 0, z)`` (``r3 != 0``).

    As :func:`cuspidal.ik.section_ik`: the (nearly) real roots of the quartic
    lifted by :func:`lift_theta2`, polished by Newton steps on the forward
    kinematics and kept when ``|fk(theta) - p| <= tol (1 + |p|)``; two
    candidates converging to one configuration (a near double root) are
    kept once.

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
    inside = ~_beyond_reach(m, R)
    if not np.any(inside):
        return out
    R, Zs, rr, zz = R[inside], z[inside] ** 2, rho[inside], z[inside]
    th3, real = _theta3_candidates(quartic_coefficients(m, R, Zs))
    th2, A, B = lift_theta2(m, th3, R[:, None], zz[:, None])
    u = 1.0 + A * np.cos(th2) + m.r3 * np.sin(th2)
    th1 = -np.arctan2(B, u)
    th = np.stack([th1, th2, th3], axis=-1)
    p = np.broadcast_to(np.stack([rr, np.zeros_like(rr), zz], axis=-1)[:, None, :], th.shape)
    th = np.where(real[..., None], th, 0.0)
    th = _newton_batch(m, th, p)
    err = np.linalg.norm(fk(m, th) - p, axis=-1)
    ok = real & (err <= tol * (1.0 + np.linalg.norm(p, axis=-1)))
    th = wrap(th)
    sols = np.where(ok[..., None], th, np.nan)
    # duplicates (a near double root lifted twice) and the order by theta3
    for i in range(4):
        for j in range(i):
            same = np.max(np.abs(wrap(sols[:, i] - sols[:, j])), axis=-1) <= IK_DUPLICATE_TOL
            sols[same, i] = np.nan
    key = np.where(np.isnan(sols[..., 2]), np.inf, sols[..., 2])
    order = np.argsort(key, axis=1, kind="stable")
    out[inside] = np.take_along_axis(sols, order[..., None], axis=1)
    return out


def ik(m: Manipulator, point: ArrayLike) -> np.ndarray:
    """Every real inverse-kinematic solution of ``point = (x, y, z)`` (``r3 != 0``).

    The solutions of the section point ``(sqrt(x^2 + y^2), z)``
    (:func:`section_ik`) turned by ``theta1 += atan2(y, x)`` (``theta1 =
    0`` on the ``z`` axis), each polished once more at the point itself.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    point : array_like, shape (3,)
        A point ``(x, y, z)`` of finite reals.

    Returns
    -------
    ndarray, shape (n, 3)
        Joint angles in ``[-pi, pi)``, sorted by ``theta3``; ``n = 0`` for a
        point outside the workspace.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, r3=0.3)
    >>> p = m.fk([0.4, -1.0, 2.0])
    >>> sols = ik(m, p)
    >>> bool(np.allclose(m.fk(sols), p)), bool(np.any(np.all(np.isclose(sols, [0.4, -1.0, 2.0]), axis=1)))
    (True, True)
    """
    check_offset(m)
    p = real_array("point", point, "a point (x, y, z) of finite reals")
    check_shape("point", p, shape=(3,), what="a point (x, y, z), shape (3,)")
    x, y, z = p
    sols = section_ik(m, float(np.hypot(x, y)), z)[0]
    sols = sols[np.all(np.isfinite(sols), axis=-1)]
    if len(sols) == 0:
        return np.empty((0, 3))
    if x or y:
        sols[:, 0] += np.arctan2(y, x)
    sols = _newton_batch(m, sols, np.broadcast_to(p, sols.shape), iters=2)
    keep = np.linalg.norm(fk(m, sols) - p, axis=-1) <= IK_RESIDUAL_TOL * (1.0 + np.linalg.norm(p))
    return wrap(sols[keep])
