"""The lazy faces (:mod:`cuspidal.base.lazy`): cheap to import, same names."""

from __future__ import annotations

import subprocess
import sys

import pytest

import cuspidal
from cuspidal.base.lazy import attach
from cuspidal.model import kinematics

HEAVY = ("sympy", "scipy", "matplotlib", "flint", "mpmath", "pandas")


def test_import_cuspidal_loads_no_heavy_library():
    """``import cuspidal`` (and the faces of ``cad``, ``criteria``, ``plotting``)
    loads none of the heavy libraries; in a fresh interpreter, since this one
    has them already."""
    code = (
        "import sys, cuspidal, cuspidal.cad, cuspidal.criteria, cuspidal.plotting, cuspidal.explorer;"
        f"print(sorted(m for m in {HEAVY!r} if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_names_are_the_modules_objects():
    assert cuspidal.fk is kinematics.fk
    assert cuspidal.Manipulator is kinematics.Manipulator
    assert "classify" in dir(cuspidal)
    assert cuspidal.__version__.count(".") >= 1


def test_submodules_on_access():
    """After ``import cuspidal``, ``cuspidal.cad.roots`` is the submodule."""
    assert cuspidal.cad.roots.__name__ == "cuspidal.cad.roots"


def test_unknown_name_raises_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        cuspidal.no_such_name  # noqa: B018
    assert not hasattr(cuspidal, "no_such_name")


def test_a_name_given_twice_is_refused():
    with pytest.raises(ValueError, match="'fk' is given by"):
        attach("cuspidal", {".model.kinematics": ("fk",), ".model.dh": ("fk",)})
