"""The explorer's precomputed data (book/explorer/*.js) and its encoding."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, cad, classify, cusp_points, node_points
from cuspidal import explorer as ex
from cuspidal.studies.dense_atlas import load_surfaces, positive_real_roots


def _dist_to_polyline(p, poly):
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return np.min(np.hypot(*(a + t[:, None] * ab - p).T))


def test_encode_decode_roundtrip():
    rng = np.random.default_rng(3)
    pts = rng.uniform(-4, 4, (50, 2))
    back = ex.decode_polyline(ex.encode_polyline(pts))
    assert_allclose(back, pts, atol=ex.QUANTUM / 2 + 1e-12)
    assert all(isinstance(v, int) for v in ex.encode_polyline(pts))


def test_simplify_stays_within_tolerance():
    rng = np.random.default_rng(4)
    t = np.linspace(0, 2 * np.pi, 800)
    r = 1 + 0.3 * np.sin(3 * t + rng.uniform(0, 1))
    curve = np.column_stack([r * np.cos(t), r * np.sin(t)])
    tol = 0.01
    simple = ex.simplify(curve, tol)
    assert len(simple) < len(curve) / 5
    assert_allclose(simple[[0, -1]], curve[[0, -1]])
    assert max(_dist_to_polyline(p, simple) for p in curve) <= tol + 1e-12


@pytest.fixture(scope="module")
def index():
    return ex.read_data("index")


def test_slices_meet_every_cell_of_their_zone_inside_the_box(index):
    """Each slice meets every cell of its zone, but those lying above d4 = D4_MAX at that d3."""
    _, lvl2, lvl3 = load_surfaces()
    cells = cad.cells()
    assert [s["d3"] for s in index["slices"]] == list(ex.SLICE_D3)
    for s in index["slices"]:
        pts = ex.read_data(s["file"].removesuffix(".js"))["points"]
        assert len(pts) == s["n_points"]
        met = {tuple(p["cell"]) for p in pts if p["cell"]}
        (zone,) = {c[0] for c in met}
        missing = {c.label for c in cells if c.i == zone} - met
        # a missing cell must start above the box in every column of its j
        r2_cuts = np.concatenate([[0.0], positive_real_roots(lvl2, (s["d3"],)), [np.inf]])
        for (i, j, k) in missing:
            lo, hi = r2_cuts[j - 1], min(r2_cuts[j], ex.R2_MAX)
            for r2 in np.linspace(lo, hi, 9)[1:-1]:
                roots = positive_real_roots(lvl3, (s["d3"], r2))
                assert k == len(roots) + 1 and roots[-1] > ex.D4_MAX, (s["d3"], (i, j, k), r2)


def test_slice_records_rederived(index):
    rng = np.random.default_rng(10)
    for s in index["slices"][::2]:
        pts = ex.read_data(s["file"].removesuffix(".js"))["points"]
        for n in rng.choice(len(pts), 3, replace=False):
            rec = pts[n]
            d3, r2, d4 = rec["p"]
            assert tuple(rec["cell"]) == cad.locate_cell(d3=d3, d4=d4, r2=r2)
            m = Manipulator(d3=d3, d4=d4, r2=r2)
            c = classify(m)
            assert rec["c"]["n_cusps"] == c.n_cusps == len(rec["cusps"]) == len(cusp_points(m))
            assert rec["c"]["n_ik_max"] == c.n_ik_max and rec["c"]["generic"] == c.generic
            assert len(rec["nodes"]) == len(node_points(m))
            assert max(v[2] for v in rec["regions"]) == c.n_ik_max
