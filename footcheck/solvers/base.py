"""The interface shared by every method, and its result object."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from footcheck.problem import Problem


@dataclass(frozen=True)
class MethodResult:
    """Peak mid-span response of one method under one load case.

    ``time`` and ``acceleration`` hold the history (s, m/s^2) when kept.
    ``details`` holds what the method used (integrator, time step, duration, speed ...)
    and ``assumptions`` what it assumes, in words, for the report.
    """

    method: str
    load_case: str  # "stationary" | "moving"
    natural_frequency_hz: float
    step_frequency_hz: float
    harmonic: int
    peak_acceleration: float  # m/s^2
    time_of_peak: float | None = None  # s
    time: np.ndarray | None = field(default=None, repr=False, compare=False)
    acceleration: np.ndarray | None = field(default=None, repr=False, compare=False)
    details: dict[str, Any] = field(default_factory=dict, compare=False)
    assumptions: tuple[str, ...] = ()


class Solver(Protocol):
    """A method. ``load_cases`` lists the cases it can treat; ``solve`` treats one."""

    name: str
    title: str
    load_cases: tuple[str, ...]

    def solve(self, problem: Problem, load_case: str) -> MethodResult: ...


def governing_harmonic(f1: float, step_frequency: float, problem: Problem) -> int:
    """The harmonic whose frequency ``i * f_s`` lies nearest f1 (ties: larger DLF)."""
    h = min(problem.load.harmonics, key=lambda h: (abs(h.order * step_frequency - f1), -h.dlf))
    return h.order
