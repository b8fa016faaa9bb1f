"""Bounds on ``det J`` and its derivatives for any 3R (for :mod:`cuspidal.motion.certify`).

The three columns of the Jacobian of a 3R positioning manipulator are
``z1 x p``, ``z2 x (p - o2)`` and ``z3 x (p - o3)``.  Joint 2 turns the
last two and ``p - o2`` rigidly, so their cross product ``w`` and ``p - o2``
are ``Rot(theta2)`` of vectors of ``theta3`` alone, and ``det J = (z1 x o2)
. Rot(theta2) w + z1 . Rot(theta2) ((p - o2) x w)``: of degree 1 in
``(c2, s2)``.  In ``theta3`` the columns are of degree 1, ``w`` of degree 2,
and ``(p - o2) x w = a ((p - o2) . b)`` (``a, b`` the frame-2 columns; ``(p -
o2) . a = 0``) of degree 2 again.  So ``det J`` is, for every 3R, the
trigonometric polynomial

    det J = sum_{j, k} C[j, k] phi_j(theta2) psi_k(theta3),
    phi = (1, c2, s2),  psi = (1, c3, s3, cos 2 theta3, sin 2 theta3),

with 15 real coefficients.  :func:`det_coefficients` reads them off ``det J``
(:func:`cuspidal.model.kinematics.det_jacobian`) on the ``3 x 5`` grid of the
discrete Fourier transform, which is exact for these degrees (no aliasing):
one formula for every model (the paper's family ``det J = d4 F1 F2`` and the
offset family are special cases, checked in the tests).

The bounds group ``C`` in blocks ``B[a, g]`` of the frequencies ``a in {0, 1}``
(``theta2``) and ``g in {0, 1, 2}`` (``theta3``); each block contributes
``u^T B[a, g] v`` with unit vectors ``u = (c2, s2)`` or ``1`` and ``v = (cos g
theta3, sin g theta3)`` or ``1``.  A derivative in ``theta2`` (``theta3``)
rotates ``u`` (``v``) by a quarter turn and multiplies by ``a`` (``g``), and
``|u^T B v| <= ||B||_2 <= ||B||_F``, so

    sup |d^p/dtheta2^p d^q/dtheta3^q det J| <= sum_{a, g} a^p g^q ||B[a, g]||_F.

The gradient norm is then at most ``hypot(sum a N, sum g N)`` (``N = ||B||_F``)
and the Hessian's operator norm at most its Frobenius bound ``sqrt(f22^2 + 2
f23^2 + f33^2)``.  The coefficients are computed in floats: each is a mean of
15 determinants, whose rounding is at most a few ``eps`` times the product of
the column norms of the Jacobian (Hadamard); :data:`DET_COEFF_TOL` times the
largest such product is added to every ``|C[j, k]|`` before the norms, so the
bounds hold for the exact coefficients.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.tolerances import DET_COEFF_TOL
from cuspidal.base.validation import real_array
from cuspidal.model.kinematics import Manipulator, check_manipulator, det_jacobian, jacobian

__all__ = ["det_coefficients", "det_from_coefficients", "derivative_bounds",
           "general_det_gradient", "general_lipschitz_bound", "general_hessian_bound"]

#: The DFT grid: 3 angles in ``theta2`` (degree 1), 5 in ``theta3`` (degree 2).
_T2 = 2.0 * np.pi * np.arange(3) / 3.0
_T3 = 2.0 * np.pi * np.arange(5) / 5.0
#: The blocks ``(a, rows of C)``, ``(g, columns of C)`` of the frequencies.
_ROWS = ((0, [0]), (1, [1, 2]))
_COLS = ((0, [0]), (1, [1, 2]), (2, [3, 4]))


def _basis(theta2: np.ndarray, theta3: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    c2, s2, c3, s3 = np.cos(theta2), np.sin(theta2), np.cos(theta3), np.sin(theta3)
    phi = np.stack([np.ones_like(c2), c2, s2], axis=-1)
    psi = np.stack([np.ones_like(c3), c3, s3, np.cos(2 * theta3), np.sin(2 * theta3)], axis=-1)
    return phi, psi


def det_coefficients(m: Manipulator) -> tuple[np.ndarray, float]:
    """The coefficients ``C`` (shape ``(3, 5)``) of ``det J`` and their rounding bound.

    ``det J(theta2, theta3) = phi(theta2) @ C @ psi(theta3)`` (module doc).

    Returns
    -------
    C : ndarray, shape (3, 5)
    slack : float
        A bound of ``|C - C_exact|`` entrywise (:data:`DET_COEFF_TOL` times
        the largest product of the Jacobian's column norms on the grid).

    Examples
    --------
    The paper's Figure 1 manipulator, ``det J = d4 (d3 + d4 c3) (s3 + c2 (d3 s3
    - r2 c3))``: its ``c2 s3`` coefficient is ``d4 d3^2 = 6``.

    >>> C, slack = det_coefficients(Manipulator(2, 1.5, 1))
    >>> round(float(C[1, 2]), 12), slack < 1e-9
    (6.0, True)

    The result is cached per manipulator (a frozen dataclass): a lift asks
    for the bounds at each of its steps.
    """
    check_manipulator(m)
    return _coefficients(m)


@lru_cache(maxsize=256)
def _coefficients(m: Manipulator) -> tuple[np.ndarray, float]:
    t2, t3 = np.meshgrid(_T2, _T3, indexing="ij")
    f = det_jacobian(m, t2, t3)
    phi, psi = _basis(_T2, _T3)
    # orthogonality of the sampled basis: sum_i phi_j phi_j' = 3 w_j delta, w = (1, 1/2, 1/2)
    wphi = np.array([1.0, 2.0, 2.0]) / 3.0
    wpsi = np.array([1.0, 2.0, 2.0, 2.0, 2.0]) / 5.0
    C = (phi.T @ f @ psi) * wphi[:, None] * wpsi[None, :]
    J = jacobian(m, np.stack([0.0 * t2, t2, t3], axis=-1))
    hadamard = float(np.max(np.prod(np.linalg.norm(J, axis=-2), axis=-1)))
    C.setflags(write=False)
    return C, DET_COEFF_TOL * hadamard


def det_from_coefficients(C: ArrayLike, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """``phi(theta2) @ C @ psi(theta3)``, broadcast over the angles."""
    t2, t3 = np.broadcast_arrays(np.asarray(theta2, dtype=float), np.asarray(theta3, dtype=float))
    phi, psi = _basis(t2, t3)
    return np.einsum("...j,jk,...k->...", phi, np.asarray(C, dtype=float), psi)


@lru_cache(maxsize=256)
def _derivative_bounds(m: Manipulator) -> np.ndarray:
    C, slack = _coefficients(m)
    A = np.abs(C) + slack
    D = np.zeros((3, 3))
    for a, rows in _ROWS:
        for g, cols in _COLS:
            n = float(np.sqrt(np.sum(A[np.ix_(rows, cols)] ** 2)))
            for p in range(3):
                for q in range(3):
                    D[p, q] += float(a) ** p * float(g) ** q * n
    D.setflags(write=False)
    return D


def derivative_bounds(m: Manipulator) -> np.ndarray:
    """``D[p, q] >= sup |d^p/dtheta2^p d^q/dtheta3^q det J|`` over the torus, ``p, q <= 2``.

    The bound of the module doc, ``sum_{a, g} a^p g^q ||B[a, g]||_F``, with
    every ``|C[j, k]|`` raised by the rounding bound of :func:`det_coefficients`.

    Examples
    --------
    >>> D = derivative_bounds(Manipulator(2, 1.5, 1))
    >>> D.shape, bool(D[0, 0] >= 4.5 * 3.0)  # |det J| at theta = 0 is d4 A |F2| = 1.5 * 3.5 * 2
    ((3, 3), True)
    """
    check_manipulator(m)
    return _derivative_bounds(m)


def general_det_gradient(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """Gradient ``(d/dtheta2, d/dtheta3)`` of ``det J`` from its coefficients, shape ``(..., 2)``.

    Examples
    --------
    >>> from cuspidal.motion.offset_certify import offset_det_gradient
    >>> m = Manipulator(2, 1.5, 1, 0.3)
    >>> bool(np.allclose(general_det_gradient(m, 0.4, -1.2), offset_det_gradient(m, 0.4, -1.2)))
    True
    """
    check_manipulator(m)
    t2, t3 = np.broadcast_arrays(real_array("theta2", theta2), real_array("theta3", theta3))
    C, _ = det_coefficients(m)
    phi, psi = _basis(t2, t3)
    dphi = np.stack([0.0 * t2, -np.sin(t2), np.cos(t2)], axis=-1)
    dpsi = np.stack([0.0 * t3, -np.sin(t3), np.cos(t3), -2 * np.sin(2 * t3), 2 * np.cos(2 * t3)],
                    axis=-1)
    g2 = np.einsum("...j,jk,...k->...", dphi, C, psi)
    g3 = np.einsum("...j,jk,...k->...", phi, C, dpsi)
    return np.stack([g2, g3], axis=-1)


def general_lipschitz_bound(m: Manipulator) -> float:
    """An upper bound of ``|grad det J|`` over the torus: ``hypot(D[1, 0], D[0, 1])``.

    ``D`` of :func:`derivative_bounds`.
    """
    D = derivative_bounds(m)
    return float(np.hypot(D[1, 0], D[0, 1]))


def general_hessian_bound(m: Manipulator) -> float:
    """An upper bound of the norm of the Hessian of ``det J`` on the torus.

    ``sqrt(D[2, 0]^2 + 2 D[1, 1]^2 + D[0, 2]^2)`` (the Frobenius norm of the
    entrywise bounds, ``D`` of :func:`derivative_bounds`), which bounds the
    operator norm.
    """
    D = derivative_bounds(m)
    return float(np.sqrt(D[2, 0] ** 2 + 2.0 * D[1, 1] ** 2 + D[0, 2] ** 2))
