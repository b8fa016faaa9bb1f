"""Posture changes: nonsingular paths between two IK solutions of one point.

A manipulator is *cuspidal* when it can move from one inverse-kinematic
solution (posture) of a point ``p`` to another one without meeting a
singularity (paper, Section 2.2).  By the characterisation the paper quotes
from its reference [9], this happens exactly when the workspace holds a cusp
point.  This module *exhibits* such a motion instead of inferring it:

1. take a small circle of the section ``(rho, z)`` around a cusp point
   (:func:`cuspidal.cusps.cusp_points`) that crosses only the two critical
   branches meeting at the cusp, and a point ``p`` of it in the region with
   more solutions;
2. lift the circle to the joint space by continuation, from one IK solution of
   ``p``: at each of many small steps, solve the IK of the next point and keep
   the solution nearest to the current configuration (:func:`lift_section_path`);
3. accept the lift when every step is small and unambiguous, when it comes
   back to ``p`` on a *different* IK solution, and when a Lipschitz bound on
   ``det J`` certifies that ``det J`` does not vanish anywhere on the
   piecewise-linear joint path (:func:`certify_nonsingular`).

The end point of the manipulator is *not* fixed along the path: it runs
around the loop and only its two ends are the same point ``p``.

For a generic manipulator, the aspects are the bands of the torus between
consecutive singular curves (every curve is a graph over ``theta2``, and
without crossings the curves keep their order), so :func:`aspect_index`
labels configurations exactly, and :func:`solutions_per_aspect` counts the IK
solutions of a point in each aspect.  At most one per aspect means that no
posture change inside an aspect is possible.
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass

import numpy as np

from .cusps import batch_roots, cusp_points, node_points
from .ik import ik, n_ik
from .kinematics import Manipulator, det_jacobian, fk, jacobian, quartic_coefficients
from .singularities import crossing_points, f1_points, f1_theta3, f2_theta3, wrap

__all__ = [
    "det_jacobian_gradient",
    "det_lipschitz_bound",
    "det_hessian_bound",
    "certify_nonsingular",
    "section_ik",
    "Lift",
    "lift_section_path",
    "PostureChange",
    "cusp_circle",
    "posture_change_path",
    "aspect_index",
    "solutions_per_aspect",
]

TWO_PI = 2.0 * np.pi


# --- det J: gradient, Lipschitz bound, certificate ----------------------------

def det_jacobian_gradient(m: Manipulator, theta2, theta3) -> np.ndarray:
    """Gradient ``(d/dtheta2, d/dtheta3)`` of ``det J``, shape ``(..., 2)``.

    With ``det J = d4 F1 F2`` (see :func:`cuspidal.kinematics.det_jacobian`),
    ``F1 = d3 + d4 c3`` and ``F2 = s3 + c2 (d3 s3 - r2 c3)``::

        d/dtheta2 = -d4 F1 s2 (d3 s3 - r2 c3)
        d/dtheta3 = d4 (-d4 s3 F2 + F1 (c3 + c2 (d3 c3 + r2 s3)))

    Condition (2) of the paper (equation 1) asks that this gradient does not
    vanish at any singular point.
    """
    t2, t3 = np.broadcast_arrays(np.asarray(theta2, float), np.asarray(theta3, float))
    c2, s2, c3, s3 = np.cos(t2), np.sin(t2), np.cos(t3), np.sin(t3)
    F1 = m.d3 + m.d4 * c3
    F2 = s3 + c2 * (m.d3 * s3 - m.r2 * c3)
    g2 = -m.d4 * F1 * s2 * (m.d3 * s3 - m.r2 * c3)
    g3 = m.d4 * (-m.d4 * s3 * F2 + F1 * (c3 + c2 * (m.d3 * c3 + m.r2 * s3)))
    return np.stack([g2, g3], axis=-1)


def det_lipschitz_bound(m: Manipulator) -> float:
    """An upper bound ``L`` of ``|grad det J|`` over the whole torus.

    From the expressions of :func:`det_jacobian_gradient`, with
    ``|F1| <= d3 + d4``, ``|F2| <= 1 + q`` and ``q = sqrt(d3^2 + r2^2)``:
    ``|d/dtheta2| <= d4 (d3 + d4) q`` and
    ``|d/dtheta3| <= d4 (d4 + d3 + d4) (1 + q)``.  So ``det J`` is
    ``L``-Lipschitz in ``(theta2, theta3)`` for the Euclidean norm.
    """
    q = float(np.hypot(m.d3, m.r2))
    g2 = m.d4 * (m.d3 + m.d4) * q
    g3 = m.d4 * (m.d4 + m.d3 + m.d4) * (1.0 + q)
    return float(np.hypot(g2, g3))


def det_hessian_bound(m: Manipulator) -> float:
    """An upper bound ``H`` of the norm of the Hessian of ``det J`` on the torus.

    ``det J = d4 F1 F2`` with ``|F1|, |F1'|, |F1''|`` bounded by ``d3 + d4``,
    ``d4``, ``d4``, and every partial derivative of ``F2`` of order <= 2
    bounded by ``1 + q`` (``q = sqrt(d3^2 + r2^2)``; those in ``theta2`` only
    by ``q``).  The Frobenius norm of the bounds of the three second
    derivatives bounds the operator norm.
    """
    q = float(np.hypot(m.d3, m.r2))
    a, d4 = m.d3 + m.d4, m.d4
    f22 = d4 * a * q
    f23 = d4 * (d4 * q + a * q)
    f33 = d4 * (d4 * (1 + q) + 2 * d4 * (1 + q) + a * (1 + q))
    return float(np.sqrt(f22**2 + 2 * f23**2 + f33**2))


def _segments_zero_free(m: Manipulator, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether ``det J`` provably has no zero on the segments ``[a_i, b_i]``.

    ``a``, ``b`` have shape ``(k, 2)`` (``theta2, theta3``).  A zero ``c`` at
    distance ``s`` from ``a`` (``h - s`` from ``b``, ``h = |b - a|``) would
    give ``|f(a)| <= L s``, ``|f(b)| <= L (h - s)`` (``L``:
    :func:`det_lipschitz_bound`) and ``|f(a)| <= |g(a)| s + H s^2 / 2``
    (``g`` the gradient, ``H``: :func:`det_hessian_bound`), and the same at
    ``b``.  The segment is zero-free when ``f(a), f(b)`` have the same strict
    sign and one of ``|f(a)| + |f(b)| > L h``, ``|f(a)| > |g(a)| h + H h^2/2``,
    ``|f(b)| > |g(b)| h + H h^2/2`` holds.
    """
    fa = det_jacobian(m, a[:, 0], a[:, 1])
    fb = det_jacobian(m, b[:, 0], b[:, 1])
    h = np.linalg.norm(b - a, axis=1)
    L, H = det_lipschitz_bound(m), det_hessian_bound(m)
    ga = np.linalg.norm(det_jacobian_gradient(m, a[:, 0], a[:, 1]), axis=1)
    gb = np.linalg.norm(det_jacobian_gradient(m, b[:, 0], b[:, 1]), axis=1)
    same = (np.sign(fa) == np.sign(fb)) & (fa != 0.0)
    glob = np.abs(fa) + np.abs(fb) > L * h
    loc_a = np.abs(fa) > ga * h + 0.5 * H * h * h
    loc_b = np.abs(fb) > gb * h + 0.5 * H * h * h
    return same & (glob | loc_a | loc_b)


def certify_nonsingular(m: Manipulator, theta) -> tuple[bool, int, float]:
    """Certify that ``det J`` keeps one sign on a piecewise-linear joint path.

    Parameters
    ----------
    m : Manipulator
    theta : array_like, shape (k, 3) or (k, 2)
        Unwrapped joint path; ``(theta2, theta3)`` are its last two columns.
        The path is the polyline through these configurations.

    Returns
    -------
    certified : bool
        True when every segment of the polyline is proved free of zeros of
        ``det J`` by the bounds of :func:`det_lipschitz_bound` and
        :func:`det_hessian_bound` (see :func:`_segments_zero_free`): then
        ``det J`` keeps the sign of its first vertex along the whole path.
        This is a proof, not a sampling test.
    sign : int
        The sign of ``det J`` at the first vertex (0 if it vanishes there).
    min_abs_det : float
        ``min |det J|`` over the vertices.
    """
    th = np.asarray(theta, dtype=float)
    if th.ndim != 2 or th.shape[1] not in (2, 3) or len(th) < 2:
        raise ValueError(f"theta must have shape (k, 3) or (k, 2) with k >= 2; got {th.shape}")
    t23 = th[:, -2:]
    f = det_jacobian(m, t23[:, 0], t23[:, 1])
    ok = bool(np.all(_segments_zero_free(m, t23[:-1], t23[1:])))
    return ok, int(np.sign(f[0])), float(np.min(np.abs(f)))


# --- IK along a path of the section, vectorized -------------------------------

def section_ik(m: Manipulator, rho, z, tol: float = 1e-9) -> np.ndarray:
    """All IK solutions of many section points ``(rho, 0, z)`` at once.

    Real roots of the quartic (4) are lifted to configurations as in
    :func:`cuspidal.ik.ik`, polished by three Newton steps on the forward
    kinematics, and kept when ``|fk(theta) - p| <= tol (1 + |p|)``.

    Returns
    -------
    ndarray, shape (k, 4, 3)
        Joint angles wrapped to ``[-pi, pi)``; missing solutions are NaN.
    """
    rho = np.atleast_1d(np.asarray(rho, dtype=float))
    z = np.atleast_1d(np.asarray(z, dtype=float))
    rho, z = np.broadcast_arrays(rho, z)
    R, Z = rho * rho + z * z, z * z
    co = quartic_coefficients(m, R, Z)
    roots = batch_roots(co)  # (k, 4)
    real = np.abs(roots.imag) <= 1e-6 * (1.0 + np.abs(roots))
    th3 = 2.0 * np.arctan(roots.real)
    A = m.d3 + m.d4 * np.cos(th3)
    B = m.r2 + m.d4 * np.sin(th3)
    with np.errstate(divide="ignore", invalid="ignore"):
        th2 = np.arctan2(-z[:, None] / A, (R[:, None] - 1.0 - A * A - B * B) / (2.0 * A))
    u = 1.0 + A * np.cos(th2)
    th1 = -np.arctan2(B, u)
    th = np.stack([th1, th2, th3], axis=-1)
    p = np.stack([rho, np.zeros_like(rho), z], axis=-1)[:, None, :]
    p = np.broadcast_to(p, th.shape)
    ok = real & np.all(np.isfinite(th), axis=-1)
    th = np.where(ok[..., None], th, 0.0)
    for _ in range(3):
        J = jacobian(m, th)
        res = p - fk(m, th)
        good = np.abs(np.linalg.det(J)) > 1e-14
        Js = np.where(good[..., None, None], J, np.eye(3))
        step = np.linalg.solve(Js, res[..., None])[..., 0]
        step = np.where(good[..., None] & (np.linalg.norm(step, axis=-1) < 1e-2)[..., None],
                        step, 0.0)
        th = th + step
    err = np.linalg.norm(fk(m, th) - p, axis=-1)
    ok &= err <= tol * (1.0 + np.linalg.norm(p, axis=-1))
    th = wrap(th)
    return np.where(ok[..., None], th, np.nan)


def _wrapped_dist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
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
    path,
    theta0,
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
    P = np.asarray(path, dtype=float)
    if P.ndim != 2 or P.shape[1] != 2 or len(P) < 2:
        raise ValueError(f"path must have shape (k, 2) with k >= 2; got {P.shape}")
    t0 = np.asarray(theta0, dtype=float)
    if t0.shape != (3,):
        raise ValueError(f"theta0 must have shape (3,); got {t0.shape}")
    if not max_step > 0 or not min_ratio > 1:
        raise ValueError(f"max_step must be > 0 and min_ratio > 1; got {max_step!r}, {min_ratio!r}")
    p0 = fk(m, t0)
    if abs(np.hypot(p0[0], p0[1]) - P[0, 0]) + abs(p0[2] - P[0, 1]) > 1e-8 * (1 + np.abs(P[0]).sum()):
        raise ValueError("theta0 does not reach path[0]")
    # the section points are taken at y = 0; theta0 may have any theta1: a
    # rotation about the z axis changes theta1 only, by this offset
    A0 = m.d3 + m.d4 * np.cos(t0[2])
    offset = float(wrap(t0[0] + np.arctan2(m.r2 + m.d4 * np.sin(t0[2]), 1.0 + A0 * np.cos(t0[1]))))

    def solve(points):
        s = section_ik(m, points[:, 0], points[:, 1])
        s[..., 0] = wrap(s[..., 0] + offset)
        return s

    state = {"max": 0.0, "sep": np.inf}

    def step(cur, cand):
        cand = cand[np.all(np.isfinite(cand), axis=1)]
        if len(cand) == 0:
            return None
        d = _wrapped_dist(cand, cur)
        o = np.argsort(d)
        if d[o[0]] > max_step:
            return None
        ratio = d[o[1]] / max(d[o[0]], 1e-300) if len(o) > 1 else np.inf
        if ratio < min_ratio:
            return None
        nxt = cur + wrap(cand[o[0]] - cur)
        if certify and not _segments_zero_free(m, cur[None, 1:], nxt[None, 1:])[0]:
            return None
        state["max"] = max(state["max"], float(d[o[0]]))
        state["sep"] = min(state["sep"], float(ratio))
        return nxt

    def track(cur, a, b, sol_b, depth):
        nxt = step(cur, sol_b)
        if nxt is not None:
            return [(nxt, b)]
        if depth >= max_depth:
            return None
        s = np.linspace(0.0, 1.0, 9)[1:, None]
        pts = a + s * (b - a)
        sols = solve(pts)
        out, c, prev = [], cur, a
        for q, sq in zip(pts, sols):
            piece = track(c, prev, q, sq, depth + 1)
            if piece is None:
                return None
            out += piece
            c, prev = piece[-1][0], q
        return out

    sols = solve(P)
    out = [(t0, P[0])]
    complete = True
    for i in range(1, len(P)):
        piece = track(out[-1][0], P[i - 1], P[i], sols[i], 0)
        if piece is None:
            complete = False
            break
        out += piece
    theta = np.array([t for t, _ in out])
    pts = np.array([q for _, q in out])
    return Lift(theta, pts, complete, state["max"], state["sep"])


# --- posture change around a cusp ---------------------------------------------

def cusp_circle(m: Manipulator, cusp: tuple[float, float], radius: float, n: int = 720):
    """Check a circle around a cusp and pick its start point.

    The circle of centre ``cusp`` and radius ``radius`` is valid when no
    other cusp, node or image of an ``F1`` line lies within ``1.5 radius`` of
    the centre, and the number of IK solutions along it (sampled at ``4 n``
    points) takes two values that differ by 2 on two arcs only: it then
    crosses exactly two critical branches, those meeting at the cusp.

    Returns
    -------
    (phi0, counts) or None
        ``phi0`` is the polar angle of the middle of the arc with more
        solutions; ``counts = (n_low, n_high)``.  None if the circle is not
        valid.
    """
    others = [cusp_points(m).points, node_points(m).points, f1_points(m)]
    others = np.concatenate([o.reshape(-1, 2) for o in others])
    dist = np.hypot(others[:, 0] - cusp[0], others[:, 1] - cusp[1])
    if np.any((dist > 1e-9 * (1.0 + abs(cusp[0]))) & (dist < 1.5 * radius)):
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
    assert hi[mid] and len(idx) == k
    return float(phi[mid]), (int(vals[0]), int(vals[1]))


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
        All IK solutions of ``p`` (:func:`cuspidal.ik.ik`).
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


def _match(solutions: np.ndarray, theta: np.ndarray, tol: float = 1e-6) -> int:
    d = _wrapped_dist(solutions, wrap(theta))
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
        Index into :func:`cuspidal.cusps.cusp_points` (sorted by ``z`` then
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


# --- aspects of generic manipulators -------------------------------------------

def _curve_table(m: Manipulator, theta2: np.ndarray) -> np.ndarray:
    vals = [f2_theta3(m, theta2, 0), f2_theta3(m, theta2, 1)]
    vals += [np.full_like(theta2, a) for a in f1_theta3(m)]
    return np.stack(vals, axis=-1)


def aspect_index(m: Manipulator, theta2, theta3) -> np.ndarray:
    """Label of the aspect of configurations of a generic manipulator.

    Every singular curve is a graph over ``theta2`` and, for a generic
    manipulator, no two of them meet, so the aspects are the bands between
    consecutive curves.  The label is the index of the curve just below the
    configuration in ``theta3`` (cyclically): 0, 1 for the ``F2`` branches,
    2, 3 for the ``F1`` lines, in the order of
    :func:`cuspidal.singularities.singular_curves`.

    Raises
    ------
    ValueError
        If ``m`` is not generic (crossing curves or the double line
        ``d3 = d4``): its aspects are not bands.
    """
    if m.d3 == m.d4 or len(crossing_points(m)):
        raise ValueError(f"aspect_index needs a generic manipulator (no crossing of "
                         f"singular curves, d3 != d4); {m} is not generic")
    t2, t3 = np.broadcast_arrays(np.asarray(theta2, float), np.asarray(theta3, float))
    v = _curve_table(m, t2)
    above = np.mod(t3[..., None] - v, TWO_PI)
    return np.argmin(above, axis=-1)


def solutions_per_aspect(m: Manipulator, points) -> np.ndarray:
    """Number of IK solutions of points in each aspect (generic ``m``).

    Parameters
    ----------
    m : Manipulator
        A generic manipulator (see :func:`aspect_index`).
    points : array_like, shape (3,) or (k, 3)
        Points ``(x, y, z)``.  Their IK solutions are computed in the section
        (:func:`section_ik` at ``(sqrt(x^2 + y^2), z)``): a rotation about the
        ``z`` axis changes ``theta1`` only, not the aspect.

    Returns
    -------
    ndarray of int, shape (n_curves,) or (k, n_curves)
        ``n_curves = 2 + number of F1 lines``, indexed as in
        :func:`aspect_index`.
    """
    p = np.asarray(points, dtype=float)
    single = p.ndim == 1
    p = np.atleast_2d(p)
    if p.shape[-1] != 3 or p.ndim != 2:
        raise ValueError(f"points must have shape (3,) or (k, 3); got {np.shape(points)}")
    ncurves = 2 + len(f1_theta3(m))
    sols = section_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2])  # (k, 4, 3)
    ok = np.all(np.isfinite(sols), axis=-1)
    lab = aspect_index(m, np.where(ok, sols[..., 1], 0.0), np.where(ok, sols[..., 2], 0.0))
    out = np.zeros((len(p), ncurves), dtype=int)
    for k in range(ncurves):
        out[:, k] = np.sum(ok & (lab == k), axis=1)
    return out[0] if single else out
