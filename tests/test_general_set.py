"""The singular set of any 3R (cuspidal.singular.general_set), each fact by an independent route:
``det J`` of the DH product, its sign changes on the torus, and the existing models' singular
sets on the paper's family and the offset (the general formulas called on their inputs)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.base.paths import data_file
from cuspidal.base.tables import read_csv
from cuspidal.singular import family, general_set, offset_set, singularities
from cuspidal.singular.torus_curves import homotopy_class


def random_general(rng, n: int) -> list[Manipulator]:
    """Seeded random general 3R: twists away from 0 and pi for alpha2, lengths over d2."""
    out = []
    while len(out) < n:
        a2, a3 = rng.uniform(-math.pi, math.pi, 2)
        if abs(math.sin(a2)) < 0.2:
            continue
        d3, d4 = rng.uniform(0.2, 2.5, 2)
        r2, r3, r4 = rng.uniform(-1.2, 1.2, 3)
        out.append(Manipulator(float(d3), float(d4), float(r2), float(r3), alpha2=float(a2),
                               alpha3=float(a3), r4=float(r4)))
    return out


def table4() -> list[Manipulator]:
    rows = read_csv(data_file("table4.csv"))
    return [Manipulator(float(r["d3"]), float(r["d4"]), float(r["r2"])) for r in rows]


def random_orthogonal(rng, n: int, offset: bool) -> list[Manipulator]:
    d3, d4 = rng.uniform(0.1, 2.5, (2, n))
    r2 = rng.uniform(0.05, 1.5, n)
    r3 = rng.uniform(0.1, 1.0, n) * rng.choice([-1.0, 1.0], n) if offset else np.zeros(n)
    return [Manipulator(float(a), float(b), float(c), float(d)) for a, b, c, d in zip(d3, d4, r2, r3)]


GENERAL = random_general(np.random.default_rng(2022), 30)
ORTHOGONAL = (table4() + random_orthogonal(np.random.default_rng(7), 10, False)
              + random_orthogonal(np.random.default_rng(8), 10, True))


def quick_then_slow(ms: list, quick: int) -> list:
    """The first ``quick`` manipulators as plain cases, the others marked slow (the test budget)."""
    return [pytest.param(m, id=repr(m), marks=() if i < quick else pytest.mark.slow)
            for i, m in enumerate(ms)]


@pytest.mark.parametrize("m", quick_then_slow(GENERAL, 8))
def test_curves_lie_on_det_j_zero_and_images_are_the_fk(m):
    for c in general_set.curves(m, 401):
        assert_allclose(m.det_jacobian(c.theta[:, 0], c.theta[:, 1]), 0.0, atol=1e-9)
    ims = general_set.images(m, 401)
    for c, im in zip(general_set.curves(m, 401), ims):
        p = m.fk(np.column_stack([np.zeros(len(c.theta)), c.theta]))
        assert_allclose(im, np.column_stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]]), atol=1e-12)


@pytest.mark.parametrize("m", quick_then_slow(GENERAL[:15], 4))
def test_arcs_count_the_sign_changes_of_det_j(m):
    """Above each theta3 the singular set has 2 points per arc covering it (1 per loop):
    the sign changes of det J round the theta2-circle, on a fine grid."""
    s = general_set.general_set(m)
    th2 = np.linspace(-np.pi, np.pi, 8193)[:-1]
    rng = np.random.default_rng(1)
    for th3 in rng.uniform(-np.pi, np.pi, 40):
        if len(s.folds) and np.min(np.abs(np.angle(np.exp(1j * (s.folds - th3))))) < 1e-3:
            continue
        d = m.det_jacobian(th2, np.full_like(th2, th3))
        changes = int(np.sum(np.sign(d) != np.sign(np.roll(d, 1))))
        inside = sum(any(a.lo <= th3 + k * 2 * np.pi <= a.hi for k in (-1, 0, 1)) for a in s.arcs)
        assert changes == 2 * inside + 2 * s.loops  # the two loops: one point each


def _existing(m):
    return family if m.r3 == 0.0 else offset_set


@pytest.mark.parametrize("m", quick_then_slow(ORTHOGONAL, 8))
def test_agrees_with_the_existing_models(m):
    old = _existing(m)  # Table 4 (c), d3 = d4: the double F1 line theta3 = pi, a root at t = inf
    assert homotopy_class(general_set.curves(m, 721)) == homotopy_class(old.curves(m, 721))
    assert general_set.is_generic(m) == singularities.is_generic(m)
    assert_allclose(np.sort(general_set.point_images(m), axis=0), np.sort(old.point_images(m), axis=0),
                    atol=1e-9)
    a, b = general_set.non_smooth_points(m), old.non_smooth_points(m)
    assert a.shape == b.shape
    if len(a):
        d = np.angle(np.exp(1j * (a[:, None, :] - b[None, :, :])))
        assert np.max(np.min(np.max(np.abs(d), axis=-1), axis=1)) < 1e-6


def test_degenerate_designs_raise_or_report():
    # alpha3 = 0 (axes 2 and 3 parallel, an elbow arm): the elbow lines theta3 = 0 and pi (the
    # second a common root at t = inf), crossing the arc: not generic
    elbow = Manipulator(1.0, 1.5, 0.5, alpha3=0.0)
    s = general_set.general_set(elbow)
    assert_allclose(np.sort(np.abs(s.lines)), [0.0, np.pi]) and not general_set.is_generic(elbow)
    th2 = np.linspace(-np.pi, np.pi, 7)
    for a in s.lines:
        assert_allclose(elbow.det_jacobian(th2, np.full(7, a)), 0.0, atol=1e-12)
    s = general_set.general_set(Manipulator(1.0, 2.0, 0.5, alpha2=math.pi / 3, alpha3=math.pi / 2))
    assert len(s.lines) == 2  # the end point on axis 2 at A = 0: two lines, each a point's preimage
    assert len(general_set.point_images(Manipulator(1.0, 2.0, 0.5, alpha2=math.pi / 3,
                                                    alpha3=math.pi / 2))) == 2


@pytest.mark.parametrize("m", quick_then_slow(GENERAL, 6))
def test_exact_curve_classes_are_those_of_dense_polylines(m):
    assert homotopy_class(general_set.curve_classes(m)) == homotopy_class(general_set.curves(m, 20001))


def test_exact_curve_classes_where_a_coarse_polyline_misreads_an_arc():
    # phi turns fast along the second arc: 721 points read it (0, 0), the exact class is (1, 0)
    m = Manipulator(1.7964555548363554, 2.3454269500672646, -0.6549363280831472, -0.8551023444424154,
                    alpha2=-1.9327689457589936, alpha3=-0.9617943878520125, r4=-0.19836823805040749)
    assert homotopy_class(general_set.curve_classes(m)) == "2(1,0)"
    assert homotopy_class(general_set.curves(m, 20001)) == "2(1,0)"
