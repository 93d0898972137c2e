"""The load-model layer: a validated spec turned into plain SI objects for the solvers.

Nothing below this layer knows about YAML or pydantic. The ``paper`` preset fills
every modelling choice the spec leaves unset (docs/modelling-choices.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from footcheck.criteria.limits import CRITERIA, Criterion, user_limit
from footcheck.loads.walking import Harmonic, SpeedTable, WalkingLoad
from footcheck.spec.models import Spec, UserCriterion

#: The modelling choices that reproduce the paper's Tables 7 and 8 (docs/modelling-choices.md).
PRESETS: dict[str, dict[str, object]] = {
    "paper": {
        "step_frequency": "worst",
        "resonance_fallback": "nearest",
        "stationary_duration": "auto",
        "speed_outside_table": "extrapolate",
        "integrator": "exact",
        "time_step": "auto",
    }
}


@dataclass(frozen=True)
class Bridge:
    """A simply supported single span with uniform section (SI units)."""

    span: float  # m
    flexural_stiffness: float  # N m^2
    mass: float  # kg/m
    damping: float  # ratio

    @property
    def total_mass(self) -> float:
        """M = m L (kg), as in the paper's Eq. (3)."""
        return self.mass * self.span


@dataclass(frozen=True)
class Options:
    """Resolved modelling choices (every field set)."""

    preset: str
    step_frequency: str | float  # "worst" | "resonant" | Hz
    resonance_fallback: str
    stationary_duration: str | float  # "auto" | s
    speed_outside_table: str
    integrator: str  # "exact" | "newmark"
    time_step: str | float  # "auto" | s
    keep_history: bool = True


@dataclass(frozen=True)
class Problem:
    """Everything a solver needs for one bridge."""

    name: str
    bridge: Bridge
    load: WalkingLoad
    speeds: SpeedTable
    options: Options
    load_cases: tuple[str, ...]
    methods: tuple[str, ...]
    criteria: tuple[Criterion, ...]


def _criterion(ref: str | UserCriterion) -> Criterion:
    if isinstance(ref, UserCriterion):
        return user_limit(ref.name, ref.limit, ref.source)
    return CRITERIA[ref]


def build_problem(spec: Spec) -> Problem:
    """Turn a validated :class:`Spec` into a :class:`Problem` (SI, choices resolved)."""
    b = spec.bridge
    bridge = Bridge(b.span, b.flexural_stiffness, b.mass, b.damping)
    p = spec.pedestrian
    harmonics = tuple(
        Harmonic(h.order or k + 1, h.dlf, h.phase) for k, h in enumerate(p.harmonics)
    )
    load = WalkingLoad(p.weight, harmonics, (float(p.step_frequency_range[0]),
                                             float(p.step_frequency_range[1])))
    a = spec.analysis
    chosen = PRESETS[a.preset] | {
        k: v for k, v in a.model_dump().items() if v is not None and k in PRESETS[a.preset]
    }
    options = Options(preset=a.preset, keep_history=a.keep_history, **chosen)  # type: ignore[arg-type]
    speeds = SpeedTable(
        tuple(s.step_frequency for s in p.speed_table),
        tuple(s.speed for s in p.speed_table),
        outside=options.speed_outside_table,
        source="paper, Table 3 (Murray et al.)" if "speed_table" not in p.model_fields_set
        else "spec",
    )
    return Problem(
        name=spec.name,
        bridge=bridge,
        load=load,
        speeds=speeds,
        options=options,
        load_cases=tuple(dict.fromkeys(spec.load_cases)),
        methods=tuple(spec.methods),
        criteria=tuple(_criterion(c) for c in spec.criteria),
    )


def natural_frequency_ss(span: float, flexural_stiffness: float, mass: float, n: int = 1) -> float:
    """f_n = (n^2 pi / (2 L^2)) sqrt(EI / m) (Hz) of a simply supported uniform beam.

    Paper, Table 5 (omega_1 = sqrt(pi^4 EI / (L^4 m))) and Eq. (2) with C = pi (BD 37/01).
    """
    return n**2 * math.pi / (2.0 * span**2) * math.sqrt(flexural_stiffness / mass)
