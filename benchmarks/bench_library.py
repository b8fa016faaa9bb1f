"""Benchmark of the library's hot paths (not a test: run it by hand).

    .venv/bin/python benchmarks/bench_library.py

Targets (issue 7): ``classify()`` under 50 ms per manipulator, ``count_cusps``
over 10^5 manipulators under 1 s, on the project's 2-core machines; issue 23:
``classify()`` median <= 4 ms.  ``figures()`` gives the figures that
``benchmarks/compare.py`` compares with a base revision.
"""
from __future__ import annotations

import numpy as np
from timing import best_of, measured, per_call

import cuspidal
from cuspidal import Manipulator, classify, count_cusps, workspace_regions

#: The eight manipulators of the paper's Table 4, as printed.
PAPER = [(2, 1.5, 1), (0.21, 0.05, 0.1), (0.21, 0.25, 0.19), (1.36, 0.75, 0.35),
         (0.75, 0.85, 0.52), (1.11, 1.4, 0.13), (1.97, 0.1, 1), (1.97, 1.54, 1)]


def _draws():
    """The seeded draws: 10^5 triples for count_cusps, 200 manipulators for classify."""
    rng = np.random.default_rng(0)
    p = rng.uniform(0.05, 3.0, (100_000, 3))
    ms = [Manipulator(*row) for row in rng.uniform(0.05, 3.0, (200, 3))]
    return p, ms


def _fresh(q):
    """Manipulators ``q (1 + 1e-12 k)``, ``k = 1, 2, ...``: a new one for every
    repetition (the library caches per manipulator), the same ratios of lengths."""
    return iter(Manipulator(*(float(v) * (1.0 + 1e-12 * k) for v in q)) for k in range(1, 100))


def _best_fresh(fn, q, repeat: int) -> float:
    ms = _fresh(q)
    return best_of(lambda: fn(next(ms)), repeat=repeat)


def _classify_times(ms):
    classify(Manipulator(1.1, 0.7, 0.4))  # warm up (imports, compiled surfaces), not one of ms
    return per_call(classify, ms)


def figures() -> dict[str, float]:
    """``name -> seconds``: classify's median CPU time over the 200 manipulators,
    count_cusps over 10^5, classify of Table 4 (the sum of the eight best times),
    classify_many over 10^4 (where the library has it)."""
    p, ms = _draws()
    return measured({
        "classify r3 = 0, median of 200 (cpu)": lambda: np.median(_classify_times(ms)[1]),
        "count_cusps, 1e5 manipulators (best of 3)":
            lambda: best_of(lambda: count_cusps(p[:, 0], p[:, 1], p[:, 2]), repeat=3),
        "classify of Table 4, sum of the 8 (best of 3)":
            lambda: sum(_best_fresh(classify, q, 3) for q in PAPER),
        # once the library has it (AttributeError before: left out, "new" against such a base)
        "classify_many, 1e4 manipulators (best of 3)": lambda: _classify_many(p[:10_000]),
    })


def _classify_many(p) -> float:
    many = cuspidal.classify_many
    many(*p[:10].T)  # warm up (tables built once)
    return best_of(lambda: many(p[:, 0], p[:, 1], p[:, 2]), repeat=3)


def main() -> None:
    p, ms = _draws()
    count_cusps(p[:10, 0], p[:10, 1], p[:10, 2])  # warm up
    t = best_of(lambda: count_cusps(p[:, 0], p[:, 1], p[:, 2]), repeat=3)
    print(f"count_cusps, 1e5 manipulators: {t:.3f} s")
    wall, cpu, _ = _classify_times(ms)
    for name, times in (("wall", wall), ("cpu", cpu)):
        times = times * 1e3
        print(
            f"classify, 200 random manipulators ({name}): median {np.median(times):.1f} ms, "
            f"90% {np.percentile(times, 90):.1f} ms, max {times.max():.1f} ms"
        )
    for q in PAPER:  # a fresh manipulator for every repetition (caches per manipulator)
        t = _best_fresh(classify, q, 5)
        tr = _best_fresh(workspace_regions, q, 5)
        print(f"classify{q}: {t * 1e3:.1f} ms (regions {tr * 1e3:.1f} ms)")


if __name__ == "__main__":
    main()
