"""The classification of a manipulator with an offset ``r3 != 0``.

:func:`cuspidal.classification.classify.classify` dispatches here.

The fields are computed on the singular arcs of :mod:`cuspidal.singular.offset`; the
degeneracy is read from the manipulator's own critical curves
(:func:`cuspidal.workspace.offset_degeneracy.offset_events`).
"""
from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

import numpy as np

from cuspidal.base.tolerances import PRECISE_DPS, SIDE_DISTANCES
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN
from cuspidal.classification.degeneracy import classify_sides
from cuspidal.classification.result import Classification, UnresolvedError
from cuspidal.features.aspects import aspects
from cuspidal.features.cusps import count_cusps
from cuspidal.features.nodes import node_points
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.offset_arcs import folds
from cuspidal.singular.singularities import is_generic, singular_curves
from cuspidal.singular.torus_curves import homotopy_class
from cuspidal.workspace.offset_degeneracy import (
    CUSPS_MERGE,
    FOLD_MERGE,
    LINE_FAMILY,
    NODE_ON_AXIS,
    NODES_MERGE,
    offset_events,
)
from cuspidal.workspace.offset_pieces import fold_merge_normal
from cuspidal.workspace.precise_offset import PreciseOffsetPieces
from cuspidal.workspace.regions import workspace_regions

__all__ = ["check_offset_supported", "OFFSET_SIDES_NOTE", "classify_offset", "offset_sides"]


def check_offset_supported(r3: float) -> None:
    """Raise :class:`ValueError` unless ``r3 = 0`` or ``|r3|`` is in the supported range.

    The same range ``[SUPPORTED_MIN, SUPPORTED_MAX]`` as the lengths, for the
    same reason (the floating-point sweep); ``r3`` itself is any finite real
    (:func:`cuspidal.base.validation.validate_offset`), of either sign.
    """
    if r3 != 0.0 and not SUPPORTED_MIN <= abs(r3) <= SUPPORTED_MAX:
        raise ValueError(f"r3 must be 0 or of absolute value in the supported range "
                         f"[{SUPPORTED_MIN:g}, {SUPPORTED_MAX:g}] (lengths over d2; outside it the "
                         f"floating-point computations are not trustworthy); got {r3!r}")


#: The note of a degenerate manipulator with an offset whose event has no known normal.
OFFSET_SIDES_NOTE = ("r3 != 0: no sides computed (the separating surfaces of the four-parameter "
                     "family are not known in closed form)")


def _unresolved_offset(m: Manipulator, problem: str, events: tuple[str, ...]):
    near = f"; near-coincident events: {', '.join(events)}" if events else ""
    raise UnresolvedError(
        f"the workspace of {m} could not be resolved ({problem}){near}; r3 != 0: the separating "
        "surfaces of the four-parameter family are not known in closed form, so the manipulator "
        "is not put in a class", surfaces_on=events)


def classify_offset(m: Manipulator) -> Classification:
    """The classification of ``m`` with ``r3 != 0``.

    On an event of :func:`~cuspidal.workspace.offset_degeneracy.offset_events`
    with a known normal (:data:`~cuspidal.workspace.offset_degeneracy.LINE_FAMILY`,
    :data:`~cuspidal.workspace.offset_degeneracy.FOLD_MERGE`) the classifications
    just off it on both sides are given (:func:`offset_sides`), as for ``r3 = 0``;
    where the point itself cannot be resolved, the :class:`UnresolvedError` names
    the event and carries (and summarises) the sides.  For the other events the
    sides are not computed (:data:`OFFSET_SIDES_NOTE`).
    """
    try:
        c, events = _classify_offset_point(m)
    except UnresolvedError as exc:
        if not exc.surfaces_on:
            raise
        sides, note = offset_sides(m, exc.surfaces_on)
        text = str(exc)
        if sides is None:
            raise UnresolvedError(f"{text}; sides: {note}", surfaces_on=exc.surfaces_on) from None
        text += ("; just off the event: p < 0: " + sides[0].summary()
                 + "; p > 0: " + sides[1].summary() + f" ({note})")
        raise UnresolvedError(text, surfaces_on=exc.surfaces_on, sides=sides) from None
    if not events:
        return c
    sides, note = offset_sides(m, events)
    return replace(c, sides=sides, sides_note=note)


def _classify_offset_point(m: Manipulator) -> tuple[Classification, tuple[str, ...]]:
    """The classification of ``m`` itself (no sides) and its events."""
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
    if regions.precise:  # doubles could not resolve the section: nor, perhaps, its cusps
        n_cusps = PreciseOffsetPieces(m, PRECISE_DPS[0]).n_cusps()
    if n_cusps > 0 and regions.n_ik_max < 4:
        _unresolved_offset(m, "it has cusps but no region with four solutions was found", events)
    homotopy = homotopy_class(singular_curves(m)) if generic and regions.n_ik_max == 4 else None
    c = Classification.from_parts(m, n_cusps=n_cusps, regions=regions, asp=asp, generic=generic,
                                  homotopy=homotopy, surfaces_on=events, sides=None,
                                  sides_note=OFFSET_SIDES_NOTE if events else None, r3=m.r3)
    return c, events


# --- the sides of an event ------------------------------------------------------

def _line_value(q) -> Fraction:
    """``p = d4^2 - d3^2 - r2^2`` at ``q = (d3, d4, r2, r3)``, exactly (rationals)."""
    d3, d4, r2 = (Fraction(float(v)) for v in q[:3])
    return d4 * d4 - d3 * d3 - r2 * r2


def _n_folds(q) -> int:
    """The number of folds (odd multiplicity, isolated exactly) of ``q``."""
    f = folds(Manipulator(*q))
    return int(np.sum(f.multiplicity % 2 == 1))


def _event_normals(m: Manipulator, event: str) -> list:
    """``(unit normal in (d3, d4, r2, r3), certificate, what p is)`` for ``event``.

    The certificate ``cert(q_minus, q_plus)`` is true when the two points are
    certified to lie on the two sides: the exact sign of ``p`` for the line
    family; for two folds merging, different numbers of folds (isolated
    exactly), so the segment crosses the fold-merge surface.  Next to the line
    family ``F`` has a near double zero (``A = D = 0`` there) without two folds
    merging: the fold count is the same on both sides of ``d4^2 = d3^2 +
    r2^2``, and the line family's normal is tried second.  For two cusps or two
    nodes merging, or a node on ``z = 0``, no normal is known: the coordinate axes
    are tried (``r3`` first), certified by different numbers of cusps or nodes
    (for a node on ``z = 0``, the images of two folds about to merge, the
    fold-merge normal first).  Empty for the other events.
    """
    g = np.array([-m.d3, m.d4, -m.r2, 0.0])
    line = (g / np.linalg.norm(g), lambda a, b: _line_value(a) < 0 < _line_value(b),
            "the surface d4^2 = d3^2 + r2^2, p = d4^2 - d3^2 - r2^2 (sides certified by exact signs)")
    if event == LINE_FAMILY:
        return [line]
    _, n = fold_merge_normal(m)
    fold = [] if n is None else [
        (n, lambda a, b: _n_folds(a) != _n_folds(b),
         "p = F(theta3*), F the fold function at its critical point theta3* "
         "(sides certified by their numbers of folds, isolated exactly)")]
    if event == FOLD_MERGE:
        return fold + [line]
    count = _EVENT_COUNTS.get(event)
    if count is None:
        return []
    # no normal known: the coordinate axes, r3 first; the count the event changes must differ
    name, fn = count
    axes = [(np.eye(4)[k], lambda a, b: fn(a) != fn(b),
             f"p = the coordinate {('d3', 'd4', 'r2', 'r3')[k]} (no normal known; sides certified "
             f"by their numbers of {name})") for k in (3, 1, 0, 2)]
    # a node on z = 0 is also where the images of two folds about to merge meet
    return (fold if event == NODE_ON_AXIS else []) + axes


def _n_cusps(q) -> int:
    return int(count_cusps(*q))


def _n_nodes(q) -> int:
    return len(node_points(Manipulator(*q)))


#: The events without a known normal whose sides differ in a count: (what, count).
_EVENT_COUNTS = {CUSPS_MERGE: ("cusps", _n_cusps), NODE_ON_AXIS: ("nodes", _n_nodes),
                 NODES_MERGE: ("nodes", _n_nodes)}


def _in_range(q) -> bool:
    return (all(SUPPORTED_MIN <= v <= SUPPORTED_MAX for v in q[:3])
            and SUPPORTED_MIN <= abs(q[3]) <= SUPPORTED_MAX)


def offset_sides(m: Manipulator, events: tuple[str, ...]):
    """The classifications just off the first event of ``events`` with a known normal.

    The points ``m -+ delta n`` (``n`` the unit normal of the event in
    ``(d3, d4, r2, r3)``, ``delta`` from
    :data:`~cuspidal.base.tolerances.SIDE_DISTANCES` times ``min(1, |m|)``, in
    order) are accepted when they are certified to lie on the two sides of the
    event (:func:`_event_normals`), both classify and neither is degenerate.
    The other separating events of the four-parameter family are not known in
    closed form, so (unlike ``r3 = 0``) a pair does not certify that no other
    event lies between the two points.

    Returns
    -------
    (sides, note)
        ``sides`` is ``(p < 0 side, p > 0 side)`` or None; ``note`` says how
        they were found, or why not.
    """
    x = np.array([m.d3, m.d4, m.r2, m.r3])
    scale = min(1.0, float(np.linalg.norm(x)))
    tried = []
    for event, (n, certified, what) in ((e, nrm) for e in events for nrm in _event_normals(m, e)):
        for f in SIDE_DISTANCES:
            delta = f * scale
            pts = [tuple(float(v) for v in x - delta * n), tuple(float(v) for v in x + delta * n)]
            if not all(_in_range(q) for q in pts) or not certified(*pts):
                tried.append(f"{delta:.0e}: not on both sides")
                continue
            out = classify_sides(pts, lambda q: _classify_offset_point(q)[0], delta, tried)
            if out is None:
                continue
            return out, (f"{event}: at distance {delta:.1e} along the normal (in d3, d4, r2, r3) "
                         f"of p = 0, {what}; other events of the four-parameter family "
                         "between them are not excluded (not known in closed form)")
    if not tried:
        return None, OFFSET_SIDES_NOTE
    return None, "; ".join(tried)
