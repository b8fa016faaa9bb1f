"""The real roots of the IK quartic and their lift, one rule for every ``r3`` (layer 1).

Shared by :mod:`cuspidal.ik` (``r3 = 0``) and :mod:`cuspidal.model.offset_ik`
(``r3 != 0``): the quartic (4) in ``t = tan(theta3/2)`` has the same form for
every offset (``L + r3^2``, :func:`cuspidal.model.kinematics.quartic_m`); only the
lift of ``theta2`` and the reach bound differ, and those are passed in.

The rule deciding which roots are real (:func:`root_table`): the companion
eigenvalues, a root ``r`` being real when ``|Im r| <= REAL_ROOT_TOL (1 +
|r|)``; except near a critical curve, where two roots nearly coincide (a
complex pair or two real roots within
:data:`~cuspidal.base.tolerances.AMBIGUOUS_ROOT_TOL` ``(1 + |r|)^2``) and
eigenvalues cannot tell which: there the real roots are isolated exactly
(rational coefficients, ``arb``'s certified root finder: :func:`exact_count`,
:func:`exact_real_roots`).  So the count of :func:`count_section` and the
solutions of :func:`solve_point` agree at every point.
"""
from __future__ import annotations

from collections.abc import Callable

import flint
import numpy as np

from cuspidal.base.numerics import batch_roots, polish_root, wrap
from cuspidal.base.tolerances import (
    AMBIGUOUS_ROOT_TOL,
    BATCH_NEWTON_MAX_STEP,
    COUNT_LEAD_ZERO_TOL,
    IK_RESIDUAL_TOL,
    NEWTON_DET_TOL,
    NEWTON_MAX_STEP,
    NEWTON_RCOND,
    REACH_MARGIN,
    REAL_ROOT_TOL,
    ROOT_POLISH_ITERATIONS,
    ROOT_POLISH_MAX_STEP,
)
from cuspidal.model.dh import cos_sin, general_terms
from cuspidal.model.kinematics import (
    Manipulator,
    fk,
    jacobian,
    quartic_coefficients,
    quartic_from_terms,
    quartic_terms,
)

__all__ = ["count_real_roots", "root_table", "to_fmpq", "exact_quartic", "exact_count",
           "exact_real_roots", "beyond_reach", "count_section", "theta3_candidates",
           "solve_point", "solve_section", "newton", "newton_batch", "section_quartic"]

#: ``lift(theta3, R, z) -> (theta2, u, B)``: the configuration of a root, ``u``
#: and ``B`` the arm-plane coordinates of the end point (``theta1 = atan2(y, x)
#: - atan2(B, u)``); vectorised (:func:`solve_section` passes arrays).
Lift = Callable[[float, float, float], tuple]


def count_real_roots(coeffs: np.ndarray, imag_tol: float = REAL_ROOT_TOL) -> np.ndarray:
    """Number of real roots of many quartics, a root at infinity included.

    Parameters
    ----------
    coeffs : ndarray, shape (..., 5)
        Coefficients, highest power first.  A vanishing leading coefficient
        (below :data:`~cuspidal.base.tolerances.COUNT_LEAD_ZERO_TOL` times the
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


def root_table(co: np.ndarray):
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


def to_fmpq(v) -> flint.fmpq:
    """The exact rational value of a float, an ``mpmath.mpf``, a ``Fraction`` or an int."""
    if hasattr(v, "man_exp"):  # mpmath.mpf: man * 2^exp
        man, ex = v.man_exp
        man, ex = int(man), int(ex)
        return flint.fmpq(man * 2**ex) if ex >= 0 else flint.fmpq(man, 2**-ex)
    if hasattr(v, "numerator") and hasattr(v, "denominator") and not isinstance(v, float):
        return flint.fmpq(int(v.numerator), int(v.denominator))
    return flint.fmpq(*float(v).as_integer_ratio())


def exact_quartic(m: Manipulator, R: flint.fmpq, Z: flint.fmpq, z: flint.fmpq | None = None) -> list:
    """The coefficients of the quartic (4) at ``R = |p|^2``, ``Z = z^2`` in rational
    arithmetic, highest power first (``L = d3^2 + d4^2 + r2^2 + r3^2``).

    For a general 3R (:func:`cuspidal.model.dh.general_terms`) the signed ``z``
    is needed; the cosines and sines of its twists are taken as the exact
    rationals of their floats (exact at multiples of ``pi/2``).
    """
    if m.is_general:
        twists = tuple(to_fmpq(v) for v in (*cos_sin(m.alpha2), *cos_sin(m.alpha3)))
        lengths = tuple(to_fmpq(v) for v in (m.d3, m.d4, m.r2)) + (to_fmpq(m.r3) + to_fmpq(m.r4),)
        return list(quartic_from_terms(*general_terms(m, R, z, twists, lengths)))
    d3, d4, r2, r3 = (to_fmpq(v) for v in m.params4)
    L = d3 * d3 + d4 * d4 + r2 * r2 + r3 * r3
    return list(quartic_from_terms(*quartic_terms(d3, d4, r2, L, R, Z)))


def _real_roots(co: list) -> list:
    """The distinct real roots (``arb`` balls) of the exact quartic ``co``."""
    poly = flint.fmpq_poly(co[::-1]).numer()
    if poly.degree() <= 0:
        return []
    return [r.real for r, _ in poly.complex_roots() if r.imag == 0]


def exact_count(m: Manipulator, rq: flint.fmpq, zq: flint.fmpq) -> int:
    """The number of distinct real roots of the quartic at the rational section
    point ``(rq, zq)``, ``t = inf`` included (a zero leading coefficient)."""
    co = exact_quartic(m, rq * rq + zq * zq, zq * zq, zq)
    return (1 if co[0] == 0 else 0) + len(_real_roots(co))


def exact_real_roots(m: Manipulator, p: np.ndarray) -> tuple[list[float], bool]:
    """The distinct real roots ``t`` of the quartic at the point ``p = (x, y, z)``
    taken exactly, as floats (sorted), and whether ``t = inf`` is one."""
    x, y, z = (to_fmpq(v) for v in p)
    co = exact_quartic(m, x * x + y * y + z * z, z * z, z)
    return sorted(float(r.mid()) for r in _real_roots(co)), co[0] == 0


def beyond_reach(R: np.ndarray, reach2: float) -> np.ndarray:
    """Whether ``|p|^2 = R`` exceeds the bound ``reach2`` of ``|fk|^2`` (:data:`REACH_MARGIN`)."""
    return np.asarray(R) > (1.0 + REACH_MARGIN) * reach2


def count_section(m: Manipulator, rho: np.ndarray, z: np.ndarray, reach2: float) -> np.ndarray:
    """Number of real roots of the quartic at section points (arrays of one shape).

    The rule of :func:`root_table`, a near double root counted exactly
    (:func:`exact_count`); 0 beyond ``reach2`` (no quartic formed).
    """
    with np.errstate(over="ignore"):  # huge points: R = inf, outside the workspace
        R = rho * rho + z * z
    inside = ~beyond_reach(R, reach2)
    out = np.zeros(rho.shape, dtype=int)
    if np.any(inside):
        co = section_quartic(m, R[inside], z[inside] ** 2, z[inside]).reshape(-1, 5)
        counts, _, _, ambiguous = root_table(co)
        for j in np.flatnonzero(ambiguous):  # a near double root: counted exactly
            counts[j] = exact_count(m, to_fmpq(rho[inside].ravel()[j]), to_fmpq(z[inside].ravel()[j]))
        out[inside] = counts
    return out


def theta3_candidates(m: Manipulator, co: np.ndarray, p: np.ndarray) -> tuple[list[float], bool]:
    """``theta3`` of the real roots of one quartic, by the rule of :func:`root_table`.

    Returns ``(theta3 values, exact)``.  With a near double root the roots
    are isolated exactly at the point ``p = (x, y, z)`` (``exact`` True: no
    polishing, which could jump between the two close roots); otherwise the
    real eigenvalues, polished.  ``co``: the quartic at ``p``.
    """
    _, roots, lead0, ambiguous = root_table(co)
    if ambiguous[0]:
        ts, at_inf = exact_real_roots(m, p)
        return [np.pi] * at_inf + [2.0 * np.arctan(t) for t in ts], True
    cands = [np.pi] if lead0[0] else []
    for root in roots[0]:
        if np.isfinite(root) and abs(root.imag) <= REAL_ROOT_TOL * (1.0 + abs(root)):
            t = polish_root(co, root.real, ROOT_POLISH_ITERATIONS, ROOT_POLISH_MAX_STEP)
            cands.append(2.0 * np.arctan(t))
    return cands, False


def solve_point(m: Manipulator, p: np.ndarray, reach2: float, lift: Lift) -> np.ndarray:
    """Every real IK solution of the point ``p = (x, y, z)`` (validated).

    The roots of :func:`theta3_candidates`, lifted by ``lift``, ``theta1 =
    atan2(y, x) - atan2(B, u)`` (0 on the ``z`` axis), polished by
    :func:`newton` (unless isolated exactly) and kept when ``|fk(theta) - p|
    <= IK_RESIDUAL_TOL (1 + |p|)``; sorted by ``theta3``.  None beyond
    ``reach2``.
    """
    x, y, z = p
    with np.errstate(over="ignore"):
        R, Z = float(p @ p), z * z
    if beyond_reach(R, reach2):
        return np.empty((0, 3))
    sols = []
    cands, exact = theta3_candidates(m, section_quartic(m, R, Z, z), p)
    for th3 in cands:
        th2, u, B = lift(th3, R, z)
        th1 = np.arctan2(y, x) - np.arctan2(B, u) if (x or y) else 0.0
        th = np.array([th1, th2, th3])
        if not exact:  # near a double root Newton could merge the two solutions
            th = newton(m, th, p)
        if np.linalg.norm(fk(m, th) - p) <= IK_RESIDUAL_TOL * (1.0 + np.linalg.norm(p)):
            sols.append(wrap(th))
    if not sols:
        return np.empty((0, 3))
    sols = np.array(sols)
    return sols[np.argsort(sols[:, 2], kind="stable")]


def _theta3_table(m: Manipulator, co: np.ndarray, rho: np.ndarray, z: np.ndarray) -> tuple:
    """``theta3`` of the real roots of quartics (rows) by the rule of :func:`root_table`:
    ``(theta3, real, exact)`` of shapes (k, 4), (k, 4), (k,); rows with a near
    double root (``exact``) take the roots isolated exactly at ``(rho, 0, z)``."""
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


def solve_section(m: Manipulator, rho: np.ndarray, z: np.ndarray, reach2: float, lift: Lift,
                  tol: float = IK_RESIDUAL_TOL) -> np.ndarray:
    """Every real IK solution of many section points ``(rho, 0, z)`` (1-D arrays, validated).

    The batched form of :func:`solve_point`, by the same rule: the real
    roots of :func:`root_table` (a quartic with a near double root takes the
    roots isolated exactly, neither polished nor merged), lifted by ``lift``,
    polished by :func:`newton_batch` and kept when ``|fk(theta) - p| <= tol
    (1 + |p|)``; none beyond ``reach2``.  So the number of solutions of a row
    is :func:`count_section`'s.

    Returns
    -------
    ndarray, shape (k, 4, 3)
        Joint angles wrapped to ``[-pi, pi)``, sorted by ``theta3``, NaN rows
        (missing solutions) last.
    """
    k = len(rho)
    out = np.full((k, 4, 3), np.nan)
    with np.errstate(over="ignore"):
        R = rho * rho + z * z
    inside = ~beyond_reach(R, reach2)
    if not np.any(inside):
        return out
    R, rr, zz = R[inside], rho[inside], z[inside]
    th3, real, exact = _theta3_table(m, section_quartic(m, R, zz * zz, zz), rr, zz)
    th2, u, B = lift(th3, R[:, None], zz[:, None])
    th = np.stack([-np.arctan2(B, u), th2, th3], axis=-1)
    p = np.broadcast_to(np.stack([rr, np.zeros_like(rr), zz], axis=-1)[:, None, :], th.shape)
    real &= np.all(np.isfinite(th), axis=-1)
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


def newton(m: Manipulator, th: np.ndarray, p: np.ndarray, iters: int = 3) -> np.ndarray:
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


def newton_batch(m: Manipulator, th: np.ndarray, p: np.ndarray, iters: int = 3) -> np.ndarray:
    """Newton steps on ``fk(theta) = p`` for many configurations at once.

    Unlike :func:`newton` (least squares, a step kept only if it lowers the
    residual), every row takes the full step unless ``|det J|`` is below
    :data:`~cuspidal.base.tolerances.NEWTON_DET_TOL` or the step is longer than
    :data:`~cuspidal.base.tolerances.BATCH_NEWTON_MAX_STEP`.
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


def section_quartic(m: Manipulator, R, Z, z) -> np.ndarray:
    """Coefficients ``(a, b, c, d, e)`` of the IK quartic of any manipulator at ``(R, z)``.

    For the paper's twist angles :func:`quartic_coefficients` at ``(R, Z)``
    (``Z = z^2``, passed as the caller computed it, so the values are
    unchanged); for a general 3R the quartic of
    :func:`cuspidal.model.dh.general_terms` at the signed ``z``.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, alpha3=1.2)
    >>> p = m.fk([0.3, 0.4, 0.5])
    >>> co = section_quartic(m, p @ p, p[2] ** 2, p[2])
    >>> bool(abs(np.polyval(co, np.tan(0.25))) < 1e-12 * np.abs(co).max())
    True
    """
    if not m.is_general:
        return quartic_coefficients(m, R, Z)
    R = np.asarray(R, dtype=float)
    z = np.asarray(z, dtype=float)
    terms = general_terms(m, R, z)
    return np.stack(np.broadcast_arrays(*quartic_from_terms(*terms)), axis=-1)
