"""Closed curves on the joint torus ``(theta2, theta3)``: :class:`SingularCurve`,
its pieces in the square ``[-pi, pi]^2``, its jumps across the sides and the
homotopy class of a set of loops (Section 2.4 of the paper).

Nothing here depends on the model of the manipulator: the curves of every
model (the ``F1``/``F2`` curves of ``r3 = 0``, the arcs and the line of an
offset ``r3 != 0``) are classified by the same rule.
"""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from cuspidal.base.numerics import TWO_PI, wrap

__all__ = ["SingularCurve", "count_jumps", "homotopy_class"]


@dataclass(frozen=True)
class SingularCurve:
    """One closed singular curve on the torus ``(theta2, theta3)``.

    Attributes
    ----------
    factor : str
        ``'F1'`` or ``'F2'``; with an offset ``r3 != 0``, ``'arc'`` (a
        :class:`cuspidal.singular.offset.SingularArc`) or ``'line'`` (the singular
        line of the degenerate family ``d4^2 = d3^2 + r2^2``).
    branch : int
        Index of the curve within its factor.
    theta : ndarray, shape (n, 2)
        Unwrapped polyline ``(theta2, theta3)``, closed (last point = first
        point plus a multiple of ``2 pi`` in each coordinate).
    """

    factor: str
    branch: int
    theta: np.ndarray

    @property
    def wrapped(self) -> np.ndarray:
        """The polyline wrapped into the square ``[-pi, pi)^2``."""
        return wrap(self.theta)

    def segments(self) -> list[np.ndarray]:
        """Pieces of the curve in the square ``[-pi, pi]^2``, cut at its sides.

        Where the unwrapped polyline crosses a side of the square, the crossing
        point is computed by linear interpolation and ends one piece and (on
        the opposite side) starts the next, so that the plotted pieces reach
        the sides, as in the paper's figures.
        """
        th = self.theta
        pieces: list[np.ndarray] = []
        cur = [th[0]]
        shift = np.floor((th[0] + np.pi) / TWO_PI) * TWO_PI
        for p, q in zip(th[:-1], th[1:]):
            # boundary crossings of the segment p -> q, in order along it
            events = []
            for i in range(2):
                lo = np.floor((p[i] - shift[i] + np.pi) / TWO_PI)
                hi = np.floor((q[i] - shift[i] + np.pi) / TWO_PI)
                for k in range(int(min(lo, hi)) + 1, int(max(lo, hi)) + 1):
                    edge = -np.pi + k * TWO_PI + shift[i]
                    events.append(((edge - p[i]) / (q[i] - p[i]), i, 1 if hi > lo else -1))
            for f, i, direction in sorted(events):
                x = p + f * (q - p)
                cur.append(x)
                pieces.append(np.array(cur) - shift)
                shift = shift.copy()
                shift[i] += direction * TWO_PI
                cur = [x]
            cur.append(q)
        pieces.append(np.array(cur) - shift)
        return [
            np.clip(pc, -np.pi, np.pi)
            for pc in pieces
            if len(pc) > 1 and np.ptp(pc, axis=0).max() > 0
        ]

    @property
    def jumps(self) -> tuple[int, int]:
        """Signed numbers of jumps across the sides, ``(n2, n3)`` (Section 2.4)."""
        return count_jumps(self.wrapped)


def count_jumps(wrapped: np.ndarray) -> tuple[int, int]:
    """Count the signed jumps of a closed polyline drawn in the square.

    The paper's rule (Section 2.4): follow the curve; each time it jumps from
    one side of the square to the opposite one, ``n_i`` increases or
    decreases by one according to whether the jump goes from ``pi`` to
    ``-pi`` or from ``-pi`` to ``pi``.  The polyline must be sampled finely
    enough that a step of more than ``pi`` in a coordinate is a jump.

    Examples
    --------
    A line along the ``theta2`` generator (the paper's L1):

    >>> t = np.linspace(-np.pi, np.pi, 50)[:-1]
    >>> count_jumps(np.column_stack([t, 0.3 + 0 * t]))
    (1, 0)
    """
    w = np.asarray(wrapped, dtype=float)
    closed = np.vstack([w, w[:1]])
    d = np.diff(closed, axis=0)
    n = [0, 0]
    for i in range(2):
        n[i] = int(np.sum(d[:, i] < -np.pi) - np.sum(d[:, i] > np.pi))
    return (n[0], n[1])


def homotopy_class(curves: Iterable[SingularCurve | np.ndarray | tuple]) -> str:
    """The homotopy class ``n(n2, n3)`` of a set of singular loops (Section 2.4).

    Each loop's jumps (read from its polyline, or given as a tuple ``(n2, n3)``)
    are normalised for orientation (first non-zero entry positive).  Loops of
    different classes are joined by ``+``, e.g.
    ``'1(0,0)+2(1,0)'``, as in the paper's list of eight classes.
    """
    counts: dict[tuple[int, int], int] = {}
    for c in curves:
        j = c.jumps if isinstance(c, SingularCurve) else tuple(c) if isinstance(c, tuple) else count_jumps(c)
        if j[0] < 0 or (j[0] == 0 and j[1] < 0):
            j = (-j[0], -j[1])
        counts[j] = counts.get(j, 0) + 1
    return "+".join(f"{n}({j[0]},{j[1]})" for j, n in sorted(counts.items()))
