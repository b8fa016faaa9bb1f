"""The cusp sextic ``S(t)`` and the admissibility polynomial ``H(t)`` (batched coefficients), the cusp points' type.

``S`` is the same for every offset ``r3`` (the derivation is in the module
docstring of :mod:`cuspidal.features.cusps`); a real root is a cusp where ``H(t) > 0``.
The counts and points are in :mod:`cuspidal.features.cusps` (and, with ``r3 != 0``,
:mod:`cuspidal.features.offset_cusps`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import batch_roots, polish_root
from cuspidal.base.tolerances import (
    CUSP_LEAD_ZERO_TOL,
    CUSP_REAL_ROOT_TOL,
    POLISH_ITERATIONS,
)

__all__ = ["cusp_sextic", "cusp_admissibility", "CuspPoints"]


def cusp_sextic(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike) -> np.ndarray:
    """Coefficients of ``S(t)``, highest power first, shape ``(..., 7)``.

    Parameters
    ----------
    d3, d4, r2 : array_like
        Broadcastable manipulator parameters.
    """
    d3, d4, r2 = (np.asarray(v, dtype=float) for v in (d3, d4, r2))
    if not d3.shape == d4.shape == r2.shape:
        d3, d4, r2 = np.broadcast_arrays(d3, d4, r2)
    r22 = r2 * r2
    return np.stack(
        [
            r2 * (d4 * (r22 + 1.0) - d3),
            6.0 * d3 * d4 * r22,
            12.0 * d3 * d3 * d4 * r2 - 3.0 * d3 * r2 - 3.0 * d4 * r2 * r22 - 3.0 * d4 * r2,
            8.0 * d3**3 * d4 - 12.0 * d3 * d4 * r22 - 8.0 * d3 * d4,
            -12.0 * d3 * d3 * d4 * r2 - 3.0 * d3 * r2 + 3.0 * d4 * r2 * r22 + 3.0 * d4 * r2,
            6.0 * d3 * d4 * r22,
            -r2 * (d3 + d4 * r22 + d4),
        ],
        axis=-1,
    )


def _polymul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Product of batched polynomials (last axis, highest power first)."""
    n, k = p.shape[-1], q.shape[-1]
    out = np.zeros(np.broadcast_shapes(p.shape[:-1], q.shape[:-1]) + (n + k - 1,))
    for i in range(n):
        out[..., i:i + k] += p[..., i:i + 1] * q
    return out


def cusp_admissibility(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike, r3: ArrayLike = 0.0) -> np.ndarray:
    """Coefficients of ``H(t)`` (degree 8, highest power first), shape ``(..., 9)``.

    A real root ``t`` of :func:`cusp_sextic` gives two cusps when ``H(t) >
    0`` (see the module docstring of :mod:`cuspidal.features.cusps`): ``H = a^2 q1 q2 + r3^2 Dt^2 (1 + t^2)^2``
    with ``a = (d3 - d4) t^2 + d3 + d4``, ``Dt = r2 t^2 + 2 d3 t - r2``,
    ``q1 = Dt - 2 t`` and ``q2 = Dt + 2 t``.  Its leading coefficient
    ``r2^2 ((d3 - d4)^2 + r3^2)`` is > 0 when ``r3 != 0``.

    Parameters
    ----------
    d3, d4, r2, r3 : array_like
        Broadcastable manipulator parameters (``r3`` the signed offset).
    """
    d3, d4, r2, r3 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2, r3)))
    zero = np.zeros_like(d3)
    a = np.stack([d3 - d4, zero, d3 + d4], axis=-1)
    Dt = np.stack([r2, 2.0 * d3, -r2], axis=-1)
    q1 = np.stack([r2, 2.0 * (d3 - 1.0), -r2], axis=-1)
    q2 = np.stack([r2, 2.0 * (d3 + 1.0), -r2], axis=-1)
    one_t2 = np.stack([zero + 1.0, zero, zero + 1.0], axis=-1)
    first = _polymul(_polymul(a, a), _polymul(q1, q2))
    d2 = _polymul(Dt, Dt)
    second = _polymul(d2, _polymul(one_t2, one_t2))
    return first + (r3 * r3)[..., None] * second


def _sextic_roots(d3, d4, r2, imag_tol: float = CUSP_REAL_ROOT_TOL):
    """Roots ``t`` of the sextic (``inf`` on ``lead_S``) and which are real."""
    c = cusp_sextic(d3, d4, r2)
    lead0 = np.abs(c[..., 0]) <= CUSP_LEAD_ZERO_TOL * np.max(np.abs(c), axis=-1)
    roots = np.empty(c.shape[:-1] + (6,), dtype=complex)
    if np.any(~lead0):
        roots[~lead0] = batch_roots(c[~lead0])
    if np.any(lead0):
        roots[lead0, :5] = batch_roots(c[lead0][..., 1:])
        roots[lead0, 5] = np.inf
    with np.errstate(invalid="ignore"):
        real = np.abs(roots.imag) <= imag_tol * (1.0 + np.abs(roots))
    real |= np.isinf(roots.real)
    return roots.real, real


@dataclass(frozen=True)
class CuspPoints:
    """Cusp (or node) points of the section with their configurations.

    Attributes
    ----------
    points : ndarray, shape (n, 2)
        ``(rho, z)`` in the half-plane section, sorted by ``z`` then ``rho``.
    theta : ndarray, shape (n, 3) or (n, 2, 3)
        A joint configuration (``theta1 = 0``) reaching each point on the
        singular curve: one per cusp; for nodes, one per branch.
    """

    points: np.ndarray
    theta: np.ndarray

    def __len__(self) -> int:
        return len(self.points)

    @property
    def rho(self) -> np.ndarray:
        return self.points[:, 0]

    @property
    def z(self) -> np.ndarray:
        return self.points[:, 1]


def _section(points3: np.ndarray) -> np.ndarray:
    return np.column_stack([np.hypot(points3[:, 0], points3[:, 1]), points3[:, 2]])


def _polish_sextic(c: np.ndarray, t: float) -> float:
    """A root ``t`` of the sextic with coefficients ``c`` (:func:`cusp_sextic` of one
    manipulator, computed once for all its roots), polished by Newton's method."""
    if not np.isfinite(t):  # the root t = inf (theta3 = pi) on lead_S
        return float(t)
    t = polish_root(c, t, POLISH_ITERATIONS)
    return float(t)
