"""The reduced model of an offset r3 != 0: folds, singular arcs, their images.

Each property is checked against an independent route: det J of
:mod:`cuspidal.model.kinematics` (not the formula ``g`` of the module), the forward
kinematics, a brute-force scan of the sign of det J on a grid of the torus,
numpy's roots of the fold polynomial, and the symmetries ``r3 -> -r3``,
``z -> -z``.
"""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.model import offset_chart
from cuspidal.singular import offset as o
from cuspidal.singular import offset_arcs
from cuspidal.singular.torus_curves import count_jumps

EXAMPLES = [
    Manipulator(2, 1.5, 1, r3=0.3),          # paper Figure 1, offset
    Manipulator(0.75, 0.85, 0.52, r3=0.05),  # Table 4 (e), small offset
    Manipulator(0.75, 0.85, 0.52, r3=-0.3),
    Manipulator(1, 2, 0.5, r3=0.3),          # contractible arcs
    Manipulator(0.5, 3, 0.3, r3=1.0),        # four arcs
    Manipulator(1.2, 0.4, 2.0, r3=-1.0),
]

lengths = st.floats(0.1, 3.0)
offsets = st.floats(0.01, 2.0)


def _section(m, th2, th3):
    th = np.stack([np.zeros_like(th2), th2, th3], axis=-1)
    p = m.fk(th)
    return np.hypot(p[..., 0], p[..., 1]), p[..., 2]


@pytest.mark.parametrize("m", EXAMPLES, ids=repr)
def test_det_jacobian_vanishes_on_the_arcs_and_fk_gives_the_image(m):
    for arc in offset_arcs.singular_arcs(m):
        s = np.linspace(0.0, 1.0, 301)
        rho, z, t2, t3 = o.arc_point(m, arc.theta3_at(s))
        assert np.all(z <= 0.0)
        scale = m.d4 * (m.d3 + m.d4 + 1) * (m.d3 + m.r2 + abs(m.r3))
        assert np.max(np.abs(m.det_jacobian(t2, t3))) <= 1e-12 * scale
        r, zz = _section(m, t2, t3)
        assert_allclose(r, rho, atol=1e-12)
        assert_allclose(zz, z, atol=1e-12)
        poly = o.arc_polyline(m, arc, 201)
        assert np.max(np.abs(m.det_jacobian(poly[:, 0], poly[:, 1]))) <= 1e-12 * scale


@settings(max_examples=60, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, offsets, st.booleans())
def test_arcs_against_a_sign_scan_of_det_jacobian(d3, d4, r2, r3, neg):
    """Rows theta3 = const: the sign changes of det J in theta2 are 2 per arc above theta3."""
    m = Manipulator(d3, d4, r2, r3=-r3 if neg else r3)
    arcs = offset_arcs.singular_arcs(m)
    th2 = np.linspace(-np.pi, np.pi, 4001)
    f = offset_arcs.folds(m)
    for th3 in np.linspace(-np.pi, np.pi, 61, endpoint=False) + 0.0123:
        if len(f.theta3) and np.min(np.abs(np.angle(np.exp(1j * (f.theta3 - th3))))) < 1e-3:
            continue  # too near a fold for the grid
        sgn = np.sign(m.det_jacobian(th2, th3))
        changes = int(np.sum(sgn[1:] != sgn[:-1]))
        above = sum(1 for a in arcs if a.lo < a.lo + np.mod(th3 - a.lo, 2 * np.pi) < a.hi)
        assert changes == 2 * above, (m, th3)


@pytest.mark.parametrize("m", EXAMPLES, ids=repr)
def test_torus_polylines_against_a_sign_scan_along_theta3(m):
    """Columns theta2 = const: sign changes of det J = crossings of the polylines."""
    curves = [o.arc_polyline(m, a, 2001) for a in offset_arcs.singular_arcs(m)]
    th3 = np.linspace(-np.pi, np.pi, 8001)
    for th2 in np.linspace(-np.pi, np.pi, 37, endpoint=False) + 0.0071:
        sgn = np.sign(m.det_jacobian(th2, th3))
        changes = int(np.sum(sgn[1:] != sgn[:-1]))
        crossings = 0
        for c in curves:
            u = np.mod(c[:, 0] - th2 + np.pi, 2 * np.pi)  # theta2 = th2 is u = pi
            crossings += int(np.sum(((u[1:] - np.pi) * (u[:-1] - np.pi) < 0)
                                    & (np.abs(u[1:] - u[:-1]) < np.pi)))
        assert changes == crossings, (m, th2)


@pytest.mark.parametrize("m", EXAMPLES, ids=repr)
def test_folds_against_numpy_roots_and_g(m):
    f = offset_arcs.folds(m)
    r = np.roots(offset_arcs.fold_coefficients(m))
    real = np.sort(2 * np.arctan(r[np.abs(r.imag) < 1e-7].real))
    assert_allclose(np.sort(f.theta3), real, atol=1e-7)
    # at a fold |g| = 1, with the sign reported
    assert_allclose(offset_chart.singular_cos_psi(m, f.theta3), f.g, atol=1e-9)
    # the leading coefficient -r2^2 ((d3 - d4)^2 + r3^2)
    assert_allclose(offset_arcs.fold_coefficients(m)[0], -m.r2**2 * ((m.d3 - m.d4) ** 2 + m.r3**2))


@pytest.mark.parametrize("m", EXAMPLES, ids=repr)
def test_homotopy_of_arcs_from_their_polylines(m):
    for arc in offset_arcs.singular_arcs(m):
        poly = o.arc_polyline(m, arc, 801)
        closure = poly[-1] - poly[0]
        assert_allclose(closure, [2 * np.pi * arc.jumps[0] * np.sign(closure[0] or 1), 0.0],
                        atol=1e-9)
        j = count_jumps(np.mod(poly[:-1] + np.pi, 2 * np.pi) - np.pi)
        assert (abs(j[0]), abs(j[1])) == arc.jumps


@settings(max_examples=40, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, offsets)
def test_r3_sign_symmetry_gives_the_same_critical_curves(d3, d4, r2, r3):
    mp, mn = Manipulator(d3, d4, r2, r3=r3), Manipulator(d3, d4, r2, r3=-r3)
    ap, an = offset_arcs.singular_arcs(mp), offset_arcs.singular_arcs(mn)
    assert [(a.lo, a.hi, a.g_lo, a.g_hi) for a in ap] == [(a.lo, a.hi, a.g_lo, a.g_hi) for a in an]
    for a, b in zip(ap, an):
        s = np.linspace(0, 1, 101)
        rp, zp, t2p, t3p = o.arc_point(mp, a.theta3_at(s))
        rn, zn, t2n, t3n = o.arc_point(mn, b.theta3_at(s))
        assert_allclose(rp, rn, atol=1e-12)
        assert_allclose(zp, zn, atol=1e-12)
        # the joint-space pictures differ: theta2 -> theta2 - 2 phi... checked by FK
        r, z = _section(mn, t2n, t3n)
        assert_allclose(r, rp, atol=1e-11)
        assert_allclose(z, zp, atol=1e-11)


@pytest.mark.parametrize("m", EXAMPLES, ids=repr)
def test_z_mirror_of_the_arcs(m):
    """psi -> -psi (theta2 -> 2 phi - theta2): singular again, z -> -z, same rho."""
    for arc in offset_arcs.singular_arcs(m):
        _, _, t2, t3 = o.arc_point(m, arc.theta3_at(np.linspace(0, 1, 101)))
        t2m = 2 * offset_chart.arm_angle(m, t3) - t2
        assert np.max(np.abs(m.det_jacobian(t2m, t3))) < 1e-11
        r, z = _section(m, t2, t3)
        rm, zm = _section(m, t2m, t3)
        assert_allclose(rm, r, atol=1e-12)
        assert_allclose(zm, -z, atol=1e-12)
        img = o.arc_image(m, arc, 51)
        assert_allclose(img[:51, 0], img[50:][::-1, 0])
        assert_allclose(img[:51, 1], -img[50:][::-1, 1], atol=1e-7)


def test_rho_does_not_depend_on_r3_and_z2_shifts_by_r3_squared():
    a, b = Manipulator(2, 1.5, 1, r3=0.3), Manipulator(2, 1.5, 1, r3=0.7)
    arc = offset_arcs.singular_arcs(a)[0]
    th3 = arc.theta3_at(np.linspace(0.05, 0.95, 50))
    ra, za, *_ = o.arc_point(a, th3)
    rb, zb, *_ = o.arc_point(b, th3)  # these theta3 lie on b's arcs too (the arcs grow)
    assert_allclose(ra, rb, atol=1e-12)
    assert_allclose(zb**2 - za**2, 0.7**2 - 0.3**2, atol=1e-12)


def test_small_r3_critical_curves_approach_the_paper_ones():
    """d4 < d3 (no F1 line): r3 -> 0 gives back the F2 images."""
    from cuspidal.singular.singularities import critical_curves

    m0 = Manipulator(2, 1.5, 1)
    m = Manipulator(2, 1.5, 1, r3=1e-5)
    ref = np.vstack(critical_curves(m0, 20001))  # spacing about 2e-3
    for c in critical_curves(m, 401):
        for chunk in np.array_split(c, 4):
            d = np.min(np.hypot(chunk[:, None, 0] - ref[None, :, 0],
                                chunk[:, None, 1] - ref[None, :, 1]), axis=1)
            assert d.max() < 2e-3


@pytest.mark.parametrize("m", EXAMPLES, ids=repr)
def test_z_is_monotone_between_breakpoints(m):
    for arc, bp in zip(offset_arcs.singular_arcs(m), o.arc_breakpoints(m)):
        assert bp[0] == arc.lo and bp[-1] == arc.hi
        for lo, hi in zip(bp[:-1], bp[1:]):
            th3 = np.linspace(lo, hi, 2001)[1:-1]
            z = -o.arc_point(m, th3)[1]
            dz = np.diff(z)
            assert np.all(dz >= -1e-12) or np.all(dz <= 1e-12), (m, lo, hi)


def test_breakpoints_include_a_direct_search_for_turns_of_z():
    """Independent route: the local extrema of |z| on a fine sampling are breakpoints."""
    for m in EXAMPLES:
        for arc, bp in zip(offset_arcs.singular_arcs(m), o.arc_breakpoints(m)):
            th3 = np.linspace(arc.lo, arc.hi, 20001)
            z = -o.arc_point(m, th3)[1]
            i = np.where((z[1:-1] - z[:-2]) * (z[2:] - z[1:-1]) < 0)[0] + 1
            for t in th3[i]:
                assert np.min(np.abs(bp - t)) < 1e-3, (m, t)


def test_singular_line_of_the_degenerate_family_and_its_crossings():
    m = Manipulator(3, 5, 4, r3=1.0)  # d4^2 = d3^2 + r2^2
    line = offset_arcs.singular_line(m)
    assert len(line) == 1
    t2 = np.linspace(-np.pi, np.pi, 50)
    assert np.max(np.abs(m.det_jacobian(t2, line[0]))) < 1e-12
    cr = o.non_smooth_points(m)
    assert len(cr) == 2
    h = 1e-6
    for t2c, t3c in cr:
        gx = (m.det_jacobian(t2c + h, t3c) - m.det_jacobian(t2c - h, t3c)) / (2 * h)
        gy = (m.det_jacobian(t2c, t3c + h) - m.det_jacobian(t2c, t3c - h)) / (2 * h)
        assert abs(m.det_jacobian(t2c, t3c)) < 1e-12 and math.hypot(gx, gy) < 1e-6
    assert len(offset_arcs.singular_line(Manipulator(3, 5, 4.1, r3=1.0))) == 0


def test_generic_examples_have_no_crossing():
    for m in EXAMPLES:
        assert len(o.non_smooth_points(m)) == 0


def test_a_tangent_fold_is_a_crossing_point():
    """Tune r3 where two folds merge (a double root of P8): det J and its gradient vanish."""
    d3, d4, r2 = 0.75, 0.85, 0.52
    n = lambda r3: len(offset_arcs.folds(Manipulator(d3, d4, r2, r3=r3)).theta3)  # noqa: E731
    lo, hi = 0.05, 0.3  # six folds at 0.05, four at 0.3 (see the examples)
    assert n(lo) == 6 and n(hi) == 4
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if n(mid) == 6 else (lo, mid)
    m = Manipulator(d3, d4, r2, r3=lo)
    f = offset_arcs.folds(m)
    gaps = np.diff(np.sort(f.theta3))
    assert gaps.min() < 1e-5  # two folds about to merge
    i = int(np.argmin(gaps))
    t3 = 0.5 * (np.sort(f.theta3)[i] + np.sort(f.theta3)[i + 1])
    g = f.g[np.argsort(f.theta3)][i]
    t2 = float(offset_chart.theta2_from_psi(m, 0.0 if g > 0 else np.pi, t3))
    h = 1e-5
    gx = (m.det_jacobian(t2 + h, t3) - m.det_jacobian(t2 - h, t3)) / (2 * h)
    gy = (m.det_jacobian(t2, t3 + h) - m.det_jacobian(t2, t3 - h)) / (2 * h)
    assert abs(m.det_jacobian(t2, t3)) < 1e-8 and math.hypot(gx, gy) < 1e-4


def test_validation():
    with pytest.raises(ValueError, match="r3 != 0"):
        offset_arcs.singular_arcs(Manipulator(2, 1.5, 1))
    with pytest.raises(TypeError, match="Manipulator"):
        offset_arcs.folds((2, 1.5, 1, 0.3))
    m = EXAMPLES[0]
    with pytest.raises(ValueError, match="theta3"):
        o.arc_point(m, [0.0, float("nan")])
    with pytest.raises(TypeError, match="theta3"):
        o.arc_point(m, "0.1")
    with pytest.raises(TypeError, match="theta2"):
        offset_chart.psi_from_theta2(m, True, 0.0)
    with pytest.raises(ValueError, match=r"\|r3\| <= 100000"):
        offset_arcs.singular_arcs(Manipulator(1, 1, 1, r3=-1e300))
    with pytest.raises(ValueError, match=r"1e-05 <= \|r3\|"):
        offset_arcs.singular_arcs(Manipulator(1, 1, 1, r3=1e-300))


def test_extreme_but_supported_parameters():
    """Sizes 1e-5 .. 1e5: the arcs are still singular; the IK round trip holds for
    ratios of the lengths up to 1e3 (beyond, the quartic is ill-conditioned, also
    at r3 = 0)."""
    from cuspidal.model.ik import ik

    for p in [(1e-5, 1e-5, 1e-5), (1e5, 1e5, 1e5), (1e-5, 1e5, 1.0), (1e5, 1e-5, 1.0), (0.75, 0.85, 0.52)]:
        for r3 in (1e-5, 1.0, -1e-5, 1e5):
            m = Manipulator(*p, r3=r3)
            scale = m.d4 * (m.d3 + m.d4 + 1) * (m.d3 + m.r2 + abs(m.r3) + 1)
            for arc in offset_arcs.singular_arcs(m):
                _, _, t2, t3 = o.arc_point(m, arc.theta3_at(np.linspace(0, 1, 101)))
                assert np.max(np.abs(m.det_jacobian(t2, t3))) <= 1e-12 * scale
    rng = np.random.default_rng(7)
    for p in [(1e-2, 1e-2, 1e-2), (10.0, 0.1, 1.0), (0.1, 10.0, 1.0), (0.75, 0.85, 0.52)]:
        for r3 in (1e-5, 0.1, -1.0, 10.0):
            m = Manipulator(*p, r3=r3)
            for _ in range(10):
                th = rng.uniform(-np.pi, np.pi, 3)
                sols = ik(m, m.fk(th))
                assert np.min(np.max(np.abs(np.angle(np.exp(1j * (sols - th)))), axis=1)) < 1e-5


def test_chart_change_round_trip():
    m = Manipulator(0.4, 1.7, 0.9, r3=-0.6)
    rng = np.random.default_rng(5)
    t2, t3 = rng.uniform(-np.pi, np.pi, (2, 200))
    psi = offset_chart.psi_from_theta2(m, t2, t3)
    assert_allclose(np.angle(np.exp(1j * (offset_chart.theta2_from_psi(m, psi, t3) - t2))), 0.0, atol=1e-12)
    # the reduced model: rho^2 = (1 + W cos psi)^2 + B^2, z = -W sin psi
    W = offset_chart.arm_length(m, t3)
    r, z = _section(m, t2, t3)
    B = m.r2 + m.d4 * np.sin(t3)
    assert_allclose(r**2, (1 + W * np.cos(psi)) ** 2 + B**2, atol=1e-12)
    assert_allclose(z, -W * np.sin(psi), atol=1e-12)
    phi = offset_chart.arm_angle(m, t3)
    assert np.all((phi < 0) & (phi > -np.pi))  # r3 < 0: no winding
