"""The book's tables of the paper beside the recomputation, as MyST Markdown.

Every function returns MyST Markdown for :class:`IPython.display.Markdown`
(a table, or the list of the differences of Tables 1-3), rendered by the book
as HTML and in the PDF; a difference with the paper is in bold and followed by a reference
``Erratum <n>`` to its item of the errata list (:data:`ERRATA`, the sections
``(erratum-<slug>)=`` of the chapter on the conclusions).  The values come
from :mod:`cuspidal.studies.comparison` and :mod:`cuspidal.studies.examples`; nothing here
computes a property.
"""
from __future__ import annotations

import re
from typing import Iterable, Mapping, Sequence

from cuspidal.studies.comparison import Reason

__all__ = [
    "ERRATA", "erratum_number", "erratum_ref", "markdown_table", "named_table", "cell_text",
    "table4_markdown", "differences_markdown", "rounding_box_markdown",
]

#: The errata list of the book, in order: slug -> short title.  The item
#: ``n`` (1-based) is the section labelled ``erratum-<slug>``.
ERRATA: dict[str, str] = {
    "eq3-misprints": "Equation (3): two misprinted coefficients",
    "disc-s-term": "The second surface of the paper's Section 3 lacks a term",
    "cad-polynomials": "The CAD needs polynomials the paper does not print",
    "homogeneity": "Cells that are not homogeneous",
    "binary-quaternary": "Binary cells, and Table 4 (b), are quaternary",
    "aspects-127": "Cell (1,2,7) has 4 aspects, not 2",
    "four-cusps": "Four cusps, not two, in the top cells of zones 3–5",
    "aspect-convention": "The aspects of non-generic manipulators are merged counts",
    "claims": "Three claims of the paper's abstract and Sections 4 and 6 fail",
    "table4-cells": "Table 4: points (b), (d), (e) lie in neighbouring cells",
    "table4-c-boundary": "Table 4 (c) lies on the boundary of the non-generic domain",
}


def erratum_number(slug: str) -> int:
    """The number of the erratum ``slug`` in :data:`ERRATA` (1-based)."""
    if slug not in ERRATA:
        raise ValueError(f"slug must be one of {sorted(ERRATA)}; got {slug!r}")
    return list(ERRATA).index(slug) + 1


def erratum_ref(slug: str) -> str:
    """A MyST reference ``Erratum <n>`` to the erratum ``slug``."""
    return f"{{ref}}`Erratum {erratum_number(slug)} <erratum-{slug}>`"


def _escape(v: object) -> str:
    return str(v).replace("|", "\\|")


def markdown_table(headers: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    """A Markdown table (pipes in the values escaped)."""
    lines = ["| " + " | ".join(_escape(h) for h in headers) + " |",
             "| " + " | ".join("---" for _ in headers) + " |"]
    lines += ["| " + " | ".join(_escape(v) for v in r) + " |" for r in rows]
    return "\n".join(lines)


_TABLE_NAME = re.compile(r"tbl-[a-z0-9]+(?:-[a-z0-9]+)*")


def named_table(name: str, caption: str, table: str) -> str:
    """A Markdown table in a MyST ``{table}`` directive: numbered, with a caption and an anchor.

    Parameters
    ----------
    name : str
        The stable name of the table, ``tbl-<words>`` (lower case, digits and
        hyphens): its anchor in the HTML and the PDF, and the name by which the
        book's Sphinx extension (``book/_ext/cuspidal_cite.py``) finds the
        paper's tables to give each a "Cite this" block.
    caption : str
        The caption (MyST Markdown, on one line).
    table : str
        One Markdown table, as :func:`markdown_table` writes it.

    Returns
    -------
    str
        MyST Markdown for :class:`IPython.display.Markdown`.

    Examples
    --------
    >>> print(named_table("tbl-x", "A caption", "| a |\\n| --- |\\n| 1 |"))
    ````{table} A caption
    :name: tbl-x
    <BLANKLINE>
    | a |
    | --- |
    | 1 |
    ````
    """
    if not isinstance(name, str) or not _TABLE_NAME.fullmatch(name):
        raise ValueError(f"name must be 'tbl-' and lower-case words joined by hyphens; got {name!r}")
    if not isinstance(caption, str) or not caption.strip() or "\n" in caption:
        raise ValueError(f"caption must be a non-empty line of text; got {caption!r}")
    body = table.strip() if isinstance(table, str) else ""
    if not body.startswith("|") or "````" in body:
        raise TypeError("table must be one Markdown table (lines starting with '|')")
    return f"````{{table}} {caption.strip()}\n:name: {name}\n\n{body}\n````"


def cell_text(printed: object, computed: object, slug: str | None = None) -> str:
    """``printed`` alone when it equals ``computed``; else ``printed → **computed** Erratum <n>``."""
    p, c = str(printed), str(computed)
    if p == c:
        return p
    return f"{p} → **{c}**" + (f" {erratum_ref(slug)}" if slug else "")


def _yes_no(v: object) -> str:
    return {"true": "Yes", "false": "No"}.get(str(v).lower(), str(v))


def table4_markdown(printed: Sequence[Mapping], computed: Mapping[str, Mapping]) -> str:
    """Table 4 of the paper in its own columns, each value printed, and where the
    recomputation differs, ``printed → **computed**`` with its erratum.

    ``printed``: :func:`cuspidal.studies.examples.printed_table4`; ``computed``: the rows
    of :func:`cuspidal.studies.examples.table4_rows` by ``fig``.  Aspects are compared
    with the merged count (the paper's convention, :data:`ERRATA`
    ``aspect-convention``); the strict count is in its own column.
    """
    rows = []
    for p in printed:
        r = computed[p["fig"]]
        fig = p["fig"]
        cell_slug = "table4-c-boundary" if r.get("degenerate") else "table4-cells"
        asp_slug = "table4-c-boundary" if r.get("degenerate") else "aspect-convention"
        pc = "n.g." if str(p["class"]).startswith("n.g") else p["class"]
        rows.append([
            f"({fig})", cell_text(p["cell"], r["cell"], cell_slug),
            cell_text(p["n_aspects"], r["n_aspects_merged"], asp_slug),
            str(r["n_aspects"]) if str(r["n_aspects"]) == str(p["n_aspects"])
            else f"**{r['n_aspects']}** {erratum_ref(asp_slug)}",
            cell_text(p["cuspidal"], _yes_no(r["cuspidal"])),
            cell_text(pc, r["class"], "binary-quaternary"),
            f"{p['d3']:g}", f"{p['r2']:g}", f"{p['d4']:g}",
        ])
    headers = ["Fig. 5", "Cell", "Aspects", "strict", "Cuspidal", "Class", "d3", "r2", "d4"]
    return markdown_table(headers, rows)


#: The words of the compared properties.
PROPERTY_NAMES = {"n_cusps": "cusps", "n_ik_max": "IK solutions", "generic": "generic",
                  "n_aspects": "aspects", "homotopy": "class"}


def _slug_of(row: Mapping) -> str | None:
    """The erratum of a row of :func:`cuspidal.studies.comparison.compare_with_paper` (None: agrees)."""
    code, prop = Reason(row["code"]), row["property"]
    if code is Reason.AGREE or code is Reason.FOLLOWS:
        return None
    if code is Reason.CONVENTION:
        return "aspect-convention"
    if code in (Reason.NON_HOMOGENEOUS, Reason.MERGED_IN_PART, Reason.NOT_SEEN):
        return "homogeneity"
    if prop == "n_ik_max":
        return "binary-quaternary"
    if prop == "n_cusps":
        return "four-cusps"
    if prop == "n_aspects":
        return "aspects-127"
    return "claims"


def differences_markdown(comparison_rows: Sequence[Mapping],
                         cells: Iterable[tuple[int, int, int]] | None = None) -> str:
    """The differences of ``cells`` (all cells if None) with the paper, one list item per
    erratum and property: ``Erratum <n>: (i,j,k), ...: <property> printed <v>, computed **<w>**``.

    ``comparison_rows``: :func:`cuspidal.studies.comparison.compare_with_paper`.  The
    differences due to the paper's merged count of aspects (erratum
    ``aspect-convention``) and those that follow from another (the homotopy class) are
    left out.  Returns an empty string when no difference is left.
    """
    keep = None if cells is None else {tuple(int(x) for x in c) for c in cells}
    grouped: dict[tuple, list[str]] = {}
    for r in comparison_rows:
        key = (int(r["i"]), int(r["j"]), int(r["k"]))
        s = _slug_of(r)
        if s is None or s == "aspect-convention" or (keep is not None and key not in keep):
            continue
        grouped.setdefault((s, r["property"], r["paper"], r["computed"]), []).append(
            "({},{},{})".format(*key))
    items = [f"- {erratum_ref(s)}: {', '.join(sorted(names))}: {PROPERTY_NAMES.get(prop, prop)} "
             f"printed {pv}, computed **{cv}**"
             for (s, prop, pv, cv), names in sorted(grouped.items(),
                                                   key=lambda kv: erratum_number(kv[0][0]))]
    return "\n".join(items)


def rounding_box_markdown(boxes: Sequence, printed_cells: Mapping[str, str],
                          located: Mapping[str, str]) -> str:
    """One row per :class:`cuspidal.studies.examples.RoundingBox`: the printed point, its
    box, the printed and the located cells, the cells the box reaches."""
    rows = []
    for b in boxes:
        d3, d4, r2 = b.printed
        box = ", ".join(f"{float(lo):g}–{float(hi):g}" for lo, hi in
                        ((b.lo[0], b.hi[0]), (b.lo[2], b.hi[2]), (b.lo[1], b.hi[1])))
        reached = ", ".join(f"**({i},{j},{k})**" if f"({i},{j},{k})" == printed_cells[b.label]
                            else f"({i},{j},{k})" for i, j, k in b.cells)
        rows.append([f"({b.label})", f"{d3}, {r2}, {d4}", box, printed_cells[b.label],
                     located[b.label], reached,
                     "yes" if b.reaches(printed_cells[b.label]) else "**no**"])
    return markdown_table(["Fig. 5", "printed d3, r2, d4", "box d3, r2, d4", "printed cell",
                           "cell of the printed point", "cells the box reaches",
                           "printed cell reached"], rows)
