import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, ik, n_ik
from cuspidal.model.ik import lift_theta2, section_ik
from cuspidal.model.quartic_roots import count_real_roots

from ._grid import split_draws

lengths = st.floats(0.05, 3.0)
angles = st.floats(-math.pi, math.pi)


def _round_trip(d3, d4, r2, t1, t2, t3):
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


@settings(max_examples=100, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, angles, angles, angles)
def test_ik_round_trip(d3, d4, r2, t1, t2, t3):
    _round_trip(d3, d4, r2, t1, t2, t3)


@pytest.mark.slow
@settings(max_examples=300, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, angles, angles, angles)
def test_ik_round_trip_more_examples(d3, d4, r2, t1, t2, t3):
    _round_trip(d3, d4, r2, t1, t2, t3)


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


# --- the offset r3 != 0 ------------------------------------------------------

from cuspidal.model.dh import mdh_transform  # noqa: E402
from cuspidal.model.ik import exact_n_ik  # noqa: E402

offsets = st.floats(-2.0, 2.0).filter(lambda v: abs(v) > 1e-3)


def _mdh_fk(m, th):
    """An independent FK: the product of the modified-DH matrices (with r3)."""
    T = (mdh_transform(0.0, 0.0, th[0], 0.0) @ mdh_transform(-math.pi / 2, 1.0, th[1], m.r2)
         @ mdh_transform(math.pi / 2, m.d3, th[2], m.r3))
    return (T @ np.array([m.d4, 0.0, 0.0, 1.0]))[:3]


def _round_trip_with_r3(d3, d4, r2, r3, t1, t2, t3):
    m = Manipulator(d3, d4, r2, r3=r3)
    th = np.array([t1, t2, t3])
    p = _mdh_fk(m, th)
    sols = ik(m, p)
    assert 1 <= len(sols) <= 4
    assert_allclose(np.array([_mdh_fk(m, s) for s in sols]), np.broadcast_to(p, sols.shape),
                    atol=1e-9)
    d = np.abs((sols - th + np.pi) % (2 * np.pi) - np.pi).max(axis=1)
    assert d.min() < 1e-5 or abs(m.det_jacobian(t2, t3)) < 1e-6
    # one solution per theta3: the lift of theta2 is unique when r3 != 0
    th2, _, _ = lift_theta2(m, t3, float(p @ p), p[2])
    assert abs(np.angle(np.exp(1j * (th2 - t2)))) < 1e-8


@settings(max_examples=100, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, offsets, angles, angles, angles)
def test_ik_round_trip_with_r3(d3, d4, r2, r3, t1, t2, t3):
    _round_trip_with_r3(d3, d4, r2, r3, t1, t2, t3)


@pytest.mark.slow
@settings(max_examples=300, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, offsets, angles, angles, angles)
def test_ik_round_trip_with_r3_more_examples(d3, d4, r2, r3, t1, t2, t3):
    _round_trip_with_r3(d3, d4, r2, r3, t1, t2, t3)


def test_n_ik_with_r3_matches_the_number_of_ik_solutions():
    rng = np.random.default_rng(21)
    for _ in range(10):
        m = Manipulator(*rng.uniform(0.2, 2.5, 3), r3=rng.choice([-1, 1]) * rng.uniform(0.02, 1.5))
        th = rng.uniform(-np.pi, np.pi, (60, 3))
        p = m.fk(th)
        rho, z = np.hypot(p[:, 0], p[:, 1]), p[:, 2]
        keep = np.abs(m.det_jacobian(th[:, 1], th[:, 2])) > 1e-3
        counts = n_ik(m, rho[keep], z[keep])
        assert np.array_equal(counts, [len(ik(m, q)) for q in p[keep]])
        assert np.array_equal(counts, exact_n_ik(m, rho[keep], z[keep]))
        assert np.all((counts >= 1) & (counts <= 4))
        # section_ik: the same solutions, as rows
        sec = section_ik(m, rho[keep], z[keep])
        assert np.array_equal(np.sum(np.all(np.isfinite(sec), axis=-1), axis=1), counts)


def test_n_ik_with_r3_is_the_paper_quartic_at_shifted_points():
    """Independent route: quartic(r3; R, Z) = quartic(r3 = 0; R - r3^2, Z - r3^2)."""
    rng = np.random.default_rng(22)
    m = Manipulator(0.75, 0.85, 0.52, r3=0.4)
    m0 = Manipulator(0.75, 0.85, 0.52)
    rho, z = rng.uniform(0, 3, 2000), rng.uniform(-2, 2, 2000)
    R, Z = rho**2 + z**2, z**2
    co0 = m0.quartic_coefficients(R - 0.16, Z - 0.16)
    assert_allclose(m.quartic_coefficients(R, Z), co0, atol=1e-12)
    assert np.array_equal(n_ik(m, rho, z), count_real_roots(co0))


def test_n_ik_with_r3_is_even_in_r3_and_in_z():
    rng = np.random.default_rng(23)
    rho, z = rng.uniform(0, 4, 3000), rng.uniform(-3, 3, 3000)
    a, b = Manipulator(1.2, 0.9, 0.6, r3=0.7), Manipulator(1.2, 0.9, 0.6, r3=-0.7)
    assert np.array_equal(n_ik(a, rho, z), n_ik(b, rho, z))
    assert np.array_equal(n_ik(a, rho, z), n_ik(a, rho, -z))


def test_points_outside_the_workspace_with_r3_have_no_solution():
    m = Manipulator(2, 1.5, 1, r3=0.5)
    assert ik(m, [20.0, 0.0, 0.0]).shape == (0, 3)
    assert ik(m, [0.0, 0.0, 1e200]).shape == (0, 3)
    assert n_ik(m, [20.0, 1e200, 0.0], [0.0, 0.0, 4.5]).tolist() == [0, 0, 0]
    # beyond the reach of the r3 = 0 bound but reachable with r3: counted
    m = Manipulator(1, 1, 1, r3=2.0)
    p = m.fk([0.0, math.atan2(2.0, 2.0), 0.0])  # W = sqrt(8), psi = 0: the farthest point
    R0 = (1 + 1 + 1) ** 2 + (1 + 1) ** 2
    assert p @ p > R0
    assert n_ik(m, np.hypot(p[0], p[1]) * (1 - 1e-9), p[2]) >= 1
    assert len(ik(m, p * (1 - 1e-9))) >= 1


def test_ik_with_r3_special_points():
    m = Manipulator(2, 1.5, 1, r3=0.3)
    p = m.fk([0.2, 0.4, np.pi])  # theta3 = pi: t = inf
    sols = ik(m, p)
    assert np.any(np.isclose(np.abs(sols[:, 2]), np.pi))
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # A = 0 (a line of the paper's family): an ordinary configuration now
    m = Manipulator(0.5, 1.0, 0.7, r3=0.3)
    th = np.array([0.3, -0.8, math.acos(-0.5)])
    sols = ik(m, m.fk(th))
    assert np.min(np.abs((sols - th + np.pi) % (2 * np.pi) - np.pi).max(axis=1)) < 1e-9


def test_r3_zero_ik_functions_are_unchanged():
    m, m0 = Manipulator(0.75, 0.85, 0.52, r3=0.0), Manipulator(0.75, 0.85, 0.52)
    rng = np.random.default_rng(24)
    rho, z = rng.uniform(0, 3, 500), rng.uniform(-2, 2, 500)
    assert np.array_equal(n_ik(m, rho, z), n_ik(m0, rho, z))
    assert np.array_equal(exact_n_ik(m, rho[:20], z[:20]), exact_n_ik(m0, rho[:20], z[:20]))
    assert np.array_equal(section_ik(m, rho, z), section_ik(m0, rho, z), equal_nan=True)
    p = np.array([1.0, 0.5, 0.3])
    assert np.array_equal(ik(m, p), ik(m0, p))


def test_ik_with_r3_validates_arguments():
    m = Manipulator(2, 1.5, 1, r3=0.3)
    with pytest.raises(ValueError, match="point"):
        ik(m, [1.0, 2.0])
    with pytest.raises(ValueError, match="point"):
        ik(m, [1.0, float("nan"), 0.0])
    with pytest.raises(TypeError, match="rho"):
        n_ik(m, "1", 0.0)
    with pytest.raises(ValueError, match="broadcast"):
        n_ik(m, [1.0, 2.0], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="z"):
        exact_n_ik(m, 1.0, float("inf"))


@pytest.mark.parametrize("part", split_draws(8, 25))
@pytest.mark.parametrize("delta", [1e-5, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12])
def test_near_the_singular_curves_ik_and_n_ik_agree_with_an_mpmath_count(delta, part):
    """Section points reached by a configuration ``delta`` (in theta3) off an F2
    curve have two solutions about ``2 delta`` apart (or none, by rounding, when
    the point falls outside the fold): ``ik`` and ``n_ik`` agree with each other
    and with an independent 60-digit count from the forward kinematics
    (``tests._brute.mp_count_ik``), and no near-coincident pair is merged."""
    from cuspidal.singular.family import f2_theta3

    from ._brute import mp_count_ik

    rng = np.random.default_rng(int(-np.log10(delta)))
    for k in range(25):  # the draws with index in part are checked (8 quick, 17 slow)
        m = Manipulator(*rng.uniform(0.2, 3.0, 3))
        t2 = rng.uniform(-np.pi, np.pi)
        t3 = f2_theta3(m, t2, int(rng.integers(2))) + rng.choice((-1.0, 1.0)) * delta
        x, y, z = m.fk(np.array([rng.uniform(-np.pi, np.pi), t2, t3]))
        if k not in part:
            continue
        rho = float(np.hypot(x, y))
        sols = ik(m, [rho, 0.0, z])
        want = mp_count_ik(m, rho, z)
        assert len(sols) == int(n_ik(m, rho, z)) == want, (m, rho, z)
        if len(sols):
            assert_allclose(m.fk(sols), np.tile([rho, 0.0, z], (len(sols), 1)), atol=1e-9)


def _offset_singular_configuration(m, rng):
    """A configuration ``(theta2, theta3)`` on the singular set of ``m`` (any ``r3``;
    off the F1 lines ``A = 0`` when ``r3 = 0``),
    solved here from ``det J = d4 [A s3 + (A c2 + r3 s2) D] = 0`` (``D = d3 s3 -
    r2 c3``): ``W cos(theta2 - phi) = -A s3 / D`` with ``W = hypot(A, r3)``,
    ``phi = atan2(r3, A)``, at a ``theta3`` drawn where it has a solution."""
    while True:
        t3 = rng.uniform(-np.pi, np.pi)
        A, D = m.d3 + m.d4 * math.cos(t3), m.d3 * math.sin(t3) - m.r2 * math.cos(t3)
        W = math.hypot(A, m.r3)
        g = -A * math.sin(t3) / (W * D)
        if abs(g) < 1 - 1e-3:
            return math.atan2(m.r3, A) + rng.choice((-1.0, 1.0)) * math.acos(g), t3


#: The two models of the singular set, drawn side by side: the paper's family
#: (r3 = 0, det J = d4 F1 F2) and the offset family (r3 != 0).
MODELS = {
    "r3=0": lambda rng: Manipulator(*rng.uniform(0.2, 3.0, 3)),
    "r3!=0": lambda rng: Manipulator(*rng.uniform(0.2, 3.0, 3),
                                     r3=rng.choice((-1.0, 1.0)) * rng.uniform(0.02, 1.5)),
}


@pytest.mark.parametrize("model", sorted(MODELS))
@pytest.mark.parametrize("delta", [pytest.param(1e-6, marks=pytest.mark.slow), 1e-7,
                                   pytest.param(1e-8, marks=pytest.mark.slow),
                                   pytest.param(1e-9, marks=pytest.mark.slow), 1e-10])
def test_near_the_singular_curves_ik_section_ik_and_n_ik_agree_with_an_mpmath_count(model, delta):
    """For both models: section points reached by a configuration ``delta`` (in
    theta3) off the singular set have two nearly coincident solutions (or none
    of the pair, on the other side of the fold); ``ik``, ``n_ik`` and the
    batched ``section_ik`` agree with each other and with the 60-digit count
    from the forward kinematics (``tests._brute.mp_count_ik``), and no pair is
    merged.  (Before ``section_ik`` took the rule of ``n_ik`` at r3 = 0, it
    disagreed at 98 of 300 such points.)"""
    from ._brute import mp_count_ik

    rng = np.random.default_rng(100 + int(-np.log10(delta)))
    for _ in range(25):
        m = MODELS[model](rng)
        t2, t3 = _offset_singular_configuration(m, rng)
        assert abs(m.det_jacobian(t2, t3)) < 1e-9
        t3 += rng.choice((-1.0, 1.0)) * delta
        x, y, z = m.fk(np.array([rng.uniform(-np.pi, np.pi), t2, t3]))
        rho = float(np.hypot(x, y))
        sols = ik(m, [rho, 0.0, z])
        want = mp_count_ik(m, rho, z)
        assert len(sols) == int(n_ik(m, rho, z)) == want, (m, rho, z)
        sec = section_ik(m, rho, z)[0]
        assert int(np.sum(np.all(np.isfinite(sec), axis=-1))) == want
        if len(sols):
            assert_allclose(m.fk(sols), np.tile([rho, 0.0, z], (len(sols), 1)), atol=1e-9)
            assert_allclose(m.fk(sec[:len(sols)]), np.tile([rho, 0.0, z], (len(sols), 1)), atol=1e-9)


def test_mp_count_ik_with_r3_against_the_mesh_count():
    """The oracle itself: its count with r3 equals the FK mesh count of generic points."""
    from ._brute import mp_count_ik, preimage_count

    m = Manipulator(1.2, 0.9, 0.6, r3=0.7)
    rng = np.random.default_rng(31)
    th = rng.uniform(-np.pi, np.pi, (12, 3))
    th = th[np.abs(m.det_jacobian(th[:, 1], th[:, 2])) > 0.05]
    p = m.fk(th)
    pts = np.column_stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]])
    want = preimage_count(m, pts, n=800).tolist()
    assert [mp_count_ik(m, r, z) for r, z in pts] == want
