"""Run the requested methods on a problem and check the results: the core's one entry point."""

from __future__ import annotations

from footcheck.criteria.check import check
from footcheck.problem import Problem
from footcheck.report import BridgeReport, Skipped
from footcheck.solvers.registry import get_solver


def analyse(problem: Problem, file: str = "") -> BridgeReport:
    """Every method x load case of ``problem``, then every criterion against the governing peak.

    The value checked is the largest peak acceleration over all results (the governing
    method and load case are recorded beside each check). A method that cannot treat a
    load case (Allen-Murray: stationary only) is listed in ``skipped`` with the reason.
    """
    results, skipped = [], []
    for name in problem.methods:
        solver = get_solver(name)
        for case in problem.load_cases:
            if case not in solver.load_cases:
                skipped.append(Skipped(name, case, f"{solver.title} treats only "
                                       f"{', '.join(solver.load_cases)} load cases"))
                continue
            results.append(solver.solve(problem, case))
        if not any(r.method == name for r in results) and "stationary" in solver.load_cases:
            # e.g. Allen-Murray asked for with only the moving case: give its own case
            results.append(solver.solve(problem, "stationary"))
            skipped = [s for s in skipped if s.method != name]
    f1 = next((r.natural_frequency_hz for r in results if r.method in ("mdf", "gsdf")),
              results[0].natural_frequency_hz)
    checks = []
    if results:
        gov = max(results, key=lambda r: r.peak_acceleration)
        for crit in problem.criteria:
            checks.append(check(crit, gov.peak_acceleration, f1, f"{gov.method}/{gov.load_case}"))
    return BridgeReport(file=file, name=problem.name, natural_frequency_hz=f1,
                        results=tuple(results), checks=tuple(checks), skipped=tuple(skipped),
                        options=problem.options)
