import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, ik, n_ik, workspace_regions

from ._brute import preimage_count

lengths = st.floats(0.05, 3.0)
angles = st.floats(-math.pi, math.pi)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(lengths, lengths, lengths, angles, angles, angles)
def test_ik_round_trip(d3, d4, r2, t1, t2, t3):
    m = Manipulator(d3, d4, r2)
    th = np.array([t1, t2, t3])
    p = m.fk(th)
    assume(abs(m.d3 + m.d4 * math.cos(t3)) > 1e-6)  # not on an F1 line
    sols = ik(m, p)
    assert 1 <= len(sols) <= 4
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # the configuration we started from is among the solutions
    d = np.abs((sols - th + np.pi) % (2 * np.pi) - np.pi).max(axis=1)
    assert d.min() < 1e-5 or abs(m.det_jacobian(t2, t3)) < 1e-6


def test_ik_special_points():
    m = Manipulator(2, 1.5, 1)
    # theta3 = pi: t = tan(theta3/2) is infinite
    p = m.fk([0.2, 0.4, np.pi])
    sols = ik(m, p)
    assert np.any(np.isclose(np.abs(sols[:, 2]), np.pi))
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # z = 0
    p = m.fk([0.1, 0.0, 0.7])
    assert abs(p[2]) < 1e-15
    sols = ik(m, p)
    assert len(sols) >= 2
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)
    # outside the workspace
    assert ik(m, [10.0, 0.0, 0.0]).shape == (0, 3)
    assert ik(m, [0.0, 0.0, 50.0]).shape == (0, 3)


def test_ik_point_on_z_axis():
    # d3 = 1, r2 = 1, d4 = sqrt(2): theta3 = -3pi/4 gives B = 0, A = 0 ... pick a
    # manipulator that reaches the z axis: B = 0 and 1 + A c2 = 0
    m = Manipulator(2.0, 1.5, 1.0)
    th3 = -math.asin(1.0 / 1.5)  # B = 0
    A = 2.0 + 1.5 * math.cos(th3)
    th2 = math.acos(-1.0 / A)
    p = m.fk([0.0, th2, th3])
    assert np.hypot(p[0], p[1]) < 1e-12
    sols = ik(m, p)
    assert len(sols) >= 1
    assert_allclose(m.fk(sols), np.broadcast_to(p, sols.shape), atol=1e-9)


def test_ik_rejects_bad_points():
    m = Manipulator(1, 1, 1)
    with pytest.raises(ValueError, match="point"):
        ik(m, [1.0, 2.0])
    with pytest.raises(ValueError, match="finite"):
        ik(m, [np.nan, 0.0, 0.0])


def test_n_ik_vectorized_and_matches_ik():
    m = Manipulator(2, 1.5, 1)
    rng = np.random.default_rng(3)
    rho = rng.uniform(0, 5, 200)
    z = rng.uniform(-4, 4, 200)
    counts = n_ik(m, rho, z)
    direct = [len(ik(m, [r, 0.0, zz])) for r, zz in zip(rho, z)]
    assert counts.tolist() == direct
    grid = n_ik(m, *np.meshgrid(np.linspace(0, 5, 7), np.linspace(-4, 4, 9)))
    assert grid.shape == (9, 7)


# Region sweep: the paper's examples.  Counts established independently by
# a forward-kinematics mesh count at each region's sample point.
EXAMPLES = {
    "fig1": (2.0, 1.5, 1.0),
    "a": (0.21, 0.05, 0.1),
    "b": (0.21, 0.25, 0.19),
    "d": (1.36, 0.75, 0.35),
    "e": (0.75, 0.85, 0.52),
    "f": (1.11, 1.4, 0.13),
    "g": (1.97, 0.1, 1.0),
    "h": (1.97, 1.54, 1.0),
}


@pytest.mark.parametrize("key", sorted(EXAMPLES))
def test_region_counts_agree_with_forward_kinematics(key):
    m = Manipulator(*EXAMPLES[key])
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    expect = [r.n_ik for r in regions.regions]
    assert preimage_count(m, samples, n=1200).tolist() == expect
    # every count seen on a grid is a region's count
    rr, zz = np.meshgrid(np.linspace(0.0, 1 + sum(m.params), 120), np.linspace(0, 3, 90))
    assert set(np.unique(n_ik(m, rr, zz)).tolist()) <= set(regions.counts())


def test_figure1_regions():
    """Paper, Figure 1: regions with four and two solutions (and the outside)."""
    r = workspace_regions(Manipulator(2, 1.5, 1))
    assert r.counts() == [0, 2, 4]
    assert r.n_ik_max == 4 and not r.void


def test_table4b_is_quaternary():
    """The paper calls Table 4 (b) binary; a small region has four solutions.

    Established by forward kinematics alone: four distinct configurations
    reach one interior point (and the mesh count agrees).
    """
    m = Manipulator(0.21, 0.25, 0.19)
    regions = workspace_regions(m)
    four = [r for r in regions.regions if r.n_ik == 4]
    assert len(four) == 1
    rho, z = four[0].sample
    sols = ik(m, [rho, 0.0, z])
    assert len(sols) == 4
    assert_allclose(m.fk(sols), np.tile([rho, 0.0, z], (4, 1)), atol=1e-12)
    assert preimage_count(m, [[rho, z]], n=1500).tolist() == [4]


@pytest.mark.slow
def test_regions_random_manipulators_against_forward_kinematics():
    rng = np.random.default_rng(4)
    for _ in range(12):
        m = Manipulator(*rng.uniform(0.05, 2.5, 3))
        regions = workspace_regions(m)
        samples = np.array([r.sample for r in regions.regions])
        expect = [r.n_ik for r in regions.regions]
        assert preimage_count(m, samples, n=1600).tolist() == expect, m
