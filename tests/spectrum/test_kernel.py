"""footcheck.spectrum.kernel: its building blocks against the formulas they stand for.

The slow-phasor extreme against the largest value over every period of the window (the
exact discrete maximum it claims to find), the small-angle cosine and sine against numpy,
and the acceleration derivatives against the closed form written term by term.
"""

import numpy as np
import pytest

from footcheck.spectrum import kernel


def _slow_items(seed, n=400, m=24):
    """Random items that take the slow branch: |phi| <= SLOW_PHI and its crest condition."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(1e-4, 0.2, n)
    phi = rng.uniform(-kernel.SLOW_PHI, kernel.SLOW_PHI, n)
    phi[:10] = 0.0  # a phasor that does not turn
    phi[10:20] = 1e-9
    ok = kernel.TWO_PI * q / np.maximum(np.abs(phi), 1e-300) >= (q**2 + phi**2) / 4
    q, phi = q[ok], phi[ok]
    n = q.size
    bcoef = rng.normal(size=n) * 10 ** rng.uniform(0, 3, n) * np.exp(1j * rng.uniform(0, 7, n))
    lam_tau = -q + 1j * (phi + kernel.TWO_PI * rng.integers(0, 5, n))
    u = np.arange(m) / m
    b = bcoef[:, None] * np.exp(np.outer(lam_tau, u))
    p = rng.normal(size=(n, m)) * np.abs(bcoef)[:, None] * rng.uniform(0, 2, (n, 1))
    n_max = np.floor(rng.uniform(0, 300, n)[:, None] - u[None, :]).clip(0)
    z_max = np.exp(lam_tau[:, None] * n_max)
    el = {
        "p": p,
        "br": b.real,
        "bi": b.imag,
        "beta": np.angle(bcoef)[:, None] + np.outer(lam_tau.imag, u),
        "u": np.broadcast_to(u, p.shape),
        "n_max": n_max,
        "zr": z_max.real,
        "zi": z_max.imag,
    }
    return el, kernel._slow_rows(q, phi, bcoef), b, p, n_max, np.exp(lam_tau)


@pytest.mark.parametrize("seed", range(3))
def test_slow_extreme_is_the_largest_value_over_every_period(seed):
    el, row, b, p, n_max, z = _slow_items(seed)
    values, periods = kernel._slow_candidates(el, {k: v[:, None] for k, v in row.items()})
    got = np.max(np.stack(values), axis=0)
    # every period n = 0 .. n_max of every phase: |p + Re(b z^n)|
    n_all = np.arange(int(n_max.max()) + 1)
    zn = z[:, None] ** n_all[None, :]  # (items, periods)
    every = np.abs(p[:, :, None] + (b[:, :, None] * zn[:, None, :]).real)
    every[n_all[None, None, :] > n_max[:, :, None]] = -np.inf
    want = every.max(axis=2)
    scale = np.abs(p) + np.abs(b)  # the size of the terms: rounding is relative to it
    assert np.max(np.abs(got - want) / scale) < 1e-12
    # the period of the best candidate attains that value
    pick = np.argmax(np.stack(values), axis=0)
    n_best = np.take_along_axis(np.stack(periods), pick[None], axis=0)[0].astype(int)
    at = np.take_along_axis(every, n_best[:, :, None], axis=2)[:, :, 0]
    assert np.max(np.abs(at - want) / scale) < 1e-12


def test_small_angle_cosine_and_sine_to_an_ulp():
    d = np.linspace(-kernel.SLOW_PHI, kernel.SLOW_PHI, 100001)
    c, s = kernel._cos_sin_small(d)
    assert np.max(np.abs(c - np.cos(d))) <= 2.3e-16  # two ulps of numbers near 1
    ulp = np.spacing(np.abs(np.sin(d)))
    assert np.max(np.abs(s - np.sin(d)) / ulp) <= 2.0  # numpy's sin is itself ~1 ulp
    assert np.all(np.abs(s) <= np.abs(d))  # sin is below its argument (a term check)


@pytest.mark.parametrize("orders", [(1.0, 2.0, 3.0, 4.0), (1.0, 2.0, 3.5), (2.0,)])
def test_acceleration_derivatives_are_the_closed_form(orders):
    # a = Re(sum c_k e^{i w_k t} + b e^{lam t}); a' and a'' term by term
    rng = np.random.default_rng(len(orders))
    n = 50
    fs = rng.uniform(1.6, 2.2, n)
    w = kernel.TWO_PI * fs[:, None] * np.array(orders)[None, :]
    c = rng.normal(size=w.shape) + 1j * rng.normal(size=w.shape)
    b = rng.normal(size=n) + 1j * rng.normal(size=n)
    lam = -rng.uniform(0.01, 0.5, n) + 1j * rng.uniform(5.0, 60.0, n)
    t = rng.uniform(0.0, 100.0, (3, n))
    g = c[None] * np.exp(1j * w[None] * t[:, :, None])  # (3, n, k)
    h = b * np.exp(lam * t)
    want = (
        g.real.sum(axis=2) + h.real,
        (1j * w[None] * g).real.sum(axis=2) + (lam * h).real,
        (-(w[None] ** 2) * g).real.sum(axis=2) + (lam**2 * h).real,
    )
    got = kernel.acceleration_derivatives(t, c, w, b, lam)
    for i, (x, y) in enumerate(zip(got, want, strict=True)):
        scale = (np.abs(c) * np.abs(w) ** i).sum(axis=1) + np.abs(b) * np.abs(lam) ** i
        # phases up to ~ 1e4 rad: rounding ~ 1e4 eps relative to the terms' size
        assert np.max(np.abs(x - y) / scale) < 1e-11
    # the value alone (order 0) is the same value
    (a0,) = kernel.acceleration_derivatives(t, c, w, b, lam, order=0)
    np.testing.assert_array_equal(a0, got[0])


def test_mixed_endless_and_finite_windows_match_separate_calls():
    # one call with the steady-state window (T = inf) beside finite ones gives each the
    # value it has alone: nothing of the endless window leaks into the others
    from footcheck.loads.walking import murray_table2
    from footcheck.spectrum.engine import load_arrays

    orders, force = load_arrays(murray_table2())
    f = np.array([1.8, 2.0, 3.9, 4.1, 6.0, 8.0])
    omega, zeta = kernel.TWO_PI * f, np.full(f.size, 0.01)
    fs = np.array([1.8, 2.0, 1.95, 2.05, 2.0, 2.0])
    finite = np.full(f.size, 60.0)
    mixed = np.where(np.arange(f.size) % 2 == 0, np.inf, 60.0)
    alone_finite, _, _ = kernel.periodic_peak(omega, zeta, fs, finite, orders, force)
    alone_steady, _, _ = kernel.periodic_peak(
        omega, zeta, fs, np.full(f.size, np.inf), orders, force
    )
    got, _, _ = kernel.periodic_peak(omega, zeta, fs, mixed, orders, force)
    want = np.where(np.isinf(mixed), alone_steady, alone_finite)
    assert np.all(np.isfinite(got))
    np.testing.assert_allclose(got[1::2], want[1::2], rtol=1e-12)  # the finite ones
    # the endless ones: not below the steady-state peak (the transient decays to it),
    # and what a long finite window gives (3000 s: the transient has decayed by
    # exp(-zeta omega T), at most e^-339 here: f = 1.8 Hz, zeta omega = 0.113 /s)
    assert np.all(got[::2] >= want[::2] * (1 - 1e-12))
    long, _, _ = kernel.periodic_peak(omega, zeta, fs, np.full(f.size, 3000.0), orders, force)
    np.testing.assert_allclose(got[::2], long[::2], rtol=1e-12)


def test_a_phasor_that_does_not_turn_has_only_its_ends_as_candidates():
    # q = phi = 0 (no decay, no turn) in an endless window: every period has the value
    # |p + Re b|, so that is the maximum (the crest identity does not hold at phi = 0)
    el = _slow_items(0, n=40)[0]
    zero = np.zeros(el["p"].shape[0])
    row = kernel._slow_rows(zero, zero, np.full(zero.shape, 2.0 + 0j))
    el["n_max"] = np.full(el["n_max"].shape, np.inf)
    el["zr"], el["zi"] = np.full(el["p"].shape, np.nan), np.full(el["p"].shape, np.nan)
    values, _ = kernel._slow_candidates(el, {k: v[:, None] for k, v in row.items()})
    got = np.fmax.reduce(np.stack(values), axis=0)
    np.testing.assert_array_equal(got, np.abs(el["p"] + el["br"]))


def test_acceleration_derivatives_refuse_another_order():
    with pytest.raises(ValueError, match="order"):
        kernel.acceleration_derivatives(
            np.zeros(1), np.ones((1, 1)), np.ones((1, 1)), np.ones(1), -np.ones(1), order=1
        )
