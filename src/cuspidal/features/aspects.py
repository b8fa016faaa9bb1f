"""Aspects: connected components of the joint torus minus the singular set.

Every singular curve of this family is a graph over ``theta2`` (see
:mod:`cuspidal.singular.singularities`): the two ``F2`` curves and, for ``d4 > d3``,
the two ``F1`` lines ``theta3 = +-arccos(-d3/d4)``.  Between two consecutive
values of ``theta2`` at which curves cross, the curves keep their cyclic order
along ``theta3``, and the torus is cut into bands, one above each curve.  At a
crossing the two curves swap and the band between them is pinched to a point;
all other bands go on.  The aspects are the classes of bands joined across the
crossings (a union-find over the arrangement; exact, no sampling grid).

Two counts are returned:

``n_aspects``
    The definition (paper, Section 2.1): components of the torus minus the
    singular set.  A pinched band is cut at the crossing point.
``n_aspects_merged``
    Regions that touch only at a crossing point are taken as one (the pinched
    band is joined through the crossing).  These are the components of the
    closure of ``{det J > 0}`` and ``{det J < 0}`` glued at crossings, which
    is what a sign plot of ``det J`` shows.

For a generic manipulator the aspects are the bands between consecutive
curves, so :func:`aspect_index` labels configurations exactly and
:func:`solutions_per_aspect` counts the IK solutions of a point in each
aspect (at most one per aspect: no posture change inside an aspect).

Which one the paper uses: it gives 4 aspects for every non-generic cell.  A
non-generic manipulator of this family has an F1 line crossing an F2 curve at
two points ``theta2 = +-phi``; the band between them is pinched twice, into
two lens-shaped regions, so the definition gives 5 aspects and the merged
count 4 (e.g. Table 4 (e), ``d3 = 0.75, d4 = 0.85, r2 = 0.52``).  The paper's
4 is therefore the merged count: regions of one sign of ``det J`` that touch
at a crossing point were taken as one aspect, as a sign plot suggests.  The
Analysis chapter compares both counts with its tables.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import TWO_PI, UnionFind, wrap
from cuspidal.base.tolerances import CROSSING_DECIMALS, PINCH_TOL, TANGENCY_C2_TOL
from cuspidal.base.validation import real_array
from cuspidal.features import general_aspects, offset_features
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.ik import section_ik
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular.family import f1_theta3, f2_cos_theta2, f2_theta3
from cuspidal.singular.singularities import non_smooth_points

__all__ = ["Aspects", "aspects", "aspect_index", "solutions_per_aspect"]


@dataclass(frozen=True)
class Aspects:
    """Result of the aspect computation.

    Attributes
    ----------
    n_aspects : int
        Components of the torus minus the singular set (the definition).
    n_aspects_merged : int
        The same, regions touching only at a crossing taken as one.
    crossings : ndarray, shape (n, 2)
        The crossing points ``(theta2, theta3)`` of singular curves.
    samples : ndarray, shape (n_aspects, 2)
        One interior point ``(theta2, theta3)`` per aspect.
    tangency : bool
        True if two curves touch without crossing (a degenerate manipulator).
    """

    n_aspects: int
    n_aspects_merged: int
    crossings: np.ndarray
    samples: np.ndarray
    tangency: bool


def _curve_values(m: Manipulator, theta2: float) -> np.ndarray:
    vals = [f2_theta3(m, theta2, 0), f2_theta3(m, theta2, 1)]
    vals += list(f1_theta3(m))
    return wrap(np.array(vals, dtype=float))


def _cyclic_order(vals: np.ndarray) -> list[int]:
    return [int(i) for i in np.argsort(vals, kind="stable")]


def _gap_sample(vals: np.ndarray, order: list[int], pos: int) -> float:
    lo = vals[order[pos]]
    hi = vals[order[(pos + 1) % len(order)]]
    if pos + 1 == len(order):
        hi = hi + TWO_PI
    return float(wrap(0.5 * (lo + hi)))


def _follow_crossing(m: Manipulator, left: list[int], right: list[int], v: np.ndarray):
    """Match the bands on both sides of one crossing value of ``theta2``.

    ``left``, ``right``: cyclic orders of the curves before and after it;
    ``v``: the curves' ``theta3`` at it.  Returns ``(pinched, rot, touching)``:
    the positions of the bands pinched there, the rotation taking a band's
    position on the left to its position on the right, and whether the
    curves only touch (a tangency) instead of crossing.
    """
    ncurves = len(left)
    pinched = set()
    for pos in range(ncurves):
        a, b = left[pos], left[(pos + 1) % ncurves]
        if abs(float(wrap(v[a] - v[b]))) < PINCH_TOL:
            pinched.add(pos)
    if not pinched:
        raise RuntimeError(f"cannot follow the singular curves of {m} across a crossing")
    swapped = list(left)
    for pos in pinched:
        q = (pos + 1) % ncurves
        swapped[pos], swapped[q] = swapped[q], swapped[pos]
    for target in (swapped, list(left)):  # crossing, else touching (tangency)
        for k in range(ncurves):
            if right[k:] + right[:k] == target:
                return pinched, k, target is not swapped
    raise RuntimeError(f"cannot follow the singular curves of {m} across a crossing")


def _crossings(m: Manipulator) -> tuple[np.ndarray, bool]:
    """The crossing points of the F1 lines with the F2 curves, tangencies snapped.

    As :func:`cuspidal.singular.singularities.non_smooth_points`, except where an F1
    line is tangent to an F2 curve to rounding (``||cos theta2| - 1| <=
    TANGENCY_C2_TOL``, the surfaces ``cusp_on_z0_minus``/``cusp_on_z0_plus``):
    there the two crossings ``theta2 = +-arccos(c2)`` (or none, when rounding
    puts ``|c2|`` just above 1) are one touching point at ``theta2 = 0`` or
    ``pi``.  Returns ``(points, snapped)``.
    """
    pts, snapped = [], False
    for a in f1_theta3(m):
        c2 = f2_cos_theta2(m, a)
        if c2 is None or abs(c2) > 1.0 + TANGENCY_C2_TOL:
            continue
        if abs(c2) >= 1.0 - TANGENCY_C2_TOL:
            snapped = True
            pts.append((0.0 if c2 > 0 else float(wrap(np.pi)), float(wrap(a))))
            continue
        t2 = float(np.arccos(c2))
        for th2 in {t2, -t2}:
            pts.append((float(wrap(th2)), float(wrap(a))))
    return np.array(pts, dtype=float).reshape(-1, 2), snapped


def aspects(m: Manipulator) -> Aspects:
    """Aspects of ``m`` with both counting conventions (see module doc).

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> a = aspects(Manipulator(2, 1.5, 1))     # paper, Figure 1: d4 < d3
    >>> a.n_aspects, a.n_aspects_merged
    (2, 2)

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    Aspects

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator.
    RuntimeError
        If the singular curves cannot be followed across a crossing.
    """
    check_manipulator(m)
    return MODELS[model_of(m)].aspects(m)


def _offset_aspects(m: Manipulator) -> Aspects:
    """:func:`aspects` with an offset ``r3 != 0`` (:mod:`cuspidal.features.offset_features`)."""
    return Aspects(*offset_features.aspect_parts(m))


def _general_aspects(m: Manipulator) -> Aspects:
    """:func:`aspects` of a general 3R (:mod:`cuspidal.features.general_aspects`)."""
    return Aspects(*general_aspects.general_aspect_parts(m))


def _family_aspects(m: Manipulator) -> Aspects:
    """:func:`aspects` for the paper's family ``r3 = 0``."""
    ncurves = 2 + len(f1_theta3(m))
    cross, snapped = _crossings(m)
    if len(cross) == 0:
        vals = _curve_values(m, 0.0)
        order = _cyclic_order(vals)
        samples = np.array([(0.0, _gap_sample(vals, order, p)) for p in range(ncurves)])
        tangency = m.d3 == m.d4
        return Aspects(ncurves, ncurves, cross, samples, tangency)
    c2s = np.unique(np.round(cross[:, 0], CROSSING_DECIMALS))
    # the curves are compared at an unrounded crossing value: where an F2 curve
    # is steep (slope ~ 1/r2 near cos theta2 = -1/d3), rounding theta2 to
    # CROSSING_DECIMALS would move its theta3 by more than PINCH_TOL
    exact_at = {float(r): float(x) for r, x in zip(np.round(cross[:, 0], CROSSING_DECIMALS), cross[:, 0])}
    tangency = snapped or len(c2s) < len(cross)
    n = len(c2s)
    # interval j = (c2s[j], c2s[j+1]) cyclically
    mids = [
        0.5 * (c2s[j] + (c2s[j + 1] if j + 1 < n else c2s[0] + TWO_PI)) for j in range(n)
    ]
    vals = [_curve_values(m, float(wrap(t))) for t in mids]
    orders = [_cyclic_order(v) for v in vals]
    strict, merged = UnionFind(), UnionFind()
    for j in range(n):
        jn = (j + 1) % n
        left, right = orders[j], orders[jn]
        # the curves meeting at this crossing, adjacent in the cyclic order
        v = _curve_values(m, exact_at[float(c2s[jn])])
        pinched, rot, touching = _follow_crossing(m, left, right, v)
        tangency |= touching
        for pos in range(ncurves):
            a, b = j * ncurves + pos, jn * ncurves + (pos + rot) % ncurves
            merged.union(a, b)
            if pos not in pinched:
                strict.union(a, b)
    roots: dict[int, tuple[float, float]] = {}
    for j in range(n):
        for pos in range(ncurves):
            rt = strict.find(j * ncurves + pos)
            if rt not in roots:
                roots[rt] = (float(wrap(mids[j])), _gap_sample(vals[j], orders[j], pos))
    n_merged = len({merged.find(x) for x in range(n * ncurves)})
    samples = np.array(sorted(roots.values()))
    return Aspects(len(roots), n_merged, cross, samples, tangency)


# --- labels of configurations (generic manipulators) ---------------------------

def _curve_table(m: Manipulator, theta2: np.ndarray) -> np.ndarray:
    vals = [f2_theta3(m, theta2, 0), f2_theta3(m, theta2, 1)]
    vals += [np.full_like(theta2, a) for a in f1_theta3(m)]
    return np.stack(vals, axis=-1)


def aspect_index(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """Label of the aspect of configurations of a generic manipulator.

    Every singular curve is a graph over ``theta2`` and, for a generic
    manipulator, no two of them meet, so the aspects are the bands between
    consecutive curves.  The label is the index of the curve just below the
    configuration in ``theta3`` (cyclically): 0, 1 for the ``F2`` branches,
    2, 3 for the ``F1`` lines, in the order of
    :func:`cuspidal.singular.singularities.singular_curves`.

    Parameters
    ----------
    m : Manipulator
        A generic manipulator.
    theta2, theta3 : array_like
        Broadcastable joint angles (radians).

    Raises
    ------
    ValueError
        If ``m`` is not generic (crossing curves or the double line
        ``d3 = d4``): its aspects are not bands.
    """
    check_manipulator(m)
    return MODELS[model_of(m)].index(m, theta2, theta3)


def _family_aspect_index(m: Manipulator, theta2: ArrayLike, theta3: ArrayLike) -> np.ndarray:
    """:func:`aspect_index` for the paper's family ``r3 = 0``."""
    if m.d3 == m.d4 or len(non_smooth_points(m)):
        raise ValueError(f"aspect_index needs a generic manipulator (no crossing of "
                         f"singular curves, d3 != d4); {m} is not generic")
    t2, t3 = np.broadcast_arrays(real_array("theta2", theta2), real_array("theta3", theta3))
    v = _curve_table(m, t2)
    above = np.mod(t3[..., None] - v, TWO_PI)
    return np.argmin(above, axis=-1)


def solutions_per_aspect(m: Manipulator, points: ArrayLike) -> np.ndarray:
    """Number of IK solutions of points in each aspect (generic ``m``).

    Parameters
    ----------
    m : Manipulator
        A generic manipulator (see :func:`aspect_index`).
    points : array_like, shape (3,) or (k, 3)
        Points ``(x, y, z)``.  Their IK solutions are computed in the section
        (:func:`cuspidal.model.ik.section_ik` at ``(sqrt(x^2 + y^2), z)``): a rotation about the
        ``z`` axis changes ``theta1`` only, not the aspect.

    Returns
    -------
    ndarray of int, shape (n_curves,) or (k, n_curves)
        ``n_curves = 2 + number of F1 lines``, indexed as in
        :func:`aspect_index`.
    """
    check_manipulator(m)
    return MODELS[model_of(m)].solutions(m, points)


def _family_solutions_per_aspect(m: Manipulator, points: ArrayLike) -> np.ndarray:
    """:func:`solutions_per_aspect` for the paper's family ``r3 = 0``."""
    p = real_array("points", points, "points (x, y, z) of finite reals")
    single = p.ndim == 1
    p = np.atleast_2d(p)
    if p.shape[-1] != 3 or p.ndim != 2:
        raise ValueError(f"points must have shape (3,) or (k, 3); got {np.shape(points)}")
    ncurves = 2 + len(f1_theta3(m))
    sols = section_ik(m, np.hypot(p[:, 0], p[:, 1]), p[:, 2])  # (k, 4, 3)
    ok = np.all(np.isfinite(sols), axis=-1)
    lab = aspect_index(m, np.where(ok, sols[..., 1], 0.0), np.where(ok, sols[..., 2], 0.0))
    out = np.zeros((len(p), ncurves), dtype=int)
    for k in range(ncurves):
        out[:, k] = np.sum(ok & (lab == k), axis=1)
    return out[0] if single else out


@dataclass(frozen=True)
class AspectModel:
    """What a model provides for the aspects: the aspects of the torus, the label of the
    aspect of configurations, and the number of IK solutions of points in each aspect."""

    aspects: Callable
    index: Callable
    solutions: Callable


#: The implementation of :class:`AspectModel` for each model of the library.
MODELS: dict[Model, AspectModel] = ModelTable("the aspects", {
    Model.FAMILY: AspectModel(_family_aspects, _family_aspect_index, _family_solutions_per_aspect),
    Model.OFFSET: AspectModel(
        _offset_aspects, offset_features.aspect_index, offset_features.solutions_per_aspect
    ),
    Model.GENERAL: AspectModel(
        _general_aspects, general_aspects.general_aspect_index, general_aspects.general_solutions_per_aspect
    ),
})
