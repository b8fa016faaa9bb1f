"""``data/split_cells.csv``: the cells of the CAD cut, exactly, by ``d4 = d3``
(genericity, aspects, homotopy class change) and by ``nodes_on_z0`` (the
nodes reach ``z = 0``: the number of nodes and the void change).

Checks, each by its own route:

* the file is what :func:`cuspidal.cad.split_cells` computes (the 3-D CAD
  refined by the surface);
* the cells the surface meets are found again from the surface itself: a
  2-D CAD of the plane ``d4 = d3`` (coordinates ``d3, r2``) with the
  level-3 surfaces restricted to it and the zone boundaries, whose open
  cells' samples, lifted to ``(d3, r2, d4 = d3)``, are located exactly by
  :func:`cuspidal.cad.locate_cell`;
* in every listed cell, two points on either side of the surface, found by
  halving the distance to it until both are in the cell, are classified
  differently by :func:`cuspidal.classify`;

the node surface is derived again (the resultant of ``Z = 0`` with the
spheres of the nodes); rational points on it (a rational parametrisation of
its conics ``d4 = const``) lie in listed cells; and the sweep
(``data/samples.csv``) confirms the list: every cell it found mixed in
genericity, aspects or homotopy class is cut by ``d4 = d3``; every cell mixed
in the void, or in the number of nodes between two even counts (nodes come
in pairs ``(rho, +-z)``), is cut by ``nodes_on_z0``, and where the sweep has
points on both sides of it, the numbers of nodes on the two sides differ.
"""
from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import pytest
import sympy as sp

from cuspidal import cad, classify
from cuspidal.base import paths, tables
from cuspidal.cad.flintpoly import to_flint, univariate
from cuspidal.cad.projection import project
from cuspidal.cad.roots import positive_roots, samples, stack
from cuspidal.model import symbolic_family
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.symbolic_family import SYM
from cuspidal.singular import surfaces
from cuspidal.studies import cellsweep

SURFACE = "d4_eq_d3"
NODES = "nodes_on_z0"


def _listed(surface: str = SURFACE) -> set[tuple[int, int, int]]:
    rows = tables.read_csv(paths.data_file("split_cells.csv"))
    assert rows and {r["surface"] for r in rows} == {SURFACE, NODES}
    return {(int(r["i"]), int(r["j"]), int(r["k"])) for r in rows if r["surface"] == surface}


@lru_cache(maxsize=None)
def _plane_points() -> dict:
    """``label -> (d3, r2)``: one point of the plane ``d4 = d3`` in each cell it meets."""
    c = cad.cad()
    on_plane = {}
    for n, e in c.level3.items():  # restricted to d4 = d3, factored; d3, r2 > 0 dropped
        factors = [g for g, _ in sp.factor_list(sp.expand(e.subs(SYM.d4, SYM.d3)))[1]
                   if not g.is_Symbol]
        on_plane.update({f"{n}[{m}]": to_flint(g) for m, g in enumerate(factors)})
    plane = {**on_plane, **c.level2_flint}
    level1 = {n: e["poly"] for n, e in project(plane, "r2").items() if e["kept"]}
    for z in c.zones:  # the zone boundaries, unless the projection has them already
        f = c.level1_flint[z.name]
        if not any(g == f or g == -f for g in level1.values()):
            level1[z.name] = f
    crit = positive_roots({n: univariate(f, "d3") for n, f in level1.items()}, "d3")
    found: dict = {}
    for x3 in samples(crit):
        for x2 in samples(stack(plane, "r2", {"d3": x3})):
            label = cad.locate_cell(d3=x3, r2=x2, d4=x3)  # OnBoundaryError would fail the test
            found.setdefault(label, (x3, x2))
    return found


@pytest.mark.slow
def test_file_is_what_the_code_computes():
    expected = tables.csv_text(cad.split_cells(), cellsweep.SPLIT_COLUMNS)
    assert paths.data_file("split_cells.csv").read_text(encoding="utf-8") == expected


def test_the_plane_meets_exactly_the_listed_cells():
    assert set(_plane_points()) == _listed()


def test_sweep_mixed_cells_are_listed():
    hom = tables.read_csv(paths.data_file("homogeneity.csv"))
    mixed = set(cellsweep.mixed_cells(hom))
    assert mixed, "the sweep found no mixed cell: the check would be empty"
    assert mixed <= _listed()
    void = set(cellsweep.mixed_cells(hom, ("void",)))
    pairs = {(int(r["i"]), int(r["j"]), int(r["k"])) for r in hom if r["property"] == "n_nodes"
             and sum(int(v) % 2 == 0 for v in r["values"].split(";")) >= 2}
    assert void and pairs
    assert void | pairs <= _listed(NODES)


def test_node_surface_is_where_the_nodes_reach_z0():
    P, co = symbolic_family.quartic()
    a, b, d, e = (co[k] for k in "abde")
    S = SYM
    sphere = (S.R - S.d4**2) ** 2 - ((S.d3 - 1) ** 2 + S.r2**2) * ((S.d3 + 1) ** 2 + S.r2**2)
    node = sp.expand(e * b**2 - a * d**2).subs(S.Z, 0)     # e b^2 = a d^2 at Z = 0
    res = sp.factor_list(sp.resultant(node, sp.expand(sphere), S.R))[1]
    p = surfaces.surface(NODES).polynomial
    assert any(sp.expand(f - p) == 0 or sp.expand(f + p) == 0 for f, _ in res)


@pytest.mark.slow  # about 5 s: a few hundred exact locations
def test_rational_points_of_the_node_surface_lie_in_listed_cells():
    p = surfaces.surface(NODES).polynomial
    found = set()
    for q in (Fraction(n, 10) for n in range(2, 31) if n != 10):
        a = q * q - 1
        for m in range(1, 25):
            t = -Fraction(m, 4)
            x3, x2 = q * (t * t - a) / (t * t + a), -2 * a * t / (t * t + a)
            if x3 <= 0 or x2 <= 0:
                continue
            rat = lambda v: sp.Rational(v.numerator, v.denominator)  # noqa: E731
            assert p.subs({SYM.d3: rat(x3), SYM.d4: rat(q), SYM.r2: rat(x2)}) == 0
            try:
                found.add(cad.locate_cell(d3=x3, r2=x2, d4=q))
            except cad.OnBoundaryError:
                continue
    assert len(found) >= 10 and found <= _listed(NODES)


def test_the_sweep_sees_the_nodes_change_across_the_surface():
    f = surfaces.surface(NODES)
    sides: dict = {}
    for r in tables.read_csv(paths.data_file("samples.csv")):
        if r["status"] == "ok":
            c = (int(r["i"]), int(r["j"]), int(r["k"]))
            s = f.value(float(r["d3"]), float(r["d4"]), float(r["r2"])) > 0
            sides.setdefault(c, {}).setdefault(s, set()).add(r["n_nodes"])
    both = {c: v for c, v in sides.items() if len(v) == 2}
    assert set(both) <= _listed(NODES) and len(both) >= 30
    assert all(v[True].isdisjoint(v[False]) for v in both.values())


def _sides(label, x3: Fraction, x2: Fraction):
    """Points ``(d3, r2, d3 -+ h)`` in the cell ``label``, ``h`` halved until both are."""
    h = Fraction(1, 8) * x3
    for _ in range(60):
        lo, hi = x3 - h, x3 + h
        if (cad.locate_cell(d3=x3, r2=x2, d4=lo) == label
                and cad.locate_cell(d3=x3, r2=x2, d4=hi) == label):
            return lo, hi
        h /= 2
    raise AssertionError(f"no points on both sides of d4 = d3 in {label}")


@pytest.mark.slow
def test_the_two_sides_are_classified_differently():
    for label in sorted(_listed()):
        x3, x2 = _plane_points()[label]
        lo, hi = _sides(label, x3, x2)
        below = classify(Manipulator(float(x3), float(lo), float(x2)))
        above = classify(Manipulator(float(x3), float(hi), float(x2)))
        key = lambda c: (c.generic, c.n_aspects, c.homotopy)  # noqa: E731
        assert key(below) != key(above), label
