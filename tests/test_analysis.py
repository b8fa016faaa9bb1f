"""Tests of cuspidal.analysis: the data/ files of the Analysis chapter are
re-derived from the library and compared, and the closed-form surfaces are
checked against the library's crossing points."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, analysis, crossing_points, is_generic

NUMERIC = ("d3", "r2", "d4")


def _same_rows(computed, stored, columns):
    assert len(computed) == len(stored)
    for c, s in zip(computed, stored):
        for col in columns:
            cv, sv = analysis._fmt(c[col]) if not isinstance(c[col], str) else c[col], s[col]
            if col in NUMERIC:
                assert_allclose(float(cv), float(sv), rtol=1e-12, err_msg=f"{col} of {s}")
            else:
                assert cv == sv, f"{col}: recomputed {cv!r}, stored {sv!r} in row {s}"


@pytest.fixture(scope="module")
def cells():
    return analysis.cad_cells()


# --- the transcription of the paper -------------------------------------------

def test_paper_tables_layout():
    rows = analysis.read_csv("paper_tables.csv")
    keys = [(int(r["i"]), int(r["j"]), int(r["k"])) for r in rows]
    assert len(keys) == len(set(keys)) == 105
    # 5 zones with 5, 4, 3, 2, 1 cells in (d3, r2), 7 cells over each (Section 3)
    expected = {(i, j, k) for i, nj in zip(range(1, 6), (5, 4, 3, 2, 1))
                for j in range(1, nj + 1) for k in range(1, 8)}
    assert set(keys) == expected
    by_cusps = {n: sum(int(r["n_cusps"]) == n for r in rows) for n in (0, 2, 4)}
    assert by_cusps == {0: 32, 2: 36, 4: 37}  # Tables 1, 2, 3 as printed
    assert {r["homotopy"] for r in rows} == {"", "2(1,0)"}


# --- data/classification.csv ---------------------------------------------------

@pytest.mark.slow
def test_classification_csv_recomputed(cells):
    """The 105 representatives, re-classified now, give data/classification.csv."""
    stored = analysis.read_csv("classification.csv")
    recomputed = analysis.classify_cells(cells)
    assert len(recomputed) == len(cells) == 105
    _same_rows(recomputed, stored, analysis.CLASSIFICATION_COLUMNS)


def test_representatives_are_good(cells):
    stored = analysis.read_csv("classification.csv")
    for r in stored:
        d3, r2, d4 = (float(r[c]) for c in NUMERIC)
        assert analysis._locate(d3, r2, d4) == (int(r["i"]), int(r["j"]), int(r["k"]))
        dist = analysis.surface_distances(d3, r2, d4)
        assert min(dist.values()) > analysis.REPRESENTATIVE_TOL, (r, min(dist.items(), key=lambda x: x[1]))
        assert r["degenerate"] == ""
    moved = [r for r in stored if r["note"]]
    assert all("G0: d4 = d3" in r["note"] for r in moved)


# --- the sweep --------------------------------------------------------------------

@pytest.mark.slow
def test_sweep_subset_rederived(cells):
    """A seeded subset of the sweep (three cells, all their points) is re-derived."""
    stored = analysis.read_csv("samples.csv")
    pick = [c for c in cells if c.key in {(1, 2, 6), (1, 3, 4), (3, 1, 6)}]
    again = analysis.sweep(pick, n=analysis.DEFAULT_N, seed=analysis.DEFAULT_SEED,
                           workers=1, progress=False)
    keys = {c.key for c in pick}
    subset = [r for r in stored if (int(r["i"]), int(r["j"]), int(r["k"])) in keys]
    _same_rows(again, subset, analysis.SAMPLE_COLUMNS)


def test_samples_inside_their_cells(cells):
    rng = np.random.default_rng(7)
    for c in [cells[i] for i in rng.choice(len(cells), 4, replace=False)]:
        pts = analysis.draw_samples(c, 3, np.random.default_rng([1, *c.key]))
        for d3, r2, d4 in pts:
            assert analysis._locate(d3, r2, d4) == c.key


def test_sweep_size_and_status():
    stored = analysis.read_csv("samples.csv")
    assert len(stored) >= 5250
    per_cell = {}
    for r in stored:
        per_cell.setdefault((r["i"], r["j"], r["k"]), []).append(r["status"])
    assert len(per_cell) == 105
    assert min(len(v) for v in per_cell.values()) >= 50


def test_homogeneity_and_comparison_files_follow_from_samples():
    samples = analysis.read_csv("samples.csv")
    cls = analysis.read_csv("classification.csv")
    hom = analysis.homogeneity(samples, cls)
    stored = analysis.read_csv("homogeneity.csv")
    _same_rows(hom, stored, analysis.HOMOGENEITY_COLUMNS)
    comp = analysis.compare_with_paper(cls, analysis.read_csv("paper_tables.csv"), stored)
    _same_rows(comp, analysis.read_csv("comparison.csv"), analysis.COMPARISON_COLUMNS)


def test_bad_arguments(cells):
    with pytest.raises(ValueError, match="n must be"):
        analysis.sweep(cells[:1], n=0)
    with pytest.raises(ValueError, match="workers must be"):
        analysis.sweep(cells[:1], n=1, workers=0)
    with pytest.raises(ValueError, match="aspect_col"):
        analysis.check_claims([], aspect_col="aspects")


# --- the surfaces that are not in the CAD ------------------------------------------

positive = st.floats(min_value=0.02, max_value=2.5, allow_nan=False, allow_infinity=False)


@settings(max_examples=200, deadline=None)
@given(positive, positive, positive)
def test_crossing_count_closed_form(d3, r2, d4):
    """The closed-form crossing conditions (module docstring) agree with the
    library's crossing points, away from the surfaces where the count changes."""
    dist = analysis.surface_distances(d3, r2, d4)
    if min(v for k, v in dist.items() if k.startswith("G")) < 1e-6:
        return
    m = Manipulator(d3, d4, r2)
    assert analysis.n_crossings_predicted(d3, r2, d4) == len(crossing_points(m))
    assert is_generic(m) == (analysis.n_crossings_predicted(d3, r2, d4) == 0 and d4 != d3)


def test_genericity_surface_gradients():
    rng = np.random.default_rng(3)
    for d3, r2, d4 in rng.uniform(0.1, 2.0, (20, 3)):
        for name, (p, g) in analysis.genericity_surfaces(d3, r2, d4).items():
            if not math.isfinite(p):
                continue
            h = 1e-6
            num = []
            for e in np.eye(3):
                pp = analysis.genericity_surfaces(*(np.array([d3, r2, d4]) + h * e))[name][0]
                pm = analysis.genericity_surfaces(*(np.array([d3, r2, d4]) - h * e))[name][0]
                num.append((pp - pm) / (2 * h))
            assert_allclose(g, num, rtol=1e-5, atol=1e-7, err_msg=name)


# --- claims and the comparison logic -----------------------------------------------

def _row(**kw):
    base = dict(i=1, j=1, k=1, d3=0.5, r2=0.5, d4=0.5, n_cusps=0, n_ik_max=2, generic="true",
                n_aspects=2, n_aspects_merged=2, homotopy="", status="ok")
    base.update(kw)
    return base


def test_check_claims_counts_counterexamples():
    rows = [_row(), _row(k=2, n_ik_max=4, homotopy="4(1,0)", n_aspects=4, n_aspects_merged=4),
            _row(k=3, status="classify failed")]
    res = {r["key"]: r for r in analysis.check_claims(rows)}
    assert res["S4-non-cuspidal-binary"]["verdict"] == "fails"
    assert res["S4-non-cuspidal-binary"]["n_premise"] == 2
    assert res["S4-non-cuspidal-binary"]["cells"] == "(1,1,2)"
    assert res["S4-one-class"]["verdict"] == "fails"
    assert res["S4-2cusps"]["verdict"] == "vacuous"
    assert res["S6-binary"]["verdict"] == "holds"


def test_compare_reasons():
    paper = [dict(i=1, j=1, k=1, n_cusps=4, n_ik_max=4, generic="false", n_aspects=4, homotopy="")]
    cls = [_row(n_cusps=4, n_ik_max=4, generic="false", n_aspects=5, n_aspects_merged=4)]
    hom = [dict(i=1, j=1, k=1, property=p, n_samples=1, constant="true", values="x", counts="1",
                representative="x") for p in analysis.PROPERTIES]
    comp = analysis.compare_with_paper(cls, paper, hom)
    bad = [r for r in comp if r["agree"] == "false"]
    assert [r["property"] for r in bad] == ["n_aspects"]
    assert bad[0]["reason"].startswith("aspect-counting convention")
    cls = [_row(n_cusps=0, n_ik_max=2, generic="false", n_aspects=4, n_aspects_merged=4)]
    hom[0] = dict(hom[0], constant="false", values="0;4")
    comp = {r["property"]: r for r in analysis.compare_with_paper(cls, paper, hom)}
    assert comp["n_cusps"]["reason"].startswith("non-homogeneous cell: the paper's value holds")
    assert comp["n_ik_max"]["reason"].startswith("probable error in the paper")
