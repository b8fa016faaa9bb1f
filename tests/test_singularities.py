import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import (
    Manipulator,
    critical_curves,
    f1_points,
    homotopy_class,
    is_generic,
    non_smooth_points,
    singular_curves,
)
from cuspidal.singular.torus_curves import count_jumps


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
    pts = non_smooth_points(m)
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


# --- the offset r3 != 0 ------------------------------------------------------

from cuspidal.singular import offset_arcs  # noqa: E402
from cuspidal.singular.family import arc_point, f1_theta3, f2_cos_theta2, f2_theta3  # noqa: E402

OFFSET_EXAMPLES = [
    (Manipulator(2, 1.5, 1, r3=0.3), "2(1,0)"),
    (Manipulator(0.75, 0.85, 0.52, r3=0.05), "1(0,0)+2(1,0)"),
    (Manipulator(0.75, 0.85, 0.52, r3=0.3), "2(1,0)"),
    (Manipulator(1, 2, 0.5, r3=0.3), "2(0,0)"),
    (Manipulator(0.5, 3, 0.3, r3=1.0), "4(1,0)"),
]


@pytest.mark.parametrize("m,cls", OFFSET_EXAMPLES, ids=repr)
def test_singular_curves_with_r3(m, cls):
    curves = singular_curves(m)
    assert all(c.factor == "arc" for c in curves)
    assert all(c.theta.shape == (721, 2) for c in curves)
    for c in curves:
        assert np.max(np.abs(m.det_jacobian(c.theta[:, 0], c.theta[:, 1]))) < 1e-11
    # the class of each loop, read from its own jumps (count_jumps), against the
    # sign changes of g at the folds of its arc
    assert homotopy_class(curves) == cls
    assert is_generic(m) and len(non_smooth_points(m)) == 0
    assert f1_points(m).shape == (0, 2)
    crit = critical_curves(m)
    assert len(crit) == len(curves) and all(c.shape == (1441, 2) for c in crit)
    # the critical curves are the FK images of the singular curves sampled alike
    for c, s in zip(crit, singular_curves(m, 1441)):
        p = m.fk(np.column_stack([np.zeros(len(s.theta)), s.theta]))
        assert_allclose(c[:, 0], np.hypot(p[:, 0], p[:, 1]), atol=1e-12)
        assert_allclose(c[:, 1], p[:, 2], atol=1e-7)  # the folds: z = 0 exactly in c


def test_homotopy_class_with_r3_from_a_grid_of_sign_changes():
    """Independent route: a loop of class (1, 0) crosses every column theta2 = const,
    a contractible one misses some; counted from det J on a grid."""
    for m, cls in OFFSET_EXAMPLES:
        th3 = np.linspace(-np.pi, np.pi, 4001)
        cols = np.linspace(-np.pi, np.pi, 73, endpoint=False) + 0.01
        changes = []
        for t2 in cols:
            s = np.sign(m.det_jacobian(t2, th3))
            changes.append(int(np.sum(s[1:] != s[:-1])))
        n_wrapping = int(cls.split("(1,0)")[0][-1]) if "(1,0)" in cls else 0
        # every column meets each wrapping loop at least twice... once per loop
        # (a (1, 0) loop is a graph over theta2 in psi, crossed once per column)
        assert min(changes) >= n_wrapping
        if "(0,0)" in cls:
            assert max(changes) > min(changes)


def test_r3_sign_symmetry_of_the_homotopy_class_and_critical_curves():
    rng = np.random.default_rng(31)
    for _ in range(30):
        d3, d4, r2 = rng.uniform(0.1, 3, 3)
        r3 = rng.uniform(0.01, 2)
        a, b = Manipulator(d3, d4, r2, r3=r3), Manipulator(d3, d4, r2, r3=-r3)
        assert homotopy_class(singular_curves(a)) == homotopy_class(singular_curves(b))
        for ca, cb in zip(critical_curves(a, 301), critical_curves(b, 301)):
            assert_allclose(ca, cb, atol=1e-12)


def test_r3_zero_singularities_are_unchanged():
    m, m0 = Manipulator(0.75, 0.85, 0.52, r3=0.0), Manipulator(0.75, 0.85, 0.52)
    for a, b in zip(singular_curves(m), singular_curves(m0)):
        assert a.factor == b.factor and np.array_equal(a.theta, b.theta)
    for a, b in zip(critical_curves(m), critical_curves(m0)):
        assert np.array_equal(a, b)
    assert np.array_equal(non_smooth_points(m), non_smooth_points(m0))
    assert is_generic(m) == is_generic(m0) and np.array_equal(f1_points(m), f1_points(m0))


def test_the_paper_formulas_refuse_r3():
    m = Manipulator(2, 1.5, 1, r3=0.3)
    for call in (lambda: f2_theta3(m, 0.0), lambda: f1_theta3(m), lambda: f2_cos_theta2(m, 0.1),
                 lambda: arc_point(m, 0.0, 0)):
        with pytest.raises(ValueError, match=r"r3 != 0"):
            call()


def test_non_generic_offset_manipulator():
    # d4^2 = d3^2 + r2^2: a whole singular line; with r3 = 1 it meets an arc
    m = Manipulator(3, 5, 4, r3=1.0)
    curves = singular_curves(m)
    assert [c.factor for c in curves].count("line") == 1
    assert not is_generic(m) and len(non_smooth_points(m)) == 2
    assert len(critical_curves(m)) == len(curves)
    # r3 = 0.05: the line is apart from the arcs
    assert is_generic(Manipulator(3, 5, 4, r3=0.05))
    assert len(offset_arcs.singular_line(Manipulator(3, 5, 4, r3=0.05))) == 1
