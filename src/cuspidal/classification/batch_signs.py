"""The certified sign conditions of :func:`cuspidal.classify_many` (module :mod:`cuspidal.classification.batch`).

The polynomials of the catalogue (:mod:`cuspidal.singular.surfaces`) that decide the
classification, evaluated for a block of points by one matrix product over
their monomials, with the sums of the absolute values of their terms (a bound
on the rounding error of any evaluation, the arguments being positive); the
points within a distance of the surfaces of degeneracy (or of the surfaces
where the region sweep of ``classify`` departs from the domains), or at
large ratios of the lengths, are marked to be handed to ``classify``.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp

from cuspidal.base.tolerances import (
    BATCH_DEGENERACY_FACTOR,
    BATCH_RATIO_MAX,
    BATCH_REGION_BAND,
    BATCH_REGION_RATIO,
    BATCH_ROUND_TOL,
)
from cuspidal.classification.degeneracy import _DEGENERACY, DEGENERACY_TOL
from cuspidal.model.symbolic_family import SYM
from cuspidal.singular import surfaces

__all__ = ["REGION_SURFACES", "signs"]

#: The surfaces near which the region sweep of ``classify`` reports more regions than
#: its domain has (see :data:`~cuspidal.base.tolerances.BATCH_REGION_BAND`).
REGION_SURFACES = ("cusp_on_z0_minus", "cusp_on_z0_plus", "disc_S")


@lru_cache(maxsize=None)
def _design():
    """The monomials of the catalogue polynomials used here and their coefficient rows.

    Returns ``(exponents, value_rows, euler_rows, degrees, names)``:
    ``exponents``, an ``(m, 3)`` int array of the monomials ``d3^a d4^b r2^c``;
    ``value_rows``, ``(14, m)``: applied to the monomials (one matrix product)
    they give ``p`` and the sum of the absolute values of its terms (the
    arguments are positive: a bound on the rounding) for each surface of
    degeneracy, then for ``nodes_on_z0``; ``euler_rows``, ``(36, m)``: for each
    surface of degeneracy ``x_i dp/dx_i`` (``x = (d3, d4, r2)``) and the sums of
    the absolute values of their terms; ``degrees``, ``(6, 3)``: the degree of
    each surface in each variable (``|dp/dx_i| <= deg_i sum|terms| / x_i``);
    ``names``, the surfaces of degeneracy in order.
    """
    gens = (SYM.d3, SYM.d4, SYM.r2)
    values, euler, degrees, names = [], [], [], []
    for e in [s.polynomial for s in _DEGENERACY] + [surfaces.surface("nodes_on_z0").polynomial]:
        terms = dict(sp.Poly(e, *gens).terms())
        values += [terms, {k: abs(c) for k, c in terms.items()}]
        euler += [{k: c * k[i] for k, c in terms.items()} for i in range(3)]
        euler += [{k: abs(c) * k[i] for k, c in terms.items()} for i in range(3)]
        degrees.append([max(k[i] for k in terms) for i in range(3)])
    names = tuple(s.name for s in _DEGENERACY)
    exps = sorted({k for r in values for k in r})
    col = {k: i for i, k in enumerate(exps)}

    def matrix(rows):
        out = np.zeros((len(rows), len(exps)))
        for i, r in enumerate(rows):
            for k, c in r.items():
                out[i, col[k]] = float(c)
        return out

    nd = len(names)
    return (np.array(exps, dtype=np.int64), matrix(values), matrix(euler[:6 * nd]),
            np.array(degrees[:nd], dtype=float), names)


def _monomials(exps: np.ndarray, d3, d4, r2) -> np.ndarray:
    """``(m, n)`` array of the monomials ``d3^a d4^b r2^c`` at the points."""
    top = int(exps.max()) + 1
    pw = []
    for v in (d3, d4, r2):
        p = [np.ones_like(v)]
        for _ in range(top - 1):
            p.append(p[-1] * v)
        pw.append(p)
    out = np.empty((len(exps), d3.size))
    for i, (a, b, c) in enumerate(exps):
        np.multiply(pw[0][a], pw[1][b], out=out[i])
        out[i] *= pw[2][c]
    return out


def _near(p, pa, grad_norm, grad_abs, dist):
    """Points whose distance to ``p = 0``, evaluated here or by ``classify``, may be below
    ``dist`` (``grad_norm``, ``grad_abs``: a bound on ``|grad p|`` and the rounding of the
    gradient)."""
    limit = dist * (grad_norm + BATCH_ROUND_TOL * grad_abs)
    return np.abs(p) <= limit + BATCH_ROUND_TOL * pa


def signs(d3, d4, r2, sweep: bool):
    """The sign conditions of one block and the mask of points they do not decide.

    A point is not decided within ``BATCH_DEGENERACY_FACTOR * DEGENERACY_TOL``
    of a surface of degeneracy and, with ``sweep``, within
    ``BATCH_REGION_BAND |x|`` of one of :data:`REGION_SURFACES`.  Two stages:
    with the bound ``|dp/dx_i| <= deg_i sum|terms| / x_i`` (no gradient
    evaluated) every point that may be that near is found; at those only the
    gradient is evaluated and the test of :func:`_near` is made with it.
    """
    exps, value_rows, euler_rows, degrees, names = _design()
    mono = _monomials(exps, d3, d4, r2)
    v = value_rows @ mono
    inv = np.stack([1.0 / d3, 1.0 / d4, 1.0 / r2])
    deg_dist = BATCH_DEGENERACY_FACTOR * DEGENERACY_TOL
    band = BATCH_REGION_BAND * np.sqrt(d3 * d3 + d4 * d4 + r2 * r2)
    dist = [np.maximum(band, deg_dist) if sweep and n in REGION_SURFACES else deg_dist
            for n in names]
    maybe = np.zeros(d3.shape, dtype=bool)
    for j in range(len(names)):
        p, pa = v[2 * j], v[2 * j + 1]
        bound = pa * np.sqrt(((degrees[j][:, None] * inv) ** 2).sum(axis=0))
        maybe |= _near(p, pa, bound, 3.0 * bound, dist[j])
    hand = np.zeros(d3.shape, dtype=bool)
    if maybe.any():
        sub = np.flatnonzero(maybe)
        e = (euler_rows @ mono[:, sub]).reshape(len(names), 6, sub.size)
        for j in range(len(names)):
            g = e[j, :3] * inv[:, sub]
            ga = (e[j, 3:] * inv[:, sub]).sum(axis=0)
            dj = dist[j][sub] if np.ndim(dist[j]) else dist[j]
            hand[sub] |= _near(v[2 * j, sub], v[2 * j + 1, sub], np.sqrt((g * g).sum(axis=0)), ga, dj)
    lengths = np.stack([d3, d4, r2, np.ones_like(d3)])
    ratio = lengths.max(axis=0) / lengths.min(axis=0)
    hand |= ratio > (BATCH_REGION_RATIO if sweep else BATCH_RATIO_MAX)
    val = {name: v[2 * j] for j, name in enumerate(names)}
    nodes, nodes_abs = v[-2], v[-1]
    hand |= np.abs(nodes) <= BATCH_ROUND_TOL * nodes_abs
    w, u = d4 * d4, d3 * d3 + r2 * r2
    fold = u * u + r2 * r2 - d3 * d3  # disc_d4(disc_S): > 0 where the quaternary root is the lower
    hand |= np.abs(fold) <= BATCH_ROUND_TOL * (u * u + r2 * r2 + d3 * d3)
    quat = np.where(val["disc_S"] > 0, fold > 0, 2.0 * w > u)
    outer = nodes < 0
    return {"Q": quat, "P": val["cusp_on_z0_plus"] < 0, "M": val["cusp_on_z0_minus"] < 0,
            "V": outer & (2.0 * w < 1.0 + u), "F": outer & (2.0 * w > 1.0 + u),
            "L": d4 > d3}, hand


