"""Parameter grids of the tests: a quick diagonal, the rest of the grid slow.

A test checked on every pair of a grid (models x offsets, say) keeps in the
quick suite one pair per model and per value of the other axis (the
"diagonal": the i-th model with the (i mod n)-th value); every other pair of
the grid is marked ``slow`` (``make test-slow`` runs them).
"""
from __future__ import annotations

import pytest


def _id(v) -> str:
    return "-".join(map(str, v)) if isinstance(v, tuple) else str(v)


def diagonal_grid(xs, ys) -> list:
    """``pytest.param(x, y)`` for every pair of ``xs`` x ``ys``; the pairs
    ``(xs[k % len(xs)], ys[k % len(ys)])``, ``k < max(len(xs), len(ys))``,
    quick, the others marked ``slow``."""
    n = max(len(xs), len(ys))
    quick = {(k % len(xs), k % len(ys)) for k in range(n)}
    return [pytest.param(x, y, id=f"{_id(x)}-{_id(y)}",
                         marks=() if (i, j) in quick else pytest.mark.slow)
            for i, x in enumerate(xs) for j, y in enumerate(ys)]


def quick_first(values, n_quick: int = 1) -> list:
    """``pytest.param(v)`` for every value; the first ``n_quick`` quick, the
    others marked ``slow``."""
    return [pytest.param(v, marks=() if k < n_quick else pytest.mark.slow)
            for k, v in enumerate(values)]


def split_draws(n_quick: int, n_total: int) -> list:
    """Two ``pytest.param(range)`` of the indices of ``n_total`` seeded draws: the
    first ``n_quick`` quick, the rest marked ``slow`` (a test draws all of
    them in the same order and checks the draws whose index is in its range)."""
    return [pytest.param(range(n_quick), id=f"draws0-{n_quick}"),
            pytest.param(range(n_quick, n_total), id=f"draws{n_quick}-{n_total}", marks=pytest.mark.slow)]
