"""Posture changes found in the joint space, without the cusp points.

:mod:`cuspidal.motion.posture` lifts a loop around a cusp point; this module
looks for a nonsingular posture change knowing nothing of cusps, so that the
two can be compared (the theorem of Salunkhe, Spartalis, Capco, Chablat and
Wenger, 2022: a generic 3R is cuspidal if and only if its workspace has a
cusp point; :mod:`cuspidal.studies.cuspidality_check`):

1. the sign of ``det J`` on an ``n x n`` grid of the torus ``(theta2,
   theta3)``, and the connected pieces of each sign (4-neighbours, the
   opposite sides of the square glued);
2. seeded random configurations, the points they reach, and all IK solutions
   of each point (:func:`cuspidal.model.ik.section_ik`), each attached to a grid node
   of its own sign by a segment proved free of singularities;
3. two solutions of one point on one grid piece are joined by a shortest
   grid path (breadth first), and the polyline ``solution -> nodes ->
   solution`` is certified by :func:`cuspidal.motion.certify.certify_nonsingular`
   (its failing segments subdivided a few times).

A certified path is a proof that the manipulator is cuspidal: ``det J`` keeps
one sign on it and its two ends are different IK solutions of one point (the
end point moves in between).  Not finding one is *not* a proof of the
contrary: the grid may miss a thin passage, and the sampled points may miss
the region where two solutions share an aspect.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import breadth_first_order, connected_components

from cuspidal.base.numerics import TWO_PI, wrap
from cuspidal.base.tolerances import SOLUTION_MATCH_TOL
from cuspidal.model.ik import section_ik
from cuspidal.model.kinematics import Manipulator, check_manipulator, det_jacobian, fk
from cuspidal.motion.certify import certify_nonsingular, segments_zero_free
from cuspidal.motion.lift import wrapped_distance

__all__ = ["PostureSearch", "find_posture_change"]

#: Rounds of subdivision (by 4) of the segments of a grid path not yet certified.
_REFINE_ROUNDS = 4


@dataclass(frozen=True)
class PostureSearch:
    """The result of :func:`find_posture_change`.

    Attributes
    ----------
    found : bool
        Whether a certified nonsingular posture change was found.
    theta : ndarray, shape (k, 3)
        The unwrapped joint path (empty if not found); ``theta[0]`` and
        ``theta[-1]`` (wrapped) are two different IK solutions of ``point``.
    point : ndarray, shape (3,)
        The point both ends reach (NaN if not found).
    det_sign : int
        The sign of ``det J`` along the path (0 if not found).
    pieces : int
        Number of connected pieces of ``det J != 0`` on the grid.
    points_tried : int
        Number of sampled points whose IK solutions were examined.
    """

    found: bool
    theta: np.ndarray
    point: np.ndarray
    det_sign: int
    pieces: int
    points_tried: int

    def __post_init__(self):  # keep the arrays read-only
        for name in ("theta", "point"):
            getattr(self, name).setflags(write=False)


def _pieces(m: Manipulator, n: int) -> tuple:
    """Grid angles, signs and labels (flat), the graph of same-sign neighbours, the
    number of pieces."""
    t = -np.pi + TWO_PI * np.arange(n) / n
    sign = np.sign(det_jacobian(m, t[:, None], t[None, :])).ravel()
    idx = np.arange(n * n).reshape(n, n)
    heads, tails = [], []
    for nb in (np.roll(idx, -1, axis=0), np.roll(idx, -1, axis=1)):
        a, b = idx.ravel(), nb.ravel()
        keep = (sign[a] == sign[b]) & (sign[a] != 0)
        heads.append(a[keep])
        tails.append(b[keep])
    h, k = np.concatenate(heads), np.concatenate(tails)
    graph = coo_matrix((np.ones(len(h)), (h, k)), shape=(n * n, n * n)).tocsr()
    _, labels = connected_components(graph, directed=False)
    labels = np.where(sign != 0, labels, -1)
    return t, sign, labels, graph, len(np.unique(labels[labels >= 0]))


def _attach(m: Manipulator, sols: np.ndarray, t: np.ndarray, sign: np.ndarray,
            n: int) -> np.ndarray:
    """For each solution (rows of ``sols``, NaN rows skipped) a grid node (flat
    index) of its sign, a corner of its grid cell joined to it by a segment
    proved free of singularities; -1 where there is none."""
    out = np.full(len(sols), -1)
    ok = np.all(np.isfinite(sols), axis=1)
    s = sols[ok][:, 1:]
    f = np.sign(det_jacobian(m, s[:, 0], s[:, 1]))
    base = np.floor((wrap(s) + np.pi) / (TWO_PI / n)).astype(int)
    found = np.full(len(s), -1)
    for di, dj in ((0, 0), (0, 1), (1, 0), (1, 1)):
        i, j = (base[:, 0] + di) % n, (base[:, 1] + dj) % n
        node = i * n + j
        todo = (found < 0) & (sign[node] == f) & (f != 0)
        if not todo.any():
            continue
        q = s[todo] + wrap(np.column_stack([t[i[todo]], t[j[todo]]]) - s[todo])
        good = segments_zero_free(m, s[todo], q)
        found[np.flatnonzero(todo)[good]] = node[todo][good]
    out[ok] = found
    return out


def _grid_path(m, a, b, na, nb, t, graph, n) -> np.ndarray | None:
    """The polyline ``a -> grid nodes -> b`` (unwrapped ``(theta2, theta3)``), certified."""
    _, pred = breadth_first_order(graph, na, directed=False, return_predecessors=True)
    nodes, k = [nb], nb
    while k != na:
        k = int(pred[k])
        if k < 0:  # not reached: cannot happen on one connected piece
            return None
        nodes.append(k)
    nodes = np.array(nodes[::-1])
    ends = np.vstack([a[1:], np.column_stack([t[nodes // n], t[nodes % n]]), b[1:]])
    # unwrapped: each vertex the previous one plus the wrapped difference
    path = ends[0] + np.vstack([np.zeros(2), np.cumsum(wrap(np.diff(ends, axis=0)), axis=0)])
    for _ in range(_REFINE_ROUNDS):
        bad = ~segments_zero_free(m, path[:-1], path[1:])
        if not bad.any():
            return path
        # each failing segment cut into 4 (the new vertices lie on it)
        k = np.where(bad, 4, 1)
        seg = np.repeat(np.arange(len(bad)), k)
        frac = (np.arange(len(seg)) - np.repeat(np.cumsum(k) - k, k)) / np.repeat(k, k)
        path = np.vstack([path[seg] + frac[:, None] * (path[seg + 1] - path[seg]), path[-1:]])
    return path if bool(np.all(segments_zero_free(m, path[:-1], path[1:]))) else None


def find_posture_change(m: Manipulator, n: int = 128, points: int = 256, seed: int = 0,
                        max_pairs: int = 8) -> PostureSearch:
    """Search a nonsingular posture change on a grid of the torus (module doc).

    Parameters
    ----------
    m : Manipulator
        Any model (the IK and the bounds of ``det J`` of its model are used).
    n : int
        Grid size per joint (at least 16).
    points : int
        Number of random configurations whose points are tried (at least 1).
    seed : int
        Seed of :func:`numpy.random.default_rng` for the configurations.
    max_pairs : int
        Number of pairs of solutions on one grid piece whose grid path is
        tried (at least 1).

    Returns
    -------
    PostureSearch
        ``found`` is True only with a certified path.

    Examples
    --------
    The paper's Figure 1 manipulator is cuspidal; an elbow arm (``alpha3 =
    0``, axes 2 and 3 parallel) is not, and no path is found:

    >>> find_posture_change(Manipulator(2, 1.5, 1)).found
    True
    >>> find_posture_change(Manipulator(2, 1.5, 1, alpha3=0.0)).found
    False
    """
    check_manipulator(m)
    for name, v, low in (("n", n, 16), ("points", points, 1), ("max_pairs", max_pairs, 1)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < low:
            raise ValueError(f"{name} must be an integer >= {low}; got {v!r}")
    t, sign, labels, graph, count = _pieces(m, int(n))
    rng = np.random.default_rng(seed)
    draws = rng.uniform(-np.pi, np.pi, (int(points), 2))
    q = fk(m, np.column_stack([np.zeros(len(draws)), draws]))
    rho, z = np.hypot(q[:, 0], q[:, 1]), q[:, 2]
    sols = section_ik(m, rho, z)
    nodes = _attach(m, sols.reshape(-1, 3), t, sign, int(n)).reshape(len(draws), 4)
    lab = np.where(nodes >= 0, labels[np.maximum(nodes, 0)], -1)
    tries = 0
    for k in range(len(draws)):
        for i in range(4):
            for j in range(i + 1, 4):
                if lab[k, i] < 0 or lab[k, i] != lab[k, j] or tries >= max_pairs:
                    continue
                a, b = sols[k, i], sols[k, j]
                if wrapped_distance(a, b) <= SOLUTION_MATCH_TOL:
                    continue
                tries += 1
                path = _grid_path(m, a, b, nodes[k, i], nodes[k, j], t, graph, int(n))
                if path is not None:
                    p = np.array([rho[k], 0.0, z[k]])
                    return _result(m, a, b, p, path, count, k + 1)
    return PostureSearch(False, np.empty((0, 3)), np.full(3, np.nan), 0, count, int(points))


def _result(m, a, b, p, path, count, tried) -> PostureSearch:
    w = np.linspace(0.0, 1.0, len(path))
    theta1 = a[0] + w * wrap(b[0] - a[0])
    theta = np.column_stack([theta1, path])
    ok, sign, _ = certify_nonsingular(m, theta)
    if not ok:  # pragma: no cover - every segment was certified above
        raise RuntimeError("a certified grid path failed its final check")
    return PostureSearch(True, theta, np.asarray(p, dtype=float), sign, count, tried)
