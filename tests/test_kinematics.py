import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.model.dh import mdh_transform

lengths = st.floats(0.05, 3.0)
angles = st.floats(-math.pi, math.pi)


def mdh_fk(m, th):
    T = (
        mdh_transform(0.0, 0.0, th[0], 0.0)
        @ mdh_transform(-math.pi / 2, 1.0, th[1], m.r2)
        @ mdh_transform(math.pi / 2, m.d3, th[2], 0.0)
    )
    return (T @ np.array([m.d4, 0.0, 0.0, 1.0]))[:3]


@settings(max_examples=200, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, angles, angles, angles)
def test_fk_matches_product_of_mdh_matrices(d3, d4, r2, t1, t2, t3):
    m = Manipulator(d3, d4, r2)
    assert_allclose(m.fk([t1, t2, t3]), mdh_fk(m, (t1, t2, t3)), atol=1e-12)


def test_fk_vectorized_shapes():
    m = Manipulator(2, 1.5, 1)
    th = np.random.default_rng(0).uniform(-np.pi, np.pi, (4, 5, 3))
    p = m.fk(th)
    assert p.shape == (4, 5, 3)
    assert_allclose(p[2, 3], m.fk(th[2, 3]))


@settings(max_examples=100, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, angles, angles, angles)
def test_jacobian_against_finite_differences(d3, d4, r2, t1, t2, t3):
    m = Manipulator(d3, d4, r2)
    th = np.array([t1, t2, t3])
    h = 1e-6
    num = np.stack([(m.fk(th + h * e) - m.fk(th - h * e)) / (2 * h) for e in np.eye(3)], axis=-1)
    assert_allclose(m.jacobian(th), num, atol=1e-7)


def test_det_jacobian_factorised_form_equals_determinant():
    rng = np.random.default_rng(1)
    for _ in range(20):
        m = Manipulator(*rng.uniform(0.05, 3, 3))
        th = rng.uniform(-np.pi, np.pi, (50, 3))
        assert_allclose(
            np.linalg.det(m.jacobian(th)), m.det_jacobian(th[:, 1], th[:, 2]), atol=1e-10
        )


def test_quartic_vanishes_at_tan_half_theta3():
    rng = np.random.default_rng(2)
    for _ in range(20):
        m = Manipulator(*rng.uniform(0.05, 3, 3))
        th = rng.uniform(-3, 3, (30, 3))
        p = m.fk(th)
        co = m.quartic_coefficients((p**2).sum(-1), p[:, 2] ** 2)
        t = np.tan(th[:, 2] / 2)
        val = np.array([np.polyval(c, ti) for c, ti in zip(co, t)])
        scale = np.abs(co).max(-1) * (1 + np.abs(t)) ** 4
        assert np.all(np.abs(val) <= 1e-10 * scale)


def test_z_symmetry_of_the_section():
    m = Manipulator(1.36, 0.75, 0.35)
    th = np.array([0.3, 0.8, -1.2])
    p = m.fk(th)
    q = m.fk(th * np.array([1, -1, 1]))
    assert_allclose(np.hypot(p[0], p[1]), np.hypot(q[0], q[1]))
    assert_allclose(p[2], -q[2])


@pytest.mark.parametrize("name", ["d3", "d4", "r2"])
@pytest.mark.parametrize(
    "bad", [0, -1.0, float("nan"), float("inf"), -float("inf"), True, "1.0", None, 1j]
)
def test_bad_lengths_raise_naming_the_parameter(name, bad):
    kw = {"d3": 1.0, "d4": 1.0, "r2": 1.0, name: bad}
    with pytest.raises(ValueError, match=rf"{name} must be a finite real number > 0"):
        Manipulator(**kw)


def test_manipulator_is_frozen_and_accepts_numpy_scalars():
    m = Manipulator(np.float32(2), np.int64(1), 1.5)
    assert m.params == (2.0, 1.0, 1.5)
    with pytest.raises(AttributeError):
        m.d3 = 3.0


# --- the offset r3 != 0 ------------------------------------------------------

offsets = st.floats(-2.0, 2.0).filter(lambda v: abs(v) > 1e-3)


def mdh_fk_r3(m, th):
    """The end point by the product of the modified-DH matrices, with the offset r3."""
    T = (
        mdh_transform(0.0, 0.0, th[0], 0.0)
        @ mdh_transform(-math.pi / 2, 1.0, th[1], m.r2)
        @ mdh_transform(math.pi / 2, m.d3, th[2], m.r3)
    )
    return (T @ np.array([m.d4, 0.0, 0.0, 1.0]))[:3]


@settings(max_examples=200, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, offsets, angles, angles, angles)
def test_fk_with_r3_matches_product_of_mdh_matrices(d3, d4, r2, r3, t1, t2, t3):
    m = Manipulator(d3, d4, r2, r3=r3)
    assert_allclose(m.fk([t1, t2, t3]), mdh_fk_r3(m, (t1, t2, t3)), atol=1e-12)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, offsets, angles, angles, angles)
def test_jacobian_with_r3_against_finite_differences(d3, d4, r2, r3, t1, t2, t3):
    m = Manipulator(d3, d4, r2, r3=r3)
    th = np.array([t1, t2, t3])
    h = 1e-6
    num = np.stack([(mdh_fk_r3(m, th + h * e) - mdh_fk_r3(m, th - h * e)) / (2 * h)
                    for e in np.eye(3)], axis=-1)
    assert_allclose(m.jacobian(th), num, atol=1e-7)


def test_det_jacobian_with_r3_equals_numpy_determinant():
    rng = np.random.default_rng(11)
    for _ in range(20):
        m = Manipulator(*rng.uniform(0.05, 3, 3), r3=rng.uniform(-2, 2))
        th = rng.uniform(-np.pi, np.pi, (50, 3))
        assert_allclose(np.linalg.det(m.jacobian(th)), m.det_jacobian(th[:, 1], th[:, 2]),
                        atol=1e-10)


def test_quartic_with_r3_vanishes_at_tan_half_theta3():
    rng = np.random.default_rng(12)
    for _ in range(20):
        m = Manipulator(*rng.uniform(0.05, 3, 3), r3=rng.uniform(-2, 2))
        th = rng.uniform(-3, 3, (30, 3))
        p = np.array([mdh_fk_r3(m, t) for t in th])
        co = m.quartic_coefficients((p**2).sum(-1), p[:, 2] ** 2)
        t = np.tan(th[:, 2] / 2)
        val = np.array([np.polyval(c, ti) for c, ti in zip(co, t)])
        scale = np.abs(co).max(-1) * (1 + np.abs(t)) ** 4
        assert np.all(np.abs(val) <= 1e-10 * scale)


def test_z_symmetry_with_r3():
    # theta2 -> 2 phi(theta3) - theta2, phi = atan2(r3, A), maps z to -z and keeps rho
    m = Manipulator(1.36, 0.75, 0.35, r3=0.4)
    th = np.array([0.3, 0.8, -1.2])
    phi = math.atan2(m.r3, m.d3 + m.d4 * math.cos(th[2]))
    p = m.fk(th)
    q = m.fk([th[0], 2 * phi - th[1], th[2]])
    assert_allclose(np.hypot(p[0], p[1]), np.hypot(q[0], q[1]))
    assert_allclose(p[2], -q[2])
    assert_allclose(m.det_jacobian(th[1], th[2]), m.det_jacobian(2 * phi - th[1], th[2]), atol=1e-12)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf"), True, False, "0.1",
                                 None, 1j, np.bool_(True)])
def test_bad_r3_raises_naming_r3(bad):
    with pytest.raises(ValueError, match=r"r3 must be a finite real number"):
        Manipulator(1.0, 1.0, 1.0, r3=bad)


def test_r3_negative_zero_is_zero_and_repr():
    m = Manipulator(2, 1.5, 1, r3=-0.0)
    assert m.r3 == 0.0 and math.copysign(1.0, m.r3) == 1.0
    assert repr(m) == "Manipulator(d3=2.0, d4=1.5, r2=1.0)"
    assert m == Manipulator(2, 1.5, 1)
    assert repr(Manipulator(2, 1.5, 1, r3=-0.5)) == "Manipulator(d3=2.0, d4=1.5, r2=1.0, r3=-0.5)"
    assert Manipulator(2, 1.5, 1, r3=np.float32(0.5)).params4 == (2.0, 1.5, 1.0, 0.5)


def test_r3_zero_gives_exactly_the_paper_expressions():
    rng = np.random.default_rng(13)
    th = rng.uniform(-np.pi, np.pi, (40, 3))
    m, m0 = Manipulator(0.7, 1.3, 0.4, r3=0.0), Manipulator(0.7, 1.3, 0.4)
    assert np.array_equal(m.fk(th), m0.fk(th))
    assert np.array_equal(m.jacobian(th), m0.jacobian(th))
    assert np.array_equal(m.det_jacobian(th[:, 1], th[:, 2]), m0.det_jacobian(th[:, 1], th[:, 2]))
    assert np.array_equal(m.quartic_coefficients(3.0, 0.5), m0.quartic_coefficients(3.0, 0.5))
