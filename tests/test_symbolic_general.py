"""The sympy derivation of the IK quartic of any 3R (cuspidal.model.symbolic_general)."""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cuspidal.model import symbolic_general as sg
from cuspidal.model.dh import cos_sin
from cuspidal.model.kinematics import Manipulator
from cuspidal.model.quartic_roots import section_quartic
from cuspidal.model.symbolic_family import SYM


def test_reduce_circles_is_a_normal_form():
    c, s = SYM.c2, SYM.s2
    assert sg.reduce_circles(s**4 - (1 - c**2) ** 2) == 0
    assert sg.reduce_circles(sg.GSYM.sa3**2 + sg.GSYM.ca3**2) == 1


def test_forward_kinematics_against_the_float_dh_product():
    rng = np.random.default_rng(7)
    f = sp.lambdify([SYM.c1, SYM.s1, SYM.c2, SYM.s2, SYM.c3, SYM.s3, sg.GSYM.ca2, sg.GSYM.sa2,
                     sg.GSYM.ca3, sg.GSYM.sa3, sg.GSYM.d3, SYM.d4, sg.GSYM.r2, SYM.r3, sg.GSYM.r4],
                    list(sg.forward_kinematics()), "numpy")
    for _ in range(20):
        a2, a3 = rng.uniform(-np.pi, np.pi, 2)
        m = Manipulator(*rng.uniform(0.1, 2, 2), rng.uniform(-1, 1), rng.uniform(-1, 1), alpha2=a2,
                        alpha3=a3, r4=rng.uniform(-1, 1))
        th = rng.uniform(-np.pi, np.pi, 3)
        cs = [v for t in th for v in (np.cos(t), np.sin(t))]
        got = f(*cs, *cos_sin(a2), *cos_sin(a3), m.d3, m.d4, m.r2, m.r3, m.r4)
        assert_allclose(got, m.fk(th), atol=1e-13)


@pytest.mark.slow
def test_the_derived_quartic_is_checked_and_agrees_with_the_float_one():
    P, co = sg.quartic()  # raises DerivationError if a check of the derivation fails
    syms = [SYM.R, SYM.z, sg.GSYM.ca2, sg.GSYM.sa2, sg.GSYM.ca3, sg.GSYM.sa3, sg.GSYM.d3, SYM.d4,
            sg.GSYM.r2, SYM.r3, sg.GSYM.r4]
    f = sp.lambdify(syms, [co[k] for k in "abcde"], "numpy")
    rng = np.random.default_rng(8)
    for _ in range(20):
        a2, a3 = rng.uniform(-np.pi, np.pi, 2)
        m = Manipulator(*rng.uniform(0.1, 2, 2), rng.uniform(-1, 1), rng.uniform(-1, 1), alpha2=a2,
                        alpha3=a3, r4=rng.uniform(-1, 1))
        R, z = rng.uniform(0, 9), rng.uniform(-3, 3)
        want = section_quartic(m, R, z * z, z)
        got = f(R, z, *cos_sin(a2), *cos_sin(a3), m.d3, m.d4, m.r2, m.r3, m.r4)
        assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.abs(want).max())
