"""The worked examples in the library's docstrings are run as tests."""
import doctest
import importlib

import pytest

MODULES = [
    "cuspidal.numerics",
    "cuspidal.validation",
    "cuspidal.kinematics",
    "cuspidal.singularities",
    "cuspidal.offset",
    "cuspidal.offset_ik",
    "cuspidal.offset_features",
    "cuspidal.cusps",
    "cuspidal.ik",
    "cuspidal.nodes",
    "cuspidal.aspects",
    "cuspidal.regions",
    "cuspidal.classify",
    "cuspidal.criteria.closed_forms",
]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    mod = importlib.import_module(name)
    res = doctest.testmod(mod, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.attempted > 0, f"{name} has no examples"
    assert res.failed == 0
