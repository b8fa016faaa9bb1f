"""Symbolic derivations of Section 3 of Baili, Wenger & Chablat (2003).

Everything here is *derived* with sympy from the modified Denavit--Hartenberg
transforms; the formulas printed in the paper enter the project only through
``data/paper_formulas.json`` and are only ever compared against the results
of this module (see the Problem-formulation chapter).

Conventions
-----------
Modified DH (Khalil--Kleinfinger): ``T_i = Rx(alpha_i) Tx(d_i) Rz(theta_i)
Tz(r_i)`` with ``alpha1 = 0, d1 = r1 = 0``; ``alpha2 = -pi/2, d2 = 1, r2``;
``alpha3 = +pi/2, d3, r3 = 0``; the end point is ``(d4, 0, 0)`` in frame 3.
``R = x**2 + y**2 + z**2``, ``Z = z**2``, ``L = d3**2 + d4**2 + r2**2`` and
``t = tan(theta3 / 2)``.

The offset ``r3`` (the paper's future work, issue 14) has its own functions,
suffixed ``_r3`` (``forward_kinematics_r3``, ``det_jacobian_r3``,
``ik_relation_r3``, ``quartic_r3``, ``cusp_polynomial_r3``,
``cusp_admissibility_r3``, ``symmetries_r3``); the symbol is ``SYM.r3`` and
the functions of the paper's family above are unchanged.

The derivations live in :mod:`cuspidal.symbolic_family` (the symbols and
the paper's family) and :mod:`cuspidal.symbolic_offset` (the offset
``r3``); this module gathers them under one name.

All public functions are pure and cached (:func:`functools.lru_cache`); each
returns sympy objects that must not be mutated (sympy objects are immutable).
"""
from __future__ import annotations

from .symbolic_family import (
    SYM,
    DerivationError,
    critical_curve_R_Z,
    cusp_sextic,
    det_jacobian,
    forward_kinematics,
    ik_m_coefficients,
    ik_relation,
    mdh_transform_sym,
    quartic,
    trig_to_poly,
)
from .symbolic_family import _check as _check  # the tests call symbolic._check
from .symbolic_offset import (
    cusp_admissibility_r3,
    cusp_polynomial_r3,
    det_jacobian_r3,
    forward_kinematics_r3,
    ik_relation_r3,
    quartic_r3,
    symmetries_r3,
)

__all__ = [
    "SYM",
    "DerivationError",
    "mdh_transform_sym",
    "forward_kinematics",
    "det_jacobian",
    "ik_relation",
    "ik_m_coefficients",
    "quartic",
    "cusp_sextic",
    "critical_curve_R_Z",
    "trig_to_poly",
    "forward_kinematics_r3",
    "det_jacobian_r3",
    "ik_relation_r3",
    "quartic_r3",
    "cusp_polynomial_r3",
    "cusp_admissibility_r3",
    "symmetries_r3",
]
