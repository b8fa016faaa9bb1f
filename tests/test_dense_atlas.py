"""The dense atlas: grid, labels, a tiny run through dask (resumed), the summary."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, cad, classify
from cuspidal.studies import dense_atlas as da


def test_grid_midpoints_and_chunks():
    g = da.Grid(4)
    assert_allclose(g.axis("d3"), [0.3, 0.9, 1.5, 2.1])
    assert_allclose(g.axis("d4"), [0.375, 1.125, 1.875, 2.625])
    pts = g.points(np.arange(g.size))
    assert pts.shape == (64, 3)
    # d4 fastest, then r2, then d3
    assert_allclose(pts[1] - pts[0], [0, 0, 0.75])
    assert_allclose(pts[4] - pts[0], [0, 0.3, 0])
    assert_allclose(pts[16] - pts[0], [0.6, 0, 0])
    cover = np.concatenate([np.arange(a, b) for a, b in g.chunks(10)])
    assert np.array_equal(cover, np.arange(64))


@pytest.mark.parametrize("bad", [0, -3, 2.5, True])
def test_grid_rejects_bad_n(bad):
    with pytest.raises(ValueError, match="n must be"):
        da.Grid(bad)


def test_grid_rejects_bad_indices():
    with pytest.raises(ValueError, match="indices"):
        da.Grid(3).points([27])


def test_labels_agree_with_locate_cell():
    """The float labels of the atlas against the exact root isolation of the CAD."""
    rng = np.random.default_rng(15)
    pts = rng.uniform([0.02, 0.02, 0.02], [2.4, 1.2, 3.0], (25, 3))
    labels = da.label_points(pts)
    for p, lab in zip(pts, labels):
        exact = cad.locate_cell(d3=p[0], d4=p[2], r2=p[1])
        assert tuple(int(v) for v in lab) == exact, (p, lab, exact)


def test_label_zero_on_a_surface():
    # (0.75, 1, 1.25) lies on A_zero (d4^2 = d3^2 + r2^2), (0.625, 0.5, 0.5) on lead_S
    # (d4 (1 + r2^2) = d3), d3 = 1.5 is a zone boundary: exactly, in doubles
    labels = da.label_points([[0.75, 1.0, 1.25], [0.625, 0.5, 0.5], [1.5, 0.55, 1.3]])
    assert labels.tolist() == [[0, 0, 0]] * 3


def test_label_next_to_a_surface_is_exact():
    # the rationals (1/5, 9/10, 1/4) lie on cusp_on_z0_plus (its polynomial is -9 (4 d4 - 1)(4 d4 + 1)
    # / 100 there); the doubles 0.2 and 0.9 are not those rationals: the point is in an open cell
    exact = cad.locate_cell(d3=0.2, d4=0.25, r2=0.9)
    assert tuple(da.label_points([[0.2, 0.9, 0.25]])[0]) == exact


def _tiny_atlas_resumes_and_matches_classify(tmp_path, **where):
    out = tmp_path / "atlas.parquet"
    first = da.run(3, out=out, chunk=10, progress=False, limit=1, **where)
    assert first["chunks_run"] == 1 and not out.exists()
    assert len(list((tmp_path / "atlas.parquet.parts").glob("chunk_*.parquet"))) == 1
    second = da.run(3, out=out, chunk=10, progress=False, **where)
    assert second["chunks_skipped"] == 1 and second["chunks_run"] == 2
    atlas = da.read(out)
    assert np.array_equal(atlas["idx"], np.arange(27))
    g = da.Grid(3)
    assert_allclose(np.column_stack([atlas["d3"], atlas["r2"], atlas["d4"]]), g.points(np.arange(27)))
    for m in range(27):
        d3, r2, d4 = atlas["d3"][m], atlas["r2"][m], atlas["d4"][m]
        status = str(atlas["status"][m])
        try:
            c = classify(Manipulator(d3=d3, d4=d4, r2=r2))
        except RuntimeError:
            assert status in ("unresolved", "error")
            continue
        assert status == ("degenerate" if c.degenerate else "ok")
        assert atlas["n_cusps"][m] == c.n_cusps
        assert atlas["n_ik_max"][m] == c.n_ik_max
        assert bool(atlas["generic"][m]) == c.generic
        assert atlas["n_aspects"][m] == c.n_aspects
        assert atlas["n_nodes"][m] == c.n_nodes
        assert str(atlas["homotopy"][m]) == (c.homotopy or "")
        assert str(atlas["region_counts"][m]) == ";".join(map(str, c.region_counts))
    s = da.summarise(atlas, 3)
    assert s["points"] == 27
    answered = s["status"].get("ok", 0) + s["status"].get("degenerate", 0)
    assert sum(v["points"] for v in s["classes"].values()) == answered


def test_tiny_atlas_through_dask_resumes_and_matches_classify(tmp_path):
    """The run, its resume and its rows, on a scheduler of this process (one
    worker thread: no process to start). The LocalCluster of worker processes
    that ``run`` makes itself is the slow test below."""
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        _tiny_atlas_resumes_and_matches_classify(tmp_path, scheduler=cluster.scheduler_address)


@pytest.mark.slow
def test_tiny_atlas_through_dask_local_cluster_of_processes(tmp_path):
    """The same through ``run``'s own LocalCluster (one worker process, started twice)."""
    _tiny_atlas_resumes_and_matches_classify(tmp_path, workers=1)


def _fake_atlas(rows):
    cols = {k: [] for k in da.COLUMNS}
    for n, r in enumerate(rows):
        base = {"idx": n, "d3": 0.1, "r2": 0.1, "d4": 0.1, "i": 1, "j": 1, "k": 1, "status": "ok",
                "n_cusps": 0, "n_ik_max": 2, "generic": 1, "n_aspects": 2, "n_aspects_merged": 2,
                "n_nodes": 0, "n_regions": 2, "void": 0, "homotopy": "", "region_counts": "0;2",
                "degenerate": "", "message": ""}
        base.update(r)
        for k in da.COLUMNS:
            cols[k].append(base[k])
    return {k: np.array(v) for k, v in cols.items()}


def test_summary_shares_and_mixed_cells():
    atlas = _fake_atlas([
        {}, {}, {"k": 2, "n_cusps": 4, "n_ik_max": 4, "homotopy": "2(1,0)"},
        {"k": 2, "n_cusps": 4, "n_ik_max": 4, "generic": 0},
        {"status": "unresolved", "n_cusps": -1},
    ])
    s = da.summarise(atlas, 1)
    assert s["status"] == {"ok": 4, "unresolved": 1}
    assert s["classes"]["0 cusps, binary, generic"] == {"points": 2, "share": 0.5}
    assert s["classes"]["4 cusps, quaternary, generic"]["share"] == 0.25
    assert set(s["mixed_cells"]) == {"1,1,2"}
    assert set(s["mixed_cells"]["1,1,2"]) == {"generic", "homotopy"}
    assert s["cells"]["1,1,1"]["points"] == 3  # the unresolved point still has its cell
