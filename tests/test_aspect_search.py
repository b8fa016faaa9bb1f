"""Tests of cuspidal.motion.aspect_search (posture changes found without the cusps).

A path that is found is checked by an independent route: det J (of
cuspidal.model.kinematics) on a fine resampling of the polyline, and the forward
kinematics of its two ends.  The known theorem: with axes 2 and 3 parallel
(alpha3 = 0 or pi) the IK factors into two quadratics and no posture change
exists, so none may be found.
"""
from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, cusp_points
from cuspidal.base.numerics import wrap
from cuspidal.model.kinematics import det_jacobian, fk
from cuspidal.motion.aspect_search import find_posture_change
from cuspidal.studies.examples import example


def dense_det(m, theta, per_segment=25):
    """det J on a fine linear resampling of a joint path (independent check)."""
    t = np.linspace(0.0, 1.0, per_segment)
    a, b = theta[:-1, 1:], theta[1:, 1:]
    pts = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 2)
    return det_jacobian(m, pts[:, 0], pts[:, 1])


def check_path(m, res):
    th = res.theta
    assert th.shape[1] == 3 and len(th) >= 2
    assert np.all(np.sign(dense_det(m, th)) == res.det_sign) and res.det_sign != 0
    p = res.point
    for end in (th[0], th[-1]):
        assert_allclose(fk(m, end), p, atol=1e-9 * (1 + np.abs(p).sum()))
    # two different solutions (wrapped), not the same one after a loop
    assert np.linalg.norm(wrap(th[0] - th[-1])) > 1e-3


def random_general(rng):
    a2, a3 = rng.uniform(-np.pi, np.pi, 2)
    d3, d4 = rng.uniform(0.2, 2.0, 2)
    r2, r3 = rng.uniform(-1.5, 1.5, 2)
    return Manipulator(d3, d4, r2, r3, alpha2=a2, alpha3=a3)


@pytest.mark.parametrize("m", [Manipulator(2.0, 1.5, 1.0), example("d"), example("h"),
                               Manipulator(2.0, 1.5, 1.0, 0.3)], ids=repr)
def test_found_for_cuspidal_orthogonal_manipulators(m):
    assert len(cusp_points(m)) > 0
    res = find_posture_change(m)
    assert res.found
    check_path(m, res)


def test_found_for_seeded_general_3r_with_cusps():
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(8):
        m = random_general(rng)
        if len(cusp_points(m)) == 0:
            continue
        res = find_posture_change(m)
        assert res.found, m
        check_path(m, res)
        checked += 1
    assert checked >= 5


@pytest.mark.parametrize("alpha3", [0.0, np.pi])
def test_parallel_axes_2_and_3_have_no_cusp_and_no_posture_change(alpha3):
    rng = np.random.default_rng(11)
    for _ in range(4):
        d3, d4 = rng.uniform(0.2, 2.0, 2)
        r2, r3 = rng.uniform(-1.5, 1.5, 2)
        m = Manipulator(d3, d4, r2, r3, alpha2=rng.uniform(0.3, 2.8), alpha3=alpha3)
        assert len(cusp_points(m)) == 0
        res = find_posture_change(m, points=64)
        assert not res.found and res.theta.shape == (0, 3)
        assert np.all(np.isnan(res.point)) and res.det_sign == 0


def test_not_found_for_table4_binary_rows():
    for fig in "abg":  # Table 4: binary, no cusp
        assert not find_posture_change(example(fig), points=64).found


@pytest.mark.parametrize("kwargs, match", [({"n": 8}, "n must"), ({"points": 0}, "points must"),
                                           ({"max_pairs": 1.5}, "max_pairs must"),
                                           ({"n": True}, "n must")])
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        find_posture_change(Manipulator(2.0, 1.5, 1.0), **kwargs)
    with pytest.raises(TypeError):
        find_posture_change((2.0, 1.5, 1.0))


def test_a_model_without_ik_raises_model_not_available():
    from cuspidal.model.choice import ModelNotAvailable

    with pytest.raises(ModelNotAvailable, match="sin"):
        find_posture_change(Manipulator(1.0, 1.2, 0.3, 0.2, alpha2=0.0, alpha3=1.0))
