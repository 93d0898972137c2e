"""The warm-started worst-step-frequency search against the search from scratch.

Reference: the same engine with ``search="exhaustive"`` (every point searched from
scratch: coarse grid with the resonances, zoom of the best two candidates, parabolic
polish at 24 samples per cycle; the search of footcheck before the warm start), computed
here on random grids.

Tolerance 0.2 %. Both searches return actual peaks |a(t)| of the closed form at the step
frequency they settle on, so they differ only by where they settle: each resolves the
worst step frequency to 0.001 Hz, which costs at most (0.0005 i / (zeta f))^2 / 2 of a
resonance crest (0.2 % for zeta = 0.5 % at f = 1.6 Hz; docs/method-spectrum.md, error
budget), and either may end on the better side.
"""

import numpy as np
import pytest

from footcheck.spectrum import moving_pseudo_force_spectrum, pseudo_force_spectrum
from footcheck.spectrum.result import SpectrumError

TOL = 2e-3


def random_grid(seed: int) -> tuple[np.ndarray, list[float]]:
    """Consecutive natural frequencies (random start and spacing) and two damping ratios."""
    rng = np.random.default_rng(seed)
    step = rng.choice([0.001, 0.005, 0.01, 0.02])
    n = int(rng.integers(20, 41))
    start = rng.uniform(1.0, 10.0 - n * step)
    f = np.round(start + step * np.arange(n), 4)
    z = sorted(rng.choice([0.005, 0.01, 0.02, 0.03, 0.05], 2, replace=False).tolist())
    return f, z


@pytest.mark.parametrize("seed", [11, 12, 13, 14])
def test_warm_search_equals_search_from_scratch(seed):
    f, z = random_grid(seed)
    warm = pseudo_force_spectrum(f, z)
    ref = pseudo_force_spectrum(f, z, search="exhaustive")
    np.testing.assert_allclose(warm.pseudo_force, ref.pseudo_force, rtol=TOL)
    # the same crest: where they differ in step frequency by more than the resolution,
    # the ordinates still agree (a flat plateau or two equal range ends)
    assert np.all((warm.step_frequency >= 1.6) & (warm.step_frequency <= 2.2))


@pytest.mark.parametrize("seed", [21, 22])
def test_warm_search_equals_search_from_scratch_moving(seed):
    f, z = random_grid(seed)
    f = f[:24]
    warm = moving_pseudo_force_spectrum(25.0, f, z)
    ref = moving_pseudo_force_spectrum(25.0, f, z, search="exhaustive")
    np.testing.assert_allclose(warm.pseudo_force, ref.pseudo_force, rtol=TOL)


def test_warm_search_on_the_paper_bridges_frequencies():
    # the five f1 of the paper's bridges (Table 4), as one grid: neighbours far apart,
    # so every point is an anchor or predicted from far away
    f = [3.245, 3.781, 4.418, 5.213, 6.709]
    warm = pseudo_force_spectrum(f, [0.01])
    ref = pseudo_force_spectrum(f, [0.01], search="exhaustive")
    np.testing.assert_allclose(warm.pseudo_force, ref.pseudo_force, rtol=TOL)


def test_unknown_search_names_the_valid_ones():
    with pytest.raises(SpectrumError, match="valid: warm, exhaustive"):
        pseudo_force_spectrum([2.0], search="fast")


def test_warm_search_raises_no_numeric_warning():
    # the CLI reports any numpy RuntimeWarning of the analysis on stderr; range-end
    # optima (masked sides of the final parabola) must not produce one
    import warnings

    f, z = random_grid(11)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        sp = pseudo_force_spectrum(np.round(np.arange(1.0, 10.0, 0.05), 2), z)
        moving_pseudo_force_spectrum(30.0, f[:12], z)
    assert np.any(np.isin(sp.step_frequency, [1.6, 2.2]))  # range ends were hit


def test_result_does_not_depend_on_the_thread_count():
    # every item is evaluated on the phase grid of its group (the grid does not depend on
    # which other items share a kernel call), so one and two threads give the same numbers
    f = np.round(np.arange(300, 461, 2) / 100, 2)  # 3.00-4.60 Hz: the i = 2 range
    one = pseudo_force_spectrum(f, (0.005, 0.02), workers=1)
    two = pseudo_force_spectrum(f, (0.005, 0.02), workers=2)
    np.testing.assert_array_equal(one.pseudo_force, two.pseudo_force)
    np.testing.assert_array_equal(one.step_frequency, two.step_frequency)


def test_result_does_not_depend_on_the_points_per_chunk(monkeypatch):
    # a stage's points depend only on the stages before it, so searching them in chunks
    # of 7 (several per stage, the last one short) gives the numbers of one chunk
    from footcheck.spectrum import engine

    f = np.round(np.arange(300, 461, 2) / 100, 2)
    whole = pseudo_force_spectrum(f, (0.005, 0.02))
    monkeypatch.setattr(engine, "POINTS_PER_CHUNK", 7)
    chunked = pseudo_force_spectrum(f, (0.005, 0.02))
    np.testing.assert_array_equal(whole.pseudo_force, chunked.pseudo_force)
    np.testing.assert_array_equal(whole.step_frequency, chunked.step_frequency)


@pytest.mark.parametrize(
    ("f0", "zeta"),
    [
        (1.000, 0.005),  # detuned start-up crests below the range (a comb of them)
        (3.600, 0.01),  # the second-harmonic resonance crest, followed as f / 2
        (4.340, 0.02),  # the second harmonic leaving the range at 2.2 Hz
        (6.540, 0.005),  # third harmonic at the range end, fourth resonant
        (9.550, 0.02),  # start-up crests that leave the 2.2 Hz end and return
    ],
)
def test_warm_search_on_fine_grids(f0, zeta):
    # 0.001 Hz steps (the --f-step 0.001 grid): anchors 0.128 Hz apart, the points every
    # 0.016 Hz between them with every coarse candidate, the rest between two of those
    # that follow one resonance crest or settled on one range end with fewer candidates
    f = np.round(f0 + 0.001 * np.arange(129), 3)
    warm = pseudo_force_spectrum(f, [zeta])
    ref = pseudo_force_spectrum(f, [zeta], search="exhaustive")
    np.testing.assert_allclose(warm.pseudo_force, ref.pseudo_force, rtol=TOL)


@pytest.mark.parametrize("zeta", [0.005, 0.01, 0.02])
def test_warm_search_where_crests_leave_a_range_end(zeta):
    # 1.00-1.32 Hz by 0.01 Hz: between anchors 0.32 Hz apart the points 0.04 Hz apart
    # are searched with every coarse candidate; below 1.1 Hz a detuned start-up crest
    # leaves the 1.6 Hz end and returns to it, so neighbours on that end do not imply
    # that the points between them are (they keep the grid near the end)
    f = np.round(np.arange(100, 133) / 100.0, 2)
    warm = pseudo_force_spectrum(f, [zeta])
    ref = pseudo_force_spectrum(f, [zeta], search="exhaustive")
    np.testing.assert_allclose(warm.pseudo_force, ref.pseudo_force, rtol=TOL)


def _load(orders, step_range):
    """A walking load other than the default: the harmonics ``orders`` (DLF 0.4 for the
    first given, 0.1 for the others, phase pi/2 after the first) on ``step_range``."""
    from footcheck.loads.walking import Harmonic, WalkingLoad

    harmonics = tuple(
        Harmonic(n, 0.4 if k == 0 else 0.1, 0.0 if k == 0 else np.pi / 2)
        for k, n in enumerate(orders)
    )
    return WalkingLoad(weight=700.0, harmonics=harmonics, step_range=step_range)


@pytest.mark.parametrize(
    ("orders", "step_range", "f", "zetas"),
    [
        # a crest that leaves the 2.3 Hz end by more than the final polish walks, between
        # neighbours settled on that end (9.14-9.17 Hz and 9.50 Hz were 0.30-0.36 % low
        # when such an end was not zoomed)
        ((1, 2), (1.25, 2.3), np.round(np.arange(900, 961) / 100.0, 2), [0.005, 0.01]),
        # harmonics 2 and 4 only: a crest 0.016 Hz inside the 1.6 Hz end (0.18 % low when
        # settled ends were not zoomed: inside the budget, so coverage rather than a catch)
        ((2, 4), (1.6, 2.4), np.round(np.arange(180, 196) / 100.0, 2), [0.01]),
    ],
)
def test_warm_search_on_other_walking_loads(orders, step_range, f, zetas):
    # one-sided: both are actual peaks |a(t)| at the step frequency each settles on, so
    # the larger is the better estimate of the worst; here the warm search is up to
    # 0.37 % above the search from scratch (9.16-9.17 Hz, zeta = 1 %), whose zoom of its
    # best two coarse candidates misses that crest. It must never be below by more than
    # the budget.
    load = _load(orders, step_range)
    warm = pseudo_force_spectrum(f, zetas, load=load)
    ref = pseudo_force_spectrum(f, zetas, load=load, search="exhaustive")
    assert np.all(warm.pseudo_force >= (1.0 - TOL) * ref.pseudo_force)
