"""The regions of the workspace section and their numbers of IK solutions.

The regions of the half-plane section bounded by the critical-value curves
are found by an exact sweep in ``|z|`` (:func:`workspace_regions`), not by a
grid: the curves are cut into pieces on which ``|z|`` is monotone
(:mod:`cuspidal.curve_pieces`), the levels of the pieces' ends and of the
nodes cut the half-plane into slabs in which the pieces keep their order,
every band between consecutive pieces is sampled once with
:func:`cuspidal.ik.n_ik`, and the bands of neighbouring slabs are joined (a
union-find) through the gaps of the level between them.  Where doubles
cannot resolve the sweep (next to a separating surface), it is redone at
raised precision with exact counts (see :func:`workspace_regions`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .curve_pieces import (
    Piece,
    PrecisePieces,
    abs_z,
    level_crossings,
    monotone_pieces,
    swap_levels,
)
from .cusps import CuspPoints, cusp_points
from .ik import exact_n_ik, exact_n_ik_rational, n_ik
from .kinematics import Manipulator, check_manipulator
from .nodes import node_points
from .numerics import UnionFind
from .offset_pieces import crossing_levels
from .tolerances import (
    EVENT_DECIMALS,
    EVENT_MERGE_TOL,
    FLOAT_MAX_SWEEPS,
    LEVEL_TOL,
    MAX_SWEEPS,
    PRECISE_DPS,
    PRECISE_MERGE_DIGITS_FRACTION,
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
        A region thinner than the spacing of doubles everywhere (next to a
        separating surface, resolved by the raised-precision route of
        :func:`workspace_regions`) has no interior double: its sample is an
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


class _FloatKernel:
    """The arithmetic of the sweep in doubles (the default route)."""

    def __init__(self, m: Manipulator):
        self.m = m
        self.pieces = monotone_pieces(m)
        self.has_cusps = len(cusp_points(m)) > 0
        # more sweeps in doubles are wasted: the raised precision resolves it
        self.max_sweeps = FLOAT_MAX_SWEEPS
        self.fracs = (0.5, 0.02, 0.25, 0.75, 0.98)  # of a slab's height, where orders are compared

    def level_tol(self, zmax) -> float:
        return LEVEL_TOL * max(1.0, zmax)

    def crossings(self, pieces: list[Piece], levels) -> np.ndarray:
        return level_crossings(self.m, pieces, np.array(levels, dtype=float))

    def rho_at(self, th2, branch):
        return float(abs_z(self.m, th2, branch)[0])

    def swap_levels(self, ps, z_a, z_b) -> list:
        return swap_levels(self.m, ps, z_a, z_b)

    def merge(self, values) -> list:
        """The distinct ``rho`` of one event line (rounded, merged to rounding)."""
        pts = np.unique(np.round(np.array(values, dtype=float), EVENT_DECIMALS)) if values else []
        merged: list = []
        for v in pts:
            if not merged or v - merged[-1] > EVENT_MERGE_TOL * max(1.0, v):
                merged.append(v)
        return merged

    def count(self, S) -> np.ndarray:
        return n_ik(self.m, S[:, 0].astype(float), S[:, 1].astype(float))

    def exact_count(self, S) -> np.ndarray:
        return exact_n_ik(self.m, S[:, 0].astype(float), S[:, 1].astype(float))


class _PreciseKernel:
    """The same sweep at ``dps`` digits (:class:`cuspidal.curve_pieces.PrecisePieces`),
    every sample counted exactly (:func:`cuspidal.ik.exact_n_ik_rational`)."""

    def __init__(self, m: Manipulator, dps: int):
        self.m = m
        self.geo = PrecisePieces(m, dps)
        self.pieces = self.geo.pieces
        self.has_cusps = self.geo.n_cusp_breaks > 0
        self.max_sweeps = MAX_SWEEPS
        # every node's level is known in closed form: the orders inside a slab
        # are a safety net, compared near its ends only
        self.fracs = (0.5, 0.02, 0.98)
        self.ctx = self.geo.ctx
        self.merge_tol = self.ctx.mpf(10) ** (-PRECISE_MERGE_DIGITS_FRACTION * dps)

    def level_tol(self, zmax):
        return self.geo.eps * max(1, zmax)

    def crossings(self, pieces, levels) -> np.ndarray:
        return np.array(self.geo.crossings(pieces, list(levels)), dtype=object)

    def rho_at(self, th2, branch):
        return self.geo.arc(th2, branch)[0]

    def swap_levels(self, ps, z_a, z_b) -> list:
        return self.geo.swap_levels(ps, z_a, z_b)

    def merge(self, values) -> list:
        merged: list = []
        for v in sorted(values):
            if not merged or v - merged[-1] > self.merge_tol * max(1, v):
                merged.append(v)
        return merged

    def count(self, S) -> np.ndarray:
        return exact_n_ik_rational(self.m, S[:, 0], S[:, 1])

    exact_count = count

    def sample_ok(self, rho: float, z: float, n: int) -> bool:
        """Whether the double point ``(rho, z)`` has ``n`` solutions exactly."""
        return int(exact_n_ik(self.m, rho, z)) == n


def _slabs(m: Manipulator, kern, lv: list):
    """Slabs between consecutive levels, their pieces ordered by rho.

    Returns ``levels, slab_pieces, mids, band_rho, order, swaps`` where
    ``swaps`` lists the levels of crossings found inside a slab (pieces whose
    order at a fraction ``kern.fracs`` of the slab's height differs from the
    order at its middle): empty when the levels are complete.
    """
    pieces = kern.pieces
    lv = sorted(lv)
    zmax = lv[-1]
    tol = kern.level_tol(zmax)  # the same tolerance as for ends on event lines
    keep = [lv[0]]
    for v in lv[1:]:
        if v - keep[-1] > tol:
            keep.append(v)
    levels = np.array(keep, dtype=float if isinstance(kern, _FloatKernel) else object)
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
    rho_all = kern.crossings([pieces[i] for i in all_p], all_l)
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
                swaps += kern.swap_levels([pieces[i] for i in idx], z_a, z_b)
    return levels, slab_pieces, [mm[0] for mm in mids], band_rho, order, swaps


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
    S = np.array(samples, dtype=float if isinstance(kern, _FloatKernel) else object)
    return owners, S, kern.count(S)


def _event_rho(m: Manipulator, kern, levels, order, etol):
    """``rho`` of every piece on every event line it touches (its end or a crossing).

    Returns ``touch`` (per level, the pieces touching it) and ``ends``
    (``(level, piece) -> rho``).
    """
    pieces = kern.pieces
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
                ends[(s, i)] = kern.rho_at(p.a, p.branch)
            elif abs(p.zb - ze) <= etol:
                ends[(s, i)] = kern.rho_at(p.b, p.branch)
            else:
                todo.append((s, i))
    crossed = kern.crossings([pieces[i] for _, i in todo], [levels[s] for s, _ in todo])
    ends.update({key: r if isinstance(kern, _PreciseKernel) else float(r)
                 for key, r in zip(todo, crossed)})
    return touch, ends


def _level_gaps(m: Manipulator, kern, level, rho_at: dict, etol):
    """The gaps of one event line and the ``rho``-intervals lying on a curve.

    Pieces lying along the event line (both ends on it, e.g. a cusp a hair
    below a curve's top) make the line part of the curve there, so the gaps
    inside their ``rho``-intervals (``flat``) join nothing.
    """
    flat = []
    for p in kern.pieces:
        if abs(p.za - level) <= etol and abs(p.zb - level) <= etol:
            ra = kern.rho_at(p.a, p.branch)
            rb = kern.rho_at(p.b, p.branch)
            flat.append((min(ra, rb), max(ra, rb)))
    values = list(rho_at.values()) + [v for f in flat for v in f]
    merged = kern.merge(values)
    gaps = [merged[0] / 2] if merged else [1.0]
    gaps += [(merged[i] + merged[i + 1]) / 2 for i in range(len(merged) - 1)]
    if merged:
        gaps.append(merged[-1] + 1)
    return gaps, flat


def _join_bands(m, kern, levels, order, uf: UnionFind, etol) -> set:
    """Join the bands of consecutive slabs through the gaps of each level.

    Returns the classes of the bands meeting the axis ``z = 0``.
    """
    touch, ends = _event_rho(m, kern, levels, order, etol)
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
    is counted exactly (:func:`cuspidal.ik.exact_n_ik`) and the regions are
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
    levels, slab_pieces, mids, band_rho, order = _sweep(m, kern, lv)
    nsl = len(levels)
    owners, S, counts = _sample_bands(m, kern, levels, mids, band_rho)
    uf = UnionFind()
    for o in owners:
        uf.find(o)
    # the unbounded region: top slab band and every last band
    for s in range(nsl):
        uf.union((nsl - 1, 0), (s, len(order[s])))
    etol = kern.level_tol(levels[-1])
    touches_axis = _join_bands(m, kern, levels, order, uf, etol)
    regions = _recounted_regions(m, kern, uf, owners, counts, S, touches_axis, (nsl - 1, 0))
    return regions, np.array([float(v) for v in levels])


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
        region with different counts, cusps without a region of four
        solutions, crossings that cannot be ordered) in doubles and at every
        precision of :data:`~cuspidal.tolerances.PRECISE_DPS` (a safety net:
        not seen in the seeded near-surface scans).

    Notes
    -----
    Next to a separating surface some regions are thinner than the rounding
    of doubles (at normalised distance ``eps`` from ``disc_S`` the swallowtail
    with four solutions is about ``eps^(3/2)`` wide), and the sweep in doubles
    fails its checks.  It is then redone at 40, then 80 digits
    (:class:`cuspidal.curve_pieces.PrecisePieces`): the cusps from a certified
    isolation of the sextic's real roots, the levels of the pieces' ends and
    of the nodes in closed form, the crossings by a bracketed iteration, and
    every sample counted exactly (:func:`cuspidal.ik.exact_n_ik_rational`).
    That route takes about 0.1 to 0.4 s.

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
    nodes = node_points(m)
    node_levels = [abs(float(z)) for z in nodes.z]
    if m.r3 != 0.0:  # the crossings of the pieces, found directly (offset_pieces)
        node_levels += crossing_levels(m)
    try:
        regions, levels = _sweep_regions(m, _FloatKernel(m), node_levels)
    except RuntimeError as exc:
        if m.r3 != 0.0:  # the raised-precision route is written for r3 = 0
            raise
        # the certified route: the same sweep at raised precision, samples counted exactly
        problem = str(exc)
        for dps in PRECISE_DPS:
            kern = _PreciseKernel(m, dps)
            try:
                regions, levels = _sweep_regions(m, kern, kern.geo.node_levels())
                break
            except RuntimeError as exc2:
                problem = f"{exc2} (at {dps} digits)"
        else:
            raise RuntimeError(problem) from None
    regions.sort(key=lambda r: (r.bounded, r.n_ik, r.sample))  # the outside first
    return Regions(tuple(regions), levels, nodes)
