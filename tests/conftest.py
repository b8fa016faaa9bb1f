"""Shared pytest fixtures. Markers (`slow`, `browser`) are registered in pyproject.toml."""

from __future__ import annotations

import os

import pytest

# an inherited Agg/other backend must not leak into tests that draw figures
os.environ.pop("MPLBACKEND", None)


@pytest.fixture(scope="session")
def repo_root():
    from cuspidal import paths

    return paths.root()
