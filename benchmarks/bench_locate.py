"""Benchmark of :func:`cuspidal.cad.locate_cells` against :func:`cuspidal.cad.locate_cell` (run by hand).

    .venv/bin/python benchmarks/bench_locate.py [--points 100000] [--exact 100]

Seeded uniform points of the box ``0.01 <= d3 <= 2.8, 0.01 <= r2 <= 1.5,
0.01 <= d4 <= 3``: the time per point of ``locate_cells`` over ``--points``
points and of ``locate_cell`` over the first ``--exact`` of them, measured in
one run (quote the ratio; the machine's load is printed), and the shares of
points the float sums leave undecided and that the exact fallback gets.
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

from cuspidal import cad
from cuspidal.cad import locate_many


def main(argv=None) -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=100_000)
    ap.add_argument("--exact", type=int, default=100)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    p = rng.uniform([0.01, 0.01, 0.01], [2.8, 1.5, 3.0], (args.points, 3))
    cad.locate_cells(d3=p[:10, 0], r2=p[:10, 1], d4=p[:10, 2])  # warm up (the CAD, the tables)
    print(f"load average at start: {os.getloadavg()[0]:.2f}")
    t0 = time.perf_counter()
    cad.locate_cells(d3=p[:, 0], r2=p[:, 1], d4=p[:, 2], on_boundary="mark")
    many = (time.perf_counter() - t0) / args.points
    t0 = time.perf_counter()
    for d3, r2, d4 in p[: args.exact]:
        try:
            cad.locate_cell(d3=d3, d4=d4, r2=r2)
        except ValueError:
            pass
    one = (time.perf_counter() - t0) / args.exact
    _, ok = locate_many._float_labels(p[:, 0], p[:, 1], p[:, 2])
    q = p[~ok]
    _, ok2 = locate_many._float_labels(q[:, 0], q[:, 1], q[:, 2], rounded=True)
    exact = np.count_nonzero(~ok2)
    print(f"locate_cells, {args.points} points: {many * 1e6:.1f} us/point (float sums undecided: "
          f"{q.shape[0]} points, {100 * q.shape[0] / args.points:.3f}%; of those, left to locate_cell: "
          f"{exact}, {100 * exact / args.points:.3f}%)")
    print(f"locate_cell, {args.exact} points: {one * 1e3:.1f} ms/point; ratio {one / many:.0f}")
    print(f"load average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
