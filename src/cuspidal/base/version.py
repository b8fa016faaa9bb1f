"""The version of the installed package (``pyproject.toml``), read once.

:mod:`importlib.metadata` costs a tenth of a second to import under load, so
the package reads it only when ``cuspidal.__version__`` is asked for.

Examples
--------
>>> from cuspidal.base.version import __version__
>>> __version__.count(".") >= 1
True
"""

from __future__ import annotations

import importlib.metadata

__all__ = ["__version__"]

__version__: str = importlib.metadata.version("cuspidal")
