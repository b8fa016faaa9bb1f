"""The raised-precision route of the sweep with an offset ``r3 != 0``
(:mod:`cuspidal.workspace.precise_offset`), against the sweep in doubles, the
direct search of cusps and the mpmath IK count."""
from __future__ import annotations

import csv

import numpy as np
import pytest

from cuspidal import Manipulator, count_cusps
from cuspidal.base.paths import data_file
from cuspidal.features.nodes import node_points
from cuspidal.workspace.float_pieces import monotone_pieces
from cuspidal.workspace.offset_crossings import crossing_levels
from cuspidal.workspace.precise_offset import PreciseOffsetPieces
from cuspidal.workspace.precise_sweep import PreciseKernel
from cuspidal.workspace.region_sweep import _sweep_regions
from cuspidal.workspace.regions import _FloatKernel, workspace_regions

from ._brute import mp_count_ik, offset_cusp_reversals_shifted


def _draws(seed: int, n: int, r3_exp=(-1.0, 1.0)):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        d3, d4, r2 = (float(v) for v in 10.0 ** rng.uniform(-1, 0.5, 3))
        r3 = float(rng.choice((-1.0, 1.0)) * 10.0 ** rng.uniform(*r3_exp))
        out.append(Manipulator(d3, d4, r2, r3=r3))
    return out


def _shape(regions) -> list:
    return sorted((r.n_ik, r.bounded, r.symmetric) for r in regions)


def _precise(m: Manipulator, dps: int = 40):
    kern = PreciseKernel(m, dps, PreciseOffsetPieces)
    return _sweep_regions(m, kern, kern.geo.node_levels())[0]


@pytest.mark.parametrize("m", _draws(1, 3) + [pytest.param(m, marks=pytest.mark.slow)
                                               for m in _draws(2, 5)])
def test_pieces_are_those_in_doubles(m):
    """The same pieces as :func:`monotone_pieces` (one arc, ends within 1e-12, heights within 1e-9)."""
    fl, pr = monotone_pieces(m), PreciseOffsetPieces(m, 40).pieces
    assert len(fl) == len(pr)
    for p, q in zip(fl, pr):
        assert p.branch == q.branch
        np.testing.assert_allclose([float(q.a), float(q.b)], [p.a, p.b], rtol=0, atol=1e-12)
        np.testing.assert_allclose([float(q.za), float(q.zb)], [p.za, p.zb], rtol=0,
                                   atol=1e-9 * max(1.0, p.zhi))


@pytest.mark.slow
def test_regions_agree_with_the_sweep_in_doubles():
    """Where doubles resolve the section (|r3| in (0.1, 10), seeded), the raised
    precision finds the same regions: counts, boundedness, symmetry."""
    tried = 0
    for m in _draws(7, 10):
        try:
            levels = [abs(float(z)) for z in node_points(m).z] + crossing_levels(m)
            fl = _sweep_regions(m, _FloatKernel(m), levels)[0]
        except RuntimeError:
            continue  # doubles fail their checks here: nothing to compare with
        tried += 1
        assert _shape(_precise(m)) == _shape(fl), m
    assert tried >= 8


@pytest.mark.parametrize("m", _draws(3, 2, (-1.5, 0.5)) + _draws(4, 1, (4.0, 5.0)) + [
    pytest.param(m, marks=pytest.mark.slow) for m in _draws(5, 4, (-1.5, 0.5)) + _draws(6, 3, (4.0, 5.0))])
def test_certified_cusp_count(m):
    """The certified count agrees with :func:`count_cusps` and with the direct search
    of reversals in ``(R0, Z0)`` (:func:`tests._brute.offset_cusp_reversals_shifted`),
    also at ``|r3|`` up to 1e5."""
    n = PreciseOffsetPieces(m, 40).n_cusps()
    assert n == int(count_cusps(*m.params, m.r3)) == offset_cusp_reversals_shifted(m)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_thin_shell_at_the_end_of_the_range(seed):
    """At ``|r3| = 1e5`` the section is a shell of radius 1e5 that doubles cannot
    sweep (:data:`~cuspidal.base.tolerances.OFFSET_FLOAT_SWEEP_MAX_R3`); the raised
    precision answers.  Checked: every region's sample has its count by the mpmath
    IK, and the regions are those of the same arm at ``|r3| = 10`` swept in doubles
    (in ``(R0, Z0) = (R - r3^2, z^2 - r3^2)`` the critical curves do not depend on
    ``r3``, only the part ``Z0 >= -r3^2`` shown does: for these draws no event lies
    between the two offsets, as the direct search of cusps also says)."""
    (m,) = _draws(100 + seed, 1, (5.0, 5.0))
    got = workspace_regions(m)
    assert got.precise
    for r in got.regions:
        assert mp_count_ik(m, *r.sample) == r.n_ik
    near = Manipulator(m.d3, m.d4, m.r2, r3=float(np.sign(m.r3) * 10.0))
    assert not workspace_regions(near).precise
    assert _shape(got.regions) == _shape(workspace_regions(near).regions)
    assert offset_cusp_reversals_shifted(m) == offset_cusp_reversals_shifted(near)


@pytest.mark.parametrize("n", [8, pytest.param(40, marks=pytest.mark.slow)])
def test_offset_atlas_points_keep_the_route_in_doubles(n):
    """The points of ``data/offset_atlas_types.csv`` (a seeded sample of ``n``) are swept
    in doubles, as before the raised-precision route existed (so ``make data`` is
    unchanged): the route is taken only where doubles fail or are not trusted."""
    with open(data_file("offset_atlas_types.csv"), newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if float(r["r3"]) != 0.0]
    rng = np.random.default_rng(40)
    for k in rng.choice(len(rows), n, replace=False):
        r = rows[int(k)]
        m = Manipulator(float(r["d3"]), float(r["d4"]), float(r["r2"]), r3=float(r["r3"]))
        assert not workspace_regions(m).precise, m
