"""Elimination of ``t`` and the projection operator of the open CAD.

:func:`elimination` gives the surfaces of parameter space where the number of
cusps may change: resultants and the discriminant in ``t`` of the cusp sextic
``S(t)`` (:func:`cuspidal.model.symbolic_family.cusp_sextic`) with the zeros and poles of
``Z(t)`` (:func:`cuspidal.model.symbolic_family.critical_curve_R_Z`), factored over ``ZZ``.
:func:`project` is one step of the projection (leading and trailing
coefficients, discriminants, pairwise resultants).  Factors with a definite
sign on the open orthant are dropped, each with its certificate.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import lru_cache

import flint
import sympy as sp

from cuspidal.model import symbolic_family

from .certificates import definite_sign
from .flintpoly import coeff, degree, key, normalise, to_flint, to_sympy

__all__ = ["Factor", "elimination", "project"]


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
        """The factor as a sympy expression."""
        return to_sympy(self.poly)


def _factors(f) -> list:
    if f.is_zero():
        raise ValueError("identically zero projection polynomial")
    _, fl = f.factor()
    return [normalise(g) for g, _ in fl if not g.is_constant()]


def _collect(sources, store: dict) -> dict:
    """Factor each ``(name, poly)`` source; record new factors in ``store``.

    The first source in which an irreducible factor appears names it (its
    own name if it brings exactly one new factor that can vanish in the
    orthant, else ``name[k]``).
    """
    for name, f in sources:
        new_kept = []
        for g in _factors(f):
            k = key(g)
            if k in store:
                store[k]["origins"].append(name)
                continue
            sign = definite_sign(g)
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
            e["name"] = "(" + to_sympy(e["poly"]).__str__() + ")"
    return store


def _check_z_numerator(zn, known: set) -> None:
    """Every factor of the numerator of ``Z(t)`` is one of the polynomials eliminated against."""
    t = symbolic_family.SYM.t
    for g, _ in sp.factor_list(zn)[1]:
        if g.has(t) and key(normalise(to_flint(g))) not in known:
            raise RuntimeError(f"unexpected factor {g} of the numerator of Z(t)")


@lru_cache(maxsize=None)
def elimination() -> dict:
    """Surfaces of parameter space where the number of cusps may change.

    Returns
    -------
    dict
        ``{"sources": [(name, sympy expr)], "factors": (Factor, ...)}``; the
        sources are the unfactored resultants / discriminants in ``t`` (in the
        order that names the factors), the factors every irreducible factor
        met, kept (can vanish in the open octant) or dropped with the reason.
    """
    S = to_flint(symbolic_family.cusp_sextic().as_expr())
    rz = symbolic_family.critical_curve_R_Z()
    zn, _ = sp.fraction(rz["Z"])
    an, _ = sp.fraction(rz["A"])
    c2n, c2d = sp.fraction(rz["c2"])
    # cos theta2 = +1  <=>  c2n - c2d = 0 ; cos theta2 = -1 <=> c2n + c2d = 0
    plus = to_flint(sp.expand(c2n - c2d))
    minus = to_flint(sp.expand(c2n + c2d))
    pole = to_flint(sp.expand(c2d))
    A = to_flint(sp.expand(an))
    _check_z_numerator(zn, {key(normalise(g)) for g in (plus, minus, A, pole)})
    lead = coeff(S, "t", degree(S, "t"))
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
    return {"sources": [(n, to_sympy(f)) for n, f in sources], "factors": facs}


def project(polys: dict, var: str) -> dict:
    """Projection for open cells of the orthant: lc, tc, disc, res in ``var``.

    Returns ``{name: {"poly", "origins", "kept", "reason", "name"}}`` for
    every irreducible factor met.
    """
    sources = []
    for name, f in polys.items():
        d = degree(f, var)
        sources.append((f"lc_{var}({name})", coeff(f, var, d)))
        sources.append((f"tc_{var}({name})", coeff(f, var, 0)))
        if d >= 2:
            sources.append((f"disc_{var}({name})", f.discriminant(var)))
    for (n1, f1), (n2, f2) in itertools.combinations(polys.items(), 2):
        sources.append((f"res_{var}({n1},{n2})", f1.resultant(f2, var)))
    sources = [(n, f) for n, f in sources if not f.is_constant()]
    store = _collect(sources, {})
    return {e["name"]: e for e in store.values()}
