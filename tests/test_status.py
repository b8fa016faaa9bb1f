import csv
import json

import pytest

from cuspidal.studies import status


def _write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def _notebook(path, figure_names):
    cells = [{"cell_type": "code", "metadata": {"mystnb": {"figure": {"name": n}}},
              "outputs": [{"output_type": "display_data", "data": {"image/png": "AA=="}}],
              "source": "", "execution_count": 1} for n in figure_names]
    path.write_text(json.dumps({"cells": cells, "metadata": {}, "nbformat": 4,
                                "nbformat_minor": 5}))


@pytest.fixture
def tree(tmp_path):
    (tmp_path / "data").mkdir()
    (tmp_path / "book").mkdir()
    return tmp_path


def test_empty_tree_nothing_reproduced(tree):
    rows = status.reproduction_status(tree)
    assert [r["artefact"] for r in rows] == [a.label for a in status.ARTEFACTS]
    assert all(r["status"] == status.NOT_YET for r in rows)
    md = status.status_markdown(rows)
    assert md.count("\n") == len(rows) + 1


def test_figure_needs_named_executed_cell(tree):
    _notebook(tree / "book" / "02_preliminaries.ipynb", ["fig-1-cusps"])
    by = {r["artefact"]: r for r in status.reproduction_status(tree)}
    assert by["Figure 1"]["status"] == status.DONE
    assert by["Figure 2"]["status"] == status.PARTIAL
    assert by["Figure 2"]["detail"] == "no figure yet"


def test_tables_agreement_counted(tree):
    (tree / "book" / "04_analysis.ipynb").write_text('{"cells": []}')
    paper = [
        {"i": 1, "j": 1, "k": 1, "n_cusps": 0, "generic": "true", "n_aspects": 2, "homotopy": ""},
        {"i": 1, "j": 1, "k": 6, "n_cusps": 0, "generic": "true", "n_aspects": 4, "homotopy": ""},
        {"i": 1, "j": 1, "k": 5, "n_cusps": 2, "generic": "false", "n_aspects": 4, "homotopy": ""},
    ]
    computed = [
        # the paper's n_aspects is compared with the merged count; the strict
        # count (n_aspects) plays no part
        {"i": 1, "j": 1, "k": 1, "n_cusps": 0, "generic": "True", "n_aspects": 3,
         "n_aspects_merged": "2.0", "homotopy": ""},
        {"i": 1, "j": 1, "k": 6, "n_cusps": 0, "generic": "True", "n_aspects": 4,
         "n_aspects_merged": 2, "homotopy": ""},
    ]
    _write_csv(tree / "data" / "paper_tables.csv", paper)
    _write_csv(tree / "data" / "classification.csv", computed)
    by = {r["artefact"]: r for r in status.reproduction_status(tree)}
    assert by["Table 1"]["detail"] == "1/2 cells agree with the paper"
    # recomputed in full, but the paper is wrong in one cell: not "reproduced"
    assert by["Table 1"]["status"] == status.CORRECTED
    assert by["Table 2"]["detail"] == "0/1 cells agree with the paper, 1 not computed"
    assert by["Table 2"]["status"] == status.PARTIAL
    assert by["Table 3"]["detail"] == "0/0 cells agree with the paper"


def test_missing_data_file_reported(tree):
    (tree / "book" / "05_examples.ipynb").write_text('{"cells": []}')
    by = {r["artefact"]: r for r in status.reproduction_status(tree)}
    assert by["Table 4"]["status"] == status.PARTIAL
    assert by["Table 4"]["detail"] == "data not computed yet; errata not written yet"
    _write_csv(tree / "data" / "table4.csv", [{"fig": "a"}, {"fig": "b"}])
    by = {r["artefact"]: r for r in status.reproduction_status(tree)}
    assert by["Table 4"]["detail"] == "2 rows computed (paper: 8); errata not written yet"
    assert by["Table 4"]["status"] == status.PARTIAL


def _conclusions(tree, slugs):
    cells = [{"cell_type": "markdown", "source": f"(erratum-{s})=\n### Erratum"} for s in slugs]
    (tree / "book" / "06_conclusions.ipynb").write_text(json.dumps({"cells": cells}))


def test_errata_make_a_table_recomputed_not_reproduced(tree):
    (tree / "book" / "05_examples.ipynb").write_text('{"cells": []}')
    _write_csv(tree / "data" / "table4.csv", [{"fig": "a"}])
    _conclusions(tree, ["binary-quaternary", "table4-cells"])  # one of three missing
    assert {r["artefact"]: r for r in status.reproduction_status(tree)}["Table 4"]["status"] \
        == status.PARTIAL
    _conclusions(tree, ["binary-quaternary", "table4-cells", "table4-c-boundary"])
    row = {r["artefact"]: r for r in status.reproduction_status(tree)}["Table 4"]
    assert row["status"] == status.CORRECTED
    assert row["detail"] == "1 rows computed (paper: 8); Erratum 5, Erratum 10, Erratum 11"


def test_later_results_take_the_chapter_verdict(tree):
    nb = tree / "book" / "09_after_the_paper.ipynb"
    nb.write_text(json.dumps({"cells": [{"cell_type": "markdown", "source":
        "**Verdict (JMD 2005).** *a claim*: **holds**, with the closed form.\n\n"
        "**Verdict (thesis).** *the criteria*: **reproduced in kind** (our definitions)."}]}))
    by = {r["artefact"]: r for r in status.reproduction_status(tree)}
    assert by["Quaternary condition (JMD 2005)"]["status"] == "holds"
    assert by["Quaternary condition (JMD 2005)"]["detail"] == "the chapter's verdict"
    # no verdict printed for it yet: not done
    assert by["Cuspidality condition (Probl. Mech. 2004)"]["status"] == status.PARTIAL
    # a verdict, but its figure is missing
    assert by["Design criteria (Baili's thesis 2004)"]["status"] == status.PARTIAL


def test_future_work_is_studied_and_counts_every_figure(tree):
    _notebook(tree / "book" / "10_relaxing_r3.ipynb",
              ["fig-r3-sections", "fig-r3-types", "fig-r3-types-d3", "fig-other"])
    row = [r for r in status.reproduction_status(tree) if r["chapter"] == r"Relaxing $r_3$"][0]
    assert row["status"] == status.STUDIED
    assert row["detail"] == "3 figures"


def test_repository_status_runs(repo_root):
    rows = status.reproduction_status()
    assert len(rows) == len(status.ARTEFACTS)
    verdicts = {status.chapter_verdict(status.paths.book_dir() / f"{a.chapter}.ipynb", a.verdict)
                for a in status.ARTEFACTS if a.verdict}
    assert {r["status"] for r in rows} <= {status.NOT_YET, status.PARTIAL, status.DONE,
                                           status.CORRECTED, status.STUDIED} | verdicts


def test_homogeneity_counts_distinct_cells(tree):
    (tree / "book" / "04_analysis.ipynb").write_text('{"cells": []}')
    _write_csv(tree / "data" / "split_cells.csv",
               [{"i": 1, "j": 1, "k": 4, "surface": "d4_eq_d3"},
                {"i": 1, "j": 1, "k": 4, "surface": "nodes_on_z0"},
                {"i": 2, "j": 3, "k": 3, "surface": "d4_eq_d3"}])
    row = {r["artefact"]: r for r in status.reproduction_status(tree)}["Homogeneity"]
    assert row["status"] == status.PARTIAL  # its erratum is not written yet
    assert row["detail"] == "2 cells cut, exact: 2 by $G_0$, 1 by $N_0$; errata not written yet"
    _conclusions(tree, ["homogeneity"])
    row = {r["artefact"]: r for r in status.reproduction_status(tree)}["Homogeneity"]
    assert row["status"] == status.CORRECTED
    assert row["detail"] == "2 cells cut, exact: 2 by $G_0$, 1 by $N_0$; Erratum 4"
