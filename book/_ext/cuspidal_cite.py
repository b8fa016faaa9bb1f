"""Sphinx extension of the cuspidal book: the version, and a citation for every figure and table.

* The version (``[project] version`` of ``pyproject.toml``, the one source of the
  package's ``__version__``) and the release date (``date-released`` of
  ``CITATION.cff``) become Sphinx's ``version``/``release``/``today`` (the PDF's
  title page), the MyST substitutions ``{{ version }}`` and
  ``{{ release_date }}``, and a line under the title of the front page (with,
  in HTML, the link to the PDF edition ``cuspidal.pdf`` when it has been built:
  the HTML build after the PDF's reads the front page again to add it).
* Every figure whose label starts with ``fig-`` and every table of the paper
  reproduced by the book (labels ``tbl-``) gets, under its caption, a folded
  "Cite this" block (HTML ``<details>``; nothing in LaTeX) with a BibTeX entry
  and a plain-text line naming the book, its version, the figure's stable name
  and the paper's figure or table it reproduces. The stable name is the label,
  so a citation survives the renumbering of the book's figures.
* The directive ``{cite-list}`` (page "How to cite") lists them all, each
  entry's BibTeX folded in HTML (``<details>``; printed in full in the PDF).
* ``{cite-book}`` and ``{cite-paper}`` give the citation of the whole book and
  of the paper it reproduces: a plain-text line, and the BibTeX folded in the
  same way.

Which paper element a label reproduces is read from the label itself:
``fig-5d-...`` is the paper's Figure 5(d), ``fig-1-...`` its Figure 1,
``tbl-4-...`` its Table 4; a ``fig-`` label without a number after ``fig-``
(``fig-atlas-r2-cusps``) is a figure of the book's own.

The paper's tables are displayed by notebook cells as Markdown outputs, each
in a MyST ``{table}`` directive with a caption and a ``:name:`` (written by
``cuspidal.studies.report.named_table``): the name is the table's stable anchor.
`TABLES` lists the names that must exist and on which page. A name that is
not found there, or that names something other than a table, is a warning, so
the ``-W`` build fails instead of silently losing a citation.

In the PDF every displayed equation is numbered.
"""

from __future__ import annotations

import re
import shutil
import tomllib
from dataclasses import dataclass
from pathlib import Path

import yaml
from docutils import nodes
from docutils.parsers.rst import Directive
from sphinx import addnodes
from sphinx.application import Sphinx
from sphinx.util import logging
from sphinx.util.nodes import make_refnode

logger = logging.getLogger(__name__)

PDF_NAME = "cuspidal.pdf"
PAPER_SHORT = "Baili, Wenger and Chablat (ICAR 2003)"
PAPER_FULL = (
    "M. Baili, P. Wenger and D. Chablat, Classification of one family of 3R "
    "positioning manipulators, Proceedings of the 11th International Conference "
    "on Advanced Robotics (ICAR 2003), Coimbra, Portugal, 2003"
)
PAPER_BIBTEX = """@inproceedings{baili2003,
  author    = {Baili, Maher and Wenger, Philippe and Chablat, Damien},
  title     = {Classification of one family of {3R} positioning manipulators},
  booktitle = {Proceedings of the 11th International Conference on Advanced
               Robotics (ICAR 2003)},
  address   = {Coimbra, Portugal},
  year      = {2003},
}"""
AUTHOR = "The cuspidal contributors"
SHORT_CAPTION_CHARS = 110


@dataclass(frozen=True)
class TableSpec:
    """A table of the paper as the book displays it, found by its anchor."""

    name: str        # stable name, ``tbl-<paper number>-...``: the ``:name:`` of its {table} directive
    docname: str     # the page that shows it
    title: str       # what it is (plain text), the description of its citation


TABLES = (
    TableSpec("tbl-1-cells-0-cusps", "book/04_analysis",
              "Cells with 0 cusp points, printed and recomputed"),
    TableSpec("tbl-2-cells-2-cusps", "book/04_analysis",
              "Cells with 2 cusp points, printed and recomputed"),
    TableSpec("tbl-3-cells-4-cusps", "book/04_analysis",
              "Cells with 4 cusp points, printed and recomputed"),
    TableSpec("tbl-4-examples", "book/05_examples",
              "The eight example manipulators, printed and recomputed"),
)


# --- what a label reproduces ---------------------------------------------------
_FIG = re.compile(r"^fig-(\d+)([a-z])?(?:-|$)")
_TBL = re.compile(r"^tbl-(\d+)(?:-|$)")


def paper_element(name: str) -> str | None:
    """The paper's figure or table that the label `name` reproduces (None: the book's own).

    >>> paper_element("fig-5d-manipulator"), paper_element("fig-1-cusps")
    ('Figure 5(d)', 'Figure 1')
    >>> paper_element("tbl-4-examples"), paper_element("fig-atlas-r2-cusps")
    ('Table 4', None)
    """
    m = _FIG.match(name)
    if m:
        return f"Figure {m.group(1)}" + (f"({m.group(2)})" if m.group(2) else "")
    m = _TBL.match(name)
    if m:
        return f"Table {m.group(1)}"
    return None


def _tex_plain(tex: str) -> str:
    """Inline TeX as plain text: ``\\det J``, ``\\theta_3`` -> ``det J``, ``θ3``."""
    greek = {"theta": "θ", "rho": "ρ", "pi": "π", "alpha": "α", "det": "det", "leq": "≤",
             "geq": "≥", "times": "×", "pm": "±"}
    tex = re.sub(r"\\([a-zA-Z]+)", lambda m: greek.get(m.group(1), m.group(1)), tex)
    return re.sub(r"[\\$_^{}]", "", tex)


def node_plain(node: nodes.Node) -> str:
    """The text of `node`, its math as plain text."""
    if isinstance(node, nodes.math):
        return _tex_plain(node.astext())
    if isinstance(node, nodes.Text):
        return node.astext()
    return "".join(node_plain(c) for c in node.children)


def short_caption(text: str) -> str:
    """The first sentence of a caption, without its download links or a long tail."""
    text = " ".join(text.split("Download:", 1)[0].split()).strip()
    first = re.split(r"(?<=[a-z0-9)])\. ", text, maxsplit=1)[0].rstrip(". ")
    if len(first) > SHORT_CAPTION_CHARS:
        first = first[:SHORT_CAPTION_CHARS].rsplit(" ", 1)[0].rstrip(",;:") + " …"
    return first


def _bibtex_escape(text: str) -> str:
    return re.sub(r"([&%#])", r"\\\1", text)


@dataclass(frozen=True)
class Citation:
    """The citation of one figure or table of the book."""

    name: str
    kind: str            # "figure" or "table"
    docname: str
    chapter: str
    description: str
    reproduces: str | None
    book_title: str
    version: str
    date: str

    @property
    def year(self) -> str:
        return self.date[:4]

    @property
    def origin(self) -> str:
        if self.reproduces:
            return f"reproduces {self.reproduces} of {PAPER_SHORT}"
        return "a figure of the book's own, not in the paper"

    def plain(self) -> str:
        return (f"{AUTHOR} ({self.year}). {self.kind.capitalize()} {self.name} "
                f"({self.origin}). In: {self.book_title}, version {self.version}, "
                f"released {self.date}.")

    def bibtex(self) -> str:
        note = (f"Stable name {self.name}; " + (
            f"reproduces {self.reproduces} of: {PAPER_FULL}" if self.reproduces
            else "the book's own figure, not in the paper"))
        fields = [
            ("author", "{" + AUTHOR + "}"),
            ("title", f"{self.description} [{self.kind} {self.name}]"),
            ("howpublished", f"In: {self.book_title}, version {self.version}, "
                             f"chapter ``{self.chapter}''"),
            ("year", self.year),
            ("version", self.version),
            ("note", note),
        ]
        body = ",\n".join(f"  {k:<12} = {{{_bibtex_escape(v) if k != 'author' else v}}}"
                          for k, v in fields)
        return f"@misc{{cuspidal:{self.name},\n{body},\n}}"


# --- nodes -------------------------------------------------------------------
class cite_this(nodes.General, nodes.Element):
    """The folded block under a caption: <details> in HTML, nothing elsewhere."""


class folded(nodes.General, nodes.Element):
    """BibTeX folded under a summary line (``summary``): <details> in HTML, its
    children printed in full elsewhere (the PDF)."""


class cite_list(nodes.General, nodes.Element):
    """Placeholder of the {cite-list} directive, filled when the doctree is resolved."""


def visit_cite_this_html(self, node):
    self.body.append('<details class="cite-this"><summary>Cite this</summary>\n')


def depart_cite_this_html(self, node):
    self.body.append("</details>\n")


def visit_folded_html(self, node):
    self.body.append('<details class="cite-this"><summary>%s</summary>\n'
                     % self.encode(node.get("summary", "BibTeX")))


def visit_plain(self, node):
    """Elsewhere than HTML: the children, unfolded."""


def skip(self, node):
    raise nodes.SkipNode


class CiteListDirective(Directive):
    """``{cite-list}``: the citation of every figure and table of the book."""

    has_content = False

    def run(self):
        return [cite_list("")]


def book_citation(cfg) -> tuple[str, str]:
    """The BibTeX entry and the plain-text line of the whole book (as CITATION.cff's preferred citation)."""
    year = cfg.today[:4]
    bib = (f"@book{{cuspidal,\n"
           f"  author    = {{{{{AUTHOR}}}}},\n"
           f"  title     = {{{_bibtex_escape(book_title(cfg))}}},\n"
           f"  year      = {{{year}}},\n"
           f"  version   = {{{cfg.version}}},\n"
           f"  edition   = {{Version {cfg.version}, released {cfg.today}}},\n"
           f"  note      = {{Jupyter Book and Python package cuspidal; reproduces: {PAPER_FULL}}},\n"
           f"}}")
    plain = (f"{AUTHOR} ({year}). {book_title(cfg)}. Version {cfg.version}, released {cfg.today}. "
             f"Reproduces {PAPER_SHORT}.")
    return bib, plain


class CiteBookDirective(Directive):
    """``{cite-book}``: the citation of the whole book, with its version."""

    has_content = False

    def run(self):
        cfg = self.state.document.settings.env.config
        bib, plain = book_citation(cfg)
        return _plain_and_bibtex(plain, bib)


class CitePaperDirective(Directive):
    """``{cite-paper}``: the citation of the paper the book reproduces."""

    has_content = False

    def run(self):
        plain = PAPER_FULL.replace(", Proceedings", ". In: Proceedings", 1) + "."
        return _plain_and_bibtex(plain, PAPER_BIBTEX)


def _plain_and_bibtex(plain: str, bib: str) -> list[nodes.Node]:
    """A plain-text citation, then its BibTeX folded."""
    return [nodes.paragraph("", "", nodes.strong("", "Plain text: "), nodes.Text(plain)),
            folded("", nodes.literal_block(bib, bib, language="bibtex"), summary="BibTeX")]


def _cite_block(c: Citation) -> list[nodes.Node]:
    """The BibTeX entry and the plain-text line of one citation."""
    bib = nodes.literal_block(c.bibtex(), c.bibtex(), language="bibtex")
    plain = nodes.paragraph("", "", nodes.strong("", "Plain text: "), nodes.Text(c.plain()))
    return [bib, plain]


# --- version ------------------------------------------------------------------
def _release_info(root: Path) -> tuple[str, str]:
    version = tomllib.loads((root / "pyproject.toml").read_text())["project"]["version"]
    cff = yaml.safe_load((root / "CITATION.cff").read_text())
    date = str(cff["date-released"])
    return version, date


def book_title(config) -> str:
    """The book's title (Jupyter Book puts ``title`` of _config.yml in ``html_title``)."""
    return config.html_title or config.project


def on_config_inited(app: Sphinx, config) -> None:
    version, date = _release_info(Path(app.srcdir))
    config.version = version
    config.release = version
    config.today = date
    subs = dict(config.myst_substitutions or {}) if hasattr(config, "myst_substitutions") else {}
    subs.update(version=version, release_date=date)
    config.myst_substitutions = subs
    static = str(Path(__file__).parent / "static")
    if static not in config.html_static_path:
        config.html_static_path = [*config.html_static_path, static]


# --- collecting and inserting ---------------------------------------------------
def _env_store(env) -> dict[str, list[dict]]:
    if not hasattr(env, "cuspidal_cites"):
        env.cuspidal_cites = {}
    return env.cuspidal_cites


def _chapter_title(doctree) -> str:
    for sec in doctree.findall(nodes.section):
        return node_plain(sec[0])
    return ""


def _front_line(app: Sphinx, docname: str) -> nodes.Node:
    cfg = app.config
    para = nodes.paragraph(classes=["cuspidal-version"])
    para += nodes.strong("", f"Version {cfg.version}")
    para += nodes.Text(f", released {cfg.today}. Cite it, and each figure and table, as in ")
    xref = addnodes.pending_xref("", nodes.inline("", "How to cite"), refdomain="std",
                                 reftype="doc", reftarget="/book/how_to_cite",
                                 refexplicit=True, refwarn=True)
    para += xref
    para += nodes.Text(".")
    # the link to the PDF edition only when the PDF exists (it is built by the
    # PDF target, not by the HTML one): no broken link on the front page
    app.env.cuspidal_pdf = _pdf_built(app)
    if not app.env.cuspidal_pdf:
        return [para]
    html = addnodes.only(expr="html")
    hpara = nodes.paragraph(classes=["cuspidal-pdf"])
    uri = "../" * docname.count("/") + PDF_NAME
    hpara += nodes.Text("The whole book is also a ")
    hpara += nodes.reference("", "PDF edition", refuri=uri, classes=["download"])
    hpara += nodes.Text(".")
    html += hpara
    return [para, html]


def _pdf_built(app: Sphinx) -> bool:
    """Whether the PDF edition has been built beside this build (``_build/latex``)."""
    return (Path(app.outdir).parent / "latex" / PDF_NAME).is_file()


def on_env_get_outdated(app: Sphinx, env, added, changed, removed) -> list[str]:
    """Read the front page again when the PDF edition appeared or went (its link)."""
    if getattr(env, "cuspidal_pdf", None) is not None \
            and env.cuspidal_pdf != _pdf_built(app):
        return [app.config.root_doc]
    return []


def find_anchor(doctree, name: str):
    """The element of `doctree` whose anchor (HTML id, LaTeX label) is `name`, or None."""
    for node in doctree.findall(nodes.Element):
        if name in node.get("ids", ()):
            return node
    return None


def missing_tables(doctree, docname: str) -> list[str]:
    """Why each table of `TABLES` on page `docname` cannot be cited (empty: all found)."""
    out = []
    for spec in TABLES:
        if spec.docname != docname:
            continue
        node = find_anchor(doctree, spec.name)
        if node is None:
            out.append(f"table {spec.name} (paper {paper_element(spec.name)}) not found in {docname}: "
                       f"no element with this anchor (the :name: of its {{table}} directive)")
        elif not isinstance(node, nodes.table):
            out.append(f"{spec.name} in {docname} names a {type(node).__name__}, not a table")
    return out


def on_doctree_read(app: Sphinx, doctree) -> None:
    env = app.env
    docname = env.docname
    store = _env_store(env)
    store.pop(docname, None)
    cfg = app.config
    chapter = _chapter_title(doctree)
    found: list[tuple[nodes.Element, Citation]] = []

    def cite(name, kind, description):
        return Citation(name=name, kind=kind, docname=docname, chapter=chapter,
                        description=description, reproduces=paper_element(name),
                        book_title=book_title(cfg), version=cfg.version, date=cfg.today)

    for node in doctree.findall(lambda n: isinstance(n, (nodes.figure, nodes.table))):
        names = [i for i in node["ids"] if i.startswith(("fig-", "tbl-"))]
        if not names:
            continue
        caps = [c for c in node.children if isinstance(c, (nodes.caption, nodes.title))]
        desc = short_caption(node_plain(caps[0])) if caps else names[0]
        kind = "figure" if isinstance(node, nodes.figure) else "table"
        found.append((node, cite(names[0], kind, desc)))

    for problem in missing_tables(doctree, docname):
        logger.warning(f"cuspidal_cite: {problem}; see TABLES in book/_ext/cuspidal_cite.py",
                       location=docname)
    titles = {spec.name: spec.title for spec in TABLES if spec.docname == docname}
    found = [(node, cite(c.name, c.kind, titles[c.name])) if c.name in titles else (node, c)
             for node, c in found]

    for node, c in found:
        block = cite_this("", *_cite_block(c))
        node.parent.insert(node.parent.index(node) + 1, block)

    if found:
        store[docname] = [c.__dict__ for _, c in found]

    if docname == cfg.root_doc:
        section = next(doctree.findall(nodes.section), None)
        if section is not None:
            # LaTeX drops the root page's title (it is the document's): give
            # the PDF an unnumbered chapter of that name
            name = section[0].astext()
            # its figures are numbered 1, 2, ... as in the HTML, where the root
            # page is outside the numbered chapters (not 0.1, 0.2, ...); the
            # chapters' numbering is restored at the end of the page
            raw = nodes.raw("", "\\chapter*{%s}\\addcontentsline{toc}{chapter}{%s}\n"
                            "\\let\\cuspidalthefigure\\thefigure"
                            "\\renewcommand{\\thefigure}{\\arabic{figure}}\n"
                            % (name, name), format="latex")
            for i, n in enumerate([raw, *_front_line(app, docname)]):
                section.insert(1 + i, n)
            # (at the end of the page's last section, which has no subsection)
            last = list(doctree.findall(nodes.section))[-1]
            last += nodes.raw("", "\\let\\thefigure\\cuspidalthefigure\n",
                              format="latex")


def on_purge(app, env, docname):
    _env_store(env).pop(docname, None)


def on_merge(app, env, docnames, other):
    store = _env_store(env)
    for d, v in _env_store(other).items():
        if d in docnames:
            store[d] = v


def _number_equations(app: Sphinx, doctree) -> None:
    """LaTeX: number every displayed equation of the chapters, as the figures are (``(3.1)``).

    Only the LaTeX writer reads these labels (the HTML keeps its unnumbered
    equations, which cannot be confused with the paper's (1)-(4)). The root
    page, the PDF's unnumbered first chapter, keeps unnumbered equations.
    """
    root = Path(app.env.doc2path(app.config.root_doc))
    for i, node in enumerate(doctree.findall(nodes.math_block)):
        if node.get("label") or node.get("nowrap") or not node.source \
                or Path(node.source) == root:
            continue
        node["label"] = f"cuspidal-eq-{i}"
        node["docname"] = app.env.path2doc(node.source) or app.config.root_doc


def on_doctree_resolved(app: Sphinx, doctree, fromdocname: str) -> None:
    if app.builder.format == "latex":
        _number_equations(app, doctree)
    store = _env_store(app.env)
    for placeholder in list(doctree.findall(cite_list)):
        out: list[nodes.Node] = []
        for docname in sorted(store):
            for entry in store[docname]:
                c = Citation(**entry)
                head = nodes.paragraph()
                label = nodes.literal("", c.name)
                if app.builder.format == "latex":
                    # one assembled document: refer to the label of the page itself
                    ref = nodes.reference("", "", label, internal=True,
                                          refuri=f"%{c.docname}#{c.name}")
                else:
                    ref = make_refnode(app.builder, fromdocname, c.docname, c.name, label)
                head += ref
                head += nodes.Text(f" ({c.kind}, chapter “{c.chapter}”): {c.description}. "
                                   + c.origin[0].upper() + c.origin[1:] + ".")
                out.append(head)
                out.append(folded("", *_cite_block(c), summary="BibTeX and plain text"))
        if not out:
            logger.warning("cuspidal_cite: {cite-list} found no figure or table to list",
                           location=fromdocname)
        placeholder.replace_self(out)


def on_build_finished(app: Sphinx, exception) -> None:
    """Ship the PDF edition with the HTML when it has been built (``make pdf``)."""
    if exception is not None or app.builder.format != "html":
        return
    pdf = Path(app.outdir).parent / "latex" / PDF_NAME
    if pdf.is_file():
        shutil.copyfile(pdf, Path(app.outdir) / PDF_NAME)


def setup(app: Sphinx):
    app.add_node(cite_this, html=(visit_cite_this_html, depart_cite_this_html),
                 latex=(skip, None), text=(skip, None), man=(skip, None),
                 texinfo=(skip, None))
    app.add_node(folded, html=(visit_folded_html, depart_cite_this_html),
                 latex=(visit_plain, visit_plain), text=(visit_plain, visit_plain),
                 man=(visit_plain, visit_plain), texinfo=(visit_plain, visit_plain))
    app.add_node(cite_list, html=(skip, None), latex=(skip, None))
    app.add_directive("cite-list", CiteListDirective)
    app.add_directive("cite-book", CiteBookDirective)
    app.add_directive("cite-paper", CitePaperDirective)
    app.connect("config-inited", on_config_inited, priority=400)
    app.connect("doctree-read", on_doctree_read)
    app.connect("env-purge-doc", on_purge)
    app.connect("env-get-outdated", on_env_get_outdated)
    app.connect("env-merge-info", on_merge)
    app.connect("doctree-resolved", on_doctree_resolved)
    app.connect("build-finished", on_build_finished)
    app.add_css_file("cuspidal_cite.css")
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True,
            "env_version": 3}
