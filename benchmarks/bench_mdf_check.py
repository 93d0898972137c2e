"""Time of footcheck's whole MDF check (stationary walker, worst-f_s search included) per bridge.

The footcheck side of section 5 of bench_check.py (``MdfSolver().solve(problem,
"stationary")`` on configs/paper/span-*.yaml), with the FE caches cleared before every run
as there, reported as best-of-N wall and CPU time with the number of modal responses
evaluated (search, mesh loop, truncation check) and the load average.

    python benchmarks/bench_mdf_check.py [repeat] [--case moving] [configs ...]
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import bench_check  # noqa: E402  (its problem loader and cache clearing)


def counted_responses(case: str):
    """Wrap the FE analyses so that each modal response run is counted."""
    import footcheck.fe.response as response

    counts = {"n": 0}
    for key, fun in list(response.ANALYSES.items()):

        def wrapper(*args, _fun=fun, **kw):
            counts["n"] += 1
            return _fun(*args, **kw)

        response.ANALYSES[key] = wrapper
    return counts


def main(argv: list[str]) -> None:
    repeat, case, paths = 20, "stationary", []
    it = iter(argv)
    for a in it:
        if a == "--case":
            case = next(it)
        elif a.isdigit():
            repeat = int(a)
        else:
            paths.append(a)
    paths = paths or sorted(str(p) for p in (ROOT / "configs" / "paper").glob("span-*.yaml"))
    from footcheck.solvers.mdf import MdfSolver

    solver = MdfSolver()
    items = bench_check.problems(paths)
    counts = counted_responses(case)
    print(f"MDF check ({case}), best of {repeat}; load average {os.getloadavg()}")
    head = ("bridge", "wall ms", "CPU ms", "responses", "peak", "f_s Hz")
    print("  " + " ".join(f"{h:>{w}}" for h, w in zip(head, (12, 8, 8, 9, 10, 9), strict=True)))
    for path, problem in items:
        walls, cpus = [], []
        for _ in range(repeat):
            bench_check.clear_caches()
            counts["n"] = 0
            t0, c0 = time.perf_counter(), time.process_time()
            r = solver.solve(problem, case)
            walls.append(time.perf_counter() - t0)
            cpus.append(time.process_time() - c0)
        print(
            f"  {Path(path).stem:>12} {1e3 * min(walls):8.2f} {1e3 * min(cpus):8.2f} "
            f"{counts['n']:9d} {r.peak_acceleration:10.6f} {r.step_frequency_hz:9.5f}"
        )
    print(f"  load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main(sys.argv[1:])
