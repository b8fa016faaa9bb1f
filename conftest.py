"""Warm nbval: skip a notebook whose inputs are unchanged since it last passed here.

``make test`` passes ``--nbval-skip-unchanged``. A notebook is then not
re-executed when a stamp ``.cache/nbval/<notebook>.sha256`` (git-ignored,
written on this machine only when every cell of the notebook passed nbval)
holds the digest of its inputs as they are now:

- the notebook's bytes, and every other file under ``book/`` except the other
  notebooks and the build products (``figures``, ``_static_vendor``, ...);
- every file under ``src/`` and under the directory the imported ``cuspidal``
  package comes from (the installed package's source), and under ``data/``;
- ``requirements.txt`` (the lock), ``pyproject.toml``, this file;
- the installed distributions (name and version of each), the Python version,
  ``PYTHONHASHSEED`` and ``MPLBACKEND``, and nbval's options (all of them,
  and the sanitize file's bytes).

Any change to any of these gives another digest, and the notebook runs. With
``CI`` set to true/1 the option is refused (everything runs); a fresh clone has
no stamps. One line per skipped notebook says so.
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent
STAMPS = ROOT / ".cache" / "nbval"
# build products and caches under book/ and src/: not inputs of a notebook
_NOT_INPUTS = {"figures", "_static_vendor", "_build", ".ipynb_checkpoints", "__pycache__", ".jupyter_cache"}


def pytest_addoption(parser):
    parser.addoption("--nbval-skip-unchanged", action="store_true", default=False,
                     help="do not re-execute a notebook whose inputs are unchanged since it last passed "
                          "nbval on this machine (stamps in .cache/nbval; refused when CI is set)")


def _ci() -> bool:
    return os.environ.get("CI", "").strip().lower() in {"1", "true", "yes"}


def _tree_files(top: Path):
    if not top.is_dir():
        return
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames[:] = sorted(d for d in dirnames if d not in _NOT_INPUTS and not d.endswith(".egg-info"))
        for name in sorted(filenames):
            if not name.endswith((".pyc", ".pyo")):
                yield Path(dirpath) / name


def _add_file(h, path: Path) -> None:
    h.update(str(path).encode() + b"\0")
    h.update(path.read_bytes() if path.is_file() else b"<missing>")
    h.update(b"\0")


def _common_digest(config) -> "hashlib._Hash":
    """The digest of every input shared by all notebooks (copy it, then add the notebook)."""
    import importlib.metadata as md
    import importlib.util

    h = hashlib.sha256(b"cuspidal nbval stamp v1\0")
    h.update(sys.version.encode() + b"\0")
    for var in ("PYTHONHASHSEED", "MPLBACKEND"):
        h.update(f"{var}={os.environ.get(var, '<unset>')}\0".encode())
    dists = sorted(f"{d.metadata['Name']}=={d.version}" for d in md.distributions())
    h.update("\n".join(dists).encode() + b"\0")
    options = {k: v for k, v in sorted(vars(config.option).items())
               if (k.startswith("nbval") or k in ("sanitize_with", "current_env")) and k != "nbval_skip_unchanged"}
    h.update(repr(options).encode() + b"\0")
    sanitize = options.get("nbval_sanitize_with") or options.get("sanitize_with")
    if sanitize:
        _add_file(h, Path(sanitize).resolve())
    for name in ("requirements.txt", "pyproject.toml", "conftest.py"):
        _add_file(h, ROOT / name)
    tops = [ROOT / "src", ROOT / "data"]
    spec = importlib.util.find_spec("cuspidal")
    for loc in (spec.submodule_search_locations or []) if spec else []:
        tops.append(Path(loc).resolve())
    for top in tops:
        h.update(f"tree {top}\0".encode())
        for path in _tree_files(top):
            _add_file(h, path)
    for path in _tree_files(ROOT / "book"):
        if path.suffix != ".ipynb":
            _add_file(h, path)
    return h


def _notebooks() -> list[Path]:
    return sorted((ROOT / "book").glob("*.ipynb"))


def _stamp(nb: Path) -> Path:
    return STAMPS / f"{nb.name}.sha256"


def pytest_configure(config):
    config._nbval_digests = {}
    config._nbval_skip = set()
    if not config.getoption("nbval", False) or config.getoption("nbval_lax", False):
        return  # stamps only for nbval's full comparison of outputs
    common = _common_digest(config)
    for nb in _notebooks():
        h = common.copy()
        _add_file(h, nb)
        config._nbval_digests[nb] = h.hexdigest()
    if config.getoption("nbval_skip_unchanged") and not _ci():
        for nb, digest in config._nbval_digests.items():
            stamp = _stamp(nb)
            if stamp.is_file() and stamp.read_text().strip() == digest:
                config._nbval_skip.add(nb)
    config._nbval_items = {}
    config._nbval_passed = {}


def pytest_report_header(config):
    if config.getoption("nbval_skip_unchanged") and _ci():
        return ["nbval: --nbval-skip-unchanged refused because CI is set: every notebook runs"]
    return None


def pytest_sessionstart(session):
    config = session.config
    if hasattr(config, "workerinput"):
        return
    tr = config.pluginmanager.get_plugin("terminalreporter")
    for nb in sorted(config._nbval_skip):
        line = (f"nbval: {nb.relative_to(ROOT)} skipped, its inputs are unchanged since it last passed "
                f"(stamp {config._nbval_digests[nb][:12]}; make test FULL=1 runs it)")
        if tr is not None:
            tr.write_line(line)
        else:
            print(line)


def pytest_ignore_collect(collection_path, config):
    if Path(collection_path).resolve() in getattr(config, "_nbval_skip", ()):
        return True
    return None


def pytest_collection_modifyitems(config, items):
    """A notebook named on the command line is collected even when ignored: deselect its cells."""
    skip = getattr(config, "_nbval_skip", ())
    if not skip:
        return
    dropped = [item for item in items if _notebook_of(item) in skip]
    if dropped:
        config.hook.pytest_deselected(items=dropped)
        items[:] = [item for item in items if _notebook_of(item) not in skip]


def _notebook_of(item_or_report) -> Path | None:
    path = Path(str(getattr(item_or_report, "path", None) or item_or_report.fspath)).resolve()
    return path if path.suffix == ".ipynb" else None


def pytest_itemcollected(item):
    items = getattr(item.config, "_nbval_items", None)
    nb = _notebook_of(item)
    if items is not None and nb in item.config._nbval_digests:
        items[nb] = items.get(nb, 0) + 1


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    report = yield
    passed = getattr(item.config, "_nbval_passed", None)
    nb = _notebook_of(item)
    if passed is None or nb not in item.config._nbval_digests:
        return report
    if report.failed:
        passed[nb] = -10**9  # any failure (setup, call or teardown): no stamp
    elif report.when == "call" and report.passed:
        passed[nb] = passed.get(nb, 0) + 1
    return report


def pytest_sessionfinish(session, exitstatus):
    """Stamp each notebook every collected cell of which passed (in the process that ran them)."""
    config = session.config
    items = getattr(config, "_nbval_items", None)
    if not items or session.shouldfail or session.shouldstop:
        return
    for nb, n in items.items():
        if n > 0 and config._nbval_passed.get(nb, 0) == n:
            STAMPS.mkdir(parents=True, exist_ok=True)
            tmp = _stamp(nb).with_suffix(f".tmp{os.getpid()}")
            tmp.write_text(config._nbval_digests[nb] + "\n")
            os.replace(tmp, _stamp(nb))
