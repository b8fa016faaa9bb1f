import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, count_cusps, cusp_points
from cuspidal.features.sextic import cusp_sextic

from ._brute import turns_of_critical_curves
from ._grid import split_draws

# Cusp counts established independently (see test_cusp_count_by_direct_search)
PAPER_EXAMPLES = {
    (2.0, 1.5, 1.0): 4,  # Figure 1
    (0.21, 0.05, 0.1): 0,  # Table 4 (a)
    (0.21, 0.25, 0.19): 0,  # (b)
    (1.36, 0.75, 0.35): 4,  # (d)
    (0.75, 0.85, 0.52): 2,  # (e)
    (1.11, 1.4, 0.13): 2,  # (f)
    (1.97, 0.1, 1.0): 0,  # (g)
    (1.97, 1.54, 1.0): 4,  # (h)
}


@pytest.mark.parametrize("params,expected", sorted(PAPER_EXAMPLES.items()))
def test_cusp_count_by_direct_search(params, expected):
    m = Manipulator(*params)
    assert turns_of_critical_curves(m) == expected
    assert count_cusps(*params) == expected
    assert len(cusp_points(m)) == expected


def test_count_cusps_vectorized_equals_scalar():
    rng = np.random.default_rng(5)
    p = rng.uniform(0.05, 3, (300, 3))
    vec = count_cusps(p[:, 0], p[:, 1], p[:, 2])
    one = [int(count_cusps(*row)) for row in p]
    assert vec.tolist() == one
    assert set(vec.tolist()) <= {0, 2, 4}
    assert count_cusps(np.ones((2, 3)), 1.5, 0.5).shape == (2, 3)


def test_count_cusps_random_against_direct_search():
    rng = np.random.default_rng(6)
    for p in rng.uniform(0.1, 2.5, (25, 3)):
        m = Manipulator(*p)
        assert turns_of_critical_curves(m) == count_cusps(*p), p


def test_each_cusp_is_a_triple_root_of_the_quartic():
    rng = np.random.default_rng(7)
    params = list(PAPER_EXAMPLES) + [tuple(r) for r in rng.uniform(0.1, 2.5, (20, 3))]
    for p in params:
        m = Manipulator(*p)
        cp = cusp_points(m)
        for (rho, z), th in zip(cp.points, cp.theta):
            co = m.quartic_coefficients(rho * rho + z * z, z * z)
            t = np.tan(th[2] / 2)
            def scale(k):  # size of the k-th derivative's terms at t
                return np.abs(co).max() * (1 + abs(t)) ** (4 - k)

            for k in range(3):
                assert abs(np.polyval(np.polyder(co, k), t)) <= 1e-7 * scale(k)
            assert abs(np.polyval(np.polyder(co, 3), t)) > 1e-6 * scale(3)
            # and the configuration reaches the point and is singular
            x, y, zz = m.fk(th)
            assert_allclose([np.hypot(x, y), zz], [rho, z], atol=1e-9)
            assert abs(m.det_jacobian(th[1], th[2])) < 1e-8


def test_cusps_symmetric_in_z():
    for p in PAPER_EXAMPLES:
        pts = cusp_points(Manipulator(*p)).points
        mirrored = pts * np.array([1, -1])
        order = np.lexsort((mirrored[:, 0], mirrored[:, 1]))
        assert_allclose(mirrored[order], pts, atol=1e-12)


def test_figure1_cusp_coordinates():
    cp = cusp_points(Manipulator(2, 1.5, 1))
    assert_allclose(
        cp.points,
        [[2.4656, -1.9987], [1.3555, -0.5047], [1.3555, 0.5047], [2.4656, 1.9987]],
        atol=1e-4,
    )


def _R_Z_along_curve(m, t):
    """R and Z on the critical curve at t = tan(theta3/2), from the arc formulas."""
    th3 = 2 * np.arctan(t)
    s3, c3 = np.sin(th3), np.cos(th3)
    c2 = -s3 / (m.d3 * s3 - m.r2 * c3)
    A, B = m.d3 + m.d4 * c3, m.r2 + m.d4 * s3
    return 1 + 2 * A * c2 + A * A + B * B, A * A * (1 - c2 * c2)


def test_sextic_roots_are_where_the_curve_stops():
    """At a real root of S on the curve, the curve's velocity (dR/dt, dZ/dt)
    vanishes (a cusp); elsewhere dR/dt does not: checked by central
    differences of the arc formulas, not by the sextic's derivation."""
    rng = np.random.default_rng(9)
    seen = 0
    for p in list(PAPER_EXAMPLES) + [tuple(r) for r in rng.uniform(0.2, 2.5, (10, 3))]:
        m = Manipulator(*p)
        c = cusp_sextic(*p)
        for r in np.roots(c):
            if abs(r.imag) > 1e-9:
                continue
            t, h = r.real, 1e-6 * (1 + abs(r.real))
            Rp, Zp = _R_Z_along_curve(m, t + h)
            Rm, Zm = _R_Z_along_curve(m, t - h)
            scale = 1 + abs(Rp) + abs(Zp)
            assert abs(Rp - Rm) / (2 * h) < 1e-4 * scale, p
            assert abs(Zp - Zm) / (2 * h) < 1e-4 * scale, p
            seen += 1
        # away from the roots, the curve moves
        t = 0.5 * (np.sort(np.roots(c).real)[:2].sum())
        if np.min(np.abs(np.polyval(c, t))) > 1e-3 * np.abs(c).max():
            Rp, _ = _R_Z_along_curve(m, t + 1e-6)
            Rm, _ = _R_Z_along_curve(m, t - 1e-6)
            assert abs(Rp - Rm) > 1e-9
    assert seen >= 10
    assert cusp_sextic(np.ones(4), 1.0, 1.0).shape == (4, 7)


def test_count_cusps_validates():
    with pytest.raises(ValueError, match="d4 must be"):
        count_cusps(1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="r2 must be"):
        count_cusps(1.0, 1.0, np.nan)
    with pytest.raises(TypeError, match="d3 must be"):
        count_cusps("1", 1.0, 1.0)
    with pytest.raises(TypeError, match="m must be"):
        cusp_points((2.0, 1.5, 1.0))


# ---------------------------------------------------------------------------
# with an offset r3 != 0 (issue 14)
# ---------------------------------------------------------------------------
def _turns_by_contour(m, n=801, pad=0.3):
    """Cusps of ``m`` found without the sextic, the offset chart or ``H``.

    The singular set is traced as the zero contour of :func:`det_jacobian` on
    a grid of the (slightly enlarged) torus (contourpy), its points are pulled
    onto ``det J = 0`` by Newton steps along the finite-difference gradient,
    and mapped by :func:`fk` to ``(rho^2, z)`` (smooth also at ``rho = 0``).
    A cusp is where the image turns back (consecutive chords at more than
    120 degrees); the copies the enlarged grid sees near ``theta = +-pi`` are
    merged on the torus.
    """
    import contourpy

    th = np.linspace(-np.pi - pad, np.pi + pad, n)
    T2, T3 = np.meshgrid(th, th)
    lines = contourpy.contour_generator(th, th, m.det_jacobian(T2, T3)).lines(0.0)
    found = []
    for line in lines:
        if np.allclose(line[0], line[-1]):  # closed: look at the junction too
            line = np.vstack([line, line[1:2]])
        t2, t3 = line[:, 0].copy(), line[:, 1].copy()
        h = 1e-7
        for _ in range(3):
            f = m.det_jacobian(t2, t3)
            g2 = (m.det_jacobian(t2 + h, t3) - m.det_jacobian(t2 - h, t3)) / (2 * h)
            g3 = (m.det_jacobian(t2, t3 + h) - m.det_jacobian(t2, t3 - h)) / (2 * h)
            nn = g2 * g2 + g3 * g3
            t2, t3 = t2 - f * g2 / nn, t3 - f * g3 / nn
        p = m.fk(np.column_stack([0.0 * t2, t2, t3]))
        v = np.diff(np.column_stack([p[:, 0] ** 2 + p[:, 1] ** 2, p[:, 2]]), axis=0)
        speed = np.linalg.norm(v, axis=1)
        v = v / np.where(speed > 0, speed, 1.0)[:, None]
        back = np.sum(v[1:] * v[:-1], axis=1) < -0.5
        found += list(zip(t2[1:-1][back], t3[1:-1][back]))
    pts = (np.array(found).reshape(-1, 2) + np.pi) % (2 * np.pi) - np.pi
    step = 2 * (th[1] - th[0])
    kept = []
    for q in pts:
        if not any(np.all(np.abs((q - k + np.pi) % (2 * np.pi) - np.pi) < step) for k in kept):
            kept.append(q)
    return len(kept)


@pytest.mark.parametrize("part", split_draws(3, 12))
@pytest.mark.parametrize("r3", [0.05, 0.3, 1.0, -0.3, 3.0])
def test_count_cusps_r3_against_direct_search(r3, part):
    """Three of the twelve seeded draws per offset in the quick suite, the rest slow."""
    rng = np.random.default_rng(61)
    for p in rng.uniform(0.1, 2.5, (12, 3))[list(part)]:
        m = Manipulator(*p, r3=r3)
        assert _turns_by_contour(m) == count_cusps(*p, r3=r3), (p, r3)
        assert len(cusp_points(m)) == count_cusps(*p, r3=r3)


# found by scanning count_cusps on seeded samples; the counts are checked here
# by the direct search and the exact count, not copied
MANY_CUSPS = [((2.0274, 2.0939, 0.533), 0.3), ((1.5811, 1.5863, 0.1576), 0.3),
              ((0.8031, 0.7157, 0.3476), 1.0), ((0.4489, 0.4793, 0.3386), 1.0)]


@pytest.mark.parametrize("params,r3", MANY_CUSPS)
def test_more_than_four_cusps_with_an_offset(params, r3):
    """With r3 != 0 a manipulator can have more cusps than the paper's four."""
    n = int(count_cusps(*params, r3=r3))
    assert n > 4
    assert _turns_by_contour(Manipulator(*params, r3=r3)) == n
    assert _turns_by_contour(Manipulator(*params, r3=-r3)) == n
    assert _exact_cusp_count(params, r3) == n
    assert count_cusps(*params) <= 4


def test_direct_search_symmetric_in_r3():
    """r3 -> -r3 changes the joint-space picture but not the number of cusps
    (found by the direct search, which sees the sign of r3 through fk)."""
    rng = np.random.default_rng(62)
    for p in rng.uniform(0.2, 2.2, (6, 3)):
        r3 = float(rng.uniform(0.05, 1.5))
        a = _turns_by_contour(Manipulator(*p, r3=r3))
        b = _turns_by_contour(Manipulator(*p, r3=-r3))
        assert a == b == count_cusps(*p, r3=r3) == count_cusps(*p, r3=-r3), (p, r3)


def _exact_cusp_count(params, r3):
    """Twice the number of real roots of S with H > 0, in exact arithmetic.

    The parameters are taken as the rationals of their decimal strings; the
    real roots of the sextic are isolated exactly (sympy), each interval is
    bisected until ``H`` has no root in it (exact Sturm count), then the sign
    of ``H`` is read at a rational point.  The sextic and ``H`` are built
    here from their closed forms over ``QQ``, independently of the float code.
    """
    import sympy as sp

    d3, d4, r2, q3 = (sp.Rational(str(v)) for v in (*params, r3))
    t = sp.Symbol("t")
    r22 = r2 * r2
    S = sp.Poly(
        r2 * (d4 * (r22 + 1) - d3) * t**6 + 6 * d3 * d4 * r22 * t**5
        + (12 * d3**2 * d4 * r2 - 3 * d3 * r2 - 3 * d4 * r2**3 - 3 * d4 * r2) * t**4
        + (8 * d3**3 * d4 - 12 * d3 * d4 * r22 - 8 * d3 * d4) * t**3
        + (-12 * d3**2 * d4 * r2 - 3 * d3 * r2 + 3 * d4 * r2**3 + 3 * d4 * r2) * t**2
        + 6 * d3 * d4 * r22 * t - r2 * (d3 + d4 * r22 + d4), t)
    # (1 + t^2)^4 (W^2 D^2 - A^2 s3^2) with A, D, s3 rational in t
    c3, s3 = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
    A, D = d3 + d4 * c3, d3 * s3 - r2 * c3
    H = sp.Poly(sp.cancel(((A**2 + q3**2) * D**2 - A**2 * s3**2) * (1 + t**2) ** 4), t)
    n = 0
    for (a, b), _mult in S.intervals():
        a, b = sp.Rational(a), sp.Rational(b)
        while H.count_roots(a, b) > 0:
            mid = (a + b) / 2
            if S.eval(mid) == 0:
                a = b = mid
                break
            if S.count_roots(a, mid) > 0:
                b = mid
            else:
                a = mid
        if H.eval((a + b) / 2) > 0:
            n += 1
    return 2 * n


def test_count_cusps_r3_against_exact_count():
    rng = np.random.default_rng(63)
    params = np.round(rng.uniform(0.1, 2.5, (10, 3)), 3)
    r3s = np.round(rng.uniform(-1.5, 1.5, 10), 3)
    for p, r3 in zip(params, r3s):
        assert count_cusps(*p, r3=r3) == _exact_cusp_count(tuple(p), r3), (p, r3)


def test_count_cusps_r3_vectorized_equals_scalar_and_is_even():
    rng = np.random.default_rng(64)
    p = rng.uniform(0.05, 3, (400, 3))
    r3 = rng.uniform(-2, 2, 400)
    vec = count_cusps(p[:, 0], p[:, 1], p[:, 2], r3)
    assert vec[:50].tolist() == [int(count_cusps(*row, r3=s)) for row, s in zip(p[:50], r3[:50])]
    assert vec[:50].tolist() == [len(cusp_points(Manipulator(*row, r3=s)))
                                 for row, s in zip(p[:50], r3[:50])]
    assert np.all(vec % 2 == 0) and np.all(vec <= 12)  # two per real root of a sextic
    # broadcasting over r3 alone, and r3 = 0 entries take the paper's path
    assert count_cusps(2.0, 1.5, 1.0, np.zeros((2, 3))).shape == (2, 3)
    mixed = count_cusps(p[:, 0], p[:, 1], p[:, 2], np.where(np.arange(400) % 2, r3, 0.0))
    assert mixed[::2].tolist() == count_cusps(p[::2, 0], p[::2, 1], p[::2, 2]).tolist()
    assert mixed[1::2].tolist() == vec[1::2].tolist()


def test_count_cusps_r3_tends_to_the_paper_count():
    """A tiny offset does not change the count away from the surfaces: the
    r3 path (roots of H) meets the r3 = 0 path (the |cos theta2| < 1 bounds)."""
    rng = np.random.default_rng(65)
    p = rng.uniform(0.1, 2.5, (3000, 3))
    base = count_cusps(p[:, 0], p[:, 1], p[:, 2])
    tiny = count_cusps(p[:, 0], p[:, 1], p[:, 2], 1e-7)
    assert np.mean(tiny == base) > 0.999
    # an offset only adds admissible roots: the count never decreases with |r3|
    prev = base
    for r3 in (0.05, 0.3, 1.0, 3.0):
        cur = count_cusps(p[:, 0], p[:, 1], p[:, 2], r3)
        assert np.all(cur >= prev), r3
        prev = cur


def test_cusp_points_r3_are_triple_roots_and_singular():
    rng = np.random.default_rng(66)
    seen = 0
    for p, r3 in [(q, r) for q, r in MANY_CUSPS] + [
            (tuple(q), float(r)) for q, r in zip(rng.uniform(0.1, 2.5, (20, 3)),
                                                  rng.uniform(-1.5, 1.5, 20))]:
        m = Manipulator(*p, r3=r3)
        cp = cusp_points(m)
        for (rho, z), th in zip(cp.points, cp.theta):
            co = m.quartic_coefficients(rho * rho + z * z, z * z)
            t = np.tan(th[2] / 2)
            for k in range(3):
                scale = np.abs(co).max() * (1 + abs(t)) ** (4 - k)
                assert abs(np.polyval(np.polyder(co, k), t)) <= 1e-7 * scale, (p, r3)
            x, y, zz = m.fk(th)
            assert_allclose([np.hypot(x, y), zz], [rho, z], atol=1e-9)
            assert abs(m.det_jacobian(th[1], th[2])) < 1e-8
            seen += 1
        mirrored = cp.points * np.array([1, -1])  # z -> -z survives the offset
        order = np.lexsort((mirrored[:, 0], mirrored[:, 1]))
        assert_allclose(mirrored[order], cp.points, atol=1e-9)
        # -r3: the same section points, other configurations
        other = cusp_points(Manipulator(*p, r3=-r3))
        assert_allclose(other.points, cp.points, atol=1e-9)
    assert seen >= 40


def test_count_cusps_r3_validates():
    with pytest.raises(ValueError, match="r3 must be"):
        count_cusps(1.0, 1.0, 1.0, np.nan)
    with pytest.raises(ValueError, match="r3 must be"):
        count_cusps(1.0, 1.0, 1.0, [0.0, np.inf])
    with pytest.raises(TypeError, match="r3 must be"):
        count_cusps(1.0, 1.0, 1.0, "0.1")
    with pytest.raises(ValueError, match="must broadcast"):
        count_cusps(np.ones(3), 1.0, 1.0, np.ones(2))
    assert count_cusps(2.0, 1.5, 1.0, -0.0) == count_cusps(2.0, 1.5, 1.0)


_length = st.floats(0.05, 3.0)


@settings(max_examples=60, deadline=None)
@given(_length, _length, _length, st.floats(-2.0, 2.0), st.floats(0.0, 2.0))
def test_count_cusps_r3_invariants(d3, d4, r2, r3, more):
    """Even, at most 12, the same for -r3, never smaller for a larger |r3|,
    and the same as the number of cusp points built."""
    n = int(count_cusps(d3, d4, r2, r3))
    assert n % 2 == 0 and 0 <= n <= 12
    assert count_cusps(d3, d4, r2, -r3) == n
    bigger = abs(r3) + more
    assert count_cusps(d3, d4, r2, bigger) >= n or abs(more) < 1e-9
    if r3 != 0.0:
        assert len(cusp_points(Manipulator(d3, d4, r2, r3))) == n
