"""The workspace section of one manipulator (paper, Figure 5, right) and the
side-by-side figure.
"""
from __future__ import annotations

import functools

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter, MaxNLocator

from cuspidal.base.tolerances import INSET_COST_TOL, TICK_ZERO_TOL, TINY
from cuspidal.model.ik import n_ik
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import f1_points
from cuspidal.workspace.region_sweep import Region

from .joint import plot_joint_space
from .style import (
    COLUMN_WIDTH,
    CUSP_STYLE,
    F1_POINT_STYLE,
    F2_COLOURS,
    NODE_STYLE,
    REGION_LABEL_GID,
    _computed,
    _get_ax,
)


def region_extent(m: Manipulator, region: Region, span: float, n: int = 4001) -> tuple[float, float, float, float]:
    """Box ``(rho0, rho1, z0, z1)`` of one region along the lines through its sample.

    The region's number of IK solutions (:func:`cuspidal.n_ik`) is followed
    from ``region.sample`` along the horizontal and the vertical line through
    it, over ``+-span``, until it changes (a critical curve is crossed).  For
    the unbounded region the box is infinite.

    Parameters
    ----------
    m : Manipulator
    region : Region
        A region of :func:`cuspidal.workspace_regions`.
    span : float
        Half-length of the lines searched.
    n : int
        Samples per line.
    """
    rho, z = (float(v) for v in region.sample)
    if not region.bounded:
        return (-np.inf, np.inf, -np.inf, np.inf)
    out = []
    for axis in (0, 1):
        s = np.linspace(-span, span, int(n))
        pr = np.maximum(rho + s, 0.0) if axis == 0 else np.full_like(s, rho)
        pz = z + s if axis == 1 else np.full_like(s, z)
        same = n_ik(m, pr, pz) == region.n_ik
        i0 = len(s) // 2
        lo = i0
        while lo > 0 and same[lo - 1]:
            lo -= 1
        hi = i0
        while hi < len(s) - 1 and same[hi + 1]:
            hi += 1
        c = rho if axis == 0 else z
        out += [c + s[lo], c + s[hi]]
    return tuple(out)


def auto_inset(m: Manipulator, frac: float = 0.12) -> tuple[float, float, float, float] | None:
    """A zoom box ``(rho0, rho1, z0, z1)`` around features too small to see.

    Features are the bounded regions whose extent (:func:`region_extent`) is
    below ``frac`` times the size of the section in both directions (for a
    region that does not meet ``z = 0``, its copy ``z > 0`` only: the other is
    its mirror), with the cusps, nodes and ``F1`` points next to them; or,
    when no region is that small, the cusps and nodes if their cluster is.
    Returns None when every feature is large enough.

    Parameters
    ----------
    m : Manipulator
    frac : float
        Size threshold, as a fraction of the section's size.
    """
    return _auto_inset(m, float(frac))


@functools.lru_cache(maxsize=32)
def _auto_inset(m: Manipulator, frac: float) -> tuple[float, float, float, float] | None:
    """:func:`auto_inset`, computed once per manipulator (a figure and an overview share it)."""
    pts = np.concatenate(_computed(m, "curves"))
    size = float(max(np.ptp(pts[:, 0]), np.ptp(pts[:, 1])))
    boxes = []
    for reg in _computed(m, "regions").regions:
        if not reg.bounded:
            continue
        b = region_extent(m, reg, span=size)
        if max(b[1] - b[0], b[3] - b[2]) < frac * size:
            boxes.append(b)
    special = [p.points for p in (_computed(m, "cusps"), _computed(m, "nodes")) if len(p)]
    if boxes:
        b = np.array(boxes)
        r0, r1, z0, z1 = b[:, 0].min(), b[:, 1].max(), b[:, 2].min(), b[:, 3].max()
        special.append(f1_points(m))
        sp = np.concatenate(special)
        tol = 0.5 * frac * size
        near = ((sp[:, 0] > r0 - tol) & (sp[:, 0] < r1 + tol)
                & (sp[:, 1] > z0 - tol) & (sp[:, 1] < z1 + tol))
        sp = np.concatenate([sp[near], [[r0, z0], [r1, z1]]])
    elif special:
        sp = np.concatenate(special)
        if max(np.ptp(sp[:, 0]), np.ptp(sp[:, 1])) >= frac * size:
            return None
    else:
        return None
    r0, r1, z0, z1 = sp[:, 0].min(), sp[:, 0].max(), sp[:, 1].min(), sp[:, 1].max()
    w, h = r1 - r0, z1 - z0
    big = max(w, h)
    w, h = max(w, big / 2), max(h, big / 2)
    cr, cz = 0.5 * (r0 + r1), 0.5 * (z0 + z1)
    pad = 0.65
    return (cr - pad * w, cr + pad * w, cz - pad * h, cz + pad * h)


#: Candidate inset positions (axes fraction) tried by ``inset_bounds='auto'``.
INSET_CANDIDATES = (
    (0.6, 0.6, 0.38, 0.38), (0.6, 0.02, 0.38, 0.38), (0.02, 0.02, 0.38, 0.38),
    (0.02, 0.52, 0.38, 0.38), (0.6, 0.31, 0.38, 0.38), (0.02, 0.31, 0.38, 0.38),
)


def _choose_inset_bounds(pts, limits, box):
    """The candidate inset position that hides the fewest curve points and the box."""
    x0, x1, y0, y1 = limits
    u = (pts[:, 0] - x0) / (x1 - x0)
    v = (pts[:, 1] - y0) / (y1 - y0)
    bu = (np.array(box[:2]) - x0) / (x1 - x0)
    bv = (np.array(box[2:]) - y0) / (y1 - y0)
    best, best_cost = None, np.inf
    for c in INSET_CANDIDATES:
        inside = (u > c[0]) & (u < c[0] + c[2]) & (v > c[1]) & (v < c[1] + c[3])
        overlap_box = (max(0.0, min(bu[1], c[0] + c[2]) - max(bu[0], c[0]))
                       * max(0.0, min(bv[1], c[1] + c[3]) - max(bv[0], c[1])))
        cost = inside.mean() + 10.0 * overlap_box
        if cost < best_cost - INSET_COST_TOL:
            best, best_cost = c, cost
    return best


#: Clearance of a region label from the markers and the curves, as fractions
#: of the plotted span: a label closer than ``marker`` to a cusp, node or F1
#: point, or than ``curve`` to a curve, is moved (inside its region).
_LABEL_CLEARANCE = {"marker": 0.07, "curve": 0.025}


def _label_place(m, x, y, count, span, markers, curves):
    """A point of the region of ``(x, y)`` clear of the markers and the curves.

    ``(x, y)`` itself if it is clear; else the first clear point, with the
    same number of IK solutions, on rings of radius ``0.04, 0.08, ...`` times
    ``span`` around it; ``(x, y)`` if there is none.
    """
    def clear(px, py):
        ok = np.ones(np.shape(px), dtype=bool)
        if len(markers):
            d = np.hypot(px[..., None] - markers[:, 0], py[..., None] - markers[:, 1]).min(-1)
            ok &= d >= _LABEL_CLEARANCE["marker"] * span
        d = np.hypot(px[..., None] - curves[:, 0], py[..., None] - curves[:, 1]).min(-1)
        return ok & (d >= _LABEL_CLEARANCE["curve"] * span)

    if clear(np.array([x]), np.array([y]))[0]:
        return x, y
    ang = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
    for r in (0.04, 0.08, 0.12, 0.16):
        px, py = x + r * span * np.cos(ang), y + r * span * np.sin(ang)
        px = np.maximum(px, 0.0)
        good = clear(px, py) & (n_ik(m, px, py) == count)
        if good.any():
            k = int(np.argmax(good))
            return float(px[k]), float(py[k])
    return x, y


def _tick_text(width: float):
    """Tick labels with as many decimals as the width of the axis needs, ``0`` as ``0``."""
    decimals = max(0, 1 - int(np.floor(np.log10(width)))) if width > 0 else 2

    def text(v, _pos):
        if abs(v) < TICK_ZERO_TOL * max(width, TINY):
            return "0"
        return f"{v:.{decimals}f}"
    return text


def _draw_section(m, ax, *, label_regions, mark_cusps, mark_nodes, box=None,
                  skip_box=None, outside=None, fontsize=9, span=None):
    """Draw the section layers into ``ax``; returns the legend handles."""
    handles = []
    markers = [np.empty((0, 2))]
    for k, curve in enumerate(_computed(m, "curves")):
        ax.plot(curve[:, 0], curve[:, 1], color=F2_COLOURS[k], linewidth=1.6, zorder=3)
        handles.append(Line2D([], [], color=F2_COLOURS[k], linewidth=1.6,
                              label=f"image of F\u2082 branch {k}"))
    f1 = f1_points(m)
    if len(f1):
        markers.append(np.asarray(f1, dtype=float).reshape(-1, 2))
        ax.plot(f1[:, 0], f1[:, 1], **F1_POINT_STYLE)
        handles.append(Line2D([], [], label="image of an F\u2081 line", **F1_POINT_STYLE))
    if mark_cusps:
        cp = _computed(m, "cusps")
        if len(cp):
            markers.append(np.column_stack([cp.rho, cp.z]))
            ax.plot(cp.rho, cp.z, **CUSP_STYLE)
            handles.append(Line2D([], [], label="cusp", **CUSP_STYLE))
    if mark_nodes:
        nd = _computed(m, "nodes")
        if len(nd):
            markers.append(np.column_stack([nd.rho, nd.z]))
            ax.plot(nd.rho, nd.z, **NODE_STYLE)
            handles.append(Line2D([], [], label="node", **NODE_STYLE))
    markers = np.concatenate(markers)
    curves = np.concatenate(_computed(m, "curves"))
    if span is None:
        span = float(max(np.ptp(curves[:, 0]), np.ptp(curves[:, 1])))
    if label_regions:
        for reg in _computed(m, "regions").regions:
            rho, z = (float(v) for v in reg.sample)
            places = [(rho, z)] if reg.symmetric else [(rho, z), (rho, -z)]
            if not reg.bounded:
                # the outside of the workspace: labelled in a corner of the axes
                places = [outside] if outside is not None else []
            for x, y in places:
                if box is not None and not (box[0] <= x <= box[1] and box[2] <= y <= box[3]):
                    continue
                if skip_box is not None and (skip_box[0] <= x <= skip_box[1]
                                             and skip_box[2] <= y <= skip_box[3]):
                    continue
                count = int(n_ik(m, x, y))
                if reg.bounded:
                    x, y = _label_place(m, x, y, count, span, markers, curves)
                ax.text(x, y, f"{count}", ha="center", va="center", fontsize=fontsize,
                        zorder=7, gid=REGION_LABEL_GID, clip_on=True,
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.5", alpha=0.9))
    return handles


def plot_section(m: Manipulator, ax: Axes | None = None, *, label_regions: bool = True,
                 mark_cusps: bool = True, mark_nodes: bool = True,
                 inset: str | tuple[float, float, float, float] | None = None,
                 inset_bounds: str | tuple[float, float, float, float] = "auto",
                 legend: bool = False) -> Axes:
    """Draw the workspace section ``(rho >= 0, z)`` of ``m`` (paper, Figure 5, right).

    The critical-value curves (:func:`cuspidal.critical_curves`, images of the
    two ``F2`` curves, coloured as in :func:`plot_joint_space`), the points onto
    which the ``F1`` lines map (:func:`cuspidal.f1_points`), the cusps (stars)
    and the nodes (open circles).  Each region is labelled with its number of
    IK solutions, computed by :func:`cuspidal.n_ik` at the region's sample
    point from :func:`cuspidal.workspace_regions` (and at its mirror
    ``z -> -z`` for a region that does not meet ``z = 0``); the label texts
    carry ``gid = REGION_LABEL_GID``.

    Parameters
    ----------
    m : Manipulator
    ax : matplotlib Axes, optional
    label_regions, mark_cusps, mark_nodes : bool
    inset : None, ``'auto'`` or ``(rho0, rho1, z0, z1)``
        A zoom inset of that box (``'auto'``: :func:`auto_inset`, none if
        nothing is too small).  Region labels inside the box are drawn in the
        inset only.
    inset_bounds : ``'auto'`` or tuple
        Position of the inset in axes fraction ``(x0, y0, width, height)``;
        ``'auto'`` takes the one of :data:`INSET_CANDIDATES` hiding the
        fewest points of the curves.
    legend : bool
        Draw a legend below the axes.

    Returns
    -------
    matplotlib Axes
        The inset, if any, is ``ax.cuspidal_inset``.
    """
    ax = _get_ax(ax)
    box = _inset_box(m, inset)
    pts = np.concatenate(_computed(m, "curves"))
    size = float(max(np.ptp(pts[:, 0]), np.ptp(pts[:, 1])))
    pad = 0.1 * size
    x0, x1 = max(0.0, pts[:, 0].min() - pad), pts[:, 0].max() + pad
    y0, y1 = pts[:, 1].min() - pad, pts[:, 1].max() + pad
    # upper-left corner: above the bounding box of the curves, so outside
    outside = (x0 + 0.05 * (x1 - x0), y1 - 0.4 * pad)
    handles = _draw_section(m, ax, label_regions=label_regions, mark_cusps=mark_cusps,
                            mark_nodes=mark_nodes, skip_box=box,
                            outside=outside)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    ax.axhline(0.0, color="0.8", linewidth=0.6, zorder=1)
    ax.set_xlabel(r"$\rho$")
    ax.set_ylabel(r"$z$")
    ax.cuspidal_inset = None
    if box is not None:
        if isinstance(inset_bounds, str):
            if inset_bounds != "auto":
                raise ValueError(f"inset_bounds must be 'auto' or (x0, y0, width, height); "
                                 f"got {inset_bounds!r}")
            inset_bounds = _choose_inset_bounds(pts, (x0, x1, y0, y1), box)
        ax.cuspidal_inset = _draw_inset(m, ax, box, inset_bounds, label_regions=label_regions,
                                        mark_cusps=mark_cusps, mark_nodes=mark_nodes)
    if legend:
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.2),
                  ncol=2, frameon=False)
    return ax


def _inset_box(m: Manipulator, inset) -> tuple[float, float, float, float] | None:
    """The zoom box of :func:`plot_section` from its ``inset`` argument, checked."""
    box = auto_inset(m) if isinstance(inset, str) and inset == "auto" else inset
    if isinstance(box, str):
        raise ValueError(f"inset must be None, 'auto' or (rho0, rho1, z0, z1); got {inset!r}")
    if box is not None:
        box = tuple(float(v) for v in box)
        if len(box) != 4 or not (box[0] < box[1] and box[2] < box[3]):
            raise ValueError(f"inset must be (rho0, rho1, z0, z1) with rho0 < rho1, z0 < z1; got {inset!r}")
    return box


def _draw_inset(m: Manipulator, ax, box, bounds, **marks):
    """Draw the zoom inset of ``box`` at ``bounds`` (axes fraction) of ``ax``; return it."""
    ins = ax.inset_axes(bounds)
    _draw_section(m, ins, box=box, fontsize=8, span=max(box[1] - box[0], box[3] - box[2]), **marks)
    ins.set_xlim(box[0], box[1])
    ins.set_ylim(box[2], box[3])
    ins.axhline(0.0, color="0.8", linewidth=0.6, zorder=1)
    ins.tick_params(labelsize=8)
    ins.xaxis.set_major_locator(MaxNLocator(2))  # the inset is narrow: two ticks fit
    ins.yaxis.set_major_locator(MaxNLocator(3))
    ins.xaxis.set_major_formatter(FuncFormatter(_tick_text(box[1] - box[0])))
    ins.yaxis.set_major_formatter(FuncFormatter(_tick_text(box[3] - box[2])))
    ins.set_facecolor("white")
    ax.indicate_inset_zoom(ins, edgecolor="0.3")
    return ins


def param_text(m: Manipulator) -> str:
    """``'d₃ = 0.21, r₂ = 0.1, d₄ = 0.05 (d₂ = 1)'`` (plain Unicode, no mathtext)."""
    return (f"d\u2083 = {m.d3:g}, r\u2082 = {m.r2:g}, d\u2084 = {m.d4:g} "
            f"(d\u2082 = 1)")


def plot_manipulator(m: Manipulator, name: str | None = None, title: str | None = None, *,
                     inset: str | tuple[float, float, float, float] | None = "auto",
                     inset_bounds: str | tuple[float, float, float, float] = "auto",
                     figsize: tuple[float, float] = (COLUMN_WIDTH, 3.6)) -> Figure:
    """A Figure with the joint space and the section side by side (Figure 5 style).

    Parameters
    ----------
    m : Manipulator
    name : str, optional
        Short label of the example, e.g. ``"(a)"``, prefixed to the panel titles.
    title : str, optional
        Figure title; default: the parameters of ``m``.
    inset, inset_bounds :
        Passed to :func:`plot_section`.

    Returns
    -------
    matplotlib Figure
        Axes ``fig.axes[0]`` (joint space) and ``fig.axes[1]`` (section).
    """
    fig, (a1, a2) = plt.subplots(1, 2, figsize=figsize, constrained_layout=True)
    plot_joint_space(m, a1)
    plot_section(m, a2, inset=inset, inset_bounds=inset_bounds, legend=True)
    prefix = f"{name} " if name else ""
    a1.set_title(f"{prefix}joint space")
    a2.set_title(f"{prefix}workspace section")
    if title is None:
        title = param_text(m)
    fig.suptitle(title)
    return fig
