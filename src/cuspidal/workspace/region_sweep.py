"""The sweep of :mod:`cuspidal.workspace.regions` with one arithmetic (a kernel): slabs, bands, regions.

The kernel (the float kernel of :mod:`cuspidal.workspace.regions` in doubles,
:class:`cuspidal.workspace.precise_sweep.PreciseKernel` at raised precision) gives the
pieces, their crossings with levels, the merging of events and the counts;
this module cuts the half-plane into slabs between the levels, orders the
pieces in each slab, samples every band once and joins the bands of
neighbouring slabs (a union-find) into the regions (:class:`Region`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cuspidal.base.numerics import UnionFind
from cuspidal.base.tolerances import SAMPLE_HEIGHT_CAP
from cuspidal.model.kinematics import Manipulator

__all__ = ["Region"]


@dataclass(frozen=True)
class Region:
    """One region of the section (both halves, ``z < 0`` and ``z > 0``).

    Attributes
    ----------
    n_ik : int
        Number of IK solutions in the region.
    sample : tuple of float
        An interior point ``(rho, z)`` with ``z >= 0`` (the widest band found).
        A region thinner than the spacing of doubles everywhere (next to a
        separating surface, resolved by the raised-precision route of
        :func:`~cuspidal.workspace.regions.workspace_regions`) has no interior double: its sample is an
        interior point rounded to doubles and may lie just outside it.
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



def _slabs(m: Manipulator, kern, lv: list):
    """Slabs between consecutive levels, their pieces ordered by rho.

    Returns ``levels, slab_pieces, mids, band_rho, order, events, swaps``
    where ``events`` is the ``rho`` of every piece on every event line it
    touches (:func:`_events`; its crossings found in the same call of
    ``kern.crossings`` as the slabs' own) and ``swaps`` lists the levels of
    crossings found inside a slab (pieces whose order at a fraction
    ``kern.fracs`` of the slab's height differs from the order at its
    middle): empty when the levels are complete.
    """
    pieces = kern.pieces
    lv = sorted(lv)
    zmax = lv[-1]
    tol = kern.level_tol(zmax)  # the same tolerance as for ends on event lines
    keep = [lv[0]]
    for v in lv[1:]:
        if v - keep[-1] > tol:
            keep.append(v)
    levels = np.array(keep, dtype=object if kern.precise else float)
    nsl = len(levels)
    slab_pieces: list[list[int]] = []
    mids, fracs = [], kern.fracs
    for s in range(nsl):
        lo = levels[s]
        hi = levels[s + 1] if s + 1 < nsl else None
        # the top slab (hi None) holds no piece: none reaches above the top level
        idx = [] if hi is None else [i for i, p in enumerate(pieces)
                                     if p.zlo <= lo + tol and p.zhi >= hi - tol]
        slab_pieces.append(idx)
        mids.append([lo + f * (hi - lo) for f in fracs] if hi is not None else [lo + 1] * 5)
    all_p, all_l = [], []
    for s, idx in enumerate(slab_pieces):
        for f in range(len(fracs)):
            for i in idx:
                all_p.append(i)
                all_l.append(mids[s][f])
    touch, ends, todo = _events(kern, levels, slab_pieces)
    n_slab = len(all_p)
    rho_all = kern.crossings([pieces[i] for i in all_p] + [pieces[i] for _, i in todo],
                             all_l + [levels[s] for s, _ in todo])
    ends.update({key: r if kern.precise else float(r)
                 for key, r in zip(todo, rho_all[n_slab:])})
    band_rho: list[np.ndarray] = []
    order: list[list[int]] = []
    swaps: list[float] = []
    pos = 0
    for s, idx in enumerate(slab_pieces):
        r3 = rho_all[pos : pos + len(fracs) * len(idx)].reshape(len(fracs), len(idx))
        pos += len(fracs) * len(idx)
        srt = np.argsort(r3, axis=-1)  # the order of the pieces at every fraction, row by row
        o = srt[0]
        band_rho.append(r3[0][o])
        order.append([idx[j] for j in o])
        differ = np.any(srt[1:] != o, axis=-1)
        for f in range(1, len(fracs)):
            if differ[f - 1]:
                z_a, z_b = sorted((mids[s][f], mids[s][0]))
                swaps += kern.swap_levels([pieces[i] for i in idx], z_a, z_b)
    return levels, slab_pieces, [mm[0] for mm in mids], band_rho, order, (touch, ends), swaps


def _sweep(m: Manipulator, kern, lv: list):
    """:func:`_slabs` on the levels ``lv``, adding the levels of crossings found
    inside a slab (a safety net) until there are none."""
    extra: list[float] = []
    for _ in range(kern.max_sweeps):
        out = _slabs(m, kern, lv + extra)
        swaps = out[-1]
        if not swaps:
            return out[:-1]
        # two pieces changed order inside a slab, so a crossing was not among
        # the levels; find its level and sweep again
        extra += swaps
    raise RuntimeError(f"the critical curves of {m} could not be ordered")


def _sample_bands(m: Manipulator, kern, levels, mids, band_rho):
    """One sample per band of every slab: ``owners`` (slab, band), points, counts.

    Each sample row is ``(rho, z, weight)``, the weight being the band's
    width times its (capped) height, used to pick a region's sample.
    """
    samples, owners = [], []
    for s in range(len(levels)):
        r = band_rho[s]
        edges = [0.0] + list(r) + [r[-1] + 1 if len(r) else 1.0]
        for bnd in range(len(r) + 1):
            lo_r, hi_r = edges[bnd], edges[bnd + 1]
            rr = (lo_r + hi_r) / 2 if bnd < len(r) else hi_r
            samples.append((rr, mids[s], (hi_r - lo_r) * (min(mids[s], SAMPLE_HEIGHT_CAP))))
            owners.append((s, bnd))
    S = np.array(samples, dtype=object if kern.precise else float)
    if not kern.precise and not np.all(np.isfinite(S)):
        # a curve point not defined in doubles (with r3 != 0: a fold at D = 0, on the
        # family d4^2 = d3^2 + r2^2): the sweep fails its checks, not the count's validation
        raise RuntimeError(f"the critical curves of {m} have points not defined in doubles "
                           "(a band of the sweep has no finite sample)")
    return owners, S, kern.count(S)


def _events(kern, levels, slab_pieces):
    """The pieces touching every event line: at an end, or crossing it.

    The pieces touching level ``s`` are those of the slabs below and above
    it.  Returns ``touch`` (per level, the pieces touching it), ``ends``
    (``(level, piece) -> rho`` for the pieces with an end on the level) and
    ``todo`` (the ``(level, piece)`` pairs that cross it, whose ``rho`` is a
    crossing).
    """
    pieces = kern.pieces
    etol = kern.level_tol(levels[-1])
    touch: list[tuple[int, list[int]]] = []
    at_end: list[tuple[tuple[int, int], float, int]] = []
    todo: list[tuple[int, int]] = []
    for s in range(len(levels)):
        ze = levels[s]
        below = slab_pieces[s - 1] if s > 0 else []
        touching = sorted(set(below) | set(slab_pieces[s]))
        touch.append((s, touching))
        for i in touching:
            p = pieces[i]
            if abs(p.za - ze) <= etol:
                at_end.append(((s, i), p.a, p.branch))
            elif abs(p.zb - ze) <= etol:
                at_end.append(((s, i), p.b, p.branch))
            else:
                todo.append((s, i))
    rho = kern.rhos_at([a for _, a, _ in at_end], [b for *_, b in at_end])
    return touch, {key: r for (key, _, _), r in zip(at_end, rho)}, todo


def _level_gaps(m: Manipulator, kern, level, rho_at: dict, etol):
    """The gaps of one event line and the ``rho``-intervals lying on a curve.

    Pieces lying along the event line (both ends on it, e.g. a cusp a hair
    below a curve's top) make the line part of the curve there, so the gaps
    inside their ``rho``-intervals (``flat``) join nothing.
    """
    on = [p for p in kern.pieces if abs(p.za - level) <= etol and abs(p.zb - level) <= etol]
    rho = kern.rhos_at([p.a for p in on] + [p.b for p in on], [p.branch for p in on] * 2)
    flat = [(min(ra, rb), max(ra, rb)) for ra, rb in zip(rho[: len(on)], rho[len(on):])]
    values = list(rho_at.values()) + [v for f in flat for v in f]
    merged = kern.merge(values)
    gaps = [merged[0] / 2] if merged else [1.0]
    gaps += [(merged[i] + merged[i + 1]) / 2 for i in range(len(merged) - 1)]
    if merged:
        gaps.append(merged[-1] + 1)
    return gaps, flat


def _join_bands(m, kern, levels, order, events, uf: UnionFind, etol) -> set:
    """Join the bands of consecutive slabs through the gaps of each level.

    ``events`` is ``(touch, ends)`` of :func:`_slabs`.  Returns the classes of
    the bands meeting the axis ``z = 0``.
    """
    touch, ends = events
    touches_axis = set()
    for s, touching in touch:
        below = order[s - 1] if s > 0 else []
        above = order[s]
        rho_at = {i: ends[(s, i)] for i in touching}
        gaps, flat = _level_gaps(m, kern, levels[s], rho_at, etol)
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


def _collect_regions(m, uf: UnionFind, owners, counts, S, touches_axis, unbounded,
                     sample_ok=None) -> list[Region]:
    """One :class:`Region` per class of bands, checking the counts agree.

    A region's sample is its widest band's; with ``sample_ok(rho, z, n)`` (the
    raised-precision route) the widest whose point rounded to doubles still
    has ``n`` solutions exactly, if any (a region thinner than the spacing of
    doubles everywhere keeps the rounded widest sample).
    """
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
        if sample_ok is not None:  # raised precision: a sample that stays inside as doubles
            for _, cand in sorted(members, key=lambda cs: -cs[1][2]):
                if sample_ok(float(cand[0]), float(cand[1]), members[0][0]):
                    best = cand
                    break
        regions.append(
            Region(
                n_ik=members[0][0],
                sample=(float(best[0]), float(best[1])),
                bounded=root != unb,
                symmetric=root in axis_roots,
            )
        )
    return regions


def _recounted_regions(m, kern, uf: UnionFind, owners, counts, S, touches_axis,
                       unbounded) -> list[Region]:
    """:func:`_collect_regions`, counting every sample exactly when the float counts disagree.

    Near a critical curve a float count may take a close pair of complex
    roots for real ones; so when two samples of one region disagree, or a
    manipulator with cusps shows no region with four solutions, every sample
    is counted exactly (:func:`cuspidal.model.ik.exact_n_ik`) and the regions are
    collected again; a failure then (``_InconsistentCounts``) is of the sweep
    itself: its levels or crossings are not resolved at its precision.
    """
    def collect(c):
        regions = _collect_regions(m, uf, owners, c, S, touches_axis, unbounded,
                                   getattr(kern, "sample_ok", None))
        if max(r.n_ik for r in regions) < 4 and kern.has_cusps:
            raise _InconsistentCounts(f"{m} has cusps but no region with four solutions was found")
        return regions

    try:
        return collect(counts)
    except _InconsistentCounts:
        if kern.exact_count is kern.count:
            raise
        return collect(kern.exact_count(S))


def _sweep_regions(m: Manipulator, kern, node_levels: list):
    """The sweep with one arithmetic ``kern``: ``(regions, levels)``.

    Raises ``RuntimeError`` (``_InconsistentCounts`` included) when it fails
    its own checks.
    """
    pieces = kern.pieces
    lv = [0.0 * pieces[0].za] + [p.za for p in pieces] + [p.zb for p in pieces] + node_levels
    levels, slab_pieces, mids, band_rho, order, events = _sweep(m, kern, lv)
    nsl = len(levels)
    owners, S, counts = _sample_bands(m, kern, levels, mids, band_rho)
    uf = UnionFind()
    for o in owners:
        uf.find(o)
    # the unbounded region: top slab band and every last band
    for s in range(nsl):
        uf.union((nsl - 1, 0), (s, len(order[s])))
    etol = kern.level_tol(levels[-1])
    touches_axis = _join_bands(m, kern, levels, order, events, uf, etol)
    regions = _recounted_regions(m, kern, uf, owners, counts, S, touches_axis, (nsl - 1, 0))
    return regions, np.array([float(v) for v in levels])
