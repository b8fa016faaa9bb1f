"""Tests of plotting.legibility and of the book's figure style and colour key.

The browser check of the built book (tests/test_browser.py,
``test_figure_text_legible``) turns the record of every figure into pixels as
the page shows it; these tests check the record itself against independent
routes (the saved PNG's pixel width, the font sizes set by hand) and the
committed notebooks' inline images against the column.
"""

from __future__ import annotations

import base64
import io
import json
import re
import struct
from itertools import combinations
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402
from numpy.testing import assert_allclose  # noqa: E402
from PIL import Image  # noqa: E402

from cuspidal import Manipulator  # noqa: E402
from cuspidal.base.budgets import LAYOUT_MAX_PASSES  # noqa: E402
from cuspidal.base.tolerances import LAYOUT_SETTLED_PX  # noqa: E402
from cuspidal.plotting import (  # noqa: E402
    CLASS_COLOURS,
    COLUMN_WIDTH,
    CUSP_COLOURS,
    IK_COLOURS,
    MIN_FONT_PT,
    MIN_TEXT_PX,
    TextRecord,
    count_cmap,
    count_patches,
    displayed_text_px,
    fix_layout,
    panel_grid,
    plot_architecture,
    save_figure,
    text_record,
    use_book_style,
)
from cuspidal.plotting.legibility import COLUMN_PX  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def _book_style():
    with matplotlib.rc_context():
        use_book_style()
        yield
    plt.close("all")


def _png_width(fig, dpi) -> int:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return struct.unpack(">I", buf.getvalue()[16:20])[0]


def test_record_width_is_the_saved_width():
    fig, ax = plt.subplots(figsize=(9.0, 3.0))
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("$d_3$")
    fig.legend(["a long legend entry"], loc="outside lower center")
    rec = text_record(fig)
    assert_allclose(rec.width_in, _png_width(fig, 100) / 100, atol=0.02)
    assert_allclose(rec.width_in, _png_width(fig, 200) / 200, atol=0.02)


def test_record_finds_the_smallest_drawn_text():
    fig, ax = plt.subplots()
    ax.plot([0, 1])
    ax.set_xlabel("$d_3$", fontsize=12)
    ax.tick_params(labelsize=10)
    ax.text(0.5, 0.5, "small", fontsize=6.5)
    ax.text(0.5, 0.2, "hidden", fontsize=3).set_visible(False)
    ax.text(5.0, 5.0, "outside the view", fontsize=4, clip_on=True)
    ax.text(0.5, 0.3, "   ", fontsize=2)
    rec = text_record(fig)
    assert (rec.min_font_pt, rec.smallest_text) == (6.5, "small")


def test_record_skips_the_tick_labels_of_an_axis_turned_off():
    fig, ax = plt.subplots()
    ax.tick_params(labelsize=5)
    ax.set_axis_off()
    ax.set_title("title", fontsize=11)
    assert text_record(fig).min_font_pt == 11


def test_record_of_a_figure_without_text_raises():
    fig, ax = plt.subplots()
    ax.set_axis_off()
    with pytest.raises(ValueError, match="no visible text"):
        text_record(fig)


def test_displayed_text_px_by_hand():
    # an 8 pt text in a 13 in figure shown in the 676 px column: 8/72 in of 13 in
    assert_allclose(displayed_text_px(8, 13.0, 676), 8 / 72 / 13.0 * 676)
    # at its natural 100 dpi (not scaled): 8/72 * 100 px
    assert_allclose(displayed_text_px(8, 6.5, 650), 8 / 72 * 100)
    with pytest.raises(ValueError, match="width_in"):
        displayed_text_px(8, 0.0, 650)


def test_a_wide_figure_with_small_legends_is_illegible():
    """Today's chapter-7 layout: five panels in one row, 8 pt legend."""
    fig, axes = plt.subplots(1, 5, figsize=(15, 4.4), layout="constrained")
    for ax in axes:
        ax.plot([0, 1])
        ax.set_xlabel("$r_2$")
    fig.legend(["0 cusps"], loc="outside lower center", fontsize=8)
    rec = text_record(fig)
    shown = min(COLUMN_PX, 100 * rec.width_in)
    assert displayed_text_px(rec.min_font_pt, rec.width_in, shown) < MIN_TEXT_PX


def test_the_book_style_is_legible_at_the_column_width():
    fig, axes, spare = panel_grid(5)
    for ax in axes:
        ax.plot([0, 1])
        ax.set_xlabel("$r_2$")
        ax.set_ylabel("$d_4$")
    spare.legend(count_patches(CUSP_COLOURS, (0, 2, 4), "cusps"), ["0", "2", "4"])
    rec = text_record(fig)
    assert rec.min_font_pt == MIN_FONT_PT
    shown = min(COLUMN_PX, 100 * rec.width_in)
    assert 100 * rec.width_in <= COLUMN_PX  # shown at its natural size
    assert displayed_text_px(rec.min_font_pt, rec.width_in, shown) >= MIN_TEXT_PX
    assert fig.get_size_inches()[0] == COLUMN_WIDTH


def test_save_figure_writes_the_record_into_the_png(tmp_path, monkeypatch):
    monkeypatch.setenv("CUSPIDAL_ROOT", str(tmp_path))
    (tmp_path / "pyproject.toml").write_text("")
    (tmp_path / "data").mkdir()
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1])
    ax.set_xlabel("$d_3$", fontsize=7.5)
    written = save_figure(fig, "fig-test-legibility")
    with Image.open(written["png"]) as im:
        rec = TextRecord.from_png_text(dict(im.text))
        width_px, dpi = im.size[0], 200
    assert rec.min_font_pt == 7.5
    assert_allclose(rec.width_in, width_px / dpi, atol=0.02)
    with pytest.raises(ValueError, match="not written by save_figure"):
        TextRecord.from_png_text({})


def _equal_aspect_figure():
    """Two panels of fixed aspect under constrained layout: a layout of several passes."""
    fig, axes = plt.subplots(1, 2, figsize=(COLUMN_WIDTH, 3.0), layout="constrained")
    for ax in axes:
        ax.plot([0, 1], [0, 2])
        ax.set_aspect("equal")
        ax.set_xlabel(r"$\theta_2$")
        ax.set_title("a panel")
    fig.legend(["a line"], loc="outside lower center")
    return fig


def _positions_px(fig):
    return np.array([ax.get_position().bounds for ax in fig.axes]) * max(fig.get_size_inches()) * fig.dpi


def test_fix_layout_leaves_a_layout_its_engine_no_longer_moves():
    fig = _equal_aspect_figure()
    engine = fig.get_layout_engine()
    passes = fix_layout(fig)
    assert 2 <= passes < LAYOUT_MAX_PASSES  # this layout needs more than one pass, and settles
    assert fig.get_layout_engine() is None and fix_layout(fig) == 0
    fixed = _positions_px(fig)
    fig.canvas.draw()  # a draw no longer moves anything
    assert_allclose(_positions_px(fig), fixed, atol=1e-9)
    engine.execute(fig)  # one more pass of the engine the figure had
    assert np.abs(_positions_px(fig) - fixed).max() <= LAYOUT_SETTLED_PX


def _pdf_page_pt(path: Path) -> tuple[float, float]:
    box = re.search(rb"/MediaBox \[\s*0 0 ([0-9.]+) ([0-9.]+)\s*\]", path.read_bytes())
    return float(box.group(1)), float(box.group(2))


def test_save_figure_files_are_the_tight_figure(tmp_path, monkeypatch):
    """The files are the figure cut as matplotlib's own ``bbox_inches="tight"`` cuts it."""
    monkeypatch.setenv("CUSPIDAL_ROOT", str(tmp_path))
    (tmp_path / "pyproject.toml").write_text("")
    (tmp_path / "data").mkdir()
    fig = _equal_aspect_figure()
    written = save_figure(fig, "fig-test-tight")
    with Image.open(written["png"]) as im:
        saved_px = im.size
        rec = TextRecord.from_png_text(dict(im.text))
    buf = io.BytesIO()  # matplotlib's route, on the layout save_figure fixed
    fig.savefig(buf, format="png", dpi=200, bbox_inches="tight")
    with Image.open(buf) as im:
        tight_px = im.size
    # the area is measured at the figure's 100 dpi: the text extents differ by a pixel there
    assert_allclose(np.array(saved_px) / 200, np.array(tight_px) / 200, atol=0.02)
    assert_allclose(_pdf_page_pt(written["pdf"]), np.array(tight_px) / 200 * 72, atol=1.0)
    assert_allclose(rec.width_in, _png_width(fig, 100) / 100, atol=0.02)  # the inline width


@pytest.mark.parametrize("key", [CUSP_COLOURS, IK_COLOURS])
def test_count_cmap_paints_each_count_in_its_key_colour(key):
    counts = sorted(key)
    cmap, norm = count_cmap(key, counts)
    assert [to_hex(cmap(norm(v))) for v in counts] == [key[v] for v in counts]
    cmap, norm = count_cmap(key, (0, 4))  # a subset keeps each count's colour
    assert [to_hex(cmap(norm(v))) for v in (0, 4)] == [key[0], key[4]]
    with pytest.raises(ValueError, match="counts"):
        count_cmap(key, (0, 3))


def _explorer_family_colours() -> dict[str, str]:
    """The classes' colours of the explorer's page: its committed key.js (explorer.js types none)."""
    from cuspidal.explorer import read_data

    return read_data("key")["families"]


def test_the_explorer_uses_the_books_class_colours():
    """The explorer's page (its committed key.js) paints the classes as the book does."""
    family = _explorer_family_colours()
    kind = {2: "binary", 4: "quaternary"}
    for (n, ik, generic), colour in CLASS_COLOURS.items():
        label = f"{n} cusps, {kind[ik]}, {'generic' if generic else 'non-generic'}"
        assert family.get(label) == colour, label
    # and the cusp key is the colour of one of the explorer's classes with that count
    for n, colour in CUSP_COLOURS.items():
        same = [c for lab, c in family.items() if lab.startswith(f"{n} cusps,")]
        assert not same or colour in same, (n, colour, same)


def _label_boxes(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0]
    return [(t.get_text(), t.get_window_extent(renderer)) for t in ax.texts if t.get_text()]


def test_manipulator_labels_do_not_overlap():
    """Figure 3: no two labels (lengths, twists, axes, P) overlap on the page."""
    fig = plot_architecture(Manipulator(d3=2, d4=1.5, r2=1))
    boxes = _label_boxes(fig)
    assert len(boxes) >= 12
    clash = [(a, b) for (a, ba), (b, bb) in combinations(boxes, 2) if ba.overlaps(bb)]
    assert not clash, clash
    # each length and twist written once
    texts = [t for t, _ in boxes]
    for name in ("$d_2$", "$r_2$", "$d_3$", "$d_4$", r"$\alpha_2$", r"$\alpha_3$"):
        assert texts.count(name) == 1, name


def _inline_figures():
    for nb in sorted((ROOT / "book").glob("*.ipynb")):
        cells = json.loads(nb.read_text(encoding="utf-8"))["cells"]
        for cell in cells:
            name = cell["metadata"].get("mystnb", {}).get("figure", {}).get("name")
            for out in cell.get("outputs", []):
                png = out.get("data", {}).get("image/png")
                if png:
                    yield nb.stem, name, base64.b64decode(png)


def test_committed_figures_fit_the_column():
    """Every inline figure of the committed notebooks is named and no wider than the
    column (so not shrunk): with the style's fonts its text is then >= 11 px."""
    wide, unnamed = [], []
    for stem, name, png in _inline_figures():
        width = struct.unpack(">I", png[16:20])[0]
        if name is None:
            unnamed.append(stem)
        if width > COLUMN_PX:
            wide.append(f"{stem}: {name} {width} px")
    assert not unnamed, f"inline figures without a figure name: {unnamed}"
    assert not wide, f"figures wider than the {COLUMN_PX} px column:\n  " + "\n  ".join(wide)
