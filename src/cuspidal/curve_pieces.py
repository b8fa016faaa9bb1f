"""The critical-value curves cut into pieces on which ``|z|`` is monotone.

The sweep of :mod:`cuspidal.regions` needs a piecewise description of the
upper half (``z >= 0``) of the critical-value curves: each F2 branch
``theta2 in [0, pi]`` is cut at the points where ``|z|`` may turn (``theta2 in
{0, pi/2, pi}``, the cusps, the points with ``A = 0``), so that every piece
(:class:`Piece`) meets a level ``|z| = c`` at most once.  This module gives
the pieces (:func:`monotone_pieces`), the ``rho`` where pieces meet levels
(:func:`level_crossings`) and the levels where two pieces cross
(:func:`swap_levels`).

The pieces in doubles are in :mod:`cuspidal.float_pieces`, the same at
raised precision (:class:`PrecisePieces`, :func:`certified_cusp_count`) in
:mod:`cuspidal.precise_sweep`; this module gathers them under one name.
"""
from __future__ import annotations

from .float_pieces import Piece, abs_z, breakpoints, level_crossings, monotone_pieces, swap_levels
from .precise_sweep import PrecisePieces, certified_cusp_count

__all__ = ["Piece", "abs_z", "breakpoints", "monotone_pieces", "level_crossings", "swap_levels",
           "PrecisePieces", "certified_cusp_count"]
