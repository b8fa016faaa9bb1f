"""The aspects of any 3R (cuspidal.features.general_aspects): against the connected components
of the sign of det J on a fine torus grid (tests/_brute.py), the IK counts, and the aspects of
the family and the offset (the general model called on their inputs)."""
from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, n_ik
from cuspidal.features import aspects
from cuspidal.features.general_aspects import (
    general_aspect_index,
    general_aspect_parts,
    general_solutions_per_aspect,
)
from cuspidal.singular import general_set, singularities

from ._brute import sign_components
from .test_general_set import GENERAL, ORTHOGONAL, quick_then_slow, random_general


def _check(m):
    n, merged, _, samples, tangency = general_aspect_parts(m)
    assert general_set.is_generic(m) and not tangency
    assert n == merged == sign_components(m)
    # the samples are interior points, one per label, on the side of det J they claim
    assert_allclose(general_aspect_index(m, samples[:, 0], samples[:, 1]), np.arange(n))
    assert np.all(np.abs(m.det_jacobian(samples[:, 0], samples[:, 1])) > 0)
    rng = np.random.default_rng(11)
    p = m.fk(rng.uniform(-np.pi, np.pi, (80, 3)))
    per = general_solutions_per_aspect(m, p)
    assert_allclose(per.sum(axis=1), n_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2]))
    assert per.max() <= 4


@pytest.mark.parametrize("m", GENERAL[:4], ids=repr)
def test_aspects_are_the_sign_components_of_det_j(m):
    _check(m)


@pytest.mark.slow
@pytest.mark.parametrize("m", random_general(np.random.default_rng(77), 30), ids=repr)
def test_aspects_are_the_sign_components_of_det_j_many(m):
    _check(m)


@pytest.mark.parametrize("m", quick_then_slow([m for m in ORTHOGONAL if m.d3 != m.d4], 7))
def test_aspects_agree_with_the_existing_models(m):
    n, merged, *_ = general_aspect_parts(m)
    old = aspects.aspects(m)
    assert n == old.n_aspects
    if singularities.is_generic(m):
        assert merged == old.n_aspects_merged
    else:
        # non-generic: the general (and offset) union-find joins both pairs of opposite
        # pieces at a crossing, the family's only the pinched band: at most as many
        assert merged <= old.n_aspects_merged


def test_labels_of_configurations_are_constant_on_each_aspect():
    m = Manipulator(0.7, 1.3, -0.4, 0.5, alpha2=1.1, alpha3=-0.6, r4=0.2)
    th = np.linspace(-np.pi, np.pi, 301)
    t2, t3 = np.meshgrid(th, th, indexing="ij")
    lab = general_aspect_index(m, t2, t3)
    d = m.det_jacobian(t2, t3)
    # neighbours with one label never straddle a sign change of det J
    same = lab[1:, :] == lab[:-1, :]
    assert not np.any(same & (np.sign(d[1:, :]) != np.sign(d[:-1, :])))


def test_an_elbow_arm_has_the_four_aspects_of_its_sign_components():
    m = Manipulator(1.0, 1.5, 0.5, alpha3=0.0)  # axes 2 and 3 parallel: two elbow lines and an arc
    assert general_aspect_parts(m)[0] == sign_components(m) == 4
