"""The one deterministic CSV writer and reader, and the one value formatter.

Every file of ``data/`` that code writes goes through :func:`write_csv`:
a header, then one line per row, the columns in a fixed order, ``\\n`` line
ends, minimal quoting (:mod:`csv`).  A value is turned into text by
:func:`format_value`, a pure function of the value's type and of the
file's :class:`Style` (how floats and booleans are written), so that the
same row always gives the same bytes.

This module is layer 0: it imports nothing of :mod:`cuspidal`; callers pass
paths (:func:`cuspidal.base.paths.data_file`).
"""

from __future__ import annotations

import csv
import io
import numbers
import os
from dataclasses import dataclass
from fractions import Fraction
from typing import Iterable, Mapping, Sequence

import numpy as np

__all__ = [
    "Style",
    "FULL",
    "SHORT",
    "DIGITS10",
    "DIGITS12",
    "format_value",
    "format_row",
    "csv_text",
    "write_csv",
    "read_csv",
]


@dataclass(frozen=True)
class Style:
    """How one file writes floats and booleans.

    Parameters
    ----------
    floats : str
        ``"repr"`` (the shortest text that reads back to the same float) or a
        format spec of :func:`format` such as ``"g"`` or ``".10g"``.
    true, false : str
        The words written for ``True`` and ``False``.
    """

    floats: str = "repr"
    true: str = "true"
    false: str = "false"


#: Floats as ``repr`` (exact round trip); booleans ``true``/``false``.
FULL = Style("repr")
#: Floats with ``%g`` (six significant digits), for values typed by hand.
SHORT = Style("g")
#: Floats with ten significant digits; booleans ``1``/``0`` (compact grids).
DIGITS10 = Style(".10g", "1", "0")
#: Floats with twelve significant digits (bounds of the CAD's cells).
DIGITS12 = Style(".12g")


def format_value(value: object, style: Style = FULL) -> str:
    """The text of one value in a CSV file.

    ``None`` is the empty string, a boolean (also ``numpy.bool_``) the
    style's word, a :class:`~fractions.Fraction` ``p/q``, a float (also a
    numpy float) by the style's float format, an integer (also a numpy
    integer) in decimal; anything else its ``str``.
    """
    if value is None:
        return ""
    if isinstance(value, (bool, np.bool_)):
        return style.true if value else style.false
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        return repr(x) if style.floats == "repr" else format(x, style.floats)
    return str(value)


def format_row(row: Mapping[str, object], columns: Sequence[str], style: Style = FULL) -> list[str]:
    """The fields of one row in the order ``columns``: a string as it is, any other value by
    :func:`format_value` (a missing key raises ``KeyError``)."""
    return [v if isinstance(v, str) else format_value(v, style) for v in (row[c] for c in columns)]


def csv_text(rows: Iterable[Mapping[str, object]], columns: Sequence[str],
             style: Style = FULL) -> str:
    """The text of a CSV file: the header ``columns``, then one line per row.

    Keys of a row that are not in ``columns`` are ignored; a missing one
    raises ``KeyError``.
    """
    columns = list(columns)
    if not columns or len(set(columns)) != len(columns):
        raise ValueError(f"columns must be distinct names, at least one; got {columns!r}")
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow(format_row(r, columns, style))
    return buf.getvalue()


def write_csv(path: str | os.PathLike, rows: Iterable[Mapping[str, object]],
              columns: Sequence[str], style: Style = FULL) -> str | os.PathLike:
    """Write :func:`csv_text` of ``rows`` to ``path`` (UTF-8); returns ``path``."""
    text = csv_text(rows, columns, style)
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)
    return path


def read_csv(path: str | os.PathLike, strip: bool = False) -> list[dict[str, str]]:
    """Rows of the CSV file ``path`` as dicts of strings (keys: the header).

    With ``strip``, keys and values are stripped of surrounding blanks, a
    missing value is ``''`` and surplus values (no header) are dropped.
    """
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    if strip:
        rows = [{k.strip(): (v or "").strip() for k, v in r.items() if k is not None}
                for r in rows]
    return rows
