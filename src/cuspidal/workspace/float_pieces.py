"""The critical-value curves cut into pieces on which ``|z|`` is monotone.

The sweep of :mod:`cuspidal.workspace.regions` needs a piecewise description of the
upper half (``z >= 0``) of the critical-value curves: each F2 branch
``theta2 in [0, pi]`` is cut at the points where ``|z|`` may turn (``theta2 in
{0, pi/2, pi}``, the cusps, the points with ``A = 0``), so that every piece
(:class:`Piece`) meets a level ``|z| = c`` at most once.  This module gives
the pieces (:func:`monotone_pieces`), the ``rho`` where pieces meet levels
(:func:`level_crossings`) and the levels where two pieces cross
(:func:`swap_levels`).
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cuspidal.base.budgets import MAX_SWAP_PAIRS
from cuspidal.base.tolerances import (
    BRANCH_MATCH_TOL,
    CROSS_BISECTIONS,
    PIECE_MIN_LENGTH,
    SWAP_BISECTIONS,
)
from cuspidal.features.cusps import cusp_points
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.family import arc_point, f2_cos_theta2, f2_theta3
from cuspidal.workspace import general_pieces, offset_pieces

__all__ = ["Piece", "abs_z", "breakpoints", "monotone_pieces", "bisect_crossings", "level_crossings",
           "swap_levels"]


@dataclass(frozen=True)
class Piece:
    """A piece of an F2 branch's upper-half image on which ``|z|`` is monotone.

    ``theta2`` runs from ``a`` to ``b`` (``0 <= a < b <= pi``), ``|z|`` from
    ``za`` to ``zb``.
    """

    branch: int
    a: float
    b: float
    za: float
    zb: float

    @property
    def zlo(self) -> float:
        return min(self.za, self.zb)

    @property
    def zhi(self) -> float:
        return max(self.za, self.zb)


def abs_z(m: Manipulator, th2, branch, model: PieceModel | None = None):
    """``(rho, |z|)`` of the point of F2 branch ``branch`` at ``theta2 = th2``.

    With ``r3 != 0`` the pieces are parametrised by ``theta3`` instead
    (:func:`cuspidal.workspace.offset_pieces.abs_z`).
    """
    return _model(m, model).abs_z(m, th2, branch)


def _family_abs_z(m: Manipulator, th2, branch):
    """:func:`abs_z` for the paper's family ``r3 = 0``."""
    rho, z, _ = arc_point(m, th2, branch)
    return rho, np.abs(z)


def _on_branch(m: Manipulator, th2: float, th3: float, k: int) -> bool:
    """Whether ``(th2, th3)`` lies on F2 branch ``k`` (to ``BRANCH_MATCH_TOL``)."""
    return abs(np.angle(np.exp(1j * (f2_theta3(m, th2, k) - th3)))) < BRANCH_MATCH_TOL


def breakpoints(m: Manipulator) -> list[np.ndarray]:
    """theta2 in [0, pi] where |z| along each branch may turn (per branch).

    With ``r3 != 0``: ``theta3`` per arc (:func:`cuspidal.workspace.offset_pieces.breakpoints`).
    """
    return MODELS[model_of(m)].breakpoints(m)


def _family_breakpoints(m: Manipulator) -> list[np.ndarray]:
    """:func:`breakpoints` for the paper's family ``r3 = 0``."""
    out = [[0.0, np.pi / 2.0, np.pi], [0.0, np.pi / 2.0, np.pi]]
    # cusps
    cp = cusp_points(m)
    for th in cp.theta:
        th2, th3 = abs(th[1]), th[2]
        for k in (0, 1):
            if _on_branch(m, th2, th3, k):
                out[k].append(float(th2))
    # A = 0: theta3 = +-arccos(-d3/d4) on branch k (an F1 line crossing F2)
    if m.d4 > m.d3:
        a = np.arccos(-m.d3 / m.d4)
        for th3 in (a, -a):
            c2 = f2_cos_theta2(m, th3)
            if c2 is not None and abs(c2) <= 1.0:
                th2 = float(np.arccos(c2))
                for k in (0, 1):
                    if _on_branch(m, th2, th3, k):
                        out[k].append(th2)
    return [np.unique(np.clip(np.array(o), 0.0, np.pi)) for o in out]


def monotone_pieces(m: Manipulator, model: PieceModel | None = None) -> list[Piece]:
    """The pieces between consecutive :func:`breakpoints` of both branches.

    With ``r3 != 0``: the pieces of :func:`cuspidal.workspace.offset_pieces.monotone_pieces`
    (``branch`` is the arc's number, ``a, b`` are values of ``theta3``).
    """
    return _model(m, model).monotone_pieces(m)


def _offset_monotone_pieces(m: Manipulator) -> list[Piece]:
    """:func:`monotone_pieces` with an offset: those of :mod:`cuspidal.workspace.offset_pieces`."""
    return [Piece(*p) for p in offset_pieces.monotone_pieces(m)]


def _family_monotone_pieces(m: Manipulator) -> list[Piece]:
    """:func:`monotone_pieces` for the paper's family ``r3 = 0``."""
    pieces = []
    for k, bp in enumerate(breakpoints(m)):
        _, zb = abs_z(m, bp, k)
        for i in range(len(bp) - 1):
            if bp[i + 1] - bp[i] > PIECE_MIN_LENGTH:
                pieces.append(Piece(k, bp[i], bp[i + 1], float(zb[i]), float(zb[i + 1])))
    return pieces


def _height(m: Manipulator, branch: np.ndarray, model: PieceModel | None = None):
    """``(theta, buffers) -> |z|`` along the pieces of ``branch`` (an array), as :func:`abs_z` computes it.

    The predicate of the bisections: only ``|z|``, with the operations of
    :func:`cuspidal.singular.family.arc_point` (r3 = 0: ``|-A sin theta2|``,
    ``A = d3 + d4 cos theta3``, ``theta3`` of ``f2_theta3``, in place in the
    three buffers) or :func:`cuspidal.workspace.offset_pieces.section_height` (r3 != 0),
    so the values are those of :func:`abs_z` to the bit.
    """
    return _model(m, model).height(m, branch)


def _offset_height(m: Manipulator, branch: np.ndarray):
    """:func:`_height` with an offset: :func:`cuspidal.workspace.offset_pieces.section_height`."""
    return lambda th, x, y, w: offset_pieces.section_height(m, th)


def _family_height(m: Manipulator, branch: np.ndarray):
    """:func:`_height` for the paper's family ``r3 = 0`` (in place in the buffers)."""
    d3, d4, r2 = m.d3, m.d4, m.r2
    branch_pi = branch * np.pi  # the shift of f2_theta3

    def height(th2, x, y, w):
        np.cos(th2, out=w)  # c2
        np.arctan2(np.multiply(w, r2, out=y), np.add(np.multiply(w, d3, out=x), 1.0, out=x), out=x)
        np.add(x, branch_pi, out=x)  # theta3
        np.add(np.multiply(np.cos(x, out=x), d4, out=x), d3, out=x)  # A
        return np.abs(np.multiply(x, np.sin(th2, out=w), out=x), out=x)  # |A s2| = |-A s2|
    return height


def bisect_crossings(m: Manipulator, pieces: list[Piece], level,
                     model: PieceModel | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The parameter (``theta2``, or ``theta3`` with ``r3 != 0``) where each piece
    meets ``|z| = level``: a vectorized bisection of ``CROSS_BISECTIONS`` steps.

    Returns ``(theta, branch)`` (arrays, one entry per piece).
    """
    br = np.array([p.branch for p in pieces])
    lo = np.array([float(p.a) for p in pieces])
    hi = np.array([float(p.b) for p in pieces])
    inc = np.array([p.zb >= p.za for p in pieces])
    lev = np.array([float(v) for v in level]) if isinstance(level, list) else \
        np.asarray(level, dtype=float)
    height = _height(m, br, model)
    mid, x, y, w = (np.empty_like(lo) for _ in range(4))
    right = np.empty(lo.shape, dtype=bool)
    for _ in range(CROSS_BISECTIONS):  # mid = (lo + hi) / 2; go right where (|z| < level) == inc
        np.multiply(np.add(lo, hi, out=mid), 0.5, out=mid)
        np.equal(np.less(height(mid, x, y, w), lev, out=right), inc, out=right)
        np.copyto(lo, mid, where=right)
        np.copyto(hi, mid, where=np.logical_not(right, out=right))
    return 0.5 * (lo + hi), br


def level_crossings(m: Manipulator, pieces: list[Piece], level: np.ndarray,
                    model: PieceModel | None = None) -> np.ndarray:
    """rho where each piece meets |z| = level (vectorized bisection)."""
    if not pieces:
        return np.empty(0)
    return abs_z(m, *bisect_crossings(m, pieces, level, model), model)[0]


def swap_levels(m: Manipulator, ps: list[Piece], z_a: float, z_b: float,
                model: PieceModel | None = None) -> list[float]:
    """Levels in ``(z_a, z_b)`` where two of the pieces ``ps`` cross.

    Raises
    ------
    RuntimeError
        If more than ``MAX_SWAP_PAIRS`` pairs change order between the levels.
    """
    ra = level_crossings(m, ps, np.full(len(ps), z_a), model)
    rb = level_crossings(m, ps, np.full(len(ps), z_b), model)
    out = []
    pairs = [(i, j) for i in range(len(ps)) for j in range(i + 1, len(ps))
             if (ra[i] - ra[j]) * (rb[i] - rb[j]) < 0]
    if len(pairs) > MAX_SWAP_PAIRS:
        raise RuntimeError(f"{len(pairs)} pairs of critical-curve pieces of {m} change order in one "
                           f"slab (more than {MAX_SWAP_PAIRS}): the curves could not be ordered")
    if not pairs:
        return out
    # one vectorized bisection over every pair
    first = [ps[i] for i, _ in pairs]
    second = [ps[j] for _, j in pairs]
    sign0 = np.array([ra[i] - ra[j] for i, j in pairs])
    lo = np.full(len(pairs), z_a)
    hi = np.full(len(pairs), z_b)
    for _ in range(SWAP_BISECTIONS):
        mid = 0.5 * (lo + hi)
        rm = level_crossings(m, first + second, np.concatenate([mid, mid]), model)
        same = (rm[: len(pairs)] - rm[len(pairs):]) * sign0 > 0
        lo = np.where(same, mid, lo)
        hi = np.where(same, hi, mid)
    out += [float(v) for v in 0.5 * (lo + hi)]
    return out




def _model(m: Manipulator, model: PieceModel | None) -> PieceModel:
    """The piece model of ``m``, or ``model`` if given (the general model's on any manipulator)."""
    return MODELS[model_of(m)] if model is None else model


def _general_monotone_pieces(m: Manipulator) -> list[Piece]:
    """:func:`monotone_pieces` of a general 3R: :mod:`cuspidal.workspace.general_pieces`
    (``branch`` is a half of an arc, ``a, b`` are values of ``theta3``, the height
    is ``z - floor``)."""
    return [Piece(*p) for p in general_pieces.monotone_pieces(m)]


@dataclass(frozen=True)
class PieceModel:
    """What a model provides for the pieces of the critical curves on which ``|z|`` is
    monotone: the section point ``(rho, |z|)`` of a parameter on a branch, the
    breakpoints of each branch, the pieces, and ``|z|`` along pieces as the
    bisections compute it (the values of ``abs_z`` to the bit)."""

    abs_z: Callable
    breakpoints: Callable
    monotone_pieces: Callable
    height: Callable


#: The implementation of :class:`PieceModel` for each model of the library.
MODELS: dict[Model, PieceModel] = ModelTable("the pieces of the critical curves", {
    Model.FAMILY: PieceModel(
        _family_abs_z, _family_breakpoints, _family_monotone_pieces, _family_height
    ),
    Model.OFFSET: PieceModel(
        offset_pieces.abs_z, offset_pieces.breakpoints, _offset_monotone_pieces, _offset_height
    ),
    Model.GENERAL: PieceModel(
        general_pieces.abs_z, general_pieces.breakpoints, _general_monotone_pieces, general_pieces.height
    ),
})
