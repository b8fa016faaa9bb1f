"""Forward kinematics, Jacobian and the inverse-kinematics quartic.

The family studied by Baili, Wenger and Chablat (2003) is the orthogonal 3R
positioning manipulator written in modified Denavit--Hartenberg parameters
(Khalil--Kleinfinger convention, ``T_i = Rx(alpha_i) Tx(d_i) Rz(theta_i)
Tz(r_i)``) with

* ``alpha1 = 0, d1 = 0, r1 = 0``,
* ``alpha2 = -90 deg, d2 = 1, r2``,
* ``alpha3 = +90 deg, d3, r3`` (the paper: ``r3 = 0``),
* the end point at distance ``d4`` along ``x3``.

All lengths are divided by ``d2``, so a manipulator of the paper is the
triple ``(d3, d4, r2)`` of positive reals; its future work, ``r3 != 0``, adds a
signed offset ``r3`` (any finite real).  With ``A = d3 + d4 cos(theta3)`` and
``B = r2 + d4 sin(theta3)`` the forward kinematics (paper, equation 2, and its
extension to ``r3``) read::

    x = cos(theta1) (1 + A cos(theta2) + r3 sin(theta2)) - sin(theta1) B
    y = sin(theta1) (1 + A cos(theta2) + r3 sin(theta2)) + cos(theta1) B
    z = -A sin(theta2) + r3 cos(theta2)

In frame 2 the end point is ``(A, -r3, d4 sin theta3)``: joint 2 turns the
vector ``(A, -r3)``, of length ``W = sqrt(A**2 + r3**2)``, which never vanishes
when ``r3 != 0``.  The quartic (4) keeps its form with ``L = d3**2 + d4**2 +
r2**2`` replaced by ``L + r3**2``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.validation import (
    check_instance,
    check_shape,
    real_array,
    validate_length,
    validate_offset,
)

__all__ = [
    "Manipulator",
    "check_manipulator",
    "mdh_transform",
    "fk",
    "jacobian",
    "det_jacobian",
    "quartic_m",
    "quartic_terms",
    "quartic_from_terms",
    "quartic_coefficients",
]


@dataclass(frozen=True)
class Manipulator:
    """An orthogonal 3R manipulator of the paper's family.

    Parameters
    ----------
    d3, d4, r2 : float
        Modified-DH lengths divided by ``d2`` (each a finite real > 0).
    r3 : float, optional
        The offset along the third joint axis divided by ``d2``: any finite
        real; ``0`` (the default) is the paper's family.

    Examples
    --------
    The manipulator of the paper's Figure 1 (``d2 = 1, d3 = 2, d4 = 1.5,
    r2 = 1``):

    >>> m = Manipulator(d3=2, d4=1.5, r2=1)
    >>> m.fk([0.0, 0.0, 0.0]).round(6).tolist()
    [4.5, 1.0, -0.0]
    """

    d3: float
    d4: float
    r2: float
    r3: float = 0.0

    def __post_init__(self) -> None:
        for name in ("d3", "d4", "r2"):
            object.__setattr__(self, name, validate_length(name, getattr(self, name)))
        object.__setattr__(self, "r3", validate_offset("r3", self.r3))

    def __repr__(self) -> str:
        # r3 = 0 (the paper's family) keeps the three-parameter form used in
        # every message and data file of the reproduction
        tail = "" if self.r3 == 0.0 else f", r3={self.r3!r}"
        return f"Manipulator(d3={self.d3!r}, d4={self.d4!r}, r2={self.r2!r}{tail})"

    # -- kinematics -------------------------------------------------------
    def fk(self, theta: ArrayLike) -> np.ndarray:
        """Forward kinematics, joint angles (..., 3) -> points (..., 3)."""
        return fk(self, theta)

    def jacobian(self, theta: ArrayLike) -> np.ndarray:
        """Jacobian ``d(x, y, z)/d(theta1, theta2, theta3)``, shape (..., 3, 3)."""
        return jacobian(self, theta)

    def det_jacobian(self, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
        """Determinant of the Jacobian (independent of theta1), vectorized."""
        return det_jacobian(self, theta2, theta3)

    def quartic_coefficients(self, R: ArrayLike, Z: ArrayLike) -> np.ndarray:
        """Coefficients ``(a, b, c, d, e)`` of the quartic (4), shape (..., 5)."""
        return quartic_coefficients(self, R, Z)

    @property
    def params(self) -> tuple[float, float, float]:
        """The triple ``(d3, d4, r2)``."""
        return (self.d3, self.d4, self.r2)

    @property
    def params4(self) -> tuple[float, float, float, float]:
        """The quadruple ``(d3, d4, r2, r3)``."""
        return (self.d3, self.d4, self.r2, self.r3)


def check_manipulator(m: object, name: str = "m") -> None:
    """Raise :class:`TypeError` unless ``m`` is a :class:`Manipulator`.

    Parameters
    ----------
    m : object
        The argument to check.
    name : str
        Its name in the message.
    """
    check_instance(name, m, Manipulator, "a cuspidal.Manipulator (e.g. Manipulator(d3=2, "
                   "d4=1.5, r2=1))")


def mdh_transform(alpha: float, d: float, theta: float, r: float) -> np.ndarray:
    """Modified-DH (Khalil--Kleinfinger) homogeneous transform.

    ``T = Rx(alpha) Tx(d) Rz(theta) Tz(r)``.  Used to check the closed-form
    forward kinematics against the product of the link transforms.

    Parameters
    ----------
    alpha, d, theta, r : float
        Twist, common-normal length, joint angle and offset of the link.
    """
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return np.array(
        [
            [ct, -st, 0.0, d],
            [ca * st, ca * ct, -sa, -r * sa],
            [sa * st, sa * ct, ca, r * ca],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def _angles(theta: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    th = real_array("theta", theta, "finite real joint angles (radians) of shape (..., 3)")
    check_shape("theta", th, last=3, what="joint angles of shape (..., 3)")
    return th[..., 0], th[..., 1], th[..., 2]


def fk(m: Manipulator, theta: ArrayLike) -> np.ndarray:
    """Forward kinematics (paper, equation 2), vectorized over ``theta[..., 3]``.

    Parameters
    ----------
    m : Manipulator
    theta : array_like, shape (..., 3)
        Joint angles ``(theta1, theta2, theta3)`` in radians (finite reals).

    Returns
    -------
    ndarray, shape (..., 3)
        End points ``(x, y, z)``.

    Raises
    ------
    TypeError
        If ``m`` is not a :class:`Manipulator` or ``theta`` holds non-reals.
    ValueError
        If ``theta`` is not finite or its last axis is not of length 3.
    """
    check_manipulator(m)
    t1, t2, t3 = _angles(theta)
    A = m.d3 + m.d4 * np.cos(t3)
    B = m.r2 + m.d4 * np.sin(t3)
    c1, s1 = np.cos(t1), np.sin(t1)
    c2, s2 = np.cos(t2), np.sin(t2)
    # one formula for every r3: at r3 = 0 the terms r3 s2, r3 c2 are zeros,
    # and the grouping keeps the r3 = 0 values bit for bit (signed zeros too)
    u = 1.0 + A * c2 + m.r3 * s2
    z = -(A * s2 - m.r3 * c2)
    return np.stack([c1 * u - s1 * B, s1 * u + c1 * B, z], axis=-1)


def jacobian(m: Manipulator, theta: ArrayLike) -> np.ndarray:
    """Jacobian matrix of :func:`fk`, shape (..., 3, 3), columns per joint.

    Parameters and errors as for :func:`fk`.
    """
    check_manipulator(m)
    t1, t2, t3 = _angles(theta)
    c1, s1 = np.cos(t1), np.sin(t1)
    c2, s2 = np.cos(t2), np.sin(t2)
    c3, s3 = np.cos(t3), np.sin(t3)
    A = m.d3 + m.d4 * c3
    B = m.r2 + m.d4 * s3
    u = 1.0 + A * c2 + m.r3 * s2  # one formula for every r3, as in fk
    du2, dz2 = -(A * s2 - m.r3 * c2), -(A * c2 + m.r3 * s2)
    dA3, dB3 = -m.d4 * s3, m.d4 * c3
    J = np.empty(np.shape(t1) + (3, 3))
    J[..., 0, 0] = -s1 * u - c1 * B
    J[..., 1, 0] = c1 * u - s1 * B
    J[..., 2, 0] = 0.0
    J[..., 0, 1] = c1 * du2
    J[..., 1, 1] = s1 * du2
    J[..., 2, 1] = dz2
    J[..., 0, 2] = c1 * dA3 * c2 - s1 * dB3
    J[..., 1, 2] = s1 * dA3 * c2 + c1 * dB3
    J[..., 2, 2] = -dA3 * s2
    return J


def det_jacobian(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """Determinant of the Jacobian, in factorised form.

    ``det J = d4 (d3 + d4 cos theta3) (sin theta3 + cos theta2 (d3 sin theta3
    - r2 cos theta3))``.  It does not depend on ``theta1``.  With an offset
    ``r3 != 0`` it is ``d4 (A sin theta3 + (A cos theta2 + r3 sin theta2)
    (d3 sin theta3 - r2 cos theta3))``, ``A = d3 + d4 cos theta3``: the factor
    ``A`` is gone.  The first factor
    ``d3 + d4 cos theta3`` (the end point on the axis of joint 2) vanishes on
    two lines ``theta3 = +-arccos(-d3/d4)`` when ``d4 > d3``; the second one
    vanishes on two closed curves ``tan theta3 = r2 cos theta2 / (1 + d3 cos
    theta2)``.

    Parameters
    ----------
    m : Manipulator
    theta2, theta3 : array_like
        Broadcastable joint angles (finite reals, radians).

    Raises
    ------
    TypeError, ValueError
        As for :func:`fk`.
    """
    check_manipulator(m)
    theta2 = real_array("theta2", theta2, "finite real angles (radians)")
    theta3 = real_array("theta3", theta3, "finite real angles (radians)")
    c2 = np.cos(theta2)
    c3, s3 = np.cos(theta3), np.sin(theta3)
    if m.r3 != 0.0:
        A = m.d3 + m.d4 * c3
        return m.d4 * (A * s3 + (A * c2 + m.r3 * np.sin(theta2)) * (m.d3 * s3 - m.r2 * c3))
    return m.d4 * (m.d3 + m.d4 * c3) * (s3 + c2 * (m.d3 * s3 - m.r2 * c3))


def quartic_terms(d3, d4, r2, L, R, Z) -> tuple:
    """The coefficients ``m0 .. m5`` of the IK equation (3), in any arithmetic.

    Written once for every number type that has ``+``, ``-``, ``*`` and
    division by 4: floats and numpy arrays, ``flint.fmpq`` (exact), ``flint.arb``
    (balls), ``mpmath.mpf``, sympy expressions -- in the manner of sympy's
    domains, the arithmetic is the arguments' own.  ``L = d3^2 + d4^2 + r2^2
    (+ r3^2)`` is passed in: it is the only place where an offset ``r3``
    enters (:func:`quartic_m`).  ``m3 .. m5`` do not depend on ``(R, Z)``.

    Examples
    --------
    Exactly, at the point ``fk(0, 0, 0) = (9/2, 1, 0)`` of the paper's Figure 1
    manipulator (``R = 85/4``, ``L = 29/4``), where ``t = 0`` must be a root:

    >>> from fractions import Fraction as F
    >>> terms = quartic_terms(F(2), F(3, 2), F(1), F(29, 4), F(85, 4), F(0))
    >>> [str(v) for v in quartic_from_terms(*terms)]
    ['90', '-57', '72', '-21', '0']
    """
    m0 = -(R - Z) + r2 * r2 + (R + 1 - L) ** 2 / 4
    m1 = (L - R + 1) * d4 * r2
    m2 = (L - R - 1) * d4 * d3
    m3 = 2 * r2 * d3 * d4 * d4
    m4 = d4 * d4 * (r2 * r2 + 1)
    m5 = d3 * d3 * d4 * d4
    return m0, m1, m2, m3, m4, m5


def quartic_from_terms(m0, m1, m2, m3, m4, m5) -> tuple:
    """The coefficients ``(a, b, c, d, e)`` of the quartic (4) from ``m0 .. m5``
    (the substitution ``t = tan(theta3/2)``), in any arithmetic."""
    return (m5 - m2 + m0, -2 * m3 + 2 * m1, -2 * m5 + 4 * m4 + 2 * m0, 2 * m3 + 2 * m1,
            m5 + m2 + m0)


def quartic_m(m: Manipulator, R: ArrayLike, Z: ArrayLike) -> tuple:
    """The coefficients ``m0 .. m5`` of the IK equation (3), as derived.

    ``m5 cos^2 + m4 sin^2 + m3 cos sin + m2 cos + m1 sin + m0 = 0`` in
    ``theta3``, with ``R = x^2 + y^2 + z^2``, ``Z = z^2`` and
    ``L = d3^2 + d4^2 + r2^2`` (``+ r3^2`` with an offset ``r3``: it is the
    only place where ``r3`` enters).  The paper prints ``m2`` twice in (3) (the
    ``sin theta3`` term is ``m1``) and ``m3 = 2 r2 d3 d4``; the derivation
    gives ``m3 = 2 r2 d3 d4^2`` (see the Problem-formulation chapter).  The
    formulas are :func:`quartic_terms`, here in floats, broadcast over
    ``(R, Z)``.

    Parameters
    ----------
    m : Manipulator
    R, Z : array_like
        ``R = x^2 + y^2 + z^2`` and ``Z = z^2``, broadcastable.
    """
    R = np.asarray(R, dtype=float)
    Z = np.asarray(Z, dtype=float)
    d3, d4, r2 = m.d3, m.d4, m.r2
    L = d3 * d3 + d4 * d4 + r2 * r2 + m.r3 * m.r3
    m0, m1, m2, m3, m4, m5 = quartic_terms(d3, d4, r2, L, R, Z)
    return m0, m1, m2, m3 + 0.0 * R, m4 + 0.0 * R, m5 + 0.0 * R


def quartic_coefficients(m: Manipulator, R: ArrayLike, Z: ArrayLike) -> np.ndarray:
    """Coefficients ``(a, b, c, d, e)`` of ``P(t)`` (paper, equation 4).

    ``P(t) = a t^4 + b t^3 + c t^2 + d t + e`` with ``t = tan(theta3/2)``;
    returned with shape ``np.broadcast(R, Z).shape + (5,)``.

    Parameters
    ----------
    m : Manipulator
    R, Z : array_like
        ``R = x^2 + y^2 + z^2`` and ``Z = z^2``, broadcastable.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1)
    >>> m.quartic_coefficients(21.25, 0.0).round(6).tolist()  # theta = 0
    [90.0, -57.0, 72.0, -21.0, 0.0]
    """
    return np.stack(quartic_from_terms(*quartic_m(m, R, Z)), axis=-1)
