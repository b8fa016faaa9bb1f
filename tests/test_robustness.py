"""Adversarial inputs: every call returns, or raises the documented error, in bounded time.

The independent check of the cusp counts is a high-precision mpmath count of
the admissible real roots of the sextic (:func:`tests._brute.mp_count_cusps`).
"""
from __future__ import annotations

import time

import numpy as np
import pytest

from cuspidal import Manipulator, classify, count_cusps, workspace_regions
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN
from cuspidal.cad import locate_cell
from cuspidal.classification.result import UnresolvedError

from ._brute import mp_count_cusps

#: Bound on the CPU time of one call, the guard against a hang: CPU time of this
#: process (``time.process_time``), which other processes' load does not inflate
#: as it does wall-clock time (the typical call takes well under 0.5 s).
TIME_BOUND = 5.0

OUTSIDE = [
    ("d4", (0.8, 1e20, 0.6)),
    ("d3", (1e300, 1.1, 0.6)),
    ("r2", (0.8, 1.1, 1e6)),
    ("d3", (1e12, 1.1, 0.6)),
    ("r2", (0.8, 1.1, 1e-13)),
    ("r2", (0.8, 1.1, 1e-50)),
    ("d4", (0.8, 1e-17, 0.6)),
    ("d3", (1e-16, 1.1, 0.6)),
    ("d3", (5e-324, 1.1, 0.6)),
]


@pytest.mark.parametrize("name,p", OUTSIDE)
def test_outside_the_supported_range_one_clear_error(name, p):
    msg = f"{name} must be in the supported range"
    t0 = time.process_time()
    for call in (lambda: classify(Manipulator(*p)), lambda: count_cusps(*p),
                 lambda: workspace_regions(Manipulator(*p)),
                 lambda: locate_cell(d3=p[0], d4=p[1], r2=p[2])):
        with pytest.raises(ValueError, match=msg):
            call()
    assert time.process_time() - t0 < TIME_BOUND


def test_count_cusps_names_the_index_of_the_entry_outside():
    with pytest.raises(ValueError, match=r"d4 must be in the supported range .* at index 2"):
        count_cusps(1.0, [1.0, 2.0, 1e7], 1.0)


@pytest.mark.parametrize("p", [(SUPPORTED_MIN, 1.1, 0.6), (0.8, SUPPORTED_MAX, 0.6),
                               (0.8, 1.1, SUPPORTED_MIN), (SUPPORTED_MAX, 1.1, 0.6),
                               (0.8, SUPPORTED_MIN, 0.6), (0.8, 1.1, SUPPORTED_MAX)])
def test_ends_of_the_supported_range_answer(p):
    """At the ends of the range: an answer whose cusp count is right, in bounded time."""
    t0 = time.process_time()
    assert int(count_cusps(*p)) == mp_count_cusps(*p)
    c = classify(Manipulator(*p))
    assert c.n_cusps == mp_count_cusps(*p)
    assert time.process_time() - t0 < TIME_BOUND


@pytest.mark.parametrize("n", [30, pytest.param(120, marks=pytest.mark.slow)])
def test_seeded_magnitude_scan_cusp_counts(n):
    """count_cusps at magnitudes 1e-5 .. 1e5 in each parameter agrees with mpmath
    (30 points in the quick suite, 120 in the slow one)."""
    rng = np.random.default_rng(11)
    p = rng.uniform(0.05, 3.0, size=(n, 3))
    which = np.arange(n) % 3
    p[np.arange(n), which] = 10.0 ** rng.uniform(-5, 5, n)
    got = count_cusps(p[:, 0], p[:, 1], p[:, 2])
    want = [mp_count_cusps(*row) for row in p]
    assert got.tolist() == want


# --- validation of every public entry point (issue 11, items 7-9) ---------------------

M = Manipulator(2.0, 1.5, 1.0)


@pytest.mark.parametrize("bad,exc", [(-1, ValueError), (0, ValueError), (True, TypeError),
                                     ("1.5", TypeError), (None, TypeError), (np.nan, ValueError),
                                     (np.inf, ValueError), (1j, TypeError)])
def test_count_cusps_refuses_bad_values_naming_the_parameter(bad, exc):
    with pytest.raises(exc, match="d3 must be"):
        count_cusps(bad, 1.1, 0.6)


def test_count_cusps_names_the_index_of_a_nan_entry():
    with pytest.raises(ValueError, match=r"r2 must be .*got nan at index 1"):
        count_cusps(1.0, 1.0, [1.0, np.nan, 2.0])


@pytest.mark.parametrize("kw,exc", [(dict(d3="1"), TypeError), (dict(d3=np.bool_(True)), TypeError),
                                    (dict(d3=1j), TypeError), (dict(d3=[1.0]), TypeError),
                                    (dict(d3=-1.0), ValueError), (dict(d3=float("nan")), ValueError)])
def test_locate_cell_refuses_bad_values_naming_the_parameter(kw, exc):
    args = {"d3": 1.0, "d4": 1.2, "r2": 0.5, **kw}
    with pytest.raises(exc, match="d3 must be"):
        locate_cell(**args)


def test_points_beyond_reach_have_no_solution():
    from cuspidal import ik, n_ik

    assert ik(M, [1e150, 0.0, 0.0]).shape == (0, 3)
    assert n_ik(M, [1e150, 1e300, 2.0], [0.0, 1e300, 0.5]).tolist() == [0, 0, 4]


@pytest.mark.parametrize("tol,exc", [(np.nan, ValueError), (-1.0, ValueError), ("a", TypeError),
                                     (True, TypeError)])
def test_node_points_validates_tol(tol, exc):
    from cuspidal import node_points

    with pytest.raises(exc, match="tol must be a finite real number >= 0"):
        node_points(M, tol=tol)


def test_count_cusps_memory_is_bounded():
    """10^5 entries (10^6 in the slow test) stay far below 200 MB."""
    import tracemalloc

    rng = np.random.default_rng(3)
    a = rng.uniform(0.05, 3.0, size=(3, 100_000))
    tracemalloc.start()
    try:
        count_cusps(*a)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 100e6


@pytest.mark.slow
def test_count_cusps_memory_million_entries():
    import tracemalloc

    rng = np.random.default_rng(4)
    a = rng.uniform(0.05, 3.0, size=(3, 1_000_000))
    tracemalloc.start()
    try:
        count_cusps(*a)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 200e6


# --- degenerate manipulators: every surface named, both sides given (priority 4) --------

from cuspidal.classification.degeneracy import side_points  # noqa: E402
from cuspidal.singular import surfaces  # noqa: E402

DEG = [s for s in surfaces.CATALOGUE if s.role in surfaces.DEGENERACY_ROLES]


def _on_surface(s, d3, r2, lo, hi):
    """A float d4 in (lo, hi) where the surface s changes sign (bisection on exact signs)."""
    a, b = lo, hi
    sa = s.exact_sign(d3, a, r2)
    assert sa * s.exact_sign(d3, b, r2) < 0
    for _ in range(200):
        mid = 0.5 * (a + b)
        if mid in (a, b):
            break
        if s.exact_sign(d3, mid, r2) == sa:
            a = mid
        else:
            b = mid
    return a


#: (surface name, d3, r2, d4 bracket) with one sign change of the surface in the bracket
ON = [("lead_S", 1.3, 0.5, 0.9, 1.2), ("cusp_on_z0_minus", 2.0, 1.0, 2.5, 3.0),
      ("cusp_on_z0_plus", 0.6, 1.5, 0.7, 0.9), ("A_zero", 0.75, 1.0, 1.1, 1.4),
      ("disc_S", 0.3, 0.276, 0.25, 0.29), ("d4_eq_d3", 0.21, 0.2, 0.2, 0.22)]


@pytest.mark.parametrize("name,d3,r2,lo,hi", ON)
def test_on_a_surface_named_with_both_sides(name, d3, r2, lo, hi):
    s = surfaces.surface(name)
    d4 = _on_surface(s, d3, r2, lo, hi)
    c = classify(Manipulator(d3, d4, r2))  # the point itself is answered, and its sides
    on, sides = c.surfaces_on, c.sides
    assert c.degenerate == c.surfaces_on[0]
    assert c.n_cusps == mp_count_cusps(d3, d4, r2)
    assert s.label in on
    assert sides is not None
    first = surfaces.surface(on[0])
    minus, plus = sides
    assert first.exact_sign(minus.d3, minus.d4, minus.r2) < 0 < first.exact_sign(plus.d3, plus.d4, plus.r2)
    for side in sides:
        assert side.surfaces_on == () and side.sides is None
        assert side.n_cusps == mp_count_cusps(side.d3, side.d4, side.r2)


def test_on_two_surfaces_both_named():
    """A point of lead_S and disc_S (found with mpmath.findroot)."""
    c = classify(Manipulator(0.3, 0.28121867005558904, 0.2584289101850411))
    assert {surfaces.surface("lead_S").label, surfaces.surface("disc_S").label} <= set(c.surfaces_on)
    assert c.sides is not None


def test_side_points_are_on_opposite_sides_exactly():
    m = Manipulator(0.21, 0.21, 0.2)
    label = surfaces.surface("d4_eq_d3").label
    minus, plus = side_points(m, label, 1e-3)
    assert minus[1] < minus[0] and plus[1] > plus[0]  # p = d4 - d3
    assert np.linalg.norm(np.subtract(plus, minus)) == pytest.approx(2e-3, rel=1e-9)


def test_degenerate_json_round_trip():
    import json

    c = classify(Manipulator(0.21, 0.21, 0.2))
    d = json.loads(c.to_json())
    assert d == c.as_dict()
    assert len(d["sides"]) == 2 and d["sides"][0]["sides"] is None


def test_exact_n_ik_agrees_with_the_mesh_count():
    """exact_n_ik against the forward-kinematics mesh count of tests._brute."""
    from cuspidal.model.ik import exact_n_ik

    from ._brute import preimage_count

    m = Manipulator(2.0, 1.5, 1.0)
    pts = np.array([[1.0, 0.1], [2.0, 0.5], [6.0, 0.3], [3.0, 1.0], [0.5, 2.0]])
    assert exact_n_ik(m, pts[:, 0], pts[:, 1]).tolist() == preimage_count(m, pts, n=600).tolist()


def test_float_count_error_near_a_critical_curve_is_recounted_exactly():
    """Manipulator(2, 2.8284371247461904, 1), 5.8e-6 from cusp_on_z0_minus, was
    unresolved: n_ik counts 4 at (3.16229, 5e-9) where there are 2 solutions."""
    from cuspidal.model.ik import exact_n_ik, n_ik

    m = Manipulator(2, 2.8284371247461904, 1)
    rho, z = 3.16229108, 5.11751e-09
    assert int(exact_n_ik(m, rho, z)) == 2
    c = classify(m)
    assert c.n_cusps == mp_count_cusps(m.d3, m.d4, m.r2)
    assert int(n_ik(m, rho, z)) in (2, 4)  # the float count, either way


# --- the seeded adversarial scan (priority 6) ----------------------------------------

DISTANCES = (0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-5, 1e-4, 1e-3)


def _surface_points(rng, s, n):
    """``n`` points of surface ``s``: random (d3, r2), d4 at a sign change by bisection."""
    out = []
    grid = np.geomspace(1e-3, 10.0, 60)
    while len(out) < n:
        d3, r2 = 10.0 ** rng.uniform(-2, 0.6, 2)
        signs = [s.exact_sign(d3, g, r2) for g in grid]
        ks = [k for k in range(len(grid) - 1) if signs[k] * signs[k + 1] < 0]
        if ks:
            k = ks[rng.integers(len(ks))]
            out.append((d3, _on_surface(s, d3, r2, grid[k], grid[k + 1]), r2))
    return out


def scan(n_per_surface: int, seed: int = 2026, magnitudes: int = 0):
    """Classify points at the distances DISTANCES from every surface of the
    catalogue's degeneracy roles, and points with one parameter at magnitudes
    1e-12 .. 1e12; returns the figures and the failures."""
    rng = np.random.default_rng(seed)
    pts = []
    for s in DEG:
        for p in _surface_points(rng, s, n_per_surface):
            g = np.asarray(s.gradient(*p), dtype=float)
            nrm = g / np.linalg.norm(g)
            for dist in DISTANCES:
                q = np.array(p) + rng.choice((-1.0, 1.0)) * dist * nrm
                if np.all(q > 0):
                    pts.append(tuple(map(float, q)))
    for _ in range(magnitudes):
        q = rng.uniform(0.05, 3.0, 3)
        q[rng.integers(3)] = 10.0 ** rng.uniform(-12, 12)
        pts.append(tuple(map(float, q)))
    fig = {"tried": 0, "answered": 0, "degenerate": 0, "unresolved": 0, "out_of_range": 0,
           "wrong_cusps": 0, "degenerate_cusps_differ": 0, "worst_time": 0.0, "worst_point": None,
           "worst_cpu": 0.0}
    failures = []
    for q in pts:
        fig["tried"] += 1
        t0 = c0 = time.process_time()
        try:
            c = classify(Manipulator(*q))
        except UnresolvedError as exc:
            fig["unresolved"] += 1
            failures.append((q, str(exc)[:160]))
        except ValueError as exc:
            assert "must be in the supported range" in str(exc)
            assert not all(SUPPORTED_MIN <= v <= SUPPORTED_MAX for v in q)
            fig["out_of_range"] += 1
        else:
            fig["answered"] += 1
            fig["degenerate"] += bool(c.surfaces_on)
            if c.n_cusps != mp_count_cusps(*q):
                # on a surface (degenerate) the count is that of one side or the other
                key = "degenerate_cusps_differ" if c.surfaces_on else "wrong_cusps"
                fig[key] += 1
                if not c.surfaces_on:
                    failures.append((q, f"cusps {c.n_cusps} != {mp_count_cusps(*q)}"))
                elif c.sides is not None and mp_count_cusps(*q) not in {x.n_cusps for x in c.sides}:
                    fig["wrong_cusps"] += 1  # the exact count is neither side's
                    failures.append((q, f"cusps {mp_count_cusps(*q)} on neither side"))
        dt = time.process_time() - t0
        fig["worst_cpu"] = max(fig["worst_cpu"], time.process_time() - c0)
        if dt > fig["worst_time"]:
            fig["worst_time"], fig["worst_point"] = dt, q
    return fig, failures


@pytest.mark.parametrize("n_per_surface,magnitudes,min_tried",
                         [(1, 8, 50), pytest.param(3, 20, 150, marks=pytest.mark.slow)])
def test_scan_small(n_per_surface, magnitudes, min_tried):
    """A small version of the scan (every surface, every distance; one point per
    surface in the quick suite, three in the slow one): every point in the
    supported range is answered (the sweep goes to raised precision where
    doubles cannot resolve it), none unresolved."""
    fig, failures = scan(n_per_surface, seed=7, magnitudes=magnitudes)
    assert fig["tried"] >= min_tried
    assert fig["wrong_cusps"] == 0, failures
    assert fig["worst_time"] < TIME_BOUND, fig
    assert fig["unresolved"] == 0, failures
    assert fig["answered"] + fig["out_of_range"] == fig["tried"]


@pytest.mark.slow
def test_scan_2000_points():
    fig, failures = scan(40, seed=2026, magnitudes=120)
    assert fig["tried"] >= 2000
    assert fig["wrong_cusps"] == 0, failures
    assert fig["worst_time"] < TIME_BOUND, fig
    assert fig["unresolved"] == 0, failures
    assert fig["answered"] + fig["out_of_range"] == fig["tried"]


# --- the seeded near-event scan with an offset r3 != 0 (issue 21) --------------------

from fractions import Fraction  # noqa: E402

from cuspidal import cusp_points  # noqa: E402
from cuspidal.singular.offset_arcs import folds  # noqa: E402
from cuspidal.workspace.offset_degeneracy import (  # noqa: E402
    CUSPS_MERGE,
    FOLD_MERGE,
    NODE_ON_AXIS,
    NODES_MERGE,
)

from ._brute import (  # noqa: E402
    mp_count_ik,
    offset_cusp_reversals,
    offset_cusp_reversals_near_line,
    offset_cusp_reversals_shifted,
)

#: The relative distances from an event at which the offset scan draws points.
OFFSET_DISTANCES = (0.0, 1e-9, 1e-7, 1e-5, 1e-3)


def _signed_r3(rng) -> float:
    return float(rng.choice((-1.0, 1.0)) * 10.0 ** rng.uniform(-1.5, 0.5))


def _bisect_r3(fn, d3, d4, r2, rng):
    """An ``r3`` in (1e-3, 10) where the integer ``fn(Manipulator)`` changes (bisection), or None."""
    grid = np.geomspace(1e-3, 10.0, 40)
    vals = [fn(Manipulator(d3, d4, r2, r3=g)) for g in grid]
    ks = [k for k in range(len(grid) - 1) if vals[k] != vals[k + 1]]
    if not ks:
        return None
    k = ks[rng.integers(len(ks))]
    a, b = grid[k], grid[k + 1]
    for _ in range(80):
        mid = 0.5 * (a + b)
        if mid in (a, b):
            break
        a, b = (mid, b) if fn(Manipulator(d3, d4, r2, r3=mid)) == vals[k] else (a, mid)
    return float(a)


def _n_upper_cusps(m):
    cp = cusp_points(m)
    return int(np.sum(cp.points[:, 1] >= 0.0)) if len(cp) else 0


def offset_draws(rng, n: int, kinds=None, distances=OFFSET_DISTANCES) -> list[tuple[str, tuple]]:
    """``n`` seeded draws per kind, on and near every event with ``r3 != 0``:
    ``A_0`` (``d4^2 = d3^2 + r2^2``, ``d4 = hypot(d3, r2)`` and exact Pythagorean
    triples), ``d4 = d3``, folds merging and cusps merging (``r3`` at a change of
    the exact number of folds, of the number of cusps), ``|r3|`` at both ends of
    the supported range, a length at an end of the range; at the relative
    ``distances`` (:data:`OFFSET_DISTANCES`); only the ``kinds`` named, if given."""
    out = []

    def near(kind, q, k):  # parameter k moved by each relative distance
        for e in distances:
            p = list(q)
            p[k] = float(p[k] * (1.0 + rng.choice((-1.0, 1.0)) * e))
            out.append((kind, tuple(p)))

    for _ in range(n):
        d3, r2 = (float(v) for v in 10.0 ** rng.uniform(-1, 0.5, 2))
        near("A_0", (d3, float(np.hypot(d3, r2)), r2, _signed_r3(rng)), 1)
        s = 2.0 ** int(rng.integers(-3, 2))
        out.append(("A_0 exact triple", (3 * s, 5 * s, 4 * s, _signed_r3(rng))))
        d3, r2 = (float(v) for v in 10.0 ** rng.uniform(-1, 0.5, 2))
        near("d4 = d3", (d3, d3, r2, _signed_r3(rng)), 1)
        d3, d4, r2 = (float(v) for v in 10.0 ** rng.uniform(-1, 0.5, 3))
        for kind, fn in (("folds merge", lambda m: len(folds(m).theta3)),
                         ("cusps merge", _n_upper_cusps)):
            r3 = _bisect_r3(fn, d3, d4, r2, rng)
            if r3 is not None:
                near(kind, (d3, d4, r2, r3), 3)
        d3, d4, r2 = (float(v) for v in 10.0 ** rng.uniform(-1, 0.5, 3))
        sign = float(rng.choice((-1.0, 1.0)))
        out.append(("|r3| = SUPPORTED_MIN", (d3, d4, r2, sign * SUPPORTED_MIN)))
        out.append(("|r3| = SUPPORTED_MAX", (d3, d4, r2, sign * SUPPORTED_MAX)))
        p = [float(v) for v in 10.0 ** rng.uniform(-1, 0.5, 3)]
        p[int(rng.integers(3))] = float(rng.choice((SUPPORTED_MIN, SUPPORTED_MAX)))
        out.append(("a length at an end", (*p, _signed_r3(rng))))
    return [d for d in out if kinds is None or d[0] in kinds]


def _reversals(m) -> int:
    """The direct search of reversals refined, where the default one disagrees: the
    scan in ``delta = theta3 - theta3*`` (:func:`tests._brute.offset_cusp_reversals_near_line`,
    ``theta3*`` where ``A = D = 0`` on A_0), uniform and graded towards 0 from 1e-14
    in ratio ``1 + 1e-4``: next to A_0 a whole critical curve is the image of a
    ``theta3``-interval as narrow as the distance to A_0, which a uniform scan steps
    over, and which the plain formulas turn into rounding noise."""
    off = np.geomspace(1e-14, 0.1, 300_000)
    delta = np.concatenate([-off, [0.0], off, np.linspace(-np.pi, np.pi, 2_000_001)])
    return offset_cusp_reversals_near_line(m, np.unique(delta))


def _check_answer(c, sides=None) -> str | None:
    """A classification checked by independent routes: its cusps against the direct
    search of reversals, its regions' counts against the mpmath IK count of each
    region's sample.  For a degenerate point (``sides`` given) the cusps of the point
    itself may be those of either side (each side checked by :func:`_check_sides`), as at
    ``r3 = 0``; at ``|r3| > 10`` the search runs in ``(R0, Z0)``.  None if they agree."""
    m = Manipulator(c.d3, c.d4, c.r2, r3=c.r3)
    side_cusps = {x.n_cusps for x in sides} if sides else set()
    if c.n_cusps != offset_cusp_reversals(m) and c.n_cusps not in side_cusps:
        # at large |r3| the scan in (R0, Z0) = (R - r3^2, z^2 - r3^2), which does not cancel
        want = offset_cusp_reversals_shifted(m) if abs(m.r3) > 10.0 else _reversals(m)
        if want not in {c.n_cusps} | side_cusps:
            return f"cusps {c.n_cusps} != {want} (reversals)"
    regions = workspace_regions(m)
    got = [mp_count_ik(m, *r.sample) for r in regions.regions]
    if got != [r.n_ik for r in regions.regions]:
        return f"region counts {[r.n_ik for r in regions.regions]} != {got} (mpmath)"
    return None


def _check_sides(on, sides) -> str | None:
    """The sides of a degenerate answer: on the two sides of the named event
    (exact signs of ``p``, or different numbers of folds, of cusps or of nodes) and
    each checked."""
    def p(x):
        d3, d4, r2 = (Fraction(v) for v in (x.d3, x.d4, x.r2))
        return d4 * d4 - d3 * d3 - r2 * r2

    def nf(x):
        return len(folds(Manipulator(x.d3, x.d4, x.r2, r3=x.r3)).theta3)

    a, b = sides
    counted = (CUSPS_MERGE in on and a.n_cusps != b.n_cusps  # each side's cusps checked below
               or {NODE_ON_AXIS, NODES_MERGE} & set(on) and a.n_nodes != b.n_nodes)
    folds_differ = {FOLD_MERGE, NODE_ON_AXIS} & set(on) and nf(a) != nf(b)
    if not (p(a) < 0 < p(b) or folds_differ or counted):
        return "the sides are not certified on two sides of the event"
    for x in sides:
        if x.surfaces_on:
            return "a side is degenerate"
        bad = _check_answer(x)
        if bad:
            return "side: " + bad
    return None


def offset_scan(draws) -> tuple[dict, list]:
    """Classify every draw; the figures (tried, answered = certified, degenerate with
    sides, degenerate without sides, unresolved, errors, wrong, worst time) and the
    failures.  Every answer and every side is checked by :func:`_check_answer`."""
    fig = {"tried": 0, "answered": 0, "degenerate": 0, "degenerate_no_sides": 0,
           "unresolved": 0, "errors": 0, "wrong": 0, "worst_time": 0.0}
    failures = []
    for kind, q in draws:
        fig["tried"] += 1
        t0 = time.process_time()
        bad = None
        try:
            c = classify(Manipulator(*q[:3], r3=q[3]))
        except UnresolvedError as exc:
            if exc.surfaces_on and exc.sides is not None:
                fig["degenerate"] += 1  # the point itself unresolved, its event and sides given
                bad = _check_sides(exc.surfaces_on, exc.sides)
            else:
                fig["unresolved"] += 1
                failures.append((kind, q, str(exc)[:200]))
        except Exception as exc:  # noqa: BLE001 - counted, the scan goes on
            fig["errors"] += 1
            failures.append((kind, q, f"{type(exc).__name__}: {str(exc)[:200]}"))
        else:
            if c.surfaces_on and c.sides is not None:
                fig["degenerate"] += 1
                bad = _check_sides(c.surfaces_on, c.sides)
            elif c.surfaces_on:
                fig["degenerate_no_sides"] += 1
            else:
                fig["answered"] += 1
            bad = bad or _check_answer(c, c.sides)
        fig["worst_time"] = max(fig["worst_time"], time.process_time() - t0)
        if bad:
            fig["wrong"] += 1
            failures.append((kind, q, bad))
    return fig, failures


def test_offset_scan_every_draw_answered():
    """With r3 != 0, on A_0 (a singular line; ``d4 = hypot(d3, r2)`` and an exact
    Pythagorean triple), where two folds merge and at ``|r3| = 1e5``: every draw is a certified
    classification or degenerate with its event and both sides; every count (the
    point's regions, the sides') agrees with the direct search of cusps and the
    mpmath IK count of each region (a quick part of :func:`test_offset_scan_slow`)."""
    kinds = ("A_0", "A_0 exact triple", "folds merge", "|r3| = SUPPORTED_MAX")
    fig, failures = offset_scan(offset_draws(np.random.default_rng(21), 1, kinds, (0.0,)))
    assert fig["tried"] >= 4
    assert fig["errors"] == fig["wrong"] == fig["unresolved"] == 0, (fig, failures)
    assert fig["degenerate_no_sides"] == 0, (fig, failures)
    assert fig["answered"] + fig["degenerate"] == fig["tried"]
    assert fig["worst_time"] < 2 * TIME_BOUND, fig


@pytest.mark.slow
def test_offset_scan_slow():
    """The scan of every kind of :func:`offset_draws` at every distance (4 draws per
    kind): every draw is answered (certified, or degenerate with its event and both
    sides), with no error and no count that the independent routes contradict (issue
    21: |r3| = 1e5 by the raised-precision sweep, A_0 within 1e-7 and nearer)."""
    fig, failures = offset_scan(offset_draws(np.random.default_rng(2026), 4))
    assert fig["tried"] >= 60
    assert fig["errors"] == fig["wrong"] == 0, (fig, failures)
    assert fig["unresolved"] == fig["degenerate_no_sides"] == 0, (fig, failures)
    assert fig["answered"] + fig["degenerate"] == fig["tried"]
    assert fig["worst_time"] < 2 * TIME_BOUND, fig
