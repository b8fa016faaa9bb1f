"""Cusps with an offset ``r3 != 0``: the admissible roots of the sextic in the chart ``psi = theta2 - phi(theta3)``.

:func:`cuspidal.features.cusps.count_cusps` and :func:`cuspidal.features.cusps.cusp_points`
dispatch here where ``r3 != 0`` (the derivation is in the module docstring of
:mod:`cuspidal.features.cusps`): the same sextic, counted on the set ``H(t) > 0`` of
:func:`cuspidal.features.sextic.cusp_admissibility`.
"""
from __future__ import annotations

import numpy as np

from cuspidal.base.numerics import batch_roots, sign_variations, sturm_chain
from cuspidal.base.tolerances import CUSP_LEAD_ZERO_TOL, CUSP_REAL_ROOT_TOL
from cuspidal.features.sextic import (
    CuspPoints,
    _polish_sextic,
    _section,
    _sextic_roots,
    cusp_admissibility,
    cusp_sextic,
)
from cuspidal.model.kinematics import Manipulator, fk


def _offset_singular_data(d3, d4, r2, r3, th3):
    """``A, B, W, phi, g`` on the singular set at ``theta3`` (offset chart).

    ``cos psi = g = -A s3 / (W D)``, ``theta2 = psi + phi``, ``phi =
    atan2(r3, A)``; broadcasting ``(...)`` parameters against ``(..., k)``
    angles.
    """
    s3, c3 = np.sin(th3), np.cos(th3)
    A = d3[..., None] + d4[..., None] * c3
    B = r2[..., None] + d4[..., None] * s3
    r3 = r3[..., None]
    W = np.sqrt(A * A + r3 * r3)
    D = d3[..., None] * s3 - r2[..., None] * c3
    with np.errstate(divide="ignore", invalid="ignore"):
        g = -A * s3 / (W * D)
    return A, B, W, np.arctan2(r3, A), g


def _cusp_candidates_r3(d3, d4, r2, r3, imag_tol: float = CUSP_REAL_ROOT_TOL):
    """Real roots of ``S`` with their offset-chart data and admissibility."""
    d3, d4, r2, r3 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2, r3)))
    t, real = _sextic_roots(d3, d4, r2, imag_tol)
    th3 = 2.0 * np.arctan(t)
    A, B, W, phi, g = _offset_singular_data(d3, d4, r2, r3, th3)
    with np.errstate(invalid="ignore", over="ignore"):  # g = inf: not admissible
        rho2 = (1.0 + W * g) ** 2 + B * B
        ok = real & np.isfinite(g) & (np.abs(g) < 1.0) & (rho2 > 0.0)
    return t, th3, g, phi, ok


def _count_cusps_flat_r3(d3: np.ndarray, d4: np.ndarray, r2: np.ndarray,
                         r3: np.ndarray) -> np.ndarray:
    """:func:`~cuspidal.features.cusps.count_cusps` on validated 1-d arrays with ``r3 != 0``."""
    with np.errstate(all="ignore"):  # ill-conditioned rows are redone below
        chain, ok = sturm_chain(cusp_sextic(d3, d4, r2))
    h = cusp_admissibility(d3, d4, r2, r3)
    h = h / np.max(np.abs(h), axis=-1, keepdims=True)
    # the leading coefficient r2^2 ((d3 - d4)^2 + r3^2) can underflow (d3 = d4
    # and a tiny r3): H has a root near t = inf; such rows are redone below
    tiny = np.abs(h[:, 0]) <= CUSP_LEAD_ZERO_TOL
    h[tiny, 0] = 1.0
    roots = batch_roots(h)
    real = np.abs(roots.imag) <= CUSP_REAL_ROOT_TOL * (1.0 + np.abs(roots))
    b = np.sort(np.where(real, roots.real, np.inf), axis=-1)  # real roots first, padded
    nreal = real.sum(axis=-1)
    inf = np.full((len(d3), 1), np.inf)
    ends = np.concatenate([-inf, b, inf], axis=-1)  # e_0 = -inf, the roots, +inf padding
    with np.errstate(all="ignore"):
        v = sign_variations(chain, ends[:, :10]).T  # the ten ends in one pass
    # H > 0 on (-inf, e_1] (even degree, leading coefficient > 0) and its sign
    # alternates at each real root: the admissible intervals are
    # (e_j, e_{j+1}] for even j; past the last root both ends are +inf (no
    # roots counted).  An odd number of real roots found (a near-double pair
    # split by the tolerance) is redone below.
    n = sum(v[j] - v[j + 1] for j in range(0, 9, 2))
    out = 2 * n
    bad = ~ok | (nreal % 2 == 1) | tiny
    if np.any(bad):
        *_, adm = _cusp_candidates_r3(d3[bad], d4[bad], r2[bad], r3[bad])
        out[bad] = 2 * adm.sum(axis=-1)
    return out


def _cusp_points_r3(m: Manipulator) -> CuspPoints:
    """:func:`~cuspidal.features.cusps.cusp_points` for ``r3 != 0``."""
    t, th3, g, phi, ok = _cusp_candidates_r3(m.d3, m.d4, m.r2, m.r3)
    thetas = []
    d3, d4, r2, r3 = (np.array([v]) for v in m.params4)
    sextic = cusp_sextic(m.d3, m.d4, m.r2)
    for ti in t[ok]:
        ti = _polish_sextic(sextic, ti)
        th3i = 2.0 * np.arctan(ti)
        _, _, _, phi_i, g_i = _offset_singular_data(d3, d4, r2, r3, np.array([th3i]))
        psi = float(np.arccos(np.clip(g_i.item(), -1.0, 1.0)))
        for sgn in (1.0, -1.0):
            thetas.append((0.0, phi_i.item() + sgn * psi, th3i))
    theta = np.array(thetas, dtype=float).reshape(-1, 3)
    pts = _section(fk(m, theta)) if len(theta) else np.empty((0, 2))
    order = np.lexsort((pts[:, 0], pts[:, 1])) if len(pts) else np.empty(0, int)
    return CuspPoints(pts[order], theta[order])
