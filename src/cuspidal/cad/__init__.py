"""The partition of parameter space (paper, Section 3 and Figure 4), exactly.

1. **Elimination** (:func:`elimination`, module :mod:`.projection`).  The cusps
   of a manipulator are the real roots ``t`` of the sextic ``S(t)`` of
   :func:`cuspidal.model.symbolic_family.cusp_sextic` that are *admissible* (``Z = z^2 > 0``
   on the critical curve).  Their number can only change where two roots of
   ``S`` meet (the discriminant), where a root escapes to ``t = oo`` (the
   leading coefficient; ``theta3 = pi``), or where a root meets a zero or pole
   of ``Z(t)`` (:func:`cuspidal.model.symbolic_family.critical_curve_R_Z`): ``cos theta2 =
   +-1``, ``A = 0`` or the pole ``d3 s3 - r2 c3 = 0``.  Each of these is a
   resultant or discriminant in ``t``, factored over ``ZZ`` (python-flint,
   module :mod:`.flintpoly`).  Factors with no zero in the open positive octant
   are dropped, each with a certificate (module :mod:`.certificates`).  What
   remains are five irreducible surfaces, named

   ``lead_S``            ``d4 (r2^2 + 1) - d3`` (a cusp at ``theta3 = pi``),
   ``cusp_on_z0_plus``   a cusp reaches ``z = 0`` with ``cos theta2 = +1``,
   ``cusp_on_z0_minus``  a cusp reaches ``z = 0`` with ``cos theta2 = -1``,
   ``A_zero``            ``d3^2 - d4^2 + r2^2`` (a cusp with ``A = 0``),
   ``disc_S``            the octic factor of the discriminant of ``S``.

   ``A_zero`` and ``disc_S`` are the two surfaces printed in Section 3
   (the printed octic lacks its term ``-d4^4 r2^4``).  Their meanings, values,
   gradients and distances are in the catalogue :mod:`cuspidal.singular.surfaces`.

2. **CAD** (:func:`cad`, module :mod:`.decomposition`).  Projection in the
   order ``d4``, then ``r2``: leading coefficients, trailing coefficients
   (roots crossing the octant's faces), discriminants and pairwise
   resultants, factored, keeping the factors that can vanish in the open
   orthant.  This is the projection for open (full-dimensional) cells.  Real
   roots are isolated exactly (module :mod:`.roots`: sympy, rational
   intervals, Sturm/Descartes), sample points are the simplest rationals
   between consecutive roots.  A critical value of ``d3`` at which no section
   of the ``(d3, r2)`` stack appears, disappears or meets another inside the
   open quadrant is *spurious*: the open cells on both sides are one cell.
   Each is certified (exactly at a rational value, by a sign certificate on a
   box around an irrational one) and dropped.

3. **Cells** (:func:`cells`, :func:`locate_cell`, module :mod:`.locate`):
   labels ``(i, j, k)``, 1-based, ``i`` the ``d3`` zone, ``j`` the ``r2``
   cell in it, ``k`` the ``d4`` cell over it, all in increasing order.
   :func:`locate_cells` (module :mod:`.locate_many`) gives the same labels
   for arrays of points: float roots with certified inclusion disks, and
   :func:`locate_cell` where they do not decide.

4. **Cut cells** (:func:`cut_cells`, :func:`split_cells`, module
   :mod:`.refine`): the cells that a surface outside the CAD (``d4 = d3``,
   ``nodes_on_z0``) cuts, decided by the CAD refined with that surface.
"""
from __future__ import annotations

from cuspidal.base.lazy import attach

#: module -> the names this face re-exports from it, imported on first use
#: (:mod:`cuspidal.base.lazy`; ``tests/test_layers.py`` reads it as imports)
_LAZY: dict[str, tuple[str, ...]] = {
    ".decomposition": (
        "CAD",
        "PAPER_NAMES",
        "Cell",
        "CriticalValue",
        "cad",
        "cells",
        "d4_sections",
        "other_surfaces",
        "r2_sections",
        "separating_surfaces",
    ),
    ".locate": ("OnBoundaryError", "locate_cell"),
    ".locate_many": ("BOUNDARY_LABEL", "locate_cells"),
    ".projection": ("Factor", "elimination"),
    ".refine": ("PROPERTY_SURFACES", "RefinedCell", "cut_cells", "refined_cells", "split_cells"),
    ".roots": ("Root", "simplest_between"),
}
__getattr__, __dir__ = attach(__name__, _LAZY)

__all__ = [
    "BOUNDARY_LABEL",
    "CAD",
    "Cell",
    "CriticalValue",
    "Factor",
    "OnBoundaryError",
    "PAPER_NAMES",
    "PROPERTY_SURFACES",
    "RefinedCell",
    "Root",
    "cad",
    "cells",
    "cut_cells",
    "d4_sections",
    "elimination",
    "locate_cell",
    "locate_cells",
    "other_surfaces",
    "r2_sections",
    "refined_cells",
    "separating_surfaces",
    "simplest_between",
    "split_cells",
]
