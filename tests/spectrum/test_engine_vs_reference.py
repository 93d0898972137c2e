"""The engine against a straightforward reference: one closed-form time history per step
frequency on a fine time grid, brute-force scan of the walking range.

Reference: footcheck.spectrum.reference (ClosedFormResponse sampled 30 times per cycle of
the fastest component + peak_abs refinement; f_s scanned at 0.01 Hz plus the exact
resonances f/i, then at 0.001 Hz around the best).

Tolerance 0.5 % (the engine's accuracy target). The two differ only by (a) sampling
error of the reference (< 1e-4 after refinement) and (b) the step-frequency resolution:
both resolve f_s to 0.001 Hz, which costs at most (0.0005 i / (zeta f))^2 / 2 of a
resonance crest (0.2 % for zeta = 0.5 % at f = 1.6 Hz).
"""

import math

import numpy as np
import pytest

from footcheck.dynamics.sdof import (
    ClosedFormResponse,
    HarmonicForce,
    Oscillator,
    steady_state_duration,
)
from footcheck.loads.walking import murray_table2, murray_table3
from footcheck.spectrum import moving_pseudo_force_spectrum, pseudo_force_spectrum
from footcheck.spectrum.engine import load_arrays
from footcheck.spectrum.kernel import modal_coefficients, periodic_peak
from footcheck.spectrum.reference import reference_pseudo_force, time_history_peak

POINTS = [
    (6.71, 0.01),  # detuned third harmonic at the range end: transient overshoot
    (1.3, 0.005),  # below the walking range, long transient
    (2.7, 0.005),  # between the first two harmonic ranges
    (3.78, 0.01),  # second-harmonic resonance (paper's 30 m bridge)
    (4.6, 0.02),
    (9.5, 0.05),  # above all ranges: start-up governs
]


@pytest.fixture(scope="module")
def engine():
    f = sorted({p[0] for p in POINTS})
    z = sorted({p[1] for p in POINTS})
    return pseudo_force_spectrum(f, z)


@pytest.mark.parametrize(("f", "zeta"), POINTS)
def test_engine_matches_brute_force_reference(engine, f, zeta):
    ref, _ = reference_pseudo_force(f, zeta, samples_per_cycle=30)
    assert engine.at(f, zeta) == pytest.approx(ref, rel=5e-3)


def _two_harmonics(orders, step_range):
    """Harmonic ``orders[0]`` with DLF 0.4, the others 0.1 at a quarter turn (700 N)."""
    from footcheck.loads.walking import Harmonic, WalkingLoad

    harmonics = tuple(
        Harmonic(n, 0.4 if k == 0 else 0.1, 0.0 if k == 0 else math.pi / 2)
        for k, n in enumerate(orders)
    )
    return WalkingLoad(weight=700.0, harmonics=harmonics, step_range=step_range)


@pytest.mark.parametrize(
    ("f", "zeta", "load"),
    [
        (9.296, 0.05, None),  # 350.000 N found against the reference's 350.873 N (-0.25 %)
        (9.3, 0.05, None),
        (8.22, 0.02, ((1, 2), (1.25, 2.3))),  # 280.000 against 283.852 N (-1.4 %)
        (9.2, 0.05, ((1, 3), (1.5, 2.5))),  # 280.000 against 283.336 N (-1.2 %)
        (9.58, 0.03, ((1,), (1.6, 2.2))),  # 280.000 against 281.409 N (-0.5 %)
    ],
)
def test_a_crest_behind_the_start_value_is_found(f, zeta, load):
    # f above every harmonic range: the response at t = 0 (the load's own value, 350 or
    # 280 N) is the largest sample at every step frequency, and the crest above it near
    # the top of the range was left unpolished (the values in the comments, before the
    # fix). The reference's own error is < 1e-4 (module docstring)
    walking = murray_table2() if load is None else _two_harmonics(*load)
    ref, _ = reference_pseudo_force(f, zeta, load=walking, samples_per_cycle=30)
    got = pseudo_force_spectrum([f], [zeta], load=walking).pseudo_force[0, 0]
    assert got == pytest.approx(ref, rel=2e-4)


def test_vectorised_closed_form_matches_sdof_closed_form():
    # modal_coefficients is the vectorised ClosedFormResponse: same a(t) to rounding
    load = murray_table2()
    orders, force = load_arrays(load)
    f, zeta, fs = 4.3, 0.02, 1.93
    osc = Oscillator(1.0, 2 * math.pi * f, zeta)
    amp, om, ph = load.components(fs)
    t = np.linspace(0.0, 7.0, 57)
    expected = ClosedFormResponse(osc, HarmonicForce(amp, om, ph)).acceleration(t)
    w = 2 * math.pi * fs * orders[None, :]
    c, b, lam = modal_coefficients(np.array([osc.omega]), np.array([zeta]), w, force)
    got = np.real(np.exp(1j * np.outer(t, w[0])) @ c[0] + b[0] * np.exp(lam[0] * t))
    np.testing.assert_allclose(got, expected, atol=1e-10 * np.abs(expected).max())


def test_kernel_peak_matches_dense_time_history():
    # one step frequency per item, random over the default grid's range
    rng = np.random.default_rng(7)
    n = 12
    f = rng.uniform(1.0, 10.0, n)
    zeta = rng.choice([0.005, 0.01, 0.02, 0.05], n)
    fs = rng.uniform(1.6, 2.2, n)
    omega = 2 * math.pi * f
    dur = steady_state_duration(zeta, omega)
    orders, force = load_arrays(murray_table2())
    peak, _, _ = periodic_peak(omega, zeta, fs, dur, orders, force)
    for k in range(n):
        ref = time_history_peak(f[k], zeta[k], fs[k], samples_per_cycle=30)
        assert peak[k] == pytest.approx(ref, rel=1e-4)


def test_kernel_peak_at_a_crest_just_before_the_window_end():
    # f = 4.39 Hz, zeta = 5 %, f_s = 2.2 Hz (a point of the default spectrum): the
    # response still grows at T = ln(1000) / (zeta omega) = 5.009 s and its largest crest
    # is 0.6 ms before T, in a period whose sample at that phase lies after T. Reference:
    # the closed form sampled every 5 us (error <= sup|a''| dt^2 / 8 ~ (omega dt)^2 / 8
    # of the peak = 2e-9)
    f, zeta, fs = 4.39, 0.05, 2.2
    orders, force = load_arrays(murray_table2())
    omega, z, s = np.array([2 * math.pi * f]), np.array([zeta]), np.array([fs])
    dur = steady_state_duration(z, omega)
    w = 2 * math.pi * fs * orders[None, :]
    c, b, lam = modal_coefficients(omega, z, w, force)
    t = np.linspace(0.0, dur[0], 1_000_001)
    a = np.real(b[0] * np.exp(lam[0] * t))
    for ck, wk in zip(c[0], w[0], strict=True):
        a += np.real(ck * np.exp(1j * wk * t))
    peak, _, _ = periodic_peak(omega, z, s, dur, orders, force)
    assert peak[0] == pytest.approx(np.abs(a).max(), rel=1e-7)


@pytest.mark.parametrize(("span", "f", "zeta"), [(30.0, 3.7809, 0.01), (15.0, 6.7092, 0.01)])
def test_moving_engine_matches_reference(span, f, zeta):
    sp = moving_pseudo_force_spectrum(span, [f], [zeta])
    # the same step frequency: closed-form time history over the crossing
    ref = time_history_peak(f, zeta, sp.step_frequency[0, 0], span=span, speed=murray_table3())
    assert sp.pseudo_force[0, 0] == pytest.approx(ref, rel=1e-4)
    # and the worst step frequency by brute force
    ref_worst, _ = reference_pseudo_force(
        f, zeta, span=span, speed=murray_table3(), scan_step=0.02, samples_per_cycle=30
    )
    assert sp.pseudo_force[0, 0] == pytest.approx(ref_worst, rel=5e-3)
