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
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import flint
import numpy as np
from numpy.typing import ArrayLike

from .kinematics import Manipulator, check_manipulator
from .numerics import TWO_PI, wrap
from .tolerances import OFFSET_LINE_MATCH_TOL, SUPPORTED_MAX, SUPPORTED_MIN
from .validation import real_array

__all__ = [
    "arm_length",
    "arm_angle",
    "psi_from_theta2",
    "theta2_from_psi",
    "singular_cos_psi",
    "fold_coefficients",
    "Folds",
    "folds",
    "singular_line",
    "SingularArc",
    "singular_arcs",
    "arc_theta3",
    "arc_point",
    "arc_polyline",
    "arc_image",
    "arc_breakpoints",
    "crossing_points",
    "check_offset",
    "check_resolvable",
]


def check_offset(m: object, name: str = "m") -> None:
    """Raise unless ``m`` is a :class:`Manipulator` with ``r3 != 0``.

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator.
    ValueError
        If ``m.r3 == 0`` (the reduced model needs ``W > 0``; the paper's
        family is handled by :mod:`cuspidal.singularities`), or ``|r3| >
        SUPPORTED_MAX`` (``1e5``, the supported range of the lengths: beyond
        it ``r3^2`` and the coefficients of the quartic overflow or swamp
        the other lengths).
    """
    check_manipulator(m, name)
    if m.r3 == 0.0:
        raise ValueError(f"{name} must have an offset r3 != 0 for cuspidal.offset (the reduced "
                         f"model needs W = sqrt(A^2 + r3^2) > 0); got {m!r}")
    if abs(m.r3) > SUPPORTED_MAX:
        raise ValueError(f"r3 must satisfy |r3| <= {SUPPORTED_MAX:g} (the supported range of the "
                         f"lengths over d2; beyond it the floating-point computations overflow); "
                         f"got {m.r3!r}")


def check_resolvable(m: object, name: str = "m") -> None:
    """:func:`check_offset`, and ``|r3| >= SUPPORTED_MIN`` for the singular set.

    For ``0 < |r3| < 1e-5`` (the smallest supported length over ``d2``) the
    folds near ``A = 0`` come in pairs about ``|r3|`` apart: their exact
    isolation needs a precision that grows without bound (seconds at
    ``1e-300``) and the floating-point arcs between them are not resolved.

    Raises
    ------
    TypeError, ValueError
        As :func:`check_offset`; ValueError also for ``|r3| < SUPPORTED_MIN``.
    """
    check_offset(m, name)
    if abs(m.r3) < SUPPORTED_MIN:
        raise ValueError(f"r3 must be 0 or satisfy {SUPPORTED_MIN:g} <= |r3| <= {SUPPORTED_MAX:g} for "
                         f"the singular set (smaller offsets split the folds near A = 0 by less "
                         f"than the supported lengths resolve); got {m.r3!r}")


def _theta(name: str, value: object) -> np.ndarray:
    return real_array(name, value, "finite real angles (radians)")


def _terms(m: Manipulator, theta3: np.ndarray):
    """``A, B, D, s3`` at ``theta3``."""
    c3, s3 = np.cos(theta3), np.sin(theta3)
    A = m.d3 + m.d4 * c3
    B = m.r2 + m.d4 * s3
    D = m.d3 * s3 - m.r2 * c3
    return A, B, D, s3


def arm_length(m: Manipulator, theta3: ArrayLike) -> np.ndarray:
    """``W = sqrt(A^2 + r3^2)``, the length of the arm turned by joint 2.

    Parameters
    ----------
    m : Manipulator
        With any ``r3`` (at ``r3 = 0``, ``W = |A|``).
    theta3 : array_like
        Joint angles (radians).

    Returns
    -------
    ndarray
        Same shape as ``theta3``.

    Examples
    --------
    >>> m = Manipulator(2, 1.5, 1, r3=2.0)
    >>> float(arm_length(m, np.pi))   # A = 0.5, r3 = 2
    2.0615528128088303
    """
    check_manipulator(m)
    th3 = _theta("theta3", theta3)
    return np.hypot(m.d3 + m.d4 * np.cos(th3), m.r3)


def arm_angle(m: Manipulator, theta3: ArrayLike) -> np.ndarray:
    """``phi = atan2(r3, A)``: ``theta2 = psi + phi``.

    In ``(0, pi)`` for ``r3 > 0`` and in ``(-pi, 0)`` for ``r3 < 0``, so it
    does not wind as ``theta3`` goes round.

    Parameters
    ----------
    m : Manipulator
    theta3 : array_like
        Joint angles (radians).
    """
    check_manipulator(m)
    th3 = _theta("theta3", theta3)
    return np.arctan2(m.r3, m.d3 + m.d4 * np.cos(th3))


def psi_from_theta2(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """``psi = theta2 - phi(theta3)``, wrapped to ``[-pi, pi)``.

    Parameters
    ----------
    m : Manipulator
    theta2, theta3 : array_like
        Broadcastable joint angles (radians).
    """
    t2 = _theta("theta2", theta2)
    return wrap(t2 - arm_angle(m, theta3))


def theta2_from_psi(m: Manipulator, psi: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """``theta2 = psi + phi(theta3)``, wrapped to ``[-pi, pi)``.

    Parameters
    ----------
    m : Manipulator
    psi, theta3 : array_like
        Broadcastable angles (radians).
    """
    p = _theta("psi", psi)
    return wrap(p + arm_angle(m, theta3))


def singular_cos_psi(m: Manipulator, theta3: ArrayLike) -> np.ndarray:
    """``g(theta3) = -A s3 / (W D)``: ``det J = 0`` is ``cos psi = g``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    theta3 : array_like
        Joint angles (radians).

    Returns
    -------
    ndarray
        ``+-inf`` where ``D = d3 sin theta3 - r2 cos theta3 = 0`` (no singular
        point at that ``theta3``), NaN where ``A s3`` vanishes there too.

    Raises
    ------
    ValueError
        If ``m.r3 == 0``.
    """
    check_offset(m)
    th3 = _theta("theta3", theta3)
    A, _, D, s3 = _terms(m, th3)
    with np.errstate(divide="ignore", invalid="ignore"):
        return -A * s3 / (np.hypot(A, m.r3) * D)


# --- the folds ------------------------------------------------------------------

def _fmpq(v: float) -> flint.fmpq:
    return flint.fmpq(*float(v).as_integer_ratio())


def _exact_parts(m: Manipulator):
    """Exact polynomials in ``t`` (times powers of ``q = 1 + t^2``): ``Aq, Dq, s, q``."""
    d3, d4, r2 = (_fmpq(v) for v in m.params)
    t = flint.fmpq_poly([0, 1])
    q = 1 + t * t
    c = 1 - t * t
    Aq = d3 * q + d4 * c
    Dq = d3 * 2 * t - r2 * c
    return Aq, Dq, 2 * t, q


def _fold_poly(m: Manipulator) -> flint.fmpq_poly:
    Aq, Dq, s, q = _exact_parts(m)
    r3 = _fmpq(m.r3)
    return Aq * Aq * s * s - (Aq * Aq + r3 * r3 * q * q) * Dq * Dq


def fold_coefficients(m: Manipulator) -> np.ndarray:
    """Coefficients of the fold polynomial ``P8``, highest power first.

    ``P8(t) = (1 + t^2)^4 (A^2 s3^2 - W^2 D^2)`` in ``t = tan(theta3/2)``:
    ``|g| <= 1`` (a singular point above ``theta3``) exactly where ``P8 <=
    0``.  Its leading coefficient ``-r2^2 ((d3 - d4)^2 + r3^2)`` never
    vanishes for ``r3 != 0`` (``theta3 = pi`` is never a fold).

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    ndarray, shape (9,)
        The exact rational coefficients rounded to floats.
    """
    check_offset(m)
    p = _fold_poly(m)
    co = [float(p[k].p) / float(p[k].q) for k in range(9)]
    return np.array(co[::-1])


def _real_roots(p: flint.fmpq_poly) -> list[tuple[float, int]]:
    """Real roots ``(t, multiplicity)`` of an exact polynomial, sorted (certified)."""
    if p.degree() <= 0:
        return []
    out = [(float(r.real.mid()), int(mult)) for r, mult in p.numer().complex_roots()
           if r.imag == 0]
    return sorted(out)


@dataclass(frozen=True)
class Folds:
    """The folds of the singular set: ``theta3`` where ``|g| = 1``.

    Attributes
    ----------
    theta3 : ndarray, shape (k,)
        The distinct real roots of ``P8`` as ``theta3 = 2 atan t``, sorted,
        in ``(-pi, pi)`` (the root of the singular line, if any, removed).
    multiplicity : ndarray of int, shape (k,)
        Their multiplicities (1 at a generic fold; an even one is a point
        where an arc touches ``|g| = 1`` without ending: a non-smooth point).
    g : ndarray, shape (k,)
        ``g = +-1`` at each fold (the sign of ``-A s3 / D``).
    """

    theta3: np.ndarray
    multiplicity: np.ndarray
    g: np.ndarray


def _line_theta3(m: Manipulator) -> float | None:
    """``theta3`` where ``A = D = 0`` (only when ``d4^2 = d3^2 + r2^2`` exactly)."""
    d3, d4, r2 = (_fmpq(v) for v in m.params)
    if d4 * d4 != d3 * d3 + r2 * r2:
        return None
    return float(np.arctan2(-m.r2 / m.d4, -m.d3 / m.d4))


def singular_line(m: Manipulator) -> np.ndarray:
    """The ``theta3`` of a whole singular line ``theta3 = const`` (a degeneracy).

    ``det J = d4 (A s3 + W cos psi D)`` vanishes for every ``psi`` where
    ``A = 0`` and ``D = 0``: ``cos theta3 = -d3/d4``, ``sin theta3 = -r2/d4``,
    which happens exactly when ``d4^2 = d3^2 + r2^2`` (tested in exact
    rational arithmetic on the given floats, e.g. ``(3, 5, 4)``).

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    ndarray, shape (0,) or (1,)
    """
    check_resolvable(m)
    a = _line_theta3(m)
    return np.empty(0) if a is None else np.array([a])


def folds(m: Manipulator) -> Folds:
    """The folds of ``m`` (``r3 != 0``), isolated exactly.

    The real roots of :func:`fold_coefficients` are isolated by arb's
    certified root finder on the exact rational polynomial (a float parameter
    is its exact binary value), with their multiplicities.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    Folds

    Examples
    --------
    >>> f = folds(Manipulator(2, 1.5, 1, r3=0.3))
    >>> len(f.theta3), f.multiplicity.tolist(), f.g.tolist()
    (4, [1, 1, 1, 1], [1.0, -1.0, 1.0, -1.0])
    """
    check_resolvable(m)
    return _folds(m)


@lru_cache(maxsize=1024)
def _folds(m: Manipulator) -> Folds:
    """:func:`folds` (cached per manipulator: the exact isolation takes ~1 ms)."""
    line = _line_theta3(m)
    th, mult = [], []
    for t, k in _real_roots(_fold_poly(m)):
        a = 2.0 * np.arctan(t)
        if line is not None and abs(float(wrap(a - line))) < OFFSET_LINE_MATCH_TOL:
            k -= 2  # the line root is a double root of P8, not a fold
        if k > 0:
            th.append(a)
            mult.append(k)
    th = np.array(th, dtype=float)
    A, _, D, s3 = _terms(m, th)
    g = np.sign(-A * s3 / D) if len(th) else np.empty(0)
    out = Folds(th, np.array(mult, dtype=int), g.astype(float))
    for arr in (out.theta3, out.multiplicity, out.g):
        arr.setflags(write=False)  # shared by the cache
    return out


# --- the arcs -------------------------------------------------------------------

@dataclass(frozen=True)
class SingularArc:
    """One closed curve of the singular set: ``cos psi = g(theta3)``, ``theta3 in [lo, hi]``.

    Attributes
    ----------
    lo, hi : float
        The folds bounding the arc, ``lo < hi`` (unwrapped: ``hi`` may exceed
        ``pi`` for the arc through ``theta3 = pi``).
    g_lo, g_hi : float
        ``g = +-1`` at ``lo`` and ``hi`` (``psi = 0`` or ``pi`` there).
    """

    lo: float
    hi: float
    g_lo: float
    g_hi: float

    @property
    def jumps(self) -> tuple[int, int]:
        """The homotopy class: ``(1, 0)`` if ``g`` changes sign between the ends, else ``(0, 0)``."""
        return (1, 0) if self.g_lo != self.g_hi else (0, 0)

    def theta3_at(self, s: ArrayLike) -> np.ndarray:
        """``theta3`` at the parameter ``s in [0, 1]`` (see :func:`arc_theta3`)."""
        return arc_theta3(self.lo, self.hi, s)


def arc_theta3(lo: ArrayLike, hi: ArrayLike, s: ArrayLike) -> np.ndarray:
    """``theta3 = lo + (hi - lo) (1 - cos(pi s)) / 2``, vectorised.

    The cosine spacing makes ``theta3 - lo ~ s^2`` near the folds, where
    ``psi`` and ``z`` behave like ``sqrt(theta3 - lo)``: the image point is
    then a smooth function of ``s`` up to the ends.

    Parameters
    ----------
    lo, hi, s : array_like
        Broadcastable; ``s in [0, 1]``.
    """
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    s = np.asarray(s, dtype=float)
    return lo + (hi - lo) * 0.5 * (1.0 - np.cos(np.pi * s))


def singular_arcs(m: Manipulator) -> tuple[SingularArc, ...]:
    """The closed curves of the singular set of ``m`` (``r3 != 0``), without a singular line.

    The ``theta3``-circle is cut at the folds of odd multiplicity; the
    intervals where ``P8 <= 0`` (the sign follows from the leading
    coefficient, negative, and the parities of the roots) are the arcs,
    sorted by ``lo``.  The arc through ``theta3 = pi`` (``g(pi) = 0``: it
    always exists) has ``hi > pi``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.

    Returns
    -------
    tuple of SingularArc

    Raises
    ------
    ValueError
        If ``m.r3 == 0``, or if no fold has odd multiplicity (``|g| <= 1`` on
        the whole circle: only possible on the degenerate family
        ``d4^2 = d3^2 + r2^2``; not supported).

    Examples
    --------
    >>> arcs = singular_arcs(Manipulator(2, 1.5, 1, r3=0.3))
    >>> [a.jumps for a in arcs]
    [(1, 0), (1, 0)]
    """
    check_resolvable(m)
    return _arcs(m)


@lru_cache(maxsize=1024)
def _arcs(m: Manipulator) -> tuple[SingularArc, ...]:
    f = _folds(m)
    odd = f.multiplicity % 2 == 1
    th, gs = f.theta3[odd], f.g[odd]
    if len(th) == 0:
        raise ValueError(f"the singular set of {m!r} has no fold (|g| <= 1 on the whole circle, "
                         "the degenerate family d4^2 = d3^2 + r2^2): not supported")
    k = len(th)
    # sign of P8 on (th[i], th[i+1]): negative on (th[-1], th[0] + 2 pi), the interval of pi
    arcs = []
    neg = True
    for i in range(k - 1, -1, -1):
        j = (i + 1) % k
        if neg:
            lo, hi = th[i], th[j] + (TWO_PI if j == 0 else 0.0)
            arcs.append(SingularArc(float(lo), float(hi), float(gs[i]), float(gs[j])))
        neg = not neg
    return tuple(sorted(arcs, key=lambda a: a.lo))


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


def crossing_points(m: Manipulator) -> np.ndarray:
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
