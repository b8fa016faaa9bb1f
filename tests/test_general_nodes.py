"""The nodes of any 3R (cuspidal.features.general_nodes): singular configurations mapping to
one point, against a brute-force count of the self-crossings of the critical-curve polylines
and against the node points of the family and the offset."""
from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal.features.general_nodes import general_node_points
from cuspidal.features.nodes import node_points
from cuspidal.singular import general_set, singularities

from ._brute import curve_self_intersections
from .test_general_set import GENERAL, ORTHOGONAL, quick_then_slow


def _section(m, theta):
    p = m.fk(theta)
    return np.column_stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]])


@pytest.mark.parametrize("m", quick_then_slow(GENERAL, 5))
def test_nodes_are_two_singular_points_on_one_image_point(m):
    nd = general_node_points(m)
    for p, pair in zip(nd.points, nd.theta):
        assert_allclose(m.det_jacobian(pair[:, 1], pair[:, 2]), 0.0, atol=1e-8)
        assert_allclose(_section(m, pair), np.vstack([p, p]), atol=1e-8)
        assert np.max(np.abs(np.angle(np.exp(1j * (pair[0] - pair[1]))))) > 1e-3
    assert len(nd) == curve_self_intersections(general_set.images(m, 6001))


@pytest.mark.parametrize("m", quick_then_slow(
    [m for m in ORTHOGONAL if m.d3 != m.d4 and singularities.is_generic(m)], 6))
def test_nodes_agree_with_the_existing_models(m):
    a, b = general_node_points(m).points, node_points(m).points
    assert a.shape == b.shape
    assert_allclose(a, b, atol=1e-8)
