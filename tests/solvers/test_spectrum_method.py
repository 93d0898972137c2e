"""The ``spectrum`` method of ``analyse`` (paper, Eq. 5)."""

import dataclasses

import pytest

from footcheck.loads.walking import murray_table2, murray_table3
from footcheck.problem import PRESETS, Bridge, Options, Problem
from footcheck.solvers.gsdf import GsdfSolver
from footcheck.solvers.spectrum import SpectrumSolver, grid_bracket

EI, M = 2.05e11 * 0.02524986, 1103.0  # paper's 30 m bridge, Table 4


def problem(bridge, **choices) -> Problem:
    opts = Options(preset="paper", **(PRESETS["paper"] | choices))
    return Problem("t", bridge, murray_table2(), murray_table3(), opts, ("stationary",),
                   ("spectrum",), ())


def test_grid_bracket():
    assert list(grid_bracket(3.7809)) == [3.78, 3.79]
    assert list(grid_bracket(4.4)) == [4.4, 4.41]


@pytest.mark.parametrize("span", [20.0, 30.0])
def test_exact_reading_equals_gsdf_time_history(span):
    # Same model, same load, same rule (worst f_s, from rest, auto duration): the spectrum
    # ordinate at f1 divided by m_bar must equal the GSDF peak; the engine's step frequency
    # is resolved to 1e-3 Hz and the GSDF's to 1e-4 Hz, so allow 0.3 %.
    b = Bridge.simple_span(span, EI, M, 0.01)
    a_spec = SpectrumSolver().solve(problem(b, spectrum_reading="exact"), "stationary")
    a_gsdf = GsdfSolver().solve(problem(b), "stationary")
    assert a_spec.peak_acceleration == pytest.approx(a_gsdf.peak_acceleration, rel=3e-3)


def test_pseudo_force_is_mass_independent():
    # Eq. (4): same f1 and zeta, twice the mass (and twice EI) -> same F, half the acceleration
    light = SpectrumSolver().solve(problem(Bridge.simple_span(30, EI, M, 0.01)), "stationary")
    heavy = SpectrumSolver().solve(problem(Bridge.simple_span(30, 2 * EI, 2 * M, 0.01)),
                                   "stationary")
    assert heavy.details["pseudo_force_n"] == pytest.approx(light.details["pseudo_force_n"],
                                                            rel=1e-9)
    assert heavy.peak_acceleration == pytest.approx(light.peak_acceleration / 2, rel=1e-9)


def test_fixed_step_frequency_falls_back_to_worst_and_says_so():
    p = problem(Bridge.simple_span(30, EI, M, 0.01), step_frequency=1.9)
    r = SpectrumSolver().solve(p, "stationary")
    assert r.details["step_frequency_rule"] == "worst"
    assert any("fixed step frequency" in a for a in r.assumptions)
    assert dataclasses.is_dataclass(r)
