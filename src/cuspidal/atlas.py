"""An atlas of parameter space: the classification on planar slices.

The paper shows its partition of the parameter space ``(d3, r2, d4)`` only as
a projection on the ``(d3, r2)`` plane (its Figure 4).  This module classifies
every point of fine grids on planar *slices* of that space with
:func:`cuspidal.classify.classify` (the same function as the command line) and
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

Run ``python -m cuspidal.atlas`` to regenerate every CSV (a few minutes:
about 10 ms per manipulator), ``--slice NAME`` for one slice.
"""
from __future__ import annotations

import argparse
import csv
import io
import json
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from . import paths

__all__ = [
    "Slice",
    "SLICES",
    "COLUMNS",
    "classify_point",
    "cell_labels",
    "compute_slice",
    "slice_csv",
    "write_slice",
    "read_slice",
    "surfaces",
    "write_surfaces",
    "read_surfaces",
    "genericity_closed_form",
    "main",
]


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
        return np.round((np.arange(self.n) + 0.5) * step, 10)

    def points(self) -> np.ndarray:
        """``(n*n, 3)`` array of ``(d3, r2, d4)``, ``x`` fastest."""
        xs, ys = np.meshgrid(self.axis("x"), self.axis("y"))
        cols = {self.fixed: np.full(xs.size, float(self.value)), self.x: xs.ravel(), self.y: ys.ravel()}
        return np.column_stack([cols["d3"], cols["r2"], cols["d4"]])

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
#: ``'degenerate'`` (the point is within :data:`cuspidal.classify.DEGENERACY_TOL`
#: of a separating surface), or ``'sweep-failed'`` (the region sweep of
#: :func:`cuspidal.workspace_regions` raised; ``n_ik_max`` is then ``-1``).
COLUMNS = ("d3", "r2", "d4", "i", "j", "k", "n_cusps", "n_ik_max", "generic",
           "n_aspects", "n_aspects_merged", "homotopy", "status")


# ---------------------------------------------------------------------------
# classification of one point
# ---------------------------------------------------------------------------
def classify_point(d3: float, r2: float, d4: float) -> dict:
    """The atlas row of the manipulator ``(d3, r2, d4)`` (without the cell label).

    Uses :func:`cuspidal.classify.classify`; if its region sweep raises
    ``RuntimeError`` the cheap properties are computed directly and
    ``n_ik_max`` is set to ``-1`` (status ``'sweep-failed'``).
    """
    from .aspects import aspects
    from .classify import classify, degenerate_surface
    from .cusps import count_cusps
    from .kinematics import Manipulator
    from .singularities import is_generic

    m = Manipulator(d3=d3, d4=d4, r2=r2)
    try:
        c = classify(m)
    except RuntimeError:
        a = aspects(m)
        return {
            "n_cusps": int(count_cusps(d3, d4, r2)), "n_ik_max": -1, "generic": bool(is_generic(m)),
            "n_aspects": a.n_aspects, "n_aspects_merged": a.n_aspects_merged, "homotopy": "",
            "status": "degenerate" if degenerate_surface(d3, d4, r2) else "sweep-failed",
        }
    return {
        "n_cusps": c.n_cusps, "n_ik_max": c.n_ik_max, "generic": c.generic,
        "n_aspects": c.n_aspects, "n_aspects_merged": c.n_aspects_merged,
        "homotopy": c.homotopy or "", "status": "degenerate" if c.degenerate else "",
    }


def _classify_row(p) -> dict:
    return classify_point(float(p[0]), float(p[1]), float(p[2]))


# ---------------------------------------------------------------------------
# CAD cell labels, exactly, column by column
# ---------------------------------------------------------------------------
def _positive_roots(polys, var, subs: dict) -> list[float]:
    """Sorted distinct positive real roots in ``var`` of sympy polynomials at ``subs``.

    ``subs`` maps symbols to floats, taken exactly as rationals.  Roots are
    isolated exactly (sympy, rational intervals) and returned as floats.
    """
    import sympy as sp

    exact = {s: sp.Rational(Fraction(float(v))) for s, v in subs.items()}
    roots = set()
    for e in polys:
        p = sp.Poly(sp.expand(e.subs(exact)), var, domain=sp.QQ)
        if p.degree() <= 0:
            continue
        p = sp.Poly(sp.quo(p, sp.gcd(p, p.diff(var))), var, domain=sp.QQ)  # square-free
        for (lo, hi), _ in p.intervals(eps=sp.Rational(1, 10**14)):
            v = float((lo + hi) / 2)
            if hi > 0 and v > 0:
                roots.add(v)
    return sorted(roots)


def cell_labels(points: np.ndarray) -> np.ndarray:
    """Labels ``(i, j, k)`` of the open CAD cells holding ``points`` (rows ``(d3, r2, d4)``).

    ``i`` counts the zones of :func:`cuspidal.cad.cad` below ``d3``, ``j`` the
    positive roots in ``r2`` of the level-2 polynomials at ``d3`` below
    ``r2``, ``k`` those in ``d4`` of the level-3 polynomials at
    ``(d3, r2)`` below ``d4`` (each plus one).  Roots are isolated exactly
    once per distinct ``d3`` and per distinct ``(d3, r2)``, so a slice costs a
    few hundred root isolations.  Points closer than ``1e-12`` to a root get
    label 0 (on a boundary).
    """
    from . import cad as cadmod
    from .symbolic import SYM

    c = cadmod.cad()
    zones = np.array([z.value for z in c.zones])
    lvl2 = list(c.level2.values())
    lvl3 = list(c.level3.values())
    pts = np.asarray(points, dtype=float)
    out = np.zeros((len(pts), 3), dtype=int)
    cache2: dict = {}
    cache3: dict = {}

    def rank(roots, v):
        r = np.asarray(roots)
        if r.size and np.min(np.abs(r - v)) < 1e-12:
            return 0
        return 1 + int(np.sum(r < v))

    for n, (d3, r2, d4) in enumerate(pts):
        if d3 not in cache2:
            cache2[d3] = _positive_roots(lvl2, SYM.r2, {SYM.d3: d3})
        if (d3, r2) not in cache3:
            cache3[(d3, r2)] = _positive_roots(lvl3, SYM.d4, {SYM.d3: d3, SYM.r2: r2})
        out[n] = (rank(zones, d3), rank(cache2[d3], r2), rank(cache3[(d3, r2)], d4))
    return out


# ---------------------------------------------------------------------------
# a slice
# ---------------------------------------------------------------------------
def compute_slice(s: Slice, jobs: int = 1, progress: bool = True) -> list[dict]:
    """Classify every grid point of the slice ``s``; rows in the order of :meth:`Slice.points`."""
    pts = s.points()
    labels = cell_labels(pts)
    it = (tuple(p) for p in pts)
    if jobs > 1:
        import multiprocessing as mp

        with mp.get_context("fork").Pool(jobs) as pool:
            res = pool.imap(_classify_row, it, chunksize=64)
            res = list(_progress(res, progress, s.name, len(pts)))
    else:
        res = list(_progress(map(_classify_row, it), progress, s.name, len(pts)))
    rows = []
    for p, lab, r in zip(pts, labels, res):
        rows.append({"d3": p[0], "r2": p[1], "d4": p[2], "i": lab[0], "j": lab[1], "k": lab[2], **r})
    return rows


def _progress(it, on: bool, desc: str, total: int):
    if not on:
        return it
    from tqdm.auto import tqdm

    return tqdm(it, desc=desc, total=total, unit="manip", mininterval=2.0)


def _fmt(v) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (float, np.floating)):
        return f"{float(v):.10g}"
    return str(v)


def slice_csv(rows: list[dict]) -> str:
    """The text of a slice's CSV (deterministic)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        w.writerow([_fmt(r[c]) for c in COLUMNS])
    return buf.getvalue()


def write_slice(s: Slice, jobs: int = 1, progress: bool = True):
    """Compute the slice ``s`` and write ``data/atlas_<name>.csv``; returns the path."""
    target = paths.data_file(s.file_name)
    text = slice_csv(compute_slice(s, jobs=jobs, progress=progress))
    target.write_text(text, encoding="utf-8")
    return target


def read_slice(name: str) -> dict:
    """Read ``data/atlas_<name>.csv`` as ``{column: (n, n) array}`` (rows: ``y``, columns: ``x``).

    Also holds ``'slice'``: the :class:`Slice`, ``'x'``/``'y'``: its axes.
    """
    if name not in SLICES:
        raise ValueError(f"name must be one of {sorted(SLICES)}, got {name!r}")
    s = SLICES[name]
    with open(paths.data_file(s.file_name), encoding="utf-8", newline="") as fh:
        rows = list(csv.DictReader(fh))
    if len(rows) != s.n * s.n:
        raise ValueError(f"{s.file_name} has {len(rows)} rows, expected {s.n * s.n}")
    out: dict = {"slice": s, "x": s.axis("x"), "y": s.axis("y")}
    for c in COLUMNS:
        vals = [r[c] for r in rows]
        if c in ("d3", "r2", "d4"):
            arr = np.array(vals, dtype=float)
        elif c == "generic":
            arr = np.array([v == "1" for v in vals])
        elif c in ("homotopy", "status"):
            arr = np.array(vals, dtype=object)
        else:
            arr = np.array(vals, dtype=int)
        out[c] = arr.reshape(s.n, s.n)
    return out


# ---------------------------------------------------------------------------
# the surfaces to draw (so that the chapter need not recompute the CAD)
# ---------------------------------------------------------------------------
def surfaces() -> dict:
    """The CAD's polynomials and the other surfaces, as strings.

    ``{"level3": {name: expr}, "level2": {...}, "zones": {name: value},
    "other": {...}}``, the expressions in ``d3, r2, d4`` as sympy strings,
    from :func:`cuspidal.cad.cad` and :func:`cuspidal.cad.other_surfaces`.
    """
    from . import cad as cadmod

    c = cadmod.cad()
    return {
        "level3": {n: str(e) for n, e in c.level3.items()},
        "level2": {n: str(e) for n, e in c.level2.items()},
        "zones": {z.name: z.value for z in c.zones},
        "other": {n: str(e) for n, e in cadmod.other_surfaces().items()},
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
    import sympy as sp

    with open(paths.data_file("atlas_surfaces.json"), encoding="utf-8") as fh:
        raw = json.load(fh)
    syms = sp.symbols("d3 r2 d4")
    loc = {str(s): s for s in syms}
    out = {"zones": raw["zones"]}
    for key in ("level3", "level2", "other"):
        out[key] = {n: sp.lambdify(syms, sp.sympify(e, locals=loc), "numpy") for n, e in raw[key].items()}
    return out


# ---------------------------------------------------------------------------
# an independent check of genericity
# ---------------------------------------------------------------------------
def genericity_closed_form(d3, r2, d4) -> np.ndarray:
    """Genericity from a closed-form condition (vectorised).

    ``det J`` vanishes on the lines ``F1 = d3 + d4 c3 = 0`` (only if
    ``d4 > d3``: ``c3 = -d3/d4``, ``s3 = +-S``, ``S = sqrt(1 - d3^2/d4^2)``)
    and on ``F2 = s3 + c2 (d3 s3 - r2 c3) = 0``.  A line meets ``F2`` where
    ``c2 = -s3 / (d3 s3 - r2 c3)`` has a solution, i.e. where
    ``|s3| <= |d3 s3 - r2 c3|``; the manipulator is generic iff neither line
    does, and ``d4 != d3`` (double line).  Equality is the tangency surface
    ``(d4^2 - d3^2)(1 -+ d3)^2 = r2^2 d3^2``.
    """
    d3, r2, d4 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, r2, d4)))
    has_lines = d4 > d3
    with np.errstate(invalid="ignore"):
        S = np.sqrt(np.where(has_lines, 1.0 - (d3 / d4) ** 2, 0.0))
    c3 = -d3 / d4
    cross = np.zeros(d3.shape, dtype=bool)
    for s3 in (S, -S):
        cross |= has_lines & (np.abs(s3) <= np.abs(d3 * s3 - r2 * c3))
    return ~cross & (d4 != d3)


# ---------------------------------------------------------------------------
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cuspidal.atlas", description=__doc__.split("\n")[0])
    ap.add_argument("--slice", action="append", choices=sorted(SLICES),
                    help="compute only this slice (repeatable); default: all")
    ap.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs must be >= 1, got {args.jobs}")
    print(f"wrote {write_surfaces().name}")
    for name in args.slice or list(SLICES):
        target = write_slice(SLICES[name], jobs=args.jobs, progress=not args.quiet)
        size = target.stat().st_size
        print(f"wrote {target.name} ({size / 1024:.0f} KB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
