"""Tests of cuspidal.criteria: the closed forms against independent routes.

* ``cusp_count`` against ``count_cusps`` (Sturm sequences on the sextic) on
  10^5 seeded random manipulators;
* ``quaternary_bound`` against the sign conditions of the quartic's
  discriminant at workspace points (a 4-real-root point is a proof of
  quaternarity), and against a quadruple root found on the surface;
* ``n_nodes`` against ``node_points``; everything against the full
  ``classify`` (region sweep) on random manipulators and on the CAD cells.
"""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cuspidal import Manipulator, cad, classify, count_cusps, criteria, node_points
from cuspidal.model import symbolic_family

RANGE = (0.02, 5.0)  # log-uniform range of d3, d4, r2 of the random surveys
#: a manipulator closer than this (relative, in d4) to a surface is "on" it
NEAR = 1e-6


def _sample(n, seed):
    rng = np.random.default_rng(seed)
    lo, hi = np.log(RANGE[0]), np.log(RANGE[1])
    return np.exp(rng.uniform(lo, hi, (3, n)))


def _near_surface(d3, d4, r2):
    sf = criteria.surfaces(d3, r2)
    rel = np.stack([np.abs(d4 - v) / d4 for v in sf.values()], axis=0)
    return np.nanmin(rel, axis=0) < NEAR


def test_cusp_count_equals_sturm_count_on_1e5():
    d3, d4, r2 = _sample(100_000, 1)
    ours = criteria.cusp_count(d3, d4, r2)
    ref = count_cusps(d3, d4, r2)
    bad = ours != ref
    assert (bad & ~_near_surface(d3, d4, r2)).sum() == 0
    assert bad.sum() <= 5  # all of them on a surface (none seen with this seed)
    assert set(np.unique(ours)) == {0, 2, 4}


def test_is_cuspidal_condition():
    d3, d4, r2 = _sample(20_000, 2)
    sf = criteria.surfaces(d3, r2)
    expect = (d4 > sf["quaternary"]) & ((d3 > 1) | (d4 < sf["z0_minus"]))
    assert np.array_equal(criteria.is_cuspidal(d3, d4, r2), expect)


@pytest.mark.parametrize("n", [1500, pytest.param(4000, marks=pytest.mark.slow)])
def test_quaternary_bound_against_discriminant_of_quartic(n):
    """A binary manipulator (by the formula) never has a point with 4 real roots;
    a quaternary one far from the bound has one on a joint grid."""
    d3, d4, r2 = _sample(n, 3)
    funcs = _quartic_funcs()
    quat = d4 > criteria.quaternary_bound(d3, r2)
    th2 = (np.arange(16) + 0.5) / 16 * np.pi
    th3 = (np.arange(32) + 0.5) / 32 * 2 * np.pi - np.pi
    T2, T3 = (x.ravel() for x in np.meshgrid(th2, th3, indexing="ij"))
    found = np.zeros(n, bool)
    for i0 in range(0, n, 1000):
        sl = slice(i0, i0 + 1000)
        a3, a4, a2 = d3[sl, None], d4[sl, None], r2[sl, None]
        A = a3 + a4 * np.cos(T3)
        B = a2 + a4 * np.sin(T3)
        Z = (A * np.sin(T2)) ** 2
        R = (1 + A * np.cos(T2)) ** 2 + B * B + Z
        # the quartic (4) from the symbolic derivation, coefficient by coefficient
        co = np.stack([f(a3, a4, a2, R, Z) for f in funcs], axis=-1)
        found[sl] = (criteria.n_real_roots_quartic(co) == 4).any(axis=1)
    # a certificate of four solutions in a manipulator called binary: never
    assert (found & ~quat).sum() == 0
    # quaternary manipulators where the coarse grid misses the (often thin)
    # 4-region: a minority (a grid finds regions, it cannot prove absence)
    missed = quat & ~found
    assert missed.sum() < 0.15 * quat.sum()


def _quartic_funcs():
    S = symbolic_family.SYM
    _, co = symbolic_family.quartic()
    return [sp.lambdify((S.d3, S.d4, S.r2, S.R, S.Z), co[k], "numpy") for k in "abcde"]


# two points in the quick suite (d3 < 1 and d3 > 1), two more in the slow one
@pytest.mark.parametrize("d3,r2", [pytest.param(1 / 3, 1 / 4, marks=pytest.mark.slow), (1.2, 1 / 9),
                                   pytest.param(2.0, 1.0, marks=pytest.mark.slow), (0.7, 0.3)])
def test_quadruple_root_on_the_quaternary_surface(d3, r2):
    """On d4 = quaternary_bound the sextic has a double root whose point is a
    quadruple root of the quartic (the claim of Wenger, Chablat, Baili 2005).
    Computed with mpmath at 80 digits (a 4-fold root spreads an error e of
    the data into e^(1/4))."""
    import mpmath

    mpmath.mp.dps = 80
    S = symbolic_family.SYM
    q3, q2 = sp.nsimplify(d3), sp.nsimplify(r2)
    d4 = sp.sqrt(criteria.derive()["w_roots"][0].subs({S.d3: q3, S.r2: q2}))
    vals = {S.d3: q3, S.r2: q2, S.d4: d4}

    def coeffs(poly_expr, var):
        return [mpmath.mpf(str(sp.N(c, 90))) for c in sp.Poly(sp.expand(poly_expr), var).all_coeffs()]

    sext = symbolic_family.cusp_sextic().as_expr().subs(vals)
    roots = mpmath.polyroots(coeffs(sext, S.t), maxsteps=2000, extraprec=400)
    pairs = [(abs(x - y), x, y) for k, x in enumerate(roots) for y in roots[k + 1:]]
    gap, ra, rb = min(pairs, key=lambda p: p[0])
    assert gap < 1e-20  # a double root
    near = (ra + rb) / 2
    droots = mpmath.polyroots(coeffs(sp.diff(sext, S.t), S.t), maxsteps=2000, extraprec=400)
    t0 = mpmath.re(min(droots, key=lambda r: abs(r - near)))
    P, _ = symbolic_family.quartic()
    Pe = P.as_expr().subs(vals)
    E1 = sp.expand((1 + S.t**2) * sp.diff(Pe, S.t) - 4 * S.t * Pe)
    ev = lambda e: mpmath.mpf(str(sp.N(e.subs(S.t, sp.Float(str(t0), 85)), 85)))  # noqa: E731
    alpha, beta = (ev(sp.expand(E1).coeff(S.R, k)) for k in (1, 0))
    Rv = -beta / alpha
    Pz = sp.expand(Pe).subs(S.R, sp.Float(str(Rv), 85))
    g1, g0 = (ev(sp.expand(Pz).coeff(S.Z, k)) for k in (1, 0))
    Zv = -g0 / g1
    assert Zv > 0 and Rv - Zv > 0
    quart = sp.expand(Pe.subs({S.R: sp.Float(str(Rv), 85), S.Z: sp.Float(str(Zv), 85)}))
    qr = mpmath.polyroots(coeffs(quart, S.t), maxsteps=2000, extraprec=400)
    spread = max(abs(x - t0) for x in qr) / (1 + abs(t0))
    assert spread < 1e-12


@pytest.mark.parametrize("n", [4_000, pytest.param(20_000, marks=pytest.mark.slow)])
def test_nodes_against_node_points(n):
    d3, d4, r2 = _sample(n, 4)
    ours = criteria.n_nodes(d3, d4, r2)
    ref = np.array([len(node_points(Manipulator(*p))) for p in zip(d3, d4, r2)])
    bad = ours != ref
    assert (bad & ~_near_surface(d3, d4, r2)).sum() == 0
    assert set(np.unique(ours)) == {0, 2}


def test_closed_forms_equal_derived_expressions():
    S = symbolic_family.SYM
    der = criteria.derive()
    d3, d4, r2 = _sample(500, 5)
    sf = criteria.surfaces(d3, r2)
    f = lambda e: sp.lambdify((S.d3, S.r2), e, "numpy")(d3, r2)  # noqa: E731
    assert_allclose(sf["quaternary"] ** 2, f(der["w_roots"][0]), rtol=1e-8, atol=1e-12)
    assert_allclose(sf["disc_other"] ** 2, f(der["w_roots"][1]), rtol=1e-8)
    assert_allclose(sf["z0_plus"] ** 2, f(der["cusp_on_z0_plus"]), rtol=1e-10)
    assert_allclose(sf["z0_minus"] ** 2, f(der["cusp_on_z0_minus"]), rtol=1e-10)
    assert_allclose(sf["A_zero"] ** 2, f(der["A_zero"]), rtol=1e-12)
    lo, hi = sorted(der["node_Z_zero"], key=lambda e: str(e).count("- sqrt"), reverse=True)
    assert_allclose(np.sort([sf["void"] ** 2, sf["nodes_far"] ** 2], axis=0),
                    np.sort([f(lo), f(hi)], axis=0), rtol=1e-8, atol=1e-12)
    # Z on the node spheres changes sign exactly at these surfaces
    Zf = sp.lambdify((S.d3, S.d4, S.r2, sp.Symbol("s", positive=True)), der["node_Z"], "numpy")
    sq = np.hypot(d3 - 1, r2) * np.hypot(d3 + 1, r2)
    assert np.array_equal(Zf(d3, d4, r2, sq) > 0, d4 < sf["void"])
    assert np.array_equal(Zf(d3, d4, r2, -sq) > 0, d4 > sf["nodes_far"])


def test_bad_input():
    with pytest.raises(ValueError, match="d3"):
        criteria.cusp_count(-1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="r2"):
        criteria.quaternary_bound(1.0, np.nan)
    with pytest.raises(ValueError, match="d4"):
        criteria.n_nodes(1.0, 0.0, 1.0)


def test_scalar_and_broadcast():
    assert criteria.cusp_count(2.0, 1.5, 1.0) == 4
    out = criteria.workspace_topology([0.21, 2.0], [0.05, 1.5], 1.0)
    assert out.shape == (2,)
    assert out[0].startswith("binary")


def _compare_with_classify(points):
    from cuspidal.classification.result import UnresolvedError

    bad, skipped = [], 0
    for d3, d4, r2 in points:
        try:
            c = classify(Manipulator(d3, d4, r2))
        except UnresolvedError:
            skipped += 1
            continue
        got = (
            int(c.n_ik_max == 4), c.n_cusps, c.n_nodes, int(c.void)
        )
        code = int(criteria.topology_code(d3, d4, r2))
        ours = (code // 1000, (code // 100) % 10, (code // 10) % 10, code % 10)
        if got != ours:
            bad.append((d3, d4, r2, got, ours))
    return bad, skipped


def test_cad_cells_against_classify():
    pts = []
    for c in cad.cells():
        d3, r2, d4 = float(c.d3_exact), float(c.r2_exact), float(c.d4_exact)
        if abs(d3 - d4) < 1e-9:  # the sample is on d3 = d4 (not a surface of ours)
            d4 = d4 * (1 - 1e-3)
        pts.append((d3, d4, r2))
    bad, skipped = _compare_with_classify(pts)
    assert bad == []
    assert skipped <= 2


@pytest.mark.slow
def test_random_against_classify():
    d3, d4, r2 = _sample(2000, 6)
    bad, skipped = _compare_with_classify(zip(d3, d4, r2))
    far = [b for b in bad if not _near_surface(*b[:3])]
    assert far == []
    assert skipped < 20


def test_topology_domains_representatives():
    doms = criteria.topology_domains(n=120)
    codes = sorted({d.code for d in doms})
    assert set(codes) <= set(criteria.TOPOLOGY_LABELS)
    c = classify(Manipulator(0.5, 0.6, 1.35))  # a point of the split 4-cusp domain
    code = int(criteria.topology_code(0.5, 0.6, 1.35, lines=True))
    assert (code // 10000, (code // 100) % 10, (code // 10) % 10) == (1, c.n_cusps, c.n_nodes)
    for d in doms:
        assert criteria.topology_code(*d.representative) == d.code


def test_topology_domains_stable_and_complete():
    """The count does not depend on the grid, and every label met by random
    manipulators is one of the domains."""
    d100 = criteria.topology_domains(n=100)
    d150 = criteria.topology_domains(n=150)
    assert len(d100) == len(d150)
    assert len({d.code for d in d100}) == len(d100)  # one connected domain per label
    d3, d4, r2 = _sample(200_000, 7)
    seen = set(np.unique(criteria.topology_code(d3, d4, r2)).tolist())
    assert seen <= {d.code for d in d150}
    # with the plane d4 = d3 as a further cut: again one domain per label
    l100 = criteria.topology_domains(n=100, lines=True)
    l150 = criteria.topology_domains(n=150, lines=True)
    assert len(l100) == len(l150) == len({d.code for d in l150})
    assert len(l150) >= len(d150)


@pytest.mark.slow
def test_region_structure_constant_on_each_domain():
    """The region sweep of classify (number of regions and their solution
    counts, an independent route) is the same all over each domain of
    topology_domains(lines=True), away from the surfaces."""
    from collections import Counter, defaultdict

    from cuspidal.classification.result import UnresolvedError

    d3, d4, r2 = _sample(1000, 9)
    near = _near_surface(d3, d4, r2) | (np.abs(d4 - d3) / d4 < NEAR)
    codes = criteria.topology_code(d3, d4, r2, lines=True)
    sig = defaultdict(Counter)
    per_point = []
    for i in range(len(d3)):
        try:
            c = classify(Manipulator(d3[i], d4[i], r2[i]))
        except UnresolvedError:
            per_point.append(None)
            continue
        key = (c.n_regions, c.region_counts)
        sig[int(codes[i])][key] += 1
        per_point.append(key)
    major = {code: cnt.most_common(1)[0][0] for code, cnt in sig.items()}
    off = [i for i, k in enumerate(per_point)
           if k is not None and k != major[int(codes[i])] and not near[i]]
    assert len(off) <= 2, [(d3[i], d4[i], r2[i], per_point[i]) for i in off]


def test_design_criteria_sanity():
    # a binary manipulator has no 4-solution volume (the quaternary bound, independent)
    m = Manipulator(0.5, 0.1, 0.5)
    assert m.d4 < criteria.quaternary_bound(m.d3, m.r2)
    c = criteria.design_criteria(m, n=48)
    assert c.four_share == 0.0
    assert 0 < c.volume_ratio <= 1 and 0 < c.inv_cond_mean <= c.inv_cond_max <= 1
    # a quaternary manipulator far above the bound has some; the workspace volume
    # by Pappus on the grid converges (two resolutions agree to a few percent)
    q = Manipulator(0.5, 2.0, 0.5)
    a, b = criteria.design_criteria(q, n=48), criteria.design_criteria(q, n=96)
    assert a.four_share > 0.05
    assert_allclose(a.volume_ratio, b.volume_ratio, rtol=0.05)
    assert_allclose(a.four_share, b.four_share, rtol=0.1)


def test_n_real_roots_quartic_against_n_ik():
    from cuspidal import n_ik, quartic_coefficients

    rng = np.random.default_rng(8)
    bad = 0
    for _ in range(20):
        d3, d4, r2 = np.exp(rng.uniform(np.log(0.1), np.log(3), 3))
        m = Manipulator(d3, d4, r2)
        rho, z = rng.uniform(0, 1 + d3 + d4 + r2, (2, 2000))
        co = quartic_coefficients(m, rho * rho + z * z, z * z)
        bad += int((criteria.n_real_roots_quartic(co) != n_ik(m, rho, z)).sum())
    assert bad <= 2  # points within rounding of a critical curve


NEAR_SEGMENTS = 3  # see _polyline_crossings


def _polyline_crossings(m, n):
    """Proper crossings of the critical curves' polylines (an independent count
    of the nodes), away from the images of the singular lines (z = 0, where
    branches touch when d4 > d3); segments fewer than NEAR_SEGMENTS apart on
    one curve are not compared (at a cusp the two arms of a polyline turning
    back can cross: an artefact of the sampling)."""
    from cuspidal import critical_curves

    cs = critical_curves(m, n=n)
    scale = 1 + m.d3 + m.d4 + m.r2
    if max(np.abs(np.diff(c, axis=0)).max() for c in cs) > 0.02 * scale:
        return None  # the uniform theta2 sampling does not resolve the curves
    seg = np.concatenate([np.stack([c[:-1], c[1:]], axis=1) for c in cs])
    cid = np.concatenate([np.full(len(c) - 1, k) for k, c in enumerate(cs)])
    pos = np.concatenate([np.arange(len(c) - 1) for c in cs])
    p, r = seg[:, 0], seg[:, 1] - seg[:, 0]
    nseg = len(cs[0]) - 1
    found = []
    for a in range(0, len(seg), 500):
        P, Rr = p[a:a + 500, None], r[a:a + 500, None]
        qp = p[None] - P
        den = Rr[..., 0] * r[None, :, 1] - Rr[..., 1] * r[None, :, 0]
        with np.errstate(all="ignore"):
            t = (qp[..., 0] * r[None, :, 1] - qp[..., 1] * r[None, :, 0]) / den
            u = (qp[..., 0] * Rr[..., 1] - qp[..., 1] * Rr[..., 0]) / den
        d = np.abs(pos[a:a + 500, None] - pos[None])
        d = np.minimum(d, nseg - d)  # closed curves
        adjacent = (cid[a:a + 500, None] == cid[None]) & (d <= NEAR_SEGMENTS)
        upper = np.arange(a, a + len(P))[:, None] < np.arange(len(seg))[None]
        ii, jj = np.nonzero((t > 0) & (t < 1) & (u > 0) & (u < 1) & ~adjacent & upper)
        found.append(P[ii, 0] + t[ii, jj, None] * Rr[ii, 0])
    pts = np.concatenate(found)
    if m.d4 > m.d3 and len(pts):
        sn = np.sqrt(m.d4**2 - m.d3**2)
        f1 = np.array([[np.sqrt(1 + (m.r2 + s) ** 2), 0.0] for s in (sn, -sn)])
        dist = np.min(np.linalg.norm(pts[:, None] - f1[None], axis=-1), axis=1)
        pts = pts[dist > 1e-3 * (1 + m.d3 + m.d4 + m.r2)]
    return len(pts)


@pytest.mark.slow
def test_nodes_against_polyline_crossings():
    """Nodes counted as crossings of the sampled critical curves, a route that
    shares nothing with the sphere derivation of node_points."""
    d3, d4, r2 = _sample(40, 10)
    ours = criteria.n_nodes(d3, d4, r2)
    got = [_polyline_crossings(Manipulator(*p), 3001) for p in zip(d3, d4, r2)]
    checked = [i for i, g in enumerate(got) if g is not None]
    assert len(checked) >= 30
    bad = [i for i in checked if got[i] != ours[i]]
    assert bad == []


def _classify_chunk(chunk):
    return _compare_with_classify(chunk)


@pytest.mark.slow
def test_1e5_random_against_classify():
    """The closed forms against the full classify (kind, cusps, nodes, void) on
    10^5 seeded manipulators, in two processes (about 6 minutes on 2 cores):
    no disagreement away from the surfaces of the closed forms."""
    import multiprocessing as mp

    d3, d4, r2 = _sample(100_000, 7)
    pts = list(zip(d3.tolist(), d4.tolist(), r2.tolist()))
    chunks = [pts[i:i + 2_000] for i in range(0, len(pts), 2_000)]
    with mp.get_context("spawn").Pool(2) as pool:
        results = pool.map(_classify_chunk, chunks)
    bad = [b for chunk_bad, _ in results for b in chunk_bad]
    skipped = sum(s for _, s in results)
    far = [b for b in bad if not _near_surface(*b[:3])]
    assert far == []
    assert skipped < 1_000  # unresolved (UnresolvedError), all near a surface
