"""The resolved design basis of one bridge: stations, modes and the first-mode model.

Everything a method needs to know about the structure is computed here, once, on one
mesh (the *design mesh*), and every method reads it from the problem:

- stations: where the stationary walker stands and where the response is read;
- modes: every mode up to the cut-off (mass-normalised; frequency, modal mass with the
  shape scaled to a unit largest deflection, damping ratio from the one damping rule);
- the first-mode model used by ``gsdf``, ``spectrum`` and ``allen-murray``: for a
  uniform simply supported span the paper's sin shape (Table 5: f1 closed form,
  m_bar = m L / 2), otherwise FE mode 1.

Defaults (docs/method-mdf.md): response points are the middle of every span between
two supports and every free end (cantilever tip); the stationary walker stands at the
response point where mode 1 is largest (mid-span for a simple span, as in the paper), or
at the antinode of mode 1 when every response point is a node of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from footcheck.arrays import unique_sorted
from footcheck.dynamics.damping import ModeDamping
from footcheck.fe.beam import BeamModel, assemble, mesh_beam
from footcheck.fe.modal import ModalBasis, generalised_mass, modal_analysis

#: Elements per span of the design mesh (reduced for many spans, see
#: :func:`design_elements_per_span`). Hermite beam elements: f1 converges as h^4; at 64
#: elements the first mode's frequency is exact to ~1e-9 (tests/fe/test_modal.py).
DESIGN_ELEMENTS_PER_SPAN = 64
#: Largest design mesh (elements); at least MIN_ELEMENTS_PER_SPAN per span in any case.
MAX_DESIGN_ELEMENTS = 256
MIN_ELEMENTS_PER_SPAN = 16
#: Samples per element used to find a mode's largest deflection.
SAMPLES_PER_ELEMENT = 8
#: A response point where |phi_1| is below this fraction of its maximum is a node of mode 1.
NODE_FRACTION = 1e-3

PAPER_TABLE5 = "paper, Table 5 (sin shape: f1 closed form, m_bar = m L / 2)"
FE_MODE1 = "FE mode 1 of the design mesh (m_bar = 1 / max|phi_1|^2, mass-normalised phi)"


def design_elements_per_span(n_spans: int) -> int:
    """Elements per span of the design mesh: 64, fewer for many spans (at most 256 in all)."""
    return max(MIN_ELEMENTS_PER_SPAN, min(DESIGN_ELEMENTS_PER_SPAN, MAX_DESIGN_ELEMENTS // n_spans))


def default_response_points(beam: BeamModel) -> tuple[float, ...]:
    """Mid-points of the spans (m), with the tips of cantilever spans instead."""
    ends = beam.span_ends
    pts = []
    for k, span in enumerate(beam.spans):
        left_free = k == 0 and beam.supports[0] == "free"
        right_free = k == len(beam.spans) - 1 and beam.supports[-1] == "free"
        if left_free:
            pts.append(float(ends[k]))
        elif right_free:
            pts.append(float(ends[k + 1]))
        else:
            pts.append(float(ends[k] + span.length / 2))
    return tuple(pts)


def is_simple_span(beam: BeamModel) -> bool:
    """One uniform span, vertically supported at both ends, no added masses."""
    return (
        len(beam.spans) == 1
        and all(s in ("pinned", "roller") for s in beam.supports)
        and not beam.segments
        and not beam.distributed_masses
        and not beam.point_masses
    )


def natural_frequency_ss(span: float, flexural_stiffness: float, mass: float, n: int = 1) -> float:
    """f_n = (n^2 pi / (2 L^2)) sqrt(EI / m) (Hz) of a simply supported uniform beam.

    Paper, Table 5 (omega_1 = sqrt(pi^4 EI / (L^4 m))) and Eq. (2) with C = pi (BD 37/01).
    """
    return n**2 * math.pi / (2.0 * span**2) * math.sqrt(flexural_stiffness / mass)


def generalised_mass_sin(mass: float, span: float) -> float:
    """m_bar = m L / 2 (kg) of the sin shape scaled to 1 at mid-span; paper, Table 5."""
    return mass * span / 2.0


@dataclass(frozen=True)
class Stations:
    """Where the stationary walker stands and where the response is read (m)."""

    position: float
    response_points: tuple[float, ...]
    chosen: str  # how the position was chosen, for the report


@dataclass(frozen=True)
class Mode:
    """One kept mode of the design mesh.

    ``modal_mass_kg`` is the modal mass with the shape scaled to a largest deflection of 1
    (``1 / max|phi|^2`` for the mass-normalised ``phi``; m L / 2 for mode 1 of a simple span).
    """

    number: int
    frequency_hz: float
    modal_mass_kg: float
    damping: float


@dataclass(frozen=True)
class FirstMode:
    """The first-mode model of the ``gsdf``, ``spectrum`` and ``allen-murray`` methods.

    The shape ``psi`` is scaled to a largest deflection of 1. A force F at the walker
    gives the generalised force ``F psi(x_p)``; the acceleration at a response point is
    the generalised acceleration times ``psi(x_r)``.
    """

    frequency_hz: float
    modal_mass_kg: float  # with psi scaled to max 1 (m L / 2 for a simple span)
    damping: float
    psi_walker: float  # psi(x_p)
    psi_points: tuple[float, ...]  # psi(x_r) at each response point
    response_points: tuple[float, ...]
    source: str

    @property
    def omega(self) -> float:
        return 2.0 * math.pi * self.frequency_hz

    @property
    def point_index(self) -> int:
        """The response point where the first-mode response is largest."""
        return int(np.argmax(np.abs(self.psi_points)))

    @property
    def response_point(self) -> float:
        return self.response_points[self.point_index]

    @property
    def psi_response(self) -> float:
        return abs(self.psi_points[self.point_index])

    @property
    def generalised_mass_at_walker(self) -> float:
        """m_bar with the shape scaled to 1 at the walker (kg); m L / 2 at mid-span.

        Infinite when the walker stands on a node of mode 1.
        """
        return self.modal_mass_kg / self.psi_walker**2 if self.psi_walker else math.inf

    @property
    def stationary_factor(self) -> float:
        """``|psi(x_p) psi(x_r)| / M1`` (1/kg): peak acceleration per newton of resonant
        generalised response, ``a(x_r) = (F-response of a unit-mass SDF) x this``."""
        return abs(self.psi_walker) * self.psi_response / self.modal_mass_kg


@dataclass(frozen=True, eq=False)
class DesignBasis:
    """Stations, modes and first-mode model of one bridge, from one design mesh."""

    stations: Stations
    modal_basis: ModalBasis
    modes: tuple[Mode, ...]
    first_mode: FirstMode
    elements_per_span: int
    cutoff_hz: float


def _unit_max_scale(basis: ModalBasis) -> np.ndarray:
    """Signed largest deflection of each mode (sampled ``SAMPLES_PER_ELEMENT`` per element)."""
    nodes = basis.system.mesh.nodes
    pieces = [
        np.linspace(a, b, SAMPLES_PER_ELEMENT + 1)
        for a, b in zip(nodes[:-1], nodes[1:], strict=True)
    ]
    x = unique_sorted(np.concatenate(pieces))
    phi = basis.shape_at(x)
    k = np.argmax(np.abs(phi), axis=0)
    return phi[k, np.arange(phi.shape[1])]


def _stations(
    beam: BeamModel,
    basis: ModalBasis,
    peak: float,
    response_points: str | tuple[float, ...],
    load_position: str | float,
) -> Stations:
    pts = default_response_points(beam) if response_points == "auto" else tuple(response_points)
    if load_position != "auto":
        return Stations(float(load_position), pts, "given")
    phi = np.abs(basis.shape_at(np.array(pts))[:, 0])
    if phi.max() >= NODE_FRACTION * abs(peak):
        # equal antinodes (equal spans) are a tie: the first of them, not the round-off's choice
        k = int(np.flatnonzero(phi >= (1.0 - 1e-6) * phi.max())[0])
        return Stations(pts[k], pts, "antinode of mode 1 among the response points")
    nodes = basis.system.mesh.nodes
    x = float(nodes[int(np.argmax(np.abs(basis.shape_at(nodes)[:, 0])))])
    return Stations(x, pts, "antinode of mode 1 (every response point is a node of it)")


def resolve_design_basis(
    beam: BeamModel,
    damping: ModeDamping,
    *,
    cutoff_hz: float,
    response_points: str | tuple[float, ...] = "auto",
    load_position: str | float = "auto",
    mass_matrix: str = "consistent",
) -> DesignBasis:
    """Mesh once, solve the modes up to ``cutoff_hz`` (at least one), place the stations."""
    n_el = design_elements_per_span(len(beam.spans))
    extra = [] if response_points == "auto" else list(response_points)
    if load_position != "auto":
        extra.append(float(load_position))
    system = assemble(mesh_beam(beam, elements_per_span=n_el, extra_nodes=extra), mass_matrix)
    basis = modal_analysis(system, cutoff_hz=cutoff_hz)
    peaks = _unit_max_scale(basis)
    st = _stations(beam, basis, float(peaks[0]), response_points, load_position)
    modes = tuple(
        Mode(
            n + 1,
            float(basis.frequencies[n]),
            generalised_mass(float(peaks[n])),
            damping.ratio(n + 1),
        )
        for n in range(basis.n_modes)
    )
    if is_simple_span(beam):
        span = beam.spans[0]
        length = span.length

        def psi(x: float) -> float:
            return math.sin(math.pi * x / length)

        first = FirstMode(
            natural_frequency_ss(length, span.flexural_stiffness, span.mass_per_length),
            generalised_mass_sin(span.mass_per_length, length),
            damping.ratio(1),
            psi(st.position),
            tuple(psi(x) for x in st.response_points),
            st.response_points,
            PAPER_TABLE5,
        )
    else:
        phi_p = float(basis.shape_at(st.position)[0, 0]) / float(peaks[0])
        phi_r = basis.shape_at(np.array(st.response_points))[:, 0] / float(peaks[0])
        first = FirstMode(
            modes[0].frequency_hz,
            modes[0].modal_mass_kg,
            damping.ratio(1),
            phi_p,
            tuple(float(v) for v in phi_r),
            st.response_points,
            FE_MODE1,
        )
    return DesignBasis(st, basis, modes, first, n_el, cutoff_hz)
