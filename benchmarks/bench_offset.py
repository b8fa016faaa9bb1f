"""Benchmark of ``classify`` with an offset ``r3 != 0`` (not a test: run it by hand).

    .venv/bin/python benchmarks/bench_offset.py

Target (issue 14): ``classify()`` with ``r3 != 0`` under 50 ms typical, on the
project's 2-core machines.  200 seeded random manipulators, ``(d3, d4, r2)``
uniform in ``[0.05, 3]^3`` and ``r3`` drawn from ``{0.05, 0.3, 1, -0.3}``;
then the paper's Figure 1 manipulator at each of those offsets.
"""
from __future__ import annotations

import numpy as np
from timing import best_of, measured, per_call

from cuspidal import Manipulator, UnresolvedError, classify, workspace_regions


def _draws():
    """200 seeded manipulators with an offset."""
    rng = np.random.default_rng(0)
    p = rng.uniform(0.05, 3.0, (200, 3))
    r3 = rng.choice([0.05, 0.3, 1.0, -0.3], 200)
    return [Manipulator(*row, r3=float(r)) for row, r in zip(p, r3)]


def _classify(m) -> bool:
    """``classify(m)``; whether it was unresolved."""
    try:
        classify(m)
    except UnresolvedError:
        return True
    return False


def _times(ms):
    classify(Manipulator(1.1, 0.7, 0.4, r3=0.2))  # warm up (imports, caches), not one of ms
    return per_call(_classify, ms)


def _fig1(fn, r: float) -> float:
    # the arcs and pieces are cached per manipulator: a fresh offset for every repetition
    fresh = iter(r * (1.0 + 1e-12 * k) for k in range(1, 100))
    return best_of(lambda: fn(Manipulator(2, 1.5, 1, r3=next(fresh))))


def figures() -> dict[str, float]:
    """``name -> seconds``: classify's median CPU time over the 200 manipulators,
    and of Figure 1 with r3 = 0.3 (best of 5)."""
    ms = _draws()
    return measured({
        "classify r3 != 0, median of 200 (cpu)": lambda: np.median(_times(ms)[1]),
        "classify(2, 1.5, 1, r3=0.3) (best of 5)": lambda: _fig1(classify, 0.3),
    })


def main() -> None:
    ms = _draws()
    wall, cpu, unresolved = _times(ms)
    unresolved = sum(unresolved)
    for name, t in (("wall", wall), ("cpu", cpu)):
        t = np.array(t) * 1e3
        print(f"classify with r3, 200 random manipulators ({name}): median {np.median(t):.1f} ms, "
              f"90% {np.percentile(t, 90):.1f} ms, max {t.max():.1f} ms ({unresolved} unresolved)")
    for r in (0.05, 0.3, 1.0, -0.3):
        t = _fig1(classify, r)
        tr = _fig1(workspace_regions, r)
        print(f"classify(2, 1.5, 1, r3={r:g}): {t * 1e3:.1f} ms (regions {tr * 1e3:.1f} ms)")


if __name__ == "__main__":
    main()
