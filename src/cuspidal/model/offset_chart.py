"""The chart of the reduced model with an offset ``r3 != 0`` (see :mod:`cuspidal.singular.offset`).

The checks of an offset manipulator (:func:`check_offset`,
:func:`check_resolvable`), the arm ``W`` (:func:`arm_length`) and its angle
``phi`` (:func:`arm_angle`), the chart change ``psi <-> theta2`` and the
singular set ``cos psi = g(theta3)`` (:func:`singular_cos_psi`).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import wrap
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN, real_array
from cuspidal.model.choice import Model, model_of
from cuspidal.model.kinematics import Manipulator, check_manipulator

__all__ = [
    "check_offset",
    "check_resolvable",
    "arm_length",
    "arm_angle",
    "psi_from_theta2",
    "theta2_from_psi",
    "singular_cos_psi",
]


def check_offset(m: object, name: str = "m") -> None:
    """Raise unless ``m`` is a :class:`Manipulator` with ``r3 != 0``.

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator.
    ValueError
        If ``m.r3 == 0`` (the reduced model needs ``W > 0``; the paper's
        family is handled by :mod:`cuspidal.singular.singularities`), or ``|r3| >
        SUPPORTED_MAX`` (``1e5``, the supported range of the lengths: beyond
        it ``r3^2`` and the coefficients of the quartic overflow or swamp
        the other lengths).
    """
    check_manipulator(m, name)
    if model_of(m) is not Model.OFFSET:
        raise ValueError(f"{name} must have an offset r3 != 0 for cuspidal.singular.offset (the reduced "
                         f"model needs W = sqrt(A^2 + r3^2) > 0); got {m!r}")
    if abs(m.r3) > SUPPORTED_MAX:
        raise ValueError(f"r3 must satisfy |r3| <= {SUPPORTED_MAX:g} (the supported range of the "
                         f"lengths over d2; beyond it the floating-point computations overflow); "
                         f"got {m.r3!r}")


def check_resolvable(m: object, name: str = "m") -> None:
    """:func:`check_offset`, and ``|r3| >= SUPPORTED_MIN`` for the singular set.

    For ``0 < |r3| < 1e-5`` (the smallest supported length over ``d2``) the
    folds near ``A = 0`` come in pairs about ``|r3|`` apart: their exact
    isolation needs a precision that grows without bound (seconds at
    ``1e-300``) and the floating-point arcs between them are not resolved.

    Raises
    ------
    TypeError, ValueError
        As :func:`check_offset`; ValueError also for ``|r3| < SUPPORTED_MIN``.
    """
    check_offset(m, name)
    if abs(m.r3) < SUPPORTED_MIN:
        raise ValueError(f"r3 must be 0 or satisfy {SUPPORTED_MIN:g} <= |r3| <= {SUPPORTED_MAX:g} for "
                         f"the singular set (smaller offsets split the folds near A = 0 by less "
                         f"than the supported lengths resolve); got {m.r3!r}")


def _theta(name: str, value: object) -> np.ndarray:
    return real_array(name, value, "finite real angles (radians)")


def _terms(m: Manipulator, theta3: np.ndarray):
    """``A, B, D, s3`` at ``theta3``."""
    c3, s3 = np.cos(theta3), np.sin(theta3)
    A = m.d3 + m.d4 * c3
    B = m.r2 + m.d4 * s3
    D = m.d3 * s3 - m.r2 * c3
    return A, B, D, s3


def arm_length(m: Manipulator, theta3: ArrayLike) -> np.ndarray:
    """``W = sqrt(A^2 + r3^2)``, the length of the arm turned by joint 2.

    Parameters
    ----------
    m : Manipulator
        With any ``r3`` (at ``r3 = 0``, ``W = |A|``).
    theta3 : array_like
        Joint angles (radians).

    Returns
    -------
    ndarray
        Same shape as ``theta3``.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, r3=2.0)
    >>> float(arm_length(m, np.pi))   # A = 0.5, r3 = 2
    2.0615528128088303
    """
    check_manipulator(m)
    th3 = _theta("theta3", theta3)
    return np.hypot(m.d3 + m.d4 * np.cos(th3), m.r3)


def arm_angle(m: Manipulator, theta3: ArrayLike) -> np.ndarray:
    """``phi = atan2(r3, A)``: ``theta2 = psi + phi``.

    In ``(0, pi)`` for ``r3 > 0`` and in ``(-pi, 0)`` for ``r3 < 0``, so it
    does not wind as ``theta3`` goes round.

    Parameters
    ----------
    m : Manipulator
    theta3 : array_like
        Joint angles (radians).
    """
    check_manipulator(m)
    th3 = _theta("theta3", theta3)
    return np.arctan2(m.r3, m.d3 + m.d4 * np.cos(th3))


def psi_from_theta2(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """``psi = theta2 - phi(theta3)``, wrapped to ``[-pi, pi)``.

    Parameters
    ----------
    m : Manipulator
    theta2, theta3 : array_like
        Broadcastable joint angles (radians).
    """
    t2 = _theta("theta2", theta2)
    return wrap(t2 - arm_angle(m, theta3))


def theta2_from_psi(m: Manipulator, psi: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """``theta2 = psi + phi(theta3)``, wrapped to ``[-pi, pi)``.

    Parameters
    ----------
    m : Manipulator
    psi, theta3 : array_like
        Broadcastable angles (radians).
    """
    p = _theta("psi", psi)
    return wrap(p + arm_angle(m, theta3))


def singular_cos_psi(m: Manipulator, theta3: ArrayLike) -> np.ndarray:
    """``g(theta3) = -A s3 / (W D)``: ``det J = 0`` is ``cos psi = g``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    theta3 : array_like
        Joint angles (radians).

    Returns
    -------
    ndarray
        ``+-inf`` where ``D = d3 sin theta3 - r2 cos theta3 = 0`` (no singular
        point at that ``theta3``), NaN where ``A s3`` vanishes there too.

    Raises
    ------
    ValueError
        If ``m.r3 == 0``.
    """
    check_offset(m)
    th3 = _theta("theta3", theta3)
    A, _, D, s3 = _terms(m, th3)
    with np.errstate(divide="ignore", invalid="ignore"):
        return -A * s3 / (np.hypot(A, m.r3) * D)
