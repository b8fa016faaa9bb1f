"""Headless-Chromium check of the built HTML book (run after `make book`).

Deselected by default (marker `browser`); `.ci/run` and `make browser` run it.
Every page is loaded with all host names unresolvable, so the checks also
prove that the page needs no network: MathJax must have typeset the equations
(`mjx-container` elements, no raw `\\(` delimiters left in the text), every
`<img>` must exist on disk, and no script, stylesheet, font or image may come
from another host. On every page of `_toc.yml`, no output block may scroll
sideways, every table must fit the content column and every displayed equation
(of the text or of an output) must fit its box (measured in the page by a
script, at the window width of the screenshots). Screenshots of every page
go to `_build/screenshots/` for a person to look at.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest
import yaml
from bs4 import BeautifulSoup

pytestmark = pytest.mark.browser

#: (notebook stem, must it be in the book already?)
PAGES = [("01_introduction", True), ("03_problem_formulation", False)]


def _toc_pages() -> list[tuple[str, bool]]:
    """Every page of ``_toc.yml`` (the root and the chapters), each required."""
    toc = yaml.safe_load((Path(__file__).resolve().parents[1] / "_toc.yml").read_text())
    files = [toc["root"], *(c["file"] for c in toc.get("chapters") or [])]
    return [(Path(f).name, True) for f in files]


#: every page of the book: the layout checks and the screenshots cover them all
ALL_PAGES = _toc_pages()

SKIP_TEXT_IN = {"script", "style", "pre", "code", "textarea", "mjx-container", "mjx-assistive-mml"}


def _chromium() -> str:
    for name in (os.environ.get("CHROMIUM", ""), "chromium", "chromium-browser", "google-chrome"):
        if name and shutil.which(name):
            return shutil.which(name)
    pytest.fail("no chromium on PATH: `apt-get install -y chromium` (.ci/run does it)")


def _run_chromium(*args: str) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory() as profile:
        cmd = [
            _chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
            "--no-first-run", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--disable-dev-shm-usage", f"--user-data-dir={profile}",
            # no name resolves: a page that needs the network fails the checks
            "--host-resolver-rules=MAP * ~NOTFOUND",
            "--virtual-time-budget=10000", *args,
        ]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=180)


@pytest.fixture(scope="module")
def html_dir(repo_root) -> Path:
    d = repo_root / "_build" / "html"
    if not (d / "index.html").is_file():
        pytest.fail("no built book: run `make book` first")
    return d


def _page(html_dir: Path, repo_root: Path, stem: str, required: bool) -> Path:
    page = html_dir / "book" / f"{stem}.html"
    if not page.is_file():
        toc = yaml.safe_load((repo_root / "_toc.yml").read_text())
        in_toc = f"book/{stem}" in {c.get("file") for c in toc.get("chapters") or []}
        if required or in_toc:
            pytest.fail(f"{page} was not built")
        pytest.skip(f"{stem} is not in the book yet")
    return page


@pytest.fixture(scope="module")
def dom_cache():
    return {}


def _dom(page: Path, cache: dict) -> BeautifulSoup:
    if page not in cache:
        proc = _run_chromium("--dump-dom", page.as_uri())
        assert proc.returncode == 0, proc.stderr[-2000:]
        cache[page] = BeautifulSoup(proc.stdout, "html.parser")
    return cache[page]


def _is_external(url: str) -> bool:
    u = url.strip()
    return u.startswith("//") or urlparse(u).scheme in ("http", "https", "ftp", "ws", "wss")


@pytest.mark.parametrize("stem,required", PAGES)
def test_mathjax_typeset_offline(html_dir, repo_root, dom_cache, stem, required):
    soup = _dom(_page(html_dir, repo_root, stem, required), dom_cache)
    assert soup.find_all("mjx-container"), "MathJax typeset nothing"
    raw = []
    for text in soup.find_all(string=True):
        if any(p.name in SKIP_TEXT_IN for p in text.parents):
            continue
        if "\\(" in text or "\\[" in text:
            raw.append(text.strip()[:80])
    assert not raw, f"raw LaTeX delimiters left untypeset: {raw[:5]}"


@pytest.mark.parametrize("stem,required", PAGES)
def test_images_exist_on_disk(html_dir, repo_root, dom_cache, stem, required):
    page = _page(html_dir, repo_root, stem, required)
    soup = _dom(page, dom_cache)
    for img in soup.find_all("img"):
        src = img.get("src", "")
        assert src and not _is_external(src), f"image from another host: {src!r}"
        if src.startswith("data:"):
            continue
        target = (page.parent / unquote(urlparse(src).path)).resolve()
        assert target.is_file(), f"<img src={src!r}> does not exist on disk ({target})"


@pytest.mark.parametrize("stem,required", PAGES)
def test_no_resource_from_another_host(html_dir, repo_root, dom_cache, stem, required):
    page = _page(html_dir, repo_root, stem, required)
    soups = [_dom(page, dom_cache), BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")]
    for soup in soups:  # the DOM after every script ran, and the file as served
        for tag, attr in (("script", "src"), ("link", "href"), ("img", "src"),
                          ("iframe", "src"), ("source", "src"), ("embed", "src")):
            for el in soup.find_all(tag):
                url = el.get(attr)
                if not url:
                    continue
                if tag == "link" and not ({"stylesheet", "preload", "icon", "modulepreload",
                                           "prefetch", "preconnect"} & set(el.get("rel", []))):
                    continue  # plain hyperlinks-like <link rel=index> are not loaded
                assert not _is_external(url), f"{page.name}: <{tag} {attr}={url!r}>"
        for style in soup.find_all("style"):
            css = style.get_text()
            assert "url(http" not in css and "@import url(//" not in css, css[:200]


@pytest.mark.parametrize("stem,required", ALL_PAGES)
def test_screenshot(html_dir, repo_root, stem, required):
    page = _page(html_dir, repo_root, stem, required)
    out = repo_root / "_build" / "screenshots" / f"{stem}.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.unlink(missing_ok=True)
    proc = _run_chromium(f"--screenshot={out}", "--window-size=1280,2000", page.as_uri())
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert out.is_file() and out.stat().st_size > 10_000


# --- layout: nothing overflows the content column ------------------------------------

#: Appended to a copy of a page: once MathJax has typeset it, lists every output
#: element that scrolls sideways, every table wider than the content column
#: (or scrolling in its container) and every displayed equation that does not
#: fit its box and the column, as JSON in <pre id="layout-report">.
LAYOUT_SCRIPT = """
<script>
window.addEventListener("load", function () {
  function report() {
    var out = {scroll: [], tables: [], math: [], figures: []};
    var article = document.querySelector("article.bd-article") || document.body;
    var right = article.getBoundingClientRect().right;
    var describe = function (el) {
      return el.tagName.toLowerCase() + "." + String(el.className).split(" ").join(".") + " ["
        + el.scrollWidth + " > " + el.clientWidth + "] " + el.textContent.trim().slice(0, 70);
    };
    document.querySelectorAll(".cell_output, .cell_output *").forEach(function (el) {
      var x = getComputedStyle(el).overflowX;
      if ((x === "auto" || x === "scroll") && el.scrollWidth > el.clientWidth + 1) {
        out.scroll.push(describe(el));
      }
    });
    article.querySelectorAll("table").forEach(function (t) {
      var box = t.closest(".pst-scrollable-table-container");
      var r = t.getBoundingClientRect();
      if (r.width > 0 && (r.right > right + 1 || (box && box.scrollWidth > box.clientWidth + 1))) {
        out.tables.push("table " + Math.round(r.width) + " px, column ends at " + Math.round(right)
          + ": " + t.textContent.trim().slice(0, 70));
      }
    });
    // displayed equations anywhere in the text (Markdown cells too): the typeset
    // formula must lie inside its box and the content column, nothing clipped or scrolled
    article.querySelectorAll('mjx-container[display="true"]').forEach(function (el) {
      var math = el.querySelector("mjx-math") || el;
      var r = math.getBoundingClientRect(), box = el.parentElement.getBoundingClientRect();
      if (r.width > 0 && (r.right > Math.min(right, box.right) + 1 || r.left < box.left - 1
                          || el.scrollWidth > el.clientWidth + 1)) {
        out.math.push("equation " + Math.round(r.width) + " px in a box of " + Math.round(box.width)
          + " px: " + el.textContent.trim().slice(0, 70));
      }
    });
    // every image of a cell output: the figure it belongs to (its id, the name of
    // its files in book/figures), its natural width and the width it is shown at
    article.querySelectorAll(".cell_output img").forEach(function (img) {
      var fig = img.closest("figure[id]");
      out.figures.push({id: fig ? fig.id : null, natural: img.naturalWidth,
                        shown: img.getBoundingClientRect().width, src: img.getAttribute("src")});
    });
    var pre = document.createElement("pre");
    pre.id = "layout-report";
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  }
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    MathJax.startup.promise.then(report, report);
  } else {
    report();
  }
});
</script>
"""


@pytest.fixture(scope="module")
def layout_cache():
    return {}


def _layout(page: Path, cache: dict) -> dict:
    """The layout report of ``page`` at the window width of the screenshots."""
    import json

    if page not in cache:
        copy = page.parent / f".layout-{page.name}"   # same folder: relative URLs resolve
        html = page.read_text(encoding="utf-8")
        copy.write_text(html.replace("</body>", LAYOUT_SCRIPT + "</body>"), encoding="utf-8")
        try:
            proc = _run_chromium("--window-size=1280,2000", "--dump-dom", copy.as_uri())
        finally:
            copy.unlink(missing_ok=True)
        assert proc.returncode == 0, proc.stderr[-2000:]
        pre = BeautifulSoup(proc.stdout, "html.parser").find("pre", id="layout-report")
        assert pre is not None, f"{page.name}: the layout script did not run"
        cache[page] = json.loads(pre.get_text())
    return cache[page]


@pytest.mark.parametrize("stem,required", ALL_PAGES)
def test_no_output_scrolls_sideways(html_dir, repo_root, layout_cache, stem, required):
    report = _layout(_page(html_dir, repo_root, stem, required), layout_cache)
    assert not report["scroll"], f"{stem}: outputs that scroll sideways:\n  " + "\n  ".join(report["scroll"])


@pytest.mark.parametrize("stem,required", ALL_PAGES)
def test_every_table_fits_the_column(html_dir, repo_root, layout_cache, stem, required):
    report = _layout(_page(html_dir, repo_root, stem, required), layout_cache)
    assert not report["tables"], f"{stem}: tables wider than the column:\n  " + "\n  ".join(report["tables"])


@pytest.mark.parametrize("stem,required", ALL_PAGES)
def test_every_equation_fits_the_column(html_dir, repo_root, layout_cache, stem, required):
    """Displayed equations of the text (Markdown cells) as well as of the outputs."""
    report = _layout(_page(html_dir, repo_root, stem, required), layout_cache)
    assert not report["math"], f"{stem}: equations wider than the column:\n  " + "\n  ".join(report["math"])


# --- figures: the smallest text as displayed -------------------------------------------


def _figure_text_px(repo_root: Path, fig: dict) -> tuple[float, str]:
    """Displayed height (CSS px) of the smallest text of one inline figure, and its text.

    The font size and the saved width come from the PNG download that
    :func:`cuspidal.plotting.save_figure` wrote (book/figures/<id>.png), the
    width at which the page shows the figure from the browser.
    """
    from PIL import Image

    from cuspidal.plotting.legibility import TextRecord, displayed_text_px

    png = repo_root / "book" / "figures" / f"{fig['id']}.png"
    assert png.is_file(), f"figure {fig['id']}: no {png} (every figure goes through save_figure)"
    with Image.open(png) as im:
        rec = TextRecord.from_png_text(dict(im.text))
    # the inline image is the same figure at 100 dpi: its width names the same figure
    assert abs(fig["natural"] - 100 * rec.width_in) <= 0.02 * fig["natural"] + 3, (
        f"figure {fig['id']}: the inline image ({fig['natural']} px) is not the saved figure "
        f"({rec.width_in:.2f} in at 100 dpi)")
    return displayed_text_px(rec.min_font_pt, rec.width_in, fig["shown"]), (
        f"{rec.min_font_pt:g} pt in {rec.width_in:.2f} in shown at {fig['shown']:.0f} px: "
        f"{rec.smallest_text!r}")


@pytest.mark.parametrize("stem,required", ALL_PAGES)
def test_figure_text_legible(html_dir, repo_root, layout_cache, stem, required):
    """The smallest text of every figure is at least MIN_TEXT_PX as the page shows it."""
    from cuspidal.plotting.legibility import MIN_TEXT_PX

    report = _layout(_page(html_dir, repo_root, stem, required), layout_cache)
    unnamed = [f["src"] for f in report["figures"] if not f["id"]]
    assert not unnamed, f"{stem}: inline images outside a named figure (no caption): {unnamed}"
    small = []
    for fig in report["figures"]:
        px, what = _figure_text_px(repo_root, fig)
        if px < MIN_TEXT_PX:
            small.append(f"{fig['id']}: {px:.1f} px ({what})")
    assert not small, (f"{stem}: figures with text under {MIN_TEXT_PX:g} px as displayed:\n  "
                       + "\n  ".join(small))
