"""Symbolic derivations with the offset ``r3 != 0`` (the paper's future work, issue 14).

Each derivation is checked against the paper's family of
:mod:`cuspidal.model.symbolic_family` at ``r3 = 0`` (checks raise
``DerivationError``): ``forward_kinematics_r3``, ``det_jacobian_r3``,
``ik_relation_r3``, ``quartic_r3``, ``cusp_polynomial_r3``,
``cusp_admissibility_r3``, ``symmetries_r3``; the symbol is ``SYM.r3``.
The conventions are those of :mod:`cuspidal.model.symbolic_family`.

All public functions are pure and cached (:func:`functools.lru_cache`); each
returns sympy objects that must not be mutated (sympy objects are immutable).
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from cuspidal.model.symbolic_family import (
    SYM,
    _check,
    _poly_to_trig,
    _reduce_trig,
    critical_curve_R_Z,
    cusp_sextic,
    det_jacobian,
    forward_kinematics,
    ik_relation,
    mdh_transform_sym,
    quartic,
    trig_to_poly,
)

__all__ = [
    "forward_kinematics_r3",
    "det_jacobian_r3",
    "ik_relation_r3",
    "quartic_r3",
    "cusp_polynomial_r3",
    "cusp_admissibility_r3",
    "symmetries_r3",
]

_t1, _t2, _t3 = SYM.theta1, SYM.theta2, SYM.theta3
_d3, _d4, _r2, _r3 = SYM.d3, SYM.d4, SYM.r2, SYM.r3
_c = (SYM.c1, SYM.c2, SYM.c3)
_s = (SYM.s1, SYM.s2, SYM.s3)
_THETAS = (_t1, _t2, _t3)


def _AB():
    S = SYM
    return _d3 + _d4 * S.c3, _r2 + _d4 * S.s3


@lru_cache(maxsize=None)
def forward_kinematics_r3(as_poly: bool = False) -> sp.Matrix:
    """Position of the end point with the offset ``r3``, from the MDH product.

    ``T = T1 T2 T3`` with ``r3`` in ``T3 = Rx(pi/2) Tx(d3) Rz(theta3)
    Tz(r3)``, applied to ``(d4, 0, 0, 1)``.  Checked against the closed form
    ``x = c1 u - s1 B``, ``y = s1 u + c1 B``, ``z = -A s2 + r3 c2`` with ``u = 1 +
    A c2 + r3 s2`` (:mod:`cuspidal.model.kinematics`), and at ``r3 = 0`` against
    :func:`forward_kinematics`.

    Parameters
    ----------
    as_poly : bool
        If true, return polynomials in ``c_i, s_i``.

    Returns
    -------
    sympy.Matrix
        Column ``(x, y, z)``.

    Raises
    ------
    DerivationError
        If the product differs from the closed form.
    """
    S = SYM
    T = (
        mdh_transform_sym(0, 0, _t1, 0)
        * mdh_transform_sym(-sp.pi / 2, 1, _t2, _r2)
        * mdh_transform_sym(sp.pi / 2, _d3, _t3, _r3)
    )
    p = T * sp.Matrix([_d4, 0, 0, 1])
    xyz = sp.Matrix([sp.expand(p[i]) for i in range(3)])
    poly = xyz.applyfunc(trig_to_poly)
    A, B = _AB()
    u = 1 + A * S.c2 + _r3 * S.s2
    closed = [S.c1 * u - S.s1 * B, S.s1 * u + S.c1 * B, -A * S.s2 + _r3 * S.c2]
    for i in range(3):
        _check(sp.expand(poly[i] - closed[i]) == 0,
               f"component {i} of the MDH product differs from the closed form with r3")
    _check(sp.expand(xyz.subs(_r3, 0) - forward_kinematics()) == sp.zeros(3, 1),
           "at r3 = 0 the product must be the paper's equation (2)")
    return poly if as_poly else xyz


@lru_cache(maxsize=None)
def det_jacobian_r3() -> dict:
    """The Jacobian determinant with ``r3``, and what becomes of its factors.

    Returns
    -------
    dict
        ``det``: the normal form of ``det J`` (trigonometric);
        ``closed``: ``d4 (A s3 + (A c2 + r3 s2)(d3 s3 - r2 c3))``;
        ``factors``: sympy's factorisation over ``QQ[r3, d3, d4, r2, c_i,
        s_i]`` -- ``d4`` times one irreducible factor (the factor ``A = d3 +
        d4 c3`` of ``r3 = 0`` is gone);
        ``on_F1``: ``det J`` on the former lines ``A = 0`` (``c3 = -d3/d4``):
        ``d3 r3 s2 B`` (``B = r2 + d4 s3``), zero only at isolated points
        unless ``B = 0`` there too (``d4^2 = d3^2 + r2^2``), so the lines are
        not singular any more.

    Raises
    ------
    DerivationError
        If ``det J`` depends on ``theta1``, differs from the closed form,
        still has the factor ``A``, or does not reduce to
        :func:`det_jacobian` at ``r3 = 0``.
    """
    S = SYM
    xyz = forward_kinematics_r3()
    J = xyz.jacobian(sp.Matrix(_THETAS))
    det = _reduce_trig(trig_to_poly(J.det(method="berkowitz")))
    _check(not det.has(S.c1) and not det.has(S.s1), "det J must not depend on theta1")
    A, _B = _AB()
    D = _d3 * S.s3 - _r2 * S.c3
    closed = _d4 * (A * S.s3 + (A * S.c2 + _r3 * S.s2) * D)
    _check(_reduce_trig(det - closed) == 0, "det J must be d4 (A s3 + (A c2 + r3 s2) D)")
    content, factors = sp.factor_list(det)
    nonconst = [f for f, _m in factors if f.free_symbols & set(_c + _s)]
    _check(len(nonconst) == 1, f"with r3 det J must have one factor in the angles; got {len(nonconst)}")
    _check(sp.rem(sp.Poly(nonconst[0], S.c3), sp.Poly(A, S.c3)).is_zero is False,
           "the factor A = d3 + d4 c3 must be gone")
    _check(_reduce_trig(det.subs(_r3, 0) - trig_to_poly(det_jacobian(factored=False))) == 0,
           "at r3 = 0 det J must be the paper's")
    on_f1 = sp.factor(det.subs(S.c3, -_d3 / _d4))
    _check(sp.simplify(on_f1 - _d4 * _r3 * S.s2 * (_d3 * S.s3 + _r2 * _d3 / _d4)) == 0,
           "on A = 0, det J must be d3 r3 s2 B")
    return {
        "det": _poly_to_trig(det),
        "closed": _poly_to_trig(closed),
        "factors": (content, [(_poly_to_trig(f), m) for f, m in factors]),
        "on_F1": _poly_to_trig(on_f1),
    }


@lru_cache(maxsize=None)
def ik_relation_r3():
    """The relation between ``theta3`` and ``(R, Z)`` with ``r3``.

    With ``u = A c2 + r3 s2`` and ``z = -A s2 + r3 c2`` (a rotation of
    ``(c2, s2)`` scaled by ``W = sqrt(A^2 + r3^2)``, invertible when ``W >
    0``): ``u^2 + z^2 = W^2`` and ``R = 1 + 2 u + W^2 + B^2`` (both checked
    modulo ``c_i^2 + s_i^2 = 1`` on :func:`forward_kinematics_r3`).  The
    resultant in ``u`` eliminates ``theta2``.

    Returns
    -------
    sympy expression
        Polynomial in ``c3, s3, R, Z, r3``, normalised as
        :func:`ik_relation`, such that (checked) it equals
        :func:`ik_relation` with ``(R, Z)`` replaced by ``(R - r3^2, Z -
        r3^2)``: **the offset translates the (R, Z) picture**, equivalently
        ``L -> L + r3^2`` in the coefficients ``m0, m1, m2`` of (3).

    Raises
    ------
    DerivationError
        If an identity above fails.
    """
    S = SYM
    xyz = forward_kinematics_r3(as_poly=True)
    rho2 = _reduce_trig(xyz[0] ** 2 + xyz[1] ** 2)
    z = xyz[2]
    _check(not any(e.has(v) for e in (rho2, z) for v in (S.c1, S.s1)),
           "rho**2 and z must not depend on theta1")
    A, B = _AB()
    u = A * S.c2 + _r3 * S.s2
    W2 = A**2 + _r3**2
    _check(_reduce_trig(u**2 + z**2 - W2) == 0, "u**2 + z**2 must equal A**2 + r3**2")
    _check(_reduce_trig(rho2 + z**2 - (1 + 2 * u + W2 + B**2)) == 0, "R must equal 1 + 2 u + W**2 + B**2")
    U = sp.Symbol("u")
    res = sp.resultant(S.R - (1 + 2 * U + W2 + B**2), U**2 + S.Z - W2, U)
    rel = _reduce_trig(res)
    lc = sp.Poly(rel, S.R).LC()
    rel = sp.expand(rel / lc / 4)
    shifted = ik_relation().subs({S.R: S.R - _r3**2, S.Z: S.Z - _r3**2}, simultaneous=True)
    _check(sp.expand(rel - shifted) == 0,
           "the relation with r3 must be the paper's at (R - r3**2, Z - r3**2)")
    return rel


@lru_cache(maxsize=None)
def quartic_r3():
    """The IK polynomial with ``r3``: still a quartic in ``t = tan(theta3/2)``.

    Returns
    -------
    (sympy.Poly, dict)
        ``P`` in ``t`` and its coefficients ``a .. e``; checked equal to
        :func:`quartic` at ``(R - r3^2, Z - r3^2)`` and to the coefficients
        of (4) with ``L = d3^2 + d4^2 + r2^2 + r3^2`` (the form used by
        :func:`cuspidal.model.kinematics.quartic_m`).

    Raises
    ------
    DerivationError
        If the degree is not 4 or a comparison fails.
    """
    S = SYM
    t = S.t
    rel = ik_relation_r3()
    sub = rel.subs({S.c3: (1 - t**2) / (1 + t**2), S.s3: 2 * t / (1 + t**2)})
    P = sp.Poly(sp.expand(sp.cancel(sp.together(sub * (1 + t**2) ** 2))), t)
    _check(P.degree() == 4, f"the IK polynomial with r3 must be a quartic in t; got degree {P.degree()}")
    P0 = quartic()[0].as_expr().subs({S.R: S.R - _r3**2, S.Z: S.Z - _r3**2}, simultaneous=True)
    _check(sp.expand(P.as_expr() - P0) == 0, "P with r3 must be P at (R - r3**2, Z - r3**2)")
    # the printed form (3)-(4) with L + r3^2: m0, m1, m2 depend on R - L, m0 also on R - Z
    R, Z = S.R, S.Z
    L = SYM.L + _r3**2
    m0 = -(R - Z) + _r2**2 + (R + 1 - L) ** 2 / 4
    m1 = (L - R + 1) * _d4 * _r2
    m2 = (L - R - 1) * _d4 * _d3
    m3 = 2 * _r2 * _d3 * _d4**2
    m4 = _d4**2 * (_r2**2 + 1)
    m5 = _d3**2 * _d4**2
    printed = ((m5 - m2 + m0) * t**4 + (2 * m1 - 2 * m3) * t**3 + (4 * m4 - 2 * m5 + 2 * m0) * t**2
               + (2 * m3 + 2 * m1) * t + m5 + m2 + m0)
    _check(sp.expand(P.as_expr() - printed) == 0, "P with r3 must be (4) with L -> L + r3**2")
    coeffs = [sp.expand(P.coeff_monomial(t**k)) for k in (4, 3, 2, 1, 0)]
    return P, dict(zip("abcde", coeffs))


@lru_cache(maxsize=None)
def cusp_polynomial_r3() -> sp.Poly:
    """The cusp condition with ``r3``, by resultants: the same sextic.

    ``E1 = (1 + t^2) P' - 4 t P`` and ``E2 = (1 + t^2)^2 P'' - (4 + 12 t^2)
    P`` of :func:`quartic_r3` are free of ``Z`` and linear in ``R``; their
    resultant in ``R`` is ``16 d4^2 (1 + t^2) S(t)``, with the sextic
    ``S`` of :func:`cusp_sextic`: ``r3`` drops out (it only translates
    ``(R, Z)``).  Which real roots are cusps depends on ``r3``: see
    :func:`cusp_admissibility_r3`.

    Returns
    -------
    sympy.Poly
        The sextic, over ``ZZ[d3, d4, r2]``.

    Raises
    ------
    DerivationError
        If the resultant has another form or ``r3`` stays in it.
    """
    S_ = SYM
    t, R, Z = S_.t, S_.R, S_.Z
    P = quartic_r3()[0].as_expr()
    E1 = sp.expand((1 + t**2) * sp.diff(P, t) - 4 * t * P)
    E2 = sp.expand((1 + t**2) ** 2 * sp.diff(P, t, 2) - (4 + 12 * t**2) * P)
    _check(not E1.has(Z) and not E2.has(Z), "E1 and E2 must be free of Z")
    _check(sp.degree(E1, R) == 1 and sp.degree(E2, R) == 1, "E1 and E2 must be linear in R")
    res = sp.expand(sp.resultant(E1, E2, R))
    _check(not res.has(_r3), "the resultant must not depend on r3")
    sext = cusp_sextic()
    q, r = sp.div(sp.Poly(res, t), sp.Poly(16 * _d4**2 * (1 + t**2), t))
    _check(r.is_zero, "16 d4**2 (1 + t**2) must divide the resultant")
    _check(sp.expand(q.as_expr() - sext.as_expr()) == 0 or sp.expand(q.as_expr() + sext.as_expr()) == 0,
           "the quotient must be the sextic of r3 = 0")
    return sext


@lru_cache(maxsize=None)
def cusp_admissibility_r3() -> dict:
    """When a real root of the sextic is a cusp, with ``r3``.

    On the singular set (:func:`det_jacobian_r3`) ``u = A c2 + r3 s2 = -A s3
    / D`` (``D = d3 s3 - r2 c3``), hence ``z^2 = W^2 - u^2``.  A root ``t``
    gives two real cusps ``(rho, +-z)`` iff ``z^2 > 0``, i.e. ``H(t) > 0``
    with ``H = (1 + t^2)^4 D^2 z^2``, a polynomial of degree 8 in ``t``
    (no square root of ``W`` needed: ``W^2`` is polynomial).

    Returns
    -------
    dict
        ``H`` (Poly in ``t``), ``closed`` (``a^2 q1 q2 + r3^2 Dt^2 (1 +
        t^2)^2`` with ``a = (d3 - d4) t^2 + d3 + d4``, ``Dt = r2 t^2 + 2 d3 t
        - r2``, ``q1,2 = Dt -+ 2 t``), ``leading`` (``r2^2 ((d3 - d4)^2 +
        r3^2)``), ``Z_r0`` (``H / ((1 + t^2)^4 D^2) - r3^2``: the ``Z`` of
        the r3 = 0 critical curve, :func:`critical_curve_R_Z`).

    Raises
    ------
    DerivationError
        If ``H`` differs from the closed form or from the r3 = 0 ``Z`` shifted.
    """
    S = SYM
    t = S.t
    A, B = _AB()
    D = _d3 * S.s3 - _r2 * S.c3
    u_sing = -A * S.s3 / D
    # det J = d4 (A s3 + u D) = 0 on the singular set
    det = trig_to_poly(det_jacobian_r3()["closed"])
    U = sp.Symbol("u")
    lin = sp.expand(det.subs(_r3 * S.s2, U - A * S.c2))
    _check(sp.simplify(sp.solve(lin, U)[0] - u_sing) == 0, "on det J = 0, u must be -A s3 / D")
    z2 = A**2 + _r3**2 - u_sing**2
    rat = {S.c3: (1 - t**2) / (1 + t**2), S.s3: 2 * t / (1 + t**2)}
    Dt = sp.expand(sp.cancel(D.subs(rat) * (1 + t**2)))
    H = sp.Poly(sp.cancel(sp.together((z2 * D**2).subs(rat) * (1 + t**2) ** 4)), t)
    a = (_d3 - _d4) * t**2 + _d3 + _d4
    q1, q2 = Dt - 2 * t, Dt + 2 * t
    closed = a**2 * q1 * q2 + _r3**2 * Dt**2 * (1 + t**2) ** 2
    _check(sp.expand(H.as_expr() - closed) == 0, "H must be a**2 q1 q2 + r3**2 Dt**2 (1 + t**2)**2")
    _check(H.degree() == 8, f"H must have degree 8 in t; got {H.degree()}")
    lead = sp.factor(H.LC())
    _check(sp.expand(lead - _r2**2 * ((_d3 - _d4) ** 2 + _r3**2)) == 0, "the leading coefficient of H")
    Z0 = critical_curve_R_Z()["Z"]
    _check(sp.simplify(H.as_expr() / Dt**2 / (1 + t**2) ** 2 - _r3**2 - Z0) == 0,
           "H / ((1 + t^2)^2 Dt^2) must be the Z of r3 = 0 plus r3**2")
    return {"H": H, "closed": closed, "leading": lead, "Z_r0": Z0}


@lru_cache(maxsize=None)
def symmetries_r3() -> dict:
    """The symmetries that survive the offset, each proved by sympy.

    * ``(r3, theta2, z) -> (-r3, -theta2, -z)``: the manipulator ``-r3`` is
      the mirror image ``z -> -z`` of the manipulator ``r3`` with ``theta2 ->
      -theta2`` (``rho`` and ``|det J|`` unchanged).
    * ``z -> -z`` for one manipulator: ``theta2 -> 2 phi(theta3) - theta2``
      (``cos phi = A / W, sin phi = r3 / W``) maps ``z`` to ``-z``, keeps
      ``rho`` and ``det J``; at ``r3 = 0`` (``phi = 0`` or ``pi``) it is the
      paper's ``theta2 -> -theta2``, which alone no longer works.
    * The chart ``psi = theta2 - phi``: ``A c2 + r3 s2 = W cos psi``, ``z =
      -W sin psi``, so ``rho^2 = (1 + W cos psi)^2 + B^2``: the section map
      depends on ``r3^2`` only.  With the first item, the manipulators
      ``r3`` and ``-r3`` have the same section, the same IK counts, critical
      curves, cusps and regions.

    Returns
    -------
    dict
        name -> the identity checked (a sympy expression equal to 0, for
        display), plus ``"theta2_to_minus_theta2_alone"``: ``z(-theta2) +
        z(theta2) = 2 r3 c2``, not zero.

    Raises
    ------
    DerivationError
        If an identity fails.
    """
    S = SYM
    xyz = forward_kinematics_r3(as_poly=True)
    A, B = _AB()
    rho2 = _reduce_trig(xyz[0] ** 2 + xyz[1] ** 2)
    z = xyz[2]
    det = trig_to_poly(det_jacobian_r3()["closed"])
    flip = {_r3: -_r3, S.s2: -S.s2}
    out = {}
    out["mirror_r3_rho2"] = sp.expand(rho2.subs(flip, simultaneous=True) - rho2)
    out["mirror_r3_z"] = sp.expand(z.subs(flip, simultaneous=True) + z)
    out["mirror_r3_det"] = sp.expand(det.subs(flip, simultaneous=True) - det)
    # theta2 -> 2 phi - theta2 with cos 2phi = (A^2 - r3^2)/W^2, sin 2phi = 2 A r3 / W^2
    W2 = A**2 + _r3**2
    c2n = ((A**2 - _r3**2) * S.c2 + 2 * A * _r3 * S.s2) / W2
    s2n = (2 * A * _r3 * S.c2 - (A**2 - _r3**2) * S.s2) / W2
    refl = {S.c2: c2n, S.s2: s2n}
    _check(_reduce_trig(sp.numer(sp.together(c2n**2 + s2n**2 - 1))) == 0,
           "the reflection must map the circle to itself")
    out["reflect_z"] = sp.factor(_reduce_trig(sp.numer(sp.together(z.subs(refl, simultaneous=True) + z))))
    out["reflect_rho2"] = sp.factor(_reduce_trig(sp.numer(sp.together(
        rho2.subs(refl, simultaneous=True) - rho2))))
    out["reflect_det"] = sp.factor(_reduce_trig(sp.numer(sp.together(det.subs(refl, simultaneous=True) - det))))
    # the chart psi = theta2 - phi: cos psi = (A c2 + r3 s2) / W, sin psi = (A s2 - r3 c2) / W
    cpsi = (A * S.c2 + _r3 * S.s2)
    spsi = (A * S.s2 - _r3 * S.c2)
    out["chart_circle"] = _reduce_trig(sp.expand(cpsi**2 + spsi**2 - W2))
    out["chart_rho2"] = _reduce_trig(sp.expand((1 + cpsi) ** 2 + B**2 - rho2))
    out["chart_z"] = sp.expand(z + spsi)
    for k, v in out.items():
        _check(v == 0, f"symmetry identity {k} fails: {v}")
    out["theta2_to_minus_theta2_alone"] = sp.expand(z.subs(S.s2, -S.s2) - (-z))
    _check(out["theta2_to_minus_theta2_alone"] != 0, "theta2 -> -theta2 alone must fail with r3")
    return out
