"""Command-line interface: the only place that reads files, prints or exits.

Exit codes: 0 every check passes, 1 a limit is exceeded, 2 input or usage error,
3 internal error.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import stat
import sys
import tempfile
import traceback
import warnings
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from footcheck import __version__

EXIT_PASS, EXIT_FAIL, EXIT_INPUT, EXIT_INTERNAL = 0, 1, 2, 3

_APP = {
    "pretty_exceptions_enable": False,
    "help": "Vertical walking-comfort design checks for footbridges.",
}
app = typer.Typer(**_APP)


class Format(str, Enum):
    text = "text"
    json = "json"
    markdown = "markdown"
    github = "github"
    html = "html"
    junit = "junit"
    sarif = "sarif"


def _err(line: str) -> None:
    """One line on stderr: control characters shown as escapes, never a crash on encoding."""
    _write_text(sys.stderr, _safe(line) + "\n")


_CONTROL = re.compile(r"[\x00-\x08\x0a-\x1f\x7f-\x9f]")  # all but TAB: one line stays one


def _safe(text: str) -> str:
    """``text`` with control characters (ESC, CR, ...) written as ``\\xNN`` escapes."""
    return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}", text)


#: ASCII stand-ins for the non-ASCII characters footcheck's own reports use
_ASCII = str.maketrans(
    {
        "₁": "1",
        "²": "^2",
        "³": "^3",
        "⁴": "^4",
        "ζ": "zeta",
        "—": "-",
        "–": "-",
        "×": "x",
        "≤": "<=",
        "≥": ">=",
        "·": "*",
        "µ": "u",
        "±": "+/-",
        "̄": "",
        "─": "-",
        "━": "-",
        "│": "|",
        "┃": "|",
        "┌": "+",
        "┐": "+",
        "└": "+",
        "┘": "+",
        "├": "+",
        "┤": "+",
        "┬": "+",
        "┴": "+",
        "┼": "+",
        "╭": "+",
        "╮": "+",
        "╰": "+",
        "╯": "+",
        "═": "=",
        "║": "|",
        "╔": "+",
        "╗": "+",
        "╚": "+",
        "╝": "+",
        "╞": "+",
        "╡": "+",
        "╪": "+",
        "°": " deg",
        "φ": "phi",
        "α": "alpha",
        "π": "pi",
    }
)


def _write_text(stream, text: str) -> None:
    """Write ``text`` to ``stream``; where its encoding cannot hold a character (a cp1252
    console), ASCII stand-ins, then ``?``, replace it: never a UnicodeEncodeError."""
    encoding = getattr(stream, "encoding", None) or "utf-8"
    try:
        text.encode(encoding)
    except UnicodeEncodeError:
        text = text.translate(_ASCII).encode(encoding, errors="replace").decode(encoding)
    except LookupError:
        pass
    stream.write(text)
    stream.flush()


#: the largest spec file read by default (bytes); ``--max-size`` raises it
MAX_SPEC_BYTES = 1 << 20


def _read_text(path: Path, max_size: int = MAX_SPEC_BYTES) -> tuple[str | None, str]:
    """``(text, "")`` of a spec file, or ``(None, the problem line)``. A FIFO, a device or a
    directory is refused without reading it (no blocking read); so is a file over
    ``max_size`` bytes."""
    name = _safe(str(path))
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        return None, f"{name}: error: file not found"
    except IsADirectoryError:
        return None, f"{name}: error: is a directory, expected a YAML file"
    except OSError as exc:
        return None, f"{name}: error: cannot read file: {exc.strerror or exc}"
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            return None, f"{name}: error: is a directory, expected a YAML file"
        if not stat.S_ISREG(st.st_mode):
            return None, f"{name}: error: not a regular file (a FIFO, socket or device)"
        if st.st_size > max_size:
            return None, (
                f"{name}: error: the file has {st.st_size} bytes, more than the {max_size} "
                "allowed (raise it with --max-size)"
            )
        with os.fdopen(fd, "rb", closefd=True) as fh:
            fd = -1
            data = fh.read(max_size + 1)
        if len(data) > max_size:
            return None, f"{name}: error: the file has more than the {max_size} bytes allowed"
        return data.decode("utf-8"), ""
    except UnicodeDecodeError as exc:
        return None, (
            f"{name}: error: cannot read file: not UTF-8 text ({exc.reason} at byte {exc.start})"
        )
    except OSError as exc:
        return None, f"{name}: error: cannot read file: {exc.strerror or exc}"
    finally:
        if fd >= 0:
            os.close(fd)
    return None, f"{name}: error: cannot read file"


def _read(path: Path, max_size: int = MAX_SPEC_BYTES) -> str | None:
    """The text of a spec file, or None after its one error line (:func:`_read_text`)."""
    text, problem = _read_text(path, max_size)
    if text is None:
        _err(problem)
    return text


@dataclasses.dataclass(frozen=True)
class _ReadProblem:
    """A spec file that cannot be read (no position)."""

    file: str
    line_text: str
    line: int = 0
    col: int = 0
    path: str = ""

    @property
    def message(self) -> str:
        return self.line_text.split(": error: ", 1)[-1]

    def __str__(self) -> str:
        return self.line_text


# ---------------------------------------------------------------- output targets


def _check_outputs(targets: list[tuple[str, Path | None]], inputs: list[Path]) -> None:
    """Refuse, before any work, an output that cannot be written, that is an input of the
    run, or that another output of the run also names (:class:`_Usage`)."""
    seen: dict[str, str] = {}
    ins = {_identity(p) for p in inputs}
    for option, path in targets:
        if path is None:
            continue
        shown = _safe(str(path))
        if _is_stream(path):
            continue
        parent = path.resolve().parent
        if not parent.is_dir():
            raise _Usage(f"{option} {shown}: directory {_safe(str(parent))} does not exist")
        if path.is_dir():
            raise _Usage(f"{option} {shown}: is a directory")
        ident = _identity(path)
        if ident in ins:
            raise _Usage(f"{option} {shown}: is an input of this run; it would be overwritten")
        if ident in seen:
            raise _Usage(f"{option} {shown}: {seen[ident]} writes to the same file")
        seen[ident] = option
        if path.exists() and not os.access(path, os.W_OK):
            raise _Usage(f"{option} {shown}: is not writable")
        if not path.exists() and not os.access(parent, os.W_OK | os.X_OK):
            raise _Usage(f"{option} {shown}: directory {_safe(str(parent))} is not writable")


def _identity(path: Path) -> str:
    """A key that two names of one file share (device and inode if it exists)."""
    try:
        st = path.stat()
        return f"{st.st_dev}:{st.st_ino}"
    except OSError:
        return str(path.resolve())


def _is_stream(path: Path) -> bool:
    """A FIFO, a device, a socket, or a name under /dev or /proc: written to in place."""
    if str(path).startswith(("/dev/", "/proc/")):
        return True
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def _commit(outputs: list[tuple[Path, str | bytes]]) -> None:
    """Write every output of a run, all or nothing: each regular file through a temporary
    file in its folder, renamed over the target only once every temporary file is written
    (an existing file keeps its mode); a FIFO, a device or /dev/stdout is written to, never
    replaced by a file."""
    staged: list[tuple[str, Path]] = []
    streams: list[tuple[Path, bytes]] = []
    try:
        for path, data in outputs:
            raw = data.encode("utf-8") if isinstance(data, str) else data
            if _is_stream(path):
                streams.append((path, raw))
                continue
            target = path.resolve()
            fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
            staged.append((tmp, target))
            with os.fdopen(fd, "wb") as fh:
                fh.write(raw)
            try:
                mode = stat.S_IMODE(target.stat().st_mode)  # keep an existing file's mode
            except OSError:
                umask = os.umask(0)
                os.umask(umask)
                mode = 0o666 & ~umask  # what open() would have made
            os.chmod(tmp, mode)
        for tmp, target in staged:
            os.replace(tmp, target)
        staged = []
        for path, raw in streams:
            _write_stream(path, raw)
    finally:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)


def _write_stream(path: Path, raw: bytes) -> None:
    """Write to a FIFO or device in place; a FIFO nobody reads is an error, not a hang."""
    fd = os.open(path, os.O_WRONLY | getattr(os, "O_NONBLOCK", 0))
    try:
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        view = memoryview(raw)
        while view:
            view = view[os.write(fd, view) :]
    finally:
        os.close(fd)


def _write_atomic(path: Path, data: str | bytes) -> None:
    """Write one output (:func:`_commit`)."""
    _commit([(path, data)])


#: the most problems printed for one file; the rest are counted on one more line
MAX_PROBLEMS = 50


def _load_spec_file(path: Path, debug: bool, max_size: int = MAX_SPEC_BYTES):
    """``(text, spec)`` of a spec file, or None after printing its problems (one line each,
    at most :data:`MAX_PROBLEMS`, then a count of the rest)."""
    from footcheck.spec import SpecError, load_spec

    text = _read(path, max_size)
    if text is None:
        return None
    try:
        return text, load_spec(text, str(path))
    except SpecError as exc:
        _print_problems(exc.problems)
        return None
    except (MemoryError, RecursionError) as exc:
        _err(f"{_safe(str(path))}:1:1: error: {_too_big(exc)}")
        return None
    except Exception as exc:  # noqa: BLE001 - a loader bug is internal, not the user's
        raise _internal(exc, debug) from None


def _print_problems(problems: list, github: bool = False) -> None:
    """Input problems: one line each on stderr (at most :data:`MAX_PROBLEMS`, then a count
    of the rest); under github also annotations on stdout."""
    by_file: dict[str, list] = {}
    for p in problems:
        by_file.setdefault(p.file, []).append(p)
    shown = []
    for group in by_file.values():
        shown += group[:MAX_PROBLEMS]
        for p in group[:MAX_PROBLEMS]:
            _err(str(p))
        if len(group) > MAX_PROBLEMS:
            p = group[MAX_PROBLEMS]
            _err(
                f"{p.file}:{p.line}:{p.col}: error: and {len(group) - MAX_PROBLEMS} more "
                f"problem(s) in this file (the first {MAX_PROBLEMS} are shown)"
            )
    if github:
        from footcheck.render.github import render_github_problems

        _write_text(sys.stdout, render_github_problems(shown))


def _too_big(exc: BaseException) -> str:
    what = "memory" if isinstance(exc, MemoryError) else "nesting"
    return (
        f"the input needs more {what} than footcheck can give it ({type(exc).__name__}); "
        "make the model smaller"
    )


def _internal(exc: BaseException, debug: bool) -> typer.Exit:
    if debug:
        traceback.print_exception(exc, file=sys.stderr)
    _err(
        f"footcheck: internal error: {type(exc).__name__}: {str(exc)[:500]} "
        "(rerun with --debug for a traceback)"
    )
    return typer.Exit(EXIT_INTERNAL)


def _usage_exit(exc: Exception) -> typer.Exit:
    _err(f"footcheck: error: {exc}")
    return typer.Exit(EXIT_INPUT)


def _emit(text: str, output: Path | None) -> None:
    if output is None:
        _write_text(sys.stdout, text)
    else:
        _commit([(output, text)])


class _NumericWarnings(warnings.catch_warnings):
    """Numerical-library warnings (numpy's RuntimeWarning) recorded during the analysis,
    then reported as one footcheck line on stderr (shown raw with --debug)."""

    def __init__(self, debug: bool):
        super().__init__(record=True)
        self.debug = debug

    def __enter__(self):
        self.log = super().__enter__()
        warnings.simplefilter("always", RuntimeWarning)
        return self

    def __exit__(self, *exc):
        super().__exit__(*exc)
        numeric = [w for w in self.log if issubclass(w.category, RuntimeWarning)]
        seen = list(dict.fromkeys(str(w.message) for w in numeric))
        if self.debug:
            for w in numeric:
                _write_text(
                    sys.stderr, warnings.formatwarning(w.message, w.category, w.filename, w.lineno)
                )
        elif seen:
            _err(
                f"footcheck: warning: {len(numeric)} numerical warning(s) during the analysis "
                f"({'; '.join(seen[:3])}); check the results (--debug shows them)"
            )
        return False


class FigureFormat(str, Enum):
    png = "png"
    svg = "svg"


class ReportFormat(str, Enum):
    html = "html"
    markdown = "markdown"


def _run_specs(specs, debug: bool):
    """``(Report, problems)`` of loaded specs; exit 2 after listing inputs that cannot be
    analysed (one line each)."""
    from footcheck.analysis import analyse as run
    from footcheck.errors import ModelError
    from footcheck.problem import build_problem
    from footcheck.report import Report
    from footcheck.spec import InputProblem, locate

    bridges, built, problems = [], [], []
    for file, text, spec in specs:
        try:
            problem = build_problem(spec)
            bridges.append(run(problem, file))
            built.append(problem)
        except ModelError as exc:  # valid fields, but an input that cannot be analysed
            problems.append(InputProblem(file, *locate(text, exc.path), exc.path, exc.message))
    if problems:
        for p in problems:
            _err(str(p))
        raise typer.Exit(EXIT_INPUT)
    return Report(tuple(bridges)), built


def _load_all(files: list[Path], debug: bool):
    """``[(file, text, spec)]`` of every file, or exit 2 after listing every problem."""
    loaded = [(str(path), _load_spec_file(path, debug)) for path in files]
    if any(item is None for _, item in loaded):
        raise typer.Exit(EXIT_INPUT)
    return [(file, text, spec) for file, (text, spec) in loaded]


def _need_matplotlib(option: str) -> None:
    """Exit 2 with the install command when matplotlib is missing (before any computing)."""
    from footcheck.figures import PlotUnavailableError, pyplot

    try:
        pyplot()
    except PlotUnavailableError as exc:
        _err(f"footcheck: error: {option}: {exc}")
        raise typer.Exit(EXIT_INPUT) from None


def _dir_target(path: Path, option: str) -> Path:
    if path.exists() and not path.is_dir():
        _err(f"footcheck: error: {option} {path}: exists and is not a directory")
        raise typer.Exit(EXIT_INPUT)
    if not path.resolve().parent.is_dir():
        _err(f"footcheck: error: {option} {path}: directory {path.resolve().parent} does not exist")
        raise typer.Exit(EXIT_INPUT)
    return path


def _bridge_dirs(report) -> list[str]:
    """One folder name per bridge: the spec file's stem, made unique by a suffix."""
    names: list[str] = []
    for k, b in enumerate(report.bridges):
        stem = Path(b.file).stem if b.file else f"bridge-{k + 1}"
        name, n = stem, 2
        while name in names:
            name, n = f"{stem}-{n}", n + 1
        names.append(name)
    return names


def _write_files(folder: Path, files: dict[str, bytes | str]) -> list[Path]:
    """Write ``files`` (relative name -> content) under ``folder``, each atomically."""
    written = []
    for name, data in files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        _write_atomic(path, data)
        written.append(path)
    return written


def _figures(report, problems, fmt: str) -> dict[int, tuple]:
    from footcheck.figures.bridge import bridge_figures

    with warnings.catch_warnings():  # matplotlib layout warnings are not the user's
        warnings.simplefilter("ignore", UserWarning)
        return {
            k: bridge_figures(p, b, fmt)
            for k, (p, b) in enumerate(zip(problems, report.bridges, strict=True))
        }


def _figure_files(report, figures) -> dict[str, bytes]:
    dirs = _bridge_dirs(report)
    return {f"{dirs[k]}/{f.file_name}": f.data for k, figs in figures.items() for f in figs}


def _history_files(report) -> dict[str, str]:
    from footcheck.render.history import history_csv, history_file_name

    dirs = _bridge_dirs(report)
    out = {}
    for k, b in enumerate(report.bridges):
        for r in b.results:
            if r.time is not None and r.acceleration is not None:
                out[f"{dirs[k]}/{history_file_name(r)}"] = history_csv(r, b)
    return out


def _provenance(files: list[Path], command: str, options: dict, figures: bool, timestamp: bool):
    from footcheck.provenance import provenance

    stamp = None
    if timestamp:
        from datetime import UTC, datetime

        stamp = datetime.now(UTC).replace(microsecond=0).isoformat()
    specs = {str(p): p.read_bytes() for p in files}
    return provenance(specs, command, options, figures=figures, timestamp=stamp)


def _links(report, figures, plot_dir: Path, output: Path | None) -> dict[int, dict[str, str]]:
    """Markdown image links to the ``--plot`` files, relative to the report's folder."""
    base = output.resolve().parent if output is not None else Path.cwd()
    dirs = _bridge_dirs(report)
    return {
        k: {
            f.key: os.path.relpath((plot_dir / dirs[k] / f.file_name).resolve(), base) for f in figs
        }
        for k, figs in figures.items()
    }


SPEC_PATTERNS = ("*.yaml", "*.yml")
#: narrowest text report that stays readable (columns)
MIN_WIDTH = 60
#: widest text report (columns)
MAX_WIDTH = 1000
#: text width when stdout is not a terminal and COLUMNS is not set
DEFAULT_WIDTH = 120


class Color(str, Enum):
    auto = "auto"
    always = "always"
    never = "never"


FilesArg = Annotated[
    list[str] | None,
    typer.Argument(help="Spec YAML files or folders (searched for specs); '-' reads stdin."),
]
ConfigOpt = Annotated[
    Path | None,
    typer.Option("--config", help="Use this footcheck.toml / pyproject.toml, not the one found."),
]
NoConfigOpt = Annotated[
    bool, typer.Option("--no-config", help="Ignore project configuration files.")
]
IncludeOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--include", help="Glob of spec files in folders (repeatable). [default: *.yaml, *.yml]"
    ),
]
ExcludeOpt = Annotated[
    list[str] | None,
    typer.Option("--exclude", help="Glob of files or folders to skip (repeatable)."),
]
StdinNameOpt = Annotated[
    str | None, typer.Option("--stdin-filename", help="Name of the spec read from stdin.")
]
QuietOpt = Annotated[bool, typer.Option("--quiet", "-q", help="One line per bridge.")]
VerboseOpt = Annotated[
    bool, typer.Option("--verbose", "-v", help="Also the passing checks and the files written.")
]
DebugOpt = Annotated[bool, typer.Option(help="Show tracebacks of internal errors.")]


def _matches(path: Path, patterns) -> bool:
    from fnmatch import fnmatch

    posix = path.as_posix()
    return any(fnmatch(path.name, p) or fnmatch(posix, p) for p in patterns)


def _spec_inputs(args: list[str], include, exclude) -> list[str]:
    """The spec files named by ``args``: files as given, folders searched (sorted), '-' kept."""
    include = tuple(include or SPEC_PATTERNS)
    exclude = tuple(exclude or ())
    out: list[str] = []
    for arg in args:
        path = Path(arg)
        if arg == "-" or not path.is_dir():
            out.append(arg)
            continue
        found = [
            p
            for p in sorted(path.rglob("*"))
            if p.is_file()
            and _matches(p, include)
            and not _matches(p, exclude)
            and not any(
                part.startswith(".") or _matches(Path(part), exclude)
                for part in p.relative_to(path).parts[:-1]
            )
        ]
        if not found:
            raise _FileUsage(f"{arg}: error: a folder with no spec files ({', '.join(include)})")
        out += [str(p) for p in found]
    return out


class _Configs:
    """Project configurations found upwards from each spec's folder (read once each)."""

    def __init__(self, explicit: Path | None, disabled: bool):
        self.explicit, self.disabled = explicit, disabled
        self.cache: dict[Path, object] = {}

    def _parse(self, path: Path):
        from footcheck.config import parse_config

        if path not in self.cache:
            text = _read(path)
            if text is None:
                raise typer.Exit(EXIT_INPUT)
            self.cache[path] = parse_config(text, str(path))  # ConfigError: caller
        return self.cache[path]

    def for_folder(self, folder: Path):
        """The configuration that governs ``folder`` (None if none or disabled)."""
        from footcheck.config import candidates

        if self.disabled:
            return None
        if self.explicit is not None:
            return self._parse(self.explicit)
        for cand in candidates(folder.resolve()):
            if Path(cand).is_file():
                config = self._parse(Path(cand))
                if config is not None:
                    return config
        return None


def _acceptances(spec, file: str, config):
    """The spec's acceptances, then the configuration's that apply to it."""
    from footcheck.criteria.acceptance import Acceptance

    out = [
        Acceptance(a.criterion, a.max_utilisation, a.reason, a.expires, file)
        for a in spec.acceptances
    ]
    if config is not None:
        from footcheck.spec.models import AcceptanceSpec

        base = Path(config.file).parent
        try:
            rel = Path(file).resolve().relative_to(base.resolve()).as_posix()
        except ValueError:
            rel = None
        for raw in config.acceptances_for(rel):
            a = AcceptanceSpec.model_validate({k: v for k, v in raw.items() if k != "spec"})
            out.append(Acceptance(a.criterion, a.max_utilisation, a.reason, a.expires, config.file))
    return out


def _criterion_locations(text: str, spec) -> dict[str, tuple[int, int]]:
    """Spec positions of each criterion (by id), method (``method:NAME``) and design code
    (``code:NAME``)."""
    from footcheck.spec import locate_all

    fields = {
        c if isinstance(c, str) else c.name: f"criteria.{k}" for k, c in enumerate(spec.criteria)
    }
    fields.update({f"method:{m}": f"methods.{k}" for k, m in enumerate(spec.methods)})
    fields.update({f"code:{e.code}": f"codes.{k}" for k, e in enumerate(spec.codes)})
    at = locate_all(text, fields.values())
    return {name: at[dotted] for name, dotted in fields.items()}


def _load_specs(
    inputs: list[str],
    configs: _Configs,
    stdin_name: str | None,
    debug: bool,
    max_size: int = MAX_SPEC_BYTES,
):
    """``[(file, text, spec, config)]`` and the problems found (every file is read)."""
    from footcheck.config import ConfigError
    from footcheck.spec import SpecError, load_spec

    loaded, problems = [], []
    for arg in inputs:
        if arg == "-":
            name = stdin_name or "<stdin>"
            text = sys.stdin.read(max_size + 1)
            if len(text) > max_size:
                problems.append(
                    _ReadProblem(name, f"{name}: error: more than the {max_size} bytes allowed")
                )
                continue
            folder = Path(stdin_name).parent if stdin_name else Path.cwd()
        else:
            name, folder = arg, Path(arg).parent
            text, line = _read_text(Path(arg), max_size)
            if text is None:
                problems.append(_ReadProblem(arg, line))
                continue
        try:
            config = configs.for_folder(folder)
        except ConfigError as exc:
            problems += [p for p in exc.problems if str(p) not in {str(q) for q in problems}]
            continue
        except typer.Exit:
            raise
        except Exception as exc:  # noqa: BLE001 - a configuration-reader bug is internal
            raise _internal(exc, debug) from None
        defaults = config.spec_defaults if config is not None else None
        try:
            loaded.append((name, text, load_spec(text, name, defaults=defaults), config))
        except SpecError as exc:
            problems += exc.problems
        except Exception as exc:  # noqa: BLE001 - a loader bug is internal, not the user's
            raise _internal(exc, debug) from None
    return loaded, problems


def _use_color(choice: Color, to_terminal: bool) -> bool:
    """--color, else NO_COLOR (off), FORCE_COLOR (on), else colour on a terminal only."""
    if choice is not Color.auto:
        return choice is Color.always
    if os.environ.get("NO_COLOR"):
        return False
    if os.environ.get("FORCE_COLOR"):
        return True
    return to_terminal and sys.stdout.isatty()


def _text_width(width: int | None) -> int:
    """--width, else COLUMNS, else the terminal's, else 120; never below MIN_WIDTH."""
    if width is not None:
        if not MIN_WIDTH <= width <= MAX_WIDTH:
            raise _Usage(f"--width: {MIN_WIDTH} to {MAX_WIDTH} columns, got {width}")
        return width
    cols = os.environ.get("COLUMNS", "")
    if cols.isdigit() and int(cols) > 0:
        return min(max(int(cols), MIN_WIDTH), MAX_WIDTH)
    if sys.stdout.isatty():
        import shutil

        return max(shutil.get_terminal_size((DEFAULT_WIDTH, 24)).columns, MIN_WIDTH)
    return DEFAULT_WIDTH


def _format_name(name: str, where: str) -> str:
    valid = [f.value for f in Format]
    if name not in valid:
        raise _Usage(f"{where}: unknown format {name!r}; valid: {', '.join(valid)}")
    return name


def _report_targets(items: list[str], base: Path | None, where: str) -> list[tuple[str, Path]]:
    """``FORMAT=PATH`` items as (format, path), each path checked before any analysis."""
    out = []
    for item in items:
        fmt, sep, target = item.partition("=")
        if not sep or not target:
            raise _Usage(f"{where} {item!r}: expected FORMAT=PATH, e.g. junit=footcheck.xml")
        path = Path(target) if base is None or Path(target).is_absolute() else base / target
        _check_target(path, where)
        out.append((_format_name(fmt.strip(), where), path))
    return out


def _default_format(run_config: dict) -> str:
    if "format" in run_config:
        return _format_name(run_config["format"], "configuration 'format'")
    return "github" if os.environ.get("GITHUB_ACTIONS") == "true" else "text"


def _inputs_and_format(command: str, files, include, exclude, format, run_config: dict):
    """The spec files of a run (folders searched; config include/exclude as defaults) and the
    stdout format (``--format``, else the configuration's, else github/text); :class:`_Usage`
    when there is no spec file."""
    inputs = _spec_inputs(
        files or [], include or run_config.get("include"), exclude or run_config.get("exclude")
    )
    if not inputs:
        raise _Usage(f"no spec file given (see 'footcheck {command} --help')")
    fmt = _format_name(format.value, "--format") if format else _default_format(run_config)
    return inputs, fmt


def _step_summary(markdown: str, verbose: bool) -> None:
    """Append the markdown report to $GITHUB_STEP_SUMMARY (GitHub Actions), if set."""
    target = os.environ.get("GITHUB_STEP_SUMMARY")
    if not target:
        return
    try:
        with open(target, "a", encoding="utf-8") as fh:
            fh.write(markdown)
    except OSError as exc:
        _err(f"footcheck: warning: cannot write the step summary {target}: {exc}")
    else:
        if verbose:
            _err(f"footcheck: wrote the markdown summary to {target}")


def _run_settings(configs: _Configs) -> tuple[dict, Path | None]:
    """Run settings (format, reports, include, exclude) of the configuration governing the
    current folder, and that configuration's folder."""
    from footcheck.config import ConfigError

    try:
        config = configs.for_folder(Path.cwd())
    except ConfigError as exc:
        _print_problems(exc.problems, github=False)
        raise typer.Exit(EXIT_INPUT) from None
    except typer.Exit:
        raise
    except Exception as exc:  # noqa: BLE001 - a configuration-reader bug is internal
        raise _internal(exc, False) from None
    if config is None:
        return {}, None
    return config.run, Path(config.file).parent


@app.command()
def analyse(
    files: FilesArg = None,
    format: Annotated[
        Format | None,
        typer.Option(
            "--format",
            "-f",
            help="Report format on stdout [default: github under GitHub Actions, else text].",
            show_default=False,
        ),
    ] = None,
    report: Annotated[
        list[str] | None,
        typer.Option(
            "--report",
            "-r",
            help="Also write FORMAT=PATH, e.g. junit=footcheck.xml (repeatable; same run).",
        ),
    ] = None,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="Write the report to this file.")
    ] = None,
    history: Annotated[
        bool, typer.Option(help="Include acceleration time histories in the JSON report.")
    ] = False,
    history_csv: Annotated[
        Path | None,
        typer.Option(
            "--history-csv",
            metavar="DIR",
            help="Write one CSV (t, a) per result, at its computed sampling, into DIR/<spec>/.",
        ),
    ] = None,
    plot: Annotated[
        Path | None,
        typer.Option(
            metavar="DIR",
            help="Write the report figures into DIR/<spec>/ (needs footcheck\\[plot]).",
        ),
    ] = None,
    plot_format: Annotated[
        FigureFormat, typer.Option("--plot-format", help="Figure file format.")
    ] = FigureFormat.png,
    width: Annotated[
        int | None,
        typer.Option(
            help="Width of the text report [default: COLUMNS or the terminal's, else 120]."
        ),
    ] = None,
    color: Annotated[
        Color, typer.Option(help="Colour: auto honours NO_COLOR, FORCE_COLOR and the terminal.")
    ] = Color.auto,
    quiet: QuietOpt = False,
    verbose: VerboseOpt = False,
    exit_zero: Annotated[
        bool,
        typer.Option("--exit-zero", help="Exit 0 when a limit is exceeded (input errors still 2)."),
    ] = False,
    config: ConfigOpt = None,
    no_config: NoConfigOpt = False,
    include: IncludeOpt = None,
    exclude: ExcludeOpt = None,
    stdin_filename: StdinNameOpt = None,
    max_size: Annotated[
        int,
        typer.Option("--max-size", min=1, help="Largest spec file read, in bytes (default 1 MiB)."),
    ] = MAX_SPEC_BYTES,
    debug: DebugOpt = False,
    workers: Workers = None,
    scheduler: Scheduler = None,
) -> None:
    """Check one or more bridges; exit 0 if every check passes, 1 if a limit is exceeded.

    With -j/--workers or --scheduler, the files are spread over workers (serial otherwise).
    """
    configs = _Configs(config, no_config)
    run_config, config_dir = _run_settings(configs)
    try:
        inputs, fmt = _inputs_and_format("analyse", files, include, exclude, format, run_config)
        targets = _report_targets(report or [], None, "--report")
        if not report:
            targets = _report_targets(run_config.get("reports", []), config_dir, "reports")
        _check_outputs(
            [("--output", output), *(("--report", path) for _, path in targets)],
            [Path(i) for i in inputs if i != "-"],
        )
        text_width = _text_width(width)
        formats = {fmt, *(f for f, _ in targets)}
        if history and "json" not in formats:
            raise _Usage(
                "--history: time histories go into the JSON report only; "
                f"with --format {fmt} use --history-csv DIR"
            )
    except _Usage as exc:
        _err(_usage_line(exc))
        raise typer.Exit(EXIT_INPUT) from None
    csv_dir = None if history_csv is None else _dir_target(history_csv, "--history-csv")
    if plot is not None:
        _dir_target(plot, "--plot")
    if plot is not None or "html" in formats:
        _need_matplotlib("--plot" if plot is not None else "--format html")
    github = fmt == "github"
    loaded, problems = _load_specs(inputs, configs, stdin_filename, debug, max_size)
    if problems:
        _print_problems(problems, github)
        raise typer.Exit(EXIT_INPUT)
    try:
        from datetime import date

        from footcheck.analysis import analyse as run
        from footcheck.criteria.acceptance import accept_all
        from footcheck.errors import ModelError
        from footcheck.problem import build_problem
        from footcheck.render import RENDERERS
        from footcheck.report import Report
        from footcheck.spec import InputProblem, locate

        bridges, built, model_problems, locations = [], [], [], {}
        today = date.today()
        parallel = workers is not None or scheduler is not None
        if _in_this_process(workers, scheduler):
            _keep_heap_pages(HEAP_PAD)
        if parallel:  # the analyses on the execution layer, in file order
            spread, model_problems = _analyse_spread(
                [(f, t, sp) for f, t, sp, _ in loaded], workers, scheduler
            )
            done = {b.file: b for b in spread}
        with _NumericWarnings(debug):
            for file, text, spec, cfg in loaded:
                try:
                    if parallel:
                        if file not in done:
                            continue
                        bridge = done[file]
                        if plot is not None or "html" in formats:
                            built.append(build_problem(spec))
                    else:
                        problem = build_problem(spec)
                        bridge = run(problem, file)
                        built.append(problem)
                except ModelError as exc:  # valid fields, but an input that cannot be analysed
                    model_problems.append(
                        InputProblem(file, *locate(text, exc.path), exc.path, exc.message)
                    )
                    continue
                except (MemoryError, RecursionError) as exc:
                    model_problems.append(InputProblem(file, 1, 1, "", _too_big(exc)))
                    continue
                checks = accept_all(bridge.checks, _acceptances(spec, file, cfg), today)
                bridges.append(dataclasses.replace(bridge, checks=checks))
                locations[file] = _criterion_locations(text, spec)
        if model_problems:
            _print_problems(model_problems, github)
            raise typer.Exit(EXIT_INPUT)
        result = Report(tuple(bridges))
        options = {
            "history": history,
            "width": text_width,
            "locations": locations,
            "verbose": verbose,
        }
        figures = None
        if plot is not None:
            figures = _figures(result, built, plot_format.value)
            if fmt == "markdown":
                options["figure_links"] = _links(result, figures, plot, output)
        if "html" in formats:
            embedded = figures if plot_format is FigureFormat.svg and figures else None
            options["figures"] = embedded or _figures(result, built, "svg")
            spec_files = [Path(f) for f, *_ in loaded if f != "-" and Path(f).is_file()]
            options["provenance"] = _provenance(
                spec_files, "footcheck analyse", {"format": fmt}, True, False
            )
        for target_fmt, path in targets:
            _write_atomic(path, RENDERERS[target_fmt](result, **options, color=False))
            if verbose:
                _err(f"footcheck: wrote the {target_fmt} report to {path}")
        if quiet and fmt == "text":
            from footcheck.render.summary import render_summary

            out = render_summary(result)
        else:
            to_terminal = output is None
            out = RENDERERS[fmt](result, **options, color=_use_color(color, to_terminal))
        if plot is not None:
            _write_files(plot, _figure_files(result, figures))
        if csv_dir is not None:
            _write_files(csv_dir, _history_files(result))
        _emit(out, output)
        if github:
            _step_summary(RENDERERS["markdown"](result), verbose)
    except typer.Exit:
        raise
    except OSError as exc:  # the file system refused a write: not a footcheck bug
        _err(f"footcheck: error: cannot write the report: {exc.strerror or exc}")
        raise typer.Exit(EXIT_INPUT) from None
    except Exception as exc:  # noqa: BLE001 - the shell's last line of defence
        raise _internal(exc, debug) from None
    failed = result.status == "fail"
    raise typer.Exit(EXIT_FAIL if failed and not exit_zero else EXIT_PASS)


@app.command()
def report(
    files: Annotated[list[Path], typer.Argument(help="Bridge spec YAML file(s).")],
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="Write the report to this file.")
    ] = None,
    format: Annotated[
        ReportFormat, typer.Option("--format", "-f", help="Report format.")
    ] = ReportFormat.html,
    plot: Annotated[
        Path | None,
        typer.Option(
            metavar="DIR", help="Also write the figures into DIR/<spec>/ (markdown links to them)."
        ),
    ] = None,
    plot_format: Annotated[
        FigureFormat, typer.Option("--plot-format", help="Figure format (embedded and files).")
    ] = FigureFormat.svg,
    timestamp: Annotated[
        bool, typer.Option(help="Add the time of the run (the report then differs per run).")
    ] = False,
    debug: Annotated[bool, typer.Option(help="Show tracebacks of internal errors.")] = False,
) -> None:
    """The calculation report a checking engineer signs: inputs as used, derived values,
    figures, per-method equations and results, provenance (self-contained HTML by default).
    Exit 0 if every check passes, 1 if a limit is exceeded."""
    if output is not None:
        if output.is_dir() or not output.resolve().parent.is_dir():
            _err(f"footcheck: error: --output {output}: not a file in an existing directory")
            raise typer.Exit(EXIT_INPUT)
    if plot is not None:
        _dir_target(plot, "--plot")
    if format is ReportFormat.html or plot is not None:
        _need_matplotlib("report figures")
    specs = _load_all(files, debug)
    try:
        from footcheck.render import RENDERERS

        report, problems = _run_specs(specs, debug)
        options = {"format": format.value, "plot_format": plot_format.value}
        extra: dict = {
            "provenance": _provenance(
                files, "footcheck report", options, format is ReportFormat.html, timestamp
            )
        }
        figures = None
        if format is ReportFormat.html or plot is not None:
            figures = _figures(report, problems, plot_format.value)
        if format is ReportFormat.html:
            extra["figures"] = figures
        elif plot is not None:
            extra["figure_links"] = _links(report, figures, plot, output)
        out = RENDERERS[format.value](report, **extra)
        if plot is not None:
            _write_files(plot, _figure_files(report, figures))
        _emit(out, output)
    except typer.Exit:
        raise
    except OSError as exc:  # the file system refused a write: not a footcheck bug
        _err(f"footcheck: error: cannot write the report: {exc.strerror or exc}")
        raise typer.Exit(EXIT_INPUT) from None
    except Exception as exc:  # noqa: BLE001 - the shell's last line of defence
        raise _internal(exc, debug) from None
    raise typer.Exit(EXIT_FAIL if report.status == "fail" else EXIT_PASS)


@app.command()
def validate(
    files: FilesArg = None,
    format: Annotated[
        Format | None,
        typer.Option(
            "--format",
            "-f",
            help="github: input errors also as annotations [default: github under GitHub "
            "Actions, else text].",
            show_default=False,
        ),
    ] = None,
    quiet: QuietOpt = False,
    verbose: Annotated[
        bool, typer.Option("--verbose", "-v", help="Name every valid file.")
    ] = False,
    config: ConfigOpt = None,
    no_config: NoConfigOpt = False,
    include: IncludeOpt = None,
    exclude: ExcludeOpt = None,
    stdin_filename: StdinNameOpt = None,
    debug: DebugOpt = False,
) -> None:
    """Parse and validate spec files only (no analysis): exit 0 if valid, 2 if not."""
    configs = _Configs(config, no_config)
    run_config, _ = _run_settings(configs)
    try:
        inputs, fmt = _inputs_and_format("validate", files, include, exclude, format, run_config)
    except _Usage as exc:
        _err(_usage_line(exc))
        raise typer.Exit(EXIT_INPUT) from None
    loaded, problems = _load_specs(inputs, configs, stdin_filename, debug)
    if problems:
        _print_problems(problems, fmt == "github")
        raise typer.Exit(EXIT_INPUT)
    if verbose:
        for file, *_ in loaded:
            typer.echo(f"{file}: ok")
    elif not quiet:
        typer.echo(f"{len(loaded)} spec file(s) valid")
    raise typer.Exit(EXIT_PASS)


class SchemaKind(str, Enum):
    spec = "spec"
    report = "report"


@app.command()
def schema(
    kind: Annotated[
        SchemaKind, typer.Argument(help="spec: the input; report: the JSON report.")
    ] = SchemaKind.spec,
) -> None:
    """Print the JSON Schema (draft 2020-12) of the input spec or of the JSON report."""
    from importlib import resources

    if kind is SchemaKind.spec:
        from footcheck.spec.schema import shipped_schema_text

        text = shipped_schema_text()
    else:
        text = (
            resources.files("footcheck.render")
            .joinpath("report-schema-v1.json")
            .read_text(encoding="utf-8")
        )
    _emit(text, None)


@app.command("config")
def show_config(
    path: Annotated[
        Path | None, typer.Argument(help="A spec file or folder [default: the current folder].")
    ] = None,
    config: ConfigOpt = None,
    no_config: NoConfigOpt = False,
) -> None:
    """Show the project configuration in force and where each setting comes from."""
    import json

    from footcheck.config import ConfigError, merge_defaults

    target = path or Path.cwd()
    folder = target if target.is_dir() else target.parent
    try:
        cfg = _Configs(config, no_config).for_folder(folder)
    except ConfigError as exc:
        _print_problems(exc.problems, github=False)
        raise typer.Exit(EXIT_INPUT) from None
    origin = "(none)" if cfg is None else cfg.file + (f" [{cfg.table}]" if cfg.table else "")
    typer.echo(f"configuration: {origin}")
    settings: dict = {}
    where: dict = {}
    if cfg is not None:
        settings = {**cfg.spec_defaults, **cfg.run}
        if cfg.acceptances:
            settings["acceptances"] = list(cfg.acceptances)
        where = {k: "config" for k in settings}
    if path is not None and target.is_file():
        import yaml

        text = _read(target)
        if text is None:
            raise typer.Exit(EXIT_INPUT)
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError:
            data = None
        if not isinstance(data, dict):
            _err(f"{target}: error: not a spec mapping (run footcheck validate)")
            raise typer.Exit(EXIT_INPUT)
        merged, where = merge_defaults(data, cfg.spec_defaults if cfg else {})
        settings = {**merged, **(cfg.run if cfg else {})}
        where.update({k: "config" for k in (cfg.run if cfg else {})})
        if cfg is not None and cfg.acceptances:
            settings["acceptances (config)"] = list(cfg.acceptances)
            where["acceptances (config)"] = "config"
    for key in settings:
        subs = [k for k in where if k.startswith(f"{key}.")]
        if subs:
            for sub in subs:
                value = settings[key][sub.split(".", 1)[1]]
                origin = _origin(where[sub], cfg, target)
                typer.echo(f"{sub} = {json.dumps(value, default=str)}  # {origin}")
        else:
            value = json.dumps(settings[key], default=str)
            typer.echo(f"{key} = {value}  # {_origin(where.get(key, 'config'), cfg, target)}")
    if path is not None and target.is_file():
        for key, value in _spec_defaults(set(settings)).items():
            typer.echo(f"{key} = {json.dumps(value, default=str)}  # footcheck's default")


def _spec_defaults(given: set[str]) -> dict:
    """The defaults of the top-level spec keys not in ``given`` (as JSON-able data)."""
    from pydantic import TypeAdapter

    from footcheck.spec.models import Spec

    out = {}
    for key, info in Spec.model_fields.items():
        if key in given or info.is_required():
            continue
        default = info.get_default(call_default_factory=True)
        out[key] = TypeAdapter(info.annotation).dump_python(default, mode="json")
    return out


def _origin(kind: str, cfg, target: Path) -> str:
    return f"from {target}" if kind == "spec" else f"from {cfg.file}"


@app.command()
def criteria() -> None:
    """List the named comfort criteria with their sources."""
    from footcheck.criteria.limits import CRITERIA

    for c in CRITERIA.values():
        screen = f"; check needed when {c.screening_text}" if c.screening_text else ""
        typer.echo(f"{c.id:18s} {c.limit_text:24s} {c.source}{screen}")


@app.command()
def codes() -> None:
    """List the design codes (spec `codes:`), their options with defaults, and sources."""
    from footcheck.codes.registry import CODES
    from footcheck.spec.codes import describe_codes

    for d in describe_codes():
        code = CODES[d["code"]]
        typer.echo(f"{d['code']}: {code.title}")
        typer.echo(f"  source: {code.source}")
        for o in d["options"]:
            values = " | ".join(o["values"]) if o["values"] else "a number"
            default = "required" if o["required"] else f"default {o['default']}"
            typer.echo(f"  {o['key']}: {values} ({default}) - {o['description']}")
        if not d["options"]:
            typer.echo("  (no options)")


@app.command()
def methods() -> None:
    """List the registered methods."""
    from footcheck.solvers.registry import SOLVERS

    for name, s in SOLVERS.items():
        typer.echo(f"{name:14s} {s.title} (load cases: {', '.join(s.load_cases)})")


class SpectrumFormat(str, Enum):
    text = "text"
    csv = "csv"
    json = "json"


class StepRule(str, Enum):
    worst = "worst"
    resonant = "resonant"


#: the most grid points (frequencies) one ``footcheck spectrum`` run computes
MAX_SPECTRUM_POINTS = 100_000
#: the highest natural frequency of a spectrum (Hz): above the 4th walking harmonic (4 x 2.2 Hz)
#: and the automatic FE cut-off (13.2 Hz); the cost of a moving spectrum grows with it
MAX_SPECTRUM_FREQUENCY = 20.0
#: spans of a moving-walker spectrum (m), as in the spec (docs/spec.md, Bounds)
SPAN_RANGE = (1.0, 200.0)


class _Usage(Exception):
    """An option that cannot be used: one line on stderr, exit 2."""


class _FileUsage(_Usage):
    """A file argument that cannot be used: its line names the file (``FILE: error: ...``)."""


def _usage_line(exc: _Usage) -> str:
    return str(exc) if isinstance(exc, _FileUsage) else f"footcheck: error: {exc}"


def _quantity(text: str, dim, option: str) -> float:
    from footcheck.units import UnitError, to_si

    try:
        return to_si(text, dim)
    except UnitError as exc:
        raise _Usage(f"{option}: {exc}") from None


def _damping_list(text: str) -> list[float]:
    from footcheck import units

    items = [t.strip() for t in text.split(",")]
    if not text.strip() or any(not t for t in items):
        raise _Usage(
            f"--damping: expected a comma-separated list such as 0.01,0.02 or 1%,2%, got {text!r}"
        )
    values = []
    for t in items:
        z = _quantity(t, units.RATIO, "--damping")
        if not 1e-3 <= z < 1.0:
            raise _Usage(
                f"--damping: damping ratio must lie in [0.001, 1), got {t[:40]!r} "
                "(write 1% or 0.01)"
            )
        values.append(z)
    if len(set(values)) != len(values):
        raise _Usage(f"--damping: a damping ratio is repeated in {text!r}")
    return sorted(values)


def _frequency_grid(f_min: float, f_max: float, f_step: float, n_damping: int = 1):
    import numpy as np

    for name, v in (("--f-min", f_min), ("--f-max", f_max), ("--f-step", f_step)):
        if not (math.isfinite(v) and 0 < v <= MAX_SPECTRUM_FREQUENCY):
            raise _Usage(
                f"{name}: must be a frequency in (0, {MAX_SPECTRUM_FREQUENCY:g}] Hz, got {v:g}"
            )
    if not f_min < f_max:
        raise _Usage(f"--f-min ({f_min:g} Hz) must be below --f-max ({f_max:g} Hz)")
    n = math.floor((f_max - f_min) / f_step * (1 + 1e-12) + 1e-9) + 1
    if n * n_damping > MAX_SPECTRUM_POINTS:
        raise _Usage(
            f"{n} frequencies from {f_min:g} to {f_max:g} Hz by {f_step:g} Hz times "
            f"{n_damping} damping ratio(s) make {n * n_damping} points; at most "
            f"{MAX_SPECTRUM_POINTS} (use a larger --f-step or fewer ratios)"
        )
    grid = np.round(f_min + f_step * np.arange(n), 10)
    if np.any(np.diff(grid) <= 0):
        raise _Usage(f"--f-step: {f_step:g} Hz is too small to resolve (rounded to 1e-10 Hz)")
    return grid


def _duration(text: str | None, moving: bool) -> str | float:
    from footcheck import units

    if moving:
        if text is not None:
            raise _Usage(
                "--duration does not apply with --moving: the load lasts the "
                "crossing time t_d = L / v"
            )
        return "crossing"
    text = "auto" if text is None else text.strip()
    if text in ("auto", "steady"):
        return text
    try:
        seconds = _quantity(text, units.TIME, "--duration")
    except _Usage:
        seconds = math.nan
    if not 1.0 <= seconds <= 3600.0:
        raise _Usage(
            "--duration: expected auto, steady or a number of seconds from 1 to 3600, "
            f"got {text[:40]!r}"
        )
    return seconds


def _pedestrian(spec_file: Path | None, weight: str | None, debug: bool):
    """Walking load and speed table: the paper's (Tables 2, 3) or a spec's pedestrian block."""
    from dataclasses import replace

    from footcheck import units
    from footcheck.loads.walking import murray_table2, murray_table3

    load, speeds = murray_table2(), murray_table3()
    if spec_file is not None:
        from footcheck.problem import build_problem

        item = _load_spec_file(spec_file, debug)
        if item is None:
            raise typer.Exit(EXIT_INPUT)
        _, spec = item
        try:
            problem = build_problem(spec)
        except Exception as exc:  # noqa: BLE001
            raise _internal(exc, debug) from None
        given = spec.pedestrian.model_fields_set
        load, speeds = problem.load, problem.speeds
        if given & {"harmonics", "step_frequency_range"}:
            load = replace(load, source=f"spec {spec_file}")
    if weight is not None:
        p = _quantity(weight, units.FORCE, "--weight")
        if not 0 < p <= 1e5:
            raise _Usage(f"--weight: must lie in (0, 100 kN], got {p:.4g} N")
        load = replace(load, weight=p)
    return load, speeds


def _check_target(path: Path, option: str) -> None:
    """One output target (:func:`_check_outputs`)."""
    _check_outputs([(option, path)], [])


def _write_figure_atomic(spectrum, path: Path) -> None:
    """Render the figure and write it (:func:`_commit`)."""
    _commit([(path, _figure(spectrum, path))])


def _figure(spectrum, path: Path) -> bytes:
    """The figure of ``spectrum`` in the format of ``path``'s suffix."""
    from footcheck.spectrum.plot import figure_format, plot_spectrum

    with warnings.catch_warnings():  # matplotlib layout warnings are not the user's
        warnings.simplefilter("ignore", UserWarning)
        return plot_spectrum(spectrum, figure_format(path))


@app.command()
def spectrum(
    damping: Annotated[
        str,
        typer.Option(help="Damping ratios, comma-separated, each in (0, 1): 0.01,0.02 or 1%,2%."),
    ] = "0.005,0.01,0.02,0.03,0.05",
    f_min: Annotated[float, typer.Option("--f-min", help="Lowest natural frequency (Hz).")] = 1.0,
    f_max: Annotated[float, typer.Option("--f-max", help="Highest natural frequency (Hz).")] = 10.0,
    f_step: Annotated[float, typer.Option("--f-step", help="Frequency step (Hz).")] = 0.01,
    weight: Annotated[
        str | None,
        typer.Option(
            help="Pedestrian weight, e.g. '0.70 kN' or 700 (N). Default 0.70 kN (paper, "
            "Section 2.1), or the --spec file's."
        ),
    ] = None,
    spec_file: Annotated[
        Path | None,
        typer.Option(
            "--spec",
            help="Take the pedestrian block (weight, harmonics, step range, speed "
            "table) from this bridge spec YAML.",
        ),
    ] = None,
    rule: Annotated[
        StepRule,
        typer.Option(help="Step frequency: the worst over the walking range, or the resonant f/i."),
    ] = StepRule.worst,
    duration: Annotated[
        str | None,
        typer.Option(
            help="Stationary load duration: auto (transient decayed to 0.1 %), steady, or "
            "seconds. \\[default: auto]",
            show_default=False,
        ),
    ] = None,
    moving: Annotated[
        bool,
        typer.Option("--moving", help="Walker crossing the span (load case V2); needs --span."),
    ] = False,
    span: Annotated[
        str | None, typer.Option(help="Span of the moving-walker spectrum, e.g. '30 m' or 30 (m).")
    ] = None,
    format: Annotated[
        SpectrumFormat,
        typer.Option(
            "--format", "-f", help="Report format: text (sampled), csv or json (full resolution)."
        ),
    ] = SpectrumFormat.text,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="Write the report to this file.")
    ] = None,
    plot: Annotated[
        Path | None,
        typer.Option(
            help="Also write a Fig. 3-like figure, .png or .svg (needs footcheck\\[plot])."
        ),
    ] = None,
    width: Annotated[
        int, typer.Option(min=40, max=1000, help="Width of the text report (40 to 1000).")
    ] = 120,
    debug: Annotated[bool, typer.Option(help="Show tracebacks of internal errors.")] = False,
) -> None:
    """Pseudo-force response spectrum F(f, zeta) of one walker (paper, Section 2.5, Fig. 3)."""
    from footcheck import units

    try:
        dampings = _damping_list(damping)
        grid = _frequency_grid(f_min, f_max, f_step, len(dampings))
        load_duration = _duration(duration, moving)
        if moving and span is None:
            raise _Usage("--moving needs --span, the span the walker crosses (e.g. --span 30)")
        if span is not None and not moving:
            raise _Usage("--span applies only with --moving")
        length = None
        if span is not None:
            length = _quantity(span, units.LENGTH, "--span")
            lo, hi = SPAN_RANGE
            if not lo <= length <= hi:
                raise _Usage(f"--span: must lie between {lo:g} and {hi:g} m, got {length:.4g} m")
        if plot is not None and plot.suffix.lower() not in (".png", ".svg"):
            raise _Usage(
                f"--plot {_safe(str(plot))}: unsupported figure format "
                f"{plot.suffix or '(none)'!r}; valid: .png, .svg"
            )
        _check_outputs([("--output", output), ("--plot", plot)], [spec_file] if spec_file else [])
        load, speeds = _pedestrian(spec_file, weight, debug)
        if plot is not None:  # before computing, so that nothing is written half-way
            from footcheck.spectrum.plot import PlotUnavailableError, _pyplot

            try:
                _pyplot()
            except PlotUnavailableError as exc:
                raise _Usage(f"--plot: {exc}") from None
    except _Usage as exc:
        raise _usage_exit(exc) from None
    try:
        from footcheck.render.spectrum import SPECTRUM_RENDERERS
        from footcheck.spectrum import (
            SpectrumError,
            moving_pseudo_force_spectrum,
            pseudo_force_spectrum,
        )

        _keep_heap_pages(HEAP_PAD)
        try:
            with _NumericWarnings(debug):
                if moving:
                    result = moving_pseudo_force_spectrum(
                        length, grid, dampings, load=load, speed=speeds, rule=rule.value
                    )
                else:
                    result = pseudo_force_spectrum(
                        grid, dampings, load=load, rule=rule.value, duration=load_duration
                    )
        except SpectrumError as exc:
            _err(f"footcheck: error: {exc}")
            raise typer.Exit(EXIT_INPUT) from None
        except (MemoryError, RecursionError) as exc:
            _err(f"footcheck: error: {_too_big(exc)} (narrow the frequency range)")
            raise typer.Exit(EXIT_INPUT) from None
        text = SPECTRUM_RENDERERS[format.value](
            result, width=width, color=output is None and sys.stdout.isatty()
        )
        image = _figure(result, plot) if plot is not None else None
        outputs = [(plot, image)] if plot is not None else []
        outputs += [(output, text)] if output is not None else []
        _commit(outputs)  # every file or none
        if output is None:
            _write_text(sys.stdout, text)
    except typer.Exit:
        raise
    except OSError as exc:
        _err(f"footcheck: error: cannot write: {exc}")
        raise typer.Exit(EXIT_INPUT) from None
    except Exception as exc:  # noqa: BLE001 - the shell's last line of defence
        raise _internal(exc, debug) from None
    raise typer.Exit(EXIT_PASS)


#: glibc's ``M_TOP_PAD`` and ``M_MMAP_THRESHOLD`` (``<malloc.h>``): the bytes its allocator
#: keeps at the top of the heap when it gives freed memory back to the system, and the
#: size from which a block is mapped on its own (and unmapped when freed)
_M_TOP_PAD, _M_MMAP_THRESHOLD = -2, -3
#: the mapping threshold set with the pad: glibc's largest dynamic one on 64 bits (setting
#: the pad freezes the dynamic threshold where it happens to be; this fixes it)
_MMAP_THRESHOLD = 32 << 20
#: what ``footcheck spectrum`` and ``footcheck analyse`` (in-process) keep (64 MiB): the
#: spectrum engine and the FE walkers allocate and free many large temporaries, and
#: without a pad each is returned to the system and faulted in again (``spectrum
#: --f-step 0.001``: 431,938 page faults and 1.2 s of system time, 18,552 and 0.06 s with
#: the pad, peak memory 78 -> 87 MB; ``analyse`` of 12 x 40 m spans: 80,000 -> 25,000
#: faults, 1.55-1.65 -> 1.37-1.39 s wall, peak memory 137 MB either way; the paper's
#: bridges: no difference; measured 2026-12-22)
HEAP_PAD = 64 << 20


def _in_this_process(workers: int | None, scheduler: str | None) -> bool:
    """Whether the analyses run in this process: no ``-j``/``--scheduler``, ``-j 1``, or
    no Dask (the execution layer's serial backend). An invalid choice is False here; the
    run's planning reports it."""
    if workers is None and scheduler is None:
        return True
    from footcheck.execute import ExecutionError, plan

    try:
        return plan(workers, scheduler).backend == "serial"
    except ExecutionError:
        return False


def _keep_heap_pages(pad: int) -> bool:
    """Ask the C allocator to keep ``pad`` bytes at the heap top and to map only blocks of
    32 MiB and more on their own (glibc ``mallopt``, ``M_TOP_PAD`` and
    ``M_MMAP_THRESHOLD``), for this process only; True when it took both settings.
    Elsewhere (another C library, another system) nothing changes and the results are the
    same: this is a matter of speed only."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    return mallopt(_M_TOP_PAD, pad) == 1 and mallopt(_M_MMAP_THRESHOLD, _MMAP_THRESHOLD) == 1


# ------------------------------------------------------------------ parallel runs


Workers = Annotated[
    int | None,
    typer.Option("--workers", "-j", help="Worker processes (default: every core; 1 = in-process)."),
]
Scheduler = Annotated[
    str | None,
    typer.Option(help="Run the tasks on an existing Dask cluster, e.g. tcp://10.0.0.5:8786."),
]
#: Ctrl-C: nothing was written; the brief has four exit codes, an interruption is not a result
EXIT_INTERRUPTED = EXIT_INPUT


class SimFormat(str, Enum):
    text = "text"
    json = "json"
    csv = "csv"
    html = "html"


def _progress_bar(label: str):
    """``(on_progress, close)``: a rich bar on stderr when it is a terminal, else no-op."""
    if not sys.stderr.isatty():
        return None, lambda: None
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    bar = Progress(
        label,
        BarColumn(),
        MofNCompleteColumn(),
        TimeRemainingColumn(),
        console=Console(stderr=True),
        transient=True,
    )
    bar.start()
    task = bar.add_task(label, total=None)

    def on_progress(done: int, total: int) -> None:
        bar.update(task, completed=done, total=total)

    return on_progress, bar.stop


def _run_parallel(fn, payload, tasks, workers, scheduler, label: str):
    """Tasks through :func:`footcheck.execute.run_tasks` with a progress bar; Ctrl-C cancels."""
    from footcheck.execute import ExecutionError, run_tasks

    on_progress, close = _progress_bar(label)
    try:
        results, _plan = run_tasks(
            fn, payload, tasks, workers=workers, scheduler=scheduler, on_progress=on_progress
        )
    except ExecutionError as exc:
        close()
        _err(f"footcheck: error: {exc}")
        raise typer.Exit(EXIT_INPUT) from None
    except KeyboardInterrupt:
        close()
        _err("footcheck: interrupted: tasks cancelled, nothing written")
        raise typer.Exit(EXIT_INTERRUPTED) from None
    close()
    if _plan.note:
        _err(f"footcheck: note: {_plan.note}")
    return results


def _check_figure_path(path: Path | None) -> None:
    if path is not None and path.suffix.lower() not in (".png", ".svg"):
        _err(f"{path}: error: --plot: unsupported figure format {path.suffix!r}; valid: .png, .svg")
        raise typer.Exit(EXIT_INPUT)


@app.command()
def simulate(
    file: Annotated[
        Path, typer.Argument(help="Bridge spec YAML file with a `simulation:` section.")
    ],
    samples: Annotated[
        int | None, typer.Option(help="Number of streams (default: the spec's).")
    ] = None,
    seed: Annotated[int | None, typer.Option(help="Seed (default: the spec's).")] = None,
    format: Annotated[
        SimFormat, typer.Option("--format", "-f", help="Report format.")
    ] = SimFormat.text,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="Write the report here.")
    ] = None,
    plot: Annotated[Path | None, typer.Option(help="Write the CDF figure (.png or .svg).")] = None,
    workers: Workers = None,
    scheduler: Scheduler = None,
    debug: Annotated[bool, typer.Option(help="Show tracebacks of internal errors.")] = False,
) -> None:
    """Monte Carlo of pedestrian streams; exit 1 if the percentile exceeds a criterion's limit."""
    if samples is not None and samples < 2:
        _err("footcheck: error: --samples must be >= 2")
        raise typer.Exit(EXIT_INPUT)
    _check_figure_path(plot)
    if plot is not None or format is SimFormat.html:
        _need_matplotlib("--plot" if plot is not None else "--format html")
    loaded = _load_spec_file(file, debug)
    if loaded is None:
        raise typer.Exit(EXIT_INPUT)
    text, spec = loaded
    if spec.simulation is None:
        _err(
            f"{file}:1:1: error: simulation: the spec has no `simulation:` section (traffic, width)"
        )
        raise typer.Exit(EXIT_INPUT)
    try:
        import numpy as np

        from footcheck.errors import ModelError
        from footcheck.problem import build_problem
        from footcheck.render.simulation import SIMULATION_RENDERERS
        from footcheck.spec import InputProblem, locate
        from footcheck.stochastic.report import build_report
        from footcheck.stochastic.resolve import build_stream_problem
        from footcheck.stochastic.simulate import chunks, run_chunk, summarise

        sim = spec.simulation
        problem = build_problem(spec)
        try:
            sp = build_stream_problem(problem, sim, seed=seed)
        except ModelError as exc:
            _err(str(InputProblem(str(file), *locate(text, exc.path), exc.path, exc.message)))
            raise typer.Exit(EXIT_INPUT) from None
        n = samples if samples is not None else sim.samples
        parts = _run_parallel(
            run_chunk, sp, chunks(n, sim.chunk_size), workers, scheduler, "streams"
        )
        result = summarise(sp, np.vstack(parts), sim.percentile, sim.confidence)
        report = build_report(problem, sp, result, sim.traffic, str(file))
        extra = {}
        if format is SimFormat.html:
            from footcheck.figures.simulation import cdf_figure

            extra = {
                "figure": cdf_figure(report),
                "provenance": _provenance(
                    [file], "footcheck simulate", {"samples": n, "seed": sp.seed}, True, False
                ),
            }
        out = SIMULATION_RENDERERS[format.value](report, **extra)
        image = None
        if plot is not None:
            from footcheck.stochastic.plot import plot_cdf

            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                image = plot_cdf(report, plot.suffix.lower().lstrip("."))
        if image is not None:
            _write_atomic(plot, image)
        _emit(out, output)
    except typer.Exit:
        raise
    except Exception as exc:  # noqa: BLE001 - the shell's last line of defence
        raise _internal(exc, debug) from None
    raise typer.Exit(EXIT_FAIL if report.failed else EXIT_PASS)


def _analyse_spread(specs, workers, scheduler):
    """``analyse`` over the execution layer: ``(reports, problems)`` in file order."""
    from footcheck.batch import Refused, analyse_files
    from footcheck.spec import InputProblem, locate

    payload = [(file, spec) for file, _text, spec in specs]
    size = max(1, len(payload) // (8 * (workers or os.cpu_count() or 1)))
    tasks = [(a, min(a + size, len(payload))) for a in range(0, len(payload), size)]
    parts = _run_parallel(analyse_files, payload, tasks, workers, scheduler, "bridges")
    texts = {file: text for file, text, _spec in specs}
    bridges, problems = [], []
    for item in (x for part in parts for x in part):
        if isinstance(item, Refused):
            problems.append(
                InputProblem(
                    item.file, *locate(texts[item.file], item.path), item.path, item.message
                )
            )
        else:
            bridges.append(item)
    return bridges, problems


class SweepFormat(str, Enum):
    csv = "csv"
    json = "json"


@app.command()
def sweep(
    file: Annotated[Path, typer.Argument(help="Bridge spec YAML file.")],
    vary: Annotated[
        list[str],
        typer.Option(help="KEY=VALUES: a list a,b,c or a range lo..hi:n (repeat for a grid)."),
    ],
    random: Annotated[
        int | None, typer.Option(help="Draw this many random points instead of the grid.")
    ] = None,
    seed: Annotated[int, typer.Option(help="Seed of the random points.")] = 0,
    format: Annotated[
        SweepFormat, typer.Option("--format", "-f", help="Table format.")
    ] = SweepFormat.csv,
    output: Annotated[Path | None, typer.Option("--output", "-o", help="Write the table.")] = None,
    plot: Annotated[
        Path | None, typer.Option(help="Utilisation against each key (.png/.svg).")
    ] = None,
    workers: Workers = None,
    scheduler: Scheduler = None,
    debug: Annotated[bool, typer.Option(help="Show tracebacks of internal errors.")] = False,
) -> None:
    """Full analyses over a grid or random sample of spec values; one table (and a plot)."""
    import json

    from footcheck.spec import SpecError, load_spec
    from footcheck.sweep import SweepError, parse_vary, point_text, points, sweep_task

    _check_figure_path(plot)
    if random is not None and random < 1:
        _err("footcheck: error: --random must be >= 1")
        raise typer.Exit(EXIT_INPUT)
    loaded = _load_spec_file(file, debug)
    if loaded is None:
        raise typer.Exit(EXIT_INPUT)
    text, _spec = loaded
    try:
        varies = [parse_vary(v) for v in vary]
        pts = points(varies, random=random, seed=seed)
        texts = [point_text(text, p) for p in pts]
    except SweepError as exc:
        _err(f"{file}: error: {exc}")
        raise typer.Exit(EXIT_INPUT) from None
    bad = 0
    for i, (p, t) in enumerate(zip(pts, texts, strict=True)):
        try:
            load_spec(t, str(file))
        except SpecError as exc:
            bad += 1
            given = ", ".join(f"{k}={v}" for k, v in p.items())
            for prob in exc.problems:
                _err(f"{file}: error: point {i} ({given}): {prob.path}: {prob.message}")
    if bad:
        raise typer.Exit(EXIT_INPUT)
    keys = [v.key for v in varies]
    try:
        tasks = [(a, min(a + 4, len(texts))) for a in range(0, len(texts), 4)]
        parts = _run_parallel(sweep_task, (texts, pts), tasks, workers, scheduler, "analyses")
        rows = [r for part in parts for r in part]
        from footcheck.sweep import table_csv, table_dict

        if format is SweepFormat.csv:
            out = table_csv(rows, keys)
        else:
            out = json.dumps(table_dict(rows, keys, str(file)), indent=2) + "\n"
        if plot is not None:
            from footcheck.sweep.plot import plot_sweep

            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                _write_atomic(plot, plot_sweep(rows, keys, plot.suffix.lower().lstrip(".")))
        _emit(out, output)
    except typer.Exit:
        raise
    except Exception as exc:  # noqa: BLE001 - the shell's last line of defence
        raise _internal(exc, debug) from None
    raise typer.Exit(EXIT_FAIL if any(r.status == "fail" for r in rows) else EXIT_PASS)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"footcheck {__version__}")
        raise typer.Exit(EXIT_PASS)


@app.callback(invoke_without_command=True)
def _root(
    ctx: typer.Context,
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, help="Show the version and exit."
        ),
    ] = False,
) -> None:
    if ctx.invoked_subcommand is None and not ctx.resilient_parsing:  # bare `footcheck`
        _write_text(sys.stderr, _help_text(ctx).rstrip("\n") + "\n")
        raise typer.Exit(EXIT_INPUT)


def _help_text(ctx: typer.Context) -> str:
    """The help of ``ctx`` as text (typer's rich help prints to stdout: capture it)."""
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        text = ctx.get_help()
    return buf.getvalue() + (text or "")


def main() -> None:
    """Console-script entry point: usage errors become one line on stderr and exit 2; no
    exception ever leaves as a traceback (a footcheck bug is one line and exit 3)."""
    # footcheck's matrices are small: BLAS threads only add overhead (set before numpy loads)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    # footcheck's models use no pydantic plugin; looking for them reads the entry points
    # of every installed distribution when the first model is built (~20 ms of a run)
    os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")
    sys.exit(_run(sys.argv[1:]))


def _app_for(args: list[str]) -> typer.Typer:
    """``app`` with only the command that ``args`` start with (and the root options):
    typer builds the options of every registered command at each run, about 18 ms for the
    eleven, though one runs. The whole app where no command comes first (``--help``,
    ``--version``, nothing, a name it does not know), so that the group's help and errors
    are typer's own."""
    if not args or args[0].startswith("-"):
        return app
    chosen = [
        c
        for c in app.registered_commands
        if (c.name or typer.main.get_command_name(c.callback.__name__)) == args[0]
    ]
    if len(chosen) != 1:
        return app
    one = typer.Typer(**_APP)
    one.registered_callback = app.registered_callback
    one.registered_commands = chosen
    return one


def _run(args: list[str]) -> int:
    """Run the app on ``args``; the exit code."""
    try:
        code = _app_for(args)(args, prog_name="footcheck", standalone_mode=False)
    except typer.Exit as exc:
        return exc.exit_code
    except typer.Abort:
        _err("footcheck: aborted")
        return EXIT_INPUT
    except KeyboardInterrupt:
        _err("footcheck: interrupted; no report was written")
        return EXIT_INPUT
    except (MemoryError, RecursionError) as exc:
        _err(f"footcheck: error: {_too_big(exc)}")
        return EXIT_INPUT
    except Exception as exc:  # typer's (vendored click's) UsageError, duck-typed
        if not callable(getattr(exc, "format_message", None)):
            _err(f"footcheck: internal error: {type(exc).__name__}: {str(exc)[:500]}")
            return EXIT_INTERNAL
        ctx = getattr(exc, "ctx", None)
        message = exc.format_message().replace("Value error, ", "")
        if not message and ctx is not None:  # a group without its command: the help
            _write_text(sys.stderr, _help_text(ctx) + "\n")
            return EXIT_INPUT
        hint = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
        _err(f"footcheck: error: {message[:500]}{hint}")
        return EXIT_INPUT
    return code if isinstance(code, int) else EXIT_PASS
