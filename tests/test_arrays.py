"""footcheck.arrays: unique_sorted and median are numpy's for arrays without NaN; exp_powers."""

import numpy as np
import pytest

from footcheck.arrays import exp_powers, median, unique_sorted


@pytest.mark.parametrize("seed", range(5))
def test_equals_numpy_unique_on_floats_and_ints_with_repeats(seed) -> None:
    rng = np.random.default_rng(seed)
    floats = np.round(rng.uniform(-3.0, 3.0, 200), 1)  # many repeats
    ints = rng.integers(0, 20, (10, 7))
    for a in (floats, ints, floats[:1], floats[:0], np.array([2.0, 2.0]), [3, 1, 3]):
        got, want = unique_sorted(a), np.unique(a)
        assert got.dtype == want.dtype
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("n", [1, 2, 3, 10, 11])
def test_median_equals_numpy_median(n) -> None:
    a = np.random.default_rng(n).uniform(0.0, 1.0, n)
    assert median(a) == float(np.median(a))
    assert median(np.full(n, 0.01)) == float(np.median(np.full(n, 0.01)))


def test_median_of_nothing_is_an_error() -> None:
    with pytest.raises(ValueError):
        median([])


def test_minus_zero_and_zero_are_one_value_as_in_numpy() -> None:
    np.testing.assert_array_equal(unique_sorted([0.0, -0.0, 1.0]), np.unique([0.0, -0.0, 1.0]))


def test_does_not_import_numpy_ma() -> None:
    # numpy 2.x loads numpy.ma on first use (np.unique, np.median); 1.x with numpy itself
    import subprocess
    import sys

    code = (
        "import sys, numpy; from footcheck.arrays import median, unique_sorted; "
        "before = 'numpy.ma' in sys.modules; "
        "unique_sorted([2.0, 1.0, 2.0]); median([1.0, 2.0]); "
        "print(before, 'numpy.ma' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    before, after = out.stdout.split()
    assert after == before


@pytest.mark.parametrize("n", [1, 2, 7, 48, 97])
def test_exp_powers_equal_the_exponentials_of_the_multiples(n) -> None:
    # exp(m log_a) by the two-level table against numpy.exp of each multiple: the phase
    # of m log_a is rounded either way, so they agree to ~ m |log_a| eps (a few 1e-15 here)
    rng = np.random.default_rng(n)
    log_a = -rng.uniform(0.0, 0.1, 6) + 1j * rng.uniform(-1.0, 1.0, 6)
    m = np.arange(n)
    want = np.exp(m[:, None] * log_a[None, :])
    got = exp_powers(log_a, n)
    assert got.shape == (n, 6)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-13)
    grid = log_a.reshape(2, 3)
    np.testing.assert_allclose(exp_powers(grid, n), want.reshape(n, 2, 3), rtol=0, atol=1e-13)
