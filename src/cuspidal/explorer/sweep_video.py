"""The video of the d4 sweep (``sweep_zone4.mp4``) and its data file."""
from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from cuspidal import cad
from cuspidal.model.kinematics import Manipulator
from cuspidal.plotting import plot_joint_space, plot_section, use_book_style
from cuspidal.plotting.style import SURFACE_COLOURS
from cuspidal.singular.surfaces import symbol

from .data import out_dir, write_data
from .key import NEUTRAL, change_words
from .sweep import SWEEP_D3, SWEEP_R2, in_cad, sweep_events, sweep_state, sweep_values

__all__ = ["WIDTH", "HEIGHT", "DPI", "write_sweep"]


#: The video's frame: pixels and dots per inch.
WIDTH, HEIGHT, DPI = 1280, 720, 100


def write_sweep(workers: int = 2, fps: int = 8, progress: bool = True) -> list[Path]:
    """Render the sweep through the stack of zone 4 as an mp4 (H.264) and its JSON."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from tqdm.auto import tqdm

    vals, roots = sweep_values()
    with ProcessPoolExecutor(max_workers=workers) as ex:
        states = list(ex.map(sweep_state, vals.tolist(), chunksize=4))
    labels = _cell_labels(vals)
    events = sweep_events(states, roots, labels)
    use_book_style()
    plt.rcParams["svg.hashsalt"] = "cuspidal"
    target = out_dir() / "sweep_zone4.mp4"
    writer = _open_video(target, fps)
    top = vals[-1] * 1.02
    event_d4 = [0.5 * (e["d4_before"] + e["d4_after"]) for e in events]
    for f, d4 in enumerate(tqdm(vals, desc="frames", disable=not progress)):
        fig = _frame(d4, states[f], labels[f], roots, events, event_d4, top)
        fig.canvas.draw()
        img = np.asarray(fig.canvas.buffer_rgba())[:, :, :3]
        writer.send(np.ascontiguousarray(img))
        plt.close(fig)
    writer.close()
    meta = write_data("sweep_zone4", {
        "d3": SWEEP_D3, "r2": SWEEP_R2, "fps": fps, "d4": [round(float(v), 6) for v in vals],
        "cells": labels, "surfaces": [{"d4": round(r, 6), "name": n} for r, n in roots],
        "states": states, "events": events})
    return [target, meta]


def _cell_labels(vals: np.ndarray) -> list:
    """The exact CAD cell of each frame, None on a boundary."""
    labels = []
    for d4 in vals:
        try:
            labels.append(list(cad.locate_cell(d3=SWEEP_D3, d4=float(d4), r2=SWEEP_R2)))
        except ValueError:
            labels.append(None)
    return labels


def _open_video(target: Path, fps: int):
    """A started ``imageio_ffmpeg`` frame writer of a bit-exact H.264 file at ``target``."""
    import imageio_ffmpeg

    writer = imageio_ffmpeg.write_frames(
        str(target), (WIDTH, HEIGHT), fps=fps, codec="libx264", pix_fmt_out="yuv420p",
        output_params=["-threads", "1", "-crf", "28", "-preset", "medium", "-movflags", "+faststart",
                       "-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact"],
        macro_block_size=16)
    writer.send(None)
    return writer


def _frame(d4, st: dict, lab, roots: list, events: list, event_d4: list, top: float):
    """The figure of one frame: joint space, section, title, progress line."""
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(WIDTH / DPI, HEIGHT / DPI), dpi=DPI)
    gs = fig.add_gridspec(2, 2, height_ratios=[5, 1.1], hspace=0.35, wspace=0.25,
                          left=0.06, right=0.98, top=0.9, bottom=0.08)
    ax1, ax2, ax3 = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1]), fig.add_subplot(gs[1, :])
    m = Manipulator(d3=SWEEP_D3, d4=float(d4), r2=SWEEP_R2)
    try:
        plot_joint_space(m, ax=ax1, legend=False, n_grid=161)
        plot_section(m, ax=ax2)
    except Exception as exc:  # noqa: BLE001 - a frame near a surface may not resolve
        ax2.text(0.5, 0.5, f"unresolved here\n({type(exc).__name__})", ha="center",
                 transform=ax2.transAxes)
    cell = f"cell ({lab[0]},{lab[1]},{lab[2]})" if lab else "on a boundary"
    desc = ("unresolved" if "error" in st else
            f"{st['n_cusps']} cusps, {st['n_nodes']} nodes, "
            f"{'quaternary' if st['n_ik_max'] == 4 else 'binary'}, "
            f"{'generic' if st['generic'] else 'non-generic'}, {st['n_regions']} regions")
    fig.suptitle(f"$d_3$ = {SWEEP_D3}, $r_2$ = {SWEEP_R2}, $d_4$ = {d4:.4f}   {cell}:  {desc}",
                 fontsize=13)
    _progress_line(ax3, d4, roots, events, event_d4, top)
    return fig


def _progress_line(ax3, d4, roots: list, events: list, event_d4: list, top: float) -> None:
    """The frame's bottom axis: the surfaces of the column (the book's names and colours),
    the events, the present."""
    ax3.set_xlim(0, top)
    ax3.set_ylim(0, 1)
    ax3.set_yticks([])
    ax3.axhline(0.5, color="0.6", lw=2)
    ax3.plot([0, d4], [0.5, 0.5], color="C0", lw=4)
    for q, (r, name) in enumerate(roots):
        extra = not in_cad(name)
        ax3.axvline(r, color=SURFACE_COLOURS.get(name, NEUTRAL), lw=0.8, ls=":" if extra else "--")
        ax3.text(r, 0.97 - 0.13 * (q % 3), symbol(name, "math") + ("*" if extra else ""),
                 ha="center", va="top", fontsize=8, color="0.1",
                 bbox={"fc": "white", "ec": "none", "pad": 0.5, "alpha": 0.8})
    for q, (e, x) in enumerate(zip(events, event_d4)):
        ax3.plot([x], [0.5], marker="v", color="C3", ms=8)
        if x <= d4:
            ax3.text(x, 0.33 - 0.11 * (q % 3), change_words(e["changes"]), ha="center", va="top",
                     fontsize=7, color="C3", bbox={"fc": "white", "ec": "none", "pad": 0.5, "alpha": 0.8})
    ax3.plot([d4], [0.5], marker="o", color="C0", ms=10)
    ax3.set_xlabel("$d_4$      (*: a surface that is not in the CAD, where another property changes)")
