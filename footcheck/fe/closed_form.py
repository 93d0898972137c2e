"""Exact response of many unit-mass modal oscillators to harmonics of common frequencies.

The stationary walker (:func:`footcheck.fe.response.stationary_response`) loads mode ``n``
with ``p_n(t) = sum_j A_nj cos(W_j t + theta_j)``: the frequencies ``W_j`` and phases are the
load's, only the amplitudes ``A_nj = phi_n(x_p) A_j`` differ between modes. The closed form
of :class:`footcheck.dynamics.sdof.ClosedFormResponse` (Clough & Penzien, *Dynamics of
Structures*, 2nd ed., Sections 3-2 and 3-3), written for all modes at once::

    q_n = Re sum_j c_nj exp(i W_j t) + exp(-zeta_n omega_n s) (C1_n cos(omega_dn s)
          + C2_n sin(omega_dn s)),   c_nj = A_nj exp(i theta_j) / (omega_n^2 - W_j^2
          + 2 i zeta_n omega_n W_j),   s = t - t0

with ``C1, C2`` meeting the state ``(x0, v0)`` at ``t0``. The phasors ``exp(i W_j t)`` are
shared by every mode, so the steady part is one matrix product; the same formulas as the
per-mode class (same values to round-off), without a Python loop over the modes.

On a uniform grid ``t_k = t_s + k h`` (:meth:`ExponentialSum.on_grid`) every
term is ``D_m rho_m^k`` with ``rho_m = exp(mu_m h)``; with ``k = j B + i`` the powers are the
products ``rho_m^(j B) rho_m^i`` of two short tables, so the record is one small real matrix
product and about ``2 sqrt(n)`` complex exponentials per term instead of ``n``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

#: Highest multiple of the base frequency for which the steady phasors are built by
#: powers of one phasor (:meth:`ModalHarmonicResponse.acceleration`).
MAX_POWER = 12


@dataclass(frozen=True, eq=False)
class ModalHarmonicResponse:
    """Exact response of unit-mass oscillators ``(omega_n, zeta_n)`` to
    ``sum_j amplitude[n, j] cos(w_j t + phase_j)`` from the state ``(x0, v0)`` at ``t0``.

    Attributes
    ----------
    omega, zeta : ndarray
        Circular frequencies (rad/s) and damping ratios (-) of the modes, shape (n,).
    amplitude : ndarray
        Modal force amplitudes (N/sqrt(kg)), shape (n, J).
    w, phase : ndarray
        Load circular frequencies (rad/s) and phases (rad), shape (J,).
    t0 : float
        Start time (s); ``x0, v0`` the modal state there (default rest).
    """

    omega: np.ndarray
    zeta: np.ndarray
    amplitude: np.ndarray
    w: np.ndarray
    phase: np.ndarray
    t0: float = 0.0
    x0: np.ndarray | float = 0.0
    v0: np.ndarray | float = 0.0

    def _parts(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self._coefficients

    @cached_property
    def _coefficients(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(c, C1, C2)`` of the module docstring, once per instance (the fields are fixed)."""
        om, z, w = self.omega[:, None], self.zeta[:, None], self.w[None, :]
        h = 1.0 / (om**2 - w**2 + 2j * z * om * w)
        c = self.amplitude * h * np.exp(1j * self.phase)[None, :]  # (n, J)
        e0 = np.exp(1j * self.w * self.t0)
        xp0 = np.real(c @ e0)
        vp0 = np.real((1j * self.w * c) @ e0)
        zw = self.zeta * self.omega
        c1 = self.x0 - xp0
        c2 = (self.v0 - vp0 + zw * c1) / self.omega_d
        return c, c1, c2

    @property
    def omega_d(self) -> np.ndarray:
        """Damped circular frequencies (rad/s)."""
        return self.omega * np.sqrt(1.0 - self.zeta**2)

    def state(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Displacement, velocity and acceleration of every mode at times ``t`` >= t0,
        each of shape (len(t), n)."""
        t = np.asarray(t, dtype=float).ravel()
        c, c1, c2 = self._parts()
        e = np.exp(1j * np.multiply.outer(t, self.w))  # (n_t, J), shared by every mode
        xp = np.real(e @ c.T)
        vp = np.real(e @ (1j * self.w * c).T)
        ap = np.real(e @ (-(self.w**2) * c).T)
        zw, wd = self.zeta * self.omega, self.omega_d
        s = (t - self.t0)[:, None]
        env = np.exp(-zw * s)
        cs, sn = np.cos(wd * s), np.sin(wd * s)
        xh = env * (c1 * cs + c2 * sn)
        vh = env * ((-zw * c1 + wd * c2) * cs + (-zw * c2 - wd * c1) * sn)
        ah = -2.0 * zw * vh - self.omega**2 * xh  # x'' = -2 zeta omega x' - omega^2 x, free part
        return xp + xh, vp + vh, ap + ah

    @cached_property
    def _powers(self) -> tuple[float, np.ndarray] | None:
        """``(W_0, k)`` with every load frequency ``W_j = k_j W_0`` for integers
        ``1 <= k_j <= MAX_POWER`` (a walking load's harmonics ``i 2 pi f_s``), else None."""
        w = np.asarray(self.w, dtype=float)
        if w.size == 0 or np.any(w <= 0):
            return None
        w0 = float(w.min())
        k = np.rint(w / w0)
        if k.max() > MAX_POWER or np.any(np.abs(k * w0 - w) > 1e-13 * w):
            return None
        return w0, k.astype(int)

    @cached_property
    def _steady_coefficients(self) -> np.ndarray:
        """Coefficients (n, K) of the steady acceleration ``-W_j^2 c_nj``: per harmonic
        (K = J), or per power ``z^k`` (K = max k + 1) when :attr:`_powers` applies."""
        c = self._parts()[0]
        coef = -(self.w**2) * c  # (n, J)
        powers = self._powers
        if powers is None:
            return coef
        d = np.zeros((c.shape[0], int(powers[1].max()) + 1), dtype=complex)
        np.add.at(d, (slice(None), powers[1]), coef)
        return d

    @cached_property
    def _free_coefficients(self) -> tuple[np.ndarray, np.ndarray]:
        """``(A_n, lambda_n)`` of the free acceleration ``Re A_n exp(lambda_n s)``:
        ``A = a1 - i a2``, ``lambda = -zeta omega + i omega_d`` (the real part is
        ``exp(-zeta omega s) (a1 cos(omega_d s) + a2 sin(omega_d s))``)."""
        _, c1, c2 = self._parts()
        zw, wd, w2 = self.zeta * self.omega, self.omega_d, self.omega**2
        # x'' = -2 zeta omega x' - omega^2 x on x_h = env (c1 cos + c2 sin)
        a1 = -2.0 * zw * (-zw * c1 + wd * c2) - w2 * c1
        a2 = -2.0 * zw * (-zw * c2 - wd * c1) - w2 * c2
        return a1 - 1j * a2, -zw + 1j * wd

    def _steady(self, t: np.ndarray, coef: np.ndarray) -> np.ndarray:
        """``Re sum_k coef[:, k] phasor_k(t)``, shape (len(t), len(coef)).

        When the ``W_j`` are integer multiples ``k_j W_0`` the phasors are the powers
        ``z^k`` of ``z = exp(i W_0 t)`` and the sum is a polynomial in ``z`` evaluated by
        Horner's rule: one complex exponential per time instead of one per harmonic, the
        same values to round-off (a few ulp per power).
        """
        powers = self._powers
        if powers is None:
            return np.real(np.exp(1j * np.multiply.outer(t, self.w)) @ coef.T)
        z = np.exp(1j * powers[0] * t)[:, None]
        p = coef[:, -1] * z
        p += coef[:, -2]
        for j in range(coef.shape[1] - 3, -1, -1):
            p *= z
            p += coef[:, j]
        return p.real

    def acceleration(self, t: np.ndarray) -> np.ndarray:
        """``q_n''`` (m/s^2 times sqrt(kg) per unit modal mass), shape (len(t), n): the
        acceleration of :meth:`state` with the free part collected as
        ``exp(-zeta omega s) (a1 cos(omega_d s) + a2 sin(omega_d s))``."""
        t = np.asarray(t, dtype=float).ravel()
        a, lam = self._free_coefficients
        free = np.real(a * np.exp(np.multiply.outer(t - self.t0, lam)))
        return self._steady(t, self._steady_coefficients) + free

    def combined_acceleration(self, t: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """``weights @ acceleration(t).T`` (shape (len(weights), len(t))): the modal
        accelerations combined with ``weights`` (n_points, n), e.g. the mode shapes at the
        response points, ``a(x_r, t) = sum_n phi_n(x_r) q_n''(t)``. The weights are applied
        to the coefficients, so the cost grows with the points, not the modes, per time."""
        t = np.asarray(t, dtype=float).ravel()
        weights = np.asarray(weights, dtype=float)
        a, lam = self._free_coefficients
        free = np.real(np.exp(np.multiply.outer(t - self.t0, lam)) @ (weights * a).T)
        return (self._steady(t, weights @ self._steady_coefficients) + free).T

    def terms(self, weights: np.ndarray) -> ExponentialSum:
        """The acceleration combined with ``weights`` (n_points, n) as a sum of complex
        exponentials: :meth:`combined_acceleration` is ``terms(weights).at(t)`` to round-off
        (:func:`harmonic_terms`)."""
        return harmonic_terms(
            self.omega, self.zeta, self.amplitude, self.w, self.phase, weights,
            self.t0, self.x0, self.v0,
        )  # fmt: skip


def harmonic_terms(
    omega: np.ndarray,
    zeta: np.ndarray,
    amplitude: np.ndarray,
    w: np.ndarray,
    phase: np.ndarray,
    weights: np.ndarray,
    t0: float = 0.0,
    x0: np.ndarray | float = 0.0,
    v0: np.ndarray | float = 0.0,
) -> ExponentialSum:
    """``weights @ q''(t)`` of :class:`ModalHarmonicResponse` as an :class:`ExponentialSum`,
    for one load or a batch of loads (leading axes of ``w``, shape (..., J), and of
    ``amplitude``, (..., n, J); the same modes, phases, weights and start).

    Steady part: ``-W_j^2 c_nj exp(i W_j t)`` per harmonic; free part
    ``A_n exp(lambda_n (t - t0))`` per mode with ``A = a1 - i a2``,
    ``lambda = -zeta omega + i omega_d`` (the module's formulas, as in
    :attr:`ModalHarmonicResponse._free_coefficients`); the weights (n_points, n) are applied
    to the coefficients. Written with few array operations: the per-call cost of a
    stationary response is mostly theirs.
    """
    weights = np.asarray(weights, dtype=float)
    w = np.asarray(w, dtype=float)
    zw = zeta * omega
    wd = omega * np.sqrt(1.0 - zeta**2)
    wj = w[..., None, :]  # (..., 1, J)
    h = 1.0 / ((omega * omega)[:, None] - wj * wj + 2j * zw[:, None] * wj)  # (..., n, J)
    c = amplitude * h * np.exp(1j * np.asarray(phase, dtype=float))
    if t0 == 0.0:
        xp0, vp0 = c.real.sum(axis=-1), -(c.imag @ w[..., :, None])[..., 0]
    else:
        e0 = np.exp(1j * w * t0)[..., :, None]
        xp0, vp0 = (c @ e0)[..., 0].real, ((1j * wj * c) @ e0)[..., 0].real
    c1 = x0 - xp0
    c2 = (v0 - vp0 + zw * c1) / wd
    w2 = omega * omega
    a1 = -2.0 * zw * (-zw * c1 + wd * c2) - w2 * c1
    a2 = -2.0 * zw * (-zw * c2 - wd * c1) - w2 * c2
    steady = weights @ (c * -(wj * wj))  # (..., P, J)
    free = weights * (a1 - 1j * a2)[..., None, :]  # (..., P, n)
    coef = np.concatenate([steady, free], axis=-1)
    lam = np.broadcast_to(-zw + 1j * wd, w.shape[:-1] + omega.shape)
    mu = np.concatenate([1j * w, lam], axis=-1)
    ref = np.concatenate([np.zeros(w.shape[-1]), np.full(omega.size, float(t0))])
    return ExponentialSum(coef, mu, ref)


@dataclass(frozen=True, eq=False)
class ExponentialSum:
    """``y_p(t) = Re sum_m coefficients[..., p, m] exp(exponents[..., m] (t - reference[m]))``.

    Attributes
    ----------
    coefficients : ndarray
        Complex, shape (..., n_points, M): leading axes for a batch of sums.
    exponents : ndarray
        Complex ``mu_m`` (1/s), shape (..., M).
    reference : ndarray
        Time ``ref_m`` (s) each term is referred to, shape (M,).
    """

    coefficients: np.ndarray
    exponents: np.ndarray
    reference: np.ndarray

    def at(self, t: np.ndarray) -> np.ndarray:
        """``y(t)`` at any times, shape (..., n_points, len(t)); or, for ``t`` of the shape
        (..., n_points, T) of the result, each point of each sum at its own times."""
        t = np.asarray(t, dtype=float)
        coef = self.coefficients
        mu = self.exponents[..., None, :]  # (..., 1, M)
        shift = (self.exponents * self.reference)[..., None, :]
        if t.ndim == coef.ndim:  # own times: (..., P, T, M)
            e = np.exp(t[..., None] * mu[..., None, :, :] - shift[..., None, :, :])
            return np.einsum("...pm,...ptm->...pt", coef, e).real
        e = np.exp(t.ravel()[:, None] * mu - shift)  # (..., T, M)
        return (coef @ np.swapaxes(e, -1, -2)).real

    def on_grid(self, start: float, step: float, n: int) -> np.ndarray:
        """``y`` at the uniform times ``start + k step``, ``k = 0 .. n - 1``, shape
        (..., n_points, n); :meth:`at` of those times to round-off (a few ulp of the phase).

        Each term is ``D_pm rho_m^k`` with ``D_pm = K_pm exp(mu_m (start - ref_m))`` and
        ``rho_m = exp(mu_m step)``; writing ``k = j B + i`` (``B ~ sqrt(n)``),
        ``rho^k = rho^(j B) rho^i``, so the sum is the real part of one matrix product
        ``(D rho^(j B)) @ (rho^i)^T`` per point (taken as one real product) and
        ``M (n / B + B)`` exponentials in all instead of ``M n``.
        """
        n = int(n)
        coef, mu = self.coefficients, self.exponents
        if n <= 0:
            return np.zeros(coef.shape[:-1] + (0,))
        d = coef * np.exp(mu * (start - self.reference))[..., None, :]  # (..., P, M)
        block = math.isqrt(n - 1) + 1
        n_blocks = -(-n // block)
        mu_ = mu[..., None, :]
        outer = np.exp((np.arange(n_blocks) * (block * step))[:, None] * mu_)  # (..., J, M)
        inner = np.exp((np.arange(block) * step)[:, None] * mu_)  # (..., B, M)
        x = d[..., :, None, :] * outer[..., None, :, :]  # (..., P, J, M)
        # Re(x y) = Re x Re y - Im x Im y: one real product, no complex (..., P, J, B)
        lhs = np.concatenate([x.real, -x.imag], axis=-1)  # (..., P, J, 2 M)
        rhs = np.concatenate([inner.real, inner.imag], axis=-1)  # (..., B, 2 M)
        out = lhs @ np.swapaxes(rhs, -1, -2)[..., None, :, :]  # (..., P, J, B)
        return out.reshape(coef.shape[:-1] + (n_blocks * block,))[..., :n]
