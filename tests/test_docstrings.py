"""The worked examples in the library's docstrings run and print what they say.

Every module of the package is imported and its doctests (numpydoc
``Examples`` sections) are run; a docstring example whose printed value no
longer matches the code fails here.
"""
from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import cuspidal

MODULES = sorted(m.name for m in pkgutil.walk_packages(cuspidal.__path__, "cuspidal.")
                 if not m.name.endswith("__main__"))


#: modules whose docstrings must carry worked examples (formerly tests/test_doctests.py,
#: which ran the same doctests a second time)
WITH_EXAMPLES = {
    "cuspidal.base.numerics", "cuspidal.base.validation", "cuspidal.model.kinematics",
    "cuspidal.singular.singularities", "cuspidal.singular.offset", "cuspidal.model.offset_ik",
    "cuspidal.features.offset_features", "cuspidal.features.cusps", "cuspidal.model.ik",
    "cuspidal.features.nodes", "cuspidal.features.aspects", "cuspidal.workspace.regions",
    "cuspidal.classification.classify",
    "cuspidal.criteria.closed_forms", "cuspidal.singular.torus_curves",
}


def test_modules_found():
    # the walk sees the whole package, sub-packages included
    assert "cuspidal.model.kinematics" in MODULES and "cuspidal.cad.locate" in MODULES
    assert WITH_EXAMPLES <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in finder.find(module, name, globs=dict(vars(module))):
        runner.run(test)
    result = runner.summarize(verbose=False)
    if name in WITH_EXAMPLES:
        assert result.attempted > 0, f"{name} has no examples"
    assert result.failed == 0, f"{result.failed} of {result.attempted} docstring examples of {name} failed"
