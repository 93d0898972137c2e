"""Vectorised modal closed form (footcheck.fe.closed_form) against the per-mode oscillator.

Reference: footcheck.dynamics.sdof.ClosedFormResponse (Clough & Penzien, Dynamics of
Structures, 2nd ed., Sections 3-2 and 3-3), itself tested against the resonance closed
forms in tests/dynamics/test_sdof.py. Same formulas evaluated in another order: equal to
round-off (1e-12 of the largest value).
"""

import numpy as np
import pytest

from footcheck.dynamics.sdof import ClosedFormResponse, HarmonicForce, Oscillator
from footcheck.fe.closed_form import ModalHarmonicResponse

OMEGA = np.array([11.0, 23.5, 40.2, 77.0])
ZETA = np.array([0.01, 0.02, 0.005, 0.03])
W = np.array([12.0, 24.0, 36.0])
PHASE = np.array([0.0, -1.2, 2.0])
AMP = np.array([[1.0, 0.3, -0.2], [0.5, -0.7, 0.1], [2.0, 0.0, 0.4], [-0.3, 0.2, 0.9]])


@pytest.mark.parametrize("t0, x0, v0", [(0.0, 0.0, 0.0), (1.3, 0.02, -0.05)])
def test_matches_per_mode_closed_form(t0, x0, v0):
    x0s, v0s = x0 * np.arange(1, 5), v0 * np.arange(4, 0, -1)
    vec = ModalHarmonicResponse(OMEGA, ZETA, AMP, W, PHASE, t0, x0s, v0s)
    t = t0 + np.linspace(0.0, 12.0, 997)
    x, v, a = vec.state(t)
    acc = vec.acceleration(t)
    for n in range(OMEGA.size):
        one = ClosedFormResponse(
            Oscillator(1.0, OMEGA[n], ZETA[n]),
            HarmonicForce(AMP[n], W, PHASE),
            t0=t0,
            x0=float(x0s[n]),
            v0=float(v0s[n]),
        )
        for got, want in zip(
            (x[:, n], v[:, n], a[:, n], acc[:, n]),
            (*one.state(t), one.state(t)[2]),
            strict=True,
        ):
            assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(want))


# Harmonics that are not integer multiples of one frequency (the ramp's W +- pi/T_r):
# the phasors are then one exponential per harmonic, not powers of one phasor.
W_GENERAL = np.array([12.0, 25.3, 36.7])


@pytest.mark.parametrize("w", [W, W_GENERAL], ids=["multiples", "general"])
def test_both_phasor_paths_match_per_mode_closed_form(w):
    vec = ModalHarmonicResponse(OMEGA, ZETA, AMP, w, PHASE)
    assert (vec._powers is not None) == (w is W)
    t = np.linspace(0.0, 40.0, 4001)  # long record: the powers' round-off must not grow
    acc = vec.acceleration(t)
    for n in range(OMEGA.size):
        one = ClosedFormResponse(
            Oscillator(1.0, OMEGA[n], ZETA[n]), HarmonicForce(AMP[n], w, PHASE)
        )
        want = one.state(t)[2]
        assert np.max(np.abs(acc[:, n] - want)) <= 1e-12 * np.max(np.abs(want))


@pytest.mark.parametrize("w", [W, W_GENERAL], ids=["multiples", "general"])
def test_combined_acceleration_is_the_weighted_modal_sum(w):
    # a(x_r, t) = sum_n phi_n(x_r) q_n''(t) (modal superposition), weights applied to the
    # coefficients instead of the modal records: equal to round-off
    vec = ModalHarmonicResponse(OMEGA, ZETA, AMP, w, PHASE, 0.7, 0.01, -0.02)
    weights = np.array([[0.3, -1.2, 0.05, 0.7], [1.0, 0.0, -0.4, 0.2]])
    t = 0.7 + np.linspace(0.0, 30.0, 2001)
    want = weights @ vec.acceleration(t).T
    got = vec.combined_acceleration(t, weights)
    assert got.shape == (2, t.size)
    assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(want))


@pytest.mark.parametrize("w", [W, W_GENERAL], ids=["multiples", "general"])
@pytest.mark.parametrize("n", [1, 2, 17, 2001])
def test_uniform_grid_record_equals_the_record_at_those_times(w, n):
    # on_grid sums the same terms with rho^k = rho^(jB) rho^i instead of one
    # exponential per time: equal to round-off of the phase (1e-12 of the largest value)
    vec = ModalHarmonicResponse(OMEGA, ZETA, AMP, w, PHASE, 0.7, 0.01, -0.02)
    weights = np.array([[0.3, -1.2, 0.05, 0.7], [1.0, 0.0, -0.4, 0.2]])
    start, step = 0.9, 30.0 / 2000
    t = start + step * np.arange(n)
    want = vec.combined_acceleration(t, weights)
    got = vec.terms(weights).on_grid(start, step, n)
    assert got.shape == (2, n)
    assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(want))


def test_batch_of_loads_equals_each_load():
    # harmonic_terms with a leading batch axis (several load frequencies, the worst-f_s
    # search's batch) gives each load's own sum: the same formulas, broadcast
    from footcheck.fe.closed_form import harmonic_terms

    weights = np.array([[0.3, -1.2, 0.05, 0.7], [1.0, 0.0, -0.4, 0.2]])
    ws = np.array([W * 0.9, W, W * 1.07])
    batch = harmonic_terms(OMEGA, ZETA, AMP, ws, PHASE, weights)
    t = np.linspace(0.0, 25.0, 1201)
    grid = batch.on_grid(0.0, t[1], t.size)
    own = batch.at(np.broadcast_to(t, (3, 2, t.size)))
    assert grid.shape == own.shape == (3, 2, t.size)
    for k, w in enumerate(ws):
        want = ModalHarmonicResponse(OMEGA, ZETA, AMP, w, PHASE).combined_acceleration(t, weights)
        scale = np.max(np.abs(want))
        assert np.max(np.abs(batch.at(t)[k] - want)) <= 1e-12 * scale
        assert np.max(np.abs(grid[k] - want)) <= 1e-12 * scale
        assert np.max(np.abs(own[k] - want)) <= 1e-12 * scale
