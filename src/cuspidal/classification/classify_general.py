"""The classification of a general 3R (``classify`` dispatches here for :attr:`Model.GENERAL`).

Every field of :class:`~cuspidal.classification.result.Classification` from the
general model: the cusps counted exactly (:mod:`cuspidal.features.general_cusps`),
the aspects (:mod:`cuspidal.features.general_aspects`), genericity and the
homotopy class of a generic quaternary manipulator from the singular set
(:mod:`cuspidal.singular.general_set`), the nodes and the regions with their
IK counts from the sweep of the whole section
(:func:`cuspidal.workspace.regions.general_workspace_regions`).  The twists and
``r4`` are kept in the result (``alpha2``, ``alpha3``, ``r4``).

What is not known for a general 3R is not guessed: there is no catalogue of
its separating surfaces, so ``surfaces_on`` is empty and ``sides`` None;
``degenerate`` names a tangency of the singular curves (a fold of even
multiplicity) or a non-generic singular set seen by the model; a design the
model cannot treat (``sin alpha2 = 0``, a singular line at ``theta3 = pi``,
...) raises :class:`~cuspidal.model.choice.ModelNotAvailable`, and a sweep that
fails its own checks (no raised-precision route for this model) raises
:class:`~cuspidal.classification.result.UnresolvedError`.
"""
from __future__ import annotations

from cuspidal.classification.result import Classification, UnresolvedError
from cuspidal.features.aspects import Aspects
from cuspidal.features.general_aspects import general_aspect_parts
from cuspidal.features.general_cusps import general_cusp_points
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular import general_set
from cuspidal.singular.torus_curves import homotopy_class
from cuspidal.workspace.regions import general_workspace_regions

__all__ = ["classify_general"]


def classify_general(m: Manipulator) -> Classification:
    """The classification of a general 3R ``m`` (module docstring).

    Every part is computed by the general model's functions, whatever the
    model of ``m`` (the tests compare them with the paper's family and the
    offset on their inputs).

    Raises
    ------
    ModelNotAvailable
        For a design the general model does not treat (a degenerate one).
    UnresolvedError
        Where the sweep fails its consistency checks, or finds cusps but no
        region with four solutions.

    Examples
    --------
    >>> c = classify_general(Manipulator(2.0, 1.5, 1.0, alpha3=1.1))
    >>> c.n_cusps, c.kind, c.generic, c.homotopy, c.region_counts
    (4, 'quaternary', True, '2(1,0)', (0, 2, 4))
    """
    check_manipulator(m)
    try:
        n_cusps = len(general_cusp_points(m))
        asp = Aspects(*general_aspect_parts(m))
        generic = general_set.is_generic(m)
        regions = general_workspace_regions(m)
    except ModelNotAvailable:
        raise
    except RuntimeError as exc:  # a consistency check of the pieces or of the sweep failed
        raise UnresolvedError(f"the workspace of {m} could not be resolved ({exc}); a general 3R "
                              "has no raised-precision route and no catalogue of separating "
                              "surfaces, so it is not put in a class") from None
    if n_cusps > 0 and regions.n_ik_max < 4:
        raise UnresolvedError(f"the workspace of {m} could not be resolved (it has cusps but no "
                              "region with four solutions was found)")
    homotopy = homotopy_class(general_set.curve_classes(m)) if generic and regions.n_ik_max == 4 else None
    return Classification.from_parts(m, n_cusps=n_cusps, regions=regions, asp=asp, generic=generic,
                                     homotopy=homotopy, r3=m.r3, alpha2=m.alpha2, alpha3=m.alpha3,
                                     r4=m.r4)
