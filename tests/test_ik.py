import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, ik, n_ik
from cuspidal.ik import count_real_roots, lift_theta2, section_ik

lengths = st.floats(0.05, 3.0)
angles = st.floats(-math.pi, math.pi)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, angles, angles, angles)
def test_ik_round_trip(d3, d4, r2, t1, t2, t3):
    m = Manipulator(d3, d4, r2)
    th = np.array([t1, t2, t3])
    p = m.fk(th)
    assume(abs(m.d3 + m.d4 * math.cos(t3)) > 1e-6)  # not on an F1 line
    sols = ik(m, p)
    assert 1 <= len(sols) <= 4
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # the configuration we started from is among the solutions
    d = np.abs((sols - th + np.pi) % (2 * np.pi) - np.pi).max(axis=1)
    assert d.min() < 1e-5 or abs(m.det_jacobian(t2, t3)) < 1e-6


def test_ik_special_points():
    m = Manipulator(2, 1.5, 1)
    # theta3 = pi: t = tan(theta3/2) is infinite
    p = m.fk([0.2, 0.4, np.pi])
    sols = ik(m, p)
    assert np.any(np.isclose(np.abs(sols[:, 2]), np.pi))
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # z = 0
    p = m.fk([0.1, 0.0, 0.7])
    assert abs(p[2]) < 1e-15
    sols = ik(m, p)
    assert len(sols) >= 2
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # outside the workspace
    assert ik(m, [10.0, 0.0, 0.0]).shape == (0, 3)
    assert ik(m, [0.0, 0.0, 50.0]).shape == (0, 3)


def test_ik_point_on_z_axis():
    # d3 = 1, r2 = 1, d4 = sqrt(2): theta3 = -3pi/4 gives B = 0, A = 0 ... pick a
    # manipulator that reaches the z axis: B = 0 and 1 + A c2 = 0
    m = Manipulator(2.0, 1.5, 1.0)
    th3 = -math.asin(1.0 / 1.5)  # B = 0
    A = 2.0 + 1.5 * math.cos(th3)
    th2 = math.acos(-1.0 / A)
    p = m.fk([0.0, th2, th3])
    assert np.hypot(p[0], p[1]) < 1e-12
    sols = ik(m, p)
    assert len(sols) >= 1
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)


def test_ik_rejects_bad_points():
    m = Manipulator(1, 1, 1)
    with pytest.raises(ValueError, match="point"):
        ik(m, [1.0, 2.0])
    with pytest.raises(ValueError, match="finite"):
        ik(m, [np.nan, 0.0, 0.0])


def test_n_ik_vectorized_and_matches_ik():
    m = Manipulator(2, 1.5, 1)
    rng = np.random.default_rng(3)
    rho = rng.uniform(0, 5, 200)
    z = rng.uniform(-4, 4, 200)
    counts = n_ik(m, rho, z)
    direct = [len(ik(m, [r, 0.0, zz])) for r, zz in zip(rho, z)]
    assert counts.tolist() == direct
    grid = n_ik(m, *np.meshgrid(np.linspace(0, 5, 7), np.linspace(-4, 4, 9)))
    assert grid.shape == (9, 7)


def test_ik_and_n_ik_validate_arguments():
    m = Manipulator(1, 1, 1)
    with pytest.raises(TypeError, match="m must be a cuspidal.Manipulator"):
        ik((1, 1, 1), [1.0, 0.0, 0.0])
    with pytest.raises(TypeError, match="m must be"):
        n_ik("m", 1.0, 0.0)
    with pytest.raises(TypeError, match="point"):
        ik(m, [1.0, 0.0, 1j])
    with pytest.raises(TypeError, match="point"):
        ik(m, [True, 0.0, 0.0])
    with pytest.raises(TypeError, match="point"):
        ik(m, "abc")
    with pytest.raises(TypeError, match="rho"):
        n_ik(m, "1.0", 0.0)
    with pytest.raises(ValueError, match="z must be"):
        n_ik(m, 1.0, np.inf)
    with pytest.raises(ValueError, match="broadcast"):
        n_ik(m, [1.0, 2.0], [0.0, 1.0, 2.0])


def test_count_real_roots_against_known_roots():
    # (t - 1)(t + 2)(t^2 + 1): two real roots; (t - 1)^2 (t - 3)(t + 4): four
    c1 = np.polynomial.polynomial.polyfromroots([1, -2, 1j, -1j]).real[::-1]
    c2 = np.polynomial.polynomial.polyfromroots([1, 1.5, 3, -4]).real[::-1]
    assert count_real_roots(np.array([c1, c2])).tolist() == [2, 4]
    # a vanishing leading coefficient is one root at infinity: 1 + the cubic's
    c3 = np.concatenate([[0.0], np.polynomial.polynomial.polyfromroots([2, 1j, -1j]).real[::-1]])
    assert count_real_roots(c3[None]).tolist() == [2]


def test_lift_reaches_the_point():
    """theta2 from the lift, theta1 from the azimuth: fk gives the point back."""
    m = Manipulator(1.3, 0.8, 0.4)
    rng = np.random.default_rng(11)
    th = rng.uniform(-np.pi, np.pi, (50, 3))
    p = m.fk(th)
    R = np.sum(p * p, axis=1)
    th2, A, B = lift_theta2(m, th[:, 2], R, p[:, 2])
    assert_allclose(np.cos(th2), np.cos(th[:, 1]), atol=1e-9)
    assert_allclose(np.sin(th2), np.sin(th[:, 1]), atol=1e-9)


def test_section_ik_agrees_with_ik():
    m = Manipulator(2, 1.5, 1)
    rng = np.random.default_rng(5)
    rho, z = rng.uniform(0.5, 4, 40), rng.uniform(-3, 3, 40)
    sols = section_ik(m, rho, z)
    for k in range(40):
        got = sols[k][np.all(np.isfinite(sols[k]), axis=1)]
        want = ik(m, [rho[k], 0.0, z[k]])
        assert len(got) == len(want)
        if len(got):
            assert_allclose(m.fk(got), np.tile([rho[k], 0.0, z[k]], (len(got), 1)), atol=1e-9)


@pytest.mark.parametrize("delta", [1e-5, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12])
def test_near_the_singular_curves_ik_and_n_ik_agree_with_an_mpmath_count(delta):
    """Section points reached by a configuration ``delta`` (in theta3) off an F2
    curve have two solutions about ``2 delta`` apart (or none, by rounding, when
    the point falls outside the fold): ``ik`` and ``n_ik`` agree with each other
    and with an independent 60-digit count from the forward kinematics
    (``tests._brute.mp_count_ik``), and no near-coincident pair is merged."""
    from cuspidal.singularities import f2_theta3

    from ._brute import mp_count_ik

    rng = np.random.default_rng(int(-np.log10(delta)))
    for _ in range(25):
        m = Manipulator(*rng.uniform(0.2, 3.0, 3))
        t2 = rng.uniform(-np.pi, np.pi)
        t3 = f2_theta3(m, t2, int(rng.integers(2))) + rng.choice((-1.0, 1.0)) * delta
        x, y, z = m.fk(np.array([rng.uniform(-np.pi, np.pi), t2, t3]))
        rho = float(np.hypot(x, y))
        sols = ik(m, [rho, 0.0, z])
        want = mp_count_ik(m, rho, z)
        assert len(sols) == int(n_ik(m, rho, z)) == want, (m, rho, z)
        if len(sols):
            assert_allclose(m.fk(sols), np.tile([rho, 0.0, z], (len(sols), 1)), atol=1e-9)
