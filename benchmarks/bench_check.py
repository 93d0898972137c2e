"""Time whole footcheck checks: start-up, the paper batch, span count, spectrum, OpenSeesPy.

Run: ``python benchmarks/bench_check.py [--quick] [--no-opensees] [--wide]``. Every time is
the best of ``REPEAT`` runs (``--quick``: 2); whole-process times are wall and CPU (user + system)
of the child process (``os.wait4``), with its peak memory. The machine load (``uptime``)
is printed first and last: on a shared machine wall times are only comparable within one
run, so every comparison is printed as a ratio against its reference measured in the same
run, and against the target of issue 12.

Sections
--------
1. start-up: ``footcheck --version`` (imports only the CLI).
2. paper batch: ``footcheck analyse configs/paper/*.yaml`` (5 bridges x 4 methods x 2 load
   cases) as a process, and in-process; reference in-process: the same analysis with the
   worst-step-frequency search evaluating the whole 61-point grid (no steady-state screen).
   One bridge (30 m) as a process.
3. span count: ``benchmarks/configs/spans-{1,12}x40m.yaml`` (mdf, both load cases) as
   processes and in-process; reference in-process: the 12 spans with the worst-f_s search
   ranking on full-accuracy responses (no reduced-accuracy moving-walker ranking).
4. spectrum: the default spectrum (engine in-process on its default thread count and on
   two threads, and in a child process with the heap setting of ``footcheck spectrum``;
   the text format in-process, the command as a process with csv and with text output)
   and ``--f-step 0.001`` (command).
5. OpenSeesPy (optional: ``pip install openseespy``; on Debian it needs the system
   ``libblas3`` and ``liblapack3``): per paper bridge, footcheck's whole MDF check of the
   stationary walker (V1), step-frequency search and mesh convergence included, against
   one OpenSees time history at the step frequency footcheck found: the same converged
   mesh (``elasticBeamColumn``, consistent mass), average-acceleration Newmark, modal
   damping on the modes footcheck keeps and the walker's load projected on them
   (``f -> M Phi_k Phi_k^T f``, as footcheck's own Newmark cross-check), so both solve the
   same problem. The OpenSees step is halved from T_1/10 until its peak is within 0.5 %
   of footcheck's; that run is timed.
"""

from __future__ import annotations

import glob
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PAPER = sorted(glob.glob(str(ROOT / "configs" / "paper" / "*.yaml")))
SPANS = {n: str(ROOT / "benchmarks" / "configs" / f"spans-{n}x40m.yaml") for n in (1, 12)}
REPEAT = 5
AGREE = 5e-3  # OpenSees vs footcheck peak

#: issue 12, "Done when" (idle 2-core machine)
TARGETS = {
    "batch": 1.0,  # s wall, footcheck analyse configs/paper/*.yaml
    "one": 0.5,  # s wall, one bridge incl. start-up
    "12 spans": 2.0,  # s wall
    "spectrum": 1.0,  # s wall, default spectrum command
    "spectrum engine": 0.5,  # s
    "fine spectrum": 5.0,  # s wall, --f-step 0.001
    "fine spectrum MiB": 300.0,
    "opensees ratio": 20.0,  # OpenSees time / footcheck whole check
}


def load_line() -> str:
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    except OSError:
        return "load average: {:.2f}, {:.2f}, {:.2f}".format(*os.getloadavg())


#: Runs the command from a small, freshly started interpreter and prints its wall time,
#: CPU time, peak RSS and exit code: a child forked straight from this (large) benchmark
#: process would count this process's pages, shared at the fork, in its ru_maxrss.
LAUNCHER = """
import os, subprocess, sys, time
t0 = time.perf_counter()
p = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
err = p.stderr.read()
_, status, ru = os.wait4(p.pid, 0)
wall = time.perf_counter() - t0
rc = os.waitstatus_to_exitcode(status)
sys.stderr.write(err.decode(errors="replace"))
print(wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024.0, rc)
"""


def child(args: list[str]) -> tuple[float, float, float, int]:
    """(wall s, CPU s, peak MiB, exit code) of one footcheck process."""
    exe = Path(sys.executable).with_name("footcheck")
    cmd = [str(exe), *args] if exe.exists() else [sys.executable, "-m", "footcheck", *args]
    out = subprocess.run([sys.executable, "-c", LAUNCHER, *cmd], capture_output=True, text=True)
    wall, cpu, mib, rc = out.stdout.split()
    if int(rc) not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)} exited {rc}: {out.stderr}")
    return float(wall), float(cpu), float(mib), int(rc)


def best_child(args: list[str], repeat: int) -> tuple[float, float, float]:
    runs = [child(args) for _ in range(repeat)]
    return min(r[0] for r in runs), min(r[1] for r in runs), max(r[2] for r in runs)


def best_in_process(fun, repeat: int) -> tuple[float, float, object]:
    """(best wall s, best CPU s, last result) of ``fun()`` with footcheck's caches cleared."""
    walls, cpus, out = [], [], None
    for _ in range(repeat):
        clear_caches()
        t0, c0 = time.perf_counter(), time.process_time()
        out = fun()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return min(walls), min(cpus), out


def clear_caches() -> None:
    from footcheck.fe.response import fe_modes, fe_system

    fe_modes.cache_clear()
    fe_system.cache_clear()


def verdict(value: float, target: float, below: bool = True) -> str:
    ok = value < target if below else value >= target
    return f"target {'<' if below else '>='} {target:g}: {'met' if ok else 'NOT met'}"


def row(label: str, wall: float, cpu: float | None = None, mib: float | None = None) -> str:
    s = f"  {label:44s} {wall:7.3f} s wall"
    if cpu is not None:
        s += f" {cpu:7.3f} s CPU"
    if mib is not None:
        s += f" {mib:6.0f} MiB"
    return s


def problems(paths):
    from footcheck.problem import build_problem
    from footcheck.spec import load_spec

    return [(p, build_problem(load_spec(Path(p).read_text(encoding="utf-8"), p))) for p in paths]


def analyse_all(items):
    from footcheck.analysis import analyse

    return [analyse(problem, path) for path, problem in items]


class full_grid_search:
    """Context: the worst-step-frequency search without the steady-state screen."""

    MODULES = (
        "footcheck.loads.step_frequency",
        "footcheck.solvers.fe_path",
        "footcheck.solvers.gsdf",
    )

    def __enter__(self):
        import importlib

        import footcheck.loads.step_frequency as sf

        def unscreened(orig):
            def search(*args, **kw):
                kw.pop("modes", None)
                kw.pop("coherent", None)
                return orig(*args, **kw)

            return search

        self.saved = []
        for name in self.MODULES:
            mod = importlib.import_module(name)
            for attr in ("maximise_over_range", "maximise_over_range_vectorised"):
                if hasattr(mod, attr):
                    self.saved.append((mod, attr, getattr(mod, attr)))
                    setattr(mod, attr, unscreened(getattr(sf, attr)))
        return self

    def __exit__(self, *exc):
        for mod, attr, fun in self.saved:
            setattr(mod, attr, fun)


def section_startup(repeat: int) -> None:
    print("\n1. start-up")
    w, c, m = best_child(["--version"], repeat)
    print(row("footcheck --version", w, c, m))


def section_batch(repeat: int) -> None:
    print("\n2. paper batch (5 bridges x 4 methods x 2 load cases)")
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "r.json")
        w, c, m = best_child(["analyse", *PAPER, "-f", "json", "-o", out], repeat)
        print(row("footcheck analyse configs/paper/*.yaml", w, c, m), verdict(w, TARGETS["batch"]))
        w1, c1, m1 = best_child(["analyse", PAPER[3], "-f", "json", "-o", out], repeat)
        print(row(f"one bridge ({Path(PAPER[3]).name})", w1, c1, m1), verdict(w1, TARGETS["one"]))
    items = problems(PAPER)
    wi, ci, new = best_in_process(lambda: analyse_all(items), repeat)
    with full_grid_search():
        wr, cr, ref = best_in_process(lambda: analyse_all(items), max(1, repeat // 2))
    print(row("in-process analysis", wi, ci))
    print(row("in-process, reference: full-grid search", wr, cr))
    worst = max(
        abs(a.peak_acceleration / b.peak_acceleration - 1)
        for x, y in zip(new, ref, strict=True)
        for a, b in zip(x.results, y.results, strict=True)
    )
    print(
        f"  ratio full-grid / screened search: {cr / ci:.1f} (CPU); start-up and I/O share of "
        f"the batch process: {max(0.0, 1 - ci / c):.0%}; largest peak difference {worst:.1e}"
    )


class exact_ranking:
    """Context: the worst-step-frequency search ranks on full-accuracy responses (no
    reduced-accuracy moving-walker ranking, footcheck.solvers.fe_path.ranking_options)."""

    def __enter__(self):
        import footcheck.solvers.fe_path as fe_path

        self.saved = fe_path.ranking_options
        fe_path.ranking_options = lambda load_case, mesh_tolerance: {}
        return self

    def __exit__(self, *exc):
        import footcheck.solvers.fe_path as fe_path

        fe_path.ranking_options = self.saved


def section_spans(repeat: int) -> None:
    print("\n3. span count (mdf, stationary and moving)")
    res = {}
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "r.json")
        for n, path in SPANS.items():
            res[n] = best_child(["analyse", path, "-f", "json", "-o", out], repeat)
            extra = verdict(res[n][0], TARGETS["12 spans"]) if n == 12 else ""
            print(row(f"{n} x 40 m", *res[n]), extra)
    print(f"  ratio 12 / 1 spans: {res[12][1] / res[1][1]:.1f} (CPU)")
    inproc = {}
    for n, path in SPANS.items():
        items = problems([path])
        inproc[n] = best_in_process(lambda items=items: analyse_all(items), repeat)
        print(row(f"{n} x 40 m in-process analysis", *inproc[n][:2]))
    items = problems([SPANS[12]])
    with exact_ranking():
        wr, cr, ref = best_in_process(lambda: analyse_all(items), 1)
    print(row("12 x 40 m in-process, reference: exact ranking", wr, cr))
    worst = max(
        abs(a.peak_acceleration / b.peak_acceleration - 1)
        for a, b in zip(inproc[12][2][0].results, ref[0].results, strict=True)
    )
    print(
        f"  ratio 12 / 1 spans, analysis only: {inproc[12][1] / inproc[1][1]:.1f} (CPU); "
        f"exact / reduced-accuracy ranking: {cr / inproc[12][1]:.1f} (CPU), largest peak "
        f"difference {worst:.1e}; start-up and I/O share of the 12-span process: "
        f"{max(0.0, 1 - inproc[12][1] / res[12][1]):.0%}"
    )


#: The default spectrum's engine, best of N in-process (:func:`best_in_process`), after the
#: heap setting that `footcheck spectrum` makes (cli._keep_heap_pages); prints best wall
#: and CPU seconds.
ENGINE_AS_COMMAND = """
import sys
sys.path.insert(0, sys.argv[2])
from bench_check import best_in_process
from footcheck import cli
from footcheck.spectrum import pseudo_force_spectrum
cli._keep_heap_pages(cli.HEAP_PAD)
pseudo_force_spectrum()
wall, cpu, _ = best_in_process(pseudo_force_spectrum, int(sys.argv[1]))
print(wall, cpu)
"""


def engine_as_command(repeat: int) -> tuple[float, float]:
    """(best wall s, best CPU s) of the default spectrum engine under the command's heap setting."""
    out = subprocess.run(
        [sys.executable, "-c", ENGINE_AS_COMMAND, str(repeat), str(Path(__file__).parent)],
        capture_output=True,
        text=True,
    )
    if out.returncode:
        raise RuntimeError(f"engine under the command's heap setting failed: {out.stderr}")
    wall, cpu = out.stdout.split()
    return float(wall), float(cpu)


def section_spectrum(repeat: int) -> None:
    """The engine in-process against the same engine searching every point from scratch;
    the default, ``--f-step 0.001`` and ``--moving --span 30`` commands; with ``--wide``
    also 0.5-20 Hz by 0.001 Hz."""
    print("\n4. spectrum")
    from functools import partial

    from footcheck.spectrum import pseudo_force_spectrum

    pseudo_force_spectrum()  # warm-up
    w, c, s = best_in_process(pseudo_force_spectrum, repeat)
    n = s.pseudo_force.size
    print(row(f"engine, default ({n} points)", w, c), verdict(w, TARGETS["spectrum engine"]))
    # the engine as `footcheck spectrum` runs it: with the command's heap setting
    # (cli._keep_heap_pages), in a child process (the setting holds for the whole process)
    wh, ch = engine_as_command(repeat)
    label = "engine, default, the command's heap setting"
    print(row(label, wh, ch), verdict(wh, TARGETS["spectrum engine"]))
    # reference in the same run: every point searched from scratch (the search before
    # the warm start); both give the same ordinates to the search resolution
    exhaustive = partial(pseudo_force_spectrum, search="exhaustive")
    we, ce, se = best_in_process(exhaustive, 1)
    diff = np.max(np.abs(s.pseudo_force / se.pseudo_force - 1))
    print(row("reference: search from scratch", we, ce), f"largest difference {diff:.1e}")
    print(f"  ratio reference / engine: {we / w:.1f} (wall), {ce / c:.1f} (CPU)")
    # the default is one thread below THREADED_POINTS; two threads in the same run
    w2, c2, _ = best_in_process(partial(pseudo_force_spectrum, workers=2), repeat)
    print(row("engine, default, on 2 threads", w2, c2), f"ratio 2 threads / default {w2 / w:.2f}")
    from footcheck.render.spectrum import render_spectrum_text

    wt, ct, _ = best_in_process(partial(render_spectrum_text, s), repeat)
    print(row("text format of the default spectrum (in-process)", wt, ct))
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "s.csv")
        wd, cd, md = best_child(["spectrum", "-f", "csv", "-o", out], repeat)
        print(row("footcheck spectrum (default)", wd, cd, md), verdict(wd, TARGETS["spectrum"]))
        txt = str(Path(tmp) / "s.txt")
        wx, cx, mx = best_child(["spectrum", "-o", txt], repeat)
        print(
            row("footcheck spectrum (default, text)", wx, cx, mx), verdict(wx, TARGETS["spectrum"])
        )
        wf, cf, mf = best_child(["spectrum", "--f-step", "0.001", "-f", "csv", "-o", out], 1)
        print(
            row("footcheck spectrum --f-step 0.001", wf, cf, mf),
            verdict(wf, TARGETS["fine spectrum"]),
            f"memory {verdict(mf, TARGETS['fine spectrum MiB'])}",
        )
        wm, cm, mm = best_child(["spectrum", "--moving", "--span", "30", "-f", "csv", "-o", out], 1)
        print(row("footcheck spectrum --moving --span 30", wm, cm, mm), "(issue 12: 8.8 s CPU)")
        if "--wide" in sys.argv[1:]:
            wide = ["--f-min", "0.5", "--f-max", "20", "--f-step", "0.001"]
            ww, cw, mw = best_child(["spectrum", *wide, "-f", "csv", "-o", out], 1)
            print(
                row("footcheck spectrum 0.5-20 Hz by 0.001 Hz", ww, cw, mw),
                "(issue 12: 105 s, 775 MiB)",
            )
    print(f"  ratio fine / default command: {cf / cd:.1f} (CPU) for {9001 / 901:.1f}x the points")


def system_frequencies(system) -> np.ndarray:
    """Natural frequencies (Hz) of an assembled footcheck system (dense solve)."""
    from footcheck.fe.modal import solve_modes

    return solve_modes(system)[0] / (2 * np.pi)


def opensees_peak(model, system, damping, p_vec, load, fs, dt, duration, node_r):
    """Peak |a| (m/s^2) at mesh node ``node_r``: OpenSees Newmark on footcheck's mesh, load
    ``p_vec F(t)`` (``F`` the walking force at step frequency ``fs``)."""
    import openseespy.opensees as ops

    mesh_nodes = system.mesh.nodes
    ops.wipe()
    ops.model("basic", "-ndm", 2, "-ndf", 3)
    n = mesh_nodes.size
    supported = {int(np.argmin(np.abs(mesh_nodes - xs))) for xs in model.span_ends}
    for i, x in enumerate(mesh_nodes):
        ops.node(i + 1, float(x), 0.0)
        # no axial DOF (footcheck's beam bends only); pinned/roller supports fix the deflection
        ops.fix(i + 1, 1, int(i in supported), 0)
    ops.geomTransf("Linear", 1)
    mesh = system.mesh
    for e in range(n - 1):
        ei, m = float(mesh.flexural_stiffness[e]), float(mesh.mass_per_length[e])
        ops.element("elasticBeamColumn", e + 1, e + 1, e + 2, 1.0, 1.0, ei, 1, "-mass", m, "-cMass")
    # Rayleigh damping a M + b K with the ratio zeta at f_1 and f_2 (Chopra, Dynamics of
    # Structures, Section 11.4.1): exact for every mode the projected load excites when
    # footcheck keeps at most two (all the paper's bridges: f_2 = 4 f_1, cut-off 13.2 Hz)
    w1, w2 = 2 * np.pi * np.asarray(system_frequencies(system)[:2])
    zeta = float(damping)
    ops.rayleigh(2 * zeta * w1 * w2 / (w1 + w2), 2 * zeta / (w1 + w2), 0.0, 0.0)
    t = np.arange(0.0, duration + dt / 2, dt)
    ops.timeSeries("Path", 1, "-dt", dt, "-values", *load.force(t, fs).tolist())
    ops.pattern("Plain", 1, 1)
    full = mesh.expand(p_vec)
    for i in range(n):
        fy, mz = float(full[2 * i]), float(full[2 * i + 1])
        if fy or mz:
            ops.load(i + 1, 0.0, fy, mz)
    ops.constraints("Plain")
    ops.numberer("RCM")
    ops.system("BandGeneral")
    ops.algorithm("Linear")
    ops.integrator("Newmark", 0.5, 0.25)
    ops.analysis("Transient")
    peak = 0.0
    for _ in range(t.size - 1):
        ops.analyze(1, dt)
        peak = max(peak, abs(ops.nodeAccel(node_r, 2)))
    return peak


def section_opensees(repeat: int) -> None:
    print("\n5. footcheck's whole MDF check (V1, search included) vs one OpenSeesPy run")
    try:
        import openseespy.opensees  # noqa: F401
    except Exception as exc:  # noqa: BLE001 - any import failure means: skip
        print(
            f"  skipped: openseespy cannot be imported ({type(exc).__name__}: {exc}); "
            "pip install openseespy (Debian: apt-get install libblas3 liblapack3)"
        )
        return
    from footcheck.fe.response import fe_modes
    from footcheck.solvers.fe_path import fe_options
    from footcheck.solvers.mdf import MdfSolver

    solver = MdfSolver()
    print(
        f"  {'bridge':>14} {'a_fc':>8} {'a_OS':>8} {'f_s Hz':>7} {'n_el':>4} {'dt_OS s':>9} "
        f"{'t_fc s':>7} {'t_OS s':>7} {'ratio':>6}"
    )
    ratios = []
    for path, problem in problems(PAPER):
        w_fc, _, r = best_in_process(lambda p=problem: solver.solve(p, "stationary"), repeat)
        d = r.details
        beam, load = problem.bridge.beam, problem.load
        kw = fe_options(problem, "stationary")
        st = problem.design.stations
        nodes = tuple(sorted({*st.response_points, st.position}))
        system, basis = fe_modes(
            beam, nodes, d["elements_per_span"], None, kw["mass_matrix"], None, kw["cutoff_hz"]
        )
        g = system.mesh.interpolation(np.array([st.position])).toarray()[0]
        mphi = system.mass @ basis.shapes
        p_vec = mphi @ (basis.shapes.T @ g)  # projected unit load M Phi_k Phi_k^T g
        fs = r.step_frequency_hz
        ratios_12 = {problem.bridge.damping_of_mode(1), problem.bridge.damping_of_mode(2)}
        if basis.n_modes > 2 or len(ratios_12) > 1:
            print(
                f"  {Path(path).stem}: skipped, Rayleigh damping cannot match "
                f"{basis.n_modes} modal ratios"
            )
            continue
        zeta = problem.bridge.damping_of_mode(1)

        node_r = system.mesh.node_index(d["peak_point_m"]) + 1
        duration = d["load_duration_s"]
        dt = 1.0 / (10.0 * d["mode_frequencies_hz"][0])
        while True:
            args = (beam, system, zeta, p_vec, load, fs, dt, duration, node_r)
            a_os = opensees_peak(*args)
            if abs(a_os / r.peak_acceleration - 1) < AGREE or dt < 1e-5:
                break
            dt /= 2
        t_os = min(_timed(opensees_peak, *args) for _ in range(max(1, repeat // 2)))
        ratios.append(t_os / w_fc)
        print(
            f"  {Path(path).stem:>14} {r.peak_acceleration:8.4f} {a_os:8.4f} {fs:7.4f} "
            f"{d['elements_per_span']:>4} {dt:9.2e} {w_fc:7.3f} {t_os:7.3f} {t_os / w_fc:6.1f}"
        )
    print(
        f"  smallest ratio OpenSees / footcheck: {min(ratios):.1f}",
        verdict(min(ratios), TARGETS["opensees ratio"], below=False),
    )


def _timed(fun, *args) -> float:
    t0 = time.perf_counter()
    fun(*args)
    return time.perf_counter() - t0


def compile_bytecode() -> None:
    """Compile footcheck's bytecode first, as ``pip install`` of a wheel does.

    An editable install run with ``PYTHONDONTWRITEBYTECODE=1`` (set on this machine)
    would otherwise recompile every footcheck module in every process (~0.07 s CPU).
    """
    import compileall

    compileall.compile_dir(str(ROOT / "footcheck"), quiet=1)
    flag = os.environ.get("PYTHONDONTWRITEBYTECODE")
    print(f"footcheck bytecode compiled first (PYTHONDONTWRITEBYTECODE={flag or 'unset'})")


def main() -> None:
    quick = "--quick" in sys.argv[1:]
    repeat = 2 if quick else REPEAT
    print(f"machine: {os.cpu_count()} CPUs, Python {sys.version.split()[0]}; {load_line()}")
    print(f"best of {repeat} runs; OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}")
    compile_bytecode()
    section_startup(repeat)
    section_batch(repeat)
    section_spans(max(1, repeat // 2))
    section_spectrum(max(1, repeat // 2))
    if "--no-opensees" not in sys.argv[1:]:
        section_opensees(max(1, repeat // 2))
    print(f"\nload at the end: {load_line()}")


if __name__ == "__main__":
    main()
