"""Time the pseudo-force spectrum engine against straightforward time stepping.

Run: ``python benchmarks/bench_spectrum.py [--quick]``.

* Engine: the full default spectrum (1-10 Hz by 0.01 Hz x damping 0.5, 1, 2, 3, 5 %,
  worst step frequency to 0.001 Hz, duration ``ln(1000) / (zeta omega)`` from rest) with
  :func:`footcheck.spectrum.pseudo_force_spectrum`; best of ``REPEAT`` runs.
* Reference: for a subset of (f, zeta) points, average-acceleration Newmark
  (:func:`footcheck.dynamics.sdof.newmark`, the paper's scheme) per step frequency, step
  ``1 / (STEPS_PER_CYCLE * max(f, 8.8 Hz))``; the walking range is scanned at 0.02 Hz
  plus the exact resonances ``f/i``, then at 0.001 Hz within 0.02 Hz of the best
  (:func:`footcheck.spectrum.reference.reference_pseudo_force`). The step is checked
  converged by repeating one point at twice the steps per cycle.

Prints both times, the time per point of each and their ratio, and the largest
relative difference between engine and reference ordinates.
"""

from __future__ import annotations

import os
import sys
import time

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from footcheck.spectrum import pseudo_force_spectrum  # noqa: E402
from footcheck.spectrum.reference import reference_pseudo_force  # noqa: E402

REPEAT = 3
STEPS_PER_CYCLE = 300
SUBSET = [  # (f Hz, zeta): regimes of the spectrum
    (6.71, 0.01),  # paper's 15 m bridge: detuned 3rd harmonic, start-up overshoot governs
    (3.78, 0.01),  # paper's 30 m bridge: 2nd-harmonic resonance
    (2.7, 0.01),  # between harmonic ranges
    (8.0, 0.03),  # 4th-harmonic range
    (9.5, 0.05),  # above all ranges: start-up value
]


def main(quick: bool = False) -> None:
    subset = SUBSET[:1] if quick else SUBSET
    pseudo_force_spectrum()  # warm-up (imports, caches)
    times = []
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        spec = pseudo_force_spectrum()
        times.append(time.perf_counter() - t0)
    t_engine = min(times)
    n_engine = spec.pseudo_force.size
    print(
        f"engine: {n_engine} points ({spec.frequencies.size} frequencies x "
        f"{spec.damping_ratios.size} damping ratios) in {t_engine:.2f} s "
        f"(best of {REPEAT}; {1e3 * t_engine / n_engine:.3f} ms/point)"
    )

    print(
        f"\nreference: Newmark, {STEPS_PER_CYCLE} steps per cycle, f_s scan 0.02 Hz "
        "+ resonances, then 0.001 Hz"
    )
    print(
        f"{'f Hz':>6} {'zeta':>6} {'engine N':>10} {'Newmark N':>10} {'rel diff':>9} "
        f"{'f_s eng':>8} {'f_s ref':>8} {'time s':>7}"
    )
    t_ref, worst = 0.0, 0.0
    for f, z in subset:
        t0 = time.perf_counter()
        ref, fs_ref = reference_pseudo_force(
            f, z, method="newmark", scan_step=0.02, steps_per_cycle=STEPS_PER_CYCLE
        )
        dt = time.perf_counter() - t0
        t_ref += dt
        eng = spec.at(f, z)
        k = int(round((f - spec.frequencies[0]) / 0.01))
        i = list(spec.damping_ratios).index(z)
        rel = (eng - ref) / ref
        worst = max(worst, abs(rel))
        print(
            f"{f:6.2f} {z:6.3f} {eng:10.2f} {ref:10.2f} {rel:+9.2e} "
            f"{spec.step_frequency[i, k]:8.4f} {fs_ref:8.4f} {dt:7.1f}"
        )
    per_ref = t_ref / len(subset)
    per_eng = t_engine / n_engine
    print(f"\nreference: {len(subset)} points in {t_ref:.1f} s ({per_ref:.2f} s/point)")
    print(f"time ratio per point (reference / engine): {per_ref / per_eng:,.0f}")
    print(f"largest relative difference engine vs reference: {worst:.2e}")

    f, z = subset[0]
    a, _ = reference_pseudo_force(
        f, z, method="newmark", scan_step=0.02, steps_per_cycle=STEPS_PER_CYCLE
    )
    b, _ = reference_pseudo_force(
        f, z, method="newmark", scan_step=0.02, steps_per_cycle=2 * STEPS_PER_CYCLE
    )
    print(
        f"Newmark step check at ({f} Hz, {z}): {STEPS_PER_CYCLE} vs "
        f"{2 * STEPS_PER_CYCLE} steps/cycle differ by {abs(a - b) / b:.1e}"
    )


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
