"""Polynomials of the CAD: python-flint ``fmpz_mpoly`` in ``(t, d3, r2, d4)``.

Conversions to and from sympy, degrees, coefficients, the normal form of a
factor, and specialisation at rational values (to a univariate sympy
``Poly`` over ``QQ``).  Every polynomial of the CAD lives in one flint
context with the variables in the order ``t, d3, r2, d4`` (lex), the
elimination variable ``t`` first and the CAD's order after it.
"""
from __future__ import annotations

from fractions import Fraction

import flint
import sympy as sp

from cuspidal.model import symbolic_family

__all__ = [
    "NAMES",
    "CTX",
    "to_flint",
    "to_sympy",
    "degree",
    "coeff",
    "normalise",
    "key",
    "vars_of",
    "specialise",
    "univariate",
    "frac",
]

#: The variables, in the order of the flint context.
NAMES = ("t", "d3", "r2", "d4")
#: The flint context of every CAD polynomial.
CTX = flint.fmpz_mpoly_ctx.get(NAMES, "lex")
_SYMS = {n: getattr(symbolic_family.SYM, n) for n in NAMES}
_IDX = {n: i for i, n in enumerate(NAMES)}


def to_flint(expr) -> flint.fmpz_mpoly:
    """A sympy polynomial with integer coefficients as an ``fmpz_mpoly``."""
    gens = [_SYMS[n] for n in NAMES]
    poly = sp.Poly(sp.expand(expr), *gens)
    if poly.domain != sp.ZZ:
        poly = sp.Poly(poly.as_expr(), *gens, domain=sp.ZZ)
    return CTX.from_dict({m: int(c) for m, c in poly.as_dict().items()})


def to_sympy(f: flint.fmpz_mpoly):
    """An ``fmpz_mpoly`` as a sympy expression (expanded)."""
    gens = [_SYMS[n] for n in NAMES]
    return sp.Add(*[int(c) * sp.Mul(*[g**e for g, e in zip(gens, m)]) for m, c in f.to_dict().items()])


def degree(f: flint.fmpz_mpoly, var: str) -> int:
    """Degree of ``f`` in the variable ``var``."""
    return int(f.degrees()[_IDX[var]])


def coeff(f: flint.fmpz_mpoly, var: str, k: int) -> flint.fmpz_mpoly:
    """The coefficient of ``var**k`` in ``f`` (a polynomial in the other variables)."""
    i = _IDX[var]
    d = {}
    for m, c in f.to_dict().items():
        m = tuple(int(e) for e in m)
        if m[i] == k:
            mm = list(m)
            mm[i] = 0
            d[tuple(mm)] = c
    return CTX.from_dict(d) if d else CTX.from_dict({})


def normalise(f: flint.fmpz_mpoly) -> flint.fmpz_mpoly:
    """Primitive, with positive leading coefficient in the lex order."""
    f = f.primitive()[1] if not f.is_constant() else f
    terms = f.to_dict()
    lead = max(terms)
    return -f if terms[lead] < 0 else f


def key(f: flint.fmpz_mpoly) -> tuple:
    """A hashable key of ``f`` (its sorted terms)."""
    return tuple(sorted(f.to_dict().items()))


def vars_of(f: flint.fmpz_mpoly) -> tuple:
    """Names of the variables that occur in ``f``."""
    return tuple(n for n, d in zip(NAMES, f.degrees()) if d > 0)


def specialise(f: flint.fmpz_mpoly, values: dict, var: str) -> sp.Poly:
    """``f`` with the variables of ``values`` set to rationals, as a Poly in ``var``.

    Raises
    ------
    ValueError
        If ``f`` has a variable other than ``var`` and those of ``values``.
    """
    iv = _IDX[var]
    fixed = [(_IDX[n], Fraction(v)) for n, v in values.items()]
    coeffs = {}
    fixed_idx = {i for i, _ in fixed}
    for m, c in f.to_dict().items():
        m = tuple(int(e) for e in m)
        if any(m[i] for i in range(len(NAMES)) if i != iv and i not in fixed_idx):
            raise ValueError(f"{f} has variables other than {var} and {list(values)}")
        val = Fraction(int(c))
        for i, x in fixed:
            if m[i]:
                val *= x ** m[i]
        coeffs[m[iv]] = coeffs.get(m[iv], 0) + val
    deg = max((k for k, v in coeffs.items() if v != 0), default=0)
    lst = [coeffs.get(k, 0) for k in range(deg, -1, -1)]
    return sp.Poly([sp.Rational(x.numerator, x.denominator) for x in lst], _SYMS[var], domain=sp.QQ)


def univariate(expr, var: str) -> sp.Poly:
    """A univariate sympy Poly over QQ (from a sympy expr or an fmpz_mpoly)."""
    if isinstance(expr, flint.fmpz_mpoly):
        return specialise(expr, {}, var)
    return sp.Poly(expr, _SYMS[var], domain=sp.QQ)


def frac(x) -> Fraction:
    """A sympy rational (or anything sympy can make one of) as a Fraction."""
    x = sp.Rational(x)
    return Fraction(int(x.p), int(x.q))
