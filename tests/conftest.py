"""Shared pytest fixtures. Markers (`slow`, `browser`) are registered in pyproject.toml."""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

# property tests draw the same examples on every run (the project's rule of
# determinism): no random seed, no example database carried between runs
settings.register_profile("cuspidal", derandomize=True, database=None)
settings.load_profile("cuspidal")

# an inherited Agg/other backend must not leak into tests that draw figures
os.environ.pop("MPLBACKEND", None)


@pytest.fixture(scope="session")
def repo_root():
    from cuspidal.base import paths

    return paths.root()
