"""Independent brute-force routes used by the tests (forward kinematics only)."""
from __future__ import annotations

import numpy as np


def torus_image(m, n: int):
    """Images (rho, z) of an (n+1) x (n+1) grid of the torus (theta2, theta3).

    A general 3R (``m.is_general``): ``m.fk`` with ``theta1 = 0``.

    With an offset ``r3`` the forward kinematics of the modified-DH chain with
    ``theta1 = 0``: the end point in frame 2 is ``(A, -r3, d4 s3)``, so
    ``x = 1 + A c2 + r3 s2``, ``y = B``, ``z = -A s2 + r3 c2``.
    """
    th = np.linspace(-np.pi, np.pi, n + 1)
    t2, t3 = np.meshgrid(th, th, indexing="ij")
    if getattr(m, "is_general", False):  # any 3R: the forward kinematics of the DH product
        p = m.fk(np.stack([np.zeros_like(t2), t2, t3], axis=-1))
        return np.stack([np.hypot(p[..., 0], p[..., 1]), p[..., 2]], axis=-1)
    A = m.d3 + m.d4 * np.cos(t3)
    B = m.r2 + m.d4 * np.sin(t3)
    r3 = getattr(m, "r3", 0.0)
    if r3 == 0.0:
        return np.stack([np.hypot(1.0 + A * np.cos(t2), B), -A * np.sin(t2)], axis=-1)
    x = 1.0 + A * np.cos(t2) + r3 * np.sin(t2)
    return np.stack([np.hypot(x, B), -A * np.sin(t2) + r3 * np.cos(t2)], axis=-1)


def preimage_count(m, points, n: int = 1500) -> np.ndarray:
    """Number of IK solutions at section points, from forward kinematics alone.

    Counts the triangles of a fine mesh of the torus whose image contains the
    point (each solution of a generic point lies in exactly one triangle).
    From ``BUCKETS_FROM`` points on, each point is tested only against the
    triangles whose bounding box (widened by a relative 1e-9) contains it,
    found in a grid of buckets built once (a triangle outside that box cannot
    contain the point; the same counts, cheaper for many points).
    """
    P = torus_image(m, n)
    a = P[:-1, :-1].reshape(-1, 2)
    b = P[1:, :-1].reshape(-1, 2)
    c = P[1:, 1:].reshape(-1, 2)
    d = P[:-1, 1:].reshape(-1, 2)
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    if len(pts) < BUCKETS_FROM:
        return _preimage_count_all(a, b, c, d, pts)
    out = np.zeros(len(pts), dtype=int)
    for p0, p1, p2 in ((a, b, c), (a, c, d)):
        v0, v1 = p1 - p0, p2 - p0
        den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
        for k, cand in enumerate(_bucket_candidates(p0, p1, p2, pts)):
            q = pts[k]
            v2 = q - p0[cand]
            dd, w0, w1 = den[cand], v0[cand], v1[cand]
            with np.errstate(all="ignore"):
                u = (v2[:, 0] * w1[:, 1] - w1[:, 0] * v2[:, 1]) / dd
                w = (w0[:, 0] * v2[:, 1] - v2[:, 0] * w0[:, 1]) / dd
                inside = (u >= 0) & (w >= 0) & (u + w < 1) & (dd != 0)
            out[k] += int(np.sum(inside))
    return out


#: from this many points on, preimage_count builds the bucket index (building
#: it costs about as much as testing 20-30 points against every triangle)
BUCKETS_FROM = 40


def _preimage_count_all(a, b, c, d, pts) -> np.ndarray:
    """Every point against every triangle of the mesh."""
    out = []
    for q in pts:
        cnt = 0
        for p0, p1, p2 in ((a, b, c), (a, c, d)):
            v0, v1, v2 = p1 - p0, p2 - p0, q - p0
            den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
            with np.errstate(all="ignore"):
                u = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / den
                w = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / den
                inside = (u >= 0) & (w >= 0) & (u + w < 1) & (den != 0)
            cnt += int(np.sum(inside))
        out.append(cnt)
    return np.array(out, dtype=int)


def _bucket_candidates(p0, p1, p2, pts, cells: int = 256, span: int = 3):
    """For every point of ``pts``, the indices of the triangles ``(p0, p1, p2)``
    whose widened bounding box contains it (a superset is fine: the caller
    tests each candidate)."""
    lo = np.minimum(np.minimum(p0, p1), p2)
    hi = np.maximum(np.maximum(p0, p1), p2)
    pad = 1e-9 * (1.0 + np.maximum(np.abs(lo), np.abs(hi)))
    lo, hi = lo - pad, hi + pad
    x0, y0 = lo.min(axis=0)
    hx, hy = (hi.max(axis=0) - (x0, y0)) / cells
    i0 = np.floor((lo - (x0, y0)) / (hx, hy)).astype(np.int64)
    i1 = np.minimum(np.floor((hi - (x0, y0)) / (hx, hy)).astype(np.int64), cells - 1)
    big = np.flatnonzero(np.any(i1 - i0 >= span, axis=1))  # tested against every point
    keys, tris = [], []
    for dx in range(span):
        for dy in range(span):
            ok = (i0[:, 0] + dx <= i1[:, 0]) & (i0[:, 1] + dy <= i1[:, 1]) & np.all(i1 - i0 < span, axis=1)
            t = np.flatnonzero(ok)
            keys.append((i0[t, 0] + dx) * cells + i0[t, 1] + dy)
            tris.append(t)
    keys, tris = np.concatenate(keys), np.concatenate(tris)
    order = np.argsort(keys, kind="stable")
    keys, tris = keys[order], tris[order]
    for q in pts:
        iq = np.floor((q - (x0, y0)) / (hx, hy))
        if np.all((iq >= 0) & (iq < cells)):
            key = int(iq[0]) * cells + int(iq[1])
            small = tris[np.searchsorted(keys, key, "left"):np.searchsorted(keys, key, "right")]
        else:
            small = tris[:0]
        cand = np.concatenate([small, big])
        yield cand[np.all((lo[cand] <= q) & (q <= hi[cand]), axis=1)]


def curve_self_intersections(curves) -> int:
    """Number of crossings between non-adjacent segments of closed polylines.

    Every pair of segments whose bounding boxes meet (two segments that cross
    lie in both boxes) is tested once, as the pair ``(s, t)`` with ``s < t``.
    """
    segs = []
    for k, c in enumerate(curves):
        for i in range(len(c) - 1):
            segs.append((k, i, c[i], c[i + 1]))
    P0 = np.array([s[2] for s in segs])
    P1 = np.array([s[3] for s in segs])
    K = np.array([s[0] for s in segs])
    idx = np.array([s[1] for s in segs])
    npts = np.array([len(c) - 1 for c in curves])[K]
    lo, hi = np.minimum(P0, P1), np.maximum(P0, P1)
    # candidate pairs: in the order of the boxes' left ends, every box j after
    # box i whose left end is not beyond the right end of box i
    order = np.argsort(lo[:, 0], kind="stable")
    left = lo[order, 0]
    end = np.searchsorted(left, hi[order, 0], side="right")
    start = np.arange(len(order)) + 1
    size = np.maximum(end - start, 0)
    i = np.repeat(np.arange(len(order)), size)
    j = np.arange(size.sum()) - np.repeat(np.cumsum(size) - size, size) + np.repeat(start, size)
    a, b = order[i], order[j]
    meet = (lo[a, 1] <= hi[b, 1]) & (lo[b, 1] <= hi[a, 1]) & (lo[b, 0] <= hi[a, 0])
    s, t = np.minimum(a, b)[meet], np.maximum(a, b)[meet]
    p, r = P0[s], P1[s] - P0[s]
    q, sv = P0[t], P1[t] - P0[t]
    den = r[:, 0] * sv[:, 1] - r[:, 1] * sv[:, 0]
    qp = q - p
    with np.errstate(all="ignore"):
        tt = (qp[:, 0] * sv[:, 1] - qp[:, 1] * sv[:, 0]) / den
        u = (qp[:, 0] * r[:, 1] - qp[:, 1] * r[:, 0]) / den
    hit = (tt > 0) & (tt < 1) & (u > 0) & (u < 1) & (den != 0)
    gap = np.abs(idx[t] - idx[s])
    adj = (K[t] == K[s]) & ((gap <= 1) | (gap >= npts[s] - 1))
    return int(np.sum(hit & ~adj))


def turns_of_critical_curves(m, n=40001):
    """Cusps found without the sextic: the critical curve reverses direction
    while its speed drops to (nearly) zero.  The speed test tells a cusp from
    the corner that ``rho = |.|`` makes where a curve passes near the z axis.
    """
    th2 = np.linspace(-np.pi, np.pi, n)
    total = 0
    for k in (0, 1):
        # the F2 curve theta3 = atan2(r2 c2, 1 + d3 c2) + k pi and its image
        c2 = np.cos(th2)
        th3 = np.arctan2(m.r2 * c2, 1.0 + m.d3 * c2) + k * np.pi
        A = m.d3 + m.d4 * np.cos(th3)
        B = m.r2 + m.d4 * np.sin(th3)
        rho, z = np.hypot(1.0 + A * c2, B), -A * np.sin(th2)
        v = np.diff(np.column_stack([rho, z]), axis=0)
        speed = np.linalg.norm(v, axis=1)
        v = v / speed[:, None]
        cosang = np.sum(v[1:] * v[:-1], axis=1)
        slow = np.minimum(speed[1:], speed[:-1]) < 0.05 * np.median(speed)
        total += int(np.sum((cosang < -0.5) & slow))
    return total


# ---------------------------------------------------------------------------
# studies (cellsweep, atlas): closed-form oracles, moved out of the library
# ---------------------------------------------------------------------------
def n_crossings_predicted(d3, d4, r2) -> int:
    """Number of crossing points of ``F1`` and ``F2`` from closed-form conditions.

    With ``S = sqrt(d4^2 - d3^2)`` (``d4 > d3``) the line ``sin a > 0`` meets
    ``F2`` iff ``S (1 - d3) <= d3 r2`` and the line ``sin a < 0`` iff
    ``S <= d3 |S - r2|``; each meeting is two crossing points (0 for
    ``d4 <= d3``).
    """
    import math

    if d4 <= d3:
        return 0
    S = math.sqrt(d4 * d4 - d3 * d3)
    n = 2 if S * (1.0 - d3) <= d3 * r2 else 0
    n += 2 if S <= d3 * abs(S - r2) else 0
    return n


def genericity_closed_form(d3, d4, r2) -> np.ndarray:
    """Genericity from a closed-form condition (vectorised).

    ``det J`` vanishes on the lines ``F1 = d3 + d4 c3 = 0`` (only if
    ``d4 > d3``: ``c3 = -d3/d4``, ``s3 = +-S``, ``S = sqrt(1 - d3^2/d4^2)``)
    and on ``F2 = s3 + c2 (d3 s3 - r2 c3) = 0``.  A line meets ``F2`` where
    ``c2 = -s3 / (d3 s3 - r2 c3)`` has a solution, i.e. where
    ``|s3| <= |d3 s3 - r2 c3|``; the manipulator is generic iff neither line
    does, and ``d4 != d3`` (double line).
    """
    d3, r2, d4 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, r2, d4)))
    has_lines = d4 > d3
    with np.errstate(invalid="ignore"):
        S = np.sqrt(np.where(has_lines, 1.0 - (d3 / d4) ** 2, 0.0))
    c3 = -d3 / d4
    cross = np.zeros(d3.shape, dtype=bool)
    for s3 in (S, -S):
        cross |= has_lines & (np.abs(s3) <= np.abs(d3 * s3 - r2 * c3))
    return ~cross & (d4 != d3)


def theta3_scan_count(d3, d4, r2, rho, z, n: int = 400_001) -> int:
    """Number of IK solutions at the section point ``(rho, z)`` by a scan of ``theta3``.

    For each ``theta3``, ``sin theta2 = -z / A`` (both branches of
    ``cos theta2``), then ``rho^2 = (1 + A cos theta2)^2 + B^2`` (equation (2)
    of the paper, ``A = d3 + d4 cos theta3``, ``B = r2 + d4 sin theta3``);
    every sign change of the residual is one solution.
    """
    t3 = np.linspace(-np.pi, np.pi, n)
    A, B = d3 + d4 * np.cos(t3), r2 + d4 * np.sin(t3)
    s2 = -z / A
    inside = np.abs(s2) <= 1
    total = 0
    for sgn in (1, -1):
        c2 = sgn * np.sqrt(np.clip(1 - s2**2, 0, None))
        g = np.where(inside, (1 + A * c2) ** 2 + B**2 - rho**2, np.nan)
        total += int(np.sum(np.sign(g[:-1]) * np.sign(g[1:]) < 0))
    return total


def critical_curve_reversals(m, n: int = 2_000_001) -> int:
    """Number of cusps of the critical curves, as reversals of their tangent.

    Follows both images of the ``F2`` curves in the section over ``n`` steps of
    ``theta2`` and counts the points where the direction turns back, away from
    the axis ``rho = 0`` (where ``rho = |.|`` folds the curve).
    """
    from cuspidal.singular.family import arc_point

    th2 = np.linspace(-np.pi, np.pi, n)
    total = 0
    for b in (0, 1):
        rho, z, _ = arc_point(m, th2, b)
        v = np.stack([np.diff(rho), np.diff(z)], 1)
        rev = np.flatnonzero(np.sum(v[1:] * v[:-1], 1) < 0) + 1
        total += int(np.sum(rho[rev] > 1e-3 * rho.max()))
    return total


def mp_count_cusps(d3, d4, r2, dps: int = 80) -> int:
    """Number of cusps in the section, by mpmath at ``dps`` digits.

    The sextic of the cusps (its coefficients recomputed here from the exact
    rationals of the float inputs), its roots by :func:`mpmath.polyroots`, and
    the admissibility of each real root (``|cos theta2| < 1``, ``z^2 > 0``)
    evaluated at that precision; the root ``t = inf`` where the leading
    coefficient is exactly zero.  Independent of the Sturm chains of
    :func:`cuspidal.count_cusps`.
    """
    from fractions import Fraction

    import mpmath as mp

    with mp.workdps(dps):
        d3, d4, r2 = (mp.mpf(Fraction(float(v)).numerator) / Fraction(float(v)).denominator
                      for v in (d3, d4, r2))
        r22 = r2 * r2
        c = [r2 * (d4 * (r22 + 1) - d3), 6 * d3 * d4 * r22,
             12 * d3 * d3 * d4 * r2 - 3 * d3 * r2 - 3 * d4 * r2 * r22 - 3 * d4 * r2,
             8 * d3**3 * d4 - 12 * d3 * d4 * r22 - 8 * d3 * d4,
             -12 * d3 * d3 * d4 * r2 - 3 * d3 * r2 + 3 * d4 * r2 * r22 + 3 * d4 * r2,
             6 * d3 * d4 * r22, -r2 * (d3 + d4 * r22 + d4)]
        ts = []
        if c[0] == 0:
            ts.append(None)
            c = c[1:]
        for r in mp.polyroots(c, maxsteps=500, extraprec=4 * dps):
            if abs(mp.im(r)) <= mp.mpf(10) ** (-dps // 2) * (1 + abs(r)):
                ts.append(mp.re(r))
        n = 0
        for t in ts:
            s3, c3 = (mp.mpf(0), mp.mpf(-1)) if t is None else (2 * t / (1 + t * t),
                                                                 (1 - t * t) / (1 + t * t))
            D = d3 * s3 - r2 * c3
            if D == 0:
                continue
            c2 = -s3 / D
            A = d3 + d4 * c3
            if abs(c2) < 1 and A * A * (1 - c2 * c2) > 0:
                n += 1
        return 2 * n


# ---------------------------------------------------------------------------
# the offset r3 != 0
# ---------------------------------------------------------------------------
def offset_cusp_reversals(m, n: int = 400_001, t3=None) -> int:
    """Number of cusps of the critical curves of ``m`` (``r3 != 0``), as reversals.

    Scans ``theta3``; where ``det J = d4 (A s3 + (A c2 + r3 s2) D)`` can vanish
    (``|A s3| <= W |D|``, ``W = sqrt(A^2 + r3^2)``) the singular point with
    ``A c2 + r3 s2 = -A s3 / D`` and ``-A s2 + r3 c2 >= 0`` is taken (solved as a
    2x2 rotation, independently of :mod:`cuspidal.singular.offset`), mapped by the
    forward kinematics with ``theta1 = 0``, and the reversals of the image's
    direction along each run are counted (away from ``rho = 0``); twice that
    (the mirror half ``z < 0``).  ``t3``: the increasing scan of ``[-pi, pi]``
    itself, if given (``n`` is then its length).
    """
    t3 = np.linspace(-np.pi, np.pi, n) if t3 is None else np.asarray(t3, dtype=float)
    n = len(t3)
    c3, s3 = np.cos(t3), np.sin(t3)
    A, B = m.d3 + m.d4 * c3, m.r2 + m.d4 * s3
    D = m.d3 * s3 - m.r2 * c3
    return _reversals_of(m, c3, s3, A, B, D)


def offset_cusp_reversals_near_line(m, delta) -> int:
    """:func:`offset_cusp_reversals` on the scan ``theta3 = theta3* + delta``
    (``delta`` increasing from ``-pi`` to ``pi``: the whole circle), ``theta3*`` where ``A = D = 0`` on
    ``d4^2 = d3^2 + r2^2`` (``cos = -d3/h``, ``sin = -r2/h``, ``h = hypot(d3, r2)``).

    ``A``, ``D`` are written in ``delta`` without cancellation,
    ``A = d3 ((h - d4)/h + 2 (d4/h) sin^2(delta/2)) + (d4 r2/h) sin delta`` and
    ``D = -h sin delta``, so that next to A_0, where both are as small as the
    distance to it, the image keeps its digits (the plain scan turns into
    rounding noise there).
    """
    d = np.asarray(delta, dtype=float)
    h = float(np.hypot(m.d3, m.r2))
    sd, cd, hav = np.sin(d), np.cos(d), 2.0 * np.sin(0.5 * d) ** 2
    c3 = (-m.d3 * cd + m.r2 * sd) / h
    s3 = -(m.r2 * cd + m.d3 * sd) / h
    A = m.d3 * ((h - m.d4) / h + (m.d4 / h) * hav) + (m.d4 * m.r2 / h) * sd
    D = -h * sd
    return _reversals_of(m, c3, s3, A, m.r2 + m.d4 * s3, D)


def offset_cusp_reversals_shifted(m, n: int = 400_001, graded: int = 200_000) -> int:
    """:func:`offset_cusp_reversals` in the coordinates ``(R0, Z0) = (R - r3^2, z^2 - r3^2)``
    of the quartic of ``r3 = 0`` (the offset's quartic at ``(R, Z)`` is the
    family's at ``(R0, Z0)``): on the singular set ``z^2 = r3^2 + A^2 (1 - s3^2 / D^2)``
    and ``rho^2 = (1 - A s3 / D)^2 + B^2``, so ``Z0 = A^2 (1 - s3^2 / D^2)`` and
    ``R0 = rho^2 + Z0`` do not contain ``r3`` (only the domain ``Z0 >= -r3^2`` does):
    no cancellation of ``z^2 - r3^2`` at large ``|r3|``, where the section is a
    shell of radius ``|r3|``.  The scan is in ``delta = theta3 - theta_D``
    (``D = h sin delta``, ``h = hypot(d3, r2)``, without cancellation next to
    ``D = 0``, where large ``|r3|`` reveals the curve over a very narrow
    ``theta3``-interval), uniform (``n``) and graded from ``1e-14`` towards both
    zeros of ``D`` (``graded`` each side).  ``(rho, z) -> (R0, Z0)`` is a
    diffeomorphism of the open quarter plane, so the reversals away from
    ``rho = 0`` (``rho^2 > 1e-6 (1 + d3 + d4 + r2)^2``, not relative to the
    largest ``rho``, about ``|r3|``) are the cusps; twice that (the mirror half)."""
    h = float(np.hypot(m.d3, m.r2))
    cD, sD = m.d3 / h, m.r2 / h
    off = np.geomspace(1e-14, 0.5, graded)
    e = np.unique(np.concatenate([np.linspace(-np.pi / 2, np.pi / 2, n // 2), -off, off]))
    # delta = e (near 0) then delta = pi + e (near pi): the whole circle, in order
    # (pi - pi/2 is the last point of the first half: not repeated)
    sd = np.concatenate([np.sin(e), -np.sin(e[1:])])
    cd = np.concatenate([np.cos(e), -np.cos(e[1:])])
    c3, s3 = cD * cd - sD * sd, sD * cd + cD * sd
    A, B = m.d3 + m.d4 * c3, m.r2 + m.d4 * s3
    D = h * sd
    with np.errstate(divide="ignore", invalid="ignore"):
        q = s3 / D
        Z0 = A * A * (1.0 - q * q)
        rho2 = (1.0 - A * q) ** 2 + B * B
    ok = np.isfinite(Z0) & (Z0 >= -m.r3 * m.r3)
    R0 = rho2 + Z0
    n = len(sd)
    total = 0
    idx = np.flatnonzero(ok)
    runs = np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
    if len(runs) > 1 and runs[0][0] == 0 and runs[-1][-1] == n - 1:
        runs = [np.concatenate([runs[-1], runs[0][1:]])] + runs[1:-1]
    for r in runs:
        if len(r) < 3:
            continue
        vel = np.stack([np.diff(R0[r]), np.diff(Z0[r])], 1)
        rev = np.flatnonzero(np.sum(vel[1:] * vel[:-1], 1) < 0) + 1
        # away from rho = 0 on the scale of the arm without r3 (the shell's radius is |r3|)
        total += int(np.sum(rho2[r][rev] > 1e-6 * (1.0 + m.d3 + m.d4 + m.r2) ** 2))
    return 2 * total


def _reversals_of(m, c3, s3, A, B, D) -> int:
    """The reversals of the upper-half critical image over a scan given by its trigonometry."""
    n = len(c3)
    W2 = A * A + m.r3 * m.r3
    with np.errstate(divide="ignore", invalid="ignore"):
        u = -A * s3 / D  # = A c2 + r3 s2 on the singular set
    ok = np.isfinite(u) & (u * u <= W2)
    v = np.sqrt(np.clip(W2 - u * u, 0.0, None))  # = -A s2 + r3 c2 >= 0 (upper half)
    # (c2, s2) from A c2 + r3 s2 = u, r3 c2 - A s2 = v
    c2 = (A * u + m.r3 * v) / W2
    s2 = (m.r3 * u - A * v) / W2
    x = 1.0 + A * c2 + m.r3 * s2
    rho, z = np.hypot(x, B), -A * s2 + m.r3 * c2
    total = 0
    idx = np.flatnonzero(ok)
    runs = np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
    if len(runs) > 1 and runs[0][0] == 0 and runs[-1][-1] == n - 1:  # the run through the ends
        runs = [np.concatenate([runs[-1], runs[0][1:]])] + runs[1:-1]
    for r in runs:
        if len(r) < 3:
            continue
        vel = np.stack([np.diff(rho[r]), np.diff(z[r])], 1)
        rev = np.flatnonzero(np.sum(vel[1:] * vel[:-1], 1) < 0) + 1
        total += int(np.sum(rho[r][rev] > 1e-3 * rho[ok].max()))
    return 2 * total


def mp_count_ik(m, rho, z, dps: int = 60) -> int:
    """Number of IK solutions at the section point ``(rho, z)``, by mpmath.

    From the forward kinematics alone, not the library's quartic: with ``A =
    d3 + d4 cos theta3``, ``B = r2 + d4 sin theta3``, ``z = -A sin theta2`` and
    ``rho^2 = (1 + A cos theta2)^2 + B^2`` give ``2 A cos theta2 = rho^2 + z^2
    - 1 - A^2 - B^2``, and squaring, ``g = (rho^2 + z^2 - 1 - A^2 - B^2)^2 -
    4 (A^2 - z^2) = 0``: one solution per distinct root ``theta3``.  With an
    offset ``r3`` (``x = 1 + K``, ``K = A c2 + r3 s2``, ``z = -A s2 + r3 c2``,
    so ``K^2 + z^2 = A^2 + r3^2 =: W^2`` and ``rho^2 + z^2 = 1 + 2 K + W^2 +
    B^2``) the same with ``A^2`` replaced by ``W^2``, and ``(K, z)`` fixes
    ``theta2`` (``W > 0``).  In ``t =
    tan(theta3 / 2)``, ``(1 + t^2)^2 g`` is a quartic; its roots are found by
    :func:`mpmath.polyroots` at ``dps`` digits from the exact rationals of the
    float inputs (a double root counts once; ``theta3 = pi`` when the leading
    coefficient vanishes exactly).
    """
    from fractions import Fraction

    import mpmath as mp

    with mp.workdps(dps):
        d3, d4, r2, r3, rho, z = (mp.mpf(Fraction(float(v)).numerator) / Fraction(float(v)).denominator
                                  for v in (m.d3, m.d4, m.r2, getattr(m, "r3", 0.0), rho, z))

        def mul(p, q):
            out = [mp.mpf(0)] * (len(p) + len(q) - 1)
            for i, a in enumerate(p):
                for j, b in enumerate(q):
                    out[i + j] += a * b
            return out

        def add(*ps):
            n = max(len(p) for p in ps)
            out = [mp.mpf(0)] * n
            for p in ps:
                for i, a in enumerate(p):
                    out[i] += a
            return out

        def scale(p, c):
            return [c * a for a in p]

        # polynomials in t, lowest power first; w = 1 + t^2
        w = [mp.mpf(1), mp.mpf(0), mp.mpf(1)]
        Aw = add(scale(w, d3), scale([1, 0, -1], d4))          # A w
        W2w2 = add(mul(Aw, Aw), scale(mul(w, w), r3 * r3))     # (W w)^2 = (A w)^2 + r3^2 w^2
        Bw = add(scale(w, r2), [0, 2 * d4])                     # B w
        K = rho * rho + z * z - 1
        # (K w^2 - (W w)^2 - (B w)^2)^2 - 4 w^2 ((W w)^2 - z^2 w^2) = w^4 g
        inner = add(scale(mul(w, w), K), scale(W2w2, -1), scale(mul(Bw, Bw), -1))
        poly = add(mul(inner, inner), scale(mul(mul(w, w), add(W2w2, scale(mul(w, w), -z * z))), -4))
        # w^4 g has degree 8 and the factor w^2 (deg 4 after division): divide by w^2
        q = list(poly)
        for _ in range(2):  # synthetic division by 1 + t^2, highest power first
            hi = q[::-1]
            out = []
            for k in range(len(hi) - 2):
                c = hi[k]
                out.append(c)
                hi[k + 2] -= c
            q = out[::-1]
        coeffs = q[::-1]
        while coeffs and abs(coeffs[0]) == 0:
            coeffs = coeffs[1:]
        n_inf = 1 if len(coeffs) < 5 else 0
        roots = mp.polyroots(coeffs, maxsteps=800, extraprec=4 * dps) if len(coeffs) > 1 else []
        tol = mp.mpf(10) ** (-dps // 2)
        real = sorted(mp.re(r) for r in roots if abs(mp.im(r)) <= tol * (1 + abs(r)))
        distinct = [t for i, t in enumerate(real) if i == 0 or abs(t - real[i - 1]) > tol * (1 + abs(t))]
        return len(distinct) + n_inf


def _section_map(m, t2, t3):
    """``g = det D(R, z)/D(theta2, theta3)`` and ``h = grad g . k``, ``k`` in the kernel
    of ``D(R, z)`` (the image of the critical curve has a cusp where ``g = h = 0``)."""

    def g_of(a, b):
        th = np.stack([np.zeros_like(a), a, b], axis=-1)
        p, J = m.fk(th), m.jacobian(th)
        R2, R3 = 2 * np.sum(p * J[..., :, 1], -1), 2 * np.sum(p * J[..., :, 2], -1)
        return R2 * J[..., 2, 2] - R3 * J[..., 2, 1], R2, R3, J[..., 2, 1], J[..., 2, 2]

    e = 1e-6
    g, R2, R3, z2, z3 = g_of(t2, t3)
    g2 = (g_of(t2 + e, t3)[0] - g_of(t2 - e, t3)[0]) / (2 * e)
    g3 = (g_of(t2, t3 + e)[0] - g_of(t2, t3 - e)[0]) / (2 * e)
    # two kernel vectors of the singular 2x2 matrix; take the larger one
    k1, k2 = np.stack([R3, -R2], -1), np.stack([z3, -z2], -1)
    k2 = k2 * np.where(np.sum(k1 * k2, -1) < 0, -1.0, 1.0)[..., None]  # one orientation
    k = np.where((np.linalg.norm(k1, axis=-1) >= np.linalg.norm(k2, axis=-1))[..., None], k1, k2)
    k = k / np.linalg.norm(k, axis=-1, keepdims=True)
    return g, g2 * k[..., 0] + g3 * k[..., 1]


def cusps_by_tangency(m, n: int = 600) -> int:
    """The number of :func:`tangency_points`."""
    return len(tangency_points(m, n))


def tangency_points(m, n: int = 600) -> list:
    """Cusps of any 3R, numerically: singular configurations ``(theta2, theta3)`` where the
    kernel of the section map is tangent to the singular curve (``g = h = 0`` of
    :func:`_section_map`), found from the cells of an ``n x n`` grid where both change
    sign, polished by Newton and merged; only those with ``rho > 0``."""
    s = np.linspace(-np.pi, np.pi, n + 1)
    T2, T3 = np.meshgrid(s, s, indexing="ij")
    g, h = _section_map(m, T2, T3)

    def straddles(f):
        c = np.stack([f[:-1, :-1], f[1:, :-1], f[:-1, 1:], f[1:, 1:]])
        return (c.min(0) <= 0) & (c.max(0) >= 0)

    cells = np.argwhere(straddles(g) & straddles(h))
    found = []
    for i, j in cells:
        x = np.array([(s[i] + s[i + 1]) / 2, (s[j] + s[j + 1]) / 2])
        ok = False
        for _ in range(30):
            f = np.array(_section_map(m, x[0], x[1]), dtype=float)
            e = 1e-7
            Jn = np.column_stack([(np.array(_section_map(m, x[0] + e * d[0], x[1] + e * d[1]), dtype=float) - f) / e
                                  for d in np.eye(2)])
            try:
                step = np.linalg.solve(Jn, -f)
            except np.linalg.LinAlgError:
                break
            x = x + np.clip(step, -0.05, 0.05)
            if np.linalg.norm(step) < 1e-10:
                ok = True
                break
        # h carries finite-difference noise (~1e-9): a residual below 1e-7 is a root
        ok = ok or np.linalg.norm(np.array(_section_map(m, x[0], x[1]), dtype=float)) < 1e-7
        if not ok:
            continue
        x = np.angle(np.exp(1j * x))
        p = m.fk([0.0, x[0], x[1]])
        if np.hypot(p[0], p[1]) < 1e-9:
            continue
        if not any(np.abs(np.angle(np.exp(1j * (x - y)))).max() < 1e-6 for y in found):
            found.append(x)
    return found


def newton_count(m, rho: float, z: float, starts: int = 300, seed: int = 0) -> int:
    """Number of IK solutions at the section point ``(rho, z)`` by Newton's method on
    the forward kinematics alone, from ``starts`` seeded random configurations.

    Each start runs 60 full Newton steps on ``fk(theta) = (rho, 0, z)`` (steps
    capped at 0.5 rad); the converged configurations (residual < 1e-11) are
    wrapped and merged when within 1e-6: the distinct solutions found.
    """
    p = np.array([rho, 0.0, z])
    rng = np.random.default_rng(seed)
    th = rng.uniform(-np.pi, np.pi, (starts, 3))
    for _ in range(60):
        f = m.fk(th) - p
        J = m.jacobian(th)
        with np.errstate(all="ignore"):
            try:
                d = np.linalg.solve(J, -f[..., None])[..., 0]
            except np.linalg.LinAlgError:
                d = np.stack([np.linalg.lstsq(Ji, -fi, rcond=None)[0] for Ji, fi in zip(J, f)])
        n = np.linalg.norm(d, axis=1, keepdims=True)
        th = th + d * np.minimum(1.0, 0.5 / np.maximum(n, 1e-300))
    ok = np.linalg.norm(m.fk(th) - p, axis=1) < 1e-11
    sols = np.angle(np.exp(1j * th[ok]))
    distinct: list[np.ndarray] = []
    for s in sols:
        if all(np.max(np.abs(np.angle(np.exp(1j * (s - t))))) > 1e-6 for t in distinct):
            distinct.append(s)
    return len(distinct)


def sign_components(m, n: int = 720) -> int:
    """Connected components of the sign of ``det J`` on an ``n x n`` periodic grid of the torus.

    For a generic manipulator these are its aspects (two cells of one sign that
    are side neighbours, across the square's sides too, are one component).
    """
    from scipy import ndimage

    th = np.linspace(-np.pi, np.pi, n, endpoint=False) + np.pi / n
    t2, t3 = np.meshgrid(th, th, indexing="ij")
    pos = m.det_jacobian(t2, t3) > 0
    total = 0
    for mask in (pos, ~pos):
        lab, k = ndimage.label(mask)
        parent = list(range(k + 1))

        def find(a):
            while parent[a] != a:
                parent[a] = parent[parent[a]]
                a = parent[a]
            return a

        for a, b in ((lab[0, :], lab[-1, :]), (lab[:, 0], lab[:, -1])):
            for x, y in zip(a, b):
                if x and y:
                    parent[find(x)] = find(y)
        total += len({find(x) for x in range(1, k + 1)})
    return total
