"""The cusp points of any 3R, exactly (cuspidal.features.general_cusps)."""
from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal.features.cusps import count_cusps, cusp_points
from cuspidal.features.general_cusps import general_cusp_points
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.quartic_roots import section_quartic
from cuspidal.singular.singularities import is_generic

from ._brute import cusps_by_tangency

#: The printed inputs (d3, d4, r2) of the paper's Table 4 (the counts compared are
#: the library's certified count_cusps, not the paper's column).
TABLE4 = [(0.21, 0.05, 0.1), (0.21, 0.25, 0.19), (0.21, 0.21, 0.2), (1.36, 0.75, 0.35),
          (0.75, 0.85, 0.52), (1.11, 1.4, 0.13), (1.97, 0.1, 1.0), (1.97, 1.54, 1.0)]


def _random_general(rng):
    return Manipulator(*rng.uniform(0.2, 2.0, 2), rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0),
                       alpha2=rng.uniform(-np.pi, np.pi), alpha3=rng.uniform(-np.pi, np.pi),
                       r4=rng.uniform(-1.0, 1.0))


def _same_points(m):
    """The general route at an orthogonal manipulator against the existing model's."""
    try:
        cp = general_cusp_points(m)
    except ModelNotAvailable:
        return None
    ref = cusp_points(m)
    assert len(cp) == len(ref) == int(count_cusps(*m.params4))
    assert_allclose(cp.points, ref.points, atol=1e-9)
    return len(cp)


@pytest.mark.parametrize("params", TABLE4)
@pytest.mark.parametrize("r3", [0.0, 0.3])
def test_table4_examples_agree_with_the_existing_models(params, r3):
    m = Manipulator(*params, r3)
    n = _same_points(m)
    if n is None:  # the exact route declines only a degenerate design
        assert not is_generic(m)


def test_seeded_draws_of_both_families_agree_with_count_cusps():
    rng = np.random.default_rng(41)
    answered = 0
    for _ in range(60):
        d3, d4, r2 = rng.uniform(0.05, 3.0, 3)
        r3 = 0.0 if rng.random() < 0.5 else rng.uniform(-2.0, 2.0)
        answered += _same_points(Manipulator(d3, d4, r2, r3)) is not None
    assert answered >= 55


def test_a_general_cusp_is_a_triple_root_of_the_quartic():
    rng = np.random.default_rng(42)
    seen = 0
    for _ in range(30):
        m = _random_general(rng)
        cp = general_cusp_points(m)
        for th in cp.theta:
            p = m.fk(th)
            co = section_quartic(m, p @ p, p[2] ** 2, p[2])
            t = np.tan(th[2] / 2)
            vals = [np.polyval(np.polyder(co, k), t) for k in range(3)]
            assert_allclose(vals, 0.0, atol=1e-7 * np.abs(co).max() * (1 + t * t) ** 2)
            assert abs(m.det_jacobian(th[1], th[2])) < 1e-8
            seen += 1
    assert seen > 30


@pytest.mark.slow
def test_random_general_3r_against_the_tangency_of_the_kernel():
    rng = np.random.default_rng(43)
    for _ in range(12):
        m = _random_general(rng)
        assert len(general_cusp_points(m)) == cusps_by_tangency(m, 400)


@pytest.mark.parametrize("alpha3", [0.0, np.pi])
def test_parallel_axes_2_and_3_are_not_cuspidal(alpha3):
    rng = np.random.default_rng(44)
    for _ in range(10):
        m = Manipulator(*rng.uniform(0.2, 2.0, 2), rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0),
                        alpha2=rng.uniform(0.2, 3.0), alpha3=alpha3, r4=rng.uniform(-1.0, 1.0))
        assert len(general_cusp_points(m)) == 0


def test_parallel_axes_1_and_2_are_not_yet_available():
    with pytest.raises(ModelNotAvailable, match="sin\\(alpha2\\) = 0"):
        cusp_points(Manipulator(1.0, 1.0, 0.5, alpha2=0.0, alpha3=1.0))
