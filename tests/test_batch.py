"""Tests of cuspidal.classification.batch: ``classify_many`` against the certified ``classify``.

The reference is ``data/classify_sample.csv`` (:mod:`cuspidal.studies.classify_sample`),
written by ``classify`` point by point (``cuspidal data sample``), never by
``classify_many``: 7,000 points uniform over the dense atlas box, 3,000
log-uniform over the supported range and 100 within 1e-9 to 1e-3 (relative) of
each of the 15 surfaces of the catalogue.  The quick tests check
``classify_many`` against every row (with ``classify``, on the points handed
to it, replaced by the row of the file, so that the routing is checked
without 10^3 live calls) and a seeded subset of the rows against live
``classify``; the slow tests redo both live on every row.
"""
from __future__ import annotations

from collections import Counter
from types import SimpleNamespace

import numpy as np
import pytest

from cuspidal import classify, classify_many
from cuspidal.base import tables
from cuspidal.classification import batch
from cuspidal.singular import surfaces
from cuspidal.studies.classify_sample import (
    FIELDS,
    N_BOX,
    N_LOG,
    N_NEAR,
    classify_row,
    read_classify_sample,
)


@pytest.fixture(scope="module")
def rows():
    return read_classify_sample()


def _resolved(rows):
    return [r for r in rows if r["status"] == "ok"]


def _columns(rows):
    return [np.array([float(r[k]) for r in rows]) for k in ("d3", "d4", "r2")]


def _from_row(r):
    """A stand-in of ``classify``'s result, read back from a row of the file."""
    def parse(f, text):
        if f == "region_counts":
            return tuple(int(v) for v in text.split(";"))
        if f in ("homotopy", "degenerate"):
            return text or None
        if f in ("generic", "void", "cuspidal"):
            return text == "true"
        return int(text)
    return SimpleNamespace(**{f: parse(f, r[f]) for f in FIELDS})


def _disagreements(rows, out):
    bad = []
    for i, r in enumerate(rows):
        diff = [f for f in FIELDS if tables.format_value(out[f][i]) != r[f]]
        if diff:
            bad.append((r["idx"], r["kind"], diff))
    return bad


def test_sample_file_has_every_kind(rows):
    kinds = Counter(r["kind"].split(":")[0] for r in rows)
    assert kinds == {"box": N_BOX, "log": N_LOG, "near": N_NEAR * len(surfaces.CATALOGUE)}
    near = Counter(r["kind"] for r in rows if r["kind"].startswith("near:"))
    assert near == {f"near:{s.name}": N_NEAR for s in surfaces.CATALOGUE}
    # classify resolves every row except some log-uniform ones at extreme ratios of the
    # lengths (68 of the 3,000 when written: r2 or d3 below 1e-3 times the others)
    unresolved = [r for r in rows if r["status"] != "ok"]
    assert all(r["kind"] == "log" for r in unresolved) and len(unresolved) <= 0.03 * N_LOG


def test_against_every_row_of_the_file(rows, monkeypatch):
    """classify_many equals classify on 100 % of the resolved rows (10,000 random
    points and 1,500 near the 15 surfaces); the points it hands to classify get
    the row of the file here (live in the slow test)."""
    ok = _resolved(rows)
    by_point = {tuple(float(r[k]) for k in ("d3", "d4", "r2")): r for r in ok}
    batch.region_table()  # built by the real classify (cached) before it is replaced
    monkeypatch.setattr(batch, "classify", lambda m: _from_row(by_point[m.params]))
    out = classify_many(*_columns(ok))
    assert _disagreements(ok, out) == []
    # the near-surface points are where the fallback is used, the random ones mostly not
    kind = np.array([r["kind"].split(":")[0] for r in ok])
    assert out["fallback"][kind == "near"].mean() > 0.1
    assert out["fallback"][kind == "box"].mean() < 0.05


def test_domain_regions_differ_only_in_the_region_fields(rows):
    """With regions="domain" only the points near a surface of degeneracy (or at
    extreme ratios) go to classify; every field but the two of the regions is still
    classify's on every row, and the region fields differ only next to the three
    surfaces of BATCH_REGION_BAND or at ratios above BATCH_REGION_RATIO."""
    ok = _resolved(rows)
    d3, d4, r2 = _columns(ok)
    vals, hand = batch._block(d3, d4, r2, sweep=False)
    vals_sweep, hand_sweep = batch._block(d3, d4, r2, sweep=True)
    assert not (hand & ~hand_sweep).any()
    kind = np.array([r["kind"].split(":")[0] for r in ok])
    assert hand[kind == "box"].mean() < 0.005
    for i in np.flatnonzero(~hand):
        r = ok[i]
        diff = {f for f in FIELDS if tables.format_value(vals[f][i]) != r[f]}
        assert diff <= {"n_regions", "region_counts"}, (r, diff)
        if diff:
            assert hand_sweep[i], r


def test_seeded_rows_against_live_classify(rows):
    """The file is classify's: a seeded subset of 100 rows recomputed live."""
    rng = np.random.default_rng(7)
    pick = rng.choice(len(rows), 100, replace=False)
    for i in sorted(pick):
        r = rows[i]
        again = classify_row((int(r["idx"]), r["kind"], float(r["d3"]), float(r["d4"]), float(r["r2"])))
        assert {k: tables.format_value(v) for k, v in again.items()} == r, r


@pytest.mark.slow
def test_every_row_against_live_classify(rows):
    for r in rows:
        again = classify_row((int(r["idx"]), r["kind"], float(r["d3"]), float(r["d4"]), float(r["r2"])))
        assert {k: tables.format_value(v) for k, v in again.items()} == r, r


@pytest.mark.slow
def test_every_row_live(rows):
    """classify_many itself (its fallback calling classify) on every resolved row."""
    ok = _resolved(rows)
    out = classify_many(*_columns(ok))
    assert _disagreements(ok, out) == []


def test_degenerate_points_get_classify_exactly():
    # Table 4 (c) (d3 = d4) and a point of cusp_on_z0_plus: the degenerate label included
    d3, r2 = 0.5, 0.3
    z0p = d3 * np.hypot(d3 + 1, r2) / (1 + d3)
    pts = [(0.21, 0.21, 0.2), (d3, float(z0p), r2)]
    out = classify_many(*np.array(pts).T)
    assert out["fallback"].all()
    for i, p in enumerate(pts):
        c = classify(p)
        assert c.degenerate is not None
        for f in FIELDS:
            want = ";".join(map(str, c.region_counts)) if f == "region_counts" else getattr(c, f)
            assert out[f][i] == want, (p, f)


def test_broadcasting_and_shapes():
    d3 = np.array([[0.21], [1.36]])
    d4 = np.array([0.05, 0.75, 1.54])
    out = classify_many(d3, d4, 0.35)
    assert out["n_cusps"].shape == (2, 3) and out["homotopy"].shape == (2, 3)
    flat = classify_many(np.repeat(d3.ravel(), 3), np.tile(d4, 2), np.full(6, 0.35))
    for f in (*FIELDS, "fallback"):
        assert out[f].ravel().tolist() == flat[f].tolist(), f
    one = classify_many(2.0, 1.5, 1.0)  # the paper's Figure 1
    assert one["n_cusps"].shape == () and int(one["n_cusps"]) == 4
    assert one["homotopy"].item() == "2(1,0)" and one["region_counts"].item() == "0;2;4"
    empty = classify_many(np.zeros(0) + 1.0, [], [])
    assert empty["n_cusps"].shape == (0,)


def test_offset_falls_back_to_classify():
    pts = [(0.21, 0.25, 0.19, 1.0), (2.0, 1.5, 1.0, 0.3), (1.36, 0.75, 0.35, 0.0)]
    d3, d4, r2, r3 = np.array(pts).T
    out = classify_many(d3, d4, r2, r3)
    assert out["fallback"].tolist()[:2] == [True, True]
    for i, p in enumerate(pts):
        c = classify(p)
        for f in FIELDS:
            want = ";".join(map(str, c.region_counts)) if f == "region_counts" else getattr(c, f)
            assert out[f][i] == want, (p, f)


@pytest.mark.parametrize("kw, exc, words", [
    ({"d3": "1"}, TypeError, "d3 must be"),
    ({"d4": [True, 1.0]}, TypeError, "d4 must be"),
    ({"r2": 1j}, TypeError, "r2 must be"),
    ({"d3": -1.0}, ValueError, "d3 must be finite real numbers > 0"),
    ({"d4": [1.0, np.nan]}, ValueError, "d4 must be"),
    ({"r2": 1e-6}, ValueError, "r2 must be in the supported range [1e-05, 100000]"),
    ({"d3": [1.0, 2e5]}, ValueError, "d3 must be in the supported range"),
    ({"r3": np.inf}, ValueError, "r3 must be"),
    ({"r3": 1e-7}, ValueError, "r3 must be 0 or of absolute value in the supported range"),
    ({"r3": "0"}, TypeError, "r3 must be"),
    ({"d3": [1.0, 2.0], "d4": [1.0, 2.0, 3.0]}, ValueError, "must broadcast"),
])
def test_bad_input(kw, exc, words):
    args = {"d3": 1.0, "d4": 1.0, "r2": 1.0, **kw}
    with pytest.raises(exc) as info:
        classify_many(**args)
    assert words in str(info.value)


def test_region_table_from_representatives():
    """One entry per domain of topology_domains(lines=True), each classify's at its
    representative (recomputed here)."""
    from cuspidal import criteria

    table = batch.region_table()
    domains = criteria.topology_domains(n=40, lines=True)
    assert sorted(table) == sorted(d.code for d in domains)
    d = domains[0]
    c = classify(d.representative)
    assert table[d.code] == (c.n_regions, ";".join(map(str, c.region_counts)))


def test_cell_key_against_locate_cell():
    """The key cell (cuspidal.cad.locate_cells) against locate_cell point by point on a
    seeded sample of the box, with a point on the zone boundary d3 = 1 marked (0, 0, 0)."""
    from cuspidal.cad import OnBoundaryError, locate_cell

    rng = np.random.default_rng(11)
    d3, d4, r2 = rng.uniform([0.01, 0.01, 0.01], [2.4, 3.0, 1.2], (40, 3)).T
    d3[0] = 1.0
    out = classify_many(d3, d4, r2, cell=True)
    assert out["cell"].shape == (40, 3)
    for m in range(40):
        try:
            want = locate_cell(d3=float(d3[m]), d4=float(d4[m]), r2=float(r2[m]))
        except (OnBoundaryError, ValueError):
            want = (0, 0, 0)
        assert tuple(out["cell"][m]) == tuple(want), m
    assert tuple(out["cell"][0]) == (0, 0, 0)
    grid = classify_many(np.array([[0.21], [1.36]]), np.array([0.05, 0.75]), 0.35, cell=True)
    assert grid["cell"].shape == (2, 2, 3)
    assert "cell" not in classify_many(1.0, 1.5, 0.5)
    with pytest.raises(TypeError, match="cell must be"):
        classify_many(1.0, 1.5, 0.5, cell="yes")
