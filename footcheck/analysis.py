"""Run the requested methods on a problem and check the results: the core's one entry point."""

from __future__ import annotations

from footcheck.criteria.check import check
from footcheck.problem import Problem
from footcheck.report import BridgeReport, Skipped
from footcheck.solvers.registry import get_solver


def load_inputs(problem: Problem) -> dict:
    """The load model as used, with its sources, for the report."""
    load, speeds = problem.load, problem.speeds
    return {
        "pedestrian_weight_n": load.weight,
        "harmonics": [
            {"order": h.order, "dlf": h.dlf, "phase_rad": h.phase} for h in load.harmonics
        ],
        "step_frequency_range_hz": list(load.step_range),
        "load_source": load.source,
        "speed_table": {
            "step_frequency_hz": list(speeds.step_frequency),
            "speed_m_s": list(speeds.speed),
            "outside": speeds.outside,
        },
        "speed_source": speeds.source,
        "damping": problem.bridge.damping,
    }


def analyse(problem: Problem, file: str = "") -> BridgeReport:
    """Every method x load case of ``problem``, then every criterion against the governing peak.

    The value checked is the largest peak acceleration over all results (the governing
    method and load case are recorded beside each check). A method that cannot treat a
    load case (Allen-Murray: stationary only) is listed in ``skipped`` with the reason.
    """
    results, skipped = [], []
    for name in problem.methods:
        solver = get_solver(name)
        cases = [c for c in problem.load_cases if c in solver.load_cases]
        for case in problem.load_cases:
            if case not in cases:
                skipped.append(
                    Skipped(
                        name,
                        case,
                        f"{solver.title} treats only the "
                        f"{' and '.join(solver.load_cases)} load case",
                    )
                )
        results.extend(solver.solve(problem, case) for case in cases)
    if not results:  # the spec refuses such a combination
        raise ValueError("no method treats the requested load cases")
    f1 = next(
        (r.natural_frequency_hz for r in results if r.method in ("mdf", "gsdf")),
        results[0].natural_frequency_hz,
    )
    gov = max(results, key=lambda r: r.peak_acceleration)
    checks = [
        check(crit, gov.peak_acceleration, f1, f"{gov.method}/{gov.load_case}")
        for crit in problem.criteria
    ]
    return BridgeReport(
        inputs=load_inputs(problem),
        file=file,
        name=problem.name,
        natural_frequency_hz=f1,
        results=tuple(results),
        checks=tuple(checks),
        skipped=tuple(skipped),
        options=problem.options,
    )
