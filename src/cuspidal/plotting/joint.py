"""The joint-space square of one manipulator (paper, Figure 5, left)."""
from __future__ import annotations

import functools

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import ListedColormap
from matplotlib.lines import Line2D
from scipy import ndimage

from cuspidal.base.numerics import UnionFind, wrap
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.family import f1_theta3
from cuspidal.singular.singularities import non_smooth_points

from .style import (
    ASPECT_LABEL_GID,
    ASPECT_PALETTE,
    CROSSING_STYLE,
    CUSP_STYLE,
    F1_COLOUR,
    F2_COLOURS,
    _computed,
    _get_ax,
    _pi_axis,
)


def aspect_grid(m: Manipulator, n: int = 401) -> tuple[np.ndarray, np.ndarray]:
    """Label the aspects of ``m`` on an ``n x n`` cell-centred grid of the torus.

    A cell is given the signs of ``F1`` and ``F2`` (``det J = d4 F1 F2``,
    paper Section 2.1); the aspects are the connected components (4-neighbour,
    so regions touching at a crossing point only stay apart: the strict
    definition) of equal signs, glued across ``theta2 = +-pi`` and across
    ``theta3 = +-pi`` except when ``d3 = d4`` (then ``theta3 = pi`` is the double
    line ``F1 = 0``, across which ``F1`` keeps its sign).

    Parameters
    ----------
    m : Manipulator
    n : int
        Grid size.

    Returns
    -------
    labels : ndarray of int, shape (n, n)
        ``labels[i, j]`` is the aspect of ``(theta2, theta3) = (t[j], t[i])``;
        the number of distinct values is the number of strict aspects.
    t : ndarray, shape (n,)
        Cell centres in ``(-pi, pi)``.
    """
    n = int(n)
    t = -np.pi + (np.arange(n) + 0.5) * (2.0 * np.pi / n)
    t2, t3 = np.meshgrid(t, t)
    c3, s3 = np.cos(t3), np.sin(t3)
    if m.r3 != 0.0:  # no factor F1 with an offset: the sign of det J itself
        key = np.sign(m.det_jacobian(t2, t3)) + 1
    else:
        f1 = m.d3 + m.d4 * c3
        f2 = s3 + np.cos(t2) * (m.d3 * s3 - m.r2 * c3)
        key = (np.sign(f1) + 1) * 3 + (np.sign(f2) + 1)
    labels = np.zeros((n, n), dtype=int)
    count = 0
    for k in np.unique(key):
        lab, nk = ndimage.label(key == k)
        labels[lab > 0] = lab[lab > 0] + count
        count += nk
    uf = UnionFind()

    def glue(a_row, b_row, same):
        for a, b in zip(a_row[same], b_row[same]):
            uf.union(int(b), int(a))  # the root of b stays a root

    glue(labels[:, 0], labels[:, -1], key[:, 0] == key[:, -1])
    double_line_at_pi = (m.r3 == 0.0 and len(f1_theta3(m)) > 0
                         and np.any(np.isclose(np.abs(f1_theta3(m)), np.pi)))
    if not double_line_at_pi:
        glue(labels[0, :], labels[-1, :], key[0, :] == key[-1, :])
    roots = np.array([uf.find(x) for x in range(count + 1)])
    _, labels = np.unique(roots[labels], return_inverse=True)
    return labels.reshape(n, n), t


#: Half-width and half-height (radians) of the space kept free around a marker
#: (cusp configuration, crossing) when an aspect label is placed.
_LABEL_CLEARANCE = (0.5, 0.25)
#: Aspect labels are drawn at most this far from theta3 = 0 (inside the square).
_LABEL_Y_MAX = 0.93 * np.pi


def _marker_points(m: Manipulator) -> np.ndarray:
    """The cusp configurations and crossing points of ``m`` (wrapped), shape (n, 2)."""
    pts = [np.atleast_2d(non_smooth_points(m)).reshape(-1, 2)]
    cp = _computed(m, "cusps")
    if len(cp):
        pts.append(np.asarray(cp.theta)[:, 1:].reshape(-1, 2))
    return wrap(np.concatenate(pts))


@functools.lru_cache(maxsize=32)
def _aspect_layout(m: Manipulator, n_grid: int) -> tuple[np.ndarray, list, dict, dict]:
    """The strict aspects of ``m`` on the grid (:func:`aspect_grid`, read-only), their
    order (``A1, A2, ...`` from left to right), centres and label places: computed
    once per manipulator (a figure and an overview of the same manipulator share them)."""
    labels, t = aspect_grid(m, n_grid)
    values = np.unique(labels)
    # one light colour per aspect, numbered A1, A2, ... from left to right
    centre, place = {}, {}
    step = max(1, len(t) // 150)           # label placement needs no fine grid
    tc = t[::step]
    markers = _marker_points(m)
    for v in values:
        mask = labels[::step, ::step] == v
        if not mask.any():
            mask = labels == v
            tc = t
        # periodic: the distance to the border of the aspect on the torus
        depth = ndimage.distance_transform_edt(np.tile(mask, (3, 3)))
        depth = depth[len(tc):2 * len(tc), len(tc):2 * len(tc)]
        # keep the label off the sides of the square where possible
        inner_x = np.broadcast_to(np.abs(tc)[None, :] <= 0.8 * np.pi, mask.shape)
        inner = inner_x & (np.abs(tc)[:, None] <= 0.9 * np.pi)
        free = np.ones(mask.shape, dtype=bool)
        # keep the label, where it is drawn (theta3 clipped to +-0.93 pi), clear of the
        # markers as drawn (a marker on a side of the square is also on the opposite side)
        shown = np.clip(tc, -_LABEL_Y_MAX, _LABEL_Y_MAX)
        for mx, my in markers:
            for sx in (-2 * np.pi, 0.0, 2 * np.pi):
                for sy in (-2 * np.pi, 0.0, 2 * np.pi):
                    dx = np.abs(tc[None, :] - mx - sx) / _LABEL_CLEARANCE[0]
                    dy = np.abs(shown[:, None] - my - sy) / _LABEL_CLEARANCE[1]
                    free &= (dx > 1) | (dy > 1)
        # the aspect's centre (which numbers the aspects) as before; the label at the
        # deepest point clear of the markers, inside the square, if there is one
        for keep in (inner, inner_x):
            if np.any(mask & keep):
                depth_c = np.where(keep, depth, 0.0)
                break
        else:
            depth_c = depth
        i, j = np.unravel_index(np.argmax(depth_c), mask.shape)
        centre[v] = (tc[j], tc[i])
        in_square = np.broadcast_to(np.abs(tc)[None, :] <= np.pi - 0.4, mask.shape)
        place[v] = centre[v]
        deep = depth >= 3  # grid steps from the border of the aspect
        for keep in (inner & free & deep, inner_x & free & deep, in_square & free & deep):
            if np.any(mask & keep):
                i, j = np.unravel_index(np.argmax(np.where(keep, depth, 0.0)), mask.shape)
                place[v] = (tc[j], tc[i])
                break
        tc = t[::step]
    order = sorted(values, key=lambda v: (round(centre[v][0], 1), centre[v][1]))
    labels.setflags(write=False)
    return labels, order, centre, place


def _shade_aspects(m: Manipulator, ax, n_grid: int, label_aspects: bool) -> None:
    """Shade the strict aspects (:func:`aspect_grid`), one light colour each,
    labelled ``A1, A2, ...`` with the sign of ``det J``, away from the markers
    (cusp configurations, crossings) where the aspect leaves room."""
    labels, order, centre, place = _aspect_layout(m, int(n_grid))
    index = np.zeros(labels.max() + 1, dtype=int)
    for k, v in enumerate(order):
        index[v] = k
    colours = [ASPECT_PALETTE[k % len(ASPECT_PALETTE)] for k in range(len(order))]
    ax.imshow(index[labels], origin="lower", extent=(-np.pi, np.pi, -np.pi, np.pi),
              cmap=ListedColormap(colours), vmin=-0.5, vmax=len(order) - 0.5,
              interpolation="nearest", aspect="auto", zorder=0)
    for k, v in enumerate(order if label_aspects else []):
        sign = "+" if m.det_jacobian(*centre[v]) > 0 else "\u2212"
        x, y = place[v]
        ax.text(x, float(np.clip(y, -_LABEL_Y_MAX, _LABEL_Y_MAX)), f"A{k + 1} ({sign})",
                ha="center", va="center", fontsize=8,
                color="0.2", zorder=4, clip_on=True, gid=ASPECT_LABEL_GID,
                bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="0.7", alpha=0.85))


def _draw_singular_curves(m: Manipulator, ax, handles: list) -> None:
    """The F2 curves solid (one colour per branch) and the F1 lines dashed."""
    seen = set()
    for curve in _computed(m, "singular"):
        if curve.factor == "F1":
            style = dict(color=F1_COLOUR, linestyle="--", linewidth=1.8)
            label = "F\u2081 = 0"
        else:
            style = dict(color=F2_COLOURS[curve.branch % 2], linestyle="-", linewidth=1.8)
            label = f"F\u2082 = 0 (branch {curve.branch})"
        for seg in curve.segments():
            ax.plot(seg[:, 0], seg[:, 1], zorder=3, **style)
        if label not in seen:
            seen.add(label)
            handles.append(Line2D([], [], label=label, **style))


def plot_joint_space(m: Manipulator, ax: Axes | None = None, *, shade_aspects: bool = True,
                     mark_crossings: bool = True, mark_cusps: bool = True, legend: bool = True,
                     label_aspects: bool = True, n_grid: int = 401) -> Axes:
    """Draw the singular curves of ``m`` in the square ``(theta2, theta3)``.

    The torus ``(theta2, theta3)`` is cut along its generators (paper,
    Section 2.1, Figure 5 left panels): the ``F2 = 0`` curves are drawn solid
    (one colour per branch), the ``F1 = 0`` lines ``d3 + d4 cos theta3 = 0``
    dashed.  With ``det J = d4 F1 F2`` (paper, Section 2.1) the background is
    shaded, one light colour per strict aspect (:func:`aspect_grid`, whose
    count equals ``cuspidal.aspects(m).n_aspects``), each labelled ``A1, A2,
    ...`` with the sign of ``det J`` in it.  Crossing points of singular curves (non-generic manipulators,
    Section 2.3) are marked by squares and the configurations of the cusp
    points (:func:`cuspidal.cusp_points`) by stars.

    Parameters
    ----------
    m : Manipulator
    ax : matplotlib Axes, optional
        Created when omitted.
    shade_aspects, mark_crossings, mark_cusps, legend, label_aspects : bool
        Switch each layer on or off.
    n_grid : int
        Grid size of the aspect background.

    Returns
    -------
    matplotlib Axes
    """
    ax = _get_ax(ax)
    handles = []
    if shade_aspects:
        _shade_aspects(m, ax, n_grid, label_aspects)
    _draw_singular_curves(m, ax, handles)
    if mark_crossings:
        cross = np.atleast_2d(non_smooth_points(m))
        if cross.size:
            c = wrap(cross)
            # a crossing on the side theta = -pi is also on the opposite side
            c = np.concatenate([c] + [c[np.isclose(c[:, j], -np.pi)] + 2 * np.pi * np.eye(2)[j]
                                      for j in (0, 1)])
            ax.plot(c[:, 0], c[:, 1], clip_on=False, **CROSSING_STYLE)
            handles.append(Line2D([], [], label="crossing (non-generic)", **CROSSING_STYLE))
    if mark_cusps:
        cp = _computed(m, "cusps")
        if len(cp):
            th = wrap(cp.theta[:, 1:])
            ax.plot(th[:, 0], th[:, 1], clip_on=False, **CUSP_STYLE)
            handles.append(Line2D([], [], label="cusp configuration", **CUSP_STYLE))
    ax.set_xlim(-np.pi, np.pi)
    ax.set_ylim(-np.pi, np.pi)
    ax.set_aspect("equal")
    _pi_axis(ax.xaxis)
    _pi_axis(ax.yaxis)
    ax.set_xlabel(r"$\theta_2$")
    ax.set_ylabel(r"$\theta_3$")
    if legend:
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.2),
                  ncol=2, frameon=False, handlelength=1.8)
    return ax
