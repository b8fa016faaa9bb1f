"""Reader-lint: the built HTML book keeps the book's style rules (issue 20).

Run after `make book` with the browser checks (marker `browser`; `make browser`
and `.ci/run` run it). It reads the HTML files of ``_build/html`` (or of the
directory in ``CUSPIDAL_HTML``) with BeautifulSoup, no browser needed. Only
the article of each page is read (``<article class="bd-article">``), never
the navigation.

What the reader sees, as the built HTML marks it:

* A code cell's input is *visible* unless it is removed (tag ``remove-input``:
  no input in the HTML) or folded (tags ``hide-input``/``hide-cell``: inside a
  ``<details class="hide ...">``). An output is visible unless it is removed
  or folded in the same way. Visible code cells are the method, not prose.
* *Reader text* is everything else in the article: the prose of markdown
  cells, headings, captions, admonitions, and the HTML tables and text that
  visible outputs show. Typeset mathematics (``\\(..\\)``, ``\\[..\\]``,
  ``.math``) is the book's notation and is not read as text.

The rules, each a test below:

1. ``test_no_code_names_in_reader_text``: no inline code literal and no
   identifier of code (``snake_case`` names, ``module.function`` names, file
   names) in reader text. Exempt pages are listed in ``CODE_NAMES_ALLOWED_ON``.
2. ``test_no_developer_words_in_reader_text``: the words of ``DEVELOPER_WORDS``
   appear only on the pages of ``DEVELOPER_WORDS_ALLOWED_ON``.
3. ``test_no_wide_visible_code_line``: no visible code line (code cell input
   or code block) is wider than ``MAX_CODE_COLUMNS`` characters, on every page.
4. ``test_no_visible_glue_or_assert``: no visible code line is a ``glue(..)``
   call or an ``assert``: they guard the prose and belong in removed cells.
5. ``test_no_raw_python_values_in_outputs``: a visible output shows results as
   HTML tables, typeset mathematics or figures, never as plain text (a print
   or a repr: booleans, lists, dicts). Exempt pages: ``RAW_OUTPUT_ALLOWED_ON``.
   In visible HTML tables, no cell holds a Python repr, and in every table of
   the page, folded or not, no cell holds a Python boolean (``True``/``False``:
   the book writes yes/no).

Rule 1 also reads the text of download links (a file is offered by what it
holds, "the table of the cells", not by its file name), and rule 2 knows some
words of the library's implementation (vectorised, the plotting library, the
book's tests, "1,000 ok").

A violation that is known and not yet mended goes in ``KNOWN`` with its
reason; a ``KNOWN`` entry that no longer occurs fails too (the list stays
honest). Figure text (font sizes, names in SVG legends) is not checked here.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
import yaml
from bs4 import BeautifulSoup, Tag

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[1]

#: the width of the content column in characters of code (ruff's and the
#: book's line length): a longer line scrolls sideways
MAX_CODE_COLUMNS = 88

#: pages whose prose may name the code, each with its reason
CODE_NAMES_ALLOWED_ON = {
    "08_your_manipulator": "the tutorial for designers teaches the API: its prose names the calls",
    "reproducing": "the build appendix names the files, make targets and tools it documents",
}

#: pages where the developer's words belong, each with its reason
DEVELOPER_WORDS_ALLOWED_ON = {
    "reproducing": "the build appendix is where the tests, the build and the machine are told",
}

#: pages that may show plain-text outputs, each with its reason
RAW_OUTPUT_ALLOWED_ON = {
    "08_your_manipulator": "the tutorial shows what the calls return, as a designer will see it",
}

#: names that one page may show, as a regular expression, with the reason
NAMES_ALLOWED = {
    "how_to_cite": (
        r"(?:fig|tbl)-[\w-]+|CITATION\.cff|(?:book/)?references\.bib",
        "a citer refers to a figure or table by its label, the stable name of its anchor, "
        "and takes the entries from the repository's citation files",
    ),
}

#: words of the developer's register (regular expressions, whole words, any case)
DEVELOPER_WORDS = (
    "pytest",
    "nbval",
    "glue",  # not "glued": the sides of the cut torus are glued, in chapter 2
    "dask",
    "parquet",
    "workers?",
    "test suite",
    "unit tests?",
    "load average",
    "throughput",
    "benchmarks?",
    r"make (?:book|test|test-slow|data|notebooks|bench|pdf|browser|venv)",
    "CI",
    "vectori[sz]ed",  # how the library computes, not what
    r"plotly(?:\.js)?",
    r"(?:the )?book['’]s tests",  # Sphinx prints the apostrophe curly
    "the tests",  # the library's tests are the appendix's business
    r"\d[\d,]* ok",  # a status count of a run ("1,000,000 ok")
)

#: Known violations, not mended yet: (rule, page) -> (reason, the offending texts).
#: Each text must still occur (a stale entry fails), and nothing else may.
#: (None are left: every violation the lint found at its introduction is mended.)
KNOWN: dict[tuple[str, str], tuple[str, tuple[str, ...]]] = {}

# --- reading the HTML ---------------------------------------------------------

#: elements whose text is not reader text: scripts, the method (visible code),
#: typeset mathematics, the headings' permalink signs
_NOT_TEXT = "script, style, div.cell_input, .math, mjx-container, a.headerlink"
#: the elements that end a line of reader text
_BLOCKS = ["p", "li", "td", "th", "dt", "dd", "h1", "h2", "h3", "h4", "h5", "h6",
           "caption", "figcaption", "pre", "div", "tr", "summary"]

_SNAKE = re.compile(r"(?<![\w./\\-])[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)+(?![\w(-])")
_MODULES = ("cuspidal|cad|criteria|symbolic|atlas|offset_atlas|posture|report|status|studies"
            "|plotting|singular|model|np|sp|plt|numpy|sympy")
_DOTTED = re.compile(rf"(?<![\w./-])(?:{_MODULES})\.[A-Za-z_]\w*")
_FILE = re.compile(r"(?<![\w/-])[\w./-]+\.(?:py|ipynb|csv|json|parquet|cfg|toml|ya?ml|bib|cff"
                   r"|npz|pdf)\b")
_CALL = re.compile(r"(?<![\w.])[a-z_][a-z0-9_]*\((?!s\))[^()]{0,40}\)")
_TEX = re.compile(r"\\\(.*?\\\)|\\\[.*?\\\]|\$\$.*?\$\$", re.S)


def html_dir() -> Path:
    return Path(os.environ.get("CUSPIDAL_HTML", REPO / "_build" / "html"))


def toc_pages() -> list[str]:
    """The stems of every page of ``_toc.yml``, in reading order."""
    toc = yaml.safe_load((REPO / "_toc.yml").read_text())
    files = [toc["root"], *(c["file"] for c in toc.get("chapters") or [])]
    return [Path(f).name for f in files]


_ARTICLES: dict[str, Tag] = {}


def article(stem: str) -> Tag:
    """The article of page `stem` (parsed once)."""
    if stem not in _ARTICLES:
        page = html_dir() / "book" / f"{stem}.html"
        if not page.is_file():
            pytest.fail(f"{page} is missing: the page is in _toc.yml but not in the build")
        soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")
        art = soup.find("article", class_="bd-article")
        assert art is not None, f"{page}: no <article class='bd-article'>"
        _ARTICLES[stem] = art
    return _ARTICLES[stem]


def _folded(tag: Tag) -> bool:
    """Inside a folded block (``<details>``): the reader sees it only on demand."""
    return tag.find_parent("details") is not None


def visible_code_blocks(art: Tag) -> list[Tag]:
    """Every ``<pre>`` of code the reader sees unfolded: cell inputs and code blocks."""
    return [
        pre for pre in art.find_all("pre")
        if pre.find_parent(class_="cell_output") is None and not _folded(pre)
    ]


def visible_outputs(art: Tag) -> list[Tag]:
    """Every output block the reader sees unfolded (one ``div.output`` each)."""
    return [o for o in art.select("div.cell_output div.output") if not _folded(o)]


def inline_code(art: Tag) -> list[Tag]:
    """Inline code literals of reader text (the figures' download links are not code)."""
    return [
        c for c in art.find_all("code")
        if c.find_parent("pre") is None and c.find_parent(class_="cell_input") is None
        and "download" not in (c.get("class") or []) and not _folded(c)
    ]


_LINES: dict[int, list[str]] = {}


def reader_lines(art: Tag) -> list[str]:
    """The reader text of `art`, one line per block, without code, math or folded parts.

    Visible outputs (tables, printed text) are reader text; inline code is left
    out here (``inline_code`` reports it).
    """
    if id(art) in _LINES:
        return _LINES[id(art)]
    key, art = id(art), BeautifulSoup(str(art), "html.parser")
    for tag in art.select(_NOT_TEXT):
        tag.decompose()
    for tag in art.find_all(["details", "code"]):
        tag.decompose()
    for tag in art.find_all(_BLOCKS):
        tag.append("\n")
    text = _TEX.sub(" ", art.get_text())
    _LINES[key] = [line.strip() for line in text.splitlines() if line.strip()]
    return _LINES[key]


# --- the rules ----------------------------------------------------------------


def download_texts(art: Tag) -> list[str]:
    """The texts of the download links of reader text (the figures' "PDF", "SVG" ...)."""
    return [
        a.get_text() for a in art.select("a.download")
        if a.find_parent("pre") is None and not _folded(a)
    ]


def code_name_violations(art: Tag, allowed: str | None = None) -> list[str]:
    """Inline code literals, and names of code in the reader text of `art`
    (download links included: a file name there is a code name too).

    `allowed`: a regular expression of the names a page may show.
    """
    found = ["`" + c.get_text() + "`" for c in inline_code(art)]
    for line in reader_lines(art):
        for rx in (_SNAKE, _DOTTED, _FILE, _CALL):
            found += [m.group(0) for m in rx.finditer(line)]
    for text in download_texts(art):
        found += ["download " + m.group(0) for m in _FILE.finditer(text)]
    if allowed:
        found = [f for f in found if not re.fullmatch(allowed, f.strip("`"))]
    return found


_DEV = re.compile(r"(?<![\w-])(?:" + "|".join(DEVELOPER_WORDS) + r")(?![\w-])", re.I)


def developer_word_violations(art: Tag) -> list[str]:
    lines = reader_lines(art) + [c.get_text() for c in inline_code(art)]
    return [m.group(0) for line in lines for m in _DEV.finditer(line)]


def wide_code_violations(art: Tag) -> list[str]:
    return [
        line.rstrip()
        for pre in visible_code_blocks(art)
        for line in pre.get_text().splitlines()
        if len(line.rstrip()) > MAX_CODE_COLUMNS
    ]


_GUARD = re.compile(r"^\s*(?:assert\b|glue\s*\()")


def glue_assert_violations(art: Tag) -> list[str]:
    return [
        line.strip()
        for pre in visible_code_blocks(art)
        if pre.find_parent(class_="cell_input") is not None
        for line in pre.get_text().splitlines()
        if _GUARD.match(line)
    ]


#: a Python repr in a table cell: a boolean or None, a list, a dict, an array
#: or numpy scalar, an object or a dataclass (tuples of numbers are the paper's
#: notation of cells and points, not reprs)
_REPR = re.compile(
    r"^(?:True|False|None)$|^\[.*\]$|^\{.*:.*\}$|\b(?:array|np\.\w+)\(|"
    r"<[\w.]+ object at|^[A-Z]\w*\(\w+=",
    re.S,
)


_BOOL = re.compile(r"(?<![\w-])(?:True|False)(?![\w-])")


def raw_output_violations(art: Tag, plain_allowed: bool) -> list[str]:
    """Plain-text outputs (prints, reprs, errors) and Python reprs in tables;
    Python booleans in any table of the page, folded ones too."""
    found = []
    if not plain_allowed:
        for cell in art.select("table td, table th"):
            if cell.find_parent("pre") is None:
                text = _TEX.sub("", cell.get_text(" ", strip=True))
                if _BOOL.search(text):
                    found.append("boolean in a table: " + text[:100])
    for out in visible_outputs(art):
        if {"stream", "text_plain", "error", "traceback"} & set(out.get("class") or []):
            if not plain_allowed:
                first = out.get_text().strip().splitlines() or [""]
                found.append("plain-text output: " + first[0][:100])
            continue
        for cell in out.find_all(["td", "th"]):
            text = _TEX.sub("", cell.get_text(" ", strip=True))
            if _REPR.search(text):
                found.append("table cell: " + text[:100])
    return found


# --- the tests ----------------------------------------------------------------

RULES = {
    "code-names": lambda stem, art: (
        [] if stem in CODE_NAMES_ALLOWED_ON
        else code_name_violations(art, NAMES_ALLOWED.get(stem, (None,))[0])
    ),
    "developer-words": lambda stem, art: (
        [] if stem in DEVELOPER_WORDS_ALLOWED_ON else developer_word_violations(art)
    ),
    "wide-code": lambda stem, art: wide_code_violations(art),
    "glue-assert": lambda stem, art: glue_assert_violations(art),
    "raw-output": lambda stem, art: raw_output_violations(art, stem in RAW_OUTPUT_ALLOWED_ON),
}


def violations(rule: str, stem: str) -> list[str]:
    return RULES[rule](stem, article(stem))


@pytest.fixture(scope="module", autouse=True)
def _built_book():
    if not (html_dir() / "index.html").is_file():
        msg = f"no built book in {html_dir()}: run `make book` first (or set CUSPIDAL_HTML)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)


def _check(rule: str, stem: str) -> None:
    found = violations(rule, stem)
    known = set(KNOWN.get((rule, stem), ("", ()))[1])
    new = [t for t in found if t not in known]
    stale = sorted(known - set(found))
    assert not new, f"{stem}: {len(new)} violation(s) of {rule}:\n  " + "\n  ".join(new)
    assert not stale, f"{stem}: KNOWN entries of {rule} that no longer occur: {stale}"


def test_known_entries_name_pages_and_rules_of_the_book():
    pages = set(toc_pages())
    for (rule, stem), (reason, texts) in KNOWN.items():
        assert rule in RULES and stem in pages and reason and texts, (rule, stem)


@pytest.mark.parametrize("stem", toc_pages())
@pytest.mark.parametrize("rule", list(RULES))
def test_reader_rule(rule, stem):
    """One rule of the book's style (:data:`RULES`: no code names or developer words
    in reader text, no wide visible code line, no visible glue or assert, no raw
    Python values in outputs) on one page, known exceptions aside."""
    _check(rule, stem)


if __name__ == "__main__":  # a survey: every violation, page by page
    for rule in RULES:
        total = 0
        for stem in toc_pages():
            v = violations(rule, stem)
            total += len(v)
            for t in v:
                tag = "known" if t in KNOWN.get((rule, stem), ("", ()))[1] else "NEW"
                print(f"{rule:16} {stem:24} {tag:5} {t}")
        print(f"== {rule}: {total}")
