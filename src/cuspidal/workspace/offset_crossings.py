"""The crossings of the pieces of the critical curves with an offset ``r3 != 0``.

Two pieces of :func:`cuspidal.workspace.offset_pieces.monotone_pieces` cross at
the nodes of the critical curves (and at crossings the node equations miss
next to a degenerate manipulator); :func:`crossing_levels` gives their heights,
which the region sweep of :mod:`cuspidal.workspace.regions` adds to its
levels, so that the sweep does not depend on the node computation alone.
``rho`` of a piece at a height is found by a vectorised bisection in
``theta3`` on ``z^2 D^2 = F`` (:func:`cuspidal.workspace.offset_pieces.fold_function`).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from cuspidal.base.tolerances import (
    CROSS_BISECTIONS,
    LEVEL_TOL,
    OFFSET_CROSSING_GRID,
    OFFSET_CROSSING_ITERATIONS,
)
from cuspidal.model.kinematics import Manipulator
from cuspidal.workspace.offset_pieces import monotone_pieces, require_offset, section_point

__all__ = ["crossing_levels", "piece_crossings"]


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
    the second column of :func:`piece_crossings`.

    >>> from cuspidal.workspace.offset_pieces import monotone_pieces
    >>> m = Manipulator(2.0, 1.5, 1.0, r3=0.3)
    >>> levels = crossing_levels(m)
    >>> all(v >= 0 for v in levels)
    True
    """
    return [float(v) for v in piece_crossings(m, pieces)[:, 1]]


def piece_crossings(m: Manipulator, pieces=None) -> np.ndarray:
    """Points ``(rho, z)``, ``z >= 0``, where two pieces of :func:`monotone_pieces` cross.

    Without ``pieces`` (those of :func:`monotone_pieces`) the result is cached
    per manipulator (read-only array): the sweep and the degeneracy check
    both need it.
    """
    if pieces is None:
        require_offset(m)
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
    require_offset(m)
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
