"""The eight example manipulators of the paper (Section 5, Table 4, Figure 5).

:func:`printed_points` gives the parameters as printed in Table 4, read
(lazily) from the transcription ``data/table4_points.csv`` (lengths over
``d2``): they are the *inputs*.  :func:`table4_rows` recomputes every other
column of Table 4 from them (cell with :func:`cuspidal.cad.locate_cell`,
aspects, cuspidality, class) and never reads the printed answers;
:func:`printed_table4` reads the paper's Table 4 as printed, for the
comparison only.  ``cuspidal data table4`` rewrites ``data/table4.csv``.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cache
from typing import Mapping, Sequence

import sympy as sp

from cuspidal import cad
from cuspidal.base import paths, tables
from cuspidal.cad import roots as cad_roots
from cuspidal.cad.flintpoly import frac, specialise
from cuspidal.classification.classify import classify
from cuspidal.model.kinematics import Manipulator
from cuspidal.studies.cellsweep import classification_row

__all__ = [
    "TABLE4_COLUMNS",
    "PrintedPoint",
    "printed_points",
    "example",
    "cell_label",
    "table4_rows",
    "table4_csv",
    "write_table4",
    "printed_table4",
    "format_table",
    "cli_command",
    "RoundingBox",
    "box_cells",
    "rounding_box_cells",
    "ROUNDING_BOX_COLUMNS",
    "rounding_box_rows",
    "write_rounding_boxes",
    "read_rounding_boxes",
]

#: Columns of ``data/table4.csv``.
TABLE4_COLUMNS = (
    "fig", "d3", "r2", "d4", "cell", "n_aspects", "n_aspects_merged", "cuspidal",
    "class", "n_cusps", "n_nodes", "n_ik_max", "generic", "degenerate",
)


@dataclass(frozen=True)
class PrintedPoint:
    """The parameters of one row of Table 4, as printed (lengths over ``d2``)."""

    label: str
    d3: float
    d4: float
    r2: float

    def manipulator(self) -> Manipulator:
        return Manipulator(d3=self.d3, d4=self.d4, r2=self.r2)


@cache
def printed_points() -> tuple[PrintedPoint, ...]:
    """The parameters of Table 4 as printed, rows ``a`` ... ``h`` in the paper's order.

    Read from ``data/table4_points.csv`` on the first call (only the
    parameters; the printed classes are read by :func:`printed_table4`).
    """
    rows = tables.read_csv(paths.data_file("table4_points.csv"))
    return tuple(PrintedPoint(r["fig"], float(r["d3"]), float(r["d4"]), float(r["r2"]))
                 for r in rows)


def __getattr__(name: str):
    # EXAMPLES: fig -> PrintedPoint, read on first use (no file read at import)
    if name == "EXAMPLES":
        return {p.label: p for p in printed_points()}
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def example(fig: str) -> Manipulator:
    """The manipulator of Table 4, row ``fig`` (``'a'`` ... ``'h'``)."""
    points = {p.label: p for p in printed_points()}
    if fig not in points:
        raise ValueError(f"fig must be one of {sorted(points)}; got {fig!r}")
    return points[fig].manipulator()


def cell_label(m: Manipulator) -> str:
    """``'(i,j,k)'``, the CAD cell of ``m`` (:func:`cuspidal.cad.locate_cell`).

    Raises
    ------
    ValueError
        If ``m`` lies on a cell boundary.
    """
    i, j, k = cad.locate_cell(d3=m.d3, d4=m.d4, r2=m.r2)
    return f"({i},{j},{k})"


def _row(fig: str, m: Manipulator) -> dict:
    row = {"fig": fig, "d3": m.d3, "r2": m.r2, "d4": m.d4, "cell": cell_label(m)}
    row.update(classification_row(classify(m)))
    return row


def table4_rows(points: Mapping[str, Manipulator] | None = None) -> list[dict]:
    """Table 4 recomputed: one row per example, columns :data:`TABLE4_COLUMNS`.

    ``points`` maps a name to a :class:`~cuspidal.Manipulator`; default: the
    printed points (:func:`printed_points`).  ``n_aspects`` is the strict
    count (components of the torus minus the singular curves),
    ``n_aspects_merged`` counts regions touching only at a crossing point as one.
    """
    if points is None:
        points = {p.label: p.manipulator() for p in printed_points()}
    return [{c: r[c] for c in TABLE4_COLUMNS} for r in (_row(f, m) for f, m in points.items())]


def table4_csv(rows: list[dict] | None = None) -> str:
    """The CSV text of ``data/table4.csv``."""
    return tables.csv_text(table4_rows() if rows is None else rows, TABLE4_COLUMNS, tables.SHORT)


def write_table4(rows: list[dict] | None = None):
    """Write ``data/table4.csv``; returns its path."""
    rows = table4_rows() if rows is None else rows
    return tables.write_csv(paths.data_file("table4.csv"), rows, TABLE4_COLUMNS, tables.SHORT)


def printed_table4() -> list[dict]:
    """The paper's Table 4 as printed (``data/table4_points.csv``), for comparison.

    The cell is given as ``'(i,j,k)'`` in the key ``cell`` (built from the
    columns ``i, j, k`` when the file has those).
    """
    rows = tables.read_csv(paths.data_file("table4_points.csv"))
    for r in rows:
        if "cell" not in r:
            r["cell"] = f"({r['i']},{r['j']},{r['k']})"
        for k in ("d3", "r2", "d4"):
            r[k] = float(r[k])
        r["n_aspects"] = int(r["n_aspects"])
    return rows


def format_table(rows: list[dict], columns: Sequence[str],
                 headers: Sequence[str] | None = None) -> str:
    """Fixed-width text table (left-aligned), for notebook outputs checked by nbval."""
    headers = list(columns) if headers is None else list(headers)
    cells = [[v if isinstance(v, str) else tables.format_value(v, tables.SHORT)
              for v in (r[c] for c in columns)] for r in rows]
    widths = [max(len(h), *(len(row[i]) for row in cells)) for i, h in enumerate(headers)]
    line = "  ".join(h.ljust(w) for h, w in zip(headers, widths)).rstrip()
    sep = "  ".join("-" * w for w in widths)
    body = ["  ".join(v.ljust(w) for v, w in zip(row, widths)).rstrip() for row in cells]
    return "\n".join([line, sep, *body])


def cli_command(m: Manipulator) -> str:
    """The shell command that prints the classification of ``m``."""
    return f"python -m cuspidal classify --d3 {m.d3:g} --d4 {m.d4:g} --r2 {m.r2:g}"


# --- the rounding box of a printed point -------------------------------------------

@dataclass(frozen=True)
class RoundingBox:
    """The cells of the CAD reached by the rounding box of a point of Table 4.

    The box holds every point whose coordinates round to the printed ones:
    each printed value plus or minus half a unit of its last printed digit.
    ``lo``/``hi`` are its exact corners and ``witnesses`` maps every cell
    reached to one exact point of the box located in it
    (:func:`cuspidal.cad.locate_cell`); all three in the public order
    ``(d3, d4, r2)``.
    """

    label: str
    printed: tuple[str, str, str]
    lo: tuple[Fraction, Fraction, Fraction]
    hi: tuple[Fraction, Fraction, Fraction]
    witnesses: Mapping[tuple[int, int, int], tuple[Fraction, Fraction, Fraction]]

    @property
    def cells(self) -> tuple[tuple[int, int, int], ...]:
        """The cells reached, sorted."""
        return tuple(sorted(self.witnesses))

    def reaches(self, cell: tuple[int, int, int] | str) -> bool:
        """Whether the box reaches ``cell`` (``(i, j, k)`` or ``'(i,j,k)'``)."""
        if isinstance(cell, str):
            cell = tuple(int(v) for v in cell.strip("()").split(","))
        return tuple(cell) in self.witnesses


def _half_unit(text: str) -> Fraction:
    """Half a unit of the last printed digit of the decimal ``text``."""
    _, _, decimals = text.strip().partition(".")
    return Fraction(1, 2 * 10 ** len(decimals))


def _decimal(text: str, name: str) -> Fraction:
    try:
        value = Fraction(text.strip())
    except (ValueError, AttributeError, TypeError):
        raise ValueError(f"{name} must be a printed decimal such as '0.21'; got {text!r}") from None
    if value <= 0 or value - _half_unit(text) <= 0:
        raise ValueError(f"{name} = {text!r}: its rounding box must lie in the open positive octant")
    return value


def _cuts(polys: dict, var: str, fixed: dict, lo: Fraction, hi: Fraction) -> list[Fraction]:
    """Exact points of ``[lo, hi]`` (on the line ``fixed``, variable ``var``), one in
    every open interval cut out by the roots of ``polys`` and the two ends that are
    not roots: every piece of the line between two roots holds one of them."""
    factors = [q for q in (specialise(f, fixed, var) for f in polys.values()) if q.degree() > 0]
    p = factors[0].one if factors else specialise(next(iter(polys.values())), fixed, var).one
    for q in factors:
        p = p * q
    # one square-free polynomial: its isolating intervals are disjoint, shared roots once
    if p.degree() > 0:
        p = sp.Poly(sp.sqf_part(p.as_expr()), p.gens[0], domain=sp.QQ)
    roots = []  # exact disjoint intervals [a, b] of the roots in (lo, hi)
    ends_on_root = {end for end in (lo, hi) if p.eval(sp.Rational(end.numerator, end.denominator)) == 0}
    for r in (cad_roots.positive_roots({"product": p}, var) if p.degree() > 0 else ()):
        a, b = r.lo, r.hi
        while a != b and any(a <= end <= b and end not in ends_on_root for end in (lo, hi)):
            a, b = map(frac, p.refine_root(a, b, eps=(b - a) / 8))
        if lo < a and b < hi:
            roots.append((a, b))
    out = [end for end in (lo, hi) if end not in ends_on_root]
    edges = [lo, *[v for ab in sorted(roots) for v in ab], hi]
    for a, b in zip(edges[::2], edges[1::2]):
        if a < b:
            out.append(cad_roots.simplest_between(a, b))
    return sorted(set(out))


def _corners(d3: str, d4: str, r2: str) -> tuple[dict, dict]:
    """The exact corners ``lo, hi`` (``{name: Fraction}``) of the rounding box of the
    printed decimals: each value plus or minus half a unit of its last digit."""
    texts = {"d3": d3, "d4": d4, "r2": r2}
    centre = {n: _decimal(t, n) for n, t in texts.items()}
    lo = {n: centre[n] - _half_unit(t) for n, t in texts.items()}
    hi = {n: centre[n] + _half_unit(t) for n, t in texts.items()}
    return lo, hi


def box_cells(d3: str, d4: str, r2: str, label: str = "") -> RoundingBox:
    """The cells of the CAD reached by the rounding box of the printed decimals
    ``d3, d4, r2`` (strings, as printed; lengths over ``d2``).

    The ``(d3, r2)`` bands of the CAD (``i, j``) reached are found exactly:
    a band that meets the rectangle ``[d3] x [r2]`` of the box meets its
    boundary (the bands of a zone span the zone), so it holds one of the
    exact points taken on the four edges, one in every piece of an edge
    between two crossings of a section (or of a zone boundary).  Over each of
    these points the ``d4`` segment of the box is cut likewise by the
    sections in ``d4``, and one point of every piece is located.  Every cell
    returned is therefore reached (its witness is an exact point of the box);
    a cell reached by the box only over the inside of the rectangle, and not
    over its edges, would be missed.

    Raises
    ------
    ValueError
        If a printed value is not a positive decimal with a positive box.
    """
    lo, hi = _corners(d3, d4, r2)
    c = cad.cad()
    zones = {z.name: c.level1_flint[z.name] for z in c.zones}
    points2 = set()
    for x3 in (lo["d3"], hi["d3"]):  # the two vertical edges
        points2.update((x3, x2) for x2 in _cuts(c.level2_flint, "r2", {"d3": x3}, lo["r2"], hi["r2"]))
    for x2 in (lo["r2"], hi["r2"]):  # the two horizontal edges (sections and zone boundaries)
        d3_polys = {**{f"{n}@r2": f for n, f in c.level2_flint.items()}, **zones}
        points2.update((x3, x2) for x3 in _cuts(d3_polys, "d3", {"r2": x2}, lo["d3"], hi["d3"]))
    witnesses: dict = {}
    for x3, x2 in sorted(points2):
        for x4 in _cuts(c.level3_flint, "d4", {"d3": x3, "r2": x2}, lo["d4"], hi["d4"]):
            try:
                cell = cad.locate_cell(d3=x3, d4=x4, r2=x2)
            except cad.OnBoundaryError:
                continue
            witnesses.setdefault(cell, (x3, x4, x2))
    return RoundingBox(label, (d3, d4, r2), (lo["d3"], lo["d4"], lo["r2"]),
                       (hi["d3"], hi["d4"], hi["r2"]), witnesses)


@cache
def _printed_text() -> dict[str, dict[str, str]]:
    return {r["fig"]: r for r in tables.read_csv(paths.data_file("table4_points.csv"))}


def rounding_box_cells(fig: str) -> RoundingBox:
    """The cells reached by the rounding box of Table 4, row ``fig``, as printed
    (:func:`box_cells` on the printed decimals of ``data/table4_points.csv``)."""
    rows = _printed_text()
    if fig not in rows:
        raise ValueError(f"fig must be one of {sorted(rows)}; got {fig!r}")
    r = rows[fig]
    return box_cells(r["d3"], r["d4"], r["r2"], label=fig)


# --- the rounding boxes of Table 4, stored -------------------------------------------

#: Columns of ``data/rounding_boxes.csv``: one row per cell a box reaches, with its
#: exact witness (the public order ``d3, d4, r2``).
ROUNDING_BOX_COLUMNS = ("fig", "d3", "d4", "r2", "i", "j", "k", "witness_d3", "witness_d4", "witness_r2")


def rounding_box_rows(figs: Sequence[str] | None = None) -> list[dict]:
    """The rows of ``data/rounding_boxes.csv``: :func:`rounding_box_cells` of each row
    ``figs`` of Table 4 (default: all eight), one row per cell reached, sorted."""
    figs = [p.label for p in printed_points()] if figs is None else list(figs)
    rows = []
    for f in figs:
        box = rounding_box_cells(f)
        for cell in box.cells:
            w = box.witnesses[cell]
            rows.append({"fig": f, **dict(zip(("d3", "d4", "r2"), box.printed)),
                         **dict(zip("ijk", cell)),
                         **{f"witness_{v}": x for v, x in zip(("d3", "d4", "r2"), w)}})
    return rows


def write_rounding_boxes():
    """Write ``data/rounding_boxes.csv`` (:func:`rounding_box_rows`, every row of
    Table 4; ``cuspidal data boxes``); returns its path."""
    return tables.write_csv(paths.data_file("rounding_boxes.csv"), rounding_box_rows(),
                            ROUNDING_BOX_COLUMNS)


def read_rounding_boxes() -> dict[str, RoundingBox]:
    """The boxes of ``data/rounding_boxes.csv``, ``fig -> RoundingBox``, equal to
    :func:`rounding_box_cells` of each (the exact search takes seconds per box; the
    tests recompute them)."""
    boxes: dict[str, dict] = {}
    for r in tables.read_csv(paths.data_file("rounding_boxes.csv")):
        b = boxes.setdefault(r["fig"], {"printed": (r["d3"], r["d4"], r["r2"]), "witnesses": {}})
        cell = (int(r["i"]), int(r["j"]), int(r["k"]))
        b["witnesses"][cell] = tuple(Fraction(r[f"witness_{v}"]) for v in ("d3", "d4", "r2"))
    out = {}
    for f, b in boxes.items():
        lo, hi = _corners(*b["printed"])
        out[f] = RoundingBox(f, b["printed"], (lo["d3"], lo["d4"], lo["r2"]),
                             (hi["d3"], hi["d4"], hi["r2"]), b["witnesses"])
    return out
