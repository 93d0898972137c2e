"""Method ``spectrum``: the peak acceleration read off the pseudo-force response spectrum.

Paper, Section 2.5, Eqs. (4) and (5): ``F(f, zeta)`` = peak GSDF acceleration x GSDF
mass, independent of the mass for a stationary walker, so that

    a_max = F(f1, zeta) / m_bar,    m_bar = m L / 2 (simple span; Table 5)

For other layouts ``m_bar`` is the modal mass of the FE first mode at the walker
(:func:`footcheck.fe.modal.modal_gsdf`). ``analysis.spectrum_reading`` chooses how F is
read: ``grid`` (the paper's way: read off the curve computed at 0.01 Hz, linear between
the two grid points around f1) or ``exact`` (F computed at f1 itself).
"""

from __future__ import annotations

import math

import numpy as np

from footcheck.problem import Problem
from footcheck.solvers.base import MethodResult
from footcheck.solvers.layout import first_mode_gsdf
from footcheck.spectrum import pseudo_force_spectrum

#: Frequency step (Hz) of the spectrum read with ``spectrum_reading: grid`` (paper, Fig. 3).
GRID_STEP = 0.01


def grid_bracket(f1: float, step: float = GRID_STEP) -> np.ndarray:
    """The two grid frequencies k*step <= f1 < (k+1)*step (Hz)."""
    k = math.floor(f1 / step + 1e-9)
    return np.round(np.array([k, k + 1]) * step, 10)


class SpectrumSolver:
    """Method ``spectrum``: paper, Eq. (5)."""

    name = "spectrum"
    title = "Response spectrum (paper, Eq. 5)"
    load_cases = ("stationary",)

    def solve(self, problem: Problem, load_case: str) -> MethodResult:
        o = problem.options
        f1, m_bar, mass_note = first_mode_gsdf(problem)
        zeta = problem.bridge.damping_of_mode(1)
        rule = o.step_frequency
        if rule not in ("worst", "resonant"):  # the spec refuses this combination
            raise ValueError(f"step-frequency rule {rule!r} does not apply to a spectrum")
        freqs = grid_bracket(f1) if o.spectrum_reading == "grid" else np.array([f1])
        duration = (
            o.stationary_duration
            if o.stationary_duration == "auto"
            else float(o.stationary_duration)
        )
        spec = pseudo_force_spectrum(freqs, [zeta], load=problem.load, rule=rule, duration=duration)
        force = spec.at(f1, zeta) if freqs.size > 1 else float(spec.pseudo_force[0, 0])
        k = int(np.argmin(np.abs(freqs - f1)))
        notes = [
            "stationary walker; F(f, zeta) independent of the mass (paper, Section 2.5)",
            mass_note,
        ]
        return MethodResult(
            method=self.name,
            load_case=load_case,
            natural_frequency_hz=f1,
            step_frequency_hz=float(spec.step_frequency[0, k]),
            harmonic=int(spec.harmonic[0, k]),
            peak_acceleration=force / m_bar,
            details={
                "pseudo_force_n": force,
                "generalised_mass_kg": m_bar,
                "spectrum_reading": o.spectrum_reading,
                "spectrum_frequencies_hz": [float(f) for f in freqs],
                "step_frequency_rule": rule,
                "step_tolerance_hz": spec.step_tolerance,
            },
            assumptions=tuple(notes),
        )
