"""The explorer's key (book/explorer/key.js): the book's names and colours, none typed in the page."""
from __future__ import annotations

import re

from cuspidal import explorer as ex
from cuspidal.base import paths
from cuspidal.plotting.style import CLASS_COLOURS, SURFACE_COLOURS
from cuspidal.singular import surfaces


def test_key_file_is_current():
    assert ex.read_data("key") == ex.page_key()


def test_key_names_are_the_notation():
    """Each surface by its symbol of the notation table (as HTML), starred iff not in the CAD."""
    key = ex.read_data("key")
    for name, v in key["surfaces"].items():
        tex = surfaces.surface(name).symbol
        assert v["html"].replace("<sub>", "_").replace("</sub>", "").replace("−", "-") == \
            tex.replace(r"\Delta", "Δ").replace(r"\mathrm{lead}", "lead")
        assert v["in_cad"] == (3 in surfaces.surface(name).levels)
        assert v["colour"] == SURFACE_COLOURS.get(name, ex.key.NEUTRAL)
        assert "_" not in v["html"]
    assert set(key["families"]) - {ex.key.UNRESOLVED} == {
        f"{n} cusps, {'binary' if ik == 2 else 'quaternary'}, {'generic' if g else 'non-generic'}"
        for n, ik, g in CLASS_COLOURS}


def test_page_types_no_colour_of_the_key_and_no_code_name():
    """explorer.js has no colour but greys (black, white) and none of the catalogue's names."""
    js = (paths.book_dir() / "explorer" / "explorer.js").read_text(encoding="utf-8")
    for h in re.findall(r"#([0-9a-fA-F]{6}|[0-9a-fA-F]{3})\b", js):
        h = h if len(h) == 6 else "".join(c * 2 for c in h)
        assert h[0:2] == h[2:4] == h[4:6], f"#{h} typed in explorer.js"
    for name in surfaces.names():
        assert f'"{name}"' not in js, name


def test_event_table_speaks_the_notation():
    table = ex.event_table(ex.read_data("sweep_zone4"))
    for name in surfaces.names():
        assert name not in table
    assert "$G_-$" in table and "$\\Delta_S$" in table
