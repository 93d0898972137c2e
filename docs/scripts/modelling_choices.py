"""Print the effect of each modelling choice on the paper's five bridges (GSDF).

Run: python docs/scripts/modelling_choices.py   (numbers quoted in docs/modelling-choices.md)
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "validation"))

from paper_bridges import SPANS, TABLE7, config  # noqa: E402

from footcheck.problem import build_problem  # noqa: E402
from footcheck.solvers.gsdf import GsdfSolver  # noqa: E402
from footcheck.spec import load_spec  # noqa: E402

VARIANTS = {
    "paper preset": {},
    "step_frequency: resonant": {"step_frequency": "resonant"},
    "stationary_duration: 20 s": {"stationary_duration": "20 s"},
    "stationary_duration: 60 s": {"stationary_duration": "60 s"},
    "speed_outside_table: clamp": {"speed_outside_table": "clamp"},
}


def peak(span: int, case: str, analysis: dict) -> float:
    text = config(span).read_text()
    extra = "".join(f"\n  {k}: {v}" for k, v in analysis.items())
    text = text.replace("  preset: paper", "  preset: paper" + extra)
    return GsdfSolver().solve(build_problem(load_spec(text)), case).peak_acceleration


def main() -> None:
    for case in ("stationary", "moving"):
        ref = TABLE7[("gsdf", case)]
        print(f"\nGSDF {case}: peak (m/s^2) and difference from paper Table 7")
        print(f"{'variant':30s}" + "".join(f"{s:>16d}" for s in SPANS))
        print(f"{'paper Table 7':30s}" + "".join(f"{ref[s]:16.3f}" for s in SPANS))
        for name, var in VARIANTS.items():
            if case == "moving" and "duration" in name:
                continue
            if case == "stationary" and "speed" in name:
                continue
            vals = [peak(s, case, var) for s in SPANS]
            print(
                f"{name:30s}"
                + "".join(
                    f"{v:9.4f} ({100 * (v / ref[s] - 1):+5.1f}%)"
                    for v, s in zip(vals, SPANS, strict=True)
                )
            )


if __name__ == "__main__":
    main()
