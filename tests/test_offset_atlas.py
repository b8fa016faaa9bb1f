"""Tests of cuspidal.offset_atlas: cusp thresholds in r3, cusp maps, cell breaks."""
from __future__ import annotations

import numpy as np
import pytest

from cuspidal import Manipulator, count_cusps, cusp_points
from cuspidal.offset_atlas import cell_breaks, count_from_thresholds, cusp_maps, cusp_thresholds


def test_thresholds_give_count_cusps_for_every_r3():
    """The step function of the thresholds (companion roots, one computation)
    against count_cusps (Sturm chains on the intervals of H > 0, per r3)."""
    rng = np.random.default_rng(71)
    p = rng.uniform(0.05, 3.0, (4000, 3))
    thr = cusp_thresholds(p[:, 0], p[:, 1], p[:, 2])
    assert thr.shape == (4000, 6)
    for r3 in (0.0, 0.01, 0.05, 0.3, -0.3, 1.0, 3.0):
        ref = count_cusps(p[:, 0], p[:, 1], p[:, 2], r3)
        got = count_from_thresholds(thr, r3)
        assert np.mean(got == ref) > 0.999, r3


def test_a_threshold_is_where_a_cusp_pair_is_born():
    """Just above a positive threshold two more cusps exist than just below
    (checked with cusp_points, which builds the configurations)."""
    rng = np.random.default_rng(72)
    seen = 0
    for p in rng.uniform(0.1, 2.5, (60, 3)):
        thr = cusp_thresholds(*p)
        for s in thr[np.isfinite(thr) & (thr > 0.05) & (thr < 2.0)]:
            below = len(cusp_points(Manipulator(*p, r3=0.98 * s)))
            above = len(cusp_points(Manipulator(*p, r3=1.02 * s)))
            if np.sum(np.abs(thr - s) < 0.03 * s) == 1:  # no other threshold nearby
                assert above == below + 2, (p, s)
                seen += 1
    assert seen >= 5


def test_cusp_maps_and_validation():
    maps = cusp_maps([0.0, 0.3], names=["r2-0.5"], n=20)
    counts = maps["r2-0.5"]["counts"]
    g = maps["r2-0.5"]["grid"]
    assert counts[0.0].shape == (20, 20)
    assert counts[0.0].tolist() == count_cusps(g["d3"], g["d4"], g["r2"]).tolist()
    assert np.all(counts[0.3] >= counts[0.0])
    with pytest.raises(ValueError, match="names must be"):
        cusp_maps([0.1], names=["nope"], n=4)
    with pytest.raises(ValueError, match="r3 must be"):
        count_from_thresholds(np.zeros(6), np.nan)
    with pytest.raises(ValueError, match="d3 must be"):
        cusp_thresholds(-1.0, 1.0, 1.0)


def test_cell_breaks():
    breaks = cell_breaks((0.05, 1.0))
    assert len(breaks) > 50
    by = {b.cell: b for b in breaks}
    assert len(by) == len(breaks)
    firsts = [b.first_break for b in breaks]
    assert firsts == sorted(firsts)
    for b in breaks:
        # below the first break the cell has one count, its count at r3 = 0
        if np.isfinite(b.first_break) and b.first_break > 0.05:
            assert b.counts[0.05] == (b.count0,)
        if b.first_break < 0.05:
            # some point changed by then (it may have become homogeneous again)
            assert b.counts[0.05] != (b.count0,)
        assert min(b.counts[1.0]) >= b.count0  # counts never decrease with |r3|
