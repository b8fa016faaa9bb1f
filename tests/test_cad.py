"""Tests of cuspidal.cad: the exact CAD of parameter space (Figure 4)."""
from __future__ import annotations

import json
from collections import Counter
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from cuspidal import cad, paths, symbolic


def _paper():
    with open(paths.data_file("paper_formulas.json"), encoding="utf-8") as fh:
        return json.load(fh)


def test_cells_csv_is_up_to_date():
    with open(paths.data_file("cells.csv"), encoding="utf-8") as fh:
        assert fh.read() == cad.cells_csv()


def test_cell_counts_match_paper():
    cells = cad.cells()
    pap = _paper()["cad"]
    assert len(cells) == pap["cells"] == 105
    per_zone = [len({c.j for c in cells if c.i == i}) for i in range(1, 6)]
    assert per_zone == pap["r2_cells_per_zone"]
    assert set(Counter((c.i, c.j) for c in cells).values()) == {7}
    assert [c.label for c in cells] == sorted(c.label for c in cells)


def test_surfaces():
    surf = cad.separating_surfaces()
    d3, d4, r2 = symbolic.SYM.d3, symbolic.SYM.d4, symbolic.SYM.r2
    assert sp.expand(surf["A_zero"] - (d3**2 - d4**2 + r2**2)) == 0
    assert sp.expand(surf["lead_S"] - (d3 - d4 * (r2**2 + 1))) == 0
    printed = sp.sympify(_paper()["surfaces"]["paper_surface_2"], locals={"d3": d3, "d4": d4, "r2": r2})
    # the printed octic lacks exactly one term, -d4^4 r2^4
    assert sp.expand(surf["disc_S"] - printed) == -(d4**4) * r2**4
    # the tangency of the lines d3 + d4 c3 = 0 is the same surface as cusp_on_z0_minus
    assert sp.expand(cad.other_surfaces()["lines_tangent"] + surf["cusp_on_z0_minus"]) == 0
    zone_polys = {z.name for z in cad.cad().zones}
    assert zone_polys == {"2*d3 - 1", "d3 - 1", "2*d3**2 - 3", "2*d3 - 3"}
    assert sum(cv.spurious for cv in cad.cad().critical_values) == 3


def test_every_sample_point_locates_to_its_cell():
    for c in cad.cells():
        assert cad.locate_cell(c.d3_exact, c.r2_exact, c.d4_exact) == c.label
        assert c.d3_lo < c.d3 < c.d3_hi and c.r2_lo < c.r2 < c.r2_hi and c.d4_lo < c.d4 < c.d4_hi


@pytest.mark.parametrize("bad", [(0.0, 1.0, 1.0), (1.0, -1.0, 1.0), (1.0, 1.0, 0.0), (float("nan"), 1, 1), (1, 1, float("inf"))])
def test_locate_outside_octant_raises(bad):
    with pytest.raises(ValueError):
        cad.locate_cell(*bad)


def test_locate_on_boundary_raises():
    with pytest.raises(ValueError):
        cad.locate_cell(0.5, 0.3, 0.3)  # zone boundary d3 = 1/2
    with pytest.raises(ValueError):
        cad.locate_cell(1.0, 0.3, 0.3)  # zone boundary d3 = 1
    # A_zero: d4 = sqrt(d3^2 + r2^2) = 5/4 for (3/4, 1)
    with pytest.raises(ValueError):
        cad.locate_cell(Fraction(3, 4), Fraction(1), Fraction(5, 4))
    # lead_S: d4 = d3 / (1 + r2^2)
    with pytest.raises(ValueError):
        cad.locate_cell(Fraction(2), Fraction(1), Fraction(1))


def test_spurious_value_is_inside_a_cell():
    # d3 = 3/7 is a critical value of the projection but not a zone boundary
    assert cad.locate_cell(Fraction(3, 7), Fraction(1, 10), Fraction(1, 20))[0] == 1


def test_simplest_between():
    assert cad.simplest_between(Fraction(0), Fraction(1, 2)) == Fraction(1, 3)
    assert cad.simplest_between(Fraction(1, 3), Fraction(1, 2)) == Fraction(2, 5)
    assert cad.simplest_between(Fraction(5, 2), float("inf")) == 3


def test_surface_distance():
    d = cad.surface_distance("A_zero", 0.75, 1.0, 1.25)
    assert d == pytest.approx(0.0, abs=1e-15)
    name, dist = cad.nearest_surface(0.21, 0.1, 0.05)
    assert name in cad.separating_surfaces() and dist > 0


@pytest.mark.slow
def test_cad_from_scratch_is_fast():
    import time

    cad.cad.cache_clear()
    cad.elimination.cache_clear()
    for f in (symbolic.forward_kinematics, symbolic.det_jacobian, symbolic.ik_relation, symbolic.quartic,
              symbolic.cusp_sextic, symbolic.critical_curve_R_Z):
        f.cache_clear()
    t0 = time.process_time()
    c = cad.cad()
    assert len(c.cells) == 105
    assert time.process_time() - t0 < 10.0
