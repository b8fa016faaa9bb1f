"""The cusp points of any 3R, counted exactly (layer 5).

A cusp point is a point of the section where the IK quartic ``P(t; R, z)``
(:func:`cuspidal.model.dh.general_terms`, ``t = tan(theta3/2)``) has a triple
root: ``P = P_t = P_tt = 0``, ``P_ttt != 0``.  ``P`` is quadratic in ``(R, z)``
with no cross term, and its quadratic part is ``(1 + t^2)^2 (S R^2 / 4 +
z^2)``, ``S = sin^2 alpha2``; so, with ``N = S R^2 / 4 + z^2``::

    P = q(t) N + alpha(t) R + beta(t) z + gamma(t),   q = (1 + t^2)^2,

and the three equations are *linear* in ``(N, R, z)``.  By Cramer, ``N, R, z``
are ``Nn / D, Rn / D, zn / D`` (``D`` the determinant of the system), and the
constraint ``N = S R^2 / 4 + z^2`` is one univariate polynomial
``U(t) = Nn D - S Rn^2 / 4 - zn^2``.  When ``cos alpha2 = 0`` (the paper's
``alpha2``) ``beta = 0``: ``P`` depends on ``z^2`` only, the unknowns are ``(N,
R)`` and ``U`` is the determinant of the augmented system; each root then
gives the two points ``(rho, +-z)``.

Everything is exact: the parameters are the rationals of their floats (the
cosines and sines of the twists too, exact at multiples of ``pi/2``), the
polynomials are ``flint.fmpq_poly``, the real roots of ``U`` are isolated by
``arb`` (real roots have an exactly zero imaginary part), and each condition
(``D != 0``, ``rho^2 = R - z^2 > 0``, ``z^2 > 0``, ``P_ttt != 0``) is decided on
its ``arb`` ball.  A root ``theta3 = pi`` (``t = inf``) is the root ``s = 0`` of
the reversed polynomials.  What cannot be decided (a ball containing 0,
``U = 0`` identically, ``sin alpha2 = 0``) raises
:class:`~cuspidal.model.choice.ModelNotAvailable`: a degenerate design is not
given a count.
"""
from __future__ import annotations

import flint
import numpy as np

from cuspidal.features.sextic import CuspPoints, _section
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.dh import cos_sin, general_lift, general_terms
from cuspidal.model.kinematics import Manipulator, check_manipulator, fk, quartic_from_terms
from cuspidal.model.quartic_roots import to_fmpq

__all__ = ["quartic_pieces", "cusp_polynomial", "turning_polynomial", "general_cusp_points"]

#: Bits of the ``arb`` balls in which the roots of ``U`` and the conditions are
#: evaluated (exact inputs: a higher precision only narrows the balls).
_PREC = 256


def _exact(m: Manipulator) -> tuple:
    twists = tuple(to_fmpq(v) for v in (*cos_sin(m.alpha2), *cos_sin(m.alpha3)))
    lengths = tuple(to_fmpq(v) for v in (m.d3, m.d4, m.r2)) + (to_fmpq(m.r3) + to_fmpq(m.r4),)
    return twists, lengths


def quartic_pieces(m: Manipulator) -> tuple:
    """``(q, alpha, beta, gamma, S)``: ``P = q N + alpha R + beta z + gamma`` exactly.

    Read off ``P`` at five points ``(R, z)`` and checked at a sixth (no
    ``R z`` term, quadratic part ``q (S R^2/4 + z^2)``).

    Examples
    --------
    >>> q, a, b, g, S = quartic_pieces(Manipulator(2, 1.5, 1, alpha3=1.0))
    >>> q.coeffs() == [1, 0, 2, 0, 1], S
    (True, 1)
    """
    check_manipulator(m)
    twists, lengths = _exact(m)

    def P(R: int, z: int) -> flint.fmpq_poly:
        co = quartic_from_terms(*general_terms(None, flint.fmpq(R), flint.fmpq(z), twists, lengths))
        return flint.fmpq_poly(list(co)[::-1])

    g = P(0, 0)
    a = (P(1, 0) - P(-1, 0)) / 2
    b = (P(0, 1) - P(0, -1)) / 2
    q = (P(0, 1) + P(0, -1)) / 2 - g
    S = twists[1] * twists[1]
    if (P(1, 0) + P(-1, 0)) / 2 - g != q * S / 4 or P(1, 1) != q * (S / 4 + 1) + a + b + g:
        raise RuntimeError("the IK quartic is not q N + alpha R + beta z + gamma")
    return q, a, b, g, S


def _at(p: flint.fmpq_poly, t: flint.arb) -> flint.arb:
    """``p(t)`` on a ball."""
    return flint.arb_poly(p)(t)


def _det3(c0, c1, c2):
    """Determinant of the 3x3 matrix of polynomials with columns ``c0, c1, c2``."""
    return (c0[0] * (c1[1] * c2[2] - c1[2] * c2[1]) - c1[0] * (c0[1] * c2[2] - c0[2] * c2[1])
            + c2[0] * (c0[1] * c1[2] - c0[2] * c1[1]))


def _jet(p):
    return (p, p.derivative(), p.derivative().derivative())


def _eliminated(jq, ja, jb, jg, S) -> tuple:
    """``(U, D, Rn, zn)`` of three equations linear in ``(N, R, z)`` (rows of the
    columns ``jq, ja, jb`` and the constant ``jg``), Cramer's rule and ``N = S R^2/4 + z^2``."""
    minus_g = tuple(-p for p in jg)
    D = _det3(jq, ja, jb)
    Nn, Rn, zn = _det3(minus_g, ja, jb), _det3(jq, minus_g, jb), _det3(jq, ja, minus_g)
    return Nn * D - S * Rn * Rn / 4 - zn * zn, D, Rn, zn


def turning_polynomial(pieces: tuple) -> flint.fmpq_poly:
    """The polynomial in ``t`` whose real roots hold the ``theta3`` where ``z`` turns
    along the critical curves (and more: an extra root is harmless).

    Along the critical curve ``P = P_t = 0`` parametrised by its double root
    ``t``, ``P_R R' + P_z z' = 0``; so ``z' = 0`` with ``R' != 0`` needs ``P_R =
    q S R / 2 + alpha = 0`` (and ``R' = z' = 0`` is a cusp, ``P_tt = 0``).  The
    three equations ``P = P_t = P_R = 0`` are linear in ``(N, R, z)``: eliminated
    as the cusp conditions are (:func:`cusp_polynomial`).

    Raises
    ------
    ModelNotAvailable
        If the elimination is degenerate (its determinant or ``U`` vanishes
        identically).
    """
    q, a, b, g, S = pieces
    zero = flint.fmpq_poly([])
    jq = (q, q.derivative(), zero)
    ja = (a, a.derivative(), q * S / 2)
    jb = (b, b.derivative(), zero)
    jg = (g, g.derivative(), a)
    if b != 0:
        U, D, _, _ = _eliminated(jq, ja, jb, jg, S)
        if D == 0:
            raise ModelNotAvailable("the turning points of the critical curves of a general 3R: "
                                    "a degenerate elimination")
    else:
        U = _det3(jq, ja, jg)
    if U == 0:
        raise ModelNotAvailable("the turning points of the critical curves of a general 3R: the "
                                "polynomial vanishes identically (a degenerate design)")
    return U


def cusp_polynomial(pieces: tuple) -> tuple:
    """``(U, solve)``: the univariate cusp polynomial and the solution of the linear system.

    ``solve(t)`` (``t`` an ``arb``) returns ``(D, R, z, Z)`` at the root, ``z``
    ``None`` in the even case (``beta = 0``), where ``Z = z^2``.
    """
    q, a, b, g, S = pieces
    jq, ja, jb, jg = (_jet(p) for p in (q, a, b, g))
    if b != 0:
        U, D, Rn, zn = _eliminated(jq, ja, jb, jg, S)

        def solve(t):
            d = _at(D, t)
            R, z = _at(Rn, t) / d, _at(zn, t) / d
            return d, R, z, z * z
        return U, solve
    U = _det3(jq, ja, jg)

    def solve_even(t):
        best = None
        for i, j in ((0, 1), (0, 2), (1, 2)):  # a minor certainly non-zero
            d = _at(jq[i], t) * _at(ja[j], t) - _at(jq[j], t) * _at(ja[i], t)
            if not d.contains(0):
                best = (d, i, j)
                break
        if best is None:
            return flint.arb(0), None, None, None
        d, i, j = best
        N = (-_at(jg[i], t) * _at(ja[j], t) + _at(ja[i], t) * _at(jg[j], t)) / d
        R = (-_at(jq[i], t) * _at(jg[j], t) + _at(jq[j], t) * _at(jg[i], t)) / d
        return d, R, None, N - S * R * R / 4
    return U, solve_even


def _reversed(p: flint.fmpq_poly) -> flint.fmpq_poly:
    co = [p[k] for k in range(5)]
    return flint.fmpq_poly(co[::-1])


def _roots(U: flint.fmpq_poly) -> list:
    """The distinct real roots of ``U`` as ``arb`` balls."""
    return [r.real for r, _ in U.numer().complex_roots() if r.imag == 0]


def _admissible(pieces: tuple, solve, t, where: str) -> list:
    """The cusp points ``(t, R, z)`` of one real root ``t`` (0, 1 or 2), decided on balls."""
    d, R, z, Z = solve(t)
    if d.contains(0):
        raise ModelNotAvailable(f"the cusp points of a general 3R: a degenerate root {where} "
                                "(the linear system is singular there)")
    if z is None and Z.contains(0):
        raise ModelNotAvailable(f"the cusp points of a general 3R: a cusp candidate on z = 0 {where}")
    if z is None and Z < 0:
        return []
    rho2 = R - Z
    if rho2.contains(0):
        raise ModelNotAvailable(f"the cusp points of a general 3R: a cusp candidate on the axis {where}")
    if rho2 < 0:
        return []
    q, a, b, g, S = pieces
    zs = [z] if z is not None else [Z.sqrt(), -Z.sqrt()]
    out = []
    for zz in zs:
        third = sum(_at(p.derivative().derivative().derivative(), t) * w
                    for p, w in ((q, S * R * R / 4 + zz * zz), (a, R), (b, zz), (g, 1)))
        if third.contains(0):
            raise ModelNotAvailable(f"the cusp points of a general 3R: a quadruple root {where}")
        out.append((t, R, zz))
    return out


def general_cusp_points(m: Manipulator) -> CuspPoints:
    """The cusp points of any 3R (module docstring), as :class:`CuspPoints`.

    When the quartic is even in ``t`` (axes 2 and 3 parallel, ``alpha3 = 0``
    or ``pi``) it has no triple root (its real roots pair as ``+-t``; ``t = 0``
    and ``t = inf`` have even multiplicity): no cusp, the theorem that such
    manipulators are non-cuspidal.

    Raises
    ------
    ModelNotAvailable
        For ``sin alpha2 = 0`` (axes 1 and 2 parallel: ``P`` is a square) or
        a degenerate design whose count the exact route cannot decide.

    Examples
    --------
    >>> len(general_cusp_points(Manipulator(2, 1.5, 1, r4=1e-300)))  # the paper's Figure 1
    4
    """
    check_manipulator(m)
    if cos_sin(m.alpha2)[1] == 0.0:
        raise ModelNotAvailable("the cusp points of a general 3R with sin(alpha2) = 0 (axes 1 and 2 "
                                "parallel): not yet available")
    pieces = quartic_pieces(m)
    if all(p[k] == 0 for p in pieces[:4] for k in (1, 3)):
        # P(t) = p(t^2) for every (R, z) (alpha3 = 0 or pi: axes 2 and 3 parallel): a
        # root t0 != 0 comes with -t0, so a triple one would make six roots; t = 0 and
        # t = inf have even multiplicity: there is no triple root, no cusp point
        return CuspPoints(np.empty((0, 2)), np.empty((0, 3)))
    old = flint.ctx.prec
    flint.ctx.prec = _PREC
    try:
        U, solve = cusp_polynomial(pieces)
        if U == 0:
            raise ModelNotAvailable("the cusp points of a general 3R: the cusp polynomial vanishes "
                                    "identically (a degenerate design)")
        found = [(2.0 * np.arctan(float(t.mid())), R, z) for t0 in _roots(U)
                 for t, R, z in _admissible(pieces, solve, t0, f"at t = {float(t0.mid()):.6g}")]
        rev = tuple(_reversed(p) for p in pieces[:4]) + (pieces[4],)
        U_rev, solve_rev = cusp_polynomial(rev)
        if U_rev[0] == 0:  # a cusp at theta3 = pi
            found += [(np.pi, R, z) for _, R, z in _admissible(rev, solve_rev, flint.arb(0), "at theta3 = pi")]
    finally:
        flint.ctx.prec = old
    if not found:
        return CuspPoints(np.empty((0, 2)), np.empty((0, 3)))
    th3 = np.array([f[0] for f in found])
    R = np.array([float(f[1].mid()) for f in found])
    z = np.array([float(f[2].mid()) for f in found])
    th2, u, B = general_lift(m, th3, R, z)
    theta = np.column_stack([-np.arctan2(B, u), th2, th3])
    pts = _section(fk(m, theta))
    order = np.lexsort((pts[:, 0], pts[:, 1]))
    return CuspPoints(pts[order], theta[order])
