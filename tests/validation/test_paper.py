"""Validation against the reference paper: Table 6 (MDF and GSDF frequencies) and Table 7
(MDF and GSDF, V1 and V2, and the Allen-Murray equation), on the shipped configs/paper/*.yaml
with the ``paper`` preset, every method in one run per bridge.

Source: shared/paper/response-spectrum-footbridges.txt, Tables 6 and 7.

Tolerances: the frequencies are printed to 3 significant figures (rounding <= 0.08 %),
so 0.5 % leaves room for the paper's unstated rounding of the input; the accelerations
are printed to 3 significant figures (rounding <= 0.18 %) and the paper does not state
its Newmark step or load duration, so 1.5 % (the issue's acceptance bound).
"""

import functools

import pytest
from paper_bridges import SPANS, TABLE6_GSDF, TABLE6_MDF, TABLE7, TABLE8_SPECTRUM, config

from footcheck.analysis import analyse
from footcheck.problem import build_problem
from footcheck.spec import load_spec


@functools.cache
def report(span: int):
    path = config(span)
    spec = load_spec(path.read_text(), str(path))
    return analyse(build_problem(spec), str(path))


def result(span: int, method: str, case: str):
    (r,) = [r for r in report(span).results if r.method == method and r.load_case == case]
    return r


def peak(span: int, method: str, case: str) -> float:
    return result(span, method, case).peak_acceleration


@pytest.mark.parametrize("span", SPANS)
@pytest.mark.parametrize(("method", "table"), [("gsdf", TABLE6_GSDF), ("mdf", TABLE6_MDF)])
def test_table6_frequency(span, method, table):
    # the MDF value is the FE first mode (mesh of 64 elements), the GSDF one the closed form;
    # exact Euler-Bernoulli theory gives 3.781 Hz at 30 m, printed 3.79 (MDF) and 3.78 (GSDF)
    f1 = result(span, method, "stationary").natural_frequency_hz
    assert f1 == pytest.approx(table[span], rel=5e-3)


@pytest.mark.parametrize("span", SPANS)
@pytest.mark.parametrize("case", ["stationary", "moving"])
def test_mdf_and_gsdf_agree(span, case):
    # paper, Section 2.4: "almost identical"; the issue asks for 1 %
    assert peak(span, "mdf", case) == pytest.approx(peak(span, "gsdf", case), rel=0.01)


CELLS = [(m, c, s) for (m, c) in TABLE7 for s in SPANS]


@pytest.mark.parametrize(("method", "case", "span"), CELLS)
def test_table7_cell(method, case, span):
    expected = TABLE7[(method, case)][span]
    assert peak(span, method, case) == pytest.approx(expected, rel=0.015)


@pytest.mark.parametrize("span", SPANS)
def test_table8_response_spectrum(span):
    # Table 8 was read off the paper's Fig. 3, and f1 of the 15 m and 25 m bridges sits on
    # steep flanks (just above 6.6 and 4.4 Hz), so the issue allows 4 %. Measured: -3.2 %,
    # +2.5 %, -1.5 %, 0.0 %, 0.0 % (docs/method-spectrum.md).
    assert peak(span, "spectrum", "stationary") == pytest.approx(TABLE8_SPECTRUM[span], rel=0.04)

