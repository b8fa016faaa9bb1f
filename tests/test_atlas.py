"""Tests of cuspidal.studies.atlas: the committed grids are re-derived on seeded subsets."""
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

from cuspidal import Manipulator, cad, classify, count_cusps, is_generic
from cuspidal.base import paths, tables
from cuspidal.classification.degeneracy import SURFACES
from cuspidal.studies import atlas

from ._brute import genericity_closed_form

NAMES = sorted(atlas.SLICES)


def _rows(name):
    return tables.read_csv(paths.data_file(atlas.SLICES[name].file_name))


@pytest.mark.parametrize("name", NAMES)
def test_grid_midpoints(name):
    s = atlas.SLICES[name]
    for which, top in (("x", s.x_max), ("y", s.y_max)):
        ax = s.axis(which)
        assert ax.shape == (s.n,)
        assert np.all(np.diff(ax) > 0) and ax[0] > 0 and ax[-1] < top
        assert_allclose(np.diff(ax), top / s.n, rtol=1e-8)
    p = s.points()
    assert p.shape == (s.n * s.n, 3)
    # no grid point on the surface d3 = d4 (a degenerate manipulator)
    assert np.min(np.abs(p[:, 0] - p[:, 2])) > 1e-4
    g = s.grid(s.n)
    assert g["x"].shape == (s.n, s.n)
    assert_allclose(np.column_stack([g["d3"].ravel(), g["r2"].ravel(), g["d4"].ravel()]), p,
                    atol=1e-10)


def test_axis_rejects_bad_name():
    with pytest.raises(ValueError, match="which"):
        atlas.SLICES["r2-0.5"].axis("z")
    with pytest.raises(ValueError, match="name must be one of"):
        atlas.read_slice("r2-7")
    with pytest.raises(ValueError, match="n must be"):
        atlas.SLICES["r2-0.5"].grid(0)
    with pytest.raises(ValueError, match="workers must be"):
        atlas.compute_slice(atlas.SLICES["r2-0.5"], workers=0)


@pytest.mark.parametrize("name", NAMES)
def test_csv_layout(name):
    s = atlas.SLICES[name]
    path = paths.data_file(s.file_name)
    assert path.stat().st_size < 300 * 1024
    rows = _rows(name)
    assert list(rows[0]) == list(atlas.COLUMNS)
    pts = np.array([[float(r[c]) for c in ("d3", "r2", "d4")] for r in rows])
    assert_array_equal(pts, s.points())
    data = atlas.read_slice(name)
    assert data["n_cusps"].shape == (s.n, s.n)
    assert_array_equal(data[s.x][0], s.axis("x"))
    assert_array_equal(data[s.y][:, 0], s.axis("y"))


@pytest.mark.parametrize("name", NAMES)
def test_seeded_points_rederived(name):
    """Six seeded rows per slice, classified again with classify(); the rows'
    text is the one slice_csv writes for classify_point's row."""
    rows = _rows(name)
    rng = np.random.default_rng(20030)
    for n in rng.choice(len(rows), size=6, replace=False):
        r = rows[int(n)]
        d3, r2, d4 = float(r["d3"]), float(r["r2"]), float(r["d4"])
        c = classify(Manipulator(d3=d3, d4=d4, r2=r2))
        assert int(r["n_cusps"]) == c.n_cusps
        assert int(r["n_ik_max"]) == c.n_ik_max
        assert (r["generic"] == "1") == c.generic
        assert int(r["n_aspects"]) == c.n_aspects
        assert int(r["n_aspects_merged"]) == c.n_aspects_merged
        assert r["homotopy"] == (c.homotopy or "")
        assert r["status"] == ("degenerate" if c.degenerate else "")
        if r["n_ik_max"] != "-1":
            again = {"d3": d3, "r2": r2, "d4": d4, "i": r["i"], "j": r["j"], "k": r["k"],
                     **atlas.classify_point(d3=d3, d4=d4, r2=r2)}
            assert atlas.slice_csv([again]).splitlines()[1] == ",".join(
                f'"{r[k]}"' if "," in r[k] else r[k] for k in atlas.COLUMNS)


@pytest.mark.parametrize("name", NAMES)
def test_whole_grid_cusps_and_genericity(name):
    """Every row: cusps by count_cusps, genericity by an independent closed form."""
    d = atlas.read_slice(name)
    assert_array_equal(d["n_cusps"], count_cusps(d["d3"], d["d4"], d["r2"]))
    assert_array_equal(d["generic"], genericity_closed_form(d["d3"], d["d4"], d["r2"]))
    assert set(np.unique(d["n_ik_max"])) <= {-1, 2, 4}
    assert set(np.unique(d["n_cusps"])) <= {0, 2, 4}
    # a homotopy class exactly where classify gives one: generic and quaternary
    has_class = d["homotopy"] != ""
    assert_array_equal(has_class, d["generic"] & (d["n_ik_max"] == 4))


@given(
    d3=st.floats(0.02, 2.5), r2=st.floats(0.02, 1.5), d4=st.floats(0.02, 3.0),
)
@settings(max_examples=200, deadline=None)
def test_closed_form_genericity_matches_library(d3, r2, d4):
    # away from the surfaces where genericity changes (d3 = d4, the tangencies)
    for key in ("d3 = d4", "cusp_on_z0_minus", "cusp_on_z0_plus"):
        f = next(v for k, v in SURFACES.items() if k.startswith(key))
        assume(abs(f(d3, d4, r2)) > 1e-6)
    assert bool(genericity_closed_form(d3, d4, r2)) == is_generic(Manipulator(d3, d4, r2))


@pytest.mark.slow
def test_cell_labels_match_locate_cell():
    rng = np.random.default_rng(7)
    for name in NAMES:
        d = atlas.read_slice(name)
        flat = {c: d[c].ravel() for c in ("d3", "r2", "d4", "i", "j", "k")}
        for n in rng.choice(flat["d3"].size, size=3, replace=False):
            p = (flat["d3"][n], flat["r2"][n], flat["d4"][n])
            assert cad.locate_cell(d3=p[0], r2=p[1], d4=p[2]) == (flat["i"][n], flat["j"][n], flat["k"][n]), p
    pts = atlas.SLICES["d3-0.75"].points()[::97]
    labels = atlas.cell_labels(d3=pts[:, 0], r2=pts[:, 1], d4=pts[:, 2])
    for p, lab in zip(pts, labels):
        assert cad.locate_cell(d3=p[0], r2=p[1], d4=p[2]) == tuple(lab), p


@pytest.mark.slow
def test_surfaces_file_is_current():
    import json

    with open(paths.data_file("atlas_surfaces.json"), encoding="utf-8") as fh:  # noqa: PTH123
        assert json.load(fh) == json.loads(json.dumps(atlas.surfaces()))
    f = atlas.read_surfaces()
    # A_zero is d3^2 - d4^2 + r2^2 (the paper's first surface)
    assert_allclose(f["level3"]["A_zero"](0.5, 0.3, 0.7), 0.25 + 0.09 - 0.49)
