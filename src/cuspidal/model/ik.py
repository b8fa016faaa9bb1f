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
:data:`~cuspidal.base.tolerances.AMBIGUOUS_ROOT_TOL` ``(1 + |r|)^2``: two
solutions within about ``2e-5`` in ``theta3``) and eigenvalues cannot tell
which: there the real roots are isolated exactly (:func:`exact_n_ik`).  The
rule is shared with the offset ``r3 != 0`` (:mod:`cuspidal.model.quartic_roots`,
whose quartic has ``L + r3^2``; only the lift of ``theta2``,
:func:`cuspidal.model.offset_ik.lift_root`, and the reach bound differ).  So
``len(ik(m, (rho, 0, z))) == n_ik(m, rho, z)`` at every section point, and
both are the exact count of the point as given; exactly on a critical curve
(a double root, in rational arithmetic) the double root is one solution.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.tolerances import IK_RESIDUAL_TOL, SINGULAR_LINE_TOL
from cuspidal.base.validation import check_shape, real_array
from cuspidal.model import offset_ik
from cuspidal.model.choice import Model, ModelNotAvailable, ModelTable, model_of
from cuspidal.model.dh import cos_sin, general_lift, general_reach_squared
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.model.quartic_roots import (
    count_section,
    exact_count,
    solve_point,
    solve_section,
    to_fmpq,
)

__all__ = [
    "ik",
    "n_ik",
    "exact_n_ik",
    "exact_n_ik_rational",
    "section_ik",
    "lift_theta2",
    "reach_squared",
]


def _validate_point(point: object) -> np.ndarray:
    p = real_array("point", point, "a point (x, y, z) of finite real numbers")
    check_shape("point", p, shape=(3,), what="a point (x, y, z), shape (3,)")
    return p


def n_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike) -> np.ndarray:
    """Number of real IK solutions at section points ``(rho, z)``, vectorized.

    Near a critical curve, where two solutions nearly coincide (within about
    ``2e-5`` in ``theta3``, :data:`~cuspidal.base.tolerances.AMBIGUOUS_ROOT_TOL`),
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
    rho, z = _section(rho, z)
    return count_section(m, rho, z, reach_squared(m))


def _section(rho: object, z: object) -> tuple[np.ndarray, np.ndarray]:
    """``rho, z`` validated and broadcast."""
    rho = real_array("rho", rho)
    z = real_array("z", z)
    try:
        return tuple(np.broadcast_arrays(rho, z))
    except ValueError as exc:
        raise ValueError(f"rho and z must broadcast; got shapes {rho.shape}, {z.shape}") from exc


def reach_squared(m: Manipulator) -> float:
    """The bound ``(1 + d3 + d4)^2 + (r2 + d4)^2`` of ``|fk|^2`` (``r3 = 0``; with an
    offset :func:`cuspidal.model.offset_ik.reach_squared`)."""
    return MODELS[model_of(m)].reach_squared(m)


def _family_reach_squared(m: Manipulator) -> float:
    """:func:`reach_squared` for the paper's family ``r3 = 0``."""
    return (1.0 + m.d3 + m.d4) ** 2 + (m.r2 + m.d4) ** 2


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
    rho, z = _section(rho, z)
    out = np.zeros(rho.shape, dtype=int)
    for idx in np.ndindex(rho.shape):
        out[idx] = exact_count(m, to_fmpq(rho[idx]), to_fmpq(z[idx]))
    return out


def exact_n_ik_rational(m: Manipulator, rho, z) -> np.ndarray:
    """:func:`exact_n_ik` at points given exactly: ``rho``, ``z`` are sequences of
    ``mpmath.mpf`` (binary floats of any precision), ``fractions.Fraction`` or
    floats, each taken as the exact rational it is.

    Used by the certified route of :func:`cuspidal.workspace_regions`, whose
    sample points are computed at raised precision.
    """
    check_manipulator(m)
    return np.array([exact_count(m, to_fmpq(r), to_fmpq(v)) for r, v in zip(rho, z)], dtype=int)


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
    return MODELS[model_of(m)].lift_theta2(m, theta3, R, z)


def _family_lift_theta2(m: Manipulator, theta3: ArrayLike, R: ArrayLike, z: ArrayLike) -> tuple:
    """:func:`lift_theta2` for the paper's family ``r3 = 0``."""
    A = m.d3 + m.d4 * np.cos(theta3)
    B = m.r2 + m.d4 * np.sin(theta3)
    with np.errstate(divide="ignore", invalid="ignore"):
        th2 = np.arctan2(-z / A, (R - 1.0 - A * A - B * B) / (2.0 * A))
    return th2, A, B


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
        a point onto which a whole singular line maps (``A = 0``, only when
        ``r3 = 0``) every ``theta2`` works and ``theta2 = 0`` is returned.  Near a singular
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
    return solve_point(m, _validate_point(point), reach_squared(m), _root_lift(m))


def _root_lift(m: Manipulator):
    """The lift ``(theta3, R, z) -> (theta2, u, B)`` of a root for the model of ``m``
    (vectorised): with an offset :func:`cuspidal.model.offset_ik.lift_root`; with
    ``r3 = 0`` :func:`lift_theta2`, ``theta2 = 0`` on an F1 line (every ``theta2``
    solves there)."""
    return MODELS[model_of(m)].root_lift(m)


def _offset_root_lift(m: Manipulator):
    """:func:`_root_lift` with an offset: :func:`cuspidal.model.offset_ik.lift_root`."""
    return lambda th3, R, z: offset_ik.lift_root(m, th3, R, z)


def _family_root_lift(m: Manipulator):
    """:func:`_root_lift` for the paper's family ``r3 = 0``."""

    def lift(th3, R, z):
        th2, A, B = lift_theta2(m, th3, R, z)
        th2 = np.where(np.abs(A) < SINGULAR_LINE_TOL, 0.0, th2)
        return th2, 1.0 + A * np.cos(th2), B
    return lift


def section_ik(m: Manipulator, rho: ArrayLike, z: ArrayLike, tol: float = IK_RESIDUAL_TOL) -> np.ndarray:
    """All IK solutions of many section points ``(rho, 0, z)`` at once, for every ``r3``.

    The batched form of :func:`ik`, by the same rule
    (:func:`cuspidal.model.quartic_roots.solve_section`): the real roots of the
    quartic (4) as :func:`n_ik` decides them (near a double root, isolated
    exactly and never merged), lifted (:func:`lift_theta2`, ``theta2 = 0`` on
    an F1 line), polished by Newton steps on the forward kinematics and kept
    when ``|fk(theta) - p| <= tol (1 + |p|)``.  So the number of solutions of
    a row is :func:`n_ik`'s.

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
        Joint angles wrapped to ``[-pi, pi)``, sorted by ``theta3``; missing
        solutions are NaN rows, last.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> m = Manipulator(2, 1.5, 1)
    >>> sols = section_ik(m, [1.0, 2.0], [0.0, 0.5])
    >>> np.isfinite(sols[:, :, 0]).sum(axis=1).tolist() == n_ik(m, [1.0, 2.0], [0.0, 0.5]).tolist()
    True
    """
    check_manipulator(m)
    rho, z = _section(rho, z)
    rho, z = np.atleast_1d(rho).ravel(), np.atleast_1d(z).ravel()
    return solve_section(m, rho, z, reach_squared(m), _root_lift(m), tol)


def _check_lift(m: Manipulator) -> None:
    """The lift of a general 3R needs ``sin alpha2 != 0``: with axes 1 and 2 parallel
    ``|p|^2`` and ``z`` do not fix ``theta2`` and the quartic is a square."""
    if cos_sin(m.alpha2)[1] == 0.0:
        raise ModelNotAvailable(
            f"the IK of a general 3R with sin(alpha2) = 0 (axes 1 and 2 parallel, alpha2 = "
            f"{m.alpha2!r}): not yet available")


def _general_lift_theta2(m: Manipulator, theta3: ArrayLike, R: ArrayLike, z: ArrayLike) -> tuple:
    """:func:`lift_theta2` of a general 3R: ``(theta2, u, B)`` (:func:`cuspidal.model.dh.general_lift`)."""
    _check_lift(m)
    return general_lift(m, theta3, R, z)


def _general_root_lift(m: Manipulator):
    """:func:`_root_lift` of a general 3R."""
    _check_lift(m)
    return lambda th3, R, z: general_lift(m, th3, R, z)


@dataclass(frozen=True)
class LiftModel:
    """What a model provides to solve the IK in the section: the bound of the squared
    reach, the lift of a root theta3 of the quartic to theta2, and the lift of a
    root to (theta2, u, B) used by the batched solvers."""

    reach_squared: Callable
    lift_theta2: Callable
    root_lift: Callable


#: The implementation of :class:`LiftModel` for each model of the library.
MODELS: dict[Model, LiftModel] = ModelTable("the lift of the IK roots", {
    Model.FAMILY: LiftModel(_family_reach_squared, _family_lift_theta2, _family_root_lift),
    Model.OFFSET: LiftModel(offset_ik.reach_squared, offset_ik.lift_theta2, _offset_root_lift),
    Model.GENERAL: LiftModel(general_reach_squared, _general_lift_theta2, _general_root_lift),
})
