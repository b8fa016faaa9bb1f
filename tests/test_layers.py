"""The library's layers (ARCHITECTURE.md): imports go only downwards, at the top.

The layer of every module is read from the table of ``ARCHITECTURE.md``, so the
document and the code cannot drift apart: a module missing from the table, an
import of a higher layer, an import inside a function, or a circle fails here.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "cuspidal"


def _layers() -> tuple[dict[str, int], set[tuple[str, str]]]:
    """``package -> layer`` and the ``(package, module)`` pairs, from the table
    of ARCHITECTURE.md (a row ``| 3 `cad/` | `roots`, ... |`` opens a layer)."""
    layers: dict[str, int] = {}
    listed: set[tuple[str, str]] = set()
    package = None
    for line in (ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8").splitlines():
        cols = [c.strip() for c in line.strip().strip("|").split("|")]
        is_rule = all(c and set(c) <= {"-", " ", ":"} for c in cols)
        if len(cols) < 3 or not line.lstrip().startswith("|") or is_rule:
            continue
        head = re.match(r"(\d+)\s+`([a-z_]+)/`", cols[0])
        if head:
            package = head.group(2)
            layers[package] = int(head.group(1))
        if package is None:
            continue
        for name in re.findall(r"`([a-z_0-9]+)/?`", cols[1]):
            listed.add((package, name))
    return layers, listed


def _module_name(path: Path) -> str:
    rel = path.relative_to(PKG).with_suffix("")
    parts = [p for p in rel.parts if p != "__init__"]
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    return {
        _module_name(p): p
        for p in sorted(PKG.rglob("*.py"))
        if _module_name(p) not in ("", "__main__")
    }


def _top(name: str) -> str:
    """The layer of a module is its top-level subpackage: ``cad.roots`` and
    ``studies.dense_atlas.grid`` belong to ``cad`` and ``studies``."""
    return name.split(".")[0]


def _lazy_table(tree: ast.Module) -> tuple[dict[str, tuple[str, ...]], int] | None:
    """The face's table ``_LAZY`` (module -> names, :mod:`cuspidal.base.lazy`)
    and its line, or None."""
    for node in tree.body:
        target = node.target if isinstance(node, ast.AnnAssign) else (
            node.targets[0] if isinstance(node, ast.Assign) and len(node.targets) == 1 else None)
        if isinstance(target, ast.Name) and target.id == "_LAZY":
            return ast.literal_eval(node.value), node.lineno
    return None


def _lazy_imports(name: str, path: Path, tree: ast.Module) -> list[tuple[str, int]]:
    """The modules of a face's lazy table, read as imports at the top of the
    face: ``{".locate": ("locate_cell",)}`` in ``cad/__init__`` is ``from
    .locate import locate_cell`` deferred to first use, so the layer and circle
    checks hold for it as for an import."""
    found = _lazy_table(tree)
    if found is None:
        return []
    table, line = found
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    out = []
    for module in table:
        level = len(module) - len(module.lstrip("."))
        if level:
            base = package[: len(package) - level + 1]
            out.append((".".join([*base, module.lstrip(".")]), line))
        else:
            out.append((module.removeprefix("cuspidal").lstrip("."), line))
    return out


def _imports(name: str, path: Path) -> list[tuple[str, int, bool]]:
    """``(imported cuspidal module, line, at module level)`` for one file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name.split(".")[:-1] if path.name != "__init__.py" else name.split(".")
    top_level = {id(n) for n in tree.body}
    for node in tree.body:  # imports under ``if TYPE_CHECKING:`` count as module level
        if isinstance(node, ast.If):
            top_level.update(id(n) for n in node.body)
    found = [(target, line, True) for target, line in _lazy_imports(name, path, tree)]
    for node in ast.walk(tree):
        targets: list[str] = []
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                mod = ".".join([*base, node.module] if node.module else base)
                if node.module is None or not mod:
                    targets = [".".join([*base, a.name]) for a in node.names]
                else:
                    targets = [mod]
            elif node.module and node.module.split(".")[0] == "cuspidal":
                targets = [node.module.removeprefix("cuspidal").lstrip(".")]
        elif isinstance(node, ast.Import):
            targets = [
                a.name.removeprefix("cuspidal").lstrip(".")
                for a in node.names
                if a.name.split(".")[0] == "cuspidal"
            ]
        for t in targets:
            if t:
                found.append((t, node.lineno, id(node) in top_level))
    return found


LAYERS, LISTED = _layers()
MODULES = _modules()
#: The subpackages whose ``__init__`` is the face of a subsystem (``cad.locate_cell``,
#: ``plotting.save_figure``); every other package's ``__init__`` is a docstring only.
FACADES = {"cad", "criteria", "plotting", "explorer", "studies.dense_atlas"}


def test_architecture_lists_every_module():
    """Every module sits in a subpackage of the table, listed under it; the
    package root holds only ``__init__`` and ``__main__``."""
    unlisted = sorted(
        m
        for m in MODULES
        if m not in LAYERS
        and not m.endswith("__main__")
        and ("." not in m or tuple(m.split(".")[:2]) not in LISTED)
    )
    assert not unlisted, f"modules missing from the table of ARCHITECTURE.md: {unlisted}"
    stale = sorted(f"{p}.{m}" for p, m in LISTED if f"{p}.{m}" not in MODULES)
    assert not stale, f"the table of ARCHITECTURE.md lists missing modules: {stale}"


def test_architecture_table_is_parsed():
    # the bottom and the top of the stack, so that a broken parser cannot pass
    assert LAYERS["base"] == 0
    assert LAYERS["cli"] > LAYERS["classification"] > LAYERS["model"]
    assert ("base", "tolerances") in LISTED and ("cad", "roots") in LISTED


@pytest.mark.parametrize(
    "package", sorted(p for p in MODULES if MODULES[p].name == "__init__.py" and p not in FACADES)
)
def test_package_init_is_a_docstring(package):
    tree = ast.parse(MODULES[package].read_text(encoding="utf-8"))
    assert ast.get_docstring(tree), f"{package}/__init__.py has no docstring"
    code = [n for n in tree.body[1:]]
    assert not code, f"{package}/__init__.py holds code (line {code[0].lineno}): a shim"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_go_down_and_sit_at_the_top(name):
    here = _top(name)
    problems = []
    for target, line, at_top in _imports(name, MODULES[name]):
        there = _top(target)
        if there == here:
            continue
        if not at_top:
            problems.append(f"line {line}: import of {target} inside a function or class")
        if there in LAYERS and here in LAYERS and LAYERS[there] > LAYERS[here]:
            problems.append(
                f"line {line}: {name} (layer {LAYERS[here]}) imports {target} "
                f"(layer {LAYERS[there]})"
            )
    assert not problems, "\n".join(problems)


def test_no_import_circle():
    graph: dict[str, set[str]] = {}
    for name, path in MODULES.items():
        graph.setdefault(name, set())
        for target, _, _ in _imports(name, path):
            if target in MODULES and target != name:
                graph[name].add(target)
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == 1:
                cycle = stack[stack.index(m):] + [m]
                raise AssertionError("import circle: " + " -> ".join(cycle))
            if m not in state:
                visit(m)
        stack.pop()
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_import_of_the_package_facade(name):
    """Modules import the modules below them, not the names that the package
    ``__init__`` re-exports (it imports nearly everything): ``from cuspidal
    import classify`` would hide an upward import and invite a circle.  Only
    ``__version__`` may be taken from the package (by ``cli``)."""
    path = MODULES[name]
    depth = len(name.split(".")) + (path.name == "__init__.py")  # dots that lead to the package root
    bad = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import) and any(a.name == "cuspidal" for a in node.names):
            bad.append(f"line {node.lineno}: import cuspidal")
        if not isinstance(node, ast.ImportFrom):
            continue
        root = (node.level == 0 and node.module == "cuspidal") or (node.level == depth and node.module is None)
        if not root:
            continue
        facade_names = {a.name for a in node.names} - set(LAYERS) - {"__version__"}
        if facade_names:
            bad.append(f"line {node.lineno}: takes {sorted(facade_names)} from the package facade")
    assert not bad, "\n".join(bad)


#: The package faces that hold a lazy table: the package itself and :data:`FACADES`.
LAZY_FACES = {"", *FACADES}


def _face_path(face: str) -> Path:
    return PKG.joinpath(*face.split("."), "__init__.py") if face else PKG / "__init__.py"


def test_lazy_getattr_only_in_faces():
    """A module ``__getattr__`` (PEP 562) that imports hides imports from this
    test: only the faces may have one, the one that
    :func:`cuspidal.base.lazy.attach` makes from their table ``_LAZY`` (read
    above as imports)."""
    bad = []
    for name, path in [*MODULES.items(), ("", PKG / "__init__.py")]:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        defines = [  # a __getattr__ of the module's own values (studies.examples) hides no import
            n for n in tree.body
            if isinstance(n, ast.FunctionDef) and n.name == "__getattr__"
            and any(isinstance(m, (ast.Import, ast.ImportFrom))
                    or (isinstance(m, ast.Call) and getattr(m.func, "attr", getattr(m.func, "id", None))
                        in ("import_module", "__import__"))
                    for m in ast.walk(n))
        ]
        assigns = [
            n for n in tree.body
            if isinstance(n, ast.Assign)
            and any(isinstance(e, ast.Name) and e.id == "__getattr__"
                    for t in n.targets for e in (t.elts if isinstance(t, ast.Tuple) else [t]))
        ]
        if defines:
            bad.append(f"{name or 'cuspidal'}: a __getattr__ that imports (use cuspidal.base.lazy.attach)")
        if assigns and (name not in LAZY_FACES or _lazy_table(tree) is None):
            bad.append(f"{name or 'cuspidal'}: a lazy __getattr__ outside a face's _LAZY table")
        for n in assigns:
            call = n.value
            ok = (isinstance(call, ast.Call) and getattr(call.func, "id", None) == "attach"
                  and [getattr(a, "id", None) for a in call.args] == ["__name__", "_LAZY"])
            if not ok:
                bad.append(f"{name or 'cuspidal'} line {n.lineno}: __getattr__ not attach(__name__, _LAZY)")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("face", sorted(LAZY_FACES))
def test_lazy_table_is_the_public_face(face):
    """The table of a face is its ``__all__`` (every public name, nothing
    else), every name is defined by the module it names, and no name is also a
    submodule of the face (importing the submodule would hide the name)."""
    import importlib

    path = _face_path(face)
    found = _lazy_table(ast.parse(path.read_text(encoding="utf-8")))
    assert found is not None, f"{face or 'cuspidal'}/__init__.py has no _LAZY table"
    table, _ = found
    names = [n for names in table.values() for n in names]
    package = "cuspidal" + (f".{face}" if face else "")
    mod = importlib.import_module(package)
    public = set(mod.__all__) | ({"__version__"} if not face else set())
    assert sorted(names) == sorted(public), f"{package}: _LAZY and __all__ differ"
    submodules = {p.stem for p in path.parent.glob("*.py")} | {
        p.parent.name for p in path.parent.glob("*/__init__.py")}
    assert not set(names) & submodules, f"{package}: a lazy name is also a submodule"
    for module, defined in table.items():
        source = importlib.import_module(module, package)
        for n in defined:
            assert getattr(mod, n) is getattr(source, n), f"{package}.{n} is not {module}.{n}"
