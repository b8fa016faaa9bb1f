"""Numerical building blocks shared by the library (layer 0).

Angle wrapping, batched polynomial roots, Sturm chains, Newton polishing of a
polynomial root, and one union-find.  Nothing here knows about manipulators.
"""
from __future__ import annotations

from collections.abc import Hashable

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.tolerances import STURM_LEAD_TOL, STURM_ZERO_TOL

__all__ = [
    "TWO_PI",
    "wrap",
    "batch_roots",
    "polish_root",
    "sturm_chain",
    "sign_variations",
    "UnionFind",
]

#: ``2 pi``.
TWO_PI = 2.0 * np.pi


def wrap(angle: ArrayLike) -> np.ndarray:
    """Wrap angles to ``[-pi, pi)``.

    Parameters
    ----------
    angle : array_like
        Angles in radians.

    Returns
    -------
    ndarray
        ``(angle + pi) mod 2 pi - pi``, same shape.

    Examples
    --------
    >>> float(wrap(3 * np.pi / 2))
    -1.5707963267948966
    """
    return (np.asarray(angle, dtype=float) + np.pi) % TWO_PI - np.pi


def batch_roots(coeffs: np.ndarray) -> np.ndarray:
    """Roots of many polynomials at once (companion-matrix eigenvalues).

    Parameters
    ----------
    coeffs : array_like, shape (..., n + 1)
        Coefficients, highest power first, with a non-zero leading one.

    Returns
    -------
    ndarray of complex, shape (..., n)
        The roots, in the order of :func:`numpy.linalg.eigvals`.
    """
    c = np.asarray(coeffs, dtype=float)
    n = c.shape[-1] - 1
    lead = c[..., :1]
    comp = np.zeros(c.shape[:-1] + (n, n))
    comp[..., 0, :] = -c[..., 1:] / lead
    idx = np.arange(n - 1)
    comp[..., idx + 1, idx] = 1.0
    return np.linalg.eigvals(comp)


def polish_root(coeffs: np.ndarray, t: float, iterations: int,
                max_step: float | None = None) -> float:
    """Newton's method on one polynomial from the approximate root ``t``.

    Parameters
    ----------
    coeffs : ndarray, shape (n + 1,)
        Coefficients, highest power first.
    t : float
        Starting point (an approximate real root).
    iterations : int
        Number of Newton steps (fewer if the derivative vanishes).
    max_step : float, optional
        When given, stop (keeping the current ``t``) before a step that is not
        finite or exceeds ``max_step (1 + |t|)``: the root is ill-conditioned.

    Returns
    -------
    float
        The polished root.
    """
    dc = np.polyder(coeffs)
    if np.ndim(coeffs) == 1 and np.ndim(t) == 0:  # Horner in Python floats: np.polyval's
        # operations (from 0, ``y * x + c``), without its overhead per call
        c, dc, t = [float(v) for v in coeffs], [float(v) for v in dc], float(t)
        value = _horner
    else:
        c, value = coeffs, np.polyval
    for _ in range(iterations):
        d = value(dc, t)
        if d == 0:
            break
        step = value(c, t) / d
        if max_step is not None and (not np.isfinite(step) or abs(step) > max_step * (1 + abs(t))):
            break
        t = t - step
    return t


def _horner(c: list[float], x: float) -> float:
    """``np.polyval(c, x)`` for a float ``x``: the same operations in Python floats."""
    y = 0.0
    for v in c:
        y = y * x + v
    return y


def sturm_chain(c: np.ndarray) -> tuple[list[np.ndarray], np.ndarray]:
    """Sturm sequences of many polynomials (rows of ``c``, highest first).

    Parameters
    ----------
    c : ndarray, shape (k, n + 1)
        Coefficients of ``k`` polynomials of degree ``n``.

    Returns
    -------
    chain : list of ndarray
        ``p0 = c``, ``p1 = c'`` and the negated remainders, each normalised
        to a largest coefficient of 1; member ``i`` has shape ``(k, n + 1 - i)``.
    ok : ndarray of bool, shape (k,)
        Rows whose chain is well conditioned (every degree drops by exactly
        one, see :data:`cuspidal.base.tolerances.STURM_LEAD_TOL`).
    """
    n = c.shape[-1] - 1
    p0 = c / np.max(np.abs(c), axis=-1, keepdims=True)
    p1 = p0[..., :-1] * np.arange(n, 0, -1)
    p1 = p1 / np.max(np.abs(p1), axis=-1, keepdims=True)
    chain = [p0, p1]
    ok = np.abs(p0[..., 0]) > STURM_LEAD_TOL
    while chain[-1].shape[-1] > 1:
        a, b = chain[-2], chain[-1]
        # remainder of a / b, deg a = deg b + 1
        q0 = a[..., :1] / b[..., :1]
        r = a[..., 1:].copy()  # a - q0 t b, leading term dropped
        r[..., :-1] -= q0 * b[..., 1:]
        q1 = r[..., :1] / b[..., :1]
        r = r[..., 1:] - q1 * b[..., 1:]
        r = -r
        scale = np.max(np.abs(r), axis=-1, keepdims=True)
        ok &= scale[..., 0] > STURM_ZERO_TOL
        ok &= np.abs(r[..., 0]) > STURM_LEAD_TOL * scale[..., 0]
        chain.append(r / np.where(scale == 0, 1.0, scale))
    return chain, ok


def _chain_values(chain: list[np.ndarray], x: np.ndarray) -> np.ndarray:
    """Values of every member of a chain at ``x`` (sign at ``+-inf``), shape ``x.shape + (len(chain),)``.

    ``chain`` as :func:`sturm_chain` gives it (members of shape ``(k, n + 1 - i)``);
    ``x`` has one point per row, shape ``(k,)``, or several, shape ``(k, j)``.
    The members are evaluated together by Horner's rule on their coefficients
    padded with leading zeros to one length (the padding adds ``0 x + 0 = 0``
    and then ``0 + c = c``: the values of each member's own Horner sum, up to
    the sign of a zero, which no sign count sees).
    """
    n, members = chain[0].shape[-1], len(chain)
    # the rows on the last axis (long inner loops): coefficient, member, (point,) row
    pad = np.zeros((n, members, len(x)))
    for i, p in enumerate(chain):
        pad[i:, i] = p.T
    xt = x.T[None]  # member, (point,) row
    if x.ndim == 2:  # several points per row: the coefficients broadcast over them
        pad = pad[:, :, None]
    fin = np.isfinite(xt)
    xx = xt if np.all(fin) else np.where(fin, xt, 0.0)
    v = pad[0]
    for k in range(1, n):
        v = v * xx + pad[k]
    if xx is not xt:
        lead = np.stack([p[:, 0] for p in chain])  # each member's leading coefficient
        if x.ndim == 2:
            lead = lead[:, None]
        deg_sign = (-1.0) ** np.arange(n - 1, n - 1 - members, -1)
        deg_sign = deg_sign.reshape((members,) + (1,) * (x.ndim))
        v = np.where(fin, v, lead * np.where(xt < 0, deg_sign, 1.0))
    return v.transpose(tuple(range(v.ndim - 1, 0, -1)) + (0,))


def sign_variations(chain: list[np.ndarray], x: ArrayLike) -> np.ndarray:
    """Sign variations of Sturm chains at points ``x`` (finite or ``+-inf``).

    Parameters
    ----------
    chain : list of ndarray
        As returned by :func:`sturm_chain`.
    x : ndarray, shape (k,) or (k, j)
        One point per row, or ``j`` points per row (evaluated in one pass).

    Returns
    -------
    ndarray of int, shape (k,) or (k, j)
        Zeros are skipped, as Sturm's theorem asks.  The number of distinct
        real roots in ``(a, b]`` is ``V(a) - V(b)``.
    """
    s = np.sign(_chain_values(chain, np.asarray(x)))
    if np.all(s != 0):
        return np.sum(s[..., 1:] != s[..., :-1], axis=-1)
    # zeros are skipped in Sturm's count: each sign against the last non-zero one before it
    nz = s != 0
    last = np.maximum.accumulate(np.where(nz, np.arange(s.shape[-1]), 0), axis=-1)
    prev = np.take_along_axis(s, last, axis=-1)[..., :-1]
    return np.sum(nz[..., 1:] & (prev != 0) & (s[..., 1:] != prev), axis=-1)


class UnionFind:
    """Disjoint sets of hashable items (path halving, no ranks).

    ``union(a, b)`` attaches the root of ``b`` under the root of ``a``, so
    the representative of a class is deterministic given the order of the
    calls.

    Examples
    --------
    >>> uf = UnionFind()
    >>> uf.union(1, 2); uf.union(3, 2)
    >>> uf.find(3) == uf.find(1), uf.find(4) == uf.find(1)
    (True, False)
    """

    def __init__(self) -> None:
        self.parent: dict[Hashable, Hashable] = {}

    def find(self, x: Hashable) -> Hashable:
        """The representative of ``x`` (``x`` is added as a singleton if new)."""
        self.parent.setdefault(x, x)
        while self.parent[x] != x:
            self.parent[x] = self.parent[self.parent[x]]
            x = self.parent[x]
        return x

    def union(self, a: Hashable, b: Hashable) -> None:
        """Join the classes of ``a`` and ``b`` (the root of ``a`` stays a root)."""
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[rb] = ra

    def classes(self) -> int:
        """Number of classes among the items seen so far."""
        return len({self.find(x) for x in list(self.parent)})
