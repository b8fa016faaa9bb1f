"""The warm nbval stamp of the root conftest.py: every input changes the digest, build products do not."""

from __future__ import annotations

import importlib.util
import types
from pathlib import Path

import pytest


@pytest.fixture
def stamp_module(tmp_path, monkeypatch):
    """The root conftest.py loaded as a plain module, its ROOT a small tree in tmp_path."""
    spec = importlib.util.spec_from_file_location("root_conftest", Path(__file__).parents[1] / "conftest.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    for name, text in {"src/cuspidal/a.py": "x = 1\n", "data/t.csv": "a,b\n", "book/01.ipynb": "{}",
                       "book/02.ipynb": "{}", "book/sanitize.cfg": "[x]\n", "book/_ext/e.py": "",
                       "requirements.txt": "numpy==1\n", "pyproject.toml": "", "conftest.py": ""}.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    monkeypatch.setattr(mod, "ROOT", tmp_path)
    return mod


def _digest(mod, nb="01.ipynb", **options):
    opts = {"nbval": True, "nbval_lax": False, "nbval_current_env": True,
            "nbval_sanitize_with": str(mod.ROOT / "book/sanitize.cfg"), "sanitize_with": None,
            "nbval_skip_unchanged": True, **options}
    h = mod._common_digest(types.SimpleNamespace(option=types.SimpleNamespace(**opts)))
    mod._add_file(h, mod.ROOT / "book" / nb)
    return h.hexdigest()


@pytest.mark.parametrize("name", ["src/cuspidal/a.py", "data/t.csv", "book/01.ipynb", "book/sanitize.cfg",
                                  "book/_ext/e.py", "requirements.txt", "pyproject.toml", "conftest.py",
                                  "src/cuspidal/new.py", "data/new.json"])
def test_each_input_changes_the_digest(stamp_module, name):
    before = _digest(stamp_module)
    assert _digest(stamp_module) == before  # deterministic
    path = stamp_module.ROOT / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text((path.read_text() if path.exists() else "") + " ")
    assert _digest(stamp_module) != before


def test_options_environment_and_other_notebooks(stamp_module, monkeypatch):
    before = _digest(stamp_module)
    assert _digest(stamp_module, nbval_current_env=False) != before
    assert _digest(stamp_module, nbval_cell_timeout=5.0) != before
    assert _digest(stamp_module, nbval_skip_unchanged=False) == before  # the switch itself is no input
    with monkeypatch.context() as env:
        env.setenv("PYTHONHASHSEED", "12345")
        assert _digest(stamp_module) != before
    assert _digest(stamp_module) == before
    # another notebook's bytes are not an input of this one
    (stamp_module.ROOT / "book/02.ipynb").write_text('{"cells": []}')
    assert _digest(stamp_module) == before
    assert _digest(stamp_module, nb="02.ipynb") != before


def test_build_products_are_not_inputs(stamp_module):
    before = _digest(stamp_module)
    for name in ("book/figures/f.png", "book/_static_vendor/x.js", "src/cuspidal/__pycache__/a.pyc",
                 "book/.ipynb_checkpoints/01.ipynb", "src/cuspidal.egg-info/PKG-INFO"):
        path = stamp_module.ROOT / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("built")
    assert _digest(stamp_module) == before


def test_ci_refuses_the_skip(stamp_module, monkeypatch):
    for value, ci in (("true", True), ("1", True), ("TRUE", True), ("", False), ("false", False)):
        monkeypatch.setenv("CI", value)
        assert stamp_module._ci() is ci
