"""The one timer of the benchmarks (run as scripts: ``python benchmarks/bench_*.py``)."""

from __future__ import annotations

import time
from typing import Callable

import numpy as np


def best_of(fn: Callable[[], object], repeat: int = 5) -> float:
    """The best wall time, in seconds, of ``repeat`` calls of ``fn``."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def per_call(fn: Callable[[object], object], items) -> tuple[np.ndarray, np.ndarray, list]:
    """Wall and CPU seconds of ``fn(item)`` for each item (arrays, in order), and the results."""
    wall, cpu, out = [], [], []
    for item in items:
        t0, c0 = time.perf_counter(), time.process_time()
        out.append(fn(item))
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return np.array(wall), np.array(cpu), out


def measured(figures: dict[str, Callable[[], float]]) -> dict[str, float]:
    """Each figure's value in seconds; a figure whose function the library
    lacks (``ImportError``/``AttributeError``) is left out (``compare.py``
    reports it as new)."""
    out = {}
    for name, fn in figures.items():
        try:
            out[name] = float(fn())
        except (ImportError, AttributeError):
            continue
    return out
