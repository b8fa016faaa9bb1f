"""Singular curves on the joint torus and their images in the workspace, for
every model.

The singular set of a manipulator (``det J = 0``, paper Section 2) is a set
of closed curves on the torus ``(theta2, theta3)``; their images in the
half-plane section ``(rho, z) = (sqrt(x^2 + y^2), z)`` are the critical-value
curves.  What a model must provide is :class:`SingularSetModel`; the models
are :mod:`cuspidal.singular.family` (the paper's ``r3 = 0``: two ``F2``
curves and up to two ``F1`` lines, ``det J = d4 F1 F2``) and
:mod:`cuspidal.singular.offset_set` (``r3 != 0``: arcs between folds, and a
singular line on ``d4^2 = d3^2 + r2^2``) and :mod:`cuspidal.singular.general_set`
(any 3R: arcs between folds, loops, singular lines).  The functions below check their
arguments and call the model of :func:`cuspidal.model.choice.model_of`.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np

from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular import family, general_set, offset_set
from cuspidal.singular.torus_curves import SingularCurve

__all__ = [
    "SingularSetModel",
    "singular_set",
    "singular_curves",
    "non_smooth_points",
    "is_generic",
    "critical_curves",
    "f1_points",
]


class SingularSetModel(Protocol):
    """What a model of the singular set provides (a module, or any object with
    these functions); ``m`` is a checked manipulator of the model and ``n >= 3``."""

    def curves(self, m: Manipulator, n: int) -> list[SingularCurve]:
        """The singular curves on the torus, closed polylines of about ``n`` points."""

    def images(self, m: Manipulator, n: int) -> list[np.ndarray]:
        """The images of the curves that do not map to a point, ``(rho, z)`` polylines."""

    def point_images(self, m: Manipulator) -> np.ndarray:
        """The section points ``(rho, z)`` onto which a whole curve maps, shape (k, 2)."""

    def non_smooth_points(self, m: Manipulator) -> np.ndarray:
        """The points ``(theta2, theta3)`` where ``det J`` and its gradient vanish."""

    def is_generic(self, m: Manipulator) -> bool:
        """Whether conditions (1) and (2) of the paper hold everywhere."""


#: The model of the singular set for each model of the library.
MODELS: dict[Model, SingularSetModel] = ModelTable("the singular set", {
    Model.FAMILY: family, Model.OFFSET: offset_set, Model.GENERAL: general_set})


def singular_set(m: Manipulator) -> SingularSetModel:
    """The model of the singular set of ``m`` (checked)."""
    check_manipulator(m)
    return MODELS[model_of(m)]


def _check_points(n: object) -> None:
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n must be an integer >= 3 (points per curve); got {n!r}")


def singular_curves(m: Manipulator, n: int = 721) -> list[SingularCurve]:
    """The singular curves of ``m`` on the torus, as closed polylines.

    ``r3 = 0``: ``n`` points per curve over ``theta2 in [-pi, pi]``, the two
    ``F2`` curves, then the ``F1`` lines (none if ``d4 < d3``).  With an offset
    ``r3 != 0``: one curve per arc of
    :func:`cuspidal.singular.offset_arcs.singular_arcs` (factor ``'arc'``,
    ``n`` points for odd ``n``: ``(n + 1) // 2`` per half), then the singular
    line of the degenerate family ``d4^2 = d3^2 + r2^2`` if any (factor
    ``'line'``).

    Parameters
    ----------
    m : Manipulator
    n : int
        Points per curve (>= 3).

    Examples
    --------
    The manipulator of the paper's Figure 1 has two ``F2`` curves and the two
    ``F1`` lines ``theta3 = +-2 pi / 3``:

    >>> [(c.factor, c.branch) for c in singular_curves(Manipulator(1.0, 2.0, 0.5))]
    [('F2', 0), ('F2', 1), ('F1', 0), ('F1', 1)]
    """
    model = singular_set(m)
    _check_points(n)
    return model.curves(m, n)


def non_smooth_points(m: Manipulator) -> np.ndarray:
    """Points of the torus where the singular set is not smooth.

    There ``det J`` and its gradient vanish together, so the manipulator is
    not generic (paper, condition (1)).  With ``r3 = 0`` they are the points
    where an ``F1`` line meets an ``F2`` curve
    (:func:`cuspidal.singular.family.non_smooth_points`); with an offset, the
    double folds and the points where the singular line meets the arcs
    (:func:`cuspidal.singular.offset.non_smooth_points`).

    Returns
    -------
    ndarray, shape (n, 2)
        ``(theta2, theta3)`` in ``[-pi, pi)``; empty when the manipulator has
        no such point.  A tangency gives one point.
    """
    return singular_set(m).non_smooth_points(m)


def is_generic(m: Manipulator) -> bool:
    """Whether the singularities are generic (conditions (1) and (2) of the paper).

    ``r3 = 0``: no crossing of ``F1`` and ``F2`` and no double line
    (``d4 != d3``); with an offset: no point of :func:`non_smooth_points`.
    """
    return bool(singular_set(m).is_generic(m))


def critical_curves(m: Manipulator, n: int = 1441) -> list[np.ndarray]:
    """The critical-value curves in the section, one closed polyline per curve.

    Each is an array of shape (n, 2) of ``(rho, z)``: with ``r3 = 0`` the image
    of an ``F2`` curve sampled over ``theta2 in [-pi, pi]`` (the ``F1`` lines
    have points as images: see :func:`f1_points`); with an offset, the image
    of each curve of :func:`singular_curves` (``n`` points for odd ``n``).

    Parameters
    ----------
    m : Manipulator
    n : int
        Points per curve.
    """
    model = singular_set(m)
    _check_points(n)
    return model.images(m, n)


def f1_points(m: Manipulator) -> np.ndarray:
    """Section points ``(rho, 0)`` onto which a whole singular curve maps.

    Returns
    -------
    ndarray, shape (n, 2)
        One point per ``F1`` line (none if ``d4 < d3``, none with an offset
        ``r3 != 0``: no line of the torus then maps to a point).
    """
    return singular_set(m).point_images(m)
