"""Peak refinement of exactly known functions (footcheck.dynamics.peaks)."""

import math

import numpy as np
import pytest

from footcheck.dynamics.peaks import peak_abs, refine_peak


def test_peak_refinement_finds_crest_between_samples():
    # |cos(w t)| peaks at 1 exactly; a grid with 7 samples per period misses it by ~9 %
    w = 2 * math.pi
    t = np.linspace(0.05, 3.05, 22)
    peak, when = peak_abs(lambda s: np.cos(w * s), t)
    assert peak == pytest.approx(1.0, abs=1e-9)


def test_near_equal_crests_ranked_by_parabola_not_by_samples():
    # A slow Gaussian envelope over a 1.013 Hz cosine: many crests of nearly equal height,
    # each sampled at another phase by a 12-per-second grid. The best raw sample lies on
    # another crest (t = 1.0 s) than the true peak (t = 1.4808 s); ranking the candidates by
    # their parabola finds the right one even when only one is refined. Reference: a
    # brute-force maximum on 2e6 points (sampling error (w dt)^2/2 ~ 5e-11).
    def f(s):
        return np.exp(-0.01 * (s - 1.5) ** 2) * np.cos(2 * math.pi * 1.013 * s)

    t = np.arange(0.0, 3.0, 1 / 12)
    dense = np.linspace(0.0, 3.0, 2_000_001)
    ref = np.abs(f(dense)).max()
    assert abs(t[np.argmax(np.abs(f(t)))] - dense[np.argmax(np.abs(f(dense)))]) > 0.4
    peak, when = refine_peak(f, t, f(t), n_candidates=1)
    assert peak == pytest.approx(ref, rel=1e-9)
    assert when == pytest.approx(1.4808, abs=1e-3)
