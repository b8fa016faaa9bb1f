"""The one place in the project that knows where things live.

The repository root is the nearest ancestor of this file (or of the current
working directory) that holds both ``pyproject.toml`` and ``data/``.  Set the
environment variable ``CUSPIDAL_ROOT`` to point somewhere else (e.g. for tests
or for an installed, non-editable copy of the package).

Layout::

    <root>/data/             tabular results (CSV), committed
    <root>/book/             chapter notebooks
    <root>/book/figures/     figure files (pdf/svg/png), rewritten at every run

Nothing else in the project builds file-system paths by hand.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = [
    "ENV_VAR",
    "root",
    "data_dir",
    "book_dir",
    "figures_dir",
    "data_file",
    "figure_file",
]

ENV_VAR = "CUSPIDAL_ROOT"

#: Figure formats written by :func:`cuspidal.plotting.save_figure`.
FIGURE_FORMATS = ("pdf", "svg", "png")


def _is_root(path: Path) -> bool:
    return (path / "pyproject.toml").is_file() and (path / "data").is_dir()


def root() -> Path:
    """Absolute path of the repository root.

    Raises ``FileNotFoundError`` when no root can be found.
    """
    env = os.environ.get(ENV_VAR)
    if env:
        path = Path(env).expanduser().resolve()
        if not path.is_dir():
            raise FileNotFoundError(f"{ENV_VAR}={env!r} is not a directory")
        return path
    for start in (Path(__file__).resolve().parent, Path.cwd().resolve()):
        for candidate in (start, *start.parents):
            if _is_root(candidate):
                return candidate
    raise FileNotFoundError(
        "cannot find the cuspidal repository root (a folder holding "
        f"pyproject.toml and data/); set {ENV_VAR}"
    )


def data_dir() -> Path:
    """``<root>/data`` (must exist: it is committed)."""
    return root() / "data"


def book_dir() -> Path:
    """``<root>/book``."""
    return root() / "book"


def figures_dir(create: bool = True) -> Path:
    """``<root>/book/figures``, created on demand (it is git-ignored)."""
    path = book_dir() / "figures"
    if create:
        path.mkdir(parents=True, exist_ok=True)
    return path


def _check_name(name: str) -> str:
    if not name or "/" in name or "\\" in name or name in (".", ".."):
        raise ValueError(f"expected a bare file name, got {name!r}")
    return name


def data_file(name: str) -> Path:
    """Path of ``<root>/data/<name>`` (it may not exist yet)."""
    return data_dir() / _check_name(name)


def figure_file(name: str, ext: str = "png") -> Path:
    """Path of ``<root>/book/figures/<name>.<ext>`` (folder created on demand)."""
    ext = ext.lstrip(".").lower()
    if ext not in FIGURE_FORMATS:
        raise ValueError(f"unknown figure format {ext!r}; expected one of {FIGURE_FORMATS}")
    return figures_dir() / f"{_check_name(name)}.{ext}"
