import numpy as np
import pytest
from numpy.testing import assert_allclose

from cuspidal import Manipulator, ik, n_ik, workspace_regions
from cuspidal.workspace.region_sweep import Region
from cuspidal.workspace.regions import Regions

from ._brute import preimage_count

# Region sweep: the paper's examples.  Counts established independently by
# a forward-kinematics mesh count at each region's sample point.
EXAMPLES = {
    "fig1": (2.0, 1.5, 1.0),
    "a": (0.21, 0.05, 0.1),
    "b": (0.21, 0.25, 0.19),
    "d": (1.36, 0.75, 0.35),
    "e": (0.75, 0.85, 0.52),
    "f": (1.11, 1.4, 0.13),
    "g": (1.97, 0.1, 1.0),
    "h": (1.97, 1.54, 1.0),
}


@pytest.mark.parametrize("key", sorted(EXAMPLES))
def test_region_counts_agree_with_forward_kinematics(key):
    m = Manipulator(*EXAMPLES[key])
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    expect = [r.n_ik for r in regions.regions]
    assert preimage_count(m, samples, n=1200).tolist() == expect
    # every count seen on a grid is a region's count
    rr, zz = np.meshgrid(np.linspace(0.0, 1 + sum(m.params), 120), np.linspace(0, 3, 90))
    assert set(np.unique(n_ik(m, rr, zz)).tolist()) <= set(regions.counts())


def test_figure1_regions():
    """Paper, Figure 1: regions with four and two solutions (and the outside)."""
    r = workspace_regions(Manipulator(2, 1.5, 1))
    assert r.counts() == [0, 2, 4]
    assert r.n_ik_max == 4 and not r.void


def test_table4b_is_quaternary():
    """The paper calls Table 4 (b) binary; a small region has four solutions.

    Established by forward kinematics alone: four distinct configurations
    reach one interior point (and the mesh count agrees).
    """
    m = Manipulator(0.21, 0.25, 0.19)
    regions = workspace_regions(m)
    four = [r for r in regions.regions if r.n_ik == 4]
    assert len(four) == 1
    rho, z = four[0].sample
    sols = ik(m, [rho, 0.0, z])
    assert len(sols) == 4
    assert_allclose(m.fk(sols), np.tile([rho, 0.0, z], (4, 1)), atol=1e-12)
    assert preimage_count(m, [[rho, z]], n=1500).tolist() == [4]


@pytest.mark.slow
def test_regions_random_manipulators_against_forward_kinematics():
    rng = np.random.default_rng(4)
    for _ in range(12):
        m = Manipulator(*rng.uniform(0.05, 2.5, 3))
        regions = workspace_regions(m)
        samples = np.array([r.sample for r in regions.regions])
        expect = [r.n_ik for r in regions.regions]
        assert preimage_count(m, samples, n=1600).tolist() == expect, m


def test_regions_validate_and_report():
    with pytest.raises(TypeError, match="m must be"):
        workspace_regions((2, 1.5, 1))
    r = workspace_regions(Manipulator(2, 1.5, 1))
    assert isinstance(r, Regions) and all(isinstance(x, Region) for x in r.regions)
    # exactly one unbounded region, with no solution (outside the workspace)
    outside = [x for x in r.regions if not x.bounded]
    assert len(outside) == 1 and outside[0].n_ik == 0
    assert r.n_regions == len(r.counts())


# --- the offset r3 != 0 -------------------------------------------------------------
from cuspidal.workspace.float_pieces import monotone_pieces  # noqa: E402
from cuspidal.workspace.offset_crossings import piece_crossings  # noqa: E402
from cuspidal.workspace.offset_pieces import section_point  # noqa: E402

from ._brute import torus_image  # noqa: E402

OFFSETS = (0.05, 0.3, 1.0, -0.3)


KEYS = ("fig1", "a", "d", "e", "f", "h")
# every example once in the quick suite, each offset at least once; the whole
# grid of examples x offsets under the slow marker (run by `make test-slow`)
QUICK = {(k, OFFSETS[i % len(OFFSETS)]) for i, k in enumerate(KEYS)}
CASES = [pytest.param(k, r3, marks=() if (k, r3) in QUICK else pytest.mark.slow)
         for k in KEYS for r3 in OFFSETS]


@pytest.mark.parametrize("key,r3", CASES)
def test_offset_region_counts_agree_with_forward_kinematics(key, r3):
    """Every region's count against the forward-kinematics mesh count at its sample."""
    m = Manipulator(*EXAMPLES[key], r3=r3)
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    assert preimage_count(m, samples, n=1200).tolist() == [r.n_ik for r in regions.regions]
    outside = [x for x in regions.regions if not x.bounded]
    assert len(outside) == 1 and outside[0].n_ik == 0


def _mesh_count_map(m, rr, zz, n=900):
    """FK-mesh counts on a grid of section points."""
    return preimage_count(m, np.column_stack([rr.ravel(), zz.ravel()]), n=n).reshape(rr.shape)


@pytest.mark.parametrize("p", [(2.0, 1.5, 1.0, 0.3),
                               pytest.param((0.75, 0.85, 0.52, 1.0), marks=pytest.mark.slow),
                               pytest.param((1.11, 1.4, 0.13, 1.0), marks=pytest.mark.slow)])
def test_offset_counts_on_a_grid_are_region_counts(p):
    """Every count the FK mesh sees on a coarse grid of the section is a region's count."""
    m = Manipulator(*p)
    regions = workspace_regions(m)
    img = torus_image(m, 400).reshape(-1, 2)
    rr, zz = np.meshgrid(np.linspace(0.02, img[:, 0].max() * 1.02, 14),
                         np.linspace(0.0, np.abs(img[:, 1]).max() * 1.02, 10))
    seen = set(np.unique(_mesh_count_map(m, rr, zz, n=700)).tolist())
    assert seen <= set(regions.counts()) and len(seen) >= 2


@pytest.mark.parametrize("key", sorted(EXAMPLES))
def test_offset_regions_symmetric_in_r3(key):
    """r3 -> -r3 gives the same section (W depends on r3^2): the same regions."""
    a = workspace_regions(Manipulator(*EXAMPLES[key], r3=0.3))
    b = workspace_regions(Manipulator(*EXAMPLES[key], r3=-0.3))
    assert a.counts() == b.counts() and a.n_regions == b.n_regions
    assert_allclose([r.sample for r in a.regions], [r.sample for r in b.regions], atol=1e-9)


def test_offset_zero_takes_the_old_path():
    """r3 = 0 (and -0.0) is the paper's family: the same regions, to the bit."""
    for key in ("fig1", "b", "e"):
        ref = workspace_regions(Manipulator(*EXAMPLES[key]))
        for r3 in (0.0, -0.0):
            r = workspace_regions(Manipulator(*EXAMPLES[key], r3=r3))
            assert r.regions == ref.regions
            assert np.array_equal(r.levels, ref.levels)


# e and h in the quick suite; fig1 and d (the slowest meshes) in the slow one
@pytest.mark.parametrize("key", [pytest.param("fig1", marks=pytest.mark.slow),
                                 pytest.param("d", marks=pytest.mark.slow), "e", "h"])
def test_offset_counts_above_r3_are_the_paper_counts_shifted(key):
    """For |z| >= |r3| the IK of (d3, d4, r2, r3) at (rho, z) is that of r3 = 0 at
    (rho, sqrt(z^2 - r3^2)) (the quartic depends on r3 through L + r3^2 only).
    Checked by the FK mesh alone: each region sample of r3 = 0, lifted to
    (rho, sqrt(z^2 + r3^2)), has the same count for r3, and that count is a
    region count of the r3 sweep."""
    r3 = 0.3
    m0, m = Manipulator(*EXAMPLES[key]), Manipulator(*EXAMPLES[key], r3=r3)
    reg0, reg = workspace_regions(m0), workspace_regions(m)
    s0 = np.array([r.sample for r in reg0.regions if r.sample[1] > 0.05])
    lifted = np.column_stack([s0[:, 0], np.sqrt(s0[:, 1] ** 2 + r3 * r3)])
    assert preimage_count(m, lifted, n=1200).tolist() == preimage_count(m0, s0, n=1200).tolist()
    assert set(n_ik(m, lifted[:, 0], lifted[:, 1]).tolist()) <= set(reg.counts())


def test_offset_pieces_are_monotone_and_on_the_singular_set():
    """|z| monotone along every piece (dense sampling); the piece points are singular."""
    from cuspidal.model.offset_chart import arm_angle

    rng = np.random.default_rng(8)
    for _ in range(6):
        m = Manipulator(*rng.uniform(0.1, 2.5, 3), r3=float(rng.uniform(-1.5, 1.5)))
        for p in monotone_pieces(m):
            t = np.linspace(p.a, p.b, 2001)
            _, z = section_point(m, t)
            dz = np.diff(z)
            assert np.all(dz >= -1e-12) or np.all(dz <= 1e-12), (m, p)
        # the singular configuration above theta3 (psi = -arccos g) maps to (rho, z)
        t3 = np.array([0.5 * (p.a + p.b) for p in monotone_pieces(m)])
        A = m.d3 + m.d4 * np.cos(t3)
        D = m.d3 * np.sin(t3) - m.r2 * np.cos(t3)
        g = -A * np.sin(t3) / (np.hypot(A, m.r3) * D)
        th2 = -np.arccos(g) + arm_angle(m, t3)
        assert_allclose(m.det_jacobian(th2, t3), 0.0, atol=1e-12)
        xyz = m.fk(np.column_stack([0 * t3, th2, t3]))
        rho, z = section_point(m, t3)
        assert_allclose(np.column_stack([np.hypot(xyz[:, 0], xyz[:, 1]), xyz[:, 2]]),
                        np.column_stack([rho, z]), atol=1e-12)


def test_offset_crossings_are_the_nodes():
    """The crossings of the pieces found directly (offset_pieces) against the
    nodes solved algebraically (node_points: the node spheres shifted by r3^2)."""
    from cuspidal import node_points

    rng = np.random.default_rng(9)
    total = 0
    for _ in range(60):
        m = Manipulator(*rng.uniform(0.05, 2.5, 3), r3=float(rng.choice([0.05, 0.3, 1.0, -0.7])))
        cp = piece_crossings(m)
        nodes = node_points(m)
        upper = nodes.points[nodes.points[:, 1] >= 0]
        assert len(cp) == len(upper), m
        if len(cp):
            assert_allclose(cp[np.lexsort((cp[:, 0], cp[:, 1]))],
                            upper[np.lexsort((upper[:, 0], upper[:, 1]))], atol=1e-7)
        total += len(cp)
    assert total > 10  # the check saw nodes


def test_offset_regions_validate():
    with pytest.raises(TypeError, match="m must be"):
        workspace_regions((2, 1.5, 1, 0.3))


@pytest.mark.slow
def test_offset_regions_random_manipulators_against_forward_kinematics():
    rng = np.random.default_rng(14)
    for _ in range(16):
        m = Manipulator(*rng.uniform(0.05, 2.5, 3), r3=float(rng.uniform(-2.0, 2.0)))
        regions = workspace_regions(m)
        samples = np.array([r.sample for r in regions.regions])
        assert preimage_count(m, samples, n=1600).tolist() == [r.n_ik for r in regions.regions], m


@pytest.mark.slow
@pytest.mark.parametrize("key", ["b", "g"])
@pytest.mark.parametrize("r3", OFFSETS)
def test_offset_region_counts_more_examples(key, r3):
    m = Manipulator(*EXAMPLES[key], r3=r3)
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    assert preimage_count(m, samples, n=1200).tolist() == [r.n_ik for r in regions.regions]


@pytest.mark.slow
def test_offset_region_next_to_the_axis():
    """Table 4 (c) with r3 = 1: a region sampled at rho = 0.01 (next to the z axis,
    where rho = |.| folds the mesh: a finer mesh is needed there)."""
    m = Manipulator(0.21, 0.21, 0.2, r3=1.0)
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    assert preimage_count(m, samples, n=2400).tolist() == [r.n_ik for r in regions.regions]


# the two sweep failures of data/offset_atlas_types.csv (slice d3-1.36, r3 = 1): a
# short piece steep in theta3 (near a fold with small D) read rho at the middle of
# its theta3 bracket, 1e-13 off, so its crossing with another piece came out 7e-13
# from the node level of cuspidal.features.nodes; the sweep got a spurious thin slab
# between the two and could not order the pieces in it.
SWEEP_FAILED_R3 = [(1.36, 1.3125, 0.025), (1.36, 1.4375, 0.125)]


@pytest.mark.parametrize("params", SWEEP_FAILED_R3)
def test_offset_crossings_agree_with_the_closed_form_nodes(params):
    from cuspidal.features.nodes import node_points

    m = Manipulator(*params, r3=1.0)
    nz = np.unique(np.abs(node_points(m).z))
    cz = np.array(sorted(piece_crossings(m)[:, 1]))
    assert len(cz) == len(nz) >= 1
    assert_allclose(cz, nz, rtol=0, atol=1e-14)


@pytest.mark.slow
@pytest.mark.parametrize("params", SWEEP_FAILED_R3)
def test_offset_formerly_failed_sweeps_against_forward_kinematics(params):
    m = Manipulator(*params, r3=1.0)
    regions = workspace_regions(m)
    samples = np.array([r.sample for r in regions.regions])
    assert preimage_count(m, samples, n=2400).tolist() == [r.n_ik for r in regions.regions]
    assert 4 in regions.counts()
