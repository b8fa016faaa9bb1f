"""Tests of cuspidal.base.numerics: wrap, batched roots, Sturm chains, Newton, union-find."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from cuspidal.base.numerics import (
    TWO_PI,
    UnionFind,
    batch_roots,
    polish_root,
    sign_variations,
    sturm_chain,
    wrap,
)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.floats(-1e4, 1e4))
def test_wrap_range_and_congruence(a):
    w = float(wrap(a))
    assert -np.pi <= w < np.pi
    k = (a - w) / TWO_PI
    assert abs(k - round(k)) < 1e-9 * max(1.0, abs(a))


def test_wrap_known_values():
    assert_allclose(wrap([np.pi, -np.pi, 3 * np.pi / 2, 0.5]), [-np.pi, -np.pi, -np.pi / 2, 0.5])


def test_batch_roots_against_numpy_roots():
    rng = np.random.default_rng(1)
    c = rng.normal(size=(50, 7))
    got = batch_roots(c)
    for row, r in zip(c, got):
        want = np.roots(row)
        assert_allclose(np.sort_complex(r), np.sort_complex(want), atol=1e-8)


def test_polish_root_converges_and_stops_on_big_steps():
    c = np.array([1.0, 0.0, -2.0])  # t^2 - 2
    assert abs(polish_root(c, 1.4, 6) - np.sqrt(2)) < 1e-15
    # a step larger than max_step (1 + |t|) is refused: t stays put
    assert polish_root(c, 0.1, 3, max_step=1e-3) == 0.1


def _count_by_roots(c, a, b):
    r = np.roots(c)
    real = r[np.abs(r.imag) < 1e-9].real
    return int(np.sum((real > a) & (real <= b)))


def test_sturm_counts_against_numpy_roots():
    rng = np.random.default_rng(2)
    roots = rng.uniform(-3, 3, (40, 4))
    # quartics with four distinct real roots times a positive quadratic
    c = np.array([np.polymul(np.poly(r), [1.0, 0.0, 1.0 + k % 3]) for k, r in enumerate(roots)])
    chain, ok = sturm_chain(c)
    assert ok.all()
    for a, b in ((-np.inf, np.inf), (-1.0, 1.0), (0.0, 2.5)):
        va = sign_variations(chain, np.full(len(c), a))
        vb = sign_variations(chain, np.full(len(c), b))
        want = [_count_by_roots(row, a, b) for row in c]
        assert (va - vb).tolist() == want


def test_union_find_classes():
    uf = UnionFind()
    for a, b in [(1, 2), (3, 4), (2, 4), (5, 6)]:
        uf.union(a, b)
    uf.find(7)
    assert uf.find(1) == uf.find(3) == uf.find(4)
    assert uf.find(5) == uf.find(6) != uf.find(1)
    assert uf.classes() == 3
    # the root of the first argument stays the root
    uf2 = UnionFind()
    uf2.union("a", "b")
    assert uf2.find("b") == "a"


@settings(max_examples=50, deadline=None, derandomize=True)
@given(st.lists(st.tuples(st.integers(0, 15), st.integers(0, 15)), max_size=30))
def test_union_find_against_graph_components(edges):
    uf = UnionFind()
    for x in range(16):
        uf.find(x)
    for a, b in edges:
        uf.union(a, b)
    # components by repeated relaxation of labels (an independent route)
    lab = list(range(16))
    changed = True
    while changed:
        changed = False
        for a, b in edges:
            m = min(lab[a], lab[b])
            if lab[a] != m or lab[b] != m:
                lab[a] = lab[b] = m
                changed = True
    for a in range(16):
        for b in range(16):
            assert (uf.find(a) == uf.find(b)) == (lab[a] == lab[b])


def test_sign_variations_at_several_points_per_row_equal_one_column_at_a_time():
    """The (k, j) form (one pass) against j calls with one point per row."""
    rng = np.random.default_rng(12)
    c = rng.normal(size=(50, 7))
    chain, _ = sturm_chain(c)
    x = np.column_stack([np.full(50, -np.inf), rng.normal(size=(50, 4)) * 3, np.full(50, np.inf)])
    x[::7, 2] = 0.0
    got = sign_variations(chain, x)
    assert got.shape == (50, 6)
    for j in range(6):
        assert got[:, j].tolist() == sign_variations(chain, x[:, j]).tolist()


def test_polish_root_of_one_root_is_the_polyval_iteration():
    """The scalar route (Horner in Python floats) against Newton written with np.polyval."""
    rng = np.random.default_rng(13)
    for _ in range(200):
        co, t = rng.normal(size=rng.integers(3, 8)), float(rng.normal())
        want, dc = t, np.polyder(co)
        for _ in range(5):
            d = np.polyval(dc, want)
            if d == 0:
                break
            want = want - np.polyval(co, want) / d
        assert polish_root(co, t, 5) == want


def test_sign_variations_are_those_of_each_member_evaluated_alone():
    """The one padded pass against each member of the chain by np.polyval (finite
    points) and the sign of its leading term (at +-inf), zeros skipped by hand."""
    rng = np.random.default_rng(21)
    c = rng.normal(size=(40, 7))
    c[::5, 0] = 0.0  # ill-conditioned rows too: the count is of the chain as it is
    with np.errstate(all="ignore"):
        chain, _ = sturm_chain(c)
    x = np.column_stack([np.full(40, -np.inf), rng.normal(size=(40, 3)), np.full(40, np.inf)])
    x[::4, 1] = 0.0
    got = sign_variations(chain, x)
    for r in range(40):
        for j in range(x.shape[1]):
            signs = []
            for p in chain:
                q = p[r]
                v = np.polyval(q, x[r, j]) if np.isfinite(x[r, j]) else \
                    q[0] * (1.0 if x[r, j] > 0 or len(q) % 2 == 1 else -1.0)
                if np.isfinite(v) and v != 0:
                    signs.append(np.sign(v))
            if any(not np.isfinite(q).all() for q in (p[r] for p in chain)):
                continue  # a NaN member (an ill-conditioned row): no count to compare
            want = sum(a != b for a, b in zip(signs, signs[1:]))
            assert got[r, j] == want
