import json
import subprocess
import sys

import pytest

from cuspidal.cli import main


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
        ([], "required"),
    ],
)
def test_cli_bad_arguments_one_line_exit_2(args, needle):
    proc = subprocess.run(
        [sys.executable, "-m", "cuspidal", *args], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0]
    assert "Traceback" not in proc.stderr
