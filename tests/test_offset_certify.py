"""The bounds on det J with an offset r3 != 0 (certify dispatches to offset_certify)."""
import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.motion.certify import (
    certify_nonsingular,
    det_hessian_bound,
    det_jacobian_gradient,
    det_lipschitz_bound,
    segments_zero_free,
)


def _manipulators(seed=3, n=8):
    rng = np.random.default_rng(seed)
    return [Manipulator(*rng.uniform(0.05, 2.5, 3), r3=float(rng.uniform(-2, 2))) for _ in range(n)]


def test_gradient_against_finite_differences():
    rng = np.random.default_rng(0)
    h = 1e-6
    for m in _manipulators():
        t2, t3 = rng.uniform(-np.pi, np.pi, (2, 50))
        g = det_jacobian_gradient(m, t2, t3)
        fd2 = (m.det_jacobian(t2 + h, t3) - m.det_jacobian(t2 - h, t3)) / (2 * h)
        fd3 = (m.det_jacobian(t2, t3 + h) - m.det_jacobian(t2, t3 - h)) / (2 * h)
        assert_allclose(g, np.stack([fd2, fd3], -1), atol=1e-7 * (1 + np.abs(g).max()))


def test_bounds_hold_on_a_dense_grid():
    """The global bounds against the sampled maxima of |grad| and of the Hessian
    (by finite differences of the gradient)."""
    th = np.linspace(-np.pi, np.pi, 181)
    t2, t3 = np.meshgrid(th, th, indexing="ij")
    h = 1e-5
    for m in _manipulators(5):
        g = det_jacobian_gradient(m, t2, t3)
        assert np.max(np.linalg.norm(g, axis=-1)) <= det_lipschitz_bound(m)
        H2 = (det_jacobian_gradient(m, t2 + h, t3) - det_jacobian_gradient(m, t2 - h, t3)) / (2 * h)
        H3 = (det_jacobian_gradient(m, t2, t3 + h) - det_jacobian_gradient(m, t2, t3 - h)) / (2 * h)
        hess = np.stack([H2, H3], -1)  # (..., 2, 2)
        assert np.max(np.linalg.norm(hess, ord=2, axis=(-2, -1))) <= det_hessian_bound(m) * (1 + 1e-6)


def test_at_r3_zero_the_bounds_are_the_papers():
    """At r3 = 0 the bounds and the gradient (the offset's formulas, used for both
    models) equal those derived from the factored det J = d4 F1 F2 of the paper's
    family (F1 = d3 + d4 c3, F2 = s3 + c2 (d3 s3 - r2 c3)), written out here."""
    rng = np.random.default_rng(1)
    for p in rng.uniform(0.05, 2.5, (6, 3)):
        m0 = Manipulator(*p)
        d3, d4, r2 = p
        q = np.hypot(d3, r2)
        L = np.hypot(d4 * (d3 + d4) * q, d4 * (2 * d4 + d3) * (1 + q))
        f22, f23 = d4 * (d3 + d4) * q, d4 * (d4 * q + (d3 + d4) * q)
        f33 = d4 * (3 * d4 * (1 + q) + (d3 + d4) * (1 + q))
        assert_allclose(det_lipschitz_bound(m0), L, rtol=1e-14)
        assert_allclose(det_hessian_bound(m0), np.sqrt(f22**2 + 2 * f23**2 + f33**2), rtol=1e-14)
        t2, t3 = rng.uniform(-np.pi, np.pi, (2, 20))
        c2, s2, c3, s3 = np.cos(t2), np.sin(t2), np.cos(t3), np.sin(t3)
        F1, F2 = d3 + d4 * c3, s3 + c2 * (d3 * s3 - r2 * c3)
        g2 = -d4 * F1 * s2 * (d3 * s3 - r2 * c3)
        g3 = d4 * (-d4 * s3 * F2 + F1 * (c3 + c2 * (d3 * c3 + r2 * s3)))
        assert_allclose(det_jacobian_gradient(m0, t2, t3), np.stack([g2, g3], -1), atol=1e-13)


def test_certify_a_nonsingular_path_and_refuse_a_crossing():
    """A path inside one aspect is certified; a path crossing the singular set is not."""
    m = Manipulator(2.0, 1.5, 1.0, r3=0.3)
    # theta3 = pi: g = 0, singular at psi = +-pi/2; psi = 0 (theta2 = phi) is regular
    phi = np.arctan2(m.r3, m.d3 - m.d4)
    t3 = np.full(200, np.pi)
    path = np.column_stack([np.zeros(200), np.linspace(phi - 0.5, phi + 0.5, 200), t3])
    ok, sign, mn = certify_nonsingular(m, path)
    assert ok and sign != 0 and mn > 0
    cross = np.column_stack([np.zeros(200), np.linspace(phi, phi + np.pi, 200), t3])
    assert not certify_nonsingular(m, cross)[0]
    a, b = cross[:-1, 1:], cross[1:, 1:]
    det = m.det_jacobian(cross[:, 1], cross[:, 2])
    changes = np.flatnonzero(np.sign(det[:-1]) != np.sign(det[1:]))
    assert len(changes) >= 1 and not np.any(segments_zero_free(m, a[changes], b[changes]))


@pytest.mark.parametrize("r3", [0.05, -1.0])
def test_posture_change_with_r3(r3):
    """A nonsingular posture change around a cusp of a manipulator with r3 != 0:
    the path's ends are two distinct IK solutions of one point, and det J keeps
    its sign (certified)."""
    from cuspidal import cusp_points
    from cuspidal.motion.posture import posture_change_path

    m = Manipulator(2.0, 1.5, 1.0, r3=r3)
    cp = cusp_points(m)
    assert len(cp) > 0
    res = posture_change_path(m)
    th = res.theta if hasattr(res, "theta") else res.path
    ok, _, _ = certify_nonsingular(m, th)
    assert ok
    assert_allclose(m.fk(th[0]), m.fk(th[-1]), atol=1e-8)
    assert np.max(np.abs(np.angle(np.exp(1j * (th[0] - th[-1]))))) > 1e-3
