"""An atlas of parameter space: the classification on planar slices.

The paper shows its partition of the parameter space ``(d3, r2, d4)`` only as
a projection on the ``(d3, r2)`` plane (its Figure 4).  This module classifies
every point of fine grids on planar *slices* of that space with
:func:`cuspidal.classification.classify.classify` (the same function as the command line) and
writes one small CSV per slice, ``data/atlas_<slice>.csv``, which the atlas
chapter reads.

Slices (:data:`SLICES`):

* ``r2-0.2``, ``r2-0.5``, ``r2-1.0``: the ``(d3, d4)`` plane at fixed ``r2``;
* ``d3-0.21``, ``d3-0.75``, ``d3-1.11``, ``d3-1.36``, ``d3-1.97``: the
  ``(r2, d4)`` plane at fixed ``d3``, one in each of the five ``d3`` zones of
  the CAD (the values are those of the paper's Table 4), i.e. the stacks of
  cells over each zone.

Grid points are cell midpoints of a regular ``n x n`` subdivision of the
slice's rectangle, so that no grid point lies on the axes or on ``d3 = d4``.

Each row also carries the label ``(i, j, k)`` of the open CAD cell holding the
point (:func:`cell_labels`), computed by exact real-root isolation of the CAD's
polynomials (:func:`cuspidal.cad.cad`) along each grid column; a test compares
it with :func:`cuspidal.cad.locate_cell`.

``cuspidal data atlas`` regenerates every CSV (a few minutes: about 10 ms
per manipulator).
"""
from __future__ import annotations

import json
import multiprocessing as mp
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy as sp

from cuspidal import cad
from cuspidal.base import paths, tables
from cuspidal.base.tolerances import ATLAS_BOUNDARY_TOL
from cuspidal.cad import roots as cad_roots
from cuspidal.classification.classify import classify
from cuspidal.classification.degeneracy import degenerate_surface
from cuspidal.features.aspects import aspects
from cuspidal.features.cusps import count_cusps
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import is_generic
from cuspidal.studies.cellsweep import classification_row

__all__ = [
    "Slice",
    "SLICES",
    "COLUMNS",
    "column_array",
    "classify_point",
    "cell_labels",
    "compute_slice",
    "slice_csv",
    "write_slice",
    "write_atlas",
    "read_slice",
    "surfaces",
    "write_surfaces",
    "read_surfaces",
]


#: Grid values are rounded to this many decimals, so that the CSV text of a
#: grid point is short and reads back to the same float (not a tolerance).
GRID_DECIMALS = 10


@dataclass(frozen=True)
class Slice:
    """A planar slice of parameter space.

    ``fixed`` is the name of the fixed parameter (``'d3'``, ``'r2'`` or
    ``'d4'``) and ``value`` its value; ``x`` and ``y`` name the two varying
    parameters, over ``(0, x_max] x (0, y_max]``, on an ``n x n`` grid of
    midpoints.
    """

    name: str
    fixed: str
    value: float
    x: str
    x_max: float
    y: str
    y_max: float
    n: int = 80

    def axis(self, which: str) -> np.ndarray:
        """Grid values (midpoints) along ``'x'`` or ``'y'``, rounded to 10 decimals."""
        if which not in ("x", "y"):
            raise ValueError(f"which must be 'x' or 'y', got {which!r}")
        top = self.x_max if which == "x" else self.y_max
        step = top / self.n
        return np.round((np.arange(self.n) + 0.5) * step, GRID_DECIMALS)

    def points(self) -> np.ndarray:
        """``(n*n, 3)`` array of ``(d3, r2, d4)`` (the CAD's order), ``x`` fastest."""
        xs, ys = np.meshgrid(self.axis("x"), self.axis("y"))
        cols = {self.fixed: np.full(xs.size, float(self.value)), self.x: xs.ravel(), self.y: ys.ravel()}
        return np.column_stack([cols["d3"], cols["r2"], cols["d4"]])

    def grid(self, n: int) -> dict[str, np.ndarray]:
        """The midpoints of an ``n x n`` subdivision of the slice (not rounded),
        for drawing: ``{"x": X, "y": Y, "d3": ..., "d4": ..., "r2": ...}``,
        each an ``(n, n)`` array (rows: ``y``, columns: ``x``)."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"n must be an integer >= 1; got {n!r}")
        X, Y = np.meshgrid((np.arange(n) + 0.5) * self.x_max / n,
                           (np.arange(n) + 0.5) * self.y_max / n)
        vals = {self.fixed: np.full_like(X, self.value), self.x: X, self.y: Y}
        return {"x": X, "y": Y, "d3": vals["d3"], "d4": vals["d4"], "r2": vals["r2"]}

    @property
    def file_name(self) -> str:
        return f"atlas_{self.name}.csv"


def _slices() -> dict:
    out = {}
    for r2 in (0.2, 0.5, 1.0):
        s = Slice(f"r2-{r2:g}" if r2 != 1.0 else "r2-1.0", "r2", r2, "d3", 2.4, "d4", 3.0)
        out[s.name] = s
    for d3 in (0.21, 0.75, 1.11, 1.36, 1.97):
        s = Slice(f"d3-{d3:g}", "d3", d3, "r2", 1.2, "d4", 3.0)
        out[s.name] = s
    return out


#: The slices of the atlas, by name.
SLICES: dict[str, Slice] = _slices()

#: Columns of ``data/atlas_<slice>.csv``.  ``status`` is ``''``, or
#: ``'degenerate'`` (the point is within :data:`cuspidal.classification.classify.DEGENERACY_TOL`
#: of a separating surface), or ``'sweep-failed'`` (the region sweep of
#: :func:`cuspidal.workspace_regions` raised; ``n_ik_max`` is then ``-1``).
COLUMNS = ("d3", "r2", "d4", "i", "j", "k", "n_cusps", "n_ik_max", "generic",
           "n_aspects", "n_aspects_merged", "homotopy", "status")


# ---------------------------------------------------------------------------
# classification of one point
# ---------------------------------------------------------------------------
def classify_point(*, d3: float, d4: float, r2: float) -> dict:
    """The atlas row of one manipulator (without the cell label).

    Uses :func:`cuspidal.classification.classify.classify`; if its region sweep raises
    ``RuntimeError`` the cheap properties are computed directly and
    ``n_ik_max`` is set to ``-1`` (status ``'sweep-failed'``).
    """
    m = Manipulator(d3=d3, d4=d4, r2=r2)
    try:
        row = classification_row(classify(m))
    except RuntimeError:
        a = aspects(m)
        return {
            "n_cusps": int(count_cusps(d3, d4, r2)), "n_ik_max": -1, "generic": bool(is_generic(m)),
            "n_aspects": a.n_aspects, "n_aspects_merged": a.n_aspects_merged, "homotopy": "",
            "status": "degenerate" if degenerate_surface(d3, d4, r2) else "sweep-failed",
        }
    row["status"] = "degenerate" if row["degenerate"] else ""
    return row


def _classify_row(p) -> dict:
    return classify_point(d3=float(p[0]), r2=float(p[1]), d4=float(p[2]))


# ---------------------------------------------------------------------------
# CAD cell labels, exactly, column by column
# ---------------------------------------------------------------------------
def _roots(level_polys: dict, var: str, fixed: dict) -> np.ndarray:
    """Positive roots in ``var`` of the CAD's polynomials at the rational point
    ``fixed``, by the CAD's exact root isolation (as floats)."""
    exact = {k: Fraction(float(v)) for k, v in fixed.items()}
    return np.array([r.value for r in cad_roots.stack(level_polys, var, exact)])


def cell_labels(*, d3: np.ndarray, d4: np.ndarray, r2: np.ndarray) -> np.ndarray:
    """Labels ``(i, j, k)`` of the open CAD cells holding the points, ``(n, 3)``.

    ``i`` counts the zones of :func:`cuspidal.cad.cad` below ``d3``, ``j`` the
    positive roots in ``r2`` of the level-2 polynomials at ``d3`` below
    ``r2``, ``k`` those in ``d4`` of the level-3 polynomials at
    ``(d3, r2)`` below ``d4`` (each plus one).  Roots are isolated exactly
    once per distinct ``d3`` and per distinct ``(d3, r2)``, so a slice costs a
    few hundred root isolations.  Points closer than
    :data:`~cuspidal.base.tolerances.ATLAS_BOUNDARY_TOL` to a root get label 0 (on
    a boundary).
    """
    c = cad.cad()
    zones = np.array([z.value for z in c.zones])
    pts = np.column_stack([np.ravel(d3), np.ravel(r2), np.ravel(d4)]).astype(float)
    out = np.zeros((len(pts), 3), dtype=int)
    cache2: dict = {}
    cache3: dict = {}

    def rank(roots, v):
        if roots.size and np.min(np.abs(roots - v)) < ATLAS_BOUNDARY_TOL:
            return 0
        return 1 + int(np.sum(roots < v))

    for n, (x3, x2, x4) in enumerate(pts):
        if x3 not in cache2:
            cache2[x3] = _roots(c.level2_flint, "r2", {"d3": x3})
        if (x3, x2) not in cache3:
            cache3[(x3, x2)] = _roots(c.level3_flint, "d4", {"d3": x3, "r2": x2})
        out[n] = (rank(zones, x3), rank(cache2[x3], x2), rank(cache3[(x3, x2)], x4))
    return out


# ---------------------------------------------------------------------------
# a slice
# ---------------------------------------------------------------------------
def compute_slice(s: Slice, workers: int = 1, progress: bool = True) -> list[dict]:
    """Classify every grid point of the slice ``s``; rows in the order of :meth:`Slice.points`."""
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1; got {workers!r}")
    pts = s.points()
    labels = cell_labels(d3=pts[:, 0], r2=pts[:, 1], d4=pts[:, 2])
    it = (tuple(p) for p in pts)
    if workers > 1:
        with mp.get_context("fork").Pool(workers) as pool:
            res = pool.imap(_classify_row, it, chunksize=64)
            res = list(_progress(res, progress, s.name, len(pts)))
    else:
        res = list(_progress(map(_classify_row, it), progress, s.name, len(pts)))
    return [{"d3": p[0], "r2": p[1], "d4": p[2], "i": lab[0], "j": lab[1], "k": lab[2], **r}
            for p, lab, r in zip(pts, labels, res)]


def _progress(it, on: bool, desc: str, total: int):
    if not on:
        return it
    from tqdm.auto import tqdm

    return tqdm(it, desc=desc, total=total, unit="manip", mininterval=2.0)


def slice_csv(rows: list[dict]) -> str:
    """The text of a slice's CSV (deterministic)."""
    return tables.csv_text(rows, COLUMNS, tables.DIGITS10)


def write_slice(s: Slice, workers: int = 1, progress: bool = True):
    """Compute the slice ``s`` and write ``data/atlas_<name>.csv``; returns the path."""
    rows = compute_slice(s, workers=workers, progress=progress)
    return tables.write_csv(paths.data_file(s.file_name), rows, COLUMNS, tables.DIGITS10)


def write_atlas(workers: int = 2, progress: bool = True) -> list:
    """Write ``data/atlas_surfaces.json`` and every slice of :data:`SLICES`; returns the paths."""
    return [write_surfaces()] + [write_slice(s, workers=workers, progress=progress)
                                 for s in SLICES.values()]


def read_slice(name: str) -> dict:
    """Read ``data/atlas_<name>.csv`` as ``{column: (n, n) array}`` (rows: ``y``, columns: ``x``).

    Also holds ``'slice'``: the :class:`Slice`, ``'x'``/``'y'``: its axes.
    """
    if name not in SLICES:
        raise ValueError(f"name must be one of {sorted(SLICES)}, got {name!r}")
    s = SLICES[name]
    rows = tables.read_csv(paths.data_file(s.file_name))
    if len(rows) != s.n * s.n:
        raise ValueError(f"{s.file_name} has {len(rows)} rows, expected {s.n * s.n}")
    out: dict = {"slice": s, "x": s.axis("x"), "y": s.axis("y")}
    for c in COLUMNS:
        out[c] = column_array(c, [r[c] for r in rows]).reshape(s.n, s.n)
    return out


def column_array(name: str, values: list[str]) -> np.ndarray:
    """The text ``values`` of the atlas column ``name`` as an array of its type.

    Floats for the lengths, booleans for ``generic`` (written ``1``/``0``), text for ``homotopy``
    and ``status``, integers for the others (counts, cell labels).

    >>> column_array("generic", ["1", "0"]).tolist()
    [True, False]
    >>> column_array("n_cusps", ["0", "4"]).tolist()
    [0, 4]
    """
    if name in ("d3", "r2", "d4"):
        return np.array(values, dtype=float)
    if name == "generic":
        return np.array([v == tables.DIGITS10.true for v in values])
    if name in ("homotopy", "status"):
        return np.array(values, dtype=object)
    return np.array(values, dtype=int)


# ---------------------------------------------------------------------------
# the surfaces to draw (so that the chapter need not recompute the CAD)
# ---------------------------------------------------------------------------
def surfaces() -> dict:
    """The CAD's polynomials and the other surfaces, as strings.

    ``{"level3": {name: expr}, "level2": {...}, "zones": {name: value},
    "other": {...}}``, the expressions in ``d3, r2, d4`` as sympy strings,
    from :func:`cuspidal.cad.cad` and :func:`cuspidal.cad.other_surfaces`.
    """
    c = cad.cad()
    return {
        "level3": {n: str(e) for n, e in c.level3.items()},
        "level2": {n: str(e) for n, e in c.level2.items()},
        "zones": {z.name: z.value for z in c.zones},
        "other": {n: str(e) for n, e in cad.other_surfaces().items()},
    }


def write_surfaces():
    """Write :func:`surfaces` to ``data/atlas_surfaces.json``; returns the path."""
    target = paths.data_file("atlas_surfaces.json")
    target.write_text(json.dumps(surfaces(), indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return target


def read_surfaces() -> dict:
    """``data/atlas_surfaces.json`` with the expressions as numpy functions ``f(d3, r2, d4)``.

    Returns ``{"level3": {name: f}, "level2": {name: f}, "zones": {name: value},
    "other": {name: f}}``.
    """
    with open(paths.data_file("atlas_surfaces.json"), encoding="utf-8") as fh:
        raw = json.load(fh)
    syms = sp.symbols("d3 r2 d4")
    loc = {str(s): s for s in syms}
    out = {"zones": raw["zones"]}
    for key in ("level3", "level2", "other"):
        out[key] = {n: sp.lambdify(syms, sp.sympify(e, locals=loc), "numpy") for n, e in raw[key].items()}
    return out
