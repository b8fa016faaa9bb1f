"""The explorer's key: the book's names and colours of what its page draws (``key.js``).

``explorer.js`` reads every name and colour of its legends, hover texts and
tables from this file, so that the page speaks the notation of the book
(:mod:`cuspidal.singular.surface_notation`, through
:func:`cuspidal.singular.surfaces.symbol`) and paints with its one colour key
(:mod:`cuspidal.plotting.style`): nothing of either is typed in the
JavaScript.
"""
from __future__ import annotations

import json
from pathlib import Path

from matplotlib.colors import to_hex

from cuspidal.base import paths
from cuspidal.plotting.style import CLASS_COLOURS, CUSP_STYLE, F1_COLOUR, F2_COLOURS, NODE_STYLE, SURFACE_COLOURS
from cuspidal.singular import surfaces
from cuspidal.singular.surface_notation import tex_to_html
from cuspidal.studies.dense_atlas.summary import family

from .data import write_data
from .sweep import SWEEP_ROLES, in_cad

__all__ = ["NEUTRAL", "EXAMPLE", "UNRESOLVED", "SHORT", "page_key", "zone_html", "write_key", "change_words",
           "event_table"]

#: The colour of what the colour key does not cover (the level-2 sections, the
#: surfaces that are not in the CAD, the zone planes): a neutral grey.
NEUTRAL = "#7f7f7f"
#: The accent colour of the paper's Table 4 examples in the 3D view (not a class: a
#: manipulator of each class is among them).
EXAMPLE = "#e6550d"
#: The class shown for a point the classification could not resolve.
UNRESOLVED = "unresolved"
#: The words of the properties of the sweep's states (the fields of
#: :func:`cuspidal.explorer.sweep.sweep_state`), as the notation table of the book says them.
SHORT = {"n_cusps": "cusps", "n_nodes": "nodes", "n_ik_max": "IK solutions", "n_regions": "regions",
         "generic": "generic", "n_aspects": "strict aspects"}


def zone_html(name: str) -> str:
    """The plane of a zone boundary (a level-1 polynomial of the CAD) as ``d<sub>3</sub> = c``.

    >>> zone_html("2*d3 - 1"), zone_html("2*d3**2 - 3")
    ('d<sub>3</sub> = 1/2', 'd<sub>3</sub> = √(3/2)')
    """
    s = surfaces.surface(name)
    return tex_to_html(s.symbol if s.symbol.startswith("d_3") else s.equation)


def page_key() -> dict:
    """The names (HTML) and colours of the explorer's page, as a JSON-ready dict.

    ``surfaces``: each surface the page draws or the sweep crosses, by its name in the
    catalogue: its symbol, whether it is a level-3 surface of the CAD, its colour;
    ``zones``: the zone planes; ``families``: the classes of the map and their colours
    (:data:`cuspidal.plotting.style.CLASS_COLOURS`); ``curves``: the colours of the
    joint space and the section (those of the book's figures).
    """
    raw = json.loads(paths.data_file("atlas_surfaces.json").read_text(encoding="utf-8"))
    surf = {n: {"html": surfaces.symbol(n, "html"), "in_cad": in_cad(n),
                "colour": SURFACE_COLOURS.get(n, NEUTRAL)} for n in surfaces.names(SWEEP_ROLES)}
    families = {family(*k): c for k, c in CLASS_COLOURS.items()}
    families[UNRESOLVED] = NEUTRAL
    return {
        "surfaces": surf,
        "level2": {"html": "level-2 sections", "colour": NEUTRAL},
        "zones": {n: zone_html(n) for n in raw["zones"]},
        "families": families,
        "curves": {"F2": [to_hex(c) for c in F2_COLOURS], "F1": to_hex(F1_COLOUR),
                   "cusp": to_hex(CUSP_STYLE["color"]), "node": to_hex(NODE_STYLE["markeredgecolor"]),
                   "example": EXAMPLE},
    }


def write_key() -> Path:
    """Write :func:`page_key` as ``book/explorer/key.js``."""
    return write_data("key", page_key())


def change_words(changes: dict) -> str:
    """What changes at an event, in words, in the order of :data:`SHORT`.

    >>> change_words({"generic": [True, False], "n_cusps": [0, 4]})
    'cusps 0 → 4, generic yes → no'
    """
    def v(x):
        return {True: "yes", False: "no"}[x] if isinstance(x, bool) else str(x)
    return ", ".join(f"{SHORT[k]} {v(changes[k][0])} \u2192 {v(changes[k][1])}" for k in SHORT if k in changes)


def event_table(sweep: dict) -> str:
    """The events of the sweep (the ``sweep_zone4`` data) as a MyST table, in the book's notation.

    One row per event: the two frames' ``d4``, the surfaces crossed between them (a star
    marks one that is not a surface of the CAD), the cells of the two frames, what changes.
    """
    def cell(c):
        return "(" + ",".join(map(str, c)) + ")" if c else "a boundary"

    rows = ["| $d_4$ from – to | surface crossed | cell | what changes |", "| --- | --- | --- | --- |"]
    for e in sweep["events"]:
        crossed = ", ".join(f"{surfaces.symbol(x['name'], 'math')}{'' if in_cad(x['name']) else '*'} "
                            f"($d_4 = {x['d4']:.4f}$)" for x in e["surfaces"]) or "none"
        a, b = e["cells"]
        cells = cell(a) if a == b else f"{cell(a)} \u2192 {cell(b)}"
        rows.append(f"| {e['d4_before']:.4f} – {e['d4_after']:.4f} | {crossed} | {cells} | "
                    f"{change_words(e['changes'])} |")
    return "\n".join(rows)
