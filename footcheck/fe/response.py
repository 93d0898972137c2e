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
    :class:`footcheck.dynamics.sdof.ClosedFormResponse` (all modes at once,
    :mod:`footcheck.fe.closed_form`); the peak is the sampled maximum
    refined on the closed form (:func:`refine_peak`). No time-step error.
``hermite-hold-exact`` (moving walker)
    ``p_n`` and its exact derivative ``dp_n/dt`` are sampled at step ``h`` and ``p_n``
    is taken as the cubic Hermite interpolant between samples; each modal equation is
    then integrated exactly for that force (complex modal form with the
    exponential-integrator functions ``phi_k``, :mod:`footcheck.fe.hermite_hold`). Only the
    force interpolation errs, by at most
    ``(Omega h)^4 / 384`` of a harmonic at ``Omega``; ``h = (384 tol)^(1/4) / Omega_max``
    (:func:`hold_time_step`) bounds it by ``tol`` (default 1e-4). The peak between
    samples is found on the exact intra-step solution (:func:`refine_peak`).
``newmark`` (cross-check, :mod:`footcheck.fe.newmark`)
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
import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from footcheck.capabilities import LoadCase
from footcheck.dynamics.damping import ModeDamping
from footcheck.dynamics.sdof import steady_state_duration
from footcheck.fe.beam import BeamModel, FeSystem, assemble, mesh_beam
from footcheck.fe.closed_form import ModalHarmonicResponse, harmonic_terms
from footcheck.fe.hermite_hold import FORCE_TOLERANCE, KEEP_SAMPLES, HermiteHold, hold_time_step
from footcheck.fe.modal import ModalBasis, default_cutoff_hz, modal_analysis
from footcheck.fe.peaks import refine_own_rows, refine_rows
from footcheck.fe.walking_force import (
    deck_modal_loads,
    free_end_fades,
    grid_phasor,
    walker_modal_loads,
    walker_speed,
)
from footcheck.loads.walking import SpeedTable, WalkingLoad, crossing_time

STARTUP_TREATMENTS = ("cutoff", "ramp", "none")
LOAD_CASES = tuple(LoadCase)

#: Default half-cosine ramp duration (s) for ``startup="ramp"``.
DEFAULT_RAMP_TIME = 1.0
#: Output samples per period of the highest frequency for the closed-form record.
SAMPLES_PER_PERIOD = 12
#: Free-vibration record after the moving walker leaves, in fundamental periods.
FREE_VIBRATION_PERIODS = 2.0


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
    free_end_fade : bool
        Whether the moving walker's force faded over one step at a free end.
    record : callable or None
        ``t -> a(x_r, t)`` (n_points, len(t)), the exact acceleration between the samples
        (None for the Newmark check); :func:`with_more_modes` adds modes to it.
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
    free_end_fade: bool = False
    record: Callable[[np.ndarray], np.ndarray] | None = None


def default_response_point(model: BeamModel) -> float:
    """Mid-point (m) of the longest span (the first of equal ones)."""
    lengths = [s.length for s in model.spans]
    i = int(np.argmax(lengths))
    return float(model.span_ends[i] + 0.5 * lengths[i])


@dataclass(frozen=True, eq=False)
class _Setup:
    system: FeSystem
    basis: ModalBasis
    zeta: np.ndarray
    points: tuple[float, ...]


def damping_ratios(damping: float | Sequence[float] | ModeDamping, n: int) -> np.ndarray:
    """Damping ratios of the first ``n`` modes: one value for all, one per mode, or the rule
    of a :class:`~footcheck.dynamics.damping.ModeDamping` (the design basis's)."""
    if isinstance(damping, ModeDamping):
        return damping.ratios(n)
    if np.ndim(damping) == 0:
        return ModeDamping(float(damping)).ratios(n)
    z = np.asarray(damping, dtype=float)
    if z.size < n:
        raise ValueError(f"{n} modes are used but only {z.size} damping ratios were given")
    return ModeDamping(float(z[-1]), tuple(z[:n])).ratios(n)


def _check_startup(startup: str) -> None:
    if startup not in STARTUP_TREATMENTS:
        raise ValueError(f"startup {startup!r} unknown; valid: {list(STARTUP_TREATMENTS)}")


def prepare(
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
    if n_modes is None and cutoff_hz is None and startup != "none":
        cutoff_hz = default_cutoff_hz(load)
    nodes = tuple(sorted({float(x) for x in (*points, *extra_nodes)}))
    system, basis = fe_modes(
        model, nodes, elements_per_span, max_element_length, mass_matrix, n_modes, cutoff_hz
    )
    return _Setup(system, basis, damping_ratios(damping, basis.n_modes), points)


@lru_cache(maxsize=32)
def fe_system(
    model: BeamModel,
    extra_nodes: tuple[float, ...],
    elements_per_span: int | None,
    max_element_length: float | None,
    mass_matrix: str,
) -> FeSystem:
    """Mesh and assembled system of ``model``, memoised: one per bridge and mesh, whatever
    modes are then kept (:func:`fe_modes`)."""
    mesh = mesh_beam(
        model,
        elements_per_span=elements_per_span,
        max_element_length=max_element_length,
        extra_nodes=list(extra_nodes),
    )
    system = assemble(mesh, mass_matrix)
    for shared in (mesh.nodes, system.k_values, system.m_values):
        shared.setflags(write=False)  # shared by every caller of the cache
    return system


@lru_cache(maxsize=32)
def fe_modes(
    model: BeamModel,
    extra_nodes: tuple[float, ...],
    elements_per_span: int | None,
    max_element_length: float | None,
    mass_matrix: str,
    n_modes: int | None,
    cutoff_hz: float | None,
) -> tuple[FeSystem, ModalBasis]:
    """Mesh, assembled system and kept modes of ``model``: one set-up per bridge and mesh.

    A pure function of its (hashable, immutable) arguments, memoised: the search for the
    worst step frequency, both load cases and every method that uses the same mesh share
    one eigen-solution instead of repeating it for each response evaluated (and on the
    dense path, every mode selection of one mesh shares its one solution).
    """
    system = fe_system(model, extra_nodes, elements_per_span, max_element_length, mass_matrix)
    basis = modal_analysis(system, n_modes=n_modes, cutoff_hz=cutoff_hz)
    for shared in (basis.omega, basis.shapes):
        shared.setflags(write=False)  # shared by every caller of the cache
    return system, basis


#: Mode shapes at a few points, per basis (identity) and points: the worst-f_s search
#: evaluates the same set-up at many step frequencies.
_POINT_SHAPES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def shapes_at_points(basis: ModalBasis, points: tuple[float, ...]) -> np.ndarray:
    """``basis.shape_at(points)`` (read-only), memoised per basis and point tuple."""
    memo = _POINT_SHAPES.setdefault(basis, {})
    if points not in memo:
        phi = basis.shape_at(np.array(points, dtype=float))
        phi.setflags(write=False)
        memo[points] = phi
    return memo[points]


def result_from_record(
    case: str, s: _Setup, time: np.ndarray, acc_fun, grid_acc, **kw
) -> MdfResult:
    """Peaks per point (refined on ``acc_fun`` if given), then the result object."""
    if acc_fun is None:
        k = np.argmax(np.abs(grid_acc), axis=1)
        peaks = np.abs(grid_acc[np.arange(len(s.points)), k])
        whens = time[k]
    else:
        peaks, whens = refine_rows(acc_fun, time, grid_acc)
        kw.setdefault("record", acc_fun)
    j = int(np.argmax(peaks))
    mesh = s.system.mesh
    return MdfResult(
        case=case,
        frequencies=s.basis.frequencies,
        damping=s.zeta,
        peak_acceleration=float(peaks[j]),
        time_of_peak=float(whens[j]),
        peak_point=s.points[j],
        response_points=s.points,
        peaks=np.asarray(peaks, dtype=float),
        time=time,
        acceleration=grid_acc,
        n_elements=mesh.n_elements,
        elements_per_span=mesh.elements_per_span,
        n_modes=s.basis.n_modes,
        **kw,
    )


class _StationaryRecord:
    """``t -> a(x_r, t)`` (n_points, len(t)) of the walker on the spot, every mode at once
    (:class:`~footcheck.fe.closed_form.ModalHarmonicResponse`, unit modal mass), and the
    same on a uniform grid (:meth:`on_uniform`, the record's samples).

    Mode ``n`` is loaded by ``phi_n(x_p) F(t)``. With ``startup="ramp"`` the load is
    ``r(t) F(t)`` up to ``T_r``: ``r F = F/2 - (F/2) cos(pi t / T_r)``, a sum of harmonics
    (``cos(W t + p) cos(w t) = [cos((W+w)t+p) + cos((W-w)t+p)]/2``), integrated exactly from
    rest; after ``T_r`` the response to ``F`` continues from the state at ``T_r``.
    """

    def __init__(
        self,
        omega: np.ndarray,
        zeta: np.ndarray,
        phi_p: np.ndarray,
        phi_r: np.ndarray,
        amp: np.ndarray,
        omg: np.ndarray,
        phs: np.ndarray,
        startup: str,
        ramp_time: float,
    ):
        force = np.outer(phi_p, amp)  # (n_modes, n_harmonics)
        self.ramp_time = ramp_time if startup == "ramp" else None
        if self.ramp_time is None:
            self.early = None
            self.late = ModalHarmonicResponse(omega, zeta, force, omg, phs).terms(phi_r)
            return
        w_m = math.pi / ramp_time
        first = ModalHarmonicResponse(
            omega,
            zeta,
            np.concatenate([0.5 * force, -0.25 * force, -0.25 * force], axis=1),
            np.concatenate([omg, omg + w_m, omg - w_m]),
            np.concatenate([phs, phs, phs]),
        )
        x, v, _ = first.state(np.array([ramp_time]))
        second = ModalHarmonicResponse(omega, zeta, force, omg, phs, ramp_time, x[0], v[0])
        self.early, self.late = first.terms(phi_r), second.terms(phi_r)

    def __call__(self, t: np.ndarray) -> np.ndarray:
        if self.early is None:
            return self.late.at(t)
        t = np.asarray(t, dtype=float).ravel()
        early = t < self.ramp_time
        out = np.empty((self.late.coefficients.shape[0], t.size))
        out[:, early] = self.early.at(t[early])
        out[:, ~early] = self.late.at(t[~early])
        return out

    def on_uniform(self, t: np.ndarray) -> np.ndarray:
        """``self(t)`` for uniformly spaced ``t`` (an ``np.arange``), by
        :meth:`~footcheck.fe.closed_form.ExponentialSum.on_grid`: equal to round-off,
        without one complex exponential per sample and term."""
        n = t.size
        if n < 2:
            return self(t)
        step = float(t[1] - t[0])
        k = 0 if self.early is None else int(np.searchsorted(t, self.ramp_time))
        parts = [] if k == 0 else [self.early.on_grid(float(t[0]), step, k)]
        if k < n:
            parts.append(self.late.on_grid(float(t[k]), step, n - k))
        return parts[0] if len(parts) == 1 else np.concatenate(parts, axis=1)


def _fast_modes(
    freqs_hz: np.ndarray, zeta: np.ndarray, f_load: float, duration: float
) -> list[tuple[float, float]]:
    """``(t_alive, f)`` of each mode faster than the load: until when (s) its free
    vibration is alive within the record (:func:`steady_state_duration`), and its
    frequency (Hz)."""
    return [
        (min(duration, float(steady_state_duration(z, 2 * math.pi * f))), float(f))
        for f, z in zip(freqs_hz, zeta, strict=True)
        if f > f_load
    ]


def _output_parts(
    freqs_hz: np.ndarray, zeta: np.ndarray, f_load: float, duration: float
) -> list[np.ndarray]:
    """The uniformly spaced pieces (and the end point) whose union is :func:`_output_grid`."""
    base = np.arange(0.0, duration, 1.0 / (SAMPLES_PER_PERIOD * f_load))
    parts = [base, np.array([duration])]
    fast = _fast_modes(freqs_hz, zeta, f_load, duration)
    start = 0.0
    for end in sorted({t for t, _ in fast}):
        f_top = max(f for t, f in fast if t >= end)  # alive over [start, end)
        parts.append(np.arange(start, end, 1.0 / (SAMPLES_PER_PERIOD * f_top)))
        start = end
    return parts


def _merge_parts(parts: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray | None]:
    """The sorted union of the times ``parts`` and, when it is not simply their
    concatenation, the index of each of its times in that concatenation (None)."""
    base, end = parts[0], parts[1]
    if len(parts) == 2 and (base.size == 0 or base[-1] < end[0]):
        return np.concatenate(parts), None  # already sorted and distinct
    return np.unique(np.concatenate(parts), return_index=True)


def _output_grid(
    freqs_hz: np.ndarray, zeta: np.ndarray, f_load: float, duration: float
) -> np.ndarray:
    """Sampling grid: ``SAMPLES_PER_PERIOD`` per period of the load over ``[0, duration]``,
    and as many per period of the fastest mode whose free vibration is still alive
    (``ln(1000)/(zeta omega)``): every mode is sampled at least that finely while alive.

    Piecewise uniform: between two successive ends of life the step is set by the fastest
    mode alive there, so modes of nearly equal frequency (a multi-span bridge's band) share
    one set of samples instead of one each.
    """
    return _merge_parts(_output_parts(freqs_hz, zeta, f_load, duration))[0]


def _batch_pieces(
    freqs_hz: np.ndarray, zeta: np.ndarray, f_load: float, duration: float
) -> list[np.ndarray]:
    """Uniform pieces, in order and disjoint, of a grid with the samples per period of
    :func:`_output_grid`: its pieces for the modes faster than the load over
    ``[0, t_fast)`` (each finer than the load's), then the load's samples from ``t_fast``,
    then the end point. Their concatenation is sorted: no merge."""
    parts = _output_parts(freqs_hz, zeta, f_load, duration)
    base, end, fast = parts[0], parts[1], parts[2:]
    t_fast = max((t for t, _ in _fast_modes(freqs_hz, zeta, f_load, duration)), default=0.0)
    return [*fast, base[np.searchsorted(base, t_fast) :], end]


def _sampled(record: _StationaryRecord, parts: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The times of :func:`_output_grid` and ``record`` there, each uniform piece at once."""
    time, index = _merge_parts(parts)
    values = np.concatenate([record.on_uniform(p) for p in parts], axis=1)
    return time, values if index is None else values[:, index]


def _stationary_setup(model, load, position, response_points, duration, **prep):
    """The set-up of a stationary walker's response: the prepared model (:func:`prepare`,
    ``prep`` its options), the walker's position, the record length (``duration``, by
    default :func:`steady_state_duration` of mode 1) and the mode shapes at the walker and
    at the response points ``(n_points, n_modes)``."""
    if response_points is None and position is not None:
        response_points = position
    s = prepare(model, load, response_points, [] if position is None else [position], **prep)
    xp = s.points[0] if position is None else float(position)
    if duration is None:
        duration = steady_state_duration(float(s.zeta[0]), float(s.basis.omega[0]))
    phi_p = shapes_at_points(s.basis, (xp,))[0]
    return s, xp, duration, phi_p, shapes_at_points(s.basis, s.points)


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
    rest (:class:`~footcheck.fe.closed_form.ModalHarmonicResponse`, the vectorised
    :class:`~footcheck.dynamics.sdof.ClosedFormResponse`, unit modal mass).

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
    s, xp, duration, phi_p, phi_r = _stationary_setup(
        model, load, position, response_points, duration,
        damping=damping, startup=startup, elements_per_span=elements_per_span,
        max_element_length=max_element_length, mass_matrix=mass_matrix, n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )  # fmt: skip
    amp, omg, phs = load.components(step_frequency)
    if startup == "ramp" and not 0 < ramp_time < duration:
        raise ValueError(f"ramp_time must lie in (0, duration = {duration} s), got {ramp_time}")
    acc = _StationaryRecord(s.basis.omega, s.zeta, phi_p, phi_r, amp, omg, phs, startup, ramp_time)

    f_load = float(omg.max()) / (2 * math.pi)
    time, grid = _sampled(acc, _output_parts(s.basis.frequencies, s.zeta, f_load, duration))
    return result_from_record(
        LoadCase.STATIONARY,
        s,
        time,
        acc,
        grid,
        integrator="closed-form",
        dt=1.0 / (SAMPLES_PER_PERIOD * f_load),
        startup=startup,
        step_frequency=float(step_frequency),
        load_position=xp,
    )


def stationary_peaks(
    model: BeamModel,
    load: WalkingLoad,
    step_frequencies: Sequence[float] | np.ndarray,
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
) -> np.ndarray:
    """Peak ``|a|`` (largest over the response points) of :func:`stationary_response` at
    each step frequency, all evaluated together: the worst-f_s search's response.

    The same set-up, closed form and peak refinement, sampled on one grid for the whole
    batch (:func:`_batch_pieces`: the rule of :func:`_output_grid` for the highest load
    frequency of the batch, without the load's samples where a faster mode's are finer),
    so that every record gets at least ``SAMPLES_PER_PERIOD`` samples per period of each
    component alive (the rule's bound, as on its own grid), and refined by
    :func:`~footcheck.fe.peaks.refine_own_rows`. A peak therefore differs from
    ``stationary_response(...).peak_acceleration`` only by the refinement's error
    (~1e-9 relative, :mod:`footcheck.dynamics.peaks`), never by more than that: every value
    is ``|a|`` at an actual time. ``startup="ramp"`` evaluates one
    :func:`stationary_response` per step frequency.
    """
    fs = np.asarray(step_frequencies, dtype=float).ravel()
    prep = dict(
        damping=damping, startup=startup, elements_per_span=elements_per_span,
        max_element_length=max_element_length, mass_matrix=mass_matrix, n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )  # fmt: skip
    if startup == "ramp" or fs.size == 0:
        kw = prep | dict(
            position=position, response_points=response_points, duration=duration,
            ramp_time=ramp_time,
        )  # fmt: skip
        return np.array([stationary_response(model, load, f, **kw).peak_acceleration for f in fs])
    s, xp, duration, phi_p, phi_r = _stationary_setup(
        model, load, position, response_points, duration, **prep
    )
    amp, _, phs = load.components(1.0)
    omg = np.array([load.components(float(f))[1] for f in fs])  # (F, J)
    terms = harmonic_terms(s.basis.omega, s.zeta, np.outer(phi_p, amp), omg, phs, phi_r)
    f_load = float(omg.max()) / (2 * math.pi)
    pieces = _batch_pieces(s.basis.frequencies, s.zeta, f_load, duration)
    time = np.concatenate(pieces)
    values = [
        terms.on_grid(float(p[0]), float(p[1] - p[0]), p.size) if p.size > 1 else terms.at(p)
        for p in pieces
        if p.size
    ]
    grid = np.concatenate(values, axis=-1)  # (F, P, n_t)
    n_points = len(s.points)
    rows = grid.reshape(fs.size * n_points, -1)

    def fun(t_rows: np.ndarray) -> np.ndarray:
        return terms.at(t_rows.reshape(fs.size, n_points, -1)).reshape(t_rows.shape)

    peaks, _ = refine_own_rows(fun, time, rows)
    return peaks.reshape(fs.size, n_points).max(axis=1)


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
    free_end_fade: bool = True,
    force_tolerance: float = FORCE_TOLERANCE,
    resolve_modes: bool = True,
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
    fundamental periods), so a crest right at the exit is bracketed. Where the walker
    enters or leaves at a free end (a cantilever tip) the force fades in or out over one
    step period (``free_end_fade``, :func:`footcheck.fe.walking_force.half_cosine_fade`):
    a sudden drop at a free tip excites every mode with an amplitude independent of its
    frequency, so without the fade the peak grows with the number of modes.

    Parameters
    ----------
    speed : float, optional
        Walking speed (m/s); default ``speed_table(step_frequency)``.
    speed_table : SpeedTable, optional
        Default :func:`footcheck.loads.walking.murray_table3` (paper, Table 3, linear
        interpolation with linear extrapolation).
    force_tolerance : float
        Relative bound of the force-interpolation error (see :func:`hold_time_step`).
    resolve_modes : bool
        Whether ``Omega_max`` includes the modes below the default cut-off (the record then
        samples each of them at least as finely as the load). False sets the step by the
        load harmonics alone: the integration stays exact for the interpolated force, but
        the peak is found on a grid that may sample the highest modes more coarsely; used
        only to rank step frequencies (:mod:`footcheck.solvers.fe_path`).

    Other parameters are as for :func:`stationary_response`.
    """
    v = walker_speed(step_frequency, speed, speed_table)
    s = prepare(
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
    if startup == "ramp" and not 0 < ramp_time < t_d:
        raise ValueError(f"ramp_time must lie in (0, t_d = {t_d} s), got {ramp_time}")
    h, n_cross, n_steps = _hold_grid(
        s, load, step_frequency, t_d, free_vibration_time, force_tolerance, resolve_modes
    )
    time = np.arange(n_steps + 1) * h
    grid, acc = _moving_record(
        s.basis, s.zeta, s.points, load, step_frequency, v, h, n_cross, time.size,
        startup, ramp_time, free_end_fade,
    )  # fmt: skip
    return result_from_record(
        LoadCase.MOVING,
        s,
        time,
        acc,
        grid,
        integrator="hermite-hold-exact",
        dt=h,
        startup=startup,
        step_frequency=float(step_frequency),
        speed=v,
        free_end_fade=free_end_fade and any(free_end_fades(s.basis, step_frequency, True)),
    )


def moving_peaks(
    model: BeamModel,
    load: WalkingLoad,
    step_frequencies: Sequence[float] | np.ndarray,
    *,
    speed: float | None = None,
    speed_table: SpeedTable | None = None,
    response_points: float | Sequence[float] | None = None,
    damping: float | Sequence[float] = 0.01,
    startup: str = "cutoff",
    ramp_time: float = DEFAULT_RAMP_TIME,
    free_vibration_time: float | None = None,
    free_end_fade: bool = True,
    force_tolerance: float = FORCE_TOLERANCE,
    resolve_modes: bool = True,
    elements_per_span: int | None = None,
    max_element_length: float | None = None,
    mass_matrix: str = "consistent",
    n_modes: int | None = None,
    cutoff_hz: float | None = None,
) -> np.ndarray:
    """Peak ``|a|`` (largest over the response points) of :func:`moving_response` at each
    step frequency, all integrated together: the worst-f_s search's response.

    Each step frequency keeps its own speed, time step, exit time and record length
    (:func:`_hold_grid`); the records lie side by side as the columns of one
    :class:`~footcheck.fe.hermite_hold.HermiteHold` (one oscillator per step frequency and
    mode, each with its own step), their modal loads evaluated in one pass
    (:func:`~footcheck.fe.walking_force.deck_modal_loads`) and their peaks refined
    together (:func:`~footcheck.fe.peaks.refine_own_rows` on each record's own samples, the
    candidates of :func:`~footcheck.dynamics.peaks.refine_peak`). Same samples, recurrence
    and refinement as :func:`moving_response`, so a peak differs from
    ``moving_response(...).peak_acceleration`` by round-off only. A batch whose records
    hold more than :data:`~footcheck.fe.hermite_hold.KEEP_SAMPLES` values runs one
    :func:`moving_response` per step frequency (the per-call overhead the batch saves is
    then small beside the work).
    """
    fs = np.asarray(step_frequencies, dtype=float).ravel()
    prep = dict(
        damping=damping, startup=startup, elements_per_span=elements_per_span,
        max_element_length=max_element_length, mass_matrix=mass_matrix, n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )  # fmt: skip
    if fs.size == 0:
        return np.zeros(0)
    s = prepare(model, load, response_points, [], **prep)
    v = np.array([walker_speed(float(f), speed, speed_table) for f in fs])
    t_d = np.array([crossing_time(model.total_length, x) for x in v])
    if startup == "ramp" and not np.all((0 < ramp_time) & (ramp_time < t_d)):
        raise ValueError(f"ramp_time must lie in (0, t_d = {t_d.min()} s), got {ramp_time}")
    steps = [
        _hold_grid(
            s, load, float(f), float(td), free_vibration_time, force_tolerance, resolve_modes
        )
        for f, td in zip(fs, t_d, strict=True)
    ]
    h = np.array([g[0] for g in steps])
    n_cross = np.array([g[1] for g in steps])
    n_t = np.array([g[2] + 1 for g in steps])
    n_m, n_f, n_last = s.basis.n_modes, fs.size, int(n_t.max())
    if n_f * n_last * n_m > KEEP_SAMPLES:
        kw = prep | dict(
            speed=speed, speed_table=speed_table, response_points=response_points,
            ramp_time=ramp_time, free_vibration_time=free_vibration_time,
            free_end_fade=free_end_fade, force_tolerance=force_tolerance,
            resolve_modes=resolve_modes,
        )  # fmt: skip
        return np.array([moving_response(model, load, f, **kw).peak_acceleration for f in fs])

    # the walker on the deck, every record's samples in one pass (t_k = k h as the record's)
    samples = np.arange(n_last)
    n_on = [
        int(np.searchsorted(samples[:n] * hj, td * (1 + 1e-12), side="right"))
        for n, hj, td in zip(n_t, h, t_d, strict=True)
    ]
    rec = np.repeat(np.arange(n_f), n_on)
    k = np.concatenate([samples[:n] for n in n_on])
    angle = 2.0 * math.pi * fs * h
    phasor = np.concatenate([grid_phasor(float(a), 0, n) for a, n in zip(angle, n_on, strict=True)])
    p_on, d_on = deck_modal_loads(
        s.basis, load, fs[rec], v[rec], k * h[rec], t_d[rec], startup, ramp_time, free_end_fade,
        phasor,
    )  # fmt: skip
    p = np.zeros((n_last, n_f * n_m))  # record j's oscillators: j n_m .. j n_m + n_m - 1
    d_minus = np.zeros_like(p)
    start = 0
    for j, n in enumerate(n_on):
        p[:n, j * n_m : (j + 1) * n_m] = p_on[start : start + n]
        d_minus[:n, j * n_m : (j + 1) * n_m] = d_on[start : start + n]
        start += n
    # the walker has left: the right-limit derivative at t_d and after is zero
    d_plus = np.where(samples[:, None] >= np.repeat(n_cross, n_m)[None, :], 0.0, d_minus)

    phi_r = shapes_at_points(s.basis, s.points)  # (n_points, n_modes)
    n_p = phi_r.shape[0]
    weights = np.kron(np.eye(n_f), phi_r)  # record j's points on record j's modes
    hold, grid = HermiteHold.run_blocks(
        np.tile(s.basis.omega, n_f),
        np.tile(s.zeta, n_f),
        np.repeat(h, n_m),
        n_last,
        lambda i: (p[i], d_plus[i], d_minus[i]),
        weights,
    )
    row_rec = np.repeat(np.arange(n_f), n_p)  # row j n_p + i: record j at point i
    row_cols = row_rec[:, None] * n_m + np.arange(n_m)
    row_phi = np.tile(phi_r, (n_f, 1))
    col_n_t = np.repeat(n_t, n_m)

    def acc(t_rows: np.ndarray) -> np.ndarray:
        q = hold.modal_acceleration_rows(t_rows, row_cols, col_n_t)  # (rows, T, n_modes)
        return np.einsum("rtm,rm->rt", q, row_phi)

    times = samples[None, :] * h[row_rec][:, None]
    peaks, _ = refine_own_rows(acc, times, grid, n_valid=n_t[row_rec])
    return peaks.reshape(n_f, n_p).max(axis=1)


def _hold_grid(
    s: _Setup,
    load: WalkingLoad,
    step_frequency: float,
    t_d: float,
    free_vibration_time: float | None,
    force_tolerance: float,
    resolve_modes: bool,
) -> tuple[float, int, int]:
    """``(h, n_cross, n_steps)`` of the moving walker's record (:func:`moving_response`)."""
    if free_vibration_time is None:
        free_vibration_time = FREE_VIBRATION_PERIODS * 2 * math.pi / float(s.basis.omega[0])
    _, omg, _ = load.components(step_frequency)
    w_modes = s.basis.omega[s.basis.omega <= 2 * math.pi * default_cutoff_hz(load)]
    if not resolve_modes:
        w_modes = w_modes[:0]
    omega_max = max(float(np.max(omg)), float(np.max(w_modes, initial=0.0)))
    n_cross = math.ceil(t_d / hold_time_step(omega_max, force_tolerance))
    h = t_d / n_cross
    return h, n_cross, n_cross + math.ceil(free_vibration_time / h)


def _moving_record(
    basis: ModalBasis,
    zeta: np.ndarray,
    points: tuple[float, ...],
    load: WalkingLoad,
    step_frequency: float,
    v: float,
    h: float,
    n_cross: int,
    n_t: int,
    startup: str,
    ramp_time: float,
    free_end_fade: bool,
) -> tuple[np.ndarray, Callable[[np.ndarray], np.ndarray]]:
    """Grid acceleration (n_points, n_t) at the response points and the exact ``t -> a``
    of the walker crossing, through the modes of ``basis`` (linear: modes add up)."""

    angle = 2.0 * math.pi * step_frequency * h

    def loads(k: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        run = k.size > 0 and int(k[-1]) - int(k[0]) + 1 == k.size  # a block: k[0], k[0] + 1, ...
        p, d_minus = walker_modal_loads(
            basis,
            load,
            step_frequency,
            v,
            k * h,
            startup,
            ramp_time,
            with_derivative=True,
            free_end_fade=free_end_fade,
            phasor=grid_phasor(angle, int(k[0]), k.size) if run else None,
        )
        # the walker has left: the right-limit derivative at t_d and after is zero
        d_plus = np.where((k >= n_cross)[:, None], 0.0, d_minus)
        return p, d_plus, d_minus

    phi_r = shapes_at_points(basis, points)
    hold, grid = HermiteHold.run_blocks(basis.omega, zeta, h, n_t, loads, phi_r)

    def acc(t: np.ndarray) -> np.ndarray:
        return phi_r @ hold.modal_acceleration(t).T

    return grid, acc


def with_more_modes(
    base: MdfResult,
    model: BeamModel,
    load: WalkingLoad,
    *,
    cutoff_hz: float,
    **options,
) -> MdfResult:
    """``ANALYSES[base.case]`` on the mesh of ``base`` with the modes up to ``cutoff_hz``.

    For the moving walker the modes of ``base`` are not integrated again: when the wider
    mode set begins with them and keeps the record's time step, the response of the added
    modes alone (:func:`_moving_record`) is added to ``base``'s record and its exact
    acceleration (modal superposition is linear), and the peak refined on the sum; the
    same result as the whole analysis to round-off (``base`` itself when the cut-off adds
    no mode). Otherwise, and for the stationary walker, the whole analysis is run.
    ``options`` are those of ``base``'s analysis.
    """
    kw = options | {"cutoff_hz": cutoff_hz, "elements_per_span": base.elements_per_span}
    kw.pop("max_element_length", None)
    if base.case != LoadCase.MOVING or base.record is None or base.speed is None:
        return ANALYSES[base.case](model, load, base.step_frequency, **kw)
    s = prepare(
        model,
        load,
        base.response_points,
        [],
        damping=options.get("damping", 0.01),
        startup=options.get("startup", "cutoff"),
        elements_per_span=base.elements_per_span,
        max_element_length=None,
        mass_matrix=options.get("mass_matrix", "consistent"),
        n_modes=None,
        cutoff_hz=cutoff_hz,
    )
    n = base.n_modes
    t_d = crossing_time(model.total_length, base.speed)
    h, n_cross, n_steps = _hold_grid(
        s,
        load,
        base.step_frequency,
        t_d,
        options.get("free_vibration_time"),
        options.get("force_tolerance", FORCE_TOLERANCE),
        options.get("resolve_modes", True),
    )
    same = (
        s.basis.n_modes >= n
        and np.allclose(s.basis.frequencies[:n], base.frequencies, rtol=1e-12, atol=0.0)
        and np.array_equal(s.zeta[:n], base.damping)
        and h == base.dt
        and n_steps + 1 == base.time.size
    )
    if not same:
        return ANALYSES[base.case](model, load, base.step_frequency, **kw)
    if s.basis.n_modes == n:  # no mode added: the whole analysis would be base's own
        return base
    extra = ModalBasis(s.system, s.basis.omega[n:], s.basis.shapes[:, n:])
    grid_x, acc_x = _moving_record(
        extra, s.zeta[n:], s.points, load, base.step_frequency, base.speed, h, n_cross,
        base.time.size, base.startup, options.get("ramp_time", DEFAULT_RAMP_TIME),
        options.get("free_end_fade", True),
    )  # fmt: skip
    record = base.record

    def acc(t: np.ndarray) -> np.ndarray:
        return record(t) + acc_x(t)

    return result_from_record(
        LoadCase.MOVING,
        s,
        base.time,
        acc,
        base.acceleration + grid_x,
        integrator=base.integrator,
        dt=h,
        startup=base.startup,
        step_frequency=base.step_frequency,
        speed=base.speed,
        free_end_fade=base.free_end_fade,
    )


def screen_modes(
    model: BeamModel,
    load: WalkingLoad,
    case: str,
    *,
    response_points: float | Sequence[float] | None = None,
    position: float | None = None,
    damping: float | Sequence[float] = 0.01,
    startup: str = "cutoff",
    elements_per_span: int | None = None,
    max_element_length: float | None = None,
    mass_matrix: str = "consistent",
    n_modes: int | None = None,
    cutoff_hz: float | None = None,
    **_: object,
) -> list[tuple[float, float, tuple[float, ...]]]:
    """``(f_n Hz, zeta_n, weights_n)`` of the modes :data:`ANALYSES` ``[case]`` would use, for
    the step-frequency screen (:func:`footcheck.loads.step_frequency.steady_state_screen`).

    The weights are the accelerations at the response points ``x_r`` per unit modal force
    through mode ``n``: ``phi_n(x_r) phi_n(x_p)`` for a walker at ``x_p`` (stationary),
    ``|phi_n(x_r)| max_x |phi_n(x)|`` for a walker crossing (moving; screen not coherent).
    Same set-up (:func:`fe_modes`) as the responses; other keywords of the responses are ignored.
    """
    if case == LoadCase.STATIONARY and response_points is None and position is not None:
        response_points = position
    s = prepare(
        model,
        load,
        response_points,
        [] if position is None or case != "stationary" else [position],
        damping=damping,
        startup=startup,
        elements_per_span=elements_per_span,
        max_element_length=max_element_length,
        mass_matrix=mass_matrix,
        n_modes=n_modes,
        cutoff_hz=cutoff_hz,
    )
    phi_r = shapes_at_points(s.basis, s.points)  # (n_points, n_modes), shared with responses
    if case == LoadCase.STATIONARY:
        xp = s.points[0] if position is None else float(position)
        # signed: the screen adds them coherently
        weights = phi_r * shapes_at_points(s.basis, (xp,))[0]
    else:
        reach = np.abs(s.basis.full_shapes[0::2]).max(axis=0)  # deflection DOFs at the nodes
        weights = np.abs(phi_r) * reach
    return [
        (float(f), float(z), tuple(float(x) for x in w))
        for f, z, w in zip(s.basis.frequencies, s.zeta, weights.T, strict=True)
    ]


ANALYSES: dict[str, Callable[..., MdfResult]] = {
    LoadCase.STATIONARY: stationary_response,
    LoadCase.MOVING: moving_response,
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
