"""Speed of the pseudo-force spectrum engine (issue 12), against its own exhaustive search.

Run ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_spectrum_engine.py [--fine] [-n N]``:
the default spectrum (4505 points) with the warm search (best of N, wall and CPU) and the
search from scratch in the same run (the ratio is what compares across machine loads),
with the largest relative differences of the ordinates, and the default grid on two
threads; ``--fine`` adds the 1-10 Hz by 0.001 Hz grid (45005 points) on the default
thread count (two).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

from footcheck.spectrum import pseudo_force_spectrum

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_check import best_in_process as best_of  # noqa: E402  (best wall and CPU of N)


def main() -> None:
    args = sys.argv[1:]
    repeat = int(args[args.index("-n") + 1]) if "-n" in args else 5
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}")
    pseudo_force_spectrum()  # warm-up
    w, c, s = best_of(pseudo_force_spectrum, repeat)
    print(f"engine, default ({s.pseudo_force.size} points): {w:.3f} s wall, {c:.3f} s CPU")
    w2, c2, _ = best_of(lambda: pseudo_force_spectrum(workers=2), repeat)
    print(f"engine, default, 2 threads: {w2:.3f} s wall, {c2:.3f} s CPU")
    we, ce, e = best_of(lambda: pseudo_force_spectrum(search="exhaustive"), 1)
    rel = s.pseudo_force / e.pseudo_force - 1
    print(f"search from scratch: {we:.3f} s wall, {ce:.3f} s CPU")
    print(f"  ratio scratch / warm: {we / w:.2f} (wall), {ce / c:.2f} (CPU)")
    print(f"  warm vs scratch: {-rel.min():.1e} below, {rel.max():.1e} above")
    if "--fine" in args:
        f = np.round(np.arange(1000, 10001) / 1000.0, 3)
        wf, cf, sf = best_of(lambda: pseudo_force_spectrum(f), 1)
        print(f"engine, 0.001 Hz ({sf.pseudo_force.size} points): {wf:.3f} s wall, {cf:.3f} s CPU")
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}")


if __name__ == "__main__":
    main()
