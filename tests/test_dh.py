"""Any 3R (cuspidal.model.dh): DH conventions, kinematics of the DH product, the IK."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal.model import dh
from cuspidal.model.choice import Model, ModelNotAvailable, model_of
from cuspidal.model.ik import ik, n_ik, section_ik
from cuspidal.model.kinematics import Manipulator, quartic_m
from cuspidal.model.quartic_roots import section_quartic

RNG_SEED = 20261218


def _random_general(rng: np.random.Generator) -> Manipulator:
    d3, d4 = rng.uniform(0.2, 2.0, 2)
    return Manipulator(d3, d4, rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0),
                       alpha2=rng.uniform(-np.pi, np.pi), alpha3=rng.uniform(-np.pi, np.pi),
                       r4=rng.uniform(-1.0, 1.0))


def _mdh_point(m: Manipulator, th: np.ndarray) -> np.ndarray:
    T = (dh.mdh_transform(0.0, 0.0, th[0], 0.0) @ dh.mdh_transform(m.alpha2, 1.0, th[1], m.r2)
         @ dh.mdh_transform(m.alpha3, m.d3, th[2], m.r3))
    return (T @ [m.d4, 0.0, m.r4, 1.0])[:3]


def _sdh(theta: float, d: float, a: float, alpha: float) -> np.ndarray:
    """Standard DH link: Rz(theta) Tz(d) Tx(a) Rx(alpha), written out independently."""
    ct, st_, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([[ct, -st_ * ca, st_ * sa, a * ct], [st_, ct * ca, -ct * sa, a * st_],
                     [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]])


def test_repr_of_the_paper_and_offset_families_is_unchanged():
    assert repr(Manipulator(2, 1.5, 1)) == "Manipulator(d3=2.0, d4=1.5, r2=1.0)"
    assert repr(Manipulator(2, 1.5, 1, 0.3)) == "Manipulator(d3=2.0, d4=1.5, r2=1.0, r3=0.3)"
    g = Manipulator(0.0, 1.5, -1.0, alpha2=0.5, alpha3=0.0, r4=0.25)
    assert eval(repr(g)) == g  # noqa: S307 - the repr is the constructor call
    assert model_of(g) is Model.GENERAL
    assert model_of(Manipulator(2, 1.5, 1, r4=0.1)) is Model.GENERAL


def test_the_general_path_agrees_with_the_closed_forms_of_both_families():
    rng = np.random.default_rng(RNG_SEED)
    th = rng.uniform(-np.pi, np.pi, (500, 3))
    for r3 in (0.0, 0.4, -1.3):
        m = Manipulator(*rng.uniform(0.1, 2.0, 3), r3)
        assert not m.is_general
        t1, t2, t3 = th.T
        assert_allclose(dh.general_fk(m, t1, t2, t3), m.fk(th), atol=1e-15 * 8, rtol=0)
        assert_allclose(dh.general_jacobian(m, t1, t2, t3), m.jacobian(th), atol=1e-15 * 8, rtol=0)
        assert_allclose(np.linalg.det(dh.general_jacobian(m, 0 * t2, t2, t3)),
                        m.det_jacobian(t2, t3), atol=1e-13)
        R, z = rng.uniform(0, 9, 50), rng.uniform(-3, 3, 50)
        g = SimpleNamespace(alpha2=m.alpha2, alpha3=m.alpha3, d3=m.d3, d4=m.d4, r2=m.r2,
                            r3=m.r3, r4=0.0)
        assert_allclose(np.stack(np.broadcast_arrays(*dh.general_terms(g, R, z)), -1),
                        np.stack(np.broadcast_arrays(*quartic_m(m, R, z * z)), -1), rtol=1e-13, atol=1e-12)


@pytest.mark.parametrize("n", [30, pytest.param(200, marks=pytest.mark.slow)])
def test_fk_is_the_dh_product_and_the_jacobian_its_derivative(n):
    """On n seeded random general 3R (30 in the quick suite, 200 in the slow one)."""
    rng = np.random.default_rng(RNG_SEED + 1)
    for _ in range(n):
        m = _random_general(rng)
        th = rng.uniform(-np.pi, np.pi, (20, 3))
        assert_allclose(m.fk(th), [_mdh_point(m, t) for t in th], atol=1e-13)
        h = 1e-6
        fd = np.stack([(m.fk(th + h * e) - m.fk(th - h * e)) / (2 * h) for e in np.eye(3)], -1)
        assert_allclose(m.jacobian(th), fd, atol=1e-8)
        assert_allclose(m.det_jacobian(th[:, 1], th[:, 2]), np.linalg.det(m.jacobian(th)), atol=1e-12)


def test_r3_and_r4_enter_only_as_their_sum():
    rng = np.random.default_rng(RNG_SEED + 2)
    th = rng.uniform(-np.pi, np.pi, (100, 3))
    g = Manipulator(1.0, 2.0, 0.5, 0.3, alpha3=1.0, r4=0.4)
    assert_allclose(g.fk(th), Manipulator(1.0, 2.0, 0.5, 0.7, alpha3=1.0).fk(th), atol=1e-14)
    # the paper's twists with r4: the offset family with r3 + r4 (another model, same arm)
    g, o = Manipulator(2.0, 1.5, 1.0, 0.1, r4=0.2), Manipulator(2.0, 1.5, 1.0, 0.1 + 0.2)
    assert_allclose(g.fk(th), o.fk(th), atol=1e-14)
    rho, z = rng.uniform(0, 5, 400), rng.uniform(-4, 4, 400)
    assert (n_ik(g, rho, z) == n_ik(o, rho, z)).mean() > 0.99  # points off the curves agree


def test_from_dh_and_from_standard_dh_give_the_same_end_points():
    rng = np.random.default_rng(RNG_SEED + 3)
    for _ in range(20):
        al1, al2 = rng.uniform(-np.pi, np.pi, 2)
        a1, a2, a3 = rng.uniform(0.3, 2.0, 3)
        d1, d2, d3 = rng.uniform(-1.0, 1.0, 3)
        m = Manipulator.from_standard_dh(alpha1=al1, a1=a1, d2=d2, alpha2=al2, a2=a2, d3=d3, a3=a3)
        th = rng.uniform(-np.pi, np.pi, (10, 3))
        for t in th:
            T = _sdh(t[0], d1, a1, al1) @ _sdh(t[1], d2, a2, al2) @ _sdh(t[2], d3, a3, rng.uniform(-3, 3))
            # standard chain = modified chain, scaled by a1 and raised by d1
            assert_allclose(T[:3, 3], a1 * m.fk(t) + [0.0, 0.0, d1], atol=1e-12)
    assert Manipulator.from_dh(d3=2, d4=1.5, r2=1) == Manipulator(2, 1.5, 1)
    assert Manipulator.from_dh(d3=4, d4=3, r2=2, r3=0.6, d2=2) == Manipulator(2, 1.5, 1, 0.3)


def _link(a, alpha, d, revolute=True):
    return SimpleNamespace(a=a, alpha=alpha, d=d, isrevolute=revolute, mdh=False)


def test_from_robot_reads_a_dh_robot_by_its_links():
    robot = SimpleNamespace(links=[_link(1.0, -np.pi / 2, 0.7), _link(2.0, np.pi / 2, 1.0),
                                   _link(1.5, 0.3, 0.0)])
    m = Manipulator.from_robot(robot)
    assert m == Manipulator.from_standard_dh(alpha1=-np.pi / 2, a1=1.0, d2=1.0, alpha2=np.pi / 2,
                                             a2=2.0, d3=0.0, a3=1.5)
    assert repr(m) == "Manipulator(d3=2.0, d4=1.5, r2=1.0)"


def test_from_robot_with_roboticstoolbox():
    rtb = pytest.importorskip("roboticstoolbox")
    robot = rtb.DHRobot([rtb.RevoluteDH(a=1.0, alpha=-np.pi / 2), rtb.RevoluteDH(a=2.0, alpha=np.pi / 2, d=1.0),
                         rtb.RevoluteDH(a=1.5)])
    m = Manipulator.from_robot(robot)
    rng = np.random.default_rng(RNG_SEED + 4)
    for t in rng.uniform(-np.pi, np.pi, (10, 3)):
        assert_allclose(robot.fkine(t).t, m.fk(t), atol=1e-12)


@pytest.mark.parametrize(("robot", "err", "match"), [
    (SimpleNamespace(links=[_link(1, 0, 0)] * 4), ValueError, "exactly 3 joints"),
    (SimpleNamespace(links=[_link(1, 0, 0), _link(1, 0, 0, False), _link(1, 0, 0)]), ValueError, "prismatic"),
    (SimpleNamespace(links=[_link(1, 0, 0), _link(np.nan, 0, 0), _link(1, 0, 0)]), ValueError, "finite"),
    (SimpleNamespace(links=[_link(0.0, 1, 0), _link(1, 0, 0), _link(1, 0, 0)]), ValueError, "a1"),
    (SimpleNamespace(links=[_link(1.0, 1, 0), _link(1, 0, 0), _link(0.0, 0, 0)]), ValueError, "d4"),
    (object(), TypeError, "DHRobot"),
    (SimpleNamespace(links=[1, 2, 3]), TypeError, "DH link"),
])
def test_from_robot_refuses_bad_robots(robot, err, match):
    with pytest.raises(err, match=match):
        Manipulator.from_robot(robot)


@pytest.mark.parametrize(("kw", "match"), [
    ({"d3": -0.1, "alpha3": 1.0}, "d3 must be a finite real number >= 0"),
    ({"d4": 0.0, "alpha3": 1.0}, "d4 must be a finite real number > 0"),
    ({"alpha2": float("nan")}, "alpha2 must be a finite real number"),
    ({"alpha3": float("inf")}, "alpha3 must be a finite real number"),
    ({"r4": float("nan")}, "r4 must be a finite real number"),
    ({"r2": -1.0}, "r2 must be a finite real number > 0"),  # the paper's twists: its range
])
def test_bad_parameters_are_named(kw, match):
    base = {"d3": 1.0, "d4": 1.0, "r2": 0.5}
    with pytest.raises(ValueError, match=match):
        Manipulator(**(base | kw))


def test_d3_zero_is_a_design_not_an_error():
    m = Manipulator(0.0, 1.0, 0.5, alpha3=1.0)
    assert m.d3 == 0.0 and len(ik(m, m.fk([0.1, 0.2, 0.3]))) >= 1


def _newton_count(m: Manipulator, p: np.ndarray, rng: np.random.Generator, starts: int = 300) -> int:
    """Distinct solutions of fk = p found by damped Newton from random starts."""
    th = rng.uniform(-np.pi, np.pi, (starts, 3))
    for _ in range(60):
        J, r = m.jacobian(th), p - m.fk(th)
        good = np.abs(np.linalg.det(J)) > 1e-12
        step = np.linalg.solve(np.where(good[:, None, None], J, np.eye(3)), r[..., None])[..., 0]
        n = np.linalg.norm(step, axis=-1, keepdims=True)
        th = th + np.where(good[:, None], np.where(n > 0.5, 0.5 * step / np.maximum(n, 1e-300), step), 0.0)
    ok = np.linalg.norm(m.fk(th) - p, axis=-1) < 1e-10
    sols: list[np.ndarray] = []
    for t in np.angle(np.exp(1j * th[ok])):
        if not any(np.abs(np.angle(np.exp(1j * (t - s)))).max() < 1e-6 for s in sols):
            sols.append(t)
    return len(sols)


@pytest.mark.slow
def test_n_ik_of_random_general_3r_against_newton_from_many_starts():
    rng = np.random.default_rng(RNG_SEED + 5)
    tried = 0
    for _ in range(40):
        m = _random_general(rng)
        for _ in range(3):
            th = rng.uniform(-np.pi, np.pi, 3)
            if abs(m.det_jacobian(th[1], th[2])) < 1e-2:
                continue  # too near a singularity for a fair Newton count
            p = m.fk(th)
            n = int(n_ik(m, math.hypot(p[0], p[1]), p[2]))
            sols = ik(m, p)
            assert len(sols) == n == _newton_count(m, p, rng)
            assert min(np.abs(np.angle(np.exp(1j * (s - th)))).max() for s in sols) < 1e-8
            tried += 1
    assert tried > 80


@pytest.mark.parametrize("n", [50, pytest.param(200, marks=pytest.mark.slow)])
def test_ik_round_trip_and_the_quartic_root_of_random_general_3r(n):
    """On n seeded random general 3R (50 in the quick suite, 200 in the slow one)."""
    rng = np.random.default_rng(RNG_SEED + 6)
    for _ in range(n):
        m = _random_general(rng)
        th = rng.uniform(-np.pi, np.pi, (8, 3))
        p = m.fk(th)
        co = section_quartic(m, np.sum(p * p, -1), p[:, 2] ** 2, p[:, 2])
        t = np.tan(th[:, 2] / 2)
        vals = np.array([np.polyval(c, v) for c, v in zip(co, t)]) / (1 + t * t) ** 2
        assert_allclose(vals, 0.0, atol=1e-10 * np.abs(co).max())
        rho = np.hypot(p[:, 0], p[:, 1])
        sols = section_ik(m, rho, p[:, 2])
        assert np.all(np.isfinite(sols[:, :, 0]).sum(1) == n_ik(m, rho, p[:, 2]))
        q = np.stack([rho, 0 * rho, p[:, 2]], -1)
        ok = np.isfinite(sols[..., 0])
        assert_allclose(m.fk(np.where(ok[..., None], sols, 0.0))[ok], np.repeat(q[:, None], 4, 1)[ok], atol=1e-9)


def test_parallel_axes_2_and_3_give_a_quartic_even_in_t():
    # alpha3 = 0 or pi: the quartic is a quadratic in t^2 (two quadratics' product)
    rng = np.random.default_rng(RNG_SEED + 7)
    for alpha3 in (0.0, np.pi):
        m = Manipulator(0.8, 1.1, 0.3, 0.2, alpha2=1.0, alpha3=alpha3, r4=0.1)
        co = section_quartic(m, rng.uniform(0, 5, 20), 0.0, rng.uniform(-2, 2, 20))
        assert_allclose(co[:, [1, 3]], 0.0, atol=1e-13 * np.abs(co).max())


def test_parallel_axes_1_and_2_are_not_yet_available():
    m = Manipulator(1.0, 1.0, 0.5, alpha2=0.0, alpha3=1.0)
    assert_allclose(m.fk([0.0, 0.0, 0.0]), _mdh_point(m, np.zeros(3)), atol=1e-15)
    with pytest.raises(ModelNotAvailable, match="sin\\(alpha2\\) = 0"):
        ik(m, m.fk([0.1, 0.2, 0.3]))


@settings(max_examples=40, deadline=None)
@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(0.1, 2), st.floats(-3, 3))
def test_theta1_turns_the_end_point_about_z0(a2, a3, d3, t1):
    m = Manipulator(d3, 1.2, -0.3, 0.2, alpha2=a2, alpha3=a3, r4=0.1)
    th = np.array([[0.0, 0.7, -0.4], [t1, 0.7, -0.4]])
    p0, p1 = m.fk(th)
    assert_allclose([np.hypot(p1[0], p1[1]), p1[2]], [np.hypot(p0[0], p0[1]), p0[2]], atol=1e-12)
