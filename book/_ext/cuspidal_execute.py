"""Sphinx extension: the book's notebooks executed on two workers, once for
the HTML and the PDF builds, never served stale.

With ``execute_notebooks: cache`` (``_config.yml``) myst-nb takes each
notebook's outputs from a jupyter-cache, and executes a notebook only when
the cache has none for it, one notebook after the other.  This extension
fills that cache first, in parallel:

- before Sphinx reads the documents (event ``env-before-read-docs``), every
  notebook to be read that the cache does not hold is executed, on
  ``cuspidal_execution_workers`` processes (2), longest first (by the times
  of the last build, kept in ``_build/.jupyter_cache``, else as
  ``cuspidal_execution_first`` names them), with the same function and settings myst-nb uses
  (``jupyter_cache.executors.utils.single_nb_execution``, ``timeout``,
  ``allow_errors``, in the notebook's folder), its stream outputs merged as
  ``make notebooks`` merges them (deterministic), and stored in the cache the
  way myst-nb stores it; myst-nb then finds every notebook there.  A failed
  notebook is reported with its traceback and fails the build when
  ``raise_on_error`` is set;
- jupyter-cache keys a notebook on its code cells only, so a change of the
  library would leave the cached outputs stale.  The cache therefore lives in
  ``_build/.jupyter_cache/<digest>``, where the digest covers every file under
  ``src/`` and ``data/``, the lock, ``pyproject.toml``, the Python version
  and the environment variables that change outputs (:func:`inputs_digest`).
  A change there means a new, empty cache, and, since the path is a Sphinx
  configuration value of rebuild kind "env", every document is read again.
  Caches of other digests are removed;
- the files the notebooks write beside their outputs (``book/figures``, which
  the captions link for download; ``cuspidal_execution_artifacts``) are
  recorded (SHA-256 per file) in the cache after each execution.  When they
  no longer match (deleted, or rewritten by a run of other code, e.g. nbval
  on another branch), the cache is emptied and every notebook is read and
  executed again.

The HTML build and the LaTeX build (``make pdf``) use the same cache: after
``make book`` the PDF build executes nothing.
"""
from __future__ import annotations

import hashlib
import json
import multiprocessing
import os
import platform
import shutil
import tempfile
from contextlib import nullcontext
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

import cuspidal_kernel
import nbformat
from sphinx.errors import ExtensionError
from sphinx.util import logging

LOGGER = logging.getLogger(__name__)

# what a notebook's outputs depend on besides its own code cells
INPUT_DIRS = ("src", "data")
INPUT_FILES = ("requirements.txt", "pyproject.toml")
INPUT_ENV = ("PYTHONHASHSEED", "MPLBACKEND")
SKIP_DIRS = {"__pycache__", ".ipynb_checkpoints", ".pytest_cache", ".hypothesis"}
CACHE_DIR = ".jupyter_cache"
TIMES_FILE = "execution_seconds.json"  # kept across digests: the order of the next run
ARTIFACTS_FILE = "artifacts.json"  # in a cache: the artifacts its executions left
DIGEST_CHARS = 16


def inputs_digest(root: Path) -> str:
    """The SHA-256 (hex) of everything a notebook's outputs depend on besides
    its code cells: each file under ``src/`` and ``data/``, tracked or not
    (path and bytes; bytecode and ``*.egg-info`` excluded), the lock and
    ``pyproject.toml``, the Python version and the variables of ``INPUT_ENV``.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     root = Path(d)
    ...     (root / "src").mkdir()
    ...     _ = (root / "src" / "a.py").write_text("x = 1")
    ...     before = inputs_digest(root)
    ...     _ = (root / "src" / "a.py").write_text("x = 2")
    ...     before != inputs_digest(root)
    True
    """
    root = Path(root)
    h = hashlib.sha256()

    def add(label: str, data: bytes) -> None:
        h.update(f"{label}\0{len(data)}\0".encode())
        h.update(data)

    for name in INPUT_DIRS:
        base = root / name
        files = []
        for dirpath, dirnames, filenames in os.walk(base):
            dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.endswith(".egg-info")]
            files += [Path(dirpath) / f for f in filenames if not f.endswith((".pyc", ".pyo"))]
        for path in sorted(files, key=lambda p: p.relative_to(root).as_posix()):
            add(path.relative_to(root).as_posix(), path.read_bytes())
    for name in INPUT_FILES:
        path = root / name
        add(name, path.read_bytes() if path.is_file() else b"(absent)")
    add("python", platform.python_version().encode())
    for var in INPUT_ENV:
        add(f"${var}", os.environ.get(var, "(unset)").encode())
    return h.hexdigest()


def cache_path(build_dir: Path, root: Path) -> Path:
    """The jupyter-cache of the inputs' current digest: ``<build>/.jupyter_cache/<digest>``."""
    return Path(build_dir) / CACHE_DIR / inputs_digest(root)[:DIGEST_CHARS]


def artifacts_state(dirs: list[Path]) -> dict[str, str]:
    """``{path: SHA-256}`` of every file under ``dirs`` (absent dirs: no files)."""
    state = {}
    for base in map(Path, dirs):
        if base.is_dir():
            for path in sorted(p for p in base.rglob("*") if p.is_file()):
                state[path.as_posix()] = hashlib.sha256(path.read_bytes()).hexdigest()
    return state


def artifacts_changed(cache_dir: Path, dirs: list[Path]) -> bool:
    """Whether the cache holds executions whose artifacts under ``dirs`` are no
    longer what they wrote (a cache without a record of them counts as changed)."""
    if not dirs or not (Path(cache_dir) / "executed").is_dir():
        return False
    try:
        recorded = json.loads((Path(cache_dir) / ARTIFACTS_FILE).read_text())
    except (OSError, ValueError):
        return True
    return recorded != artifacts_state(dirs)


def _execute(job: tuple[str, int, bool, bool]) -> tuple[str, nbformat.NotebookNode, float, str | None]:
    """Execute one notebook (in a worker): ``(path, notebook, seconds, traceback or None)``."""
    from jupyter_cache.executors.utils import single_nb_execution

    from nbconvert.preprocessors import CoalesceStreamsPreprocessor

    path, timeout, allow_errors, in_temp = job
    nb = nbformat.read(path, as_version=4)
    with tempfile.TemporaryDirectory() if in_temp else nullcontext(str(Path(path).parent)) as cwd:
        result = single_nb_execution(nb, cwd=cwd, timeout=timeout,
                                     allow_errors=allow_errors, meta_override=True)
    # how the kernel cut its stdout into messages varies from run to run (a
    # cut inside a line became a line break in myst-nb's merge): merged here as
    # `make notebooks` merges the committed outputs
    nb, _ = CoalesceStreamsPreprocessor().preprocess(result.nb, {})
    return path, nb, result.time, result.exc_string


def _init_worker() -> None:
    cuspidal_kernel.use_encrypted_transport()


@dataclass(frozen=True)
class Executed:
    """What :func:`execute_into_cache` did: seconds per executed (and cached)
    notebook, traceback per failed (not cached) one."""

    seconds: dict[str, float] = field(default_factory=dict)
    failed: dict[str, str] = field(default_factory=dict)


def execution_order(paths: list[str], last_seconds: dict[str, float],
                    first: list[str] = ()) -> list[str]:
    """The order in which to start ``paths``: longest first, so that no long
    notebook is left to run alone at the end.  By the times of an earlier run
    (``last_seconds``) when all are known, else those of ``first`` (the
    longest, named in the configuration) in their order, then the others in
    the given order.

    Examples
    --------
    >>> execution_order(["a", "b", "c"], {"a": 1.0, "b": 5.0, "c": 2.0})
    ['b', 'c', 'a']
    >>> execution_order(["a", "b", "c"], {"a": 1.0}, first=["c", "x"])
    ['c', 'a', 'b']
    """
    if all(p in last_seconds for p in paths):
        return sorted(paths, key=lambda p: -last_seconds[p])
    rank = {p: i for i, p in enumerate(first)}
    return sorted(paths, key=lambda p: rank.get(p, len(rank)))   # stable


def execute_into_cache(paths: list[Path], cache_dir: Path, *, workers: int = 2,
                       timeout: int = 600, allow_errors: bool = False,
                       in_temp: bool = False, artifacts: list[Path] = (),
                       report=print) -> Executed:
    """Execute the notebooks of ``paths`` that the jupyter-cache at
    ``cache_dir`` does not hold, on ``workers`` processes (started in the
    order of ``paths``), and cache them.

    After each notebook the state of the files under ``artifacts`` is
    recorded in the cache (:func:`artifacts_changed`).
    """
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    if not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    cache = get_cache(str(cache_dir))
    todo = []
    for path in map(str, paths):
        try:
            cache.match_cache_notebook(nbformat.read(path, as_version=4))
        except KeyError:
            todo.append(path)
    done = Executed()
    if not todo:
        return done
    n = min(workers, len(todo))
    report(f"executing {len(todo)} notebook(s) on {n} worker(s) into {cache_dir}")
    jobs = [(p, timeout, allow_errors, in_temp) for p in todo]
    with multiprocessing.get_context().Pool(n, initializer=_init_worker) as pool:
        for path, nb, seconds, exc in pool.imap_unordered(_execute, jobs, chunksize=1):
            if exc is None:
                cache.cache_notebook_bundle(
                    CacheBundleIn(nb, path, data={"execution_seconds": seconds}),
                    check_validity=False, overwrite=True)
                done.seconds[path] = seconds
                report(f"executed {path} in {seconds:.1f} s")
            else:
                done.failed[path] = exc
                report(f"FAILED {path} after {seconds:.1f} s")
            if artifacts:   # a failed notebook is executed again next time: its files too
                (Path(cache_dir) / ARTIFACTS_FILE).write_text(
                    json.dumps(artifacts_state(artifacts), indent=1, sort_keys=True))
    return done


def _notebooks_to_execute(env, docnames) -> list[Path]:
    """The documents to be read that myst-nb would execute in cache mode."""
    cfg = env.mystnb_config
    out = []
    for docname in docnames:
        path = Path(env.doc2path(docname))
        if path.suffix != ".ipynb":
            continue
        posix = PurePosixPath(path.as_posix())
        if any(posix.match(p) for p in cfg.execution_excludepatterns):
            continue
        meta = nbformat.read(path, as_version=4).metadata.get(cfg.metadata_key, {})
        if meta.get("execution_mode", cfg.execution_mode) != "cache":
            continue
        out.append(path)
    return out


def _on_config_inited(app, config) -> None:
    """Point myst-nb at the cache of the current digest (unless ``execute.cache``
    names one) and remove the caches of other digests."""
    if config.nb_execution_mode != "cache" or config.nb_execution_cache_path:
        return
    current = cache_path(Path(app.outdir).parent, Path(app.srcdir)).resolve()
    config.nb_execution_cache_path = str(current)
    if current.parent.is_dir():
        for other in current.parent.iterdir():
            if other.is_dir() and other != current and len(other.name) == DIGEST_CHARS:
                shutil.rmtree(other)


def _on_env_before_read_docs(app, env, docnames) -> None:
    cfg = env.mystnb_config
    if cfg.execution_mode != "cache":
        return
    current = Path(cfg.execution_cache_path)
    artifacts = [Path(app.srcdir) / d for d in app.config.cuspidal_execution_artifacts]
    if artifacts_changed(current, artifacts):
        LOGGER.info(f"{', '.join(map(str, artifacts))}: not what the cached executions wrote; "
                    "emptying the cache, every notebook is executed again")
        shutil.rmtree(current)
        docnames.extend(sorted(d for d in env.found_docs
                               if d not in docnames and str(env.doc2path(d)).endswith(".ipynb")))
    times_file = current.parent / TIMES_FILE
    try:
        last_seconds = json.loads(times_file.read_text())
    except (OSError, ValueError):
        last_seconds = {}
    srcdir = Path(app.srcdir)
    paths = execution_order([str(p) for p in _notebooks_to_execute(env, docnames)], last_seconds,
                            [str(srcdir / f) for f in app.config.cuspidal_execution_first])
    done = execute_into_cache(
        paths, current,
        workers=app.config.cuspidal_execution_workers, timeout=cfg.execution_timeout,
        allow_errors=cfg.execution_allow_errors, in_temp=cfg.execution_in_temp,
        artifacts=artifacts, report=LOGGER.info)
    if done.seconds:
        times_file.parent.mkdir(parents=True, exist_ok=True)
        times_file.write_text(json.dumps({**last_seconds, **done.seconds}, indent=1, sort_keys=True))
    failed = done.failed
    for path, exc in sorted(failed.items()):
        msg = f"{path}: executing notebook failed"
        if cfg.execution_show_tb:
            msg += f"\n{exc}"
        LOGGER.warning(msg, type="mystnb", subtype="exec")
    if failed and cfg.execution_raise_on_error:
        raise ExtensionError(f"{len(failed)} notebook(s) failed to execute: "
                             + ", ".join(sorted(failed)))


def setup(app):
    app.setup_extension("cuspidal_kernel")
    app.add_config_value("cuspidal_execution_workers", 2, "", int)
    app.add_config_value("cuspidal_execution_artifacts", [], "", list)
    app.add_config_value("cuspidal_execution_first", [], "", list)
    app.connect("config-inited", _on_config_inited)
    app.connect("env-before-read-docs", _on_env_before_read_docs)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
