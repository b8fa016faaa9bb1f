import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import (
    Manipulator,
    critical_curves,
    crossing_points,
    f1_points,
    homotopy_class,
    is_generic,
    singular_curves,
)
from cuspidal.singularities import count_jumps


def test_singular_curves_are_singular():
    rng = np.random.default_rng(9)
    for p in rng.uniform(0.05, 2.5, (20, 3)):
        m = Manipulator(*p)
        for c in singular_curves(m):
            th = c.theta
            assert_allclose(m.det_jacobian(th[:, 0], th[:, 1]), 0.0, atol=1e-12)


def test_curves_close_and_jump_counts():
    m = Manipulator(0.75, 0.85, 0.52)
    curves = singular_curves(m)
    assert [c.factor for c in curves] == ["F2", "F2", "F1", "F1"]
    for c in curves:
        assert c.jumps in {(1, 0), (-1, 0)}
        segs = c.segments()
        assert sum(len(s) for s in segs) >= len(c.theta)
        for seg in segs:  # each piece lies in the square and is continuous
            assert np.all(np.abs(seg) <= np.pi)
            assert np.all(np.abs(np.diff(seg, axis=0)) < 0.5)


def test_figure2_loops():
    """The paper's Figure 2: L1 (1,0), L2 (0,1), L3 (0,0)."""
    t = np.linspace(-np.pi, np.pi, 400, endpoint=False)
    L1 = np.column_stack([t, 0.5 + 0.3 * np.sin(t)])
    L2 = np.column_stack([1.0 + 0.2 * np.cos(t), t])
    L3 = np.column_stack([0.5 + 0.8 * np.cos(t), 0.3 + 0.8 * np.sin(t)])
    assert count_jumps(L1) == (1, 0)
    assert count_jumps(L2) == (0, 1)
    assert count_jumps(L3) == (0, 0)
    # a loop that winds twice along theta2 and once along theta3
    tt = np.linspace(0, 2 * np.pi, 800, endpoint=False)
    L4 = (np.column_stack([2 * tt, tt]) + np.pi) % (2 * np.pi) - np.pi
    assert count_jumps(L4) == (2, 1)
    assert homotopy_class([L1, L1, L3]) == "1(0,0)+2(1,0)"


def test_homotopy_of_generic_quaternary_examples():
    for p in [(2, 1.5, 1), (1.36, 0.75, 0.35), (1.97, 1.54, 1)]:
        assert homotopy_class(singular_curves(Manipulator(*p))) == "2(1,0)"


def test_crossing_points_are_non_generic_points():
    m = Manipulator(0.75, 0.85, 0.52)
    pts = crossing_points(m)
    assert len(pts) == 2 and not is_generic(m)
    h = 1e-6
    for t2, t3 in pts:
        assert abs(m.det_jacobian(t2, t3)) < 1e-12
        g2 = (m.det_jacobian(t2 + h, t3) - m.det_jacobian(t2 - h, t3)) / (2 * h)
        g3 = (m.det_jacobian(t2, t3 + h) - m.det_jacobian(t2, t3 - h)) / (2 * h)
        assert abs(g2) < 1e-6 and abs(g3) < 1e-6  # condition (1) of the paper fails


def test_genericity_boundary_for_small_d3():
    # For d3 < 1 the F1 lines cross F2 iff (d4^2 - d3^2)(1 - d3)^2 <= r2^2 d3^2
    d3, r2 = 0.5, 0.3
    d4_star = np.sqrt(d3**2 + (r2 * d3 / (1 - d3)) ** 2)
    assert not is_generic(Manipulator(d3, d4_star * (1 - 1e-6), r2))
    assert is_generic(Manipulator(d3, d4_star * (1 + 1e-6), r2))
    assert is_generic(Manipulator(d3, 0.99 * d3, r2))


def test_critical_curves_and_f1_points():
    m = Manipulator(0.75, 0.85, 0.52)
    curves = critical_curves(m, n=501)
    assert len(curves) == 2 and curves[0].shape == (501, 2)
    assert np.all(curves[0][:, 0] >= 0)
    pts = f1_points(m)
    assert pts.shape == (2, 2)
    # the F1 line maps to the point: fk along the line is constant in the section
    a = np.arccos(-m.d3 / m.d4)
    th = np.column_stack([np.zeros(7), np.linspace(-3, 3, 7), np.full(7, a)])
    p = m.fk(th)
    assert_allclose(np.hypot(p[:, 0], p[:, 1]), pts[0, 0])
    assert_allclose(p[:, 2], 0.0, atol=1e-12)


@pytest.mark.parametrize("d4", [0.5, 1.0])
def test_no_f1_lines_below_d3(d4):
    m = Manipulator(1.0 + (d4 == 1.0) * 0.5, d4, 0.3)
    assert len(singular_curves(m)) == 2
