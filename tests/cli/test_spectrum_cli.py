"""``footcheck spectrum``: formats, option validation (exit 2, one stderr line), --plot, --output.

Every test asserts the triple (exit code, stdout, stderr). Grids are small (3-4 Hz by
0.1 Hz, one damping ratio) except one run of the real default 1-10 Hz by 0.01 Hz grid.
"""

from __future__ import annotations

import csv
import io
import json
import sys
from pathlib import Path

import pytest

from footcheck.render.spectrum import csv_header, sample_indices
from tests.cli.conftest import BAD

SMALL = ("--f-min", "3", "--f-max", "4", "--f-step", "0.1", "--damping", "0.01")
N_SMALL = 11  # 3.0, 3.1, ..., 4.0 Hz
PAPER_30M = Path(__file__).parents[2] / "configs" / "paper" / "span-30m.yaml"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _one_error(run, *needles: str) -> None:
    assert run.code == 2, run
    assert run.out == ""
    assert len(run.err_lines) == 1, run.err
    assert "Traceback" not in run.err
    for n in needles:
        assert n in run.err, run.err


def test_text_table(cli):
    run = cli("spectrum", *SMALL)
    assert run.code == 0, run.err
    assert run.err == ""
    assert "Pseudo-force response spectrum" in run.out
    assert "ζ = 1 %" in run.out
    assert "f (Hz)" in run.out and "▲" in run.out  # the peak of the i = 2 range is marked
    assert "Peaks" in run.out and "3.2-4.4" in run.out
    for f in ("3.000", "3.500", "4.000"):
        assert f in run.out


def test_csv_header_and_rows(cli):
    run = cli(
        "spectrum",
        "--f-min",
        "3",
        "--f-max",
        "4",
        "--f-step",
        "0.1",
        "--damping",
        "0.01,2%",
        "--format",
        "csv",
    )
    assert run.code == 0, run.err
    assert run.err == ""
    rows = list(csv.reader(io.StringIO(run.out)))
    assert rows[0] == [
        "frequency_hz",
        "F_N_zeta_0.01",
        "step_frequency_hz_zeta_0.01",
        "harmonic_zeta_0.01",
        "F_N_zeta_0.02",
        "step_frequency_hz_zeta_0.02",
        "harmonic_zeta_0.02",
    ]
    assert len(rows) == 1 + N_SMALL
    freqs = [float(r[0]) for r in rows[1:]]
    assert freqs == pytest.approx([3.0 + 0.1 * k for k in range(N_SMALL)])
    for r in rows[1:]:
        assert float(r[1]) > float(r[4]) > 0  # less damping, larger pseudo force
        assert 1.6 <= float(r[2]) <= 2.2
        assert int(r[3]) in (1, 2, 3, 4)


def test_csv_header_names():
    assert csv_header([0.005]) == [
        "frequency_hz",
        "F_N_zeta_0.005",
        "step_frequency_hz_zeta_0.005",
        "harmonic_zeta_0.005",
    ]


def test_json_structure(cli):
    run = cli("spectrum", *SMALL, "--format", "json", "--weight", "0.75 kN")
    assert run.code == 0, run.err
    doc = json.loads(run.out)
    assert doc["schema_version"] == 1
    p = doc["parameters"]
    assert p["weight_n"] == pytest.approx(750.0)
    assert [h["order"] for h in p["harmonics"]] == [1, 2, 3, 4]
    assert [h["dlf"] for h in p["harmonics"]] == [0.5, 0.2, 0.1, 0.05]  # paper, Table 2
    assert p["harmonics"][1]["range_hz"] == pytest.approx([3.2, 4.4])
    assert p["rule"] == "worst" and p["duration"] == "auto"
    assert p["loading"] == "stationary" and p["span_m"] is None
    assert len(doc["frequencies_hz"]) == N_SMALL
    assert doc["damping_ratios"] == [0.01]
    for key in ("pseudo_force_n", "step_frequency_hz", "harmonic"):
        assert len(doc[key]) == 1 and len(doc[key][0]) == N_SMALL
    assert {pk["range_order"] for pk in doc["peaks"]} == {2}


def test_json_weight_scales_force(cli):
    """F is linear in P: 1.4 kN gives twice the 0.70 kN ordinates."""
    base = json.loads(cli("spectrum", *SMALL, "-f", "json").out)
    double = json.loads(cli("spectrum", *SMALL, "-f", "json", "--weight", "1400").out)
    assert base["parameters"]["weight_n"] == 700.0  # paper, Section 2.1
    assert double["pseudo_force_n"][0] == pytest.approx(
        [2 * x for x in base["pseudo_force_n"][0]], rel=1e-9
    )


def test_rule_and_duration_options(cli):
    run = cli("spectrum", *SMALL, "-f", "json", "--rule", "resonant", "--duration", "steady")
    assert run.code == 0, run.err
    p = json.loads(run.out)["parameters"]
    assert p["rule"] == "resonant" and p["duration"] == "steady"
    run = cli("spectrum", *SMALL, "-f", "json", "--duration", "20 s")
    assert json.loads(run.out)["parameters"]["duration"] == 20.0


def test_moving(cli):
    run = cli("spectrum", *SMALL, "--moving", "--span", "30 m", "-f", "json")
    assert run.code == 0, run.err
    p = json.loads(run.out)["parameters"]
    assert p["loading"] == "moving" and p["span_m"] == 30.0 and p["duration"] == "crossing"
    assert p["speed_table"]["speed_m_s"] == [1.1, 1.5, 2.2]  # paper, Table 3


def test_spec_pedestrian(cli):
    run = cli("spectrum", *SMALL, "--spec", PAPER_30M, "-f", "json")
    assert run.code == 0, run.err
    assert json.loads(run.out)["parameters"]["weight_n"] == pytest.approx(700.0)


def test_spec_errors_as_analyse(cli):
    bad = BAD / "damping-one.yaml"
    run = cli("spectrum", *SMALL, "--spec", bad)
    assert run.code == 2 and run.out == ""
    assert run.err_lines and all(line.startswith(f"{bad}:") for line in run.err_lines)
    _one_error(cli("spectrum", *SMALL, "--spec", "no-such-file.yaml"), "file not found")


@pytest.mark.parametrize(
    "damping", ["0", "1", "1.5", "-0.01", "abc", "0.01,,0.02", "0.01,0.01", "1 m", "150%"]
)
def test_bad_damping(cli, damping):
    _one_error(cli("spectrum", "--damping", damping), "--damping")


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (("--moving",), "--span"),
        (("--span", "30"), "--moving"),
        (("--moving", "--span", "-5"), "--span"),
        (("--moving", "--span", "30", "--duration", "10"), "--duration"),
        (("--f-min", "4", "--f-max", "3"), "--f-min"),
        (("--f-min", "0"), "--f-min"),
        (("--f-step", "-0.1"), "--f-step"),
        (("--f-max", "inf"), "--f-max"),
        (("--f-step", "1e-6"), "at most 100000"),
        (("--weight", "3 m"), "--weight"),
        (("--weight", "0"), "--weight"),
        (("--duration", "fast"), "auto, steady"),
        (("--plot", "figure.txt"), ".png, .svg"),
        (("--plot", "figure"), ".png, .svg"),
        (("--output", "no/such/dir/out.csv"), "does not exist"),
    ],
)
def test_usage_errors(cli, args, needle):
    _one_error(cli("spectrum", *args), needle)


@pytest.mark.parametrize(
    ("args", "needle"), [(("--rule", "best"), "--rule"), (("--format", "xml"), "--format")]
)
def test_choice_errors_through_main(args, needle, monkeypatch, capsys):
    """typer's own usage errors: the console entry point makes them one line, exit 2."""
    from footcheck.cli import main

    monkeypatch.setattr(sys, "argv", ["footcheck", "spectrum", *args])
    with pytest.raises(SystemExit) as exc:
        main()
    out, err = capsys.readouterr()
    assert exc.value.code == 2 and out == ""
    assert len(err.splitlines()) == 1 and needle in err, err


def test_output_file(cli, tmp_path):
    out = tmp_path / "spectrum.csv"
    run = cli("spectrum", *SMALL, "-f", "csv", "-o", out)
    assert (run.code, run.out, run.err) == (0, "", "")
    assert out.read_text(encoding="utf-8").startswith("frequency_hz,")
    assert [p.name for p in tmp_path.iterdir()] == ["spectrum.csv"]  # no temporary left


@pytest.mark.parametrize("suffix", [".png", ".svg"])
def test_plot_writes_figure(cli, tmp_path, suffix):
    pytest.importorskip("matplotlib")
    fig = tmp_path / f"spectrum{suffix}"
    run = cli("spectrum", *SMALL, "--plot", fig)
    assert run.code == 0, run.err
    assert run.err == ""
    assert "Pseudo-force response spectrum" in run.out  # the report still goes to stdout
    data = fig.read_bytes()
    assert data.startswith(PNG_MAGIC) if suffix == ".png" else b"<svg" in data
    assert [p.name for p in tmp_path.iterdir()] == [fig.name]


def test_plot_without_matplotlib(cli, tmp_path, monkeypatch):
    def never(*args, **kwargs):
        raise AssertionError("the spectrum must not be computed when --plot cannot be made")

    monkeypatch.setitem(sys.modules, "matplotlib", None)  # `import matplotlib` fails
    monkeypatch.setattr("footcheck.spectrum.pseudo_force_spectrum", never)
    fig, out = tmp_path / "spectrum.png", tmp_path / "spectrum.csv"
    run = cli("spectrum", *SMALL, "--plot", fig, "-o", out)
    _one_error(run, "pip install 'footcheck[plot]'")
    assert list(tmp_path.iterdir()) == []


def test_internal_error_is_one_line(cli, monkeypatch):
    def boom(*args, **kwargs):
        raise RuntimeError("kaput")

    monkeypatch.setattr("footcheck.spectrum.pseudo_force_spectrum", boom)
    run = cli("spectrum", *SMALL)
    assert run.code == 3 and run.out == ""
    assert run.err_lines == [
        "footcheck: internal error: RuntimeError: kaput (rerun with --debug for a traceback)"
    ]
    run = cli("spectrum", *SMALL, "--debug")
    assert run.code == 3 and "Traceback" in run.err


def test_spectrum_error_exits_2(cli, monkeypatch):
    from footcheck.spectrum import SpectrumError

    def bad(*args, **kwargs):
        raise SpectrumError("frequencies must be strictly increasing")

    monkeypatch.setattr("footcheck.spectrum.pseudo_force_spectrum", bad)
    _one_error(cli("spectrum", *SMALL), "strictly increasing")


def test_sample_indices_readable():
    import numpy as np

    f = np.round(np.arange(100, 1001) / 100.0, 2)
    idx, step = sample_indices(f)
    assert step == 0.25 and len(idx) == 37
    assert f[idx][:3].tolist() == [1.0, 1.25, 1.5] and f[idx][-1] == 10.0
    idx, step = sample_indices(f[:11])
    assert step == 0.0 and idx.tolist() == list(range(11))


def test_default_grid(cli):
    """The real default grid (1-10 Hz by 0.01 Hz), two damping ratios: about a second."""
    run = cli("spectrum", "--damping", "0.01,0.02")
    assert run.code == 0, run.err
    assert run.err == ""
    assert "every 0.25 Hz" in run.out
    assert "1.6-2.2" in run.out and "6.4-8.8" in run.out
