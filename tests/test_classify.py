import csv
import json

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from cuspidal import Manipulator, classify, count_cusps, cusp_points, workspace_regions
from cuspidal.base import paths  # noqa: E402
from cuspidal.classification.degeneracy import DEGENERACY_TOL, degenerate_surface
from cuspidal.classification.result import UnresolvedError
from cuspidal.plotting import aspect_grid  # noqa: E402

from ._brute import preimage_count, turns_of_critical_curves  # noqa: E402


def test_figure1_manipulator():
    c = classify(Manipulator(2, 1.5, 1))
    assert (c.n_cusps, c.n_ik_max, c.generic, c.homotopy) == (4, 4, True, "2(1,0)")
    assert c.region_counts == (0, 2, 4)
    assert c.cuspidal and c.kind == "quaternary" and c.degenerate is None


def _printed_table4():
    """Table 4 as printed in the paper (data/table4_points.csv), not computed."""
    with open(paths.data_file("table4_points.csv"), newline="") as f:
        return {r["fig"]: r for r in csv.DictReader(f) if r["fig"] != "c"}


PRINTED = _printed_table4()


@pytest.mark.parametrize("key", sorted(PRINTED))
def test_table4_examples_against_the_print(key):
    """Each example against the paper's printed row; the number of cusps
    against a direct search on the critical curves (no sextic).  The paper
    prints (b) as binary; a small region has four solutions there, shown by
    forward kinematics alone in test_regions.test_table4b_is_quaternary, so
    (b) is quaternary with the homotopy class of four loops (1,0) (two F2
    curves and two F1 lines, d4 > d3, all graphs over theta2)."""
    row = PRINTED[key]
    m = Manipulator(float(row["d3"]), float(row["d4"]), float(row["r2"]))
    c = classify(m)
    assert c.n_cusps == turns_of_critical_curves(m)
    assert c.cuspidal is (row["cuspidal"] == "Yes")
    assert c.n_aspects_merged == int(row["n_aspects"])
    assert c.degenerate is None
    printed = row["class"]
    if key == "b":
        printed = "4(1,0)"
    if printed == "binary":
        assert (c.n_ik_max, c.homotopy) == (2, None)
    elif printed == "n.g":
        assert (c.generic, c.homotopy) == (False, None)
        assert c.n_aspects == c.n_aspects_merged + 1  # the strict definition cuts a pinched band
    else:
        assert (c.n_ik_max, c.generic, c.homotopy) == (4, True, printed)


def test_table4c_lies_on_d3_equals_d4():
    c = classify(Manipulator(0.21, 0.21, 0.2))
    assert c.degenerate is not None and "d3 = d4" in c.degenerate
    nearby = classify(Manipulator(0.21, 0.215, 0.2))
    assert nearby.degenerate is None


def test_degenerate_tolerance():
    assert degenerate_surface(1.0, 1.0 + 0.1 * DEGENERACY_TOL, 0.5) is not None
    assert degenerate_surface(1.0, 1.0 + 1e3 * DEGENERACY_TOL, 0.5) is None
    # F1 line tangent to F2 (d3 < 1): (d4^2 - d3^2)(1 - d3)^2 = r2^2 d3^2
    d3, r2 = 0.5, 0.3
    d4 = float(np.sqrt(d3**2 + (r2 * d3 / (1 - d3)) ** 2))
    assert "tangent" in degenerate_surface(d3, d4, r2)


def test_surfaces_are_the_cads_polynomials():
    """The numeric surfaces of classify() are the CAD's, derived by elimination."""
    import sympy as sp

    from cuspidal import cad
    from cuspidal.classification.degeneracy import SURFACES

    syms = sp.symbols("d3 d4 r2", positive=True)
    ours = {name.split(" ")[0].split(":")[0]: f(*syms) for name, f in SURFACES.items()}
    theirs = {**cad.cad().level3, **cad.other_surfaces()}
    sub = dict(zip(sp.symbols("d3 d4 r2", positive=True), syms))
    for name in ("disc_S", "A_zero", "cusp_on_z0_minus", "cusp_on_z0_plus"):
        a = sp.Poly(sp.expand(ours[name]), *syms)
        b = sp.Poly(sp.expand(sp.sympify(theirs[name]).subs(sub)), *syms)
        ratio = sp.cancel(a.as_expr() / b.as_expr())
        assert ratio.is_number and ratio != 0, name


def test_classify_accepts_tuple_and_validates():
    assert classify((2, 1.5, 1)) == classify(Manipulator(2, 1.5, 1))
    with pytest.raises(ValueError, match="r2"):
        classify((2, 1.5, -1))


def test_json_and_text_outputs():
    c = classify(Manipulator(2, 1.5, 1))
    d = json.loads(c.to_json())
    assert d["n_cusps"] == 4 and d["kind"] == "quaternary" and d["region_counts"] == [0, 2, 4]
    text = str(c)
    assert "cuspidal      yes (4 cusp points)" in text
    assert "homotopy      2(1,0)" in text


def test_classify_against_independent_routes():
    """Random manipulators: cusps by a direct search on the critical curves,
    strict aspects by labelling a sign grid of F1 and F2 (plotting.aspect_grid)."""
    rng = np.random.default_rng(21)
    for p in rng.uniform(0.2, 2.5, (6, 3)):
        m = Manipulator(*p)
        c = classify(m)
        assert c.n_cusps == turns_of_critical_curves(m), p
        labels, _ = aspect_grid(m, 301)
        assert c.n_aspects == len(np.unique(labels)), p


def test_classify_validates():
    with pytest.raises(TypeError, match="m must be"):
        classify("2, 1.5, 1")
    with pytest.raises(TypeError, match="m must be"):
        classify((2.0, 1.5))
    with pytest.raises(ValueError, match="d4 must be"):
        classify((2.0, -1.5, 1.0))


# Cases found by the atlas and the cell sweeps that the region sweep once got
# wrong (level tolerance too loose next to a node close to a curve's top).
@pytest.mark.parametrize(
    "p",
    [
        (1.845, 0.91875, 1.0),
        (1.4669229915693682, 0.5256179435824443, 1.3387545091137942),
        (0.735, 0.31875, 1.0),
        (0.965, 0.9310204081632653, 0.19),
        (1.97, 1.85625, 0.2475),  # a cusp 3e-14 below the top of a curve
        pytest.param((0.22057724495123027, 0.2182780937377068, 0.10225197715753395),
                     marks=pytest.mark.slow),  # tiny regions: a 4000 x 4000 mesh
    ],
)
def test_former_sweep_failures(p):
    m = Manipulator(*p)
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    n = 4000 if p[0] < 0.3 else 1500
    assert preimage_count(m, samples, n=n).tolist() == [r.n_ik for r in regions.regions]
    assert classify(m).n_ik_max == 4


def test_lead_s_surface_has_a_cusp_at_theta3_pi():
    # d3 = d4 (1 + r2^2): the sextic loses its leading term (t = inf)
    assert count_cusps(0.04, 0.02, 1.0) == count_cusps(0.0400001, 0.02, 1.0) == 4
    cp = cusp_points(Manipulator(0.04, 0.02, 1.0))
    assert np.any(np.isclose(np.abs(cp.theta[:, 2]), np.pi))


@pytest.mark.parametrize("p", [
    (0.03154130985670139, 0.031541276503433614, 0.0010280082373084285),  # 1.4e-11 from lead_S
    (0.020274901748662227, 0.002151942303332478, 2.901970183062109),     # 5.6e-8 from lead_S
    (0.024055844097082984, 0.024041952600548668, 0.024028056704296478),  # 8.7e-10 from disc_S
])
def test_formerly_unresolved_draws_are_classified_at_raised_precision(p):
    """Draws of data/samples.csv that the float sweep could not resolve (regions
    thinner than the rounding of doubles): the raised-precision sweep classifies
    them; the cusp count agrees with mpmath and the count of every region whose
    sample is a double inside it with a 60-digit count from the FK."""
    from ._brute import mp_count_cusps, mp_count_ik

    m = Manipulator(*p)
    c = classify(m)
    assert c.n_cusps == mp_count_cusps(*p) == 4
    assert c.n_ik_max == 4
    regions = workspace_regions(m)
    got = [mp_count_ik(m, *r.sample) for r in regions.regions]
    # the region with four solutions is too thin for a double sample at 1.4e-11
    assert sum(g == r.n_ik for g, r in zip(got, regions.regions)) >= len(got) - 1
    assert sorted(r.n_ik for r in regions.regions) == [0, 0, 2, 4]


def test_formerly_unresolved_draw_is_classified_by_exact_counts():
    """1.3e-9 from disc_S: unresolved before the exact recount of the samples."""
    from ._brute import mp_count_cusps

    p = (0.02848569516125108, 0.028462649379338692, 0.028439583351838646)
    c = classify(p)
    assert c.n_cusps == mp_count_cusps(*p)
    assert c.n_ik_max == 4 and c.surfaces_on == ()


# --- the offset r3 != 0 -------------------------------------------------------------
from dataclasses import replace  # noqa: E402

from cuspidal.workspace.offset_degeneracy import FOLD_MERGE, LINE_FAMILY  # noqa: E402

from ._brute import offset_cusp_reversals  # noqa: E402
from ._grid import diagonal_grid  # noqa: E402

R3_EXAMPLES = [(2.0, 1.5, 1.0), (0.75, 0.85, 0.52), (1.36, 0.75, 0.35), (1.11, 1.4, 0.13), (0.5, 2.0, 0.3)]


# each grid: one offset per example (each offset at least once) quick, the rest slow
@pytest.mark.parametrize("p,r3", diagonal_grid(R3_EXAMPLES, [0.05, 0.3, 1.0]))
def test_offset_classify_is_symmetric_in_r3(p, r3):
    """classify(r3) == classify(-r3) but for r3 itself (W depends on r3^2: the
    same section, the same singular set up to the chart change)."""
    a, b = classify((*p, r3)), classify((*p, -r3))
    assert a.r3 == r3 and b.r3 == -r3
    assert replace(a, r3=0.0) == replace(b, r3=0.0)


@pytest.mark.parametrize("p,r3", diagonal_grid(R3_EXAMPLES[:4], [0.05, 0.3, 1.0]))
def test_offset_classify_against_independent_routes(p, r3):
    """Cusps by a direct search of the critical curves turning back (no sextic),
    the largest count by the FK mesh at the region samples."""
    m = Manipulator(*p, r3=r3)
    c = classify(m)
    assert c.n_cusps == offset_cusp_reversals(m)
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    assert max(preimage_count(m, samples, n=1000).tolist()) == c.n_ik_max
    assert c.region_counts == tuple(regions.counts()) and c.n_regions == regions.n_regions
    assert c.cuspidal is (c.n_cusps > 0) and c.degenerate is None and c.sides is None


def test_offset_zero_is_the_papers_classification():
    """r3 = 0 (given or not, as a quadruple or -0.0) takes the old path: identical output."""
    for p in [(2.0, 1.5, 1.0), (0.21, 0.21, 0.2), (0.21, 0.25, 0.19)]:
        ref = classify(p)
        for q in ((*p, 0.0), (*p, -0.0), Manipulator(*p, r3=0.0)):
            c = classify(q)
            assert c == ref and c.to_json() == ref.to_json() and str(c) == str(ref)
        assert "r3" not in ref.as_dict() and "r3" not in str(ref)


def test_offset_outputs_name_r3():
    c = classify((2.0, 1.5, 1.0, 0.3))
    d = c.as_dict()
    assert list(d)[:4] == ["d3", "d4", "r2", "r3"] and d["r3"] == 0.3
    assert json.loads(c.to_json()) == d
    assert str(c).splitlines()[0] == "manipulator   d3 = 2, d4 = 1.5, r2 = 1, r3 = 0.3 (d2 = 1)"
    assert "r3 = 0.3:" in c.summary()


def test_offset_classify_validates():
    with pytest.raises(ValueError, match="r3 must be a finite real"):
        classify((2.0, 1.5, 1.0, float("nan")))
    with pytest.raises(ValueError, match="r3 must be 0 or of absolute value in the supported range"):
        classify((2.0, 1.5, 1.0, 1e-9))
    with pytest.raises(ValueError, match="r3 must be 0 or of absolute value in the supported range"):
        classify(Manipulator(2.0, 1.5, 1.0, r3=-1e6))
    with pytest.raises(TypeError, match="m must be"):
        classify((2.0, 1.5, 1.0, 0.3, 0.1))
    with pytest.raises((TypeError, ValueError), match="r3"):
        classify((2.0, 1.5, 1.0, "0.3"))


def _fold_merge_point(r3=0.3):
    """A point where two folds of the singular set merge, by bisection on the number
    of folds along a segment of parameter space (offset.folds, exact roots)."""
    from cuspidal.singular.offset_arcs import folds

    a, b = np.array([2.0, 1.5, 1.0]), np.array([0.5, 2.0, 0.3])

    def nf(s):
        return len(folds(Manipulator(*((1 - s) * a + s * b), r3=r3)).theta3)

    lo, hi = 0.0, 1.0
    n_lo = nf(lo)
    assert nf(hi) != n_lo
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if nf(mid) == n_lo else (lo, mid)
    return a, b, lo, hi


def test_offset_degenerate_where_two_folds_merge():
    """On the surface where the singular curves touch (two folds merge) the
    manipulator is degenerate, with its sides along the normal: their numbers
    of folds differ, their cusps agree with the direct search; 1e-3 away on
    either side it is not degenerate, and the sides differ (aspects or
    homotopy or regions)."""
    from cuspidal.singular.offset_arcs import folds

    a, b, lo, hi = _fold_merge_point()
    for s in (lo, hi):
        c = classify(tuple((1 - s) * a + s * b) + (0.3,))
        assert c.degenerate == FOLD_MERGE and c.surfaces_on[0] == FOLD_MERGE
        assert c.sides is not None and "numbers of folds" in c.sides_note
        nf = [len(folds(Manipulator(x.d3, x.d4, x.r2, r3=x.r3)).theta3) for x in c.sides]
        assert nf[0] != nf[1]
        for x in c.sides:
            assert x.surfaces_on == ()
            assert x.n_cusps == offset_cusp_reversals(Manipulator(x.d3, x.d4, x.r2, r3=x.r3))
    left = classify(tuple((1 - (lo - 1e-3)) * a + (lo - 1e-3) * b) + (0.3,))
    right = classify(tuple((1 - (hi + 1e-3)) * a + (hi + 1e-3) * b) + (0.3,))
    assert left.degenerate is None and right.degenerate is None
    assert (left.homotopy, left.region_counts) != (right.homotopy, right.region_counts)


def test_offset_singular_line_family_is_degenerate_or_unresolved():
    """d4^2 = d3^2 + r2^2 (here 0.5^2 = 0.3^2 + 0.4^2 to rounding): a whole line
    theta3 = const is singular; never a silent count: degenerate (or the point
    itself unresolved), with the sides just off the surface, on opposite sides
    by exact signs, and their cusps as the direct search counts them."""
    from fractions import Fraction

    try:
        c = classify((0.3, 0.5, 0.4, 0.3))
    except UnresolvedError as exc:
        assert "r3 != 0" in str(exc)
        on, sides = exc.surfaces_on, exc.sides
    else:
        on, sides = c.surfaces_on, c.sides
        assert c.degenerate == LINE_FAMILY
    assert on[0] == LINE_FAMILY and sides is not None

    def p(x):
        d3, d4, r2 = (Fraction(v) for v in (x.d3, x.d4, x.r2))
        return d4 * d4 - d3 * d3 - r2 * r2

    assert p(sides[0]) < 0 < p(sides[1])
    for x in sides:
        assert x.surfaces_on == () and x.r3 == 0.3
        assert x.n_cusps == offset_cusp_reversals(Manipulator(x.d3, x.d4, x.r2, r3=x.r3))


@pytest.mark.parametrize("key,r3", diagonal_grid(sorted(PRINTED) + ["c"], [0.05, 0.3, 1.0]))
def test_offset_table4_cusps_by_direct_search(key, r3):
    """The Table 4 manipulators with an offset: cusps by the direct search (no sextic)."""
    p = (0.21, 0.21, 0.2) if key == "c" else tuple(float(PRINTED[key][k]) for k in ("d3", "d4", "r2"))
    m = Manipulator(*p, r3=r3)
    c = classify(m)
    assert c.n_cusps == offset_cusp_reversals(m)
    assert c.generic and c.degenerate is None


def test_offset_more_than_four_cusps():
    """The paper's family has 0, 2 or 4 cusps; with r3 = 1 Table 4 (e) has more,
    found by the direct search as well."""
    m = Manipulator(0.75, 0.85, 0.52, r3=1.0)
    assert classify(m).n_cusps == offset_cusp_reversals(m) > 4


@pytest.mark.slow
def test_offset_classify_random_against_independent_routes():
    rng = np.random.default_rng(23)
    for _ in range(20):
        m = Manipulator(*rng.uniform(0.05, 2.5, 3), r3=float(rng.uniform(-1.5, 1.5)))
        c = classify(m)
        assert c.n_cusps == offset_cusp_reversals(m), m
        regions = workspace_regions(m)
        samples = np.array([r.sample for r in regions.regions])
        assert preimage_count(m, samples, n=1400).tolist() == [r.n_ik for r in regions.regions], m


def test_unresolved_error_is_public():
    """The documented failure of ``classify`` is importable from the package itself."""
    import cuspidal
    from cuspidal.classification.result import UnresolvedError as defined

    assert cuspidal.UnresolvedError is defined is UnresolvedError
    assert "UnresolvedError" in cuspidal.__all__
    assert issubclass(cuspidal.UnresolvedError, RuntimeError)
