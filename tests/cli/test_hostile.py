"""Hostile and broken input at the command line (issue 9): special files, output targets,
encodings, options, escaping. Spec-file cases are data files in ``bad_inputs/``."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from tests.cli.conftest import BAD, GOOD

PASS_FILE = GOOD / "span-30m-owner-limit.yaml"
ROOT = Path(__file__).parents[2]


def _run(*args: str | Path, env: dict | None = None, timeout: float = 60):
    return subprocess.run(
        [sys.executable, "-m", "footcheck", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env={**os.environ, "NO_COLOR": "1", **(env or {})},
    )


# -- input files ------------------------------------------------------------------------


def test_fifo_with_no_writer_is_refused_without_blocking(cli, tmp_path: Path) -> None:
    fifo = tmp_path / "spec.yaml"
    os.mkfifo(fifo)
    r = cli("analyse", fifo)  # a blocking read would hang here
    assert (r.code, r.out) == (2, "")
    assert r.err_lines == [f"{fifo}: error: not a regular file (a FIFO, socket or device)"]


def test_dev_zero_is_refused_without_reading(cli) -> None:
    r = cli("analyse", "/dev/zero")
    assert (r.code, r.out) == (2, "")
    assert r.err_lines == ["/dev/zero: error: not a regular file (a FIFO, socket or device)"]


def test_size_limit_and_the_option_that_raises_it(cli, tmp_path: Path) -> None:
    big = tmp_path / "big.yaml"
    text = PASS_FILE.read_text(encoding="utf-8")
    big.write_text(text + "#" * (1 << 20) + "\n", encoding="utf-8")
    r = cli("analyse", big)
    assert (r.code, r.out) == (2, "")
    assert r.err_lines[0].startswith(f"{big}: error: the file has {big.stat().st_size} bytes")
    assert "--max-size" in r.err
    r = cli("analyse", "--max-size", str(2 << 20), big)
    assert r.code == 0, r.err


def test_problems_per_file_are_capped(cli, tmp_path: Path) -> None:
    f = tmp_path / "keys.yaml"
    f.write_text(
        PASS_FILE.read_text(encoding="utf-8") + "".join(f"k{i}: 0\n" for i in range(500)),
        encoding="utf-8",
    )
    r = cli("analyse", f)
    assert (r.code, r.out) == (2, "")
    assert len(r.err_lines) == 51
    assert "unknown key 'k0'" in r.err_lines[0]
    assert r.err_lines[-1].endswith(
        "error: and 450 more problem(s) in this file (the first 50 are shown)"
    )


def test_control_characters_in_a_name_are_refused(cli, tmp_path: Path) -> None:
    f = _spec_named(tmp_path, "x\x1b[2J\ny", "s")
    r = cli("analyse", f)
    assert r.code == 2, r.err
    assert "without control characters (found U+001B)" in r.err
    assert "\x1b" not in r.err


# -- output targets ----------------------------------------------------------------------


def test_missing_output_folder_is_refused_before_the_analysis(cli, tmp_path: Path) -> None:
    missing = tmp_path / "missing" / "r.json"
    # the bad spec would be reported by the analysis: the output is checked first
    r = cli("analyse", "-o", missing, BAD / "zero-value.yaml")
    assert (r.code, r.out) == (2, "")
    assert r.err_lines == [
        f"footcheck: error: --output {missing}: directory {missing.parent} does not exist"
    ]


def test_output_onto_a_directory(cli, tmp_path: Path) -> None:
    r = cli("analyse", "-o", tmp_path, PASS_FILE)
    assert (r.code, r.err_lines) == (2, [f"footcheck: error: --output {tmp_path}: is a directory"])


def test_output_onto_the_input_is_refused_and_the_spec_kept(cli, tmp_path: Path) -> None:
    spec = tmp_path / "spec.yaml"
    spec.write_text(PASS_FILE.read_text(encoding="utf-8"), encoding="utf-8")
    before = spec.read_bytes()
    for out in (spec, tmp_path / "." / "spec.yaml"):
        r = cli("analyse", spec, "-o", out)
        assert r.code == 2
        assert "is an input of this run" in r.err
    link = tmp_path / "link.yaml"
    link.symlink_to(spec)
    r = cli("analyse", link, "-o", spec)
    assert r.code == 2 and "is an input of this run" in r.err
    assert spec.read_bytes() == before


def test_spectrum_output_onto_its_spec_or_onto_its_plot(cli, tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(PASS_FILE.read_text(encoding="utf-8"), encoding="utf-8")
    r = cli("spectrum", "--spec", spec, "-o", spec)
    assert r.code == 2 and "is an input of this run" in r.err
    png = tmp_path / "same.png"
    r = cli("spectrum", "-o", png, "--plot", png)
    assert r.code == 2 and "writes to the same file" in r.err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]


def test_spectrum_writes_no_figure_when_the_report_cannot_be_written(cli, tmp_path: Path) -> None:
    r = cli("spectrum", "--plot", tmp_path / "p.png", "-o", tmp_path / "no" / "s.csv")
    assert r.code == 2
    assert list(tmp_path.iterdir()) == []


def test_existing_report_keeps_its_mode(cli, tmp_path: Path) -> None:
    out = tmp_path / "r.json"
    out.write_text("old", encoding="utf-8")
    out.chmod(0o600)
    r = cli("analyse", "-f", "json", "-o", out, PASS_FILE)
    assert r.code == 0, r.err
    assert stat.S_IMODE(out.stat().st_mode) == 0o600
    assert json.loads(out.read_text(encoding="utf-8"))["schema_version"]


def test_unwritable_output_is_refused_first(cli, tmp_path: Path) -> None:
    if os.geteuid() == 0:
        pytest.skip("root may write anywhere")
    out = tmp_path / "r.json"
    out.write_text("old", encoding="utf-8")
    out.chmod(0o400)
    r = cli("analyse", "-o", out, PASS_FILE)
    assert r.code == 2 and "is not writable" in r.err


def test_output_onto_a_fifo_writes_into_it(tmp_path: Path) -> None:
    fifo = tmp_path / "report.fifo"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE, text=True)
    r = _run("analyse", "-f", "json", "-o", fifo, PASS_FILE)
    got, _ = reader.communicate(timeout=60)
    assert r.returncode == 0, r.stderr
    assert json.loads(got)["status"] == "pass"
    assert stat.S_ISFIFO(fifo.stat().st_mode)  # still the FIFO, not a file renamed over it


def test_output_onto_a_fifo_nobody_reads_is_an_error_not_a_hang(cli, tmp_path: Path) -> None:
    fifo = tmp_path / "report.fifo"
    os.mkfifo(fifo)
    r = cli("analyse", "-f", "json", "-o", fifo, PASS_FILE)
    assert r.code == 2 and "cannot write the report" in r.err
    assert stat.S_ISFIFO(fifo.stat().st_mode)


def test_output_onto_dev_null_is_not_replaced(cli) -> None:
    before = os.stat("/dev/null")
    r = cli("analyse", "-o", "/dev/null", PASS_FILE)
    assert (r.code, r.out) == (0, "")
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and after.st_ino == before.st_ino


# -- stdout, options, the bare command ---------------------------------------------------


@pytest.mark.parametrize(
    "args",
    [
        ("analyse", "configs/paper/span-30m.yaml"),
        ("analyse", "-f", "markdown", "configs/paper/span-30m.yaml"),
        ("spectrum", "--f-max", "2"),
    ],
)
def test_a_cp1252_stdout_does_not_crash(args) -> None:
    r = subprocess.run(
        [sys.executable, "-m", "footcheck", *args],
        capture_output=True,
        timeout=120,
        cwd=ROOT,
        env={**os.environ, "PYTHONIOENCODING": "cp1252", "NO_COLOR": "1"},
    )
    assert r.returncode in (0, 1), r.stderr.decode("cp1252", "replace")
    assert b"Traceback" not in r.stderr
    r.stdout.decode("cp1252")  # all of it is cp1252


@pytest.mark.parametrize("width", ["0", "-5", "39", "100000"])
def test_width_is_validated(cli, width: str) -> None:
    r = cli("analyse", "--width", width, PASS_FILE)
    assert (r.code, r.out) == (2, "")
    assert "--width" in r.err


def test_bare_footcheck_prints_the_usage_once_on_stderr() -> None:
    r = _run()
    assert (r.returncode, r.stdout) == (2, "")
    assert r.stderr.count("Usage:") == 1


@pytest.mark.parametrize(
    ("damping", "message"),
    [
        ("9**9**9", "not read"),  # was evaluated
        ("1/0", "not read"),  # was a pint traceback, exit 1
        ("10.0**400", "not read"),
        ("0.01;0.02", "not read"),  # was one ratio, 0.0002
        ("1e-300", "must lie in [0.001, 1)"),  # ran without end
    ],
)
def test_spectrum_damping_is_data(cli, damping: str, message: str) -> None:
    r = cli("spectrum", "--damping", damping)
    assert (r.code, r.out) == (2, "")
    assert len(r.err_lines) == 1 and message in r.err


@pytest.mark.parametrize(
    "args",
    [
        ("--f-max", "1e15", "--f-step", "1e11"),  # was a 3.97 TiB MemoryError
        ("--f-min", "nan"),
        ("--moving", "--span", "0.01 m"),  # was 5.5 GiB
        ("--moving", "--span", "1e5"),  # was an internal SpectrumError
        ("--duration", "1e-300"),
        ("--weight", "1e300 N"),
    ],
)
def test_spectrum_options_are_bounded(cli, args) -> None:
    r = cli("spectrum", *args)
    assert (r.code, r.out) == (2, "")
    assert len(r.err_lines) == 1 and r.err.startswith("footcheck: error: ")


# -- escaping of user text per format ----------------------------------------------------


def _spec_named(tmp_path: Path, name: str, source: str) -> Path:
    f = tmp_path / "inject.yaml"
    text = PASS_FILE.read_text(encoding="utf-8")
    head, _, rest = text.partition("\nname: ")
    rest = rest.split("\n", 1)[1]
    f.write_text(f"{head}\nname: {json.dumps(name)}\n{rest}", encoding="utf-8")
    f.write_text(f.read_text().replace("source: client brief", f"source: {json.dumps(source)}"))
    return f


def test_markdown_escapes_user_text(cli, tmp_path: Path) -> None:
    f = _spec_named(tmp_path, "# heading | cell ::error x", "a | b")
    r = cli("analyse", "-f", "markdown", f)
    assert r.code == 0, r.err
    assert "## \\# heading \\| cell ::error x" in r.out
    assert not any(line.startswith("# heading") for line in r.out.splitlines())


def test_github_output_keeps_one_line_per_check(cli, tmp_path: Path) -> None:
    f = _spec_named(tmp_path, "x %0A::error ::y", "s")
    r = cli("analyse", "-f", "github", "-v", f)  # -v: one notice per passed check, with names
    assert r.code == 0, r.err
    assert all(line.startswith(("::notice ", "::error ")) for line in r.out.splitlines())
    assert "%250A" in r.out  # the % of the name is escaped, so it is no line break


# -- the last line of defence ------------------------------------------------------------


def test_numpy_warnings_are_one_footcheck_line(cli, monkeypatch) -> None:
    import warnings

    import footcheck.analysis

    real = footcheck.analysis.analyse

    def noisy(problem, file=""):
        warnings.warn("overflow encountered in multiply", RuntimeWarning, stacklevel=1)
        return real(problem, file)

    monkeypatch.setattr(footcheck.analysis, "analyse", noisy)
    r = cli("analyse", "-f", "json", PASS_FILE)
    assert r.code == 0
    assert r.err_lines == [
        "footcheck: warning: 1 numerical warning(s) during the analysis (overflow encountered "
        "in multiply); check the results (--debug shows them)"
    ]


@pytest.mark.parametrize(
    ("exc", "code", "line"),
    [
        (MemoryError(), 2, "footcheck: error: the input needs more memory than footcheck can"),
        (KeyboardInterrupt(), 2, "footcheck: interrupted; no report was written"),
        (LookupError("x"), 3, "footcheck: internal error: LookupError: x"),
    ],
)
def test_main_never_lets_an_exception_out(monkeypatch, capsys, exc, code, line) -> None:
    import footcheck.cli

    def boom(*_, **__):
        raise exc

    monkeypatch.setattr(footcheck.cli, "_app_for", lambda args: boom)  # the app that runs
    assert footcheck.cli._run(["analyse", "x.yaml"]) == code
    err = capsys.readouterr().err
    assert err.startswith(line) and err.count("\n") == 1


def test_interrupt_while_writing_keeps_the_old_report(cli, monkeypatch, tmp_path: Path) -> None:
    import footcheck.cli

    def interrupt(src, dst):
        raise KeyboardInterrupt

    out = tmp_path / "r.json"
    out.write_text("old", encoding="utf-8")
    monkeypatch.setattr(footcheck.cli.os, "replace", interrupt)
    with pytest.raises(KeyboardInterrupt):
        footcheck.cli._commit([(out, "new")])
    assert out.read_text(encoding="utf-8") == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["r.json"]
