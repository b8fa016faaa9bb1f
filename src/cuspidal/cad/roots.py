"""Exact isolation of real roots, rational sample points, and stacks.

Positive real roots of univariate polynomials over ``QQ`` are isolated in
rational intervals (sympy: Sturm/Descartes) and refined until the intervals
of different polynomials are disjoint, so their order is exact.  Sample
points between them are the simplest rationals (:func:`simplest_between`).
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

from cuspidal.base import tolerances

from .flintpoly import degree, frac, specialise

__all__ = ["Root", "simplest_between", "positive_roots", "samples", "stack", "has_positive_root"]


@dataclass(frozen=True)
class Root:
    """A real algebraic number: a root of the polynomial ``name`` isolated in ``[lo, hi]``.

    ``value`` is a float approximation (the midpoint of an interval of width
    :data:`cuspidal.base.tolerances.ROOT_VALUE_WIDTH`); ``lo == hi`` for a
    rational root.
    """

    name: str
    lo: Fraction
    hi: Fraction
    value: float


def simplest_between(a: Fraction, b) -> Fraction:
    """The simplest rational (smallest denominator, then numerator) in ``(a, b)``.

    ``0 <= a < b``; ``b`` may be ``math.inf``.

    Examples
    --------
    >>> simplest_between(Fraction(1, 3), Fraction(1, 2))
    Fraction(2, 5)
    """
    a = Fraction(a)
    n = math.floor(a)
    if b == math.inf or n + 1 < b:
        return Fraction(n + 1)
    b = Fraction(b)
    # n <= a < b <= n + 1 : x = n + 1/y with y in (1/(b - n), 1/(a - n))
    lo = 1 / (b - n)
    hi = math.inf if a == n else 1 / (a - n)
    return n + 1 / simplest_between(lo, hi)


def has_positive_root(p: sp.Poly) -> bool:
    """Whether the univariate ``p`` has a root in ``(0, oo)``."""
    return p.degree() > 0 and p.count_roots(0) - (1 if p.eval(0) == 0 else 0) > 0


def _isolate(name: str, p: sp.Poly) -> list:
    """``[name, p, lo, hi]`` for each positive root of ``p`` (intervals in ``(0, oo)``)."""
    out = []
    for (lo, hi), _ in p.intervals():
        lo, hi = frac(lo), frac(hi)
        while lo <= 0 < hi:
            lo, hi = map(frac, p.refine_root(lo, hi, eps=(hi - lo) / 4))
        if hi > 0:
            out.append([name, p, lo, hi])
    return out


def _separate(roots: list) -> None:
    """Refine the intervals in place until consecutive ones are disjoint."""
    roots.sort(key=lambda r: (r[2], r[3]))
    while True:
        overlap = [(a, b) for a, b in zip(roots, roots[1:]) if a[3] >= b[2]]
        if not overlap:
            return
        for a, b in overlap:
            for r in (a, b):
                if r[2] != r[3]:
                    r[2], r[3] = map(frac, r[1].refine_root(r[2], r[3], eps=(r[3] - r[2]) / 4))
        roots.sort(key=lambda r: (r[2], r[3]))


def positive_roots(named: dict, var: str) -> list:
    """Sorted positive roots of univariate sympy Polys ``{name: Poly}``, as :class:`Root`.

    Exact: rational isolating intervals, refined until pairwise disjoint.

    Raises
    ------
    ValueError
        If one of the polynomials has a multiple positive root or two of them
        share a positive root (the fibre is not generic).
    """
    roots = []
    for name, p in named.items():
        if p.degree() <= 0:
            continue
        if has_positive_root(sp.gcd(p, p.diff())):
            raise ValueError(f"{name} has a multiple root")
        roots.extend(_isolate(name, p))
    for (n1, p1), (n2, p2) in itertools.combinations(named.items(), 2):
        if p1.degree() > 0 and p2.degree() > 0 and has_positive_root(sp.gcd(p1, p2)):
            raise ValueError(f"{n1} and {n2} share a root")
    _separate(roots)
    out = []
    for name, p, lo, hi in roots:
        if lo != hi:
            lo2, hi2 = map(frac, p.refine_root(lo, hi, eps=tolerances.ROOT_VALUE_WIDTH))
            v = float((lo2 + hi2) / 2)
        else:
            v = float(lo)
        out.append(Root(name, lo, hi, v))
    return out


def samples(roots: list) -> list:
    """Simplest rational sample in each open interval of ``(0, oo)`` cut out by ``roots``."""
    out = []
    lo = Fraction(0)
    for r in roots:
        out.append(simplest_between(lo, r.lo))
        lo = r.hi
    out.append(simplest_between(lo, math.inf))
    return out


def stack(level_polys: dict, var: str, fixed: dict) -> list:
    """Positive roots in ``var`` of the flint polynomials ``{name: f}`` at the point ``fixed``.

    Raises
    ------
    ValueError
        If a leading coefficient vanishes at ``fixed``, a polynomial vanishes
        at ``var = 0``, or the roots are not simple and distinct.
    """
    named = {n: specialise(f, fixed, var) for n, f in level_polys.items()}
    for n, p in named.items():
        if p.degree() != degree(level_polys[n], var):
            raise ValueError(f"leading coefficient of {n} vanishes at {fixed}")
        if p.eval(0) == 0:
            raise ValueError(f"{n} vanishes on the face {var} = 0 at {fixed}")
    return positive_roots(named, var)

