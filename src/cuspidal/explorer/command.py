"""The static data of the book's explorer page (``book/11_explorer.ipynb``).

The command line of :mod:`cuspidal.explorer` (``python -m cuspidal.explorer``, ``make explorer``).
"""
from __future__ import annotations

import argparse

from .key import write_key
from .slices import SLICE_D3, write_slices
from .sweep_video import write_sweep
from .view3d import write_space3d

__all__ = ["main"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cuspidal.explorer", description=__doc__.split("\n")[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", choices=("slices", "space3d", "sweep"), default=None)
    ap.add_argument("--d3", type=float, nargs="*", default=None, help="slices to compute (default: all five)")
    args = ap.parse_args(argv)
    out = [write_key()]
    if args.only in (None, "space3d"):
        out.append(write_space3d())
    if args.only in (None, "slices"):
        out += write_slices(args.workers, tuple(args.d3) if args.d3 else SLICE_D3)
    if args.only in (None, "sweep"):
        out += write_sweep(args.workers)
    for p in out:
        print(f"wrote {p} ({p.stat().st_size / 1e3:.0f} kB)")
    return 0
