"""The explorer's data files: ``book/explorer/<name>.js``, JSON in a script tag."""
from __future__ import annotations

import json
from pathlib import Path

from cuspidal.base import paths

__all__ = ["JS_GLOBAL", "write_data", "read_data", "out_dir"]


#: The page loads its data by ``<script>`` tags (a ``fetch`` of a ``file://``
#: URL is refused by browsers, and the book must work opened from disk): each
#: data file is ``window.cuspidalExplorerData[NAME] = {...};``.
JS_GLOBAL = "cuspidalExplorerData"


def write_data(name: str, obj) -> Path:
    """Write ``obj`` as ``book/explorer/<name>.js``: compact JSON in a script.

    The JSON goes in as a string given to ``JSON.parse``, which browsers read
    much faster than the same object as a JavaScript literal.
    """
    t = out_dir() / f"{name}.js"
    body = json.dumps(obj, separators=(",", ":"), sort_keys=True)
    t.write_text(f"window.{JS_GLOBAL}=window.{JS_GLOBAL}||{{}};"
                 f"window.{JS_GLOBAL}[{json.dumps(name)}]=JSON.parse({json.dumps(body)});\n",
                 encoding="utf-8")
    return t


def read_data(name: str):
    """Inverse of :func:`write_data`."""
    text = (out_dir() / f"{name}.js").read_text(encoding="utf-8")
    literal = text.split("]=JSON.parse(", 1)[1].rstrip().removesuffix(";").removesuffix(")")
    return json.loads(json.loads(literal))


def out_dir() -> Path:
    """``book/explorer`` (the committed sources of ``_static/explorer``)."""
    d = paths.book_dir() / "explorer"
    d.mkdir(parents=True, exist_ok=True)
    return d
