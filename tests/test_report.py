"""Tests of cuspidal.studies.report: the book's tables, printed beside computed."""
from __future__ import annotations

import pytest

from cuspidal.base import paths, tables
from cuspidal.studies import comparison, report
from cuspidal.studies.examples import printed_table4


def _comparison():
    read = lambda n: tables.read_csv(paths.data_file(n))  # noqa: E731
    return comparison.compare_with_paper(read("classification.csv"), comparison.read_paper_tables(),
                                         read("homogeneity.csv"))


def test_errata_numbers_and_refs():
    assert report.erratum_number(next(iter(report.ERRATA))) == 1
    assert report.erratum_ref("table4-cells") == \
        f"{{ref}}`Erratum {list(report.ERRATA).index('table4-cells') + 1} <erratum-table4-cells>`"
    with pytest.raises(ValueError, match="slug"):
        report.erratum_number("no-such-slug")


def test_errata_are_the_sections_of_the_conclusions():
    """The numbers "Erratum <n>" that the tables print are those of the headings of the
    errata list in the chapter on the conclusions, in order, with their titles."""
    import json
    import re

    nb = json.loads((paths.book_dir() / "06_conclusions.ipynb").read_text())
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    found = re.findall(r"^\(erratum-([a-z0-9-]+)\)=\n### Erratum (\d+)\. (.+)$", text, re.M)
    assert [(s, int(n), t) for s, n, t in found] == \
        [(s, report.erratum_number(s), t) for s, t in report.ERRATA.items()]


def test_cell_text_marks_differences_only():
    assert report.cell_text("(1,1,1)", "(1,1,1)", "table4-cells") == "(1,1,1)"
    t = report.cell_text("(1,2,6)", "(1,1,6)", "table4-cells")
    assert t.startswith("(1,2,6) → **(1,1,6)**") and "erratum-table4-cells" in t


def test_markdown_table_shape_and_escape():
    t = report.markdown_table(["a", "b"], [["x|y", 1]])
    assert t.splitlines() == ["| a | b |", "| --- | --- |", "| x\\|y | 1 |"]


def test_differences_list_every_difference_independently_found():
    """Every cell whose printed and computed number of IK solutions or of cusps
    differ (read from the two CSV files directly, not from the comparison) is
    listed, with its erratum, and no cell that agrees in every property is."""
    paper = {(r["i"], r["j"], r["k"]): r for r in comparison.read_paper_tables()}
    cls = {(r["i"], r["j"], r["k"]): r for r in tables.read_csv(paths.data_file("classification.csv"))}
    out = report.differences_markdown(_comparison())
    lines = out.splitlines()
    assert lines and all(x.startswith("- {ref}`E") for x in lines)
    n = 0
    for key, p in paper.items():
        name = f"({','.join(key)})"
        for prop, slug in (("n_ik_max", "binary-quaternary"), ("n_cusps", "four-cusps")):
            if comparison.normalise(p[prop]) != comparison.normalise(cls[key][prop]):
                assert any(name in x and f"erratum-{slug}" in x for x in lines), (name, prop)
                n += 1
        props = ("n_cusps", "n_ik_max", "generic", "n_aspects_merged")
        if all(comparison.normalise(p[q.replace("_merged", "")]) == comparison.normalise(cls[key][q])
               for q in props):
            assert name not in out, name
    assert n > 0


def test_differences_restricted_to_cells():
    rows = _comparison()
    assert report.differences_markdown(rows, [(1, 1, 1)]) == ""  # agrees with the paper
    one = report.differences_markdown(rows, [(1, 2, 7)]).splitlines()
    assert one and all("(1,2,7)" in x and "(1,1,6)" not in x for x in one)


def test_table4_markdown_has_every_row_and_marks_cells():
    printed = printed_table4()
    rows = {r["fig"]: r for r in tables.read_csv(paths.data_file("table4.csv"))}
    t = report.table4_markdown(printed, rows)
    lines = t.splitlines()
    assert len(lines) == 2 + len(printed)
    for p, line in zip(printed, lines[2:]):
        assert line.startswith(f"| ({p['fig']}) | {p['cell']}")
        if p["cell"] != rows[p["fig"]]["cell"]:
            assert f"**{rows[p['fig']]['cell']}**" in line


def test_named_table_wraps_one_table_in_a_named_directive():
    t = report.markdown_table(["a", "b"], [[1, 2]])
    out = report.named_table("tbl-4-examples", "The caption", t)
    lines = out.splitlines()
    assert lines[0] == "````{table} The caption" and lines[1] == ":name: tbl-4-examples"
    assert lines[2] == "" and "\n".join(lines[3:-1]) == t and lines[-1] == "````"
    for bad in ("tbl-", "Tbl-4", "fig-4-x", "tbl-4 x", "tbl-4--x"):
        with pytest.raises(ValueError, match="name"):
            report.named_table(bad, "c", t)
    with pytest.raises(ValueError, match="caption"):
        report.named_table("tbl-x", "two\nlines", t)
    with pytest.raises(TypeError, match="table"):
        report.named_table("tbl-x", "c", "not a table")
