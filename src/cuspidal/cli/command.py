"""The ``cuspidal`` command.

* ``cuspidal classify --d3 2 --d4 1.5 --r2 1 [--r3 X] [--json]``: classify one
  manipulator (``--r3``: the offset of the paper's future work, default 0);
* ``cuspidal classify --csv FILE [--out FILE] [--quiet]``: classify a CSV file
  of designs, one output row per good input row (:mod:`cuspidal.cli.csv_classify`);
* ``cuspidal data {cells,table4,sweep,atlas,split,offset,boxes,sample,homotopy,column,twists,
  cuspidality,all} [--workers N]``:
  recompute the files of ``data/`` (``make data`` runs ``cuspidal data all``; ``sample`` is
  ``data/classify_sample.csv``, the reference of :func:`cuspidal.classify_many`;
  ``homotopy`` is ``data/offset_homotopy.csv``, read by chapter 10; ``column`` is
  ``data/sweep_column.csv``, the explorer's d4 sweep, read by chapter 7; ``twists`` is
  ``data/twist_map.csv``, the cusp map over the twist angles, read by chapter 12;
  ``cuspidality`` is ``data/cuspidality_check.csv``, the Salunkhe et al. check).

Every failure is one line on stderr, never a traceback: exit status 2 for bad
arguments (with ``--csv``: also a missing, unreadable or empty file, or a bad
header), 3 when the manipulator (or the data) could not be computed, 4 when
some rows of a ``--csv`` file were bad or could not be classified (one line
each, with its line number; the output holds every other row).
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import sys

from cuspidal import __version__, cad
from cuspidal.base import paths, tables
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN
from cuspidal.classification.classify import classify
from cuspidal.cli import csv_classify
from cuspidal.cli.csv_classify import NUMBER, parse_length, parse_offset
from cuspidal.explorer import sweep
from cuspidal.model.kinematics import Manipulator
from cuspidal.studies import (
    atlas,
    cellsweep,
    classify_sample,
    comparison,
    cuspidality_check,
    examples,
    offset_atlas,
    offset_homotopy,
    twist_map,
)

__all__ = ["DATA_TARGETS", "CELLS_COLUMNS", "JSON_SCHEMA", "EXIT_USAGE", "EXIT_COMPUTE", "EXIT_ROWS",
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
#: Exit status of ``classify --csv`` when some rows were bad or could not be
#: classified (each reported on stderr; the output holds every other row).
EXIT_ROWS = 4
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
    "boxes": lambda workers, progress: [examples.write_rounding_boxes()],
    "sample": lambda workers, progress: [classify_sample.write_classify_sample(workers=workers)],
    "homotopy": lambda workers, progress: [offset_homotopy.write_offset_homotopy(workers=workers)],
    "column": lambda workers, progress: [sweep.write_column()],
    "twists": lambda workers, progress: [twist_map.write_twist_map(workers=workers)],
    "cuspidality": lambda workers, progress: [
        cuspidality_check.write_cuspidality_check(workers=workers)],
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


def _length(name: str):
    def parse(text: str) -> float:
        try:
            return parse_length(name, text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    return parse


def _offset(text: str) -> float:
    """``--r3``: any finite real written in decimal (0, or ``|r3|`` in the supported range)."""
    try:
        return parse_offset(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


_DH_NAMES = ("alpha2", "alpha3", "d3", "d4", "r2", "r3", "r4")


def _dh(text: str) -> Manipulator:
    """``--dh alpha2,alpha3,d3,d4,r2,r3,r4``: modified DH, radians, lengths over d2."""
    parts = text.split(",")
    if len(parts) != len(_DH_NAMES) or not all(NUMBER.fullmatch(v.strip()) for v in parts):
        raise argparse.ArgumentTypeError(f"must be seven decimal numbers {','.join(_DH_NAMES)} "
                                         f"(radians, lengths over d2); got {text!r}")
    try:
        return Manipulator.from_dh(**dict(zip(_DH_NAMES, (float(v) for v in parts))))
    except (TypeError, ValueError) as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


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
  cuspidal classify --csv designs.csv --out results.csv

classify --csv FILE: FILE is CSV (UTF-8): a header line naming the columns
  d3, d4, r2 (any order) and optionally r3, no other; then one design per
  line, the values in decimal as for --d3 ...; blank lines are skipped.  The
  output (CSV on stdout, or --out FILE) has one row per good input row, in
  order: line (the row's line number in FILE), d3, d4, r2 (and r3 if FILE has
  it), then the keys of the JSON output (lists joined by ';', sides as JSON,
  null as an empty field).  A bad row (a field missing, empty, extra, not a
  decimal number or out of range) or one that cannot be classified is
  reported on stderr with its line number and left out; the run goes on.
  A progress bar is shown on stderr when it is a terminal (not with --quiet).

exit status:
  0  success
  2  bad arguments; with --csv also a missing, unreadable or empty FILE or
     a bad header (one line on stderr, nothing classified)
  3  the classification or the data could not be computed (one line on stderr)
  4  --csv: some rows were bad or could not be classified (one line each on
     stderr, with the line number); the output holds every other row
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
    c = sub.add_parser("classify", help="classify one manipulator (lengths over d2), or a CSV file of them",
                       epilog=_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    supported = f"[{_sci(SUPPORTED_MIN)}, {_sci(SUPPORTED_MAX)}]"
    for name in ("d3", "d4", "r2"):
        c.add_argument(f"--{name}", type=_length(name), action=_Once,
                       metavar="X", help=f"{name}/d2, a decimal number in {supported} (required without --csv)")
    c.add_argument("--r3", type=_offset, action=_Once, metavar="X",
                   help=f"r3/d2, the offset along the third joint axis: a decimal number, 0 (the "
                        f"default, the paper's family) or of absolute value in {supported}")
    c.add_argument("--dh", type=_dh, action=_Once, metavar="A2,A3,D3,D4,R2,R3,R4",
                   help="any 3R by its modified DH parameters (radians, lengths over d2) instead "
                        "of --d3 --d4 --r2 --r3 (any 3R: the full classification)")
    c.add_argument("--json", action="store_true", help="print the classification as JSON")
    c.add_argument("--csv", metavar="FILE", action=_Once,
                   help="classify every design of the CSV file FILE (format below) instead")
    c.add_argument("--out", metavar="FILE", action=_Once, help="with --csv: write the output CSV to FILE")
    c.add_argument("--quiet", action="store_true", help="with --csv: no progress bar")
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
        if a in _LENGTH_OPTIONS + ("--dh",) and i + 1 < len(argv) and argv[i + 1].startswith("-") \
                and NUMBER.fullmatch(argv[i + 1].split(",")[0]):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def _fail(message: str, status: int = EXIT_COMPUTE) -> int:
    print(f"{_PREFIX}{' '.join(message.split())}", file=sys.stderr)
    return status


def _check_classify_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """``--csv`` excludes the lengths and ``--json``; without it ``--d3 --d4 --r2`` are required."""
    given = [f"--{n}" for n in ("d3", "d4", "r2", "r3") if getattr(args, n) is not None]
    if args.csv is not None:
        for other in given + (["--json"] if args.json else []) + (["--dh"] if args.dh else []):
            parser.error(f"argument --csv: not allowed with argument {other}")
        return
    if args.dh is not None:
        for other in given:
            parser.error(f"argument --dh: not allowed with argument {other}")
        return
    for opt in ("out", "quiet"):
        if getattr(args, opt):
            parser.error(f"argument --{opt}: only with --csv")
    missing = [f"--{n}" for n in ("d3", "d4", "r2") if getattr(args, n) is None]
    if missing:
        parser.error(f"the following arguments are required: {', '.join(missing)} (or --csv FILE)")


def _classify_file(args: argparse.Namespace) -> int:
    """``classify --csv``: read and check the file, classify its rows, the exit status."""
    name = args.csv
    try:
        with open(name, encoding="utf-8-sig", newline="") as fh:
            text = fh.read()
    except FileNotFoundError:
        return _fail(f"--csv {name}: no such file", EXIT_USAGE)
    except UnicodeDecodeError:
        return _fail(f"--csv {name}: not UTF-8 text", EXIT_USAGE)
    except OSError as exc:
        return _fail(f"--csv {name}: cannot read it ({exc.strerror or exc})", EXIT_USAGE)
    try:
        designs = csv_classify.read_designs(text, name)
    except csv_classify.InputError as exc:
        return _fail(str(exc), EXIT_USAGE)
    try:
        out = sys.stdout if args.out is None else open(args.out, "w", encoding="utf-8", newline="")
    except OSError as exc:
        return _fail(f"--out {args.out}: cannot write it ({exc.strerror or exc})", EXIT_USAGE)
    try:
        with out if args.out is not None else contextlib.nullcontext(out):
            summary = csv_classify.classify_csv(designs, out, name=name,
                                                progress=not args.quiet and sys.stderr.isatty(),
                                                prefix=_PREFIX, classify_fn=classify)
            out.flush()
    except OSError as exc:  # a closed pipe, a full disk
        if isinstance(exc, BrokenPipeError):  # nothing more can reach stdout: no second error at exit
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return _fail(f"could not write the output ({type(exc).__name__}: {exc})")
    if summary.failed:
        lines = ", ".join(map(str, summary.failed[:10])) + (", ..." if len(summary.failed) > 10 else "")
        return _fail(f"{len(summary.failed)} of {len(designs[1])} rows failed "
                     f"(line{'s' if len(summary.failed) > 1 else ''} {lines}); "
                     f"the other {summary.written} are in the output", EXIT_ROWS)
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``cuspidal`` console script (returns the exit status).

    A reader that closes the pipe early (``cuspidal classify ... | head``) ends
    the run quietly with the status 141 of a broken pipe, not with a traceback.
    """
    try:
        return _main(argv)
    except BrokenPipeError:
        # stdout is gone: point it at /dev/null so that the interpreter's own
        # flush at exit does not raise again
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141


def _main(argv: list[str] | None) -> int:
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
    _check_classify_args(parser, args)
    if args.csv is not None:
        return _classify_file(args)
    r3 = 0.0 if args.r3 is None else args.r3
    m = args.dh or Manipulator(d3=args.d3, d4=args.d4, r2=args.r2, r3=r3)  # checked by the parser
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
