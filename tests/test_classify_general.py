"""classify for a general 3R (cuspidal.classification.classify_general): on the inputs of the
paper's family and of the offset it must give the classification of the existing models; on
general designs its parts are checked by the tests of their modules (test_general_*)."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cuspidal import Manipulator, classify
from cuspidal.classification.classify_general import classify_general
from cuspidal.classification.result import UnresolvedError
from cuspidal.model.choice import ModelNotAvailable

from .test_general_set import ORTHOGONAL, quick_then_slow, random_general

FIELDS = ("n_cusps", "n_nodes", "n_aspects", "n_aspects_merged", "generic", "n_ik_max", "homotopy",
          "void", "n_regions", "region_counts", "cuspidal")


@pytest.mark.parametrize("m", quick_then_slow([m for m in ORTHOGONAL if m.d3 != m.d4], 7))
def test_agrees_with_the_existing_models(m):
    old = classify(m)
    if old.surfaces_on or not old.generic:
        pytest.skip("on a separating surface or non-generic: conventions of the family differ")
    new = classify_general(m)
    assert {f: getattr(new, f) for f in FIELDS} == {f: getattr(old, f) for f in FIELDS}


@pytest.mark.parametrize("m", quick_then_slow(random_general(np.random.default_rng(5), 6), 2))
def test_a_general_classification_is_complete_and_consistent(m):
    c = classify(m)
    assert c.general and (c.alpha2, c.alpha3, c.r4) == (m.alpha2, m.alpha3, m.r4)
    assert c.cuspidal == (c.n_cusps > 0) and c.n_ik_max in (2, 4)
    assert (c.homotopy is not None) == (c.generic and c.n_ik_max == 4)
    assert c.surfaces_on == () and c.sides is None  # no catalogue of surfaces for a general 3R
    d = json.loads(c.to_json())
    assert list(d)[:8] == ["d3", "d4", "r2", "r3", "alpha2", "alpha3", "r4", "n_cusps"]
    assert f"alpha2 = {m.alpha2:g}" in str(c)


def test_the_paper_family_keeps_its_json_and_text():
    c = classify(Manipulator(2, 1.5, 1))
    assert not c.general and "alpha2" not in c.as_dict() and "alpha2" not in str(c)


def test_degenerate_designs_raise_clear_errors():
    with pytest.raises(ModelNotAvailable, match="sin"):
        classify(Manipulator(1.0, 1.5, 0.5, alpha2=0.0, alpha3=1.0))
    with pytest.raises(ModelNotAvailable, match="elbow lines"):  # their images are curves
        classify(Manipulator(1.0, 1.5, 0.5, alpha3=0.0))
    with pytest.raises(ValueError, match="r2"):
        classify(Manipulator(1.0, 1.5, 1e6, alpha2=1.0, alpha3=math.pi / 3))
    assert issubclass(UnresolvedError, RuntimeError)
