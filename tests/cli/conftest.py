"""Shared helpers for the CLI tests: run ``footcheck`` in-process and split its output."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest
from typer.testing import CliRunner

from footcheck.cli import app

HERE = Path(__file__).parent
BAD = HERE / "bad_inputs"
GOOD = HERE / "good_inputs"
FAIL = HERE / "fail_inputs"


@dataclass(frozen=True)
class Run:
    """The triple every CLI test asserts: exit code, stdout, stderr."""

    code: int
    out: str
    err: str

    @property
    def err_lines(self) -> list[str]:
        return self.err.splitlines()


@pytest.fixture
def cli():
    """``cli(*args) -> Run``, invoking the typer app in-process."""

    def run(*args: str | Path) -> Run:
        result = CliRunner().invoke(app, [str(a) for a in args])
        return Run(result.exit_code, result.stdout, result.stderr)

    return run
