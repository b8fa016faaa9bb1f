"""Inverse kinematics: point IK, the number of solutions, the lift of a root.

Every real root ``t = tan(theta3/2)`` of the quartic (4) at ``(R, Z)`` gives
exactly one configuration when ``A = d3 + d4 cos theta3 != 0``
(:func:`lift_theta2`): ``A cos theta2 = (R - 1 - A^2 - B^2) / 2``,
``A sin theta2 = -z`` and ``theta1`` from ``(x, y) = Rz(theta1) (1 + A cos
theta2, B)``.  A root at ``t = infinity`` (leading coefficient zero) is
``theta3 = pi``.

One rule decides which roots are real, for :func:`n_ik` and :func:`ik`
alike: the companion eigenvalues, a root ``r`` being real when ``|Im r| <=
REAL_ROOT_TOL (1 + |r|)``; except near a critical curve, where two roots
nearly coincide (a complex pair or two real roots within
:data:`~cuspidal.tolerances.AMBIGUOUS_ROOT_TOL` ``(1 + |r|)^2``: two
solutions within about ``2e-5`` in ``theta3``) and eigenvalues cannot tell
which: there the real roots are isolated exactly (:func:`exact_n_ik`).  So
``len(ik(m, (rho, 0, z))) == n_ik(m, rho, z)`` at every section point, and
both are the exact count of the point as given; exactly on a critical curve
(a double root, in rational arithmetic) the double root is one solution.
"""
from __future__ import annotations

import flint
import numpy as np
from numpy.typing import ArrayLike

from . import offset_ik
from .kinematics import Manipulator, check_manipulator, fk, jacobian, quartic_coefficients
from .numerics import batch_roots, polish_root, wrap
from .tolerances import (
    AMBIGUOUS_ROOT_TOL,
    BATCH_NEWTON_MAX_STEP,
    COUNT_LEAD_ZERO_TOL,
    IK_CANDIDATE_TOL,
    IK_RESIDUAL_TOL,
    NEWTON_DET_TOL,
    NEWTON_MAX_STEP,
    NEWTON_RCOND,
    REACH_MARGIN,
    REAL_ROOT_TOL,
    ROOT_POLISH_ITERATIONS,
    ROOT_POLISH_MAX_STEP,
    SINGULAR_LINE_TOL,
)
from .validation import check_shape, real_array

__all__ = ["ik", "n_ik", "exact_n_ik", "exact_n_ik_rational", "count_real_roots", "section_ik",
           "lift_theta2"]


def _validate_point(point: object) -> np.ndarray:
    p = real_array("point", point, "a point (x, y, z) of finite real numbers")
    check_shape("point", p, shape=(3,), what="a point (x, y, z), shape (3,)")
    return p


def count_real_roots(coeffs: np.ndarray, imag_tol: float = REAL_ROOT_TOL) -> np.ndarray:
    """Number of real roots of many quartics, a root at infinity included.

    Parameters
    ----------
    coeffs : ndarray, shape (..., 5)
        Coefficients, highest power first.  A vanishing leading coefficient
        (below :data:`~cuspidal.tolerances.COUNT_LEAD_ZERO_TOL` times the
        largest) counts as one root ``t = infinity`` (``theta3 = pi``).
    imag_tol : float
        A root ``r`` is real when ``|Im r| <= imag_tol (1 + |r|)``.

    Returns
    -------
    ndarray of int, shape (...)
    """
    c = np.asarray(coeffs, dtype=float)
    scale = np.max(np.abs(c), axis=-1)
    lead0 = np.abs(c[..., 0]) <= COUNT_LEAD_ZERO_TOL * scale
    out = np.zeros(c.shape[:-1], dtype=int)
    if np.any(~lead0):
        r = batch_roots(c[~lead0])
        out[~lead0] = np.sum(np.abs(r.imag) <= imag_tol * (1.0 + np.abs(r)), axis=-1)
    if np.any(lead0):
        r = batch_roots(c[lead0][..., 1:])
        out[lead0] = 1 + np.sum(np.abs(r.imag) <= imag_tol * (1.0 + np.abs(r)), axis=-1)
    return out


def n_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike) -> np.ndarray:
    """Number of real IK solutions at section points ``(rho, z)``, vectorized.

    Near a critical curve, where two solutions nearly coincide (within about
    ``2e-5`` in ``theta3``, :data:`~cuspidal.tolerances.AMBIGUOUS_ROOT_TOL`),
    the point is counted exactly (:func:`exact_n_ik`): the count is that of
    the point as given, on whichever side of the curve rounding put it, and
    agrees with :func:`ik`.  Exactly on a critical curve a double root counts
    once (so the count may be odd: 1 or 3); at a point onto which a singular
    line maps, the roots are counted, not the circle of solutions.
    Points beyond the reach of the manipulator (``|p|^2 > (1 + d3 + d4)^2 +
    (r2 + d4)^2``, however large) have 0 solutions.

    Parameters
    ----------
    m : Manipulator
    rho, z : array_like
        Broadcastable coordinates of the section (finite reals).

    Returns
    -------
    ndarray of int
        Shape ``np.broadcast(rho, z).shape``.

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator or ``rho, z`` are not real numbers.
    ValueError
        If ``rho`` or ``z`` is not finite, or they do not broadcast.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> m = Manipulator(2, 1.5, 1)          # paper, Figure 1
    >>> n_ik(m, [1.0, 2.0, 6.0], [0.0, 0.5, 0.0]).tolist()
    [2, 4, 0]
    """
    check_manipulator(m)
    if m.r3 != 0.0:
        return offset_ik.n_ik(m, rho, z)
    rho = real_array("rho", rho)
    z = real_array("z", z)
    try:
        rho, z = np.broadcast_arrays(rho, z)
    except ValueError as exc:
        raise ValueError(f"rho and z must broadcast; got shapes {rho.shape}, {z.shape}") from exc
    with np.errstate(over="ignore"):  # huge points: R = inf, outside the workspace
        R = rho * rho + z * z
    inside = ~_beyond_reach(m, R)
    out = np.zeros(rho.shape, dtype=int)
    if np.any(inside):
        co = quartic_coefficients(m, R[inside], z[inside] ** 2).reshape(-1, 5)
        counts, _, _, ambiguous = _root_table(co)
        for j in np.flatnonzero(ambiguous):  # a near double root: counted exactly
            counts[j] = _exact_count(m, _fmpq(rho[inside].ravel()[j]), _fmpq(z[inside].ravel()[j]))
        out[inside] = counts
    return out


def _root_table(co: np.ndarray):
    """Roots of many quartics and the rule that says which are real.

    Returns ``(counts, roots, lead0, ambiguous)``: the number of real roots
    (the rule of :func:`count_real_roots`), the roots (NaN-padded to 4 when
    the leading coefficient vanishes, ``lead0``: one root ``t = inf``), and
    whether a quartic has a near double root (a complex pair with ``0 <
    |Im r| <= AMBIGUOUS_ROOT_TOL (1 + |r|)^2``, or two real roots closer than
    that: two solutions within about ``2 AMBIGUOUS_ROOT_TOL`` in ``theta3``),
    which companion eigenvalues cannot resolve.
    """
    c = np.asarray(co, dtype=float).reshape(-1, 5)
    scale = np.max(np.abs(c), axis=-1)
    lead0 = np.abs(c[:, 0]) <= COUNT_LEAD_ZERO_TOL * scale
    roots = np.full((len(c), 4), np.nan + 0j)
    if np.any(~lead0):
        roots[~lead0] = batch_roots(c[~lead0])
    if np.any(lead0):
        roots[lead0, :3] = batch_roots(c[lead0][:, 1:])
    size = 1.0 + np.abs(roots)
    with np.errstate(invalid="ignore"):
        real = np.abs(roots.imag) <= REAL_ROOT_TOL * size
        # in theta3 = 2 atan t a distance dt is 2 dt / (1 + t^2): hence size^2
        near = (roots.imag != 0) & (np.abs(roots.imag) <= AMBIGUOUS_ROOT_TOL * size**2)
        re = np.where(roots.imag == 0, roots.real, np.nan)
        gap = np.abs(re[:, :, None] - re[:, None, :]) <= AMBIGUOUS_ROOT_TOL * size[:, :, None] ** 2
    gap &= ~np.eye(4, dtype=bool)
    ambiguous = np.any(near, axis=1) | np.any(gap, axis=(1, 2))
    counts = np.sum(real, axis=1) + lead0
    return counts, roots, lead0, ambiguous


def _exact_real_roots(m: Manipulator, p: np.ndarray) -> tuple[list[float], bool]:
    """The distinct real roots ``t`` of the quartic at the point ``p = (x, y, z)``
    taken exactly, as floats (certified isolation, as :func:`exact_n_ik`), and
    whether ``t = inf`` is one."""
    x, y, z = (_fmpq(v) for v in p)
    co = _exact_quartic(m, x * x + y * y + z * z, z * z)
    poly = flint.fmpq_poly(co[::-1]).numer()
    ts = []
    if poly.degree() > 0:
        ts = sorted(float(r.real.mid()) for r, _ in poly.complex_roots() if r.imag == 0)
    return ts, co[0] == 0


def _fmpq(v: float) -> flint.fmpq:
    return flint.fmpq(*float(v).as_integer_ratio())


def exact_n_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike) -> np.ndarray:
    """:func:`n_ik` counted exactly: the distinct real roots of the quartic.

    The point ``(rho, z)`` and the manipulator are taken as exact rationals
    (a float is its exact binary value), the quartic (4) is formed in
    rational arithmetic and its real roots are isolated by ``arb``'s certified
    root finder (``flint.fmpz_poly.complex_roots``: real roots have an exactly
    zero imaginary part); a zero leading coefficient adds the root
    ``t = inf`` (``theta3 = pi``).  No tolerance: the count is right for the
    point as given, also very near a critical curve, where :func:`n_ik` may
    count a close pair of complex roots as real.  On a critical curve a
    double root counts once.  About 1 ms per point (a fallback of
    :func:`cuspidal.workspace_regions`).

    Parameters
    ----------
    m : Manipulator
    rho, z : array_like
        Broadcastable coordinates of the section (finite reals).

    Returns
    -------
    ndarray of int

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> exact_n_ik(Manipulator(2, 1.5, 1), [1.0, 2.0, 6.0], [0.0, 0.5, 0.0]).tolist()
    [2, 4, 0]
    """
    check_manipulator(m)
    if m.r3 != 0.0:
        return offset_ik.exact_n_ik(m, rho, z)
    rho = real_array("rho", rho)
    z = real_array("z", z)
    try:
        rho, z = np.broadcast_arrays(rho, z)
    except ValueError as exc:
        raise ValueError(f"rho and z must broadcast; got shapes {rho.shape}, {z.shape}") from exc
    out = np.zeros(rho.shape, dtype=int)
    for idx in np.ndindex(rho.shape):
        out[idx] = _exact_count(m, _fmpq(rho[idx]), _fmpq(z[idx]))
    return out


def _exact_count(m: Manipulator, rq: flint.fmpq, zq: flint.fmpq) -> int:
    """The number of distinct real roots of the quartic at the rational point ``(rq, zq)``."""
    co = _exact_quartic(m, rq * rq + zq * zq, zq * zq)
    poly = flint.fmpq_poly(co[::-1]).numer()
    n = 1 if co[0] == 0 else 0
    if poly.degree() > 0:
        n += sum(1 for r, _ in poly.complex_roots() if r.imag == 0)
    return n


def _exact_quartic(m: Manipulator, R: flint.fmpq, Z: flint.fmpq) -> list:
    """The coefficients of the quartic (4) at ``R = |p|^2``, ``Z = z^2`` in rational arithmetic."""
    d3, d4, r2 = (_fmpq(v) for v in m.params)
    L = d3 * d3 + d4 * d4 + r2 * r2
    m3, m4, m5 = 2 * r2 * d3 * d4 * d4, d4 * d4 * (r2 * r2 + 1), d3 * d3 * d4 * d4
    m0 = -(R - Z) + r2 * r2 + (R + 1 - L) ** 2 / 4
    m1 = (L - R + 1) * d4 * r2
    m2 = (L - R - 1) * d4 * d3
    return [m5 - m2 + m0, -2 * m3 + 2 * m1, -2 * m5 + 4 * m4 + 2 * m0, 2 * m3 + 2 * m1, m5 + m2 + m0]


def exact_n_ik_rational(m: Manipulator, rho, z) -> np.ndarray:
    """:func:`exact_n_ik` at points given exactly: ``rho``, ``z`` are sequences of
    ``mpmath.mpf`` (binary floats of any precision), ``fractions.Fraction`` or
    floats, each taken as the exact rational it is.

    Used by the certified route of :func:`cuspidal.workspace_regions`, whose
    sample points are computed at raised precision.
    """
    check_manipulator(m)
    return np.array([_exact_count(m, _to_fmpq(r), _to_fmpq(v)) for r, v in zip(rho, z)], dtype=int)


def _to_fmpq(v) -> flint.fmpq:
    """The exact rational value of an ``mpf``, ``Fraction``, int or float."""
    if hasattr(v, "man_exp"):  # mpmath.mpf: man * 2^exp
        man, ex = v.man_exp
        man, ex = int(man), int(ex)
        return flint.fmpq(man * 2**ex) if ex >= 0 else flint.fmpq(man, 2**-ex)
    if hasattr(v, "numerator") and hasattr(v, "denominator") and not isinstance(v, float):
        return flint.fmpq(int(v.numerator), int(v.denominator))
    return _fmpq(v)


def _beyond_reach(m: Manipulator, R: np.ndarray) -> np.ndarray:
    """Whether ``|p|^2 = R`` exceeds the reach of ``m`` (:data:`REACH_MARGIN`)."""
    reach2 = (1.0 + m.d3 + m.d4) ** 2 + (m.r2 + m.d4) ** 2
    return np.asarray(R) > (1.0 + REACH_MARGIN) * reach2


def lift_theta2(m: Manipulator, theta3: ArrayLike, R: ArrayLike, z: ArrayLike) -> tuple:
    """The lift of a root: ``theta2`` from ``theta3`` and ``(R, z)``, vectorized.

    ``A cos theta2 = (R - 1 - A^2 - B^2) / 2`` and ``A sin theta2 = -z`` with
    ``A = d3 + d4 cos theta3``, ``B = r2 + d4 sin theta3``.  Undefined (and
    not guarded) when ``A = 0``: the callers decide.

    Parameters
    ----------
    m : Manipulator
    theta3, R, z : float or ndarray
        Broadcastable; ``R = x^2 + y^2 + z^2``.

    Returns
    -------
    (theta2, A, B)
        ``theta2`` in ``(-pi, pi]``.
    """
    if m.r3 != 0.0:
        return offset_ik.lift_theta2(m, theta3, R, z)
    A = m.d3 + m.d4 * np.cos(theta3)
    B = m.r2 + m.d4 * np.sin(theta3)
    with np.errstate(divide="ignore", invalid="ignore"):
        th2 = np.arctan2(-z / A, (R - 1.0 - A * A - B * B) / (2.0 * A))
    return th2, A, B


def _theta3_candidates(m: Manipulator, co: np.ndarray, p: np.ndarray) -> tuple[list[float], bool]:
    """``theta3`` of the real roots of one quartic, by the rule of :func:`n_ik`.

    Returns ``(theta3 values, exact)``.  With a near double root (the
    ambiguity of :func:`_root_table`) the roots are isolated exactly at the
    point ``(rho, z)`` (``exact`` True: no polishing, which could jump between
    the two close roots); otherwise the real eigenvalues, polished.  ``co``:
    the quartic at the point ``p = (x, y, z)``.
    """
    _, roots, lead0, ambiguous = _root_table(co)
    if ambiguous[0]:
        ts, at_inf = _exact_real_roots(m, p)
        return [np.pi] * at_inf + [2.0 * np.arctan(t) for t in ts], True
    cands = [np.pi] if lead0[0] else []
    for root in roots[0]:
        if np.isfinite(root) and abs(root.imag) <= REAL_ROOT_TOL * (1.0 + abs(root)):
            t = polish_root(co, root.real, ROOT_POLISH_ITERATIONS, ROOT_POLISH_MAX_STEP)
            cands.append(2.0 * np.arctan(t))
    return cands, False


def ik(m: Manipulator, point: ArrayLike) -> np.ndarray:
    """Every real inverse-kinematic solution of ``point = (x, y, z)``.

    Parameters
    ----------
    m : Manipulator
    point : array_like, shape (3,)
        A point ``(x, y, z)`` of finite reals.

    Returns
    -------
    ndarray, shape (n, 3)
        Joint angles in ``[-pi, pi)``, sorted by ``theta3``; ``n = 0`` for a
        point outside the workspace (no exception).  For a point on the
        ``z`` axis every ``theta1`` works and ``theta1 = 0`` is returned; for
        a point onto which a whole singular line maps (``A = 0``) every
        ``theta2`` works and ``theta2 = 0`` is returned.  Near a singular
        curve two solutions nearly coincide; they are found from roots
        isolated exactly (not polished, never merged), so the number of
        solutions at a section point ``(rho, 0, z)`` is ``n_ik(m, rho, z)``;
        exactly on a singular curve (a double root) it is one solution.  (For
        ``y != 0`` the count is that of ``(x, y, z)`` itself, which may differ
        from ``n_ik`` at the rounded ``rho = hypot(x, y)`` when the point is
        within rounding of a critical curve.)

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator or ``point`` holds non-reals.
    ValueError
        If ``point`` is not finite or not of shape (3,).

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> m = Manipulator(2, 1.5, 1)
    >>> sols = ik(m, [2.0, 0.0, 0.5])      # in the region with four solutions
    >>> len(sols), bool(np.allclose(m.fk(sols), [2.0, 0.0, 0.5]))
    (4, True)
    """
    check_manipulator(m)
    if m.r3 != 0.0:
        return offset_ik.ik(m, point)
    p = _validate_point(point)
    x, y, z = p
    with np.errstate(over="ignore"):
        R, Z = float(p @ p), z * z
    if _beyond_reach(m, R):
        return np.empty((0, 3))
    sols = []
    cands, exact = _theta3_candidates(m, quartic_coefficients(m, R, Z), p)
    for th3 in cands:
        th2, A, B = lift_theta2(m, th3, R, z)
        if abs(A) < SINGULAR_LINE_TOL:
            th2 = 0.0
        u = 1.0 + A * np.cos(th2)
        th1 = np.arctan2(y, x) - np.arctan2(B, u) if (x or y) else 0.0
        th = np.array([th1, th2, th3])
        if not exact:  # near a double root Newton could merge the two solutions
            th = _newton(m, th, p)
        if np.linalg.norm(fk(m, th) - p) <= IK_RESIDUAL_TOL * (1.0 + np.linalg.norm(p)):
            sols.append(wrap(th))
    if not sols:
        return np.empty((0, 3))
    sols = np.array(sols)
    return sols[np.argsort(sols[:, 2], kind="stable")]


def _newton(m: Manipulator, th: np.ndarray, p: np.ndarray, iters: int = 3) -> np.ndarray:
    """A few damped Newton steps on ``fk(theta) = p``, kept only if they help."""
    best = th
    err = np.linalg.norm(fk(m, th) - p)
    for _ in range(iters):
        J = jacobian(m, best)
        try:
            step = np.linalg.lstsq(J, p - fk(m, best), rcond=NEWTON_RCOND)[0]
        except np.linalg.LinAlgError:
            break
        cand = best + step
        e = np.linalg.norm(fk(m, cand) - p)
        if e < err and np.linalg.norm(step) < NEWTON_MAX_STEP:
            best, err = cand, e
        else:
            break
    return best


def _newton_batch(m: Manipulator, th: np.ndarray, p: np.ndarray, iters: int = 3) -> np.ndarray:
    """Newton steps on ``fk(theta) = p`` for many configurations at once.

    Unlike :func:`_newton` (least squares, a step kept only if it lowers the
    residual), every row takes the full step unless ``|det J|`` is below
    :data:`~cuspidal.tolerances.NEWTON_DET_TOL` or the step is longer than
    :data:`~cuspidal.tolerances.BATCH_NEWTON_MAX_STEP`.
    """
    for _ in range(iters):
        J = jacobian(m, th)
        res = p - fk(m, th)
        good = np.abs(np.linalg.det(J)) > NEWTON_DET_TOL
        Js = np.where(good[..., None, None], J, np.eye(3))
        step = np.linalg.solve(Js, res[..., None])[..., 0]
        step = np.where(good[..., None] & (np.linalg.norm(step, axis=-1) < BATCH_NEWTON_MAX_STEP)[..., None],
                        step, 0.0)
        th = th + step
    return th


def section_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike, tol: float = IK_RESIDUAL_TOL) -> np.ndarray:
    """All IK solutions of many section points ``(rho, 0, z)`` at once.

    Real roots of the quartic (4) (:data:`~cuspidal.tolerances.IK_CANDIDATE_TOL`)
    are lifted to configurations by :func:`lift_theta2`, polished by three
    Newton steps on the forward kinematics, and kept when
    ``|fk(theta) - p| <= tol (1 + |p|)``.

    Parameters
    ----------
    m : Manipulator
    rho, z : array_like
        Broadcastable section coordinates (finite reals).
    tol : float
        Relative residual below which a configuration is kept.

    Returns
    -------
    ndarray, shape (k, 4, 3)
        Joint angles wrapped to ``[-pi, pi)``; missing solutions are NaN.
    """
    check_manipulator(m)
    if m.r3 != 0.0:
        return offset_ik.section_ik(m, rho, z, tol)
    rho = np.atleast_1d(real_array("rho", rho))
    z = np.atleast_1d(real_array("z", z))
    rho, z = np.broadcast_arrays(rho, z)
    R, Z = rho * rho + z * z, z * z
    co = quartic_coefficients(m, R, Z)
    roots = batch_roots(co)  # (k, 4)
    real = np.abs(roots.imag) <= IK_CANDIDATE_TOL * (1.0 + np.abs(roots))
    th3 = 2.0 * np.arctan(roots.real)
    th2, A, B = lift_theta2(m, th3, R[:, None], z[:, None])
    u = 1.0 + A * np.cos(th2)
    th1 = -np.arctan2(B, u)
    th = np.stack([th1, th2, th3], axis=-1)
    p = np.stack([rho, np.zeros_like(rho), z], axis=-1)[:, None, :]
    p = np.broadcast_to(p, th.shape)
    ok = real & np.all(np.isfinite(th), axis=-1)
    th = np.where(ok[..., None], th, 0.0)
    th = _newton_batch(m, th, p)
    err = np.linalg.norm(fk(m, th) - p, axis=-1)
    ok &= err <= tol * (1.0 + np.linalg.norm(p, axis=-1))
    th = wrap(th)
    return np.where(ok[..., None], th, np.nan)
