"""The heap pad of the spectrum and analyse commands (cli._keep_heap_pages): fewer page
faults, same values.

The pad only changes how glibc's allocator returns freed memory to the system, so the
check is on what it is for: a spectrum computed after it takes far fewer page faults
(each a freed temporary faulted in again) and gives the same ordinates bit for bit.
"""

import os
import platform
import subprocess
import sys

import pytest

from footcheck import cli

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc",
    reason="mallopt(M_TOP_PAD) is glibc's",
)

RUN = r"""
import resource, sys
import numpy as np
from footcheck.spectrum import pseudo_force_spectrum
if int(sys.argv[1]):
    from footcheck.cli import HEAP_PAD, _keep_heap_pages
    assert _keep_heap_pages(HEAP_PAD)
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
r = pseudo_force_spectrum(np.round(np.arange(1.0, 10.0, 0.01), 6), [0.02])
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
print(np.concatenate([r.pseudo_force, r.step_frequency]).tobytes().hex())
"""


def _run(pad: int) -> tuple[int, str]:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    out = subprocess.run(
        [sys.executable, "-c", RUN, str(pad)], env=env, capture_output=True, text=True, check=True
    ).stdout.split()
    return int(out[0]), out[1]


def test_glibc_takes_the_setting() -> None:
    assert cli._keep_heap_pages(cli.HEAP_PAD)


def test_the_pad_cuts_page_faults_and_changes_no_value() -> None:
    faults_plain, values_plain = _run(0)
    faults_pad, values_pad = _run(1)
    assert values_pad == values_plain
    # measured 11,646 -> 2,896 faults (901 points, one damping ratio); half is a wide margin
    assert faults_pad < 0.5 * faults_plain


@pytest.mark.parametrize(("workers", "called"), [(None, True), ("1", True), ("2", False)])
def test_analyse_keeps_heap_pages_when_it_analyses_in_process(monkeypatch, workers, called):
    # in-process (no -j, -j 1, or no Dask) the FE walkers' temporaries benefit as the
    # spectrum's do (12 x 40 m spans: 80,000 -> 25,000 page faults); with -j 2 on Dask the
    # analyses run in worker processes (the cluster is not started here: run_tasks is
    # replaced by the serial loop)
    from pathlib import Path

    from typer.testing import CliRunner

    from footcheck import execute

    calls = []
    monkeypatch.setattr(cli, "_keep_heap_pages", lambda pad: calls.append(pad) or True)
    monkeypatch.setattr(execute, "dask_available", lambda: True)
    real_run = execute.run_tasks

    def serial(fn, payload, tasks, **kw):
        return real_run(fn, payload, tasks, workers=1, on_progress=kw.get("on_progress"))

    monkeypatch.setattr(execute, "run_tasks", serial)
    path = str(Path(__file__).resolve().parents[2] / "configs" / "paper" / "span-30m.yaml")
    args = ["analyse", path, "-f", "json", "--no-config"] + (["-j", workers] if workers else [])
    result = CliRunner().invoke(cli.app, args)
    assert result.exit_code in (0, 1), result.output
    assert calls == ([cli.HEAP_PAD] if called else [])
