"""The symbolic derivation of every closed form from the library's polynomials."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from cuspidal import cad
from cuspidal.model import symbolic_family

__all__ = ["derive"]


def _reduce_sqrt(expr, s, Q):
    """Reduce a polynomial in ``s`` modulo ``s^2 = Q``."""
    p = sp.Poly(sp.expand(expr), s)
    out = 0
    for (k,), cf in p.terms():
        out += cf * Q ** (k // 2) * s ** (k % 2)
    return sp.expand(out)


@lru_cache(maxsize=None)
def derive() -> dict:
    """Derive every closed form of the module from the library's polynomials.

    1. ``disc_S`` (from :func:`cuspidal.cad.separating_surfaces`) is
       ``-Q w^2 + u Q w - d3^2 r2^2`` in ``w = d4^2`` with
       ``Q = s1^2 s2^2``, ``u = d3^2 + r2^2``; its discriminant
       ``Q^2 u^2 - 4 Q d3^2 r2^2 = Q F^2`` with ``F = u^2 + r2^2 - d3^2``.
    2. The tangency surfaces ``cusp_on_z0_+-`` and ``A_zero`` of the CAD solved
       for ``d4``.
    3. Nodes: on the sphere ``R = d4^2 + s`` (``s = +-s1 s2``) the quartic (4)
       ``P = a t^4 + ... + e`` (:func:`cuspidal.model.symbolic_family.quartic`) has two
       double roots when ``e b^2 = a d^2``, linear in ``Z``:
       ``Z = (a0 d^2 - e0 b^2) / (b^2 - d^2)``; ``Z = 0`` and ``R - Z = 0``
       are then solved for ``d4^2``.

    Returns
    -------
    dict
        sympy expressions: ``disc_S_in_w`` (coefficients), ``disc_square``
        (``F``), ``w_roots`` (the two ``d4^2``), ``z0_plus``, ``z0_minus``,
        ``A_zero`` (``d4^2`` solved), ``node_Z`` (``Z`` on the sphere, a
        function of ``s``), ``node_Z_zero`` (``d4^2`` where the product over
        both signs of ``s`` of ``Z`` vanishes), ``node_rho_zero``.
    """
    S = symbolic_family.SYM
    d3, d4, r2, R, Z = S.d3, S.d4, S.r2, S.R, S.Z
    w, s = sp.symbols("w s", positive=True)
    surf = cad.separating_surfaces()
    out: dict = {}
    # 1. the quadruple-root surface
    disc = sp.Poly(sp.expand(surf["disc_S"]).subs(d4**2, w), w)
    if disc.degree() != 2 or sp.expand(disc.as_expr()).has(d4):
        raise RuntimeError("disc_S is not a quadratic in d4^2")
    A2, A1, A0 = disc.all_coeffs()
    Q = sp.expand(((d3 - 1) ** 2 + r2**2) * ((d3 + 1) ** 2 + r2**2))
    u = d3**2 + r2**2
    F = u**2 + r2**2 - d3**2
    if sp.expand(A2 + Q) != 0 or sp.expand(A1 - u * Q) != 0:
        raise RuntimeError("disc_S does not have the expected coefficients")
    if sp.expand(A1**2 - 4 * A2 * A0 - Q * F**2) != 0:
        raise RuntimeError("the discriminant of disc_S in d4^2 is not Q F^2")
    sq = sp.sqrt(Q)
    out["disc_S_in_w"] = (A2, A1, A0)
    out["disc_square"] = sp.factor(F)
    out["w_roots"] = ((u - F / sq) / 2, (u + F / sq) / 2)
    # 2. tangency surfaces
    for name in ("cusp_on_z0_plus", "cusp_on_z0_minus", "A_zero"):
        sol = sp.solve(surf[name].subs(d4, sp.sqrt(w)), w)
        if len(sol) != 1:
            raise RuntimeError(f"{name} is not linear in d4^2")
        out[name] = sp.factor(sol[0])
    # 3. nodes
    _, co = symbolic_family.quartic()
    sub = {R: d4**2 + s}
    a0, b, c0, dd, e0 = (_reduce_sqrt(co[k].subs(Z, 0).subs(sub), s, Q) for k in "abcde")
    if sp.expand(co["a"] - co["a"].subs(Z, 0) - Z) != 0 or sp.expand(co["e"] - co["e"].subs(Z, 0) - Z) != 0:
        raise RuntimeError("a and e are not a0 + Z and e0 + Z")
    num = sp.factor(_reduce_sqrt(a0 * dd**2 - e0 * b**2, s, Q))
    den = sp.factor(_reduce_sqrt(b**2 - dd**2, s, Q))
    Zs = sp.cancel(num / den)
    out["node_Z"] = Zs
    n_, d_ = sp.fraction(sp.together(Zs))
    n_ = sp.expand(n_)
    c0n, c1n = n_.coeff(s, 0), n_.coeff(s, 1)
    prod = sp.factor(sp.expand(c0n**2 - Q * c1n**2))
    out["node_Z_product"] = prod
    ww = sp.solve(prod.subs(d4, sp.sqrt(w)), w)
    out["node_Z_zero"] = tuple(sp.simplify(x) for x in ww)
    rho = sp.together(d4**2 + s - Zs)
    rn = sp.expand(sp.fraction(rho)[0])
    rn = _reduce_sqrt(rn, s, Q)
    out["node_rho_num"] = sp.factor(rn)
    out["node_rho_zero"] = tuple(sp.solve(rn.subs(d4, sp.sqrt(w)), w))
    return out
