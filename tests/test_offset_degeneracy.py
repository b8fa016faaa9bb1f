"""Degeneracy with r3 != 0: the near-coincident events flagged exactly where a
count of the classification changes (found by bisection on that count, an
independent route: the counts come from cusps / nodes, the events from the
geometry of the critical curves), and not 1e-3 away."""
import numpy as np
import pytest

from cuspidal import Manipulator, classify, count_cusps, node_points
from cuspidal.workspace.offset_degeneracy import (
    CUSPS_MERGE,
    FOLD_MERGE,
    LINE_FAMILY,
    NODE_ON_AXIS,
    offset_events,
)

R3 = 0.3


def _bisect(count, a, b, r3=R3, steps=55):
    a, b = np.array(a), np.array(b)

    def at(s):
        return Manipulator(*((1 - s) * a + s * b), r3=r3)

    c0 = count(at(0.0))
    assert count(at(1.0)) != c0
    lo, hi = 0.0, 1.0
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if count(at(mid)) == c0 else (lo, mid)
    return at, lo, hi


def _cusps(m):
    return int(count_cusps(m.d3, m.d4, m.r2, m.r3))


def _nodes(m):
    return len(node_points(m))


CASES = [
    # (count, a, b, events expected at the change)
    (_cusps, (0.36499699678453906, 1.2732307629782817, 1.523670976177226),
     (0.12028807051126415, 0.41241890721476704, 2.324117006252905), {FOLD_MERGE}),
    (_cusps, (2.0510042681256624, 1.3952344087315647, 2.4532384162783982),
     (0.55104818025861, 1.4066393890198083, 1.2348805074623), {FOLD_MERGE}),
    (_nodes, (1.6739652336661583, 0.7245065986147669, 0.3880217785240406),
     (1.9806970065347802, 1.6923834310510855, 1.3053366680337433), {NODE_ON_AXIS}),
]


@pytest.mark.parametrize("count,a,b,expect", CASES)
def test_events_where_counts_change(count, a, b, expect):
    at, lo, hi = _bisect(count, a, b)
    for s in (lo, hi):
        ev = set(offset_events(at(s)))
        assert ev & expect, (s, ev)
        c = classify(at(s))  # degenerate, not a silent class
        assert c.degenerate is not None and set(c.surfaces_on) == ev
    for s in (lo - 1e-3, hi + 1e-3):
        assert offset_events(at(s)) == ()
        assert classify(at(s)).degenerate is None


def test_swallowtail_two_cusps_merge():
    """Nodes 2 -> 0 through the birth of a swallowtail (two cusps and a node)."""
    at, lo, hi = _bisect(_nodes, (0.9943551, 0.2839087, 1.17516627 - 0.05),
                         (0.9943551, 0.2839087, 1.17516627 + 0.05))
    assert CUSPS_MERGE in offset_events(at(lo)) or CUSPS_MERGE in offset_events(at(hi))


def test_line_family_and_r3_zero():
    assert offset_events(Manipulator(0.3, 0.5, 0.4, r3=0.3)) == (LINE_FAMILY,)
    with pytest.raises(ValueError, match="r3 must be != 0"):
        offset_events(Manipulator(0.3, 0.5, 0.4))
