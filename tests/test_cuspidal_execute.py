"""The book's execution step (book/_ext/cuspidal_execute.py): the digest that
keys the notebook cache, the artifact check, the parallel execution into the
jupyter-cache, and a Sphinx build that shows the new output after a change
of the "library" and executes nothing when nothing changed."""

from __future__ import annotations

import io
import sys
import textwrap
from pathlib import Path

import nbformat
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "book" / "_ext"))
import cuspidal_execute as ce  # noqa: E402  (the book's Sphinx extension)


def _tree(root: Path) -> Path:
    (root / "src" / "pkg" / "__pycache__").mkdir(parents=True)
    (root / "src" / "pkg" / "mod.py").write_text("VALUE = 1\n")
    (root / "data").mkdir()
    (root / "data" / "table.csv").write_text("a,b\n1,2\n")
    (root / "requirements.txt").write_text("numpy==2.0.0\n")
    (root / "pyproject.toml").write_text("[project]\nname = 'x'\n")
    return root


@pytest.mark.parametrize("change", [
    lambda r: (r / "src" / "pkg" / "mod.py").write_text("VALUE = 2\n"),
    lambda r: (r / "src" / "pkg" / "new.py").write_text(""),
    lambda r: (r / "data" / "table.csv").write_text("a,b\n1,3\n"),
    lambda r: (r / "data" / "table.csv").rename(r / "data" / "other.csv"),
    lambda r: (r / "data" / "sub").mkdir() or (r / "data" / "sub" / "x.json").write_text("{}"),
    lambda r: (r / "requirements.txt").write_text("numpy==2.0.1\n"),
    lambda r: (r / "pyproject.toml").unlink(),
])
def test_digest_changes_with_the_library_data_and_lock(tmp_path, change):
    root = _tree(tmp_path)
    before = ce.inputs_digest(root)
    change(root)
    assert ce.inputs_digest(root) != before


def test_digest_ignores_bytecode_and_outside_files(tmp_path):
    root = _tree(tmp_path)
    before = ce.inputs_digest(root)
    (root / "src" / "pkg" / "__pycache__" / "mod.cpython-311.pyc").write_bytes(b"\0" * 16)
    (root / "src" / "pkg" / "stray.pyc").write_bytes(b"\0")
    (root / "src" / "pkg.egg-info").mkdir()                 # written by pip install -e
    (root / "src" / "pkg.egg-info" / "PKG-INFO").write_text("Name: pkg\n")
    (root / "book").mkdir()
    (root / "book" / "chapter.ipynb").write_text("{}")   # a notebook's own code keys the cache
    assert ce.inputs_digest(root) == before


def test_digest_changes_with_the_hash_seed(tmp_path, monkeypatch):
    root = _tree(tmp_path)
    monkeypatch.setenv("PYTHONHASHSEED", "0")
    before = ce.inputs_digest(root)
    monkeypatch.setenv("PYTHONHASHSEED", "1")
    assert ce.inputs_digest(root) != before


def test_cache_path_is_keyed_by_the_digest(tmp_path):
    root = _tree(tmp_path)
    path = ce.cache_path(tmp_path / "_build", root)
    assert path.parent == tmp_path / "_build" / ".jupyter_cache"
    assert path.name == ce.inputs_digest(root)[:ce.DIGEST_CHARS]


def test_artifacts_changed(tmp_path):
    cache, figs = tmp_path / "cache", tmp_path / "figures"
    figs.mkdir()
    (figs / "a.png").write_bytes(b"png")
    assert not ce.artifacts_changed(cache, [figs])            # nothing cached yet
    (cache / "executed").mkdir(parents=True)
    assert ce.artifacts_changed(cache, [figs])                # cached, no record of the files
    (cache / ce.ARTIFACTS_FILE).write_text(__import__("json").dumps(ce.artifacts_state([figs])))
    assert not ce.artifacts_changed(cache, [figs])
    assert not ce.artifacts_changed(cache, [])
    (figs / "a.png").write_bytes(b"other")
    assert ce.artifacts_changed(cache, [figs])
    (figs / "a.png").unlink()
    assert ce.artifacts_changed(cache, [figs])


def _notebook(path: Path, *sources: str) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.cells = [nbformat.v4.new_markdown_cell("# Title")]
    nb.cells += [nbformat.v4.new_code_cell(s) for s in sources]
    nbformat.write(nb, path)
    return path


def _stdout(nb) -> str:
    return "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.outputs if o.output_type == "stream" and o.name == "stdout")


def test_workers_must_be_a_positive_integer(tmp_path):
    for bad in (0, -1, 1.5):
        with pytest.raises(ValueError, match="workers"):
            ce.execute_into_cache([], tmp_path / "cache", workers=bad)


@pytest.mark.slow
def test_execute_into_cache_in_parallel(tmp_path):
    from jupyter_cache import get_cache

    # the kernel sends "chunk " and "end" as two messages; the cache holds one line
    ok = [_notebook(tmp_path / f"nb{i}.ipynb", f"print({i} * 7)",
                    "import os; print(os.path.basename(os.getcwd()))",
                    "import time; print('chunk', end=' ', flush=True); time.sleep(0.3); print('end')")
          for i in range(3)]
    bad = _notebook(tmp_path / "bad.ipynb", "print('before')", "raise ValueError('no such cell')")
    cache_dir, figs = tmp_path / "cache", tmp_path / "figs"
    done = ce.execute_into_cache([*ok, bad], cache_dir, workers=2, timeout=120,
                                 artifacts=[figs], report=lambda msg: None)
    assert sorted(done.seconds) == sorted(map(str, ok))
    assert list(done.failed) == [str(bad)] and "no such cell" in done.failed[str(bad)]
    cache = get_cache(str(cache_dir))
    for i, path in enumerate(ok):   # myst-nb's own lookup finds each, executed in its folder
        _, merged = cache.merge_match_into_notebook(nbformat.read(path, as_version=4))
        assert _stdout(merged) == f"{i * 7}\n{tmp_path.name}\nchunk end\n"
        assert [len(c.outputs) for c in merged.cells if c.cell_type == "code"] == [1, 1, 1]
    with pytest.raises(KeyError):
        cache.match_cache_notebook(nbformat.read(bad, as_version=4))
    assert not ce.artifacts_changed(cache_dir, [figs])
    again = ce.execute_into_cache(ok, cache_dir, workers=2, report=lambda msg: None)
    assert again.seconds == {} and again.failed == {}


def _sphinx_build(src: Path, status: io.StringIO) -> None:
    from sphinx.application import Sphinx

    app = Sphinx(str(src), str(src), str(src / "_build" / "html"), str(src / "_build" / ".doctrees"),
                 "html", status=status, warning=status, freshenv=False)
    app.build()
    assert app.statuscode == 0, status.getvalue()


@pytest.mark.slow
def test_sphinx_build_is_not_stale_after_a_library_change(tmp_path):
    """A notebook whose code does not change shows the new output when a file
    under src/ changes, and nothing is executed when nothing changed."""
    src = tmp_path / "book"
    (src / "src").mkdir(parents=True)
    (src / "src" / "value.txt").write_text("value-one")
    (src / "conf.py").write_text(textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(Path(ce.__file__).parent)!r})
        extensions = ["myst_nb", "cuspidal_execute"]
        nb_execution_mode = "cache"
        nb_execution_raise_on_error = True
        exclude_patterns = ["_build", "src"]
        cuspidal_execution_workers = 2
    """))
    (src / "index.md").write_text("# Index\n\n```{toctree}\nchapter\n```\n")
    _notebook(src / "chapter.ipynb", "print(open('src/value.txt').read())")
    html = src / "_build" / "html" / "chapter.html"

    first = io.StringIO()
    _sphinx_build(src, first)
    assert "value-one" in html.read_text() and "executing 1 notebook" in first.getvalue()

    unchanged = io.StringIO()
    _sphinx_build(src, unchanged)
    assert "executing" not in unchanged.getvalue()

    (src / "src" / "value.txt").write_text("value-two")
    changed = io.StringIO()
    _sphinx_build(src, changed)
    assert "executing 1 notebook" in changed.getvalue()
    text = html.read_text()
    assert "value-two" in text and "value-one" not in text
    caches = [p.name for p in (src / "_build" / ".jupyter_cache").iterdir() if p.is_dir()]
    assert caches == [ce.cache_path(src / "_build", src).name]   # the old digest's cache removed


def test_execution_order_longest_first():
    assert ce.execution_order(["a", "b", "c"], {"a": 3.0, "b": 9.0, "c": 1.0, "x": 99.0}) == ["b", "a", "c"]
    # a time missing: the configured list, then the given order
    assert ce.execution_order(["a", "b", "c", "d"], {"a": 3.0}, first=["d", "b"]) == ["d", "b", "a", "c"]
    assert ce.execution_order(["a", "b"], {}) == ["a", "b"]


def test_config_names_existing_notebooks(repo_root):
    import yaml

    cfg = yaml.safe_load((repo_root / "_config.yml").read_text())["sphinx"]["config"]
    toc = (repo_root / "_toc.yml").read_text()
    for name in cfg["cuspidal_execution_first"]:
        assert (repo_root / name).is_file() and name.removesuffix(".ipynb") in toc, name
    assert cfg["cuspidal_execution_artifacts"] == ["book/figures"]
    assert cfg["cuspidal_execution_workers"] == 2
