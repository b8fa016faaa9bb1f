"""The critical curves of a manipulator with an offset ``r3 != 0``, cut into
pieces of monotone height.

With ``r3 != 0`` the singular set of the torus is, in the chart
``psi = theta2 - phi(theta3)`` (``phi = atan2(r3, A)``), the graph
``cos psi = g(theta3) = -A s3 / (W D)`` over the ``theta3``-intervals where
``|g| <= 1`` (``A = d3 + d4 c3``, ``B = r2 + d4 s3``, ``D = d3 s3 - r2 c3``,
``W^2 = A^2 + r3^2``).  The upper half of the section (``z >= 0``) is the
branch ``psi = -arccos g``, and there (``W g = -A s3 / D``)::

    rho^2 = (1 - A s3 / D)^2 + B^2,     z^2 = F / D^2,
    F(theta3) = (A^2 + r3^2) D^2 - A^2 s3^2,

so the upper half of the critical curves is the curve ``theta3 -> (rho, z)``
over the *arcs* where ``F >= 0`` (:func:`cuspidal.singular.offset.singular_arcs`; their
ends, the folds ``F = 0``, lie on ``z = 0``).  Both depend on ``r3^2`` only.
``|z|`` is monotone between the breakpoints of
:func:`cuspidal.singular.offset.arc_breakpoints` (exact roots; the cusps are among
them), which cut the arcs into the pieces the sweep of
:mod:`cuspidal.workspace.regions` needs; :func:`crossing_levels` gives the levels
where two pieces cross (the nodes), found directly from the pieces.

:func:`fold_gap` measures how near two folds are to merging (the singular
curves about to touch), in parameter space: the critical points of ``F`` are found as the roots
on the unit circle of the polynomial in ``w = exp(i theta3)`` whose
coefficients are the exact discrete Fourier coefficients of ``F'``
(:func:`trig_roots`).

Pieces are returned as plain tuples ``(arc, a, b, za, zb)`` (``theta3`` runs
from ``a`` to ``b``, unwrapped, ``a < b``); :mod:`cuspidal.workspace.float_pieces`
wraps them into its ``Piece``.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.tolerances import (
    CROSS_BISECTIONS,
    LEVEL_TOL,
    OFFSET_CROSSING_GRID,
    OFFSET_CROSSING_ITERATIONS,
    OFFSET_FOLD_VALUE_TOL,
    OFFSET_MONOTONE_CHECKS,
    OFFSET_POLISH_ITERATIONS,
    OFFSET_UNIT_CIRCLE_TOL,
    PIECE_MIN_LENGTH,
)
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular.offset import arc_breakpoints
from cuspidal.singular.offset_arcs import singular_arcs

__all__ = [
    "section_point",
    "section_height",
    "abs_z",
    "fold_function",
    "trig_roots",
    "arcs",
    "breakpoints",
    "monotone_pieces",
    "fold_gap",
    "fold_merge_normal",
    "crossing_levels",
    "piece_crossings",
]

#: Samples of one period for the discrete Fourier coefficients (exact for the
#: degrees 4 and 5 of ``F`` and ``N``, any number > 2 * 5 would do).
_FFT_SAMPLES = 32


def _require_offset(m: Manipulator) -> None:
    check_manipulator(m)
    if m.r3 == 0.0:
        raise ValueError("r3 must be != 0 here (the offset's critical curves); r3 = 0 is "
                         "cuspidal.workspace.float_pieces")


def _parts(m: Manipulator, th3):
    t = np.asarray(th3, dtype=float)
    c3, s3 = np.cos(t), np.sin(t)
    A = m.d3 + m.d4 * c3
    B = m.r2 + m.d4 * s3
    D = m.d3 * s3 - m.r2 * c3
    return c3, s3, A, B, D


def fold_function(m: Manipulator, th3: ArrayLike) -> np.ndarray:
    """``F(theta3) = (A^2 + r3^2) D^2 - A^2 s3^2``: ``>= 0`` where ``|g| <= 1``.

    The singular set has points above ``theta3`` iff ``F >= 0``; its zeros
    are the folds of the singular curves (``psi = 0`` or ``pi``, ``z = 0``).
    """
    _, s3, A, _, D = _parts(m, th3)
    return (A * A + m.r3 * m.r3) * D * D - A * A * s3 * s3


def section_point(m: Manipulator, th3: ArrayLike):
    """``(rho, z)`` of the upper-half critical point above ``theta3`` (``z >= 0``).

    Meaningful on the arcs (``F >= 0``); ``z`` is clamped to 0 outside.
    """
    _, s3, A, B, D = _parts(m, th3)
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.hypot(1.0 - A * s3 / D, B)
        z = _height(m, s3, A, D)
    return rho, z


def _height(m: Manipulator, s3, A, D):
    """``z = sqrt(F) / |D|`` of :func:`section_point` (``F`` clamped at 0)."""
    A2, D2 = A * A, D * D
    F = (A2 + m.r3 * m.r3) * D2 - A2 * s3 * s3
    return np.sqrt(np.maximum(F, 0.0)) / np.abs(D)


def section_height(m: Manipulator, th3: ArrayLike) -> np.ndarray:
    """The ``z`` of :func:`section_point` alone (the same operations, to the bit)."""
    t = np.asarray(th3, dtype=float)
    c3, s3 = np.cos(t), np.sin(t)
    with np.errstate(divide="ignore", invalid="ignore"):
        return _height(m, s3, m.d3 + m.d4 * c3, m.d3 * s3 - m.r2 * c3)


def abs_z(m: Manipulator, th3: ArrayLike, branch=0):
    """:func:`section_point` with the signature of :func:`cuspidal.workspace.float_pieces.abs_z`
    (``branch``, the arc's number, does not enter)."""
    return section_point(m, th3)


def _fourier(fn, m: Manipulator) -> np.ndarray:
    th = 2.0 * np.pi * np.arange(_FFT_SAMPLES) / _FFT_SAMPLES
    return np.fft.fft(fn(m, th)) / _FFT_SAMPLES


def trig_roots(fn, m: Manipulator, degree: int) -> np.ndarray:
    """The real zeros in ``[-pi, pi)`` of the trigonometric polynomial ``fn(m, .)``.

    ``fn`` has degree ``degree`` in ``(cos, sin)``; its Fourier coefficients
    ``c_k`` (``|k| <= degree``) are read from :data:`_FFT_SAMPLES` samples,
    the zeros are the roots ``w`` of ``sum c_k w^(k + degree)`` within
    :data:`~cuspidal.base.tolerances.OFFSET_UNIT_CIRCLE_TOL` of the unit circle
    (a near-double real zero may be a close complex pair: kept), polished by
    Newton's method on ``fn`` (the polished value is kept only if it moved
    less than the root's distance to its neighbours).  Sorted.
    """
    c = _fourier(fn, m)
    k = np.arange(-degree, degree + 1)
    coeffs = c[k % _FFT_SAMPLES]
    poly = coeffs[::-1]  # highest power (k = degree) first
    scale = np.max(np.abs(poly))
    if scale == 0.0:
        return np.empty(0)
    nz = np.flatnonzero(np.abs(poly) > 1e-15 * scale)
    poly = poly[nz[0]: nz[-1] + 1]
    w = np.roots(poly) if len(poly) > 1 else np.empty(0, complex)
    near = np.abs(np.abs(w) - 1.0) <= OFFSET_UNIT_CIRCLE_TOL
    th = np.angle(w[near])
    for _ in range(OFFSET_POLISH_ITERATIONS):
        e = np.exp(1j * np.outer(th, k))
        f = np.real(e @ coeffs)
        df = np.real(e @ (1j * k * coeffs))
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(np.abs(df) > 0, f / df, 0.0)
        step = np.clip(step, -1e-3, 1e-3)  # a near-double zero: do not jump away
        th = th - step
    th = np.angle(np.exp(1j * th))
    return np.sort(th)


def arcs(m: Manipulator) -> list[tuple[float, float]]:
    """The ``theta3``-intervals ``(lo, hi)`` of the arcs (:func:`cuspidal.singular.offset.singular_arcs`).

    Each is the upper half of one critical curve, from a fold to the next one
    (both on ``z = 0``), ``hi`` unwrapped (it may exceed ``pi``).

    Raises
    ------
    ValueError
        If ``r3 == 0`` (see :mod:`cuspidal.workspace.float_pieces`), or on the
        degenerate family ``d4^2 = d3^2 + r2^2`` without folds.
    """
    _require_offset(m)
    return [(a.lo, a.hi) for a in singular_arcs(m)]


def fold_gap(m: Manipulator) -> float:
    """Normalised distance to the nearest manipulator where two folds merge.

    Two folds merge (the singular curves touch: the aspects and the topology
    of the critical curves change) where ``F`` has a double zero, i.e. at a
    critical point ``theta*`` of ``F`` (``F' = 0``) with ``F(theta*) = 0``.
    To first order in the parameters ``(d3, d4, r2, r3)`` (``theta*`` moves,
    but ``F' = 0`` there) the distance to that surface is ``|F(theta*)| /
    |grad F(theta*)|``, the gradient taken in the parameters; the smallest over
    the critical points is returned, comparable with
    :data:`~cuspidal.base.tolerances.DEGENERACY_TOL` as the distances of
    :mod:`cuspidal.singular.surfaces` are.  ``inf`` when ``F`` has no critical point.
    """
    return fold_merge_normal(m)[0]


def fold_merge_normal(m: Manipulator) -> tuple[float, np.ndarray | None]:
    """:func:`fold_gap` and the unit normal of the fold-merge surface there.

    Returns ``(gap, n)``: ``n`` is the unit gradient of ``F(theta*)`` in the
    parameters ``(d3, d4, r2, r3)`` at the critical point ``theta*`` of
    :func:`fold_gap` (so ``F(theta*)`` grows along ``n``, to first order), or
    None when ``F`` has no critical point (``gap = inf``).
    """
    _require_offset(m)
    crit = trig_roots(_fold_derivative, m, 4)
    if len(crit) == 0:
        return float("inf"), None
    c3, s3, A, _, D = _parts(m, crit)
    W2 = A * A + m.r3 * m.r3
    F = W2 * D * D - A * A * s3 * s3
    grad = np.stack([
        2 * A * D * D + 2 * W2 * D * s3 - 2 * A * s3 * s3,   # d/d d3
        2 * A * c3 * D * D - 2 * A * c3 * s3 * s3,           # d/d d4
        -2 * W2 * D * c3,                                    # d/d r2
        2 * m.r3 * D * D,                                    # d/d r3
    ])
    norm = np.linalg.norm(grad, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        dist = np.where(norm > 0, np.abs(F) / norm, np.inf)
    k = int(np.argmin(dist))
    if not np.isfinite(dist[k]):
        return float("inf"), None
    return float(dist[k]), grad[:, k] / norm[k]


def _fold_derivative(m: Manipulator, th3):
    c3, s3, A, _, D = _parts(m, th3)
    dA = -m.d4 * s3
    dD = m.d3 * c3 + m.r2 * s3
    W2 = A * A + m.r3 * m.r3
    return 2 * A * dA * D * D + 2 * W2 * D * dD - 2 * A * dA * s3 * s3 - 2 * A * A * s3 * c3


def breakpoints(m: Manipulator) -> list[np.ndarray]:
    """Per arc of :func:`arcs`, the sorted ``theta3`` where ``|z|`` may turn, ends included
    (:func:`cuspidal.singular.offset.arc_breakpoints`: exact roots)."""
    _require_offset(m)
    return arc_breakpoints(m)


def monotone_pieces(m: Manipulator) -> list[tuple[int, float, float, float, float]]:
    """Pieces ``(arc, a, b, za, zb)`` between consecutive :func:`breakpoints`.

    Checks that ``|z|`` is monotone on every piece at
    :data:`~cuspidal.base.tolerances.OFFSET_MONOTONE_CHECKS` interior points.

    Raises
    ------
    ValueError
        If ``r3 == 0``.
    RuntimeError
        If ``|z|`` is not monotone on a piece (a turning point of the height
        was missed: the manipulator is very near a degenerate one).
    """
    _require_offset(m)
    return list(_cached_pieces(m))


@lru_cache(maxsize=1024)
def _cached_pieces(m: Manipulator) -> tuple:
    out = []
    for k, bp in enumerate(breakpoints(m)):
        _, zb = section_point(m, bp)
        zb[0] = zb[-1] = 0.0  # the ends are folds, on z = 0 exactly (sqrt(F) makes 1e-7 of rounding)
        for i in range(len(bp) - 1):
            a, b = float(bp[i]), float(bp[i + 1])
            if b - a <= PIECE_MIN_LENGTH:
                continue
            ts = np.linspace(a, b, OFFSET_MONOTONE_CHECKS + 2)
            zs = section_point(m, ts)[1]
            dz = np.diff(zs)
            tol = OFFSET_FOLD_VALUE_TOL * max(1.0, float(np.max(zs)))
            if np.any(dz > tol) and np.any(dz < -tol):
                raise RuntimeError(f"|z| is not monotone on a critical-curve piece of {m} "
                                   f"(theta3 in [{a:.6g}, {b:.6g}]): a turning point was missed")
            out.append((k, a, b, float(zb[i]), float(zb[i + 1])))
    return tuple(out)


def _rho_at(m: Manipulator, a, b, inc, level) -> np.ndarray:
    """``rho`` where pieces (arrays ``a, b, inc``) meet ``|z| = level`` (vectorised bisection)."""
    lo, hi = np.array(a, dtype=float), np.array(b, dtype=float)
    lev2 = np.asarray(level, dtype=float) ** 2
    d3, d4, r2, r32 = m.d3, m.d4, m.r2, m.r3 * m.r3
    # in place (no temporaries: the grid of levels makes long arrays), the
    # operations of  mid = (lo + hi) / 2,  A = d3 + d4 c3,  D = d3 s3 - r2 c3,
    # below = (A^2 + r3^2) D^2 - A^2 s3 s3 < level^2 D^2  (z^2 = F / D^2 < level^2)
    mid, c3, s3, A, D, t, u = (np.empty_like(lo) for _ in range(7))
    right = np.empty(lo.shape, dtype=bool)
    for _ in range(CROSS_BISECTIONS):
        np.multiply(np.add(lo, hi, out=mid), 0.5, out=mid)
        np.cos(mid, out=c3)
        np.sin(mid, out=s3)
        np.add(np.multiply(c3, d4, out=A), d3, out=A)
        np.subtract(np.multiply(s3, d3, out=D), np.multiply(c3, r2, out=t), out=D)
        np.multiply(A, A, out=A)  # A^2
        np.multiply(D, D, out=D)  # D^2
        np.multiply(np.add(A, r32, out=t), D, out=t)
        np.subtract(t, np.multiply(np.multiply(A, s3, out=u), s3, out=u), out=t)
        np.equal(np.less(t, np.multiply(D, lev2, out=u), out=right), inc, out=right)
        np.copyto(lo, mid, where=right)
        np.copyto(hi, mid, where=np.logical_not(right, out=right))
    # ``lo, hi`` are (nearly) adjacent doubles.  Where a piece is steep in
    # theta3 (near a fold with small D: |d(rho, z)/d theta3| of 1e3 and more)
    # one ulp of theta3 moves rho by 1e-13, so rho is interpolated linearly in
    # z between the two ends of the bracket rather than read at its middle.
    n = len(lo)
    r, z = section_point(m, np.concatenate([lo, hi, 0.5 * (lo + hi)]))  # one pass for the three
    rl, rh, rmid = r[:n], r[n:2 * n], r[2 * n:]
    dz = z[n:2 * n] - z[:n]
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.clip((np.asarray(level, dtype=float) - z[:n]) / dz, 0.0, 1.0)
    return np.where(dz != 0.0, rl + w * (rh - rl), rmid)


def crossing_levels(m: Manipulator, pieces=None) -> list[float]:
    """Levels ``z`` where two pieces of :func:`monotone_pieces` cross (the nodes):
    the second column of :func:`piece_crossings`."""
    return [float(v) for v in piece_crossings(m, pieces)[:, 1]]


def piece_crossings(m: Manipulator, pieces=None) -> np.ndarray:
    """Points ``(rho, z)``, ``z >= 0``, where two pieces of :func:`monotone_pieces` cross.

    Without ``pieces`` (those of :func:`monotone_pieces`) the result is cached
    per manipulator (read-only array): the sweep and the degeneracy check
    both need it.
    """
    if pieces is None:
        _require_offset(m)
        return _cached_crossings(m)
    return _crossings(m, pieces)


@lru_cache(maxsize=1024)
def _cached_crossings(m: Manipulator) -> np.ndarray:
    out = _crossings(m, None)
    out.setflags(write=False)
    return out


def _crossings(m: Manipulator, pieces) -> np.ndarray:
    """:func:`piece_crossings` computed.

    Every piece's ``rho`` is found on a grid of
    :data:`~cuspidal.base.tolerances.OFFSET_CROSSING_GRID` levels over the section's
    height and at the ends of each pair's common range; a change of the sign
    of the difference of two pieces' ``rho`` between consecutive levels is one
    crossing, located by bisection in ``z``.  (Two crossings of one pair
    between two grid levels, a near-tangency, are not seen here; the sweep's
    own check of the order inside each slab is the last safety net.)  Used by
    :func:`cuspidal.workspace.regions.workspace_regions` as extra event levels, so that
    the sweep does not depend on the node computation alone.
    """
    _require_offset(m)
    ps = monotone_pieces(m) if pieces is None else [tuple(p) for p in pieces]
    none = np.empty((0, 2))
    if len(ps) < 2:
        return none
    P = np.array([p[1:] for p in ps], dtype=float)  # a, b, za, zb
    zlo, zhi = np.minimum(P[:, 2], P[:, 3]), np.maximum(P[:, 2], P[:, 3])
    inc = P[:, 3] >= P[:, 2]
    grid = np.linspace(0.0, float(zhi.max()), OFFSET_CROSSING_GRID)
    V = np.unique(np.concatenate([grid, zlo, zhi]))
    n = len(ps)
    inside = (V[None, :] >= zlo[:, None]) & (V[None, :] <= zhi[:, None])
    ip, K = np.nonzero(inside)
    rho = np.full(inside.shape, np.nan)
    rho[ip, K] = _rho_at(m, P[ip, 0], P[ip, 1], inc[ip], V[K])
    scale = max(1.0, float(np.nanmax(np.abs(rho))))
    brackets = []
    for i in range(n):
        for j in range(i + 1, n):
            both = np.flatnonzero(inside[i] & inside[j])
            if len(both) < 2:
                continue
            d = rho[i, both] - rho[j, both]
            s = np.where(np.abs(d) <= LEVEL_TOL * scale, 0.0, np.sign(d))
            idx = np.flatnonzero(s != 0)
            sv = s[idx]
            for c in np.flatnonzero(sv[:-1] != sv[1:]):  # consecutive nonzero signs that differ
                u, v = idx[c], idx[c + 1]
                brackets.append((i, j, V[both[u]], V[both[v]], d[u], d[v]))
    if not brackets:
        return none
    bi = np.array([b[0] for b in brackets])
    bj = np.array([b[1] for b in brackets])
    lo, hi, flo, fhi = (np.array([b[k] for b in brackets], dtype=float) for k in (2, 3, 4, 5))

    both = np.concatenate([bi, bj])
    nb = len(bi)

    def f(z):  # the two pieces of every bracket in one bisection
        r = _rho_at(m, P[both, 0], P[both, 1], inc[both], np.concatenate([z, z]))
        return r[:nb] - r[nb:]

    # the Illinois variant of regula falsi: superlinear, the bracket kept
    side = np.zeros(len(lo), dtype=int)
    for _ in range(OFFSET_CROSSING_ITERATIONS):
        with np.errstate(divide="ignore", invalid="ignore"):
            x = hi - fhi * (hi - lo) / (fhi - flo)
        bad = ~np.isfinite(x) | (x <= np.minimum(lo, hi)) | (x >= np.maximum(lo, hi))
        x = np.where(bad, 0.5 * (lo + hi), x)
        fx = f(x)
        left = np.sign(fx) == np.sign(flo)  # the root is in (x, hi)
        flo_new = np.where(left, fx, flo)
        fhi_new = np.where(left, fhi, fx)
        # Illinois: halve the value of the end kept twice in a row
        fhi_new = np.where(left & (side == 1), 0.5 * fhi_new, fhi_new)
        flo_new = np.where(~left & (side == -1), 0.5 * flo_new, flo_new)
        side = np.where(left, 1, -1)
        lo, hi = np.where(left, x, lo), np.where(left, hi, x)
        flo, fhi = flo_new, fhi_new
        if np.all(np.abs(hi - lo) <= LEVEL_TOL * max(1.0, float(zhi.max())) * 1e-2):
            break
    z = 0.5 * (lo + hi)
    r = _rho_at(m, P[bi, 0], P[bi, 1], inc[bi], z)
    out = np.column_stack([r, z])
    return out[np.lexsort((out[:, 0], out[:, 1]))]
