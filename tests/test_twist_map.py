"""data/twist_map.csv (the cusp map of the chapter Any 3R over the twist angles) against the code,
and the twist symmetries that unfold its quarter to the whole square."""
import math

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from cuspidal import Manipulator, cusp_points, n_ik
from cuspidal.base import paths, tables
from cuspidal.studies import twist_map as tm


def _stored_lines() -> list[str]:
    return paths.data_file(tm.TWIST_FILE).read_text(encoding="utf-8").splitlines()


def test_file_layout_and_angles():
    """One row per lengths and grid point, the angles those of the grid (bit for bit)."""
    lines = _stored_lines()
    assert lines[0] == ",".join(tm.TWIST_COLUMNS)
    assert len(lines) == 1 + len(tm.LENGTHS) * tm.N**2
    stored = tm.read_twist_map()
    assert sorted(stored) == sorted(tm.LENGTHS)
    for name, d in stored.items():
        assert d["lengths"] == tm.LENGTHS[name]
        assert_array_equal(d["angles"], tm.grid_angles())
        assert d["n_cusps"].shape == (tm.N, tm.N)
        assert set(np.unique(d["n_cusps"])) <= {tm.UNDECIDED, 0, 2, 4, 6, 8, 10, 12}


def test_seeded_rows_recomputed():
    """Seeded rows of the file: the exact cusp count recomputed from the twists and
    lengths gives the same line."""
    lines = _stored_lines()
    items = tm.twist_items()
    rng = np.random.default_rng(2212)
    for n in rng.choice(len(items), size=10, replace=False):
        row = tm.twist_row(items[int(n)])
        assert tables.csv_text([row], tm.TWIST_COLUMNS).splitlines()[1] == lines[1 + int(n)]


def _count(a2, a3, d3, d4, r2, r3=0.0, r4=0.0):
    return len(cusp_points(Manipulator.from_dh(alpha2=a2, alpha3=a3, d3=d3, d4=d4, r2=r2,
                                               r3=r3, r4=r4)))


def test_unfolded_map_against_direct_counts():
    """Seeded cells of the unfolded square (outside the quarter too): the unfolded count
    is the count computed directly at the cell's twists."""
    stored = tm.read_twist_map()
    rng = np.random.default_rng(2213)
    n4 = 4 * tm.N
    centres = -np.pi + (np.arange(n4) + 0.5) * (np.pi / 2) / tm.N
    for name, d in stored.items():
        full = tm.unfold(d["n_cusps"])
        for i, j in rng.integers(0, n4, (4, 2)):
            assert full[i, j] == _count(float(centres[i]), float(centres[j]), *d["lengths"])


@pytest.mark.parametrize("seed", [1, 2])
def test_twist_symmetries(seed):
    """The proposition of the chapter Any 3R on seeded random designs: the reflections of the
    twists keep the cusp count and the IK count at every section point (mirrored in z
    for pi - alpha2); alpha3 -> alpha3 + pi is r3 + r4 -> -(r3 + r4)."""
    rng = np.random.default_rng(seed)
    d3, d4, r2 = rng.uniform(0.2, 2.5, 3)
    r3, r4 = rng.uniform(-0.5, 0.5, 2)
    a2, a3 = rng.uniform(0.1, math.pi / 2 - 0.1, 2)
    base = Manipulator.from_dh(alpha2=a2, alpha3=a3, d3=d3, d4=d4, r2=r2, r3=r3, r4=r4)
    x = base.fk(rng.uniform(-np.pi, np.pi, (400, 3)))
    rho = np.concatenate([np.hypot(x[:, 0], x[:, 1]), rng.uniform(0, 4, 200)])
    z = np.concatenate([x[:, 2], rng.uniform(-3, 3, 200)])
    ref = n_ik(base, rho, z)
    assert ref.max() >= 2
    n0 = len(cusp_points(base))
    for b2, b3, sz, off in ((-a2, a3, 1, 1), (a2, -a3, 1, 1), (math.pi - a2, a3, -1, 1),
                            (a2, a3 + math.pi, 1, -1)):
        m = Manipulator.from_dh(alpha2=b2, alpha3=b3, d3=d3, d4=d4, r2=r2, r3=off * r3,
                                r4=off * r4)
        assert len(cusp_points(m)) == n0
        assert_array_equal(n_ik(m, rho, sz * z), ref)
