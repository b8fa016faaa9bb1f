"""Any 3R positioning manipulator: its DH parameters and its kinematics (layer 1).

The general 3R manipulator of the library is written in modified
Denavit--Hartenberg parameters (Khalil--Kleinfinger, ``T_i = Rx(alpha_i)
Tx(d_i) Rz(theta_i) Tz(r_i)``), lengths over ``d2``:

* joint 1 about ``z0`` (``alpha1 = d1 = r1 = 0``);
* link 2: ``(alpha2, d2 = 1, theta2, r2)``;
* link 3: ``(alpha3, d3, theta3, r3)``;
* the end point at ``d4`` along ``x3`` and ``r4`` along ``z3``, in frame 3.

The paper's family is ``alpha2 = -pi/2, alpha3 = pi/2, r3 = r4 = 0``.  Since
``r3`` and ``r4`` both lie along ``z3``, the position depends only on ``C =
r3 + r4``.  In frame 2 (before ``Rz(theta2)``) the end point is ``v =
(d3 + d4 c3, ca3 d4 s3 - sa3 C, sa3 d4 s3 + ca3 C)``, and with ``W = v3 + r2``::

    |p|^2 = 1 + 2 (c2 v1 - s2 v2) + |v|^2 + 2 r2 v3 + r2^2
    z     = sa2 (s2 v1 + c2 v2) + ca2 W

are linear in ``(c2, s2)``; eliminating ``theta2`` gives the IK equation
``Q = sa2^2 F^2 / 4 + (z - ca2 W)^2 - sa2^2 (v1^2 + v2^2) = 0``, ``F = |p|^2 -
1 - |v|^2 - 2 r2 v3 - r2^2``, of degree 2 in ``(cos theta3, sin theta3)``:
its terms ``m0 .. m5`` (:func:`general_terms`) give the quartic in ``t =
tan(theta3/2)`` by the substitution of the paper's (4), and reduce to (3) at
the paper's twist angles (derived and checked in
:mod:`cuspidal.model.symbolic_general`).

This module knows nothing of :class:`~cuspidal.model.kinematics.Manipulator`:
its functions take any object with the attributes ``alpha2, alpha3, d3, d4,
r2, r3, r4`` (duck typing), so that the class can call them.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["mdh_transform", "cos_sin", "standard_to_modified", "robot_parameters", "frame2_point",
           "general_fk", "general_jacobian", "general_terms", "general_reach_squared",
           "general_lift", "general_det_terms"]


def mdh_transform(alpha: float, d: float, theta: float, r: float) -> np.ndarray:
    """Modified-DH (Khalil--Kleinfinger) homogeneous transform.

    ``T = Rx(alpha) Tx(d) Rz(theta) Tz(r)``.  Used to check the closed-form
    forward kinematics against the product of the link transforms.

    Parameters
    ----------
    alpha, d, theta, r : float
        Twist, common-normal length, joint angle and offset of the link.
    """
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return np.array(
        [
            [ct, -st, 0.0, d],
            [ca * st, ca * ct, -sa, -r * sa],
            [sa * st, sa * ct, ca, r * ca],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def cos_sin(alpha: float) -> tuple[float, float]:
    """``(cos alpha, sin alpha)``, exact (0, 1 or -1) at the multiples of ``pi/2``.

    So that the twist angles of the paper, ``-pi/2`` and ``pi/2`` in floats,
    give the orthogonal axes exactly (``math.cos(math.pi / 2)`` is ``6e-17``).

    Examples
    --------
    >>> cos_sin(-math.pi / 2), cos_sin(math.pi)
    ((0.0, -1.0), (-1.0, 0.0))
    """
    k = round(alpha / (math.pi / 2))
    if k * (math.pi / 2) == alpha:
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]
    return math.cos(alpha), math.sin(alpha)


def standard_to_modified(alpha1: float, a1: float, d2: float, alpha2: float, a2: float,
                         d3: float, a3: float) -> dict:
    """Standard (distal) DH parameters of a 3R arm -> the modified ones of the library.

    Standard DH (Spong; the ``DHRobot`` of the Robotics Toolbox) writes link
    ``i`` as ``Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`` and the end point is
    the origin of frame 3.  Since ``Tx`` and ``Rx`` commute, the product
    ``Rz(t1) Tz(d1) [Tx(a1) Rx(alpha1)] Rz(t2) Tz(d2) [Tx(a2) Rx(alpha2)]
    Rz(t3) Tz(d3) Tx(a3)`` is the modified chain with ``alpha2^m = alpha1,
    d2^m = a1, r2^m = d2, alpha3^m = alpha2, d3^m = a2, r3^m = d3, d4^m =
    a3, r4 = 0``, translated by ``d1`` along the axis of joint 1 (which
    changes no kinematic property, so ``d1`` and ``alpha3`` are not
    arguments).  Lengths are returned over ``d2^m = a1``.

    Parameters
    ----------
    alpha1, a1, d2, alpha2, a2, d3, a3 : float
        Standard DH parameters (radians, lengths in any unit); ``a1 > 0``.

    Returns
    -------
    dict
        Keyword arguments of :meth:`cuspidal.model.kinematics.Manipulator.from_dh`.

    Raises
    ------
    ValueError
        If ``a1 <= 0`` (axes 1 and 2 intersect: no length to divide by).

    Examples
    --------
    >>> p = standard_to_modified(-math.pi / 2, 2.0, 2.0, math.pi / 2, 4.0, 0.0, 3.0)
    >>> p["alpha2"] == -math.pi / 2, p["d3"], p["d4"], p["r2"], p["r3"]
    (True, 2.0, 1.5, 1.0, 0.0)
    """
    if not (math.isfinite(a1) and a1 > 0.0):
        raise ValueError(f"a1 must be a finite real > 0 (the lengths are divided by it; a1 = 0: "
                         f"axes 1 and 2 intersect, not covered); got {a1!r}")
    return {"alpha2": float(alpha1), "alpha3": float(alpha2), "d3": a2 / a1, "d4": a3 / a1,
            "r2": d2 / a1, "r3": d3 / a1, "r4": 0.0}


def robot_parameters(robot: object) -> dict:
    """The modified DH parameters of a 3-joint revolute Robotics Toolbox ``DHRobot``.

    Read by duck typing (no import of ``roboticstoolbox``): ``robot.links``
    is a sequence of 3 links with ``isrevolute``, ``a``, ``alpha``, ``d``
    and ``mdh`` (``True`` for a modified-DH robot, ``DHRobot(..., mdh=...)``).
    Joint offsets and the base height shift no kinematic property and are
    ignored; the end point is the translation of ``robot.tool`` (if any) in
    the last frame, else its origin.

    Raises
    ------
    TypeError
        If ``robot`` has no ``links`` sequence of DH links.
    ValueError
        If it has not exactly 3 joints, a joint is prismatic, or a
        parameter is not finite.
    """
    links = getattr(robot, "links", None)
    try:
        links = list(links)
    except TypeError:
        raise TypeError(f"robot must be a roboticstoolbox DHRobot (an object with a sequence "
                        f"'links' of DH links); got {robot!r}") from None
    if len(links) != 3:
        raise ValueError(f"robot must have exactly 3 joints (a 3R positioning manipulator); "
                         f"got {len(links)}")
    vals = []
    for i, link in enumerate(links, start=1):
        if not all(hasattr(link, k) for k in ("a", "alpha", "d", "isrevolute")):
            raise TypeError(f"robot.links[{i - 1}] must be a DH link (attributes a, alpha, d, "
                            f"isrevolute); got {link!r}")
        if not link.isrevolute:
            raise ValueError(f"robot.links[{i - 1}] (joint {i}) must be revolute; it is prismatic")
        a, alpha, d = float(link.a), float(link.alpha), float(link.d)
        for name, v in (("a", a), ("alpha", alpha), ("d", d)):
            if not math.isfinite(v):
                raise ValueError(f"robot.links[{i - 1}].{name} must be finite; got {v!r}")
        vals.append((a, alpha, d))
    (a1, al1, _), (a2, al2, d2), (a3, al3, d3) = vals
    q = _tool_point(robot)
    if getattr(links[0], "mdh", False):
        # modified DH: link i carries alpha_{i-1}, a_{i-1} and d_i; the end point is
        # the tool point in frame 3
        if a1 != 0.0 or al1 != 0.0:
            raise ValueError("robot.links[0] must have a = alpha = 0 (joint 1 is the base axis z0)")
        if not (a2 > 0.0):
            raise ValueError(f"robot.links[1].a (d2) must be > 0 (the lengths are divided by it); "
                             f"got {a2!r}")
        out = {"alpha2": al2, "alpha3": al3, "d3": a3 / a2, "r2": d2 / a2, "r3": d3 / a2}
        px, py, pz = (v / a2 for v in q)
    else:
        out = standard_to_modified(al1, a1, d2, al2, a2, d3, a3)
        ca, sa = cos_sin(al3)
        px, py, pz = ((a3 + q[0]) / a1, (ca * q[1] - sa * q[2]) / a1, (sa * q[1] + ca * q[2]) / a1)
    # a point off the x3 axis is (hypot, 0, pz) after a shift of theta3
    out["d4"], out["r4"] = math.hypot(px, py), pz
    return out


def _tool_point(robot: object) -> tuple[float, float, float]:
    """The translation of ``robot.tool`` (an SE3 with ``t``), or the origin."""
    t = getattr(getattr(robot, "tool", None), "t", None)
    if t is None:
        return (0.0, 0.0, 0.0)
    q = tuple(float(v) for v in np.asarray(t, dtype=float).ravel())
    if len(q) != 3 or not all(math.isfinite(v) for v in q):
        raise ValueError(f"robot.tool.t must be 3 finite reals; got {t!r}")
    return q


def _twists(m):
    return (*cos_sin(m.alpha2), *cos_sin(m.alpha3))


def frame2_point(m, c3, s3) -> tuple:
    """The end point ``v`` in frame 2 (before ``Rz(theta2) Tz(r2)``), any arithmetic.

    ``v = (d3 + d4 c3, ca3 d4 s3 - sa3 C, sa3 d4 s3 + ca3 C)``, ``C = r3 + r4``.
    """
    _, _, ca3, sa3 = _twists(m)
    C = m.r3 + m.r4
    return m.d3 + m.d4 * c3, ca3 * m.d4 * s3 - sa3 * C, sa3 * m.d4 * s3 + ca3 * C


def _arm(m, t2, t3):
    """Frame-1 coordinates ``(X, Y, Z)`` of the end point and their ``theta2``,
    ``theta3`` derivatives (before ``Rz(theta1)``), vectorised."""
    ca2, sa2, ca3, sa3 = _twists(m)
    c2, s2, c3, s3 = np.cos(t2), np.sin(t2), np.cos(t3), np.sin(t3)
    v1, v2, v3 = frame2_point(m, c3, s3)
    w1, w2, w3 = -m.d4 * s3, ca3 * m.d4 * c3, sa3 * m.d4 * c3  # dv/dtheta3

    def place(a1, a2, a3, const):
        y = s2 * a1 + c2 * a2
        return (const + c2 * a1 - s2 * a2, ca2 * y - sa2 * (a3 + const * m.r2),
                sa2 * y + ca2 * (a3 + const * m.r2))

    p = place(v1, v2, v3, 1.0)
    d2 = (-s2 * v1 - c2 * v2, ca2 * (c2 * v1 - s2 * v2), sa2 * (c2 * v1 - s2 * v2))
    d3 = place(w1, w2, w3, 0.0)
    return p, d2, d3


def general_fk(m, t1, t2, t3) -> np.ndarray:
    """The forward kinematics of the modified DH product, vectorised; shape (..., 3)."""
    (X, Y, Z), _, _ = _arm(m, t2, t3)
    c1, s1 = np.cos(t1), np.sin(t1)
    return np.stack(np.broadcast_arrays(c1 * X - s1 * Y, s1 * X + c1 * Y, Z), axis=-1)


def general_jacobian(m, t1, t2, t3) -> np.ndarray:
    """The Jacobian of :func:`general_fk`, shape (..., 3, 3), columns per joint."""
    (X, Y, _), d2, d3 = _arm(m, t2, t3)
    c1, s1 = np.cos(t1), np.sin(t1)
    cols = [(-s1 * X - c1 * Y, c1 * X - s1 * Y, 0.0 * X)]
    cols += [(c1 * a - s1 * b, s1 * a + c1 * b, c) for a, b, c in (d2, d3)]
    J = np.stack([np.stack(np.broadcast_arrays(*col), axis=-1) for col in cols], axis=-1)
    return J


def general_terms(m, R, z, twists=None, lengths=None) -> tuple:
    """The terms ``m0 .. m5`` of the IK equation of any 3R, in any arithmetic.

    ``Q = m5 c3^2 + m4 s3^2 + m3 c3 s3 + m2 c3 + m1 s3 + m0`` (module
    docstring), ``R = |p|^2`` and the signed ``z`` (with ``cos alpha2 != 0``
    the equation is not even in ``z``).  ``twists = (ca2, sa2, ca3, sa3)``
    and ``lengths = (d3, d4, r2, C)`` may be passed in another arithmetic
    (rationals); by default the floats of ``m``.  At the paper's twist angles
    these are the terms of (3) (:func:`cuspidal.model.kinematics.quartic_terms`).

    Examples
    --------
    >>> from types import SimpleNamespace as M
    >>> m = M(alpha2=-math.pi / 2, alpha3=math.pi / 2, d3=2.0, d4=1.5, r2=1.0, r3=0.0, r4=0.0)
    >>> [float(v) for v in general_terms(m, 21.25, 0.0)]  # the point fk(0, 0, 0)
    [36.0, -19.5, -45.0, 9.0, 4.5, 9.0]
    """
    ca2, sa2, ca3, sa3 = _twists(m) if twists is None else twists
    d3, d4, r2, C = (m.d3, m.d4, m.r2, m.r3 + m.r4) if lengths is None else lengths
    S = sa2 * sa2
    K = R - 1 - d3 * d3 - d4 * d4 - C * C - r2 * r2 - 2 * r2 * ca3 * C
    H = z - ca2 * (r2 + ca3 * C)
    h = ca2 * sa3 * d4
    m5 = S * d3 * d3 * d4 * d4
    m4 = S * sa3 * sa3 * d4 * d4 * (r2 * r2 + 1) + h * h
    m3 = 2 * S * d3 * d4 * d4 * r2 * sa3
    m2 = -S * d3 * d4 * (K + 2)
    m1 = -S * K * r2 * sa3 * d4 - 2 * H * h + 2 * S * sa3 * ca3 * d4 * C
    m0 = S * K * K / 4 + H * H - S * (d3 * d3 + d4 * d4 + sa3 * sa3 * C * C)
    return m0, m1, m2, m3, m4, m5


def general_reach_squared(m) -> float:
    """An upper bound of ``|fk|^2``: ``(1 + sqrt((d3 + d4)^2 + C^2))^2 + (|r2| + d4 + |C|)^2``.

    ``|p|^2 = (1 + c2 v1 - s2 v2)^2 + (s2 v1 + c2 v2)^2 + W^2 <= (1 + |v|)^2 + W^2``.
    """
    C = m.r3 + m.r4
    return (1.0 + math.hypot(m.d3 + m.d4, C)) ** 2 + (abs(m.r2) + m.d4 + abs(C)) ** 2


def general_lift(m, theta3, R, z) -> tuple:
    """The lift of a root ``theta3``: ``(theta2, u, B)``, vectorised.

    ``c2 v1 - s2 v2 = F / 2`` and ``s2 v1 + c2 v2 = (z - ca2 W) / sa2`` give
    ``theta2``; ``(u, B)`` are the frame-1 coordinates of the end point, so
    that ``theta1 = atan2(y, x) - atan2(B, u)``.  Needs ``sin alpha2 != 0``
    (the callers check).
    """
    ca2, sa2, _, _ = _twists(m)
    c3, s3 = np.cos(theta3), np.sin(theta3)
    v1, v2, v3 = frame2_point(m, c3, s3)
    W = v3 + m.r2
    half_f = (np.asarray(R, dtype=float) - 1.0 - v1 * v1 - v2 * v2 - W * W) / 2.0
    g = (np.asarray(z, dtype=float) - ca2 * W) / sa2
    th2 = np.arctan2(v1 * g - v2 * half_f, v1 * half_f + v2 * g)
    c2, s2 = np.cos(th2), np.sin(th2)
    return th2, 1.0 + c2 * v1 - s2 * v2, ca2 * (s2 * v1 + c2 * v2) - sa2 * W


def general_det_terms(m, c3, s3, one=1.0, twists=None, lengths=None) -> tuple:
    """``(a, b, c)`` with ``det J = a cos theta2 + b sin theta2 + c``, in any arithmetic.

    ``det J`` does not depend on ``theta1`` and is linear in ``(c2, s2)``: in
    frame 2 only the column of joint 1, ``z1 x (p - o1)`` with ``z1 = (sa2 s2,
    sa2 c2, ca2)`` and ``o1 = -(c2, -s2, r2)``, depends on ``theta2``.  With
    ``n = (e3 x v) x (z3 x (v - o3))`` (``z3 = (0, -sa3, ca3)``, ``o3 = (d3, 0,
    0)``) and ``W = v3 + r2``::

        a = n . (sa2 W, ca2, -sa2 v1),  b = n . (ca2, -sa2 W, sa2 v2),
        c = n . (-ca2 v2, ca2 v1, -sa2).

    ``c3, s3`` may be the homogenised ``1 - t^2, 2 t`` with ``one = 1 + t^2``
    (polynomials in ``t = tan(theta3/2)``): then every term is ``one^3`` times
    its value.  At the paper's twists, ``(a, b, c) = d4 (A D, r3 D, A s3)``
    (:mod:`cuspidal.singular.offset`: ``det J = d4 (A s3 + W cos psi D)``).

    Examples
    --------
    >>> from types import SimpleNamespace as M
    >>> m = M(alpha2=-math.pi / 2, alpha3=math.pi / 2, d3=2.0, d4=1.5, r2=1.0, r3=0.0, r4=0.0)
    >>> [float(v) for v in general_det_terms(m, 0.0, 1.0)]  # theta3 = pi/2: A = 2, D = 2
    [6.0, 0.0, 3.0]
    """
    ca2, sa2, ca3, sa3 = _twists(m) if twists is None else twists
    d3, d4, r2, C = (m.d3, m.d4, m.r2, m.r3 + m.r4) if lengths is None else lengths
    v1 = d3 * one + d4 * c3
    v2 = ca3 * d4 * s3 - sa3 * C * one
    v3 = sa3 * d4 * s3 + ca3 * C * one
    e1 = d4 * c3  # v - o3
    u = (-v2, v1, 0 * one)  # e3 x v
    w = (-sa3 * v3 - ca3 * v2, ca3 * e1, sa3 * e1)  # z3 x (v - o3)
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    W = v3 + r2 * one
    a = n[0] * sa2 * W + n[1] * ca2 * one - n[2] * sa2 * v1
    b = n[0] * ca2 * one - n[1] * sa2 * W + n[2] * sa2 * v2
    c = -n[0] * ca2 * v2 + n[1] * ca2 * v1 - n[2] * sa2 * one
    return a, b, c
