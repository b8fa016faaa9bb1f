"""The eight example manipulators of the paper (Section 5, Table 4, Figure 5).

:data:`EXAMPLES` holds the parameters ``(d3, r2, d4)`` as printed in Table 4, read
from ``data/table4_points.csv`` (lengths over ``d2``): they are the *inputs*.  :func:`table4_rows` recomputes
every other column of Table 4 from them (cell with
:func:`cuspidal.cad.locate_cell`, aspects, cuspidality, class) and never
reads the printed answers; :func:`printed_table4` reads the paper's Table 4,
transcribed as printed in ``data/table4_points.csv``, for the comparison
only.  ``python -m cuspidal.examples`` rewrites ``data/table4.csv``.
"""

from __future__ import annotations

import csv
import io

from . import paths
from .classify import Classification, classify
from .kinematics import Manipulator

__all__ = [
    "EXAMPLES",
    "TABLE4_COLUMNS",
    "example",
    "class_label",
    "cell_label",
    "table4_rows",
    "table4_csv",
    "write_table4",
    "printed_table4",
    "format_table",
    "cli_command",
]

def _printed_parameters() -> dict[str, tuple[float, float, float]]:
    with paths.data_file("table4_points.csv").open(newline="") as fh:
        return {r["fig"]: (float(r["d3"]), float(r["r2"]), float(r["d4"])) for r in csv.DictReader(fh)}


#: Table 4 of the paper, parameters as printed: ``fig -> (d3, r2, d4)``, read
#: from the transcription ``data/table4_points.csv`` (only the parameters are
#: used as input; the printed classes are read only by the comparison).
EXAMPLES: dict[str, tuple[float, float, float]] = _printed_parameters()

#: Columns of ``data/table4.csv``.
TABLE4_COLUMNS = (
    "fig", "d3", "r2", "d4", "cell", "n_aspects", "n_aspects_merged", "cuspidal",
    "class", "n_cusps", "n_nodes", "n_ik_max", "generic", "degenerate",
)


def example(fig: str) -> Manipulator:
    """The manipulator of Table 4, row ``fig`` (``'a'`` ... ``'h'``)."""
    if fig not in EXAMPLES:
        raise ValueError(f"fig must be one of {sorted(EXAMPLES)}; got {fig!r}")
    d3, r2, d4 = EXAMPLES[fig]
    return Manipulator(d3, d4, r2)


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


def cell_label(d3: float, r2: float, d4: float) -> str:
    """``'(i,j,k)'`` from :func:`cuspidal.cad.locate_cell`, or ``'boundary'``."""
    from .cad import locate_cell

    try:
        i, j, k = locate_cell(d3, r2, d4)
    except ValueError:
        return "boundary"
    return f"({i},{j},{k})"


def _row(fig: str, d3: float, r2: float, d4: float) -> dict:
    c = classify(Manipulator(d3, d4, r2))
    return {
        "fig": fig,
        "d3": d3,
        "r2": r2,
        "d4": d4,
        "cell": cell_label(d3, r2, d4),
        "n_aspects": c.n_aspects,
        "n_aspects_merged": c.n_aspects_merged,
        "cuspidal": "Yes" if c.cuspidal else "No",
        "class": class_label(c),
        "n_cusps": c.n_cusps,
        "n_nodes": c.n_nodes,
        "n_ik_max": c.n_ik_max,
        "generic": c.generic,
        "degenerate": c.degenerate or "",
    }


def table4_rows(points: dict | None = None) -> list[dict]:
    """Table 4 recomputed: one row per example, columns :data:`TABLE4_COLUMNS`.

    ``points`` maps a name to ``(d3, r2, d4)``; default :data:`EXAMPLES`.
    ``n_aspects`` is the strict count (components of the torus minus the
    singular curves), ``n_aspects_merged`` counts regions touching only at a
    crossing point as one.
    """
    points = EXAMPLES if points is None else points
    return [_row(fig, *p) for fig, p in points.items()]


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def table4_csv(rows: list[dict] | None = None) -> str:
    """The CSV text of ``data/table4.csv``."""
    rows = table4_rows() if rows is None else rows
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(TABLE4_COLUMNS)
    for r in rows:
        w.writerow([_fmt(r[c]) for c in TABLE4_COLUMNS])
    return buf.getvalue()


def write_table4(rows: list[dict] | None = None):
    """Write ``data/table4.csv``; returns its path."""
    path = paths.data_file("table4.csv")
    path.write_text(table4_csv(rows))
    return path


def printed_table4() -> list[dict]:
    """The paper's Table 4 as printed (``data/table4_points.csv``), for comparison.

    The cell is given as ``'(i,j,k)'`` in the key ``cell`` (built from the
    columns ``i, j, k`` when the file has those).
    """
    with paths.data_file("table4_points.csv").open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    for r in rows:
        if "cell" not in r:
            r["cell"] = f"({r['i']},{r['j']},{r['k']})"
        for k in ("d3", "r2", "d4"):
            r[k] = float(r[k])
        r["n_aspects"] = int(r["n_aspects"])
    return rows


def format_table(rows: list[dict], columns, headers=None) -> str:
    """Fixed-width text table (left-aligned), for notebook outputs checked by nbval."""
    headers = list(columns) if headers is None else list(headers)
    cells = [[_fmt(r[c]) for c in columns] for r in rows]
    widths = [max(len(h), *(len(row[i]) for row in cells)) for i, h in enumerate(headers)]
    line = "  ".join(h.ljust(w) for h, w in zip(headers, widths)).rstrip()
    sep = "  ".join("-" * w for w in widths)
    body = ["  ".join(v.ljust(w) for v, w in zip(row, widths)).rstrip() for row in cells]
    return "\n".join([line, sep, *body])


def cli_command(d3: float, r2: float, d4: float) -> str:
    """The shell command that prints the classification of ``(d3, r2, d4)``."""
    return f"python -m cuspidal classify --d3 {d3:g} --d4 {d4:g} --r2 {r2:g}"


if __name__ == "__main__":  # pragma: no cover
    print(write_table4())
