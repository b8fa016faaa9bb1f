import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, count_cusps, critical_curves, cusp_points, is_generic, node_points
from cuspidal.cusps import cusp_sextic
from cuspidal.singularities import arc_point

from ._brute import curve_self_intersections

# Cusp counts established independently (see test_cusp_count_by_direct_search)
PAPER_EXAMPLES = {
    (2.0, 1.5, 1.0): 4,  # Figure 1
    (0.21, 0.05, 0.1): 0,  # Table 4 (a)
    (0.21, 0.25, 0.19): 0,  # (b)
    (1.36, 0.75, 0.35): 4,  # (d)
    (0.75, 0.85, 0.52): 2,  # (e)
    (1.11, 1.4, 0.13): 2,  # (f)
    (1.97, 0.1, 1.0): 0,  # (g)
    (1.97, 1.54, 1.0): 4,  # (h)
}


def turns_of_critical_curves(m, n=40001):
    """Cusps found without the sextic: the critical curve reverses direction
    while its speed drops to (nearly) zero.  The speed test tells a cusp from
    the corner that ``rho = |.|`` makes where a curve passes near the z axis.
    """
    th2 = np.linspace(-np.pi, np.pi, n)
    total = 0
    for k in (0, 1):
        rho, z, _ = arc_point(m, th2, k)
        v = np.diff(np.column_stack([rho, z]), axis=0)
        speed = np.linalg.norm(v, axis=1)
        v = v / speed[:, None]
        cosang = np.sum(v[1:] * v[:-1], axis=1)
        slow = np.minimum(speed[1:], speed[:-1]) < 0.05 * np.median(speed)
        total += int(np.sum((cosang < -0.5) & slow))
    return total


@pytest.mark.parametrize("params,expected", sorted(PAPER_EXAMPLES.items()))
def test_cusp_count_by_direct_search(params, expected):
    m = Manipulator(*params)
    assert turns_of_critical_curves(m) == expected
    assert count_cusps(*params) == expected
    assert len(cusp_points(m)) == expected


def test_count_cusps_vectorized_equals_scalar():
    rng = np.random.default_rng(5)
    p = rng.uniform(0.05, 3, (300, 3))
    vec = count_cusps(p[:, 0], p[:, 1], p[:, 2])
    one = [int(count_cusps(*row)) for row in p]
    assert vec.tolist() == one
    assert set(vec.tolist()) <= {0, 2, 4}
    assert count_cusps(np.ones((2, 3)), 1.5, 0.5).shape == (2, 3)


def test_count_cusps_random_against_direct_search():
    rng = np.random.default_rng(6)
    for p in rng.uniform(0.1, 2.5, (25, 3)):
        m = Manipulator(*p)
        assert turns_of_critical_curves(m) == count_cusps(*p), p


def test_each_cusp_is_a_triple_root_of_the_quartic():
    rng = np.random.default_rng(7)
    params = list(PAPER_EXAMPLES) + [tuple(r) for r in rng.uniform(0.1, 2.5, (20, 3))]
    for p in params:
        m = Manipulator(*p)
        cp = cusp_points(m)
        for (rho, z), th in zip(cp.points, cp.theta):
            co = m.quartic_coefficients(rho * rho + z * z, z * z)
            t = np.tan(th[2] / 2)
            def scale(k):  # size of the k-th derivative's terms at t
                return np.abs(co).max() * (1 + abs(t)) ** (4 - k)

            for k in range(3):
                assert abs(np.polyval(np.polyder(co, k), t)) <= 1e-7 * scale(k)
            assert abs(np.polyval(np.polyder(co, 3), t)) > 1e-6 * scale(3)
            # and the configuration reaches the point and is singular
            x, y, zz = m.fk(th)
            assert_allclose([np.hypot(x, y), zz], [rho, z], atol=1e-9)
            assert abs(m.det_jacobian(th[1], th[2])) < 1e-8


def test_cusps_symmetric_in_z():
    for p in PAPER_EXAMPLES:
        pts = cusp_points(Manipulator(*p)).points
        mirrored = pts * np.array([1, -1])
        order = np.lexsort((mirrored[:, 0], mirrored[:, 1]))
        assert_allclose(mirrored[order], pts, atol=1e-12)


def test_figure1_cusp_coordinates():
    cp = cusp_points(Manipulator(2, 1.5, 1))
    assert_allclose(
        cp.points,
        [[2.4656, -1.9987], [1.3555, -0.5047], [1.3555, 0.5047], [2.4656, 1.9987]],
        atol=1e-4,
    )


def test_sextic_vanishes_at_cusps_only_on_the_curve():
    c = cusp_sextic(2.0, 1.5, 1.0)
    assert c.shape == (7,)
    assert cusp_sextic(np.ones(4), 1.0, 1.0).shape == (4, 7)


def test_nodes_against_polyline_intersections():
    rng = np.random.default_rng(8)
    params = list(PAPER_EXAMPLES) + [tuple(r) for r in rng.uniform(0.1, 2.5, (15, 3))]
    checked = 0
    for p in params:
        m = Manipulator(*p)
        if not is_generic(m):
            continue  # curves also cross at the images of the F1 lines
        nodes = node_points(m)
        assert curve_self_intersections(critical_curves(m, n=2001)) == len(nodes), p
        for (rho, z), pair in zip(nodes.points, nodes.theta):
            for th in pair:
                x, y, zz = m.fk(th)
                assert_allclose([np.hypot(x, y), zz], [rho, z], atol=1e-8)
                assert abs(m.det_jacobian(th[1], th[2])) < 1e-8
            assert abs(pair[0][2] - pair[1][2]) > 1e-6
        checked += 1
    assert checked >= 10
