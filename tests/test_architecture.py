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
