"""Tests of cuspidal.cad: the exact CAD of parameter space (Figure 4)."""
from __future__ import annotations

import csv
import doctest
import importlib
import json
import math
from collections import Counter
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cuspidal import cad
from cuspidal.base import paths
from cuspidal.model import symbolic_family

D3, D4, R2 = symbolic_family.SYM.d3, symbolic_family.SYM.d4, symbolic_family.SYM.r2


def _paper():
    with open(paths.data_file("paper_formulas.json"), encoding="utf-8") as fh:
        return json.load(fh)


def test_committed_cells_csv_agrees_with_cells():
    """data/cells.csv holds the cells of cad.cells(): labels, exact samples, bounds."""
    with open(paths.data_file("cells.csv"), encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    cells = cad.cells()
    assert len(rows) == len(cells)
    for r, c in zip(rows, cells):
        assert (int(r["i"]), int(r["j"]), int(r["k"])) == c.label
        for v in ("d3", "r2", "d4"):
            assert Fraction(r[f"{v}_exact"]) == getattr(c, f"{v}_exact")
            for side in ("lo", "hi"):
                assert r[f"{v}_{side}_poly"] == getattr(c, f"{v}_{side}_poly")
                assert_allclose(float(r[f"{v}_{side}"]), getattr(c, f"{v}_{side}"), rtol=1e-11)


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
    assert sp.expand(surf["A_zero"] - (D3**2 - D4**2 + R2**2)) == 0
    assert sp.expand(surf["lead_S"] - (D3 - D4 * (R2**2 + 1))) == 0
    printed = sp.sympify(_paper()["surfaces"]["paper_surface_2"], locals={"d3": D3, "d4": D4, "r2": R2})
    # the printed octic lacks exactly one term, -d4^4 r2^4
    assert sp.expand(surf["disc_S"] - printed) == -(D4**4) * R2**4
    # the tangency of the lines d3 + d4 c3 = 0 with F2, written by hand, is cusp_on_z0_minus
    tangency = (D4**2 - D3**2) * (1 - D3) ** 2 - R2**2 * D3**2
    assert sp.expand(tangency + surf["cusp_on_z0_minus"]) == 0
    assert sp.expand(cad.other_surfaces()["lines_tangent"] - tangency) == 0
    assert cad.PAPER_NAMES == {"A_zero": "paper_surface_1", "disc_S": "paper_surface_2"}


def _section_counter():
    """The number of positive real roots in r2 of the level-2 polynomials at d3,
    by numerical root finding (mpmath, 40 digits), not the exact isolation.

    Every level-2 polynomial is even in r2, so the roots are counted in
    u = r2^2 > 0.  At d3 = 1 two roots in u meet at u = 0, so in double
    precision they drown in rounding errors; 40 digits resolve them.
    """
    u = sp.Symbol("u")
    funs = []
    for e in cad.cad().level2.values():
        if not e.has(R2):
            continue
        assert sp.expand(e - e.subs(R2, -R2)) == 0  # even in r2
        funs.append(sp.lambdify(D3, sp.Poly(sp.expand(e).subs(R2, sp.sqrt(u)), u).all_coeffs(), "mpmath"))

    def count(d3: float) -> int:
        with mpmath.workdps(40):
            x = mpmath.mpf(d3)
            n = 0
            for f in funs:
                for r in mpmath.polyroots(f(x), maxsteps=200, extraprec=200):
                    n += bool(abs(mpmath.im(r)) < mpmath.mpf(10) ** -30 * (1 + abs(r)) and mpmath.re(r) > 0)
            return n

    return count


def _bisect_jump(count, lo: float, hi: float) -> float:
    """The d3 in ``(lo, hi)`` where ``count`` changes (one change), to ~1e-11."""
    below = count(lo)
    assert count(hi) != below, (lo, hi)
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if count(mid) == below else (lo, mid)
    return 0.5 * (lo + hi)


def test_zone_boundaries_by_independent_routes():
    """The zone boundaries d3 = 1/2, 1, sqrt(3/2), 3/2, by routes other than the exact isolation.

    d3 = 1/2 and d3 = 1 by hand: on A_zero (d4^2 = d3^2 + r2^2) the tangency
    (d4^2 - d3^2)(1 - d3)^2 - r2^2 d3^2 is r2^2 (1 - 2 d3), zero at d3 = 1/2
    for every r2; its coefficient of d4^2, (1 - d3)^2, vanishes at d3 = 1.
    All four: the number of r2-sections (mpmath roots, :func:`_section_counter`)
    changes across each, where bisection from a bracket of width 0.02 finds
    it, with the paper's numbers of r2-cells per zone inside the zones.  That
    it changes nowhere else in (0, 3) is the slow test below.
    """
    tangency = (D4**2 - D3**2) * (1 - D3) ** 2 - R2**2 * D3**2
    on_a_zero = sp.factor(sp.expand(tangency.subs(D4**2, D3**2 + R2**2)))
    assert sp.expand(on_a_zero - R2**2 * (1 - 2 * D3)) == 0
    assert sp.factor(sp.Poly(sp.expand(tangency), D4).coeff_monomial(D4**2)) == (D3 - 1) ** 2

    count = _section_counter()
    # brackets of width 0.0205: no bisection point is exactly a boundary (d3 = 1 is
    # degenerate for the root finder)
    brackets = [(0.49, 0.5105), (0.99, 1.0105), (1.21, 1.2305), (1.49, 1.5105)]
    jumps = [_bisect_jump(count, lo, hi) for lo, hi in brackets]
    assert_allclose(jumps, [0.5, 1.0, math.sqrt(1.5), 1.5], atol=1e-9)
    assert_allclose([z.value for z in cad.cad().zones], jumps, atol=1e-9)
    inside = [0.25, 0.75, 1.1, 1.35, 2.0]  # one d3 in each zone
    assert [count(x) + 1 for x in inside] == _paper()["cad"]["r2_cells_per_zone"]


@pytest.mark.slow
def test_zone_boundaries_are_the_only_changes_of_the_section_count():
    """The number of r2-sections changes at the four zone boundaries and nowhere
    else on a grid of (0, 3) of step 0.02 (so the three other critical values
    are spurious), with the paper's numbers of r2-cells per zone."""
    count = _section_counter()
    grid = np.arange(0.01, 3.0, 0.02)
    counts = np.array([count(x) for x in grid])
    jumps = [_bisect_jump(count, grid[a], grid[a + 1]) for a in np.flatnonzero(np.diff(counts))]
    assert_allclose(jumps, [0.5, 1.0, math.sqrt(1.5), 1.5], atol=1e-9)
    assert [int(n) + 1 for n in np.unique(counts)[::-1]] == _paper()["cad"]["r2_cells_per_zone"]
    assert sum(cv.spurious for cv in cad.cad().critical_values) == len(cad.cad().critical_values) - len(jumps)


def test_every_sample_point_locates_to_its_cell():
    for c in cad.cells():
        assert cad.locate_cell(d3=c.d3_exact, d4=c.d4_exact, r2=c.r2_exact) == c.label
        assert c.d3_lo < c.d3 < c.d3_hi and c.r2_lo < c.r2 < c.r2_hi and c.d4_lo < c.d4 < c.d4_hi


def test_locate_cell_is_keyword_only():
    with pytest.raises(TypeError, match=r"d3=\.\.\., d4=\.\.\., r2=\.\.\."):
        cad.locate_cell(2, 1, 1.5)
    with pytest.raises(TypeError, match="missing r2"):
        cad.locate_cell(d3=2, d4=1.5)


@pytest.mark.parametrize("bad", [(0.0, 1.0, 1.0), (1.0, -1.0, 1.0), (1.0, 1.0, 0.0),
                                 (float("nan"), 1, 1), (1, 1, float("inf"))])
def test_locate_outside_octant_raises(bad):
    d3, r2, d4 = bad
    with pytest.raises(ValueError) as info:
        cad.locate_cell(d3=d3, d4=d4, r2=r2)
    assert not isinstance(info.value, cad.OnBoundaryError)


@pytest.mark.parametrize("point, surface, level", [
    ((Fraction(1, 2), Fraction(3, 10), Fraction(3, 10)), "2*d3 - 1", 1),  # zone boundary d3 = 1/2
    ((1.0, 0.3, 0.3), "d3 - 1", 1),  # zone boundary d3 = 1
    # A_zero: d4 = sqrt(d3^2 + r2^2) = 5/4 for (3/4, 1)
    ((Fraction(3, 4), Fraction(1), Fraction(5, 4)), "A_zero", 3),
    # lead_S: d4 = d3 / (1 + r2^2)
    ((Fraction(2), Fraction(1), Fraction(1)), "lead_S", 3),
    ((0.625, 0.5, 0.5), "lead_S", 3),
])
def test_locate_on_boundary_raises(point, surface, level):
    d3, r2, d4 = point
    with pytest.raises(cad.OnBoundaryError) as info:
        cad.locate_cell(d3=d3, d4=d4, r2=r2)
    assert info.value.surface == surface and info.value.level == level
    assert surface in str(info.value) and isinstance(info.value, ValueError)


def test_zone_boundary_message():
    with pytest.raises(ValueError, match=r"^d3 = 1\.5 is a zone boundary \(root of 2\*d3 - 3\)$"):
        cad.locate_cell(d3=1.5, d4=1.3, r2=0.55)


def test_spurious_value_is_inside_a_cell():
    # d3 = 3/7 is a critical value of the projection but not a zone boundary
    assert cad.locate_cell(d3=Fraction(3, 7), d4=Fraction(1, 20), r2=Fraction(1, 10))[0] == 1


def test_sections_are_the_cell_bounds():
    for c in cad.cells():
        if c.k != 1:
            continue
        s2 = cad.r2_sections(c.d3_exact)
        lower = [0.0] + [r.value for r in s2]
        upper = [r.value for r in s2] + [math.inf]
        assert (lower[c.j - 1], upper[c.j - 1]) == (c.r2_lo, c.r2_hi)
        s3 = cad.d4_sections(d3=c.d3_exact, r2=c.r2_exact)
        n_d4_cells = sum(1 for x in cad.cells() if (x.i, x.j) == (c.i, c.j))
        assert len(s3) == n_d4_cells - 1
        assert s3[0].value == c.d4_hi and s3[0].name == c.d4_hi_poly


def test_simplest_between():
    assert cad.simplest_between(Fraction(0), Fraction(1, 2)) == Fraction(1, 3)
    assert cad.simplest_between(Fraction(1, 3), Fraction(1, 2)) == Fraction(2, 5)
    assert cad.simplest_between(Fraction(5, 2), float("inf")) == 3


@pytest.mark.parametrize("name", ["cuspidal.cad.roots", "cuspidal.cad.locate"])
def test_docstring_examples(name):
    res = doctest.testmod(importlib.import_module(name), optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.attempted > 0 and res.failed == 0


@pytest.mark.slow
def test_cad_from_scratch_is_fast():
    import time

    cad.cad.cache_clear()
    cad.elimination.cache_clear()
    for f in (symbolic_family.forward_kinematics, symbolic_family.det_jacobian,
              symbolic_family.ik_relation, symbolic_family.quartic,
              symbolic_family.cusp_sextic, symbolic_family.critical_curve_R_Z):
        f.cache_clear()
    t0 = time.process_time()
    c = cad.cad()
    assert len(c.cells) == 105
    assert time.process_time() - t0 < 10.0
