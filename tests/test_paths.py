from pathlib import Path

import pytest

from cuspidal.base import paths


def test_root_holds_project(repo_root):
    assert (repo_root / "pyproject.toml").is_file()
    assert (repo_root / "data").is_dir()
    assert paths.data_dir() == repo_root / "data"
    assert paths.book_dir() == repo_root / "book"


def test_env_override(tmp_path, monkeypatch):
    (tmp_path / "data").mkdir()
    monkeypatch.setenv(paths.ENV_VAR, str(tmp_path))
    assert paths.root() == tmp_path.resolve()
    assert paths.data_file("cells.csv") == tmp_path.resolve() / "data" / "cells.csv"
    fig = paths.figure_file("fig-1-test", "svg")
    assert fig == tmp_path.resolve() / "book" / "figures" / "fig-1-test.svg"
    assert fig.parent.is_dir()


def test_env_override_must_exist(tmp_path, monkeypatch):
    monkeypatch.setenv(paths.ENV_VAR, str(tmp_path / "nope"))
    with pytest.raises(FileNotFoundError):
        paths.root()


@pytest.mark.parametrize("bad", ["", "a/b", "..", "x\\y"])
def test_bare_names_only(bad):
    with pytest.raises(ValueError):
        paths.data_file(bad)


def test_unknown_figure_format():
    with pytest.raises(ValueError):
        paths.figure_file("x", "jpg")


def test_save_figure_writes_stable_files(tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    from cuspidal.plotting import save_figure, use_book_style

    (tmp_path / "data").mkdir()
    monkeypatch.setenv(paths.ENV_VAR, str(tmp_path))
    use_book_style()

    def draw():
        fig, ax = plt.subplots()
        ax.plot([0, 1, 2], [0, 1, 0])
        out = save_figure(fig, "fig-test")
        plt.close(fig)
        return {ext: Path(p).read_bytes() for ext, p in out.items()}

    first, second = draw(), draw()
    assert set(first) == {"pdf", "svg", "png"}
    for ext in first:
        assert first[ext] == second[ext], f"{ext} output is not byte-stable"
    assert b"<dc:date>" not in first["svg"]
    assert (tmp_path / "book" / "figures" / "fig-test.pdf").is_file()
