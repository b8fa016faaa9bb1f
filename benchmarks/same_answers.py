"""Whether this tree answers exactly as a base revision does (run by hand before a speed change lands).

    .venv/bin/python benchmarks/same_answers.py                 # base: HEAD~1
    .venv/bin/python benchmarks/same_answers.py --base main --family 2000 --offset 500

A change made for speed must not change an answer.  Seeded manipulators are
classified by each tree in a fresh process (``PYTHONPATH`` at that tree's
``src``; the base checked out in a temporary ``git worktree``, removed at the
end): for each, the ``repr`` of the whole :class:`Classification` (every
field, the sides included) or of the :class:`UnresolvedError` (its message,
surfaces and sides), and the ``repr`` of the regions of
:func:`workspace_regions` (their samples to the bit) and of the sweep's levels.
The records are compared string for string; the differing points are
printed.  Exit status 1 when any record differs.

The samples: the 200 manipulators of ``bench_library`` and further seeded
uniform draws in ``[0.05, 3]^3`` (``--family`` in all), draws in the dense
atlas box, points exactly on ``d3 = d4`` (where the sides are classified) and
the eight of the paper's Table 4; with an offset, the 200 of ``bench_offset``,
draws with ``r3`` uniform in ``[-3, 3]`` (``--offset`` in all) and points on
``d4^2 = d3^2 + r2^2``.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def _samples(n_family: int, n_offset: int) -> list[tuple[float, ...]]:
    """The seeded manipulators, as tuples ``(d3, d4, r2)`` or ``(d3, d4, r2, r3)``."""
    sys.path.insert(0, str(HERE))
    import bench_library  # noqa: PLC0415 (the benchmarks' draws, from this tree)
    import bench_offset  # noqa: PLC0415

    out = [tuple(m.params) for m in bench_library._draws()[1]]
    out += [tuple(q) for q in bench_library.PAPER]
    rng = np.random.default_rng(20261218)
    box = rng.uniform([1e-5, 1e-5, 1e-5], [3.0, 3.0, 1.5], (100, 3))  # the dense atlas box
    on_d3_d4 = rng.uniform(0.05, 3.0, (50, 2))
    out += [tuple(q) for q in box] + [(a, a, b) for a, b in on_d3_d4]
    n_rest = max(0, n_family - len(out))
    out += [tuple(q) for q in rng.uniform(0.05, 3.0, (n_rest, 3))]
    off = [(m.d3, m.d4, m.r2, m.r3) for m in bench_offset._draws()]
    line = rng.uniform(0.05, 3.0, (25, 2))
    off += [(a, float(np.sqrt(a * a + b * b)), b, 0.5) for a, b in line]
    n_rest = max(0, n_offset - len(off))
    q = rng.uniform(0.05, 3.0, (n_rest, 3))
    r3 = rng.uniform(-3.0, 3.0, n_rest)
    off += [(*row, r) for row, r in zip(q, r3) if r != 0.0]
    return [tuple(float(v) for v in p) for p in out + off]


def _record(p: tuple[float, ...]) -> str:
    from cuspidal import Manipulator, UnresolvedError, classify, workspace_regions  # noqa: PLC0415

    try:
        c = repr(classify(p))
    except UnresolvedError as exc:
        c = f"UnresolvedError({str(exc)!r}, {exc.surfaces_on!r}, {exc.sides!r})"
    except (RuntimeError, ValueError) as exc:
        c = f"{type(exc).__name__}({exc})"
    try:
        r = workspace_regions(Manipulator(*p))
        w = repr(r.regions) + repr(np.asarray(r.levels, dtype=float).tolist())
    except (RuntimeError, ValueError) as exc:
        w = f"{type(exc).__name__}({exc})"
    return c + " | " + w


def _child(n_family: int, n_offset: int, out: Path) -> None:
    out.write_text(json.dumps([[p, _record(p)] for p in _samples(n_family, n_offset)]))


def _run(tree: Path, n_family: int, n_offset: int, out: Path) -> list:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"), PYTHONHASHSEED="0")
    cmd = [sys.executable, str(Path(__file__).resolve()), "--child", str(out),
           "--family", str(n_family), "--offset", str(n_offset)]
    done = subprocess.run(cmd, env=env, cwd=tree, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"the records of {tree} failed:\n{done.stderr[-2000:]}")
    return json.loads(out.read_text())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", default="HEAD~1", help="the git revision to compare with")
    ap.add_argument("--family", type=int, default=2000, help="manipulators with r3 = 0")
    ap.add_argument("--offset", type=int, default=500, help="manipulators with r3 != 0")
    ap.add_argument("--child", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child is not None:
        _child(args.family, args.offset, args.child)
        return
    from compare import base_tree  # noqa: PLC0415 (the temporary worktree of compare.py)

    with base_tree(args.base) as (wt, sha):
        old = _run(wt, args.family, args.offset, wt.parent / "base.json")
        new = _run(ROOT, args.family, args.offset, wt.parent / "current.json")
    if [p for p, _ in old] != [p for p, _ in new]:
        raise SystemExit("the two trees drew different samples")
    diff = [(p, a, b) for (p, a), (_, b) in zip(old, new) if a != b]
    n_off = sum(len(p) == 4 for p, _ in new)
    unresolved = sum("UnresolvedError" in r.split(" | ")[0] for _, r in new)
    print(f"current tree against {args.base} ({sha}): {len(new)} manipulators "
          f"({len(new) - n_off} with r3 = 0, {n_off} with r3 != 0; {unresolved} unresolved in both "
          f"or either), {len(diff)} records differ")
    for p, a, b in diff[:10]:
        print(f"  {p}:\n    base    {a[:400]}\n    current {b[:400]}")
    sys.exit(1 if diff else 0)


if __name__ == "__main__":
    main()
