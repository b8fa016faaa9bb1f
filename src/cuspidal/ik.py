"""Inverse kinematics and the number of solutions in workspace regions.

Every real root ``t = tan(theta3/2)`` of the quartic (4) at ``(R, Z)`` gives
exactly one configuration when ``A = d3 + d4 cos theta3 != 0``:
``A cos theta2 = (R - 1 - A^2 - B^2) / 2``, ``A sin theta2 = -z`` and
``theta1`` from ``(x, y) = Rz(theta1) (1 + A cos theta2, B)``.  A root at
``t = infinity`` (leading coefficient zero) is ``theta3 = pi``.

The regions of the half-plane section bounded by the critical-value curves
are found by an exact sweep (:func:`workspace_regions`), not by a grid.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .cusps import CuspPoints, batch_roots, cusp_points, node_points
from .kinematics import Manipulator, fk, jacobian, quartic_coefficients
from .singularities import arc_point, f2_theta3

__all__ = ["ik", "n_ik", "count_real_roots", "Region", "Regions", "workspace_regions"]


def _validate_point(point) -> np.ndarray:
    p = np.asarray(point, dtype=float)
    if p.shape != (3,):
        raise ValueError(f"point must be (x, y, z), shape (3,); got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError(f"point must be finite; got {p.tolist()}")
    return p


def count_real_roots(coeffs: np.ndarray, imag_tol: float = 1e-9) -> np.ndarray:
    """Number of real roots of many quartics, a root at infinity included.

    ``coeffs`` has shape ``(..., 5)``.  A vanishing leading coefficient (to
    rounding) counts as one root ``t = infinity`` (``theta3 = pi``).
    """
    c = np.asarray(coeffs, dtype=float)
    scale = np.max(np.abs(c), axis=-1)
    lead0 = np.abs(c[..., 0]) <= 1e-14 * scale
    out = np.zeros(c.shape[:-1], dtype=int)
    if np.any(~lead0):
        r = batch_roots(c[~lead0])
        out[~lead0] = np.sum(np.abs(r.imag) <= imag_tol * (1.0 + np.abs(r)), axis=-1)
    if np.any(lead0):
        r = batch_roots(c[lead0][..., 1:])
        out[lead0] = 1 + np.sum(np.abs(r.imag) <= imag_tol * (1.0 + np.abs(r)), axis=-1)
    return out


def n_ik(m: Manipulator, rho, z) -> np.ndarray:
    """Number of real IK solutions at section points ``(rho, z)``, vectorized.

    Points on a critical curve (a double root) or onto which a singular line
    maps are not generic; the count returned there is not meaningful.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> m = Manipulator(2, 1.5, 1)          # paper, Figure 1
    >>> n_ik(m, [1.0, 2.0, 6.0], [0.0, 0.5, 0.0]).tolist()
    [2, 4, 0]
    """
    rho = np.asarray(rho, dtype=float)
    z = np.asarray(z, dtype=float)
    rho, z = np.broadcast_arrays(rho, z)
    R = rho * rho + z * z
    co = quartic_coefficients(m, R, z * z)
    return count_real_roots(co.reshape(-1, 5)).reshape(rho.shape)


def ik(m: Manipulator, point) -> np.ndarray:
    """Every real inverse-kinematic solution of ``point = (x, y, z)``.

    Returns
    -------
    ndarray, shape (n, 3)
        Joint angles in ``[-pi, pi)``, sorted by ``theta3``; ``n = 0`` for a
        point outside the workspace (no exception).  For a point on the
        ``z`` axis every ``theta1`` works and ``theta1 = 0`` is returned; for
        a point onto which a whole singular line maps (``A = 0``) every
        ``theta2`` works and ``theta2 = 0`` is returned.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> m = Manipulator(2, 1.5, 1)
    >>> sols = ik(m, [2.0, 0.0, 0.5])      # in the region with four solutions
    >>> len(sols), bool(np.allclose(m.fk(sols), [2.0, 0.0, 0.5]))
    (4, True)
    """
    p = _validate_point(point)
    x, y, z = p
    R, Z = float(p @ p), z * z
    co = quartic_coefficients(m, R, Z)
    scale = np.max(np.abs(co))
    cands = []
    if abs(co[0]) <= 1e-12 * scale:
        cands.append(np.pi)
        r = np.roots(co[1:]) if np.any(co[1:] != 0) else np.empty(0)
    else:
        r = np.roots(co)
    for root in r:
        if abs(root.imag) <= 1e-6 * (1.0 + abs(root)):
            t = root.real
            dP = np.polyder(co)
            for _ in range(3):  # Newton polish on the quartic
                d = np.polyval(dP, t)
                if d == 0.0:
                    break
                step = np.polyval(co, t) / d
                if not np.isfinite(step) or abs(step) > 1e-3 * (1 + abs(t)):
                    break
                t -= step
            cands.append(2.0 * np.arctan(t))
    sols = []
    for th3 in cands:
        A = m.d3 + m.d4 * np.cos(th3)
        B = m.r2 + m.d4 * np.sin(th3)
        if abs(A) < 1e-12:
            th2 = 0.0
        else:
            th2 = np.arctan2(-z / A, (R - 1.0 - A * A - B * B) / (2.0 * A))
        u = 1.0 + A * np.cos(th2)
        th1 = np.arctan2(y, x) - np.arctan2(B, u) if (x or y) else 0.0
        th = np.array([th1, th2, th3])
        th = _newton(m, th, p)
        if np.linalg.norm(fk(m, th) - p) <= 1e-9 * (1.0 + np.linalg.norm(p)):
            sols.append((th + np.pi) % (2 * np.pi) - np.pi)
    if not sols:
        return np.empty((0, 3))
    sols = np.array(sols)
    sols = sols[np.argsort(sols[:, 2])]
    keep = [0]
    for i in range(1, len(sols)):
        d = np.abs((sols[i] - sols[keep] + np.pi) % (2 * np.pi) - np.pi)
        if np.all(np.max(d, axis=1) > 1e-7):
            keep.append(i)
    return sols[keep]


def _newton(m: Manipulator, th: np.ndarray, p: np.ndarray, iters: int = 3) -> np.ndarray:
    """A few damped Newton steps on ``fk(theta) = p``, kept only if they help."""
    best = th
    err = np.linalg.norm(fk(m, th) - p)
    for _ in range(iters):
        J = jacobian(m, best)
        try:
            step = np.linalg.lstsq(J, p - fk(m, best), rcond=1e-12)[0]
        except np.linalg.LinAlgError:
            break
        cand = best + step
        e = np.linalg.norm(fk(m, cand) - p)
        if e < err and np.linalg.norm(step) < 1e-3:
            best, err = cand, e
        else:
            break
    return best


# --- regions of the section --------------------------------------------------

#: Levels of the sweep closer than this (relative to the height of the
#: section) are one level, and the end of a curve piece that close to a level
#: lies on it.
LEVEL_TOL = 1e-13


@dataclass(frozen=True)
class Region:
    """One region of the section (both halves, ``z < 0`` and ``z > 0``).

    Attributes
    ----------
    n_ik : int
        Number of IK solutions in the region.
    sample : tuple of float
        An interior point ``(rho, z)`` with ``z >= 0`` (the widest band found).
    bounded : bool
        False for the unbounded region (outside the workspace).
    symmetric : bool
        True when the region meets the axis ``z = 0`` (it is its own mirror
        image); otherwise the region and its mirror ``z -> -z`` are two
        regions, counted in :attr:`Regions.n_regions`.
    """

    n_ik: int
    sample: tuple[float, float]
    bounded: bool
    symmetric: bool


@dataclass(frozen=True)
class Regions:
    """The regions of the section, found by an exact sweep in ``z``.

    Attributes
    ----------
    regions : tuple of Region
        One entry per region of the upper half-plane (mirror pairs once).
    levels : ndarray
        The sweep's event levels ``z >= 0``.
    nodes : CuspPoints
        The nodes of the critical curves (:func:`cuspidal.cusps.node_points`),
        whose levels the sweep uses.
    """

    regions: tuple[Region, ...]
    levels: np.ndarray = field(repr=False)
    nodes: CuspPoints = field(repr=False)

    @property
    def n_regions(self) -> int:
        """Number of regions of the whole section ``rho >= 0``."""
        return sum(1 if r.symmetric else 2 for r in self.regions)

    @property
    def n_ik_max(self) -> int:
        """The largest number of IK solutions (2 binary, 4 quaternary)."""
        return max(r.n_ik for r in self.regions)

    @property
    def void(self) -> bool:
        """Whether a bounded region with no solution lies inside the workspace."""
        return any(r.bounded and r.n_ik == 0 for r in self.regions)

    def counts(self) -> list[int]:
        """Sorted list of the solution counts of the regions (with multiplicity)."""
        return sorted(
            r.n_ik for r in self.regions for _ in range(1 if r.symmetric else 2)
        )


@dataclass
class _Piece:
    """A piece of an F2 branch's upper-half image on which ``|z|`` is monotone.

    ``theta2`` runs from ``a`` to ``b`` (``0 <= a < b <= pi``), ``|z|`` from
    ``za`` to ``zb``.
    """

    branch: int
    a: float
    b: float
    za: float
    zb: float

    @property
    def zlo(self) -> float:
        return min(self.za, self.zb)

    @property
    def zhi(self) -> float:
        return max(self.za, self.zb)


def _abs_z(m: Manipulator, th2, branch):
    rho, z, _ = arc_point(m, th2, branch)
    return rho, np.abs(z)


def _breakpoints(m: Manipulator) -> list[np.ndarray]:
    """theta2 in [0, pi] where |z| along each branch may turn (per branch)."""
    out = [[0.0, np.pi / 2.0, np.pi], [0.0, np.pi / 2.0, np.pi]]
    # cusps
    cp = cusp_points(m)
    for th in cp.theta:
        th2, th3 = abs(th[1]), th[2]
        for k in (0, 1):
            if abs(np.angle(np.exp(1j * (f2_theta3(m, th2, k) - th3)))) < 1e-6:
                out[k].append(float(th2))
    # A = 0: theta3 = +-arccos(-d3/d4) on branch k
    if m.d4 > m.d3:
        a = np.arccos(-m.d3 / m.d4)
        for th3 in (a, -a):
            den = m.r2 * np.cos(th3) - m.d3 * np.sin(th3)
            if den != 0.0:
                c2 = np.sin(th3) / den
                if abs(c2) <= 1.0:
                    th2 = float(np.arccos(c2))
                    for k in (0, 1):
                        if abs(np.angle(np.exp(1j * (f2_theta3(m, th2, k) - th3)))) < 1e-6:
                            out[k].append(th2)
    return [np.unique(np.clip(np.array(o), 0.0, np.pi)) for o in out]


def _pieces(m: Manipulator) -> list[_Piece]:
    pieces = []
    for k, bp in enumerate(_breakpoints(m)):
        _, zb = _abs_z(m, bp, k)
        for i in range(len(bp) - 1):
            if bp[i + 1] - bp[i] > 1e-13:
                pieces.append(_Piece(k, bp[i], bp[i + 1], float(zb[i]), float(zb[i + 1])))
    return pieces


def _cross(m: Manipulator, pieces: list[_Piece], level: np.ndarray) -> np.ndarray:
    """rho where each piece meets |z| = level (vectorized bisection)."""
    if not pieces:
        return np.empty(0)
    br = np.array([p.branch for p in pieces])
    lo = np.array([p.a for p in pieces])
    hi = np.array([p.b for p in pieces])
    inc = np.array([p.zb >= p.za for p in pieces])
    lev = np.asarray(level, dtype=float)
    for _ in range(54):
        mid = 0.5 * (lo + hi)
        below = _abs_z(m, mid, br)[1] < lev
        go_right = below == inc
        lo = np.where(go_right, mid, lo)
        hi = np.where(go_right, hi, mid)
    return _abs_z(m, 0.5 * (lo + hi), br)[0]


class _UF:
    def __init__(self):
        self.parent: dict = {}

    def find(self, x):
        self.parent.setdefault(x, x)
        while self.parent[x] != x:
            self.parent[x] = self.parent[self.parent[x]]
            x = self.parent[x]
        return x

    def union(self, a, b):
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[rb] = ra


def _slabs(m: Manipulator, pieces: list[_Piece], lv: list[float]):
    """Slabs between consecutive levels, their pieces ordered by rho.

    Returns ``levels, slab_pieces, mids, band_rho, order, swaps`` where
    ``swaps`` lists the levels of crossings found inside a slab (pieces whose
    order differs between a quarter and three quarters of the slab's height):
    empty when the levels are complete.  The order is compared at 2%, 25%,
    75% and 98% of the slab's height with the order at its middle.
    """
    lv = np.unique(np.array(lv))
    zmax = lv[-1]
    tol = LEVEL_TOL * max(1.0, zmax)  # the same tolerance as for ends on event lines
    keep = [lv[0]]
    for v in lv[1:]:
        if v - keep[-1] > tol:
            keep.append(v)
    levels = np.array(keep)
    nsl = len(levels)
    slab_pieces: list[list[int]] = []
    mids, fracs = [], (0.5, 0.02, 0.25, 0.75, 0.98)
    for s in range(nsl):
        lo = levels[s]
        hi = levels[s + 1] if s + 1 < nsl else np.inf
        idx = [i for i, p in enumerate(pieces) if p.zlo <= lo + tol and p.zhi >= hi - tol]
        slab_pieces.append(idx)
        mids.append([lo + f * (hi - lo) for f in fracs] if np.isfinite(hi) else [lo + 1.0] * 5)
    all_p, all_l = [], []
    for s, idx in enumerate(slab_pieces):
        for f in range(len(fracs)):
            for i in idx:
                all_p.append(i)
                all_l.append(mids[s][f])
    rho_all = _cross(m, [pieces[i] for i in all_p], np.array(all_l))
    band_rho: list[np.ndarray] = []
    order: list[list[int]] = []
    swaps: list[float] = []
    pos = 0
    for s, idx in enumerate(slab_pieces):
        r3 = rho_all[pos : pos + len(fracs) * len(idx)].reshape(len(fracs), len(idx))
        pos += len(fracs) * len(idx)
        o = np.argsort(r3[0])
        band_rho.append(r3[0][o])
        order.append([idx[j] for j in o])
        for f in range(1, len(fracs)):
            if not np.array_equal(np.argsort(r3[f]), o):
                z_a, z_b = sorted((mids[s][f], mids[s][0]))
                swaps += _swap_levels(m, [pieces[i] for i in idx], z_a, z_b)
    return levels, slab_pieces, [mm[0] for mm in mids], band_rho, order, swaps


def _swap_levels(m: Manipulator, ps: list[_Piece], z_a: float, z_b: float) -> list[float]:
    """Levels in ``(z_a, z_b)`` where two of the pieces ``ps`` cross."""
    ra = _cross(m, ps, np.full(len(ps), z_a))
    rb = _cross(m, ps, np.full(len(ps), z_b))
    out = []
    for i in range(len(ps)):
        for j in range(i + 1, len(ps)):
            if (ra[i] - ra[j]) * (rb[i] - rb[j]) < 0:
                lo, hi = z_a, z_b
                for _ in range(50):
                    mid = 0.5 * (lo + hi)
                    rm = _cross(m, [ps[i], ps[j]], np.array([mid, mid]))
                    if (rm[0] - rm[1]) * (ra[i] - ra[j]) > 0:
                        lo = mid
                    else:
                        hi = mid
                out.append(0.5 * (lo + hi))
    return out


def workspace_regions(m: Manipulator) -> Regions:
    """Regions of the section with their numbers of IK solutions.

    Method: an exact sweep of the upper half-plane ``z >= 0`` (the section
    is symmetric in ``z``).  Along each critical curve ``|z|`` is monotone
    between its special points (``theta2 in {0, pi/2, pi}``, cusps, the
    points with ``A = 0``: along the curve parametrised by ``t``,
    ``dZ/dt`` is proportional to ``t (t^2 + 1) D A S(t)``); adding the levels
    of the nodes (computed exactly, :func:`cuspidal.cusps.node_points`), the
    curve pieces keep their order between consecutive levels.  In each slab
    the bands between consecutive pieces are sampled once (``n_ik``), and
    bands of neighbouring slabs are joined through the gaps of the event
    line.  Tiny regions (near cusps, near the images of singular lines) are
    found because their bounding pieces are, whatever their size.
    """
    pieces = _pieces(m)
    lv = [0.0] + [p.za for p in pieces] + [p.zb for p in pieces]
    nodes = node_points(m)
    lv += [abs(float(z)) for z in nodes.z]
    extra: list[float] = []
    for _ in range(8):
        levels, slab_pieces, mids, band_rho, order, swaps = _slabs(m, pieces, lv + extra)
        if not swaps:
            break
        # safety net: two pieces changed order inside a slab, so a crossing
        # was not among the levels; find its level and sweep again
        extra += swaps
    else:  # pragma: no cover - would mean the crossing levels cannot be found
        raise RuntimeError(f"the critical curves of {m} could not be ordered")
    nsl = len(levels)
    zmax = levels[-1]
    # sample every band
    samples, owners = [], []
    for s in range(nsl):
        r = band_rho[s]
        edges = np.concatenate([[0.0], r, [r[-1] + 1.0 if len(r) else 1.0]])
        for bnd in range(len(r) + 1):
            lo_r, hi_r = edges[bnd], edges[bnd + 1]
            rr = 0.5 * (lo_r + hi_r) if bnd < len(r) else hi_r
            samples.append((rr, mids[s], (hi_r - lo_r) * (min(mids[s], 1e3))))
            owners.append((s, bnd))
    S = np.array(samples)
    counts = n_ik(m, S[:, 0], S[:, 1])
    uf = _UF()
    for o in owners:
        uf.find(o)
    # the unbounded region: top slab band and every last band
    for s in range(nsl):
        uf.union((nsl - 1, 0), (s, len(order[s])))
    # rho of every piece on every event line it touches: its end, or a crossing
    etol = LEVEL_TOL * max(1.0, zmax)
    touch: list[tuple[int, list[int]]] = []
    ends: dict[tuple[int, int], float] = {}
    todo: list[tuple[int, int]] = []
    for s in range(nsl):
        ze = levels[s]
        below = order[s - 1] if s > 0 else []
        touching = sorted(set(below) | set(order[s]))
        touch.append((s, touching))
        for i in touching:
            p = pieces[i]
            if abs(p.za - ze) <= etol:
                ends[(s, i)] = float(_abs_z(m, p.a, p.branch)[0])
            elif abs(p.zb - ze) <= etol:
                ends[(s, i)] = float(_abs_z(m, p.b, p.branch)[0])
            else:
                todo.append((s, i))
    crossed = _cross(m, [pieces[i] for _, i in todo], np.array([levels[s] for s, _ in todo]))
    ends.update({key: float(r) for key, r in zip(todo, crossed)})
    touches_axis = set()
    for s, touching in touch:
        below = order[s - 1] if s > 0 else []
        above = order[s]
        rho_at = {i: ends[(s, i)] for i in touching}
        # pieces lying along the event line (both ends on it, e.g. a cusp a
        # hair below a curve's top): the line is on the curve there, so the
        # gaps inside their rho-intervals join nothing
        flat = []
        for p in pieces:
            if abs(p.za - levels[s]) <= etol and abs(p.zb - levels[s]) <= etol:
                ra = float(_abs_z(m, p.a, p.branch)[0])
                rb = float(_abs_z(m, p.b, p.branch)[0])
                flat.append((min(ra, rb), max(ra, rb)))
        values = list(rho_at.values()) + [v for f in flat for v in f]
        pts = np.unique(np.round(np.array(values), 12)) if values else np.empty(0)
        merged = []
        for v in pts:
            if not merged or v - merged[-1] > 1e-9 * max(1.0, v):
                merged.append(v)
        gaps = [0.5 * merged[0]] if merged else [1.0]
        gaps += [0.5 * (merged[i] + merged[i + 1]) for i in range(len(merged) - 1)]
        if merged:
            gaps.append(merged[-1] + 1.0)
        for g in gaps:
            if any(lo < g < hi for lo, hi in flat):
                continue
            ia = sum(1 for i in above if rho_at[i] < g)
            if s == 0:
                touches_axis.add(uf.find((0, ia)))
                continue
            ib = sum(1 for i in below if rho_at[i] < g)
            uf.union((s - 1, ib), (s, ia))
    classes: dict = {}
    for o, c, smp in zip(owners, counts, S):
        root = uf.find(o)
        classes.setdefault(root, []).append((int(c), smp))
    axis_roots = {uf.find(x) for x in touches_axis}
    unb = uf.find((nsl - 1, 0))
    regions = []
    for root, members in classes.items():
        ns = {c for c, _ in members}
        if len(ns) != 1:
            raise RuntimeError(
                f"inconsistent IK counts {sorted(ns)} in one region of {m}; "
                "the manipulator is probably on a degenerate surface"
            )
        best = max(members, key=lambda cs: cs[1][2])[1]
        regions.append(
            Region(
                n_ik=members[0][0],
                sample=(float(best[0]), float(best[1])),
                bounded=root != unb,
                symmetric=root in axis_roots,
            )
        )
    regions.sort(key=lambda r: (r.bounded, r.n_ik, r.sample))  # the outside first
    return Regions(tuple(regions), levels, nodes)
