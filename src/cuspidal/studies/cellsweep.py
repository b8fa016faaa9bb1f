"""The cells of the CAD classified: representatives, points drawn inside the
cells, homogeneity (paper, Section 4: "one test point in each cell").

1. :func:`classify_cells` classifies a good representative of every cell of
   :func:`cuspidal.cad.cells` (``data/classification.csv``): the CAD's sample
   point unless it is within :data:`~cuspidal.base.tolerances.REPRESENTATIVE_TOL`
   of a surface where a property changes (:func:`representative_issues`),
   including ``G0: d4 = d3``, where the ``F1`` lines appear, which is not in
   the CAD (:func:`property_surface_distances`; the tangency of the ``F1`` lines to
   ``F2``, where the crossing points change, is the CAD's ``cusp_on_z0_minus``
   and ``cusp_on_z0_plus``);
2. :func:`sweep` draws seeded points inside every cell, membership checked
   exactly by :func:`cuspidal.cad.locate_cell`, and classifies them
   (``data/samples.csv``);
3. :func:`homogeneity` says, per cell and property, whether the property is
   constant (``data/homogeneity.csv``);
4. :func:`write_split_cells` writes the cells cut, exactly, by a surface
   across which a property changes (:func:`cuspidal.cad.split_cells`,
   ``data/split_cells.csv``); :func:`mixed_cells` lists the cells the sweep
   found mixed, to compare.

The points inside a cell (:func:`cell_fibres`, :func:`draw_samples`) are
drawn by :mod:`cuspidal.studies.cell_samples`.  The comparison with the paper is
:mod:`cuspidal.studies.comparison`; ``cuspidal data`` (:mod:`cuspidal.cli.command`) writes
the files.
"""
from __future__ import annotations

import multiprocessing as mp
from collections import Counter
from fractions import Fraction
from typing import Iterable, Sequence

import numpy as np

from cuspidal import cad
from cuspidal.base import paths, tables
from cuspidal.base.tolerances import REPRESENTATIVE_TOL
from cuspidal.classification.classify import classify
from cuspidal.classification.result import Classification
from cuspidal.singular import surfaces
from cuspidal.studies.cell_samples import _stacks, cell_fibres, draw_samples

__all__ = [
    "PROPERTIES",
    "CLASSIFICATION_COLUMNS",
    "SAMPLE_COLUMNS",
    "HOMOGENEITY_COLUMNS",
    "DEFAULT_SEED",
    "DEFAULT_N",
    "UNRESOLVED",
    "class_label",
    "classification_row",
    "property_surface_distances",
    "representative_issues",
    "cad_cells",
    "read_cells",
    "classify_cells",
    "sweep",
    "homogeneity",
    "SPLIT_COLUMNS",
    "SPLIT_PROPERTIES",
    "write_split_cells",
    "mixed_cells",
]

#: Properties classified for each manipulator (columns of the CSV files).
PROPERTIES = ("n_cusps", "n_ik_max", "generic", "n_aspects", "n_aspects_merged",
              "homotopy", "n_nodes", "void")
CLASSIFICATION_COLUMNS = ("i", "j", "k", "d3", "r2", "d4", *PROPERTIES, "degenerate", "note")
SAMPLE_COLUMNS = ("i", "j", "k", "sample", "d3", "r2", "d4", *PROPERTIES, "degenerate", "status")
HOMOGENEITY_COLUMNS = ("i", "j", "k", "property", "n_samples", "constant", "values",
                       "counts", "representative")

#: Columns of ``data/split_cells.csv``.
SPLIT_COLUMNS = ("i", "j", "k", "surface")
#: The properties of the paper's classification that ``d4 = d3`` (a surface of
#: :data:`cuspidal.cad.PROPERTY_SURFACES`) changes: the F1 lines appear, and
#: with them genericity, aspects and the homotopy class change.
SPLIT_PROPERTIES = ("generic", "n_aspects", "n_aspects_merged", "homotopy")

DEFAULT_SEED = 20030601
DEFAULT_N = 50

#: Status of a sample whose cusps have no 4-solution region next to them.
UNRESOLVED = ("unresolved: cusps but no 4-solution region found (the region next to the "
              "cusps is below the resolution of workspace_regions)")


# --- one classification, one row ------------------------------------------------

def class_label(c: Classification) -> str:
    """The 'Class' column of Table 4: ``'binary'``, ``'n.g.'`` or the homotopy class.

    The paper gives the homotopy class for generic quaternary manipulators
    only (Section 2.4) and writes 'n.g.' for the non-generic ones.
    """
    if c.n_ik_max < 4:
        return "binary"
    if not c.generic:
        return "n.g."
    return str(c.homotopy)


def classification_row(c: Classification) -> dict[str, object]:
    """The row of every table of ``data/`` for one classification.

    Keys: :data:`PROPERTIES` (``homotopy`` ``''`` when there is none),
    ``degenerate`` (``''`` when not degenerate), ``cuspidal`` (``Yes``/``No``)
    and ``class`` (:func:`class_label`).  Each table writes the keys it needs.
    """
    row: dict[str, object] = {p: getattr(c, p) for p in PROPERTIES}
    row["homotopy"] = c.homotopy or ""
    row["degenerate"] = c.degenerate or ""
    row["cuspidal"] = "Yes" if c.cuspidal else "No"
    row["class"] = class_label(c)
    return row


# --- surfaces where a property changes ------------------------------------

def property_surface_distances(d3: float, d4: float, r2: float) -> dict[str, float]:
    """Normalised distances ``|p| / |grad p|`` from the point to the surfaces
    where a property of the classification changes: ``G0: d4 = d3`` (the
    ``F1`` lines appear; not in the CAD) and every polynomial of the CAD
    (:func:`cuspidal.cad.separating_surfaces`, keys ``'CAD <name>'``), each
    evaluated by the one catalogue, :mod:`cuspidal.singular.surfaces`.  The tangency
    of the ``F1`` lines to ``F2`` is the CAD's ``cusp_on_z0_minus``/``plus``.
    """
    out = {"G0: d4 = d3": float(surfaces.surface("d4_eq_d3").distance(d3, d4, r2))}
    for name in cad.separating_surfaces():
        out[f"CAD {name}"] = float(surfaces.surface(name).distance(d3, d4, r2))
    return out


def representative_issues(d3: float, d4: float, r2: float, tol: float = REPRESENTATIVE_TOL,
                          classification: Classification | None = None) -> list[str]:
    """Why the point would be a bad representative of its cell.

    Empty when it is farther than ``tol`` from every surface of
    :func:`property_surface_distances` and :func:`cuspidal.classify` reports it as
    not degenerate.
    """
    issues = [f"within {tol:g} of {name} (distance {v:.3g})"
              for name, v in property_surface_distances(d3, d4, r2).items() if v < tol]
    c = classification if classification is not None else classify((d3, d4, r2))
    if c.degenerate:
        issues.append(f"classify: degenerate ({c.degenerate})")
    return issues


# --- representatives -------------------------------------------------------------

def cad_cells() -> list[cad.Cell]:
    """The cells of :func:`cuspidal.cad.cells`, sorted by label."""
    return sorted(cad.cells(), key=lambda c: c.label)


def read_cells() -> list[dict[str, object]]:
    """The cells of :func:`cuspidal.cad.cells` as ``cuspidal data cells`` wrote them
    (``data/cells.csv``; the tests compare the file byte for byte with the CAD).

    For a chapter that needs the cells (their labels, their exact sample
    points) but not the derivation of the CAD, which takes seconds.  One dict
    per cell, sorted by label: the columns of the file as text, with
    ``label`` ``(i, j, k)`` (ints) and ``d3_exact``, ``r2_exact``,
    ``d4_exact`` as :class:`~fractions.Fraction`, equal to those of the
    :class:`~cuspidal.cad.Cell`.
    """
    rows = tables.read_csv(paths.data_file("cells.csv"))
    for r in rows:
        r["label"] = (int(r["i"]), int(r["j"]), int(r["k"]))
        for v in ("d3", "r2", "d4"):
            r[f"{v}_exact"] = Fraction(r[f"{v}_exact"])
    return sorted(rows, key=lambda r: r["label"])


def _in_cell(label: tuple[int, int, int], d3: float, r2: float, d4: float) -> bool:
    try:
        return cad.locate_cell(d3=d3, r2=r2, d4=d4) == label
    except ValueError:  # on a boundary
        return False


def _better_d4(c: cad.Cell) -> float | None:
    """A ``d4`` of cell ``c`` over its sample ``(d3, r2)`` away from every
    surface: on the longest piece of the fibre that ``d4 = d3`` leaves, the
    simplest rational near its middle."""
    lo, hi = cell_fibres(c)["d4"]
    cuts = sorted({lo, hi, *[x for x in (c.d3,) if lo < x < hi]})
    a, b = max(zip(cuts[:-1], cuts[1:]), key=lambda ab: ab[1] - ab[0])
    w = b - a
    d4 = float(cad.simplest_between(Fraction(a + 0.25 * w), Fraction(b - 0.25 * w)))
    if not _in_cell(c.label, c.d3, c.r2, d4) or representative_issues(c.d3, d4, c.r2):
        return None
    return d4


def classify_cells(cells: Sequence[cad.Cell]) -> list[dict[str, object]]:
    """Classify a good representative of every cell (rows of ``classification.csv``).

    The representative is the CAD's sample point unless it is not a good
    representative (:func:`representative_issues`); then it is moved along
    ``d4`` inside the cell and the column ``note`` says why.

    Raises
    ------
    ValueError
        If no good representative is found.
    """
    rows = []
    for c in cells:
        d4, note = c.d4, ""
        issues = representative_issues(c.d3, c.d4, c.r2)
        if issues:
            d4 = _better_d4(c)
            if d4 is None:
                raise ValueError(f"sample point of cell {c.label} is not a good representative "
                                 f"and no better one was found: " + "; ".join(issues))
            note = f"CAD sample d4 = {c.d4:.6g} moved to d4 = {d4:.6g}: " + "; ".join(issues)
        row = {"i": c.i, "j": c.j, "k": c.k, "d3": c.d3, "r2": c.r2, "d4": d4}
        row.update(classification_row(classify((c.d3, d4, c.r2))))
        row["note"] = note
        rows.append(row)
    return rows


# --- the seeded sweep ------------------------------------------------------------

def _sample_row(item: tuple) -> dict[str, object]:
    """The row of ``samples.csv`` of ``item = (label, sample, (d3, r2, d4))``:
    the point located exactly, classified, and its status."""
    key, s, p = item
    row: dict[str, object] = {"i": key[0], "j": key[1], "k": key[2], "sample": s,
                              "d3": p[0], "r2": p[1], "d4": p[2]}
    empty = {q: "" for q in (*PROPERTIES, "degenerate")}
    try:
        loc = tuple(int(v) for v in cad.locate_cell(d3=p[0], r2=p[1], d4=p[2]))
    except ValueError as exc:  # on a boundary: reported in the status column
        loc = str(exc)
    if loc != key:
        return {**row, **empty, "status": f"not in the cell: locate_cell gives {loc}"}
    try:
        c = classify((p[0], p[2], p[1]))
    except (RuntimeError, ValueError) as exc:  # reported, never hidden
        return {**row, **empty, "status": f"classify failed: {type(exc).__name__}: {exc}"}
    row.update(classification_row(c))
    # a cusp point is a triple root: next to it the quartic has four real
    # roots, so a manipulator with cusps is quaternary; a binary answer
    # means the 4-solution region was not resolved
    row["status"] = UNRESOLVED if c.n_cusps > 0 and c.n_ik_max == 2 else "ok"
    return row


def _progress(it, enabled: bool, desc: str, total: int | None = None):
    if not enabled:
        return it
    from tqdm.auto import tqdm  # noqa: PLC0415

    return tqdm(it, desc=desc, unit="pt", total=total)


def _sample_rows(items: list, workers: int, progress: bool, label: str) -> list:
    if workers == 1:
        return [_sample_row(p) for p in _progress(items, progress, label)]
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    with ctx.Pool(workers) as pool:
        it = pool.imap(_sample_row, items, chunksize=4)
        return list(_progress(it, progress, label, total=len(items)))


def sweep(cells: Sequence[cad.Cell], n: int = DEFAULT_N, seed: int = DEFAULT_SEED,
          workers: int = 2, progress: bool = True, max_rounds: int = 6) -> list[dict[str, object]]:
    """Classify ``n`` seeded points drawn inside each cell (:func:`draw_samples`).

    The points of cell ``(i, j, k)`` come from
    ``np.random.default_rng([seed, i, j, k])``, so any subset of cells can be
    re-derived alone.  Every point is located exactly and classified on
    ``workers`` processes with an ordered map: the result does not depend on
    ``workers``.  A point outside its cell, whose classification fails, or
    with cusps but no 4-solution region (:data:`UNRESOLVED`) is kept with
    ``status`` saying why and replaced by a further point of the cell's
    stream (up to ``max_rounds`` rounds), so that every cell has ``n``
    points with status ``ok``.  Returns the rows of ``samples.csv``.
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n must be an integer >= 1 (points per cell); got {n!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1; got {workers!r}")
    cad.cad()  # build (cached) before forking
    _stacks()
    rngs = {c.label: np.random.default_rng([seed, c.i, c.j, c.k]) for c in cells}
    by_key = {c.label: c for c in cells}
    todo = {c.label: n for c in cells}
    drawn = {c.label: 0 for c in cells}
    rows: list[dict[str, object]] = []
    for _round in range(max_rounds):
        items = []
        for key in sorted(k for k, v in todo.items() if v > 0):
            for p in draw_samples(by_key[key], todo[key], rngs[key]):
                items.append((key, drawn[key], (float(p[0]), float(p[1]), float(p[2]))))
                drawn[key] += 1
        if not items:
            break
        label = "classifying" if _round == 0 else f"replacing ({_round})"
        todo = {k: 0 for k in todo}
        for row in _sample_rows(items, workers, progress, label):
            rows.append(row)
            if row["status"] != "ok":
                todo[(row["i"], row["j"], row["k"])] += 1  # replaced by a further point
    rows.sort(key=lambda r: (r["i"], r["j"], r["k"], r["sample"]))
    return rows


# --- homogeneity -------------------------------------------------------------------

def _text(v: object) -> str:
    return tables.format_value(v) if not isinstance(v, str) else v


def _sort_key(v: str):
    try:
        return (0, float(v), v)
    except ValueError:
        return (1, 0.0, v)


def _key(r: dict) -> tuple[int, int, int]:
    return (int(r["i"]), int(r["j"]), int(r["k"]))


def homogeneity(samples: Iterable[dict], classification: Iterable[dict]) -> list[dict[str, object]]:
    """Per cell and property: is it constant over the samples (status ``ok``)
    and the representative?  Values are listed sorted, with their counts."""
    by_cell: dict[tuple, list[dict]] = {}
    for r in samples:
        if r.get("status", "ok") == "ok":
            by_cell.setdefault(_key(r), []).append(r)
    rows = []
    for crow in sorted(classification, key=_key):
        key = _key(crow)
        srows = by_cell.get(key, [])
        for p in PROPERTIES:
            cnt = Counter([_text(r[p]) for r in srows] + [_text(crow[p])])
            vals = sorted(cnt, key=_sort_key)
            rows.append({"i": key[0], "j": key[1], "k": key[2], "property": p,
                         "n_samples": len(srows), "constant": "true" if len(cnt) == 1 else "false",
                         "values": ";".join(v if v else "-" for v in vals),
                         "counts": ";".join(str(cnt[v]) for v in vals),
                         "representative": _text(crow[p]) or "-"})
    return rows


# --- cells cut by a surface that changes a property -------------------------------

def write_split_cells():
    """Write ``data/split_cells.csv`` (:data:`SPLIT_COLUMNS`), exactly; returns its path.

    One row per cell of the CAD and surface of
    :data:`cuspidal.cad.PROPERTY_SURFACES` that cuts it
    (:func:`cuspidal.cad.split_cells`: the CAD refined by the surface).
    """
    return tables.write_csv(paths.data_file("split_cells.csv"), cad.split_cells(), SPLIT_COLUMNS)


def mixed_cells(homogeneity_rows: Iterable[dict],
                properties: Sequence[str] = SPLIT_PROPERTIES) -> list[tuple[int, int, int]]:
    """Labels of the cells in which the sweep found one of ``properties`` not constant.

    ``homogeneity_rows`` are rows of ``data/homogeneity.csv`` (strings, as read).
    """
    out = {(int(r["i"]), int(r["j"]), int(r["k"])) for r in homogeneity_rows
           if r["property"] in properties and str(r["constant"]).lower() != "true"}
    return sorted(out)
