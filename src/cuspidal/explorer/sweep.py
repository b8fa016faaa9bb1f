"""The d4 sweep through the stack of seven cells of zone 4: its values, states and events.

Its states with the cells holding them (:func:`column_rows`) are also in
``data/sweep_column.csv`` (``cuspidal data column``, part of ``make data``),
which the chapter on the parameter atlas reads (:func:`read_column`).
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from cuspidal.base import paths, tables
from cuspidal.base.tolerances import IMAG_TOL, SWEEP_GAP
from cuspidal.cad.locate import locate_cell
from cuspidal.classification.classify import classify
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.symbolic_family import SYM
from cuspidal.singular import surfaces

from .slices import D4_MAX

__all__ = ["SWEEP_D3", "SWEEP_R2", "SWEEP_ROLES", "COLUMN_FILE", "COLUMN_COLUMNS", "in_cad", "named_roots",
           "sweep_values",
           "sweep_state", "sweep_events", "column_rows", "write_column", "read_column"]

#: The column of the sweep: zone 4, over the point of Table 4 (d).
SWEEP_D3, SWEEP_R2 = 1.36, 0.35
#: The file of ``data/`` with the states of the sweep and their cells.
COLUMN_FILE = "sweep_column.csv"
#: Its columns: ``d4`` (a value of :func:`sweep_values`), the cell ``(i, j, k)`` of the CAD
#: holding it (:func:`cuspidal.cad.locate_cell`), the fields of :func:`sweep_state`
#: (empty when ``error``, the name of the exception, is not).
_STATE_FIELDS = ("n_cusps", "n_nodes", "n_ik_max", "n_regions", "generic", "n_aspects")
COLUMN_COLUMNS = ("d4", "i", "j", "k", *_STATE_FIELDS, "error")


#: The roles of the catalogue's surfaces that the sweep marks: the level-3 surfaces of the
#: CAD (``"cusps"``) and the two where other properties change (``d4 = d3``, the nodes at z = 0).
SWEEP_ROLES = ("cusps", "genericity", "nodes")


def in_cad(name: str) -> bool:
    """Whether the catalogue's surface ``name`` is a level-3 surface of the CAD.

    >>> in_cad("cusp_on_z0_minus"), in_cad("d4_eq_d3")
    (True, False)
    """
    return 3 in surfaces.surface(name).levels


def named_roots(d3: float, r2: float, other: bool = False) -> list[tuple[float, str]]:
    """Positive roots in ``d4`` of each level-3 surface of the CAD at ``(d3, r2)``, with names.

    The surfaces are those of the catalogue (:mod:`cuspidal.singular.surfaces`), one entry per
    surface: an alias (such as the tangency of the lines ``F1`` with ``F2``, which is ``G-``)
    is not a second surface.  With ``other``, also those of the surfaces where other properties
    change and which the CAD does not use (``d4_eq_d3``, ``nodes_on_z0``: :func:`in_cad` is
    False).  The names are the catalogue's (:func:`cuspidal.singular.surfaces.symbol` gives
    the book's).

    >>> [n for _, n in named_roots(1.36, 0.35)][-1]
    'cusp_on_z0_minus'
    """
    s3, s4, s2 = SYM.d3, SYM.d4, SYM.r2
    out = []
    for name in surfaces.names(SWEEP_ROLES if other else ("cusps",)):
        p = sp.Poly(surfaces.surface(name).polynomial.subs({s3: d3, s2: r2}), s4)
        if p.degree() < 1:
            continue
        for r in np.roots([float(c) for c in p.all_coeffs()]):
            if abs(r.imag) <= IMAG_TOL * (1 + abs(r.real)) and r.real > 0:
                out.append((float(r.real), name))
    return sorted(out)


def sweep_values(d3: float = SWEEP_D3, r2: float = SWEEP_R2, n: int = 96) -> tuple[np.ndarray, list]:
    """``d4`` values of the sweep and the crossed surfaces ``[(d4, name), ...]``.

    ``n`` regular values from just above 0 to past the last root, plus five
    values inside every cell thinner than three regular steps, so that each of
    the seven cells is seen.
    """
    roots = named_roots(d3, r2, other=True)
    cad_roots = [r for r, n in roots if in_cad(n)]
    top = cad_roots[-1] * 1.25 if cad_roots else D4_MAX
    roots = [(r, n) for r, n in roots if r < top]
    vals = list((np.arange(n) + 0.5) * top / n)
    edges = [0.0] + [r for r, _ in roots] + [top]
    step = top / n
    for a, b in zip(edges[:-1], edges[1:]):
        if b - a < 3 * step:
            vals.extend(a + (b - a) * np.array([0.1, 0.3, 0.5, 0.7, 0.9]))
    vals = np.array(sorted(set(np.round(vals, 6))))
    cuts = np.array([r for r, _ in roots])
    vals = vals[[not (cuts.size and np.min(np.abs(cuts - v)) < SWEEP_GAP) for v in vals]]
    return vals, roots


def sweep_state(d4: float) -> dict:
    """The classification of the sweep's manipulator at ``d4`` (``{"d4", "error"}`` if it fails)."""
    try:
        c = classify(Manipulator(d3=SWEEP_D3, d4=d4, r2=SWEEP_R2))
        return {"d4": d4, "n_cusps": c.n_cusps, "n_nodes": c.n_nodes, "n_ik_max": c.n_ik_max,
                "n_regions": c.n_regions, "generic": c.generic, "n_aspects": c.n_aspects}
    except Exception as exc:  # noqa: BLE001
        return {"d4": d4, "error": f"{type(exc).__name__}"}


def sweep_events(states: list[dict], roots: list, cells: list | None = None) -> list[dict]:
    """Where a property changes between consecutive frames, with the surfaces crossed.

    ``roots`` are :func:`named_roots` (with ``other``): each surface of the catalogue once, so
    that an event lists every surface crossed between its two frames once.  With ``cells``
    (the CAD cell of each state, or None), each event also carries the cells of its frames.
    """
    events = []
    cells = cells if cells is not None else [None] * len(states)
    for (a, ca), (b, cb) in zip(zip(states[:-1], cells[:-1]), zip(states[1:], cells[1:])):
        if "error" in a or "error" in b:
            continue
        changed = {k: [a[k], b[k]] for k in _STATE_FIELDS if a[k] != b[k]}
        if not changed:
            continue
        between = [(r, n) for r, n in roots if a["d4"] < r < b["d4"]]
        events.append({"d4_before": a["d4"], "d4_after": b["d4"], "changes": changed,
                       "cells": [ca, cb],
                       "surfaces": [{"d4": round(r, 6), "name": n} for r, n in between]})
    return events


def column_rows() -> list[dict]:
    """Each value of :func:`sweep_values` with its :func:`sweep_state` and its cell (exact)."""
    rows = []
    for v in sweep_values()[0].tolist():
        state = sweep_state(v)
        i, j, k = locate_cell(d3=SWEEP_D3, d4=v, r2=SWEEP_R2)
        rows.append({"d4": v, "i": i, "j": j, "k": k, **{f: state.get(f) for f in _STATE_FIELDS},
                     "error": state.get("error", "")})
    return rows


def write_column() -> str:
    """Write ``data/sweep_column.csv`` (:func:`column_rows`); returns its path."""
    return tables.write_csv(paths.data_file(COLUMN_FILE), column_rows(), COLUMN_COLUMNS)


def read_column() -> list[dict]:
    """``data/sweep_column.csv``: one dict per value, ``{"d4", "cell", "state"}``, the state as
    :func:`sweep_state` returns it (``{"d4", "error"}`` for a failed one)."""
    out = []
    for r in tables.read_csv(paths.data_file(COLUMN_FILE)):
        d4 = float(r["d4"])
        if r["error"]:
            state = {"d4": d4, "error": r["error"]}
        else:
            state = {"d4": d4, **{f: r[f] == tables.FULL.true if f == "generic" else int(r[f])
                                  for f in _STATE_FIELDS}}
        out.append({"d4": d4, "cell": (int(r["i"]), int(r["j"]), int(r["k"])), "state": state})
    return out
