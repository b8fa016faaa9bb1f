"""The aspects of any 3R (a model of :mod:`cuspidal.features.aspects`).

The singular set of :mod:`cuspidal.singular.general_set` is ``cos psi = g(theta3)``
in the chart ``psi = theta2 - phi(theta3)``, as the offset's: the same exact
union-find of the pieces of the torus between the cuts of the
``theta3``-circle (:func:`cuspidal.features.offset_features.aspect_parts`) runs on
its :class:`~cuspidal.features.offset_features.AspectChart` (arcs, folds,
singular lines; two loops round the ``theta3``-circle bound two annuli).  The
functions take any manipulator (the general formulas): the tests compare them
with the aspects of the paper's family and of the offset.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import wrap
from cuspidal.features import offset_features
from cuspidal.features.offset_features import AspectChart
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular import general_set as gs

__all__ = ["general_aspect_chart", "general_aspect_parts", "general_aspect_index",
           "general_solutions_per_aspect"]


def general_aspect_chart(m: Manipulator) -> AspectChart:
    """The :class:`~cuspidal.features.offset_features.AspectChart` of the general singular set of ``m``."""
    check_manipulator(m)
    s = gs.general_set(m)

    def psi_and_g(t2, t3):
        g, phi = gs.branch_terms(m, t3)
        return wrap(np.asarray(t2, dtype=float) - phi), g

    return AspectChart(s.arcs, (s.folds, s.fold_multiplicity, s.fold_g), s.lines,
                       lambda psi, t3: wrap(psi + gs.branch_terms(m, t3)[1]), psi_and_g,
                       lambda: gs.non_smooth_points(m), s.loops)


def general_aspect_parts(m: Manipulator) -> tuple:
    """The fields of :class:`cuspidal.features.aspects.Aspects` by the general model.

    Examples
    --------
    >>> general_aspect_parts(Manipulator(2, 1.5, 1))[:2]     # paper, Figure 1: two aspects
    (2, 2)
    """
    return offset_features.aspect_parts(m, general_aspect_chart(m))


def general_aspect_index(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """The label of the aspect of configurations (the samples' order of :func:`general_aspect_parts`)."""
    return offset_features.aspect_index(m, theta2, theta3, general_aspect_chart(m))


def general_solutions_per_aspect(m: Manipulator, points: ArrayLike) -> np.ndarray:
    """The number of IK solutions of points ``(x, y, z)`` in each aspect."""
    return offset_features.solutions_per_aspect(m, points, general_aspect_chart(m))
