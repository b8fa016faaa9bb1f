import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.features.nodes import node_points
from cuspidal.model.kinematics import fk
from cuspidal.singular.family import f2_theta3
from cuspidal.workspace.float_pieces import Piece, abs_z, level_crossings, monotone_pieces, swap_levels

CASES = [(2.0, 1.5, 1.0), (0.21, 0.05, 0.1), (1.36, 0.75, 0.35), (0.75, 0.85, 0.52), (1.11, 1.4, 0.13)]


def _fk_abs_z(m, th2, branch):
    """``(rho, |z|)`` of the F2 point by forward kinematics (an independent route)."""
    th2 = np.asarray(th2, dtype=float)
    th3 = f2_theta3(m, th2, branch)
    p = fk(m, np.column_stack([np.zeros_like(th2), th2, th3]))
    return np.hypot(p[:, 0], p[:, 1]), np.abs(p[:, 2])


@pytest.mark.parametrize("p", CASES)
def test_pieces_tile_both_branches_and_are_monotone(p):
    m = Manipulator(*p)
    pieces = monotone_pieces(m)
    for k in (0, 1):
        own = sorted((q for q in pieces if q.branch == k), key=lambda q: q.a)
        assert own[0].a == 0.0 and own[-1].b == pytest.approx(np.pi)
        assert all(q.b == r.a for q, r in zip(own, own[1:]))
        for q in own:
            _, z = _fk_abs_z(m, np.linspace(q.a, q.b, 2001), k)
            dz = np.diff(z) * (1.0 if q.zb >= q.za else -1.0)
            assert dz.min() >= -1e-12, (k, q)
            assert_allclose([z[0], z[-1]], [q.za, q.zb], atol=1e-12)


@pytest.mark.parametrize("p", CASES)
def test_level_crossings_agree_with_a_dense_polyline(p):
    m = Manipulator(*p)
    pieces = [q for q in monotone_pieces(m) if q.zhi - q.zlo > 1e-3]
    rng = np.random.default_rng(3)
    levels = np.array([rng.uniform(q.zlo, q.zhi) for q in pieces])
    rho = level_crossings(m, pieces, levels)
    for q, lev, r in zip(pieces, levels, rho):
        rr, zz = _fk_abs_z(m, np.linspace(q.a, q.b, 20001), q.branch)
        order = np.argsort(zz)
        assert_allclose(r, np.interp(lev, zz[order], rr[order]), atol=1e-5)


def test_level_crossings_of_no_piece_is_empty():
    assert level_crossings(Manipulator(2.0, 1.5, 1.0), [], np.empty(0)).shape == (0,)


@pytest.mark.parametrize("p", [(1.36, 0.75, 0.35), (1.11, 1.4, 0.13)])
def test_swap_levels_find_the_nodes(p):
    # the nodes are computed algebraically (cuspidal.features.nodes); two pieces cross there
    m = Manipulator(*p)
    zn = float(np.max(node_points(m).z))
    eps = 1e-3
    ps = [q for q in monotone_pieces(m) if q.zlo < zn - eps and q.zhi > zn + eps]
    found = swap_levels(m, ps, zn - eps, zn + eps)
    assert len(found) == 1
    assert_allclose(found[0], zn, atol=1e-9)


def test_swap_levels_of_pieces_that_keep_their_order_is_empty():
    m = Manipulator(2.0, 1.5, 1.0)  # no node
    ps = monotone_pieces(m)
    z_a, z_b = 0.2 * max(q.zhi for q in ps), 0.3 * max(q.zhi for q in ps)
    ps = [q for q in ps if q.zlo < z_a and q.zhi > z_b]
    assert len(ps) >= 2
    assert swap_levels(m, ps, z_a, z_b) == []


def test_abs_z_is_non_negative_and_pieces_are_frozen():
    m = Manipulator(0.75, 0.85, 0.52)
    _, z = abs_z(m, np.linspace(0.0, np.pi, 50), 1)
    assert z.min() >= 0.0
    q = Piece(0, 0.0, 1.0, 0.5, 0.2)
    assert (q.zlo, q.zhi) == (0.2, 0.5)
    with pytest.raises(AttributeError):
        q.a = 2.0  # type: ignore[misc]


# --- the raised-precision pieces (the certified route of the sweep) ------------------

@pytest.mark.parametrize("p", CASES)
def test_precise_pieces_match_the_pieces_in_doubles_away_from_surfaces(p):
    """Away from the surfaces the pieces at 40 digits are those in doubles, and a
    crossing at 40 digits is the forward-kinematics point of the float one."""
    from cuspidal.workspace.precise_sweep import PrecisePieces

    m = Manipulator(*p)
    fl, pr = monotone_pieces(m), PrecisePieces(m, 40).pieces
    key = lambda q: (q.branch, float(q.a))  # noqa: E731
    fl, pr = sorted(fl, key=key), sorted(pr, key=key)
    assert [q.branch for q in fl] == [q.branch for q in pr]
    assert_allclose([float(q.a) for q in pr], [q.a for q in fl], atol=1e-9)
    assert_allclose([float(q.zb) for q in pr], [q.zb for q in fl], rtol=1e-9, atol=1e-12)
    geo = PrecisePieces(m, 40)
    levels = [0.5 * (q.za + q.zb) for q in fl]
    want = level_crossings(m, fl, np.array(levels))
    got = geo.crossings(sorted(geo.pieces, key=key), levels)
    assert_allclose([float(g) for g in got], want, rtol=1e-9)


def test_precise_node_levels_are_the_nodes():
    from cuspidal.workspace.precise_sweep import PrecisePieces

    for p in [(1.3, 2.526746036543099, 0.5), (0.3, 0.5, 0.2), (2.0, 1.5, 1.0)]:
        m = Manipulator(*p)
        nz = sorted({abs(float(z)) for z in node_points(m).z})
        lv = sorted(float(v) for v in PrecisePieces(m, 40).node_levels())
        # every node's level is one of the closed-form levels (which may hold more)
        for z in nz:
            assert min(abs(z - v) for v in lv) < 1e-9 * max(1.0, z)


@pytest.mark.parametrize("n_points", [5, pytest.param(12, marks=pytest.mark.slow)])
def test_certified_cusp_count_against_mpmath_next_to_disc_s(n_points):
    """Within rounding of disc_S (two cusps merge) the certified count is the
    80-digit mpmath count, where the float Sturm count may not be."""
    from cuspidal.singular import surfaces
    from cuspidal.workspace.precise_sweep import certified_cusp_count

    from ._brute import mp_count_cusps

    s = surfaces.surface("disc_S")
    rng = np.random.default_rng(3)
    grid = np.geomspace(1e-3, 10.0, 60)
    done = 0
    while done < n_points:
        d3, r2 = 10.0 ** rng.uniform(-2, 0.6, 2)
        signs = [s.exact_sign(d3, g, r2) for g in grid]
        ks = [k for k in range(59) if signs[k] * signs[k + 1] < 0]
        if not ks:
            continue
        a, b = grid[ks[0]], grid[ks[0] + 1]
        sa = s.exact_sign(d3, a, r2)
        for _ in range(200):
            mid = 0.5 * (a + b)
            if mid in (a, b):
                break
            a, b = (mid, b) if s.exact_sign(d3, mid, r2) == sa else (a, mid)
        for d4 in (a, b, a * (1 - 1e-12), b * (1 + 1e-12)):
            assert certified_cusp_count(Manipulator(d3, d4, r2)) == mp_count_cusps(d3, d4, r2)
        done += 1
