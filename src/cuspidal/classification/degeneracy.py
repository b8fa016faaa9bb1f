"""Degeneracy of a manipulator: its distances to the separating surfaces and the points on both sides.

The surfaces are those of the catalogue :mod:`cuspidal.singular.surfaces` whose role
is in :data:`cuspidal.singular.surfaces.DEGENERACY_ROLES` (:data:`SURFACES`); a
manipulator within :data:`DEGENERACY_TOL` of one of them is degenerate.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from cuspidal.base import tolerances
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN
from cuspidal.classification.result import Classification, UnresolvedError
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular import surfaces

__all__ = [
    "degenerate_surface",
    "surfaces_on",
    "side_points",
    "classify_sides",
    "degeneracy_distances",
    "SURFACES",
    "DEGENERACY_TOL",
]

#: A manipulator whose normalised distance ``|p| / |grad p|`` to a separating
#: surface ``p = 0`` is below this value is reported as degenerate (the value
#: and its reason are in :mod:`cuspidal.base.tolerances`).
DEGENERACY_TOL = tolerances.DEGENERACY_TOL


def _disc_s(d3, d4, r2):
    """The factor of the discriminant of the cusp sextic where two cusps merge."""
    return surfaces.surface("disc_S").value(d3, d4, r2)


_DEGENERACY = tuple(s for s in surfaces.CATALOGUE if s.role in surfaces.DEGENERACY_ROLES)

#: Separating surfaces ``p(d3, d4, r2) = 0`` where a property of the
#: classification changes, ``label -> p`` (a view of the catalogue
#: :mod:`cuspidal.singular.surfaces`, roles :data:`cuspidal.singular.surfaces.DEGENERACY_ROLES`):
#: the five surfaces of level 3 of the CAD of parameter space, where the
#: number of cusps may change (two of them, ``cusp_on_z0_minus`` and
#: ``cusp_on_z0_plus``, are also where the F1 lines touch the F2 curves), and
#: ``d3 = d4``, where the singular lines ``d3 + d4 cos theta3 = 0`` appear
#: (aspects, genericity).
SURFACES = {s.label: s.value for s in _DEGENERACY}
_BY_LABEL = {s.label: s for s in _DEGENERACY}


def degeneracy_distances(d3: float, d4: float, r2: float) -> dict[str, float]:
    """Normalised distances ``|p| / |grad p|`` to each of :data:`SURFACES`, by label.

    :func:`cuspidal.singular.surfaces.surface_distances` of the roles
    :data:`~cuspidal.singular.surfaces.DEGENERACY_ROLES`, keyed by the
    surfaces' labels (the names :func:`surfaces_on` reports).

    >>> d = degeneracy_distances(1.0, 1.0, 0.5)
    >>> d["d3 = d4 (the F1 lines appear)"]
    0.0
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
    return tuple(name for name, d in degeneracy_distances(d3, d4, r2).items() if d < tol)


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
    dist = degeneracy_distances(d3, d4, r2)
    return next((name for name, d in dist.items() if d < tol), None)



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


def classify_sides(points, classify_point: Callable[[Manipulator], Classification],
                   delta: float, tried: list[str]) -> tuple[Classification, Classification] | None:
    """The classifications of two side points, or None when a side does not serve.

    The side search of both models (``classify`` at ``r3 = 0``,
    ``classify_offset`` with ``r3``): each point of ``points`` is classified
    by ``classify_point``; a pair is refused, with its reason appended to
    ``tried``, when a side raises :class:`UnresolvedError` or is itself
    degenerate.

    >>> from cuspidal.classification.result import Classification
    >>> tried = []
    >>> def fails(m):
    ...     raise UnresolvedError("no sweep")
    >>> classify_sides([(1.0, 2.0, 0.5)], fails, 1e-3, tried), tried
    (None, ['1e-03: unresolved'])
    """
    try:
        out = tuple(classify_point(Manipulator(*q)) for q in points)
    except UnresolvedError:
        tried.append(f"{delta:.0e}: unresolved")
        return None
    if any(c.surfaces_on for c in out):
        tried.append(f"{delta:.0e}: a side is degenerate")
        return None
    return out
