"""The committed outputs of every notebook of the book read as a page, not as a log.

For every code cell of every ``book/*.ipynb`` (whatever chapter, whoever wrote
it), the output a reader sees must not be a wall of text:

* no text output (a stream, or the ``text/plain`` of a displayed result that
  has no richer representation) longer than :data:`MAX_LINES` lines or with a
  line longer than :data:`MAX_WIDTH` characters;
* no Python syntax in a displayed symbolic result: no ``**`` in ``text/latex``,
  and no power ``x**2`` in a text output;
* no raw Python repr as a displayed result (a ``dict``, ``list``, ``tuple`` or
  ``Name(field=...)`` as ``text/plain``).

Cells tagged ``hide-output`` or ``remove-output`` are exempt: their output is
folded (the reader opens it on purpose, like a downloadable listing) or not
shown at all; the issue that introduced this test allows long per-cell
listings in a folded block.  Glue records (``application/papermill.record``)
are not shown and are skipped; a ``text/plain`` beside an image, HTML,
Markdown or LaTeX representation is not shown either.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))
MAX_LINES = 25
MAX_WIDTH = 100
EXEMPT_TAGS = {"hide-output", "remove-output"}
RICHER = ("image/png", "image/svg+xml", "text/html", "text/markdown", "text/latex")
POWER = re.compile(r"[\w)]\*\*[\w(]")
REPR = re.compile(r"^\s*(\{|\[|\(|[A-Za-z_][\w.]*\(\w+=)")


def _text(v) -> str:
    return "".join(v) if isinstance(v, list) else str(v)


def shown_texts(nb: dict):
    """``(cell index, kind, text)`` of every text output a reader sees."""
    for n, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "code":
            continue
        if EXEMPT_TAGS & set(cell.get("metadata", {}).get("tags", [])):
            continue
        for out in cell.get("outputs", []):
            if out["output_type"] == "stream":
                yield n, "stream", _text(out["text"])
            elif out["output_type"] in ("execute_result", "display_data"):
                data = out.get("data", {})
                if "text/latex" in data:
                    yield n, "latex", _text(data["text/latex"])
                if "text/plain" in data and not any(k in data for k in RICHER) \
                        and not any(k.startswith("application/papermill") for k in data):
                    yield n, "result", _text(data["text/plain"])
            elif out["output_type"] == "error":
                yield n, "error", "\n".join(out.get("traceback", []))


def problems(nb: dict) -> list[str]:
    out = []
    for n, kind, text in shown_texts(nb):
        lines = text.rstrip("\n").splitlines()
        where = f"cell {n} ({kind})"
        if kind == "error":
            out.append(f"{where}: an error output")
            continue
        if kind == "latex":
            if "**" in text:
                out.append(f"{where}: '**' in a typeset result")
            continue
        if len(lines) > MAX_LINES:
            out.append(f"{where}: {len(lines)} lines (at most {MAX_LINES})")
        wide = [len(line) for line in lines if len(line) > MAX_WIDTH]
        if wide:
            out.append(f"{where}: {len(wide)} line(s) over {MAX_WIDTH} characters (up to {max(wide)})")
        if POWER.search(text):
            out.append(f"{where}: Python power syntax '**' in a text output")
        if kind == "result" and REPR.match(text):
            out.append(f"{where}: a raw Python repr as result: {lines[0][:60]!r}")
    return out


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 8


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_output_walls(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    found = problems(nb)
    assert not found, f"{path.name}:\n  " + "\n  ".join(found)


def _nb(outputs, tags=()):
    return {"cells": [{"cell_type": "code", "metadata": {"tags": list(tags)}, "outputs": outputs}]}


def _stream(text):
    return {"output_type": "stream", "name": "stdout", "text": text}


def test_the_checker_finds_each_kind_of_wall():
    assert problems(_nb([_stream("x\n" * 26)]))
    assert not problems(_nb([_stream("x\n" * 25)]))
    assert problems(_nb([_stream("y" * 101)]))
    assert not problems(_nb([_stream("y" * 100)]))
    assert problems(_nb([_stream("d3**2 + 1")]))
    latex = {"output_type": "execute_result", "data": {"text/latex": "$x**2$", "text/plain": "x**2"}}
    assert problems(_nb([latex]))
    raw = {"output_type": "execute_result", "data": {"text/plain": "{'a': 1}"}}
    assert problems(_nb([raw]))
    rep = {"output_type": "execute_result", "data": {"text/plain": "Manipulator(d3=1.0, d4=2.0)"}}
    assert problems(_nb([rep]))
    # folded or removed outputs are exempt; a plain text beside an image is not shown
    assert not problems(_nb([_stream("x\n" * 40)], tags=["hide-output"]))
    fig = {"output_type": "display_data", "data": {"image/png": "", "text/plain": "<Figure (x**2)>"}}
    assert not problems(_nb([fig]))


#: control characters that a lost backslash leaves in a source (``"\t"`` of
#: ``\times``, ``"\b"`` of ``\beta``, ``"\f"`` of ``\frac``, ``"\r"`` of ``\rho``)
CONTROL = re.compile(r"[\x00-\x09\x0b-\x1f\x7f]")


def stray_controls(nb: dict) -> list[str]:
    """``cell <n>: <context>`` for every control character in a Markdown cell."""
    out = []
    for n, cell in enumerate(nb["cells"]):
        src = _text(cell.get("source", ""))
        if cell["cell_type"] == "markdown":
            for m in CONTROL.finditer(src):
                out.append(f"cell {n}: {src[max(m.start() - 20, 0):m.end() + 20]!r}")
    return out


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_control_characters_in_the_text(path):
    found = stray_controls(json.loads(path.read_text(encoding="utf-8")))
    assert not found, f"{path.name}: control characters (a lost backslash?):\n  " + "\n  ".join(found)


def test_the_control_character_check():
    md = lambda s: {"cells": [{"cell_type": "markdown", "source": s}]}  # noqa: E731
    assert stray_controls(md("($2\times10^4$)")) and stray_controls(md("$\frac{1}{2}$"))
    assert not stray_controls(md("($2\\times10^4$)\n\nnext paragraph"))
