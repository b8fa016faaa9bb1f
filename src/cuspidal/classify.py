"""One call that classifies a manipulator by every criterion of the paper."""
from __future__ import annotations

import json
import textwrap
from dataclasses import asdict, dataclass, replace

import numpy as np

from . import surfaces, tolerances
from .aspects import aspects
from .curve_pieces import certified_cusp_count
from .cusps import count_cusps
from .kinematics import Manipulator
from .offset_degeneracy import offset_events
from .regions import workspace_regions
from .singularities import homotopy_class, is_generic, singular_curves
from .tolerances import SIDE_DISTANCES, SUPPORTED_MAX, SUPPORTED_MIN
from .validation import check_supported

__all__ = [
    "Classification",
    "classify",
    "degenerate_surface",
    "surfaces_on",
    "side_points",
    "surface_distances",
    "SURFACES",
    "DEGENERACY_TOL",
    "UnresolvedError",
    "check_offset_supported",
    "OFFSET_SIDES_NOTE",
]

#: Width of the text of :meth:`Classification.__str__` (a layout choice, not a tolerance).
_TEXT_WIDTH = 96


class UnresolvedError(RuntimeError):
    """The regions of a manipulator's workspace could not be resolved.

    An internal safety net, not an expected outcome: raised by
    :func:`classify` only when the sweep of the section fails its own
    consistency checks (two samples of one region with different numbers of
    solutions, or cusps without a region of four solutions) in doubles *and*
    at every raised precision of :data:`cuspidal.tolerances.PRECISE_DPS`.  No
    manipulator of the seeded near-surface scans (2,040 points at distances 0
    and 1e-12 ... 1e-3 of every surface) nor of the cell sweep of ``make
    data`` raises it.  The message names the nearest separating surface; such
    a manipulator is not put in a class.

    Attributes
    ----------
    surfaces_on : tuple of str
        The surfaces within :data:`DEGENERACY_TOL` of the manipulator (as in
        :attr:`Classification.surfaces_on`); empty if none.
    sides : tuple of two Classification, or None
        For a manipulator on a surface, the classifications just off it on
        each side (as :attr:`Classification.sides`), which the message also
        summarises: what lies on both sides is known even where the point
        itself is not resolved.
    """

    def __init__(self, message: str, surfaces_on: tuple[str, ...] = (),
                 sides: tuple | None = None):
        super().__init__(message)
        self.surfaces_on = surfaces_on
        self.sides = sides


#: A manipulator whose normalised distance ``|p| / |grad p|`` to a separating
#: surface ``p = 0`` is below this value is reported as degenerate (the value
#: and its reason are in :mod:`cuspidal.tolerances`).
DEGENERACY_TOL = tolerances.DEGENERACY_TOL


@dataclass(frozen=True)
class Classification:
    """The classification of one manipulator (paper, Sections 2 and 4).

    On a separating surface (``surfaces_on`` not empty) a property changes:
    the counts of the point itself are those of the limit configuration, and
    are not a class of the paper.  Two conventions follow and are the same
    throughout the book:

    * ``n_cusps`` on a surface is the certified count of the point itself
      (:func:`cuspidal.curve_pieces.certified_cusp_count`: the sextic's real
      roots isolated exactly), which for a float point within rounding of
      ``cusp_on_z0_minus``/``cusp_on_z0_plus`` (a cusp on ``z = 0``) or
      ``lead_S`` is one side's count; exactly on ``disc_S`` two cusps merge
      into one point.  :attr:`sides` gives both sides.
    * On ``d4 = d3`` the F1 lines are tangent to F2 and ``n_aspects_merged``
      counts the torus of the point itself (3 for Table 4 (c), ``d3 = d4 =
      0.21``), while the paper prints 4, the count of the side ``d4 > d3``
      (``sides[1]``: the non-generic side; ``sides[0]``, ``d4 < d3``, has 2).
      The paper's Table 4 (c) is thus read as the limit from ``d4 > d3``.

    Attributes
    ----------
    d3, d4, r2 : float
        The manipulator.
    n_cusps : int
        Cusp points in the half-plane section ``(rho >= 0, z)``.
    n_nodes : int
        Nodes (two distinct double roots) in the section.
    n_aspects : int
        Components of the torus minus the singular set (the definition).
    n_aspects_merged : int
        The same with regions touching only at a crossing point taken as one;
        the paper's counts agree with this convention.
    generic : bool
        No crossing of singular curves (paper, Section 2.3).
    n_ik_max : int
        2 (binary) or 4 (quaternary).
    homotopy : str or None
        ``'n(n2,n3)'`` for generic quaternary manipulators, else None.
    void : bool
        A region with no solution enclosed inside the workspace section.
    n_regions : int
        Regions of the section bounded by the critical curves.
    region_counts : tuple of int
        Their numbers of IK solutions, sorted.
    cuspidal : bool
        ``n_cusps > 0`` (the characterisation of the paper's reference [9]).
    degenerate : str or None
        The separating surface the manipulator lies on (within
        :data:`DEGENERACY_TOL`; the first of :attr:`surfaces_on`), or
        ``'tangency of singular curves'``, or None.
    surfaces_on : tuple of str
        The labels of *every* separating surface of the catalogue within
        :data:`DEGENERACY_TOL` (empty for a non-degenerate manipulator; a
        point where surfaces meet is on several).
    sides : tuple of two Classification, or None
        For a manipulator on a surface (``surfaces_on`` not empty): the
        classifications of the manipulators just off the first surface on
        each side, ``(p < 0 side, p > 0 side)``, at a distance along its
        normal where both are non-degenerate, with the side of every
        surface certified by exact rational signs (:func:`side_points`).
        None when not on a surface, or when no such pair was found (then
        :attr:`sides_note` says why).
    sides_note : str or None
        How the sides were found (distance along the normal) or why not.
    r3 : float
        The offset (0 for the paper's family).  With ``r3 != 0`` (the paper's
        future work) ``generic`` and ``homotopy`` are read from the singular
        arcs (:mod:`cuspidal.offset`), and ``surfaces_on`` / ``degenerate``
        name the near-coincident events of the manipulator's own critical
        curves (:func:`cuspidal.offset_degeneracy.offset_events`: the
        separating surfaces of the four-parameter family are not known in
        closed form); ``sides`` is then None.  ``as_dict`` (and the JSON)
        has the key ``r3``, after ``r2``, only when ``r3 != 0``, so the
        output of ``r3 = 0`` is unchanged.
    """

    d3: float
    d4: float
    r2: float
    n_cusps: int
    n_nodes: int
    n_aspects: int
    n_aspects_merged: int
    generic: bool
    n_ik_max: int
    homotopy: str | None
    void: bool
    n_regions: int
    region_counts: tuple[int, ...]
    cuspidal: bool
    degenerate: str | None
    surfaces_on: tuple[str, ...] = ()
    sides: tuple[Classification, Classification] | None = None
    sides_note: str | None = None
    r3: float = 0.0

    @property
    def kind(self) -> str:
        """``'binary'`` or ``'quaternary'``."""
        return "quaternary" if self.n_ik_max == 4 else "binary"

    def as_dict(self) -> dict:
        """A JSON-ready dictionary."""
        d = asdict(self)
        r3 = d.pop("r3")
        if r3 != 0.0:  # the key only with an offset, after r2: the output of r3 = 0 is unchanged
            d = {k: v for key, val in d.items()
                 for k, v in ([(key, val), ("r3", r3)] if key == "r2" else [(key, val)])}
        d["region_counts"] = list(self.region_counts)
        d["surfaces_on"] = list(self.surfaces_on)
        d["sides"] = None if self.sides is None else [s.as_dict() for s in self.sides]
        d["kind"] = self.kind
        return d

    def to_json(self) -> str:
        return json.dumps(self.as_dict(), indent=2, sort_keys=False)

    def __str__(self) -> str:
        cls = self.homotopy if self.homotopy else ("n.g." if not self.generic else "-")
        lines = [
            f"manipulator   d3 = {self.d3:g}, d4 = {self.d4:g}, r2 = {self.r2:g}"
            + (f", r3 = {self.r3:g}" if self.r3 != 0.0 else "") + " (d2 = 1)",
            f"cuspidal      {'yes' if self.cuspidal else 'no'} ({self.n_cusps} cusp points)",
            f"IK solutions  {self.kind} (at most {self.n_ik_max})",
            f"generic       {'yes' if self.generic else 'no'}",
            f"aspects       {self.n_aspects_merged} (merged at crossings), {self.n_aspects} (strict)",
            f"homotopy      {cls}",
            f"nodes         {self.n_nodes}",
            f"regions       {self.n_regions} with {list(self.region_counts)} solutions",
            f"void          {'yes' if self.void else 'no'}",
            f"degenerate    {self.degenerate if self.degenerate else 'no'}",
        ]
        for name in self.surfaces_on[1:]:
            lines.append(f"              also on {name}")
        if self.surfaces_on:
            if self.sides is None:
                lines.append(f"sides         not found ({self.sides_note})")
            else:
                lines.append(textwrap.fill(f"sides         {self.sides_note}", _TEXT_WIDTH,
                                           subsequent_indent=" " * 14))
                for label, side in zip(("p < 0", "p > 0"), self.sides):
                    lines.append(textwrap.fill(f"  {label}: " + side.summary(), _TEXT_WIDTH,
                                               subsequent_indent=" " * 9))
        return "\n".join(lines)

    def summary(self) -> str:
        """One line: the manipulator and its class."""
        cls = self.homotopy if self.homotopy else ("n.g." if not self.generic else "-")
        r3 = f", r3 = {self.r3:.12g}" if self.r3 != 0.0 else ""
        return (f"d3 = {self.d3:.12g}, d4 = {self.d4:.12g}, r2 = {self.r2:.12g}{r3}: "
                f"{self.n_cusps} cusps, {self.kind}, {'generic' if self.generic else 'non-generic'}, "
                f"aspects {self.n_aspects_merged} ({self.n_aspects} strict), homotopy {cls}, "
                f"{self.n_nodes} nodes, regions {list(self.region_counts)}, "
                f"void {'yes' if self.void else 'no'}")


def _disc_s(d3, d4, r2):
    """The factor of the discriminant of the cusp sextic where two cusps merge."""
    return surfaces.surface("disc_S").value(d3, d4, r2)


_DEGENERACY = tuple(s for s in surfaces.CATALOGUE if s.role in surfaces.DEGENERACY_ROLES)

#: Separating surfaces ``p(d3, d4, r2) = 0`` where a property of the
#: classification changes, ``label -> p`` (a view of the catalogue
#: :mod:`cuspidal.surfaces`, roles :data:`cuspidal.surfaces.DEGENERACY_ROLES`):
#: the five surfaces of level 3 of the CAD of parameter space, where the
#: number of cusps may change (two of them, ``cusp_on_z0_minus`` and
#: ``cusp_on_z0_plus``, are also where the F1 lines touch the F2 curves), and
#: ``d3 = d4``, where the singular lines ``d3 + d4 cos theta3 = 0`` appear
#: (aspects, genericity).
SURFACES = {s.label: s.value for s in _DEGENERACY}
_BY_LABEL = {s.label: s for s in _DEGENERACY}


def surface_distances(d3: float, d4: float, r2: float) -> dict[str, float]:
    """Normalised distances ``|p| / |grad p|`` to each of :data:`SURFACES`.

    A first-order estimate of the Euclidean distance in ``(d3, d4, r2)``,
    with the analytic gradient (:meth:`cuspidal.surfaces.Surface.distance`).
    """
    return {s.label: s.distance(d3, d4, r2) for s in _DEGENERACY}


def surfaces_on(d3: float, d4: float, r2: float, tol: float = DEGENERACY_TOL) -> tuple[str, ...]:
    """Labels of every surface of :data:`SURFACES` within ``tol`` of the point.

    In catalogue order; :func:`degenerate_surface` is the first of them.

    Examples
    --------
    >>> surfaces_on(0.21, 0.21, 0.2)
    ('d3 = d4 (the F1 lines appear)',)
    """
    return tuple(name for name, d in surface_distances(d3, d4, r2).items() if d < tol)


def degenerate_surface(d3: float, d4: float, r2: float, tol: float = DEGENERACY_TOL):
    """Name of the separating surface through ``(d3, d4, r2)``, or None.

    The manipulator is degenerate when its normalised distance to one of
    :data:`SURFACES` is below ``tol`` (default :data:`DEGENERACY_TOL`); the
    first such surface, in the catalogue's order, is named (a point where two
    surfaces meet is on both, and which of two distances of the order of the
    rounding error is smaller means nothing).

    Examples
    --------
    Table 4 (c) of the paper is printed with ``d3 = d4 = 0.21``:

    >>> degenerate_surface(0.21, 0.21, 0.2)
    'd3 = d4 (the F1 lines appear)'
    """
    dist = surface_distances(d3, d4, r2)
    return next((name for name, d in dist.items() if d < tol), None)


def _unresolved(m: Manipulator, problem: str):
    """Raise :class:`UnresolvedError` for ``m``, naming the nearest surface."""
    dist = surface_distances(m.d3, m.d4, m.r2)
    name = min(dist, key=dist.get)
    raise UnresolvedError(
        f"the workspace of {m} could not be resolved ({problem}); it lies "
        f"at normalised distance {dist[name]:.1e} from the separating surface "
        f"'{name}' (degenerate below {DEGENERACY_TOL:g})"
    )


def classify(m: Manipulator | tuple) -> Classification:
    """Classify a manipulator by every criterion of the paper.

    Parameters
    ----------
    m : Manipulator or (d3, d4, r2) or (d3, d4, r2, r3)
        With an offset ``r3 != 0`` (the paper's future work) the same fields
        are computed on the singular arcs of :mod:`cuspidal.offset`; the
        degeneracy is then read from the manipulator's own critical curves
        (:func:`cuspidal.offset_degeneracy.offset_events`).

    Returns
    -------
    Classification

    Raises
    ------
    TypeError
        If ``m`` is neither a Manipulator nor a triple (or quadruple) of lengths.
    ValueError
        If a length is not a finite real > 0, or outside the supported range
        ``[SUPPORTED_MIN, SUPPORTED_MAX] = [1e-5, 1e5]`` of
        :mod:`cuspidal.tolerances` (the message names the parameter and the
        range); if ``r3`` is not a finite real, or ``r3 != 0`` with ``|r3|``
        outside that range.
    UnresolvedError
        A safety net (see :class:`UnresolvedError`): where the sweep in doubles
        fails its checks (regions thinner than the rounding of doubles, next
        to a separating surface) it is redone at raised precision with exact
        counts, and this is raised only if that fails too; never a wrong count.

    Examples
    --------
    The manipulator of the paper's Figure 1:

    >>> from cuspidal import Manipulator
    >>> c = classify(Manipulator(d3=2, d4=1.5, r2=1))
    >>> c.n_cusps, c.kind, c.generic, c.homotopy
    (4, 'quaternary', True, '2(1,0)')

    With an offset ``r3`` (a quadruple, or ``Manipulator(..., r3=...)``):

    >>> c = classify((0.21, 0.25, 0.19, 1.0))      # Table 4 (b) with r3 = 1
    >>> c.n_cusps, c.homotopy, c.r3
    (6, '1(0,0)+2(1,0)', 1.0)
    """
    if not isinstance(m, Manipulator):
        if isinstance(m, (str, bytes)) or not isinstance(m, (tuple, list, np.ndarray)) \
                or len(m) not in (3, 4):
            raise TypeError(f"m must be a Manipulator or a triple (d3, d4, r2) (or (d3, d4, r2, r3)); "
                            f"got {m!r} of type {type(m).__name__}")
        m = Manipulator(*m)
    for name in ("d3", "d4", "r2"):
        check_supported(name, getattr(m, name))
    if m.r3 != 0.0:
        check_offset_supported(m.r3)
        return _classify_offset(m)
    try:
        c = _classify_point(m)
    except UnresolvedError as exc:
        on = surfaces_on(m.d3, m.d4, m.r2)
        if not on:
            raise
        sides, note = _sides(m, on)
        text = str(exc)
        if sides is not None:
            text += ("; just off the surface: p < 0: " + sides[0].summary()
                     + "; p > 0: " + sides[1].summary() + f" ({note})")
        raise UnresolvedError(text, surfaces_on=on, sides=sides) from None
    if not c.surfaces_on:
        return c
    sides, note = _sides(m, c.surfaces_on)
    return replace(c, sides=sides, sides_note=note)


def side_points(m: Manipulator, label: str, delta: float):
    """The two points at distance ``delta`` from ``m`` along the unit normal of a surface.

    Returns ``(minus, plus)`` as ``(d3, d4, r2)`` triples, ``minus`` on the
    side where the surface's polynomial is negative (by its exact sign), or
    None if the two points are not on opposite sides exactly, or leave the
    supported range.
    """
    surf = _BY_LABEL[label]
    g = np.asarray(surf.gradient(m.d3, m.d4, m.r2), dtype=float)
    norm = float(np.sqrt(g @ g))
    if not np.isfinite(norm) or norm == 0.0:
        return None
    n = g / norm
    p = np.array(m.params)
    a, b = tuple(map(float, p - delta * n)), tuple(map(float, p + delta * n))
    for q in (a, b):
        if not all(SUPPORTED_MIN <= v <= SUPPORTED_MAX for v in q):
            return None
    sa, sb = surf.exact_sign(*a), surf.exact_sign(*b)
    if sa * sb >= 0:
        return None
    return (a, b) if sa < 0 else (b, a)


def _sides(m: Manipulator, on: tuple[str, ...]):
    """Classifications just off the first surface of ``on``, on both sides.

    Tries the distances :data:`cuspidal.tolerances.SIDE_DISTANCES` (relative to
    ``min(1, |p|)``) in order; a pair is accepted when both points classify
    (no :class:`UnresolvedError`), neither is degenerate, and the exact sign of
    every other surface of :data:`SURFACES` is the same at both points (so
    the segment between them crosses the surfaces of ``on`` only, to first
    order).  Returns ``(sides, note)``.
    """
    scale = min(1.0, float(np.linalg.norm(m.params)))
    tried = []
    for f in SIDE_DISTANCES:
        delta = f * scale
        pts = side_points(m, on[0], delta)
        if pts is None:
            tried.append(f"{delta:.0e}: not on both sides")
            continue
        others = [s for s in _DEGENERACY if s.label not in on]
        if any(s.exact_sign(*pts[0]) != s.exact_sign(*pts[1]) for s in others):
            tried.append(f"{delta:.0e}: crosses another surface")
            continue
        try:
            out = tuple(_classify_point(Manipulator(*q)) for q in pts)
        except UnresolvedError:
            tried.append(f"{delta:.0e}: unresolved")
            continue
        if any(c.surfaces_on for c in out):
            tried.append(f"{delta:.0e}: a side is degenerate")
            continue
        poly = str(_BY_LABEL[on[0]].polynomial).replace("**", "^")
        return out, (f"at distance {delta:.1e} along the normal of the surface p = 0, "
                     f"p = {poly} (sides certified by exact signs)")
    return None, "; ".join(tried)


def check_offset_supported(r3: float) -> None:
    """Raise :class:`ValueError` unless ``r3 = 0`` or ``|r3|`` is in the supported range.

    The same range ``[SUPPORTED_MIN, SUPPORTED_MAX]`` as the lengths, for the
    same reason (the floating-point sweep); ``r3`` itself is any finite real
    (:func:`cuspidal.validation.validate_offset`), of either sign.
    """
    if r3 != 0.0 and not SUPPORTED_MIN <= abs(r3) <= SUPPORTED_MAX:
        raise ValueError(f"r3 must be 0 or of absolute value in the supported range "
                         f"[{SUPPORTED_MIN:g}, {SUPPORTED_MAX:g}] (lengths over d2; outside it the "
                         f"floating-point computations are not trustworthy); got {r3!r}")


#: The note of a degenerate manipulator with an offset (no sides are computed).
OFFSET_SIDES_NOTE = ("r3 != 0: no sides computed (the separating surfaces of the four-parameter "
                     "family are not known in closed form)")


def _unresolved_offset(m: Manipulator, problem: str, events: tuple[str, ...]):
    near = f"; near-coincident events: {', '.join(events)}" if events else ""
    raise UnresolvedError(
        f"the workspace of {m} could not be resolved ({problem}){near}; r3 != 0: the separating "
        "surfaces of the four-parameter family are not known in closed form, so the manipulator "
        "is not put in a class", surfaces_on=events)


def _classify_offset(m: Manipulator) -> Classification:
    """The classification of ``m`` with ``r3 != 0`` (no sides: see :data:`OFFSET_SIDES_NOTE`)."""
    try:
        events = offset_events(m)
    except (RuntimeError, ValueError) as exc:  # the arcs or pieces could not be built
        _unresolved_offset(m, str(exc), ())
    try:
        asp = aspects(m)
        generic = is_generic(m)
        n_cusps = int(count_cusps(m.d3, m.d4, m.r2, m.r3))
        regions = workspace_regions(m)
    except RuntimeError as exc:  # a consistency check of the crossings or of the sweep failed
        _unresolved_offset(m, str(exc), events)
    if n_cusps > 0 and regions.n_ik_max < 4:
        _unresolved_offset(m, "it has cusps but no region with four solutions was found", events)
    n_ik_max = regions.n_ik_max
    homotopy = homotopy_class(singular_curves(m)) if generic and n_ik_max == 4 else None
    degenerate = events[0] if events else None
    if degenerate is None and asp.tangency:
        degenerate = "tangency of singular curves"
    return Classification(
        d3=m.d3,
        d4=m.d4,
        r2=m.r2,
        n_cusps=n_cusps,
        n_nodes=len(regions.nodes),
        n_aspects=asp.n_aspects,
        n_aspects_merged=asp.n_aspects_merged,
        generic=generic,
        n_ik_max=n_ik_max,
        homotopy=homotopy,
        void=regions.void,
        n_regions=regions.n_regions,
        region_counts=tuple(regions.counts()),
        cuspidal=n_cusps > 0,
        degenerate=degenerate,
        surfaces_on=events,
        sides=None,
        sides_note=OFFSET_SIDES_NOTE if events else None,
        r3=m.r3,
    )


def _classify_point(m: Manipulator) -> Classification:
    """The classification of ``m`` itself (no sides)."""
    try:
        asp = aspects(m)
    except RuntimeError as exc:  # the crossings of the singular curves could not be followed
        _unresolved(m, str(exc))
    generic = is_generic(m)
    on = surfaces_on(m.d3, m.d4, m.r2)
    n_cusps = int(count_cusps(m.d3, m.d4, m.r2))
    try:
        regions = workspace_regions(m)
        problem = None
        if on or (n_cusps > 0 and regions.n_ik_max < 4):
            # on a surface, or the float Sturm count contradicts the regions
            # (within rounding of disc_S): the certified count decides
            n_cusps = certified_cusp_count(m)
        if n_cusps > 0 and regions.n_ik_max < 4:
            problem = "it has cusps but no region with four solutions was found"
    except RuntimeError as exc:
        problem = str(exc)
    if problem is not None:
        _unresolved(m, problem)
    n_ik_max = regions.n_ik_max
    homotopy = homotopy_class(singular_curves(m)) if generic and n_ik_max == 4 else None
    degenerate = on[0] if on else None
    if degenerate is None and asp.tangency:
        degenerate = "tangency of singular curves"
    return Classification(
        d3=m.d3,
        d4=m.d4,
        r2=m.r2,
        n_cusps=n_cusps,
        n_nodes=len(regions.nodes),
        n_aspects=asp.n_aspects,
        n_aspects_merged=asp.n_aspects_merged,
        generic=generic,
        n_ik_max=n_ik_max,
        homotopy=homotopy,
        void=regions.void,
        n_regions=regions.n_regions,
        region_counts=tuple(regions.counts()),
        cuspidal=n_cusps > 0,
        degenerate=degenerate,
        surfaces_on=on,
    )
