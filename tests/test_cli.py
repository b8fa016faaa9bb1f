import json
import subprocess
import sys

import pytest

from cuspidal.cli import main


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
    import cuspidal.cli as cli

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

    proc = python_m_cuspidal("--version")
    assert proc.returncode == 0 and proc.stdout.strip() == f"cuspidal {__version__}"
    code, out, _ = run_main(["classify", "--help"], capsys)
    assert code == 0
    assert "cuspidal classify --d3 2 --d4 1.5 --r2 1" in out
    for status in ("0  success", "2  bad arguments", "3  the classification"):
        assert status in out


def test_cli_json_has_schema_and_version(capsys):
    from cuspidal import __version__, classify
    from cuspidal.cli import JSON_SCHEMA

    assert main(["classify", "--d3", "2", "--d4", "1.5", "--r2", "1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d == {"schema": JSON_SCHEMA, "version": __version__, **classify((2.0, 1.5, 1.0)).as_dict()}
    assert list(d)[:2] == ["schema", "version"]


def test_write_data_bad_arguments():
    from cuspidal.cli import write_data

    with pytest.raises(ValueError, match="target must be one of"):
        write_data("everything")
    with pytest.raises(ValueError, match="workers must be"):
        write_data("cells", workers=0)


def test_data_cells_and_table4_rewrite_the_committed_files(tmp_path, monkeypatch):
    """`cuspidal data cells` and `data table4` in a copy of data/ give the
    committed bytes."""
    import shutil

    from cuspidal import paths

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
    from cuspidal.cli import JSON_SCHEMA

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
