"""Tests of cuspidal.motion.posture (posture changes without singularity), with the
certificates of cuspidal.motion.certify and the aspect labels of cuspidal.aspects."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, aspects, count_cusps, cusp_points, ik
from cuspidal.base.numerics import wrap
from cuspidal.features.aspects import aspect_index, solutions_per_aspect
from cuspidal.model.ik import section_ik
from cuspidal.motion.certify import (
    certify_nonsingular,
    det_hessian_bound,
    det_jacobian_gradient,
    det_lipschitz_bound,
)
from cuspidal.motion.lift import lift_section_path
from cuspidal.motion.posture import cusp_circle, posture_change_path
from cuspidal.singular.family import f2_theta3

FIG1 = Manipulator(2.0, 1.5, 1.0)  # paper, Figure 1
TABLE4A = Manipulator(0.21, 0.05, 0.1)  # paper, Table 4 (a): binary, non-cuspidal
TABLE4B = Manipulator(0.21, 0.25, 0.19)  # Table 4 (b): quaternary here, no cusp
TABLE4E = Manipulator(0.75, 0.85, 0.52)  # Table 4 (e): non-generic

lengths = st.floats(min_value=0.1, max_value=3.0, allow_nan=False, allow_infinity=False)


def _dense_det(m, theta, per_segment=20):
    """det J on a dense linear interpolation of a joint path (independent check)."""
    t = np.linspace(0.0, 1.0, per_segment, endpoint=False)
    a, b = theta[:-1, 1:], theta[1:, 1:]
    pts = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 2)
    return m.det_jacobian(pts[:, 0], pts[:, 1])


# --- det J gradient and bounds ---------------------------------------------------

@pytest.mark.parametrize("m", [FIG1, TABLE4A, TABLE4E])
def test_gradient_matches_finite_differences(m):
    rng = np.random.default_rng(0)
    t2, t3 = rng.uniform(-np.pi, np.pi, (2, 200))
    h = 1e-6
    g = det_jacobian_gradient(m, t2, t3)
    fd2 = (m.det_jacobian(t2 + h, t3) - m.det_jacobian(t2 - h, t3)) / (2 * h)
    fd3 = (m.det_jacobian(t2, t3 + h) - m.det_jacobian(t2, t3 - h)) / (2 * h)
    assert_allclose(g[:, 0], fd2, atol=1e-7)
    assert_allclose(g[:, 1], fd3, atol=1e-7)


@settings(max_examples=40, deadline=None)
@given(lengths, lengths, lengths)
def test_bounds_dominate_gradient_and_hessian(d3, d4, r2):
    m = Manipulator(d3, d4, r2)
    rng = np.random.default_rng(1)
    t2, t3 = rng.uniform(-np.pi, np.pi, (2, 2000))
    g = det_jacobian_gradient(m, t2, t3)
    assert np.max(np.linalg.norm(g, axis=1)) <= det_lipschitz_bound(m)
    # Hessian by central differences of the exact gradient
    h = 1e-5
    H = np.stack([
        (det_jacobian_gradient(m, t2 + h, t3) - det_jacobian_gradient(m, t2 - h, t3)) / (2 * h),
        (det_jacobian_gradient(m, t2, t3 + h) - det_jacobian_gradient(m, t2, t3 - h)) / (2 * h),
    ], axis=-1)
    assert np.max(np.linalg.norm(H, ord=2, axis=(1, 2))) <= det_hessian_bound(m) * (1 + 1e-6)


def test_certificate_rejects_a_path_across_a_singular_curve():
    # a vertical segment through the F2 curve at theta2 = 0.3
    t3 = float(f2_theta3(FIG1, 0.3, 0))
    across = np.array([[0.0, 0.3, t3 - 0.2], [0.0, 0.3, t3 + 0.2]])
    ok, _, _ = certify_nonsingular(FIG1, across)
    assert not ok
    # even with both vertices on the same side: the F2 curve has its maximum
    # in theta3 at theta2 = 0, so a horizontal segment just below the maximum
    # crosses it twice
    level = float(f2_theta3(FIG1, 0.0, 0)) - 0.03
    dip = np.array([[0.0, -1.0, level], [0.0, 1.0, level]])
    curve = f2_theta3(FIG1, np.linspace(-1, 1, 201), 0)
    assert curve[0] < level and curve[-1] < level and curve.max() > level
    assert np.sign(FIG1.det_jacobian(-1.0, level)) == np.sign(FIG1.det_jacobian(1.0, level))
    assert not certify_nonsingular(FIG1, dip)[0]


def test_certificate_accepts_a_fine_path_inside_an_aspect():
    t2 = np.linspace(-np.pi, np.pi, 2000)
    mid = 0.5 * (f2_theta3(FIG1, t2, 0) + f2_theta3(FIG1, t2, 1))
    path = np.column_stack([np.zeros_like(t2), t2, mid])
    ok, sign, mind = certify_nonsingular(FIG1, path)
    assert ok and sign != 0 and mind > 0


def test_certify_bad_shape():
    with pytest.raises(ValueError, match="theta"):
        certify_nonsingular(FIG1, np.zeros((1, 3)))


# --- section IK ------------------------------------------------------------------

@pytest.mark.parametrize("m", [FIG1, TABLE4A, TABLE4E])
def test_section_ik_matches_ik(m):
    rng = np.random.default_rng(2)
    th = rng.uniform(-np.pi, np.pi, (100, 3))
    q = m.fk(th)
    rho, z = np.hypot(q[:, 0], q[:, 1]), q[:, 2]
    S = section_ik(m, rho, z)
    for k in range(len(th)):
        ref = ik(m, np.array([rho[k], 0.0, z[k]]))
        got = S[k][np.all(np.isfinite(S[k]), axis=1)]
        assert len(got) == len(ref)
        for s in ref:
            assert np.min(np.linalg.norm(wrap(got - s), axis=1)) < 1e-7


# --- posture change ----------------------------------------------------------------

@pytest.mark.parametrize("k", range(4))
def test_posture_change_of_figure1(k):
    pc = posture_change_path(FIG1, k)
    m = FIG1
    # both ends are IK solutions of the same point, and they differ
    assert_allclose(m.fk(pc.theta[0]), pc.point, atol=1e-9)
    assert_allclose(m.fk(pc.theta[-1]), pc.point, atol=1e-9)
    assert_allclose(wrap(pc.theta[0] - pc.start), 0.0, atol=1e-12)
    assert np.max(np.abs(wrap(pc.theta[-1] - pc.end))) < 1e-6
    assert pc.start_index != pc.end_index
    assert np.max(np.abs(wrap(pc.start - pc.end))) > 0.1
    # the joint path is continuous and follows the loop
    assert np.max(np.linalg.norm(np.diff(pc.theta, axis=0), axis=1)) <= 0.02 + 1e-12
    assert pc.max_loop_error < 1e-9
    assert_allclose(pc.section_path, pc.loop, atol=1e-9)
    # the loop encircles the cusp once
    ang = np.unwrap(np.arctan2(pc.loop[:, 1] - pc.cusp[1], pc.loop[:, 0] - pc.cusp[0]))
    assert_allclose(abs(ang[-1] - ang[0]), 2 * np.pi, atol=1e-9)
    # det J keeps one sign: the certificate, and an independent dense check
    assert pc.certified
    dense = _dense_det(m, pc.theta)
    assert np.all(np.sign(dense) == pc.det_sign)
    # the end point is not fixed along the way: it really goes around
    assert np.max(np.hypot(*(pc.loop - pc.loop[0]).T)) > pc.radius


@pytest.mark.slow
@pytest.mark.parametrize("m, k", [(Manipulator(2.0, 1.5, 1.0, alpha3=1.1), 2),
                                  (Manipulator(0.7, 1.3, -0.4, 0.5, alpha2=1.1, alpha3=-0.6,
                                               r4=0.2), 1)], ids=repr)
def test_posture_change_of_a_general_3r(m, k):
    # the loop around a cusp of a general 3R (bounds of cuspidal.motion.general_certify)
    pc = posture_change_path(m, k)
    assert_allclose(m.fk(pc.theta[0]), pc.point, atol=1e-9)
    assert_allclose(m.fk(pc.theta[-1]), pc.point, atol=1e-9)
    assert pc.start_index != pc.end_index and pc.certified
    assert np.max(np.abs(wrap(pc.start - pc.end))) > 0.1
    assert pc.max_loop_error < 1e-9
    assert np.all(np.sign(_dense_det(m, pc.theta)) == pc.det_sign)


def test_posture_change_in_region_with_more_solutions():
    pc = posture_change_path(FIG1, 2)
    assert len(pc.solutions) == 4  # paper: only in a region with four solutions


def test_posture_change_needs_a_cusp():
    with pytest.raises(ValueError, match="no cusp point"):
        posture_change_path(TABLE4A)


@pytest.mark.parametrize(
    "kwargs, match",
    [({"cusp": 4}, "cusp must be"), ({"cusp": -1}, "cusp must be"), ({"cusp": 1.0}, "cusp must be"),
     ({"n": 10}, "n must be"), ({"radius": -1.0}, "radius must be"),
     ({"radius": float("nan")}, "radius must be"), ({"radius": 5.0}, "radius 5.0")],
)
def test_posture_change_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        posture_change_path(FIG1, **kwargs)


def test_lift_stops_at_a_fold():
    # start at the middle one of the three solutions near a cusp: it merges
    # with a neighbour on the first critical branch the loop crosses
    c = tuple(cusp_points(FIG1).points[2])
    phi0, _ = cusp_circle(FIG1, c, 0.1)
    phi = phi0 + np.linspace(0, 2 * np.pi, 721)
    loop = np.column_stack([c[0] + 0.1 * np.cos(phi), c[1] + 0.1 * np.sin(phi)])
    sols = ik(FIG1, np.array([loop[0, 0], 0.0, loop[0, 1]]))
    results = [lift_section_path(FIG1, loop, s) for s in sols]
    assert sum(not r.complete for r in results) >= 1
    for r in results:
        assert certify_nonsingular(FIG1, r.theta)[0] if len(r.theta) > 1 else True


def test_lift_bad_input():
    with pytest.raises(ValueError, match="path"):
        lift_section_path(FIG1, np.zeros((1, 2)), np.zeros(3))
    with pytest.raises(ValueError, match="theta0"):
        lift_section_path(FIG1, np.zeros((3, 2)), np.zeros(2))
    with pytest.raises(ValueError, match="does not reach"):
        lift_section_path(FIG1, np.array([[1.0, 0.0], [1.1, 0.0]]), np.zeros(3))


@pytest.mark.slow
@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(lengths, lengths, lengths, st.integers(0, 3))
def test_every_cusp_gives_a_posture_change(d3, d4, r2, k):
    """The characterisation [9]: a cusp point implies a nonsingular posture change."""
    n = int(count_cusps(d3, d4, r2))
    assume(n > 0)
    m = Manipulator(d3, d4, r2)
    pc = posture_change_path(m, k % n)
    assert pc.certified and pc.start_index != pc.end_index
    assert_allclose(m.fk(pc.theta[-1]), pc.point, atol=1e-8)
    assert np.all(np.sign(_dense_det(m, pc.theta, 5)) == pc.det_sign)


# --- aspects of generic manipulators -------------------------------------------------

@pytest.mark.parametrize("m", [FIG1, TABLE4A, TABLE4B])
def test_aspect_index_agrees_with_aspects(m):
    a = aspects(m)
    lab = aspect_index(m, a.samples[:, 0], a.samples[:, 1])
    assert len(set(lab.tolist())) == a.n_aspects
    # one sign of det J per label
    rng = np.random.default_rng(3)
    t2, t3 = rng.uniform(-np.pi, np.pi, (2, 5000))
    lab = aspect_index(m, t2, t3)
    s = np.sign(m.det_jacobian(t2, t3))
    for k in np.unique(lab):
        assert len(np.unique(s[lab == k])) == 1


def test_aspect_index_needs_generic():
    with pytest.raises(ValueError, match="generic"):
        aspect_index(TABLE4E, 0.0, 0.0)
    with pytest.raises(ValueError, match="generic"):
        aspect_index(Manipulator(0.21, 0.21, 0.2), 0.0, 0.0)


@pytest.mark.parametrize("m, most", [(TABLE4A, 1), (TABLE4B, 1), (FIG1, 2)])
def test_solutions_per_aspect(m, most):
    rng = np.random.default_rng(4)
    pts = m.fk(rng.uniform(-np.pi, np.pi, (300, 3)))
    per = solutions_per_aspect(m, pts)  # the batch is the point-by-point call (test below)
    assert per.max() == most
    assert_allclose(per.sum(axis=1), [len(ik(m, p)) for p in pts])


@pytest.mark.parametrize("m", [FIG1, TABLE4A, TABLE4B])
def test_solutions_per_aspect_vectorized_matches_single(m):
    rng = np.random.default_rng(6)
    pts = m.fk(rng.uniform(-np.pi, np.pi, (100, 3)))
    many = solutions_per_aspect(m, pts)
    assert many.shape == (100, 2 + (m.d4 > m.d3) * 2)
    for p, row in zip(pts, many):
        sols = ik(m, p)
        ref = np.bincount(aspect_index(m, sols[:, 1], sols[:, 2]), minlength=many.shape[1])
        assert_allclose(row, ref)
        assert_allclose(solutions_per_aspect(m, p), ref)


def test_solutions_per_aspect_bad_shape():
    with pytest.raises(ValueError, match="points"):
        solutions_per_aspect(FIG1, np.zeros((2, 2)))


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(lengths, lengths, lengths)
def test_non_cuspidal_generic_has_one_solution_per_aspect(d3, d4, r2):
    """Without cusps, no two IK solutions of a point share an aspect."""
    m = Manipulator(d3, d4, r2)
    assume(int(count_cusps(d3, d4, r2)) == 0)
    try:
        aspect_index(m, 0.0, 0.0)
    except ValueError:
        assume(False)
    rng = np.random.default_rng(5)
    pts = m.fk(rng.uniform(-np.pi, np.pi, (200, 3)))
    assert solutions_per_aspect(m, pts).max() <= 1


def test_certify_validates():
    with pytest.raises(TypeError, match="m must be"):
        certify_nonsingular((2.0, 1.5, 1.0), [[0, 0, 0], [0, 0.1, 0.1]])
    with pytest.raises(ValueError, match="theta must have shape"):
        certify_nonsingular(FIG1, [[0, 0, 0]])
