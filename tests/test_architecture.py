"""Layer rules of the brief: only the CLI prints, exits or touches files; the core imports
neither typer nor rich (render/ may import rich to draw tables)."""

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "footcheck"
SHELL = {PKG / "cli.py", PKG / "__main__.py"}
CORE = sorted(p for p in PKG.rglob("*.py") if p not in SHELL)


def imported(tree: ast.AST) -> set[str]:
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module.split(".")[0])
    return names


def calls(tree: ast.AST) -> set[str]:
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            if isinstance(f, ast.Name):
                out.add(f.id)
            elif isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name):
                out.add(f"{f.value.id}.{f.attr}")
    return out


@pytest.mark.parametrize("path", CORE, ids=lambda p: str(p.relative_to(PKG)))
def test_core_module_is_pure(path):
    tree = ast.parse(path.read_text())
    banned = {"typer", "click"} | (set() if path.parent.name == "render" else {"rich"})
    assert not imported(tree) & banned
    assert not calls(tree) & {"print", "open", "input", "sys.exit", "exit", "os.remove"}
    for node in ast.walk(tree):  # no file writes through pathlib either
        if isinstance(node, ast.Attribute):
            assert node.attr not in {"write_text", "write_bytes", "savefig"} or (
                path.name == "plot.py" and node.attr == "savefig"
            )


#: Layers of the core, lowest first: a module may import only from its own layer or below
#: (data flows YAML -> spec -> problem -> solvers -> checks -> report -> render -> CLI).
LAYERS = {
    0: {"__init__", "arrays", "capabilities", "units", "errors", "provenance", "execute", "lazy"},
    1: {"dynamics", "loads", "criteria"},
    2: {"fe", "spectrum", "spec"},
    3: {"basis", "codes", "config"},
    4: {"problem"},
    5: {"solvers", "stochastic"},
    6: {"report"},
    7: {"analysis", "batch", "sweep"},
    8: {"render", "figures"},
    9: {"cli", "__main__"},
}
RANK = {name: rank for rank, names in LAYERS.items() for name in names}


def unit_of(path: Path) -> str:
    """Top-level package or module of ``path`` below footcheck/ (``__init__`` for the root)."""
    rel = path.relative_to(PKG)
    return (
        rel.parts[0].removesuffix(".py")
        if len(rel.parts) > 1 or rel.stem != "__init__"
        else "__init__"
    )


def footcheck_imports(tree: ast.AST) -> set[str]:
    """The footcheck units a module imports (``from footcheck import __version__`` -> root)."""
    out = set()
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        for n in names:
            parts = n.split(".")
            if parts[0] == "footcheck":
                out.add(parts[1] if len(parts) > 1 else "__init__")
    return out


ALL = sorted(PKG.rglob("*.py"))


def test_every_unit_has_a_layer():
    assert {unit_of(p) for p in ALL} <= set(RANK), "add new packages to LAYERS"


@pytest.mark.parametrize("path", ALL, ids=lambda p: str(p.relative_to(PKG)))
def test_imports_run_down_the_layers(path):
    me = unit_of(path)
    up = {u for u in footcheck_imports(ast.parse(path.read_text())) if RANK.get(u, -1) > RANK[me]}
    assert not up, f"{path.relative_to(PKG)} ({me}, layer {RANK[me]}) imports upward: {up}"


def test_no_import_cycle_between_units():
    graph: dict[str, set[str]] = {}
    for p in ALL:
        me = unit_of(p)
        graph.setdefault(me, set()).update(footcheck_imports(ast.parse(p.read_text())) - {me})
    seen, stack = set(), []

    def visit(u: str) -> None:
        assert u not in stack, f"import cycle: {' -> '.join([*stack[stack.index(u) :], u])}"
        if u in seen:
            return
        stack.append(u)
        for v in sorted(graph.get(u, ())):
            visit(v)
        stack.pop()
        seen.add(u)

    for u in sorted(graph):
        visit(u)
