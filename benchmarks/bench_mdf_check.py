"""Time of footcheck's whole MDF check (stationary walker, worst-f_s search included) per bridge.

The footcheck side of section 5 of bench_check.py (``MdfSolver().solve(problem,
"stationary")`` on configs/paper/span-*.yaml), with the FE caches cleared before every run
as there, reported as best-of-N wall and CPU time with the number of modal responses
evaluated (search, mesh loop, truncation check; ``+n`` more step frequencies evaluated in
batches, :func:`footcheck.fe.response.moving_peaks`) and the load average.

    python benchmarks/bench_mdf_check.py [repeat] [--case moving] [configs ...]

Before/after (``--against TREE``, e.g. a worktree of main): the same timing in child
processes with ``footcheck`` imported from ``TREE`` (before) and from this tree (after),
alternated ``--rounds`` times (default 3) so that a change of machine load hits both;
per bridge the best CPU time of each and their ratio, with the load average::

    python benchmarks/bench_mdf_check.py 10 --case moving --against /work/main
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import bench_check  # noqa: E402  (its problem loader and cache clearing)


def counted_responses(case: str):
    """Wrap the FE analyses so that each modal response run is counted (and the step
    frequencies of each batch of moving responses, where the tree has them)."""
    import footcheck.fe.response as response
    import footcheck.solvers.fe_path as fe_path

    counts = {"n": 0, "batched": 0}
    for key, fun in list(response.ANALYSES.items()):

        def wrapper(*args, _fun=fun, **kw):
            counts["n"] += 1
            return _fun(*args, **kw)

        response.ANALYSES[key] = wrapper
    batch = getattr(fe_path, "moving_peaks", None)
    if batch is not None:

        def batched(model, load, fs, **kw):
            counts["batched"] += len(fs)
            return batch(model, load, fs, **kw)

        fe_path.moving_peaks = batched
    return counts


def timings(paths: list[str], case: str, repeat: int) -> list[dict]:
    """Best-of-``repeat`` wall and CPU time (s) of the MDF check per bridge, with the
    responses counted and the result."""
    from footcheck.solvers.mdf import MdfSolver

    solver = MdfSolver()
    counts = counted_responses(case)
    rows = []
    for path, problem in bench_check.problems(paths):
        walls, cpus = [], []
        for _ in range(repeat):
            bench_check.clear_caches()
            counts["n"] = counts["batched"] = 0
            t0, c0 = time.perf_counter(), time.process_time()
            r = solver.solve(problem, case)
            walls.append(time.perf_counter() - t0)
            cpus.append(time.process_time() - c0)
        rows.append(
            dict(
                bridge=Path(path).stem, wall=min(walls), cpu=min(cpus), responses=counts["n"],
                batched=counts["batched"], peak=r.peak_acceleration, fs=r.step_frequency_hz,
            )
        )  # fmt: skip
    return rows


def against(tree: str, paths: list[str], case: str, repeat: int, rounds: int) -> None:
    """Before (``footcheck`` from ``tree``) and after (this tree), alternated in children."""
    here = str(ROOT)
    best: dict[str, dict[str, dict]] = {"before": {}, "after": {}}
    print(f"MDF check ({case}), before = {tree}, after = {here}")
    print(f"best of {repeat} x {rounds} rounds; load average {os.getloadavg()}")
    for _ in range(rounds):
        for side, root in (("before", tree), ("after", here)):
            env = os.environ | {"PYTHONPATH": root}
            cmd = [sys.executable, __file__, str(repeat), "--case", case, "--json", *paths]
            out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
            for row in json.loads(out.stdout):
                old = best[side].get(row["bridge"])
                if old is None or row["cpu"] < old["cpu"]:
                    best[side][row["bridge"]] = row
    head = ("bridge", "before ms", "after ms", "ratio", "responses", "peak change", "f_s change")
    widths = (12, 10, 9, 6, 11, 12, 11)
    print("  " + " ".join(f"{h:>{w}}" for h, w in zip(head, widths, strict=True)))
    for name, b in best["before"].items():
        a = best["after"][name]
        count = f"{b['responses']}->{a['responses']}+{a['batched']}"
        print(
            f"  {name:>12} {1e3 * b['cpu']:10.2f} {1e3 * a['cpu']:9.2f} "
            f"{b['cpu'] / a['cpu']:6.2f} {count:>11} {a['peak'] / b['peak'] - 1:12.1e} "
            f"{a['fs'] - b['fs']:11.1e}"
        )
    print(f"  (CPU time; load average after: {os.getloadavg()})")


def main(argv: list[str]) -> None:
    repeat, case, paths, tree, rounds, as_json = 20, "stationary", [], None, 3, False
    it = iter(argv)
    for a in it:
        if a == "--case":
            case = next(it)
        elif a == "--against":
            tree = next(it)
        elif a == "--rounds":
            rounds = int(next(it))
        elif a == "--json":
            as_json = True
        elif a.isdigit():
            repeat = int(a)
        else:
            paths.append(a)
    paths = paths or sorted(str(p) for p in (ROOT / "configs" / "paper").glob("span-*.yaml"))
    if tree is not None:
        against(tree, paths, case, repeat, rounds)
        return
    rows = timings(paths, case, repeat)
    if as_json:
        print(json.dumps(rows))
        return
    print(f"MDF check ({case}), best of {repeat}; load average {os.getloadavg()}")
    head = ("bridge", "wall ms", "CPU ms", "responses", "peak", "f_s Hz")
    print("  " + " ".join(f"{h:>{w}}" for h, w in zip(head, (12, 8, 8, 9, 10, 9), strict=True)))
    for row in rows:
        count = f"{row['responses']}+{row['batched']}"
        print(
            f"  {row['bridge']:>12} {1e3 * row['wall']:8.2f} {1e3 * row['cpu']:8.2f} "
            f"{count:>9} {row['peak']:10.6f} {row['fs']:9.5f}"
        )
    print(f"  load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main(sys.argv[1:])
