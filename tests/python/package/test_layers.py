"""The package's layers (stewart_cosim/__init__.py, LAYERS): every import of every module,
also those inside functions, read with ast; none may reach a later layer, none may close
a cycle, and no module is imported under a one-letter alias."""

from __future__ import annotations

import ast
import pathlib

import pytest

import fmu_harness

PACKAGE_DIR = fmu_harness.REPO / "python" / "stewart_cosim"


def modules(package_dir: pathlib.Path) -> dict[str, pathlib.Path]:
    """{dotted module name: file} of the package at `package_dir` (a package is its __init__)."""
    name = package_dir.name
    out = {}
    for path in sorted(package_dir.rglob("*.py")):
        parts = [name, *path.relative_to(package_dir).with_suffix("").parts]
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def layers(package_dir: pathlib.Path) -> tuple:
    """The LAYERS tuple of the package's __init__.py, read without importing it."""
    tree = ast.parse((package_dir / "__init__.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "LAYERS" for t in node.targets):
            return ast.literal_eval(node.value)
    raise AssertionError(f"{package_dir}/__init__.py declares no LAYERS")


def imports(package_dir: pathlib.Path) -> dict[str, set[str]]:
    """{module: the package's modules it imports}; `from . import x` counts as the
    submodule x where x is one, else as the package it names."""
    known = modules(package_dir)
    graph = {}
    for name, path in known.items():
        is_package = path.name == "__init__.py"
        here = name.split(".") if is_package else name.split(".")[:-1]
        found = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = here[: len(here) - (node.level - 1)]
                    module = ".".join(base + ([node.module] if node.module else []))
                else:
                    module = node.module or ""
                targets = [f"{module}.{a.name}" if f"{module}.{a.name}" in known else module for a in node.names]
            else:
                continue
            for t in targets:
                # `import a.b.c` imports a, a.b and a.b.c: the deepest one of the package's counts.
                while t and t not in known:
                    t = t.rpartition(".")[0]
                if t and t != name:
                    found.add(t)
        graph[name] = found
    return graph


def aliases(package_dir: pathlib.Path) -> list[str]:
    """Every `import … as X` with a one-letter X, as "file:line: text"."""
    out = []
    for name, path in modules(package_dir).items():
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                for a in node.names:
                    if a.asname is not None and len(a.asname) == 1:
                        out.append(f"{path.relative_to(package_dir)}:{node.lineno}: {a.name} as {a.asname}")
    return out


def layer_of(module: str, layer_table: tuple) -> int | None:
    """The index of the layer holding `module` (by its first name below the package)."""
    parts = module.split(".")
    if len(parts) == 1:
        return None  # the package itself: its __init__ declares the layers, imports nothing
    for i, members in enumerate(layer_table):
        if parts[1] in members:
            return i
    raise AssertionError(f"{module} is in no layer of LAYERS: add it to one")


def upward(graph: dict, layer_table: tuple) -> list[str]:
    out = []
    for source, targets in sorted(graph.items()):
        low = layer_of(source, layer_table)
        for target in sorted(targets):
            high = layer_of(target, layer_table)
            if low is None or high is None or high > low:
                out.append(f"{source} (layer {low}) imports {target} (layer {high})")
    return out


def cycles(graph: dict) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_module_imports_a_later_layer():
    graph = imports(PACKAGE_DIR)
    assert len(graph) > 20 and sum(map(len, graph.values())) > 40, "the walk found too few imports to mean anything"
    assert upward(graph, layers(PACKAGE_DIR)) == []


def test_the_co_simulation_core_imports_nothing_of_the_project():
    graph = imports(PACKAGE_DIR)
    core = {m for m in graph if m.startswith("stewart_cosim.cosim")}
    assert "stewart_cosim.cosim.master" in core and "stewart_cosim.cosim.ssp" in core
    assert {t for m in core for t in graph[m]} <= core


def test_no_import_cycle():
    assert cycles(imports(PACKAGE_DIR)) == []


def test_no_one_letter_module_alias():
    assert aliases(PACKAGE_DIR) == []


def test_main_calls_cli_and_cli_never_imports_main():
    graph = imports(PACKAGE_DIR)
    assert "stewart_cosim.cli" in graph["stewart_cosim.__main__"]
    assert not any("__main__" in t for m, ts in graph.items() for t in ts)


def _package(tmp_path, files: dict) -> pathlib.Path:
    root = tmp_path / "pkg"
    for rel, text in {"__init__.py": 'LAYERS = (("low",), ("high",))\n', **files}.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return root


@pytest.mark.parametrize("statement", ["from ..high import b", "from ..high.b import thing", "import pkg.high.b"])
def test_the_walk_catches_an_injected_upward_import_even_inside_a_function(tmp_path, statement):
    root = _package(tmp_path, {"low/__init__.py": "", "low/a.py": f"def f():\n    {statement}\n",
                               "high/__init__.py": "", "high/b.py": "from ..low import a\nthing = 1\n"})
    graph = imports(root)
    assert graph["pkg.low.a"] == {"pkg.high.b"}
    assert upward(graph, layers(root)) == ["pkg.low.a (layer 0) imports pkg.high.b (layer 1)"]
    assert cycles(graph) == [["pkg.high.b", "pkg.low.a"]]


def test_the_walk_catches_a_cycle_within_a_layer_and_a_one_letter_alias(tmp_path):
    root = _package(tmp_path, {"low/__init__.py": "", "low/a.py": "from . import b as B\n",
                               "low/b.py": "def g():\n    from .a import f\n"})
    graph = imports(root)
    assert upward(graph, layers(root)) == []
    assert cycles(graph) == [["pkg.low.a", "pkg.low.b"]]
    assert aliases(root) == ["low/a.py:1: b as B"]
