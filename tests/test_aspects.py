import functools

import numpy as np
import pytest
from scipy import ndimage

from cuspidal import Manipulator, aspects, is_generic, non_smooth_points


def grid_components(m, n=1200, hole=0.0, samples=None, points=None):
    """Components of the torus minus {det J = 0}, from a sign grid with wrap.

    ``hole``: pixels closer than this to a crossing point (``points``, by
    default :func:`non_smooth_points`) are removed, which cuts regions that
    touch only there (the strict definition).
    """
    th = np.linspace(-np.pi, np.pi, n, endpoint=False) + np.pi / n
    t2, t3 = np.meshgrid(th, th, indexing="ij")
    s = np.sign(m.det_jacobian(t2, t3))
    mask_keep = np.ones_like(s, dtype=bool)
    for c2, c3 in (non_smooth_points(m) if points is None else points):
        d2 = np.angle(np.exp(1j * (t2 - c2)))
        d3 = np.angle(np.exp(1j * (t3 - c3)))
        mask_keep &= np.hypot(d2, d3) > hole
    labels = np.zeros(s.shape, dtype=int)
    nlab = 0
    for sign in (-1, 1):
        lab, k = ndimage.label((s == sign) & mask_keep)
        labels[lab > 0] = lab[lab > 0] + nlab
        nlab += k
    parent = list(range(nlab + 1))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    # glue opposite sides of the square (same-sign pixels only: a label is one sign)
    edges = ((labels[0, :], labels[-1, :], s[0, :], s[-1, :]),
             (labels[:, 0], labels[:, -1], s[:, 0], s[:, -1]))
    for a, b, sa, sb in edges:
        for x, y, u, v in zip(a, b, sa, sb):
            if x and y and u == v:
                ra, rb = find(x), find(y)
                if ra != rb:
                    parent[rb] = ra
    if samples is not None:  # the component of each sample point
        ij = np.floor((np.asarray(samples) + np.pi) / (2 * np.pi) * n).astype(int) % n
        return [find(labels[i, j]) if labels[i, j] else None for i, j in ij]
    return len({find(x) for x in range(1, nlab + 1)})


GENERIC = [(2, 1.5, 1), (0.21, 0.05, 0.1), (0.21, 0.25, 0.19), (1.36, 0.75, 0.35), (1.97, 0.1, 1)]
NON_GENERIC = [(0.75, 0.85, 0.52), (1.11, 1.4, 0.13), (1.5, 2.5, 0.5)]


@pytest.mark.parametrize("p", GENERIC)
def test_generic_aspects_against_sign_grid(p):
    m = Manipulator(*p)
    assert is_generic(m)
    a = aspects(m)
    assert a.n_aspects == a.n_aspects_merged == grid_components(m, n=600)
    assert a.n_aspects == (2 if m.d4 < m.d3 else 4)


@pytest.mark.parametrize("p", NON_GENERIC)
def test_non_generic_strict_aspects_against_sign_grid_with_holes(p):
    m = Manipulator(*p)
    assert not is_generic(m)
    a = aspects(m)
    assert len(a.crossings) > 0
    assert a.n_aspects == grid_components(m, n=1200, hole=0.02)
    assert a.n_aspects_merged < a.n_aspects


@pytest.mark.slow  # about 3 s each: a fine sign grid per manipulator
@pytest.mark.parametrize("p", NON_GENERIC + [(0.21, 0.2105, 0.2)])
def test_aspect_samples_lie_in_distinct_aspects(p):
    m = Manipulator(*p)
    a = aspects(m)
    assert a.samples.shape == (a.n_aspects, 2)
    assert np.all(np.abs(m.det_jacobian(a.samples[:, 0], a.samples[:, 1])) > 1e-6)
    # curves cross at small angles here (about 0.17 rad for the last case):
    # the hole must be wide enough for the pinched regions to span pixels
    comp = grid_components(m, n=3000, hole=0.06, samples=a.samples)
    assert None not in comp and len(set(comp)) == a.n_aspects


# --- the offset r3 != 0 ------------------------------------------------------

from cuspidal import n_ik  # noqa: E402
from cuspidal.features.aspects import aspect_index, solutions_per_aspect  # noqa: E402

OFFSET = [
    (2, 1.5, 1, 0.3), (0.75, 0.85, 0.52, 0.05), (0.75, 0.85, 0.52, -0.3), (1, 2, 0.5, 0.3),
    (0.5, 3, 0.3, 1.0), (0.21, 0.25, 0.19, 1.0), (1.36, 0.75, 0.35, -0.05),
]


@pytest.mark.parametrize("p", OFFSET)
def test_offset_aspects_against_sign_grid(p):
    m = Manipulator(*p[:3], r3=p[3])
    assert is_generic(m)
    a = aspects(m)
    assert a.n_aspects == a.n_aspects_merged == grid_components(m, n=600)
    assert a.samples.shape == (a.n_aspects, 2) and not a.tangency
    # every sample in its own grid component, and aspect_index agrees with the grid
    comp = grid_components(m, n=600, samples=a.samples)
    assert None not in comp and len(set(comp)) == a.n_aspects
    assert aspect_index(m, a.samples[:, 0], a.samples[:, 1]).tolist() == list(range(a.n_aspects))
    rng = np.random.default_rng(41)
    th = rng.uniform(-np.pi, np.pi, (400, 2))
    th = th[np.abs(m.det_jacobian(th[:, 0], th[:, 1])) > 0.05]  # off the singular set
    lab = aspect_index(m, th[:, 0], th[:, 1])
    grid = grid_components(m, n=600, samples=th)
    pairs = {(g, k) for g, k in zip(grid, lab) if g is not None}
    assert len(pairs) == len({g for g, _ in pairs}) == len({k for _, k in pairs})


def test_offset_aspects_non_generic_line():
    # d4^2 = d3^2 + r2^2: a singular line crossing an arc at two points
    m = Manipulator(3, 5, 4, r3=1.0)
    a = aspects(m)
    assert len(a.crossings) == 2
    assert a.n_aspects == grid_components(m, n=1200, hole=0.02)
    assert a.n_aspects_merged < a.n_aspects


def test_offset_aspects_sign_symmetry_and_r3_zero_unchanged():
    for p in OFFSET:
        a, b = aspects(Manipulator(*p[:3], r3=p[3])), aspects(Manipulator(*p[:3], r3=-p[3]))
        assert (a.n_aspects, a.n_aspects_merged) == (b.n_aspects, b.n_aspects_merged)
    m, m0 = Manipulator(0.75, 0.85, 0.52, r3=0.0), Manipulator(0.75, 0.85, 0.52)
    a, b = aspects(m), aspects(m0)
    assert (a.n_aspects, a.n_aspects_merged, a.tangency) == (b.n_aspects, b.n_aspects_merged, b.tangency)
    assert np.array_equal(a.samples, b.samples) and np.array_equal(a.crossings, b.crossings)


def test_offset_solutions_per_aspect_sum_to_n_ik():
    m = Manipulator(0.5, 3, 0.3, r3=1.0)
    rng = np.random.default_rng(42)
    th = rng.uniform(-np.pi, np.pi, (200, 3))
    th = th[np.abs(m.det_jacobian(th[:, 1], th[:, 2])) > 1e-2]
    p = m.fk(th)
    per = solutions_per_aspect(m, p)
    assert per.shape == (len(p), aspects(m).n_aspects)
    assert np.array_equal(per.sum(axis=1), n_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2]))
    # the aspect of the configuration we started from has a solution
    lab = aspect_index(m, th[:, 1], th[:, 2])
    assert np.all(per[np.arange(len(p)), lab] >= 1)
    assert solutions_per_aspect(m, p[0]).shape == (aspects(m).n_aspects,)


def test_offset_aspects_of_random_manipulators_against_sign_grid():
    rng = np.random.default_rng(43)
    seen = set()
    for _ in range(16):
        m = Manipulator(*rng.uniform(0.1, 2.5, 3), r3=rng.choice([-1, 1]) * rng.uniform(0.2, 1.5))
        a = aspects(m)
        assert a.n_aspects == a.n_aspects_merged == grid_components(m, n=500), m
        seen.add(a.n_aspects)
    assert len(seen) >= 2  # not all alike


def _on_tangency_surface(name, d3, r2, lo, hi):
    """A float d4 in (lo, hi) where the surface changes sign (bisection on exact signs)."""
    from cuspidal.singular import surfaces

    s = surfaces.surface(name)
    sa = s.exact_sign(d3, lo, r2)
    assert sa * s.exact_sign(d3, hi, r2) < 0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        lo, hi = (mid, hi) if s.exact_sign(d3, mid, r2) == sa else (lo, mid)
    return lo


@pytest.mark.parametrize("name,d3,r2,lo,hi", [
    ("cusp_on_z0_plus", 0.6, 1.5, 0.7, 0.9), ("cusp_on_z0_minus", 2.0, 1.0, 2.5, 3.0),
    ("cusp_on_z0_plus", 0.75, 0.52, 0.78, 1.5)])
def test_exactly_on_a_tangency_surface_the_touching_point_is_one_crossing(name, d3, r2, lo, hi):
    """On cusp_on_z0_+- an F1 line touches an F2 curve at theta2 = 0 or pi: the two
    crossings (or none, by rounding) are one touching point, and the counts are
    those of the side where the lens between the two crossings has collapsed.

    (A sign grid cannot check the point itself: the band between the touching
    curves is thinner than a pixel near the touching point.)"""
    from cuspidal.classification.degeneracy import side_points
    from cuspidal.singular import surfaces

    m = Manipulator(d3, _on_tangency_surface(name, d3, r2, lo, hi), r2)
    a = aspects(m)  # used to raise RuntimeError (cannot follow the curves)
    assert a.tangency
    t2 = np.abs(a.crossings[:, 0])
    assert np.any(np.isclose(t2, 0.0) | np.isclose(t2, np.pi))
    sides = [aspects(Manipulator(*q)) for q in side_points(m, surfaces.surface(name).label, 1e-6)]
    assert not any(s.tangency for s in sides)
    assert sorted(s.n_aspects for s in sides) == [a.n_aspects, a.n_aspects + 1]  # + the lens
    assert a.n_aspects_merged in {s.n_aspects_merged for s in sides}


@functools.cache
def _steep_reference_components(d3: float, d4: float) -> int:
    """The sign-grid components of the reference ``(d3, d4, 0.1)`` below, once
    for the three ``r2`` (a 1200 x 1200 grid)."""
    return grid_components(Manipulator(d3, d4, 0.1), n=1200, hole=0.02)


@pytest.mark.parametrize("r2", [1e-5, 2.192201932751283e-05, 1e-4])
def test_steep_f2_curves_at_small_r2(r2):
    """At small r2 an F2 curve turns by pi within ~r2 of cos theta2 = -1/d3 (slope
    ~1/r2), where both F1 lines cross it: the crossings are followed (this raised
    RuntimeError at r2 = 2.2e-5) and the counts are those at r2 = 0.1, which a
    sign grid checks (every separating surface has the same sign at both)."""
    from cuspidal.singular import surfaces

    d3, d4 = 1.4861573707014775, 2.0708543362208953
    ref = Manipulator(d3, d4, 0.1)
    for s in surfaces.CATALOGUE:
        if s.role in surfaces.DEGENERACY_ROLES:
            assert s.exact_sign(d3, d4, r2) == s.exact_sign(d3, d4, 0.1)
    a = aspects(Manipulator(d3, d4, r2))
    assert a.n_aspects == _steep_reference_components(d3, d4) == aspects(ref).n_aspects
    assert a.n_aspects_merged == aspects(ref).n_aspects_merged
