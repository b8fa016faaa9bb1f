"""Cusp points and nodes of the critical-value curves.

A cusp is a point of the workspace with a triple root of the IK quartic (4)
(paper, Section 3).  ``P(t)`` is linear in ``Z = z^2``, and the ``R^2`` term of
``m0`` carries the same power of ``t`` as ``Z``; so
``E1 = (1 + t^2) P' - 4 t P`` and ``E2 = (1 + t^2)^2 P'' - (4 + 12 t^2) P`` are
free of ``Z`` and linear in ``R``.  Their resultant in ``R`` is
``16 d4^2 (1 + t^2) S(t)`` with the sextic (see :func:`cusp_sextic`)::

    S(t) = r2 (d4 (r2^2 + 1) - d3) t^6 + 6 d3 d4 r2^2 t^5
         + (12 d3^2 d4 r2 - 3 d3 r2 - 3 d4 r2^3 - 3 d4 r2) t^4
         + (8 d3^3 d4 - 12 d3 d4 r2^2 - 8 d3 d4) t^3
         + (-12 d3^2 d4 r2 - 3 d3 r2 + 3 d4 r2^3 + 3 d4 r2) t^2
         + 6 d3 d4 r2^2 t - r2 (d3 + d4 r2^2 + d4)

whose coefficients depend on ``(d3, d4, r2)`` only.  A real root ``t`` is a
cusp when it lies on the singular curve with ``|cos theta2| < 1`` (so
``z^2 > 0``) and ``rho^2 > 0``; it gives two cusps ``(rho, +-z)`` of the
section.  Along the critical curve parametrised by ``t``, ``dR/dt`` is
proportional to ``S(t)``.

A node is a point with two distinct real double roots:
``P = a (t^2 + p t + q)^2``.  The coefficients of ``P`` are linear in ``R``
and ``u = m0``; eliminating ``p, q`` gives ``e b^2 = a d^2`` and
``4 a b c = b^3 + 8 a^2 d``, whose resultant in ``u`` vanishes, apart from
spurious factors, on the two spheres
``R = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 + 1)^2 + r2^2))``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .kinematics import Manipulator, fk, quartic_coefficients

__all__ = [
    "cusp_sextic",
    "count_cusps",
    "CuspPoints",
    "cusp_points",
    "node_points",
    "batch_roots",
]


def cusp_sextic(d3, d4, r2) -> np.ndarray:
    """Coefficients of ``S(t)``, highest power first, shape ``(..., 7)``."""
    d3, d4, r2 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2)))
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


def batch_roots(coeffs: np.ndarray) -> np.ndarray:
    """Roots of many polynomials at once (companion-matrix eigenvalues).

    ``coeffs`` has shape ``(..., n + 1)``, highest power first, with a
    non-zero leading coefficient.  Returns complex roots, shape ``(..., n)``.
    """
    c = np.asarray(coeffs, dtype=float)
    n = c.shape[-1] - 1
    lead = c[..., :1]
    comp = np.zeros(c.shape[:-1] + (n, n))
    comp[..., 0, :] = -c[..., 1:] / lead
    idx = np.arange(n - 1)
    comp[..., idx + 1, idx] = 1.0
    return np.linalg.eigvals(comp)


def _cusp_candidates(d3, d4, r2, imag_tol: float = 1e-7):
    """Real roots of ``S`` and their admissibility data, vectorized."""
    d3, d4, r2 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2)))
    c = cusp_sextic(d3, d4, r2)
    # On lead_S (d3 = d4 (1 + r2^2)) the leading coefficient vanishes: one root
    # is t = inf, theta3 = pi, and the others are those of the quintic.
    lead0 = np.abs(c[..., 0]) <= 1e-13 * np.max(np.abs(c), axis=-1)
    roots = np.empty(c.shape[:-1] + (6,), dtype=complex)
    if np.any(~lead0):
        roots[~lead0] = batch_roots(c[~lead0])
    if np.any(lead0):
        roots[lead0, :5] = batch_roots(c[lead0][..., 1:])
        roots[lead0, 5] = np.inf
    with np.errstate(invalid="ignore"):
        real = np.abs(roots.imag) <= imag_tol * (1.0 + np.abs(roots))
    real |= np.isinf(roots.real)
    t = roots.real
    th3 = 2.0 * np.arctan(t)
    s3, c3 = np.sin(th3), np.cos(th3)
    D = d3[..., None] * s3 - r2[..., None] * c3
    with np.errstate(divide="ignore", invalid="ignore"):
        c2 = -s3 / D
    A = d3[..., None] + d4[..., None] * c3
    B = r2[..., None] + d4[..., None] * s3
    Z = A * A * (1.0 - c2 * c2)
    rho2 = (1.0 + A * c2) ** 2 + B * B
    ok = real & np.isfinite(c2) & (np.abs(c2) < 1.0) & (Z > 0.0) & (rho2 > 0.0)
    return t, th3, c2, A, B, ok


def _admissible_bounds(d3, d4, r2):
    """Ends of the admissible ``t`` intervals, where ``|cos theta2| < 1``.

    ``|c2| < 1`` on the curve ``c2 = -s3 / D`` iff ``q1 q2 > 0`` with
    ``q1 = r2 t^2 + 2 (d3 - 1) t - r2`` and ``q2 = r2 t^2 + 2 (d3 + 1) t - r2``
    (``(D - s3)(D + s3)`` times ``(1 + t^2)^2``).  Their roots are ordered
    ``a2 < a1 < 0 < b2 < b1``, and the admissible set is
    ``(-inf, a2) U (a1, b2) U (b1, inf)``: the first and last pieces join
    through ``t = inf`` into the arc of the F2 curve around ``theta3 = pi``.
    """
    s1 = np.sqrt((d3 - 1.0) ** 2 + r2 * r2)
    s2 = np.sqrt((d3 + 1.0) ** 2 + r2 * r2)
    # roots written without cancellation: the product of the roots is -1
    a1 = -((d3 - 1.0) + s1) / r2
    b2 = r2 / ((d3 + 1.0) + s2)
    a2 = -((d3 + 1.0) + s2) / r2
    with np.errstate(divide="ignore"):
        b1 = np.where((d3 - 1.0) + s1 > 0, -1.0 / np.where(a1 == 0, 1.0, a1), np.inf)
    return a2, a1, b2, b1


def _sturm_chain(c: np.ndarray):
    """Sturm sequences of many polynomials (rows of ``c``, highest first).

    Returns the list of remainders (each normalised) and a mask of rows whose
    chain is well conditioned (every degree drops by exactly one).
    """
    n = c.shape[-1] - 1
    p0 = c / np.max(np.abs(c), axis=-1, keepdims=True)
    p1 = p0[..., :-1] * np.arange(n, 0, -1)
    p1 = p1 / np.max(np.abs(p1), axis=-1, keepdims=True)
    chain = [p0, p1]
    ok = np.abs(p0[..., 0]) > 1e-9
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
        ok &= scale[..., 0] > 1e-12
        ok &= np.abs(r[..., 0]) > 1e-9 * scale[..., 0]
        chain.append(r / np.where(scale == 0, 1.0, scale))
    return chain, ok


def _variations(chain, x):
    """Sign variations of a Sturm chain at points ``x`` (finite or +-inf)."""
    vals = []
    for p in chain:
        deg = p.shape[-1] - 1
        if np.all(np.isfinite(x)):
            v = p[..., 0]
            for k in range(1, deg + 1):
                v = v * x + p[..., k]
        else:
            fin = np.isfinite(x)
            xx = np.where(fin, x, 0.0)
            v = p[..., 0]
            for k in range(1, deg + 1):
                v = v * xx + p[..., k]
            inf_sign = p[..., 0] * np.where(x < 0, (-1.0) ** deg, 1.0)
            v = np.where(fin, v, inf_sign)
        vals.append(v)
    V = np.stack(vals, axis=-1)
    s = np.sign(V)
    # zeros are skipped in Sturm's count: carry the previous sign forward
    out = np.zeros(s.shape[:-1], dtype=int)
    prev = s[..., 0]
    for k in range(1, s.shape[-1]):
        cur = s[..., k]
        change = (cur != 0) & (prev != 0) & (cur != prev)
        out += change
        prev = np.where(cur != 0, cur, prev)
    return out


def count_cusps(d3, d4, r2) -> np.ndarray:
    """Number of cusp points in the section ``(rho >= 0, z)``, vectorized.

    Twice the number of real roots of the sextic :func:`cusp_sextic` in the
    admissible intervals (``|cos theta2| < 1``, see
    :func:`_admissible_bounds`), counted exactly by Sturm sequences; rows
    whose Sturm chain is ill conditioned (parameters near a surface where the
    count changes) fall back on the eigenvalues of the companion matrix.

    Parameters
    ----------
    d3, d4, r2 : array_like
        Broadcastable arrays of manipulator parameters (lengths over ``d2``).

    Returns
    -------
    ndarray of int

    Examples
    --------
    The manipulator of the paper's Figure 1 has four cusps; Table 4 (a) none:

    >>> count_cusps([2.0, 0.21], [1.5, 0.05], [1.0, 0.1]).tolist()
    [4, 0]
    """
    d3, d4, r2 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2)))
    shape = d3.shape
    d3, d4, r2 = d3.ravel(), d4.ravel(), r2.ravel()
    with np.errstate(all="ignore"):  # ill-conditioned rows are redone below
        chain, ok = _sturm_chain(cusp_sextic(d3, d4, r2))
    a2, a1, b2, b1 = _admissible_bounds(d3, d4, r2)
    inf = np.full_like(d3, np.inf)
    with np.errstate(all="ignore"):
        n = (
            _variations(chain, -inf) - _variations(chain, a2)
            + _variations(chain, a1) - _variations(chain, b2)
            + _variations(chain, b1) - _variations(chain, inf)
        )
    out = 2 * n
    if np.any(~ok):
        *_, adm = _cusp_candidates(d3[~ok], d4[~ok], r2[~ok])
        out[~ok] = 2 * adm.sum(axis=-1)
    return out.reshape(shape)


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


def _polish_sextic(m: Manipulator, t: float) -> float:
    if not np.isfinite(t):  # the root t = inf (theta3 = pi) on lead_S
        return float(t)
    c = cusp_sextic(m.d3, m.d4, m.r2)
    dc = np.polyder(c)
    for _ in range(4):
        d = np.polyval(dc, t)
        if d == 0:
            break
        t = t - np.polyval(c, t) / d
    return float(t)


def cusp_points(m: Manipulator) -> CuspPoints:
    """The cusp points of ``m`` in the section, with their configurations.

    Each is checked to be a triple root of the quartic (4) at its image.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> cp = cusp_points(Manipulator(2, 1.5, 1))    # paper, Figure 1
    >>> len(cp)
    4
    """
    t, th3, c2, A, B, ok = _cusp_candidates(m.d3, m.d4, m.r2)
    thetas = []
    for ti in t[ok]:
        ti = _polish_sextic(m, ti)
        th3i = 2.0 * np.arctan(ti)
        s3, c3 = np.sin(th3i), np.cos(th3i)
        c2i = -s3 / (m.d3 * s3 - m.r2 * c3)
        th2 = np.arccos(np.clip(c2i, -1.0, 1.0))
        for sgn in (1.0, -1.0):
            thetas.append((0.0, sgn * th2, th3i))
    theta = np.array(thetas, dtype=float).reshape(-1, 3)
    pts = _section(fk(m, theta)) if len(theta) else np.empty((0, 2))
    order = np.lexsort((pts[:, 0], pts[:, 1])) if len(pts) else np.empty(0, int)
    return CuspPoints(pts[order], theta[order])


def node_points(m: Manipulator, tol: float = 1e-9) -> CuspPoints:
    """Nodes of the critical curves: points with two distinct real double roots.

    Solved exactly on the spheres ``R = d4^2 +- sqrt(((d3-1)^2 + r2^2)
    ((d3+1)^2 + r2^2))``: there ``u = m0`` follows linearly from
    ``e b^2 = a d^2``, then ``Z = z^2``; the point is kept when
    ``4 a b c = b^3 + 8 a^2 d`` holds, ``Z >= 0``, ``rho^2 > 0`` and the
    double roots ``t^2 + p t + q`` (``p = b / 2a``, ``q = d / b``) are real and
    distinct.

    Returns
    -------
    CuspPoints
        ``points`` of shape (n, 2) and ``theta`` of shape (n, 2, 3): the two
        configurations (one per branch) reaching each node.
    """
    d3, d4, r2 = m.d3, m.d4, m.r2
    root = np.sqrt(((d3 - 1.0) ** 2 + r2**2) * ((d3 + 1.0) ** 2 + r2**2))
    pts, ths = [], []
    for R in (d4 * d4 + root, d4 * d4 - root):
        if R <= 0.0:
            continue
        co0 = quartic_coefficients(m, R, 0.0)  # a, c, e grow with Z: a0 + Z, c0 + 2Z, e0 + Z
        a0, b, c0, dd, e0 = co0
        den = b * b - dd * dd
        if den == 0.0:
            continue
        # e b^2 = a d^2 with a = a0 + Z, e = e0 + Z
        Z = float((a0 * dd * dd - e0 * b * b) / den)
        if Z < -tol * max(1.0, R):
            continue
        Z = max(Z, 0.0)
        if R - Z <= 0.0:
            continue
        a, c, e = a0 + Z, c0 + 2.0 * Z, e0 + Z
        scale = max(abs(a), abs(b), abs(c), abs(dd), abs(e)) ** 3
        if abs(4 * a * b * c - b**3 - 8 * a * a * dd) > 1e-8 * scale:
            continue
        p, q = b / (2.0 * a), dd / b
        disc = p * p - 4.0 * q
        if disc <= tol * max(1.0, p * p):
            continue
        tt = np.array([(-p + np.sqrt(disc)) / 2.0, (-p - np.sqrt(disc)) / 2.0])
        z = np.sqrt(Z)
        for zs in ([z, -z] if z > 0 else [0.0]):
            pair = []
            for ti in tt:
                th3 = 2.0 * np.arctan(ti)
                A = d3 + d4 * np.cos(th3)
                Bv = r2 + d4 * np.sin(th3)
                c2 = (R - 1.0 - A * A - Bv * Bv) / (2.0 * A)
                s2 = -zs / A
                th2 = np.arctan2(s2, c2)
                pair.append((0.0, th2, th3))
            pts.append((np.sqrt(R - Z), zs))
            ths.append(pair)
    P = np.array(pts, dtype=float).reshape(-1, 2)
    T = np.array(ths, dtype=float).reshape(-1, 2, 3)
    order = np.lexsort((P[:, 0], P[:, 1])) if len(P) else np.empty(0, int)
    return CuspPoints(P[order], T[order])
