"""data/sweep_column.csv (the explorer's d4 sweep, read by chapter 7) against the code."""
import numpy as np

from cuspidal import cad
from cuspidal.base import paths, tables
from cuspidal.explorer import sweep


def _stored_lines() -> list[str]:
    return paths.data_file(sweep.COLUMN_FILE).read_text(encoding="utf-8").splitlines()


def test_column_file_is_the_sweep():
    """One row per value of sweep_values, in order, the floats read back exactly."""
    vals, _ = sweep.sweep_values()
    rows = sweep.read_column()
    assert _stored_lines()[0] == ",".join(sweep.COLUMN_COLUMNS)
    assert [r["d4"] for r in rows] == vals.tolist()


def test_column_seeded_rows_recomputed():
    """Seeded rows: the state (classify) and the cell (exact location), recomputed, give the
    same line of the file and the same dict from read_column."""
    lines = _stored_lines()
    stored = sweep.read_column()
    vals, _ = sweep.sweep_values()
    rng = np.random.default_rng(2029)
    for n in rng.choice(len(vals), size=6, replace=False):
        v = float(vals[n])
        state = sweep.sweep_state(v)
        cell = cad.locate_cell(d3=sweep.SWEEP_D3, d4=v, r2=sweep.SWEEP_R2)
        row = {"d4": v, "i": cell[0], "j": cell[1], "k": cell[2],
               **{f: state.get(f) for f in sweep.COLUMN_COLUMNS[4:-1]}, "error": state.get("error", "")}
        assert tables.csv_text([row], sweep.COLUMN_COLUMNS).splitlines()[1] == lines[1 + int(n)]
        assert stored[n] == {"d4": v, "cell": cell, "state": state}


# --- the events of the sweep (book/explorer/sweep_zone4.js, chapter 11's table) -------------
#: The properties compared on the two sides of a surface.  The number of regions is left out:
#: it also changes inside a cell, where tiny regions close up near a tangency (11, 9, 7 and 6
#: regions at d4 - G- = 4e-7, 4e-6, 1e-4, 3e-3 in the cell (4,1,7)), so its value at a frame
#: depends on the frame.
ROBUST = ("n_cusps", "n_nodes", "n_ik_max", "generic", "n_aspects")
#: How far from a surface its two sides are classified (well below the gaps between the
#: surfaces of the column, 6.5e-4 the smallest, and well above the sweep's SWEEP_GAP).
SIDE = 5e-5


def _sweep_data():
    from cuspidal.explorer import read_data

    return read_data("sweep_zone4")


def _crossed(d4a: float, d4b: float) -> list[str]:
    """Independent route: the catalogue's surfaces whose value changes sign between two d4."""
    from cuspidal.singular import surfaces

    return [n for n in surfaces.names(sweep.SWEEP_ROLES)
            if surfaces.surface(n).value(sweep.SWEEP_D3, d4a, sweep.SWEEP_R2)
            * surfaces.surface(n).value(sweep.SWEEP_D3, d4b, sweep.SWEEP_R2) < 0]


def test_events_name_each_surface_crossed_once():
    """Every event lists the surfaces whose catalogue value changes sign between its two
    frames, each once and by its catalogue name (no alias), and only surfaces of the catalogue;
    the events are those of the committed states."""
    from cuspidal.singular import surfaces

    data = _sweep_data()
    events = data["events"]
    roots = [(s["d4"], s["name"]) for s in data["surfaces"]]
    assert events == sweep.sweep_events(data["states"], roots, data["cells"])
    catalogue = set(surfaces.names(sweep.SWEEP_ROLES))
    assert {s["name"] for s in data["surfaces"]} <= catalogue
    d4s = [s["d4"] for s in data["surfaces"]]
    assert len(d4s) == len(set(d4s))  # no surface twice at one d4 (the alias of C18)
    for e in events:
        names = [s["name"] for s in e["surfaces"]]
        assert sorted(names) == sorted(_crossed(e["d4_before"], e["d4_after"])), e
        assert len(names) == 1, e  # one surface per event on this column


def test_events_against_both_sides_of_each_surface():
    """Classified just below and just above each surface of the column, the properties
    change exactly where, and as, the event table says (and nowhere else)."""
    data = _sweep_data()
    events = {s["name"] + f"@{s['d4']}": e for e in data["events"] for s in e["surfaces"]}
    for s in data["surfaces"]:
        lo, hi = (sweep.sweep_state(s["d4"] * (1 + f * SIDE)) for f in (-1, 1))
        assert "error" not in lo and "error" not in hi, s
        changed = {k: [lo[k], hi[k]] for k in ROBUST if lo[k] != hi[k]}
        e = events.get(s["name"] + f"@{s['d4']}")
        if e is None:
            assert changed == {}, (s, changed)  # a surface crossed without an event changes nothing
        else:
            assert changed == {k: v for k, v in e["changes"].items() if k in ROBUST}, (s, changed, e)
