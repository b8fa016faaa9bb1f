"""The singular set of any 3R positioning manipulator (a model of
:mod:`cuspidal.singular.singularities`).

``det J`` does not depend on ``theta1`` and is linear in ``(cos theta2, sin
theta2)``: ``det J = a c2 + b s2 + c`` with ``a, b, c`` trigonometric
polynomials of ``theta3`` (:func:`cuspidal.model.dh.general_det_terms`).  With
``W = sqrt(a^2 + b^2)`` and ``phi = atan2(b, a)`` it is ``W cos(theta2 - phi)
+ c``, so the singular set is ``cos psi = g = -c / W``, ``psi = theta2 -
phi``: the structure of the offset model (:mod:`cuspidal.singular.offset`,
where ``(a, b, c) = d4 (A D, r3 D, A s3)``), for every twist.

Computed exactly (the parameters are the rationals of their floats, the
twists' cosines and sines too) as polynomials in ``t = tan(theta3 / 2)``
(times ``(1 + t^2)^3``):

* the common factor ``G = gcd(a, b, c)``: each real root is a *singular line*
  ``theta3 = const`` (every ``theta2``; the paper's ``F1`` lines, the elbow
  lines ``theta3 = 0, pi`` of parallel axes 2 and 3), whose image is one point
  when the end point lies on axis 2 there; a common root at ``t = inf`` (all
  of ``a, b, c`` below their formal degree) is the line ``theta3 = pi``;
* the *folds*: the real roots of ``F = c'^2 - a'^2 - b'^2`` (``a' = a / G``
  ...), with their multiplicities; ``|g| <= 1`` where ``F <= 0``;
* between consecutive folds of odd multiplicity where ``F < 0``, an *arc*
  (:class:`cuspidal.singular.offset_arcs.SingularArc`): the closed curve
  ``psi = +-arccos g`` over ``[lo, hi]``, of class ``(1, 0)`` when ``g``
  changes sign between its ends, ``(0, 0)`` otherwise; with no fold and ``F
  < 0`` everywhere, two *loops* ``psi = +-arccos g`` round the whole
  ``theta3``-circle, of class ``(w, 1)`` with ``w`` the winding of ``phi``.

Non-smooth points (``det J`` and its gradient vanish): folds of
multiplicity >= 2, and the points where a singular line meets an arc or a
loop; a line of multiplicity >= 2 is non-generic too.  A vanishing ``F`` or
``det J``, or a common factor of odd degree: degenerate designs, which raise
:class:`~cuspidal.model.choice.ModelNotAvailable` rather than get an answer.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import flint
import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import TWO_PI, wrap
from cuspidal.base.tolerances import GENERAL_AXIS_TOL, GENERAL_WINDING_SAMPLES
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.dh import cos_sin, general_det_terms, general_fk
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.model.quartic_roots import to_fmpq
from cuspidal.singular.offset_arcs import SingularArc, _real_roots, arc_theta3
from cuspidal.singular.torus_curves import SingularCurve

__all__ = ["GeneralSet", "general_set", "branch_terms", "branch_theta2", "half_point", "halves",
           "curve_classes", "curves", "images", "point_images", "non_smooth_points", "is_generic"]

#: The formal degree in ``t`` of ``a, b, c`` (``(1 + t^2)^3`` times a
#: trigonometric polynomial of degree 3).
_DEGREE = 6


@dataclass(frozen=True)
class GeneralSet:
    """The singular set of a 3R on the torus (module docstring).

    Attributes
    ----------
    lines : ndarray
        ``theta3`` of the singular lines, sorted, in ``(-pi, pi)``.
    line_multiplicity : ndarray of int
    folds : ndarray
        ``theta3`` of the folds, sorted, in ``[-pi, pi)``.
    fold_multiplicity : ndarray of int
    fold_g : ndarray
        ``g = +-1`` at each fold.
    arcs : tuple of SingularArc
    loops : bool
        Whether the set holds the two loops round the ``theta3``-circle.
    reduced : tuple of ndarray
        The float coefficients (highest first) of ``a', b', c'`` in ``t``: where
        there is a singular line, ``g`` and ``phi`` are read from them (the
        float ``a, b, c`` vanish together on the line).
    """

    lines: np.ndarray
    line_multiplicity: np.ndarray
    folds: np.ndarray
    fold_multiplicity: np.ndarray
    fold_g: np.ndarray
    arcs: tuple[SingularArc, ...]
    loops: bool
    reduced: tuple


def _exact_terms(m: Manipulator) -> tuple:
    """``(a, b, c)`` as exact polynomials in ``t`` (times ``(1 + t^2)^3``)."""
    twists = tuple(to_fmpq(v) for v in (*cos_sin(m.alpha2), *cos_sin(m.alpha3)))
    lengths = tuple(to_fmpq(v) for v in (m.d3, m.d4, m.r2)) + (to_fmpq(m.r3) + to_fmpq(m.r4),)
    t = flint.fmpq_poly([0, 1])
    return general_det_terms(None, 1 - t * t, 2 * t, 1 + t * t, twists, lengths)


def general_set(m: Manipulator) -> GeneralSet:
    """The singular set of ``m`` (any model: the general formulas), exactly.

    Raises
    ------
    ModelNotAvailable
        On a degenerate design: ``det J`` identically zero, a common factor
        of odd degree, ``F`` identically zero, or ``F`` zero at the sign test
        between two folds.

    Examples
    --------
    The paper's Figure 1: two arcs of class ``(1, 0)`` (its two ``F2``
    curves), no singular line.

    >>> s = general_set(Manipulator(2, 1.5, 1))
    >>> [a.jumps for a in s.arcs], s.lines.tolist(), s.loops
    ([(1, 0), (1, 0)], [], False)
    """
    check_manipulator(m)
    return _general_set(m)


def _theta3(t: float) -> float:
    return float(wrap(2.0 * np.arctan(t)))


@lru_cache(maxsize=1024)
def _general_set(m: Manipulator) -> GeneralSet:
    a, b, c = _exact_terms(m)
    if a == 0 and b == 0 and c == 0:
        raise ModelNotAvailable(f"the singular set of {m!r}: det J vanishes identically (degenerate)")
    G = a.gcd(b).gcd(c)
    lines = [(_theta3(t), k) for t, k in _real_roots(G)]
    # a line at theta3 = pi (t = inf): every term of degree below the formal one
    at_inf = _DEGREE - max(p.degree() for p in (a, b, c))
    if at_inf > 0:
        lines.append((-np.pi, at_inf))
    degree = _DEGREE - G.degree() - at_inf  # the formal degree of the reduced terms
    if degree % 2:
        raise ModelNotAvailable(f"the singular set of {m!r}: a common factor of odd degree "
                                "(a degenerate design): not yet available")
    a, b, c = (p / G for p in (a, b, c))  # exact division
    F = c * c - a * a - b * b
    if F == 0:
        raise ModelNotAvailable(f"the singular set of {m!r}: |g| = 1 identically (degenerate)")
    folds = [(_theta3(t), k) for t, k in _real_roots(F)]
    at_pi = 2 * degree - F.degree()
    if at_pi > 0:
        folds.append((-np.pi, at_pi))
    folds.sort()
    red = tuple(np.array([float(p[k]) for k in range(degree, -1, -1)]) for p in (a, b, c))
    if degree == _DEGREE:
        red = ()
    th = np.array([f[0] for f in folds], dtype=float)
    g_at = branch_terms(m, th, red)[0] if len(th) else np.empty(0)
    out = dict(lines=np.array([x[0] for x in lines], dtype=float),
               line_multiplicity=np.array([x[1] for x in lines], dtype=int),
               folds=th, fold_multiplicity=np.array([f[1] for f in folds], dtype=int),
               fold_g=np.where(g_at >= 0, 1.0, -1.0), reduced=red)

    def negative(theta: float) -> bool:
        v = F(to_fmpq(float(np.tan(theta / 2.0))))
        if v == 0:
            raise ModelNotAvailable(f"the singular set of {m!r}: F = 0 between two folds (degenerate)")
        return v < 0

    odd = [i for i, f in enumerate(folds) if f[1] % 2 == 1]
    arcs = []
    for j, i in enumerate(odd):
        nxt = odd[(j + 1) % len(odd)]
        lo, hi = th[i], th[nxt] + (TWO_PI if nxt <= i else 0.0)
        if negative(0.5 * (lo + hi)):
            arcs.append(SingularArc(float(lo), float(hi), float(out["fold_g"][i]),
                                    float(out["fold_g"][nxt])))
    loops = not odd and negative(0.0)
    s = GeneralSet(arcs=tuple(arcs), loops=loops, **out)
    for arr in (s.lines, s.line_multiplicity, s.folds, s.fold_multiplicity, s.fold_g, *s.reduced):
        arr.setflags(write=False)  # shared by the cache
    return s


def branch_terms(m: Manipulator, theta3: ArrayLike, reduced: tuple | None = None) -> tuple:
    """``(g, phi)`` at ``theta3``: ``det J = 0`` is ``cos(theta2 - phi) = g``.

    ``g = -c / W``, ``phi = atan2(b, a)`` of the float ``(a, b, c)``; with a
    singular line, of the reduced ``(a', b', c')`` in ``t = tan(theta3/2)``
    (``(1 + t^2)^k`` times their values: ``g`` and ``phi`` do not change), which
    stay defined across the line.
    """
    th = np.asarray(theta3, dtype=float)
    red = general_set(m).reduced if reduced is None else reduced
    if red:
        t = np.tan(th / 2.0)
        a, b, c = (np.polyval(p, t) for p in red)
    else:
        a, b, c = general_det_terms(m, np.cos(th), np.sin(th))
    with np.errstate(divide="ignore", invalid="ignore"):
        g = -c / np.hypot(a, b)
    return g, np.arctan2(b, a)


def branch_theta2(m: Manipulator, theta3: ArrayLike, sign: ArrayLike) -> np.ndarray:
    """``theta2 = phi + sign arccos g`` of the singular point above ``theta3`` (``sign = +-1``).

    ``g`` is clipped to ``[-1, 1]`` (outside the arcs the point is that of the
    nearest fold).  Not wrapped.
    """
    g, phi = branch_terms(m, theta3)
    return phi + np.asarray(sign, dtype=float) * np.arccos(np.clip(g, -1.0, 1.0))


def half_point(m: Manipulator, theta3: ArrayLike, sign: ArrayLike) -> tuple:
    """``(rho, z, theta2)`` of the singular point ``psi = sign arccos g`` above ``theta3``.

    At a fold (``theta3`` equal to a fold of :func:`general_set`, unwrapped by
    ``+-2 pi``) ``g`` is taken as its exact ``+-1``, so both halves of an arc
    end on one point.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, alpha3=1.1)
    >>> arc = general_set(m).arcs[0]
    >>> th3 = arc_theta3(arc.lo, arc.hi, np.linspace(0, 1, 5))  # on the arc
    >>> rho, z, th2 = half_point(m, th3, 1.0)
    >>> bool(np.all(np.abs(m.det_jacobian(th2, th3)) < 1e-12))
    True
    """
    th = np.asarray(theta3, dtype=float)
    g, phi = branch_terms(m, th)
    g = np.clip(g, -1.0, 1.0)
    s = general_set(m)
    for f, gf in zip(s.folds, s.fold_g):
        g = np.where((th == f) | (th == f + TWO_PI) | (th == f - TWO_PI), gf, g)
    th2 = phi + np.asarray(sign, dtype=float) * np.arccos(g)
    p = general_fk(m, 0.0, th2, th)
    return np.hypot(p[..., 0], p[..., 1]), p[..., 2], th2


def halves(m: Manipulator) -> list[tuple[float, float, float]]:
    """``(lo, hi, sign)`` of each half ``psi = sign arccos g`` over ``[lo, hi]``: both
    halves of each arc, then the two loops.

    Examples
    --------
    >>> [sg for *_, sg in halves(Manipulator(2, 1.5, 1))]
    [1.0, -1.0, 1.0, -1.0]
    """
    s = general_set(m)
    out = [(a.lo, a.hi, sg) for a in s.arcs for sg in (1.0, -1.0)]
    if s.loops:
        out += [(-np.pi, np.pi, 1.0), (-np.pi, np.pi, -1.0)]
    return out


def _arc_polyline(m: Manipulator, arc: SingularArc, n: int) -> np.ndarray:
    """An arc as a closed unwrapped polyline: ``psi = arccos g`` from ``lo`` to
    ``hi`` (``n`` points), back along ``-arccos g`` (``n - 1`` more)."""
    th3 = arc_theta3(arc.lo, arc.hi, np.linspace(0.0, 1.0, n))
    g, phi = branch_terms(m, th3)
    g = np.clip(g, -1.0, 1.0)
    g[0], g[-1] = arc.g_lo, arc.g_hi  # the folds exactly
    phi = np.unwrap(phi)
    psi = np.arccos(g)
    k = 1.0 if arc.g_hi < 0 else 0.0  # continuity of -arccos g + 2 pi k at hi
    t2 = np.concatenate([psi + phi, ((-psi + TWO_PI * k) + phi)[::-1][1:]])
    return np.column_stack([t2, np.concatenate([th3, th3[::-1][1:]])])


def _loop_polyline(m: Manipulator, sign: float, n: int) -> np.ndarray:
    th3 = np.linspace(-np.pi, np.pi, n)
    g, phi = branch_terms(m, th3)
    return np.column_stack([np.unwrap(phi) + sign * np.arccos(np.clip(g, -1.0, 1.0)), th3])


def curve_classes(m: Manipulator) -> list[tuple[int, int]]:
    """The jumps ``(n2, n3)`` of each curve of :func:`curves`, exactly where a polyline may not be.

    An arc: :attr:`SingularArc.jumps` (``phi`` goes back along the same
    ``theta3`` on its way back, so only ``psi`` winds).  A loop: ``(w, 1)``
    with ``w`` the winding of ``(a, b)`` round the origin as ``theta3`` goes
    round (:data:`~cuspidal.base.tolerances.GENERAL_WINDING_SAMPLES` samples;
    ``W > 0`` on a loop).  A line: ``(1, 0)``.

    Examples
    --------
    >>> curve_classes(Manipulator(2, 1.5, 1))     # the paper's Figure 1: class 2(1,0)
    [(1, 0), (1, 0)]
    """
    s = general_set(m)
    out = [a.jumps for a in s.arcs]
    if s.loops:
        th = np.linspace(-np.pi, np.pi, GENERAL_WINDING_SAMPLES)
        phi = np.unwrap(branch_terms(m, th)[1])
        w = int(round((phi[-1] - phi[0]) / TWO_PI))
        out += [(w, 1), (w, 1)]
    return out + [(1, 0)] * len(s.lines)


def _on_axis2(m: Manipulator, theta3: float) -> bool:
    """Whether the end point lies on axis 2 at ``theta3`` (a line then maps to one point)."""
    _, _, ca3, sa3 = (*cos_sin(m.alpha2), *cos_sin(m.alpha3))
    C = m.r3 + m.r4
    v1 = m.d3 + m.d4 * np.cos(theta3)
    v2 = ca3 * m.d4 * np.sin(theta3) - sa3 * C
    return bool(np.hypot(v1, v2) <= GENERAL_AXIS_TOL * (1.0 + m.d3 + m.d4 + abs(C)))


def _line_polyline(theta3: float, n: int) -> np.ndarray:
    return np.column_stack([np.linspace(-np.pi, np.pi, n), np.full(n, theta3)])


def curves(m: Manipulator, n: int) -> list[SingularCurve]:
    """The arcs (``n`` points for odd ``n``), the loops, then the singular lines
    (those whose image is a curve first, then those mapping to a point)."""
    s = general_set(m)
    half = (n + 1) // 2
    out = [SingularCurve("arc", k, _arc_polyline(m, arc, half)) for k, arc in enumerate(s.arcs)]
    if s.loops:
        out += [SingularCurve("loop", k, _loop_polyline(m, sg, n)) for k, sg in enumerate((1.0, -1.0))]
    lines = sorted(s.lines, key=lambda a: _on_axis2(m, a))
    out += [SingularCurve("line", k, _line_polyline(a, n)) for k, a in enumerate(lines)]
    return out


def _section(m: Manipulator, theta: np.ndarray) -> np.ndarray:
    p = m.fk(np.column_stack([np.zeros(len(theta)), theta]))
    return np.column_stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]])


def images(m: Manipulator, n: int) -> list[np.ndarray]:
    """The images ``(rho, z)`` of the curves of :func:`curves` that do not map to a point."""
    s = general_set(m)
    keep = len(s.arcs) + 2 * s.loops + sum(not _on_axis2(m, a) for a in s.lines)
    return [_section(m, c.theta) for c in curves(m, n)[:keep]]


def point_images(m: Manipulator) -> np.ndarray:
    """The points ``(rho, z)`` of the singular lines on which the end point lies on axis 2."""
    pts = [_section(m, _line_polyline(a, 3))[0] for a in general_set(m).lines if _on_axis2(m, a)]
    return np.array(pts, dtype=float).reshape(-1, 2)


def non_smooth_points(m: Manipulator) -> np.ndarray:
    """The folds of multiplicity >= 2 and the points where a line meets an arc or a loop.

    Returns
    -------
    ndarray, shape (n, 2)
        ``(theta2, theta3)`` wrapped to ``[-pi, pi)``, sorted.
    """
    s = general_set(m)
    pts = []
    for th3, k, g in zip(s.folds, s.fold_multiplicity, s.fold_g):
        if k >= 2:
            phi = float(branch_terms(m, th3)[1])
            pts.append((float(wrap(phi + (0.0 if g > 0 else np.pi))), float(th3)))
    for a in s.lines:
        inside = s.loops or any(arc.lo <= a + TWO_PI * j <= arc.hi for arc in s.arcs for j in (-1, 0, 1))
        if inside:
            for sg in sorted({1.0, -1.0}):
                pts.append((float(wrap(branch_theta2(m, a, sg))), float(a)))
    return np.array(sorted(set(pts)), dtype=float).reshape(-1, 2)


def is_generic(m: Manipulator) -> bool:
    """No non-smooth point and no singular line of multiplicity >= 2."""
    s = general_set(m)
    return len(non_smooth_points(m)) == 0 and bool(np.all(s.line_multiplicity == 1))
