"""The singular set with an offset ``r3 != 0``: the folds and the singular arcs (see :mod:`cuspidal.singular.offset`).

The folds ``|g| = 1`` are the real roots of the degree-8 polynomial
(:func:`fold_coefficients`), isolated exactly (:func:`folds`); between them
the singular set is a closed curve (:class:`SingularArc`,
:func:`singular_arcs`); on ``d4^2 = d3^2 + r2^2`` a whole line ``theta3 =
const`` is singular (:func:`singular_line`).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import flint
import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import TWO_PI, wrap
from cuspidal.base.tolerances import OFFSET_LINE_MATCH_TOL
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.offset_chart import _terms, check_offset, check_resolvable

__all__ = [
    "fold_coefficients",
    "Folds",
    "folds",
    "singular_line",
    "SingularArc",
    "singular_arcs",
    "arc_theta3",
]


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
