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
