"""The singular set of the offset family ``r3 != 0`` (a model of
:mod:`cuspidal.singular.singularities`).

The curves are the arcs of :func:`cuspidal.singular.offset_arcs.singular_arcs`
(factor ``'arc'``) and, on the degenerate family ``d4^2 = d3^2 + r2^2``, the
singular line ``theta3 = const`` (factor ``'line'``).  The points where the
singular set is not smooth (``det J`` and its gradient vanish) are the folds
of multiplicity >= 2 (an arc touching ``|g| = 1``, ``psi = 0`` or ``pi``) and
the points where the singular line meets the arcs
(:func:`cuspidal.singular.offset.non_smooth_points`).  No line of the torus
maps to a single point of the section.
"""
from __future__ import annotations

import numpy as np

from cuspidal.model import offset_chart
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular import offset, offset_arcs
from cuspidal.singular.offset import non_smooth_points
from cuspidal.singular.torus_curves import SingularCurve

__all__ = ["curves", "images", "point_images", "non_smooth_points", "is_generic"]


def _line_polyline(m: Manipulator, theta3: float, n: int) -> np.ndarray:
    """The singular line ``theta3 = const`` as a closed polyline (``theta2`` once round)."""
    psi = np.linspace(-np.pi, np.pi, n)
    return np.column_stack([psi + offset_chart.arm_angle(m, theta3), np.full(n, theta3)])


def curves(m: Manipulator, n: int) -> list[SingularCurve]:
    """One curve per arc (``n`` points for odd ``n``: ``(n + 1) // 2`` per half),
    then the singular line, if any."""
    half = (n + 1) // 2
    out = [SingularCurve("arc", k, offset.arc_polyline(m, arc, half))
           for k, arc in enumerate(offset_arcs.singular_arcs(m))]
    out += [SingularCurve("line", k, _line_polyline(m, a, n))
            for k, a in enumerate(offset_arcs.singular_line(m))]
    return out


def images(m: Manipulator, n: int) -> list[np.ndarray]:
    """The image in the section of each curve of :func:`curves`."""
    half = (n + 1) // 2
    out = [offset.arc_image(m, arc, half) for arc in offset_arcs.singular_arcs(m)]
    for a in offset_arcs.singular_line(m):
        th = _line_polyline(m, a, n)
        p = m.fk(np.column_stack([np.zeros(n), th]))
        out.append(np.column_stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]]))
    return out


def point_images(m: Manipulator) -> np.ndarray:
    """None: no line of the torus maps to a single point with an offset."""
    del m
    return np.empty((0, 2))


def is_generic(m: Manipulator) -> bool:
    """No point of :func:`non_smooth_points`."""
    return len(non_smooth_points(m)) == 0
