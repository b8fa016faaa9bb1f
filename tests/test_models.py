"""Every model of the library against the same checks, side by side.

Each table ``MODELS`` (ARCHITECTURE.md, "Models") holds one implementation per
model; here each implementation is checked against an independent route (the
forward kinematics, ``det J`` of :mod:`cuspidal.model.kinematics`, finite
differences, pointwise IK counts), with the same test for every model.  A
model added to :class:`cuspidal.model.choice.Model` without examples here
fails :func:`test_every_model_has_examples`.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, n_ik
from cuspidal.classification import classify as classify_mod
from cuspidal.features import aspects as aspects_mod
from cuspidal.features import cusps, nodes
from cuspidal.model import ik
from cuspidal.model.choice import Model, ModelNotAvailable, model_of
from cuspidal.motion import certify
from cuspidal.singular import singularities
from cuspidal.workspace import float_pieces, regions

EXAMPLES = {
    Model.FAMILY: [
        Manipulator(2.0, 1.5, 1.0),  # the paper's Figure 1
        Manipulator(1.0, 2.0, 0.5),  # two F1 lines
        Manipulator(0.75, 0.85, 0.52),  # Table 4 (e)
    ],
    Model.OFFSET: [
        Manipulator(2.0, 1.5, 1.0, 0.3),
        Manipulator(0.75, 0.85, 0.52, 0.3),
        Manipulator(0.5, 3.0, 0.3, 1.0),
        Manipulator(1.2, 0.4, 2.0, -1.0),
    ],
    Model.GENERAL: [
        Manipulator(2.0, 1.5, 1.0, alpha3=1.1),
        Manipulator(0.7, 1.3, -0.4, 0.5, alpha2=1.1, alpha3=-0.6, r4=0.2),
        Manipulator(1.0, 2.0, 0.5, alpha2=math.pi / 3, alpha3=math.pi / 2),
        Manipulator(2.0, 1.5, 1.0, 0.1, r4=0.2),  # the paper's twists, r4 != 0
    ],
}
TABLES = [
    ik.MODELS,
    singularities.MODELS,
    cusps.CUSP_POINTS,
    nodes.MODELS,
    aspects_mod.MODELS,
    float_pieces.MODELS,
    regions.MODELS,
    certify.MODELS,
    classify_mod.CLASSIFIERS,
]
#: The tables that have no entry yet for a model, listed explicitly: asked for
#: it they raise ModelNotAvailable (checked below); every other pair is checked.
MISSING: dict = {}
#: The models with every table: the checks below that need several tables run on them.
COMPLETE = [k for k in Model if not MISSING.get(k)]
CASES = [pytest.param(m, id=f"{k.name}-{m!r}") for k in COMPLETE for m in EXAMPLES[k]]
ALL_CASES = [pytest.param(m, id=f"{k.name}-{m!r}") for k, ms in EXAMPLES.items() for m in ms]


def _section(m: Manipulator, theta: np.ndarray) -> np.ndarray:
    p = m.fk(theta)
    return np.column_stack([np.hypot(p[..., 0], p[..., 1]), p[..., 2]])


def _torus(curve: np.ndarray) -> np.ndarray:
    """``(theta2, theta3)`` polyline -> configurations with ``theta1 = 0``."""
    return np.column_stack([np.zeros(len(curve)), curve])


def test_every_model_has_examples():
    assert set(EXAMPLES) == set(Model)
    for ms in EXAMPLES.values():
        assert ms and all(model_of(m) in EXAMPLES for m in ms)
    for k, ms in EXAMPLES.items():
        assert {model_of(m) for m in ms} == {k}


@pytest.mark.parametrize("table", TABLES, ids=lambda t: type(next(iter(t.values()))).__name__)
def test_every_table_covers_every_model(table):
    missing = {k for k, tables in MISSING.items() if any(t is table for t in tables)}
    assert set(table) == set(Model) - missing


@pytest.mark.parametrize("model", [k for k in MISSING if MISSING[k]], ids=lambda k: k.name)
def test_a_missing_entry_raises_model_not_available(model):
    m = EXAMPLES[model][0]
    for table in MISSING[model]:
        with pytest.raises(ModelNotAvailable, match="not yet available for"):
            table[model_of(m)]
    if any(t is classify_mod.CLASSIFIERS for t in MISSING[model]):
        with pytest.raises(ModelNotAvailable, match="classification"):
            classify_mod.classify(m)


@pytest.mark.parametrize("m", CASES)
def test_singular_curves_lie_on_det_j_zero(m):
    scale = m.d4 * (1.0 + m.d3 + m.d4 + m.r2 + abs(m.r3)) ** 2
    for c in singularities.singular_curves(m, n=401):
        assert_allclose(m.det_jacobian(c.theta[:, 0], c.theta[:, 1]), 0.0, atol=1e-9 * scale)


@pytest.mark.parametrize("m", CASES)
def test_critical_curves_are_the_images_of_the_singular_curves(m):
    n = 401
    curves = singularities.singular_curves(m, n)
    images = singularities.critical_curves(m, n)
    points = singularities.f1_points(m)
    assert len(images) + len(points) == len(curves)
    for c, im in zip(curves, images):
        assert_allclose(_section(m, _torus(c.theta)), im, atol=1e-9)
    for c, p in zip(curves[len(images):], points):  # curves that map to one point
        assert_allclose(_section(m, _torus(c.theta)), np.broadcast_to(p, (n, 2)), atol=1e-9)


@pytest.mark.parametrize("m", CASES)
def test_non_smooth_points_zero_det_j_and_its_gradient(m):
    pts = singularities.non_smooth_points(m)
    assert singularities.is_generic(m) == (len(pts) == 0 and m.d3 != m.d4)
    if len(pts):
        assert_allclose(m.det_jacobian(pts[:, 0], pts[:, 1]), 0.0, atol=1e-9)
        g = certify.det_jacobian_gradient(m, pts[:, 0], pts[:, 1])
        assert_allclose(g, 0.0, atol=1e-7)


@pytest.mark.parametrize("m", CASES)
def test_cusps_and_nodes_are_singular_configurations_mapping_to_their_points(m):
    cp = cusps.cusp_points(m)
    if len(cp.points):
        assert_allclose(m.det_jacobian(cp.theta[:, 1], cp.theta[:, 2]), 0.0, atol=1e-8)
        assert_allclose(_section(m, cp.theta), cp.points, atol=1e-8)
    nd = nodes.node_points(m)
    for p, pair in zip(nd.points, nd.theta):
        assert_allclose(m.det_jacobian(pair[:, 1], pair[:, 2]), 0.0, atol=1e-8)
        assert_allclose(_section(m, pair), np.vstack([p, p]), atol=1e-8)
        assert np.max(np.abs(np.angle(np.exp(1j * (pair[0] - pair[1]))))) > 1e-3


@pytest.mark.parametrize("m", CASES)
def test_solutions_per_aspect_add_up_to_the_ik_count(m):
    if not singularities.is_generic(m):
        pytest.skip("aspect labels need a generic manipulator")
    rng = np.random.default_rng(11)
    p = m.fk(rng.uniform(-np.pi, np.pi, (60, 3)))
    per = aspects_mod.solutions_per_aspect(m, p)
    assert_allclose(per.sum(axis=1), n_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2]))
    a = aspects_mod.aspects(m)
    assert per.shape[1] >= a.n_aspects_merged >= 1


@pytest.mark.parametrize("m", ALL_CASES)  # certify.MODELS has every model
def test_det_j_gradient_and_bounds_against_finite_differences(m):
    rng = np.random.default_rng(3)
    t2, t3 = rng.uniform(-np.pi, np.pi, (2, 400))
    h = 1e-6
    fd = np.column_stack([
        (m.det_jacobian(t2 + h, t3) - m.det_jacobian(t2 - h, t3)) / (2 * h),
        (m.det_jacobian(t2, t3 + h) - m.det_jacobian(t2, t3 - h)) / (2 * h),
    ])
    g = certify.det_jacobian_gradient(m, t2, t3)
    assert_allclose(g, fd, atol=1e-6 * (1 + np.abs(fd).max()))
    assert np.linalg.norm(g, axis=1).max() <= certify.det_lipschitz_bound(m)
    hh = 1e-4
    hess = np.stack([
        (certify.det_jacobian_gradient(m, t2 + hh, t3) - g) / hh,
        (certify.det_jacobian_gradient(m, t2, t3 + hh) - g) / hh,
    ], axis=1)
    assert np.linalg.norm(hess, ord=2, axis=(1, 2)).max() <= certify.det_hessian_bound(m) * (1 + 1e-3)


@pytest.mark.parametrize("m", ALL_CASES)
def test_the_lift_recovers_theta2_and_the_reach_bounds_fk(m):
    rng = np.random.default_rng(5)
    th = rng.uniform(-np.pi, np.pi, (300, 3))
    p = m.fk(th)
    R, z = np.sum(p * p, axis=1), p[:, 2]
    assert R.max() <= ik.reach_squared(m)
    th2, *_ = ik.lift_theta2(m, th[:, 2], R, z)
    assert_allclose(np.angle(np.exp(1j * (th2 - th[:, 1]))), 0.0, atol=1e-7)


@pytest.mark.parametrize("m", CASES)
def test_pieces_have_monotone_height_between_their_ends(m):
    for piece in float_pieces.monotone_pieces(m):
        s = np.linspace(piece.a, piece.b, 41)
        _, z = float_pieces.abs_z(m, s, piece.branch)
        # the ends of the offset's pieces are folds, where |z| ~ sqrt(theta - fold):
        # a rounding of 1e-16 in theta is ~1e-8 in |z|
        assert_allclose([z[0], z[-1]], [piece.za, piece.zb], atol=1e-6)
        d = np.diff(z) * np.sign(piece.zb - piece.za or 1.0)
        assert d.min() >= -1e-9 * (1 + np.abs(z).max())
