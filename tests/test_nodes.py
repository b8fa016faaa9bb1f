import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, critical_curves, is_generic, node_points

from ._brute import curve_self_intersections

PAPER_EXAMPLES = [
    (2.0, 1.5, 1.0), (0.21, 0.05, 0.1), (0.21, 0.25, 0.19), (1.36, 0.75, 0.35),
    (0.75, 0.85, 0.52), (1.11, 1.4, 0.13), (1.97, 0.1, 1.0), (1.97, 1.54, 1.0),
]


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


def test_nodes_have_two_double_roots():
    """At a node the quartic is a (t^2 + p t + q)^2, up to a constant."""
    rng = np.random.default_rng(12)
    found = 0
    for p in rng.uniform(0.1, 2.5, (30, 3)):
        m = Manipulator(*p)
        for (rho, z), pair in zip(node_points(m).points, node_points(m).theta):
            co = m.quartic_coefficients(rho * rho + z * z, z * z)
            for th in pair:
                t = np.tan(th[2] / 2)
                scale = np.abs(co).max() * (1 + abs(t)) ** 4
                assert abs(np.polyval(co, t)) < 1e-7 * scale
                assert abs(np.polyval(np.polyder(co), t)) < 1e-7 * scale
            found += 1
    assert found > 0


def test_node_points_validates():
    with pytest.raises(TypeError, match="m must be"):
        node_points([2.0, 1.5, 1.0])


# --- the offset r3 != 0 ------------------------------------------------------

OFFSET = [(0.75, 0.85, 0.52, 1.0), (1, 2, 0.5, 0.3), (0.5, 3, 0.3, -1.0), (0.21, 0.25, 0.19, 1.0),
          (1.36, 0.75, 0.35, 0.05), (2, 1.5, 1, 0.3), (0.21, 0.25, 0.19, 0.3)]


@pytest.mark.parametrize("p", OFFSET)
def test_offset_nodes_against_polyline_intersections(p):
    m = Manipulator(*p[:3], r3=p[3])
    assert is_generic(m)
    nodes = node_points(m)
    assert curve_self_intersections(critical_curves(m, n=2001)) == len(nodes), p
    for (rho, z), pair in zip(nodes.points, nodes.theta):
        for th in pair:
            x, y, zz = m.fk(th)
            assert_allclose([np.hypot(x, y), zz], [rho, z], atol=1e-8)
            assert abs(m.det_jacobian(th[1], th[2])) < 1e-8
        assert abs(pair[0][2] - pair[1][2]) > 1e-6
        co = m.quartic_coefficients(rho * rho + z * z, z * z)
        for th in pair:
            t = np.tan(th[2] / 2)
            scale = np.abs(co).max() * (1 + abs(t)) ** 4
            assert abs(np.polyval(np.polyder(co), t)) < 1e-7 * scale


def test_offset_nodes_sign_symmetry_and_r3_zero_unchanged():
    rng = np.random.default_rng(51)
    for q in rng.uniform(0.1, 2.5, (20, 3)):
        r3 = rng.uniform(0.01, 1.5)
        a, b = node_points(Manipulator(*q, r3=r3)), node_points(Manipulator(*q, r3=-r3))
        assert_allclose(a.points, b.points, atol=1e-12)
        a0, b0 = node_points(Manipulator(*q, r3=0.0)), node_points(Manipulator(*q))
        assert np.array_equal(a0.points, b0.points) and np.array_equal(a0.theta, b0.theta)


def test_offset_node_points_validates():
    m = Manipulator(1, 2, 0.5, r3=0.3)
    with pytest.raises(ValueError, match="tol"):
        node_points(m, tol=-1.0)


@pytest.mark.slow  # about 20 s: polyline self-intersections of 20 manipulators
def test_offset_nodes_of_random_manipulators_against_polyline_intersections():
    rng = np.random.default_rng(77)
    for _ in range(20):
        m = Manipulator(*rng.uniform(0.1, 2.5, 3), r3=rng.uniform(-1.5, 1.5))
        assert len(node_points(m)) == curve_self_intersections(critical_curves(m, n=1601)), m


def test_offset_node_crossing_z0_is_decided_exactly():
    """A node pair meets z = 0 at r3^2 = -Z0 (Z0 < 0: a 'virtual' node of r3 = 0); just
    below that r3 there is no node, just above there are two, mirror images."""
    d3, d4, r2 = 1.739, 2.068, 1.129
    m0 = Manipulator(d3, d4, r2)
    root = np.sqrt(((d3 - 1.0) ** 2 + r2**2) * ((d3 + 1.0) ** 2 + r2**2))
    a0, b, _, dd, e0 = m0.quartic_coefficients(d4 * d4 - root, 0.0)
    Z0 = (a0 * dd * dd - e0 * b * b) / (b * b - dd * dd)
    assert Z0 < 0
    r3 = float(np.sqrt(-Z0))
    assert len(node_points(m0)) == 0
    assert len(node_points(Manipulator(d3, d4, r2, r3=r3 * (1 - 1e-6)))) == 0
    above = node_points(Manipulator(d3, d4, r2, r3=r3 * (1 + 1e-3)))
    assert len(above) == 2
    assert_allclose(above.points[0], above.points[1] * [1, -1])
    # independent check: the critical curves cross there (polyline intersections)
    m = Manipulator(d3, d4, r2, r3=r3 * (1 + 1e-1))
    assert curve_self_intersections(critical_curves(m, n=2001)) == len(node_points(m)) == 2
