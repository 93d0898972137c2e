"""The walking force of one pedestrian on the beam and its modal projections (N, N/sqrt(kg)).

``F(t) = P sum_i alpha_i cos(2 pi i f_s t + phi_i)`` (paper, Eq. 1) times an envelope: the
half-cosine start-up ramp (``startup="ramp"``) and, where the walker steps onto or off
the deck at a free end (a cantilever tip), a fade over one step period
(:func:`free_end_envelope`; docs/method-mdf.md).
"""

from __future__ import annotations

import math
import weakref

import numpy as np

from footcheck.fe.modal import ModalBasis
from footcheck.loads.walking import SpeedTable, WalkingLoad, crossing_time, murray_table3


def half_cosine_ramp(t: np.ndarray, ramp_time: float) -> np.ndarray:
    """``r(t) = (1 - cos(pi t / T_r)) / 2`` for ``t < T_r``, 1 after; smooth start of a load."""
    t = np.asarray(t, dtype=float)
    return np.where(
        t < ramp_time, 0.5 * (1.0 - np.cos(np.pi * np.clip(t, 0, None) / ramp_time)), 1.0
    )


def walker_speed(step_frequency: float, speed: float | None, table: SpeedTable | None) -> float:
    if speed is not None:
        if not speed > 0:
            raise ValueError(f"speed must be > 0 m/s, got {speed!r}")
        return float(speed)
    v = (table or murray_table3())(step_frequency)
    if not v > 0:
        raise ValueError(f"speed table gives v = {v} m/s at f_s = {step_frequency} Hz")
    return v


def harmonic_sum_and_derivative(
    load: WalkingLoad,
    step_frequency: float | np.ndarray,
    t: np.ndarray,
    phasor: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``F(t) = sum_i A_i cos(i w t + p_i)`` (N) and ``F'(t)`` (N/s), one complex exponential per
    sample.

    With ``z = exp(j w t)`` (``w = 2 pi f_s``) every harmonic is a power ``z^i`` of the
    same phasor (integer orders), so ``F = Re(sum_i A_i e^(j p_i) z^i)`` and
    ``F' = -w Im(sum_i i A_i e^(j p_i) z^i)``; the powers are built by repeated
    multiplication (round-off ~1e-16 per factor, no cos/sin per harmonic).
    ``step_frequency`` is one value or one per sample (a batch of walkers); ``phasor``,
    ``z`` at ``t`` when the caller has it (:func:`grid_phasor` on a uniform grid).
    """
    amp, _, phs = load.components(1.0)
    coef = {h.order: c for h, c in zip(load.harmonics, amp * np.exp(1j * phs), strict=True)}
    w = 2.0 * math.pi * np.asarray(step_frequency, dtype=float)
    z = np.exp(1j * w * np.asarray(t, dtype=float)) if phasor is None else phasor
    power, total, weighted = z, 0.0, 0.0
    for i in range(1, max(coef) + 1):
        if i > 1:
            power = power * z
        if i in coef:
            total = total + coef[i] * power
            weighted = weighted + (i * coef[i]) * power
    return np.real(total), -w * np.imag(weighted)


def grid_phasor(angle: float, start: int, n: int) -> np.ndarray:
    """``exp(j angle k)`` for the ``n`` integers ``k`` from ``start`` (samples ``t_k = k h``
    of a uniform grid, ``angle = w h``), as ``exp(j angle (start + r q)) exp(j angle i)``
    with ``k - start = r q + i``, ``i < r = ceil(sqrt(n))``: about ``2 sqrt(n)`` complex
    exponentials instead of ``n``; the phase is rounded to ~eps ``|angle k|`` either way
    (one product more)."""
    r = math.isqrt(max(n - 1, 0)) + 1
    fine = np.exp(1j * angle * np.arange(r))
    coarse = np.exp(1j * angle * (start + r * np.arange(-(-n // r))))
    return (coarse[:, None] * fine[None, :]).ravel()[:n]


def half_cosine_fade(
    t: np.ndarray,
    t_start: float,
    t_end: float | np.ndarray,
    fades: tuple[float | np.ndarray, float | np.ndarray],
) -> tuple[np.ndarray, np.ndarray]:
    """Envelope that rises over ``fades[0]`` (s) after ``t_start`` and falls over ``fades[1]``
    before ``t_end`` (half-cosine each, 1 between), and its time derivative.

    A fade of 0 at an end means none there. A walker stepping onto or off the deck at
    a free end loads it over one step, not at once (docs/method-mdf.md, "Free ends").
    ``t_end`` and the fades are one value or one per sample (a batch of walkers; a fade
    is then positive for every sample or for none).
    """
    t = np.asarray(t, dtype=float)
    e, de = np.ones_like(t), np.zeros_like(t)
    for sign, t0, active in ((1.0, t_start, fades[0]), (-1.0, t_end, fades[1])):
        if not np.all(np.asarray(active) > 0):
            continue
        s = sign * (t - t0)  # time since entry / until exit
        inside = (s >= 0) & (s < active)
        arg = np.pi * np.clip(s, 0.0, active) / active
        r = np.where(inside, 0.5 * (1.0 - np.cos(arg)), np.where(s < 0, 0.0, 1.0))
        dr = np.where(inside, sign * 0.5 * np.pi / active * np.sin(arg), 0.0)
        de = de * r + e * dr
        e = e * r
    return e, de


def walker_force(
    load: WalkingLoad,
    step_frequency: float,
    t: np.ndarray,
    startup: str,
    ramp_time: float,
    with_derivative: bool,
    envelope: tuple[np.ndarray, np.ndarray] | None = None,
    phasor: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Walking force ``F(t) r(t) e(t)`` (N) and optionally its time derivative (N/s).

    ``r`` is the half-cosine ramp for ``startup="ramp"``, else 1; ``e`` an optional
    envelope ``(values, derivatives)`` at ``t`` (:func:`half_cosine_fade`); ``phasor``
    as for :func:`harmonic_sum_and_derivative` (with the derivative).
    """
    if with_derivative:
        f, df = harmonic_sum_and_derivative(load, step_frequency, t, phasor)
    else:
        amp, omg, phs = load.components(step_frequency)
        f, df = np.cos(np.multiply.outer(t, omg) + phs) @ amp, None
    factors = [] if envelope is None else [envelope]
    if startup == "ramp":
        dr = np.where(t < ramp_time, 0.5 * np.pi / ramp_time * np.sin(np.pi * t / ramp_time), 0.0)
        factors.append((half_cosine_ramp(t, ramp_time), dr))
    for r, dr in factors:
        if with_derivative:
            df = df * r + f * dr
        f = f * r
    return f, df


def free_end_fades(
    basis: ModalBasis, step_frequency: float | np.ndarray, enabled: bool
) -> tuple[float | np.ndarray, float | np.ndarray]:
    """Fade lengths (s) at entry and exit: one step period ``1/f_s`` at a free end, else 0
    (per walker for an array of step frequencies)."""
    if not enabled:
        return 0.0, 0.0
    sup = basis.system.mesh.model.supports
    step = 1.0 / step_frequency
    return (step if sup[0] == "free" else 0.0), (step if sup[-1] == "free" else 0.0)


def walker_modal_loads(
    basis: ModalBasis,
    load: WalkingLoad,
    step_frequency: float,
    speed: float,
    t: np.ndarray,
    startup: str,
    ramp_time: float,
    with_derivative: bool = False,
    free_end_fade: bool = True,
    phasor: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Modal forces ``p_n(t) = phi_n(v t) F(t) r(t) e(t)`` (N/sqrt(kg)), zero once the walker
    has left, and optionally ``dp_n/dt = (F r e)' phi_n + F r e v phi_n'`` (left limits).

    ``e`` fades the force in or out over one step period where the walker enters or leaves
    at a free end (``free_end_fade``; :func:`half_cosine_fade`).
    ``t`` must be increasing (the walker is on the bridge for a leading run of samples).
    With the derivative, :func:`deck_modal_loads` on that run (``phasor``, given, is
    ``exp(2 pi j f_s t)`` at ``t``: :func:`harmonic_sum_and_derivative`).
    """
    total = basis.system.mesh.model.total_length
    t_d = crossing_time(total, speed)
    n_on = int(np.searchsorted(t, t_d * (1 + 1e-12), side="right"))
    p = np.zeros((t.size, basis.n_modes))
    if not with_derivative:
        t_on = t[:n_on]
        fades = free_end_fades(basis, step_frequency, free_end_fade)
        env = half_cosine_fade(t_on, 0.0, t_d, fades) if any(fades) else None
        f, _ = walker_force(load, step_frequency, t_on, startup, ramp_time, False, env)
        p[:n_on] = basis.shape_at(np.minimum(speed * t_on, total)) * f[:, None]
        return p, None
    d = np.zeros_like(p)
    p[:n_on], d[:n_on] = deck_modal_loads(
        basis, load, step_frequency, speed, t[:n_on], t_d, startup, ramp_time, free_end_fade,
        None if phasor is None else phasor[:n_on],
    )  # fmt: skip
    return p, d


def deck_modal_loads(
    basis: ModalBasis,
    load: WalkingLoad,
    step_frequency: float | np.ndarray,
    speed: float | np.ndarray,
    t: np.ndarray,
    t_d: float | np.ndarray,
    startup: str,
    ramp_time: float,
    free_end_fade: bool = True,
    phasor: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``p_n = phi_n(v t) F r e`` and ``dp_n/dt = (F r e)' phi_n + F r e v phi_n'`` (left
    limits) at times ``t`` (any order) with the walker on the deck, ``t <= t_d``.

    ``step_frequency``, ``speed`` and the exit time ``t_d`` are one value or one per
    sample: samples of several walkers (step frequencies) are then evaluated in one pass.
    ``phi_n`` and ``phi_n'`` are the element cubics of the modes (:func:`element_cubics`);
    ``phasor`` as for :func:`harmonic_sum_and_derivative`.
    """
    mesh = basis.system.mesh
    fades = free_end_fades(basis, step_frequency, free_end_fade)
    env = half_cosine_fade(t, 0.0, t_d, fades) if free_end_fade and _free_ends(basis) else None
    f, df = walker_force(load, step_frequency, t, startup, ramp_time, True, env, phasor)
    e, xi = mesh.locate(np.minimum(speed * t, mesh.model.total_length))
    c = np.take(element_cubics(basis), e, axis=1)  # (7, n, n_modes): one gather
    xi = xi[:, None]
    # Horner in xi, in place: (n, n_modes) temporaries are large on a long deck
    phi = c[3] * xi
    for m in (2, 1, 0):
        phi += c[m]
        if m:
            phi *= xi
    slope = c[6] * xi
    slope += c[5]
    slope *= xi
    slope += c[4]
    slope *= (speed * f)[:, None]
    d = phi * df[:, None]
    d += slope
    phi *= f[:, None]
    return phi, d


def _free_ends(basis: ModalBasis) -> bool:
    sup = basis.system.mesh.model.supports
    return sup[0] == "free" or sup[-1] == "free"


#: :func:`element_cubics` per basis (identity).
_CUBICS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def element_cubics(basis: ModalBasis) -> np.ndarray:
    """The mode shapes on each element as cubics in ``xi = (x - x_1)/L``, and their slopes:
    ``c`` (7, n_elements, n_modes) with ``phi_n = sum_(m<4) c_m xi^m`` and
    ``phi_n' = sum_(m<3) c_(4+m) xi^m`` (read-only, memoised per basis).

    :func:`~footcheck.fe.beam.hermite_shape_functions` on the element DOFs
    ``(w_1, theta_1, w_2, theta_2)`` collected by powers of ``xi``:
    ``c_0 = w_1``, ``c_1 = L theta_1``, ``c_2 = 3 (w_2 - w_1) - L (2 theta_1 + theta_2)``,
    ``c_3 = 2 (w_1 - w_2) + L (theta_1 + theta_2)``; the slope ``(c_1 + 2 c_2 xi + 3 c_3 xi^2)
    / L``. Evaluated by Horner's rule at a walker's positions: one gather per coefficient
    instead of the four shape functions and DOF rows of each point.
    """
    if basis not in _CUBICS:
        mesh, u = basis.system.mesh, basis.full_shapes
        L = mesh.lengths[:, None]
        w1, t1, w2, t2 = u[0:-2:2], u[1:-2:2], u[2::2], u[3::2]
        c0, c1 = w1, L * t1
        c2 = 3.0 * (w2 - w1) - L * (2.0 * t1 + t2)
        c3 = 2.0 * (w1 - w2) + L * (t1 + t2)
        cubics = np.stack([c0, c1, c2, c3, c1 / L, 2.0 * c2 / L, 3.0 * c3 / L])
        cubics.setflags(write=False)
        _CUBICS[basis] = cubics
    return _CUBICS[basis]
