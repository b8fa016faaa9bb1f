"""Classification of every cell of the CAD, homogeneity of the cells, and the
comparison with the paper's Tables 1-3 (paper, Section 4).

The paper (Section 3) cuts the parameter space ``(d3, r2, d4)`` into cells of
a cylindrical algebraic decomposition (CAD) built from the cusp condition and
classifies each cell by *one* test point (Section 4: "the idea is to take one
test point in each cell").  This module

1. classifies the sample point of every cell of :func:`cuspidal.cad.cells`
   with :func:`cuspidal.classify` (:func:`classify_cells`, written to
   ``data/classification.csv``), after checking that the point is a good
   representative: not on, and not within ``1e-6`` of, a surface across which
   a property changes (:func:`representative_issues`), including the surfaces
   that are not in the CAD (:func:`genericity_surfaces`);
2. draws ``n`` further seeded points inside every cell, exact membership
   checked by :func:`cuspidal.cad.locate_cell`, classifies them
   (:func:`sweep`, ``data/samples.csv``) and reports, per cell and property,
   whether the property is constant (:func:`homogeneity`,
   ``data/homogeneity.csv``);
3. compares the computed classes with the transcription of the paper's
   tables (``data/paper_tables.csv``, read only by :func:`compare_with_paper`)
   and gives a reason for every difference.

``python -m cuspidal.analysis`` regenerates the three CSV files.

Surfaces that are not in the CAD
--------------------------------
With ``S = sqrt(d4^2 - d3^2)`` (``d4 > d3``) the ``F1`` lines are
``theta3 = a`` with ``cos a = -d3/d4``, ``sin a = +-S/d4``; on them the ``F2``
equation reads ``cos theta2 = sin a / (r2 cos a - d3 sin a)``, i.e.

* line ``sin a > 0``: ``|cos theta2| = S / (d3 (r2 + S))``; it meets ``F2``
  iff ``S (1 - d3) <= d3 r2``;
* line ``sin a < 0``: ``|cos theta2| = S / (d3 |S - r2|)``; it meets ``F2``
  iff ``S <= d3 |S - r2|``, that is ``S (1 + d3) <= d3 r2`` or
  ``S (d3 - 1) >= d3 r2``.

So the number of crossing points changes on the three surfaces

* ``G0``: ``d4 = d3`` (the ``F1`` lines appear, as a double line),
* ``G-``: ``(d4^2 - d3^2) (1 - d3)^2 = r2^2 d3^2`` (a line tangent to ``F2``
  at ``theta2 = 0`` or ``pi``; for ``d3 < 1`` this is where the manipulators
  with ``d4 > d3`` become generic),
* ``G+``: ``(d4^2 - d3^2) (1 + d3)^2 = r2^2 d3^2`` (the second line starts to
  cross),

none of which is a factor of the paper's separating polynomials
(Section 3).  Genericity and the numbers of aspects change across them.
"""
from __future__ import annotations

import argparse
import csv
import math
from collections import Counter
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable, Sequence

import numpy as np

from . import paths
from .classify import classify

__all__ = [
    "PROPERTIES",
    "CLASSIFICATION_COLUMNS",
    "SAMPLE_COLUMNS",
    "HOMOGENEITY_COLUMNS",
    "COMPARISON_COLUMNS",
    "CellPoint",
    "genericity_surfaces",
    "surface_distances",
    "representative_issues",
    "n_crossings_predicted",
    "classification_row",
    "cad_cells",
    "classify_cells",
    "cell_fibres",
    "draw_samples",
    "sweep",
    "homogeneity",
    "compare_with_paper",
    "Claim",
    "CLAIMS",
    "check_claims",
    "read_csv",
    "write_csv",
    "main",
]

#: Properties classified for each manipulator (columns of the CSV files).
PROPERTIES = ("n_cusps", "n_ik_max", "generic", "n_aspects", "n_aspects_merged",
              "homotopy", "n_nodes", "void")
CLASSIFICATION_COLUMNS = ("i", "j", "k", "d3", "r2", "d4", *PROPERTIES, "degenerate", "note")
SAMPLE_COLUMNS = ("i", "j", "k", "sample", "d3", "r2", "d4", *PROPERTIES, "degenerate", "status")
HOMOGENEITY_COLUMNS = ("i", "j", "k", "property", "n_samples", "constant", "values",
                       "counts", "representative")
#: Columns of the paper's tables that are compared (as in :mod:`cuspidal.status`).
COMPARED = ("n_cusps", "n_ik_max", "generic", "n_aspects", "homotopy")
COMPARISON_COLUMNS = ("i", "j", "k", "property", "paper", "computed", "agree", "reason")

#: A representative must be farther than this (normalised distance
#: ``|p| / |grad p|``) from every surface of :func:`surface_distances`.
REPRESENTATIVE_TOL = 1e-6

DEFAULT_SEED = 20030601
DEFAULT_N = 50


@dataclass(frozen=True)
class CellPoint:
    """One cell ``(i, j, k)`` of the CAD and a point ``(d3, r2, d4)`` in it."""

    i: int
    j: int
    k: int
    d3: float
    r2: float
    d4: float

    @property
    def key(self) -> tuple[int, int, int]:
        return (self.i, self.j, self.k)


# --- surfaces where genericity and aspects change ---------------------------

def genericity_surfaces(d3, r2, d4) -> dict[str, tuple[float, np.ndarray]]:
    """Values and gradients (in ``d3, r2, d4``) of the non-CAD surfaces.

    See the module docstring for their derivation.  ``G-`` and ``G+`` only
    matter where ``d4 > d3``; their value is ``inf`` elsewhere.

    Returns
    -------
    dict
        ``name -> (p, grad p)``.
    """
    d3, r2, d4 = float(d3), float(r2), float(d4)
    out = {"G0: d4 = d3": (d4 - d3, np.array([-1.0, 0.0, 1.0]))}
    for name, sgn in (("G-: (d4^2 - d3^2)(1 - d3)^2 = r2^2 d3^2", -1.0),
                      ("G+: (d4^2 - d3^2)(1 + d3)^2 = r2^2 d3^2", 1.0)):
        s = 1.0 + sgn * d3
        w = d4 * d4 - d3 * d3
        p = w * s * s - r2 * r2 * d3 * d3
        g = np.array([-2.0 * d3 * s * s + 2.0 * sgn * w * s - 2.0 * r2 * r2 * d3,
                      -2.0 * r2 * d3 * d3,
                      2.0 * d4 * s * s])
        out[name] = (p if d4 > d3 else math.inf, g)
    return out


def surface_distances(d3, r2, d4) -> dict[str, float]:
    """Normalised distances ``|p| / |grad p|`` from ``(d3, r2, d4)`` to the
    surfaces of :func:`genericity_surfaces` and to every polynomial of the
    CAD (:func:`cuspidal.cad.separating_surfaces`, levels 3, 2 and 1)."""
    from . import cad  # noqa: PLC0415

    out = {}
    for name, (p, g) in genericity_surfaces(d3, r2, d4).items():
        out[name] = abs(p) / max(float(np.linalg.norm(g)), 1e-300) if math.isfinite(p) else math.inf
    for name in cad.separating_surfaces():
        out[f"CAD {name}"] = float(cad.surface_distance(name, float(d3), float(r2), float(d4)))
    return out


def n_crossings_predicted(d3, r2, d4) -> int:
    """Number of crossing points of ``F1`` and ``F2`` from the closed-form
    conditions of the module docstring (0 for ``d4 <= d3``)."""
    if d4 <= d3:
        return 0
    S = math.sqrt(d4 * d4 - d3 * d3)
    n = 2 if S * (1.0 - d3) <= d3 * r2 else 0
    n += 2 if S <= d3 * abs(S - r2) else 0
    return n


def representative_issues(d3, r2, d4, tol: float = REPRESENTATIVE_TOL,
                          classification=None) -> list[str]:
    """Why ``(d3, r2, d4)`` would be a bad representative of its cell.

    Empty when the point is farther than ``tol`` from every surface of
    :func:`surface_distances` and :func:`cuspidal.classify` reports it as not
    degenerate.
    """
    issues = [f"within {tol:g} of {name} (distance {v:.3g})"
              for name, v in surface_distances(d3, r2, d4).items() if v < tol]
    c = classification if classification is not None else classify((d3, d4, r2))
    if c.degenerate:
        issues.append(f"classify: degenerate ({c.degenerate})")
    return issues


# --- classification ----------------------------------------------------------

def _fmt(v) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v)
    return str(v)


def classification_row(d3: float, r2: float, d4: float) -> dict[str, object]:
    """The properties of :data:`PROPERTIES` (and ``degenerate``) of one
    manipulator, from :func:`cuspidal.classify`."""
    c = classify((float(d3), float(d4), float(r2)))
    row: dict[str, object] = {p: getattr(c, p) for p in PROPERTIES}
    row["homotopy"] = c.homotopy or ""
    row["degenerate"] = c.degenerate or ""
    return row


def _classify_tuple(p: tuple[float, float, float]) -> dict[str, object]:
    return classification_row(*p)


def cad_cells() -> list[CellPoint]:
    """The cells of :func:`cuspidal.cad.cells` as :class:`CellPoint`, sorted."""
    from . import cad  # noqa: PLC0415

    out = []
    for c in cad.cells():
        get = (lambda n: c[n]) if isinstance(c, dict) else (lambda n: getattr(c, n))
        out.append(CellPoint(int(get("i")), int(get("j")), int(get("k")),
                             float(get("d3")), float(get("r2")), float(get("d4"))))
    return sorted(out, key=lambda c: c.key)


def _better_representative(c: CellPoint) -> CellPoint | None:
    """A point of cell ``c`` away from every surface, on the longest piece of
    the ``d4`` fibre over ``(d3, r2)`` that the non-CAD surface ``d4 = d3``
    leaves, at the simplest rational near its middle."""
    from fractions import Fraction  # noqa: PLC0415

    from .cad import simplest_between  # noqa: PLC0415

    lo, hi = cell_fibres(c)["d4"]
    cuts = sorted({lo, hi, *[x for x in (c.d3,) if lo < x < hi]})
    a, b = max(zip(cuts[:-1], cuts[1:]), key=lambda ab: ab[1] - ab[0])
    w = b - a
    q = simplest_between(Fraction(a + 0.25 * w), Fraction(b - 0.25 * w))
    d4 = float(q)
    new = CellPoint(c.i, c.j, c.k, c.d3, c.r2, d4)
    if _locate(c.d3, c.r2, d4) != c.key or representative_issues(c.d3, c.r2, d4):
        return None
    return new


def classify_cells(cells: Sequence[CellPoint]) -> list[dict[str, object]]:
    """Classify a good representative of every cell (rows of ``classification.csv``).

    The representative is the CAD's sample point unless that point is not a
    good representative (:func:`representative_issues`); then it is moved
    along ``d4`` inside the cell (:func:`_better_representative`) and the
    column ``note`` says why.

    Raises
    ------
    ValueError
        If no good representative is found.
    """
    rows = []
    for c in cells:
        note = ""
        issues = representative_issues(c.d3, c.r2, c.d4)
        if issues:
            better = _better_representative(c)
            if better is None:
                raise ValueError(f"sample point of cell {c.key} is not a good representative "
                                 f"and no better one was found: " + "; ".join(issues))
            note = (f"CAD sample d4 = {c.d4:.6g} moved to d4 = {better.d4:.6g}: "
                    + "; ".join(issues))
            c = better
        row = {"i": c.i, "j": c.j, "k": c.k, "d3": c.d3, "r2": c.r2, "d4": c.d4}
        row.update(classification_row(c.d3, c.r2, c.d4))
        row["note"] = note
        rows.append(row)
    return rows


# --- drawing points inside a cell ------------------------------------------

@lru_cache(maxsize=None)
def _stacks():
    """Floating-point evaluators of the CAD's polynomials, level by level.

    Returns ``(zones, level2, level3)``: the zone boundaries in ``d3``
    (floats), and for levels 2 and 3 a tuple of functions returning the
    coefficients (highest first) in ``r2`` at ``d3``, resp. in ``d4`` at
    ``(d3, r2)``.
    """
    import sympy as sp  # noqa: PLC0415

    from . import cad, symbolic  # noqa: PLC0415

    c = cad.cad()
    d3, r2, d4 = symbolic.SYM.d3, symbolic.SYM.r2, symbolic.SYM.d4
    zones = tuple(float(z.value) for z in c.zones)

    def coeff_funs(polys, var, args):
        out = []
        for e in polys.values():
            cs = sp.Poly(sp.expand(e), var).all_coeffs()
            out.append(sp.lambdify(args, cs, "math"))
        return tuple(out)

    return zones, coeff_funs(c.level2, r2, (d3,)), coeff_funs(c.level3, d4, (d3, r2))


def _positive_roots(funs, *args) -> np.ndarray:
    roots = []
    for f in funs:
        cs = np.array(f(*args), dtype=float)
        nz = np.flatnonzero(cs)
        if len(nz) == 0:
            continue
        cs = cs[nz[0]:]
        if len(cs) < 2:
            continue
        r = np.roots(cs)
        r = r[np.abs(r.imag) <= 1e-9 * (1.0 + np.abs(r))].real
        roots.extend(float(x) for x in r if x > 0.0)
    return np.sort(np.array(roots, dtype=float))


def _interval(roots: np.ndarray, index: int, cap: float) -> tuple[float, float]:
    """The ``index``-th (1-based) open interval of ``(0, inf)`` cut at ``roots``."""
    edges = np.concatenate([[0.0], roots, [math.inf]])
    if not 1 <= index < len(edges):
        raise ValueError(f"no interval number {index} (there are {len(edges) - 1})")
    lo, hi = float(edges[index - 1]), float(edges[index])
    return lo, (hi if math.isfinite(hi) else max(cap, 2.0 * lo))


def cell_fibres(cell: CellPoint, d3: float | None = None, r2: float | None = None,
                caps: tuple[float, float, float] = (3.0, 3.0, 4.0)) -> dict[str, tuple[float, float]]:
    """The ``d3`` extent of zone ``i``, the ``r2`` fibre of cell ``(i, j)`` over
    ``d3`` and the ``d4`` fibre of cell ``(i, j, k)`` over ``(d3, r2)``.

    The CAD orders its variables ``d3``, ``r2``, ``d4`` (paper, Section 3:
    zones in the ``(d3, r2)`` plane, seven cells over each in ``d4``); the
    fibres are cut by the floating-point positive roots of the CAD's
    polynomials of each level.  An unbounded direction is truncated at
    ``max(cap, 2 x the interval's lower end)``.  Defaults: the cell's sample
    point.
    """
    zones, lev2, lev3 = _stacks()
    d3 = cell.d3 if d3 is None else d3
    r2 = cell.r2 if r2 is None else r2
    out = {"d3": _interval(np.array(zones), cell.i, caps[0])}
    out["r2"] = _interval(_positive_roots(lev2, d3), cell.j, caps[1])
    out["d4"] = _interval(_positive_roots(lev3, d3, r2), cell.k, caps[2])
    return out


def draw_samples(cell: CellPoint, n: int, rng: np.random.Generator,
                 caps: tuple[float, float, float] = (3.0, 3.0, 4.0),
                 margin: float = 1e-6) -> np.ndarray:
    """``n`` points ``(d3, r2, d4)`` drawn cylindrically inside ``cell``.

    ``d3`` uniform in the extent of zone ``i``, then ``r2`` uniform in the
    fibre of cell ``(i, j)`` over it, then ``d4`` uniform in the fibre of
    cell ``(i, j, k)`` over ``(d3, r2)`` (:func:`cell_fibres`), each kept a
    relative ``margin`` away from the ends.  The fibres are computed in
    floating point: membership is checked exactly afterwards, by
    :func:`cuspidal.cad.locate_cell` (see :func:`sweep`).
    """
    zones, lev2, lev3 = _stacks()
    n2 = len(_positive_roots(lev2, cell.d3))
    n3 = len(_positive_roots(lev3, cell.d3, cell.r2))
    lo3, hi3 = cell_fibres(cell, caps=caps)["d3"]
    out = np.empty((n, 3))
    for s in range(n):
        for _attempt in range(1000):
            # a stack whose number of sections differs from the sample
            # point's (floating-point roots merging near the octant's faces)
            # is not used: draw again
            d3 = _uniform(rng, lo3, hi3, margin)
            roots2 = _positive_roots(lev2, d3)
            if len(roots2) != n2:
                continue
            r2 = _uniform(rng, *_interval(roots2, cell.j, caps[1]), margin)
            roots3 = _positive_roots(lev3, d3, r2)
            if len(roots3) != n3:
                continue
            d4 = _uniform(rng, *_interval(roots3, cell.k, caps[2]), margin)
            out[s] = (d3, r2, d4)
            break
        else:  # pragma: no cover
            raise RuntimeError(f"could not draw a point inside cell {cell.key}")
    return out


def _uniform(rng: np.random.Generator, lo: float, hi: float, margin: float) -> float:
    pad = margin * max(hi - lo, 1e-300)
    return float(rng.uniform(lo + pad, hi - pad))


def _locate(d3, r2, d4):
    from .cad import locate_cell  # noqa: PLC0415

    try:
        return tuple(int(v) for v in locate_cell(d3, r2, d4))
    except ValueError as exc:
        return str(exc)


def _check_and_classify(p: tuple[float, float, float]) -> tuple[object, dict | str]:
    """Exact cell of ``p = (d3, r2, d4)`` and its classification (or the error)."""
    loc = _locate(*p)
    try:
        row = classification_row(*p)
    except (RuntimeError, ValueError) as exc:  # reported, never hidden
        row = f"{type(exc).__name__}: {exc}"
    return loc, row


def sweep(cells: Sequence[CellPoint], n: int = DEFAULT_N, seed: int = DEFAULT_SEED,
          workers: int = 2, progress: bool = True, max_rounds: int = 6) -> list[dict[str, object]]:
    """Classify ``n`` seeded points drawn inside each cell (:func:`draw_samples`).

    The points of cell ``(i, j, k)`` come from
    ``np.random.default_rng([seed, i, j, k])``, so any subset of cells can be
    re-derived alone.  Every point is located exactly
    (:func:`cuspidal.cad.locate_cell`) and classified on ``workers``
    processes with an ordered map: the result does not depend on
    ``workers``.  A point whose exact cell is not ``(i, j, k)``, or whose
    classification fails, is kept with ``status`` saying why and no
    properties; a point with cusps for which no 4-solution region is found
    is kept with its properties and ``status`` :data:`UNRESOLVED`.  Each
    such point is replaced by a further point of the cell's stream (up to
    ``max_rounds`` rounds), so that every cell has ``n`` points with status
    ``ok``; :func:`homogeneity` and :func:`check_claims` use those only.

    Returns
    -------
    list of dict
        Rows of ``samples.csv`` (:data:`SAMPLE_COLUMNS`).
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n must be an integer >= 1 (points per cell); got {n!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1; got {workers!r}")
    from .cad import cad as _cad  # noqa: PLC0415

    _cad()  # build (cached) before forking
    _stacks()
    rngs = {c.key: np.random.default_rng([seed, c.i, c.j, c.k]) for c in cells}
    rows: list[dict[str, object]] = []
    todo = {c.key: n for c in cells}
    drawn = {c.key: 0 for c in cells}
    by_key = {c.key: c for c in cells}
    for _round in range(max_rounds):
        pts, keys = [], []
        for key in sorted(k for k, v in todo.items() if v > 0):
            c = by_key[key]
            for p in draw_samples(c, todo[key], rngs[key]):
                pts.append((float(p[0]), float(p[1]), float(p[2])))
                keys.append((c.i, c.j, c.k, drawn[key]))
                drawn[key] += 1
        if not pts:
            break
        label = "classifying" if _round == 0 else f"replacing ({_round})"
        if workers == 1:
            results = [_check_and_classify(p) for p in _progress(pts, progress, label, "pt")]
        else:
            import multiprocessing as mp  # noqa: PLC0415

            ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
            with ctx.Pool(workers) as pool:
                it = pool.imap(_check_and_classify, pts, chunksize=4)
                results = list(_progress(it, progress, label, "pt", total=len(pts)))
        todo = {k: 0 for k in todo}
        for (i, j, k, s), p, (loc, r) in zip(keys, pts, results):
            row = _sample_row((i, j, k), s, p, loc, r)
            rows.append(row)
            if row["status"] != "ok":
                todo[(i, j, k)] += 1  # replaced by a further point of the same stream
    rows.sort(key=lambda r: (r["i"], r["j"], r["k"], r["sample"]))
    return rows


#: Status of a sample whose cusps have no 4-solution region next to them.
UNRESOLVED = ("unresolved: cusps but no 4-solution region found (the region next to the "
              "cusps is below the resolution of workspace_regions)")


def _sample_row(key, s, p, loc, r) -> dict[str, object]:
    i, j, k = key
    row: dict[str, object] = {"i": i, "j": j, "k": k, "sample": s,
                              "d3": p[0], "r2": p[1], "d4": p[2]}
    if loc != (i, j, k):
        row.update({q: "" for q in (*PROPERTIES, "degenerate")})
        row["status"] = f"not in the cell: locate_cell gives {loc}"
    elif isinstance(r, str):
        row.update({q: "" for q in (*PROPERTIES, "degenerate")})
        row["status"] = f"classify failed: {r}"
    else:
        row.update(r)
        # a cusp point is a triple root: next to it the quartic has four real
        # roots, so a manipulator with cusps is quaternary; a binary answer
        # means the 4-solution region was not resolved
        row["status"] = UNRESOLVED if int(r["n_cusps"]) > 0 and int(r["n_ik_max"]) == 2 else "ok"
    return row


def _progress(it, enabled: bool, desc: str, unit: str, total: int | None = None):
    if not enabled:
        return it
    from tqdm.auto import tqdm  # noqa: PLC0415

    return tqdm(it, desc=desc, unit=unit, total=total)


# --- homogeneity and comparison ------------------------------------------------

def _s(v) -> str:
    return _fmt(v) if not isinstance(v, str) else v


def homogeneity(samples: Iterable[dict], classification: Iterable[dict]) -> list[dict[str, object]]:
    """Per cell and property: is it constant over the samples and the
    representative?  Values are listed sorted, with their counts (samples and
    representative together)."""
    by_cell: dict[tuple, list[dict]] = {}
    for r in samples:
        if r.get("status", "ok") == "ok":
            by_cell.setdefault(_key(r), []).append(r)
    rows = []
    for crow in sorted(classification, key=_key):
        key = _key(crow)
        srows = by_cell.get(key, [])
        for p in PROPERTIES:
            cnt = Counter([_s(r[p]) for r in srows] + [_s(crow[p])])
            vals = sorted(cnt, key=_sort_key)
            rows.append({"i": key[0], "j": key[1], "k": key[2], "property": p,
                         "n_samples": len(srows), "constant": "true" if len(cnt) == 1 else "false",
                         "values": ";".join(v if v else "-" for v in vals),
                         "counts": ";".join(str(cnt[v]) for v in vals),
                         "representative": _s(crow[p]) or "-"})
    return rows


def _sort_key(v: str):
    try:
        return (0, float(v), v)
    except ValueError:
        return (1, 0.0, v)


def _key(r: dict) -> tuple[int, int, int]:
    return (int(r["i"]), int(r["j"]), int(r["k"]))


def _norm(v) -> str:
    v = _s(v).strip().lower().replace(" ", "")
    try:
        f = float(v)
        return str(int(f)) if f.is_integer() else repr(f)
    except ValueError:
        return v


def compare_with_paper(classification: Iterable[dict], paper: Iterable[dict],
                       homog: Iterable[dict] | None = None) -> list[dict[str, object]]:
    """Per cell and compared property: paper, computed, agree, reason.

    The reason of a difference is decided from the data, in this order:

    * ``n_aspects``: the paper's count equals ``n_aspects_merged`` (regions
      touching only at a crossing counted as one): *aspect-counting
      convention*;
    * ``homotopy``: the paper gives a class only to generic quaternary cells;
      a difference that follows from a different ``n_ik_max`` or ``generic``
      is reported as *follows from n_ik_max/generic*;
    * the cell is not homogeneous in the property and the paper's value is
      seen in part of it: *non-homogeneous cell*;
    * the cell is not homogeneous and the paper's value is not seen:
      *non-homogeneous cell; paper's value not seen*;
    * otherwise (constant over the cell): *probable error in the paper*.
    """
    crow_by = {_key(r): r for r in classification}
    hom_by = {}
    for h in homog or ():
        hom_by[(_key(h), h["property"])] = h
    out = []
    for prow in sorted(paper, key=_key):
        key = _key(prow)
        crow = crow_by.get(key)
        for p in COMPARED:
            pv = _norm(prow.get(p, ""))
            cv = _norm(crow[p]) if crow is not None else "missing"
            agree = pv == cv
            reason = ""
            if crow is None:
                reason = "cell not computed"
            elif not agree:
                h = hom_by.get((key, p))
                seen = set(h["values"].split(";")) if h else set()
                seen = {_norm("" if v == "-" else v) for v in seen}
                hm = hom_by.get((key, "n_aspects_merged"))
                seen_m = {_norm(v) for v in hm["values"].split(";")} if hm else set()
                if p == "n_aspects" and pv == _norm(crow["n_aspects_merged"]):
                    reason = ("aspect-counting convention: the paper's count is the merged count "
                              "(regions touching at a crossing taken as one)")
                elif p == "n_aspects" and hm is not None and hm["constant"] == "false" and pv in seen_m:
                    reason = ("non-homogeneous cell: the paper's count is the merged count in part "
                              "of the cell only")
                elif p == "homotopy" and (_norm(crow["n_ik_max"]) != _norm(prow["n_ik_max"])
                                          or _norm(crow["generic"]) != _norm(prow["generic"])):
                    reason = "follows from n_ik_max/generic (a class is given to generic quaternary cells only)"
                elif h is not None and h["constant"] == "false" and pv in seen:
                    reason = "non-homogeneous cell: the paper's value holds in part of the cell only"
                elif h is not None and h["constant"] == "false":
                    reason = "non-homogeneous cell; the paper's value is not seen in it: probable error in the paper"
                elif h is not None:
                    reason = (f"probable error in the paper: the property is constant over the cell "
                              f"({h['n_samples']} samples and the representative)")
                else:
                    reason = "differs (no homogeneity data)"
            out.append({"i": key[0], "j": key[1], "k": key[2], "property": p,
                        "paper": pv or "-", "computed": cv or "-",
                        "agree": "true" if agree else "false", "reason": reason})
    return out


# --- the paper's claims ---------------------------------------------------------

@dataclass(frozen=True)
class Claim:
    """A statement of the paper, as a premise and a conclusion on one manipulator.

    Both are functions of a row (``classification.csv`` or ``samples.csv``)
    and of the aspect column used (``n_aspects_merged``, the paper's
    convention, or ``n_aspects``, the definition).
    """

    key: str
    section: str
    text: str
    premise: object
    conclusion: object


def _v(r: dict, aspect_col: str) -> dict:
    return {"nc": int(r["n_cusps"]), "nik": int(r["n_ik_max"]),
            "gen": _norm(r["generic"]) == "true", "asp": int(r[aspect_col]),
            "hom": _norm(r["homotopy"])}


#: The claims of Sections 4 and 6, in the paper's order.
CLAIMS: tuple[Claim, ...] = (
    Claim("S4-0cusps", "4", "All non-cuspidal manipulators (0 cusp points) are binary and generic; "
          "they may have 2 or 4 aspects",
          lambda v: v["nc"] == 0, lambda v: v["nik"] == 2 and v["gen"] and v["asp"] in (2, 4)),
    Claim("S4-2cusps", "4", "All manipulators having two cusp points are quaternary, non-generic "
          "and have 4 aspects",
          lambda v: v["nc"] == 2, lambda v: v["nik"] == 4 and not v["gen"] and v["asp"] == 4),
    Claim("S4-4cusps", "4", "Manipulators with four cusp points are all quaternary and either generic "
          "with homotopy class 2(1,0) and 2 aspects, or non-generic with 4 aspects",
          lambda v: v["nc"] == 4,
          lambda v: v["nik"] == 4 and ((v["gen"] and v["hom"] == "2(1,0)" and v["asp"] == 2)
                                       or (not v["gen"] and v["asp"] == 4))),
    Claim("S4-one-class", "4", "Only one homotopy class, 2(1,0), is found among the eight possible",
          lambda v: v["gen"] and v["nik"] == 4, lambda v: v["hom"] == "2(1,0)"),
    Claim("S6-binary", "6", "All binary manipulators are generic and non-cuspidal and can have "
          "2 or 4 aspects",
          lambda v: v["nik"] == 2, lambda v: v["gen"] and v["nc"] == 0 and v["asp"] in (2, 4)),
    Claim("S6-quaternary-non-generic", "6", "All quaternary non-generic manipulators are cuspidal, "
          "have 4 aspects and can have 2 or 4 cusp points",
          lambda v: v["nik"] == 4 and not v["gen"], lambda v: v["nc"] in (2, 4) and v["asp"] == 4),
    Claim("S6-quaternary-generic", "6", "Quaternary generic manipulators have 2 aspects and belong "
          "to the homotopy class 2(1,0)",
          lambda v: v["nik"] == 4 and v["gen"], lambda v: v["asp"] == 2 and v["hom"] == "2(1,0)"),
    Claim("S4-non-cuspidal-binary", "4, 6", "All non-cuspidal manipulators are binary",
          lambda v: v["nc"] == 0, lambda v: v["nik"] == 2),
)


def check_claims(rows: Iterable[dict], aspect_col: str = "n_aspects_merged",
                 claims: Sequence[Claim] = CLAIMS, max_examples: int = 6) -> list[dict[str, object]]:
    """Verdict of every claim over ``rows`` (rows with ``status`` other than
    ``ok`` are skipped).

    Returns one dict per claim: ``key, section, text, n_premise`` (rows the
    claim is about), ``n_fail`` (counter-examples), ``verdict`` (``holds``,
    ``fails`` or ``vacuous``), ``cells`` (cells holding a counter-example,
    with their numbers of counter-examples) and ``example`` (the first
    counter-example's ``d3, r2, d4`` and properties).
    """
    if aspect_col not in ("n_aspects_merged", "n_aspects"):
        raise ValueError(f"aspect_col must be 'n_aspects_merged' or 'n_aspects'; got {aspect_col!r}")
    rows = [r for r in rows if r.get("status", "ok") == "ok"]
    out = []
    for c in claims:
        n_prem = 0
        fails: Counter = Counter()
        first = None
        for r in rows:
            v = _v(r, aspect_col)
            if not c.premise(v):
                continue
            n_prem += 1
            if not c.conclusion(v):
                fails[_key(r)] += 1
                if first is None:
                    first = r
        n_fail = sum(fails.values())
        verdict = "vacuous" if n_prem == 0 else ("holds" if n_fail == 0 else "fails")
        cells = ", ".join(f"({i},{j},{k})" + (f"x{fails[(i, j, k)]}" if fails[(i, j, k)] > 1 else "")
                          for (i, j, k) in sorted(fails)[:max_examples])
        if len(fails) > max_examples:
            cells += f", ... ({len(fails)} cells)"
        example = ""
        if first is not None:
            v = _v(first, aspect_col)
            example = (f"d3={float(first['d3']):.4g}, r2={float(first['r2']):.4g}, "
                       f"d4={float(first['d4']):.4g}: {v['nc']} cusps, "
                       f"{'quaternary' if v['nik'] == 4 else 'binary'}, "
                       f"{'generic' if v['gen'] else 'non-generic'}, {v['asp']} aspects"
                       + (f", {v['hom']}" if v["hom"] else ""))
        out.append({"key": c.key, "section": c.section, "text": c.text, "n_premise": n_prem,
                    "n_fail": n_fail, "verdict": verdict, "cells": cells, "example": example})
    return out


# --- files ---------------------------------------------------------------------

def read_csv(name: str) -> list[dict[str, str]]:
    """Rows of ``data/<name>`` as dicts of strings."""
    with open(paths.data_file(name), newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def write_csv(name: str, rows: Sequence[dict], columns: Sequence[str]) -> None:
    """Write ``rows`` to ``data/<name>`` with ``columns`` in that order."""
    with open(paths.data_file(name), "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(columns), extrasaction="ignore",
                           lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({c: _fmt(r[c]) for c in columns})


def main(argv: Sequence[str] | None = None) -> int:
    """Regenerate ``data/classification.csv``, ``samples.csv``, ``homogeneity.csv``
    and ``comparison.csv``."""
    ap = argparse.ArgumentParser(prog="python -m cuspidal.analysis", description=main.__doc__)
    ap.add_argument("--n", type=int, default=DEFAULT_N, help="points drawn per cell")
    ap.add_argument("--seed", type=int, default=DEFAULT_SEED)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--from-samples", action="store_true",
                    help="keep data/classification.csv and data/samples.csv; only recompute "
                         "homogeneity.csv and comparison.csv from them")
    args = ap.parse_args(argv)
    if not args.from_samples:
        cells = cad_cells()
        cls_rows = classify_cells(cells)
        write_csv("classification.csv", cls_rows, CLASSIFICATION_COLUMNS)
        samples = sweep(cells, n=args.n, seed=args.seed, workers=args.workers,
                        progress=not args.no_progress)
        write_csv("samples.csv", samples, SAMPLE_COLUMNS)
    cls_rows = read_csv("classification.csv")
    samples = read_csv("samples.csv")
    hom = homogeneity(samples, cls_rows)
    write_csv("homogeneity.csv", hom, HOMOGENEITY_COLUMNS)
    comp = compare_with_paper(cls_rows, read_csv("paper_tables.csv"), read_csv("homogeneity.csv"))
    write_csv("comparison.csv", comp, COMPARISON_COLUMNS)
    n_ok = sum(r["status"] == "ok" for r in samples)
    n_diff = sum(r["agree"] == "false" for r in comp)
    print(f"{len(cls_rows)} cells, {len(samples)} points drawn, {n_ok} used; "
          f"{sum(r['constant'] == 'false' for r in hom)} (cell, property) pairs not constant; "
          f"{n_diff} (cell, property) differences with the paper")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
