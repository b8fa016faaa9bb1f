"""Tests of cuspidal.studies.cellsweep: the data/ files of the Analysis chapter are
re-derived from the library, and the closed-form surfaces are checked against
the library's crossing points."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal import Manipulator, cad, is_generic, non_smooth_points
from cuspidal.base import paths, tables, tolerances
from cuspidal.cli.command import CELLS_COLUMNS
from cuspidal.studies import cellsweep
from cuspidal.studies.cell_samples import draw_samples

from ._brute import n_crossings_predicted

NUMERIC = ("d3", "r2", "d4")


def _read(name):
    return tables.read_csv(paths.data_file(name))


def _same_rows(computed, stored, columns):
    assert len(computed) == len(stored)
    for c, s in zip(computed, stored):
        for col in columns:
            cv, sv = tables.format_value(c[col]) if not isinstance(c[col], str) else c[col], s[col]
            if col in NUMERIC:
                assert_allclose(float(cv), float(sv), rtol=1e-12, err_msg=f"{col} of {s}")
            else:
                assert cv == sv, f"{col}: recomputed {cv!r}, stored {sv!r} in row {s}"


@pytest.fixture(scope="module")
def cells():
    return cellsweep.cad_cells()


def test_cells_csv_is_the_cad(cells):
    stored = _read("cells.csv")
    assert list(stored[0]) == list(CELLS_COLUMNS)
    assert [(int(r["i"]), int(r["j"]), int(r["k"])) for r in stored] == [c.label for c in cells]
    text = tables.csv_text(({c: getattr(x, c) for c in CELLS_COLUMNS} for x in cad.cells()),
                           CELLS_COLUMNS, tables.DIGITS12)
    assert paths.data_file("cells.csv").read_text(encoding="utf-8") == text


def test_read_cells_are_the_cad(cells):
    """read_cells gives the labels and the exact sample points of cad.cells()."""
    rows = cellsweep.read_cells()
    assert [r["label"] for r in rows] == [c.label for c in cells]
    for r, c in zip(rows, cells):
        assert (r["d3_exact"], r["r2_exact"], r["d4_exact"]) == (c.d3_exact, c.r2_exact, c.d4_exact)
        assert float(r["d3_exact"]) == c.d3 and float(r["d4_exact"]) == c.d4


# --- data/classification.csv ---------------------------------------------------

@pytest.mark.slow
def test_classification_csv_recomputed(cells):
    """The 105 representatives, re-classified now, give data/classification.csv."""
    stored = _read("classification.csv")
    recomputed = cellsweep.classify_cells(cells)
    assert len(recomputed) == len(cells) == 105
    _same_rows(recomputed, stored, cellsweep.CLASSIFICATION_COLUMNS)


def test_representatives_are_good(cells):
    stored = _read("classification.csv")
    for r in stored:
        d3, r2, d4 = (float(r[c]) for c in NUMERIC)
        assert cad.locate_cell(d3=d3, r2=r2, d4=d4) == (int(r["i"]), int(r["j"]), int(r["k"]))
        dist = cellsweep.property_surface_distances(d3, d4, r2)
        assert min(dist.values()) > tolerances.REPRESENTATIVE_TOL, (r, min(dist.items(), key=lambda x: x[1]))
        assert r["degenerate"] == ""
    moved = [r for r in stored if r["note"]]
    assert all("G0: d4 = d3" in r["note"] for r in moved)


# --- the sweep --------------------------------------------------------------------

@pytest.mark.slow
def test_sweep_subset_rederived(cells):
    """A seeded subset of the sweep (three cells, all their points) is re-derived."""
    stored = _read("samples.csv")
    pick = [c for c in cells if c.label in {(1, 2, 6), (1, 3, 4), (3, 1, 6)}]
    again = cellsweep.sweep(pick, n=cellsweep.DEFAULT_N, seed=cellsweep.DEFAULT_SEED,
                            workers=1, progress=False)
    keys = {c.label for c in pick}
    subset = [r for r in stored if (int(r["i"]), int(r["j"]), int(r["k"])) in keys]
    _same_rows(again, subset, cellsweep.SAMPLE_COLUMNS)


def test_samples_inside_their_cells(cells):
    rng = np.random.default_rng(7)
    for c in [cells[i] for i in rng.choice(len(cells), 4, replace=False)]:
        pts = draw_samples(c, 3, np.random.default_rng([1, *c.label]))
        for d3, r2, d4 in pts:
            assert cad.locate_cell(d3=d3, r2=r2, d4=d4) == c.label


def test_sweep_size_and_status():
    stored = _read("samples.csv")
    assert len(stored) >= 5250
    per_cell = {}
    for r in stored:
        per_cell.setdefault((r["i"], r["j"], r["k"]), []).append(r["status"])
    assert len(per_cell) == 105
    assert min(len(v) for v in per_cell.values()) >= 50


def test_homogeneity_file_follows_from_samples():
    hom = cellsweep.homogeneity(_read("samples.csv"), _read("classification.csv"))
    _same_rows(hom, _read("homogeneity.csv"), cellsweep.HOMOGENEITY_COLUMNS)


def test_bad_arguments(cells):
    with pytest.raises(ValueError, match="n must be"):
        cellsweep.sweep(cells[:1], n=0)
    with pytest.raises(ValueError, match="workers must be"):
        cellsweep.sweep(cells[:1], n=1, workers=0)


def test_classification_row_and_class_label():
    from cuspidal import classify

    c = classify(Manipulator(d3=2.0, d4=1.5, r2=1.0))
    row = cellsweep.classification_row(c)
    assert set(cellsweep.PROPERTIES) <= set(row)
    assert row["n_cusps"] == c.n_cusps and row["homotopy"] == (c.homotopy or "")
    assert row["cuspidal"] == ("Yes" if c.n_cusps > 0 else "No")
    assert row["class"] == cellsweep.class_label(c)


# --- the surfaces that are not in the CAD ------------------------------------------

positive = st.floats(min_value=0.02, max_value=2.5, allow_nan=False, allow_infinity=False)


@settings(max_examples=200, deadline=None)
@given(positive, positive, positive)
def test_crossing_count_closed_form(d3, r2, d4):
    """The closed-form crossing conditions agree with the library's crossing
    points, away from the surfaces where the count changes."""
    dist = cellsweep.property_surface_distances(d3, d4, r2)
    tangency = ("G0: d4 = d3", "CAD cusp_on_z0_minus", "CAD cusp_on_z0_plus")
    assume(min(dist[k] for k in tangency) >= 1e-6)
    m = Manipulator(d3, d4, r2)
    assert n_crossings_predicted(d3, d4, r2) == len(non_smooth_points(m))
    assert is_generic(m) == (n_crossings_predicted(d3, d4, r2) == 0 and d4 != d3)


