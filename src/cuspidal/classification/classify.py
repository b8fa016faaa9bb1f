"""One call that classifies a manipulator by every criterion of the paper.

The result type is in :mod:`cuspidal.classification.result`, the degeneracy (the
separating surfaces, the points on both sides) in :mod:`cuspidal.classification.degeneracy`
and the offset ``r3 != 0`` in :mod:`cuspidal.classification.classify_offset`; their public
names are re-exported here.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from cuspidal.base.tolerances import SIDE_DISTANCES
from cuspidal.base.validation import check_supported
from cuspidal.classification.classify_general import classify_general
from cuspidal.classification.classify_offset import (
    check_offset_supported,
    classify_offset,
)
from cuspidal.classification.degeneracy import (
    _BY_LABEL,
    _DEGENERACY,
    DEGENERACY_TOL,
    classify_sides,
    degeneracy_distances,
    side_points,
    surfaces_on,
)
from cuspidal.classification.degeneracy import _disc_s as _disc_s  # test_surfaces calls classify._disc_s
from cuspidal.classification.result import Classification, UnresolvedError
from cuspidal.features.aspects import aspects
from cuspidal.features.cusps import count_cusps
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import is_generic, singular_curves
from cuspidal.singular.torus_curves import homotopy_class
from cuspidal.workspace.precise_sweep import certified_cusp_count
from cuspidal.workspace.regions import check_general_supported, workspace_regions

__all__ = ["classify"]


def _unresolved(m: Manipulator, problem: str):
    """Raise :class:`UnresolvedError` for ``m``, naming the nearest surface."""
    dist = degeneracy_distances(m.d3, m.d4, m.r2)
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
        are computed on the singular arcs of :mod:`cuspidal.singular.offset`; the
        degeneracy is then read from the manipulator's own critical curves
        (:func:`cuspidal.workspace.offset_degeneracy.offset_events`).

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
        :mod:`cuspidal.base.validation` (the message names the parameter and the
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
    if m.is_general:  # r2 may be <= 0: the general model checks its own lengths
        check_general_supported(m)
    else:
        for name in ("d3", "d4", "r2"):
            check_supported(name, getattr(m, name))
    return CLASSIFIERS[model_of(m)](m)


def _classify_offset(m: Manipulator) -> Classification:
    """:func:`classify` with an offset ``r3 != 0`` in the supported range."""
    check_offset_supported(m.r3)
    return classify_offset(m)


def _classify_family(m: Manipulator) -> Classification:
    """:func:`classify` for the paper's family ``r3 = 0``, with the classifications on
    both sides of a surface it lies on."""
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


def _sides(m: Manipulator, on: tuple[str, ...]):
    """Classifications just off the first surface of ``on``, on both sides.

    Tries the distances :data:`cuspidal.base.tolerances.SIDE_DISTANCES` (relative to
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
        out = classify_sides(pts, _classify_point, delta, tried)
        if out is None:
            continue
        poly = str(_BY_LABEL[on[0]].polynomial).replace("**", "^")
        return out, (f"at distance {delta:.1e} along the normal of the surface p = 0, "
                     f"p = {poly} (sides certified by exact signs)")
    return None, "; ".join(tried)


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
    homotopy = homotopy_class(singular_curves(m)) if generic and regions.n_ik_max == 4 else None
    return Classification.from_parts(m, n_cusps=n_cusps, regions=regions, asp=asp, generic=generic,
                                     homotopy=homotopy, surfaces_on=on)


#: The classification of one manipulator for each model of the library.
CLASSIFIERS: dict[Model, Callable[[Manipulator], Classification]] = ModelTable("the classification (classify)", {
    Model.FAMILY: _classify_family,
    Model.OFFSET: _classify_offset,
    Model.GENERAL: classify_general,
})
