"""MDF response of the beam to one walking pedestrian: modal superposition and a Newmark check.

Modal superposition (Clough & Penzien, *Dynamics of Structures*, Ch. 12) with
mass-normalised modes ``phi_n`` (:mod:`footcheck.fe.modal`)::

    q_n'' + 2 zeta_n omega_n q_n' + omega_n^2 q_n = p_n(t),   p_n(t) = phi_n(x_F(t)) F(t)
    a(x_r, t) = sum_n phi_n(x_r) q_n''(t)

where ``F(t)`` is the walking force (paper, Eq. 1 with Table 2 harmonics) and
``phi_n(x)`` is the Hermite interpolation of the mode: the point load is distributed to
the nodes of the element it stands on as consistent (work-equivalent) nodal loads.

Integrators (all start from rest):

``closed-form`` (stationary walker)
    ``p_n`` is a sum of harmonics, so each modal equation is solved exactly with
    :class:`footcheck.dynamics.sdof.ClosedFormResponse`; the peak is the sampled maximum
    refined on the closed form (:func:`refine_peak`). No time-step error.
``hermite-hold-exact`` (moving walker)
    ``p_n`` and its exact derivative ``dp_n/dt`` are sampled at step ``h`` and ``p_n``
    is taken as the cubic Hermite interpolant between samples; each modal equation is
    then integrated exactly for that force (complex modal form with the
    exponential-integrator functions ``phi_k``, recurrence run by
    :func:`scipy.signal.lfilter`). Only the force interpolation errs, by at most
    ``(Omega h)^4 / 384`` of a harmonic at ``Omega``; ``h = (384 tol)^(1/4) / Omega_max``
    (:func:`hold_time_step`) bounds it by ``tol`` (default 1e-4). The peak between
    samples is found on the exact intra-step solution (:func:`refine_peak`).
``newmark`` (cross-check)
    Average-acceleration Newmark (gamma = 1/2, beta = 1/4) on the full system
    ``M u'' + C u' + K u = f`` with the modal damping matrix
    ``C = M Phi diag(2 zeta omega) Phi^T M`` (every mode of the mesh, so each has
    exactly its ratio). Second-order, period error ~ (omega h)^2 / 12 (Chopra,
    *Dynamics of Structures*, Section 5.4).

Start-up (``STARTUP_TREATMENTS``): Eq. 1 with the Table 2 phases starts with a jump
``F(0) = 0.5 P``. A jump excites every mode with an acceleration amplitude
``phi_n(x_F) phi_n(x_r) F(0)`` independent of ``omega_n``, so without treatment the
early peak grows with the number of modes, i.e. with the mesh.

``"cutoff"`` (default)
    Abrupt load; only modes up to the cut-off (default 1.5 x highest load harmonic,
    :func:`footcheck.fe.modal.default_cutoff_hz`) contribute. For the Newmark check the
    load is projected on the same modes, ``f -> M Phi_k Phi_k^T f``.
``"ramp"``
    The force is multiplied by ``r(t) = (1 - cos(pi t / T_r)) / 2`` for ``t < T_r``
    (default ``T_r`` = 1 s); same modes as ``"cutoff"``.
``"none"``
    Abrupt load and every mode of the mesh (unless ``n_modes``/``cutoff_hz`` is given);
    the peak is then mesh dependent. For diagnosis only.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.signal import lfilter

from footcheck.dynamics.peaks import refine_peak
from footcheck.dynamics.sdof import ClosedFormResponse, HarmonicForce, Oscillator
from footcheck.fe.beam import BeamModel, FeSystem, assemble, mesh_beam
from footcheck.fe.modal import ModalBasis, default_cutoff_hz, modal_analysis, solve_modes
from footcheck.loads.walking import SpeedTable, WalkingLoad, crossing_time, murray_table3

STARTUP_TREATMENTS = ("cutoff", "ramp", "none")
LOAD_CASES = ("stationary", "moving")

#: Default half-cosine ramp duration (s) for ``startup="ramp"``.
DEFAULT_RAMP_TIME = 1.0
#: Output samples per period of the highest frequency for the closed-form record.
SAMPLES_PER_PERIOD = 12
#: Default bound on the relative force-interpolation error of the moving-load integrator.
FORCE_TOLERANCE = 1e-4
#: Free-vibration record after the moving walker leaves, in fundamental periods.
FREE_VIBRATION_PERIODS = 2.0
#: Steady-state criterion: transient decayed to 1/STEADY_STATE_RATIO.
STEADY_STATE_RATIO = 1000.0


class ConvergenceError(RuntimeError):
    """The mesh-refinement loop did not reach the tolerance."""


@dataclass(frozen=True, eq=False)
class MdfResult:
    """Result of one MDF analysis.

    Attributes
    ----------
    case : str
        ``"stationary"`` or ``"moving"``.
    frequencies : ndarray
        Natural frequencies (Hz) of the modes used.
    damping : ndarray
        Modal damping ratios of those modes (-).
    peak_acceleration : float
        Largest ``|a|`` (m/s^2) over all response points and the whole record.
    time_of_peak : float
        When it occurs (s).
    peak_point : float
        Where it occurs (m).
    response_points : tuple of float
        Response coordinates (m).
    peaks : ndarray
        Peak ``|a|`` (m/s^2) per response point.
    time : ndarray
        Record times (s).
    acceleration : ndarray
        Acceleration (m/s^2) at the response points, shape (n_points, len(time)).
    n_elements, elements_per_span, n_modes : int
        Mesh size (``elements_per_span`` is None for a length-controlled mesh) and modes.
    integrator : str
        ``"closed-form"``, ``"hermite-hold-exact"`` or ``"newmark"``.
    dt : float
        Integration step (s); for ``closed-form`` the output sampling step.
    startup : str
        Start-up treatment, one of :data:`STARTUP_TREATMENTS`.
    step_frequency : float
        f_s (Hz).
    speed : float or None
        Walking speed (m/s) for the moving case.
    load_position : float or None
        Stationary walker position (m).
    convergence : tuple of (int, float)
        ``(elements_per_span, peak)`` of each mesh tried by :func:`converge_mesh`.
    """

    case: str
    frequencies: np.ndarray
    damping: np.ndarray
    peak_acceleration: float
    time_of_peak: float
    peak_point: float
    response_points: tuple[float, ...]
    peaks: np.ndarray
    time: np.ndarray
    acceleration: np.ndarray
    n_elements: int
    elements_per_span: int | None
    n_modes: int
    integrator: str
    dt: float
    startup: str
    step_frequency: float
    speed: float | None = None
    load_position: float | None = None
    convergence: tuple[tuple[int, float], ...] = ()


# ----------------------------------------------------------------- small formulas


def steady_state_duration(zeta: float, omega: float, ratio: float = STEADY_STATE_RATIO) -> float:
    """Time (s) for the free transient ``exp(-zeta omega t)`` to decay to ``1/ratio``.

    ``t = ln(ratio) / (zeta omega)`` (Chopra, Section 3.2); ratio 1000 -> 6.91/(zeta omega).
    """
    return math.log(ratio) / (zeta * omega)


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


def half_cosine_ramp(t: np.ndarray, ramp_time: float) -> np.ndarray:
    """``r(t) = (1 - cos(pi t / T_r)) / 2`` for ``t < T_r``, 1 after; smooth start of a load."""
    t = np.asarray(t, dtype=float)
    return np.where(
        t < ramp_time, 0.5 * (1.0 - np.cos(np.pi * np.clip(t, 0, None) / ramp_time)), 1.0
    )


def default_response_point(model: BeamModel) -> float:
    """Mid-point (m) of the longest span (the first of equal ones)."""
    lengths = [s.length for s in model.spans]
    i = int(np.argmax(lengths))
    return float(model.span_ends[i] + 0.5 * lengths[i])


def _series_terms(r: float, kmax: int) -> int:
    """Terms ``J`` of ``sum_j z^j / (j + kmax)!`` for ``|z| <= r < 1``: the first term dropped,
    ``r^J / (J + kmax)!``, is below 1e-17 (at most 18 terms, enough for every ``r < 1``)."""
    for n_terms in range(1, 18):
        if r**n_terms / math.factorial(n_terms + kmax) < 1e-17:
            return n_terms
    return 18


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
    out = np.empty(z.shape + (kmax,), dtype=complex)
    mag = np.abs(z)
    small = mag < 1.0
    zs = np.where(small, z, 0.0)
    zl = np.where(small, 1.0, z)
    ser = np.zeros_like(zs)
    for j in range(_series_terms(float(np.max(mag, where=small, initial=0.0)), kmax) - 1, -1, -1):
        ser = ser * zs + 1.0 / math.factorial(j + kmax)
    small_phi = [ser]
    for k in range(kmax, 1, -1):
        small_phi.append(zs * small_phi[-1] + 1.0 / math.factorial(k - 1))
    small_phi.reverse()  # phi_1 .. phi_kmax
    if np.all(small):  # the usual case (steps well below a period): series only
        return np.stack(small_phi, axis=-1)
    prev = np.exp(zl)
    for k in range(1, kmax + 1):
        prev = (prev - 1.0 / math.factorial(k - 1)) / zl
        out[..., k - 1] = np.where(small, small_phi[k - 1], prev)
    return out


# ------------------------------------------------------------------ preparation


@dataclass(frozen=True, eq=False)
class _Setup:
    system: FeSystem
    basis: ModalBasis
    zeta: np.ndarray
    points: tuple[float, ...]


def _damping_array(damping: float | Sequence[float], n: int) -> np.ndarray:
    z = np.atleast_1d(np.asarray(damping, dtype=float))
    if np.ndim(damping) == 0:
        z = np.full(n, float(z[0]))
    elif z.size < n:
        raise ValueError(f"{n} modes are used but only {z.size} damping ratios were given")
    z = z[:n]
    if np.any(~(z > 0)) or np.any(z >= 1):
        raise ValueError(f"damping ratios must lie in (0, 1), got {z.tolist()}")
    return z


def _check_startup(startup: str) -> None:
    if startup not in STARTUP_TREATMENTS:
        raise ValueError(f"startup {startup!r} unknown; valid: {list(STARTUP_TREATMENTS)}")


def _setup(
    model: BeamModel,
    load: WalkingLoad,
    response_points: float | Sequence[float] | None,
    extra_nodes: Sequence[float],
    *,
    damping: float | Sequence[float],
    startup: str,
    elements_per_span: int | None,
    max_element_length: float | None,
    mass_matrix: str,
    n_modes: int | None,
    cutoff_hz: float | None,
) -> _Setup:
    _check_startup(startup)
    if response_points is None:
        points: tuple[float, ...] = (default_response_point(model),)
    else:
        points = tuple(float(x) for x in np.atleast_1d(np.asarray(response_points, dtype=float)))
    mesh = mesh_beam(
        model,
        elements_per_span=elements_per_span,
        max_element_length=max_element_length,
        extra_nodes=[*points, *extra_nodes],
    )
    system = assemble(mesh, mass_matrix)
    if n_modes is None and cutoff_hz is None and startup != "none":
        cutoff_hz = default_cutoff_hz(load)
    basis = modal_analysis(system, n_modes=n_modes, cutoff_hz=cutoff_hz)
    return _Setup(system, basis, _damping_array(damping, basis.n_modes), points)


def _result(case: str, s: _Setup, time: np.ndarray, acc_fun, grid_acc, **kw) -> MdfResult:
    """Peaks per point (refined on ``acc_fun`` if given), then the result object."""
    peaks, whens = [], []
    for j in range(len(s.points)):
        if acc_fun is None:
            k = int(np.argmax(np.abs(grid_acc[j])))
            pk, tk = float(abs(grid_acc[j, k])), float(time[k])
        else:
            pk, tk = refine_peak(lambda t, j=j: acc_fun(t)[j], time, grid_acc[j])
        peaks.append(pk)
        whens.append(tk)
    j = int(np.argmax(peaks))
    mesh = s.system.mesh
    return MdfResult(
        case=case,
        frequencies=s.basis.frequencies,
        damping=s.zeta,
        peak_acceleration=peaks[j],
        time_of_peak=whens[j],
        peak_point=s.points[j],
        response_points=s.points,
        peaks=np.array(peaks),
        time=time,
        acceleration=grid_acc,
        n_elements=mesh.n_elements,
        elements_per_span=mesh.elements_per_span,
        n_modes=s.basis.n_modes,
        **kw,
    )


# ------------------------------------------------------- stationary: closed form


def _cos_modulated(force: HarmonicForce, omega_m: float) -> HarmonicForce:
    """``force * cos(omega_m t)``: ``cos(W t + p) cos(w t) = [cos((W+w)t+p) + cos((W-w)t+p)]/2``."""
    a, w, p = force.amplitude, force.omega, force.phase
    return HarmonicForce(
        np.concatenate([0.5 * a, 0.5 * a]),
        np.concatenate([w + omega_m, w - omega_m]),
        np.concatenate([p, p]),
    )


def _ramped_pieces(
    osc: Oscillator, force: HarmonicForce, ramp_time: float
) -> tuple[ClosedFormResponse, ClosedFormResponse]:
    """Exact response to ``r(t) F(t)``: harmonics up to T_r, then F from the state at T_r."""
    half = HarmonicForce(0.5 * force.amplitude, force.omega, force.phase)
    mod = _cos_modulated(half, math.pi / ramp_time)
    ramped = HarmonicForce(
        np.concatenate([half.amplitude, -mod.amplitude]),
        np.concatenate([half.omega, mod.omega]),
        np.concatenate([half.phase, mod.phase]),
    )
    first = ClosedFormResponse(osc, ramped)
    x, v, _ = first.state(np.array([ramp_time]))
    second = ClosedFormResponse(osc, force, t0=ramp_time, x0=float(x[0]), v0=float(v[0]))
    return first, second


def _output_grid(
    freqs_hz: np.ndarray, zeta: np.ndarray, f_load: float, duration: float
) -> np.ndarray:
    """Sampling grid: ``SAMPLES_PER_PERIOD`` per period of the load and of each mode while its
    free vibration is alive (``ln(1000)/(zeta omega)``), over ``[0, duration]``."""
    parts = [np.arange(0.0, duration, 1.0 / (SAMPLES_PER_PERIOD * f_load)), [duration]]
    for f, z in zip(freqs_hz, zeta, strict=True):
        if f <= f_load:
            continue
        t_alive = min(duration, steady_state_duration(z, 2 * math.pi * f))
        parts.append(np.arange(0.0, t_alive, 1.0 / (SAMPLES_PER_PERIOD * f)))
    return np.unique(np.concatenate(parts))


def stationary_response(
    model: BeamModel,
    load: WalkingLoad,
    step_frequency: float,
    *,
    position: float | None = None,
    response_points: float | Sequence[float] | None = None,
    damping: float | Sequence[float] = 0.01,
    duration: float | None = None,
    startup: str = "cutoff",
    ramp_time: float = DEFAULT_RAMP_TIME,
    elements_per_span: int | None = None,
    max_element_length: float | None = None,
    mass_matrix: str = "consistent",
    n_modes: int | None = None,
    cutoff_hz: float | None = None,
) -> MdfResult:
    """Walker stepping on the spot at ``position`` (load case V1 of the paper).

    Each modal force ``phi_n(x_p) F(t)`` is a sum of harmonics, integrated exactly from
    rest (:class:`~footcheck.dynamics.sdof.ClosedFormResponse`, unit modal mass).

    Parameters
    ----------
    model, load : BeamModel, WalkingLoad
    step_frequency : float
        f_s (Hz).
    position : float, optional
        Walker position (m); default the response point (mid-point of the longest span).
    response_points : float or sequence, optional
        Where the acceleration is wanted (m); default :func:`default_response_point`.
    damping : float or sequence
        Modal damping ratio(s) (-), one value for all modes or one per mode.
    duration : float, optional
        Record length (s); default :func:`steady_state_duration` of mode 1 (the
        transient has decayed to 0.1 %, so the peak from rest includes the steady state).
    startup : {"cutoff", "ramp", "none"}
        Start-up treatment (module docstring).
    ramp_time : float
        ``T_r`` (s) for ``startup="ramp"``.
    elements_per_span, max_element_length, mass_matrix
        Mesh and mass matrix (:func:`~footcheck.fe.beam.mesh_beam`,
        :func:`~footcheck.fe.beam.assemble`).
    n_modes, cutoff_hz
        Mode selection; default the cut-off of :func:`~footcheck.fe.modal.default_cutoff_hz`.
    """
    if response_points is None and position is not None:
        response_points = position
    s = _setup(
        model,
        load,
        response_points,
        [] if position is None else [position],
        damping=damping,
        startup=startup,
        elements_per_span=elements_per_span,
        max_element_length=max_element_length,
        mass_matrix=mass_matrix,
        n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )
    xp = s.points[0] if position is None else float(position)
    amp, omg, phs = load.components(step_frequency)
    if duration is None:
        duration = steady_state_duration(float(s.zeta[0]), float(s.basis.omega[0]))
    if startup == "ramp" and not 0 < ramp_time < duration:
        raise ValueError(f"ramp_time must lie in (0, duration = {duration} s), got {ramp_time}")
    phi_p = s.basis.shape_at(xp)[0]
    phi_r = s.basis.shape_at(np.array(s.points))  # (n_points, n_modes)
    pieces = []
    for n in range(s.basis.n_modes):
        osc = Oscillator(1.0, float(s.basis.omega[n]), float(s.zeta[n]))
        force = HarmonicForce(phi_p[n] * amp, omg, phs)
        if startup == "ramp":
            pieces.append(_ramped_pieces(osc, force, ramp_time))
        else:
            pieces.append((ClosedFormResponse(osc, force),))

    def acc(t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        q = np.empty((len(pieces), t.size))
        for n, p in enumerate(pieces):
            if len(p) == 1:
                q[n] = p[0].acceleration(t)
            else:
                early = t < ramp_time
                q[n, early] = p[0].acceleration(t[early])
                q[n, ~early] = p[1].acceleration(t[~early])
        return phi_r @ q

    f_load = max(omg) / (2 * math.pi)
    time = _output_grid(s.basis.frequencies, s.zeta, f_load, duration)
    return _result(
        "stationary",
        s,
        time,
        acc,
        acc(time),
        integrator="closed-form",
        dt=1.0 / (SAMPLES_PER_PERIOD * f_load),
        startup=startup,
        step_frequency=float(step_frequency),
        load_position=xp,
    )


# ------------------------------------------------- moving: Hermite hold, exact


def _walker_speed(step_frequency: float, speed: float | None, table: SpeedTable | None) -> float:
    if speed is not None:
        if not speed > 0:
            raise ValueError(f"speed must be > 0 m/s, got {speed!r}")
        return float(speed)
    v = (table or murray_table3())(step_frequency)
    if not v > 0:
        raise ValueError(f"speed table gives v = {v} m/s at f_s = {step_frequency} Hz")
    return v


def _harmonic_sum_and_derivative(
    load: WalkingLoad, step_frequency: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``F(t) = sum_i A_i cos(i w t + p_i)`` (N) and ``F'(t)`` (N/s), one complex exponential per
    sample.

    With ``z = exp(j w t)`` (``w = 2 pi f_s``) every harmonic is a power ``z^i`` of the
    same phasor (integer orders), so ``F = Re(sum_i A_i e^(j p_i) z^i)`` and
    ``F' = Re(sum_i j i w A_i e^(j p_i) z^i)``; the powers are built by repeated
    multiplication (round-off ~1e-16 per factor, no cos/sin per harmonic).
    """
    orders = [h.order for h in load.harmonics]
    amp, omg, phs = load.components(step_frequency)
    z = np.exp(1j * (2.0 * math.pi * step_frequency) * np.asarray(t, dtype=float))
    powers = [z]
    for _ in range(1, max(orders)):
        powers.append(powers[-1] * z)
    zi = np.stack([powers[i - 1] for i in orders], axis=1)  # (n_t, n_harmonics)
    c = amp * np.exp(1j * phs)
    return (zi @ c).real, (zi @ (1j * omg * c)).real


def _walker_force(
    load: WalkingLoad,
    step_frequency: float,
    t: np.ndarray,
    startup: str,
    ramp_time: float,
    with_derivative: bool,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Walking force ``F(t) r(t)`` (N) and optionally its time derivative (N/s).

    ``r`` is the half-cosine ramp for ``startup="ramp"``, else 1.
    """
    if with_derivative:
        f, df = _harmonic_sum_and_derivative(load, step_frequency, t)
    else:
        amp, omg, phs = load.components(step_frequency)
        f, df = np.cos(np.multiply.outer(t, omg) + phs) @ amp, None
    if startup == "ramp":
        r = half_cosine_ramp(t, ramp_time)
        if with_derivative:
            dr = np.where(
                t < ramp_time, 0.5 * np.pi / ramp_time * np.sin(np.pi * t / ramp_time), 0.0
            )
            df = df * r + f * dr
        f = f * r
    return f, df


def _walker_modal_loads(
    s: _Setup,
    load: WalkingLoad,
    step_frequency: float,
    speed: float,
    t: np.ndarray,
    startup: str,
    ramp_time: float,
    with_derivative: bool = False,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Modal forces ``p_n(t) = phi_n(v t) F(t) r(t)`` (N/sqrt(kg)), zero once the walker has
    left, and optionally ``dp_n/dt = (F r)' phi_n + F r v phi_n'`` (left limits).

    ``t`` must be increasing (the walker is on the bridge for a leading run of samples).
    ``phi_n`` and ``phi_n'`` are evaluated directly on the element DOFs
    (:meth:`footcheck.fe.beam.Mesh.field_and_slope_at`).
    """
    mesh = s.system.mesh
    total = mesh.model.total_length
    n_on = int(np.searchsorted(t, crossing_time(total, speed) * (1 + 1e-12), side="right"))
    t_on = t[:n_on]
    f, df = _walker_force(load, step_frequency, t_on, startup, ramp_time, with_derivative)
    x = np.minimum(speed * t_on, total)
    p = np.zeros((t.size, s.basis.n_modes))
    if not with_derivative:
        p[:n_on] = s.basis.shape_at(x) * f[:, None]
        return p, None
    phi, slope = mesh.field_and_slope_at(x, s.basis.full_shapes)
    p[:n_on] = phi * f[:, None]
    d = np.zeros_like(p)
    d[:n_on] = phi * df[:, None] + slope * (speed * f)[:, None]
    return p, d


def _hold_coefficients(p0, p1, d0, d1, h):
    """Cubic-Hermite coefficients ``c_0..c_3`` of ``p(s) = sum c_m s^m`` on ``[0, h]``."""
    c2 = (3.0 * (p1 - p0) / h - 2.0 * d0 - d1) / h
    c3 = (2.0 * (p0 - p1) / h + d0 + d1) / h**2
    return p0, d0, c2, c3


@dataclass(frozen=True, eq=False)
class _HermiteHold:
    """Exact response of unit-mass modal oscillators to a piecewise-cubic (Hermite) force.

    With ``lam = -zeta omega + i omega_d`` and ``eta' = lam eta + p``, ``eta(0) = 0``, the
    oscillator ``q'' + 2 zeta omega q' + omega^2 q = p`` has ``q = Im(eta)/omega_d`` and
    ``q'' = Im(lam^2 eta)/omega_d + p`` (Duhamel, impulse response
    ``exp(-zeta omega t) sin(omega_d t)/omega_d = Im(exp(lam t))/omega_d``). Over a step,
    ``eta(t_k + s) = exp(lam s) eta_k + sum_m c_m m! s^(m+1) phi_(m+1)(lam s)``.
    """

    omega: np.ndarray
    zeta: np.ndarray
    h: float
    p: np.ndarray  # (n_t, n_modes) force samples
    d_plus: np.ndarray  # right-limit derivative at each sample
    d_minus: np.ndarray  # left-limit derivative at each sample
    eta: np.ndarray  # (n_t, n_modes) complex

    @staticmethod
    def _lam(omega, zeta):
        return -zeta * omega + 1j * omega * np.sqrt(1.0 - zeta**2)

    @classmethod
    def run(cls, omega, zeta, h, p, d_plus, d_minus) -> _HermiteHold:
        lam = cls._lam(omega, zeta)
        eta = np.zeros(p.shape, dtype=complex)
        fact = np.array([1.0, 1.0, 2.0, 6.0])
        big_all = fact * h ** np.arange(1, 5) * phi_functions(lam * h)  # m! h^(m+1) phi_(m+1)
        for n in range(omega.size):
            z = lam[n] * h
            big = big_all[n]
            # u = sum_m c_m big_m with c from _hold_coefficients, collected per datum
            a = big[0] - 3 * big[2] / h**2 + 2 * big[3] / h**3
            b = 3 * big[2] / h**2 - 2 * big[3] / h**3
            c = big[1] - 2 * big[2] / h + big[3] / h**2
            e = -big[2] / h + big[3] / h**2
            u = a * p[:-1, n] + b * p[1:, n] + c * d_plus[:-1, n] + e * d_minus[1:, n]
            eta[1:, n] = lfilter([1.0], [1.0, -np.exp(z)], u)
        return cls(omega, zeta, h, p, d_plus, d_minus, eta)

    def modal_acceleration(self, t: np.ndarray | None = None) -> np.ndarray:
        """``q_n''`` (n_t, n_modes) on the grid, or at any times ``t`` (exact intra-step)."""
        lam = self._lam(self.omega, self.zeta)
        wd = lam.imag
        if t is None:
            return np.imag(self.eta * lam**2) / wd + self.p
        t = np.asarray(t, dtype=float)
        k = np.clip(np.floor(t / self.h).astype(int), 0, self.p.shape[0] - 2)
        s = np.clip(t - k * self.h, 0.0, self.h)[:, None]
        c = _hold_coefficients(
            self.p[k], self.p[k + 1], self.d_plus[k], self.d_minus[k + 1], self.h
        )
        z = lam[None, :] * s
        ph = phi_functions(z)
        fact = (1.0, 1.0, 2.0, 6.0)
        eta = np.exp(z) * self.eta[k]
        ps = np.zeros_like(s * c[0])
        for m in range(4):
            eta = eta + c[m] * fact[m] * s ** (m + 1) * ph[..., m]
            ps = ps + c[m] * s**m
        return np.imag(eta * lam**2) / wd + ps


def moving_response(
    model: BeamModel,
    load: WalkingLoad,
    step_frequency: float,
    *,
    speed: float | None = None,
    speed_table: SpeedTable | None = None,
    response_points: float | Sequence[float] | None = None,
    damping: float | Sequence[float] = 0.01,
    startup: str = "cutoff",
    ramp_time: float = DEFAULT_RAMP_TIME,
    free_vibration_time: float | None = None,
    force_tolerance: float = FORCE_TOLERANCE,
    elements_per_span: int | None = None,
    max_element_length: float | None = None,
    mass_matrix: str = "consistent",
    n_modes: int | None = None,
    cutoff_hz: float | None = None,
) -> MdfResult:
    """Walker crossing the whole bridge at constant speed from x = 0 (load case V2 of the paper).

    Modal forces ``p_n = phi_n(v t) F(t)`` (consistent nodal loads of the point load) and
    their exact time derivatives are sampled at step ``h`` and integrated by the
    ``hermite-hold-exact`` scheme (module docstring), ``h <= hold_time_step(Omega_max,
    force_tolerance)`` with ``Omega_max`` the larger of the highest load harmonic and the
    highest mode kept below the default cut-off (modes above it, used only with
    ``startup="none"``, are integrated exactly for the interpolated force, not resolved
    by the output grid). ``h`` is adjusted so that the exit time ``t_d = L_tot / v`` is a
    grid point. After the exit the record continues with zero force (exact free
    vibration) for ``free_vibration_time`` (default :data:`FREE_VIBRATION_PERIODS`
    fundamental periods), so a crest right at the exit is bracketed.

    Parameters
    ----------
    speed : float, optional
        Walking speed (m/s); default ``speed_table(step_frequency)``.
    speed_table : SpeedTable, optional
        Default :func:`footcheck.loads.walking.murray_table3` (paper, Table 3, linear
        interpolation with linear extrapolation).
    force_tolerance : float
        Relative bound of the force-interpolation error (see :func:`hold_time_step`).

    Other parameters are as for :func:`stationary_response`.
    """
    v = _walker_speed(step_frequency, speed, speed_table)
    s = _setup(
        model,
        load,
        response_points,
        [],
        damping=damping,
        startup=startup,
        elements_per_span=elements_per_span,
        max_element_length=max_element_length,
        mass_matrix=mass_matrix,
        n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )
    t_d = crossing_time(model.total_length, v)
    if free_vibration_time is None:
        free_vibration_time = FREE_VIBRATION_PERIODS * 2 * math.pi / float(s.basis.omega[0])
    if startup == "ramp" and not 0 < ramp_time < t_d:
        raise ValueError(f"ramp_time must lie in (0, t_d = {t_d} s), got {ramp_time}")
    _, omg, _ = load.components(step_frequency)
    w_modes = s.basis.omega[s.basis.omega <= 2 * math.pi * default_cutoff_hz(load)]
    omega_max = max(float(np.max(omg)), float(np.max(w_modes, initial=0.0)))
    n_cross = math.ceil(t_d / hold_time_step(omega_max, force_tolerance))
    h = t_d / n_cross
    n_steps = n_cross + math.ceil(free_vibration_time / h)
    time = np.arange(n_steps + 1) * h
    p, d_minus = _walker_modal_loads(
        s, load, step_frequency, v, time, startup, ramp_time, with_derivative=True
    )
    d_plus = d_minus.copy()
    d_plus[n_cross:] = 0.0  # the walker has left: right-limit derivative at t_d is zero
    hold = _HermiteHold.run(s.basis.omega, s.zeta, h, p, d_plus, d_minus)
    phi_r = s.basis.shape_at(np.array(s.points))

    def acc(t: np.ndarray) -> np.ndarray:
        return phi_r @ hold.modal_acceleration(t).T

    grid = phi_r @ hold.modal_acceleration().T
    return _result(
        "moving",
        s,
        time,
        acc,
        grid,
        integrator="hermite-hold-exact",
        dt=h,
        startup=startup,
        step_frequency=float(step_frequency),
        speed=v,
    )


# ---------------------------------------------------------- full-system Newmark


def modal_damping_matrix(
    mass: np.ndarray, shapes: np.ndarray, omega: np.ndarray, zeta: np.ndarray
) -> np.ndarray:
    """``C = M Phi diag(2 zeta omega) Phi^T M`` for mass-normalised ``Phi`` (N*s/m-type).

    With the complete set of modes, ``Phi^T C Phi = diag(2 zeta_n omega_n)`` exactly
    (Chopra, *Dynamics of Structures*, Section 11.4, Eq. 11.4.10).
    """
    mp = mass @ shapes
    return (mp * (2.0 * zeta * omega)) @ mp.T


def newmark_response(
    model: BeamModel,
    load: WalkingLoad,
    step_frequency: float,
    *,
    case: str = "stationary",
    dt: float,
    duration: float | None = None,
    position: float | None = None,
    speed: float | None = None,
    speed_table: SpeedTable | None = None,
    response_points: float | Sequence[float] | None = None,
    damping: float | Sequence[float] = 0.01,
    startup: str = "cutoff",
    ramp_time: float = DEFAULT_RAMP_TIME,
    free_vibration_time: float | None = None,
    elements_per_span: int | None = None,
    max_element_length: float | None = None,
    mass_matrix: str = "consistent",
    n_modes: int | None = None,
    cutoff_hz: float | None = None,
) -> MdfResult:
    """Cross-check: direct average-acceleration Newmark on the full FE system.

    ``M u'' + C u' + K u = f(t)`` with the modal damping matrix of every mode of the mesh
    (:func:`modal_damping_matrix`; modes beyond a given list of ratios take the last one).
    The load is the consistent nodal load of the walker projected on the modes the modal
    solution keeps, ``f -> M Phi_k Phi_k^T f`` (identity when all are kept), so that
    both solve the same problem and differ only by the time integration. The peak is the
    plain maximum of the sampled record. Arguments as for :func:`stationary_response` /
    :func:`moving_response`; ``dt`` (s) is the Newmark step.
    """
    if case not in LOAD_CASES:
        raise ValueError(f"case {case!r} unknown; valid: {list(LOAD_CASES)}")
    if not dt > 0:
        raise ValueError(f"dt must be > 0 s, got {dt!r}")
    if case == "stationary" and response_points is None and position is not None:
        response_points = position
    extra = [position] if (case == "stationary" and position is not None) else []
    s = _setup(
        model,
        load,
        response_points,
        extra,
        damping=damping,
        startup=startup,
        elements_per_span=elements_per_span,
        max_element_length=max_element_length,
        mass_matrix=mass_matrix,
        n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )
    k = s.system.stiffness.toarray()
    m = s.system.mass.toarray()
    w_all, phi_all = solve_modes(s.system)
    z = np.atleast_1d(np.asarray(damping, dtype=float))
    z_all = np.concatenate([s.zeta, np.full(w_all.size - s.zeta.size, z[-1])])
    c = modal_damping_matrix(m, phi_all, w_all, z_all)
    mphi = m @ s.basis.shapes  # projection of nodal loads on kept modes: M Phi_k (Phi_k^T f)

    if case == "stationary":
        xp = s.points[0] if position is None else float(position)
        if duration is None:
            duration = steady_state_duration(float(s.zeta[0]), float(s.basis.omega[0]))
        n_steps = math.ceil(duration / dt)
        time = np.arange(n_steps + 1) * dt
        f_t = load.force(time, step_frequency)
        if startup == "ramp":
            f_t = f_t * half_cosine_ramp(time, ramp_time)
        modal_p = s.basis.shape_at(xp)[0][None, :] * f_t[:, None]
        v = None
    else:
        v = _walker_speed(step_frequency, speed, speed_table)
        t_d = crossing_time(model.total_length, v)
        if free_vibration_time is None:
            free_vibration_time = FREE_VIBRATION_PERIODS * 2 * math.pi / float(s.basis.omega[0])
        n_steps = math.ceil((t_d + free_vibration_time) / dt)
        time = np.arange(n_steps + 1) * dt
        modal_p, _ = _walker_modal_loads(s, load, step_frequency, v, time, startup, ramp_time)
        xp = None

    g_r = s.system.mesh.interpolation(np.array(s.points)).toarray()
    gamma, beta = 0.5, 0.25
    a1 = m / (beta * dt**2) + gamma / (beta * dt) * c
    a2 = m / (beta * dt) + (gamma / beta - 1.0) * c
    a3 = (1.0 / (2.0 * beta) - 1.0) * m + dt * (gamma / (2.0 * beta) - 1.0) * c
    lu = sla.lu_factor(k + a1)
    n = k.shape[0]
    u, vel = np.zeros(n), np.zeros(n)
    acc = sla.solve(m, mphi @ modal_p[0], assume_a="pos")
    out = np.empty((len(s.points), time.size))
    out[:, 0] = g_r @ acc
    for i in range(n_steps):
        rhs = mphi @ modal_p[i + 1] + a1 @ u + a2 @ vel + a3 @ acc
        u_new = sla.lu_solve(lu, rhs)
        vel_new = (
            (gamma / (beta * dt)) * (u_new - u)
            + (1 - gamma / beta) * vel
            + dt * (1 - gamma / (2 * beta)) * acc
        )
        acc = (u_new - u) / (beta * dt**2) - vel / (beta * dt) - (1 / (2 * beta) - 1) * acc
        u, vel = u_new, vel_new
        out[:, i + 1] = g_r @ acc
    return _result(
        case,
        s,
        time,
        None,
        out,
        integrator="newmark",
        dt=float(dt),
        startup=startup,
        step_frequency=float(step_frequency),
        speed=v,
        load_position=xp,
    )


# ------------------------------------------------------------------ convergence


ANALYSES: dict[str, Callable[..., MdfResult]] = {
    "stationary": stationary_response,
    "moving": moving_response,
}


def converge_mesh(
    analysis: Callable[[int], MdfResult],
    *,
    start: int = 4,
    tol: float = 1e-3,
    max_elements_per_span: int = 256,
) -> MdfResult:
    """Repeat ``analysis(elements_per_span)`` doubling the mesh until two peaks agree.

    Stops when ``|a_k - a_{k-1}| <= tol * |a_k|`` (the paper's Section 2.2 procedure,
    with a stated tolerance, default 0.1 %) and returns the finer result with the
    history in ``convergence``.

    Raises
    ------
    ConvergenceError
        If ``max_elements_per_span`` is passed first.
    """
    if start < 1:
        raise ValueError(f"start must be >= 1, got {start}")
    history: list[tuple[int, float]] = []
    n, prev = start, None
    while n <= max_elements_per_span:
        res = analysis(n)
        history.append((n, res.peak_acceleration))
        if prev is not None and abs(res.peak_acceleration - prev) <= tol * abs(
            res.peak_acceleration
        ):
            return dataclasses.replace(res, convergence=tuple(history))
        prev, n = res.peak_acceleration, 2 * n
    raise ConvergenceError(
        f"peak acceleration not converged to {tol:.2%} up to {max_elements_per_span} elements "
        f"per span; history (elements per span, m/s^2): {history}"
    )


def mdf_response(
    model: BeamModel,
    load: WalkingLoad,
    step_frequency: float,
    case: str,
    *,
    tol: float = 1e-3,
    start: int = 4,
    max_elements_per_span: int = 256,
    **options,
) -> MdfResult:
    """Default MDF path: :data:`ANALYSES` ``[case]`` inside :func:`converge_mesh`.

    ``options`` are passed to :func:`stationary_response` or :func:`moving_response`
    (not ``elements_per_span`` / ``max_element_length``, which the loop sets).
    """
    if case not in ANALYSES:
        raise ValueError(f"case {case!r} unknown; valid: {sorted(ANALYSES)}")
    for key in ("elements_per_span", "max_element_length"):
        if key in options:
            raise ValueError(f"{key} is set by the convergence loop; do not pass it")
    fun = ANALYSES[case]
    return converge_mesh(
        lambda n: fun(model, load, step_frequency, elements_per_span=n, **options),
        start=start,
        tol=tol,
        max_elements_per_span=max_elements_per_span,
    )
