"""The reduced model of a manipulator with an offset ``r3 != 0`` (layer 2).

In frame 2 the end point is ``(A, -r3, d4 sin theta3)`` with ``A = d3 + d4
cos theta3``, ``B = r2 + d4 sin theta3``.  Joint 2 turns the vector ``(A,
-r3)`` of length :func:`arm_length` ``W = sqrt(A^2 + r3^2)`` and angle
:func:`arm_angle` ``phi = atan2(r3, A)``; with ``psi = theta2 - phi``
(:func:`psi_from_theta2`)::

    A cos theta2 + r3 sin theta2 = W cos psi,  -A sin theta2 + r3 cos theta2 = -W sin psi
    rho^2 = (1 + W cos psi)^2 + B^2,           z = -W sin psi.

``W > 0`` when ``r3 != 0`` and ``phi`` stays in ``(0, pi)`` (``r3 > 0``) or
``(-pi, 0)`` (``r3 < 0``): the chart change ``(theta2, theta3) -> (psi,
theta3)`` does not wind, so homotopy classes are read in either chart.

The singular set.  ``det J = d4 (A s3 + W cos psi D)`` with ``D = d3 s3 - r2
c3``, so ``det J = 0`` is ``cos psi = g(theta3)`` (:func:`singular_cos_psi`),
``g = -A s3 / (W D)``.  Over each ``theta3``-interval where ``|g| <= 1`` the
set is the closed curve ``psi = +-arccos g`` (a :class:`SingularArc`); the
ends of the intervals are the *folds*, ``|g| = 1``, the real roots of the
degree-8 polynomial (:func:`fold_coefficients`)::

    P8(t) = (1 + t^2)^4 (A^2 s3^2 - W^2 D^2),   t = tan(theta3 / 2),

isolated exactly (python-flint's certified ``complex_roots`` on the
polynomial with the exact rational parameters).  An arc with ``g = 1`` at one
end and ``g = -1`` at the other winds once along ``psi`` (class ``(1, 0)``);
one with the same sign at both ends is contractible (class ``(0, 0)``).

The half ``psi in [0, pi]`` of an arc is the half ``z <= 0`` of its image;
by the symmetry ``psi -> -psi`` (``z -> -z``) it describes the upper half
``|z|`` of the critical curves.  Along it every quantity is a function of
``theta3`` alone (:func:`arc_point`)::

    W cos psi = -A s3 / D,   rho^2 = (1 - A s3 / D)^2 + B^2,
    z^2 = W^2 - (A s3 / D)^2 = r3^2 + A^2 (1 - s3^2 / D^2).

``rho`` does not depend on ``r3`` and ``z^2`` only through the shift
``+ r3^2``: the turning points of ``|z|`` along an arc (where
``d(z^2)/d theta3 = 0``: ``A = 0``, ``s3 = 0`` or the sextic ``r2 A = d4 D
(D^2 - s3^2)``, :func:`arc_breakpoints`) do not depend on ``r3`` either.

A degenerate family: when ``d4^2 = d3^2 + r2^2`` exactly, ``A`` and ``D``
vanish together at one ``theta3`` and the whole line ``theta3 = const`` is
singular (:func:`singular_line`).

The chart (``W``, ``phi``, ``psi``, ``g``, the checks) is in
:mod:`cuspidal.model.offset_chart`, the folds and the arcs in
:mod:`cuspidal.singular.offset_arcs`; this module adds the points, polylines and
images of the arcs, their breakpoints and crossings, and re-exports the
public names of both.
"""
from __future__ import annotations

from functools import lru_cache

import flint
import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import TWO_PI, wrap
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.offset_chart import (
    _terms,
    _theta,
    check_offset,
    check_resolvable,
)
from cuspidal.singular.offset_arcs import (
    SingularArc,
    _arcs,
    _exact_parts,
    _fmpq,
    _real_roots,
    folds,
    singular_line,
)

__all__ = [
    "arc_point",
    "arc_polyline",
    "arc_image",
    "arc_breakpoints",
    "non_smooth_points",
]


def arc_point(m: Manipulator, theta3: ArrayLike) -> tuple:
    """The point of the singular set above ``theta3`` with ``psi in [0, pi]``, and its image.

    On an arc, ``W cos psi = -A s3 / D`` and ``W sin psi = sqrt(W^2 - (A s3 /
    D)^2) >= 0``, so ``psi = atan2(W sin psi, W cos psi) in [0, pi]`` and the
    image has ``z = -W sin psi <= 0``.  The upper half ``|z|`` of the
    critical curves is ``(rho, -z)``; the other half is its mirror
    (``psi -> -psi``, ``theta2 -> 2 phi - theta2``).  Outside the arcs
    (``|g| > 1``) the square root is clamped to 0.  At a fold (``|g| = 1``)
    ``z = 0`` exactly in theory; the rounded fold gives ``|z|`` of order
    ``sqrt(eps) W`` (the square root amplifies the error): a sweep should
    take the ends of an arc on ``z = 0``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    theta3 : array_like
        Values of ``theta3`` on the arcs (e.g. :func:`arc_theta3` of an arc's
        ends), any shape.

    Returns
    -------
    (rho, z, theta2, theta3) : tuple of ndarray
        ``rho >= 0``, ``z <= 0``, ``theta2`` and ``theta3`` wrapped to
        ``[-pi, pi)``; each the shape of ``theta3``.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, r3=0.3)
    >>> rho, z, t2, t3 = arc_point(m, np.pi)   # A = 0.5, B = 1, g = 0: psi = pi/2
    >>> bool(np.isclose(rho, np.sqrt(2.0))), bool(np.isclose(z, -np.sqrt(0.5**2 + 0.3**2)))
    (True, True)
    >>> bool(abs(m.det_jacobian(t2, t3)) < 1e-12)
    True
    """
    check_offset(m)
    th3 = _theta("theta3", theta3)
    A, B, D, s3 = _terms(m, th3)
    W = np.hypot(A, m.r3)
    with np.errstate(divide="ignore", invalid="ignore"):
        wc = -A * s3 / D
    wc = np.clip(wc, -W, W)
    ws = np.sqrt(np.maximum((W - wc) * (W + wc), 0.0))
    rho = np.hypot(1.0 + wc, B)
    psi = np.arctan2(ws, wc)
    theta2 = wrap(psi + np.arctan2(m.r3, A))
    return rho, -ws, theta2, wrap(th3)


def arc_polyline(m: Manipulator, arc: SingularArc, n: int = 361) -> np.ndarray:
    """The arc as a closed unwrapped polyline on the torus ``(theta2, theta3)``.

    The half ``psi = arccos g`` from ``lo`` to ``hi`` (``n`` points) and back
    along ``psi = -arccos g`` (``n - 1`` more points), with ``theta2 = psi +
    phi`` continuous: the last point is the first one shifted by ``(2 pi,
    0)`` for a ``(1, 0)`` arc, and equal to it for a contractible one.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    arc : SingularArc
    n : int
        Points per half (>= 3).

    Returns
    -------
    ndarray, shape (2 n - 1, 2)
    """
    check_offset(m)
    s = np.linspace(0.0, 1.0, n)
    th3 = arc.theta3_at(s)
    A, _, D, s3 = _terms(m, th3)
    W = np.hypot(A, m.r3)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.clip(-A * s3 / (W * D), -1.0, 1.0)
    g[0], g[-1] = arc.g_lo, arc.g_hi  # the folds exactly
    psi = np.arccos(g)
    phi = np.arctan2(m.r3, A)
    k = 1.0 if arc.g_hi < 0 else 0.0  # continuity of -arccos g + 2 pi k at hi
    psi_back = (-psi + TWO_PI * k)[::-1][1:]
    t2 = np.concatenate([psi + phi, psi_back + phi[::-1][1:]])
    t3 = np.concatenate([th3, th3[::-1][1:]])
    return np.column_stack([t2, t3])


def arc_image(m: Manipulator, arc: SingularArc, n: int = 721) -> np.ndarray:
    """The image of an arc in the section: a closed polyline ``(rho, z)``.

    The half ``z <= 0`` (``psi in [0, pi]``, :func:`arc_point`) from ``lo``
    to ``hi``, then its mirror ``z >= 0`` back to ``lo``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    arc : SingularArc
    n : int
        Points per half (>= 3).

    Returns
    -------
    ndarray, shape (2 n - 1, 2)
    """
    check_offset(m)
    rho, z, _, _ = arc_point(m, arc.theta3_at(np.linspace(0.0, 1.0, n)))
    z[0] = z[-1] = 0.0  # the folds exactly (arc_point gives ~sqrt(eps) W there)
    return np.column_stack([np.concatenate([rho, rho[::-1][1:]]),
                            np.concatenate([z, -z[::-1][1:]])])


def _turning_poly(m: Manipulator) -> flint.fmpq_poly:
    """``(1 + t^2)^3 (r2 A - d4 D (D^2 - s3^2))``: ``d(z^2)/d theta3 = 2 A s3 E / D^3``."""
    Aq, Dq, s, q = _exact_parts(m)
    r2, d4 = _fmpq(m.r2), _fmpq(m.d4)
    return r2 * Aq * q * q - d4 * Dq * (Dq * Dq - s * s)


def arc_breakpoints(m: Manipulator) -> list[np.ndarray]:
    """Per arc, the ``theta3`` between which ``|z|`` is monotone along it.

    Along an arc ``z^2 = r3^2 + A^2 (1 - s3^2 / D^2)`` is a function of
    ``theta3`` and ``d(z^2)/d theta3 = 2 A s3 E / D^3`` with ``E = r2 A - d4
    D (D^2 - s3^2)``; so ``|z|`` can turn only where ``A = 0``, ``s3 = 0``
    or ``E = 0`` (a sextic in ``t``, isolated exactly; its roots include
    the cusps, where the image curve turns back).  The ends (folds) are
    included.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    list of ndarray
        One sorted array per arc of :func:`singular_arcs`, from ``lo`` to
        ``hi`` (unwrapped as the arc).
    """
    check_resolvable(m)
    return [b.copy() for b in _breakpoints(m)]


@lru_cache(maxsize=1024)
def _breakpoints(m: Manipulator) -> tuple[np.ndarray, ...]:
    cand = [0.0, np.pi]
    if m.d4 >= m.d3:
        a = float(np.arccos(-m.d3 / m.d4))
        cand += [a, -a]
    p = _turning_poly(m)
    cand += [2.0 * np.arctan(t) for t, _ in _real_roots(p)]
    if p.degree() < 6:  # a root at t = inf
        cand.append(np.pi)
    cand = np.array(cand)
    out = []
    for arc in _arcs(m):
        inside = []
        for c in cand:
            # the representative of c in (lo, hi)
            v = arc.lo + np.mod(c - arc.lo, TWO_PI)
            if arc.lo < v < arc.hi:
                inside.append(v)
        out.append(np.unique(np.array([arc.lo, *inside, arc.hi])))
        out[-1].setflags(write=False)  # shared by the cache
    return tuple(out)


def non_smooth_points(m: Manipulator) -> np.ndarray:
    """Points of the torus where the singular set of ``m`` (``r3 != 0``) is not smooth.

    There ``det J = d4 F`` with ``F = A s3 + W cos psi D`` and its gradient
    vanish.  ``dF/dpsi = -W sin psi D = 0`` leaves two cases:

    * ``sin psi = 0``: ``A s3 +- W D`` has a double root, i.e. a fold of
      multiplicity >= 2 (:func:`folds`), at ``psi = 0`` (``g = 1``) or
      ``pi`` (``g = -1``);
    * ``D = 0``, hence ``A = 0``: the singular line of the degenerate family
      (:func:`singular_line`), met by the arcs where ``cos psi = g* = d4
      s3^2 / (|r3| (d3 c3 + r2 s3))`` (the limit of ``g`` there), if
      ``|g*| <= 1``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    ndarray, shape (n, 2)
        ``(theta2, theta3)`` wrapped to ``[-pi, pi)``, sorted; empty for a
        generic manipulator.
    """
    check_resolvable(m)
    f = folds(m)
    pts = []
    for th3, k, g in zip(f.theta3, f.multiplicity, f.g):
        if k >= 2:
            psi = 0.0 if g > 0 else np.pi
            pts.append((float(wrap(psi + np.arctan2(m.r3, m.d3 + m.d4 * np.cos(th3)))), float(th3)))
    for a in singular_line(m):
        c3, s3 = np.cos(a), np.sin(a)
        gstar = m.d4 * s3 * s3 / (abs(m.r3) * (m.d3 * c3 + m.r2 * s3))
        if abs(gstar) <= 1.0:
            psi = float(np.arccos(gstar))
            phi = float(np.arctan2(m.r3, m.d3 + m.d4 * c3))
            for p in sorted({psi, -psi}):
                pts.append((float(wrap(p + phi)), float(wrap(a))))
    return np.array(sorted(pts), dtype=float).reshape(-1, 2)
