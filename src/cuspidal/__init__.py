"""cuspidal: re-derivation of Baili, Wenger & Chablat (ICAR 2003).

Orthogonal 3R positioning manipulators (modified DH, ``alpha2 = -90 deg``,
``alpha3 = 90 deg``, ``r3 = 0``, lengths over ``d2``): kinematics, singular
curves, aspects, genericity, homotopy classes, cusps, nodes, regions of the
workspace with their numbers of IK solutions, and one :func:`classify`.
"""

from cuspidal.classification.batch import classify_many
from cuspidal.classification.classify import classify
from cuspidal.classification.result import Classification, UnresolvedError
from cuspidal.features.aspects import Aspects, aspects
from cuspidal.features.cusps import count_cusps, cusp_points
from cuspidal.features.nodes import node_points
from cuspidal.features.sextic import CuspPoints
from cuspidal.model.ik import ik, n_ik
from cuspidal.model.kinematics import (
    Manipulator,
    det_jacobian,
    fk,
    jacobian,
    quartic_coefficients,
)
from cuspidal.singular.singularities import (
    critical_curves,
    f1_points,
    is_generic,
    non_smooth_points,
    singular_curves,
)
from cuspidal.singular.torus_curves import SingularCurve, homotopy_class
from cuspidal.workspace.regions import Regions, workspace_regions

__version__: str = __import__("importlib.metadata").metadata.version("cuspidal")  # pyproject.toml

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
