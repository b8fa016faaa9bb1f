"""The ``cuspidal`` command.

* ``cuspidal classify --d3 2 --d4 1.5 --r2 1 [--r3 X] [--json]``: classify one
  manipulator (``--r3``: the offset of the paper's future work, default 0);
* ``cuspidal data {cells,table4,sweep,atlas,split,offset,sample,all} [--workers N]``: recompute
  the files of ``data/`` (``make data`` runs ``cuspidal data all``; ``sample`` is
  ``data/classify_sample.csv``, the reference of :func:`cuspidal.classify_many`).

Every failure is one line on stderr, never a traceback: exit status 2 for bad
arguments, 3 when the manipulator (or the data) could not be computed.
"""
from __future__ import annotations

import argparse
import json
import re
import sys

from . import (
    __version__,
    atlas,
    cad,
    cellsweep,
    classify_sample,
    comparison,
    examples,
    offset_atlas,
    paths,
    tables,
)
from .classify import check_offset_supported, classify
from .kinematics import Manipulator
from .tolerances import SUPPORTED_MAX, SUPPORTED_MIN
from .validation import check_supported, validate_length, validate_offset

__all__ = ["DATA_TARGETS", "CELLS_COLUMNS", "JSON_SCHEMA", "EXIT_USAGE", "EXIT_COMPUTE",
           "write_cells_csv", "write_data", "build_parser", "main"]

#: Version of the layout of ``cuspidal classify --json`` (the key ``schema``):
#: ``{"schema", "version", **Classification.as_dict()}``.  Raised when a key
#: is removed or changes meaning; 2 added ``surfaces_on`` and ``sides``.
#: The key ``r3`` (after ``r2``) appears only with ``--r3`` not 0: an added
#: key, the output of ``r3 = 0`` unchanged, so the schema stays 2.
JSON_SCHEMA = 2
#: Exit status for bad arguments (argparse's own).
EXIT_USAGE = 2
#: Exit status when the classification (or a data file) could not be computed.
EXIT_COMPUTE = 3
#: The prefix of every error line.
_PREFIX = "cuspidal: error: "

#: Columns of ``data/cells.csv`` (attributes of :class:`cuspidal.cad.Cell`).
CELLS_COLUMNS = (
    "i", "j", "k", "d3", "r2", "d4", "d3_exact", "r2_exact", "d4_exact",
    "d3_lo", "d3_lo_poly", "d3_hi", "d3_hi_poly", "r2_lo", "r2_lo_poly", "r2_hi", "r2_hi_poly",
    "d4_lo", "d4_lo_poly", "d4_hi", "d4_hi_poly",
)



def _sci(x: float) -> str:
    """``1e-05`` as ``1e-5``, ``1e+05`` as ``1e5`` (help text)."""
    return f"{x:.0e}".replace("e-0", "e-").replace("e+0", "e").replace("e+", "e")

def write_cells_csv():
    """Write ``data/cells.csv``, the cells of :func:`cuspidal.cad.cells`; returns its path."""
    rows = ({col: getattr(c, col) for col in CELLS_COLUMNS} for c in cad.cells())
    return tables.write_csv(paths.data_file("cells.csv"), rows, CELLS_COLUMNS, tables.DIGITS12)


def _write_sweep(workers: int, progress: bool) -> list:
    """``classification.csv``, ``samples.csv``, then ``homogeneity.csv`` and
    ``comparison.csv`` from the first two as written."""
    cells = cellsweep.cad_cells()
    cls = tables.write_csv(paths.data_file("classification.csv"), cellsweep.classify_cells(cells),
                           cellsweep.CLASSIFICATION_COLUMNS)
    rows = cellsweep.sweep(cells, workers=workers, progress=progress)
    samples = tables.write_csv(paths.data_file("samples.csv"), rows, cellsweep.SAMPLE_COLUMNS)
    hom = cellsweep.homogeneity(tables.read_csv(samples), tables.read_csv(cls))
    hom = tables.write_csv(paths.data_file("homogeneity.csv"), hom, cellsweep.HOMOGENEITY_COLUMNS)
    return [cls, samples, hom, comparison.write_comparison()]


#: What ``cuspidal data`` can recompute, in the order of ``all``.
DATA_TARGETS = {
    "cells": lambda workers, progress: [write_cells_csv()],
    "table4": lambda workers, progress: [examples.write_table4()],
    "sweep": _write_sweep,
    "atlas": lambda workers, progress: atlas.write_atlas(workers=workers, progress=progress),
    "split": lambda workers, progress: [cellsweep.write_split_cells()],
    "offset": lambda workers, progress: [offset_atlas.write_types(workers=workers)],
    "sample": lambda workers, progress: [classify_sample.write_classify_sample(workers=workers)],
}


def write_data(target: str, workers: int = 2, progress: bool = True) -> list:
    """Recompute the files of ``data/`` for ``target`` (a key of
    :data:`DATA_TARGETS`, or ``'all'``); returns the paths written."""
    if target != "all" and target not in DATA_TARGETS:
        raise ValueError(f"target must be one of {[*DATA_TARGETS, 'all']}; got {target!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1; got {workers!r}")
    names = list(DATA_TARGETS) if target == "all" else [target]
    return [p for n in names for p in DATA_TARGETS[n](workers, progress)]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit status 2, no traceback
        self.exit(EXIT_USAGE, f"{_PREFIX}{message}\n")


#: A decimal number as Python writes one: no ``_`` separators, no hex, no
#: spaces; ``nan`` and ``inf`` are read so that the message can name them.
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?|[+-]?(nan|inf|infinity)", re.I)


def _length(name: str):
    def parse(text: str) -> float:
        if not _NUMBER.fullmatch(text):
            raise argparse.ArgumentTypeError(
                f"{name} must be a finite real number > 0 written in decimal (e.g. 1.5 or 2e-3); "
                f"got {text!r}"
            )
        try:
            value = validate_length(name, float(text))
            check_supported(name, value)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
        return value

    return parse


def _offset(text: str) -> float:
    """``--r3``: any finite real written in decimal (0, or ``|r3|`` in the supported range)."""
    if not _NUMBER.fullmatch(text):
        raise argparse.ArgumentTypeError(
            f"r3 must be a finite real number written in decimal (e.g. 0.3, -0.3 or 2e-3); got {text!r}"
        )
    try:
        value = validate_offset("r3", float(text))
        check_offset_supported(value)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return value


class _Once(argparse.Action):
    """Store the value, refusing a second occurrence of the option."""

    def __call__(self, parser, namespace, values, option_string=None):
        if getattr(namespace, self.dest, None) is not None:
            parser.error(f"argument {option_string}: given twice")
        setattr(namespace, self.dest, values)


def _workers(text: str) -> int:
    value = int(text) if re.fullmatch(r"\+?\d+", text) else 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"workers must be an integer >= 1; got {text!r}")
    return value


_EPILOG = """\
example:
  cuspidal classify --d3 2 --d4 1.5 --r2 1          (the paper's Figure 1)
  cuspidal classify --d3 2 --d4 1.5 --r2 1 --json   (JSON, keys schema, version, ...)
  cuspidal classify --d3 2 --d4 1.5 --r2 1 --r3 0.3 (with an offset r3, the future work)

exit status:
  0  success
  2  bad arguments (one line on stderr)
  3  the classification or the data could not be computed (one line on stderr)
"""


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="cuspidal",
        description="Classify orthogonal 3R manipulators (Baili, Wenger, Chablat 2003).",
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--version", action="version", version=f"cuspidal {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    c = sub.add_parser("classify", help="classify one manipulator (lengths over d2)",
                       epilog=_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    supported = f"[{_sci(SUPPORTED_MIN)}, {_sci(SUPPORTED_MAX)}]"
    for name in ("d3", "d4", "r2"):
        c.add_argument(f"--{name}", type=_length(name), required=True, action=_Once,
                       metavar="X", help=f"{name}/d2, a decimal number in {supported}")
    c.add_argument("--r3", type=_offset, action=_Once, metavar="X",
                   help=f"r3/d2, the offset along the third joint axis: a decimal number, 0 (the "
                        f"default, the paper's family) or of absolute value in {supported}")
    c.add_argument("--json", action="store_true", help="print the classification as JSON")
    d = sub.add_parser("data", help="recompute the files of data/", epilog=_EPILOG,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    d.add_argument("target", choices=[*DATA_TARGETS, "all"], help="which files")
    d.add_argument("--workers", type=_workers, default=2, help="worker processes (default 2)")
    d.add_argument("--no-progress", action="store_true", help="no progress bars")
    return p


_LENGTH_OPTIONS = ("--d3", "--d4", "--r2", "--r3")


def _join_negative_values(argv: list[str]) -> list[str]:
    """``--d3 -1e-3`` as ``--d3=-1e-3``, so that argparse reads the value
    (and reports the range) instead of taking it for an option."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in _LENGTH_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") \
                and _NUMBER.fullmatch(argv[i + 1]):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def _fail(message: str) -> int:
    print(f"{_PREFIX}{' '.join(message.split())}", file=sys.stderr)
    return EXIT_COMPUTE


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``cuspidal`` console script (returns the exit status)."""
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(list(sys.argv[1:] if argv is None else argv)))
    if args.command == "data":
        try:
            written = write_data(args.target, workers=args.workers, progress=not args.no_progress)
        except Exception as exc:  # noqa: BLE001 - any failure is one line, exit 3
            return _fail(f"could not compute the data ({type(exc).__name__}: {exc})")
        for path in written:
            print(f"wrote {path}")
        return 0
    r3 = 0.0 if args.r3 is None else args.r3
    m = Manipulator(d3=args.d3, d4=args.d4, r2=args.r2, r3=r3)  # the values are checked by the parser
    try:
        result = classify(m)
    except Exception as exc:  # noqa: BLE001 - any failure is one line, exit 3
        return _fail(f"could not classify {m} ({type(exc).__name__}: {exc})")
    if args.json:
        print(json.dumps({"schema": JSON_SCHEMA, "version": __version__, **result.as_dict()}, indent=2))
    else:
        print(result)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
