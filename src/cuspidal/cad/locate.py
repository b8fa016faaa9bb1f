"""The cell of the CAD that holds a point, exactly.

:func:`locate_cell` takes its coordinates by keyword (the CAD's order
``d3, r2, d4`` differs from the public ``d3, d4, r2``), as exact rationals (a
float ``v`` is ``Fraction(v)``), and counts the zone boundaries below ``d3``,
the sections of the ``(d3, r2)`` stack below ``r2`` and those of the ``d4``
stack below ``d4``.  A point on a boundary raises :class:`OnBoundaryError`.
"""
from __future__ import annotations

import math
import numbers
from fractions import Fraction
from functools import lru_cache

import numpy as np
import sympy as sp

from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN, supported_range_message

from .decomposition import cad
from .flintpoly import frac, specialise, univariate
from .roots import stack

__all__ = ["OnBoundaryError", "check_keywords", "locate_cell"]


class OnBoundaryError(ValueError):
    """The point lies on a cell boundary of the CAD (it has no open cell).

    Attributes
    ----------
    surface : str
        The name of the polynomial it lies on (a zone boundary, a level-2
        section or a level-3 surface).
    level : int
        1 (a zone boundary ``d3 = c``), 2 (an ``r2``-section) or 3 (a surface
        in ``d4``).
    """

    def __init__(self, message: str, surface: str, level: int):
        super().__init__(message)
        self.surface = surface
        self.level = level


def _exact(v, name: str) -> Fraction:
    """``v`` as an exact rational, checked: a real number (not a bool, not a
    string), finite, > 0 and in the supported range."""
    allowed = (f"{name} must be a finite real number > 0 (an int, a float or a Fraction; a length "
               "divided by d2)")
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise TypeError(f"{allowed}; got {v!r} of type {type(v).__name__}")
    if isinstance(v, Fraction):
        q = v
    elif isinstance(v, numbers.Integral):
        q = Fraction(int(v))
    else:
        f = float(v)
        if not math.isfinite(f):
            raise ValueError(f"{allowed}; got {v!r}")
        q = Fraction(f)
    if q <= 0:
        raise ValueError(f"{allowed}; got {v!r}")
    if not Fraction(SUPPORTED_MIN) <= q <= Fraction(SUPPORTED_MAX):
        raise ValueError(f"{supported_range_message(name)}; got {v!r}")
    return q


#: How many fibres :func:`_fibre` keeps: a sweep along one column of the CAD
#: (the same ``d3``, or the same ``(d3, r2)``) isolates the roots of its stack once.
_FIBRE_CACHE = 256


@lru_cache(maxsize=_FIBRE_CACHE)
def _fibre(level: int, fixed: tuple) -> tuple:
    """The stack of ``level`` (2: in ``r2`` over ``d3``; 3: in ``d4`` over ``(d3, r2)``) at the
    exact point ``fixed`` (``((name, Fraction), ...)``): ``((Root, specialised Poly), ...)``.

    A pure function of exact rationals, cached: the roots and the polynomials are the same
    at every call (:func:`.roots.stack` raises the same ``ValueError`` each time, uncached).
    """
    c = cad()
    level_polys, var = (c.level2_flint, "r2") if level == 2 else (c.level3_flint, "d4")
    at = dict(fixed)
    return tuple((r, specialise(level_polys[r.name], at, var)) for r in stack(level_polys, var, at))


def _count_below(level: int, fixed: dict, x: Fraction, what: str) -> int:
    """Number of distinct positive roots below ``x`` (:class:`OnBoundaryError` if ``x`` is one)."""
    xr = sp.Rational(x.numerator, x.denominator)
    count = 0
    for r, p in _fibre(level, tuple(fixed.items())):
        lo, hi = r.lo, r.hi
        while lo <= x <= hi:
            if p.eval(xr) == 0:
                raise OnBoundaryError(f"{what}: the point lies on the surface {r.name} (a cell boundary)",
                                      r.name, level)
            if lo == hi:
                break
            lo, hi = map(frac, p.refine_root(lo, hi, eps=(hi - lo) / 8))
        if hi < x:
            count += 1
    return count


def _zone(x3: Fraction, d3) -> int:
    """The zone ``i`` of ``d3 = x3`` (:class:`OnBoundaryError` on a zone boundary)."""
    c = cad()
    i = 1
    for z in c.zones:
        p = univariate(c.level1_flint[z.name], "d3")
        lo, hi = z.lo, z.hi
        while lo <= x3 <= hi:
            if p.eval(sp.Rational(x3.numerator, x3.denominator)) == 0:
                raise OnBoundaryError(f"d3 = {d3!r} is a zone boundary (root of {z.name})", z.name, 1)
            lo, hi = map(frac, p.refine_root(lo, hi, eps=(hi - lo) / 8))
        if hi < x3:
            i += 1
    return i


def check_keywords(function: str, args: tuple, d3, d4, r2) -> None:
    """The coordinates of ``function`` given by keyword, all three: else a
    ``TypeError`` that names the CAD's order (``d3, r2, d4``) and the public one."""
    if args:
        raise TypeError(f"{function} takes its coordinates by keyword: {function}(d3=..., d4=..., r2=...) "
                        f"(got {len(args)} positional argument{'s' if len(args) != 1 else ''}; "
                        "the CAD's order d3, r2, d4 differs from the public d3, d4, r2)")
    missing = [n for n, v in (("d3", d3), ("d4", d4), ("r2", r2)) if v is None]
    if missing:
        raise TypeError(f"{function} needs d3=, d4= and r2=; missing {', '.join(missing)}")


def locate_cell(*args, d3=None, d4=None, r2=None) -> tuple[int, int, int]:
    """Label ``(i, j, k)`` of the open cell holding the point, keyword-only.

    Parameters
    ----------
    d3, d4, r2 : float, int or Fraction
        The manipulator, by keyword; taken exactly (a float ``v`` as
        ``Fraction(v)``).

    Raises
    ------
    TypeError
        If the coordinates are passed by position, one is missing, or one is
        not a real number (a bool, a string, a complex, a list...).
    ValueError
        If a coordinate is not finite and > 0, or outside the supported range
        ``[1e-5, 1e5]`` (:mod:`cuspidal.base.tolerances`).
    OnBoundaryError
        If it lies on a cell boundary (a zone boundary in ``d3``, a section
        of the ``(d3, r2)`` stack, or one of the surfaces in ``d4``); a
        subclass of ``ValueError``.

    Examples
    --------
    The manipulator of Table 4 (a) of the paper, printed in cell (1, 1, 1):

    >>> locate_cell(d3=0.21, d4=0.05, r2=0.1)
    (1, 1, 1)
    """
    check_keywords("locate_cell", args, d3, d4, r2)
    x3, x2, x4 = _exact(d3, "d3"), _exact(r2, "r2"), _exact(d4, "d4")
    i = _zone(x3, d3)
    try:
        j = 1 + _count_below(2, {"d3": x3}, x2, "r2")
        k = 1 + _count_below(3, {"d3": x3, "r2": x2}, x4, "d4")
    except OnBoundaryError as exc:
        raise OnBoundaryError(f"({d3!r}, {r2!r}, {d4!r}) is on a cell boundary: {exc}",
                              exc.surface, exc.level) from None
    except ValueError as exc:
        raise ValueError(f"({d3!r}, {r2!r}, {d4!r}) is on a cell boundary: {exc}") from None
    return (i, j, k)
