"""The raised-precision route of the sweep of :mod:`cuspidal.workspace.regions` (``mpmath``).

Where the sweep in doubles fails its own checks (regions thinner than the
rounding of doubles, next to a separating surface), it is redone at the
digits of :data:`cuspidal.base.tolerances.PRECISE_DPS`: the pieces of a
model with their levels and crossings at raised precision
(:class:`PreciseCurves`, written once; the paper's family's pieces
:class:`PrecisePieces`, the offset's in :mod:`cuspidal.workspace.precise_offset`),
the arithmetic of the sweep with every
sample counted exactly (:class:`PreciseKernel`), and the certified count of
the cusps (:func:`certified_cusp_count`).
"""
from __future__ import annotations

import flint
import mpmath as mp
import numpy as np

from cuspidal.base.budgets import MAX_SWAP_PAIRS, MAX_SWEEPS, PRECISE_MAX_ITERATIONS
from cuspidal.base.tolerances import (
    PRECISE_DPS,
    PRECISE_GUARD_DIGITS,
    PRECISE_MERGE_DIGITS_FRACTION,
    PRECISE_SEED_BRACKET,
)
from cuspidal.features.node_equations import node_equation, node_spheres
from cuspidal.model.ik import exact_n_ik, exact_n_ik_rational
from cuspidal.model.kinematics import Manipulator
from cuspidal.workspace.float_pieces import Piece, bisect_crossings

__all__ = ["PreciseCurves", "PrecisePieces", "PreciseKernel", "certified_cusp_count"]


class PreciseCurves:
    """The pieces of a model's critical curves, their levels and crossings in
    ``mpmath`` at ``dps`` digits: what the sweep needs at raised precision,
    written once for every model (:class:`PrecisePieces` for the paper's family,
    :class:`cuspidal.workspace.precise_offset.PreciseOffsetPieces` with an offset).

    A model's subclass gives ``arc(t, k)``, the ``(rho, |z|)`` of branch ``k``
    at the parameter ``t``, ``pieces`` (:class:`~cuspidal.workspace.float_pieces.Piece`
    with ``mpf`` ends) and ``n_cusp_breaks``.  The manipulator is taken exactly
    (a float is a dyadic rational); a piece meets a level by a bracketed
    Illinois iteration on its monotone ``|z|`` (superlinear, stopped at
    ``10^(PRECISE_GUARD_DIGITS - dps)``); the nodes' levels are those of the two
    spheres of :mod:`cuspidal.features.nodes`, in closed form (with an offset,
    ``z^2 = Z0 + r3^2``).
    """

    pieces: list[Piece]
    n_cusp_breaks: int

    def __init__(self, m: Manipulator, dps: int):
        self.m, self.dps = m, dps
        self.ctx = mp.MPContext()
        self.ctx.dps = dps
        c = self.ctx
        self.d3, self.d4, self.r2 = (c.mpf(v) for v in m.params)
        self.r3 = c.mpf(m.r3)
        self.eps = c.mpf(10) ** (PRECISE_GUARD_DIGITS - dps)

    def arc(self, t, k: int):
        """``(rho, |z|)`` of branch ``k`` at the parameter ``t`` (the model's)."""
        raise NotImplementedError  # pragma: no cover - every model's subclass has it

    def real_roots(self, poly: flint.fmpq_poly) -> list:
        """The real roots ``(t, multiplicity)`` of an exact polynomial as ``mpf`` at
        ``dps`` digits: arb's certified isolation (a real root has an exactly
        zero imaginary part), at about ``dps`` digits plus a guard."""
        p = poly.numer()
        if p.degree() <= 0:
            return []
        old = flint.ctx.prec
        flint.ctx.prec = int(3.33 * self.dps) + 32
        try:
            roots = p.complex_roots()
        finally:
            flint.ctx.prec = old
        out = []
        for r, mult in roots:
            if r.imag == 0:
                man, ex = r.real.mid().man_exp()
                out.append((self.ctx.ldexp(self.ctx.mpf(int(man)), int(ex)), int(mult)))
        return sorted(out, key=lambda tm: tm[0])

    def sextic_cos_sin(self) -> list:
        """``(cos, sin) theta3`` of the distinct real roots of the cusp sextic (the
        same for every ``r3``), from its exact rational coefficients (:meth:`real_roots`;
        a zero leading coefficient is the root ``theta3 = pi``)."""
        q = [flint.fmpq(*float(v).as_integer_ratio()) for v in self.m.params]
        d3, d4, r2 = q
        r22 = r2 * r2
        co = [r2 * (d4 * (r22 + 1) - d3), 6 * d3 * d4 * r22,
              12 * d3 * d3 * d4 * r2 - 3 * d3 * r2 - 3 * d4 * r2 * r22 - 3 * d4 * r2,
              8 * d3**3 * d4 - 12 * d3 * d4 * r22 - 8 * d3 * d4,
              -12 * d3 * d3 * d4 * r2 - 3 * d3 * r2 + 3 * d4 * r2 * r22 + 3 * d4 * r2,
              6 * d3 * d4 * r22, -r2 * (d3 + d4 * r22 + d4)]
        cs = [(self.ctx.mpf(-1), self.ctx.mpf(0))] if co[0] == 0 else []
        for t, _ in self.real_roots(flint.fmpq_poly(co[::-1])):
            cs.append(((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)))
        return cs

    def node_levels(self) -> list:
        """``z >= 0`` of the points with two double roots on the spheres of
        :mod:`cuspidal.features.nodes` (a level that is no node only adds a slab)."""
        c = self.ctx
        d3, d4, r2 = self.d3, self.d4, self.r2
        out = []
        for R0 in node_spheres(d3, d4, r2, c.sqrt):
            _, num, den = node_equation(d3, d4, r2, R0)
            if den == 0:
                continue
            Z0 = num / den  # the paper's quartic; the offset's node has z^2 = Z0 + r3^2
            if 0 < Z0 + self.r3 * self.r3 and Z0 < R0:
                out.append(c.sqrt(Z0 + self.r3 * self.r3))
        return out

    def _float_seeds(self, pieces: list[Piece], levels) -> np.ndarray:
        """``theta2`` where each piece meets its level, in doubles (the bisection
        of :func:`~cuspidal.workspace.float_pieces.level_crossings`): the start of the refinement."""
        return bisect_crossings(self.m, pieces, [float(v) for v in levels])[0]

    def crossing(self, p: Piece, level, seed: float | None = None):
        """``rho`` where piece ``p`` meets ``|z| = level`` (an end if ``level`` is outside).

        ``seed``: an approximate ``theta2`` (doubles); the iteration starts
        from a bracket of width ``2 PRECISE_SEED_BRACKET`` around it when the
        signs confirm it, else from the whole piece.
        """
        if level <= p.zlo:
            return self.arc(p.a if p.za <= p.zb else p.b, p.branch)[0]
        if level >= p.zhi:
            return self.arc(p.b if p.za <= p.zb else p.a, p.branch)[0]
        a, b = p.a, p.b
        fa, fb = p.za - level, p.zb - level
        if seed is not None:
            h = PRECISE_SEED_BRACKET * (1 + abs(seed))
            sa, sb = max(a, self.ctx.mpf(seed) - h), min(b, self.ctx.mpf(seed) + h)
            if sa < sb:
                ga, gb = self.arc(sa, p.branch)[1] - level, self.arc(sb, p.branch)[1] - level
                if ga == 0:
                    return self.arc(sa, p.branch)[0]
                if gb == 0:
                    return self.arc(sb, p.branch)[0]
                if (ga > 0) != (gb > 0):
                    a, b, fa, fb = sa, sb, ga, gb
        tol = self.eps * (1 + abs(b))
        side = 0
        for _ in range(PRECISE_MAX_ITERATIONS):
            x = (a * fb - b * fa) / (fb - fa) if fb != fa else (a + b) / 2
            if not a < x < b:
                x = (a + b) / 2
            fx = self.arc(x, p.branch)[1] - level
            if fx == 0:
                return self.arc(x, p.branch)[0]
            if (fx > 0) == (fb > 0):
                b, fb = x, fx
                if side == -1:
                    fa /= 2
                side = -1
            else:
                a, fa = x, fx
                if side == 1:
                    fb /= 2
                side = 1
            if b - a <= tol:
                break
        return self.arc((a + b) / 2, p.branch)[0]

    def crossings(self, pieces: list[Piece], levels) -> list:
        """:meth:`crossing` of many pieces, started from their crossings in doubles."""
        if not pieces:
            return []
        seeds = self._float_seeds(pieces, levels)
        return [self.crossing(p, lv, float(t)) for p, lv, t in zip(pieces, levels, seeds)]

    def swap_levels(self, ps: list[Piece], z_a, z_b) -> list:
        """Levels in ``(z_a, z_b)`` where two of the pieces ``ps`` cross (Illinois on
        the difference of their ``rho``)."""
        ra = self.crossings(ps, [z_a] * len(ps))
        rb = self.crossings(ps, [z_b] * len(ps))
        pairs = [(i, j) for i in range(len(ps)) for j in range(i + 1, len(ps))
                 if (ra[i] - ra[j]) * (rb[i] - rb[j]) < 0]
        if len(pairs) > MAX_SWAP_PAIRS:
            raise RuntimeError(f"{len(pairs)} pairs of critical-curve pieces of {self.m} change "
                               f"order in one slab: the curves could not be ordered")
        out = []
        for i, j in pairs:
            a, b = z_a, z_b
            fa, fb = ra[i] - ra[j], rb[i] - rb[j]
            for _ in range(PRECISE_MAX_ITERATIONS):
                x = (a * fb - b * fa) / (fb - fa)
                if not a < x < b:
                    x = (a + b) / 2
                fx = self.crossing(ps[i], x) - self.crossing(ps[j], x)
                if fx == 0:
                    a = b = x
                    break
                if (fx > 0) == (fb > 0):
                    b, fb = x, fx
                else:
                    a, fa = x, fx
                if b - a <= self.eps * (1 + abs(b)):
                    break
            out.append((a + b) / 2)
        return out


class PrecisePieces(PreciseCurves):
    """The pieces of the paper's family ``r3 = 0`` at ``dps`` digits (:class:`PreciseCurves`).

    The fallback of :func:`cuspidal.workspace.regions.workspace_regions` where the
    floating-point sweep fails its own checks (regions thinner than the
    rounding of doubles, next to a separating surface).  The cusps' ``theta``
    come from a certified isolation of the real roots of the cusp sextic (flint
    ``arb``, exact rational coefficients: a real root has an exactly zero
    imaginary part), the ends of the pieces from closed forms.
    """

    def __init__(self, m: Manipulator, dps: int):
        super().__init__(m, dps)
        self.pieces = self._pieces()

    def arc(self, th2, k: int):
        """``(rho, |z|)`` of branch ``k`` at ``theta2 = th2`` (no trigonometry of ``theta3``)."""
        c = self.ctx
        c2, s2 = c.cos_sin(th2)
        u, v = 1 + self.d3 * c2, self.r2 * c2
        n = c.sqrt(u * u + v * v)
        sg = 1 if k == 0 else -1
        A = self.d3 + self.d4 * sg * u / n
        B = self.r2 + self.d4 * sg * v / n
        return c.sqrt((1 + A * c2) ** 2 + B * B), abs(A * s2)

    def _branch_of(self, th2, c3, s3) -> int:
        """The F2 branch through ``(theta2, theta3)`` given by ``(cos, sin) theta3``."""
        c2 = self.ctx.cos(th2)
        u, v = 1 + self.d3 * c2, self.r2 * c2
        return 0 if u * c3 + v * s3 > 0 else 1

    def _cusp_breaks(self):
        """``(theta2, branch)`` of the cusps with ``theta2 in [0, pi]``."""
        c = self.ctx
        cs = self.sextic_cos_sin()
        out = []
        for c3, s3 in cs:
            D = self.d3 * s3 - self.r2 * c3
            if D == 0:
                continue
            c2 = -s3 / D
            A = self.d3 + self.d4 * c3
            if abs(c2) < 1 and A * A * (1 - c2 * c2) > 0:
                th2 = c.acos(c2)
                out.append((th2, self._branch_of(th2, c3, s3)))
        return out

    def _a_zero_breaks(self):
        """``(theta2, branch)`` where an F1 line meets F2 (``A = 0``)."""
        c = self.ctx
        if not self.d4 > self.d3:
            return []
        c3 = -self.d3 / self.d4
        out = []
        for s3 in (c.sqrt(1 - c3 * c3), -c.sqrt(1 - c3 * c3)):
            den = self.r2 * c3 - self.d3 * s3
            if den == 0:
                continue
            c2 = s3 / den
            if abs(c2) <= 1:
                th2 = c.acos(c2)
                out.append((th2, self._branch_of(th2, c3, s3)))
        return out

    def _pieces(self) -> list[Piece]:
        c = self.ctx
        bps = [[c.mpf(0), c.pi / 2, c.pi], [c.mpf(0), c.pi / 2, c.pi]]
        cusps = self._cusp_breaks()
        self.n_cusp_breaks = len(cusps)
        for th2, k in cusps + self._a_zero_breaks():
            bps[k].append(min(max(th2, c.mpf(0)), c.pi))
        pieces = []
        for k, bp in enumerate(bps):
            bp = sorted(bp)
            keep = [bp[0]]
            for v in bp[1:]:
                if v - keep[-1] > self.eps:
                    keep.append(v)
            zs = [self.arc(v, k)[1] for v in keep]
            for i in range(len(keep) - 1):
                pieces.append(Piece(k, keep[i], keep[i + 1], zs[i], zs[i + 1]))
        return pieces


def certified_cusp_count(m: Manipulator, dps: int = PRECISE_DPS[0]) -> int:
    """The number of cusps of the section, certified: the real roots of the cusp
    sextic isolated exactly (flint ``arb``, exact rational coefficients) and
    their admissibility (``|cos theta2| < 1``, ``z^2 > 0``) decided at ``dps``
    digits; two cusps ``(rho, +-z)`` per root.  A double root (exactly on
    ``disc_S``) is one root.  Used by :func:`cuspidal.classify` where the
    floating-point Sturm count of :func:`cuspidal.count_cusps` may be wrong:
    within rounding of ``disc_S`` (two cusps about to merge, or just merged
    and gone).
    """
    return 2 * len(PrecisePieces(m, dps)._cusp_breaks())


class PreciseKernel:
    """The same sweep at ``dps`` digits on the pieces ``curves(m, dps)`` of the
    model (a :class:`PreciseCurves`: :class:`PrecisePieces` for the paper's family),
    every sample counted exactly (:func:`cuspidal.model.ik.exact_n_ik_rational`)."""

    precise = True  # levels and samples are mpmath numbers, not doubles

    def __init__(self, m: Manipulator, dps: int, curves=PrecisePieces):
        self.m = m
        self.geo = curves(m, dps)
        self.pieces = self.geo.pieces
        self.has_cusps = self.geo.n_cusp_breaks > 0
        self.max_sweeps = MAX_SWEEPS
        # every node's level is known in closed form: the orders inside a slab
        # are a safety net, compared near its ends only
        self.fracs = (0.5, 0.02, 0.98)
        self.ctx = self.geo.ctx
        self.merge_tol = self.ctx.mpf(10) ** (-PRECISE_MERGE_DIGITS_FRACTION * dps)

    def level_tol(self, zmax):
        return self.geo.eps * max(1, zmax)

    def crossings(self, pieces, levels) -> np.ndarray:
        return np.array(self.geo.crossings(pieces, list(levels)), dtype=object)

    def rhos_at(self, th2: list, branch: list) -> list:
        return [self.geo.arc(t, b)[0] for t, b in zip(th2, branch)]

    def swap_levels(self, ps, z_a, z_b) -> list:
        return self.geo.swap_levels(ps, z_a, z_b)

    def merge(self, values) -> list:
        merged: list = []
        for v in sorted(values):
            if not merged or v - merged[-1] > self.merge_tol * max(1, v):
                merged.append(v)
        return merged

    def count(self, S) -> np.ndarray:
        return exact_n_ik_rational(self.m, S[:, 0], S[:, 1])

    exact_count = count

    def sample_ok(self, rho: float, z: float, n: int) -> bool:
        """Whether the double point ``(rho, z)`` has ``n`` solutions exactly."""
        return int(exact_n_ik(self.m, rho, z)) == n
