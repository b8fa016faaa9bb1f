"""The grid of the dense atlas: the parameter box, its ``n^3`` midpoints, the chunks."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["BOX", "CHUNK", "Grid"]

#: The parameter box ``(lo, hi)`` of ``d3``, ``r2``, ``d4`` (``lo`` excluded).
BOX = {"d3": (0.0, 2.4), "r2": (0.0, 1.2), "d4": (0.0, 3.0)}

#: Points per dask task (about a second of one core with
#: :func:`cuspidal.classify_many`, the CAD labels included): few enough tasks
#: that the scheduler's overhead (~1 ms a task) is negligible, small enough for
#: a progress bar that moves and for little lost work when a run is killed.
CHUNK = 20000


@dataclass(frozen=True)
class Grid:
    """The ``n x n x n`` grid of cell midpoints of :data:`BOX`, ``d4`` fastest."""

    n: int

    def __post_init__(self):
        if not isinstance(self.n, int) or isinstance(self.n, bool) or self.n < 1:
            raise ValueError(f"n must be a positive integer, got {self.n!r}")

    @property
    def size(self) -> int:
        return self.n**3

    def axis(self, name: str) -> np.ndarray:
        """Grid values of ``'d3'``, ``'r2'`` or ``'d4'`` (midpoints, rounded to 12 digits)."""
        if name not in BOX:
            raise ValueError(f"name must be one of {sorted(BOX)}, got {name!r}")
        lo, hi = BOX[name]
        return np.round(lo + (np.arange(self.n) + 0.5) * (hi - lo) / self.n, 12)

    def points(self, idx) -> np.ndarray:
        """``(len(idx), 3)`` array of ``(d3, r2, d4)`` of the flat indices ``idx``."""
        idx = np.asarray(idx, dtype=np.int64)
        if idx.size and (idx.min() < 0 or idx.max() >= self.size):
            raise ValueError(f"indices must lie in [0, {self.size}), got {idx.min()}..{idx.max()}")
        a, rest = np.divmod(idx, self.n * self.n)
        b, c = np.divmod(rest, self.n)
        return np.column_stack([self.axis("d3")[a], self.axis("r2")[b], self.axis("d4")[c]])

    def chunks(self, chunk: int = CHUNK) -> list[tuple[int, int]]:
        """``[(start, stop), ...]`` of the flat indices, in order."""
        if chunk < 1:
            raise ValueError(f"chunk must be >= 1, got {chunk!r}")
        return [(s, min(s + chunk, self.size)) for s in range(0, self.size, chunk)]
