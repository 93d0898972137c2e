"""The moving-walker FE check's search evaluates its candidates in one batch (fe_path).

What is claimed: the batch (footcheck.fe.response.moving_peaks, the search's ``prefetch``)
only groups the evaluations; the search asks the same step frequencies in the same order
(footcheck.loads.step_frequency.maximise_over_range) and each batched peak equals the
scalar response's to round-off (tests/fe/test_moving_batch.py), so the chosen f_s and the
reported peak equal those of the search with one moving_response per step frequency (the
reference: moving_peaks replaced by that loop): f_s to 1e-9 Hz, the peak to 1e-12.
Layouts: a simple span, three continuous spans, a main span with cantilevered ends.
"""

import numpy as np
import pytest

import footcheck.solvers.fe_path as fe_path
from footcheck.fe.beam import BeamModel
from footcheck.fe.response import moving_response
from footcheck.loads.walking import murray_table2, murray_table3
from footcheck.problem import PRESETS, Bridge, Options, resolve_problem

EI, M = 2.05e11 * 0.02524986, 1103.0  # paper's 30 m section (Table 4)
LAYOUTS = {
    "span": BeamModel.uniform([30.0], EI, M, ["pinned", "roller"]),
    "3 spans": BeamModel.uniform(
        [20.0, 30.0, 20.0], EI, M, ["pinned", "roller", "roller", "pinned"]
    ),
    "cantilevers": BeamModel.uniform([6.0, 30.0, 6.0], EI, M, ["free", "pinned", "roller", "free"]),
}


def problem(beam: BeamModel):
    opts = Options(preset="paper", **PRESETS["paper"])
    return resolve_problem(
        "t", Bridge(beam, 0.01), murray_table2(), murray_table3(), opts, ("moving",), ("mdf",), ()
    )


@pytest.mark.parametrize("name", list(LAYOUTS))
def test_batched_search_equals_one_response_per_step_frequency(name, monkeypatch):
    p = problem(LAYOUTS[name])
    asked: list[list[float]] = []

    def one_each(model, load, fs, **kw):
        asked.append([float(f) for f in fs])
        return np.array([moving_response(model, load, f, **kw).peak_acceleration for f in fs])

    batched = fe_path.fe_solve(p, "moving", name="mdf")
    monkeypatch.setattr(fe_path, "moving_peaks", one_each)
    scalar = fe_path.fe_solve(p, "moving", name="mdf")
    assert len(asked) == 1 and len(asked[0]) >= 3  # the candidates at least, in one call
    assert batched.step_frequency_hz == pytest.approx(scalar.step_frequency_hz, abs=1e-9)
    assert batched.peak_acceleration == pytest.approx(scalar.peak_acceleration, rel=1e-12)
    assert batched.details["truncation_check"]["peak_m_s2"] == pytest.approx(
        scalar.details["truncation_check"]["peak_m_s2"], rel=1e-12
    )
