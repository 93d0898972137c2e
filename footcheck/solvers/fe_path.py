"""The finite-element path shared by ``mdf`` and by ``gsdf`` on layouts other than a simple span.

Step-frequency choice on the search mesh, then the converged FE modal response
(:func:`footcheck.fe.response.mdf_response`) with the resolved stations, damping rule,
cut-off and stationary duration of the problem; the result converted to a
:class:`~footcheck.solvers.base.MethodResult` that states what was used.
"""

from __future__ import annotations

import math

import numpy as np

from footcheck.capabilities import LoadCase
from footcheck.errors import ModelError, check_samples
from footcheck.fe.hermite_hold import FORCE_TOLERANCE
from footcheck.fe.newmark import newmark_response
from footcheck.fe.response import (
    ANALYSES,
    ConvergenceError,
    MdfResult,
    converge_mesh,
    moving_peaks,
    screen_modes,
    stationary_peaks,
    with_more_modes,
)
from footcheck.loads.step_frequency import governing_harmonic, maximise_over_range
from footcheck.loads.walking import crossing_time
from footcheck.problem import Problem
from footcheck.solvers.base import (
    MODES_TRUNCATED,
    MethodResult,
    ReportWarning,
    startup_warnings,
    step_frequency_warnings,
)

#: Cut-off multiple of the truncation check: the peak is recomputed with the modes up to
#: this multiple of the cut-off; a change above TRUNCATION_TOLERANCE is warned.
TRUNCATION_CHECK_FACTOR = 2.0
TRUNCATION_TOLERANCE = 0.01

#: Force tolerance of the moving-walker responses that *rank* step frequencies in the
#: search, as a share of the mesh tolerance (``analysis.mdf.tolerance``); never below the
#: integrator's default :data:`~footcheck.fe.hermite_hold.FORCE_TOLERANCE`. A response
#: whose force errs by at most ``tau`` (relative) errs by about as much, so the f_s chosen
#: on them loses at most ``2 tau`` = 0.6 x the mesh tolerance of the true worst peak; the
#: peak reported is recomputed at the chosen f_s at full accuracy (:func:`fe_solve`).
RANKING_SHARE = 0.3
#: Largest ranking force tolerance whatever the mesh tolerance: ``Omega h = (384 tau)^(1/4)``
#: = 0.79 rad, 8 samples per period of the highest load harmonic, so the record still
#: brackets every crest for the peak refinement.
RANKING_MAX_FORCE_TOLERANCE = 1e-3


def fe_options(problem: Problem, load_case: LoadCase) -> dict:
    """Keyword options of :func:`footcheck.fe.response.mdf_response`, all resolved."""
    o, st = problem.options, problem.design.stations
    kw = dict(
        response_points=st.response_points,
        damping=problem.damping,
        startup=o.mdf.startup,
        ramp_time=o.mdf.ramp_time,
        mass_matrix=o.mdf.mass_matrix,
        cutoff_hz=problem.cutoff_hz,
    )
    if load_case == LoadCase.STATIONARY:
        kw["position"] = st.position
        kw["duration"] = problem.stationary_duration
    else:
        kw["speed_table"] = problem.speeds
    return kw


def ranking_options(load_case: LoadCase, mesh_tolerance: float) -> dict:
    """Extra options of the responses that rank step frequencies in the worst-f_s search.

    Moving walker: force tolerance :data:`RANKING_SHARE` x ``mesh_tolerance`` (at least
    :data:`~footcheck.fe.hermite_hold.FORCE_TOLERANCE`, at most
    :data:`RANKING_MAX_FORCE_TOLERANCE`) and the time step set by the load
    harmonics alone (``resolve_modes=False``), about half the samples of the full response.
    Stationary walker: none (the closed form is exact and cheap).
    """
    if load_case != LoadCase.MOVING:
        return {}
    return {
        "force_tolerance": min(
            RANKING_MAX_FORCE_TOLERANCE, max(FORCE_TOLERANCE, RANKING_SHARE * mesh_tolerance)
        ),
        "resolve_modes": False,
    }


def _samples_estimate(problem: Problem, load_case: LoadCase) -> float:
    """Rough size of one FE time history (40 samples per period of the fastest component)."""
    load, f1 = problem.load, problem.design.first_mode.frequency_hz
    if load_case == LoadCase.STATIONARY:
        duration = problem.stationary_duration
    else:
        lo = load.step_range[0]
        duration = crossing_time(problem.bridge.beam.total_length, max(problem.speeds(lo), 1e-3))
    f_fast = max(f1, max(h.order for h in load.harmonics) * load.step_range[1])
    return 40.0 * f_fast * duration


def to_method_result(
    name: str,
    load_case: LoadCase,
    r: MdfResult,
    problem: Problem,
    assumptions: tuple[str, ...],
    extra: dict,
    warnings: tuple[ReportWarning, ...],
) -> MethodResult:
    keep = problem.options.keep_history
    k = list(r.response_points).index(r.peak_point)
    choice = problem.step_frequencies[name]
    f1 = float(r.frequencies[0])
    details = {
        "integrator": r.integrator,
        "time_step_s": r.dt,
        "startup": r.startup,
        "elements": r.n_elements,
        "elements_per_span": r.elements_per_span,
        "modes": r.n_modes,
        "mode_frequencies_hz": [float(f) for f in r.frequencies],
        "mode_damping": [float(z) for z in r.damping],
        "cutoff_frequency_hz": problem.cutoff_hz,
        "response_points_m": list(r.response_points),
        "peaks_m_s2": [float(p) for p in r.peaks],
        "peak_point_m": r.peak_point,
        "convergence": [list(c) for c in r.convergence],
        "step_frequency_rule": choice.rule,
        "mass_matrix": problem.options.mdf.mass_matrix,
        "mesh_tolerance": problem.options.mdf.tolerance,
    } | extra
    if r.startup == "ramp":
        details["ramp_time_s"] = problem.options.mdf.ramp_time
    if r.speed is not None:
        details |= {
            "walking_speed_m_s": r.speed,
            "crossing_time_s": crossing_time(problem.bridge.beam.total_length, r.speed),
            "free_end_fade": r.free_end_fade,
        }
    if r.load_position is not None:
        details["load_position_m"] = r.load_position
    if load_case == LoadCase.STATIONARY:
        details["load_duration_s"] = float(r.time[-1])
    return MethodResult(
        method=name,
        load_case=load_case,
        natural_frequency_hz=f1,
        step_frequency_hz=r.step_frequency,
        harmonic=governing_harmonic(f1, r.step_frequency, problem.load),
        peak_acceleration=r.peak_acceleration,
        time_of_peak=r.time_of_peak,
        time=r.time if keep else None,
        acceleration=r.acceleration[k] if keep else None,
        details=details,
        assumptions=assumptions + ((choice.note,) if choice.note else ()),
        damping=float(r.damping[0]),
        response_point=r.peak_point,
        step_frequency_rule=choice.rule,
        warnings=warnings,
    )


def fe_solve(
    problem: Problem,
    load_case: LoadCase,
    *,
    name: str,
    n_modes: int | None = None,
    assumptions: tuple[str, ...] = (),
) -> MethodResult:
    """Step-frequency choice on the search mesh, then the converged FE modal response.

    ``n_modes=1`` gives the generalised SDF model of the FE first mode.
    """
    beam, o = problem.bridge.beam, problem.options
    f1 = problem.design.first_mode.frequency_hz
    kw = fe_options(problem, load_case)
    check_samples(_samples_estimate(problem, load_case), "bridge")
    if n_modes is not None:
        kw = kw | {"n_modes": n_modes, "cutoff_hz": None}
    fun = ANALYSES[load_case]
    choice = problem.step_frequencies[name]

    rank_kw = kw | ranking_options(load_case, o.mdf.tolerance)
    # responses of the search, by (f_s, elements per span): where the ranking options are
    # the full ones (stationary walker), the mesh loop reuses the one at the chosen f_s
    searched: dict[tuple[float, int], MdfResult] = {}

    def peak(fs: float) -> float:
        r = fun(beam, problem.load, fs, elements_per_span=o.mdf.search_elements, **rank_kw)
        if rank_kw == kw:
            searched[(float(fs), o.mdf.search_elements)] = r
        return r.peak_acceleration

    def peaks(fs: np.ndarray) -> np.ndarray:
        # the candidates and Brent's opening steps in one call
        if load_case == LoadCase.STATIONARY:
            return stationary_peaks(
                beam, problem.load, fs, elements_per_span=o.mdf.search_elements, **kw
            )
        return moving_peaks(
            beam, problem.load, fs, elements_per_span=o.mdf.search_elements, **rank_kw
        )

    if choice.value is None:
        fs = maximise_over_range(
            peak,
            f1,
            problem.load,
            modes=screen_modes(
                beam, problem.load, load_case, elements_per_span=o.mdf.search_elements, **kw
            ),
            coherent=load_case == LoadCase.STATIONARY,
            prefetch=peaks,
        )[0]
    else:
        fs = choice.value

    def analysis(n: int) -> MdfResult:
        # the same call as mdf_response's loop, unless the search already made it
        hit = searched.get((float(fs), n))
        return hit if hit is not None else fun(beam, problem.load, fs, elements_per_span=n, **kw)

    def converged() -> MdfResult:
        try:
            return converge_mesh(
                analysis,
                start=o.mdf.start_elements,
                tol=o.mdf.tolerance,
                max_elements_per_span=o.mdf.max_elements,
            )
        except ConvergenceError as exc:
            raise ModelError(
                f"{exc}; raise analysis.mdf.max_elements or the tolerance", "analysis.mdf"
            ) from None

    r = converged()
    extra: dict = {"search_elements_per_span": o.mdf.search_elements}
    if o.mdf.cross_check == "newmark":
        nm = newmark_response(
            beam,
            problem.load,
            fs,
            case=load_case,
            dt=o.mdf.cross_check_time_step,
            elements_per_span=r.elements_per_span,
            **kw,
        )
        extra |= {
            "newmark_peak_m_s2": nm.peak_acceleration,
            "newmark_time_step_s": nm.dt,
            "newmark_difference": nm.peak_acceleration / r.peak_acceleration - 1.0,
        }
    warnings = step_frequency_warnings(fs, problem.load, name, load_case)
    k = list(r.response_points).index(r.peak_point)
    if load_case == LoadCase.STATIONARY:
        warnings += startup_warnings(
            r.time,
            r.acceleration[k],
            r.peak_acceleration,
            r.time_of_peak,
            name,
            load_case,
            2.0 / fs,
            o.mdf.startup,
        )
    if n_modes is None and o.mdf.startup != "none":
        wider = with_more_modes(  # same mesh as the converged result, more modes
            r,
            beam,
            problem.load,
            **(kw | {"cutoff_hz": TRUNCATION_CHECK_FACTOR * problem.cutoff_hz}),
        )
        diff = wider.peak_acceleration - r.peak_acceleration
        change = (
            diff / r.peak_acceleration
            if r.peak_acceleration > 0
            else (0.0 if diff == 0 else math.inf)
        )
        extra["truncation_check"] = {
            "cutoff_hz": TRUNCATION_CHECK_FACTOR * problem.cutoff_hz,
            "peak_m_s2": wider.peak_acceleration,
            "change": change,
        }
        if abs(change) > TRUNCATION_TOLERANCE:
            warnings += (
                ReportWarning(
                    MODES_TRUNCATED,
                    f"modes above the cut-off {problem.cutoff_hz:.3g} Hz change the peak by "
                    f"{change:+.1%} (modes up to {TRUNCATION_CHECK_FACTOR * problem.cutoff_hz:.3g}"
                    " Hz); raise analysis.mdf.cutoff_frequency",
                    name,
                    load_case,
                ),
            )
    st = problem.design.stations
    where = (
        f"walker at {st.position:g} m ({st.chosen}); "
        if load_case == LoadCase.STATIONARY
        else "walker crosses the whole bridge; "
    )
    where += f"response at {', '.join(f'{x:g}' for x in st.response_points)} m"
    return to_method_result(name, load_case, r, problem, assumptions + (where,), extra, warnings)
