"""cuspidal: re-derivation of Baili, Wenger & Chablat (ICAR 2003).

Orthogonal 3R positioning manipulators (modified DH, ``alpha2 = -90 deg``,
``alpha3 = 90 deg``, ``r3 = 0``, lengths over ``d2``): kinematics, singular
curves, aspects, genericity, homotopy classes, cusps, nodes, regions of the
workspace with their numbers of IK solutions, and one :func:`classify`.
"""

from cuspidal.base.lazy import attach

#: module -> the names this face re-exports from it, imported on first use
#: (:mod:`cuspidal.base.lazy`; ``tests/test_layers.py`` reads it as imports)
_LAZY: dict[str, tuple[str, ...]] = {
    "cuspidal.base.version": ("__version__",),
    "cuspidal.classification.batch": ("classify_many",),
    "cuspidal.classification.classify": ("classify",),
    "cuspidal.classification.result": ("Classification", "UnresolvedError"),
    "cuspidal.features.aspects": ("Aspects", "aspects"),
    "cuspidal.features.cusps": ("count_cusps", "cusp_points"),
    "cuspidal.features.nodes": ("node_points",),
    "cuspidal.features.sextic": ("CuspPoints",),
    "cuspidal.model.ik": ("ik", "n_ik"),
    "cuspidal.model.kinematics": (
        "Manipulator",
        "det_jacobian",
        "fk",
        "jacobian",
        "quartic_coefficients",
    ),
    "cuspidal.singular.singularities": (
        "critical_curves",
        "f1_points",
        "is_generic",
        "non_smooth_points",
        "singular_curves",
    ),
    "cuspidal.singular.torus_curves": ("SingularCurve", "homotopy_class"),
    "cuspidal.workspace.regions": ("Regions", "workspace_regions"),
}
__getattr__, __dir__ = attach(__name__, _LAZY)

__all__ = [
    "Aspects",
    "Classification",
    "CuspPoints",
    "Manipulator",
    "Regions",
    "SingularCurve",
    "UnresolvedError",
    "aspects",
    "classify",
    "classify_many",
    "count_cusps",
    "critical_curves",
    "non_smooth_points",
    "cusp_points",
    "det_jacobian",
    "f1_points",
    "fk",
    "homotopy_class",
    "ik",
    "is_generic",
    "jacobian",
    "n_ik",
    "node_points",
    "quartic_coefficients",
    "singular_curves",
    "workspace_regions",
]
