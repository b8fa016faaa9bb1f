"""The manipulator itself in 3-D (paper, Figure 3): links, joint axes, frames.

Modified Denavit--Hartenberg (Khalil--Kleinfinger) frames, as in the
paper: ``T_i = Rx(alpha_i) Tx(d_i) Rz(theta_i) Tz(r_i)`` with
``alpha_1 = 0, d_1 = 0, r_1 = 0``; ``alpha_2 = -90 deg, d_2 = 1, r_2``;
``alpha_3 = +90 deg, d_3, r_3 = 0``; the end point at ``(d_4, 0, 0)`` in
frame 3 (:func:`cuspidal.model.dh.mdh_transform`).
"""
from __future__ import annotations

import math
from typing import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from cuspidal.model.dh import mdh_transform
from cuspidal.model.kinematics import Manipulator, check_manipulator, fk

from .style import COLUMN_WIDTH

__all__ = ["DEFAULT_POSE", "link_frames", "plot_architecture"]

#: The pose of :func:`plot_architecture` (radians): every link and axis visible.
DEFAULT_POSE = (0.0, -math.pi / 3, math.pi / 2)

_LINK = dict(color="0.15", lw=4.0, solid_capstyle="round", zorder=5)
_AXIS = dict(color="0.45", lw=1.0, ls=(0, (6, 3)), zorder=1)
_JOINT = dict(color="0.72", lw=11.0, solid_capstyle="butt", zorder=4)
_X, _Z = "C3", "C0"  # colours of the x and z axes of the frames


def link_frames(m: Manipulator, theta: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """The frames 1, 2, 3 and the end point of ``m`` at the joint angles ``theta``.

    Returns
    -------
    (ndarray, ndarray)
        The three homogeneous transforms ``0T1, 0T2, 0T3``, shape (3, 4, 4),
        and the end point, shape (3,) (equal to :func:`cuspidal.model.kinematics.fk`).
    """
    check_manipulator(m)
    t1, t2, t3 = (float(v) for v in theta)
    T1 = mdh_transform(0.0, 0.0, t1, 0.0)
    T2 = T1 @ mdh_transform(-math.pi / 2, 1.0, t2, m.r2)
    T3 = T2 @ mdh_transform(math.pi / 2, m.d3, t3, 0.0)
    end = (T3 @ np.array([m.d4, 0.0, 0.0, 1.0]))[:3]
    return np.stack([T1, T2, T3]), end


def _label(ax, p, text, offset=(0.0, 0.0, 0.0), **kw):
    q = np.asarray(p, dtype=float) + np.asarray(offset, dtype=float)
    ax.text(*q, text, fontsize=kw.pop("fontsize", 11), ha="center", va="center", **kw)


def plot_architecture(m: Manipulator, theta: Sequence[float] = DEFAULT_POSE, ax=None) -> Figure:
    """Draw ``m`` (paper, Figure 3): three links, joint axes, frames, parameters.

    The links are the common normals and offsets of the modified DH
    convention, from the base: ``d2`` (along ``x1``, from ``z1`` to
    ``z2``), ``r2`` (along ``z2``), ``d3`` (along ``x2``, from ``z2`` to
    ``z3``), ``d4`` (along ``x3``, to the end point ``P``).  Joint axes ``z1, z2, z3`` are dashed,
    the ``x`` (red) and ``z`` (blue) axes of frames 1-3 drawn at their
    origins, the joints drawn as cylinders on their axes, each length written once
    on its link and each twist ``alpha2, alpha3`` once, away from the ``z``
    labels (``alpha2`` past the foot of ``d2``, ``alpha3`` below joint 3).

    Parameters
    ----------
    m : Manipulator
    theta : sequence of 3 floats
        Joint angles (radians); default :data:`DEFAULT_POSE`.
    ax : mpl_toolkits.mplot3d.Axes3D, optional

    Returns
    -------
    matplotlib Figure
    """
    frames, end = link_frames(m, theta)
    if not np.allclose(end, fk(m, np.asarray(theta, dtype=float))):
        raise RuntimeError("the DH frames disagree with the forward kinematics (2)")
    if ax is None:
        fig = plt.figure(figsize=(COLUMN_WIDTH, 4.8))
        ax = fig.add_subplot(projection="3d")
    else:
        fig = ax.figure
    T1, T2, T3 = frames
    o1, o2, o3 = T1[:3, 3], T2[:3, 3], T3[:3, 3]
    x1, z1 = T1[:3, 0], T1[:3, 2]
    x2, z2 = T2[:3, 0], T2[:3, 2]
    x3, z3 = T3[:3, 0], T3[:3, 2]
    foot = o1 + 1.0 * x1  # the common normal d2 = 1 of z1 and z2, along x1
    pts = np.array([o1, foot, o2, o3, end])
    ax.plot(*pts.T, **_LINK)
    ax.plot(*pts[[0, 2, 3, 4]].T, "o", color="0.15", ms=5, zorder=6)
    ax.plot(*end, "o", color="C1", ms=9, mec="k", zorder=7)
    size = 0.35 * max(1.0, m.d3, m.d4, m.r2)
    for o, z in ((o1, z1), (o2, z2), (o3, z3)):  # joint axes
        seg = np.array([o - 1.6 * size * z, o + 1.6 * size * z])
        ax.plot(*seg.T, **_AXIS)
    for o, z in ((o1, z1), (o2, z2), (o3, z3)):  # the joints: cylinders on their axes
        ax.plot(*np.array([o - 0.22 * size * z, o + 0.22 * size * z]).T, **_JOINT)
    for n, (o, x, z) in enumerate(((o1, x1, z1), (o2, x2, z2), (o3, x3, z3)), start=1):
        ax.quiver(*o, *(size * x), color=_X, lw=1.6, arrow_length_ratio=0.25, zorder=8)
        ax.quiver(*o, *(size * z), color=_Z, lw=1.6, arrow_length_ratio=0.25, zorder=8)
        # x_n lies along the next link: its label near the arrow's tip, on the side
        # of +z_n; the link's length on the other side (-z_n), further along
        _label(ax, o + 0.6 * size * x + 0.35 * size * z, f"$x_{n}$", color=_X, fontsize=10)
        _label(ax, o + 1.3 * size * z, f"$z_{n}$", color=_Z, fontsize=10)
    # each length once, on its link; each twist once: alpha2 past the foot of d2
    # (the twist about x1), alpha3 on z3 below its joint (away from the z labels)
    _label(ax, (o1 + foot) / 2, "$d_2$", offset=-0.4 * size * z1)
    _label(ax, (foot + o2) / 2, "$r_2$", offset=-0.35 * size * x1)
    _label(ax, (o2 + o3) / 2, "$d_3$", offset=-0.35 * size * z2)
    _label(ax, (o3 + end) / 2, "$d_4$", offset=-0.35 * size * z3)
    _label(ax, end, "P", offset=0.3 * size * x3, color="C1")
    _label(ax, foot + 0.4 * size * x1 - 0.35 * size * z1, r"$\alpha_2$", fontsize=11, color="0.3")
    _label(ax, o3 - 0.75 * size * z3, r"$\alpha_3$", fontsize=11, color="0.3")
    ax.text2D(0.02, 0.02, "$\\alpha_2=-90^\\circ$: $z_1\\to z_2$ about $x_1$;   "
              "$\\alpha_3=+90^\\circ$: $z_2\\to z_3$ about $x_2$;   dashed: joint axes",
              transform=ax.transAxes, fontsize=9)
    allp = np.vstack([pts, o1 + 1.6 * size * z1, o1 - 1.6 * size * z1,
                      o2 + 1.4 * size * z2, o3 + 1.4 * size * z3])
    lo, hi = allp.min(0), allp.max(0)
    mid, half = (lo + hi) / 2, 0.42 * (hi - lo).max() + 0.1 * size
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=25, azim=-30)
    ax.set_axis_off()
    ax.set_title(f"$d_2=1$, $d_3={m.d3:g}$, $d_4={m.d4:g}$, $r_2={m.r2:g}$, $r_3=0$")
    return fig
