"""Lazy public names of a package face (PEP 562): a name is imported on first use.

The package ``cuspidal`` and the faces of its subsystems (``cad``, ``criteria``,
``plotting``, ``explorer``, ``studies.dense_atlas``) re-export the public names
of their modules.  Imported eagerly, ``import cuspidal`` would load sympy,
scipy, flint and matplotlib (about 2 s, paid by every notebook kernel, test
worker and command-line run) even for ``cuspidal.fk``.  Each face instead
declares one table ``_LAZY``, *module -> names*, that reads like the imports
it replaces::

    _LAZY = {".locate": ("OnBoundaryError", "locate_cell")}
    __getattr__, __dir__ = attach(__name__, _LAZY)

and a name is imported from its module on first access (then kept in the
package's namespace, so the second access is an ordinary attribute).  A
submodule of the package is imported on access too (``cuspidal.cad.roots``
after ``import cuspidal``).  ``tests/test_layers.py`` reads the table as the
imports at the top of the face, so the layer and circle checks see them.

Examples
--------
>>> import cuspidal
>>> cuspidal.fk.__module__
'cuspidal.model.kinematics'
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from collections.abc import Callable, Mapping

__all__ = ["attach"]


def attach(
    package: str, table: Mapping[str, tuple[str, ...]]
) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """The module ``__getattr__`` and ``__dir__`` of a package face.

    Parameters
    ----------
    package : str
        The face's ``__name__`` (``"cuspidal.cad"``).
    table : mapping of str to tuple of str
        Module (absolute, or relative to ``package`` with a leading dot) ->
        the names it defines that the face re-exports.

    Returns
    -------
    getattr, dir : callables
        To be bound to the face's ``__getattr__`` and ``__dir__``.

    Raises
    ------
    ValueError
        If one name is given by two modules.
    """
    where: dict[str, str] = {}
    for module, names in table.items():
        for name in names:
            if name in where:
                raise ValueError(f"table: {name!r} is given by {where[name]!r} and {module!r}")
            where[name] = module

    def __getattr__(name: str) -> object:
        namespace = sys.modules[package].__dict__
        if name in where:
            value = getattr(importlib.import_module(where[name], package), name)
        elif not name.startswith("__") and importlib.util.find_spec(f"{package}.{name}") is not None:
            value = importlib.import_module(f"{package}.{name}")
        else:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(sys.modules[package].__dict__) | set(where))

    return __getattr__, __dir__
