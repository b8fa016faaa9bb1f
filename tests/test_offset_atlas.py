"""Tests of cuspidal.studies.offset_atlas: cusp thresholds in r3, cusp maps, cell breaks."""
from __future__ import annotations

import numpy as np
import pytest

from cuspidal import Manipulator, count_cusps, cusp_points
from cuspidal.studies.offset_atlas import (
    cell_breaks,
    count_from_thresholds,
    cusp_maps,
    cusp_thresholds,
)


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


def test_type_rows_match_classify():
    from cuspidal import classify
    from cuspidal.studies.offset_atlas import TYPE_COLUMNS, type_rows

    rows = type_rows("r2-0.5", 0.3, 2)
    assert len(rows) == 4
    for r in rows:
        assert set(r) == set(TYPE_COLUMNS)
        c = classify(Manipulator(r["d3"], r["d4"], r["r2"], 0.3))
        assert (r["n_cusps"], r["n_ik_max"], r["generic"]) == (c.n_cusps, c.n_ik_max, c.generic)
        assert r["n_cusps"] == count_cusps(r["d3"], r["d4"], r["r2"], 0.3)
    with pytest.raises(ValueError, match="name must be"):
        type_rows("nope", 0.3, 2)


def test_committed_types_file():
    """data/offset_atlas_types.csv: the cusp counts are count_cusps', and the
    translation's consequences hold at every grid point: the numbers of cusps
    and of solutions never decrease with |r3|."""
    from cuspidal.studies import atlas
    from cuspidal.studies.offset_atlas import read_types

    types = read_types()
    offs = sorted({off for _, off in types})
    assert offs[0] == 0.0 and len(offs) >= 3
    for name in atlas.SLICES:
        prev = None
        for off in offs:
            d = types[(name, off)]
            assert np.array_equal(d["n_cusps"], count_cusps(d["d3"], d["d4"], d["r2"], off))
            ok = d["n_ik_max"] >= 0
            if prev is not None:
                both = ok & (prev["n_ik_max"] >= 0)
                assert np.all(d["n_ik_max"][both] >= prev["n_ik_max"][both]), (name, off)
                assert np.all(d["n_cusps"] >= prev["n_cusps"])
            prev = d
        lab = types[(name, 0.0)]
        assert np.all(lab["i"] >= 0) and lab["i"].shape == lab["n_cusps"].shape
