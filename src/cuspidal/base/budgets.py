"""Every budget of the library: caps of loops and sizes of chunks, named, each with its reason.

A budget bounds the work or the memory of an algorithm; it is not a
tolerance (those are in :mod:`cuspidal.base.tolerances`) and decides no
answer: a chunk size changes only how much is held at once, and a loop that
reaches its cap raises (``RuntimeError``, reported as unresolved) or goes to
the raised-precision route, never guesses.
"""

from __future__ import annotations

# the region sweep (workspace)
#: Caps of the loops of the region sweep: sweeps repeated to add the levels of
#: crossings found inside a slab (:mod:`cuspidal.workspace.regions`), and pairs of
#: pieces bisected for such a crossing in one sweep
#: (:func:`cuspidal.workspace.float_pieces.swap_levels`).  A manipulator of the supported
#: range needs at most 2 sweeps and a few dozen pairs; reaching a cap raises
#: ``RuntimeError`` (reported as unresolved), never a hang.
MAX_SWEEPS = 8
#: The same cap in doubles: a manipulator needing more than this many sweeps has
#: crossings of pieces that rounding cannot place (next to a surface); the
#: sweep then goes to raised precision at once (each further float sweep
#: costs about 0.1 s of bisections).
FLOAT_MAX_SWEEPS = 2
#: The cap on pairs of pieces bisected in one sweep (see :data:`MAX_SWEEPS`).
MAX_SWAP_PAIRS = 2000
#: Cap of the bracketed (Illinois) iterations of a crossing: each gains at
#: least a bisection step, and they converge superlinearly in about ten.
PRECISE_MAX_ITERATIONS = 400

# memory: entries processed at once (count_cusps, locate_cells, classify_many)
#: Entries of :func:`cuspidal.count_cusps` processed at once: the Sturm chains
#: of one chunk and their values at the isolating points, evaluated for all
#: members at once, take about 60 MB.
COUNT_CHUNK = 32768
#: Points :func:`cuspidal.cad.locate_cells` locates at once: the pairwise
#: root distances of one chunk take about 5 MB.
LOCATE_CHUNK = 8192
#: Points per block of :func:`cuspidal.classify_many`: the powers and
#: monomials of one block fit in the caches.
BATCH_CHUNK = 65536

# figures
#: At most this many passes of the layout engine: a layout still moving after
#: them (an oscillating one) keeps its last pass.
LAYOUT_MAX_PASSES = 10
