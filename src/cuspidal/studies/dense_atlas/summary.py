"""Findings of a dense atlas: volume shares, mixed cells, the comparison with the samples."""
from __future__ import annotations

import json
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

from cuspidal.base import paths

from .grid import BOX
from .rows import COLUMNS

__all__ = ["PROPERTIES", "family", "summarise", "write_summary", "write_downsampled"]

#: Properties whose constancy on each cell the summary checks.
PROPERTIES = ("n_cusps", "n_ik_max", "generic", "homotopy", "n_aspects_merged", "n_nodes", "void")


def family(n_cusps, n_ik_max, generic) -> str:
    """The class of the paper's Tables 1-3: ``'4 cusps, quaternary, generic'`` etc."""
    kind = {2: "binary", 4: "quaternary"}.get(int(n_ik_max), "?")
    return f"{int(n_cusps)} cusps, {kind}, {'generic' if int(generic) else 'non-generic'}"


def _homogeneity_reference() -> dict:
    """``{(i, j, k): {property: values}}`` of the non-constant rows of data/homogeneity.csv."""
    import csv

    out: dict = defaultdict(dict)
    f = paths.data_file("homogeneity.csv")
    if not f.is_file():
        return {}
    with open(f, encoding="utf-8", newline="") as fh:
        for r in csv.DictReader(fh):
            if r["constant"] != "true":
                out[(int(r["i"]), int(r["j"]), int(r["k"]))][r["property"]] = r["values"]
    return dict(out)


def summarise(atlas: dict, n: int) -> dict:
    """Volume shares and homogeneity findings of an atlas (``{column: array}``).

    Every grid point stands for the same volume ``|BOX| / n^3``, so a share is
    a fraction of the grid points.  Shares are of the classified points
    (status ``ok`` or ``degenerate``); the unresolved and failed points are
    counted apart.
    """
    status = np.asarray(atlas["status"]).astype(str)
    ok = np.isin(status, ["ok", "degenerate"])
    total = len(status)
    fams = [family(c, q, g) for c, q, g in zip(atlas["n_cusps"][ok], atlas["n_ik_max"][ok],
                                               atlas["generic"][ok])]
    fam_counts = Counter(fams)
    hom = [h if h else "-" for h in np.asarray(atlas["homotopy"]).astype(str)[ok]]
    hom_counts = Counter(hom)
    labels = list(zip(atlas["i"].tolist(), atlas["j"].tolist(), atlas["k"].tolist()))
    cell_counts = Counter(labels)
    per_cell = _per_cell_values(atlas, ok, labels)
    mixed = _mixed_cells(per_cell)
    comparison = _compare_with_samples(mixed, per_cell, _homogeneity_reference())
    n_ok = int(ok.sum())

    def share(c):
        return round(c / n_ok, 6) if n_ok else None

    return {
        "n": n,
        "box": {k: list(v) for k, v in BOX.items()},
        "points": total,
        "status": dict(sorted(Counter(status.tolist()).items())),
        "classes": {k: {"points": v, "share": share(v)} for k, v in sorted(fam_counts.items())},
        "homotopy": {k: {"points": v, "share": share(v)} for k, v in sorted(hom_counts.items())},
        "cells_hit": len([lab for lab in cell_counts if 0 not in lab]),
        "points_on_boundaries": int(sum(v for lab, v in cell_counts.items() if 0 in lab)),
        "cells": {f"{i},{j},{k}": {"points": v, "share": round(v / total, 6)}
                  for (i, j, k), v in sorted(cell_counts.items()) if 0 not in (i, j, k)},
        "mixed_cells": {f"{i},{j},{k}": props for (i, j, k), props in mixed.items()},
        "comparison_with_homogeneity_csv": comparison,
        "unresolved": [
            {"d3": float(atlas["d3"][m]), "r2": float(atlas["r2"][m]), "d4": float(atlas["d4"][m]),
             "message": str(atlas["message"][m])[:160]}
            for m in np.flatnonzero(~ok)[:50]
        ],
    }


def _per_cell_values(atlas: dict, ok: np.ndarray, labels: list) -> dict:
    """``{cell: {property: Counter of values}}`` over the classified points inside a cell."""
    per_cell: dict = defaultdict(lambda: defaultdict(Counter))
    for m, lab in enumerate(labels):
        if not ok[m] or 0 in lab:
            continue
        for p in PROPERTIES:
            v = atlas[p][m]
            per_cell[lab][p][str(v) if not isinstance(v, bytes) else v.decode()] += 1
    return per_cell


def _mixed_cells(per_cell: dict) -> dict:
    """``{cell: {property: {value: points}}}`` of the properties not constant on a cell."""
    mixed = {}
    for lab in sorted(per_cell):
        props = {p: dict(sorted(c.items())) for p, c in per_cell[lab].items() if len(c) > 1}
        if props:
            mixed[lab] = props
    return mixed


def _compare_with_samples(mixed: dict, per_cell: dict, ref: dict) -> dict:
    """Per property: the mixed cells of the grid against those of ``data/homogeneity.csv``."""
    comparison = {}
    for p in PROPERTIES:
        grid_mixed = {lab for lab, props in mixed.items() if p in props}
        ref_p = p if p != "n_aspects_merged" else "n_aspects_merged"
        ref_mixed = {lab for lab, props in ref.items() if ref_p in props}
        hit = {lab for lab in per_cell}
        comparison[p] = {
            "grid_mixed": len(grid_mixed),
            "samples_mixed": len(ref_mixed),
            "both": len(grid_mixed & ref_mixed),
            "grid_only": [list(x) for x in sorted(grid_mixed - ref_mixed)],
            "samples_only_hit_by_grid": [list(x) for x in sorted((ref_mixed - grid_mixed) & hit)],
            "samples_only_missed_by_grid": [list(x) for x in sorted(ref_mixed - hit)],
        }
    return comparison


def write_summary(atlas: dict, n: int, target: Path) -> Path:
    """Write :func:`summarise` as sorted, indented JSON (deterministic: no timing in it)."""
    s = summarise(atlas, n)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(json.dumps(s, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return target


def write_downsampled(atlas: dict, n: int, step: int, target: Path) -> Path:
    """Every ``step``-th grid value along each axis, as a CSV (the committed copy)."""
    import csv
    import io

    a, rest = np.divmod(atlas["idx"], n * n)
    b, c = np.divmod(rest, n)
    keep = (a % step == step // 2) & (b % step == step // 2) & (c % step == step // 2)
    cols = [k for k in COLUMNS if k not in ("message",)]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for m in np.flatnonzero(keep):
        w.writerow([f"{atlas[k][m]:.12g}" if k in ("d3", "r2", "d4") else
                    (atlas[k][m].decode() if isinstance(atlas[k][m], bytes) else atlas[k][m])
                    for k in cols])
    target.write_text(buf.getvalue(), encoding="utf-8")
    return target
