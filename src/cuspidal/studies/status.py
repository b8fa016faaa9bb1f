"""Reproduction status of the paper's artefacts, computed from the repository.

The introduction shows one row per artefact of the paper (figure, table or
equation) with the chapter that reproduces it and a status that is *computed*
from what is on disk, never typed:

* a chapter notebook (``book/<chapter>.ipynb``) that does not exist yet means
  "not yet reproduced";
* for a figure, the chapter must hold an executed cell whose ``mystnb.figure``
  name starts with the artefact's prefix (``fig-1``, ``fig-5a`` ...);
* for a table, the chapter's data files must exist in ``data/``; for Tables
  1-3 the computed classification (``data/classification.csv``) is compared
  cell by cell with the transcription of the paper (``data/paper_tables.csv``)
  and the agreement is counted;
* an artefact with errata (``errata``: slugs of the errata list) is "recomputed,
  with errata" once their items are in the errata chapter, never "reproduced";
* a later result (``verdict``) takes the verdict its chapter prints
  (``**Verdict (<key>).** *claim*: **<verdict>**``), read from the notebook;
* the paper's future work and what lies beyond its family (``future``) are
  "studied", since the paper has no result there to reproduce.

Both CSV files share the key columns ``i, j, k`` and the compared columns
``COMPARED_COLUMNS`` (whichever of them both files have); the counting is
:func:`cuspidal.studies.comparison.compare_tables`.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from cuspidal.base import paths, tables
from cuspidal.singular.surfaces import symbol
from cuspidal.studies.comparison import COMPARED, compare_tables
from cuspidal.studies.report import erratum_number

__all__ = [
    "Artefact",
    "ARTEFACTS",
    "COMPARED_COLUMNS",
    "read_rows",
    "artefact_status",
    "chapter_verdict",
    "reproduction_status",
    "status_markdown",
]

#: Columns of classification.csv / paper_tables.csv compared for Tables 1-3
#: (the comparison is :func:`cuspidal.studies.comparison.compare_tables`).
COMPARED_COLUMNS = COMPARED


@dataclass(frozen=True)
class Artefact:
    """One artefact of the paper and where the book reproduces it."""

    label: str  # e.g. "Table 1"
    chapter: str  # notebook stem in book/, e.g. "04_analysis"
    chapter_title: str
    data_files: tuple[str, ...] = ()  # files in data/ that must exist
    figure_prefixes: tuple[str, ...] = ()  # mystnb figure names that must exist
    n_cusps: int | None = None  # Tables 1-3: paper rows with this many cusps
    expected_rows: int | None = None  # rows the paper has (informative)
    counts_cells: bool = False  # the detail counts distinct cells (i, j, k) of the data file
    errata: tuple[str, ...] = ()  # slugs of the errata list (chapter 6) that correct it
    verdict: str | None = None  # the key of the chapter's "**Verdict (key).**" paragraph
    future: bool = False  # the paper's future work or beyond: nothing to reproduce
    description: str = field(default="", compare=False)


ARTEFACTS: tuple[Artefact, ...] = (
    Artefact("Figure 1", "02_preliminaries", "Preliminaries",
             figure_prefixes=("fig-1",),
             description="cusp points in a workspace section"),
    Artefact("Figure 2", "02_preliminaries", "Preliminaries",
             figure_prefixes=("fig-2",),
             description="loops of homotopy classes on the torus"),
    Artefact("Figure 3", "03_problem_formulation", "Problem formulation",
             figure_prefixes=("fig-3",),
             description="the manipulator, its frames and parameters"),
    Artefact("Equations (2)-(4)", "03_problem_formulation", "Problem formulation",
             errata=("eq3-misprints",),
             description=r"direct kinematics, IK equation, quartic in $\tan(\theta_3/2)$"),
    Artefact("Figure 4", "03_problem_formulation", "Problem formulation",
             data_files=("cells.csv",), figure_prefixes=("fig-4",), expected_rows=105,
             description="CAD projection of parameter space (105 cells)"),
    Artefact("Table 1", "04_analysis", "Analysis",
             data_files=("classification.csv", "paper_tables.csv"), n_cusps=0,
             description="cells with 0 cusp points"),
    Artefact("Table 2", "04_analysis", "Analysis",
             data_files=("classification.csv", "paper_tables.csv"), n_cusps=2,
             description="cells with 2 cusp points"),
    Artefact("Table 3", "04_analysis", "Analysis",
             data_files=("classification.csv", "paper_tables.csv"), n_cusps=4,
             description="cells with 4 cusp points"),
    Artefact("Homogeneity", "04_analysis", "Analysis",
             data_files=("split_cells.csv",), counts_cells=True, errata=("homogeneity",),
             description="cells cut by a surface that changes a property (exact)"),
    Artefact("Table 4", "05_examples", "Examples",
             data_files=("table4.csv",), expected_rows=8,
             errata=("binary-quaternary", "table4-cells", "table4-c-boundary"),
             description="eight example manipulators"),
    Artefact("Figure 5", "05_examples", "Examples",
             figure_prefixes=tuple(f"fig-5{c}" for c in "abcdefgh"),
             description="joint space and workspace of the eight examples"),
    # the authors' later results on this family (issue 13), chapter 9
    Artefact("Quaternary condition (JMD 2005)", "09_after_the_paper", "After the paper",
             verdict="JMD 2005",
             description="closed-form bound on d4 above which four IK solutions exist"),
    Artefact("Cuspidality condition (Probl. Mech. 2004)", "09_after_the_paper", "After the paper",
             verdict="Problems of Mechanics 2004",
             description="five domains of constant cusp count, explicit condition"),
    Artefact("Workspace topology (ICRA 2004)", "09_after_the_paper", "After the paper",
             figure_prefixes=("fig-later-topology",), verdict="ICRA 2004",
             description="domains of constant cusps, nodes and void"),
    Artefact("Design criteria (Baili's thesis 2004)", "09_after_the_paper", "After the paper",
             figure_prefixes=("fig-later-design",), verdict="thesis",
             description=r"share with four solutions, conditioning, over the $(r_2, d_4)$ plane"),
    # the paper's future work (issue 14)
    Artefact(r"Future work: $r_3 \neq 0$ (paper, Section 6)", "10_relaxing_r3", r"Relaxing $r_3$",
             figure_prefixes=("fig-r3",), future=True,
             description=r"the family with the offset $r_3$: derivations, symmetries, cusp maps, "
                         "cells"),
    # beyond the paper's family (issue 22)
    Artefact("Beyond the family: any 3R", "12_any_3r", "Any 3R",
             data_files=("twist_map.csv", "cuspidality_check.csv"),
             figure_prefixes=("fig-any3r-cusp-map",), future=True,
             description=r"the twist symmetries, the cusp map over $(\alpha_2, \alpha_3)$, "
                         "elbow arms, the theorem 'cuspidal if and only if a cusp'"),
)

NOT_YET = "not yet reproduced"
PARTIAL = "in progress"
DONE = "reproduced"
#: A table recomputed in full that disagrees with the paper in some cells (the
#: errata of chapter 6 say which and why): not "reproduced".
CORRECTED = "recomputed, with errata"
#: The paper's future work, taken up by the book: there is no result to reproduce.
STUDIED = "studied"

_VERDICT = re.compile(r"\*\*Verdict \((?P<key>[^)]+)\)\.\*\*.*?:\s*\*\*(?P<verdict>[^*]+)\*\*", re.S)


def read_rows(path: Path) -> list[dict[str, str]]:
    """Rows of a CSV file as dicts of stripped strings."""
    return tables.read_csv(path, strip=True)


def _figure_names(notebook: Path) -> set[str]:
    """Names of executed figure cells (``metadata.mystnb.figure.name``)."""
    nb = json.loads(notebook.read_text(encoding="utf-8"))
    names = set()
    for cell in nb.get("cells", []):
        if cell.get("cell_type") != "code":
            continue
        fig = (cell.get("metadata", {}).get("mystnb", {}) or {}).get("figure", {}) or {}
        name = fig.get("name")
        has_image = any("image/png" in out.get("data", {}) or "image/svg+xml" in out.get("data", {})
                        for out in cell.get("outputs", []))
        if name and has_image:
            names.add(str(name))
    return names


def _markdown(notebook: Path) -> str:
    """The markdown cells of a notebook, joined."""
    nb = json.loads(notebook.read_text(encoding="utf-8"))
    return "\n\n".join("".join(c.get("source", "")) for c in nb.get("cells", [])
                        if c.get("cell_type") == "markdown")


def chapter_verdict(notebook: Path, key: str) -> str | None:
    """The verdict the chapter prints for ``key`` (``**Verdict (key).** ...: **v**``), or None.

    >>> import tempfile
    >>> d = Path(tempfile.mkdtemp()) / "x.ipynb"
    >>> _ = d.write_text(json.dumps({"cells": [{"cell_type": "markdown", "source":
    ...     "**Verdict (ICRA 2004).** *Nine domains*: **holds with a caveat**."}]}))
    >>> chapter_verdict(d, "ICRA 2004"), chapter_verdict(d, "thesis")
    ('holds with a caveat', None)
    """
    for m in _VERDICT.finditer(_markdown(notebook)):
        if m.group("key") == key:
            return m.group("verdict").strip()
    return None


def _errata_found(root: Path, slugs: tuple[str, ...]) -> list[str]:
    """"Erratum n" for each slug whose item is in the errata chapter."""
    nb = root / "book" / "06_conclusions.ipynb"
    text = _markdown(nb) if nb.is_file() else ""
    return [f"Erratum {erratum_number(s)}" for s in slugs if f"(erratum-{s})=" in text]


def artefact_status(art: Artefact, root: Path | None = None) -> dict[str, str]:
    """Status row of one artefact: ``artefact, chapter, status, detail``."""
    root = Path(root) if root is not None else paths.root()
    data = root / "data"
    nb = root / "book" / f"{art.chapter}.ipynb"
    row = {"artefact": art.label, "what": art.description,
           "chapter": art.chapter_title,
           "notebook": f"book/{art.chapter}.ipynb"}
    if not nb.is_file():
        return {**row, "status": NOT_YET, "detail": "chapter not written yet"}
    missing_files = [f for f in art.data_files if not (data / f).is_file()]
    details: list[str] = []
    complete, corrected = True, False
    if art.figure_prefixes:
        names = _figure_names(nb)
        found = [p for p in art.figure_prefixes if any(n.startswith(p) for n in names)]
        n_fig = len(art.figure_prefixes)
        if n_fig > 1:  # one figure for each prefix (the panels of Figure 5)
            details.append(f"{len(found)} of {n_fig} figures")
        else:  # every figure of the chapter with the prefix
            n_named = sum(n.startswith(art.figure_prefixes[0]) for n in names)
            details.append("no figure yet" if not n_named else
                           "the figure" if n_named == 1 else f"{n_named} figures")
        complete &= len(found) == len(art.figure_prefixes)
    if missing_files:
        details.append("data not computed yet")
        complete = False
    elif art.n_cusps is not None:
        counts = compare_tables(read_rows(data / art.data_files[0]),
                                read_rows(data / art.data_files[1]), art.n_cusps)
        details.append(f"{counts['agree']}/{counts['cells']} cells agree with the paper"
                       + (f", {counts['missing']} not computed" if counts["missing"] else ""))
        complete &= counts["cells"] > 0 and counts["missing"] == 0
        corrected = counts["agree"] < counts["cells"]
    elif art.counts_cells:
        rows = read_rows(data / art.data_files[0])
        n = len({(r["i"], r["j"], r["k"]) for r in rows})
        per = {}
        for r in rows:
            per.setdefault(r["surface"], set()).add((r["i"], r["j"], r["k"]))
        by = ", ".join(f"{len(c)} by {symbol(name, 'math')}" for name, c in per.items()) or "no surface"
        details.append(f"{n} cells cut, exact: {by}")
    elif art.data_files:
        n = len(read_rows(data / art.data_files[0]))
        what = "cells" if art.data_files[0] == "cells.csv" else "rows"
        details.append(f"{n} {what} computed" + (f" (paper: {art.expected_rows})" if art.expected_rows else ""))
    if art.errata:
        found_errata = _errata_found(root, art.errata)
        complete &= len(found_errata) == len(art.errata)
        corrected = True
        details.append(", ".join(found_errata) or "errata not written yet")
    verdict = chapter_verdict(nb, art.verdict) if art.verdict else None
    if art.verdict and verdict is None:
        complete = False
        details.append("no verdict yet")
    if verdict and not details:
        details.append("the chapter's verdict")
    if not details:
        details.append("chapter present")
    status = (CORRECTED if corrected else DONE) if complete else PARTIAL
    if complete and verdict:
        status = verdict
    if complete and art.future:
        status = STUDIED
    return {**row, "status": status, "detail": "; ".join(details)}


def reproduction_status(root: Path | None = None) -> list[dict[str, str]]:
    """One status row per artefact of :data:`ARTEFACTS`, in paper order."""
    return [artefact_status(a, root) for a in ARTEFACTS]


def status_markdown(rows: list[dict[str, str]] | None = None) -> str:
    """The status rows as a Markdown table."""
    rows = reproduction_status() if rows is None else rows
    lines = ["| Paper artefact | Reproduced in | Status |",
             "| --- | --- | --- |"]
    for r in rows:
        lines.append(f"| **{r['artefact']}**: {r['what']} | {r['chapter']} | "
                     f"{r['status']} ({r['detail']}) |")
    return "\n".join(lines)
