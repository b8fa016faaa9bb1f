"""The explorer's 3D view: the CAD's surfaces, the cell samples, Table 4's examples."""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from cuspidal import cad
from cuspidal.base import paths
from cuspidal.base.tolerances import IMAG_TOL

from .data import write_data
from .polylines import round4
from .slices import D4_MAX, R2_MAX

__all__ = ["space3d", "write_space3d"]


def space3d(n_d3: int = 49, n_r2: int = 25) -> dict:
    """Separating surfaces, cell samples and Table 4's examples, for plotly ``surface``/``scatter3d``."""
    import sympy as sp

    raw = json.loads(paths.data_file("atlas_surfaces.json").read_text(encoding="utf-8"))
    s3, s2, s4 = sp.symbols("d3 r2 d4")
    d3s = (np.arange(n_d3) + 0.5) * 2.4 / n_d3
    r2s = (np.arange(n_r2) + 0.5) * R2_MAX / n_r2
    surfaces = []
    for name, e in sorted(raw["level3"].items()):
        p = sp.Poly(sp.sympify(e, locals={"d3": s3, "r2": s2, "d4": s4}), s4)
        cf = [sp.lambdify((s3, s2), c, "numpy") for c in p.all_coeffs()]
        roots = {}
        for a, d3 in enumerate(d3s):
            for b, r2 in enumerate(r2s):
                c = np.array([float(f(d3, r2)) for f in cf])
                c = c[np.flatnonzero(np.abs(c) > 0)[0]:] if np.any(c) else c
                rt = np.roots(c) if c.size > 1 else np.array([])
                real = np.sort(rt[np.abs(rt.imag) <= IMAG_TOL * (1 + np.abs(rt.real))].real)
                roots[(a, b)] = real[(real > 0) & (real < D4_MAX)]
        for rank in range(max(len(v) for v in roots.values())):
            z = [[(round4(roots[(a, b)][rank]) if len(roots[(a, b)]) > rank else None)
                  for a in range(n_d3)] for b in range(n_r2)]
            surfaces.append({"name": name, "rank": rank, "z": z})
    zones = sorted(raw["zones"].items(), key=lambda kv: kv[1])
    cells = [{"label": f"({c.i},{c.j},{c.k})", "p": [round4(c.d3), round4(c.r2), round4(c.d4)]}
             for c in cad.cells()]
    examples = []
    with open(paths.data_file("table4.csv"), encoding="utf-8", newline="") as fh:
        for r in csv.DictReader(fh):
            examples.append({"fig": r["fig"], "p": [float(r["d3"]), float(r["r2"]), float(r["d4"])]})
    return {"d3": [round4(v) for v in d3s], "r2": [round4(v) for v in r2s], "surfaces": surfaces,
            "zones": [{"name": n, "d3": round4(v)} for n, v in zones], "cells": cells,
            "examples": examples}


def write_space3d() -> Path:
    """Write :func:`space3d` as ``book/explorer/space3d.js``."""
    return write_data("space3d", space3d())
