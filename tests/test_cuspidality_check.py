"""data/cuspidality_check.csv (the theorem "cuspidal iff a cusp" on random 3R) against the code.

The file's rows are recomputed for a seeded subset; the rows of the paper's
Figure 1 and Table 4 (a) against the paper, and the known theorem (axes 2 and 3
parallel: no cusp, no posture change) on draws of its own.
"""
from __future__ import annotations

import numpy as np
import pytest

from cuspidal import Manipulator
from cuspidal.studies import cuspidality_check as cc


@pytest.fixture(scope="module")
def stored():
    return cc.read_cuspidality_check()


def test_file_has_every_manipulator_once(stored):
    assert [r["idx"] for r in stored.rows] == list(range(cc.N_MANIPULATORS + cc.N_PARALLEL))
    ms = cc.sample_manipulators() + cc.sample_parallel()
    assert [r["parallel"] for r in stored.rows] == [i >= cc.N_MANIPULATORS for i in range(len(ms))]
    for r, m in zip(stored.rows, ms):
        assert (r["alpha2"], r["alpha3"], r["d3"], r["d4"], r["r2"], r["r3"]) == (
            m.alpha2, m.alpha3, m.d3, m.d4, m.r2, m.r3)


def test_seeded_rows_recomputed(stored):
    rng = np.random.default_rng(3)
    ms = cc.sample_manipulators() + cc.sample_parallel()
    idx = sorted(rng.choice(cc.N_MANIPULATORS, 4, replace=False).tolist())
    idx += [cc.N_MANIPULATORS + int(rng.integers(cc.N_PARALLEL))]
    # the rows whose first search failed too, if any (their retry is longer: one)
    idx += [r["idx"] for r in stored.rows if not r["found"] and r["cusps"]][:1]
    for i in idx:
        assert cc.check_row((i, ms[i])) == stored.rows[i]


def test_every_disagreement_is_explained(stored):
    for r in stored.rows:
        assert (r["agree"] is False) == bool(r["note"]) or r["agree"] is None
        if r["found_by"]:
            assert r["found"] or r["cusps"]  # a retry is only run with a cusp
    c = stored.counts()
    assert sum(c.values()) == sum(r["agree"] is not None for r in stored.rows)
    assert c[(False, True)] == 0  # no posture change without a cusp was found


def test_parallel_axes_rows_of_the_file(stored):
    # the known theorem: axes 2 and 3 parallel, no cusp and no posture change
    par = stored.of(True)
    assert len(par.rows) == cc.N_PARALLEL
    assert all(r["cusps"] == 0 and not r["found"] and r["agree"] for r in par.rows)
    assert "axes 2 and 3 parallel" in par.summary()
    assert len(stored.of(False).rows) == cc.N_MANIPULATORS


def test_summary_and_table(stored):
    s = stored.summary()
    agree = sum(bool(r["agree"]) for r in stored.rows)
    assert s.startswith(f"{agree} of ")
    md = stored.markdown()
    assert md.count("\n") == 4 and str(stored.counts()[(True, True)]) in md


def test_rows_of_the_paper():
    # the paper: Figure 1 has four cusp points (Section 2.2); Table 4 (a) is not cuspidal
    r = cc.check_row((0, Manipulator(2.0, 1.5, 1.0)), retry=False)
    assert (r["cusps"], r["found"], r["agree"]) == (4, True, True)
    r = cc.check_row((0, Manipulator(0.21, 0.05, 0.1)), retry=False)
    assert (r["cusps"], r["found"], r["agree"]) == (0, False, True)


@pytest.mark.parametrize("alpha3", [0.0, np.pi])
def test_parallel_axes_rows(alpha3):
    for m in cc.sample_manipulators(3, seed=9):
        m = Manipulator(m.d3, m.d4, m.r2, m.r3, alpha2=m.alpha2, alpha3=alpha3)
        r = cc.check_row((0, m))
        assert r["cusps"] == 0 and not r["found"] and r["found_by"] == "" and r["agree"]


def test_bad_input():
    with pytest.raises(ValueError, match="n must"):
        cc.sample_manipulators(0)


def test_a_degenerate_design_is_a_row_without_a_verdict():
    # axes 1 and 2 parallel (sin alpha2 = 0): no cusp count, no IK in this model
    r = cc.check_row((0, Manipulator(1.0, 1.2, 0.3, 0.2, alpha2=0.0, alpha3=1.0)))
    assert r["cusps"] is None and r["agree"] is None and r["note"].startswith("degenerate")
    check = cc.CuspidalityCheck((r,))
    assert check.summary().endswith("1 degenerate") and sum(check.counts().values()) == 0
