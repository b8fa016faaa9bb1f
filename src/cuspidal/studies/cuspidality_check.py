"""The theorem "cuspidal if and only if a cusp point" checked on random 3R (``data/cuspidality_check.csv``).

Salunkhe, Spartalis, Capco, Chablat and Wenger (2022) proved that a *generic*
3R positioning manipulator is cuspidal (it can change posture without meeting
a singularity) if and only if its workspace has a cusp point.  This study
checks it on :data:`N_MANIPULATORS` seeded random general 3R
(:func:`sample_manipulators`: ``default_rng(SEED)``; twists ``alpha2, alpha3``
uniform in :data:`TWISTS`, ``d3, d4`` in :data:`LENGTHS`, ``r2, r3`` in
:data:`OFFSETS`, ``r4 = 0`` since only ``r3 + r4`` enters the position) by two
routes that know nothing of each other, and the same on :data:`N_PARALLEL`
manipulators with axes 2 and 3 parallel (:func:`sample_parallel`, ``alpha3 = 0``
or ``pi``: the known theorem, no cusp and no posture change):

* *has a cusp*: the exact cusp count of :func:`cuspidal.features.cusps.cusp_points`
  (:mod:`cuspidal.features.general_cusps`: one univariate polynomial, roots
  isolated by ``arb``);
* *a certified nonsingular posture change found*:
  :func:`cuspidal.motion.aspect_search.find_posture_change`, a grid search of
  the joint space that never looks at the cusps, whose answer ``found`` is a
  proof (a path certified free of ``det J = 0`` between two IK solutions of one
  point).

With a cusp and no path, the search is run again with a larger budget
(:data:`RETRY`), then the loop around a cusp of :mod:`cuspidal.motion.posture`
(:func:`check_row` records which route found the path); what is still not
found is *not found within the budget*, not *does not exist*.  A path without a cusp
would contradict the theorem; the manipulator would have to be non-generic,
and the row says so.  A design whose cusps cannot be decided (``sin alpha2``
zero, a ball containing zero) is *degenerate*.  ``make data`` writes the file
(``cuspidal data cuspidality``); :func:`read_cuspidality_check` reads it
back; the tests recompute a seeded subset of its rows.
"""
from __future__ import annotations

import multiprocessing as mp
from dataclasses import dataclass

import numpy as np

from cuspidal.base import paths, tables
from cuspidal.features.cusps import cusp_points
from cuspidal.model.choice import ModelNotAvailable
from cuspidal.model.dh import cos_sin
from cuspidal.model.kinematics import Manipulator
from cuspidal.motion.aspect_search import find_posture_change
from cuspidal.motion.posture import posture_change_path

__all__ = ["CHECK_FILE", "CHECK_COLUMNS", "SEED", "N_MANIPULATORS", "N_PARALLEL", "TWISTS",
           "LENGTHS", "OFFSETS", "SEARCH", "RETRY", "sample_manipulators", "sample_parallel",
           "check_row", "check_rows",
           "CuspidalityCheck", "write_cuspidality_check", "read_cuspidality_check"]

#: The file of ``data/``.
CHECK_FILE = "cuspidality_check.csv"
#: The seed of :func:`sample_manipulators`.
SEED = 2022
#: The number of random manipulators of the file.
N_MANIPULATORS = 200
#: The number of manipulators with axes 2 and 3 parallel (:func:`sample_parallel`), after them.
N_PARALLEL = 20
#: ``alpha2, alpha3`` are uniform in this interval (radians).
TWISTS = (-np.pi, np.pi)
#: ``d3, d4`` (over ``d2``) are uniform in this interval.
LENGTHS = (0.2, 2.0)
#: ``r2, r3`` (over ``d2``) are uniform in this interval.
OFFSETS = (-1.5, 1.5)
#: The budget of the search (:func:`~cuspidal.motion.aspect_search.find_posture_change`).
SEARCH = {"n": 128, "points": 256, "seed": 0}
#: The larger budget of the second search, where a cusp was found and no path.
RETRY = {"n": 256, "points": 2048, "seed": 1, "max_pairs": 32}
#: Columns of the file; ``idx`` is the index in ``sample_manipulators() + sample_parallel()``;
#: ``parallel`` whether axes 2 and 3 are parallel (``sin alpha3 = 0``).
CHECK_COLUMNS = ("idx", "parallel", "alpha2", "alpha3", "d3", "d4", "r2", "r3", "cusps", "found",
                 "found_by", "agree", "note")


def sample_manipulators(n: int = N_MANIPULATORS, seed: int = SEED) -> list[Manipulator]:
    """``n`` random general 3R, ``default_rng(seed)`` (module doc for the ranges).

    Examples
    --------
    >>> ms = sample_manipulators(3)
    >>> len(ms), all(m.is_general for m in ms), ms[:2] == sample_manipulators(2)
    (3, True, True)
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be an integer >= 1; got {n!r}")
    # one row of 6 uniforms per manipulator: the first k of n are those of k
    u = np.random.default_rng(seed).uniform(0.0, 1.0, (n, 6))
    lo = np.array([TWISTS[0]] * 2 + [LENGTHS[0]] * 2 + [OFFSETS[0]] * 2)
    hi = np.array([TWISTS[1]] * 2 + [LENGTHS[1]] * 2 + [OFFSETS[1]] * 2)
    v = lo + (hi - lo) * u
    return [Manipulator(float(a[2]), float(a[3]), float(a[4]), float(a[5]), alpha2=float(a[0]),
                        alpha3=float(a[1])) for a in v]


def sample_parallel(n: int = N_PARALLEL, seed: int = SEED + 1) -> list[Manipulator]:
    """``n`` random 3R with axes 2 and 3 parallel: :func:`sample_manipulators` with
    ``alpha3 = 0`` and ``pi`` in turn (elbow arms: the IK factors into two
    quadratics, and no such manipulator is cuspidal).

    Examples
    --------
    >>> [m.alpha3 for m in sample_parallel(3)] == [0.0, np.pi, 0.0]
    True
    """
    return [Manipulator(m.d3, m.d4, m.r2, m.r3, alpha2=m.alpha2, alpha3=(0.0, np.pi)[i % 2])
            for i, m in enumerate(sample_manipulators(n, seed))]


def _loop_around_a_cusp(m: Manipulator, count: int) -> int:
    """The first cusp around which :func:`posture_change_path` finds a change, or -1."""
    for k in range(count):
        try:
            posture_change_path(m, cusp=k)
        except RuntimeError:
            continue
        return k
    return -1


def check_row(item: tuple[int, Manipulator], retry: bool = True) -> dict[str, object]:
    """The row of one ``(idx, m)``: its cusps, which route found a posture change, agreement.

    ``found`` is the search with :data:`SEARCH`; ``found_by`` the route that
    found a certified posture change (``search``, ``larger search`` with
    :data:`RETRY`, ``loop around cusp k`` of
    :func:`~cuspidal.motion.posture.posture_change_path`; the last two are tried
    only when there is a cusp and the first search found nothing, and only with
    ``retry``), empty if none did; ``agree`` whether "has a cusp" equals "a
    posture change found" (by any route); ``note`` why not, or that the design
    is degenerate.

    Examples
    --------
    The paper's Figure 1 manipulator (4 cusps) and an elbow arm (``alpha3 =
    0``, axes 2 and 3 parallel):

    >>> [(r["cusps"], r["found_by"], r["agree"]) for r in
    ...  (check_row((0, Manipulator(2, 1.5, 1))), check_row((1, Manipulator(2, 1.5, 1, alpha3=0.0))))]
    [(4, 'search', True), (0, '', True)]
    """
    idx, m = item
    row = {"idx": idx, "parallel": cos_sin(m.alpha3)[1] == 0.0, "alpha2": m.alpha2,
           "alpha3": m.alpha3, "d3": m.d3, "d4": m.d4, "r2": m.r2, "r3": m.r3}
    try:
        cusps = len(cusp_points(m))
        found = find_posture_change(m, **SEARCH).found
    except ModelNotAvailable as e:  # e.g. sin alpha2 = 0: no count, no IK of this model
        return {**row, "cusps": None, "found": False, "found_by": "", "agree": None,
                "note": f"degenerate: {e}"}
    by = "search" if found else ""
    if cusps > 0 and not found and retry:
        if find_posture_change(m, **RETRY).found:
            by = "larger search"
        elif (k := _loop_around_a_cusp(m, cusps)) >= 0:
            by = f"loop around cusp {k}"
    agree = (cusps > 0) == bool(by)
    note = ""
    if cusps > 0 and not by:
        note = "not found within the budget of the searches (not: does not exist)"
    elif cusps == 0 and by:
        note = "a posture change without a cusp: the manipulator must be non-generic"
    return {**row, "cusps": cusps, "found": found, "found_by": by, "agree": agree, "note": note}


def check_rows(workers: int = 2) -> list[dict]:
    """:func:`check_row` of every manipulator of :func:`sample_manipulators` and
    :func:`sample_parallel` (an ordered map over ``workers`` processes: the rows do
    not depend on ``workers``)."""
    items = list(enumerate(sample_manipulators() + sample_parallel()))
    if workers == 1:
        return [check_row(it) for it in items]
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    with ctx.Pool(workers) as pool:
        return list(pool.imap(check_row, items, chunksize=4))


@dataclass(frozen=True)
class CuspidalityCheck:
    """The rows of the study, with the counts a chapter shows.

    Attributes
    ----------
    rows : tuple of dict
        One row per manipulator (:data:`CHECK_COLUMNS`; ``cusps`` an int or None,
        ``found`` and ``agree`` bools, ``agree`` None for a degenerate design).
    """

    rows: tuple

    def of(self, parallel: bool) -> CuspidalityCheck:
        """The rows with axes 2 and 3 parallel (``True``) or not (``False``)."""
        return CuspidalityCheck(tuple(r for r in self.rows if r["parallel"] == parallel))

    def counts(self) -> dict[tuple[bool, bool], int]:
        """``{(has a cusp, a posture change found by some route): count}`` over the
        decided rows."""
        out = {(c, f): 0 for c in (True, False) for f in (True, False)}
        for r in self.rows:
            if r["cusps"] is not None:
                out[(r["cusps"] > 0, bool(r["found_by"]))] += 1
        return out

    def routes(self) -> dict[str, int]:
        """``{found_by: count}`` over the rows with a posture change."""
        out: dict[str, int] = {}
        for r in self.rows:
            if r["found_by"]:
                key = "loop around a cusp" if r["found_by"].startswith("loop") else r["found_by"]
                out[key] = out.get(key, 0) + 1
        return out

    def disagreements(self) -> list[dict]:
        """The rows where the two routes disagree, each with its ``note``."""
        return [r for r in self.rows if r["agree"] is False]

    def markdown(self) -> str:
        """The 2 x 2 table (has a cusp x a certified posture change found) in Markdown."""
        c = self.counts()
        return ("| | posture change found (by any route) | not found |\n| --- | --- | --- |\n"
                f"| a cusp | {c[(True, True)]} | {c[(True, False)]} |\n"
                f"| no cusp | {c[(False, True)]} | {c[(False, False)]} |\n")

    def summary(self) -> str:
        """One line: how many agree, by which route, and the disagreements by reason."""
        decided = [r for r in self.rows if r["agree"] is not None]
        agree = sum(bool(r["agree"]) for r in decided)
        cusp = sum(r["cusps"] > 0 for r in decided)
        what = "3R" if not any(r["parallel"] for r in self.rows) else (
            "3R with axes 2 and 3 parallel" if all(r["parallel"] for r in self.rows) else
            "3R (some with axes 2 and 3 parallel)")
        routes = ", ".join(f"{v} by the {k}" for k, v in sorted(self.routes().items()))
        reasons: dict[str, int] = {}
        for r in self.disagreements():
            reasons[r["note"]] = reasons.get(r["note"], 0) + 1
        tail = "; ".join(f"{v} {k}" for k, v in sorted(reasons.items()))
        degenerate = len(self.rows) - len(decided)
        return (f"{agree} of {len(decided)} random {what} agree: {cusp} with a cusp, a "
                f"certified posture change found for {sum(self.routes().values())} "
                f"({routes or 'none'})"
                + (f"; disagreements: {tail}" if tail else "")
                + (f"; {degenerate} degenerate" if degenerate else ""))


def write_cuspidality_check(workers: int = 2) -> str:
    """Write ``data/cuspidality_check.csv`` (:func:`check_rows`); returns its path."""
    return tables.write_csv(paths.data_file(CHECK_FILE), check_rows(workers=workers),
                            CHECK_COLUMNS)


def read_cuspidality_check() -> CuspidalityCheck:
    """The file as a :class:`CuspidalityCheck` (values typed as :func:`check_row` gives them)."""
    yes = tables.FULL.true

    def typed(r: dict) -> dict:
        out = {"idx": int(r["idx"]), "parallel": r["parallel"] == yes,
               **{k: float(r[k]) for k in CHECK_COLUMNS[2:8]}}
        out["cusps"] = int(r["cusps"]) if r["cusps"] else None
        out["found"] = r["found"] == yes
        out["found_by"] = r["found_by"]
        out["agree"] = (r["agree"] == yes) if r["agree"] else None
        out["note"] = r["note"]
        return out

    return CuspidalityCheck(tuple(typed(r) for r in tables.read_csv(paths.data_file(CHECK_FILE))))
