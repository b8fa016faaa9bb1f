"""The sympy derivations of any 3R positioning manipulator (layer 1).

The conventions of :mod:`cuspidal.model.dh`: modified DH, ``d2 = 1``, link 2
``(alpha2, 1, theta2, r2)``, link 3 ``(alpha3, d3, theta3, r3)``, the end
point ``(d4, 0, r4)`` in frame 3.  The cosines and sines of the twists are the
symbols ``ca2, sa2, ca3, sa3`` on the circles ``ca^2 + sa^2 = 1``.

Derived here from the product of the DH transforms, each step checked
(:class:`~cuspidal.model.symbolic_family.DerivationError`, never ``assert``):

* ``R = |p|^2`` and ``z`` are affine in ``(c2, s2)`` and do not depend on
  ``theta1`` (:func:`section_equations`);
* eliminating ``(c2, s2)`` (Cramer and ``c2^2 + s2^2 = 1``) gives ``4 (v1^2 +
  v2^2) Q = 0``, ``Q`` of degree 2 in ``(c3, s3)`` (:func:`ik_relation`);
* ``Q`` in ``t = tan(theta3/2)`` is the quartic of
  :func:`cuspidal.model.dh.general_terms` (:func:`quartic`), and at the
  paper's twists (``ca2 = ca3 = 0, sa2 = -1, sa3 = 1``, ``r4 = 0``) the
  quartic of the offset family :func:`cuspidal.model.symbolic_offset.quartic_r3`
  (and so of the paper's (4) at ``r3 = 0``).
"""
from __future__ import annotations

from functools import lru_cache
from types import SimpleNamespace

import sympy as sp

from cuspidal.model.dh import general_terms
from cuspidal.model.kinematics import quartic_from_terms
from cuspidal.model.symbolic_family import SYM, DerivationError, mdh_transform_sym, trig_to_poly
from cuspidal.model.symbolic_offset import quartic_r3

__all__ = ["GSYM", "reduce_circles", "forward_kinematics", "section_equations", "ik_relation",
           "quartic"]

_al2, _al3 = sp.symbols("alpha2 alpha3", real=True)
_ca2, _sa2, _ca3, _sa3 = sp.symbols("ca2 sa2 ca3 sa3", real=True)
_r4 = sp.Symbol("r4", real=True)
_r2g = sp.Symbol("r2g", real=True)  # r2 of a general 3R: signed
_d3g = sp.Symbol("d3g", nonnegative=True)

#: The symbols of the general 3R: the twists, their cosines and sines, ``r4``,
#: the signed ``r2`` and ``d3 >= 0`` (the rest from
#: :data:`~cuspidal.model.symbolic_family.SYM`).
GSYM = SimpleNamespace(alpha2=_al2, alpha3=_al3, ca2=_ca2, sa2=_sa2, ca3=_ca3, sa3=_sa3, r4=_r4,
                       r2=_r2g, d3=_d3g)

_CIRCLES = ((SYM.c1, SYM.s1), (SYM.c2, SYM.s2), (SYM.c3, SYM.s3), (_ca2, _sa2), (_ca3, _sa3))


def _check(condition: bool, message: str) -> None:
    if not condition:
        raise DerivationError(message)


def reduce_circles(expr: sp.Expr) -> sp.Expr:
    """Normal form modulo ``c^2 + s^2 = 1`` for the joint angles and the twists.

    Each generator ``s^2 + c^2 - 1`` has its own leading monomial ``s^2``
    (coprime ones), so the generators are a Groebner basis and the remainder
    by each in turn (in ``s``) is the unique normal form.

    Examples
    --------
    >>> reduce_circles(GSYM.sa2**3 + GSYM.ca2**2 * GSYM.sa2)
    sa2
    """
    out = sp.expand(expr)
    for c, s in _CIRCLES:
        out = sp.expand(sp.rem(sp.Poly(out, s), sp.Poly(s**2 + c**2 - 1, s)).as_expr())
    return out


@lru_cache(maxsize=None)
def forward_kinematics() -> sp.Matrix:
    """The end point ``(x, y, z)`` of the DH product, polynomial in ``c_i, s_i`` and the
    twists' ``ca, sa``."""
    S = SYM
    T = (mdh_transform_sym(0, 0, S.theta1, 0) * mdh_transform_sym(_al2, 1, S.theta2, _r2g)
         * mdh_transform_sym(_al3, _d3g, S.theta3, S.r3))
    p = T * sp.Matrix([S.d4, 0, _r4, 1])
    rep = {sp.cos(_al2): _ca2, sp.sin(_al2): _sa2, sp.cos(_al3): _ca3, sp.sin(_al3): _sa3}
    return sp.Matrix([trig_to_poly(sp.expand(p[i]).xreplace(rep)) for i in range(3)])


@lru_cache(maxsize=None)
def section_equations() -> dict:
    """``R = a0 + a1 c2 + a2 s2`` and ``z = b0 + b1 c2 + b2 s2`` (coefficients in ``theta3``).

    Raises
    ------
    DerivationError
        If ``R`` or ``z`` depends on ``theta1``, is not affine in ``(c2,
        s2)``, or depends on ``r3, r4`` other than by ``r3 + r4``.
    """
    S = SYM
    xyz = forward_kinematics()
    R = reduce_circles(xyz[0] ** 2 + xyz[1] ** 2 + xyz[2] ** 2)
    z = xyz[2]
    _check(not any(e.has(v) for e in (R, z) for v in (S.c1, S.s1)), "R and z must not depend on theta1")
    out = {}
    for name, e in (("a", R), ("b", z)):
        P = sp.Poly(e, S.c2, S.s2)
        _check(P.total_degree() <= 1, f"{name}: must be affine in (c2, s2)")
        for k, mono in enumerate(((0, 0), (1, 0), (0, 1))):
            out[f"{name}{k}"] = P.coeff_monomial(S.c2 ** mono[0] * S.s2 ** mono[1])
    C = sp.Symbol("C", real=True)
    for k, v in out.items():
        shifted = sp.expand(v.subs(S.r3, C - _r4))
        _check(not shifted.has(_r4), f"{k}: r3 and r4 must enter only as r3 + r4")
    return out


@lru_cache(maxsize=None)
def ik_relation() -> sp.Expr:
    """``Q(c3, s3; R, z)``: the relation left when ``theta2`` is eliminated.

    Cramer on the two affine equations of :func:`section_equations` gives
    ``c2 = Dc / D``, ``s2 = Ds / D``; ``Dc^2 + Ds^2 - D^2`` is checked to be
    ``4 (v1^2 + v2^2) Q`` (``v`` the end point in frame 2, ``v1^2 + v2^2 =
    (a1^2 + a2^2) / 4``) with ``Q = sa2^2 (R - a0)^2 / 4 + (z - b0)^2 -
    sa2^2 (v1^2 + v2^2)``, of degree 2 in ``(c3, s3)``.
    """
    S = SYM
    e = section_equations()
    a0, a1, a2, b0, b1, b2 = (e[k] for k in ("a0", "a1", "a2", "b0", "b1", "b2"))
    D = a1 * b2 - a2 * b1
    Dc = (S.R - a0) * b2 - a2 * (S.z - b0)
    Ds = a1 * (S.z - b0) - b1 * (S.R - a0)
    w = (a1**2 + a2**2) / 4
    Q = _sa2**2 * (S.R - a0) ** 2 / 4 + (S.z - b0) ** 2 - _sa2**2 * w
    _check(reduce_circles(Dc**2 + Ds**2 - D**2 - 4 * w * Q) == 0,
           "the eliminant of theta2 must be 4 (v1^2 + v2^2) Q")
    Q = reduce_circles(Q)
    _check(sp.Poly(Q, S.c3, S.s3).total_degree() == 2, "Q must have degree 2 in (c3, s3)")
    return Q


@lru_cache(maxsize=None)
def quartic():
    """The IK quartic in ``t = tan(theta3/2)`` of any 3R, checked twice.

    Returns
    -------
    (sympy.Poly, dict)
        ``P`` in ``t`` (coefficients in ``R, z``, the twists and lengths) and
        its coefficients ``a .. e``.

    Raises
    ------
    DerivationError
        If the degree is not 4, if ``P`` differs (modulo the circles) from
        the quartic of :func:`cuspidal.model.dh.general_terms`, or if at the
        paper's twists it is not the offset family's quartic (at ``Z = z^2``).
    """
    S = SYM
    t = S.t
    rel = sp.Poly(ik_relation(), S.c3, S.s3)
    P = sp.Poly(sp.expand(sum(c * (1 - t**2) ** i * (2 * t) ** j * (1 + t**2) ** (2 - i - j)
                              for (i, j), c in rel.terms())), t)
    _check(P.degree() == 4, f"the IK polynomial must be a quartic in t; got degree {P.degree()}")
    terms = general_terms(None, S.R, S.z, (_ca2, _sa2, _ca3, _sa3), (_d3g, S.d4, _r2g, S.r3 + _r4))
    closed = quartic_from_terms(*terms)
    coeffs = [sp.expand(P.coeff_monomial(t**k)) for k in (4, 3, 2, 1, 0)]
    for name, got, want in zip("abcde", coeffs, closed):
        _check(reduce_circles(got - want) == 0, f"coefficient {name} must be that of dh.general_terms")
    paper = {_ca2: 0, _sa2: -1, _ca3: 0, _sa3: 1, _r4: 0, _d3g: S.d3, _r2g: S.r2}
    P0 = sp.expand(P.as_expr().xreplace(paper))
    P_r3 = sp.expand(quartic_r3()[0].as_expr().subs(S.Z, S.z**2))
    _check(sp.expand(P0 - P_r3) == 0, "at the paper's twists P must be the offset family's quartic")
    return P, dict(zip("abcde", coeffs))
