"""Benchmark of ``classify`` with an offset ``r3 != 0`` (not a test: run it by hand).

    .venv/bin/python benchmarks/bench_offset.py

Target (issue 14): ``classify()`` with ``r3 != 0`` under 50 ms typical, on the
project's 2-core machines.  200 seeded random manipulators, ``(d3, d4, r2)``
uniform in ``[0.05, 3]^3`` and ``r3`` drawn from ``{0.05, 0.3, 1, -0.3}``;
then the paper's Figure 1 manipulator at each of those offsets.
"""
from __future__ import annotations

import time

import numpy as np
from timing import best_of

from cuspidal import Manipulator, classify, workspace_regions
from cuspidal.classify import UnresolvedError


def main() -> None:
    rng = np.random.default_rng(0)
    p = rng.uniform(0.05, 3.0, (200, 3))
    r3 = rng.choice([0.05, 0.3, 1.0, -0.3], 200)
    ms = [Manipulator(*row, r3=float(r)) for row, r in zip(p, r3)]
    classify(ms[0])  # warm up (imports, caches of the first call)
    wall, cpu, unresolved = [], [], 0
    for m in ms:
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            classify(m)
        except UnresolvedError:
            unresolved += 1
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    for name, t in (("wall", wall), ("cpu", cpu)):
        t = np.array(t) * 1e3
        print(f"classify with r3, 200 random manipulators ({name}): median {np.median(t):.1f} ms, "
              f"90% {np.percentile(t, 90):.1f} ms, max {t.max():.1f} ms ({unresolved} unresolved)")
    # the arcs and pieces are cached per manipulator: a fresh offset for every repetition
    for r in (0.05, 0.3, 1.0, -0.3):
        fresh = iter(r * (1.0 + 1e-12 * k) for k in range(1, 100))
        t = best_of(lambda: classify(Manipulator(2, 1.5, 1, r3=next(fresh))))
        tr = best_of(lambda: workspace_regions(Manipulator(2, 1.5, 1, r3=next(fresh))))
        print(f"classify(2, 1.5, 1, r3={r:g}): {t * 1e3:.1f} ms (regions {tr * 1e3:.1f} ms)")


if __name__ == "__main__":
    main()
