"""Tests of cuspidal.base.tables: the one CSV writer/reader and value formatter."""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cuspidal.base import tables

COLUMNS = ("name", "x", "n", "flag", "q")


def test_format_value_by_type_and_style():
    f = tables.format_value
    assert f(None) == ""
    assert f(True) == "true" and f(np.bool_(False)) == "false"
    assert f(True, tables.DIGITS10) == "1" and f(np.bool_(False), tables.DIGITS10) == "0"
    assert f(Fraction(3, 10)) == "3/10" and f(Fraction(2)) == "2/1"
    assert f(7) == "7" and f(np.int64(-3)) == "-3"
    assert f(0.1) == "0.1" and f(1 / 3) == "0.3333333333333333"
    assert f(np.float64(1 / 3)) == "0.3333333333333333"
    assert f(1 / 3, tables.SHORT) == "0.333333"
    assert f(1 / 3, tables.DIGITS10) == "0.3333333333"
    assert f(1 / 3, tables.DIGITS12) == "0.333333333333"
    assert f(0.0, tables.DIGITS12) == "0" and f(math.inf, tables.DIGITS12) == "inf"
    assert f("a,b") == "a,b"


def test_csv_text_layout_and_quoting():
    rows = [{"name": "(1,2,3)", "x": 0.5, "n": 2, "flag": True, "q": Fraction(1, 4), "extra": 9}]
    text = tables.csv_text(rows, COLUMNS)
    assert text == 'name,x,n,flag,q\n"(1,2,3)",0.5,2,true,1/4\n'
    with pytest.raises(KeyError):
        tables.csv_text([{"name": "a"}], COLUMNS)
    with pytest.raises(ValueError, match="columns"):
        tables.csv_text([], ("a", "a"))


names = st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters="\r\x00"),
                max_size=12)
finite = st.floats(allow_nan=False, allow_infinity=False)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(names, finite, st.integers(-10**9, 10**9), st.booleans()), max_size=8))
def test_round_trip(tmp_path_factory, data):
    """Written then read, every value comes back as its text; floats exactly (repr)."""
    path = tmp_path_factory.mktemp("t") / "x.csv"
    rows = [dict(zip(COLUMNS, (s, x, n, b, Fraction(n, 7)))) for s, x, n, b in data]
    tables.write_csv(path, rows, COLUMNS)
    back = tables.read_csv(path)
    assert len(back) == len(rows)
    for r, b in zip(rows, back):
        assert b["name"] == r["name"]
        assert float(b["x"]) == r["x"]
        assert int(b["n"]) == r["n"]
        assert b["flag"] == ("true" if r["flag"] else "false")
        assert Fraction(b["q"]) == r["q"]


def test_deterministic_bytes(tmp_path):
    rng = np.random.default_rng(11)
    rows = [{"name": f"r{i}", "x": float(v), "n": int(i), "flag": bool(v > 0.5), "q": Fraction(i, 3)}
            for i, v in enumerate(rng.uniform(size=50))]
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    tables.write_csv(a, rows, COLUMNS, tables.DIGITS10)
    tables.write_csv(b, [dict(r) for r in rows], COLUMNS, tables.DIGITS10)
    assert a.read_bytes() == b.read_bytes()
    assert b"\r" not in a.read_bytes()
    assert a.read_bytes() == tables.csv_text(rows, COLUMNS, tables.DIGITS10).encode()


def test_read_strip(tmp_path):
    p = tmp_path / "s.csv"
    p.write_text(" a , b\n 1 ,\n")
    assert tables.read_csv(p, strip=True) == [{"a": "1", "b": ""}]
    assert tables.read_csv(p) == [{" a ": " 1 ", " b": ""}]
