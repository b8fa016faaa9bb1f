"""Tests of cuspidal.base.validation and of the checks of the public functions."""
from __future__ import annotations

import numpy as np
import pytest

from cuspidal import (
    Manipulator,
    aspects,
    count_cusps,
    cusp_points,
    det_jacobian,
    fk,
    ik,
    is_generic,
    jacobian,
    n_ik,
    node_points,
    non_smooth_points,
    singular_curves,
    workspace_regions,
)
from cuspidal.base.validation import positive_array, real_array, validate_length

M = Manipulator(2.0, 1.5, 1.0)


@pytest.mark.parametrize("bad", [True, "1", 1j, None, [1.0, 2.0]])
def test_real_array_refuses_non_reals(bad):
    if isinstance(bad, list):
        assert real_array("x", bad).tolist() == bad
        return
    with pytest.raises(TypeError, match="x must be"):
        real_array("x", bad)


@pytest.mark.parametrize("bad", [np.nan, np.inf, [1.0, -np.inf]])
def test_real_array_refuses_non_finite(bad):
    with pytest.raises(ValueError, match="x must be"):
        real_array("x", bad)


def test_positive_array_and_length():
    assert positive_array("d3", [1, 2]).tolist() == [1.0, 2.0]
    with pytest.raises(ValueError, match="d3 must be .* > 0"):
        positive_array("d3", [1.0, 0.0])
    with pytest.raises(ValueError, match="r2 must be"):
        validate_length("r2", True)
    assert validate_length("r2", 2) == 2.0


@pytest.mark.parametrize("fn,args", [
    (fk, ([0.0, 0.0, 0.0],)),
    (jacobian, ([0.0, 0.0, 0.0],)),
    (det_jacobian, (0.0, 0.0)),
    (ik, ([1.0, 0.0, 0.0],)),
    (n_ik, (1.0, 0.0)),
    (singular_curves, ()),
    (node_points, ()),
    (cusp_points, ()),
    (aspects, ()),
    (is_generic, ()),
    (non_smooth_points, ()),
    (workspace_regions, ()),
])
def test_public_functions_require_a_manipulator(fn, args):
    with pytest.raises(TypeError, match="m must be a cuspidal.Manipulator"):
        fn((2.0, 1.5, 1.0), *args)
    fn(M, *args)  # and accept one


def test_angles_are_checked():
    with pytest.raises(TypeError, match="theta"):
        fk(M, [0.0, 0.0, 1j])
    with pytest.raises(TypeError, match="theta"):
        fk(M, ["a", 0.0, 0.0])
    with pytest.raises(ValueError, match="theta"):
        fk(M, [0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match="theta"):
        jacobian(M, [0.0, 0.0])
    with pytest.raises(TypeError, match="theta3"):
        det_jacobian(M, 0.0, False)
    with pytest.raises(ValueError, match="theta2"):
        det_jacobian(M, np.inf, 0.0)
    with pytest.raises(ValueError, match="n must be"):
        singular_curves(M, n=2)


def test_count_cusps_checks_lengths():
    with pytest.raises(ValueError, match="d3 must be"):
        count_cusps(0.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="broadcast"):
        count_cusps([1.0, 2.0], [1.0, 2.0, 3.0], 1.0)
