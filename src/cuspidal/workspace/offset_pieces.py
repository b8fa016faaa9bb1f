"""The critical curves of a manipulator with an offset ``r3 != 0``, cut into
pieces of monotone height.

With ``r3 != 0`` the singular set of the torus is, in the chart
``psi = theta2 - phi(theta3)`` (``phi = atan2(r3, A)``), the graph
``cos psi = g(theta3) = -A s3 / (W D)`` over the ``theta3``-intervals where
``|g| <= 1`` (``A = d3 + d4 c3``, ``B = r2 + d4 s3``, ``D = d3 s3 - r2 c3``,
``W^2 = A^2 + r3^2``).  The upper half of the section (``z >= 0``) is the
branch ``psi = -arccos g``, and there (``W g = -A s3 / D``)::

    rho^2 = (1 - A s3 / D)^2 + B^2,     z^2 = F / D^2,
    F(theta3) = (A^2 + r3^2) D^2 - A^2 s3^2,

so the upper half of the critical curves is the curve ``theta3 -> (rho, z)``
over the *arcs* where ``F >= 0`` (:func:`cuspidal.singular.offset.singular_arcs`; their
ends, the folds ``F = 0``, lie on ``z = 0``).  Both depend on ``r3^2`` only.
``|z|`` is monotone between the breakpoints of
:func:`cuspidal.singular.offset.arc_breakpoints` (exact roots; the cusps are among
them), which cut the arcs into the pieces the sweep of
:mod:`cuspidal.workspace.regions` needs; where two pieces cross (the nodes) is
:mod:`cuspidal.workspace.offset_crossings`.

:func:`fold_gap` measures how near two folds are to merging (the singular
curves about to touch), in parameter space: the critical points of ``F`` are found as the roots
on the unit circle of the polynomial in ``w = exp(i theta3)`` whose
coefficients are the exact discrete Fourier coefficients of ``F'``
(:func:`trig_roots`).

Pieces are returned as plain tuples ``(arc, a, b, za, zb)`` (``theta3`` runs
from ``a`` to ``b``, unwrapped, ``a < b``); :mod:`cuspidal.workspace.float_pieces`
wraps them into its ``Piece``.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.tolerances import (
    OFFSET_FOLD_VALUE_TOL,
    OFFSET_MONOTONE_CHECKS,
    OFFSET_UNIT_CIRCLE_TOL,
    PIECE_MIN_LENGTH,
    POLISH_ITERATIONS,
)
from cuspidal.model.kinematics import Manipulator, check_manipulator
from cuspidal.singular.offset import arc_breakpoints
from cuspidal.singular.offset_arcs import singular_arcs

__all__ = [
    "section_point",
    "section_height",
    "abs_z",
    "fold_function",
    "trig_roots",
    "arcs",
    "breakpoints",
    "monotone_pieces",
    "fold_gap",
    "fold_merge_normal",
    "require_offset",
]

#: Samples of one period for the discrete Fourier coefficients (exact for the
#: degrees 4 and 5 of ``F`` and ``N``, any number > 2 * 5 would do).
_FFT_SAMPLES = 32


def require_offset(m: Manipulator) -> None:
    """Raise ``ValueError`` unless ``m`` is a valid manipulator with ``r3 != 0``."""
    check_manipulator(m)
    if m.r3 == 0.0:
        raise ValueError("r3 must be != 0 here (the offset's critical curves); r3 = 0 is "
                         "cuspidal.workspace.float_pieces")


def _parts(m: Manipulator, th3):
    t = np.asarray(th3, dtype=float)
    c3, s3 = np.cos(t), np.sin(t)
    A = m.d3 + m.d4 * c3
    B = m.r2 + m.d4 * s3
    D = m.d3 * s3 - m.r2 * c3
    return c3, s3, A, B, D


def fold_function(m: Manipulator, th3: ArrayLike) -> np.ndarray:
    """``F(theta3) = (A^2 + r3^2) D^2 - A^2 s3^2``: ``>= 0`` where ``|g| <= 1``.

    The singular set has points above ``theta3`` iff ``F >= 0``; its zeros
    are the folds of the singular curves (``psi = 0`` or ``pi``, ``z = 0``).
    """
    _, s3, A, _, D = _parts(m, th3)
    return _fold(m, s3, A, D)


def _fold(m: Manipulator, s3, A, D):
    """``F = (A^2 + r3^2) D^2 - A^2 s3^2`` from the parts (the one place it is typed;
    the in-place bisection of :mod:`cuspidal.workspace.offset_crossings` performs
    the same operations without temporaries)."""
    A2, D2 = A * A, D * D
    return (A2 + m.r3 * m.r3) * D2 - A2 * s3 * s3


def section_point(m: Manipulator, th3: ArrayLike):
    """``(rho, z)`` of the upper-half critical point above ``theta3`` (``z >= 0``).

    Meaningful on the arcs (``F >= 0``); ``z`` is clamped to 0 outside.
    """
    _, s3, A, B, D = _parts(m, th3)
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.hypot(1.0 - A * s3 / D, B)
        z = _height(m, s3, A, D)
    return rho, z


def _height(m: Manipulator, s3, A, D):
    """``z = sqrt(F) / |D|`` of :func:`section_point` (``F`` clamped at 0)."""
    return np.sqrt(np.maximum(_fold(m, s3, A, D), 0.0)) / np.abs(D)


def section_height(m: Manipulator, th3: ArrayLike) -> np.ndarray:
    """The ``z`` of :func:`section_point` alone (the same operations, to the bit)."""
    t = np.asarray(th3, dtype=float)
    c3, s3 = np.cos(t), np.sin(t)
    with np.errstate(divide="ignore", invalid="ignore"):
        return _height(m, s3, m.d3 + m.d4 * c3, m.d3 * s3 - m.r2 * c3)


def abs_z(m: Manipulator, th3: ArrayLike, branch=0):
    """:func:`section_point` with the signature of :func:`cuspidal.workspace.float_pieces.abs_z`
    (``branch``, the arc's number, does not enter)."""
    return section_point(m, th3)


def _fourier(fn, m: Manipulator) -> np.ndarray:
    th = 2.0 * np.pi * np.arange(_FFT_SAMPLES) / _FFT_SAMPLES
    return np.fft.fft(fn(m, th)) / _FFT_SAMPLES


def trig_roots(fn, m: Manipulator, degree: int) -> np.ndarray:
    """The real zeros in ``[-pi, pi)`` of the trigonometric polynomial ``fn(m, .)``.

    ``fn`` has degree ``degree`` in ``(cos, sin)``; its Fourier coefficients
    ``c_k`` (``|k| <= degree``) are read from :data:`_FFT_SAMPLES` samples,
    the zeros are the roots ``w`` of ``sum c_k w^(k + degree)`` within
    :data:`~cuspidal.base.tolerances.OFFSET_UNIT_CIRCLE_TOL` of the unit circle
    (a near-double real zero may be a close complex pair: kept), polished by
    Newton's method on ``fn`` (the polished value is kept only if it moved
    less than the root's distance to its neighbours).  Sorted.
    """
    c = _fourier(fn, m)
    k = np.arange(-degree, degree + 1)
    coeffs = c[k % _FFT_SAMPLES]
    poly = coeffs[::-1]  # highest power (k = degree) first
    scale = np.max(np.abs(poly))
    if scale == 0.0:
        return np.empty(0)
    nz = np.flatnonzero(np.abs(poly) > 1e-15 * scale)
    poly = poly[nz[0]: nz[-1] + 1]
    w = np.roots(poly) if len(poly) > 1 else np.empty(0, complex)
    near = np.abs(np.abs(w) - 1.0) <= OFFSET_UNIT_CIRCLE_TOL
    th = np.angle(w[near])
    for _ in range(POLISH_ITERATIONS):
        e = np.exp(1j * np.outer(th, k))
        f = np.real(e @ coeffs)
        df = np.real(e @ (1j * k * coeffs))
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(np.abs(df) > 0, f / df, 0.0)
        step = np.clip(step, -1e-3, 1e-3)  # a near-double zero: do not jump away
        th = th - step
    th = np.angle(np.exp(1j * th))
    return np.sort(th)


def arcs(m: Manipulator) -> list[tuple[float, float]]:
    """The ``theta3``-intervals ``(lo, hi)`` of the arcs (:func:`cuspidal.singular.offset.singular_arcs`).

    Each is the upper half of one critical curve, from a fold to the next one
    (both on ``z = 0``), ``hi`` unwrapped (it may exceed ``pi``).

    Raises
    ------
    ValueError
        If ``r3 == 0`` (see :mod:`cuspidal.workspace.float_pieces`), or on the
        degenerate family ``d4^2 = d3^2 + r2^2`` without folds.
    """
    require_offset(m)
    return [(a.lo, a.hi) for a in singular_arcs(m)]


def fold_gap(m: Manipulator) -> float:
    """Normalised distance to the nearest manipulator where two folds merge.

    Two folds merge (the singular curves touch: the aspects and the topology
    of the critical curves change) where ``F`` has a double zero, i.e. at a
    critical point ``theta*`` of ``F`` (``F' = 0``) with ``F(theta*) = 0``.
    To first order in the parameters ``(d3, d4, r2, r3)`` (``theta*`` moves,
    but ``F' = 0`` there) the distance to that surface is ``|F(theta*)| /
    |grad F(theta*)|``, the gradient taken in the parameters; the smallest over
    the critical points is returned, comparable with
    :data:`~cuspidal.base.tolerances.DEGENERACY_TOL` as the distances of
    :mod:`cuspidal.singular.surfaces` are.  ``inf`` when ``F`` has no critical point.
    """
    return fold_merge_normal(m)[0]


def fold_merge_normal(m: Manipulator) -> tuple[float, np.ndarray | None]:
    """:func:`fold_gap` and the unit normal of the fold-merge surface there.

    Returns ``(gap, n)``: ``n`` is the unit gradient of ``F(theta*)`` in the
    parameters ``(d3, d4, r2, r3)`` at the critical point ``theta*`` of
    :func:`fold_gap` (so ``F(theta*)`` grows along ``n``, to first order), or
    None when ``F`` has no critical point (``gap = inf``).
    """
    require_offset(m)
    crit = trig_roots(_fold_derivative, m, 4)
    if len(crit) == 0:
        return float("inf"), None
    c3, s3, A, _, D = _parts(m, crit)
    W2 = A * A + m.r3 * m.r3
    F = _fold(m, s3, A, D)
    grad = np.stack([
        2 * A * D * D + 2 * W2 * D * s3 - 2 * A * s3 * s3,   # d/d d3
        2 * A * c3 * D * D - 2 * A * c3 * s3 * s3,           # d/d d4
        -2 * W2 * D * c3,                                    # d/d r2
        2 * m.r3 * D * D,                                    # d/d r3
    ])
    norm = np.linalg.norm(grad, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        dist = np.where(norm > 0, np.abs(F) / norm, np.inf)
    k = int(np.argmin(dist))
    if not np.isfinite(dist[k]):
        return float("inf"), None
    return float(dist[k]), grad[:, k] / norm[k]


def _fold_derivative(m: Manipulator, th3):
    c3, s3, A, _, D = _parts(m, th3)
    dA = -m.d4 * s3
    dD = m.d3 * c3 + m.r2 * s3
    W2 = A * A + m.r3 * m.r3
    return 2 * A * dA * D * D + 2 * W2 * D * dD - 2 * A * dA * s3 * s3 - 2 * A * A * s3 * c3


def breakpoints(m: Manipulator) -> list[np.ndarray]:
    """Per arc of :func:`arcs`, the sorted ``theta3`` where ``|z|`` may turn, ends included
    (:func:`cuspidal.singular.offset.arc_breakpoints`: exact roots)."""
    require_offset(m)
    return arc_breakpoints(m)


def monotone_pieces(m: Manipulator) -> list[tuple[int, float, float, float, float]]:
    """Pieces ``(arc, a, b, za, zb)`` between consecutive :func:`breakpoints`.

    Checks that ``|z|`` is monotone on every piece at
    :data:`~cuspidal.base.tolerances.OFFSET_MONOTONE_CHECKS` interior points.

    Raises
    ------
    ValueError
        If ``r3 == 0``.
    RuntimeError
        If ``|z|`` is not monotone on a piece (a turning point of the height
        was missed: the manipulator is very near a degenerate one).
    """
    require_offset(m)
    return list(_cached_pieces(m))


@lru_cache(maxsize=1024)
def _cached_pieces(m: Manipulator) -> tuple:
    out = []
    for k, bp in enumerate(breakpoints(m)):
        _, zb = section_point(m, bp)
        zb[0] = zb[-1] = 0.0  # the ends are folds, on z = 0 exactly (sqrt(F) makes 1e-7 of rounding)
        for i in range(len(bp) - 1):
            a, b = float(bp[i]), float(bp[i + 1])
            if b - a <= PIECE_MIN_LENGTH:
                continue
            ts = np.linspace(a, b, OFFSET_MONOTONE_CHECKS + 2)
            zs = section_point(m, ts)[1]
            dz = np.diff(zs)
            tol = OFFSET_FOLD_VALUE_TOL * max(1.0, float(np.max(zs)))
            if np.any(dz > tol) and np.any(dz < -tol):
                raise RuntimeError(f"|z| is not monotone on a critical-curve piece of {m} "
                                   f"(theta3 in [{a:.6g}, {b:.6g}]): a turning point was missed")
            out.append((k, a, b, float(zb[i]), float(zb[i + 1])))
    return tuple(out)
