"""The benchmarks' figures of this tree against a base revision, measured in one run.

    .venv/bin/python benchmarks/compare.py            # base: HEAD~1
    BENCH_BASE=<rev> .venv/bin/python benchmarks/compare.py
    .venv/bin/python benchmarks/compare.py --base <rev> --rounds 3

The base revision is checked out into a temporary ``git worktree`` (removed
at the end, whatever happens).  Every module ``benchmarks/bench_*.py`` of
*this* tree that defines ``figures()`` (a dict ``name -> seconds``) is run in
a fresh process for each tree in turn, base and current alternately,
``--rounds`` times, with ``PYTHONPATH`` pointing at that tree's ``src``: the
same measuring code on both libraries, so a ratio compares the libraries.
A figure whose function the base lacks (``ImportError``/``AttributeError``)
is reported as ``new``.  One line per figure: the base's and the current
tree's medians over the rounds, and their ratio current / base (below 1:
faster).  The machine is shared: the ratio, measured pair by pair in one
run, is the figure to quote.  Nothing is written outside the temporary
directory.
"""
from __future__ import annotations

import argparse
import contextlib
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def bench_modules() -> list[Path]:
    """The benchmark modules of this tree that define ``figures()``."""
    return [p for p in sorted(HERE.glob("bench_*.py")) if "def figures(" in p.read_text()]


def _child(module: Path) -> None:
    """Run ``figures()`` of ``module`` and print them as JSON (``None``: missing in this tree)."""
    sys.path.insert(0, str(HERE))
    spec = importlib.util.spec_from_file_location(module.stem, module)
    try:
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        figs = mod.figures()
    except (ImportError, AttributeError) as exc:  # the library of this tree lacks a function
        figs = {"__missing__": f"{type(exc).__name__}: {exc}"}
    print(json.dumps(figs))


def _run(tree: Path, module: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"), PYTHONHASHSEED="0")
    out = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--child", str(module)],
                         env=env, cwd=tree, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        raise RuntimeError(f"{module.name} failed in {tree}:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def _fmt(v: float) -> str:
    return f"{v * 1e3:9.2f} ms" if v < 1.0 else f"{v:9.3f} s "


@contextlib.contextmanager
def base_tree(base: str):
    """``(path, short sha)`` of a temporary ``git worktree`` of ``base`` (removed at the end)."""
    sha = subprocess.run(["git", "rev-parse", "--short", base], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.strip()
    tmp = Path(tempfile.mkdtemp(prefix="cuspidal-bench-"))
    wt = tmp / "base"
    try:
        subprocess.run(["git", "worktree", "add", "--detach", "--quiet", str(wt), sha], cwd=ROOT,
                       check=True, capture_output=True)
        yield wt, sha
    finally:
        removed = subprocess.run(["git", "worktree", "remove", "--force", str(wt)], cwd=ROOT,
                                 capture_output=True, check=False).returncode == 0
        shutil.rmtree(tmp, ignore_errors=True)
        if not removed:  # the checkout failed half-way: forget its record
            subprocess.run(["git", "worktree", "prune"], cwd=ROOT, capture_output=True, check=False)


def compare(base: str, rounds: int) -> list[str]:
    """The lines of the comparison (``base`` a git revision)."""
    lines = []
    with base_tree(base) as (wt, sha):
        for module in bench_modules():
            runs: dict[str, list[dict]] = {"base": [], "current": []}
            for _ in range(rounds):  # alternately, so a drift of the machine hits both
                runs["base"].append(_run(wt, module))
                runs["current"].append(_run(ROOT, module))
            names = list(dict.fromkeys(k for r in runs["current"] for k in r if k != "__missing__"))
            for name in names:
                cur = float(np.median([r[name] for r in runs["current"]]))
                if all(name in r for r in runs["base"]):
                    old = float(np.median([r[name] for r in runs["base"]]))
                    lines.append(f"{name:44s} base {_fmt(old)}  current {_fmt(cur)}  "
                                 f"ratio {cur / old:5.2f}")
                else:
                    lines.append(f"{name:44s} base       new     current {_fmt(cur)}")
    return [f"current tree against {base} ({sha}), medians of {rounds} alternating rounds:"] + lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", default=os.environ.get("BENCH_BASE", "HEAD~1"),
                    help="the git revision to compare with (default $BENCH_BASE or HEAD~1)")
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds (default 3)")
    ap.add_argument("--child", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child is not None:
        _child(args.child)
        return
    if args.rounds < 1:
        ap.error(f"--rounds must be >= 1; got {args.rounds}")
    print("\n".join(compare(args.base, args.rounds)))


if __name__ == "__main__":
    main()
