"""The load-model layer: a validated spec turned into plain SI objects for the solvers.

Nothing below this layer knows about YAML or pydantic. The ``paper`` preset fills
every modelling choice the spec leaves unset (docs/modelling-choices.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from footcheck.criteria.limits import CRITERIA, Criterion, user_limit
from footcheck.fe.beam import BeamModel, DistributedMass, PointMass, Segment, Span
from footcheck.loads.walking import PAPER_TABLE2, PAPER_TABLE3, Harmonic, SpeedTable, WalkingLoad
from footcheck.spec.models import BridgeSpec, Spec, UserCriterion

#: The modelling choices that reproduce the paper's Tables 7 and 8 (docs/modelling-choices.md).
PRESETS: dict[str, dict[str, object]] = {
    "paper": {
        "step_frequency": "worst",
        "stationary_duration": "auto",
        "speed_outside_table": "extrapolate",
        "integrator": "exact",
        "time_step": "auto",
        "spectrum_reading": "grid",
    }
}


@dataclass(frozen=True)
class Bridge:
    """The structure (a :class:`~footcheck.fe.beam.BeamModel`) and its damping."""

    beam: BeamModel
    damping: float  # ratio, every mode
    mode_damping: tuple[float, ...] = ()  # modes 1, 2, ...; later modes take `damping`

    @classmethod
    def simple_span(
        cls, span: float, flexural_stiffness: float, mass: float, damping: float
    ) -> Bridge:
        """A uniform simply supported single span (the paper's bridges)."""
        return cls(
            BeamModel((Span(span, flexural_stiffness, mass),), ("pinned", "roller")), damping
        )

    @property
    def is_simple_span(self) -> bool:
        """One uniform span, vertically supported at both ends, no added masses."""
        b = self.beam
        return (
            len(b.spans) == 1
            and all(s in ("pinned", "roller") for s in b.supports)
            and not b.segments
            and not b.distributed_masses
            and not b.point_masses
        )

    def _simple(self) -> Span:
        if not self.is_simple_span:
            raise ValueError("this bridge is not a uniform simply supported single span")
        return self.beam.spans[0]

    @property
    def span(self) -> float:
        return self._simple().length

    @property
    def flexural_stiffness(self) -> float:
        return self._simple().flexural_stiffness

    @property
    def mass(self) -> float:
        return self._simple().mass_per_length

    @property
    def total_mass(self) -> float:
        """M = m L (kg) of a simple span, as in the paper's Eq. (3)."""
        return self.mass * self.span

    def damping_of_mode(self, n: int) -> float:
        """Damping ratio of mode ``n`` (1-based)."""
        return self.mode_damping[n - 1] if n <= len(self.mode_damping) else self.damping


@dataclass(frozen=True)
class Options:
    """Resolved modelling choices (every field set)."""

    preset: str
    step_frequency: str | float  # "worst" | "resonant" | Hz
    stationary_duration: str | float  # "auto" | s
    speed_outside_table: str
    integrator: str  # "exact" | "newmark"
    time_step: str | float  # "auto" | s
    spectrum_reading: str = "grid"  # "grid" | "exact"
    keep_history: bool = True
    load_position: str | float = "auto"  # "auto" | m
    response_points: str | tuple[float, ...] = "auto"  # "auto" | m
    mdf: MdfOptions = field(default_factory=lambda: MdfOptions())


@dataclass(frozen=True)
class MdfOptions:
    """Finite-element (MDF) options; see docs/method-mdf.md."""

    startup: str = "cutoff"
    ramp_time: float = 1.0  # s
    mass_matrix: str = "consistent"
    tolerance: float = 1e-3
    start_elements: int = 4
    max_elements: int = 256
    search_elements: int = 16
    cutoff_frequency: str | float = "auto"
    cross_check: str = "none"  # "none" | "newmark"
    cross_check_time_step: float = 1e-3  # s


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


def build_bridge(b: BridgeSpec) -> Bridge:
    """The beam model of a validated bridge spec (span values fall back on the bridge's,
    segment values on their span's: :meth:`BridgeSpec.segment_section`)."""
    spans = tuple(Span(s.length, s.stiffness_over(b), s.mass_over(b)) for s in b.span_list())  # type: ignore[arg-type]
    total = sum(s.length for s in spans)
    segments = tuple(Segment(g.start, g.end, *b.segment_section(g)) for g in b.segments)  # type: ignore[arg-type]
    added = tuple(
        DistributedMass(a.start, total if a.end is None else a.end, a.mass) for a in b.added_masses
    )
    points = tuple(PointMass(p.at, p.mass) for p in b.point_masses)
    beam = BeamModel(spans, tuple(b.support_list()), segments, added, points)
    return Bridge(beam, b.damping, tuple(b.mode_damping or ()))


def build_problem(spec: Spec) -> Problem:
    """Turn a validated :class:`Spec` into a :class:`Problem` (SI, choices resolved)."""
    bridge = build_bridge(spec.bridge)
    p = spec.pedestrian
    harmonics = tuple(Harmonic(h.order or k + 1, h.dlf, h.phase) for k, h in enumerate(p.harmonics))
    given = p.model_fields_set
    load = WalkingLoad(
        p.weight,
        harmonics,
        (float(p.step_frequency_range[0]), float(p.step_frequency_range[1])),
        source=PAPER_TABLE2 if not given & {"harmonics", "step_frequency_range"} else "spec",
    )
    a = spec.analysis
    chosen = PRESETS[a.preset] | {
        k: v for k, v in a.model_dump().items() if v is not None and k in PRESETS[a.preset]
    }
    points = a.response_points if isinstance(a.response_points, str) else tuple(a.response_points)
    options = Options(
        preset=a.preset,
        keep_history=a.keep_history,  # type: ignore[arg-type]
        load_position=a.load_position,
        response_points=points,
        mdf=MdfOptions(**a.mdf.model_dump()),
        **chosen,
    )
    speeds = SpeedTable(
        tuple(s.step_frequency for s in p.speed_table),
        tuple(s.speed for s in p.speed_table),
        outside=options.speed_outside_table,
        source=PAPER_TABLE3 if "speed_table" not in given else "spec",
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
