"""Posture changes: nonsingular paths between two IK solutions of one point.

A manipulator is *cuspidal* when it can move from one inverse-kinematic
solution (posture) of a point ``p`` to another one without meeting a
singularity (paper, Section 2.2).  By the characterisation the paper quotes
from its reference [9], this happens exactly when the workspace holds a cusp
point.  This module *exhibits* such a motion instead of inferring it:

1. take a small circle of the section ``(rho, z)`` around a cusp point
   (:func:`cuspidal.features.cusps.cusp_points`) that crosses only the two critical
   branches meeting at the cusp, and a point ``p`` of it in the region with
   more solutions;
2. lift the circle to the joint space by continuation, from one IK solution of
   ``p``: at each of many small steps, solve the IK of the next point and keep
   the solution nearest to the current configuration
   (:func:`cuspidal.motion.lift.lift_section_path`, re-exported here);
3. accept the lift when every step is small and unambiguous, when it comes
   back to ``p`` on a *different* IK solution, and when a Lipschitz bound on
   ``det J`` certifies that ``det J`` does not vanish anywhere on the
   piecewise-linear joint path (:func:`certify_nonsingular`).

The end point of the manipulator is *not* fixed along the path: it runs
around the loop and only its two ends are the same point ``p``.

:func:`aspect_index` and :func:`solutions_per_aspect` (defined in
:mod:`cuspidal.aspects`, re-exported here) label configurations by aspect.
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass

import numpy as np

from cuspidal.base.numerics import TWO_PI, wrap
from cuspidal.base.tolerances import SAME_POINT_TOL, SOLUTION_MATCH_TOL
from cuspidal.features.cusps import cusp_points
from cuspidal.features.nodes import node_points
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.ik import ik, n_ik
from cuspidal.model.kinematics import Manipulator, check_manipulator, fk
from cuspidal.motion.certify import (
    certify_nonsingular,
)
from cuspidal.motion.lift import lift_section_path, wrapped_distance
from cuspidal.singular.singularities import f1_points

# det_jacobian_gradient, det_lipschitz_bound, det_hessian_bound,
# certify_nonsingular (cuspidal.motion.certify) and section_ik (cuspidal.ik) are
# re-exported, as are aspect_index and solutions_per_aspect (cuspidal.aspects)
# and Lift, lift_section_path (cuspidal.motion.lift):
# the book reaches them as cuspidal.motion.posture.<name>.
__all__ = ["PostureChange", "cusp_circle", "posture_change_path"]

# --- posture change around a cusp ---------------------------------------------

def cusp_circle(m: Manipulator, cusp: tuple[float, float], radius: float, n: int = 720):
    """Check a circle around a cusp and pick its start point.

    The circle of centre ``cusp`` and radius ``radius`` is valid when no
    other cusp, node or image of an ``F1`` line lies within ``1.5 radius`` of
    the centre (the nodes and ``F1`` points where the model provides them: a
    general 3R has only its cusps so far), and the number of IK solutions along it (sampled at ``4 n``
    points) takes two values that differ by 2 on two arcs only: it then
    crosses exactly two critical branches, those meeting at the cusp.

    Parameters
    ----------
    m : Manipulator
    cusp : (float, float)
        The cusp ``(rho, z)``.
    radius : float
        Radius of the circle in the section.
    n : int
        The circle is sampled at ``4 n`` points.

    Returns
    -------
    (phi0, counts) or None
        ``phi0`` is the polar angle of the middle of the arc with more
        solutions; ``counts = (n_low, n_high)``.  None if the circle is not
        valid.
    """
    others = np.concatenate([o.reshape(-1, 2) for o in _features(m)])
    dist = np.hypot(others[:, 0] - cusp[0], others[:, 1] - cusp[1])
    if np.any((dist > SAME_POINT_TOL * (1.0 + abs(cusp[0]))) & (dist < 1.5 * radius)):
        return None
    phi = np.linspace(0.0, TWO_PI, 4 * n, endpoint=False)
    rho = cusp[0] + radius * np.cos(phi)
    z = cusp[1] + radius * np.sin(phi)
    if np.any(rho <= 0.0):
        return None
    c = n_ik(m, rho, z)
    vals = np.unique(c)
    if len(vals) != 2 or vals[1] - vals[0] != 2:
        return None
    change = np.flatnonzero(c != np.roll(c, 1))
    if len(change) != 2:
        return None
    # the arc with the high count, cyclically
    hi = c == vals[1]
    idx = np.flatnonzero(hi)
    start = change[0] if hi[change[0]] else change[1]
    k = int(hi.sum())
    mid = (start + k // 2) % len(phi)
    if not (hi[mid] and len(idx) == k):  # pragma: no cover - two arcs were checked above
        raise RuntimeError("the arc with more solutions could not be located")
    return float(phi[mid]), (int(vals[0]), int(vals[1]))


def _features(m: Manipulator) -> list[np.ndarray]:
    """The cusps, nodes and ``F1`` points of the section, those the model has.

    They only steer the choice of the circle: a circle crossing another
    branch is refused by the IK counts of :func:`cusp_circle`, and a posture
    change is accepted on its certificate alone.
    """
    out = [cusp_points(m).points]
    for feature in (lambda: node_points(m).points, lambda: f1_points(m)):
        try:
            out.append(feature())
        except ModelNotAvailable:
            pass
    return out


@dataclass(frozen=True)
class PostureChange:
    """A nonsingular posture change, found and checked (see the module doc).

    Attributes
    ----------
    manipulator : Manipulator
    cusp : tuple of float
        The cusp point ``(rho, z)`` the loop goes around.
    radius : float
        Radius of the loop in the section.
    point : ndarray, shape (3,)
        The point ``p = (rho, 0, z)`` where the path starts and ends.
    loop : ndarray, shape (k, 2)
        The section loop that was lifted (``loop[0] == loop[-1]``, the image of
        ``p``).
    theta : ndarray, shape (k, 3)
        Unwrapped joint path; ``theta[0]`` and ``theta[-1]`` are IK solutions
        of ``p``.
    solutions : ndarray, shape (n, 3)
        All IK solutions of ``p`` (:func:`cuspidal.model.ik.ik`).
    start_index, end_index : int
        Rows of ``solutions`` where the path starts and ends (different).
    det_sign : int
        The constant sign of ``det J`` along the path.
    min_abs_det : float
        ``min |det J|`` over the path's vertices.
    certified : bool
        Result of :func:`certify_nonsingular` on ``theta``.
    max_step : float
        Largest joint step of the continuation.
    max_loop_error : float
        Largest distance between ``fk(theta)`` and the loop point it lifts.
    """

    manipulator: Manipulator
    cusp: tuple[float, float]
    radius: float
    point: np.ndarray
    loop: np.ndarray
    theta: np.ndarray
    solutions: np.ndarray
    start_index: int
    end_index: int
    det_sign: int
    min_abs_det: float
    certified: bool
    max_step: float
    max_loop_error: float

    @property
    def start(self) -> np.ndarray:
        """The first IK solution (wrapped)."""
        return self.solutions[self.start_index]

    @property
    def end(self) -> np.ndarray:
        """The second IK solution (wrapped), reached without a singularity."""
        return self.solutions[self.end_index]

    @property
    def section_path(self) -> np.ndarray:
        """``(rho, z)`` of ``fk(theta)``: the loop the end point really runs."""
        q = fk(self.manipulator, self.theta)
        return np.column_stack([np.hypot(q[:, 0], q[:, 1]), q[:, 2]])

    def __post_init__(self):  # keep the arrays read-only
        for name in ("point", "loop", "theta", "solutions"):
            getattr(self, name).setflags(write=False)


def _match(solutions: np.ndarray, theta: np.ndarray, tol: float = SOLUTION_MATCH_TOL) -> int:
    d = wrapped_distance(solutions, wrap(theta))
    i = int(np.argmin(d))
    return i if d[i] <= tol else -1


def posture_change_path(
    m: Manipulator,
    cusp: int = 0,
    radius: float | None = None,
    n: int = 720,
) -> PostureChange:
    """Find a path joining two IK solutions of one point without singularity.

    The path is the lift of a circle of the section around a cusp point (see
    the module doc); every IK solution of the start point is tried in turn
    and the first lift that is complete, certified nonsingular and ends on a
    different solution is returned.

    Parameters
    ----------
    m : Manipulator
    cusp : int
        Index into :func:`cuspidal.features.cusps.cusp_points` (sorted by ``z`` then
        ``rho``).
    radius : float, optional
        Loop radius in the section.  By default the largest of
        ``0.2, 0.1, 0.05, ...`` (times the distance of the cusp to the origin
        of the section) for which the circle crosses only the two branches
        meeting at the cusp.
    n : int
        Number of steps of the continuation (at least 100).

    Raises
    ------
    ValueError
        If ``m`` has no cusp point (it is not cuspidal: no such path exists),
        ``cusp`` is out of range, ``radius`` is not valid or ``n < 100``.
    RuntimeError
        If no IK solution of the start point lifts to a posture change (this
        would contradict the characterisation by cusp points).
    """
    check_manipulator(m)
    cp = cusp_points(m)
    if len(cp) == 0:
        raise ValueError(f"{m} has no cusp point: it is not cuspidal, no posture change "
                         "without singularity exists")
    if not isinstance(cusp, (int, np.integer)) or not 0 <= cusp < len(cp):
        raise ValueError(f"cusp must be an integer in [0, {len(cp) - 1}]; got {cusp!r}")
    if not isinstance(n, (int, np.integer)) or n < 100:
        raise ValueError(f"n must be an integer >= 100; got {n!r}")
    c = (float(cp.points[cusp, 0]), float(cp.points[cusp, 1]))
    scale = float(np.hypot(*c))
    if radius is None:
        radii = [0.2 * scale / 2.0**k for k in range(12)]
    else:
        if not isinstance(radius, numbers.Real) or not np.isfinite(radius) or radius <= 0:
            raise ValueError(f"radius must be a finite real > 0; got {radius!r}")
        if cusp_circle(m, c, float(radius), n) is None:
            raise ValueError(f"radius {radius!r}: the circle around cusp {c} must cross "
                             "exactly the two critical branches meeting at the cusp")
        radii = [float(radius)]
    for r in radii:
        pick = cusp_circle(m, c, r, n)
        if pick is None:
            continue
        found = _lift_circle(m, c, r, pick[0], n)
        if found is not None:
            return found
    raise RuntimeError(f"no posture change found around cusp {c} of {m}")


def _lift_circle(m: Manipulator, c, radius: float, phi0: float, n: int):
    """Try every IK solution of the circle's start point; first success or None."""
    phi = phi0 + np.linspace(0.0, TWO_PI, n + 1)
    loop = np.column_stack([c[0] + radius * np.cos(phi), c[1] + radius * np.sin(phi)])
    loop[-1] = loop[0]
    point = np.array([loop[0, 0], 0.0, loop[0, 1]])
    sols = ik(m, point)
    for i, s in enumerate(sols):
        lift = lift_section_path(m, loop, s)
        if not lift.complete:
            continue
        j = _match(sols, lift.theta[-1])
        if j < 0 or j == i:
            continue
        ok, sign, mind = certify_nonsingular(m, lift.theta)
        if not ok:  # cannot happen: every step was certified by the lift
            continue
        q = fk(m, lift.theta)
        err = float(np.max(np.hypot(np.hypot(q[:, 0], q[:, 1]) - lift.points[:, 0],
                                    q[:, 2] - lift.points[:, 1])))
        return PostureChange(m, c, float(radius), point, lift.points, lift.theta, sols,
                             i, j, sign, mind, ok, lift.max_step, err)
    return None
