"""Tests of cuspidal.model.symbolic_family and symbolic_offset: the derivations of Section 3 of the paper."""
from __future__ import annotations

import json

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cuspidal.base import paths
from cuspidal.features.sextic import cusp_sextic as cusp_sextic_numeric
from cuspidal.model import dh, kinematics, symbolic_family, symbolic_offset
from cuspidal.model.symbolic_family import SYM

S = SYM
PARAMS = (S.d3, S.d4, S.r2)


def _paper():
    with open(paths.data_file("paper_formulas.json"), encoding="utf-8") as fh:
        return json.load(fh)


def _ns():
    names = {n: getattr(S, n) for n in ("theta1", "theta2", "theta3", "d3", "d4", "r2", "t", "R", "Z", "x", "y", "z")}
    names["L"] = sp.Symbol("L")
    return names


def test_fk_matches_numeric_mdh_product():
    rng = np.random.default_rng(20030101)
    f = sp.lambdify((S.theta1, S.theta2, S.theta3, *PARAMS), list(symbolic_family.forward_kinematics()), "numpy")
    for _ in range(20):
        th = rng.uniform(-np.pi, np.pi, 3)
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        T = (
            dh.mdh_transform(0.0, 0.0, th[0], 0.0)
            @ dh.mdh_transform(-np.pi / 2, 1.0, th[1], r2)
            @ dh.mdh_transform(np.pi / 2, d3, th[2], 0.0)
        )
        p = T @ np.array([d4, 0.0, 0.0, 1.0])
        assert_allclose(f(*th, d3, d4, r2), p[:3], atol=1e-12)


def test_fk_equals_printed_eq2():
    printed = _paper()["eq2"]
    fk = symbolic_family.forward_kinematics()
    for i, k in enumerate("xyz"):
        assert sp.simplify(fk[i] - sp.sympify(printed[k], locals=_ns())) == 0


def test_det_jacobian_factorisation_and_numeric():
    rng = np.random.default_rng(7)
    det = symbolic_family.det_jacobian()
    expected = S.d4 * (S.d3 + S.d4 * sp.cos(S.theta3)) * (
        sp.sin(S.theta3) + sp.cos(S.theta2) * (S.d3 * sp.sin(S.theta3) - S.r2 * sp.cos(S.theta3))
    )
    assert sp.expand(det - expected) == 0
    f = sp.lambdify((S.theta2, S.theta3, *PARAMS), det, "numpy")
    for _ in range(10):
        th = rng.uniform(-np.pi, np.pi, 3)
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        m = kinematics.Manipulator(d3, d4, r2)
        assert_allclose(f(th[1], th[2], d3, d4, r2), np.linalg.det(m.jacobian(th)), atol=1e-10)


def test_ik_relation_vanishes_on_fk():
    rng = np.random.default_rng(11)
    rel = sp.lambdify((S.c3, S.s3, S.R, S.Z, *PARAMS), symbolic_family.ik_relation(), "numpy")
    for _ in range(20):
        th = rng.uniform(-np.pi, np.pi, 3)
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        p = kinematics.Manipulator(d3, d4, r2).fk(th)
        R, Z = float(p @ p), float(p[2] ** 2)
        assert abs(rel(np.cos(th[2]), np.sin(th[2]), R, Z, d3, d4, r2)) < 1e-9 * (1 + R * R)


def test_m_coefficients_against_print():
    pap = _paper()
    ns = _ns()
    R, L = S.R, S.L
    derived = symbolic_family.ik_m_coefficients()
    printed = {k: sp.sympify(v, locals=ns).subs(ns["L"], L) for k, v in pap["eq3_m"].items()}
    # printed m0 is written with -x^2 - y^2 = -(R - Z)
    printed["m0"] = printed["m0"].subs(S.x**2, R - S.Z - S.y**2)
    same = {k: sp.expand(derived[k] - printed[k]) == 0 for k in derived}
    assert same == {"m0": True, "m1": True, "m2": True, "m3": False, "m4": True, "m5": True}
    assert sp.expand(derived["m3"] - 2 * S.r2 * S.d3 * S.d4**2) == 0


def test_quartic_against_print_and_kinematics():
    pap = _paper()
    m = symbolic_family.ik_m_coefficients()
    P, coeffs = symbolic_family.quartic()
    msyms = {k: sp.Symbol(k) for k in m}
    for k, v in pap["eq4_coefficients"].items():
        printed = sp.sympify(v, locals=msyms).subs({msyms[n]: m[n] for n in m})
        assert sp.expand(printed - coeffs[k]) == 0
    # numerically equal to the library's quartic coefficients
    rng = np.random.default_rng(3)
    f = sp.lambdify((S.R, S.Z, *PARAMS), [coeffs[k] for k in "abcde"], "numpy")
    for _ in range(10):
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        R, Z = rng.uniform(0, 10), rng.uniform(0, 3)
        expected = kinematics.Manipulator(d3, d4, r2).quartic_coefficients(R, Z)
        assert_allclose(f(R, Z, d3, d4, r2), expected, rtol=1e-12, atol=1e-12)


def test_cusp_sextic_equals_lead_formula():
    d3, d4, r2, t = S.d3, S.d4, S.r2, S.t
    expected = (
        r2 * (d4 * (r2**2 + 1) - d3) * t**6 + 6 * d3 * d4 * r2**2 * t**5
        + (12 * d3**2 * d4 * r2 - 3 * d3 * r2 - 3 * d4 * r2**3 - 3 * d4 * r2) * t**4
        + (8 * d3**3 * d4 - 12 * d3 * d4 * r2**2 - 8 * d3 * d4) * t**3
        + (-12 * d3**2 * d4 * r2 - 3 * d3 * r2 + 3 * d4 * r2**3 + 3 * d4 * r2) * t**2
        + 6 * d3 * d4 * r2**2 * t - (d3 * r2 + d4 * r2**3 + d4 * r2)
    )
    assert sp.expand(symbolic_family.cusp_sextic().as_expr() - expected) == 0
    # the numeric sextic of cuspidal.features.cusps, typed separately, is the same polynomial
    f = sp.lambdify((S.d3, S.d4, S.r2), sp.Poly(expected, t).all_coeffs(), "numpy")
    rng = np.random.default_rng(3)
    for p in rng.uniform(0.05, 3.0, (20, 3)):
        np.testing.assert_allclose(cusp_sextic_numeric(*p), np.array(f(*p), dtype=float),
                                   rtol=1e-12, atol=1e-12)


def test_sextic_root_is_a_triple_root_of_P():
    """Independent route: at a real root t0 of S, R from E1 = 0 and Z from
    P = 0 make t0 a triple root of the quartic (discriminant of P vanishes,
    P, P', P'' vanish)."""
    vals = {S.d3: sp.Integer(2), S.d4: sp.Rational(3, 2), S.r2: sp.Integer(1)}
    Sx = sp.Poly(symbolic_family.cusp_sextic().as_expr().subs(vals), S.t)
    P = symbolic_family.quartic()[0].as_expr().subs(vals)
    t0 = [r for r in Sx.real_roots()][0]
    t0 = sp.Float(sp.N(t0, 60), 60)
    E1 = sp.expand((1 + S.t**2) * sp.diff(P, S.t) - 4 * S.t * P).subs(S.t, t0)
    E1 = sp.expand(E1)
    R0 = -E1.subs(S.R, 0) / E1.coeff(S.R)
    Pz = sp.expand(P.subs({S.t: t0, S.R: R0}))
    Z0 = -Pz.subs(S.Z, 0) / Pz.coeff(S.Z)
    P0 = P.subs({S.R: R0, S.Z: Z0})
    for k in range(3):
        assert abs(sp.N(sp.diff(P0, S.t, k).subs(S.t, t0), 40)) < 1e-30
    assert abs(sp.N(sp.diff(P0, S.t, 3).subs(S.t, t0), 40)) > 1e-6
    disc = sp.discriminant(sp.Poly(sp.expand(P0), S.t))
    assert abs(sp.N(disc, 40)) < 1e-25


def test_checks_raise_not_assert():
    """The derivation's checks survive python -O: they raise DerivationError."""
    with pytest.raises(symbolic_family.DerivationError, match="boom"):
        symbolic_family._check(False, "boom")
    symbolic_family._check(True, "never")


def test_critical_curve_R_Z():
    rz = symbolic_family.critical_curve_R_Z()
    Sx = symbolic_family.cusp_sextic().as_expr()
    dR = sp.factor(sp.diff(rz["R"], S.t))
    assert sp.rem(sp.numer(sp.together(dR)), Sx, S.t) == 0
    assert sp.rem(sp.numer(sp.together(sp.diff(rz["Z"], S.t))), Sx, S.t) == 0
    assert sp.expand(sp.cancel(rz["R"] - rz["Z"] - rz["rho2"])) == 0


# ---------------------------------------------------------------------------
# the offset r3 (issue 14)
# ---------------------------------------------------------------------------
PARAMS4 = (S.d3, S.d4, S.r2, S.r3)


def test_fk_r3_matches_numeric_mdh_product():
    rng = np.random.default_rng(1401)
    f = sp.lambdify((S.theta1, S.theta2, S.theta3, *PARAMS4),
                    list(symbolic_offset.forward_kinematics_r3()), "numpy")
    for _ in range(20):
        th = rng.uniform(-np.pi, np.pi, 3)
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        r3 = rng.uniform(-2.0, 2.0)
        T = (
            dh.mdh_transform(0.0, 0.0, th[0], 0.0)
            @ dh.mdh_transform(-np.pi / 2, 1.0, th[1], r2)
            @ dh.mdh_transform(np.pi / 2, d3, th[2], r3)
        )
        p = T @ np.array([d4, 0.0, 0.0, 1.0])
        assert_allclose(f(*th, d3, d4, r2, r3), p[:3], atol=1e-12)
        assert_allclose(kinematics.Manipulator(d3, d4, r2, r3).fk(th), p[:3], atol=1e-12)


def test_det_jacobian_r3_against_finite_differences():
    rng = np.random.default_rng(1402)
    d = symbolic_offset.det_jacobian_r3()
    f = sp.lambdify((S.theta2, S.theta3, *PARAMS4), d["det"], "numpy")
    h = 1e-6
    for _ in range(10):
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        r3 = rng.uniform(-2.0, 2.0)
        m = kinematics.Manipulator(d3, d4, r2, r3)
        th = rng.uniform(-np.pi, np.pi, 3)
        J = np.empty((3, 3))
        for k in range(3):
            e = np.zeros(3)
            e[k] = h
            J[:, k] = (m.fk(th + e) - m.fk(th - e)) / (2 * h)
        assert_allclose(f(th[1], th[2], d3, d4, r2, r3), np.linalg.det(J), atol=1e-7)
        assert_allclose(m.det_jacobian(th[1], th[2]), np.linalg.det(J), atol=1e-7)
    # the factor A = d3 + d4 c3 is gone: one factor depends on the angles,
    # and on the former lines A = 0 det J is d3 r3 s2 B (zero at points only)
    _, factors = d["factors"]
    angles = {S.theta2, S.theta3}
    assert sum(1 for fac, _m in factors if fac.free_symbols & angles) == 1
    B = S.r2 + S.d4 * sp.sin(S.theta3)
    assert sp.expand(d["on_F1"] - S.d3 * S.r3 * sp.sin(S.theta2) * B) == 0
    assert sp.expand(d["det"].subs(S.r3, 0) - symbolic_family.det_jacobian(factored=False)) == 0


def test_quartic_r3_vanishes_on_fk_and_matches_kinematics():
    rng = np.random.default_rng(1403)
    P, co = symbolic_offset.quartic_r3()
    assert P.degree() == 4
    f = sp.lambdify((S.t, S.R, S.Z, *PARAMS4), P.as_expr(), "numpy")
    fco = sp.lambdify((S.R, S.Z, *PARAMS4), [co[k] for k in "abcde"], "numpy")
    for _ in range(10):
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        r3 = rng.uniform(-2.0, 2.0)
        m = kinematics.Manipulator(d3, d4, r2, r3)
        th = rng.uniform(-3.0, 3.0, 3)
        x, y, z = m.fk(th)
        R, Z = x * x + y * y + z * z, z * z
        scale = np.abs(m.quartic_coefficients(R, Z)).max() * (1 + abs(np.tan(th[2] / 2))) ** 4
        assert abs(f(np.tan(th[2] / 2), R, Z, d3, d4, r2, r3)) < 1e-9 * scale
        assert_allclose(fco(R, Z, d3, d4, r2, r3), m.quartic_coefficients(R, Z), rtol=1e-10, atol=1e-9)
    # only L -> L + r3^2 changes: P(R, Z; r3) = P(R - r3^2, Z - r3^2; 0)
    P0 = symbolic_family.quartic()[0].as_expr()
    shifted = P.as_expr().subs({S.R: S.R + S.r3**2, S.Z: S.Z + S.r3**2}, simultaneous=True)
    assert sp.expand(shifted - P0) == 0


def test_cusp_polynomial_r3_is_the_sextic_and_H_is_z2_on_the_singular_set():
    sext = symbolic_offset.cusp_polynomial_r3()
    assert not sext.as_expr().has(S.r3)
    rng = np.random.default_rng(1404)
    adm = symbolic_offset.cusp_admissibility_r3()
    fH = sp.lambdify((S.t, *PARAMS4), adm["H"].as_expr(), "numpy")
    fS = sp.lambdify((S.t, *PARAMS), sext.as_expr(), "numpy")
    from scipy.optimize import brentq

    from cuspidal.features.sextic import cusp_admissibility
    for _ in range(6):
        d3, d4, r2 = rng.uniform(0.2, 2.5, 3)
        r3 = rng.uniform(-1.5, 1.5)
        m = kinematics.Manipulator(d3, d4, r2, r3)
        assert_allclose([fS(t, d3, d4, r2) for t in (-1.3, 0.2, 2.0)],
                        [np.polyval(cusp_sextic_numeric(d3, d4, r2), t) for t in (-1.3, 0.2, 2.0)],
                        rtol=1e-10)
        # H / ((1 + t^2)^4 D^2) is z^2 at the singular points of theta3, found
        # here by bracketing det J in theta2 (no formula for the singular set)
        for th3 in rng.uniform(-3.0, 3.0, 6):
            t = np.tan(th3 / 2)
            D = d3 * np.sin(th3) - r2 * np.cos(th3)
            grid = np.linspace(-np.pi, np.pi, 721)
            vals = m.det_jacobian(grid, th3)
            H = fH(t, d3, d4, r2, r3)
            assert_allclose(H, np.polyval(cusp_admissibility(d3, d4, r2, r3), t), rtol=1e-9,
                            atol=1e-12)
            roots = [brentq(lambda a: m.det_jacobian(a, th3), grid[i], grid[i + 1], xtol=1e-14)
                     for i in np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0)]
            if not roots:
                assert H < 0  # no singular point at this theta3: z^2 would be < 0
                continue
            for a in roots:
                z = m.fk([0.0, a, th3])[2]
                assert_allclose(H / ((1 + t * t) ** 4 * D * D), z * z, rtol=1e-7, atol=1e-9)


def test_symmetries_r3_numerically():
    sym = symbolic_offset.symmetries_r3()
    assert all(v == 0 for k, v in sym.items() if k != "theta2_to_minus_theta2_alone")
    rng = np.random.default_rng(1405)
    for _ in range(10):
        d3, d4, r2 = rng.uniform(0.1, 3.0, 3)
        r3 = rng.uniform(-2.0, 2.0)
        m, mm = kinematics.Manipulator(d3, d4, r2, r3), kinematics.Manipulator(d3, d4, r2, -r3)
        th = rng.uniform(-np.pi, np.pi, 3)
        p, q = m.fk(th), mm.fk(th * np.array([1, -1, 1]))
        assert_allclose([np.hypot(*q[:2]), q[2]], [np.hypot(*p[:2]), -p[2]], atol=1e-12)
        A = d3 + d4 * np.cos(th[2])
        phi = np.arctan2(r3, A)
        p2 = m.fk([th[0], 2 * phi - th[1], th[2]])
        assert_allclose([np.hypot(*p2[:2]), p2[2]], [np.hypot(*p[:2]), -p[2]], atol=1e-12)
        assert_allclose(m.det_jacobian(2 * phi - th[1], th[2]), m.det_jacobian(th[1], th[2]), atol=1e-12)


def test_A_zero_is_a_simple_factor_of_the_sextic_discriminant():
    """Where two real roots of S meet besides disc_S: d4^2 = d3^2 + r2^2 (the
    chapter on r3 uses it: with an offset those roots can become cusps).

    The discriminant by python-flint, in a context of this test's own (the CAD
    uses another variable order and its own conversions); the same by sympy's
    discriminant, about 30 s, is the slow test below."""
    import flint

    names = ("d3", "d4", "r2", "t")
    ctx = flint.fmpz_mpoly_ctx.get(names, "lex")
    gens = [getattr(S, n) for n in names]

    def to_fmpz(expr):
        poly = sp.Poly(sp.expand(expr), *gens, domain=sp.ZZ)
        return ctx.from_dict({m: int(c) for m, c in poly.as_dict().items()})

    disc = to_fmpz(symbolic_family.cusp_sextic().as_expr()).discriminant("t")
    a0 = to_fmpz(S.d3**2 - S.d4**2 + S.r2**2)
    q, r = divmod(disc, a0)
    assert r == 0 and q != 0
    assert divmod(q, a0)[1] != 0


@pytest.mark.slow
def test_A_zero_is_a_simple_factor_of_the_sextic_discriminant_by_sympy():
    """The same through sympy's discriminant and division."""
    disc = sp.Poly(sp.discriminant(symbolic_family.cusp_sextic().as_expr(), S.t), S.d4)
    a0 = sp.Poly(S.d3**2 - S.d4**2 + S.r2**2, S.d4)
    q, r = sp.div(disc, a0)
    assert r.is_zero
    assert not sp.div(q, a0)[1].is_zero
