"""The partition of parameter space (paper, Section 3 and Figure 4), exactly.

1. **Elimination** (:func:`elimination`).  The cusps of a manipulator are the
   real roots ``t`` of the sextic ``S(t)`` of :func:`cuspidal.symbolic.cusp_sextic`
   that are *admissible* (``Z = z^2 > 0`` on the critical curve).  Their
   number can only change where two roots of ``S`` meet (the discriminant),
   where a root escapes to ``t = oo`` (the leading coefficient; ``theta3 =
   pi``), or where a root meets a zero or pole of ``Z(t)``
   (:func:`cuspidal.symbolic.critical_curve_R_Z`): ``cos theta2 = +-1``,
   ``A = 0`` or the pole ``d3 s3 - r2 c3 = 0``.  Each of these is a resultant
   or discriminant in ``t``, factored over ``ZZ`` (python-flint).  Factors
   with no zero in the open positive octant are dropped, each with a
   certificate (:func:`_definite_sign`).  What remains are five
   irreducible surfaces, named

   ``lead_S``            ``d4 (r2^2 + 1) - d3`` (a cusp at ``theta3 = pi``),
   ``cusp_on_z0_plus``   a cusp reaches ``z = 0`` with ``cos theta2 = +1``,
   ``cusp_on_z0_minus``  a cusp reaches ``z = 0`` with ``cos theta2 = -1``,
   ``A_zero``            ``d3^2 - d4^2 + r2^2`` (a cusp with ``A = 0``),
   ``disc_S``            the octic factor of the discriminant of ``S``.

   ``A_zero`` and ``disc_S`` are the two surfaces printed in Section 3
   (the printed octic lacks its term ``-d4^4 r2^4``).

2. **CAD** (:func:`cad`).  Projection in the order ``d4``, then ``r2``:
   leading coefficients, trailing coefficients (roots crossing the octant's
   faces), discriminants and pairwise resultants, factored, keeping the
   factors that can vanish in the open orthant.  This is the projection for
   open (full-dimensional) cells.  Real roots are isolated exactly
   (sympy, rational intervals, Sturm/Descartes), sample points are the
   simplest rationals between consecutive roots.  A critical value of
   ``d3`` at which no section of the ``(d3, r2)`` stack appears, disappears
   or meets another inside the open quadrant is *spurious*: the open cells on
   both sides are one cell.  Each is certified (exactly at a rational value,
   by a sign certificate on a box around an irrational one) and dropped.

3. **Cells** (:func:`cells`, :func:`locate_cell`): labels ``(i, j, k)``,
   1-based, ``i`` the ``d3`` zone, ``j`` the ``r2`` cell in it, ``k`` the
   ``d4`` cell over it, all in increasing order.

Run ``python -m cuspidal.cad --write`` to regenerate ``data/cells.csv``.
"""
from __future__ import annotations

import argparse
import csv
import io
import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import flint
import sympy as sp

from . import symbolic

__all__ = [
    "Cell",
    "Root",
    "CAD",
    "elimination",
    "cad",
    "cells",
    "locate_cell",
    "separating_surfaces",
    "other_surfaces",
    "surface_distance",
    "nearest_surface",
    "simplest_between",
    "cells_csv",
    "write_cells_csv",
    "PAPER_NAMES",
]

#: Names of the paper's printed surfaces (Section 3) among ours.
PAPER_NAMES = {"A_zero": "paper_surface_1", "disc_S": "paper_surface_2"}

_NAMES = ("t", "d3", "r2", "d4")
_CTX = flint.fmpz_mpoly_ctx.get(_NAMES, "lex")
_SYMS = {"t": symbolic.SYM.t, "d3": symbolic.SYM.d3, "r2": symbolic.SYM.r2, "d4": symbolic.SYM.d4}
_IDX = {n: i for i, n in enumerate(_NAMES)}


# ---------------------------------------------------------------------------
# flint <-> sympy
# ---------------------------------------------------------------------------
def _to_flint(expr) -> flint.fmpz_mpoly:
    gens = [_SYMS[n] for n in _NAMES]
    poly = sp.Poly(sp.expand(expr), *gens)
    if poly.domain != sp.ZZ:
        poly = sp.Poly(poly.as_expr(), *gens, domain=sp.ZZ)
    return _CTX.from_dict({m: int(c) for m, c in poly.as_dict().items()})


def _to_sympy(f: flint.fmpz_mpoly):
    gens = [_SYMS[n] for n in _NAMES]
    return sp.Add(*[int(c) * sp.Mul(*[g**e for g, e in zip(gens, m)]) for m, c in f.to_dict().items()])


def _degree(f, var: str) -> int:
    return int(f.degrees()[_IDX[var]])


def _coeff(f, var: str, k: int) -> flint.fmpz_mpoly:
    i = _IDX[var]
    d = {}
    for m, c in f.to_dict().items():
        m = tuple(int(e) for e in m)
        if m[i] == k:
            mm = list(m)
            mm[i] = 0
            d[tuple(mm)] = c
    return _CTX.from_dict(d) if d else _CTX.from_dict({})


def _normalise(f):
    """Primitive, with positive leading coefficient in the lex order."""
    f = f.primitive()[1] if not f.is_constant() else f
    terms = f.to_dict()
    lead = max(terms)
    return -f if terms[lead] < 0 else f


def _key(f) -> tuple:
    return tuple(sorted(f.to_dict().items()))


def _vars_of(f) -> tuple:
    return tuple(n for n, d in zip(_NAMES, f.degrees()) if d > 0)


# ---------------------------------------------------------------------------
# certificates of a definite sign in the open positive orthant
# ---------------------------------------------------------------------------
def _definite_sign(f, depth: int = 1) -> int:
    """+1/-1 if ``f`` certainly has that sign on the open positive orthant.

    Certificates: (a) every coefficient has the same sign; (b) ``f`` is of
    degree 2 in some variable ``x`` with a leading coefficient of definite
    sign and a discriminant of definite negative sign (recursively, one
    level).  Returns 0 when no certificate is found (``f`` may still be
    definite).
    """
    coeffs = [int(c) for c in f.to_dict().values()]
    if coeffs and all(c > 0 for c in coeffs):
        return 1
    if coeffs and all(c < 0 for c in coeffs):
        return -1
    if depth <= 0:
        return 0
    for var in _vars_of(f):
        if _degree(f, var) == 2:
            a = _coeff(f, var, 2)
            b = _coeff(f, var, 1)
            c = _coeff(f, var, 0)
            sa = _definite_sign(a, depth - 1)
            if sa != 0 and _definite_sign(b * b - 4 * a * c, depth - 1) == -1:
                return sa
    return 0


# ---------------------------------------------------------------------------
# 1. elimination
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Factor:
    """An irreducible factor met in the elimination or the projection."""

    name: str
    poly: flint.fmpz_mpoly
    origins: tuple  # names of the resultants/discriminants it divides
    kept: bool
    reason: str  # why it was dropped ('' if kept)

    @property
    def expr(self):
        return _to_sympy(self.poly)


def _factors(f):
    if f.is_zero():
        raise ValueError("identically zero projection polynomial")
    _, fl = f.factor()
    return [_normalise(g) for g, _ in fl if not g.is_constant()]


def _collect(sources, store):
    """Factor each ``(name, poly)`` source; record new factors in ``store``.

    The first source in which an irreducible factor appears names it (its
    own name if it brings exactly one new factor that can vanish in the
    orthant, else ``name[k]``).
    """
    for name, f in sources:
        new_kept = []
        for g in _factors(f):
            k = _key(g)
            if k in store:
                store[k]["origins"].append(name)
                continue
            sign = _definite_sign(g)
            entry = {"poly": g, "origins": [name], "kept": sign == 0,
                     "reason": "" if sign == 0 else ("positive" if sign > 0 else "negative")
                     + " on the open orthant (certificate)"}
            store[k] = entry
            if sign == 0:
                new_kept.append(entry)
        for n, e in enumerate(new_kept):
            e["name"] = name if len(new_kept) == 1 else f"{name}[{n}]"
        for e in store.values():
            e.setdefault("name", None)
    for e in store.values():
        if e["name"] is None:
            e["name"] = "(" + _to_sympy(e["poly"]).__str__() + ")"
    return store


@lru_cache(maxsize=None)
def elimination() -> dict:
    """Surfaces of parameter space where the number of cusps may change.

    Returns
    -------
    dict
        ``{"sources": [(name, sympy expr)], "factors": [Factor, ...]}``; the
        sources are the unfactored resultants / discriminants in ``t`` (in the
        order that names the factors), the factors every irreducible factor
        met, kept (can vanish in the open octant) or dropped with the reason.
    """
    S = _to_flint(symbolic.cusp_sextic().as_expr())
    rz = symbolic.critical_curve_R_Z()
    t = symbolic.SYM.t
    zn, zd = sp.fraction(rz["Z"])
    an, _ = sp.fraction(rz["A"])
    c2n, c2d = sp.fraction(rz["c2"])
    # cos theta2 = +1  <=>  c2n - c2d = 0 ; cos theta2 = -1 <=> c2n + c2d = 0
    plus = _to_flint(sp.expand(c2n - c2d))
    minus = _to_flint(sp.expand(c2n + c2d))
    pole = _to_flint(sp.expand(c2d))
    A = _to_flint(sp.expand(an))
    # every factor of the numerator of Z is one of these (checked)
    znum = sp.factor_list(zn)[1]
    known = {_key(_normalise(g)) for g in (plus, minus, A, pole)}
    assert all(_key(_normalise(_to_flint(g))) in known for g, _ in znum if g.has(t))
    lead = _coeff(S, "t", _degree(S, "t"))
    sources = [
        ("lead_S", lead),
        ("cusp_on_z0_plus", S.resultant(plus, "t")),
        ("cusp_on_z0_minus", S.resultant(minus, "t")),
        ("A_zero", S.resultant(A, "t")),
        ("Z_pole", S.resultant(pole, "t")),
        ("disc_S", S.discriminant("t")),
    ]
    store = _collect(sources, {})
    facs = tuple(
        Factor(e["name"], e["poly"], tuple(e["origins"]), e["kept"], e["reason"]) for e in store.values()
    )
    return {"sources": [(n, _to_sympy(f)) for n, f in sources], "factors": facs}


def _project(polys: dict, var: str) -> dict:
    """Projection for open cells of the orthant: lc, tc, disc, res in ``var``."""
    sources = []
    for name, f in polys.items():
        d = _degree(f, var)
        sources.append((f"lc_{var}({name})", _coeff(f, var, d)))
        sources.append((f"tc_{var}({name})", _coeff(f, var, 0)))
        if d >= 2:
            sources.append((f"disc_{var}({name})", f.discriminant(var)))
    for (n1, f1), (n2, f2) in itertools.combinations(polys.items(), 2):
        sources.append((f"res_{var}({n1},{n2})", f1.resultant(f2, var)))
    sources = [(n, f) for n, f in sources if not f.is_constant()]
    store = _collect(sources, {})
    return {e["name"]: e for e in store.values()}


# ---------------------------------------------------------------------------
# exact univariate root isolation
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Root:
    """A real algebraic number: a root of ``poly`` isolated in ``[lo, hi]``."""

    name: str
    lo: Fraction
    hi: Fraction
    value: float


def simplest_between(a: Fraction, b) -> Fraction:
    """The simplest rational (smallest denominator, then numerator) in ``(a, b)``.

    ``0 <= a < b``; ``b`` may be ``math.inf``.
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


def _uni(expr, var):
    """A univariate sympy Poly over QQ (from a sympy expr or an fmpz_mpoly)."""
    if isinstance(expr, flint.fmpz_mpoly):
        return _specialise(expr, {}, var)
    return sp.Poly(expr, _SYMS[var], domain=sp.QQ)


def _specialise(f: flint.fmpz_mpoly, values: dict, var: str):
    """``f`` with the variables of ``values`` set to rationals, as a Poly in ``var``."""
    iv = _IDX[var]
    fixed = [(_IDX[n], Fraction(v)) for n, v in values.items()]
    coeffs = {}
    fixed_idx = {i for i, _ in fixed}
    for m, c in f.to_dict().items():
        m = tuple(int(e) for e in m)
        if any(m[i] for i in range(4) if i != iv and i not in fixed_idx):
            raise ValueError(f"{f} has variables other than {var} and {list(values)}")
        val = Fraction(int(c))
        for i, x in fixed:
            if m[i]:
                val *= x ** m[i]
        coeffs[m[iv]] = coeffs.get(m[iv], 0) + val
    deg = max((k for k, v in coeffs.items() if v != 0), default=0)
    lst = [coeffs.get(k, 0) for k in range(deg, -1, -1)]
    return sp.Poly([sp.Rational(x.numerator, x.denominator) for x in lst], _SYMS[var], domain=sp.QQ)


def _frac(x) -> Fraction:
    x = sp.Rational(x)
    return Fraction(int(x.p), int(x.q))


def _has_positive_root(p) -> bool:
    return p.degree() > 0 and p.count_roots(0) - (1 if p.eval(0) == 0 else 0) > 0


def _positive_roots(named: dict, var: str) -> list:
    """Sorted positive roots of univariate sympy Polys ``{name: Poly}``.

    Exact: rational isolating intervals, refined until pairwise disjoint.
    Raises ``ValueError`` if one of the polynomials has a multiple positive
    root or two of them share a positive root (the fibre is not generic).
    """
    roots = []
    for name, p in named.items():
        if p.degree() <= 0:
            continue
        if _has_positive_root(sp.gcd(p, p.diff())):
            raise ValueError(f"{name} has a multiple root")
        for (lo, hi), _ in p.intervals():
            lo, hi = _frac(lo), _frac(hi)
            while lo <= 0 < hi:
                lo, hi = map(_frac, p.refine_root(lo, hi, eps=(hi - lo) / 4))
            if hi <= 0:
                continue
            roots.append([name, p, lo, hi])
    for (n1, p1), (n2, p2) in itertools.combinations(named.items(), 2):
        if p1.degree() > 0 and p2.degree() > 0 and _has_positive_root(sp.gcd(p1, p2)):
            raise ValueError(f"{n1} and {n2} share a root")
    roots.sort(key=lambda r: (r[2], r[3]))
    while True:
        overlap = [(a, b) for a, b in zip(roots, roots[1:]) if a[3] >= b[2]]
        if not overlap:
            break
        for a, b in overlap:
            for r in (a, b):
                if r[2] != r[3]:
                    r[2], r[3] = map(_frac, r[1].refine_root(r[2], r[3], eps=(r[3] - r[2]) / 4))
        roots.sort(key=lambda r: (r[2], r[3]))
    out = []
    for name, p, lo, hi in roots:
        if lo != hi:
            lo2, hi2 = map(_frac, p.refine_root(lo, hi, eps=Fraction(1, 10**13)))
            v = float((lo2 + hi2) / 2)
        else:
            v = float(lo)
        out.append(Root(name, lo, hi, v))
    return out


def _samples(roots: list) -> list:
    """Simplest rational sample in each open interval cut out by ``roots``."""
    out = []
    lo = Fraction(0)
    for r in roots:
        out.append(simplest_between(lo, r.lo))
        lo = r.hi
    out.append(simplest_between(lo, math.inf))
    return out


# ---------------------------------------------------------------------------
# 2. the CAD
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class CriticalValue:
    """A critical value of ``d3`` (a root of a level-1 projection factor)."""

    root: Root
    spurious: bool
    certificate: str


@dataclass(frozen=True)
class CAD:
    """The result of :func:`cad`."""

    level3: dict  # name -> sympy expr in d3, r2, d4 (the surfaces of elimination)
    level2: dict  # name -> sympy expr in d3, r2
    level1: dict  # name -> sympy expr in d3
    dropped: dict  # name -> (sympy expr, reason) : factors with no zero in the orthant
    critical_values: tuple  # CriticalValue, every positive root of level1, sorted
    zones: tuple  # non-spurious critical values (Root), sorted
    cells: tuple  # Cell
    level3_flint: dict
    level2_flint: dict
    level1_flint: dict


@dataclass(frozen=True)
class Cell:
    """An open cell of the CAD with its rational sample point.

    ``*_lo``/``*_hi`` are the bounding roots (float values, the defining
    polynomial's name; ``0.0``/'octant' for a face of the octant,
    ``inf``/'' for no bound).  The ``r2`` bounds are evaluated at the sample
    ``d3``, the ``d4`` bounds at the sample ``(d3, r2)``.
    """

    i: int
    j: int
    k: int
    d3: float
    r2: float
    d4: float
    d3_exact: Fraction
    r2_exact: Fraction
    d4_exact: Fraction
    d3_lo: float
    d3_lo_poly: str
    d3_hi: float
    d3_hi_poly: str
    r2_lo: float
    r2_lo_poly: str
    r2_hi: float
    r2_hi_poly: str
    d4_lo: float
    d4_lo_poly: str
    d4_hi: float
    d4_hi_poly: str

    @property
    def label(self) -> tuple:
        return (self.i, self.j, self.k)


def _stack(level_polys: dict, var: str, fixed: dict) -> list:
    """Positive roots in ``var`` of the (flint) polynomials at the point ``fixed``."""
    named = {n: _specialise(f, fixed, var) for n, f in level_polys.items()}
    for n, p in named.items():
        if p.degree() != _degree(level_polys[n], var):
            raise ValueError(f"leading coefficient of {n} vanishes at {fixed}")
        if p.eval(0) == 0:
            raise ValueError(f"{n} vanishes on the face {var} = 0 at {fixed}")
    return _positive_roots(named, var)


def _box_definite(f: flint.fmpz_mpoly, lo: Fraction, hi: Fraction, depth: int = 8) -> bool:
    """Certify that ``f(d3, r2)`` has no zero for ``d3`` in ``[lo, hi]``, ``r2 > 0``.

    ``d3 = (lo + hi s)/(1 + s)`` maps ``s in [0, oo]`` onto ``[lo, hi]``; if the
    numerator's coefficients in ``(s, r2)`` all have one sign, it has no zero
    there.  Bisect up to ``depth`` times.
    """
    q = math.lcm(lo.denominator, hi.denominator)
    a, b = int(lo * q), int(hi * q)
    n = _degree(f, "d3")
    s_ = _CTX.gens()[0]  # the slot of t serves as s
    num = _CTX.from_dict({})
    for k in range(n + 1):
        ck = _coeff(f, "d3", k)
        if ck.is_zero():
            continue
        num += ck * (a + b * s_) ** k * (1 + s_) ** (n - k) * q ** (n - k)
    coeffs = [int(c) for c in num.to_dict().values()]
    if all(c > 0 for c in coeffs) or all(c < 0 for c in coeffs):
        return True
    if depth == 0:
        return False
    mid = (lo + hi) / 2
    return _box_definite(f, lo, mid, depth - 1) and _box_definite(f, mid, hi, depth - 1)


def _certify_spurious(level2: dict, c: Root, left: Fraction, right: Fraction) -> tuple:
    """Is nothing happening at ``d3 = c`` in the open quadrant?  -> (bool, text)."""
    sl = _stack(level2, "r2", {"d3": left})
    sr = _stack(level2, "r2", {"d3": right})
    sig_l = [r.name for r in sl]
    sig_r = [r.name for r in sr]
    if sig_l != sig_r:
        return False, "the stacks on the two sides differ"
    if c.lo == c.hi:  # rational critical value: the stack at c itself, exactly
        try:
            sc = _stack(level2, "r2", {"d3": c.lo})
        except ValueError as exc:
            return False, f"at d3 = {c.lo}: {exc}"
        if [r.name for r in sc] != sig_l:
            return False, f"at d3 = {c.lo} the stack differs"
        return True, (f"d3 = {c.lo} is rational: at it, every level-2 polynomial keeps its degree, "
                      f"does not vanish at r2 = 0 and its {len(sc)} positive roots in r2 are simple and "
                      "distinct, as on both sides")
    if sig_l:
        return False, "irrational value with sections around it (no certificate implemented)"
    ok = all(_box_definite(f, c.lo, c.hi) for f in level2.values())
    if ok:
        return True, (f"no level-2 polynomial vanishes for d3 in [{float(c.lo):.6g}, {float(c.hi):.6g}] "
                      "and r2 > 0 (sign certificate), and there are no r2-sections on either side")
    return False, "sign certificate failed"


@lru_cache(maxsize=None)
def cad() -> CAD:
    """Compute the open CAD of the positive octant (order d3, r2, d4) from scratch.

    Returns
    -------
    CAD
        Polynomials of the three levels (by name), the dropped factors, the
        critical values of ``d3`` (spurious or not, with certificates), the
        zones and the cells.
    """
    elim = elimination()
    level3_f = {f.name: f.poly for f in elim["factors"] if f.kept}
    dropped = {f.name: (f.expr, f.reason) for f in elim["factors"] if not f.kept}
    p2 = _project(level3_f, "d4")
    level2_f = {n: e["poly"] for n, e in p2.items() if e["kept"]}
    dropped.update({n: (_to_sympy(e["poly"]), e["reason"]) for n, e in p2.items() if not e["kept"]})
    p1 = _project(level2_f, "r2")
    level1_f = {}
    for n, e in p1.items():
        if e["kept"]:
            level1_f[str(_to_sympy(e["poly"]))] = e["poly"]
        else:
            dropped[n] = (_to_sympy(e["poly"]), e["reason"])
    level3 = {n: _to_sympy(f) for n, f in level3_f.items()}
    level2 = {n: _to_sympy(f) for n, f in level2_f.items()}
    level1 = {n: _to_sympy(f) for n, f in level1_f.items()}

    crit = _positive_roots({n: _uni(f, "d3") for n, f in level1_f.items()}, "d3")
    samples = _samples(crit)
    cvs = []
    for idx, c in enumerate(crit):
        spurious, cert = _certify_spurious(level2_f, c, samples[idx], samples[idx + 1])
        cvs.append(CriticalValue(c, spurious, cert))
    zones = tuple(cv.root for cv in cvs if not cv.spurious)
    zone_samples = _zone_samples(zones, crit)

    out = []
    for i, d3s in enumerate(zone_samples, start=1):
        d3_lo = zones[i - 2] if i >= 2 else None
        d3_hi = zones[i - 1] if i - 1 < len(zones) else None
        s2 = _stack(level2_f, "r2", {"d3": d3s})
        for j, r2s in enumerate(_samples(s2), start=1):
            r2_lo = s2[j - 2] if j >= 2 else None
            r2_hi = s2[j - 1] if j - 1 < len(s2) else None
            s3 = _stack(level3_f, "d4", {"d3": d3s, "r2": r2s})
            for k, d4s in enumerate(_samples(s3), start=1):
                d4_lo = s3[k - 2] if k >= 2 else None
                d4_hi = s3[k - 1] if k - 1 < len(s3) else None
                out.append(
                    Cell(
                        i, j, k, float(d3s), float(r2s), float(d4s), d3s, r2s, d4s,
                        *_bound(d3_lo, True), *_bound(d3_hi, False),
                        *_bound(r2_lo, True), *_bound(r2_hi, False),
                        *_bound(d4_lo, True), *_bound(d4_hi, False),
                    )
                )
    return CAD(level3, level2, level1, dropped, tuple(cvs), zones, tuple(out),
               level3_f, level2_f, level1_f)


def _bound(root, lower: bool):
    if root is None:
        return (0.0, "octant") if lower else (math.inf, "")
    return (root.value, root.name)


def _zone_samples(zones, crit) -> list:
    """Simplest rational in each zone, avoiding the spurious critical values."""
    out = []
    lo = Fraction(0)
    bounds = list(zones) + [None]
    spur = [c for c in crit if c not in zones]
    for z in bounds:
        hi = z.lo if z is not None else math.inf
        x = simplest_between(lo, hi)
        # step past a spurious value if the simplest rational lies in its interval
        for c in spur:
            if c.lo <= x <= c.hi:
                x = simplest_between(c.hi, hi)
        out.append(x)
        lo = z.hi if z is not None else lo
    return out


def cells() -> tuple:
    """The open cells, sorted by label ``(i, j, k)``."""
    return cad().cells


# ---------------------------------------------------------------------------
# 3. locate a point
# ---------------------------------------------------------------------------
def _exact(v, name) -> Fraction:
    if isinstance(v, bool):
        raise ValueError(f"{name} must be a real number, got {v!r}")
    if isinstance(v, Fraction):
        q = v
    elif isinstance(v, int):
        q = Fraction(v)
    else:
        f = float(v)
        if not math.isfinite(f):
            raise ValueError(f"{name} must be finite, got {v!r}")
        q = Fraction(f)
    if q <= 0:
        raise ValueError(f"{name} = {v!r} is outside the open positive octant")
    return q


def _count_below(level_polys: dict, var: str, fixed: dict, x: Fraction, what: str) -> int:
    """Number of distinct positive roots below ``x`` (ValueError if ``x`` is one)."""
    stack = _stack(level_polys, var, fixed)
    xr = sp.Rational(x.numerator, x.denominator)
    count = 0
    for r in stack:
        lo, hi = r.lo, r.hi
        p = _specialise(level_polys[r.name], fixed, var)
        while lo <= x <= hi:
            if p.eval(xr) == 0:
                raise ValueError(f"{what}: the point lies on the surface {r.name} (a cell boundary)")
            if lo == hi:
                break
            lo, hi = map(_frac, p.refine_root(lo, hi, eps=(hi - lo) / 8))
        if hi < x:
            count += 1
    return count


def locate_cell(d3, r2, d4) -> tuple:
    """Label ``(i, j, k)`` of the open cell holding the point ``(d3, r2, d4)``.

    The coordinates are taken exactly (a float ``v`` as ``Fraction(v)``).

    Raises
    ------
    ValueError
        If the point is not in the open positive octant, or lies on a cell
        boundary (a zone boundary in ``d3``, a section of the ``(d3, r2)``
        stack, or one of the surfaces in ``d4``).
    """
    x3, x2, x4 = _exact(d3, "d3"), _exact(r2, "r2"), _exact(d4, "d4")
    c = cad()
    i = 1
    for z in c.zones:
        p = _uni(c.level1_flint[z.name], "d3")
        lo, hi = z.lo, z.hi
        while lo <= x3 <= hi:
            if p.eval(sp.Rational(x3.numerator, x3.denominator)) == 0:
                raise ValueError(f"d3 = {d3!r} is a zone boundary (root of {z.name})")
            lo, hi = map(_frac, p.refine_root(lo, hi, eps=(hi - lo) / 8))
        if hi < x3:
            i += 1
    try:
        j = 1 + _count_below(c.level2_flint, "r2", {"d3": x3}, x2, "r2")
        k = 1 + _count_below(c.level3_flint, "d4", {"d3": x3, "r2": x2}, x4, "d4")
    except ValueError as exc:
        raise ValueError(f"({d3!r}, {r2!r}, {d4!r}) is on a cell boundary: {exc}") from None
    return (i, j, k)


# ---------------------------------------------------------------------------
# surfaces for the degeneracy checks
# ---------------------------------------------------------------------------
def separating_surfaces() -> dict:
    """Every polynomial the CAD uses, ``name -> sympy expr`` in ``d3, d4, r2``.

    Level 3 (the five surfaces of :func:`elimination`), level 2 (cylinders
    over curves of the ``(d3, r2)`` plane) and the non-spurious level-1
    factors (planes ``d3 = c``), in that order.
    """
    c = cad()
    out = dict(c.level3)
    out.update(c.level2)
    used = {z.name for z in c.zones}
    out.update({n: e for n, e in c.level1.items() if n in used})
    return out


def other_surfaces() -> dict:
    """Surfaces where other properties change (not used by the CAD).

    ``d4_eq_d3``: the lines ``d3 + d4 cos theta3 = 0`` of singular points
    appear (``d4 > d3``).  ``lines_tangent``: the lines are tangent to the
    curves of the second factor of ``det J``, ``(d4^2 - d3^2)(1 - d3)^2 =
    r2^2 d3^2`` (``d3 < 1``); it is the same polynomial as
    ``cusp_on_z0_minus``/``plus`` (see the chapter).
    """
    d3, d4, r2 = symbolic.SYM.d3, symbolic.SYM.d4, symbolic.SYM.r2
    return {
        "d4_eq_d3": d4 - d3,
        "lines_tangent": sp.expand((d4**2 - d3**2) * (1 - d3) ** 2 - r2**2 * d3**2),
    }


@lru_cache(maxsize=None)
def _lambdified(names: tuple):
    d3, d4, r2 = symbolic.SYM.d3, symbolic.SYM.d4, symbolic.SYM.r2
    allp = {**separating_surfaces(), **other_surfaces()}
    out = {}
    for n in names:
        e = allp[n]
        grad = [sp.diff(e, v) for v in (d3, r2, d4)]
        out[n] = (sp.lambdify((d3, r2, d4), e, "math"), sp.lambdify((d3, r2, d4), grad, "math"))
    return out


def surface_distance(name: str, d3: float, r2: float, d4: float) -> float:
    """Normalised distance ``|p| / |grad p|`` from a point to the surface ``name``.

    A first-order estimate of the Euclidean distance to ``p = 0`` in the
    ``(d3, r2, d4)`` space (``inf`` where the gradient vanishes and ``p != 0``).
    """
    f, g = _lambdified((name,))[name]
    v = f(d3, r2, d4)
    gr = math.sqrt(sum(x * x for x in g(d3, r2, d4)))
    if gr == 0.0:
        return 0.0 if v == 0 else math.inf
    return abs(v) / gr


def nearest_surface(d3: float, r2: float, d4: float, include_other: bool = False) -> tuple:
    """``(name, distance)`` of the separating surface nearest to the point."""
    names = list(separating_surfaces())
    if include_other:
        names += list(other_surfaces())
    best = min(((surface_distance(n, d3, r2, d4), n) for n in names))
    return best[1], best[0]


# ---------------------------------------------------------------------------
# data/cells.csv
# ---------------------------------------------------------------------------
CSV_COLUMNS = [
    "i", "j", "k", "d3", "r2", "d4", "d3_exact", "r2_exact", "d4_exact",
    "d3_lo", "d3_lo_poly", "d3_hi", "d3_hi_poly",
    "r2_lo", "r2_lo_poly", "r2_hi", "r2_hi_poly",
    "d4_lo", "d4_lo_poly", "d4_hi", "d4_hi_poly",
]


def _fmt(v) -> str:
    if isinstance(v, Fraction):
        return f"{v.numerator}/{v.denominator}"
    if isinstance(v, float):
        return "inf" if math.isinf(v) else f"{v:.12g}"
    return str(v)


def cells_csv() -> str:
    """The text of ``data/cells.csv`` (deterministic)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for c in cells():
        w.writerow([_fmt(getattr(c, col)) for col in CSV_COLUMNS])
    return buf.getvalue()


def write_cells_csv(path=None):
    """Write :func:`cells_csv` to ``data/cells.csv`` (or ``path``)."""
    from . import paths

    target = paths.data_file("cells.csv") if path is None else path
    with open(target, "w", encoding="utf-8", newline="") as fh:
        fh.write(cells_csv())
    return target


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cuspidal.cad", description=__doc__.split("\n")[0])
    ap.add_argument("--write", action="store_true", help="write data/cells.csv")
    args = ap.parse_args(argv)
    c = cad()
    counts = {}
    for cell in c.cells:
        counts.setdefault(cell.i, set()).add(cell.j)
    print(f"{len(c.cells)} cells; zones: " + ", ".join(f"{i}: {len(js)} r2-cells" for i, js in sorted(counts.items())))
    if args.write:
        print(f"wrote {write_cells_csv()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
