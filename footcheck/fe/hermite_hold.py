"""Exact response of unit-mass modal oscillators to a piecewise-cubic (Hermite-held) force.

Used for the moving walker (:func:`footcheck.fe.response.moving_response`): each modal force
``p_n`` and its exact derivative are sampled at step ``h``; between samples ``p_n`` is the
cubic Hermite interpolant, for which each modal equation is integrated exactly (complex
modal form with the exponential-integrator functions ``phi_k``, Hochbruck & Ostermann,
Acta Numerica 19, 2010). Only the force interpolation errs, by at most ``(Omega h)^4 / 384``
of a harmonic at ``Omega`` (:func:`hold_time_step`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from footcheck.arrays import exp_powers
from footcheck.dynamics.recurrence import BLOCK_GROWTH, first_order_recurrence

#: Default bound on the relative force-interpolation error of the moving-load integrator.
FORCE_TOLERANCE = 1e-4


def hold_time_step(omega_max: float, tol: float = FORCE_TOLERANCE) -> float:
    """Step ``h = (384 tol)^(1/4) / Omega_max`` (s) of the cubic-Hermite-hold integrator.

    Cubic Hermite interpolation of ``f`` errs by at most ``max|f^(4)| h^4 / 384`` (error
    term ``f^(4)(xi) / 4! s^2 (h - s)^2``, largest at ``s = h/2``; Burden & Faires,
    *Numerical Analysis*, Theorem 3.9), i.e. by ``(Omega h)^4 / 384`` of the amplitude
    of a harmonic at ``Omega``. With this ``h`` that relative error is ``tol`` at
    ``Omega_max`` and smaller for every lower harmonic (tol = 1e-4: ``Omega h = 0.44``,
    14 samples per period).
    """
    return (384.0 * tol) ** 0.25 / omega_max


def _series_terms(r: float, kmax: int) -> int:
    """Terms ``J`` of ``sum_j z^j / (j + kmax)!`` for ``|z| <= r < 2``: the first term dropped,
    ``r^J / (J + kmax)!``, is below 1e-17 (at most 18 terms for every ``r < 1``, 28 for
    ``r < 2``)."""
    for n_terms in range(1, 28):
        if r**n_terms / math.factorial(n_terms + kmax) < 1e-17:
            return n_terms
    return 28


def _phi_series(z: np.ndarray, r: float, k: int) -> np.ndarray:
    """``phi_k(z)`` for ``|z| <= r < 2``: its Taylor series by Horner's rule,
    :func:`_series_terms` ``(r, k)`` terms (truncation < 1e-17)."""
    ser = np.zeros_like(z)
    for j in range(_series_terms(r, k) - 1, -1, -1):
        ser = ser * z + 1.0 / math.factorial(j + k)
    return ser


def phi_functions(z: np.ndarray | complex, kmax: int = 4) -> np.ndarray:
    """``phi_k(z) = sum_j z^j / (j + k)!`` for k = 1..kmax, shape ``z.shape + (kmax,)``.

    The exponential-integrator functions (Hochbruck & Ostermann, Acta Numerica 19, 2010,
    Section 2.1): ``int_0^h exp(lam (h - u)) u^m du = m! h^(m+1) phi_(m+1)(lam h)``.
    For ``|z| < 1``: Taylor series of ``phi_kmax`` (:func:`_series_terms` terms, at most 18,
    truncation < 1e-17), then
    the downward recurrence ``phi_(k-1) = z phi_k + 1/(k-1)!`` (no cancellation there).
    Otherwise the upward recurrence ``phi_k = (phi_(k-1) - 1/(k-1)!) / z`` from
    ``phi_0 = exp(z)``, stable for ``|z| >= 1``.
    """
    z = np.asarray(z, dtype=complex)
    mag = np.abs(z)
    r = float(np.max(mag, initial=0.0))
    small = mag < 1.0
    zs = z if r < 1.0 else np.where(small, z, 0.0)
    small_phi = [
        _phi_series(zs, r if r < 1.0 else float(np.max(mag, where=small, initial=0.0)), kmax)
    ]
    for k in range(kmax, 1, -1):
        small_phi.append(zs * small_phi[-1] + 1.0 / math.factorial(k - 1))
    small_phi.reverse()  # phi_1 .. phi_kmax
    if r < 1.0:  # the usual case (steps well below a period): series only
        return np.stack(small_phi, axis=-1)
    out = np.empty(z.shape + (kmax,), dtype=complex)
    zl = np.where(small, 1.0, z)
    prev = np.exp(zl)
    for k in range(1, kmax + 1):
        prev = (prev - 1.0 / math.factorial(k - 1)) / zl
        out[..., k - 1] = np.where(small, small_phi[k - 1], prev)
    return out


def hold_coefficients(p0, p1, d0, d1, h):
    """Cubic-Hermite coefficients ``c_0..c_3`` of ``p(s) = sum c_m s^m`` on ``[0, h]``."""
    c2 = (3.0 * (p1 - p0) / h - 2.0 * d0 - d1) / h
    c3 = (2.0 * (p0 - p1) / h + d0 + d1) / h**2
    return p0, d0, c2, c3


class _BlockRecurrence:
    """``y[k] = a y[k-1] + u[k]`` from a given ``y[-1]`` (columns with their own ``a``), by
    the blocked cumulative sum of :func:`footcheck.dynamics.recurrence.first_order_recurrence`
    (same block-length rule, :data:`~footcheck.dynamics.recurrence.BLOCK_GROWTH`), with the
    powers ``a^m`` formed once for every call."""

    def __init__(self, a: np.ndarray) -> None:
        decay = float(np.max(np.abs(np.log(np.abs(a)))))
        self.a = a
        self.block = 1 << 30 if decay == 0 else max(1, int(math.log(BLOCK_GROWTH) / decay))
        self.up: np.ndarray = np.ones((0, a.size), dtype=complex)
        self.down = self.up

    def __call__(self, u: np.ndarray, carry: np.ndarray) -> np.ndarray:
        n = u.shape[0]
        if self.up.shape[0] < min(n, self.block):
            m = min(n, self.block)
            self.up = exp_powers(np.log(self.a), m)  # a^m, relative error ~ m |log a| eps
            self.down = exp_powers(-np.log(self.a), m)  # a^-m
        y = np.empty(u.shape, dtype=complex)
        for s in range(0, n, self.block):
            k = min(self.block, n - s)
            part = self.up[:k] * (self.a * carry + np.cumsum(self.down[:k] * u[s : s + k], axis=0))
            y[s : s + k] = part
            carry = part[-1]
        return y


#: Samples per block of :meth:`HermiteHold.run_blocks` (a block's arrays stay in cache).
BLOCK_SAMPLES = 4096
#: Largest record (samples x modes) whose force samples :meth:`HermiteHold.run_blocks` keeps
#: (three float arrays of at most 2 MiB each), so that :meth:`HermiteHold.modal_acceleration`
#: reads them instead of asking ``loads`` again.
KEEP_SAMPLES = 1 << 18

#: ``loads(k)`` -> ``(p, d_plus, d_minus)`` at the sample indices ``k`` (increasing), each of
#: shape (len(k), n_modes): the modal forces and their right- and left-limit derivatives.
Loads = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class HermiteHold:
    """Exact response of unit-mass modal oscillators to a piecewise-cubic (Hermite) force.

    With ``lam = -zeta omega + i omega_d`` and ``eta' = lam eta + p``, ``eta(0) = 0``, the
    oscillator ``q'' + 2 zeta omega q' + omega^2 q = p`` has ``q = Im(eta)/omega_d`` and
    ``q'' = Im(lam^2 eta)/omega_d + p`` (Duhamel, impulse response
    ``exp(-zeta omega t) sin(omega_d t)/omega_d = Im(exp(lam t))/omega_d``). Over a step,
    ``eta(t_k + s) = exp(lam s) eta_k + sum_m c_m m! s^(m+1) phi_(m+1)(lam s)``.

    ``loads`` gives the force samples at any sample indices (:data:`Loads`), so a long
    record is integrated block by block (:meth:`run_blocks`) and only ``eta`` is kept;
    ``samples``, when given, are ``loads`` at every sample ``(p, d_plus, d_minus)``, each
    (n_t, n_modes), kept by :meth:`run_blocks` for a record of at most
    :data:`KEEP_SAMPLES` values.
    """

    omega: np.ndarray
    zeta: np.ndarray
    h: float
    loads: Loads
    eta: np.ndarray  # (n_t, n_modes) complex
    samples: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    @staticmethod
    def _lam(omega, zeta):
        return -zeta * omega + 1j * omega * np.sqrt(1.0 - zeta**2)

    @classmethod
    def _weights(cls, omega, zeta, h):
        """``(a, b, c, e)``: ``u_k = a p_k + b p_(k+1) + c d+_k + e d-_(k+1)`` is the forced
        part of ``eta`` over step k, from :func:`hold_coefficients` and ``m! h^(m+1)
        phi_(m+1)(lam h)`` collected per datum; each of shape (n_modes,)."""
        lam = cls._lam(omega, zeta)
        fact = np.array([1.0, 1.0, 2.0, 6.0])
        powers = np.asarray(h, dtype=float)[..., None] ** np.arange(1, 5)  # h per column or one
        big = (fact * powers * phi_functions(lam * h)).T  # (4, n_modes)
        a = big[0] - 3 * big[2] / h**2 + 2 * big[3] / h**3
        b = 3 * big[2] / h**2 - 2 * big[3] / h**3
        c = big[1] - 2 * big[2] / h + big[3] / h**2
        e = -big[2] / h + big[3] / h**2
        return a, b, c, e

    @classmethod
    def run(cls, omega, zeta, h, p, d_plus, d_minus) -> HermiteHold:
        """Integrate force samples given as arrays (n_t, n_modes) at once."""
        a, b, c, e = cls._weights(omega, zeta, h)
        eta = np.zeros(p.shape, dtype=complex)
        u = a * p[:-1] + b * p[1:] + c * d_plus[:-1] + e * d_minus[1:]
        eta[1:] = first_order_recurrence(np.exp(cls._lam(omega, zeta) * h), u)
        return cls(
            omega, zeta, h, lambda k: (p[k], d_plus[k], d_minus[k]), eta, (p, d_plus, d_minus)
        )

    @classmethod
    def run_blocks(
        cls,
        omega: np.ndarray,
        zeta: np.ndarray,
        h: float,
        n_t: int,
        loads: Loads,
        weights: np.ndarray,
        block: int = BLOCK_SAMPLES,
    ) -> tuple[HermiteHold, np.ndarray]:
        """Integrate ``n_t`` samples in blocks of ``block`` steps, and the grid acceleration
        ``sum_n w_jn q_n''`` (n_points, n_t) with the real weights ``w`` (n_points, n_modes).

        Same recurrence as :meth:`run`, carried from block to block (``eta`` at a block's
        first sample starts the next), each block's loads asked once (the first block's
        also give ``grid[0]``; the end sample is shared): no array of the whole record but
        ``eta`` and the result, and, for a record of at most :data:`KEEP_SAMPLES` values,
        the force samples (``samples``, read by :meth:`modal_acceleration`).
        """
        a, b, c, e = cls._weights(omega, zeta, h)
        lam = cls._lam(omega, zeta)
        decay = np.exp(lam * h)
        w = np.asarray(weights, dtype=float)
        w_eta = (w * (lam**2 / lam.imag)).T  # q'' = Im(lam^2 eta)/omega_d + p, projected
        eta = np.zeros((n_t, omega.size), dtype=complex)
        grid = np.empty((n_t, w.shape[0]))
        kept = (
            tuple(np.empty((n_t, omega.size)) for _ in range(3))
            if n_t * omega.size <= KEEP_SAMPLES
            else None
        )
        recur = _BlockRecurrence(decay)
        for s0 in range(0, max(n_t - 1, 1), block):
            s1 = min(s0 + block, n_t - 1)
            p, dp, dm = loads(np.arange(s0, s1 + 1))
            if kept is not None:
                for store, values in zip(kept, (p, dp, dm), strict=True):
                    store[s0 : s1 + 1] = values
            if s0 == 0:
                grid[0] = p[0] @ w.T  # eta(0) = 0
            if s1 > s0:
                u = a * p[:-1] + b * p[1:] + c * dp[:-1] + e * dm[1:]
                eta[s0 + 1 : s1 + 1] = recur(u, eta[s0])
                grid[s0 + 1 : s1 + 1] = np.imag(eta[s0 + 1 : s1 + 1] @ w_eta) + p[1:] @ w.T
        return cls(omega, zeta, h, loads, eta, kept), grid.T

    def grid_acceleration(self, weights: np.ndarray) -> np.ndarray:
        """``sum_n w_kn q_n''`` on the grid, shape (len(weights), n_t): the modal accelerations
        :meth:`modal_acceleration` combined with real weights ``w`` (n_points, n_modes),
        ``Im(eta lam^2 / omega_d) w^T + p w^T`` as two matrix products."""
        lam = self._lam(self.omega, self.zeta)
        w = np.asarray(weights, dtype=float)
        p = self.loads(np.arange(self.eta.shape[0]))[0]
        return (np.imag(self.eta @ (w * (lam**2 / lam.imag)).T) + p @ w.T).T

    def modal_acceleration(self, t: np.ndarray | None = None) -> np.ndarray:
        """``q_n''`` (n_t, n_modes) on the grid, or at any times ``t`` (exact intra-step)."""
        lam = self._lam(self.omega, self.zeta)
        wd = lam.imag
        n_t = self.eta.shape[0]
        if t is None:
            return np.imag(self.eta * lam**2) / wd + self.loads(np.arange(n_t))[0]
        t = np.asarray(t, dtype=float)
        k = np.minimum(np.maximum(np.floor(t / self.h).astype(int), 0), n_t - 2)  # np.clip
        if self.samples is not None:
            p_all, dp_all, dm_all = self.samples
            i0, i1 = k, k + 1
        else:
            ks, where = np.unique(np.concatenate([k, k + 1]), return_inverse=True)
            p_all, dp_all, dm_all = self.loads(ks)
            i0, i1 = where[: k.size], where[k.size :]
        s = np.minimum(np.maximum(t - k * self.h, 0.0), self.h)[:, None]
        c = hold_coefficients(p_all[i0], p_all[i1], dp_all[i0], dm_all[i1], self.h)
        return _within_step(lam, self.eta[k], s, c)

    def modal_acceleration_rows(
        self, t: np.ndarray, columns: np.ndarray, n_valid: np.ndarray | None = None
    ) -> np.ndarray:
        """``q_n''`` of the oscillators ``columns`` (n_rows, m) at each row's own times ``t``
        (n_rows, T), exact intra-step: shape (n_rows, T, m).

        For a hold of several records side by side (a batch of step frequencies), each with
        its own step (``h`` one per oscillator) and ``n_valid`` samples (one per
        oscillator; default all): a row asks the oscillators of one record at its times,
        evaluated as :meth:`modal_acceleration` does. Needs the kept ``samples``.
        """
        if self.samples is None:
            raise ValueError("modal_acceleration_rows needs the force samples (samples=None)")
        columns = np.asarray(columns)
        h = np.broadcast_to(np.asarray(self.h, dtype=float), self.omega.shape)[columns][:, None]
        n_t = self.eta.shape[0] if n_valid is None else np.asarray(n_valid)[columns][:, None]
        t = np.asarray(t, dtype=float)[:, :, None]
        k = np.minimum(np.maximum(np.floor(t / h).astype(int), 0), n_t - 2)  # (n_rows, T, m)
        col = columns[:, None, :]
        p_all, dp_all, dm_all = self.samples
        s = np.minimum(np.maximum(t - k * h, 0.0), h)
        c = hold_coefficients(
            p_all[k, col], p_all[k + 1, col], dp_all[k, col], dm_all[k + 1, col], h
        )
        lam = self._lam(self.omega, self.zeta)[columns][:, None, :]
        return _within_step(lam, self.eta[k, col], s, c)


def _within_step(lam: np.ndarray, eta_k: np.ndarray, s: np.ndarray, c) -> np.ndarray:
    """``q''`` at ``s`` into a step that starts at ``eta_k``, the force ``p = sum c_m s^m`` on
    it: ``eta = exp(lam s) eta_k + g(s)``, ``q'' = Im(lam^2 eta) / omega_d + p(s)``
    (:class:`HermiteHold`); arrays broadcast.

    ``g(s) = int_0^s exp(lam (s - u)) p(u) du = sum_m c_m m! s^(m+1) phi_(m+1)(lam s)``. For
    ``|lam s| < 2`` (the usual case) the same ``g`` by its Taylor series at 0, with one
    function ``phi_4``: ``g' = lam g + p``, ``g(0) = 0`` give ``g^(n)(0) = d_n`` with
    ``d_1 = c_0``, ``d_2 = lam d_1 + c_1``, ``d_3 = lam d_2 + 2 c_2``,
    ``d_4 = lam d_3 + 6 c_3`` and ``d_n = lam^(n-4) d_4`` above (the fourth derivative of
    the cubic ``p`` is 0), so ``g = d_1 s + d_2 s^2/2 + d_3 s^3/6 + d_4 s^4 phi_4(lam s)``:
    the terms of the ``phi_k`` form collected by powers of ``s``, each at most
    ``|c_0 s| |lam s|^(n-1) / n!`` and ``phi_4`` a series of terms no larger than its first
    for ``|lam s| < 2``: no cancellation there.
    """
    z = lam * s
    r = float(np.max(np.abs(z), initial=0.0))
    ps = ((c[3] * s + c[2]) * s + c[1]) * s + c[0]
    if r < 2.0:
        d2 = lam * c[0] + c[1]
        d3 = lam * d2 + 2.0 * c[2]
        d4 = lam * d3 + 6.0 * c[3]
        tail = d4 * s * _phi_series(z, r, 4)
        g = s * (c[0] + s * (0.5 * d2 + s * (d3 / 6.0 + tail)))
    else:
        ph = phi_functions(z)
        g = sum(c[m] * math.factorial(m) * s ** (m + 1) * ph[..., m] for m in range(4))
    return np.imag((np.exp(z) * eta_k + g) * lam**2) / lam.imag + ps
