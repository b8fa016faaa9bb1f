"""The PDF edition (`make pdf` -> _build/latex/cuspidal.pdf), opened with pypdf.

Marked ``pdf``: deselected by default (`make test` needs no TeX), run by .ci/run
after `make pdf`. What must be in it is read from the sources (the chapters of
_toc.yml, the figure captions of the notebooks), not from the PDF.
"""

from __future__ import annotations

import json
import re
import tomllib
import unicodedata

import pytest
import yaml

pytestmark = pytest.mark.pdf

MIN_PAGES = 40  # the book's eight chapters with their figures are ~90 pages; far fewer means pages went missing


def _norm(text: str) -> str:
    """Text compared as words: NFKC (ligatures, math italics), straight quotes, no hyphenation, one space."""
    text = unicodedata.normalize("NFKC", text)
    text = text.replace("’", "'").replace("‘", "'").replace("“", '"').replace("”", '"')
    text = re.sub(r"-\s*\n\s*", "-", text)
    return " ".join(text.split())


def _squash(text: str) -> str:
    """Without any whitespace: pypdf drops or adds spaces between the words of xelatex's fonts."""
    return re.sub(r"\s+", "", _norm(text))


@pytest.fixture(scope="module")
def pdf_path(repo_root):
    path = repo_root / "_build" / "latex" / "cuspidal.pdf"
    assert path.is_file(), f"{path} missing: run `make pdf` first"
    return path


@pytest.fixture(scope="module")
def reader(pdf_path):
    from pypdf import PdfReader

    return PdfReader(pdf_path)


@pytest.fixture(scope="module")
def pages(reader):
    return [p.extract_text() or "" for p in reader.pages]


@pytest.fixture(scope="module")
def text(pages):
    return _squash("\n".join(pages))


def _chapters(repo_root):
    toc = yaml.safe_load((repo_root / "_toc.yml").read_text())
    files = [toc["root"]] + [c["file"] for c in toc["chapters"]]
    titles = []
    for f in files:
        nb = repo_root / f"{f}.ipynb"
        if nb.exists():
            first = "".join(json.loads(nb.read_text())["cells"][0]["source"])
        else:
            first = (repo_root / f"{f}.md").read_text()
        title = next(ln[2:].strip() for ln in first.splitlines() if ln.startswith("# "))
        # inline math of a heading as the PDF's text shows it: $r_3$ -> r3
        titles.append(re.sub(r"\$([^$]*)\$", lambda g: re.sub(r"[\\_{}^]", "", g.group(1)), title))
    return titles


def _paper_figure_captions(repo_root):
    """(label, the caption's leading words before any math or markup) of each figure of the paper."""
    out = []
    for nb in sorted((repo_root / "book").glob("*.ipynb")):
        for cell in json.loads(nb.read_text())["cells"]:
            fig = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
            if re.match(r"fig-\d", str(fig.get("name", ""))):
                cap = re.split(r"[$`{\\]", fig["caption"].replace("**", ""), maxsplit=1)[0]
                words = _norm(cap).split()[:12]
                assert len(words) >= 3, f"{fig['name']}: caption starts with math; compare another way"
                out.append((fig["name"], _squash(" ".join(words).rstrip(",;:("))))
    return out


def test_page_count(reader):
    assert len(reader.pages) >= MIN_PAGES


def test_title_page_has_the_title_and_version(repo_root, pages):
    version = tomllib.loads((repo_root / "pyproject.toml").read_text())["project"]["version"]
    title = yaml.safe_load((repo_root / "_config.yml").read_text())["title"]
    first = _squash(pages[0])
    assert version in first
    assert _squash(title) in first


def test_every_chapter_title(repo_root, text):
    titles = _chapters(repo_root)
    assert len(titles) >= 9
    for t in titles:
        assert _squash(t) in text, f"chapter {t!r} not in the PDF"


def test_chapters_are_numbered(repo_root, text):
    for i, t in enumerate(_chapters(repo_root)[1:], start=1):
        assert re.search(rf"{i}{re.escape(_squash(t))}", text), f"chapter {i} {t!r} unnumbered"


def test_every_paper_figure_caption(repo_root, text):
    caps = _paper_figure_captions(repo_root)
    assert len(caps) >= 12  # Figures 1, 2, 4, 5(a)-(h) and the Figure 5 overview
    for name, words in caps:
        # as a caption: right after its number "Book fig. 4.3:"
        assert re.search(r"Bookfig\.\d+\.\d+:" + re.escape(words), text), \
            f"{name}: caption {words!r} not in the PDF"


def test_figures_tables_and_equations_are_numbered(text):
    assert re.search(r"Bookfig\.\d+\.\d+:", text)
    assert re.search(r"Booktable\d+\.\d+:Reproductionofthepaper'sTable1", text)
    assert re.search(r"\(\d+\.\d+\)", text)  # numbered equations


def test_no_unresolved_reference(text):
    assert "??" not in text


def test_bibliography(text, repo_root):
    assert "Bibliography" in text and "UNCERTAINidentification" in text
    bib = (repo_root / "book" / "references.bib").read_text()
    for family in ("Burdick", "Khalil", "Corvez"):
        assert family in bib and family in text


def test_html_offers_the_pdf(repo_root, pdf_path):
    shipped = repo_root / "_build" / "html" / "cuspidal.pdf"
    assert shipped.is_file(), "make pdf copies the PDF into _build/html"
    assert shipped.read_bytes() == pdf_path.read_bytes()
    front_page = repo_root / "_build" / "html" / "book" / "01_introduction.html"
    assert front_page.is_file(), f"{front_page} missing: run `make book` first"
    front = front_page.read_text()
    assert 'href="../cuspidal.pdf"' in front


def test_pdf_dates_are_the_release_date(repo_root, reader):
    """Determinism: no build-time date in the PDF (make pdf sets SOURCE_DATE_EPOCH)."""
    cff = yaml.safe_load((repo_root / "CITATION.cff").read_text())
    created = reader.metadata.creation_date
    assert created is not None and created.date().isoformat() == str(cff["date-released"])


def _html_captions(repo_root):
    """(number, leading words of the caption) of every numbered figure and table of the HTML."""
    import html as html_lib

    out = []
    for page in sorted((repo_root / "_build" / "html" / "book").glob("*.html")):
        src = page.read_text()
        for num, cap in re.findall(r'<span class="caption-number">([^<]*)</span>'
                                   r'<span class="caption-text">(.*?)</span>', src, re.S):
            cap = html_lib.unescape(re.sub(r"<[^>]+>", "", cap))
            # the leading words, before any mathematics (MathJax source in HTML)
            words = _norm(re.split(r"[\\$]|\\\(", cap, maxsplit=1)[0]).split()[:8]
            if len(words) >= 3:
                out.append((page.stem, num.strip(), " ".join(words).rstrip(",;:(")))
    return out


def test_figure_and_table_numbers_are_the_same_in_html_and_pdf(repo_root, text):
    """'Book fig. 4.3' names the same figure in both editions: each HTML caption's
    number is, in the PDF, followed by the same caption."""
    caps = _html_captions(repo_root)
    assert len(caps) >= 30, "the HTML's numbered captions went missing: run `make book`"
    wrong = [(stem, num, words) for stem, num, words in caps
             if _squash(f"{num}:{words}") not in text]
    assert not wrong, f"{len(wrong)} of {len(caps)} captions numbered otherwise in the PDF: {wrong[:5]}"
