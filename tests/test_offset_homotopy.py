"""data/offset_homotopy.csv (chapter 10's table of homotopy classes) against the code."""
import numpy as np
from numpy.testing import assert_array_equal

from cuspidal import Manipulator
from cuspidal.base import paths, tables
from cuspidal.singular.singularities import is_generic, singular_curves
from cuspidal.singular.torus_curves import homotopy_class
from cuspidal.studies import offset_homotopy as oh


def _stored_lines() -> list[str]:
    return paths.data_file(oh.HOMOTOPY_FILE).read_text(encoding="utf-8").splitlines()


def test_file_layout_and_points():
    """One row per point and offset, offset by offset, the points those of the seed
    (written exactly: the floats read back bit for bit)."""
    lines = _stored_lines()
    assert lines[0] == ",".join(oh.HOMOTOPY_COLUMNS)
    assert len(lines) == 1 + oh.N_POINTS * len(oh.OFFSETS)
    stored = oh.read_offset_homotopy()
    assert sorted(stored) == sorted(oh.OFFSETS)
    pts = oh.sample_points()
    for r3 in oh.OFFSETS:
        assert_array_equal(stored[r3]["points"], pts)
        assert len(stored[r3]["homotopy"]) == oh.N_POINTS


def test_seeded_rows_recomputed():
    """Seeded rows of the file: the homotopy class of the singular curves and the
    genericity, recomputed from the point and the offset, give the same line."""
    lines = _stored_lines()
    pts = oh.sample_points()
    rng = np.random.default_rng(2028)
    for n in rng.choice(len(lines) - 1, size=12, replace=False):
        k, idx = divmod(int(n), oh.N_POINTS)
        r3 = oh.OFFSETS[k]
        m = Manipulator(*pts[idx], r3=r3)
        row = {"idx": idx, "d3": pts[idx][0], "d4": pts[idx][1], "r2": pts[idx][2], "r3": r3,
               "homotopy": homotopy_class(singular_curves(m, n=oh.CURVE_POINTS)),
               "generic": is_generic(m)}
        assert tables.csv_text([row], oh.HOMOTOPY_COLUMNS).splitlines()[1] == lines[1 + int(n)]


def test_mirror_offset_same_classes():
    """(r3, theta2) -> (-r3, -theta2) maps the singular curves of r3 onto those of -r3
    (chapter 10): every point has one class at r3 = 0.3 and at -0.3."""
    stored = oh.read_offset_homotopy()
    assert stored[0.3]["homotopy"] == stored[-0.3]["homotopy"]
    assert_array_equal(stored[0.3]["generic"], stored[-0.3]["generic"])
