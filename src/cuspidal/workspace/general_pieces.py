"""The critical curves of any 3R, cut into pieces of monotone height.

Over an arc of :mod:`cuspidal.singular.general_set` the singular set is ``psi
= +-arccos g(theta3)``: two *halves*, each a function of ``theta3`` from fold
to fold (a loop round the whole circle is one half over ``[-pi, pi]``).  The
image of a half, ``theta3 -> (rho, z)``, is the curve the sweep needs.  A
general 3R has no symmetry ``z -> -z`` (with ``cos alpha2 != 0`` the IK
equation is not even in ``z``), so the sweep covers the whole section: its
height is ``h = z - floor`` with ``floor`` below every point of the workspace
(:func:`floor`), so that the sweep's axis ``h = 0`` meets only the outside.

Along a half ``z`` turns only at the real roots of
:func:`cuspidal.features.general_cusps.turning_polynomial` (exact; ``P = P_t =
P_R = 0``), at the cusps, and the singular lines are added (a line meeting an
arc is a non-generic point); those, ``theta3 = pi`` and the ends cut the
halves into the pieces (:func:`monotone_pieces`), each checked monotone at
:data:`~cuspidal.base.tolerances.OFFSET_MONOTONE_CHECKS` interior points.

A piece's ``branch`` is ``2 k + h`` for half ``h`` (0: ``psi = +arccos g``, 1:
``-arccos g``) of the ``k``-th arc, then of the loops.  The functions take any
manipulator (the general formulas hold for every model): the tests compare
them with the pieces of the paper's family and of the offset.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.numerics import TWO_PI
from cuspidal.base.tolerances import OFFSET_FOLD_VALUE_TOL, OFFSET_MONOTONE_CHECKS, PIECE_MIN_LENGTH
from cuspidal.features.general_cusps import general_cusp_points, quartic_pieces, turning_polynomial
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.dh import cos_sin, general_reach_squared
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular.general_set import general_set, half_point, halves, images
from cuspidal.singular.offset_arcs import _real_roots

__all__ = ["floor", "abs_z", "height", "breakpoints", "monotone_pieces"]


def _check(m: Manipulator) -> None:
    check_manipulator(m)
    if cos_sin(m.alpha2)[1] == 0.0:
        raise ModelNotAvailable("the critical curves of a general 3R with sin(alpha2) = 0 (axes 1 "
                                "and 2 parallel): not yet available")
    if len(images(m, 3)) > 2 * len(general_set(m).arcs) + 2 * general_set(m).loops:
        raise ModelNotAvailable("the critical curves of a general 3R with a singular line whose image "
                                "is a curve (e.g. the elbow lines theta3 = 0, pi of parallel axes 2 and "
                                "3): the pieces do not cover it yet")


def floor(m: Manipulator) -> float:
    """A height below every point of the workspace: ``-(sqrt(reach^2) + 1)``.

    Examples
    --------
    >>> floor(Manipulator(2, 1.5, 1)) < -4.5
    True
    """
    return -(float(np.sqrt(general_reach_squared(m))) + 1.0)


def _sign(branch) -> np.ndarray:
    return np.where(np.asarray(branch) % 2 == 0, 1.0, -1.0)


def abs_z(m: Manipulator, theta3: ArrayLike, branch) -> tuple:
    """``(rho, h)``, ``h = z - floor``: the signature of
    :func:`cuspidal.workspace.float_pieces.abs_z` with the sweep's height."""
    rho, z, _ = half_point(m, theta3, _sign(branch))
    return rho, z - floor(m)


def height(m: Manipulator, branch: np.ndarray):
    """``(theta3, buffers) -> h`` along the pieces of ``branch``, as :func:`abs_z` computes it."""
    sign = _sign(branch)
    f = floor(m)
    return lambda th, x, y, w: half_point(m, th, sign)[1] - f


def _cusp_theta3(m: Manipulator) -> np.ndarray:
    return np.asarray(general_cusp_points(m).theta, dtype=float).reshape(-1, 3)[:, 2]


def breakpoints(m: Manipulator) -> list[np.ndarray]:
    """Per half of :func:`halves`, the sorted ``theta3`` between which ``z`` is monotone, ends included."""
    _check(m)
    return [b.copy() for b in _breakpoints(m)]


@lru_cache(maxsize=1024)
def _breakpoints(m: Manipulator) -> tuple[np.ndarray, ...]:
    cand = [0.0, np.pi, *general_set(m).lines.tolist(), *_cusp_theta3(m).tolist()]
    cand += [2.0 * np.arctan(t) for t, _ in _real_roots(turning_polynomial(quartic_pieces(m)))]
    out = []
    for lo, hi, _ in halves(m):
        inside = [v for v in (lo + np.mod(c - lo, TWO_PI) for c in cand) if lo < v < hi]
        b = np.unique(np.array([lo, *inside, hi]))
        b.setflags(write=False)  # shared by the cache
        out.append(b)
    return tuple(out)


def monotone_pieces(m: Manipulator) -> list[tuple[int, float, float, float, float]]:
    """Pieces ``(branch, a, b, ha, hb)`` between consecutive :func:`breakpoints`.

    Raises
    ------
    ModelNotAvailable
        For ``sin alpha2 = 0``, a singular line whose image is a curve (not
        covered by the pieces yet), or a degenerate design (see
        :func:`cuspidal.singular.general_set.general_set`).
    RuntimeError
        If ``z`` is not monotone on a piece (a turning point was missed: the
        manipulator is very near a degenerate one).

    Examples
    --------
    >>> len(monotone_pieces(Manipulator(2, 1.5, 1, alpha3=1.1))) > 4
    True
    """
    _check(m)
    return list(_pieces(m))


@lru_cache(maxsize=1024)
def _pieces(m: Manipulator) -> tuple:
    out = []
    for k, bp in enumerate(_breakpoints(m)):
        _, hb = abs_z(m, bp, k)
        for i in range(len(bp) - 1):
            a, b = float(bp[i]), float(bp[i + 1])
            if b - a <= PIECE_MIN_LENGTH:
                continue
            hs = abs_z(m, np.linspace(a, b, OFFSET_MONOTONE_CHECKS + 2), k)[1]
            dh = np.diff(hs)
            tol = OFFSET_FOLD_VALUE_TOL * max(1.0, float(np.max(hs)))
            if np.any(dh > tol) and np.any(dh < -tol):
                raise RuntimeError(f"z is not monotone on a critical-curve piece of {m} (theta3 in "
                                   f"[{a:.6g}, {b:.6g}]): a turning point was missed")
            out.append((k, a, b, float(hb[i]), float(hb[i + 1])))
    return tuple(out)
