"""Lifts of section paths to the joint space, by nearest-solution continuation.

A path of the section ``(rho, z)`` is lifted from one IK solution of its first
point: at each of many small steps the IK of the next point is solved and the
solution nearest to the current configuration is kept; a step that is too
long, ambiguous or not certified free of singularities is refined
(:func:`lift_section_path`).  :mod:`cuspidal.motion.posture` lifts circles around a
cusp point with it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import wrap
from cuspidal.base.tolerances import PATH_START_TOL, TINY
from cuspidal.base.validation import real_array
from cuspidal.model.ik import section_ik
from cuspidal.model.kinematics import Manipulator, check_manipulator, fk
from cuspidal.motion.certify import segments_zero_free

__all__ = ["Lift", "lift_section_path", "wrapped_distance"]


def wrapped_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean norm, over the last axis, of the wrapped joint difference ``a - b``."""
    return np.linalg.norm(wrap(a - b), axis=-1)


@dataclass(frozen=True)
class Lift:
    """A (partial) lift of a section path to the joint space.

    Attributes
    ----------
    theta : ndarray, shape (j, 3)
        Unwrapped joint path, one configuration per point reached.
    points : ndarray, shape (j, 2)
        The points ``(rho, z)`` of the refined path that ``theta`` reaches.
    complete : bool
        True when the whole path was lifted; False when the tracked solution
        disappeared (it met a critical curve: a singularity) or became
        ambiguous, at path index ``len(theta)``.
    max_step : float
        Largest joint step between consecutive configurations.
    min_separation : float
        Smallest ratio (distance to the second-nearest IK solution) /
        (distance to the chosen one) met along the lift (``inf`` if the
        tracked solution was always alone).
    """

    theta: np.ndarray
    points: np.ndarray
    complete: bool
    max_step: float
    min_separation: float


def lift_section_path(
    m: Manipulator,
    path: ArrayLike,
    theta0: ArrayLike,
    max_step: float = 0.02,
    min_ratio: float = 3.0,
    max_depth: int = 5,
    certify: bool = True,
) -> Lift:
    """Lift a path of the section ``(rho, z)`` by nearest-solution continuation.

    From the current configuration, the IK of the next path point is solved
    (:func:`section_ik`) and the solution nearest to the current
    configuration is kept.  A step is accepted when it is shorter than
    ``max_step`` and the kept solution is at least ``min_ratio`` times closer
    than any other; otherwise the path segment is cut into 8 (the path is a
    polyline: the new points lie on it) and tracked piece by piece, up to
    ``max_depth`` times.  If the tracked solution meets a critical curve it
    disappears (merges with another one), no refinement helps and the lift
    stops there.

    Parameters
    ----------
    m : Manipulator
    path : array_like, shape (k, 2)
        Points ``(rho, z)``; ``path[0]`` must be reached by ``theta0``.
    theta0 : array_like, shape (3,)
        The starting IK solution.
    max_step : float
        Largest accepted joint step (radians, Euclidean norm in the joints).
    min_ratio : float
        Required ratio (distance to the second-nearest solution) / (distance
        to the kept one), > 1.
    max_depth : int
        Number of refinements allowed per segment.
    certify : bool
        Also refuse (and so refine) a step whose joint segment is not proved
        free of singularities by the test of :func:`certify_nonsingular`.

    Returns
    -------
    Lift
        ``theta`` has one row per point of the refined path.
    """
    check_manipulator(m)
    P = real_array("path", path, "section points (rho, z) of finite reals")
    if P.ndim != 2 or P.shape[1] != 2 or len(P) < 2:
        raise ValueError(f"path must have shape (k, 2) with k >= 2; got {P.shape}")
    t0 = real_array("theta0", theta0, "a configuration of finite real angles")
    if t0.shape != (3,):
        raise ValueError(f"theta0 must have shape (3,); got {t0.shape}")
    if not max_step > 0 or not min_ratio > 1:
        raise ValueError(f"max_step must be > 0 and min_ratio > 1; got {max_step!r}, {min_ratio!r}")
    p0 = fk(m, t0)
    if abs(np.hypot(p0[0], p0[1]) - P[0, 0]) + abs(p0[2] - P[0, 1]) > PATH_START_TOL * (1 + np.abs(P[0]).sum()):
        raise ValueError("theta0 does not reach path[0]")
    tracker = _Tracker(m, t0, max_step, min_ratio, max_depth, certify)
    sols = tracker.solve(P)
    out = [(t0, P[0])]
    complete = True
    for i in range(1, len(P)):
        piece = tracker.track(out[-1][0], P[i - 1], P[i], sols[i], 0)
        if piece is None:
            complete = False
            break
        out += piece
    theta = np.array([t for t, _ in out])
    pts = np.array([q for _, q in out])
    return Lift(theta, pts, complete, tracker.max, tracker.sep)


class _Tracker:
    """The nearest-solution continuation of :func:`lift_section_path`."""

    def __init__(self, m: Manipulator, t0: np.ndarray, max_step: float, min_ratio: float,
                 max_depth: int, certify: bool) -> None:
        self.m, self.max_step, self.min_ratio = m, max_step, min_ratio
        self.max_depth, self.certify = max_depth, certify
        # the section points are taken at y = 0; theta0 may have any theta1: a
        # rotation about the z axis changes theta1 only, by the polar angle of
        # fk(theta0) (fk = Rz(theta1) of the arm-plane point, for every model)
        p0 = fk(m, t0)
        self.offset = float(wrap(np.arctan2(p0[1], p0[0])))
        self.max, self.sep = 0.0, np.inf

    def solve(self, points: np.ndarray) -> np.ndarray:
        """IK of section points, ``theta1`` shifted by the start's offset."""
        s = section_ik(self.m, points[:, 0], points[:, 1])
        s[..., 0] = wrap(s[..., 0] + self.offset)
        return s

    def step(self, cur: np.ndarray, cand: np.ndarray) -> np.ndarray | None:
        """The next configuration among ``cand``, or None if not accepted."""
        cand = cand[np.all(np.isfinite(cand), axis=1)]
        if len(cand) == 0:
            return None
        d = wrapped_distance(cand, cur)
        o = np.argsort(d)
        if d[o[0]] > self.max_step:
            return None
        ratio = d[o[1]] / max(d[o[0]], TINY) if len(o) > 1 else np.inf
        if ratio < self.min_ratio:
            return None
        nxt = cur + wrap(cand[o[0]] - cur)
        if self.certify and not segments_zero_free(self.m, cur[None, 1:], nxt[None, 1:])[0]:
            return None
        self.max = max(self.max, float(d[o[0]]))
        self.sep = min(self.sep, float(ratio))
        return nxt

    def track(self, cur, a, b, sol_b, depth: int):
        """Configurations from ``cur`` (at ``a``) to ``b``, refining the segment."""
        nxt = self.step(cur, sol_b)
        if nxt is not None:
            return [(nxt, b)]
        if depth >= self.max_depth:
            return None
        s = np.linspace(0.0, 1.0, 9)[1:, None]
        pts = a + s * (b - a)
        sols = self.solve(pts)
        out, c, prev = [], cur, a
        for q, sq in zip(pts, sols):
            piece = self.track(c, prev, q, sq, depth + 1)
            if piece is None:
                return None
            out += piece
            c, prev = piece[-1][0], q
        return out
