"""Tests of cuspidal.studies.examples: Table 4 recomputed and its committed CSV."""

from __future__ import annotations

import functools
from unittest import mock

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, classify, ik, n_ik
from cuspidal.base import paths
from cuspidal.studies import examples
from cuspidal.studies.cellsweep import class_label
from cuspidal.studies.examples import (
    EXAMPLES,
    TABLE4_COLUMNS,
    cell_label,
    cli_command,
    example,
    format_table,
    printed_points,
    printed_table4,
    table4_csv,
    table4_rows,
)


def test_committed_table4_is_regenerated():
    assert paths.data_file("table4.csv").read_text() == table4_csv()


def test_examples_match_printed_parameters():
    printed = printed_table4()
    assert [r["fig"] for r in printed] == list(EXAMPLES)
    for r, p in zip(printed, printed_points()):
        assert r["fig"] == p.label
        assert (r["d3"], r["d4"], r["r2"]) == (p.d3, p.d4, p.r2)
        m = example(p.label)
        assert (m.d3, m.d4, m.r2) == (p.d3, p.d4, p.r2)
    with pytest.raises(AttributeError):
        examples.NOT_A_NAME  # noqa: B018


def test_printed_points_are_frozen_and_lazy():
    import dataclasses
    import subprocess
    import sys

    p = printed_points()[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.d3 = 1.0
    # importing the module reads no file (a non-editable install has no data/)
    code = ("import builtins, io; real = builtins.open\n"
            "def guard(f, *a, **k):\n"
            "    assert 'table4_points' not in str(f), f\n"
            "    return real(f, *a, **k)\n"
            "builtins.open = guard\n"
            "import cuspidal.studies.examples")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)


def test_rows_columns_and_class_rule():
    rows = table4_rows()
    assert [r["fig"] for r in rows] == list("abcdefgh")
    for r in rows:
        assert set(r) == set(TABLE4_COLUMNS)
        if r["n_ik_max"] == 2:
            assert r["class"] == "binary"
        elif not r["generic"]:
            assert r["class"] == "n.g."
        assert r["cuspidal"] == ("Yes" if r["n_cusps"] > 0 else "No")
        assert r["n_aspects_merged"] <= r["n_aspects"]


def test_b_is_quaternary_by_forward_kinematics():
    # four distinct IK solutions at an interior point of the small region,
    # each mapped back onto the point by the forward kinematics
    m = example("b")
    point = np.array([1.018, 0.0, 0.02])
    sols = ik(m, point)
    assert len(sols) == 4 == int(n_ik(m, 1.018, 0.02))
    assert_allclose(m.fk(sols), np.broadcast_to(point, (4, 3)), atol=1e-9)
    assert np.min(np.abs(np.diff(np.sort(sols[:, 2])))) > 1e-3


def test_c_on_d3_eq_d4_and_neighbours():
    c = classify(example("c"))
    assert c.degenerate and not c.generic
    # just above d3 = d4 the F1 lines cross F2 until (d4^2-d3^2)(1-d3)^2 = r2^2 d3^2
    d3, r2 = 0.21, 0.20
    d4_max = np.sqrt(d3**2 + (r2 * d3 / (1 - d3)) ** 2)
    assert not classify(Manipulator(d3, 0.5 * (d3 + d4_max), r2)).generic
    assert classify(Manipulator(d3, d4_max + 0.003, r2)).generic


def test_format_table_and_cli():
    text = format_table([{"x": 1, "y": "ab"}, {"x": 10.5, "y": True}], ["x", "y"])
    assert text.splitlines() == ["x     y", "----  ----", "1     ab", "10.5  true"]
    assert (cli_command(Manipulator(d3=0.21, d4=0.25, r2=0.19))
            == "python -m cuspidal classify --d3 0.21 --d4 0.25 --r2 0.19")
    assert cell_label(example("b")) == "(1,1,6)"
    with pytest.raises(ValueError):
        cell_label(Manipulator(d3=0.5, d4=1.0, r2=0.5))  # on 2*d3 - 1 = 0, a zone boundary
    with pytest.raises(ValueError, match="fig"):
        example("z")
    assert class_label(classify(example("h"))) == "2(1,0)"


# --- the rounding box of a printed point -------------------------------------------

def test_half_unit_of_the_last_printed_digit():
    from fractions import Fraction

    from cuspidal.studies.examples import _half_unit

    assert _half_unit("0.21") == Fraction(1, 200)
    assert _half_unit("1.4") == Fraction(1, 20)
    assert _half_unit("1") == Fraction(1, 2)


@pytest.mark.parametrize("bad", ["-0.2", "abc", "0"])
def test_box_cells_rejects_bad_decimals(bad):
    from cuspidal.studies.examples import box_cells

    with pytest.raises(ValueError, match="d4"):
        box_cells("0.75", bad, "0.52")


def test_rounding_box_of_e_against_a_grid_of_located_points():
    """Every witness lies in the box and in its cell; the cells of a grid of the
    box located exactly (an independent route) are among the cells found."""
    import itertools
    from fractions import Fraction

    from cuspidal import cad
    from cuspidal.studies.examples import rounding_box_cells

    box = rounding_box_cells("e")
    assert box.printed == ("0.75", "0.85", "0.52")
    assert box.lo == (Fraction(745, 1000), Fraction(845, 1000), Fraction(515, 1000))
    for cell, w in box.witnesses.items():
        assert all(lo <= x <= hi for lo, x, hi in zip(box.lo, w, box.hi))
        assert cad.locate_cell(d3=w[0], d4=w[1], r2=w[2]) == cell
    grid = set()
    for u in itertools.product(range(3), repeat=3):
        x = [lo + (hi - lo) * Fraction(t, 2) for lo, hi, t in zip(box.lo, box.hi, u)]
        grid.add(cad.locate_cell(d3=x[0], d4=x[1], r2=x[2]))
    assert grid <= set(box.cells)
    assert cad.locate_cell(d3=0.75, d4=0.85, r2=0.52) in box.cells
    assert box.reaches("(2,3,5)") and box.reaches((2, 3, 5))


def test_a_box_inside_one_cell_reaches_only_it():
    from cuspidal import cad
    from cuspidal.studies.examples import box_cells

    c = next(c for c in cad.cells() if c.label == (3, 1, 6))
    # a box of width 0.0001 around a point well inside (3,1,6) (Table 4 (f))
    box = box_cells("1.1100", "1.4000", "0.1300")
    assert box.cells == ((3, 1, 6),) and c.label == (3, 1, 6)


# --- data/rounding_boxes.csv ----------------------------------------------------------

def _stored_box_lines() -> list[str]:
    return paths.data_file("rounding_boxes.csv").read_text(encoding="utf-8").splitlines()


def test_rounding_boxes_csv_one_box_recomputed():
    """A seeded row of Table 4: its rows of the file are rounding_box_cells, recomputed,
    and read_rounding_boxes gives the same RoundingBox."""
    from cuspidal.base import tables

    stored = examples.read_rounding_boxes()
    assert sorted(stored) == [p.label for p in printed_points()]
    fig = str(np.random.default_rng(2003).choice(sorted(stored)))
    # the exact search (seconds) once: rounding_box_rows calls the same, cached, function
    with mock.patch.object(examples, "rounding_box_cells", functools.cache(examples.rounding_box_cells)):
        text = tables.csv_text(examples.rounding_box_rows([fig]), examples.ROUNDING_BOX_COLUMNS).splitlines()
        assert stored[fig] == examples.rounding_box_cells(fig)
        assert examples.rounding_box_cells.cache_info().misses == 1
    assert text[0] == _stored_box_lines()[0]
    assert text[1:] == [ln for ln in _stored_box_lines()[1:] if ln.startswith(f"{fig},")]


def test_rounding_boxes_csv_witnesses_located():
    """Seeded stored witnesses lie in their box and, located exactly, in their cell."""
    from cuspidal import cad
    from cuspidal.studies.examples import read_rounding_boxes

    boxes = read_rounding_boxes()
    pairs = [(b, cell) for b in boxes.values() for cell in b.cells]
    rng = np.random.default_rng(2004)
    for n in rng.choice(len(pairs), size=8, replace=False):
        b, cell = pairs[n]
        w = b.witnesses[cell]
        assert all(lo <= x <= hi for lo, x, hi in zip(b.lo, w, b.hi))
        assert cad.locate_cell(d3=w[0], d4=w[1], r2=w[2]) == cell
    # the printed point itself lies in a cell its box reaches
    for b in boxes.values():
        d3, d4, r2 = (float(t) for t in b.printed)
        assert b.reaches(cad.locate_cell(d3=d3, d4=d4, r2=r2))


@pytest.mark.slow
def test_committed_rounding_boxes_are_regenerated():
    from cuspidal.base import tables
    from cuspidal.studies.examples import ROUNDING_BOX_COLUMNS, rounding_box_rows

    text = tables.csv_text(rounding_box_rows(), ROUNDING_BOX_COLUMNS)
    assert paths.data_file("rounding_boxes.csv").read_text(encoding="utf-8") == text
