"""Tests of cuspidal.studies.comparison: the comparison with the paper's tables, its
reason codes, the count of agreeing cells and the paper's claims."""
from __future__ import annotations

import pytest

from cuspidal.base import paths, tables
from cuspidal.studies import cellsweep, comparison
from cuspidal.studies.comparison import Reason


def _read(name):
    return tables.read_csv(paths.data_file(name))


def _row(**kw):
    base = dict(i=1, j=1, k=1, d3=0.5, r2=0.5, d4=0.5, n_cusps=0, n_ik_max=2, generic="true",
                n_aspects=2, n_aspects_merged=2, homotopy="", status="ok")
    base.update(kw)
    return base


def test_paper_tables_layout():
    rows = comparison.read_paper_tables()
    keys = [(int(r["i"]), int(r["j"]), int(r["k"])) for r in rows]
    assert len(keys) == len(set(keys)) == 105
    # 5 zones with 5, 4, 3, 2, 1 cells in (d3, r2), 7 cells over each (Section 3)
    expected = {(i, j, k) for i, nj in zip(range(1, 6), (5, 4, 3, 2, 1))
                for j in range(1, nj + 1) for k in range(1, 8)}
    assert set(keys) == expected
    by_cusps = {n: sum(int(r["n_cusps"]) == n for r in rows) for n in (0, 2, 4)}
    assert by_cusps == {0: 32, 2: 36, 4: 37}  # Tables 1, 2, 3 as printed
    assert {r["homotopy"] for r in rows} == {"", "2(1,0)"}


def test_comparison_file_follows_from_classification():
    hom = _read("homogeneity.csv")
    comp = comparison.compare_with_paper(_read("classification.csv"), comparison.read_paper_tables(),
                                         hom)
    text = tables.csv_text(comp, comparison.COMPARISON_COLUMNS)
    assert paths.data_file("comparison.csv").read_text(encoding="utf-8") == text
    # the sentence is a function of the code (and of the number of samples)
    n_samples = {(h["i"], h["j"], h["k"], h["property"]): h["n_samples"] for h in hom}
    for r in comp:
        n = n_samples[(str(r["i"]), str(r["j"]), str(r["k"]), r["property"])]
        assert r["reason"] == comparison.reason_text(r["code"], n)
        assert (r["code"] is Reason.AGREE) == (r["agree"] == "true")


def test_reason_codes():
    paper = [dict(i=1, j=1, k=1, n_cusps=4, n_ik_max=4, generic="false", n_aspects=4, homotopy="")]
    cls = [_row(n_cusps=4, n_ik_max=4, generic="false", n_aspects=5, n_aspects_merged=4)]
    hom = [dict(i=1, j=1, k=1, property=p, n_samples=1, constant="true", values="x", counts="1",
                representative="x") for p in cellsweep.PROPERTIES]
    comp = comparison.compare_with_paper(cls, paper, hom)
    bad = [r for r in comp if r["agree"] == "false"]
    assert [(r["property"], r["code"]) for r in bad] == [("n_aspects", Reason.CONVENTION)]
    cls = [_row(n_cusps=0, n_ik_max=2, generic="false", n_aspects=4, n_aspects_merged=4)]
    hom[0] = dict(hom[0], constant="false", values="0;4")
    comp = {r["property"]: r for r in comparison.compare_with_paper(cls, paper, hom)}
    assert comp["n_cusps"]["code"] is Reason.NON_HOMOGENEOUS
    assert comp["n_ik_max"]["code"] is Reason.PAPER_ERROR
    assert comp["n_ik_max"]["reason"].endswith("(1 samples and the representative)")
    assert comp["homotopy"]["code"] is Reason.AGREE
    assert comparison.compare_with_paper([], paper)[0]["code"] is Reason.NOT_COMPUTED
    no_hom = comparison.compare_with_paper(cls, paper)
    assert {r["code"] for r in no_hom if r["agree"] == "false"} == {Reason.NO_HOMOGENEITY}


def test_every_reason_has_text_and_word():
    assert set(comparison.REASON_TEXT) == set(Reason) == set(comparison.REASON_SHORT)


def test_compare_tables_counts():
    paper = [dict(i=1, j=1, k=1, n_cusps=0, n_ik_max=2, generic="true", n_aspects=2, homotopy=""),
             dict(i=1, j=1, k=2, n_cusps=0, n_ik_max=2, generic="true", n_aspects=2, homotopy="")]
    # the paper's n_aspects is compared with the merged count; yes/no is true/false
    cls = [_row(n_aspects=3, n_aspects_merged="2.0", generic="Yes")]
    assert comparison.compare_tables(cls, paper) == {"cells": 2, "agree": 1, "differ": 0,
                                                     "missing": 1}
    assert comparison.compare_tables(cls, paper, n_cusps=2)["cells"] == 0


def test_check_claims_counts_counterexamples():
    rows = [_row(), _row(k=2, n_ik_max=4, homotopy="4(1,0)", n_aspects=4, n_aspects_merged=4),
            _row(k=3, status="classify failed")]
    res = {r["key"]: r for r in comparison.check_claims(rows)}
    assert res["S4-0cusps"]["verdict"] == "fails"
    assert res["S4-0cusps"]["n_premise"] == 2
    assert res["S4-0cusps"]["cells"] == "(1,1,2)"
    assert res["S4-0cusps"]["example"].startswith("d3=0.5, r2=0.5, d4=0.5: 0 cusps, quaternary")
    assert res["S4-one-class"]["verdict"] == "fails"
    assert res["S4-2cusps"]["verdict"] == "vacuous"
    # the one binary row has 2 aspects: "can have 2 or 4 aspects" holds only in part
    assert res["S6-binary"]["verdict"] == "holds in part"
    assert res["S6-binary"]["not_seen"] == "4 aspects"
    both = [_row(), _row(k=2, n_aspects=4, n_aspects_merged=4)]
    res = {r["key"]: r for r in comparison.check_claims(both)}
    assert res["S6-binary"]["verdict"] == "holds" and res["S6-binary"]["not_seen"] == ""
    with pytest.raises(ValueError, match="aspect_col"):
        comparison.check_claims([], aspect_col="aspects")


# --- the paper's errors, checked by independent routes -------------------------------

def _paper_error_cells(prop):
    comp = comparison.compare_with_paper(_read("classification.csv"), comparison.read_paper_tables(),
                                         _read("homogeneity.csv"))
    return sorted({(r["i"], r["j"], r["k"]) for r in comp
                   if r["property"] == prop and r["code"] is Reason.PAPER_ERROR})


@pytest.mark.slow
def test_quaternary_where_the_paper_says_binary():
    """Table 4 (b) and the representatives printed binary but computed
    quaternary have a point with four IK solutions: each reaches the point by
    forward kinematics, and a scan of theta3 counts the same four."""
    import numpy as np

    from cuspidal import Manipulator, ik, workspace_regions

    from ._brute import theta3_scan_count

    cls = {(int(r["i"]), int(r["j"]), int(r["k"])): r for r in _read("classification.csv")}
    cells = _paper_error_cells("n_ik_max")
    assert cells  # the chapter's claim: some cells printed binary are quaternary
    points = [(0.21, 0.25, 0.19)] + [tuple(float(cls[c][x]) for x in ("d3", "d4", "r2")) for c in cells]
    for d3, d4, r2 in points:
        m = Manipulator(d3=d3, d4=d4, r2=r2)
        reg = [g for g in workspace_regions(m).regions if g.n_ik == 4]
        assert reg, (d3, d4, r2)
        rho, z = reg[0].sample
        sols = ik(m, np.array([rho, 0.0, z]))
        assert len(sols) == 4
        np.testing.assert_allclose(m.fk(sols), np.broadcast_to([rho, 0.0, z], (4, 3)), atol=1e-9)
        assert theta3_scan_count(d3, d4, r2, rho, z) == 4


@pytest.mark.slow
def test_four_cusps_where_the_paper_says_two():
    """In the cells printed with 2 cusps but computed with 4, the critical
    curves of the representative turn back four times."""
    from cuspidal import Manipulator

    from ._brute import critical_curve_reversals

    cls = {(int(r["i"]), int(r["j"]), int(r["k"])): r for r in _read("classification.csv")}
    cells = _paper_error_cells("n_cusps")
    assert cells
    for c in cells:
        r = cls[c]
        m = Manipulator(d3=float(r["d3"]), d4=float(r["d4"]), r2=float(r["r2"]))
        assert critical_curve_reversals(m) == int(r["n_cusps"]) == 4, c
