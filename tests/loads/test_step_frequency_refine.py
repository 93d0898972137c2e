"""Refinement of the worst step frequency: Brent's method (scalar responses) and the
nested-grid zoom (vectorised responses), against closed-form crests and the previous
golden-section search."""

import math

import numpy as np
import pytest

from footcheck.dynamics.peaks import peak_abs
from footcheck.dynamics.sdof import ClosedFormResponse, HarmonicForce, Oscillator
from footcheck.loads.step_frequency import (
    brent_max,
    golden_section_max,
    maximise_over_range,
    maximise_over_range_vectorised,
    zoom_max,
)
from footcheck.loads.walking import murray_table2

LOAD = murray_table2()
ZETA = 0.01
CREST = 1.8734


def resonance(x: float) -> float:
    # Displacement amplification 1 / |1 - r^2 + 2 i zeta r| with r = x / CREST; its crest
    # is at r^2 = 1 - 2 zeta^2 (Chopra, Dynamics of Structures, Section 3.2).
    r = x / CREST
    return 1.0 / math.hypot(1.0 - r**2, 2.0 * ZETA * r)


CRESTS = {
    "parabola": (lambda x: -((x - CREST) ** 2), CREST),
    "resonance": (resonance, CREST * math.sqrt(1.0 - 2.0 * ZETA**2)),
    "kink": (lambda x: -abs(x - CREST), CREST),  # no parabola fits: golden steps
    "flat": (lambda x: -((x - CREST) ** 4), CREST),  # parabolas converge slowly
}


@pytest.mark.parametrize("name", sorted(CRESTS))
@pytest.mark.parametrize("start", [None, 1.87])
def test_brent_finds_crest_to_xtol(name, start):
    # Brent's bracket [a, b] always holds the crest of a unimodal function and the loop
    # stops when it is at most xtol wide around the best point: |x - x*| <= xtol.
    fun, crest = CRESTS[name]
    calls = []

    def counted(x):
        calls.append(x)
        return fun(x)

    known = None if start is None else (start, fun(start))
    x, v = brent_max(counted, 1.85, 1.89, 1e-4, known=known)
    assert x == pytest.approx(crest, abs=1e-4)
    assert v == fun(x)  # a value of fun, never an interpolation
    assert start not in calls  # the known point is not evaluated again
    # golden-section search from 0.04 Hz to 1e-4 Hz takes ceil(ln(1/400) / ln(0.618)) + 2
    # = 15 evaluations; Brent takes fewer on every crest with a parabola-like top and at
    # most ~20 % more on a quartic top (measured 18 without a start point).
    golden = []
    golden_section_max(lambda x: golden.append(x) or fun(x), 1.85, 1.89, 1e-4)
    if name in ("parabola", "resonance", "kink"):
        assert len(calls) < len(golden)
    assert len(calls) <= 1.25 * len(golden)


@pytest.mark.parametrize("crest", [1.89, 1.8899, 1.8897, 1.885, 1.86])
def test_brent_from_a_known_end_finds_the_crest_to_xtol(crest):
    # A known point at the bracket end b (a crest at the end of the walking range): one
    # evaluation at b - xtol that is not larger certifies the crest within xtol of b for a
    # unimodal function; otherwise Brent goes on inside. Reference: the crest of the
    # resonance curve (Chopra, Section 3.2), compared with golden-section search.
    def fun(x):
        r = x / crest
        return 1.0 / math.hypot(1.0 - r**2, 2.0 * ZETA * r)

    true = crest * math.sqrt(1.0 - 2.0 * ZETA**2)
    calls = []

    def counted(x):
        calls.append(x)
        return fun(x)

    a, b, xtol = 1.85, 1.89, 1e-4
    x, v = brent_max(counted, a, b, xtol, known=(b, fun(b)))
    assert x == pytest.approx(min(true, b), abs=xtol)
    assert v == fun(x)
    assert b not in calls
    if true >= b - xtol:
        assert len(calls) == 1  # certified at once
    golden = []
    golden_section_max(lambda y: golden.append(y) or fun(y), a, b, xtol)
    assert len(calls) <= len(golden) + 1
    # the mirror case: a known point at a
    x, _ = brent_max(lambda y: fun(a + b - y), a, b, xtol, known=(a, fun(b)))
    assert a + b - x == pytest.approx(min(true, b), abs=xtol)


def test_brent_returns_the_known_point_when_nothing_evaluated_is_larger():
    # The known (x, value) is the starting best: Brent replaces it only by a larger value,
    # so a start that no evaluation beats comes back unchanged (as golden_section_max does).
    fun = CRESTS["parabola"][0]
    x, v = brent_max(fun, 1.85, 1.89, 1e-4, known=(1.86, 1.0))
    assert (x, v) == (1.86, 1.0)


def test_zoom_reaches_every_crest_to_xtol_in_levels_calls():
    # Nested grids: level spacing 2 w / n with n = 2 ceil(sqrt(w / xtol)) = 30 intervals
    # for w = 0.02 Hz, xtol = 1e-4 Hz: 1.3e-3 Hz, then 8.9e-5 Hz <= xtol; the crest of a
    # unimodal function lies within one spacing of the best point of each level.
    crests = np.array([1.6512, 1.7734, 1.9001, 2.1890])  # windows do not overlap
    centres = np.round(crests, 2)  # within the window w of their crest

    def fun(x):
        calls.append(np.size(x))
        return -(np.abs(np.subtract.outer(x, crests)).min(axis=-1) ** 1.5)

    calls = []
    x, v = zoom_max(fun, centres, fun(centres), 0.02, (1.6, 2.2), 1e-4, levels=2)
    assert len(calls) == 1 + 2
    assert x == pytest.approx(crests, abs=1e-4)
    assert np.array_equal(v, fun(x))


def gsdf_response(f1: float):
    """Peak |a| of a unit-mass GSDF from rest under the Table 2 load (exact closed form,
    record until the transient has decayed to 0.1 %), for one or many step frequencies."""
    osc = Oscillator(1.0, 2 * math.pi * f1, ZETA)
    t = np.arange(0.0, math.log(1e3) / (ZETA * osc.omega), 1 / (24 * 8.8))

    def one(fs):
        r = ClosedFormResponse(osc, HarmonicForce(*LOAD.components(float(fs))))
        return peak_abs(r.acceleration, t)[0]

    return one, lambda fs: np.array([one(f) for f in np.atleast_1d(fs)])


@pytest.mark.parametrize("f1", [6.71, 3.78, 8.3, 2.7, 4.4])
def test_vectorised_search_equals_scalar_search(f1):
    # Same candidates and brackets; both refinements leave f_s within xtol = 1e-4 Hz of
    # the crest, where the peak curve is flat to p (1 - k df^2) with k <= 2e3 /Hz^2 at
    # 1 % damping (measured): the peaks agree to 2e-5, the step frequencies to 2 xtol.
    one, many = gsdf_response(f1)
    modes = [(f1, ZETA, 1.0)]
    fs_s, v_s = maximise_over_range(one, f1, LOAD, modes=modes)
    calls = []

    def counted(fs):
        calls.append(np.asarray(fs).copy())
        return many(fs)

    fs_v, v_v = maximise_over_range_vectorised(counted, f1, LOAD, modes=modes)
    # the first zoom level rides with the candidates: two calls for one bracket, at most
    # three with a runner-up; no step frequency is evaluated twice
    evaluated = np.concatenate(calls)
    assert 2 <= len(calls) <= 3
    assert np.unique(evaluated).size == evaluated.size
    assert v_v == pytest.approx(v_s, rel=2e-5)
    assert fs_v == pytest.approx(fs_s, abs=2e-4)
    assert v_v == pytest.approx(one(fs_v), rel=1e-12)  # the value at the f_s returned


@pytest.mark.parametrize("f1", [6.71, 3.78, 8.3, 2.7, 4.4, 4.35])
def test_prefetch_changes_nothing_but_the_calls(f1):
    # prefetch evaluates the candidates and Brent's opening steps in one call; the search
    # then evaluates the same step frequencies as without it (same order, same values), so
    # the result is identical and the scalar calls are the others.
    from footcheck.loads.step_frequency import brent_opening

    one, many = gsdf_response(f1)
    modes = [(f1, ZETA, 1.0)]
    plain = []
    want = maximise_over_range(lambda f: plain.append(f) or one(f), f1, LOAD, modes=modes)
    scalar, ahead = [], []

    def batch(fs):
        ahead.extend(fs.tolist())
        return many(fs)

    got = maximise_over_range(
        lambda f: scalar.append(f) or one(f), f1, LOAD, modes=modes, prefetch=batch
    )
    assert got == want
    assert set(scalar) <= set(plain)
    assert set(plain) == set(scalar) | (set(ahead) & set(plain))
    assert len(scalar) <= len(plain) - 3  # the candidates (>= 2 range ends + a crest) at least
    # the opening points are Brent's own: on a crest both are evaluated without prefetch
    lo, hi = LOAD.step_range
    assert brent_opening(1.9, 1.88, 1.92, 1e-4) == pytest.approx(
        [1.9 - 0.00764, 1.9 + 0.00764], abs=2e-5
    )
    assert brent_opening(hi, hi - 0.02, hi, 1e-4) == [hi - 1e-4]
