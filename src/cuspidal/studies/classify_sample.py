"""A seeded sample of manipulators classified by :func:`cuspidal.classify` (``data/classify_sample.csv``).

The reference of :func:`cuspidal.classify_many`: the file is made by
:func:`~cuspidal.classification.classify.classify`, point by point, never by
``classify_many``, so that the tests compare two independent routes.  The
points (:func:`sample_points`, one seed):

* ``box``: uniform over the dense atlas box :data:`cuspidal.studies.dense_atlas.grid.BOX`
  (every cell of the paper's CAD meets it);
* ``log``: log-uniform over the supported range ``[SUPPORTED_MIN,
  SUPPORTED_MAX]`` of each length;
* ``near:<surface>``: for every surface of the catalogue
  (:data:`cuspidal.singular.surfaces.CATALOGUE`), a point of the box projected onto
  the surface (Newton along the gradient) and moved off it along the unit
  normal by ``delta |x|``, ``delta`` log-uniform in ``[1e-9, 1e-3]``, on a
  random side.

Every row has a ``status``: ``ok``, or ``unresolved`` where ``classify``
raises :class:`~cuspidal.classification.result.UnresolvedError` (its fields empty).
"""
from __future__ import annotations

import multiprocessing as mp

import numpy as np

from cuspidal.base import paths, tables
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN
from cuspidal.classification.classify import classify
from cuspidal.classification.result import UnresolvedError
from cuspidal.singular import surfaces
from cuspidal.studies.dense_atlas.grid import BOX

__all__ = ["SAMPLE_FILE", "SAMPLE_COLUMNS", "FIELDS", "sample_points", "classify_row",
           "sample_rows", "write_classify_sample", "read_classify_sample"]

#: The file of ``data/`` the sample is written to.
SAMPLE_FILE = "classify_sample.csv"
#: The seed of :func:`sample_points`.
SEED = 20261218
#: Points uniform over the box, log-uniform over the supported range, and near each surface.
N_BOX, N_LOG, N_NEAR = 7000, 3000, 100
#: Relative distances ``delta`` of the near-surface points: log-uniform in this range.
NEAR_RANGE = (1e-9, 1e-3)
#: Newton steps projecting a point onto a surface (quadratic convergence: far more than needed).
_NEWTON_STEPS = 30

#: The fields of :class:`~cuspidal.classification.result.Classification` in the file, in order.
FIELDS = ("n_cusps", "n_nodes", "n_aspects", "n_aspects_merged", "generic", "n_ik_max",
          "homotopy", "void", "n_regions", "region_counts", "cuspidal", "degenerate")
SAMPLE_COLUMNS = ("idx", "kind", "d3", "d4", "r2", "status", *FIELDS)


def _box(rng, n: int) -> np.ndarray:
    lo = [max(BOX[k][0], SUPPORTED_MIN) for k in ("d3", "d4", "r2")]
    hi = [BOX[k][1] for k in ("d3", "d4", "r2")]
    return rng.uniform(lo, hi, (n, 3))


def _project(s: surfaces.Surface, x: np.ndarray) -> np.ndarray | None:
    """``x`` moved onto ``s`` by Newton steps along the gradient, or None."""
    for _ in range(_NEWTON_STEPS):
        p = float(s.value(*x))
        g = np.asarray(s.gradient(*x), dtype=float)
        gg = float(g @ g)
        if not np.isfinite(gg) or gg == 0.0:
            return None
        x = x - p * g / gg
        if not np.all(np.isfinite(x)) or np.any(x <= 0):
            return None
    return x if s.distance(*x) < 1e-14 * max(1.0, float(np.linalg.norm(x))) else None


def _near(rng, s: surfaces.Surface, n: int) -> list[tuple[float, float, float]]:
    out: list[tuple[float, float, float]] = []
    for _ in range(50 * n):
        if len(out) == n:
            break
        x = _project(s, _box(rng, 1)[0])
        delta = 10.0 ** rng.uniform(np.log10(NEAR_RANGE[0]), np.log10(NEAR_RANGE[1]))
        side = rng.choice((-1.0, 1.0))
        if x is None:
            continue
        g = np.asarray(s.gradient(*x), dtype=float)
        y = x + side * delta * float(np.linalg.norm(x)) * g / float(np.linalg.norm(g))
        if np.all((y >= SUPPORTED_MIN) & (y <= SUPPORTED_MAX)):
            out.append(tuple(float(v) for v in y))
    return out


def sample_points(seed: int = SEED) -> list[tuple[str, float, float, float]]:
    """The sample: ``(kind, d3, d4, r2)`` rows (module docstring), deterministic for ``seed``."""
    rng = np.random.default_rng(seed)
    rows = [("box", *map(float, p)) for p in _box(rng, N_BOX)]
    lg = 10.0 ** rng.uniform(np.log10(SUPPORTED_MIN), np.log10(SUPPORTED_MAX), (N_LOG, 3))
    rows += [("log", *map(float, p)) for p in lg]
    for s in surfaces.CATALOGUE:
        rows += [(f"near:{s.name}", *p) for p in _near(rng, s, N_NEAR)]
    return rows


def classify_row(item: tuple) -> dict[str, object]:
    """The row of one ``(idx, kind, d3, d4, r2)``: :func:`classify`'s fields, or ``unresolved``."""
    idx, kind, d3, d4, r2 = item
    row: dict[str, object] = {"idx": idx, "kind": kind, "d3": d3, "d4": d4, "r2": r2,
                              "status": "ok", **{f: None for f in FIELDS}}
    try:
        c = classify((d3, d4, r2))
    except UnresolvedError:
        row["status"] = "unresolved"
        return row
    for f in FIELDS:
        row[f] = getattr(c, f)
    row["region_counts"] = ";".join(map(str, c.region_counts))
    return row


def sample_rows(workers: int = 2, seed: int = SEED) -> list[dict[str, object]]:
    """:func:`classify_row` of every point of :func:`sample_points` (ordered map over
    ``workers`` processes: the rows do not depend on ``workers``)."""
    items = [(i, *p) for i, p in enumerate(sample_points(seed))]
    if workers == 1:
        return [classify_row(it) for it in items]
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    with ctx.Pool(workers) as pool:
        return list(pool.imap(classify_row, items, chunksize=16))


def write_classify_sample(workers: int = 2) -> str:
    """Write ``data/classify_sample.csv`` (:func:`sample_rows`); returns its path."""
    return tables.write_csv(paths.data_file(SAMPLE_FILE), sample_rows(workers), SAMPLE_COLUMNS)


def read_classify_sample() -> list[dict[str, str]]:
    """The rows of ``data/classify_sample.csv`` (strings, as written)."""
    return tables.read_csv(paths.data_file(SAMPLE_FILE))
