"""Certified bounds on ``det J`` along joint paths.

``det J = d4 F1 F2`` (:func:`cuspidal.model.kinematics.det_jacobian`) has an
analytic gradient (:func:`det_jacobian_gradient`) and global bounds on its
gradient (:func:`det_lipschitz_bound`) and Hessian (:func:`det_hessian_bound`)
over the torus.  With them, :func:`segments_zero_free` *proves* that ``det J``
has no zero on a joint segment, and :func:`certify_nonsingular` that it keeps
one sign along a piecewise-linear path: a proof, not a sampling test.

The bounds come from the model (:data:`MODELS`): the paper's family and the
offset share the formulas of :mod:`cuspidal.motion.offset_certify`; a general
3R takes those of :mod:`cuspidal.motion.general_certify`, written for every
3R (``det J`` as a trigonometric polynomial of degree ``(1, 2)``), which
:func:`segments_zero_free` and :func:`certify_nonsingular` can also be
given explicitly (``bounds=``) for any manipulator.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.validation import real_array
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.kinematics import Manipulator, check_manipulator, det_jacobian
from cuspidal.motion.general_certify import (
    general_det_gradient,
    general_hessian_bound,
    general_lipschitz_bound,
)
from cuspidal.motion.offset_certify import (
    offset_det_gradient,
    offset_hessian_bound,
    offset_lipschitz_bound,
)

__all__ = [
    "det_jacobian_gradient",
    "det_lipschitz_bound",
    "det_hessian_bound",
    "segments_zero_free",
    "certify_nonsingular",
]


def det_jacobian_gradient(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """Gradient ``(d/dtheta2, d/dtheta3)`` of ``det J``, shape ``(..., 2)``.

    With ``det J = d4 F1 F2`` (see :func:`cuspidal.model.kinematics.det_jacobian`),
    ``F1 = d3 + d4 c3`` and ``F2 = s3 + c2 (d3 s3 - r2 c3)``::

        d/dtheta2 = -d4 F1 s2 (d3 s3 - r2 c3)
        d/dtheta3 = d4 (-d4 s3 F2 + F1 (c3 + c2 (d3 c3 + r2 s3)))

    Condition (2) of the paper (equation 1) asks that this gradient does not
    vanish at any singular point.

    Parameters
    ----------
    m : Manipulator
    theta2, theta3 : array_like
        Broadcastable joint angles (radians).

    With ``r3 != 0``: :func:`cuspidal.motion.offset_certify.offset_det_gradient`;
    for a general 3R: :func:`cuspidal.motion.general_certify.general_det_gradient`.
    """
    check_manipulator(m)
    return MODELS[model_of(m)].gradient(m, theta2, theta3)


def det_lipschitz_bound(m: Manipulator) -> float:
    """An upper bound ``L`` of ``|grad det J|`` over the whole torus.

    From the expressions of :func:`det_jacobian_gradient`, with
    ``|F1| <= d3 + d4``, ``|F2| <= 1 + q`` and ``q = sqrt(d3^2 + r2^2)``:
    ``|d/dtheta2| <= d4 (d3 + d4) q`` and
    ``|d/dtheta3| <= d4 (d4 + d3 + d4) (1 + q)``.  So ``det J`` is
    ``L``-Lipschitz in ``(theta2, theta3)`` for the Euclidean norm.  With
    ``r3 != 0``: :func:`cuspidal.motion.offset_certify.offset_lipschitz_bound`;
    for a general 3R: :func:`cuspidal.motion.general_certify.general_lipschitz_bound`.
    """
    check_manipulator(m)
    return MODELS[model_of(m)].lipschitz_bound(m)


def det_hessian_bound(m: Manipulator) -> float:
    """An upper bound ``H`` of the norm of the Hessian of ``det J`` on the torus.

    ``det J = d4 F1 F2`` with ``|F1|, |F1'|, |F1''|`` bounded by ``d3 + d4``,
    ``d4``, ``d4``, and every partial derivative of ``F2`` of order <= 2
    bounded by ``1 + q`` (``q = sqrt(d3^2 + r2^2)``; those in ``theta2`` only
    by ``q``).  The Frobenius norm of the bounds of the three second
    derivatives bounds the operator norm.  With ``r3 != 0``:
    :func:`cuspidal.motion.offset_certify.offset_hessian_bound`; for a
    general 3R: :func:`cuspidal.motion.general_certify.general_hessian_bound`.
    """
    check_manipulator(m)
    return MODELS[model_of(m)].hessian_bound(m)


def segments_zero_free(m: Manipulator, a: np.ndarray, b: np.ndarray, *,
                       bounds: DetBounds | None = None) -> np.ndarray:
    """Whether ``det J`` provably has no zero on the segments ``[a_i, b_i]``.

    ``a``, ``b`` have shape ``(k, 2)`` (``theta2, theta3``).  A zero ``c`` at
    distance ``s`` from ``a`` (``h - s`` from ``b``, ``h = |b - a|``) would
    give ``|f(a)| <= L s``, ``|f(b)| <= L (h - s)`` (``L``:
    :func:`det_lipschitz_bound`) and ``|f(a)| <= |g(a)| s + H s^2 / 2``
    (``g`` the gradient, ``H``: :func:`det_hessian_bound`), and the same at
    ``b``.  The segment is zero-free when ``f(a), f(b)`` have the same strict
    sign and one of ``|f(a)| + |f(b)| > L h``, ``|f(a)| > |g(a)| h + H h^2/2``,
    ``|f(b)| > |g(b)| h + H h^2/2`` holds.

    Parameters
    ----------
    m : Manipulator
    a, b : ndarray, shape (k, 2)
        Ends ``(theta2, theta3)`` of the segments.
    bounds : DetBounds, optional, keyword-only
        The gradient and bounds to use; by default those of the model of
        ``m`` (:data:`MODELS`).  Any entry is valid for any manipulator.
    """
    check_manipulator(m)
    bd = MODELS[model_of(m)] if bounds is None else bounds
    fa = det_jacobian(m, a[:, 0], a[:, 1])
    fb = det_jacobian(m, b[:, 0], b[:, 1])
    h = np.linalg.norm(b - a, axis=1)
    L, H = bd.lipschitz_bound(m), bd.hessian_bound(m)
    ga = np.linalg.norm(bd.gradient(m, a[:, 0], a[:, 1]), axis=1)
    gb = np.linalg.norm(bd.gradient(m, b[:, 0], b[:, 1]), axis=1)
    same = (np.sign(fa) == np.sign(fb)) & (fa != 0.0)
    glob = np.abs(fa) + np.abs(fb) > L * h
    loc_a = np.abs(fa) > ga * h + 0.5 * H * h * h
    loc_b = np.abs(fb) > gb * h + 0.5 * H * h * h
    return same & (glob | loc_a | loc_b)


def certify_nonsingular(m: Manipulator, theta: ArrayLike, *,
                        bounds: DetBounds | None = None) -> tuple[bool, int, float]:
    """Certify that ``det J`` keeps one sign on a piecewise-linear joint path.

    Parameters
    ----------
    m : Manipulator
    theta : array_like, shape (k, 3) or (k, 2)
        Unwrapped joint path; ``(theta2, theta3)`` are its last two columns.
        The path is the polyline through these configurations.
    bounds : DetBounds, optional, keyword-only
        As for :func:`segments_zero_free`.

    Returns
    -------
    certified : bool
        True when every segment of the polyline is proved free of zeros of
        ``det J`` by the bounds of :func:`det_lipschitz_bound` and
        :func:`det_hessian_bound` (see :func:`segments_zero_free`): then
        ``det J`` keeps the sign of its first vertex along the whole path.
        This is a proof, not a sampling test.
    sign : int
        The sign of ``det J`` at the first vertex (0 if it vanishes there).
    min_abs_det : float
        ``min |det J|`` over the vertices.
    """
    check_manipulator(m)
    th = real_array("theta", theta, "finite real joint angles")
    if th.ndim != 2 or th.shape[1] not in (2, 3) or len(th) < 2:
        raise ValueError(f"theta must have shape (k, 3) or (k, 2) with k >= 2; got {th.shape}")
    t23 = th[:, -2:]
    f = det_jacobian(m, t23[:, 0], t23[:, 1])
    ok = bool(np.all(segments_zero_free(m, t23[:-1], t23[1:], bounds=bounds)))
    return ok, int(np.sign(f[0])), float(np.min(np.abs(f)))


@dataclass(frozen=True)
class DetBounds:
    """What a model provides to certify ``det J`` along paths: its gradient in ``(theta2,
    theta3)`` and global bounds on the norms of the gradient and the Hessian over
    the torus."""

    gradient: Callable
    lipschitz_bound: Callable
    hessian_bound: Callable


#: The implementation of :class:`DetBounds` for each model of the library: the
#: formulas with the offset (:mod:`cuspidal.motion.offset_certify`) are those of
#: the paper's family at ``r3 = 0`` (``W_max = d3 + d4``; the family's own copy,
#: removed, agreed to 5e-16 relative on 2,000 seeded manipulators).  A general
#: 3R takes the bounds of any 3R (:mod:`cuspidal.motion.general_certify`), which
#: hold, and are tighter, for the other two models too (tests/test_general_certify).
_WITH_R3 = DetBounds(offset_det_gradient, offset_lipschitz_bound, offset_hessian_bound)
ANY_3R = DetBounds(general_det_gradient, general_lipschitz_bound, general_hessian_bound)
MODELS: dict[Model, DetBounds] = ModelTable("the bounds of det J (certify)", {
    Model.FAMILY: _WITH_R3,
    Model.OFFSET: _WITH_R3,
    Model.GENERAL: ANY_3R,
})
