import csv
import io
import json
import subprocess
import sys

import pytest

from cuspidal.cli.command import main


def run_main(argv, capsys) -> tuple[int, str, str]:
    """``main(argv)`` in this process: (exit status, stdout, stderr).

    argparse leaves by ``SystemExit``; any other exception propagates and
    fails the test (where the console script would print a traceback).
    """
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def python_m_cuspidal(*args: str) -> subprocess.CompletedProcess:
    """``python -m cuspidal ARGS`` in a new process (the real entry point)."""
    return subprocess.run([sys.executable, "-m", "cuspidal", *args], capture_output=True, text=True,
                          timeout=60)


def test_cli_text(capsys):
    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1"]) == 0
    out = capsys.readouterr().out
    assert "cuspidal      yes (4 cusp points)" in out
    assert "quaternary" in out


def test_cli_json(capsys):
    assert main(["classify", "--d3", "0.21", "--d4", "0.05", "--r2", "0.1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["n_cusps"] == 0 and d["kind"] == "binary" and d["void"] is True


@pytest.mark.parametrize(
    "args,needle",
    [
        (["classify", "--d3", "-1", "--d4", "1", "--r2", "1"], "d3 must be"),
        (["classify", "--d3", "1", "--d4", "nan", "--r2", "1"], "d4 must be"),
        (["classify", "--d3", "1", "--d4", "1", "--r2", "abc"], "r2 must be"),
        (["classify", "--d3", "1", "--d4", "1"], "required"),
        (["frobnicate"], "invalid choice"),
        (["data"], "required"),
        (["data", "everything"], "invalid choice"),
        (["data", "cells", "--workers", "0"], "workers must be"),
        (["data", "cells", "--workers", "two"], "workers must be"),
        ([], "required"),
        (["classify", "--d3", "-1e-3", "--d4", "1", "--r2", "1"], "d3 must be a finite real number > 0"),
        (["classify", "--d3", "1_0", "--d4", "1", "--r2", "1"], "written in decimal"),
        (["classify", "--d3", "0x10", "--d4", "1", "--r2", "1"], "written in decimal"),
        (["classify", "--d3", "1", "--d3", "2", "--d4", "1", "--r2", "1"], "--d3: given twice"),
        (["classify", "--d3", "0.8", "--d4", "1.1", "--r2", "1e6"], "r2 must be in the supported range"),
        (["classify", "--d3", "1e300", "--d4", "1.1", "--r2", "0.6"], "d3 must be in the supported range"),
        (["classify", "--d3", "0.8", "--d4", "1e20", "--r2", "0.6"], "d4 must be in the supported range"),
    ],
)
def test_cli_bad_arguments_one_line_exit_2(args, needle, capsys):
    code, out, err = run_main(args, capsys)
    assert code == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0]
    assert lines[0].startswith("cuspidal: error: ")
    assert "Traceback" not in err


def test_python_m_cuspidal_bad_argument_one_line_exit_2():
    """The console entry point itself: exit status 2, one line, no traceback
    (the other bad arguments are checked in-process above)."""
    proc = python_m_cuspidal("classify", "--d3", "-1", "--d4", "1", "--r2", "1")
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "d3 must be" in lines[0]
    assert lines[0].startswith("cuspidal: error: ")
    assert "Traceback" not in proc.stderr


def test_cli_could_not_compute_one_line_exit_3(capsys, monkeypatch):
    """A failure of the computation is one line on stderr, exit status 3."""
    import cuspidal.cli.command as cli

    def boom(m):
        raise RuntimeError("the sweep failed\non two lines")

    monkeypatch.setattr(cli, "classify", boom)
    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1"]) == cli.EXIT_COMPUTE == 3
    out, err = capsys.readouterr()
    assert out == ""
    assert err.count("\n") == 1 and err.startswith("cuspidal: error: could not classify")
    assert "RuntimeError: the sweep failed on two lines" in err


def test_cli_version_and_help(capsys):
    from cuspidal import __version__

    code, out, _ = run_main(["--version"], capsys)
    assert code == 0 and out.strip() == f"cuspidal {__version__}"
    code, out, _ = run_main(["classify", "--help"], capsys)
    assert code == 0
    assert "cuspidal classify --d3 2 --d4 1.5 --r2 1" in out
    for status in ("0  success", "2  bad arguments", "3  the classification"):
        assert status in out


def test_cli_json_has_schema_and_version(capsys):
    from cuspidal import __version__, classify
    from cuspidal.cli.command import JSON_SCHEMA

    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d == {"schema": JSON_SCHEMA, "version": __version__, **classify((2.0, 1.5, 1.0)).as_dict()}
    assert list(d)[:2] == ["schema", "version"]


def test_write_data_bad_arguments():
    from cuspidal.cli.command import write_data

    with pytest.raises(ValueError, match="target must be one of"):
        write_data("everything")
    with pytest.raises(ValueError, match="workers must be"):
        write_data("cells", workers=0)


def test_data_cells_and_table4_rewrite_the_committed_files(tmp_path, monkeypatch):
    """`cuspidal data cells` and `data table4` in a copy of data/ give the
    committed bytes."""
    import shutil

    from cuspidal.base import paths

    committed = paths.data_dir()
    root = tmp_path / "root"
    shutil.copytree(committed, root / "data")
    (root / "pyproject.toml").write_text("")
    monkeypatch.setenv(paths.ENV_VAR, str(root))
    for target, name in (("cells", "cells.csv"), ("table4", "table4.csv")):
        (root / "data" / name).unlink()
        assert main(["data", target, "--no-progress"]) == 0
        assert (root / "data" / name).read_bytes() == (committed / name).read_bytes()


# --- the offset r3 (--r3) -----------------------------------------------------------
def test_cli_r3_text_and_json(capsys):
    from cuspidal import __version__, classify
    from cuspidal.cli.command import JSON_SCHEMA

    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1", "--r3", "0.3"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == "manipulator   d3 = 2, d4 = 1.5, r2 = 1, r3 = 0.3 (d2 = 1)"
    assert out == str(classify((2.0, 1.5, 1.0, 0.3))) + "\n"
    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1", "--r3", "-0.3", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d == {"schema": JSON_SCHEMA, "version": __version__, **classify((2.0, 1.5, 1.0, -0.3)).as_dict()}
    assert list(d)[:6] == ["schema", "version", "d3", "d4", "r2", "r3"] and d["r3"] == -0.3


@pytest.mark.parametrize("zero", ["0", "-0", "0.0", "+0e3"])
def test_cli_r3_zero_is_byte_identical(capsys, zero):
    base = ["classify", "--d3", "0.21", "--d4", "0.25", "--r2", "0.19"]
    for extra in ([], ["--json"]):
        assert main(base + extra) == 0
        ref = capsys.readouterr().out
        assert main(base + ["--r3", zero] + extra) == 0
        assert capsys.readouterr().out == ref
        assert '"r3"' not in ref and "r3 =" not in ref


@pytest.mark.parametrize(
    "value,needle",
    [
        ("nan", "r3 must be a finite real number"),
        ("-inf", "r3 must be a finite real number"),
        ("abc", "r3 must be a finite real number written in decimal"),
        ("0x1", "written in decimal"),
        ("1_0", "written in decimal"),
        ("1e-9", "r3 must be 0 or of absolute value in the supported range"),
        ("-1e9", "r3 must be 0 or of absolute value in the supported range"),
    ],
)
def test_cli_r3_bad_values_one_line_exit_2(value, needle, capsys):
    code, out, err = run_main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1", "--r3", value], capsys)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and lines[0].startswith("cuspidal: error: ")
    assert "Traceback" not in err


def test_cli_r3_given_twice_and_help(capsys):
    run = ["classify"]
    code, _, err = run_main([*run, "--d3", "2", "--d4", "1.5", "--r2", "1", "--r3", "0.1", "--r3", "0.2"],
                            capsys)
    assert code == 2 and "--r3: given twice" in err
    code, out, _ = run_main([*run, "--help"], capsys)
    assert code == 0 and "--r3 X" in out and "--r3 0.3" in out


def test_cli_r3_unresolved_is_one_line_exit_3(capsys):
    """The singular-line family d4^2 = d3^2 + r2^2 with r3 != 0: not resolved, one line, exit 3."""
    code, out, err = run_main(["classify", "--d3", "0.3", "--d4", "0.5", "--r2", "0.4", "--r3", "0.3"],
                              capsys)
    if code == 0:  # resolved: then it must say it is degenerate
        assert "d4^2 = d3^2 + r2^2" in out
    else:
        assert code == 3 and out == ""
        assert err.count("\n") == 1 and "r3 != 0" in err
        assert "Traceback" not in err


# --- classify --csv ------------------------------------------------------------------

def _csv_run(tmp_path, text: str | bytes, *extra: str) -> subprocess.CompletedProcess:
    """``cuspidal classify --csv FILE`` in a fresh process (stderr is not a TTY: no bar)."""
    path = tmp_path / "designs.csv"
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return subprocess.run([sys.executable, "-m", "cuspidal", "classify", "--csv", str(path), *extra],
                          capture_output=True, text=True, timeout=300)


def _as_dict_text(value) -> str:
    """A value of Classification.as_dict as the CSV field it must become (an independent writer)."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list):
        return ";".join(str(v) for v in value)
    return repr(value) if isinstance(value, float) else str(value)


def test_csv_good_file_matches_classify(tmp_path, capsys):
    """Each output row holds the input's line number and values and classify()'s fields, in input order."""
    from cuspidal import Manipulator, classify
    from cuspidal.cli.csv_classify import RESULT_COLUMNS

    designs = [(2.0, 1.5, 1.0), (0.21, 0.05, 0.1), (0.75, 1.25, 1.0)]  # the last on A_zero: sides
    path = tmp_path / "d.csv"
    path.write_text("r2, d3 ,d4\n" + "".join(f"{r2},{d3},{d4}\n\n" for d3, d4, r2 in designs), encoding="utf-8")
    assert main(["classify", "--csv", str(path)]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    rows = list(csv.DictReader(io.StringIO(out)))
    assert list(rows[0]) == ["line", "d3", "d4", "r2", *RESULT_COLUMNS]
    assert [r["line"] for r in rows] == ["2", "4", "6"]
    for (d3, d4, r2), row in zip(designs, rows):
        d = classify(Manipulator(d3, d4, r2)).as_dict()
        assert set(d) == set(row) - {"line"}
        for key, value in d.items():
            if key == "sides":
                assert (json.loads(row[key]) if row[key] else None) == value
            else:
                assert row[key] == _as_dict_text(value), key
    assert rows[2]["sides"] and rows[2]["degenerate"].startswith("A_zero")
    # --out writes the same bytes as stdout, and nothing on stdout
    target = tmp_path / "out.csv"
    assert main(["classify", "--csv", str(path), "--out", str(target), "--quiet"]) == 0
    assert capsys.readouterr() == ("", "")
    assert target.read_text(encoding="utf-8") == out


def test_csv_bad_rows_reported_with_line_numbers_exit_4(tmp_path):
    text = ("d3,d4,r2\n"
            "2,1.5,1\n"          # 2 good
            "abc,1,1\n"          # 3 not a number
            "1,1\n"              # 4 missing r2
            "\n"                 # 5 blank: skipped
            "1,1,1,5\n"          # 6 an extra field
            "1e6,1,1\n"          # 7 out of range
            "0.8,,1\n"           # 8 empty d4
            "0.21,0.05,0.1\n")   # 9 good
    proc = _csv_run(tmp_path, text)
    assert proc.returncode == 4
    assert "Traceback" not in proc.stderr
    err = proc.stderr.strip().splitlines()
    assert all(e.startswith("cuspidal: error: ") for e in err)
    expected = {3: "d3 must be a finite real number > 0 written in decimal", 4: "missing field r2",
                6: "4 fields, but the header names 3 columns", 7: "d3 must be in the supported range",
                8: "d4 is empty"}
    assert len(err) == len(expected) + 1
    for e, (line, needle) in zip(err, expected.items()):
        assert f"designs.csv, line {line}: " in e and needle in e
    assert "5 of 7 rows failed (lines 3, 4, 6, 7, 8)" in err[-1]
    rows = list(csv.DictReader(io.StringIO(proc.stdout)))
    assert [(r["line"], r["d3"], r["kind"]) for r in rows] == [("2", "2.0", "quaternary"), ("9", "0.21", "binary")]


def test_csv_r3_column(tmp_path, capsys):
    from cuspidal import Manipulator, classify

    path = tmp_path / "d.csv"
    path.write_text("d3,d4,r2,r3\n2,1.5,1,0\n2,1.5,1,0.3\n2,1.5,1,\n2,1.5,1,-2e6\n", encoding="utf-8")
    assert main(["classify", "--csv", str(path)]) == 4
    out, err = capsys.readouterr()
    assert "line 4: r3 is empty" in err and "line 5: r3 must be 0 or of absolute value" in err
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["r3"] for r in rows] == ["0.0", "0.3"] and list(rows[0])[:5] == ["line", "d3", "d4", "r2", "r3"]
    for row, r3 in zip(rows, (0.0, 0.3)):
        c = classify(Manipulator(2.0, 1.5, 1.0, r3=r3))
        assert (row["n_cusps"], row["n_aspects"], row["kind"]) == (str(c.n_cusps), str(c.n_aspects), c.kind)


def test_csv_row_that_cannot_be_classified(tmp_path, capsys, monkeypatch):
    import cuspidal.cli.command as cli

    real = cli.classify

    def flaky(m):
        if m.d3 == 1.0:
            raise RuntimeError("the sweep failed\non two lines")
        return real(m)

    monkeypatch.setattr(cli, "classify", flaky)
    path = tmp_path / "d.csv"
    path.write_text("d3,d4,r2\n1,1,1\n2,1.5,1\n", encoding="utf-8")
    assert main(["classify", "--csv", str(path)]) == cli.EXIT_ROWS == 4
    out, err = capsys.readouterr()
    assert "line 2: could not classify" in err and "RuntimeError: the sweep failed on two lines" in err
    assert [r["line"] for r in csv.DictReader(io.StringIO(out))] == ["3"]


def _csv_main(tmp_path, capsys, text: str | bytes | None) -> tuple[int, str, str]:
    """``main(["classify", "--csv", FILE])`` in this process (FILE missing when text is None).

    In-process like :func:`run_main` (no traceback can hide: an exception fails
    the test); the real entry point on a CSV file is :func:`_csv_run`, above.
    """
    path = tmp_path / "designs.csv"
    if isinstance(text, bytes):
        path.write_bytes(text)
    elif text is not None:
        path.write_text(text, encoding="utf-8")
    return run_main(["classify", "--csv", str(path)], capsys)


def test_csv_header_only_is_an_empty_table(tmp_path, capsys):
    code, out, err = _csv_main(tmp_path, capsys, "d3,d4,r2\n")
    assert code == 0 and err == ""
    assert out.splitlines()[0].startswith("line,d3,d4,r2,n_cusps") and len(out.splitlines()) == 1


@pytest.mark.parametrize("text, needle", [
    ("", "is empty: expected a header naming the columns d3, d4, r2"),
    ("\n \n", "is empty"),
    ("d3,d4,x\n1,1,1\n", "unknown column 'x'"),
    ("d3,d4\n1,1\n", "lacks the column r2"),
    ("d3,d4,r2,d3\n1,1,1,1\n", "column 'd3' named twice"),
    (b"d3,d4,r2\n\xff\xfe,1,1\n", "not UTF-8 text"),
    (None, "no such file"),
])
def test_csv_unusable_file_one_line_exit_2(tmp_path, capsys, text, needle):
    code, out, err = _csv_main(tmp_path, capsys, text)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and lines[0].startswith("cuspidal: error: ")
    assert "Traceback" not in err


@pytest.mark.parametrize("args, needle", [
    (["--csv", "f.csv", "--d3", "1"], "--csv: not allowed with argument --d3"),
    (["--csv", "f.csv", "--json"], "--csv: not allowed with argument --json"),
    (["--d3", "1", "--d4", "1", "--r2", "1", "--out", "f.csv"], "--out: only with --csv"),
])
def test_csv_option_conflicts_exit_2(capsys, args, needle):
    with pytest.raises(SystemExit) as info:
        main(["classify", *args])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err


def test_csv_help_documents_format_and_exit_codes(capsys):
    code, out, _ = run_main(["classify", "--help"], capsys)
    assert code == 0
    for needle in ("--csv FILE", "a header line naming the columns", "4  --csv: some rows were bad"):
        assert needle in out


def test_a_closed_pipe_ends_quietly():
    """``cuspidal classify ... | head -1``: the reader closes the pipe before the
    output is written; the command ends with status 141 and no traceback."""
    import os

    r, w = os.pipe()
    os.close(r)  # the reader is gone before the first byte
    proc = subprocess.run([sys.executable, "-m", "cuspidal", "classify", "--d3", "2", "--d4", "1.5",
                           "--r2", "1", "--json"], stdout=w, stderr=subprocess.PIPE, text=True,
                          timeout=300)
    os.close(w)
    assert "Traceback" not in proc.stderr, proc.stderr
    assert proc.returncode == 141


def test_cli_dh_general_3r_gives_the_full_classification(capsys):
    from cuspidal.features.cusps import cusp_points
    from cuspidal.model.kinematics import Manipulator
    from cuspidal.workspace.regions import general_workspace_regions

    m = Manipulator.from_dh(alpha2=2.378, alpha3=-2.4987, d3=1.43, d4=1.676, r2=-0.214, r3=0.517, r4=0.6995)
    code, out, err = run_main(["classify", "--dh", "2.378,-2.4987,1.43,1.676,-0.214,0.517,0.6995", "--json"],
                              capsys)
    assert code == 0 and not err
    d = json.loads(out)
    assert d["n_cusps"] == len(cusp_points(m))
    assert d["region_counts"] == general_workspace_regions(m).counts()
    assert (d["alpha2"], d["alpha3"], d["r3"], d["r4"]) == (2.378, -2.4987, 0.517, 0.6995)
    code, out, err = run_main(["classify", "--dh", "2.378,-2.4987,1.43,1.676,-0.214,0.517,0.6995"], capsys)
    assert code == 0 and "alpha2 = 2.378" in out and "regions" in out and "homotopy" in out
    code, out, err = run_main(["classify", "--dh", "-1.5707963267948966,1.5707963267948966,2,1.5,1,0,0"], capsys)
    assert code == 0 and out == run_main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1"], capsys)[1]


@pytest.mark.parametrize(("args", "needle", "status"), [
    (["--dh", "1,2,3"], "seven decimal numbers", 2),
    (["--dh", "1,1,-1,1,0.5,0,0"], "d3 must be", 2),
    (["--dh", "0,1,1,1,0.5,0,0"], "not yet available", 3),
    (["--dh", "1,1,1,1,0.5,0,0", "--d3", "1"], "not allowed", 2),
])
def test_cli_dh_bad_or_unresolved_one_line(args, needle, status, capsys):
    code, out, err = run_main(["classify", *args], capsys)
    assert code == status and needle in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
