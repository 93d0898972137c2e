"""Allen-Murray resonant-response equation (paper, Eq. 3).

    a = P_i / (M zeta),    P_i = alpha_i P,   M = m L

``P_i`` is the amplitude of the harmonic that resonates with f1 (the resonant rule of
:func:`footcheck.loads.step_frequency.resonant_step_frequency`, with the nearest range
used when no range contains f1). It is the steady-state resonant amplitude of the
GSDF model with m_bar = M/2 under one harmonic: a = P_i / (2 m_bar zeta). Empirical,
stationary walker; it ignores the other harmonics and the transient.
"""

from __future__ import annotations

from footcheck.loads.step_frequency import resonant_step_frequency
from footcheck.problem import Problem
from footcheck.solvers.base import MethodResult
from footcheck.solvers.layout import first_mode_gsdf


def allen_murray_acceleration(force_amplitude: float, total_mass: float, zeta: float) -> float:
    """a = P / (M zeta) (m/s^2); paper, Eq. (3) (Allen and Murray, AISC DG11)."""
    return force_amplitude / (total_mass * zeta)


class AllenMurraySolver:
    """Method ``allen-murray``: the paper's Eq. (3)."""

    name = "allen-murray"
    title = "Allen-Murray Eq. (3)"
    load_cases = ("stationary",)

    def solve(self, problem: Problem, load_case: str) -> MethodResult:
        b = problem.bridge
        f1, m_bar, _ = first_mode_gsdf(problem)
        mass = 2.0 * m_bar  # = m L for a simple span (m_bar = m L / 2)
        mass_note = (
            ()
            if b.is_simple_span
            else ("M = 2 x modal mass of the FE first mode at the walker (m L for a simple span)",)
        )
        choice = resonant_step_frequency(f1, problem.load)
        p_i = problem.load.amplitude(choice.harmonic)
        a = allen_murray_acceleration(p_i, mass, b.damping_of_mode(1))
        return MethodResult(
            method=self.name,
            load_case=load_case,
            natural_frequency_hz=f1,
            step_frequency_hz=choice.step_frequency,
            harmonic=choice.harmonic.order,
            peak_acceleration=a,
            details={
                "force_amplitude_n": p_i,
                "total_mass_kg": mass,
                "harmonic_range_contains_f1": choice.in_range,
            },
            assumptions=("resonant harmonic only, steady state, stationary walker (paper, Eq. 3)",)
            + mass_note
            + (
                ()
                if choice.in_range
                else (f"no harmonic range contains f1 = {f1:.2f} Hz: nearest used",)
            ),
        )


__all__ = ["AllenMurraySolver", "allen_murray_acceleration"]
