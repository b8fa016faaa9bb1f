"""The release metadata (one version everywhere, CITATION.cff valid) and the
"Cite this" blocks of the book.

The tests marked ``pdf`` read the built HTML (`make book`); .ci/run runs them
after the book is built, with the PDF tests.
"""

from __future__ import annotations

import html
import json
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "book" / "_ext"))
import cuspidal_cite  # noqa: E402  (the book's Sphinx extension)


@pytest.fixture(scope="module")
def pyproject_version(repo_root):
    return tomllib.loads((repo_root / "pyproject.toml").read_text())["project"]["version"]


@pytest.fixture(scope="module")
def cff(repo_root):
    return yaml.safe_load((repo_root / "CITATION.cff").read_text())


def _notebook_labels(repo_root, prefix):
    """Every figure label of the notebooks (their ``mystnb: figure: name`` metadata)."""
    names = []
    for nb in sorted((repo_root / "book").glob("*.ipynb")):
        for cell in json.loads(nb.read_text())["cells"]:
            fig = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
            if str(fig.get("name", "")).startswith(prefix):
                names.append((nb.stem, fig["name"]))
    return names


# --- release metadata ---------------------------------------------------------
def _cffconvert(path):
    exe = Path(sys.executable).with_name("cffconvert")
    return subprocess.run([str(exe), "--validate", "-i", str(path)], capture_output=True, text=True)


def test_citation_cff_validates_against_its_schema(repo_root):
    out = _cffconvert(repo_root / "CITATION.cff")
    assert out.returncode == 0, out.stdout + out.stderr
    assert "valid according to schema" in out.stdout


def test_citation_cff_an_invalid_file_is_rejected(tmp_path, repo_root):
    bad = tmp_path / "CITATION.cff"
    bad.write_text((repo_root / "CITATION.cff").read_text().replace(
        "cff-version: 1.2.0", "cff-version: 1.2.0\ncolour: red"))
    assert _cffconvert(bad).returncode != 0


def test_one_version_everywhere(repo_root, pyproject_version, cff):
    import cuspidal

    assert cuspidal.__version__ == pyproject_version
    assert str(cff["version"]) == pyproject_version
    assert str(cff["preferred-citation"]["version"]) == pyproject_version
    assert re.fullmatch(r"\d+\.\d+\.\d+", pyproject_version)


def test_cli_json_names_the_version(capsys, pyproject_version):
    from cuspidal.cli.command import main

    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["version"] == pyproject_version


def test_citation_cff_release_fields(repo_root, cff):
    assert re.fullmatch(r"\d{4}-\d{2}-\d{2}", str(cff["date-released"]))
    assert cff["license"] == "MIT"
    assert "MIT" in (repo_root / "LICENSE").read_text()
    book = yaml.safe_load((repo_root / "_config.yml").read_text())
    pref = cff["preferred-citation"]
    assert pref["type"] == "book"
    assert pref["title"] == book["title"] == cff["title"]
    assert str(pref["date-released"]) == str(cff["date-released"])
    assert int(pref["year"]) == int(str(cff["date-released"])[:4])
    paper = [r for r in cff["references"] if "3R positioning manipulators" in r["title"]]
    assert len(paper) == 1 and paper[0]["year"] == 2003
    assert [a["family-names"] for a in paper[0]["authors"]] == ["Baili", "Wenger", "Chablat"]


def test_no_build_time_dates_in_the_config(repo_root):
    """Determinism: the only date the book prints is the fixed release date."""
    cfg = (repo_root / "_config.yml").read_text()
    assert "today_fmt" not in cfg and "last_updated" not in cfg


# --- the extension's rules, checked on the labels themselves ----------------------
@pytest.mark.parametrize(("name", "expected"), [
    ("fig-5d-manipulator", "Figure 5(d)"),
    ("fig-5-overview", "Figure 5"),
    ("fig-1-cusps", "Figure 1"),
    ("fig-12b-x", "Figure 12(b)"),
    ("tbl-4-examples", "Table 4"),
    ("fig-atlas-r2-cusps", None),
    ("fig-analysis-slices", None),
    ("fig-intro-examples", None),
])
def test_paper_element_from_the_label(name, expected):
    assert cuspidal_cite.paper_element(name) == expected


def test_every_paper_figure_label_names_a_paper_figure(repo_root):
    """A label ``fig-<n>...`` must be one of the paper's Figures 1-5 (Figure 5: subfigures a-h)."""
    labels = [n for _, n in _notebook_labels(repo_root, "fig-")]
    assert labels, "no figure labels found in book/*.ipynb"
    for name in labels:
        el = cuspidal_cite.paper_element(name)
        if el is None:
            continue
        m = re.fullmatch(r"Figure (\d+)(?:\(([a-z])\))?", el)
        assert m and 1 <= int(m.group(1)) <= 5, name
        if m.group(2):
            assert m.group(1) == "5" and m.group(2) in "abcdefgh", name


def test_citation_entries_name_book_version_label_and_paper():
    c = cuspidal_cite.Citation(
        name="fig-5d-manipulator", kind="figure", docname="book/05_examples", chapter="Examples",
        description="Example (d) of Table 4", reproduces="Figure 5(d)",
        book_title="cuspidal: one family of 3R manipulators, re-derived", version="9.8.7",
        date="2031-02-03")
    for text in (c.bibtex(), c.plain()):
        assert "fig-5d-manipulator" in text and "9.8.7" in text and "Figure 5(d)" in text
        assert "cuspidal: one family of 3R manipulators, re-derived" in text
    assert c.bibtex().startswith("@misc{cuspidal:fig-5d-manipulator,")
    assert c.bibtex().count("{") == c.bibtex().count("}")
    own = cuspidal_cite.Citation(**{**c.__dict__, "name": "fig-atlas-x", "reproduces": None})
    assert "book's own" in own.plain() and "Figure 5" not in own.plain()


def test_short_caption_drops_the_download_links():
    text = "First sentence of it. Second one. Download: PDF, SVG"
    assert cuspidal_cite.short_caption(text) == "First sentence of it"
    long = "word " * 100
    assert len(cuspidal_cite.short_caption(long)) <= cuspidal_cite.SHORT_CAPTION_CHARS + 2


# --- the paper's tables: found by their anchors ----------------------------------------
def _table_directive_names(nb_path):
    """The ``:name:`` of every ``{table}`` directive in the Markdown outputs of a notebook."""
    names = []
    for cell in json.loads(nb_path.read_text())["cells"]:
        for out in cell.get("outputs", []):
            md = out.get("data", {}).get("text/markdown", "")
            md = "".join(md) if isinstance(md, list) else md
            names += re.findall(r"^`{3,}\{table\}[^\n]*\n:name: (\S+)$", md, flags=re.M)
    return names


@pytest.mark.parametrize("spec", cuspidal_cite.TABLES, ids=lambda t: t.name)
def test_each_paper_table_has_its_anchor_in_the_notebook(repo_root, spec):
    """The committed notebook of the page shows the table once, in a {table}
    directive named by the table's stable name (the anchor the extension needs)."""
    nb = repo_root / f"{spec.docname}.ipynb"
    assert nb.is_file(), f"{spec.name}: no notebook {nb}"
    names = _table_directive_names(nb)
    assert names.count(spec.name) == 1, (
        f"{spec.name}: {names.count(spec.name)} {{table}} directives with ':name: {spec.name}' in "
        f"{nb.name} (its anchors: {names})")
    assert cuspidal_cite.paper_element(spec.name) == f"Table {spec.name.split('-')[1]}"


def test_every_table_anchor_of_the_notebooks_is_cited(repo_root):
    """A paper's table (``tbl-<n>-...``) named in a notebook is listed in TABLES."""
    listed = {(t.docname, t.name) for t in cuspidal_cite.TABLES}
    for nb in sorted((repo_root / "book").glob("*.ipynb")):
        for name in _table_directive_names(nb):
            if cuspidal_cite.paper_element(name):
                assert (f"book/{nb.stem}", name) in listed, f"{nb.name}: {name} is not in TABLES"


def _doctree_with(node_cls, ids):
    from docutils import nodes
    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from docutils.utils import new_document

    doc = new_document("test", get_default_settings(Parser))
    section = nodes.section(ids=["s"])
    section += nodes.title("", "A page")
    section += node_cls("", ids=list(ids))
    doc += section
    return doc


def test_extension_reports_a_missing_or_wrong_anchor():
    """The extension's check (a warning, fatal under -W) fails on a page
    without the anchor, or with the anchor on something that is not a table."""
    from docutils import nodes

    spec = cuspidal_cite.TABLES[0]
    others = [t.name for t in cuspidal_cite.TABLES if t.docname == spec.docname]
    assert cuspidal_cite.missing_tables(_doctree_with(nodes.table, others), spec.docname) == []
    gone = cuspidal_cite.missing_tables(
        _doctree_with(nodes.table, [n for n in others if n != spec.name]), spec.docname)
    assert len(gone) == 1 and spec.name in gone[0] and "not found" in gone[0]
    wrong = cuspidal_cite.missing_tables(_doctree_with(nodes.paragraph, others), spec.docname)
    assert len(wrong) == len(others) and all("not a table" in w for w in wrong)
    assert cuspidal_cite.missing_tables(_doctree_with(nodes.table, []), "book/no_such_page") == []


# --- the built HTML (after `make book`) ----------------------------------------------
def _html(repo_root, stem):
    path = repo_root / "_build" / "html" / "book" / f"{stem}.html"
    assert path.is_file(), f"{path} missing: run `make book` first"
    return path.read_text()


@pytest.mark.pdf
def test_how_to_cite_lists_every_figure_and_table(repo_root):
    page = html.unescape(_html(repo_root, "how_to_cite"))
    names = [n for _, n in _notebook_labels(repo_root, "fig-")]
    names += [t.name for t in cuspidal_cite.TABLES]
    for name in names:
        assert f"@misc{{cuspidal:{name}," in re.sub(r"<[^>]+>", "", page), name
        assert f'href="{_page_of(repo_root, name)}.html#{name}"' in page, name


@pytest.mark.pdf
def test_how_to_cite_folds_every_bibtex_block(repo_root):
    """Every BibTeX entry of the page "How to cite" (the book, the paper, each figure
    and table) is folded in a <details> block, whose <pre> wraps (no sideways scroll)."""
    page = _html(repo_root, "how_to_cite")
    pre = [m.start() for m in re.finditer(r"<pre", page)]
    assert len(pre) >= 2 + len(_notebook_labels(repo_root, "fig-")) + len(cuspidal_cite.TABLES)
    spans = [(m.start(), page.find("</details>", m.start()))
             for m in re.finditer(r'<details class="cite-this">', page)]
    for i in pre:
        assert any(a < i < b for a, b in spans), page[i:i + 120]
    assert "@inproceedings{baili2003," in html.unescape(re.sub(r"<[^>]+>", "", page))


def _page_of(repo_root, name):
    for stem, n in _notebook_labels(repo_root, "fig-"):
        if n == name:
            return stem
    return next(t.docname.split("/")[-1] for t in cuspidal_cite.TABLES if t.name == name)


@pytest.mark.pdf
def test_every_figure_and_table_has_its_cite_block(repo_root):
    labels = _notebook_labels(repo_root, "fig-") + [
        (t.docname.split("/")[-1], t.name) for t in cuspidal_cite.TABLES]
    for stem, name in labels:
        page = _html(repo_root, stem)
        i = page.find(f'id="{name}"')
        assert i >= 0, f"{name}: no element with this id in {stem}.html"
        j = page.find('<details class="cite-this">', i)
        assert j > i, f"{name}: no Cite this block after it"
        block = html.unescape(re.sub(r"<[^>]+>", "", page[j:page.find("</details>", j)]))
        assert f"cuspidal:{name}" in block and f"{name} (" in block, name
        nxt = page.find('id="fig-', i + 1)
        assert nxt < 0 or j < nxt, f"{name}: its Cite this block comes after the next figure"


@pytest.mark.pdf
def test_front_page_shows_the_version_and_links_the_pdf(repo_root, pyproject_version):
    page = _html(repo_root, "01_introduction")
    assert f"Version {pyproject_version}</strong>" in page
    assert 'href="../cuspidal.pdf"' in page


def test_front_page_reads_again_when_the_pdf_appears_or_goes(tmp_path):
    """The PDF link is written only when the PDF exists: its appearance (after
    ``make pdf``) or its removal makes the HTML build read the front page again."""
    from types import SimpleNamespace

    app = SimpleNamespace(outdir=str(tmp_path / "html"),
                          config=SimpleNamespace(root_doc="book/01_introduction"))
    env = SimpleNamespace()
    assert cuspidal_cite.on_env_get_outdated(app, env, set(), set(), set()) == []
    env.cuspidal_pdf = cuspidal_cite._pdf_built(app)
    assert env.cuspidal_pdf is False
    assert cuspidal_cite.on_env_get_outdated(app, env, set(), set(), set()) == []
    (tmp_path / "latex").mkdir()
    (tmp_path / "latex" / cuspidal_cite.PDF_NAME).write_bytes(b"%PDF-1.5")
    assert cuspidal_cite.on_env_get_outdated(app, env, set(), set(), set()) == [
        "book/01_introduction"]
    env.cuspidal_pdf = True
    assert cuspidal_cite.on_env_get_outdated(app, env, set(), set(), set()) == []
    (tmp_path / "latex" / cuspidal_cite.PDF_NAME).unlink()
    assert cuspidal_cite.on_env_get_outdated(app, env, set(), set(), set()) == [
        "book/01_introduction"]
