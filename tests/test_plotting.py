"""Tests of the manipulator plotting functions (joint space, section, Figure 5)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from numpy.testing import assert_allclose  # noqa: E402

from cuspidal import (
    Manipulator,
    aspects,
    critical_curves,
    cusp_points,
    n_ik,
    workspace_regions,
)  # noqa: E402
from cuspidal.plotting import (
    ASPECT_LABEL_GID,
    REGION_LABEL_GID,
    aspect_grid,
    auto_inset,
    plot_joint_space,
    plot_manipulator,
    plot_section,
    region_extent,
    save_figure,
)

# Table 4 of the paper, parameters as printed: (d3, r2, d4)
EXAMPLES = {
    "a": (0.21, 0.10, 0.05), "b": (0.21, 0.19, 0.25), "c": (0.21, 0.20, 0.21),
    "d": (1.36, 0.35, 0.75), "e": (0.75, 0.52, 0.85), "f": (1.11, 0.13, 1.40),
    "g": (1.97, 1.00, 0.10), "h": (1.97, 1.00, 1.54),
}


def _manip(key):
    d3, r2, d4 = EXAMPLES[key]
    return Manipulator(d3, d4, r2)


def _region_labels(ax):
    axes = [ax] + ([ax.cuspidal_inset] if ax.cuspidal_inset is not None else [])
    out = []
    for a in axes:
        for t in a.texts:
            if t.get_gid() == REGION_LABEL_GID:
                x, y = t.get_position()
                out.append((float(x), float(y), int(t.get_text())))
    return out


def _check_section_labels(m, ax):
    labels = _region_labels(ax)
    curves = np.concatenate([c for c in critical_curves(m)])
    span = float(max(np.ptp(curves[:, 0]), np.ptp(curves[:, 1])))
    assert labels, "no region label drawn"
    pos = np.array([(x, y) for x, y, _ in labels])
    count = np.array([c for _, _, c in labels])
    # each label is the number of IK solutions at its position ...
    np.testing.assert_array_equal(n_ik(m, pos[:, 0], pos[:, 1]), count)
    # ... and the count of the region found by the sweep, every region labelled
    for reg in workspace_regions(m).regions:
        if not reg.bounded:
            outside = [c for (x, y, c) in labels if (x, y) not in
                       {tuple(map(float, r.sample)) for r in workspace_regions(m).regions}]
            assert 0 in outside
            continue
        places = [reg.sample] if reg.symmetric else [reg.sample, (reg.sample[0], -reg.sample[1])]
        for p in places:
            # a label sits at the sample, or was moved off a marker by at most 0.16 of the
            # span of the axes that draw it (main axes or inset)
            hit = [c for (x, y, c) in labels if np.hypot(x - p[0], y - p[1]) <= 0.16 * span]
            assert reg.n_ik in hit, (reg, hit)


@pytest.mark.parametrize("key", sorted(EXAMPLES))
def test_plot_manipulator_examples(key):
    m = _manip(key)
    fig = plot_manipulator(m, f"({key})")
    try:
        ax_joint, ax_sec = fig.axes[0], fig.axes[1]
        _check_section_labels(m, ax_sec)
        assert_allclose(ax_joint.get_xlim(), (-np.pi, np.pi))
        assert_allclose(ax_joint.get_ylim(), (-np.pi, np.pi))
        n_labels = sum(t.get_gid() == ASPECT_LABEL_GID for t in ax_joint.texts)
        assert n_labels == aspects(m).n_aspects
        assert ax_sec.get_xlim()[0] >= 0.0
    finally:
        plt.close(fig)


@pytest.mark.parametrize("key", sorted(EXAMPLES))
def test_aspect_grid_counts_strict_aspects(key):
    m = _manip(key)
    labels, t = aspect_grid(m, 401)
    assert len(np.unique(labels)) == aspects(m).n_aspects
    # det J keeps its sign over each aspect
    t2, t3 = np.meshgrid(t, t)
    sign = np.sign(m.det_jacobian(t2, t3))
    for v in np.unique(labels):
        assert len(np.unique(sign[labels == v])) == 1


def test_aspect_grid_double_line_cuts():
    # d3 = d4 (Table 4 (c)): F1 keeps its sign across theta3 = pi, yet the double
    # line separates the two slivers there: 4 strict aspects, not 3
    labels, _ = aspect_grid(_manip("c"), 301)
    assert len(np.unique(labels)) == 4


def test_cusp_configurations_marked():
    m = _manip("d")
    ax = plot_joint_space(m)
    try:
        stars = [ln for ln in ax.lines if ln.get_marker() == "*"]
        assert len(stars) == 1
        th = np.column_stack(stars[0].get_data())
        assert len(th) == len(cusp_points(m))
        assert_allclose(m.det_jacobian(th[:, 0], th[:, 1]), 0.0, atol=1e-9)
    finally:
        plt.close(ax.figure)


def test_auto_inset():
    assert auto_inset(_manip("a")) is None
    assert auto_inset(_manip("h")) is None
    m = _manip("c")
    box = auto_inset(m)
    cp = cusp_points(m).points
    assert box[0] < cp[:, 0].min() and cp[:, 0].max() < box[1]
    assert box[2] < cp[:, 1].min() and cp[:, 1].max() < box[3]
    assert box[1] - box[0] < 0.05      # a real zoom: the section is ~0.9 wide
    # (b): the small 4-solution region near rho = 1.018 is inside the box
    box = auto_inset(_manip("b"))
    assert box[0] < 1.018 < box[1] and box[2] < 0.0 < box[3]


def test_explicit_inset_and_errors():
    m = _manip("b")
    ax = plot_section(m, inset=(0.95, 1.08, -0.06, 0.06), inset_bounds=(0.6, 0.6, 0.35, 0.35))
    try:
        assert ax.cuspidal_inset is not None
        assert_allclose(ax.cuspidal_inset.get_xlim(), (0.95, 1.08))
        _check_section_labels(m, ax)
        # the 4-solution region is labelled in the inset only
        inset_counts = [int(t.get_text()) for t in ax.cuspidal_inset.texts
                        if t.get_gid() == REGION_LABEL_GID]
        assert 4 in inset_counts
        assert 4 not in [int(t.get_text()) for t in ax.texts if t.get_gid() == REGION_LABEL_GID]
    finally:
        plt.close(ax.figure)
    with pytest.raises(ValueError, match="inset"):
        plot_section(m, inset="zoom")
    with pytest.raises(ValueError, match="inset"):
        plot_section(m, inset=(1.0, 0.9, 0.0, 0.1))
    with pytest.raises(ValueError, match="inset_bounds"):
        plot_section(m, inset="auto", inset_bounds="left")
    plt.close("all")


@settings(max_examples=12, deadline=None)
@given(d3=st.floats(0.1, 2.0), r2=st.floats(0.05, 1.2), d4=st.floats(0.05, 1.8))
def test_section_labels_match_n_ik_random(d3, r2, d4):
    m = Manipulator(d3, d4, r2)
    ax = plot_section(m, inset=None)
    try:
        labels = _region_labels(ax)
        pos = np.array([(x, y) for x, y, _ in labels])
        np.testing.assert_array_equal(n_ik(m, pos[:, 0], pos[:, 1]), [c for *_, c in labels])
    finally:
        plt.close(ax.figure)


def test_save_figure_writes_three_files(tmp_path, monkeypatch):
    (tmp_path / "data").mkdir()
    (tmp_path / "pyproject.toml").write_text("")
    monkeypatch.setenv("CUSPIDAL_ROOT", str(tmp_path))
    fig = plot_manipulator(_manip("a"), "(a)")
    try:
        written = save_figure(fig, "fig-test-plotting")
    finally:
        plt.close(fig)
    assert sorted(written) == ["pdf", "png", "svg"]
    for ext, path in written.items():
        assert path == tmp_path / "book" / "figures" / f"fig-test-plotting.{ext}"
        assert path.stat().st_size > 1000


def test_region_extent_stays_in_the_region():
    """The box of each bounded region of Figure 1 holds its sample, and the
    count changes just beyond the box along the lines through the sample."""
    m = Manipulator(2.0, 1.5, 1.0)
    for reg in workspace_regions(m).regions:
        if not reg.bounded:
            assert region_extent(m, reg, span=5.0) == (-np.inf, np.inf, -np.inf, np.inf)
            continue
        r0, r1, z0, z1 = region_extent(m, reg, span=5.0, n=4001)
        rho, z = reg.sample
        assert r0 <= rho <= r1 and z0 <= z <= z1
        step = 10.0 / 4000
        beyond = [(r0 - 1.5 * step, z), (r1 + 1.5 * step, z), (rho, z0 - 1.5 * step),
                  (rho, z1 + 1.5 * step)]
        for pr, pz in beyond:
            if pr > 0:
                assert n_ik(m, pr, pz) != reg.n_ik


def test_architecture_frames_follow_the_dh_convention():
    from cuspidal.model.kinematics import fk
    from cuspidal.plotting import link_frames, plot_architecture

    m = Manipulator(2.0, 1.5, 1.0)
    rng = np.random.default_rng(3)
    for theta in rng.uniform(-np.pi, np.pi, size=(5, 3)):
        frames, end = link_frames(m, theta)
        assert_allclose(end, fk(m, theta), atol=1e-12)
        T1, T2, T3 = frames
        # alpha2 = -90 deg: z2 is z1 turned about x1; alpha3 = +90 deg: z3 is z2 turned about x2
        assert_allclose(T2[:3, 2], np.cross(T1[:3, 2], T1[:3, 0]), atol=1e-12)
        assert_allclose(T3[:3, 2], -np.cross(T2[:3, 2], T2[:3, 0]), atol=1e-12)
        # the common normal d3 joins the axes z2 and z3 along x2
        assert_allclose(T3[:3, 3] - T2[:3, 3], m.d3 * T2[:3, 0], atol=1e-12)
    fig = plot_architecture(m)
    texts = {t.get_text() for t in fig.axes[0].texts}
    assert {"$d_2$", "$d_3$", "$d_4$", "$r_2$", r"$\alpha_2$", r"$\alpha_3$"} <= texts
    plt.close(fig)


@pytest.mark.parametrize("p", [(1, 2, 0.5, 0.3), (0.75, 0.85, 0.52, 0.05), (0.5, 3, 0.3, -1.0)])
def test_aspect_grid_with_r3_counts_the_aspects(p):
    """With an offset the grid uses the sign of det J (no F1 factor)."""
    m = Manipulator(*p[:3], r3=p[3])
    labels, _ = aspect_grid(m, 401)
    assert len(np.unique(labels)) == aspects(m).n_aspects
