"""Benchmark of ``classify_many`` (not a test: run it by hand, or ``make bench``).

    .venv/bin/python benchmarks/bench_many.py

Target (issue 23): 10^6 manipulators in <= 5 s on the project's 2-core
machines.  Printed beside it: a plain numpy baseline over the same points (the
closed-form cusp count :func:`cuspidal.criteria.cusp_count`, a few dozen array
operations), the share of points handed to ``classify``, and the per-point
``classify`` median, so that the ratios hold under load.
"""
from __future__ import annotations

import time

import numpy as np
from timing import best_of

from cuspidal import classify, classify_many, criteria
from cuspidal.studies.dense_atlas.grid import BOX


def _points(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo = [max(BOX[k][0], 1e-5) for k in ("d3", "d4", "r2")]
    hi = [BOX[k][1] for k in ("d3", "d4", "r2")]
    return rng.uniform(lo, hi, (n, 3)).T


def main() -> None:
    classify_many(1.0, 1.5, 0.5)  # warm up: the region table of the domains, built once
    for regions, sizes in (("domain", (10**4, 10**6)), ("sweep", (10**4,))):
        for n in sizes:
            d3, d4, r2 = _points(n)
            repeat = 3 if n <= 10**4 and regions == "domain" else 1
            t = best_of(lambda: classify_many(d3, d4, r2, regions=regions), repeat=repeat)
            base = best_of(lambda: criteria.cusp_count(d3, d4, r2), repeat=repeat)
            share = float(np.mean(classify_many(d3, d4, r2, regions=regions)["fallback"])) \
                if n <= 10**4 else float("nan")
            print(f"classify_many(regions={regions!r}), {n:.0e} manipulators of the atlas box: "
                  f"{t:.3f} s ({n / t:.3g} per s; {t / base:.1f} x criteria.cusp_count; "
                  f"handed to classify: {share:.2%})")
    d3, d4, r2 = _points(200, seed=1)
    times = []
    for p in zip(d3, d4, r2):
        t0 = time.perf_counter()
        classify(tuple(map(float, p)))
        times.append(time.perf_counter() - t0)
    med = float(np.median(times))
    print(f"classify, 200 manipulators of the atlas box: median {med * 1e3:.1f} ms per point "
          f"({1 / med:.3g} per s)")


if __name__ == "__main__":
    main()
