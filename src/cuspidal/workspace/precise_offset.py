"""With an offset ``r3 != 0``: the pieces of the critical curves at raised precision.

The raised-precision route of the sweep (:mod:`cuspidal.workspace.precise_sweep`)
for the offset model.  The sweep in doubles parametrises the upper half of
the critical curves by ``theta3`` (:mod:`cuspidal.workspace.offset_pieces`); next
to the ``theta3`` where ``D = d3 s3 - r2 c3`` vanishes, ``rho ~ c / |D|``, and
one unit in the last place of ``theta3`` moves ``rho`` by far more than its
own rounding.  At ``|r3| = 1e5`` (the end of the supported range) the section
is a thin shell of radius about ``1e5`` in which two pieces near a pair of
folds are ``1e-5`` apart while one ulp of ``theta3`` moves ``rho`` by about
``4e-6``: the order of the pieces flips with rounding and the sweep in doubles
fails its checks.  :class:`PreciseOffsetPieces` gives the same pieces at
``dps`` digits: the same breakpoints (:func:`cuspidal.singular.offset.arc_breakpoints`),
each the real root of an exact polynomial (the folds of ``P8``, the turning
points of ``E``) isolated again at ``dps`` digits, or a closed form (``s3 = 0``,
``A = 0``), and the section point above ``theta3`` in ``mpmath``.
"""
from __future__ import annotations

from cuspidal.base.tolerances import PRECISE_BREAKPOINT_MATCH
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.offset import _turning_poly, arc_breakpoints
from cuspidal.singular.offset_arcs import _fold_poly, singular_line
from cuspidal.workspace.float_pieces import Piece
from cuspidal.workspace.offset_pieces import _fold, require_offset
from cuspidal.workspace.precise_sweep import PreciseCurves

__all__ = ["PreciseOffsetPieces"]


class PreciseOffsetPieces(PreciseCurves):
    """The pieces of :func:`cuspidal.workspace.offset_pieces.monotone_pieces` at ``dps`` digits.

    ``branch`` is the arc's number, ``a, b`` are ``theta3`` (``mpf``, unwrapped
    as the arc).  Each breakpoint in doubles is replaced by the nearest root at
    ``dps`` digits of the polynomial it is a root of (an arc's ends: the folds,
    roots of ``P8``; inside: ``s3 = 0``, ``A = 0`` or the turning sextic ``E``),
    which must lie within :data:`~cuspidal.base.tolerances.PRECISE_BREAKPOINT_MATCH`
    of it.  Exactly on ``d4^2 = d3^2 + r2^2`` (a whole singular line) it raises
    ``RuntimeError`` at once, as the sweep in doubles fails there: that point is
    degenerate, and :func:`cuspidal.classify` gives its sides.

    Examples
    --------
    The pieces of Table 4 (e) with ``r3 = 1`` at 40 digits, beside those in doubles:

    >>> from cuspidal.workspace.offset_pieces import monotone_pieces
    >>> m = Manipulator(0.75, 0.85, 0.52, r3=1.0)
    >>> geo = PreciseOffsetPieces(m, 40)
    >>> len(geo.pieces) == len(monotone_pieces(m))
    True
    >>> max(abs(float(p.b) - q[2]) for p, q in zip(geo.pieces, monotone_pieces(m))) < 1e-12
    True
    """

    def __init__(self, m: Manipulator, dps: int):
        require_offset(m)
        if len(singular_line(m)):
            raise RuntimeError(f"the critical curves of {m} hold the image of a whole singular "
                               "line (d4^2 = d3^2 + r2^2 exactly, where A = D = 0): not pieces "
                               "over theta3 at any precision")
        super().__init__(m, dps)
        self.n_cusp_breaks = self.n_cusps()
        self.pieces = self._pieces()

    def n_cusps(self) -> int:
        """The number of cusps, certified: the real roots of the cusp sextic isolated
        exactly (:meth:`~cuspidal.workspace.precise_sweep.PreciseCurves.sextic_cos_sin`)
        that are admissible in the offset chart, ``|g| < 1``, i.e. ``F > 0``
        (:func:`cuspidal.features.offset_cusps` in doubles), decided at ``dps``
        digits; two cusps ``(rho, +-z)`` per root.  A double root (two cusps
        merging) is one root.

        Table 4 (e) with ``r3 = 1``, as :func:`cuspidal.count_cusps` counts in doubles:

        >>> from cuspidal import count_cusps
        >>> m = Manipulator(0.75, 0.85, 0.52, r3=1.0)
        >>> PreciseOffsetPieces(m, 40).n_cusps(), int(count_cusps(*m.params, m.r3))
        (8, 8)
        """
        out = 0
        for c3, s3 in self.sextic_cos_sin():
            A, D = self.d3 + self.d4 * c3, self.d3 * s3 - self.r2 * c3
            out += 2 * int(D != 0 and _fold(self, s3, A, D) > 0)
        return out

    def arc(self, th3, k: int):
        """``(rho, |z|)`` of the upper-half critical point above ``theta3 = th3``
        (:func:`cuspidal.workspace.offset_pieces.section_point`; ``k`` does not enter).

        Raises ``RuntimeError`` where ``D = 0`` (the singular line of
        ``d4^2 = d3^2 + r2^2``, where the point is not defined)."""
        c = self.ctx
        c3, s3 = c.cos_sin(th3)
        A = self.d3 + self.d4 * c3
        B = self.r2 + self.d4 * s3
        D = self.d3 * s3 - self.r2 * c3
        if D == 0:
            raise RuntimeError(f"a critical point of {self.m} at theta3 = {float(th3):.17g} is "
                               "not defined (D = 0: the singular line of d4^2 = d3^2 + r2^2)")
        F = _fold(self, s3, A, D)
        return c.sqrt((1 - A * s3 / D) ** 2 + B * B), (c.sqrt(F) / abs(D) if F > 0 else 0 * F)

    def _candidates(self):
        """``theta3`` of the folds (roots of ``P8``) and of the inner breakpoints
        (``s3 = 0``, ``A = 0``, roots of ``E``), at ``dps`` digits."""
        c = self.ctx
        folds = [2 * c.atan(t) for t, _ in self.real_roots(_fold_poly(self.m))]
        inner = [c.mpf(0), c.pi]
        if self.d4 >= self.d3:
            a = c.acos(-self.d3 / self.d4)
            inner += [a, -a]
        inner += [2 * c.atan(t) for t, _ in self.real_roots(_turning_poly(self.m))]
        return folds, inner

    def _match(self, v: float, cands: list):
        """The candidate ``+ 2 pi n`` nearest the double ``v``."""
        c = self.ctx
        two_pi = 2 * c.pi
        best = min((x + two_pi * c.nint((v - x) / two_pi) for x in cands),
                   key=lambda x: abs(x - v), default=None)
        if best is None or abs(best - v) > PRECISE_BREAKPOINT_MATCH:
            raise RuntimeError(f"a breakpoint of the critical curves of {self.m} "
                               f"(theta3 = {v:.17g}) was not found again at {self.dps} digits")
        return best

    def _pieces(self) -> list[Piece]:
        folds, inner = self._candidates()
        pieces = []
        for k, bp in enumerate(arc_breakpoints(self.m)):
            ts = ([self._match(float(bp[0]), folds)]
                  + [self._match(float(v), inner) for v in bp[1:-1]]
                  + [self._match(float(bp[-1]), folds)])
            keep = [ts[0]]
            for v in ts[1:]:
                if v - keep[-1] > self.eps:
                    keep.append(v)
                elif v < keep[-1]:
                    raise RuntimeError(f"the breakpoints of the critical curves of {self.m} "
                                       f"change order at {self.dps} digits")
            zs = [self.arc(v, k)[1] for v in keep]
            zs[0] = zs[-1] = 0 * zs[0]  # the folds, on z = 0 exactly
            for i in range(len(keep) - 1):
                pieces.append(Piece(k, keep[i], keep[i + 1], zs[i], zs[i + 1]))
        return pieces
