"""Aspects and nodes with an offset ``r3 != 0`` (layer 3).

:func:`cuspidal.features.aspects.aspects`, :func:`~cuspidal.features.aspects.aspect_index`,
:func:`~cuspidal.features.aspects.solutions_per_aspect` and
:func:`cuspidal.features.nodes.node_points` dispatch here when ``m.r3 != 0``.

Aspects.  In the chart ``(psi, theta3)`` of :mod:`cuspidal.singular.offset` the
singular set is ``cos psi = g(theta3)``.  Cut the ``theta3``-circle at the
ends of the arcs (and, on non-generic manipulators, at folds of even
multiplicity and at the singular line): over an elementary interval outside
every arc the whole circle ``theta3 = const`` is free of singularities (one
*piece*); inside an arc it is cut into an *inner* piece ``|psi| < arccos g``
(around ``psi = 0``) and an *outer* one (around ``psi = pi``).  At an arc's
end where ``g = +1`` the inner piece shrinks to a point and the outer one
opens onto the neighbouring gap; where ``g = -1`` the roles swap.  The aspects
are the classes of pieces joined so (a union-find; exact, no grid):

* a contractible arc (``g`` of one sign at both ends) bounds a disk: one
  aspect of its own;
* ``l`` arcs of class ``(1, 0)`` (``l`` even) cut the torus into ``l``
  annuli; none leave the torus minus the disks connected.

On non-generic manipulators the strict count (:attr:`Aspects.n_aspects`)
cuts a piece pinched at a touching fold or crossed by the singular line; the
merged count joins pieces of one sign of ``det J`` that touch at such a
point (as in :mod:`cuspidal.aspects`).

Nodes.  The quartic of ``r3`` at ``(R, Z)`` is the quartic of ``r3 = 0`` at
``(R - r3^2, Z - r3^2)`` (:mod:`cuspidal.model.offset_ik`), so a node is a
solution ``(R0, Z0)`` of the node equations of the paper's family (on the
spheres ``R0 = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 + 1)^2 + r2^2))``, see
:mod:`cuspidal.features.nodes`) with ``Z0 >= -r3^2`` instead of ``Z0 >= 0``, shifted
to ``R = R0 + r3^2``, ``z^2 = Z0 + r3^2``.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import TWO_PI, UnionFind, wrap
from cuspidal.base.tolerances import NODE_EQUATION_TOL, NODE_TOL
from cuspidal.base.validation import real_array, validate_tolerance
from cuspidal.features.node_equations import (
    double_root_pair,
    lifted_nodes,
    node_equation,
    node_set,
    node_spheres,
    node_z_sign,
)
from cuspidal.features.sextic import CuspPoints
from cuspidal.model import offset_chart
from cuspidal.model.ik import section_ik
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.offset_chart import check_offset
from cuspidal.singular import offset, offset_arcs

__all__ = ["AspectChart", "offset_aspect_chart", "aspect_parts", "aspect_index",
           "solutions_per_aspect", "node_points"]


@dataclass(frozen=True)
class AspectChart:
    """What the aspects need of a singular set ``cos psi = g(theta3)``, ``psi = theta2 - phi``.

    The offset's (:func:`offset_aspect_chart`) and any 3R's
    (:mod:`cuspidal.features.general_aspects`): the arcs, the folds ``(theta3,
    multiplicity, g)``, the singular lines, ``theta2`` of ``(psi, theta3)``,
    ``(psi, g)`` of ``(theta2, theta3)``, the non-smooth points, and whether
    the set is two loops round the ``theta3``-circle (no fold).
    """

    arcs: tuple
    folds: tuple
    lines: np.ndarray
    theta2_from_psi: Callable
    psi_and_g: Callable
    non_smooth_points: Callable
    loops: bool = False


def offset_aspect_chart(m: Manipulator) -> AspectChart:
    """The :class:`AspectChart` of an offset manipulator (``r3 != 0``)."""
    f = offset_arcs.folds(m)
    return AspectChart(
        offset_arcs.singular_arcs(m), (f.theta3, f.multiplicity, f.g), offset_arcs.singular_line(m),
        lambda psi, t3: offset_chart.theta2_from_psi(m, psi, t3),
        lambda t2, t3: (offset_chart.psi_from_theta2(m, t2, t3), offset_chart.singular_cos_psi(m, t3)),
        lambda: offset.non_smooth_points(m))


def _cuts(chart: AspectChart):
    """The cut points of the ``theta3``-circle, sorted in ``[-pi, pi)``, with their kinds.

    Returns ``(theta3, kind, g)``: kind ``'lo'``/``'hi'`` (an arc's end),
    ``'touch'`` (an even fold inside an arc), ``'point'`` (an even fold in a
    gap: an isolated singular point), ``'line'``, ``'none'`` (the one cut of
    two loops without a line, joining nothing off); ``g`` the value of ``g``
    there (``+-1``; 0 for the line).
    """
    arcs = chart.arcs
    cuts = []
    for a in arcs:
        cuts.append((float(wrap(a.lo)), "lo", a.g_lo))
        cuts.append((float(wrap(a.hi)), "hi", a.g_hi))

    def in_arc(t: float) -> bool:
        return chart.loops or any(a.lo < a.lo + np.mod(t - a.lo, TWO_PI) < a.hi for a in arcs)

    for t, k, g in zip(*chart.folds):
        if k % 2 == 0:
            cuts.append((float(t), "touch" if in_arc(t) else "point", float(g)))
    for t in chart.lines:
        cuts.append((float(wrap(t)), "line", 0.0))
    if not cuts:
        cuts.append((-np.pi, "none", 0.0))
    cuts.sort()
    return arcs, cuts, in_arc


def _pieces(chart: AspectChart):
    """The elementary intervals, their pieces and the two union-finds.

    Returns ``(cuts, in_arc_flags, strict, merged)``; interval ``j`` runs from
    cut ``j`` to cut ``j + 1`` (cyclically); its pieces are ``(j, 'i')`` and
    ``(j, 'o')`` inside an arc, ``(j, 'g')`` outside.
    """
    arcs, cuts, in_arc = _cuts(chart)
    n = len(cuts)
    mids = []
    for j in range(n):
        lo = cuts[j][0]
        hi = cuts[(j + 1) % n][0] + (TWO_PI if j + 1 == n else 0.0)
        mids.append(0.5 * (lo + hi))
    inside = [in_arc(t) for t in mids]
    strict, merged = UnionFind(), UnionFind()
    for j in range(n):
        for p in (("i", "o") if inside[j] else ("g",)):
            strict.find((j, p))
            merged.find((j, p))

    def both(a, b):
        strict.union(a, b)
        merged.union(a, b)

    for j in range(n):
        # the cut between interval j - 1 (left) and j (right)
        left, right = (j - 1) % n, j
        t, kind, g = cuts[j]
        if kind == "lo":  # gap on the left, arc on the right
            both((left, "g"), (right, "i" if g < 0 else "o"))
        elif kind == "hi":  # arc on the left, gap on the right
            both((left, "i" if g < 0 else "o"), (right, "g"))
        elif kind == "touch":  # the piece on the side psi = 0 (g = 1) or pi (g = -1) pinched
            pinched, open_ = ("i", "o") if g > 0 else ("o", "i")
            both((left, open_), (right, open_))
            merged.union((left, pinched), (right, pinched))
        elif kind == "point":
            both((left, "g"), (right, "g"))
        elif kind == "none":
            both((left, "i"), (right, "i"))
            both((left, "o"), (right, "o"))
        elif inside[left] and inside[right]:  # the line across an arc: X crossings
            merged.union((left, "i"), (right, "o"))
            merged.union((left, "o"), (right, "i"))
        # the line in a gap cuts it: no join
    return cuts, mids, inside, strict, merged


def aspect_parts(m: Manipulator, chart: AspectChart | None = None) -> tuple:
    """The fields of :class:`cuspidal.features.aspects.Aspects` for ``m`` (``r3 != 0``).

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0`` (or any, with its ``chart``).
    chart : AspectChart, optional
        By default :func:`offset_aspect_chart`.

    Returns
    -------
    (n_aspects, n_aspects_merged, crossings, samples, tangency)
        ``samples`` has one interior point ``(theta2, theta3)`` per strict
        aspect, in the order of the labels of :func:`aspect_index`;
        ``tangency`` is True when an arc touches ``|g| = 1`` without ending
        (a fold of even multiplicity).

    Examples
    --------
    Two contractible arcs (class ``2(0,0)``): the two disks they bound and
    the rest of the torus.

    >>> aspect_parts(Manipulator(1, 2, 0.5, r3=0.3))[:2]
    (3, 3)
    """
    if chart is None:
        check_offset(m)
        chart = offset_aspect_chart(m)
    cuts, mids, inside, strict, merged = _pieces(chart)
    roots: dict = {}
    for j, mid in enumerate(mids):
        for p in (("i", "o") if inside[j] else ("g",)):
            r = strict.find((j, p))
            if r not in roots:
                psi = np.pi if p == "o" else 0.0
                t2 = float(chart.theta2_from_psi(psi, mid))
                roots[r] = (t2, float(wrap(mid)))
    n_merged = len({merged.find(x) for x in list(merged.parent)})
    samples = np.array(list(roots.values()), dtype=float).reshape(-1, 2)
    tangency = any(kind in ("touch", "point") for _, kind, _ in cuts)
    return len(roots), n_merged, chart.non_smooth_points(), samples, tangency


def aspect_index(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike,
                 chart: AspectChart | None = None) -> np.ndarray:
    """Label of the aspect of configurations of ``m`` (``r3 != 0``), vectorised.

    The label ``k`` is the aspect of ``aspect_parts(m)[3][k]`` (the samples
    of :func:`cuspidal.features.aspects.aspects`).  Exact on the pieces of the module
    docstring: the interval of ``theta3`` between cuts, then inner or outer
    by ``|psi| < arccos g(theta3)``.  Points on the singular set get the
    label of one side.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    theta2, theta3 : array_like
        Broadcastable joint angles (radians).
    """
    if chart is None:
        check_offset(m)
        chart = offset_aspect_chart(m)
    t2, t3 = np.broadcast_arrays(real_array("theta2", theta2), real_array("theta3", theta3))
    cuts, mids, inside, strict, _ = _pieces(chart)
    label: dict = {}
    for j in range(len(mids)):
        for p in (("i", "o") if inside[j] else ("g",)):
            label.setdefault(strict.find((j, p)), len(label))
    ct = np.array([c[0] for c in cuts])
    w3 = wrap(t3)
    j = (np.searchsorted(ct, w3, side="right") - 1) % len(ct)  # before the first cut: the last
    psi, g = chart.psi_and_g(t2, t3)
    with np.errstate(invalid="ignore"):
        half = np.arccos(np.clip(g, -1.0, 1.0))
    inner = np.abs(psi) < half
    table_i = np.array([label[strict.find((k, "i" if inside[k] else "g"))] for k in range(len(mids))])
    table_o = np.array([label[strict.find((k, "o" if inside[k] else "g"))] for k in range(len(mids))])
    return np.where(inner, table_i[j], table_o[j])


def solutions_per_aspect(m: Manipulator, points: ArrayLike,
                         chart: AspectChart | None = None) -> np.ndarray:
    """Number of IK solutions of points in each aspect (``r3 != 0``).

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    points : array_like, shape (3,) or (k, 3)
        Points ``(x, y, z)``; solved in the section (a rotation about the
        ``z`` axis changes ``theta1`` only).

    Returns
    -------
    ndarray of int, shape (n_aspects,) or (k, n_aspects)
        Indexed by the labels of :func:`aspect_index`.
    """
    if chart is None:
        check_offset(m)
        chart = offset_aspect_chart(m)
    p = real_array("points", points, "points (x, y, z) of finite reals")
    single = p.ndim == 1
    p = np.atleast_2d(p)
    if p.shape[-1] != 3 or p.ndim != 2:
        raise ValueError(f"points must have shape (3,) or (k, 3); got {np.shape(points)}")
    n = aspect_parts(m, chart)[0]
    sols = section_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2])
    ok = np.all(np.isfinite(sols), axis=-1)
    lab = aspect_index(m, np.where(ok, sols[..., 1], 0.0), np.where(ok, sols[..., 2], 0.0), chart)
    out = np.zeros((len(p), n), dtype=int)
    for k in range(n):
        out[:, k] = np.sum(ok & (lab == k), axis=1)
    return out[0] if single else out


def node_points(m: Manipulator, tol: float = NODE_TOL) -> CuspPoints:
    """Nodes of the critical curves of ``m`` (``r3 != 0``): two distinct real double roots.

    On each sphere ``R0 = d4^2 +- sqrt(((d3 - 1)^2 + r2^2) ((d3 + 1)^2 +
    r2^2))`` of the paper's family the node equations ``e b^2 = a d^2`` (linear
    in ``Z0``) and ``4 a b c = b^3 + 8 a^2 d`` are solved with the quartic of
    ``(d3, d4, r2)`` at ``(R0, Z0)``; the point is kept when ``Z0 + r3^2 >=
    0`` (``z^2`` of the offset manipulator, clamped to 0 within ``tol``),
    ``rho^2 = R0 - Z0 > 0`` and the double roots are real and distinct, and
    it is moved to ``R = R0 + r3^2``.  Within the clamping band the sign of
    ``z^2`` is decided by interval arithmetic, as for ``r3 = 0``.  Each
    double root is lifted by the unique lift of ``r3 != 0``.

    Parameters
    ----------
    m : Manipulator
        With ``r3 != 0``.
    tol : float
        See :data:`cuspidal.base.tolerances.NODE_TOL`.

    Returns
    -------
    CuspPoints
        ``points`` (n, 2) sorted by ``z`` then ``rho``; ``theta`` (n, 2, 3).
    """
    check_offset(m)
    tol = validate_tolerance("tol", tol)
    d3, d4, r2 = m.params
    r3sq = m.r3 * m.r3
    nodes = []
    for sphere, R0 in zip((1, -1), node_spheres(d3, d4, r2, np.sqrt)):
        co0, num, den = node_equation(d3, d4, r2, R0)
        if den == 0.0:
            continue
        Z0 = float(num / den)
        R = R0 + r3sq
        Z = Z0 + r3sq
        if Z < -tol * max(1.0, R) or R0 - Z0 <= 0.0:
            continue
        if abs(Z) <= tol * max(1.0, R) and node_z_sign(m, sphere) < 0:
            continue  # rounding put a node that does not exist at z = 0
        Z = max(Z, 0.0)
        tt = double_root_pair(co0, Z0, tol, NODE_EQUATION_TOL, np.sqrt)
        if tt is None:
            continue
        nodes += lifted_nodes(m, tt, R, Z, np.sqrt(R0 - Z0))
    return node_set(nodes)
