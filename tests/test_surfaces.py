"""Tests of cuspidal.singular.surfaces: the one catalogue of separating surfaces."""
from __future__ import annotations

import csv
import doctest
import importlib
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

from cuspidal import Manipulator, cad, classify
from cuspidal.base import paths
from cuspidal.model import symbolic_family
from cuspidal.singular import surfaces
from cuspidal.singular.surfaces import CATALOGUE, surface

D3, D4, R2 = symbolic_family.SYM.d3, symbolic_family.SYM.d4, symbolic_family.SYM.r2
classify_mod = importlib.import_module("cuspidal.classification.degeneracy")

#: The tangency of the singular lines d3 + d4 cos theta3 = 0 with the curves
#: F2 at theta2 = pi (-) and 0 (+), written by hand (chapter 4 of the book).
TANGENCY = {
    "-": (D4**2 - D3**2) * (1 - D3) ** 2 - R2**2 * D3**2,
    "+": (D4**2 - D3**2) * (1 + D3) ** 2 - R2**2 * D3**2,
}


def test_catalogue_entries_are_well_formed():
    names = [s.name for s in CATALOGUE]
    assert len(set(names)) == len(names)
    keys = [k for s in CATALOGUE for k in {s.name, s.label, *s.aliases}]
    assert len(set(keys)) == len(keys), "a name, label or alias names two surfaces"
    polys = [sp.Poly(s.polynomial, D3, D4, R2) for s in CATALOGUE]
    for s, p in zip(CATALOGUE, polys):
        assert p.domain == sp.ZZ and p.total_degree() >= 1, s.name
        assert s.role in {"cusps", "projection", "genericity", "nodes"} and s.meaning.endswith("."), s.name
    # no polynomial twice (up to a constant): duplicates are aliases
    for (a, pa), (b, pb) in [(x, y) for i, x in enumerate(zip(names, polys)) for y in list(zip(names, polys))[i + 1:]]:
        assert not sp.cancel(pa.as_expr() / pb.as_expr()).is_number, (a, b)


def test_catalogue_is_the_cads_polynomials():
    """Every CAD polynomial (levels 3, 2, non-spurious 1) is a catalogue entry, exactly, and back."""
    c = cad.cad()
    zone_names = {z.name for z in c.zones}
    cad_polys = {**{(n, 3): e for n, e in c.level3.items()}, **{(n, 2): e for n, e in c.level2.items()},
                 **{(n, 1): e for n, e in c.level1.items() if n in zone_names}}
    for (name, level), e in cad_polys.items():
        s = surface(name)
        assert level in s.levels, name
        assert sp.expand(s.polynomial - e) == 0, name
    for s in CATALOGUE:
        for level in s.levels:
            assert any(lv == level and surface(n) is s for n, lv in cad_polys), (s.name, level)
    assert {s.name for s in CATALOGUE if not s.levels} == {"d4_eq_d3", "nodes_on_z0"}
    for name in cad.separating_surfaces():
        assert surface(name).levels
    assert cad.PAPER_NAMES == {s.name: s.paper_name for s in CATALOGUE if s.paper_name}


def test_tangency_is_one_surface_under_its_old_names():
    minus = surface("cusp_on_z0_minus")
    for alias in ("G-", "G-: (d4^2 - d3^2)(1 - d3)^2 = r2^2 d3^2", "lines_tangent",
                  "cusp_on_z0_minus: F1 line tangent to F2 at theta2 = pi"):
        assert surface(alias) is minus
    assert surface("G+") is surface("cusp_on_z0_plus")
    # the CAD's elimination (a cusp at z = 0) and the hand-written tangency are one polynomial
    assert sp.expand(minus.polynomial + TANGENCY["-"]) == 0
    assert sp.expand(surface("cusp_on_z0_plus").polynomial + TANGENCY["+"]) == 0
    assert sp.expand(cad.other_surfaces()["lines_tangent"] - TANGENCY["-"]) == 0
    assert surface("G0: d4 = d3") is surface("d3 = d4 (the F1 lines appear)") is surface("d4_eq_d3")


def test_unknown_name_and_bad_roles():
    with pytest.raises(KeyError, match="no surface 'nope'"):
        surface("nope")
    with pytest.raises(ValueError, match="roles must be among"):
        surfaces.surface_distances(1.0, 1.0, 1.0, roles=("cuspz",))


_MP = {s.name: sp.lambdify((D3, D4, R2), s.polynomial, "mpmath") for s in CATALOGUE}


def _central_difference(name: str, x: tuple) -> list:
    """Central differences of p in 40-digit arithmetic (step 1e-15: error ~1e-30)."""
    with mpmath.workdps(40):
        h = mpmath.mpf(10) ** -15
        out = []
        for i in range(3):
            xp = [mpmath.mpf(v) for v in x]
            xm = list(xp)
            xp[i] += h
            xm[i] -= h
            out.append(float((_MP[name](*xp) - _MP[name](*xm)) / (2 * h)))
        return out


def _abs_poly(name: str, x: tuple) -> float:
    """A bound on the size of the terms of grad p (scale of its rounding errors)."""
    p = sp.Poly(surface(name).polynomial, D3, D4, R2)
    return float(sum(abs(int(c)) * max(m) * math.prod(v**e for v, e in zip(x, m)) / min(x)
                     for m, c in p.terms()))


def _gradient_matches_central_differences(d3, d4, r2):
    for s in CATALOGUE:
        g = s.gradient(d3, d4, r2)
        fd = _central_difference(s.name, (d3, d4, r2))
        assert_allclose(g, fd, rtol=0, atol=1e-13 * _abs_poly(s.name, (d3, d4, r2)), err_msg=s.name)


_LENGTH = st.floats(0.05, 3.0)


@given(d3=_LENGTH, d4=_LENGTH, r2=_LENGTH)
@settings(max_examples=20, deadline=None)
def test_analytic_gradient_matches_central_differences(d3, d4, r2):
    _gradient_matches_central_differences(d3, d4, r2)


@pytest.mark.slow
@given(d3=_LENGTH, d4=_LENGTH, r2=_LENGTH)
@settings(max_examples=60, deadline=None)
def test_analytic_gradient_matches_central_differences_more_points(d3, d4, r2):
    _gradient_matches_central_differences(d3, d4, r2)


def test_distances_take_the_public_order():
    # A_zero: d3^2 - d4^2 + r2^2 vanishes at (d3, d4, r2) = (3/4, 5/4, 1)
    a = surface("A_zero")
    assert a.distance(0.75, 1.25, 1.0) == 0.0
    # at (d3, d4, r2) = (3/4, 1, 5/4): p = 9/16 - 1 + 25/16 = 9/8, grad = (3/2, -2, 5/2)
    assert_allclose(a.distance(0.75, 1.0, 1.25), (9 / 8) / math.sqrt(9 / 4 + 4 + 25 / 4), rtol=1e-15)
    # lead_S: d4 (r2^2 + 1) = d3 at (2, 1, 1)
    assert surface("lead_S").distance(2.0, 1.0, 1.0) == 0.0
    # a plane: the normalised distance is the Euclidean one, |d4 - d3| / sqrt(2), whatever r2
    assert_allclose(surface("d4_eq_d3").distance(1.0, 2.0, 5.0), 1 / math.sqrt(2), rtol=1e-15)
    dist = surfaces.surface_distances(0.75, 1.25, 1.0)
    assert list(dist) == [s.name for s in CATALOGUE] and dist["A_zero"] == 0.0


def test_distance_special_values():
    # the gradient of d3 - 1 never vanishes; of A_zero only at the origin, where p = 0
    assert surface("A_zero").distance(0.0, 0.0, 0.0) == 0.0
    assert surface("lc_d4(cusp_on_z0_minus)").distance(1.0, 7.0, 3.0) == 0.0
    # 2 d3^2 - 3 has a zero gradient at d3 = 0, where p = -3: infinitely far at first order
    assert surface("2*d3**2 - 3").distance(0.0, 1.0, 1.0) == math.inf


def test_vectorised_equals_scalar_bit_for_bit():
    rng = np.random.default_rng(20031)
    d3, d4, r2 = rng.uniform(0.01, 3.0, (3, 200))
    for s in CATALOGUE:
        vec = s.distance(d3, d4, r2)
        assert vec.shape == (200,)
        assert_array_equal(vec, [s.distance(float(a), float(b), float(c)) for a, b, c in zip(d3, d4, r2)])
        assert s.gradient(d3, d4, r2).shape == (3, 200)
    names, dist = surfaces.nearest_surface(d3, d4, r2)
    for n in (0, 57, 199):
        assert (names[n], dist[n]) == surfaces.nearest_surface(float(d3[n]), float(d4[n]), float(r2[n]))


def test_nearest_surface_is_the_minimum():
    rng = np.random.default_rng(5)
    for d3, d4, r2 in rng.uniform(0.05, 2.5, (20, 3)):
        dist = surfaces.surface_distances(d3, d4, r2, roles=surfaces.DEGENERACY_ROLES)
        name, d = surfaces.nearest_surface(d3, d4, r2, roles=surfaces.DEGENERACY_ROLES)
        assert d == min(dist.values()) and dist[name] == d
        assert surface(name).role in surfaces.DEGENERACY_ROLES


def test_classify_views_read_the_catalogue():
    labels = [s.label for s in CATALOGUE if s.role in surfaces.DEGENERACY_ROLES]
    assert list(classify_mod.SURFACES) == labels
    assert len(labels) == 6 and "lead_S: d4 (r2^2 + 1) = d3 (a cusp at theta3 = pi)" in labels
    assert classify_mod.DEGENERACY_TOL == 1e-9
    x = (0.7, 1.1, 0.4)
    assert classify_mod._disc_s(*x) == surface("disc_S").value(*x)
    assert classify_mod.degeneracy_distances(*x) == {s.label: s.distance(*x) for s in CATALOGUE
                                                  if s.role in surfaces.DEGENERACY_ROLES}
    # the views also take sympy symbols (the polynomials themselves)
    f = classify_mod.SURFACES["A_zero: d3^2 - d4^2 + r2^2 = 0 (a cusp meets a singular line's image)"]
    assert sp.expand(f(D3, D4, R2) - (D3**2 - D4**2 + R2**2)) == 0


def test_degenerate_on_lead_s_agrees_with_locate_cell():
    """Issue 11: (0.625, 0.5, 0.5) lies on lead_S (0.5 (0.5^2 + 1) = 0.625, exactly in binary)."""
    label = "lead_S: d4 (r2^2 + 1) = d3 (a cusp at theta3 = pi)"
    assert classify_mod.degenerate_surface(0.625, 0.5, 0.5) == label
    with pytest.raises(cad.OnBoundaryError) as info:
        cad.locate_cell(d3=0.625, d4=0.5, r2=0.5)
    assert surface(info.value.surface) is surface(label)
    assert classify(Manipulator(0.625, 0.5, 0.5)).degenerate == label


def test_degenerate_surface_examples():
    assert classify_mod.degenerate_surface(0.21, 0.21, 0.2) == "d3 = d4 (the F1 lines appear)"
    # on the tangency, d4 = sqrt(d3^2 + (r2 d3 / (1 - d3))^2)
    d3, r2 = 0.5, 0.3
    d4 = math.sqrt(d3**2 + (r2 * d3 / (1 - d3)) ** 2)
    assert classify_mod.degenerate_surface(d3, d4, r2) == surface("G-").label
    assert classify_mod.degenerate_surface(0.21, 0.215, 0.2) is None


def test_committed_degenerate_columns_agree_with_the_catalogue():
    """The `degenerate` column of data/classification.csv and data/samples.csv (rows that were
    classified) names the catalogue surface within DEGENERACY_TOL, or is empty/the tangency."""
    for name in ("classification.csv", "samples.csv"):
        with open(paths.data_file(name), encoding="utf-8") as fh:
            rows = [r for r in csv.DictReader(fh) if r["n_cusps"] != ""]
        d3, d4, r2 = (np.array([float(r[k]) for r in rows]) for k in ("d3", "d4", "r2"))
        dist = surfaces.surface_distances(d3, d4, r2, roles=surfaces.DEGENERACY_ROLES)
        for n, r in enumerate(rows):
            on = [surface(k).label for k, v in dist.items() if v[n] < classify_mod.DEGENERACY_TOL]
            expected = on[0] if on else ""
            assert r["degenerate"] in ({expected} if on else {"", "tangency of singular curves"}), r


@pytest.mark.parametrize("name", ["cuspidal.singular.surfaces"])
def test_docstring_examples(name):
    res = doctest.testmod(importlib.import_module(name), optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.attempted > 0 and res.failed == 0


# --- the book's notation ---------------------------------------------------------
def _tex_equation(tex: str):
    """``lhs = rhs`` of a plain polynomial equation in TeX, as sympy ``lhs - rhs``."""
    from sympy.parsing.sympy_parser import implicit_multiplication_application, parse_expr, standard_transformations

    text = (tex.replace(r"\,", " ").replace("^", "**").replace("d_3", "d3").replace("d_4", "d4")
            .replace("r_2", "r2"))
    lhs, rhs = text.split("=")
    tr = standard_transformations + (implicit_multiplication_application,)
    loc = {"d3": D3, "d4": D4, "r2": R2}
    return parse_expr(lhs, local_dict=loc, transformations=tr) - parse_expr(rhs, local_dict=loc,
                                                                             transformations=tr)


def test_every_surface_has_one_name_of_the_books_notation():
    """One symbol per surface, none repeated; readings free of code names."""
    import re

    syms = [s.symbol for s in surfaces.CATALOGUE]
    assert all(syms) and len(set(syms)) == len(syms)
    for s in surfaces.CATALOGUE:
        assert s.equation and s.reading
        prose = re.sub(r"\$[^$]*\$", "", s.reading)       # the words, without the mathematics
        assert not re.search(r"[A-Za-z0-9]_[A-Za-z0-9]", prose), (s.name, prose)
        assert surfaces.symbol(s.name) == s.symbol
        for alias in s.aliases:
            assert surfaces.symbol(alias) == s.symbol
    assert surfaces.symbol("cusp_on_z0_minus", "html") == "G<sub>−</sub>"
    assert [r[0] for r in surfaces.notation(("genericity",))] == ["G_0"]
    with pytest.raises(ValueError, match="fmt"):
        surfaces.symbol("A_zero", "latex")


@pytest.mark.parametrize("name", ["lead_S", "cusp_on_z0_minus", "cusp_on_z0_plus", "A_zero",
                                  "lc_d4(cusp_on_z0_minus)", "res_d4(cusp_on_z0_minus,A_zero)",
                                  "2*d3**2 - 3", "2*d3 - 3", "d4_eq_d3", "nodes_on_z0"])
def test_the_displayed_equation_is_the_catalogue_polynomial(name):
    """Independent route: the TeX the reader sees, parsed, is the polynomial up to a factor."""
    s = surfaces.surface(name)
    ratio = sp.cancel(_tex_equation(s.equation) / s.polynomial)
    assert ratio.is_number and ratio != 0, (name, ratio)
