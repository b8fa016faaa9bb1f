"""``cuspidal classify --csv FILE``: a file of designs classified row by row.

The input is a CSV file (UTF-8, a byte-order mark allowed) whose first line is
a header naming the columns ``d3``, ``d4``, ``r2`` (in any order) and
optionally ``r3``; no other column.  Each following line is one design,
its values written in decimal as for ``cuspidal classify --d3 ...``; blank
lines are skipped.  Each row is classified by :func:`cuspidal.classify`
(certified, with the offset ``r3`` when given).

The output (CSV, :mod:`cuspidal.base.tables` formatting: floats as ``repr``,
booleans ``true``/``false``) has one row per good input row, in input order:
the column ``line`` (the row's line number in the input), the inputs ``d3,
d4, r2`` (and ``r3`` when the input has that column), then the fields of
:meth:`cuspidal.Classification.as_dict` (:data:`RESULT_COLUMNS`); a list is
written with ``;`` between its items, ``sides`` as compact JSON, ``None`` as
an empty field.  A bad row (a missing, empty, extra or non-decimal field, a
value out of range) or a row that cannot be classified is reported on
stderr with its line number and left out; the run goes on.
"""
from __future__ import annotations

import csv
import io
import json
import re
import sys
from dataclasses import dataclass
from typing import Callable, TextIO

from tqdm import tqdm

from cuspidal.base import tables
from cuspidal.base.validation import check_supported, validate_length, validate_offset
from cuspidal.classification.classify import classify
from cuspidal.classification.classify_offset import check_offset_supported
from cuspidal.model.kinematics import Manipulator

__all__ = ["REQUIRED_COLUMNS", "INPUT_COLUMNS", "RESULT_COLUMNS", "InputError", "Summary",
           "parse_length", "parse_offset", "read_designs", "output_columns", "result_row",
           "classify_csv"]

#: The columns the header must name, and the optional one.
REQUIRED_COLUMNS = ("d3", "d4", "r2")
INPUT_COLUMNS = ("d3", "d4", "r2", "r3")
#: The output's columns after ``line`` and the inputs: the keys of
#: :meth:`cuspidal.Classification.as_dict` other than the lengths.
RESULT_COLUMNS = ("n_cusps", "n_nodes", "n_aspects", "n_aspects_merged", "generic", "n_ik_max",
                  "homotopy", "void", "n_regions", "region_counts", "cuspidal", "degenerate",
                  "surfaces_on", "sides", "sides_note", "kind")

#: A decimal number as Python writes one: no ``_`` separators, no hex, no
#: spaces; ``nan`` and ``inf`` are read so that the message can name them.
NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?|[+-]?(nan|inf|infinity)", re.I)


class InputError(ValueError):
    """The file cannot be read as a table of designs (missing, not text, empty, bad header)."""


def parse_length(name: str, text: str) -> float:
    """``text`` as a length ``d3``, ``d4`` or ``r2``: a decimal number in the supported range.

    Raises
    ------
    ValueError
        Naming ``name`` and the range, for text that is not a decimal number
        or a value that is not finite, not > 0 or outside ``[1e-5, 1e5]``.

    Examples
    --------
    >>> parse_length("d3", "2e-1")
    0.2
    """
    if not NUMBER.fullmatch(text):
        raise ValueError(f"{name} must be a finite real number > 0 written in decimal (e.g. 1.5 or 2e-3); "
                         f"got {text!r}")
    value = validate_length(name, float(text))
    check_supported(name, value)
    return value


def parse_offset(text: str) -> float:
    """``text`` as the offset ``r3``: a decimal number, 0 or of absolute value in the supported range."""
    if not NUMBER.fullmatch(text):
        raise ValueError(f"r3 must be a finite real number written in decimal (e.g. 0.3, -0.3 or 2e-3); "
                         f"got {text!r}")
    value = validate_offset("r3", float(text))
    check_offset_supported(value)
    return value


@dataclass(frozen=True)
class Summary:
    """What :func:`classify_csv` did: rows written and the line numbers of the failed ones."""

    written: int
    failed: tuple


def _header(rows: list, name: str) -> tuple[int, list[str]]:
    """The index of the header among ``rows`` (the first non-blank one) and its column names."""
    expected = "a header naming the columns d3, d4, r2 and optionally r3"
    start = next((n for n, r in enumerate(rows) if any(f.strip() for f in r)), None)
    if start is None:
        raise InputError(f"{name} is empty: expected {expected}")
    cols = [f.strip() for f in rows[start]]
    unknown = [c for c in cols if c not in INPUT_COLUMNS]
    if unknown:
        raise InputError(f"{name}: unknown column {unknown[0]!r} in the header; expected {expected}")
    twice = sorted({c for c in cols if cols.count(c) > 1})
    if twice:
        raise InputError(f"{name}: column {twice[0]!r} named twice in the header")
    missing = [c for c in REQUIRED_COLUMNS if c not in cols]
    if missing:
        raise InputError(f"{name}: the header lacks the column{'s' if len(missing) > 1 else ''} "
                         f"{', '.join(missing)}; expected {expected}")
    return start, cols


def read_designs(text: str, name: str = "the file") -> tuple[list[str], list]:
    """The header's columns and the data rows ``(line, fields)`` of the CSV ``text``.

    ``line`` is the 1-based line number where a row starts; blank lines are
    dropped.  Raises :class:`InputError` for a text without a header line or
    with a bad header (an unknown or repeated column, or one of ``d3, d4,
    r2`` missing).
    """
    reader = csv.reader(io.StringIO(text))
    rows, last = [], 0
    try:
        for fields in reader:
            rows.append((last + 1, fields))
            last = reader.line_num
    except csv.Error as exc:
        raise InputError(f"{name}, line {reader.line_num}: not readable as CSV ({exc})") from None
    start, cols = _header([f for _, f in rows], name)
    return cols, [(line, f) for line, f in rows[start + 1:] if any(v.strip() for v in f)]


def _parse_row(cols: list[str], fields: list[str]) -> dict:
    """The values of one row by column (:class:`ValueError` with the reason for a bad row)."""
    if len(fields) > len(cols):
        raise ValueError(f"{len(fields)} fields, but the header names {len(cols)} columns")
    if len(fields) < len(cols):
        missing = cols[len(fields):]
        raise ValueError(f"missing field{'s' if len(missing) > 1 else ''} {', '.join(missing)}")
    out = {}
    for col, text in zip(cols, fields):
        text = text.strip()
        if not text:
            raise ValueError(f"{col} is empty" + (" (write 0 for no offset)" if col == "r3" else ""))
        out[col] = parse_offset(text) if col == "r3" else parse_length(col, text)
    return out


def output_columns(cols: list[str]) -> tuple:
    """The output's columns for an input with the columns ``cols``."""
    inputs = INPUT_COLUMNS if "r3" in cols else REQUIRED_COLUMNS
    return ("line", *inputs, *RESULT_COLUMNS)


def _cell(key: str, value) -> object:
    if key == "sides":
        return "" if value is None else json.dumps(value, separators=(",", ":"))
    if isinstance(value, list):
        return ";".join(tables.format_value(v) for v in value)
    return value


def result_row(line: int, values: dict, result, columns: tuple) -> dict:
    """The output row of one classified design (``result``: a :class:`cuspidal.Classification`)."""
    d = result.as_dict()
    row = {"line": line, **{c: values.get(c, 0.0) for c in INPUT_COLUMNS}}
    row.update({k: _cell(k, d[k]) for k in RESULT_COLUMNS})
    return {c: row[c] for c in columns}


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def classify_csv(designs: tuple, out: TextIO, *, name: str = "the file", progress: bool = False,
                 prefix: str = "", report: Callable[[str], None] | None = None,
                 classify_fn: Callable = classify) -> Summary:
    """Classify every design, writing the output CSV to ``out`` row by row.

    Parameters
    ----------
    designs : (columns, rows)
        What :func:`read_designs` gives of the input (module docstring).
    out : text stream
        Where the output CSV goes (header first, then each row as it is done).
    name : str
        The input's name, for the messages.
    progress : bool
        Show a progress bar (tqdm, on stderr).
    prefix : str
        The start of each message (the command's ``"cuspidal: error: "``).
    report : callable, optional
        Takes each one-line message about a failed row (default: stderr,
        above the bar).
    classify_fn : callable
        The classifier of one :class:`cuspidal.Manipulator` (default
        :func:`cuspidal.classify`).

    Returns
    -------
    Summary
    """
    cols, rows = designs
    columns = output_columns(cols)
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    bar = tqdm(total=len(rows), unit="row", file=sys.stderr, disable=not progress, mininterval=0.5)
    say = report or (lambda msg: tqdm.write(msg, file=sys.stderr))
    failed, written = [], 0
    try:
        for line, fields in rows:
            try:
                values = _parse_row(cols, fields)
            except ValueError as exc:
                failed.append(line)
                say(prefix + _one_line(f"{name}, line {line}: {exc}"))
                bar.update()
                continue
            m = Manipulator(values["d3"], values["d4"], values["r2"], values.get("r3", 0.0))
            try:
                result = classify_fn(m)
            except Exception as exc:  # noqa: BLE001 - a failed row is reported, the run goes on
                failed.append(line)
                say(prefix + _one_line(f"{name}, line {line}: could not classify {m} ({type(exc).__name__}: {exc})"))
            else:
                writer.writerow(tables.format_row(result_row(line, values, result, columns), columns))
                written += 1
            bar.update()
    finally:
        bar.close()
    return Summary(written, tuple(failed))
