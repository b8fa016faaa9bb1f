"""The regions of the workspace section and their numbers of IK solutions.

The regions of the half-plane section bounded by the critical-value curves
are found by an exact sweep in ``|z|`` (:func:`workspace_regions`), not by a
grid: the curves are cut into pieces on which ``|z|`` is monotone
(:mod:`cuspidal.curve_pieces`), the levels of the pieces' ends and of the
nodes cut the half-plane into slabs in which the pieces keep their order,
every band between consecutive pieces is sampled once with
:func:`cuspidal.ik.n_ik`, and the bands of neighbouring slabs are joined (a
union-find) through the gaps of the level between them.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .curve_pieces import Piece, abs_z, level_crossings, monotone_pieces, swap_levels
from .cusps import CuspPoints, cusp_points
from .ik import exact_n_ik, n_ik
from .kinematics import Manipulator, check_manipulator
from .nodes import node_points
from .numerics import UnionFind
from .offset_pieces import crossing_levels
from .tolerances import (
    EVENT_DECIMALS,
    EVENT_MERGE_TOL,
    LEVEL_TOL,
    MAX_SWEEPS,
    SAMPLE_HEIGHT_CAP,
)
from .validation import check_supported

__all__ = ["Region", "Regions", "workspace_regions", "LEVEL_TOL"]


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
        The nodes of the critical curves (:func:`cuspidal.nodes.node_points`),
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


def _slabs(m: Manipulator, pieces: list[Piece], lv: list[float]):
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
    rho_all = level_crossings(m, [pieces[i] for i in all_p], np.array(all_l))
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
                swaps += swap_levels(m, [pieces[i] for i in idx], z_a, z_b)
    return levels, slab_pieces, [mm[0] for mm in mids], band_rho, order, swaps


def _sweep(m: Manipulator, pieces: list[Piece], lv: list[float]):
    """:func:`_slabs` on the levels ``lv``, adding the levels of crossings found
    inside a slab (a safety net) until there are none."""
    extra: list[float] = []
    for _ in range(MAX_SWEEPS):
        out = _slabs(m, pieces, lv + extra)
        swaps = out[-1]
        if not swaps:
            return out[:-1]
        # two pieces changed order inside a slab, so a crossing was not among
        # the levels; find its level and sweep again
        extra += swaps
    raise RuntimeError(f"the critical curves of {m} could not be ordered")


def _sample_bands(m: Manipulator, levels, mids, band_rho):
    """One sample per band of every slab: ``owners`` (slab, band), points, counts.

    Each sample row is ``(rho, z, weight)``, the weight being the band's
    width times its (capped) height, used to pick a region's sample.
    """
    samples, owners = [], []
    for s in range(len(levels)):
        r = band_rho[s]
        edges = np.concatenate([[0.0], r, [r[-1] + 1.0 if len(r) else 1.0]])
        for bnd in range(len(r) + 1):
            lo_r, hi_r = edges[bnd], edges[bnd + 1]
            rr = 0.5 * (lo_r + hi_r) if bnd < len(r) else hi_r
            samples.append((rr, mids[s], (hi_r - lo_r) * (min(mids[s], SAMPLE_HEIGHT_CAP))))
            owners.append((s, bnd))
    S = np.array(samples)
    return owners, S, n_ik(m, S[:, 0], S[:, 1])


def _event_rho(m: Manipulator, pieces: list[Piece], levels, order, etol: float):
    """``rho`` of every piece on every event line it touches (its end or a crossing).

    Returns ``touch`` (per level, the pieces touching it) and ``ends``
    (``(level, piece) -> rho``).
    """
    touch: list[tuple[int, list[int]]] = []
    ends: dict[tuple[int, int], float] = {}
    todo: list[tuple[int, int]] = []
    for s in range(len(levels)):
        ze = levels[s]
        below = order[s - 1] if s > 0 else []
        touching = sorted(set(below) | set(order[s]))
        touch.append((s, touching))
        for i in touching:
            p = pieces[i]
            if abs(p.za - ze) <= etol:
                ends[(s, i)] = float(abs_z(m, p.a, p.branch)[0])
            elif abs(p.zb - ze) <= etol:
                ends[(s, i)] = float(abs_z(m, p.b, p.branch)[0])
            else:
                todo.append((s, i))
    crossed = level_crossings(m, [pieces[i] for _, i in todo], np.array([levels[s] for s, _ in todo]))
    ends.update({key: float(r) for key, r in zip(todo, crossed)})
    return touch, ends


def _level_gaps(m: Manipulator, pieces: list[Piece], level: float, rho_at: dict, etol: float):
    """The gaps of one event line and the ``rho``-intervals lying on a curve.

    Pieces lying along the event line (both ends on it, e.g. a cusp a hair
    below a curve's top) make the line part of the curve there, so the gaps
    inside their ``rho``-intervals (``flat``) join nothing.
    """
    flat = []
    for p in pieces:
        if abs(p.za - level) <= etol and abs(p.zb - level) <= etol:
            ra = float(abs_z(m, p.a, p.branch)[0])
            rb = float(abs_z(m, p.b, p.branch)[0])
            flat.append((min(ra, rb), max(ra, rb)))
    values = list(rho_at.values()) + [v for f in flat for v in f]
    pts = np.unique(np.round(np.array(values), EVENT_DECIMALS)) if values else np.empty(0)
    merged = []
    for v in pts:
        if not merged or v - merged[-1] > EVENT_MERGE_TOL * max(1.0, v):
            merged.append(v)
    gaps = [0.5 * merged[0]] if merged else [1.0]
    gaps += [0.5 * (merged[i] + merged[i + 1]) for i in range(len(merged) - 1)]
    if merged:
        gaps.append(merged[-1] + 1.0)
    return gaps, flat


def _join_bands(m, pieces, levels, order, uf: UnionFind, etol: float) -> set:
    """Join the bands of consecutive slabs through the gaps of each level.

    Returns the classes of the bands meeting the axis ``z = 0``.
    """
    touch, ends = _event_rho(m, pieces, levels, order, etol)
    touches_axis = set()
    for s, touching in touch:
        below = order[s - 1] if s > 0 else []
        above = order[s]
        rho_at = {i: ends[(s, i)] for i in touching}
        gaps, flat = _level_gaps(m, pieces, levels[s], rho_at, etol)
        for g in gaps:
            if any(lo < g < hi for lo, hi in flat):
                continue
            ia = sum(1 for i in above if rho_at[i] < g)
            if s == 0:
                touches_axis.add(uf.find((0, ia)))
                continue
            ib = sum(1 for i in below if rho_at[i] < g)
            uf.union((s - 1, ib), (s, ia))
    return touches_axis


class _InconsistentCounts(RuntimeError):
    """Two samples of one region have different IK counts."""


def _collect_regions(m, uf: UnionFind, owners, counts, S, touches_axis, unbounded) -> list[Region]:
    """One :class:`Region` per class of bands, checking the counts agree."""
    classes: dict = {}
    for o, c, smp in zip(owners, counts, S):
        root = uf.find(o)
        classes.setdefault(root, []).append((int(c), smp))
    axis_roots = {uf.find(x) for x in touches_axis}
    unb = uf.find(unbounded)
    regions = []
    for root, members in classes.items():
        ns = {c for c, _ in members}
        if len(ns) != 1:
            raise _InconsistentCounts(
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
    return regions


def _recounted_regions(m, uf: UnionFind, owners, counts, S, touches_axis, unbounded) -> list[Region]:
    """:func:`_collect_regions`, counting every sample exactly when the float counts disagree.

    Near a critical curve a float count may take a close pair of complex
    roots for real ones; so when two samples of one region disagree, or a
    manipulator with cusps shows no region with four solutions, every sample
    is counted exactly (:func:`cuspidal.ik.exact_n_ik`) and the regions are
    collected again (a failure now is of the sweep itself, raised as
    ``RuntimeError``).
    """
    try:
        regions = _collect_regions(m, uf, owners, counts, S, touches_axis, unbounded)
        if max(r.n_ik for r in regions) < 4 and len(cusp_points(m)) > 0:
            raise _InconsistentCounts(f"{m} has cusps but no region with four solutions was found")
    except _InconsistentCounts:
        counts = exact_n_ik(m, S[:, 0], S[:, 1])
        regions = _collect_regions(m, uf, owners, counts, S, touches_axis, unbounded)
    return regions


def workspace_regions(m: Manipulator) -> Regions:
    """Regions of the section with their numbers of IK solutions.

    Method: an exact sweep of the upper half-plane ``z >= 0`` (the section
    is symmetric in ``z``).  Along each critical curve ``|z|`` is monotone
    between its special points (``theta2 in {0, pi/2, pi}``, cusps, the
    points with ``A = 0``: along the curve parametrised by ``t``,
    ``dZ/dt`` is proportional to ``t (t^2 + 1) D A S(t)``); adding the levels
    of the nodes (computed exactly, :func:`cuspidal.nodes.node_points`), the
    curve pieces keep their order between consecutive levels.  In each slab
    the bands between consecutive pieces are sampled once (``n_ik``), and
    bands of neighbouring slabs are joined through the gaps of the event
    line.  Tiny regions (near cusps, near the images of singular lines) are
    found because their bounding pieces are, whatever their size.

    With an offset ``r3 != 0`` the same sweep runs on the pieces of
    :mod:`cuspidal.offset_pieces` (the critical curves over ``theta3``,
    between the folds on ``z = 0``; the section keeps its symmetry
    ``z -> -z``), with the crossings of the pieces found directly
    (:func:`cuspidal.offset_pieces.crossing_levels`) added to the node levels.

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    Regions

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator.
    ValueError
        If a length is outside the supported range ``[SUPPORTED_MIN,
        SUPPORTED_MAX]`` (:mod:`cuspidal.tolerances`).
    RuntimeError
        If the sweep fails its own consistency checks (two samples of one
        region with different counts), which happens only very near a
        separating surface.

    Examples
    --------
    The paper's Figure 1: the outside, a region with two solutions and one
    with four.

    >>> from cuspidal import Manipulator
    >>> workspace_regions(Manipulator(2, 1.5, 1)).counts()
    [0, 2, 4]

    Table 4 (e) with an offset ``r3 = 1``: four regions with four solutions.

    >>> workspace_regions(Manipulator(0.75, 0.85, 0.52, r3=1.0)).counts()
    [0, 0, 2, 4, 4, 4, 4]
    """
    check_manipulator(m)
    for name in ("d3", "d4", "r2"):
        check_supported(name, getattr(m, name))
    pieces = monotone_pieces(m)
    lv = [0.0] + [p.za for p in pieces] + [p.zb for p in pieces]
    nodes = node_points(m)
    lv += [abs(float(z)) for z in nodes.z]
    if m.r3 != 0.0:  # the crossings of the pieces, found directly (offset_pieces)
        lv += crossing_levels(m)
    levels, slab_pieces, mids, band_rho, order = _sweep(m, pieces, lv)
    nsl = len(levels)
    owners, S, counts = _sample_bands(m, levels, mids, band_rho)
    uf = UnionFind()
    for o in owners:
        uf.find(o)
    # the unbounded region: top slab band and every last band
    for s in range(nsl):
        uf.union((nsl - 1, 0), (s, len(order[s])))
    etol = LEVEL_TOL * max(1.0, levels[-1])
    touches_axis = _join_bands(m, pieces, levels, order, uf, etol)
    regions = _recounted_regions(m, uf, owners, counts, S, touches_axis, (nsl - 1, 0))
    regions.sort(key=lambda r: (r.bounded, r.n_ik, r.sample))  # the outside first
    return Regions(tuple(regions), levels, nodes)
