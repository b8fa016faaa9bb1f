"""The node equations, written once, checked side by side in every arithmetic."""
import math

import flint
import mpmath as mp
import numpy as np
from numpy.testing import assert_allclose

from cuspidal import Manipulator
from cuspidal.base.tolerances import NODE_EQUATION_TOL, NODE_TOL
from cuspidal.features.node_equations import (
    double_root_pair,
    node_equation,
    node_spheres,
)
from cuspidal.model.kinematics import quartic_coefficients


def _draws(n=40, seed=11):
    rng = np.random.default_rng(seed)
    return np.exp(rng.uniform(np.log(0.1), np.log(4.0), (n, 3)))


def test_float_arb_and_mpmath_give_the_same_node_heights():
    """The same function in doubles, in arb balls (the ball contains the float
    value's neighbourhood) and at 40 digits of mpmath."""
    old = flint.ctx.prec
    flint.ctx.prec = 200
    try:
        for d3, d4, r2 in _draws():
            for k in range(2):
                R = node_spheres(d3, d4, r2, math.sqrt)[k]
                _, num, den = node_equation(d3, d4, r2, R)
                a3, a4, a2 = (flint.arb(float(v)) for v in (d3, d4, r2))
                Ra = node_spheres(a3, a4, a2, lambda v: v.sqrt())[k]
                _, num_a, den_a = node_equation(a3, a4, a2, Ra)
                with mp.workdps(40):
                    Rm = node_spheres(mp.mpf(d3), mp.mpf(d4), mp.mpf(r2), mp.sqrt)[k]
                    _, num_m, den_m = node_equation(mp.mpf(d3), mp.mpf(d4), mp.mpf(r2), Rm)
                    Zm = float(num_m / den_m)
                Za = num_a / den_a
                assert abs(float(Za.mid()) - Zm) <= 1e-25 * max(1.0, abs(Zm))
                assert_allclose(num / den, Zm, rtol=1e-6, atol=1e-9)
    finally:
        flint.ctx.prec = old


def test_a_found_pair_is_a_pair_of_double_roots_of_the_quartic():
    """Independent route: the quartic (4) at ``(R, Z)``, formed by
    ``quartic_coefficients``, vanishes with its derivative at both roots."""
    found = 0
    for d3, d4, r2 in _draws(200, seed=12):
        m = Manipulator(d3, d4, r2)
        for R in node_spheres(d3, d4, r2, math.sqrt):
            co0, num, den = node_equation(d3, d4, r2, R)
            if R <= 0 or den == 0:
                continue
            Z = num / den
            if not 0 < Z < R:
                continue
            pair = double_root_pair(co0, Z, NODE_TOL, NODE_EQUATION_TOL, math.sqrt)
            if pair is None:
                continue
            found += 1
            co = quartic_coefficients(m, R, Z)
            scale = np.max(np.abs(co))
            for t in pair:
                assert abs(np.polyval(co, t)) <= 1e-8 * scale * (1 + t * t) ** 2
                assert abs(np.polyval(np.polyder(co), t)) <= 1e-7 * scale * (1 + abs(t)) ** 3
            assert abs(pair[0] - pair[1]) > 1e-6
    assert found >= 10
