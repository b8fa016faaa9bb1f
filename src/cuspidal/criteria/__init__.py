"""Closed-form criteria of the family, after the paper (issue 13).

Everything below is a function of ``(d3, d4, r2)`` (lengths over ``d2``),
vectorised over numpy arrays.  With the two distances of ``(d3, r2)`` to the
points ``(+-1, 0)`` of the ``(d3, r2)`` plane,

    s1 = sqrt((d3 - 1)^2 + r2^2),   s2 = sqrt((d3 + 1)^2 + r2^2),

(``s1 s2 = sqrt(Q)`` where ``Q`` is the factor of the leading coefficient of
``disc_S`` in ``d4``) every separating surface of the family is a graph
``d4 = f(d3, r2)``:

``quaternary``   ``d4^2 = ((d3^2 + r2^2) - ((d3^2 + r2^2)^2 + r2^2 - d3^2) / (s1 s2)) / 2``:
                 the branch of ``disc_S = 0`` (quadratic in ``d4^2``, its
                 discriminant a perfect square) where the IK quartic has a
                 quadruple root; the manipulator is quaternary above it;
``disc_other``   the other branch, ``+`` in place of ``-``: two
                 non-admissible roots of the cusp sextic meet, nothing changes;
``z0_plus``      ``d4 = d3 s2 / (1 + d3)`` (``cusp_on_z0_plus``): a pair of
                 cusps leaves through ``z = 0``;
``z0_minus``     ``d4 = d3 s1 / |1 - d3|`` (``cusp_on_z0_minus``): a pair
                 leaves (``d3 < 1``) or comes back (``d3 > 1``);
``A_zero``       ``d4 = sqrt(d3^2 + r2^2)``: the cusp count does not change;
``void``         ``d4 = (s2 - s1) / 2``: two nodes on the sphere
                 ``R = d4^2 + s1 s2`` reach ``z = 0`` and the void closes;
``nodes_far``    ``d4 = (s1 + s2) / 2``: two nodes appear on the sphere
                 ``R = d4^2 - s1 s2`` (through ``z = 0``).

(``(s1 + s2)/2`` and ``(s2 - s1)/2`` are the elliptic coordinates
``cosh mu`` and ``cos nu`` of ``(d3, r2)`` with foci ``(+-1, 0)``.)

Then, with ``q = [d4 > quaternary]``, ``p = [d4 > z0_plus]``,
``m = [d4 > z0_minus]``:

* cusps (in the half section): ``0`` if not ``q``; else ``4 - 2p - 2m`` for
  ``d3 < 1`` and ``4 - 2 [p and not m]`` for ``d3 > 1``;
* nodes: ``2 [q and d4 < (s2 - s1)/2] + 2 [d4 > (s1 + s2)/2]``;
* void (a bounded region with no solution): ``d4 < (s2 - s1)/2``.

These labels (kind, cusps, nodes, void) take 8 values, each on one connected
domain of parameter space (:func:`topology_domains`).  The plane
``d4 = d3``, where the lines ``d3 + d4 cos theta3 = 0`` of singular points
appear (the manipulator becomes non-generic), splits one of them, the 4-cusp
0-node domain, into two with different region structures (3 and 5 regions as
counted by the region sweep of :func:`cuspidal.classify`): 9 domains with
``lines=True``.

The derivations (from the library's polynomials: the CAD's ``disc_S`` and
tangency surfaces, the quartic (4) on the node spheres) are in
:func:`derive`; the chapter "After the paper" prints them.  Numerical
constants of this module (to be moved to :mod:`cuspidal.base.tolerances` at merge
time) are named below with their reason.
"""
from __future__ import annotations

from cuspidal.base.lazy import attach

#: module -> the names this face re-exports from it, imported on first use
#: (:mod:`cuspidal.base.lazy`; ``tests/test_layers.py`` reads it as imports)
_LAZY: dict[str, tuple[str, ...]] = {
    ".closed_forms": (
        "SURFACE_NAMES",
        "TOPOLOGY_LABELS",
        "cusp_count",
        "has_void",
        "is_cuspidal",
        "n_nodes",
        "quaternary_bound",
        "surfaces",
        "topology_code",
        "workspace_topology",
    ),
    ".derivation": ("derive",),
    ".design": ("SINGULAR_RATIO", "DesignCriteria", "design_criteria", "n_real_roots_quartic"),
    ".domains": ("REP_WIDTH", "Domain", "topology_domains"),
}
__getattr__, __dir__ = attach(__name__, _LAZY)

__all__ = [
    "SURFACE_NAMES",
    "surfaces",
    "quaternary_bound",
    "cusp_count",
    "is_cuspidal",
    "n_nodes",
    "has_void",
    "topology_code",
    "workspace_topology",
    "TOPOLOGY_LABELS",
    "derive",
    "Domain",
    "topology_domains",
    "REP_WIDTH",
    "DesignCriteria",
    "design_criteria",
    "n_real_roots_quartic",
    "SINGULAR_RATIO",
]
