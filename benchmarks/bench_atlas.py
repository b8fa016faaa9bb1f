"""Throughput of the dense atlas (not a test: run it by hand, on a quiet machine).

    .venv/bin/python benchmarks/bench_atlas.py [--points 300] [--n 12] [--out data/dense_atlas/bench.json]

Measures manipulators per second of the atlas's unit of work
(:func:`cuspidal.studies.dense_atlas.classify_rows`: ``classify`` plus the cell label)
in one process, then of a whole ``n^3`` run on a dask ``LocalCluster`` of 2
single-threaded workers (scheduler, transfers and parquet writes included),
and extrapolates the wall time of the ``100^3`` atlas on 2 and on 64 cores
(linear scaling at the measured per-worker rate of the cluster run; the tasks
are independent, so the only shared cost is the client writing the chunks,
about 1 ms per 1000 rows).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

from cuspidal.studies import dense_atlas


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=300, help="points of the single-process run")
    ap.add_argument("--n", type=int, default=12, help="grid of the LocalCluster run (n^3 points)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)

    load0 = os.getloadavg()
    single = dense_atlas.single_process_rate(args.points)
    print(f"one process: {single:.1f} manipulators/s ({1e3 / single:.1f} ms each)")
    with tempfile.TemporaryDirectory() as tmp:
        info = dense_atlas.run(args.n, out=Path(tmp) / "bench.parquet", workers=args.workers,
                               chunk=max(50, args.n**3 // (8 * args.workers)), progress=False)
    cluster = info["rate_per_s"]
    per_worker = cluster / info["workers"]
    print(f"LocalCluster ({info['workers']} workers): {cluster:.1f} manipulators/s over "
          f"{info['points']} points in {info['wall_s']:.1f} s")
    full = 100**3
    res = {
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                    "load_average_at_start": [round(x, 2) for x in load0],
                    "load_average_at_end": [round(x, 2) for x in os.getloadavg()]},
        "single_process": {"points": args.points, "rate_per_s": round(single, 2)},
        "local_cluster": {"n": args.n, "points": info["points"], "workers": info["workers"],
                          "wall_s": info["wall_s"], "rate_per_s": cluster,
                          "speedup_over_one_process": round(cluster / single, 2)},
        "extrapolation_100_cubed": {
            "points": full,
            "hours_one_process": round(full / single / 3600, 2),
            "hours_local_cluster": round(full / cluster / 3600, 2),
            # 64 workers at the per-worker rate of the LocalCluster run (pessimistic
            # on a loaded machine) and at the single-process rate (one quiet core each)
            "minutes_64_cores": round(full / (64 * per_worker) / 60, 1),
            "minutes_64_cores_at_single_process_rate": round(full / (64 * single) / 60, 1),
        },
        "date": time.strftime("%Y-%m-%d"),
    }
    print(json.dumps(res, indent=1))
    if args.out:
        args.out.write_text(json.dumps(res, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
