"""The regions of the workspace section and their numbers of IK solutions.

The regions of the half-plane section bounded by the critical-value curves
are found by an exact sweep in ``|z|`` (:func:`workspace_regions`), not by a
grid: the curves are cut into pieces on which ``|z|`` is monotone
(:mod:`cuspidal.workspace.float_pieces`), the levels of the pieces' ends and of the
nodes cut the half-plane into slabs in which the pieces keep their order,
every band between consecutive pieces is sampled once with
:func:`cuspidal.model.ik.n_ik`, and the bands of neighbouring slabs are joined (a
union-find) through the gaps of the level between them.  Where doubles
cannot resolve the sweep (next to a separating surface), it is redone at
raised precision with exact counts (see :func:`workspace_regions`).
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from cuspidal.base.budgets import FLOAT_MAX_SWEEPS
from cuspidal.base.tolerances import (
    EVENT_DECIMALS,
    EVENT_MERGE_TOL,
    LEVEL_TOL,
    OFFSET_FLOAT_SWEEP_MAX_R3,
    PRECISE_DPS,
)
from cuspidal.base.validation import check_supported
from cuspidal.features.cusps import cusp_points
from cuspidal.features.general_cusps import general_cusp_points
from cuspidal.features.general_nodes import general_node_points
from cuspidal.features.nodes import node_points
from cuspidal.features.sextic import CuspPoints
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.ik import exact_n_ik, n_ik
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.workspace import float_pieces, general_pieces
from cuspidal.workspace.float_pieces import (
    Piece,
    abs_z,
    level_crossings,
    monotone_pieces,
    swap_levels,
)
from cuspidal.workspace.offset_crossings import crossing_levels
from cuspidal.workspace.precise_offset import PreciseOffsetPieces
from cuspidal.workspace.precise_sweep import PreciseCurves, PreciseKernel, PrecisePieces
from cuspidal.workspace.region_sweep import Region, _sweep_regions

__all__ = ["Regions", "workspace_regions"]

#: ``10^EVENT_DECIMALS``, as :func:`numpy.round` scales by it.
_EVENT_SCALE = 10.0 ** EVENT_DECIMALS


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
        The nodes of the critical curves (:func:`cuspidal.features.nodes.node_points`),
        whose levels the sweep uses.
    """

    regions: tuple[Region, ...]
    levels: np.ndarray = field(repr=False)
    nodes: CuspPoints = field(repr=False)
    #: Whether the raised-precision route found them (the sweep in doubles failed
    #: its checks or is not trusted).
    precise: bool = field(default=False, repr=False, compare=False)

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

    precise = False  # levels and samples are doubles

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

    def rhos_at(self, th2: list, branch: list) -> list[float]:
        """``rho`` of the curve points at the parameters ``th2`` of the pieces of ``branch``."""
        if not th2:
            return []
        return abs_z(self.m, np.array(th2, dtype=float), np.array(branch))[0].tolist()

    def swap_levels(self, ps, z_a, z_b) -> list:
        return swap_levels(self.m, ps, z_a, z_b)

    def merge(self, values) -> list:
        """The distinct ``rho`` of one event line (rounded, merged to rounding)."""
        vals = [float(v) for v in values]
        if all(map(math.isfinite, vals)):  # np.round's operations (rint(v 10^d) / 10^d) in floats
            pts = sorted({float(round(v * _EVENT_SCALE)) / _EVENT_SCALE for v in vals})
        else:
            pts = np.unique(np.round(np.array(vals), EVENT_DECIMALS)).tolist()
        merged: list = []
        for v in pts:
            if not merged or v - merged[-1] > EVENT_MERGE_TOL * max(1.0, v):
                merged.append(v)
        return merged

    def count(self, S) -> np.ndarray:
        return n_ik(self.m, S[:, 0].astype(float), S[:, 1].astype(float))

    def exact_count(self, S) -> np.ndarray:
        return exact_n_ik(self.m, S[:, 0].astype(float), S[:, 1].astype(float))


def workspace_regions(m: Manipulator) -> Regions:
    """Regions of the section with their numbers of IK solutions.

    Method: an exact sweep of the upper half-plane ``z >= 0`` (the section
    is symmetric in ``z``).  Along each critical curve ``|z|`` is monotone
    between its special points (``theta2 in {0, pi/2, pi}``, cusps, the
    points with ``A = 0``: along the curve parametrised by ``t``,
    ``dZ/dt`` is proportional to ``t (t^2 + 1) D A S(t)``); adding the levels
    of the nodes (computed exactly, :func:`cuspidal.features.nodes.node_points`), the
    curve pieces keep their order between consecutive levels.  In each slab
    the bands between consecutive pieces are sampled once (``n_ik``), and
    bands of neighbouring slabs are joined through the gaps of the event
    line.  Tiny regions (near cusps, near the images of singular lines) are
    found because their bounding pieces are, whatever their size.

    With an offset ``r3 != 0`` the same sweep runs on the pieces of
    :mod:`cuspidal.workspace.offset_pieces` (the critical curves over ``theta3``,
    between the folds on ``z = 0``; the section keeps its symmetry
    ``z -> -z``), with the crossings of the pieces found directly
    (:func:`cuspidal.workspace.offset_crossings.crossing_levels`) added to the node levels.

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
        SUPPORTED_MAX]`` (:mod:`cuspidal.base.validation`).
    RuntimeError
        If the sweep fails its own consistency checks (two samples of one
        region with different counts, cusps without a region of four
        solutions, crossings that cannot be ordered) in doubles and at every
        precision of :data:`~cuspidal.base.tolerances.PRECISE_DPS` (a safety net:
        not seen in the seeded near-surface scans).

    Notes
    -----
    Next to a separating surface some regions are thinner than the rounding
    of doubles (at normalised distance ``eps`` from ``disc_S`` the swallowtail
    with four solutions is about ``eps^(3/2)`` wide), and the sweep in doubles
    fails its checks.  It is then redone at 40, then 80 digits
    (:class:`cuspidal.workspace.precise_sweep.PrecisePieces`): the cusps from a certified
    isolation of the sextic's real roots, the levels of the pieces' ends and
    of the nodes in closed form, the crossings by a bracketed iteration, and
    every sample counted exactly (:func:`cuspidal.model.ik.exact_n_ik_rational`).
    That route takes about 0.1 to 0.4 s.  With an offset the same route runs on
    :class:`cuspidal.workspace.precise_offset.PreciseOffsetPieces` (about 0.2 to
    1.5 s), and is taken directly beyond ``|r3| =``
    :data:`~cuspidal.base.tolerances.OFFSET_FLOAT_SWEEP_MAX_R3`, where doubles
    cannot order the pieces.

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
    model = MODELS[model_of(m)]
    if model.route is not None:
        return model.route(m)
    for name in ("d3", "d4", "r2"):
        check_supported(name, getattr(m, name))
    nodes = node_points(m)
    try:
        if not model.float_ok(m):
            raise RuntimeError(f"the sweep of {m} in doubles is not trusted (ill-conditioned)")
        node_levels = [abs(float(z)) for z in nodes.z] + model.crossing_levels(m)
        regions, levels = _sweep_regions(m, _FloatKernel(m), node_levels)
        precise = False
    except RuntimeError as exc:
        if model.precise is None:
            raise
        precise = True
        # the certified route: the same sweep at raised precision, samples counted exactly
        problem = str(exc)
        for dps in PRECISE_DPS:
            kern = PreciseKernel(m, dps, model.precise)
            try:
                regions, levels = _sweep_regions(m, kern, kern.geo.node_levels())
                break
            except RuntimeError as exc2:
                problem = f"{exc2} (at {dps} digits)"
        else:
            raise RuntimeError(problem) from None
    regions.sort(key=lambda r: (r.bounded, r.n_ik, r.sample))  # the outside first
    return Regions(tuple(regions), levels, nodes, precise)


class _WholeSectionKernel(_FloatKernel):
    """The float kernel on the pieces of :mod:`cuspidal.workspace.general_pieces`, whose
    height is ``h = z - floor``: the samples are counted at ``z = h + floor``."""

    def __init__(self, m: Manipulator):
        self.m = m
        self.model = float_pieces.MODELS[Model.GENERAL]
        self.floor = general_pieces.floor(m)
        self.pieces = monotone_pieces(m, self.model)
        self.has_cusps = len(general_cusp_points(m)) > 0
        self.max_sweeps = FLOAT_MAX_SWEEPS
        self.fracs = (0.5, 0.02, 0.25, 0.75, 0.98)

    def crossings(self, pieces: list[Piece], levels) -> np.ndarray:
        return level_crossings(self.m, pieces, np.array(levels, dtype=float), self.model)

    def rhos_at(self, th3: list, branch: list) -> list[float]:
        if not th3:
            return []
        return abs_z(self.m, np.array(th3, dtype=float), np.array(branch), self.model)[0].tolist()

    def swap_levels(self, ps, z_a, z_b) -> list:
        return swap_levels(self.m, ps, z_a, z_b, self.model)

    def count(self, S) -> np.ndarray:
        return n_ik(self.m, S[:, 0].astype(float), S[:, 1].astype(float) + self.floor)

    def exact_count(self, S) -> np.ndarray:
        return exact_n_ik(self.m, S[:, 0].astype(float), S[:, 1].astype(float) + self.floor)


def check_general_supported(m: Manipulator) -> None:
    """``d3, d4`` and the non-zero ``|r2|, |r3|, |r4|`` in the supported range of the lengths.

    A general 3R may have ``r2 <= 0`` (the offsets along the axes have a
    sign); their sizes have the range of :func:`cuspidal.base.validation.check_supported`.
    """
    for name in ("d3", "d4"):
        check_supported(name, getattr(m, name))
    for name in ("r2", "r3", "r4"):
        v = getattr(m, name)
        if v != 0.0:
            check_supported(f"|{name}|", abs(v))


def general_workspace_regions(m: Manipulator) -> Regions:
    """The regions of the whole section by the general model (any manipulator).

    A general 3R has no symmetry ``z -> -z``: the same sweep runs on the
    pieces of :mod:`cuspidal.workspace.general_pieces` over the height ``h = z
    - floor`` (its axis ``h = 0`` lies below the workspace), the nodes of
    :func:`cuspidal.features.general_nodes.general_node_points` giving the
    levels where pieces cross (the sweep finds a missed one itself).  Each
    region is found once: every :class:`Region` has ``symmetric=True`` (it is
    counted once in :attr:`Regions.n_regions`; ``sample`` has its true ``z``,
    of either sign) and ``levels`` are values of ``z``.  On the paper's
    family and the offset it gives their regions, each mirror pair as two.

    Raises
    ------
    ValueError
        If ``d3``, ``d4`` or ``|r2|, |r3|, |r4|`` (when not 0) are outside the
        supported range (:func:`check_general_supported`).
    ModelNotAvailable
        For ``sin alpha2 = 0`` or a degenerate singular set.
    RuntimeError
        If the sweep fails its consistency checks (there is no
        raised-precision route for this model).

    Examples
    --------
    >>> general_workspace_regions(Manipulator(2, 1.5, 1)).counts()  # as workspace_regions
    [0, 2, 4]
    """
    check_manipulator(m)
    check_general_supported(m)
    kern = _WholeSectionKernel(m)
    nodes = general_node_points(m)
    regions, levels = _sweep_regions(m, kern, [float(z) - kern.floor for z in nodes.z])
    regions = [replace(r, sample=(r.sample[0], r.sample[1] + kern.floor), symmetric=True)
               for r in regions]
    regions.sort(key=lambda r: (r.bounded, r.n_ik, r.sample))  # the outside first
    return Regions(tuple(regions), levels + kern.floor, nodes)


@dataclass(frozen=True)
class SweepModel:
    """What a model provides to the sweep beyond its pieces: the levels where two
    pieces cross that are not nodes found by :func:`cuspidal.features.nodes.node_points`,
    its pieces at raised precision (a :class:`cuspidal.workspace.precise_sweep.PreciseCurves`
    taking ``(m, dps)``, for the route of :mod:`cuspidal.workspace.precise_sweep`), or None,
    and whether the sweep in doubles is trusted for ``m`` (else the raised precision
    is taken directly)."""

    crossing_levels: Callable[[Manipulator], list[float]]
    precise: Callable[[Manipulator, int], PreciseCurves] | None
    float_ok: Callable[[Manipulator], bool]
    #: A model whose section has no symmetry ``z -> -z`` has its own route
    #: (the sweep of the whole section, :func:`general_workspace_regions`).
    route: Callable[[Manipulator], Regions] | None = None


def _no_levels(m: Manipulator) -> list[float]:
    """No crossing of pieces beyond the nodes (the paper's family)."""
    del m
    return []


def _always(m: Manipulator) -> bool:
    """The sweep in doubles is trusted (its own checks decide)."""
    del m
    return True


def _offset_float_ok(m: Manipulator) -> bool:
    """Doubles are trusted up to ``|r3| = OFFSET_FLOAT_SWEEP_MAX_R3`` (see there)."""
    return abs(m.r3) <= OFFSET_FLOAT_SWEEP_MAX_R3


#: The sweep's part of each model of the library.  With an offset the pieces'
#: crossings are found directly (:func:`cuspidal.workspace.offset_crossings.crossing_levels`),
#: and beyond ``|r3| = OFFSET_FLOAT_SWEEP_MAX_R3`` the raised precision is taken directly.
MODELS: dict[Model, SweepModel] = ModelTable("the workspace regions", {
    Model.FAMILY: SweepModel(_no_levels, PrecisePieces, _always),
    Model.OFFSET: SweepModel(crossing_levels, PreciseOffsetPieces, _offset_float_ok),
    Model.GENERAL: SweepModel(_no_levels, None, _always, route=general_workspace_regions),
})
