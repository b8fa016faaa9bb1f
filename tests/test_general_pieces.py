"""The pieces of the critical curves of any 3R and the whole-section sweep
(cuspidal.workspace.general_pieces, regions.general_workspace_regions), by independent routes:
a dense check of monotonicity, the existing models' regions on the family and the offset, and
brute-force IK counts (Newton's method on the forward kinematics from many starts,
tests/_brute.py) at the regions' samples."""
from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, n_ik
from cuspidal.features.general_cusps import general_cusp_points
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.singular.general_set import halves
from cuspidal.workspace import general_pieces
from cuspidal.workspace.regions import general_workspace_regions, workspace_regions

from ._brute import newton_count
from .test_general_set import GENERAL, ORTHOGONAL, quick_then_slow, random_general


@pytest.mark.parametrize("m", quick_then_slow(GENERAL, 6))
def test_pieces_are_monotone_and_cover_the_halves(m):
    pieces = general_pieces.monotone_pieces(m)
    for k, (lo, hi, _) in enumerate(halves(m)):
        mine = sorted((a, b) for br, a, b, *_ in pieces if br == k)
        assert_allclose(mine[0][0], lo) and assert_allclose(mine[-1][1], hi)
        assert all(abs(p[1] - q[0]) < 1e-12 for p, q in zip(mine, mine[1:]))
    for br, a, b, ha, hb in pieces:
        _, h = general_pieces.abs_z(m, np.linspace(a, b, 400), br)
        assert_allclose([h[0], h[-1]], [ha, hb], atol=1e-9)
        d = np.diff(h) * np.sign(hb - ha or 1.0)
        assert d.min() >= -1e-9 * (1 + np.abs(h).max())


def test_sin_alpha2_zero_is_not_available():
    with pytest.raises(ModelNotAvailable, match="sin"):
        general_pieces.monotone_pieces(Manipulator(1.0, 1.5, 0.5, alpha2=0.0))


@pytest.mark.parametrize("m", quick_then_slow([m for m in ORTHOGONAL if m.d3 != m.d4], 7))
def test_regions_agree_with_the_existing_models(m):
    mine, old = general_workspace_regions(m), workspace_regions(m)
    assert mine.counts() == old.counts()
    assert mine.n_regions == old.n_regions


def _check_regions(m):
    reg = general_workspace_regions(m)
    S = np.array([r.sample for r in reg.regions])
    # each region's sample: the count of the sweep = the distinct solutions that Newton's
    # method on the forward kinematics finds from many starts
    brute = [newton_count(m, rho, z) for rho, z in S]
    assert [r.n_ik for r in reg.regions] == brute
    # every count met at random points of the workspace is the count of some region
    rng = np.random.default_rng(4)
    p = m.fk(rng.uniform(-np.pi, np.pi, (200, 3)))
    seen = set(n_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2]).tolist())
    assert seen <= {r.n_ik for r in reg.regions}
    if len(general_cusp_points(m)):
        assert reg.n_ik_max == 4


@pytest.mark.parametrize("m", GENERAL[:2], ids=repr)
def test_region_counts_against_brute_force(m):
    _check_regions(m)


@pytest.mark.slow
@pytest.mark.parametrize("m", random_general(np.random.default_rng(31), 30), ids=repr)
def test_region_counts_against_brute_force_many(m):
    _check_regions(m)


def test_an_example_off_the_paper_twists():
    m = Manipulator(1.0, 2.0, 0.5, alpha2=math.pi / 3, alpha3=math.pi / 2)
    reg = general_workspace_regions(m)
    assert all(r.symmetric for r in reg.regions)  # each region once: no mirror
    assert reg.n_regions == len(reg.regions)
