"""Forward kinematics, Jacobian and the inverse-kinematics quartic (any 3R: :mod:`~cuspidal.model.dh`).

The family studied by Baili, Wenger and Chablat (2003) is the orthogonal 3R
positioning manipulator written in modified Denavit--Hartenberg parameters
(Khalil--Kleinfinger convention, ``T_i = Rx(alpha_i) Tx(d_i) Rz(theta_i)
Tz(r_i)``) with

``alpha1 = d1 = r1 = 0``; ``alpha2 = -90 deg, d2 = 1, r2``; ``alpha3 = +90 deg,
d3, r3`` (the paper: ``r3 = 0``); the end point at ``d4`` along ``x3``.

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
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.validation import (
    check_instance,
    check_shape,
    real_array,
    validate_angle,
    validate_length,
    validate_offset,
    validate_signed,
)
from cuspidal.model.dh import (
    general_fk,
    general_jacobian,
    robot_parameters,
    standard_to_modified,
)

__all__ = [
    "Manipulator",
    "check_manipulator",
    "fk",
    "jacobian",
    "det_jacobian",
    "quartic_m",
    "quartic_terms",
    "quartic_from_terms",
    "quartic_coefficients",
]

#: The paper's twist angles (radians), the defaults of :class:`Manipulator`.
PAPER_ALPHA2, PAPER_ALPHA3 = -math.pi / 2, math.pi / 2


@dataclass(frozen=True)
class Manipulator:
    """A 3R positioning manipulator: the paper's family, its offset ``r3``, or any 3R.

    Parameters
    ----------
    d3, d4, r2 : float
        Modified-DH lengths over ``d2``: each > 0 at the paper's twists; for a
        general 3R ``d3 >= 0`` and ``r2`` any real.
    r3 : float, optional
        The offset along the third joint axis over ``d2`` (any finite real).
    alpha2, alpha3, r4 : float, keyword-only
        Twists (radians) and the end point's offset along ``z3``
        (:mod:`cuspidal.model.dh`); the defaults ``-pi/2, pi/2, 0`` are the paper's.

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
    alpha2: float = field(default=PAPER_ALPHA2, kw_only=True)
    alpha3: float = field(default=PAPER_ALPHA3, kw_only=True)
    r4: float = field(default=0.0, kw_only=True)

    def __post_init__(self) -> None:
        object.__setattr__(self, "alpha2", validate_angle("alpha2", self.alpha2))
        object.__setattr__(self, "alpha3", validate_angle("alpha3", self.alpha3))
        object.__setattr__(self, "r4", validate_signed("r4", self.r4))
        object.__setattr__(self, "r3", validate_offset("r3", self.r3))
        if self.is_general:
            # d3 = 0 (axes 2, 3 meet) is a degenerate design; d4 = 0 would not move the end
            object.__setattr__(self, "d4", validate_length("d4", self.d4))
            object.__setattr__(self, "d3", validate_signed("d3", self.d3, minimum=0.0))
            object.__setattr__(self, "r2", validate_signed("r2", self.r2))
            return
        for name in ("d3", "d4", "r2"):
            object.__setattr__(self, name, validate_length(name, getattr(self, name)))

    def __repr__(self) -> str:
        # the paper's family keeps the three-parameter form of every message and
        # data file; r3, the twists and r4 are shown when not the paper's
        shown = [(k, getattr(self, k)) for k, v in (("r3", 0.0), ("alpha2", PAPER_ALPHA2),
                                                     ("alpha3", PAPER_ALPHA3), ("r4", 0.0))
                 if getattr(self, k) != v]
        tail = "".join(f", {k}={v!r}" for k, v in shown)
        return f"Manipulator(d3={self.d3!r}, d4={self.d4!r}, r2={self.r2!r}{tail})"

    @property
    def is_general(self) -> bool:
        """Whether the twists or ``r4`` differ from the paper's (a general 3R)."""
        return self.alpha2 != PAPER_ALPHA2 or self.alpha3 != PAPER_ALPHA3 or self.r4 != 0.0

    @classmethod
    def from_dh(cls, *, alpha2: float = PAPER_ALPHA2, alpha3: float = PAPER_ALPHA3, d3: float,
                d4: float, r2: float = 0.0, r3: float = 0.0, r4: float = 0.0,
                d2: float = 1.0) -> Manipulator:
        """A manipulator from its modified DH parameters (:mod:`cuspidal.model.dh`).

        Lengths are divided by ``d2`` (> 0); angles in radians.

        Examples
        --------
        >>> Manipulator.from_dh(d3=2, d4=1.5, r2=1)
        Manipulator(d3=2.0, d4=1.5, r2=1.0)
        >>> Manipulator.from_dh(alpha2=-math.pi / 2, alpha3=0.0, d3=4, d4=2, r2=0, d2=2)
        Manipulator(d3=2.0, d4=1.0, r2=0.0, alpha3=0.0)
        """
        d2 = validate_length("d2", d2)
        return cls(d3 / d2, d4 / d2, r2 / d2, r3 / d2, alpha2=alpha2, alpha3=alpha3,
                   r4=r4 / d2)

    @classmethod
    def from_standard_dh(cls, *, alpha1: float, a1: float, d2: float, alpha2: float,
                         a2: float, d3: float, a3: float) -> Manipulator:
        """From standard (distal, Spong) DH: :func:`cuspidal.model.dh.standard_to_modified`.

        Examples
        --------
        >>> Manipulator.from_standard_dh(alpha1=-math.pi / 2, a1=1, d2=1, alpha2=math.pi / 2,
        ...                              a2=2, d3=0, a3=1.5)
        Manipulator(d3=2.0, d4=1.5, r2=1.0)
        """
        return cls.from_dh(**standard_to_modified(alpha1, a1, d2, alpha2, a2, d3, a3))

    @classmethod
    def from_robot(cls, robot: object) -> Manipulator:
        """From a 3-joint revolute ``DHRobot`` (:func:`cuspidal.model.dh.robot_parameters`)."""
        return cls.from_dh(**robot_parameters(robot))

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
    if m.is_general:  # the DH product (the orthogonal models keep their formulas)
        return general_fk(m, t1, t2, t3)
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
    if m.is_general:
        return general_jacobian(m, t1, t2, t3)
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
    if m.is_general:  # det J does not depend on theta1: taken at theta1 = 0
        return np.linalg.det(general_jacobian(m, 0.0 * theta2, theta2, theta3))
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
    if m.is_general:
        raise ValueError("quartic_m(m, R, Z) is the quartic of the paper's twist angles; the "
                         "quartic of a general 3R depends on the sign of z: use "
                         "section_quartic(m, R, Z, z)")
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

