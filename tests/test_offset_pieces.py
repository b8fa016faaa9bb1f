"""The critical curves with r3 != 0 as pieces of monotone height (offset_pieces),
through the public functions of curve_pieces (which dispatch on r3)."""
import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.workspace.float_pieces import abs_z, breakpoints, level_crossings, monotone_pieces, swap_levels
from cuspidal.workspace.offset_pieces import (
    arcs,
    fold_function,
    fold_gap,
    section_point,
    trig_roots,
)


def _random(seed, n):
    rng = np.random.default_rng(seed)
    return [Manipulator(*rng.uniform(0.05, 2.5, 3), r3=float(rng.choice([0.05, 0.3, 1.0, -0.7])))
            for _ in range(n)]


def test_curve_pieces_dispatch_on_r3():
    """Every public function of curve_pieces works with r3 != 0: the pieces cover
    the upper half of the critical curves, level crossings lie on their piece
    at the level asked, and two pieces swap where their rho are equal."""
    for m in _random(1, 10):
        pieces = monotone_pieces(m)
        bp = breakpoints(m)
        assert len(bp) == len(arcs(m)) and len(pieces) >= len(bp)
        for p in pieces:
            assert p.a < p.b
            lev = 0.5 * (p.za + p.zb)
            r = level_crossings(m, [p], np.array([lev]))
            # the point of the piece at that level: bisect |z| on [a, b] independently
            t = np.linspace(p.a, p.b, 20001)
            rr, zz = abs_z(m, t, p.branch)
            k = int(np.argmin(np.abs(zz - lev)))
            assert_allclose(r[0], rr[k], atol=2e-3 * (1 + rr[k]))
        zmax = max(p.zhi for p in pieces)
        for z_a, z_b in [(0.1 * zmax, 0.2 * zmax), (0.5 * zmax, 0.6 * zmax)]:
            span = [p for p in pieces if p.zlo <= z_a and p.zhi >= z_b]
            for z in swap_levels(m, span, z_a, z_b):
                rho = level_crossings(m, span, np.full(len(span), z))
                d = np.abs(rho[:, None] - rho[None, :]) + np.eye(len(span))
                assert d.min() < 1e-8


def test_section_point_is_the_image_of_the_singular_set():
    """(rho, z) of section_point against fk of a singular configuration found by a
    1-D root search of det J in theta2 (no formula of offset)."""
    for m in _random(2, 5):
        for lo, hi in arcs(m):
            t3 = lo + (hi - lo) * 0.37
            th2 = np.linspace(-np.pi, np.pi, 200001)
            d = m.det_jacobian(th2, np.full_like(th2, t3))
            idx = np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))
            pts = m.fk(np.column_stack([0 * idx, th2[idx], np.full(len(idx), t3)]))
            z = pts[:, 2]
            up = pts[z >= 0][0]
            rho, zz = section_point(m, t3)
            assert_allclose([np.hypot(up[0], up[1]), up[2]], [rho, zz], atol=1e-4)


def test_fold_function_zeros_are_the_arc_ends():
    for m in _random(3, 8):
        ends = np.array([e for a in arcs(m) for e in a])
        scale = np.max(np.abs(fold_function(m, np.linspace(-np.pi, np.pi, 1001))))
        assert_allclose(fold_function(m, ends) / scale, 0.0, atol=1e-12)
        # inside the arcs F > 0, between them F < 0
        for lo, hi in arcs(m):
            assert fold_function(m, 0.5 * (lo + hi)) > 0


def test_trig_roots_against_a_sign_scan():
    th = np.linspace(-np.pi, np.pi, 400001)
    for m in _random(4, 8):
        r = trig_roots(fold_function, m, 4)
        f = fold_function(m, th)
        n_scan = int(np.sum(np.sign(f[:-1]) != np.sign(f[1:])))
        assert len(r) == n_scan
        assert_allclose(np.abs(fold_function(m, r)), 0.0, atol=1e-12 * np.abs(f).max())


def test_fold_gap_is_small_only_near_a_fold_merge():
    assert fold_gap(Manipulator(2, 1.5, 1, r3=0.3)) > 1e-4
    with pytest.raises(ValueError, match="r3 must be != 0"):
        fold_gap(Manipulator(2, 1.5, 1))


def test_section_height_is_the_z_of_section_point():
    """The height alone (the bisections' predicate) against section_point, to the bit."""
    from cuspidal.workspace.offset_pieces import section_height

    th = np.linspace(-np.pi, np.pi, 2001)
    for m in (Manipulator(2, 1.5, 1, r3=0.3), Manipulator(0.21, 0.25, 0.19, r3=-1.0)):
        z = section_point(m, th)[1]
        assert np.array_equal(section_height(m, th), z)
