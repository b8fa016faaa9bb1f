"""Symbolic derivations of Section 3 of Baili, Wenger & Chablat (2003).

Everything here is *derived* with sympy from the modified Denavit--Hartenberg
transforms; the formulas printed in the paper enter the project only through
``data/paper_formulas.json`` and are only ever compared against the results
of this module (see the Problem-formulation chapter).

Conventions
-----------
Modified DH (Khalil--Kleinfinger): ``T_i = Rx(alpha_i) Tx(d_i) Rz(theta_i)
Tz(r_i)`` with ``alpha1 = 0, d1 = r1 = 0``; ``alpha2 = -pi/2, d2 = 1, r2``;
``alpha3 = +pi/2, d3, r3 = 0``; the end point is ``(d4, 0, 0)`` in frame 3.
``R = x**2 + y**2 + z**2``, ``Z = z**2``, ``L = d3**2 + d4**2 + r2**2`` and
``t = tan(theta3 / 2)``.

The symbols (``SYM``, with the offset ``SYM.r3``), ``DerivationError`` and
the derivations of the paper's family (``r3 = 0``); the offset ``r3 != 0``
is derived in :mod:`cuspidal.model.symbolic_offset`.

All public functions are pure and cached (:func:`functools.lru_cache`); each
returns sympy objects that must not be mutated (sympy objects are immutable).
"""
from __future__ import annotations

from functools import lru_cache
from types import SimpleNamespace

import sympy as sp

__all__ = [
    "SYM",
    "DerivationError",
    "mdh_transform_sym",
    "forward_kinematics",
    "det_jacobian",
    "ik_relation",
    "ik_m_coefficients",
    "quartic",
    "cusp_sextic",
    "critical_curve_R_Z",
    "trig_to_poly",
]

_t1, _t2, _t3 = sp.symbols("theta1 theta2 theta3", real=True)
_d3, _d4, _r2 = sp.symbols("d3 d4 r2", positive=True)
_c = sp.symbols("c1 c2 c3", real=True)
_s = sp.symbols("s1 s2 s3", real=True)

#: The symbols used throughout: ``theta1..3``, ``d3, d4, r2`` (positive),
#: ``c1..c3, s1..s3`` (cosines/sines as polynomial variables), ``t``,
#: ``R``, ``Z``, ``L``, ``x, y, z`` and the offset ``r3`` (real).
SYM = SimpleNamespace(
    theta1=_t1,
    theta2=_t2,
    theta3=_t3,
    d3=_d3,
    d4=_d4,
    r2=_r2,
    c1=_c[0],
    c2=_c[1],
    c3=_c[2],
    s1=_s[0],
    s2=_s[1],
    s3=_s[2],
    t=sp.Symbol("t", real=True),
    R=sp.Symbol("R", real=True),
    Z=sp.Symbol("Z", real=True),
    x=sp.Symbol("x", real=True),
    y=sp.Symbol("y", real=True),
    z=sp.Symbol("z", real=True),
)
SYM.L = _d3**2 + _d4**2 + _r2**2
_r3 = sp.Symbol("r3", real=True)
SYM.r3 = _r3

_THETAS = (_t1, _t2, _t3)
_TRIG_IDEAL = [c**2 + s**2 - 1 for c, s in zip(_c, _s)]


class DerivationError(RuntimeError):
    """A step of a symbolic derivation did not give the expected form."""


def _check(condition: bool, message: str) -> None:
    """Raise :class:`DerivationError` unless ``condition`` (unlike ``assert``,
    this is not removed by ``python -O``)."""
    if not condition:
        raise DerivationError(message)


def mdh_transform_sym(
    alpha: sp.Expr | float, d: sp.Expr | float, theta: sp.Expr | float, r: sp.Expr | float
) -> sp.Matrix:
    """Modified-DH homogeneous transform ``Rx(alpha) Tx(d) Rz(theta) Tz(r)``.

    Parameters
    ----------
    alpha, d, theta, r : sympy expressions
        Twist angle, common-normal length, joint angle and offset of link i
        (Khalil--Kleinfinger notation, as used in the paper's Figure 3).

    Returns
    -------
    sympy.Matrix
        The 4x4 transform, built as an explicit product of the four
        elementary transforms.
    """
    ca, sa = sp.cos(alpha), sp.sin(alpha)
    ct, st = sp.cos(theta), sp.sin(theta)
    Rx = sp.Matrix([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1]])
    Tx = sp.Matrix([[1, 0, 0, d], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    Rz = sp.Matrix([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    Tz = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, r], [0, 0, 0, 1]])
    return Rx * Tx * Rz * Tz


def trig_to_poly(expr: sp.Expr):
    """Replace ``cos(theta_i), sin(theta_i)`` by the symbols ``c_i, s_i``."""
    rep = {}
    for th, c, s in zip(_THETAS, _c, _s):
        rep[sp.cos(th)] = c
        rep[sp.sin(th)] = s
    return sp.sympify(expr).xreplace(rep)


def _poly_to_trig(expr):
    rep = {}
    for th, c, s in zip(_THETAS, _c, _s):
        rep[c] = sp.cos(th)
        rep[s] = sp.sin(th)
    return sp.sympify(expr).xreplace(rep)


def _reduce_trig(expr):
    """Normal form of a polynomial in ``c_i, s_i`` modulo ``c_i^2 + s_i^2 - 1``.

    The Groebner basis of the ideal is the three generators themselves (their
    leading monomials ``s_i^2`` are coprime), so reduction replaces every
    ``s_i^2`` by ``1 - c_i^2``; the normal form is unique.
    """
    gens = list(_s) + list(_c)
    poly = sp.Poly(sp.expand(expr), *gens)
    _, rem = sp.reduced(poly.as_expr(), _TRIG_IDEAL, *gens, order="lex")
    return sp.expand(rem)


@lru_cache(maxsize=None)
def forward_kinematics(as_poly: bool = False) -> sp.Matrix:
    """Position of the end point, from the product of the MDH transforms.

    ``T = T1 T2 T3`` with the parameters of the paper's family, applied to
    the point ``(d4, 0, 0, 1)`` of frame 3 (paper, equation 2).

    Parameters
    ----------
    as_poly : bool
        If true, return the components as polynomials in ``c_i, s_i``
        instead of trigonometric expressions.

    Returns
    -------
    sympy.Matrix
        Column ``(x, y, z)``.
    """
    T = (
        mdh_transform_sym(0, 0, _t1, 0)
        * mdh_transform_sym(-sp.pi / 2, 1, _t2, _r2)
        * mdh_transform_sym(sp.pi / 2, _d3, _t3, 0)
    )
    p = T * sp.Matrix([_d4, 0, 0, 1])
    xyz = sp.Matrix([sp.expand(p[i]) for i in range(3)])
    if as_poly:
        return xyz.applyfunc(trig_to_poly)
    return xyz


@lru_cache(maxsize=None)
def det_jacobian(factored: bool = True):
    """Determinant of the Jacobian ``d(x, y, z)/d(theta1, theta2, theta3)``.

    Parameters
    ----------
    factored : bool
        Return the factorised normal form (default) or the expanded one.

    Returns
    -------
    sympy expression in ``cos/sin(theta2), cos/sin(theta3)``
        ``d4 (d3 + d4 cos theta3) (sin theta3 + cos theta2 (d3 sin theta3 -
        r2 cos theta3))`` up to the order sympy writes the factors; it does
        not depend on ``theta1``.  Its two non-constant factors are the two
        kinds of singular curves of the joint space (Section 2.1).
    """
    xyz = forward_kinematics()
    J = xyz.jacobian(sp.Matrix(_THETAS))
    det = _reduce_trig(trig_to_poly(J.det(method="berkowitz")))
    if factored:
        return _poly_to_trig(sp.factor(det))
    return _poly_to_trig(det)


@lru_cache(maxsize=None)
def ik_relation():
    """The relation between ``theta3`` and ``(R, Z)`` obtained by elimination.

    ``theta1`` disappears from ``rho**2 = x**2 + y**2`` and from ``z``;
    ``theta2`` is eliminated by the resultant in ``c2`` of
    ``rho**2 - (x**2 + y**2)`` and ``Z - z**2`` (with ``s2**2 = 1 - c2**2``),
    then ``rho**2 = R - Z`` is substituted and the factor ``A**4``
    (``A = d3 + d4 cos theta3``) is removed.

    Returns
    -------
    sympy expression
        Polynomial in ``c3, s3, R, Z`` in normal form modulo
        ``c3**2 + s3**2 - 1`` (no ``s3**2``), vanishing exactly on the
        joint values of the points with the given ``R`` and ``Z`` (when
        ``A != 0``).
    """
    S = SYM
    xyz = forward_kinematics(as_poly=True)
    rho2 = _reduce_trig(xyz[0] ** 2 + xyz[1] ** 2)
    z2 = _reduce_trig(xyz[2] ** 2)
    # theta1 has gone: rho and z describe the arm in the plane of joint 2
    _check(not any(e.has(v) for e in (rho2, z2) for v in (S.c1, S.s1)),
           "rho**2 and z**2 must not depend on theta1")
    # with the abbreviations A = d3 + d4 c3, B = r2 + d4 s3 (read off eq. 2)
    A_, B_ = sp.symbols("A B")
    A = _d3 + _d4 * S.c3
    B = _r2 + _d4 * S.s3
    rho2_AB = (1 + A_ * S.c2) ** 2 + B_**2
    z2_AB = A_**2 * (1 - S.c2**2)
    _check(_reduce_trig(rho2 - rho2_AB.subs({A_: A, B_: B})) == 0,
           "rho**2 must equal (1 + A c2)**2 + B**2")
    _check(_reduce_trig(z2 - z2_AB.subs({A_: A, B_: B})) == 0, "z**2 must equal A**2 (1 - c2**2)")
    rho2_s = sp.Symbol("rho2")
    res = sp.resultant(rho2_s - rho2_AB, S.Z - z2_AB, S.c2)
    # remove the power of A that divides the resultant (A = 0: the end point
    # on the axis of joint 2, where theta2 is not determined)
    q = sp.Poly(res, A_)
    power = 0
    while True:
        qq, r = sp.div(q, sp.Poly(A_, A_))
        if not r.is_zero:
            break
        q, power = qq, power + 1
    _check(power == 4, f"expected A**4 to divide the resultant, got A**{power}")
    rel = q.as_expr().subs({rho2_s: S.R - S.Z, A_: A, B_: B})
    rel = _reduce_trig(rel)
    # normalise: the coefficient of R**2 is 1/4 (as in m0 of equation 3)
    lc = sp.Poly(rel, S.R).LC()
    return sp.expand(rel / lc / 4)


@lru_cache(maxsize=None)
def ik_m_coefficients() -> dict:
    """The coefficients ``m0 .. m5`` of the IK equation (3), derived.

    Equation (3) reads ``m5 c3^2 + m4 s3^2 + m3 c3 s3 + m2 c3 + m1 s3 + m0
    = 0`` (the paper prints ``m2`` for the ``sin theta3`` term: a misprint
    for ``m1``).  Because ``c3^2 + s3^2 = 1``, only ``m5 - m4`` and
    ``m0 + m4`` are determined by the relation; the paper's own gauge
    ``m5 = d3^2 d4^2`` is used to split them.  ``m1, m2, m3`` are gauge
    independent.  The function matches :func:`ik_relation` (normal form
    ``alpha c3^2 + beta c3 s3 + gamma c3 + delta s3 + epsilon``) term by term.

    Returns
    -------
    dict
        ``{"m0": ..., ..., "m5": ...}``, expressions in ``R, Z, d3, d4, r2``.
    """
    S = SYM
    rel = sp.Poly(ik_relation(), S.c3, S.s3)
    alpha = rel.coeff_monomial(S.c3**2)
    beta = rel.coeff_monomial(S.c3 * S.s3)
    gamma = rel.coeff_monomial(S.c3)
    delta = rel.coeff_monomial(S.s3)
    eps = rel.coeff_monomial(1)
    m5 = _d3**2 * _d4**2  # the gauge (see docstring)
    m4 = sp.expand(m5 - alpha)
    return {
        "m0": sp.expand(eps - m4),
        "m1": sp.expand(delta),
        "m2": sp.expand(gamma),
        "m3": sp.expand(beta),
        "m4": m4,
        "m5": m5,
    }


@lru_cache(maxsize=None)
def quartic():
    """The quartic ``P(t)`` of equation (4), ``t = tan(theta3/2)``.

    Obtained by substituting ``c3 = (1 - t^2)/(1 + t^2)``, ``s3 = 2t/(1 + t^2)``
    in the relation of :func:`ik_relation` and multiplying by ``(1 + t^2)^2``
    (independent of the gauge of :func:`ik_m_coefficients`).

    Returns
    -------
    (sympy.Poly, dict)
        ``P`` as a Poly in ``t`` (coefficients in ``R, Z, d3, d4, r2``) and
        ``{"a": ..., "e": ...}`` its coefficients from ``t^4`` down to ``t^0``.
    """
    S = SYM
    t = S.t
    rel = sp.Poly(ik_relation(), S.c3, S.s3)
    _check(rel.total_degree() <= 2, "the IK relation must have degree <= 2 in c3, s3")
    # term by term: c3^i s3^j (1 + t^2)^2 = (1 - t^2)^i (2 t)^j (1 + t^2)^(2 - i - j)
    # (the same polynomial as cancelling the substituted relation, without the cancel)
    P = sp.Poly(sp.expand(sum(c * (1 - t**2) ** i * (2 * t) ** j * (1 + t**2) ** (2 - i - j)
                              for (i, j), c in rel.terms())), t)
    _check(P.degree() == 4, f"the IK polynomial must be a quartic in t; got degree {P.degree()}")
    coeffs = [sp.expand(P.coeff_monomial(t**k)) for k in (4, 3, 2, 1, 0)]
    return P, dict(zip("abcde", coeffs))


@lru_cache(maxsize=None)
def cusp_sextic() -> sp.Poly:
    """The sextic ``S(t)`` whose roots are the ``theta3`` of the cusp points.

    A cusp is a triple root of ``P`` (Section 3).  ``P`` is linear in ``Z``
    and its ``R^2`` term has the same ``t``-coefficient ``(1 + t^2)^2 / 4``
    as ``Z``; hence ``E1 = (1 + t^2) P' - 4 t P`` and
    ``E2 = (1 + t^2)^2 P'' - (4 + 12 t^2) P`` (combinations of
    ``P, P', P''``) are free of ``Z`` and linear in ``R``.  Their resultant in
    ``R`` is ``16 d4^2 (1 + t^2) S(t)``.

    Returns
    -------
    sympy.Poly
        ``S`` in ``t`` over ``ZZ[d3, d4, r2]``, normalised so that its
        leading coefficient is ``r2 (d4 (r2^2 + 1) - d3)``.
    """
    S_ = SYM
    t, R, Z = S_.t, S_.R, S_.Z
    # in Poly arithmetic over the coefficients (the same expanded expressions,
    # several times faster than differentiating the expression)
    P = quartic()[0]
    one_t2 = sp.Poly(1 + t**2, t)
    E1 = sp.expand((one_t2 * P.diff(t) - sp.Poly(4 * t, t) * P).as_expr())
    E2 = sp.expand((one_t2**2 * P.diff((t, 2)) - sp.Poly(4 + 12 * t**2, t) * P).as_expr())
    _check(not E1.has(Z) and not E2.has(Z), "E1 and E2 must be free of Z")
    _check(sp.degree(E1, R) == 1 and sp.degree(E2, R) == 1, "E1 and E2 must be linear in R")
    res = sp.resultant(E1, E2, R)
    content, factors = sp.factor_list(res)
    sext = [f for f, m in factors if sp.degree(f, t) == 6]
    _check(len(sext) == 1, f"expected one sextic factor of the resultant; got {len(sext)}")
    S = sp.Poly(sext[0], t, domain=sp.ZZ[_d3, _d4, _r2])
    lc = sp.Poly(S.LC(), _d3, _d4, _r2)
    if lc.coeff_monomial(_d4 * _r2**3) < 0:
        S = -S
    return S


@lru_cache(maxsize=None)
def critical_curve_R_Z() -> dict:
    """``R`` and ``Z`` along the critical curve ``s3 + c2 (d3 s3 - r2 c3) = 0``.

    On the second factor of ``det J`` (:func:`det_jacobian`), ``cos theta2 =
    -s3 / (d3 s3 - r2 c3)``; with ``t = tan(theta3/2)`` this makes ``R =
    1 + 2 A c2 + A^2 + B^2`` and ``Z = A^2 (1 - c2^2)`` rational functions of
    ``t`` alone (``A = d3 + d4 c3``, ``B = r2 + d4 s3``).

    Returns
    -------
    dict
        ``R``, ``Z``, ``rho2`` (``= R - Z``), ``c2``, ``A`` and ``B`` as
        factored rational functions of ``t``.
    """
    S = SYM
    t = S.t
    c3 = (1 - t**2) / (1 + t**2)
    s3 = 2 * t / (1 + t**2)
    # the second factor of det J, solved for c2 (it is linear in c2)
    f2 = [
        f
        for f in sp.Mul.make_args(trig_to_poly(det_jacobian()))
        if f.has(S.c2)
    ]
    _check(len(f2) == 1, f"expected one factor of det J depending on c2; got {len(f2)}")
    lin = sp.Poly(f2[0], S.c2)
    _check(lin.degree() == 1, f"the factor must be linear in c2; got degree {lin.degree()}")
    a, b = lin.all_coeffs()  # a c2 + b = 0
    c2 = (-b / a).subs({S.c3: c3, S.s3: s3})
    A = _d3 + _d4 * c3
    B = _r2 + _d4 * s3
    R = 1 + 2 * A * c2 + A**2 + B**2
    Z = A**2 * (1 - c2**2)
    return {
        "R": sp.factor(sp.together(R)),
        "Z": sp.factor(sp.together(Z)),
        "rho2": sp.factor(sp.together(R - Z)),
        "c2": sp.factor(sp.together(c2)),
        "A": sp.factor(sp.together(A)),
        "B": sp.factor(sp.together(B)),
    }
