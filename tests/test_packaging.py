"""pyproject.toml, the lock (requirements.txt), environment.yml and the npm
lock must agree on the packages they name."""

from __future__ import annotations

import json
import re
import tomllib

import pytest
import yaml
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.utils import canonicalize_name
from packaging.version import Version

# conda-only tools that are not Python packages of the lock
CONDA_ONLY = {"python", "pip", "nodejs"}


@pytest.fixture(scope="module")
def pyproject(repo_root):
    return tomllib.loads((repo_root / "pyproject.toml").read_text())


@pytest.fixture(scope="module")
def lock(repo_root):
    pins = {}
    for line in (repo_root / "requirements.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        req = Requirement(line)
        spec = list(req.specifier)
        assert len(spec) == 1 and spec[0].operator == "==", f"not pinned: {line}"
        pins[canonicalize_name(req.name)] = Version(spec[0].version)
    return pins


@pytest.fixture(scope="module")
def environment(repo_root):
    return yaml.safe_load((repo_root / "environment.yml").read_text())


def _project_requirements(pyproject):
    proj = pyproject["project"]
    reqs = [Requirement(r) for r in proj["dependencies"]]
    for extra in ("book", "test"):
        reqs += [Requirement(r) for r in proj["optional-dependencies"][extra]]
    return reqs


def test_lock_pins_every_project_requirement(pyproject, lock):
    for req in _project_requirements(pyproject):
        name = canonicalize_name(req.name)
        assert name in lock, f"{req.name} is in pyproject.toml but not in requirements.txt"
        assert req.specifier.contains(lock[name], prereleases=True), (
            f"requirements.txt pins {req.name}=={lock[name]}, outside {req.specifier}")


def test_lock_does_not_pin_the_project_itself(lock):
    assert "cuspidal" not in lock


def test_jupyter_book_is_1x(lock):
    assert lock["jupyter-book"] in SpecifierSet(">=1.0.4,<2")


def test_environment_installs_the_same_lock(environment, pyproject, lock):
    deps = environment["dependencies"]
    conda = [d for d in deps if isinstance(d, str)]
    pip_sections = [d["pip"] for d in deps if isinstance(d, dict) and "pip" in d]
    assert len(pip_sections) == 1, "environment.yml needs exactly one pip: section"
    names = {re.split(r"[=<>!~ ]", c, maxsplit=1)[0].strip() for c in conda}
    python = [c for c in conda if re.split(r"[=<>!~ ]", c, maxsplit=1)[0] == "python"]
    assert python, "environment.yml must pin python"
    version = python[0].split("=", 1)[1].lstrip("=")
    assert SpecifierSet(pyproject["project"]["requires-python"]).contains(version + ".0")
    extra = {canonicalize_name(n) for n in names} - CONDA_ONLY - set(lock)
    assert not extra, f"environment.yml names packages absent from the lock: {extra}"

    pip_lines = pip_sections[0]
    assert "-r requirements.txt" in pip_lines, "environment.yml must install the lock"
    for line in pip_lines:
        if line.startswith("-r"):
            assert line.split(None, 1)[1] == "requirements.txt"
        elif line.startswith("-e"):
            assert line.split(None, 1)[1] == "."
        else:
            req = Requirement(line)
            name = canonicalize_name(req.name)
            assert name in lock, f"environment.yml pip entry {line} not in the lock"
            assert req.specifier.contains(lock[name], prereleases=True), line


def test_npm_lock_matches_package_json(repo_root):
    pkg = json.loads((repo_root / "package.json").read_text())
    lock = json.loads((repo_root / "package-lock.json").read_text())
    wanted = pkg["dependencies"]["mathjax"]
    assert re.fullmatch(r"3\.\d+\.\d+", wanted), "pin an exact mathjax 3.x version"
    assert lock["packages"][""]["dependencies"] == pkg["dependencies"]
    assert lock["packages"]["node_modules/mathjax"]["version"] == wanted


def test_book_config_fails_on_errors_and_stays_offline(repo_root):
    cfg = yaml.safe_load((repo_root / "_config.yml").read_text())
    # outputs from the jupyter-cache that book/_ext/cuspidal_execute.py fills and
    # keys by the library (tests/test_cuspidal_execute.py); never stored outputs
    assert cfg["execute"]["execute_notebooks"] == "cache"
    assert "cache" not in cfg["execute"], "the cache path is set by cuspidal_execute (keyed)"
    assert cfg["sphinx"]["local_extensions"]["cuspidal_execute"] == "book/_ext"
    assert cfg["execute"]["raise_on_error"] is True
    assert cfg["execute"]["allow_errors"] is False
    assert cfg["execute"]["stderr_output"] == "show"
    sphinx = cfg["sphinx"]["config"]
    assert "://" not in sphinx["mathjax_path"], "MathJax must come from the site itself"
    assert sphinx["nb_ipywidgets_js"] == {}, "no require.js/widget bundles from a CDN"
    for pattern in (".venv", "node_modules", "_build"):
        assert pattern in cfg["exclude_patterns"]
    makefile = (repo_root / "Makefile").read_text()
    assert "unexport MPLBACKEND" in makefile
    assert "-W --keep-going" in makefile


def test_pytest_config(pyproject):
    ini = pyproject["tool"]["pytest"]["ini_options"]
    assert ini["testpaths"] == ["tests"]
    assert {".venv", "node_modules", "_build"} <= set(ini["norecursedirs"])
    assert {m.split(":")[0] for m in ini["markers"]} >= {"slow", "browser"}
