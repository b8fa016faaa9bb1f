"""A dense atlas of the parameter box, classified point by point on dask.distributed.

The command line of :mod:`cuspidal.studies.dense_atlas` (``python -m cuspidal.studies.dense_atlas``).
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from .dask_run import default_output, read, run
from .grid import CHUNK
from .summary import write_downsampled, write_summary

__all__ = ["main"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cuspidal.studies.dense_atlas", description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100, help="points per axis (default 100: 10^6 points)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster processes (default 2)")
    ap.add_argument("--scheduler", default=None, help="address of an existing dask scheduler")
    ap.add_argument("--chunk", type=int, default=CHUNK, help=f"points per task (default {CHUNK})")
    ap.add_argument("--out", type=Path, default=None, help="parquet file (default data/dense_atlas/atlas_N<n>.parquet)")
    ap.add_argument("--summary", type=Path, default=None,
                    help="summary JSON (default: beside the parquet file)")
    ap.add_argument("--downsample", type=int, default=0,
                    help="also write every k-th point per axis as CSV beside the summary")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    out = args.out or default_output(args.n)
    timing = run(args.n, out=out, scheduler=args.scheduler, workers=args.workers, chunk=args.chunk,
                 progress=not args.no_progress)
    print(json.dumps(timing))
    atlas = read(out)
    summary = args.summary or out.with_suffix(".summary.json")
    write_summary(atlas, args.n, summary)
    timing_file = out.with_suffix(".timing.json")
    timing_file.write_text(json.dumps(timing, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {out} ({out.stat().st_size / 1e6:.2f} MB) and {summary}")
    if args.downsample:
        t = summary.with_name(f"dense_atlas_N{args.n}_every{args.downsample}.csv")
        write_downsampled(atlas, args.n, args.downsample, t)
        print(f"wrote {t}")
    return 0
