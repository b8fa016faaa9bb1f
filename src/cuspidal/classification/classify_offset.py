"""The classification of a manipulator with an offset ``r3 != 0``.

:func:`cuspidal.classification.classify.classify` dispatches here.

The fields are computed on the singular arcs of :mod:`cuspidal.singular.offset`; the
degeneracy is read from the manipulator's own critical curves
(:func:`cuspidal.workspace.offset_degeneracy.offset_events`).
"""
from __future__ import annotations

from cuspidal.base.tolerances import SUPPORTED_MAX, SUPPORTED_MIN
from cuspidal.classification.result import Classification, UnresolvedError
from cuspidal.features.aspects import aspects
from cuspidal.features.cusps import count_cusps
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import is_generic, singular_curves
from cuspidal.singular.torus_curves import homotopy_class
from cuspidal.workspace.offset_degeneracy import offset_events
from cuspidal.workspace.regions import workspace_regions

__all__ = ["check_offset_supported", "OFFSET_SIDES_NOTE", "classify_offset"]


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


#: The note of a degenerate manipulator with an offset (no sides are computed).
OFFSET_SIDES_NOTE = ("r3 != 0: no sides computed (the separating surfaces of the four-parameter "
                     "family are not known in closed form)")


def _unresolved_offset(m: Manipulator, problem: str, events: tuple[str, ...]):
    near = f"; near-coincident events: {', '.join(events)}" if events else ""
    raise UnresolvedError(
        f"the workspace of {m} could not be resolved ({problem}){near}; r3 != 0: the separating "
        "surfaces of the four-parameter family are not known in closed form, so the manipulator "
        "is not put in a class", surfaces_on=events)


def classify_offset(m: Manipulator) -> Classification:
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
    homotopy = homotopy_class(singular_curves(m)) if generic and regions.n_ik_max == 4 else None
    return Classification.from_parts(m, n_cusps=n_cusps, regions=regions, asp=asp, generic=generic,
                                     homotopy=homotopy, surfaces_on=events, sides=None,
                                     sides_note=OFFSET_SIDES_NOTE if events else None, r3=m.r3)
