"""Tests of cuspidal.motion.general_certify (the bounds of det J for any 3R) and of
the GENERAL entry of cuspidal.motion.certify.MODELS.

Each bound is checked against dense sampling of det J (cuspidal.model.kinematics)
and its finite differences; at the paper's twists against the family's and the
offset's formulas (cuspidal.motion.offset_certify) and their certificates.
"""
from __future__ import annotations

import functools

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.model.choice import Model
from cuspidal.model.kinematics import det_jacobian
from cuspidal.motion import certify
from cuspidal.motion.aspect_search import find_posture_change
from cuspidal.motion.general_certify import (
    derivative_bounds,
    det_coefficients,
    det_from_coefficients,
    general_det_gradient,
    general_hessian_bound,
    general_lipschitz_bound,
)
from cuspidal.motion.offset_certify import (
    offset_det_gradient,
    offset_hessian_bound,
    offset_lipschitz_bound,
)
from cuspidal.studies.examples import example


def random_general(rng: np.random.Generator) -> Manipulator:
    a2, a3 = rng.uniform(-np.pi, np.pi, 2)
    d3, d4 = rng.uniform(0.1, 2.5, 2)
    r2, r3, r4 = rng.uniform(-1.5, 1.5, 3)
    return Manipulator(d3, d4, r2, r3, alpha2=a2, alpha3=a3, r4=r4)


RNG = np.random.default_rng(20260522)
GENERAL = [random_general(RNG) for _ in range(8)]
FAMILY_OFFSET = [example(f) for f in "abcdefgh"] + [
    Manipulator(2.0, 1.5, 1.0, 0.3), Manipulator(0.5, 3.0, 0.3, 1.0),
    Manipulator(1.2, 0.4, 2.0, -1.0)]
ALL = FAMILY_OFFSET + GENERAL
#: a dense grid of the torus, not aligned with the DFT grid of det_coefficients
_T = np.linspace(-np.pi, np.pi, 97) + 0.0123
T2, T3 = np.meshgrid(_T, _T, indexing="ij")
H = 1e-4  # finite-difference step


def _scale(m):
    return float(np.max(np.abs(_derivatives(m)[0, 0]))) + 1.0


@functools.cache
def _derivatives(m):
    """Central finite differences of det J of order <= 2 on the dense grid."""
    f = lambda a, b: det_jacobian(m, T2 + a * H, T3 + b * H)  # noqa: E731
    f0 = f(0, 0)
    return {
        (0, 0): f0,
        (1, 0): (f(1, 0) - f(-1, 0)) / (2 * H),
        (0, 1): (f(0, 1) - f(0, -1)) / (2 * H),
        (2, 0): (f(1, 0) - 2 * f0 + f(-1, 0)) / H**2,
        (0, 2): (f(0, 1) - 2 * f0 + f(0, -1)) / H**2,
        (1, 1): (f(1, 1) - f(1, -1) - f(-1, 1) + f(-1, -1)) / (4 * H**2),
    }


@pytest.mark.parametrize("m", ALL, ids=repr)
def test_coefficients_reproduce_det_j(m):
    C, slack = det_coefficients(m)
    assert_allclose(det_from_coefficients(C, T2, T3), det_jacobian(m, T2, T3),
                    atol=1e-12 * _scale(m))
    assert 0.0 < slack < 1e-9 * _scale(m)


def test_coefficients_of_the_family_in_closed_form():
    # det J = d4 (d3 + d4 c3)(s3 + c2 (d3 s3 - r2 c3)), expanded by hand
    m = Manipulator(2.0, 1.5, 1.0)
    d3, d4, r2 = m.params
    C, _ = det_coefficients(m)
    want = np.zeros((3, 5))
    want[0, 2] = d4 * d3  # s3
    want[0, 4] = d4 * d4 / 2  # c3 s3 = sin(2 t3) / 2
    want[1, 0] = -d4 * d4 * r2 / 2  # c2 c3^2 -> c2 (1 + cos 2 t3) / 2
    want[1, 1] = -d4 * d3 * r2  # c2 c3
    want[1, 2] = d4 * d3 * d3  # c2 s3
    want[1, 3] = -d4 * d4 * r2 / 2
    want[1, 4] = d4 * d4 * d3 / 2  # c2 c3 s3
    assert_allclose(C, want, atol=1e-13)


@pytest.mark.parametrize("m", ALL, ids=repr)
def test_gradient_matches_finite_differences(m):
    g = general_det_gradient(m, T2, T3)
    d = _derivatives(m)
    assert_allclose(g[..., 0], d[1, 0], atol=1e-6 * _scale(m))
    assert_allclose(g[..., 1], d[0, 1], atol=1e-6 * _scale(m))


@pytest.mark.parametrize("m", FAMILY_OFFSET, ids=repr)
def test_gradient_is_the_offset_formula_at_the_paper_twists(m):
    assert_allclose(general_det_gradient(m, T2, T3), offset_det_gradient(m, T2, T3),
                    atol=1e-12 * _scale(m))


@pytest.mark.parametrize("m", ALL, ids=repr)
def test_bounds_hold_on_dense_sampling(m):
    D = derivative_bounds(m)
    d = _derivatives(m)
    for (p, q), v in d.items():
        # a bound that fails on a sample is a bug (finite differences: 1e-5 relative)
        assert np.max(np.abs(v)) <= D[p, q] * (1 + 1e-5) + 1e-6, (p, q)
    grad = np.hypot(d[1, 0], d[0, 1])
    assert np.max(grad) <= general_lipschitz_bound(m) * (1 + 1e-6)
    hess = np.linalg.norm(np.stack([np.stack([d[2, 0], d[1, 1]], -1),
                                    np.stack([d[1, 1], d[0, 2]], -1)], -2), ord=2, axis=(-2, -1))
    assert np.max(hess) <= general_hessian_bound(m) * (1 + 1e-5) + 1e-6
    # and they are not vacuous: within a factor 4 of the sampled maxima
    assert general_lipschitz_bound(m) <= 4 * np.max(grad)


@pytest.mark.parametrize("m", FAMILY_OFFSET, ids=repr)
def test_bounds_are_no_looser_than_the_offset_formulas(m):
    assert general_lipschitz_bound(m) <= offset_lipschitz_bound(m) * (1 + 1e-12)
    assert general_hessian_bound(m) <= offset_hessian_bound(m) * (1 + 1e-12)


def test_the_general_model_takes_these_bounds():
    assert certify.MODELS[Model.GENERAL] is certify.ANY_3R
    m = GENERAL[0]
    assert certify.det_lipschitz_bound(m) == general_lipschitz_bound(m)
    assert certify.det_hessian_bound(m) == general_hessian_bound(m)
    assert_allclose(certify.det_jacobian_gradient(m, 0.3, 0.2), general_det_gradient(m, 0.3, 0.2))


@pytest.mark.parametrize("fig", "cdefh")
def test_certificates_agree_with_the_offset_bounds_on_table4(fig):
    # Table 4's cuspidal rows: a posture change certified by the family's bounds is
    # certified by the general ones too
    m = example(fig)
    res = find_posture_change(m)
    assert res.found
    for bounds in (certify.MODELS[Model.FAMILY], certify.ANY_3R):
        ok, sign, _ = certify.certify_nonsingular(m, res.theta, bounds=bounds)
        assert ok and sign == res.det_sign


@pytest.mark.parametrize("m", FAMILY_OFFSET[:4] + GENERAL[:6], ids=repr)
def test_certificate_rejects_a_crossing(m):
    # from the largest to the smallest det J of the grid: the segment must cross
    # det J = 0 (intermediate values), whichever bounds are used
    rng = np.random.default_rng(5)
    for bounds in (certify.MODELS[Model.FAMILY], certify.ANY_3R):
        f = det_jacobian(m, T2, T3)
        i = np.unravel_index(np.argmax(f), f.shape)
        j = np.unravel_index(np.argmin(f), f.shape)
        assert f[i] > 0 > f[j]
        path = np.array([[0.0, T2[i], T3[i]], [0.0, T2[j], T3[j]]])
        assert not certify.certify_nonsingular(m, path, bounds=bounds)[0]
        # and a short path around the maximum, inside one sign, is certified
        k = rng.normal(size=(5, 2)) * 1e-3
        inside = np.column_stack([np.zeros(5), np.array([T2[i], T3[i]]) + np.cumsum(k, 0)])
        assert certify.certify_nonsingular(m, inside, bounds=bounds)[0]


def test_figure1_posture_change_is_certified_by_the_general_bounds():
    # the loop around the cusp C3 of the paper's Figure 1, found and certified with
    # the family's bounds (cuspidal.motion.posture), is certified by those of any 3R
    from cuspidal.motion.posture import posture_change_path

    m = Manipulator(2.0, 1.5, 1.0)
    pc = posture_change_path(m, 2)
    ok, sign, _ = certify.certify_nonsingular(m, pc.theta, bounds=certify.ANY_3R)
    assert ok and sign == pc.det_sign
