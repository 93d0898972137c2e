"""Command-line interface: the only place that reads files, prints or exits.

Exit codes: 0 every check passes, 1 a limit is exceeded, 2 input or usage error,
3 internal error.
"""

from __future__ import annotations

import os
import sys
import tempfile
import traceback
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from footcheck import __version__

EXIT_PASS, EXIT_FAIL, EXIT_INPUT, EXIT_INTERNAL = 0, 1, 2, 3

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Vertical walking-comfort design checks for footbridges.",
)


class Format(str, Enum):
    text = "text"
    json = "json"


def _err(line: str) -> None:
    typer.echo(line, err=True)


def _read(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        _err(f"{path}: error: file not found")
    except IsADirectoryError:
        _err(f"{path}: error: is a directory, expected a YAML file")
    except (OSError, UnicodeDecodeError) as exc:
        _err(f"{path}: error: cannot read file: {exc}")
    return None


def _write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file, so nothing is left half-written."""
    path = path.resolve()
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _internal(exc: BaseException, debug: bool) -> typer.Exit:
    if debug:
        traceback.print_exception(exc, file=sys.stderr)
    _err(f"footcheck: internal error: {type(exc).__name__}: {exc} (rerun with --debug for a traceback)")
    return typer.Exit(EXIT_INTERNAL)


def _emit(text: str, output: Path | None) -> None:
    if output is None:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        _write_atomic(output, text)


@app.command()
def analyse(
    files: Annotated[list[Path], typer.Argument(help="Bridge spec YAML file(s).")],
    format: Annotated[Format, typer.Option("--format", "-f", help="Report format.")] = Format.text,
    output: Annotated[Path | None, typer.Option("--output", "-o",
                                                help="Write the report to this file.")] = None,
    history: Annotated[bool, typer.Option(help="Include acceleration time histories (json).")] = False,
    width: Annotated[int, typer.Option(help="Width of the text report.")] = 120,
    debug: Annotated[bool, typer.Option(help="Show tracebacks of internal errors.")] = False,
) -> None:
    """Check one or more bridges; exit 0 if every check passes, 1 if a limit is exceeded."""
    from footcheck.spec import SpecError, load_spec

    specs, bad = [], False
    for path in files:
        text = _read(path)
        if text is None:
            bad = True
            continue
        try:
            specs.append((str(path), load_spec(text, str(path))))
        except SpecError as exc:
            for p in exc.problems:
                _err(str(p))
            bad = True
        except Exception as exc:  # noqa: BLE001 - a loader bug is internal, not the user's
            raise _internal(exc, debug) from None
    if bad:
        raise typer.Exit(EXIT_INPUT)
    try:
        from footcheck.analysis import analyse as run
        from footcheck.problem import build_problem
        from footcheck.render import RENDERERS
        from footcheck.report import Report

        report = Report(tuple(run(build_problem(spec), file) for file, spec in specs))
        text = RENDERERS[format.value](report, history=history, width=width,
                                       color=output is None and sys.stdout.isatty())
        _emit(text, output)
    except Exception as exc:  # noqa: BLE001 - the shell's last line of defence
        raise _internal(exc, debug) from None
    raise typer.Exit(EXIT_FAIL if report.status == "fail" else EXIT_PASS)


@app.command()
def criteria() -> None:
    """List the named comfort criteria with their sources."""
    from footcheck.criteria.limits import CRITERIA

    for c in CRITERIA.values():
        screen = f"; check needed when {c.screening_text}" if c.screening_text else ""
        typer.echo(f"{c.id:18s} {c.limit_text:24s} {c.source}{screen}")


@app.command()
def methods() -> None:
    """List the registered methods."""
    from footcheck.solvers.registry import SOLVERS

    for name, s in SOLVERS.items():
        typer.echo(f"{name:14s} {s.title} (load cases: {', '.join(s.load_cases)})")


def _version(value: bool) -> None:
    if value:
        typer.echo(f"footcheck {__version__}")
        raise typer.Exit(EXIT_PASS)


@app.callback()
def _root(
    version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                          help="Show the version and exit.")] = False,
) -> None:
    pass


def main() -> None:
    """Console-script entry point: usage errors become one line on stderr and exit 2."""
    # footcheck's matrices are small: BLAS threads only add overhead (set before numpy loads)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    try:
        code = app(standalone_mode=False)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    except typer.Abort:
        _err("footcheck: aborted")
        sys.exit(EXIT_INPUT)
    except Exception as exc:  # typer's (vendored click's) UsageError, duck-typed
        if not callable(getattr(exc, "format_message", None)):
            raise
        ctx = getattr(exc, "ctx", None)
        message = exc.format_message().replace("Value error, ", "")
        if not message and ctx is not None:  # bare `footcheck`: show the help
            _err(ctx.get_help())
            sys.exit(EXIT_INPUT)
        hint = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
        _err(f"footcheck: error: {message}{hint}")
        sys.exit(EXIT_INPUT)
    sys.exit(code if isinstance(code, int) else EXIT_PASS)
