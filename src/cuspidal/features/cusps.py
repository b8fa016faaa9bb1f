"""Cusp points of the critical-value curves: the sextic, their count, their points.

A cusp is a point of the workspace with a triple root of the IK quartic (4)
(paper, Section 3).  ``P(t)`` is linear in ``Z = z^2``, and the ``R^2`` term of
``m0`` carries the same power of ``t`` as ``Z``; so
``E1 = (1 + t^2) P' - 4 t P`` and ``E2 = (1 + t^2)^2 P'' - (4 + 12 t^2) P`` are
free of ``Z`` and linear in ``R``.  Their resultant in ``R`` is
``16 d4^2 (1 + t^2) S(t)`` with the sextic (see :func:`cusp_sextic`)::

    S(t) = r2 (d4 (r2^2 + 1) - d3) t^6 + 6 d3 d4 r2^2 t^5
         + (12 d3^2 d4 r2 - 3 d3 r2 - 3 d4 r2^3 - 3 d4 r2) t^4
         + (8 d3^3 d4 - 12 d3 d4 r2^2 - 8 d3 d4) t^3
         + (-12 d3^2 d4 r2 - 3 d3 r2 + 3 d4 r2^3 + 3 d4 r2) t^2
         + 6 d3 d4 r2^2 t - r2 (d3 + d4 r2^2 + d4)

whose coefficients depend on ``(d3, d4, r2)`` only.  A real root ``t`` is a
cusp when it lies on the singular curve with ``|cos theta2| < 1`` (so
``z^2 > 0``) and ``rho^2 > 0``; it gives two cusps ``(rho, +-z)`` of the
section.  Along the critical curve parametrised by ``t``, ``dR/dt`` is
proportional to ``S(t)``.

With an offset ``r3 != 0`` (the paper's future work) ``r3`` enters ``P`` only
through ``L + r3^2``, and ``P(t; R + r3^2, Z + r3^2; r3) = P(t; R, Z; 0)``:
the offset translates the ``(R, Z)`` picture.  ``E1, E2`` and their resultant
are unchanged, so **the cusp polynomial is the same sextic** ``S(t)`` for
every ``r3`` (verified in :func:`cuspidal.model.symbolic_offset.cusp_polynomial_r3`); only
the admissibility changes.  In the chart ``psi = theta2 - phi(theta3)`` of
:mod:`cuspidal.model.kinematics` the singular set is ``cos psi = g(theta3) = -A s3 /
(W D)`` (``W^2 = A^2 + r3^2``, ``D = d3 s3 - r2 c3``) and a root is a cusp when
``|g| < 1``, i.e. when the polynomial of degree 8 (see
:func:`cusp_admissibility`)::

    H(t) = (1 + t^2)^4 (W^2 D^2 - A^2 s3^2)
         = a(t)^2 q1(t) q2(t) + r3^2 Dt(t)^2 (1 + t^2)^2 > 0

with ``a = (1 + t^2) A``, ``Dt = (1 + t^2) D`` and ``q1, q2`` of
:func:`_admissible_bounds` (``H`` is ``(1 + t^2)^4 (Z + r3^2)`` of the r3 = 0
critical curve, ``Z`` continued to negative values).  The admissible set grows
with ``r3^2``: the number of cusps never decreases with ``|r3|`` and depends on
``r3^2`` only.
The nodes are in :mod:`cuspidal.features.nodes`.
"""
from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from cuspidal.base.budgets import COUNT_CHUNK
from cuspidal.base.numerics import sign_variations, sturm_chain
from cuspidal.base.tolerances import CUSP_REAL_ROOT_TOL
from cuspidal.base.validation import check_supported, positive_array, real_array
from cuspidal.features.general_cusps import general_cusp_points
from cuspidal.features.offset_cusps import _count_cusps_flat_r3, _cusp_points_r3
from cuspidal.features.sextic import (
    CuspPoints,
    _polish_sextic,
    _section,
    _sextic_roots,
    cusp_sextic,
)
from cuspidal.model.choice import Model, ModelTable, model_of
from cuspidal.model.kinematics import Manipulator, check_manipulator, fk

__all__ = ["count_cusps", "cusp_points"]


def _cusp_candidates(d3, d4, r2, imag_tol: float = CUSP_REAL_ROOT_TOL):
    """Real roots of ``S`` and their admissibility data, vectorized."""
    d3, d4, r2 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2)))
    # on lead_S one root is t = inf (theta3 = pi): see sextic._sextic_roots
    t, real = _sextic_roots(d3, d4, r2, imag_tol)
    th3 = 2.0 * np.arctan(t)
    s3, c3 = np.sin(th3), np.cos(th3)
    D = d3[..., None] * s3 - r2[..., None] * c3
    with np.errstate(divide="ignore", invalid="ignore"):
        c2 = -s3 / D
    A = d3[..., None] + d4[..., None] * c3
    B = r2[..., None] + d4[..., None] * s3
    with np.errstate(invalid="ignore", over="ignore"):  # c2 = inf: not admissible
        Z = A * A * (1.0 - c2 * c2)
        rho2 = (1.0 + A * c2) ** 2 + B * B
        ok = real & np.isfinite(c2) & (np.abs(c2) < 1.0) & (Z > 0.0) & (rho2 > 0.0)
    return t, th3, c2, A, B, ok


def _admissible_bounds(d3, d4, r2):
    """Ends of the admissible ``t`` intervals, where ``|cos theta2| < 1``.

    ``|c2| < 1`` on the curve ``c2 = -s3 / D`` iff ``q1 q2 > 0`` with
    ``q1 = r2 t^2 + 2 (d3 - 1) t - r2`` and ``q2 = r2 t^2 + 2 (d3 + 1) t - r2``
    (``(D - s3)(D + s3)`` times ``(1 + t^2)^2``).  Their roots are ordered
    ``a2 < a1 < 0 < b2 < b1``, and the admissible set is
    ``(-inf, a2) U (a1, b2) U (b1, inf)``: the first and last pieces join
    through ``t = inf`` into the arc of the F2 curve around ``theta3 = pi``.
    """
    s1 = np.sqrt((d3 - 1.0) ** 2 + r2 * r2)
    s2 = np.sqrt((d3 + 1.0) ** 2 + r2 * r2)
    # roots written without cancellation: the product of the roots is -1
    a1 = -((d3 - 1.0) + s1) / r2
    b2 = r2 / ((d3 + 1.0) + s2)
    a2 = -((d3 + 1.0) + s2) / r2
    with np.errstate(divide="ignore"):
        b1 = np.where((d3 - 1.0) + s1 > 0, -1.0 / np.where(a1 == 0, 1.0, a1), np.inf)
    return a2, a1, b2, b1


def count_cusps(d3: ArrayLike, d4: ArrayLike, r2: ArrayLike, r3: ArrayLike = 0.0) -> np.ndarray:
    """Number of cusp points in the section ``(rho >= 0, z)``, vectorized.

    Twice the number of real roots of the sextic :func:`cusp_sextic` in the
    admissible intervals (``|cos theta2| < 1``, see
    :func:`_admissible_bounds`), counted exactly by Sturm sequences; rows
    whose Sturm chain is ill conditioned (parameters near a surface where the
    count changes) fall back on the eigenvalues of the companion matrix.

    Parameters
    ----------
    d3, d4, r2 : array_like
        Broadcastable arrays of manipulator parameters (lengths over ``d2``).
    r3 : array_like, optional
        The offset (any finite real, broadcastable; default 0, the paper's
        family).  Where ``r3 != 0`` the same sextic is counted on the set
        ``H(t) > 0`` of :func:`cusp_admissibility`, split at the real roots
        of ``H`` (companion eigenvalues; ``H > 0`` beyond its extreme roots,
        its sign alternating at each one); the count depends on ``r3^2``
        only.

    Returns
    -------
    ndarray of int
        Shape ``np.broadcast(d3, d4, r2, r3).shape``.

    Raises
    ------
    TypeError
        If a parameter holds non-real values.
    ValueError
        If ``r3`` holds NaN or an infinity (the message names ``r3``), or a
        length is not finite and > 0, or outside the supported range
        ``[SUPPORTED_MIN, SUPPORTED_MAX]`` of :mod:`cuspidal.base.validation` (the
        message names the parameter, the index of the first bad entry and
        the range), or the parameters do not broadcast.

    Notes
    -----
    Long arrays are processed in chunks of :data:`cuspidal.base.budgets.COUNT_CHUNK`
    entries, so memory stays bounded (about 100 MB for 10^6 entries).

    Examples
    --------
    The manipulator of the paper's Figure 1 has four cusps; Table 4 (a) none:

    >>> count_cusps([2.0, 0.21], [1.5, 0.05], [1.0, 0.1]).tolist()
    [4, 0]

    An offset ``r3`` never removes cusps; a large one can add some:

    >>> count_cusps(2.0, 1.5, 1.0, r3=[0.0, 0.3, -0.3]).tolist()
    [4, 4, 4]
    """
    d3, d4, r2 = (positive_array(n, v) for n, v in (("d3", d3), ("d4", d4), ("r2", r2)))
    r3 = real_array("r3", r3, "finite real numbers (signed offsets divided by d2; 0 is the "
                    "paper's family)")
    try:
        d3, d4, r2, r3 = np.broadcast_arrays(d3, d4, r2, r3)
    except ValueError as exc:
        raise ValueError(f"d3, d4, r2, r3 must broadcast; got shapes {d3.shape}, {d4.shape}, "
                         f"{r2.shape}, {r3.shape}") from exc
    for name, v in (("d3", d3), ("d4", d4), ("r2", r2)):
        check_supported(name, v)
    shape = d3.shape
    d3, d4, r2, r3 = d3.ravel(), d4.ravel(), r2.ravel(), r3.ravel()
    out = np.empty(d3.shape, dtype=int)
    for lo in range(0, len(out), COUNT_CHUNK):  # bounded memory for long arrays
        sl = slice(lo, lo + COUNT_CHUNK)
        off = r3[sl] != 0.0
        if not np.any(off):  # the paper's family: the unchanged code path
            out[sl] = _count_cusps_flat(d3[sl], d4[sl], r2[sl])
            continue
        part = np.empty(len(off), dtype=int)
        if not np.all(off):
            part[~off] = _count_cusps_flat(d3[sl][~off], d4[sl][~off], r2[sl][~off])
        part[off] = _count_cusps_flat_r3(d3[sl][off], d4[sl][off], r2[sl][off], r3[sl][off])
        out[sl] = part
    return out.reshape(shape)


def _count_cusps_flat(d3: np.ndarray, d4: np.ndarray, r2: np.ndarray) -> np.ndarray:
    """:func:`count_cusps` on validated 1-d arrays of one chunk."""
    with np.errstate(all="ignore"):  # ill-conditioned rows are redone below
        chain, ok = sturm_chain(cusp_sextic(d3, d4, r2))
    a2, a1, b2, b1 = _admissible_bounds(d3, d4, r2)
    inf = np.full_like(d3, np.inf)
    with np.errstate(all="ignore"):  # the six ends in one pass
        v = sign_variations(chain, np.stack([-inf, a2, a1, b2, b1, inf], axis=-1))
    n = v[:, 0] - v[:, 1] + v[:, 2] - v[:, 3] + v[:, 4] - v[:, 5]
    out = 2 * n
    if np.any(~ok):
        *_, adm = _cusp_candidates(d3[~ok], d4[~ok], r2[~ok])
        out[~ok] = 2 * adm.sum(axis=-1)
    return out


def cusp_points(m: Manipulator) -> CuspPoints:
    """The cusp points of ``m`` in the section, with their configurations.

    Each real admissible root of the sextic, polished by Newton's method,
    gives two cusps ``(rho, +-z)``.

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    CuspPoints
        ``points`` (n, 2) and one configuration per cusp, ``theta`` (n, 3).

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator.

    Examples
    --------
    >>> from cuspidal import Manipulator
    >>> cp = cusp_points(Manipulator(2, 1.5, 1))    # paper, Figure 1
    >>> len(cp)
    4

    With an offset ``r3 != 0`` the configurations are ``theta3 = 2 atan t``,
    ``theta2 = phi(theta3) +- arccos g(theta3)`` (module docstring).
    """
    check_manipulator(m)
    return _cached_cusp_points(m)


@lru_cache(maxsize=1024)
def _cached_cusp_points(m: Manipulator) -> CuspPoints:
    """:func:`cusp_points`, computed once per manipulator (read-only arrays):
    the sweep, its pieces and the degeneracy all need them."""
    cp = CUSP_POINTS[model_of(m)](m)
    cp.points.setflags(write=False)
    cp.theta.setflags(write=False)
    return cp


def _cusp_points_r0(m: Manipulator) -> CuspPoints:
    """:func:`cusp_points` for ``r3 = 0``."""
    t, th3, c2, A, B, ok = _cusp_candidates(m.d3, m.d4, m.r2)
    thetas = []
    sextic = cusp_sextic(m.d3, m.d4, m.r2)
    for ti in t[ok]:
        ti = _polish_sextic(sextic, ti)
        th3i = 2.0 * np.arctan(ti)
        s3, c3 = np.sin(th3i), np.cos(th3i)
        c2i = -s3 / (m.d3 * s3 - m.r2 * c3)
        th2 = np.arccos(np.clip(c2i, -1.0, 1.0))
        for sgn in (1.0, -1.0):
            thetas.append((0.0, sgn * th2, th3i))
    theta = np.array(thetas, dtype=float).reshape(-1, 3)
    pts = _section(fk(m, theta)) if len(theta) else np.empty((0, 2))
    order = np.lexsort((pts[:, 0], pts[:, 1])) if len(pts) else np.empty(0, int)
    return CuspPoints(pts[order], theta[order])


#: The cusp points of a manipulator, for each model of the library: the real
#: roots of the sextic admissible in the model's chart.
CUSP_POINTS: dict[Model, Callable[[Manipulator], CuspPoints]] = ModelTable("the cusp points", {
    Model.FAMILY: _cusp_points_r0,
    Model.OFFSET: _cusp_points_r3,
    Model.GENERAL: general_cusp_points,
})
