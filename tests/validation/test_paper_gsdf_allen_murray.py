"""Validation against the reference paper: Table 6 (GSDF frequency) and Table 7 (GSDF V1, V2
and the Allen-Murray equation), on the shipped configs/paper/*.yaml with the ``paper`` preset.

Source: shared/paper/response-spectrum-footbridges.txt, Tables 6 and 7.

Tolerances: the frequencies are printed to 3 significant figures (rounding <= 0.08 %),
so 0.5 % leaves room for the paper's unstated rounding of the input; the accelerations
are printed to 3 significant figures (rounding <= 0.18 %) and the paper does not state
its Newmark step or load duration, so 1.5 % (the issue's acceptance bound).
"""

import functools

import pytest
from paper_bridges import SPANS, TABLE6_GSDF, TABLE7, config

from footcheck.analysis import analyse
from footcheck.problem import build_problem
from footcheck.spec import load_spec


@functools.cache
def report(span: int):
    path = config(span)
    spec = load_spec(path.read_text(), str(path))
    return analyse(build_problem(spec), str(path))


def peak(span: int, method: str, case: str) -> float:
    (r,) = [r for r in report(span).results if r.method == method and r.load_case == case]
    return r.peak_acceleration


@pytest.mark.parametrize("span", SPANS)
def test_table6_gsdf_frequency(span):
    assert report(span).natural_frequency_hz == pytest.approx(TABLE6_GSDF[span], rel=5e-3)


CELLS = [(m, c, s) for (m, c) in TABLE7 if m != "mdf" for s in SPANS]


@pytest.mark.parametrize(("method", "case", "span"), CELLS)
def test_table7_cell(method, case, span):
    expected = TABLE7[(method, case)][span]
    assert peak(span, method, case) == pytest.approx(expected, rel=0.015)
