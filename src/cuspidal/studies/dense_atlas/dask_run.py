"""The run of the dense atlas on dask.distributed: chunks, restart, parquet.

Finished chunks are written at once to ``<out>.parts/chunk_XXXXX.parquet``
(through a temporary file and a rename); a run started again skips them.  When
every chunk is there they are joined into one zstd-compressed parquet file.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

from cuspidal.base import paths

from .grid import CHUNK, Grid
from .rows import COLUMNS, grid_task

__all__ = ["default_output", "run", "read"]


def _schema():
    import pyarrow as pa

    return pa.schema([(name, pa.string() if t == "string" else getattr(pa, t)())
                      for name, t in COLUMNS.items()])


def _write_table(cols: dict, target: Path) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pydict(cols, schema=_schema())
    tmp = target.with_name(target.name + f".tmp{os.getpid()}")
    pq.write_table(table, tmp, compression="zstd")
    os.replace(tmp, target)


def default_output(n: int) -> Path:
    """``data/dense_atlas/atlas_N<n>.parquet``."""
    return paths.data_dir() / "dense_atlas" / f"atlas_N{n}.parquet"


def _parts_dir(out: Path) -> Path:
    return out.with_name(out.name + ".parts")


def run(n: int, *, out: Path | None = None, scheduler: str | None = None, workers: int = 2,
        chunk: int = CHUNK, progress: bool = True, limit: int | None = None) -> dict:
    """Classify the ``n^3`` grid on dask.distributed; returns the run's timing.

    Parameters
    ----------
    n : int
        Points per axis.
    out : Path, optional
        The joined parquet file (default :func:`default_output`).
    scheduler : str, optional
        Address of an existing dask scheduler; default: a ``LocalCluster`` of
        ``workers`` single-threaded processes on this machine.
    workers : int
        Processes of the LocalCluster.
    chunk : int
        Points per task.
    limit : int, optional
        Run at most this many of the missing chunks, then stop without joining
        (for tests of resuming, and for timing).

    Returns
    -------
    dict
        ``{"n", "points", "chunks_run", "chunks_skipped", "wall_s", "rate_per_s", "workers"}``
    """
    grid = Grid(n)
    out = Path(out) if out is not None else default_output(n)
    parts = _parts_dir(out)
    parts.mkdir(parents=True, exist_ok=True)
    todo = _missing_chunks(grid, parts, chunk)
    skipped = len(grid.chunks(chunk)) - len(todo)
    if limit is not None:
        todo = todo[:limit]
    client, cluster = _connect(scheduler, workers)
    n_workers = len(client.scheduler_info()["workers"])
    t0 = time.perf_counter()
    try:
        done_points = _compute(client, n, todo, progress)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    wall = time.perf_counter() - t0
    info = {"n": n, "points": grid.size, "points_run": done_points, "chunks_run": len(todo),
            "chunks_skipped": skipped, "wall_s": round(wall, 3),
            "rate_per_s": round(done_points / wall, 2) if wall > 0 and done_points else None,
            "workers": n_workers}
    if limit is None or len(list(parts.glob("chunk_*.parquet"))) == len(grid.chunks(chunk)):
        _join(parts, out, grid)
    return info


def _missing_chunks(grid: Grid, parts: Path, chunk: int) -> list[tuple[Path, int, int]]:
    """``[(target file, start, stop), ...]`` of the chunks not yet on disk, in order."""
    todo = []
    for c, (start, stop) in enumerate(grid.chunks(chunk)):
        target = parts / f"chunk_{c:05d}_{start}_{stop}.parquet"
        if not target.is_file():
            todo.append((target, start, stop))
    return todo


def _connect(scheduler: str | None, workers: int):
    """``(client, cluster)``: of the scheduler at ``scheduler``, or of a new LocalCluster (else None)."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def _compute(client, n: int, todo: list[tuple[Path, int, int]], progress: bool) -> int:
    """Submit the chunks ``todo``, write each as it finishes; returns the points done."""
    from dask.distributed import as_completed

    done_points = 0
    futures = {client.submit(grid_task, n, s, e, pure=False): (t, s, e) for t, s, e in todo}
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=sum(e - s for _, s, e in todo), unit="pt", desc=f"atlas N={n}",
                   file=sys.stderr)
    for fut in as_completed(futures):
        target, s, e = futures.pop(fut)
        _write_table(fut.result(), target)
        done_points += e - s
        if bar is not None:
            bar.update(e - s)
        fut.release()
    if bar is not None:
        bar.close()
    return done_points


def _join(parts: Path, out: Path, grid: Grid) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    files = sorted(parts.glob("chunk_*.parquet"), key=lambda p: int(p.name.split("_")[2]))
    table = pa.concat_tables([pq.read_table(f, schema=_schema()) for f in files])
    if table.num_rows != grid.size:
        raise RuntimeError(f"{parts}: {table.num_rows} rows, expected {grid.size}")
    idx = table.column("idx").to_numpy()
    if not np.array_equal(idx, np.arange(grid.size)):
        raise RuntimeError(f"{parts}: the chunks do not cover the grid exactly once")
    tmp = out.with_name(out.name + ".tmp")
    pq.write_table(table, tmp, compression="zstd")
    os.replace(tmp, out)


def read(path) -> dict:
    """The atlas at ``path`` as ``{column: numpy array}``."""
    import pyarrow.parquet as pq

    t = pq.read_table(path)
    return {name: t.column(name).to_numpy(zero_copy_only=False) for name in t.column_names}
