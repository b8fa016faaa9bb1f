"""locate_cells (float roots, certified inclusion disks, exact fallback) against locate_cell."""
from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest

from cuspidal import cad
from cuspidal.cad import locate_many
from cuspidal.studies.cell_samples import draw_samples

OFFSETS = (1e-12, 1e-6, 1e-3)


def _exact(d3, d4, r2) -> tuple:
    """locate_cell, a boundary as (0, 0, 0)."""
    try:
        return cad.locate_cell(d3=float(d3), d4=float(d4), r2=float(r2))
    except ValueError:
        return (0, 0, 0)


def _agree(pts) -> np.ndarray:
    """Assert locate_cells == locate_cell point by point on rows (d3, r2, d4); the labels."""
    pts = np.asarray(pts, dtype=float)
    got = cad.locate_cells(d3=pts[:, 0], r2=pts[:, 1], d4=pts[:, 2], on_boundary="mark")
    assert got.shape == (len(pts), 3) and got.dtype == np.int64
    want = np.array([_exact(d3, d4, r2) for d3, r2, d4 in pts], dtype=np.int64).reshape(-1, 3)
    bad = np.flatnonzero(np.any(got != want, axis=1))
    assert bad.size == 0, [(tuple(pts[m]), tuple(got[m]), tuple(want[m])) for m in bad[:5]]
    return got


def _near_bounds(cell: cad.Cell, offsets) -> list:
    """Points (d3, r2, d4) at relative distances ``offsets`` on both sides of each bound of the cell.

    The bounds are the exact roots (to 1e-13) at the cell's float sample: the
    zone boundaries in d3, the sections in r2 at d3 and in d4 at (d3, r2).
    """
    out = []
    zones = [z.value for z in cad.cad().zones]
    r2s = [r.value for r in cad.r2_sections(Fraction(cell.d3))]
    d4s = [r.value for r in cad.d4_sections(d3=Fraction(cell.d3), r2=Fraction(cell.r2))]
    for axis, roots, here in ((0, zones, cell.d3), (1, r2s, cell.r2), (2, d4s, cell.d4)):
        below = [r for r in roots if r < here]
        above = [r for r in roots if r > here]
        for b in below[-1:] + above[:1]:
            for off, side in itertools.product(offsets, (-1, 1)):
                p = [cell.d3, cell.r2, cell.d4]
                p[axis] = b * (1 + side * off)
                out.append(p)
    return out


def test_representatives_locate_to_their_cells():
    """The float of each cell's sample lies in the cell (its margins to the bounds are far above 1 ulp)."""
    cells = cad.cells()
    for c in cells:
        for v, lo, hi in ((c.d3, c.d3_lo, c.d3_hi), (c.r2, c.r2_lo, c.r2_hi), (c.d4, c.d4_lo, c.d4_hi)):
            assert min(v - lo, hi - v) > 1e-9 * v
    got = cad.locate_cells(d3=[c.d3 for c in cells], d4=[c.d4 for c in cells], r2=[c.r2 for c in cells])
    assert [tuple(row) for row in got] == [c.label for c in cells]


def test_float_path_decides_almost_every_point():
    """Without the fallback the float roots settle > 99% of a seeded uniform sample of the box."""
    rng = np.random.default_rng(3)
    p = rng.uniform([0.01, 0.01, 0.01], [2.8, 1.5, 3.0], (4000, 3))
    _, ok = locate_many._float_labels(p[:, 0], p[:, 1], p[:, 2])
    assert ok.mean() > 0.99


def test_agrees_near_boundaries_of_some_cells():
    cells = cad.cells()
    pts = []
    for c in cells[::35]:
        pts += _near_bounds(c, (1e-12, 1e-3))
    labels = _agree(pts)
    assert len({tuple(r) for r in labels}) > 5


def test_agrees_on_a_seeded_sample():
    rng = np.random.default_rng(7)
    p = rng.uniform([0.01, 0.01, 0.01], [2.8, 1.5, 3.0], (40, 3))
    _agree(p)


@pytest.mark.slow
def test_agrees_on_points_drawn_in_every_cell():
    rng = np.random.default_rng(11)
    pts = [p for c in cad.cells() for p in draw_samples(c, 3, rng)]
    got = _agree(pts)
    # every cell is met (the draws are inside their cell, locate_cell says so above)
    assert {tuple(r) for r in got} == {c.label for c in cad.cells()}


@pytest.mark.slow
def test_agrees_near_every_boundary():
    pts = []
    for c in cad.cells():
        pts += _near_bounds(c, OFFSETS)
    pts = np.unique(np.array(pts), axis=0)
    _agree(pts)


def test_rounded_coefficients_decide_next_to_d3_equal_1():
    """Next to d3 = 1 a coefficient cancels: the float sums cannot decide, the rounded exact sums can."""
    p = np.array([[0.9997, 0.7944, 1.2136], [1.0001, 0.9066, 1.0952], [1.0002, 1.4026, 1.3979]])
    _, ok = locate_many._float_labels(p[:, 0], p[:, 1], p[:, 2])
    assert not ok.any()
    labels, ok = locate_many._float_labels(p[:, 0], p[:, 1], p[:, 2], rounded=True)
    assert ok.all()
    assert [tuple(r) for r in labels] == [cad.locate_cell(d3=a, d4=c, r2=b) for a, b, c in p]


def test_coefficient_error_bounds_are_consistent():
    """The float sums and the exactly summed, rounded coefficients differ by less than their two bounds."""
    rng = np.random.default_rng(9)
    d3, r2 = rng.uniform(1e-3, 3.0, 50), rng.uniform(1e-3, 2.0, 50)
    level2, level3, _ = locate_many._tables()
    for tab, values in [(t, (d3,)) for t in level2] + [(t, (d3, r2)) for t in level3]:
        powers = tuple(locate_many._powers(v, 8) for v in values)
        c, err = locate_many._coefficients(tab, powers)
        q, qerr = locate_many._rounded_coefficients(tab, values)
        assert np.all(np.abs(c - q) <= err + qerr)


def test_on_boundary_raise_and_mark():
    d3 = [0.21, 1.0, 0.625, 1.5]
    r2 = [0.1, 0.3, 0.5, 0.55]
    d4 = [0.05, 0.3, 0.5, 1.3]
    got = cad.locate_cells(d3=d3, d4=d4, r2=r2, on_boundary="mark")
    assert got.tolist() == [[1, 1, 1], list(cad.BOUNDARY_LABEL), [0, 0, 0], [0, 0, 0]]
    with pytest.raises(cad.OnBoundaryError, match=r"^point 1: .*zone boundary") as info:
        cad.locate_cells(d3=d3, d4=d4, r2=r2)
    assert info.value.surface == "d3 - 1" and info.value.level == 1
    with pytest.raises(cad.OnBoundaryError, match="^point 0: .*lead_S") as info:
        cad.locate_cells(d3=0.625, d4=0.5, r2=0.5)
    assert info.value.level == 3


def test_spurious_critical_value():
    # d3 = 3/7 is a critical value of the projection inside zone 1: the float path defers, the exact
    # one decides
    x = 3 / 7
    assert cad.locate_cells(d3=x, d4=0.05, r2=0.1).tolist() == [list(cad.locate_cell(d3=x, d4=0.05, r2=0.1))]
    _, ok = locate_many._float_labels(np.array([x]), np.array([0.1]), np.array([0.05]))
    assert not ok[0]


def test_shapes_and_broadcasting():
    assert cad.locate_cells(d3=0.21, d4=0.05, r2=0.1).shape == (1, 3)
    assert cad.locate_cells(d3=[], d4=[], r2=[]).shape == (0, 3)
    d4 = np.linspace(0.05, 2.0, 9)
    got = cad.locate_cells(d3=1.97, d4=d4, r2=0.1)
    assert got.tolist() == [list(cad.locate_cell(d3=1.97, d4=v, r2=0.1)) for v in d4]


@pytest.mark.parametrize("kwargs, exc, match", [
    ({"d3": True, "d4": 1.0, "r2": 1.0}, TypeError, "^d3 must be"),
    ({"d3": 1.0, "d4": "1", "r2": 1.0}, TypeError, "^d4 must be"),
    ({"d3": 1.0, "d4": 1.0, "r2": [1 + 2j]}, TypeError, "^r2 must be"),
    ({"d3": [1.0, math.nan], "d4": 1.0, "r2": 1.0}, ValueError, "^d3 must be .* at index 1"),
    ({"d3": 1.0, "d4": [0.5, -1.0], "r2": 1.0}, ValueError, "^d4 must be .*> 0"),
    ({"d3": 1.0, "d4": 1.0, "r2": 0.0}, ValueError, "^r2 must be .*> 0"),
    ({"d3": 1e6, "d4": 1.0, "r2": 1.0}, ValueError, r"^d3 must be in the supported range \[1e-05, 100000\]"),
    ({"d3": [1.0, 2.0], "d4": [1.0, 2.0, 3.0], "r2": 1.0}, ValueError, "one length"),
    ({"d3": [[1.0]], "d4": 1.0, "r2": 1.0}, ValueError, "^d3 must be a number or a 1-D array"),
    ({"d3": 1.0, "d4": 1.0, "r2": 1.0, "on_boundary": "skip"}, ValueError, "^on_boundary must be"),
    ({"d3": 1.0, "d4": 1.0}, TypeError, "missing r2"),
])
def test_bad_input(kwargs, exc, match):
    with pytest.raises(exc, match=match) as info:
        cad.locate_cells(**kwargs)
    assert not isinstance(info.value, cad.OnBoundaryError)


def test_positional_arguments_refused():
    with pytest.raises(TypeError, match=r"d3=\.\.\., d4=\.\.\., r2=\.\.\."):
        cad.locate_cells([2.0], [1.0], [1.5])


def _integer_polynomial(rng) -> tuple[np.ndarray, list]:
    """Integer coefficients (exact in doubles) from integer real roots and Gaussian-integer pairs."""
    real = list(rng.integers(-4, 6, rng.integers(0, 4)))
    coeffs = np.array([1.0])
    for r in real:
        coeffs = np.convolve(coeffs, [1.0, -float(r)])
    for _ in range(rng.integers(0 if real else 1, 3)):
        a, b = int(rng.integers(-3, 4)), int(rng.integers(1, 3))
        coeffs = np.convolve(coeffs, [1.0, -2.0 * a, float(a * a + b * b)])
    return coeffs * int(rng.integers(1, 4)), real


def test_disk_counts_on_polynomials_with_known_roots():
    """Certified counts of roots in (0, x) equal the counts of the known roots; never wrong."""
    rng = np.random.default_rng(5)
    certified = 0
    for _ in range(300):
        c, real = _integer_polynomial(rng)
        x = np.array([float(rng.uniform(0.1, 6.0))])
        disks = locate_many._disks(c[None, :], np.zeros((1, c.size)))
        count, ok = locate_many._count_below(disks, x)
        distinct = set(real)
        if ok[0]:
            certified += 1
            assert count[0] == sum(1 for r in distinct if 0 < r < x[0]), (c, x)
        if any(real.count(r) > 1 and 0 <= r <= x[0] for r in distinct):
            assert not ok[0]  # a double root in [0, x] is never certified
    assert certified > 150


def test_disks_refuse_a_root_at_x_or_a_vanishing_lead():
    c = np.array([[1.0, -6.0, 11.0, -6.0]])  # (z - 1)(z - 2)(z - 3)
    err = np.zeros_like(c)
    disks = locate_many._disks(c, err)
    count, ok = locate_many._count_below(disks, np.array([2.5]))
    assert count.tolist() == [2] and ok.tolist() == [True]
    assert not locate_many._count_below(disks, np.array([2.0]))[1][0]
    lead_unsure = locate_many._disks(np.array([[1e-20, 1.0, -1.0]]), np.array([[1e-19, 0.0, 0.0]]))
    assert not locate_many._count_below(lead_unsure, np.array([5.0]))[1][0]
