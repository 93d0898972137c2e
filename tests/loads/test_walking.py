"""The walking-load model and the step-frequency rules (paper, Tables 2 and 3)."""

import math

import numpy as np
import pytest

from footcheck.loads.step_frequency import maximise_over_range, resonant_step_frequency
from footcheck.loads.walking import murray_table2, murray_table3

LOAD = murray_table2()


def test_force_at_t0_is_first_harmonic_jump():
    # F(0) = P (0.5 cos 0 + 0.2 cos pi/2 + ...) = 0.5 P (Table 2 phases)
    assert LOAD.force(np.array([0.0]), 2.0)[0] == pytest.approx(350.0)


def test_harmonic_i_acts_at_i_fs():
    # the mean of F(t) cos(2 pi 3 fs t + pi/2) over one step period is P alpha_3 / 2
    fs = 1.8
    t = np.linspace(0, 1 / fs, 20001)[:-1]
    proj = np.mean(LOAD.force(t, fs) * np.cos(2 * math.pi * 3 * fs * t + math.pi / 2))
    assert proj == pytest.approx(700 * 0.1 / 2, rel=1e-9)


def test_harmonic_ranges_table2():
    ranges = [f for h in LOAD.harmonics for f in LOAD.harmonic_range(h)]
    assert ranges == pytest.approx([1.6, 2.2, 3.2, 4.4, 4.8, 6.6, 6.4, 8.8])


@pytest.mark.parametrize(("fs", "v"), [(1.7, 1.1), (2.0, 1.5), (2.3, 2.2), (1.85, 1.3)])
def test_speed_table3_interpolation(fs, v):
    assert murray_table3()(fs) == pytest.approx(v)


def test_speed_outside_table():
    # below 1.7 Hz the first segment (0.4 m/s per 0.3 Hz) is continued, or clamped
    assert murray_table3("extrapolate")(1.6) == pytest.approx(1.1 - 0.1 * 0.4 / 0.3)
    assert murray_table3("clamp")(1.6) == pytest.approx(1.1)
    assert murray_table3("extrapolate")(2.4) == pytest.approx(2.2 + 0.1 * 0.7 / 0.3)


@pytest.mark.parametrize(
    ("f1", "order", "fs", "inside"),
    [
        (3.78, 2, 1.89, True),  # paper Section 2.4: 30 m span resonates with the 2nd harmonic
        (5.21, 3, 5.21 / 3, True),
        (1.9, 1, 1.9, True),
        (6.71, 4, 6.71 / 4, True),  # only the 4th range (6.4-8.8) contains 6.71 Hz
        (4.42, 2, 2.2, False),  # between 4.4 and 4.8: nearest is 2 x 2.2 = 4.4 Hz
        (2.9, 2, 1.6, False),  # 2 x 1.6 = 3.2 Hz misses by 0.3 Hz, 2.2 Hz by 0.7 Hz
    ],
)
def test_resonant_rule(f1, order, fs, inside):
    c = resonant_step_frequency(f1, LOAD)
    assert (c.harmonic.order, c.in_range) == (order, inside)
    assert c.step_frequency == pytest.approx(fs)


def test_resonant_rule_overlap_takes_larger_dlf():
    # 6.5 Hz lies in both 4.8-6.6 (3rd, alpha 0.1) and 6.4-8.8 (4th, alpha 0.05)
    assert resonant_step_frequency(6.5, LOAD).harmonic.order == 3


def test_maximise_over_range_finds_interior_peak():
    # a sharp peak at 1.9034 Hz between grid points (grid step 0.01 Hz)
    def response(f):
        return 1.0 / (1e-6 + (f - 1.9034) ** 2)

    f, v = maximise_over_range(response, 100.0, LOAD)
    assert f == pytest.approx(1.9034, abs=2e-4)
