"""Straight multi-span Euler-Bernoulli beam: model, Hermite element, mesh, assembly, supports.

The bridge is a straight beam on ``0 <= x <= L_tot`` made of spans in a row, vertical
bending only (2-D). Each node carries the deflection ``w`` (m, positive up or down, the
sign is immaterial) and the rotation ``theta = dw/dx`` (rad). The element is the
two-node cubic Hermite beam element::

    K_e = EI / L^3 [[ 12,   6L,  -12,   6L ],
                    [ 6L,  4L^2, -6L,  2L^2],
                    [-12,  -6L,   12,  -6L ],
                    [ 6L,  2L^2, -6L,  4L^2]]

    M_e = m L / 420 [[156,  22L,   54,  -13L ],
                     [22L,  4L^2,  13L, -3L^2],
                     [54,   13L,  156,  -22L ],
                     [-13L, -3L^2, -22L, 4L^2]]

(Przemieniecki, *Theory of Matrix Structural Analysis*, 1968, Sections 5.6 and 11.4;
Cook, Malkus, Plesha & Witt, *Concepts and Applications of Finite Element Analysis*,
4th ed., 2002, Sections 2.x and 11.3). The lumped alternative is the HRZ diagonal
lumping of ``M_e`` (Hinton, Rock & Zienkiewicz 1976), ``m L diag(1/2, L^2/78, 1/2, L^2/78)``.

Supports restrain DOFs, which are then removed from the system (``pinned`` and
``roller`` restrain ``w``; ``fixed`` restrains ``w`` and ``theta``; ``free`` restrains
nothing). Valid for slender beams (span/depth above about 10, shear deformation and
rotary inertia neglected), linear elastic, small deflections. This is *not* a general
FE package: no axial, torsional, lateral or shear deformation, no internal hinges.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # scipy.sparse is imported on use: small bridges never need it
    import scipy.sparse as sp

#: Support types and the DOFs they restrain: (deflection w, rotation theta).
SUPPORT_TYPES: dict[str, tuple[bool, bool]] = {
    "pinned": (True, False),
    "roller": (True, False),
    "fixed": (True, True),
    "free": (False, False),
}

MASS_MATRICES = ("consistent", "lumped")

#: Default mesh density when neither a count nor a maximum element length is given.
DEFAULT_ELEMENTS_PER_SPAN = 16

_GEOM_TOL = 1e-9  # m; coordinates closer than this are the same mesh node


# --------------------------------------------------------------------------- model


@dataclass(frozen=True)
class Span:
    """One span between two supports.

    Parameters
    ----------
    length : float
        Span length (m).
    flexural_stiffness : float
        E*I of the span (N*m^2), used where no :class:`Segment` overrides it.
    mass_per_length : float
        Mass per unit length (kg/m), used where no :class:`Segment` overrides it.
    """

    length: float
    flexural_stiffness: float
    mass_per_length: float


@dataclass(frozen=True)
class Segment:
    """A stretch ``x_start <= x <= x_end`` (m, from the left end) with its own E*I and mass.

    Overrides the span properties there; segments must not overlap each other.
    """

    x_start: float
    x_end: float
    flexural_stiffness: float  # N*m^2
    mass_per_length: float  # kg/m


@dataclass(frozen=True)
class DistributedMass:
    """Added non-structural mass (kg/m) over ``x_start <= x <= x_end`` (m)."""

    x_start: float
    x_end: float
    mass_per_length: float


@dataclass(frozen=True)
class PointMass:
    """Added point mass (kg) at ``x`` (m); it acts on the deflection DOF only."""

    x: float
    mass: float


def _check_positive(name: str, value: float) -> None:
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


def _check_nonnegative(name: str, value: float) -> None:
    if not (math.isfinite(value) and value >= 0.0):
        raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")


@dataclass(frozen=True)
class BeamModel:
    """A straight beam of spans in a row with a support (or a free end) at every span end.

    Parameters
    ----------
    spans : tuple of Span
        Spans from left (``x = 0``) to right.
    supports : tuple of str
        ``len(spans) + 1`` support types, one of :data:`SUPPORT_TYPES`, at the span ends
        from left to right. ``"free"`` (a cantilever tip, no support) is allowed at the
        two bridge ends only.
    segments : tuple of Segment
        Optional finer E*I / mass stretches overriding the span values.
    distributed_masses, point_masses : tuple
        Added masses.

    Raises
    ------
    ValueError
        On non-positive lengths or properties, an unknown support type, a support list
        of the wrong length, an interior free end, overlapping segments, masses outside
        the beam, or a mechanism (fewer than two vertical restraints and no fixed support;
        with no internal hinges these are exactly the unstable layouts).
    """

    spans: tuple[Span, ...]
    supports: tuple[str, ...]
    segments: tuple[Segment, ...] = ()
    distributed_masses: tuple[DistributedMass, ...] = ()
    point_masses: tuple[PointMass, ...] = ()

    def __post_init__(self) -> None:
        for name in ("spans", "supports", "segments", "distributed_masses", "point_masses"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        if not self.spans:
            raise ValueError("a beam needs at least one span")
        for i, s in enumerate(self.spans):
            _check_positive(f"spans[{i}].length (m)", s.length)
            _check_positive(f"spans[{i}].flexural_stiffness (N*m^2)", s.flexural_stiffness)
            _check_positive(f"spans[{i}].mass_per_length (kg/m)", s.mass_per_length)
        if len(self.supports) != len(self.spans) + 1:
            raise ValueError(
                f"{len(self.spans)} span(s) need {len(self.spans) + 1} supports (one at each "
                f"span end), got {len(self.supports)}"
            )
        for i, s in enumerate(self.supports):
            if s not in SUPPORT_TYPES:
                raise ValueError(
                    f"supports[{i}] = {s!r} is not a support type; valid: {sorted(SUPPORT_TYPES)}"
                )
            if s == "free" and 0 < i < len(self.spans):
                raise ValueError(
                    f"supports[{i}] is 'free' at an interior span end; a span lies between "
                    "two supports, so join the two spans into one instead"
                )
        n_w = sum(SUPPORT_TYPES[s][0] for s in self.supports)
        n_fixed = sum(s == "fixed" for s in self.supports)
        if n_fixed == 0 and n_w < 2:
            raise ValueError(
                f"supports {list(self.supports)} form a mechanism: a beam without hinges "
                "needs a 'fixed' support or at least two 'pinned'/'roller' supports"
            )
        total = self.total_length
        seg = sorted(self.segments, key=lambda g: g.x_start)
        for i, g in enumerate(seg):
            if not (0.0 <= g.x_start < g.x_end <= total + _GEOM_TOL):
                raise ValueError(
                    f"segment [{g.x_start}, {g.x_end}] m must satisfy 0 <= x_start < x_end "
                    f"<= total length {total} m"
                )
            _check_positive("segment flexural_stiffness (N*m^2)", g.flexural_stiffness)
            _check_positive("segment mass_per_length (kg/m)", g.mass_per_length)
            if i and g.x_start < seg[i - 1].x_end - _GEOM_TOL:
                raise ValueError(
                    f"segments [{seg[i - 1].x_start}, {seg[i - 1].x_end}] and "
                    f"[{g.x_start}, {g.x_end}] m overlap"
                )
        for d in self.distributed_masses:
            if not (0.0 <= d.x_start < d.x_end <= total + _GEOM_TOL):
                raise ValueError(
                    f"distributed mass [{d.x_start}, {d.x_end}] m must satisfy "
                    f"0 <= x_start < x_end <= total length {total} m"
                )
            _check_nonnegative("distributed mass_per_length (kg/m)", d.mass_per_length)
        for p in self.point_masses:
            if not (0.0 <= p.x <= total + _GEOM_TOL):
                raise ValueError(f"point mass at x = {p.x} m lies outside [0, {total}] m")
            _check_nonnegative("point mass (kg)", p.mass)

    @classmethod
    def uniform(
        cls,
        spans: float | Sequence[float],
        flexural_stiffness: float | Sequence[float],
        mass_per_length: float | Sequence[float],
        supports: str | Sequence[str] = "pinned",
        **kwargs,
    ) -> BeamModel:
        """Beam with per-span constant properties; scalars apply to every span.

        ``supports`` as one string puts that support type at every span end.
        """
        lengths = np.atleast_1d(np.asarray(spans, dtype=float))
        n = lengths.size
        ei = np.broadcast_to(np.asarray(flexural_stiffness, dtype=float), (n,))
        m = np.broadcast_to(np.asarray(mass_per_length, dtype=float), (n,))
        sup = (supports,) * (n + 1) if isinstance(supports, str) else tuple(supports)
        return cls(
            tuple(
                Span(float(a), float(b), float(c)) for a, b, c in zip(lengths, ei, m, strict=True)
            ),
            sup,
            **kwargs,
        )

    @cached_property
    def span_ends(self) -> np.ndarray:
        """Coordinates (m) of the span ends, ``len(spans) + 1`` values from 0 (read-only,
        computed once per model: the fields are frozen)."""
        ends = np.concatenate([[0.0], np.cumsum([s.length for s in self.spans])])
        ends.setflags(write=False)
        return ends

    @property
    def total_length(self) -> float:
        """Length of the bridge (m)."""
        return float(sum(s.length for s in self.spans))

    def properties_at(self, x: float) -> tuple[float, float]:
        """Structural ``(E*I (N*m^2), mass per length (kg/m))`` at ``x`` (m), added masses excluded.

        Intended for interior points of mesh elements (at a boundary the first matching
        segment, else the span to the right, is taken).
        """
        for g in self.segments:
            if g.x_start <= x <= g.x_end:
                return g.flexural_stiffness, g.mass_per_length
        ends = self.span_ends
        i = int(
            np.clip(np.searchsorted(ends, x + _GEOM_TOL, side="right") - 1, 0, len(self.spans) - 1)
        )
        s = self.spans[i]
        return s.flexural_stiffness, s.mass_per_length

    def added_mass_at(self, x: float) -> float:
        """Sum of the distributed added masses (kg/m) covering ``x`` (m)."""
        return float(
            sum(d.mass_per_length for d in self.distributed_masses if d.x_start <= x <= d.x_end)
        )

    def breakpoints(self) -> np.ndarray:
        """Coordinates (m) where properties may change: span ends, segment and mass limits."""
        return self._breakpoints

    @cached_property
    def _breakpoints(self) -> np.ndarray:
        """:meth:`breakpoints`, once per model (read-only: the fields are frozen)."""
        pts = [*self.span_ends]
        for g in self.segments:
            pts += [g.x_start, g.x_end]
        for d in self.distributed_masses:
            pts += [d.x_start, d.x_end]
        pts += [p.x for p in self.point_masses]
        out = _unique_points(np.asarray(pts, dtype=float))
        out.setflags(write=False)
        return out


def _unique_points(x: np.ndarray) -> np.ndarray:
    """Sorted coordinates with points closer than the geometric tolerance merged."""
    x = np.sort(np.asarray(x, dtype=float))
    if x.size == 0:
        return x
    keep = np.concatenate([[True], np.diff(x) > _GEOM_TOL])
    return x[keep]


# ------------------------------------------------------------------ element formulas


def element_stiffness(flexural_stiffness: float, length: float) -> np.ndarray:
    """Euler-Bernoulli beam element stiffness (N/m, N, N*m), DOFs (w1, theta1, w2, theta2).

    ``K_e = EI/L^3 [[12, 6L, -12, 6L], [6L, 4L^2, -6L, 2L^2], [-12, -6L, 12, -6L],
    [6L, 2L^2, -6L, 4L^2]]``; Przemieniecki (1968), Eq. 5.116.
    """
    L = length
    return (flexural_stiffness / L**3) * np.array(
        [
            [12.0, 6 * L, -12.0, 6 * L],
            [6 * L, 4 * L**2, -6 * L, 2 * L**2],
            [-12.0, -6 * L, 12.0, -6 * L],
            [6 * L, 2 * L**2, -6 * L, 4 * L**2],
        ]
    )


def element_consistent_mass(mass_per_length: float, length: float) -> np.ndarray:
    """Consistent mass matrix of the Hermite beam element (kg, kg*m, kg*m^2).

    ``M_e = mL/420 [[156, 22L, 54, -13L], [22L, 4L^2, 13L, -3L^2], [54, 13L, 156, -22L],
    [-13L, -3L^2, -22L, 4L^2]]``; Przemieniecki (1968), Eq. 11.33.
    """
    L = length
    return (mass_per_length * L / 420.0) * np.array(
        [
            [156.0, 22 * L, 54.0, -13 * L],
            [22 * L, 4 * L**2, 13 * L, -3 * L**2],
            [54.0, 13 * L, 156.0, -22 * L],
            [-13 * L, -3 * L**2, -22 * L, 4 * L**2],
        ]
    )


def element_lumped_mass(mass_per_length: float, length: float) -> np.ndarray:
    """HRZ-lumped mass matrix of the beam element: ``m L diag(1/2, L^2/78, 1/2, L^2/78)``.

    Diagonal of the consistent matrix scaled so the translational terms sum to ``m L``
    (Hinton, Rock & Zienkiewicz, Earthq. Eng. Struct. Dyn. 4, 1976; Cook et al. 2002,
    Section 11.3). Keeps ``M`` positive definite.
    """
    L = length
    return mass_per_length * L * np.diag([0.5, L**2 / 78.0, 0.5, L**2 / 78.0])


def hermite_shape_functions(xi: np.ndarray, length: np.ndarray | float) -> np.ndarray:
    """Cubic Hermite shape functions ``N_1..N_4`` at ``xi = (x - x_1)/L`` in [0, 1].

    ``N1 = 1 - 3xi^2 + 2xi^3, N2 = L (xi - 2xi^2 + xi^3), N3 = 3xi^2 - 2xi^3,
    N4 = L (xi^3 - xi^2)``; ``w(x) = N @ (w1, theta1, w2, theta2)``. Returns shape
    ``xi.shape + (4,)``.
    """
    xi = np.asarray(xi, dtype=float)
    L = np.asarray(length, dtype=float)
    x2, x3 = xi * xi, xi * xi * xi
    return np.stack(
        [1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (x3 - x2)], axis=-1
    )


def hermite_shape_derivatives(xi: np.ndarray, length: np.ndarray | float) -> np.ndarray:
    """``dN/dx`` of :func:`hermite_shape_functions` (1/m for N1, N3; - for N2, N4)."""
    xi = np.asarray(xi, dtype=float)
    L = np.asarray(length, dtype=float)
    x2 = xi * xi
    return np.stack(
        [(-6 * xi + 6 * x2) / L, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / L, 3 * x2 - 2 * xi],
        axis=-1,
    )


# --------------------------------------------------------------------------- mesh


@dataclass(frozen=True, eq=False)
class Mesh:
    """Nodes and elements of a beam model.

    Attributes
    ----------
    model : BeamModel
    nodes : ndarray
        Node coordinates (m), increasing; DOFs ``2 i`` (w) and ``2 i + 1`` (theta) at node i.
    flexural_stiffness, mass_per_length : ndarray
        Per element (N*m^2, kg/m; mass includes distributed added mass).
    elements_per_span : int or None
        The requested count (``None`` when a maximum length was given).
    restrained : ndarray
        Sorted full-numbering indices of the restrained DOFs.
    """

    model: BeamModel
    nodes: np.ndarray
    flexural_stiffness: np.ndarray
    mass_per_length: np.ndarray
    elements_per_span: int | None
    restrained: np.ndarray
    free: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        keep = np.ones(2 * self.nodes.size, dtype=bool)
        keep[self.restrained] = False
        object.__setattr__(self, "free", np.flatnonzero(keep))  # sorted, as setdiff1d

    @property
    def n_elements(self) -> int:
        return self.nodes.size - 1

    @cached_property
    def lengths(self) -> np.ndarray:
        """Element lengths (m)."""
        return np.diff(self.nodes)

    def node_index(self, x: float) -> int:
        """Index of the node at ``x`` (m); ValueError if there is none."""
        i = int(np.argmin(np.abs(self.nodes - x)))
        if abs(self.nodes[i] - x) > 1e-6:
            raise ValueError(f"no mesh node at x = {x} m")
        return i

    def locate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Element index and local coordinate ``xi`` in [0, 1] of points ``x`` (m)."""
        x = np.asarray(x, dtype=float)
        total = self.nodes[-1]
        if x.size and (x.min() < -_GEOM_TOL or x.max() > total + _GEOM_TOL):
            raise ValueError(f"points must lie on the beam, 0 <= x <= {total} m")
        # np.minimum/np.maximum: np.clip's values, with less per-call overhead
        e = np.searchsorted(self.nodes, x, side="right") - 1
        e = np.minimum(np.maximum(e, 0), self.n_elements - 1)
        L = self.lengths[e]
        xi = np.minimum(np.maximum((x - self.nodes[e]) / L, 0.0), 1.0)
        return e, xi

    def expand(self, u_free: np.ndarray) -> np.ndarray:
        """Full-numbering DOF values from free-DOF values (restrained DOFs zero).

        ``u_free`` has shape ``(n_free,)`` or ``(n_free, k)``; the result has
        ``2 * n_nodes`` rows, DOFs ``2 i`` (w) and ``2 i + 1`` (theta) at node i.
        """
        u_free = np.asarray(u_free)
        full = np.zeros((2 * self.nodes.size, *u_free.shape[1:]), dtype=u_free.dtype)
        full[self.free] = u_free
        return full

    def field_at(self, x: np.ndarray, u_full: np.ndarray, derivative: int = 0) -> np.ndarray:
        """Hermite field ``w(x)`` (or ``w'(x)``) at points ``x`` (m) from full-numbering DOFs.

        Same values as ``interpolation(x, derivative) @ u_free`` without building the
        matrix: the four DOF values of the element holding each point are weighted by
        :func:`hermite_shape_functions` (or :func:`hermite_shape_derivatives`).
        ``u_full`` (from :meth:`expand`) has shape ``(2 n_nodes,)`` or ``(2 n_nodes, k)``;
        the result has shape ``(len(x),)`` or ``(len(x), k)``.
        """
        if derivative not in (0, 1):
            raise ValueError(f"derivative must be 0 or 1, got {derivative!r}")
        e, xi = self.locate(np.atleast_1d(np.asarray(x, dtype=float)))
        shape = hermite_shape_functions if derivative == 0 else hermite_shape_derivatives
        return _weighted_dofs(shape(xi, self.lengths[e]), np.asarray(u_full), e)

    def weighted_dofs(
        self, weights: np.ndarray, u_full: np.ndarray, elements: np.ndarray
    ) -> np.ndarray:
        """``sum_j weights[:, j] u_full[2 e + j]`` for points in the elements ``e``: any
        per-point weights of the element's four DOFs (shape functions, or shape functions
        times a load), on full-numbering DOF values ``u_full`` (2 n_nodes, k)."""
        runs = _element_runs(elements)
        if runs is not None and u_full.ndim == 2:
            return _weighted_dofs_by_run(weights, u_full, elements, runs)
        return _weighted_dofs(weights, u_full, elements)

    def field_and_slope_at(
        self, x: np.ndarray, u_full: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(w(x), w'(x))`` of :meth:`field_at`, locating the points once."""
        e, xi = self.locate(np.atleast_1d(np.asarray(x, dtype=float)))
        L, u_full = self.lengths[e], np.asarray(u_full)
        n, dn = hermite_shape_functions(xi, L), hermite_shape_derivatives(xi, L)
        runs = _element_runs(e)
        if runs is not None and u_full.ndim == 2:
            return _weighted_dofs_by_run(n, u_full, e, runs), _weighted_dofs_by_run(
                dn, u_full, e, runs
            )
        return _weighted_dofs(n, u_full, e), _weighted_dofs(dn, u_full, e)

    def interpolation(self, x: np.ndarray, derivative: int = 0) -> sp.csr_matrix:
        """Sparse ``G`` (len(x) by n_free) with ``w(x) = G @ u_free`` (or ``w'(x)``).

        Built from the Hermite shape functions of the element containing each point; the
        transpose distributes a point load ``F`` at ``x`` into consistent nodal loads
        ``G.T @ F`` (work-equivalent, not snapped to a node).
        """
        if derivative not in (0, 1):
            raise ValueError(f"derivative must be 0 or 1, got {derivative!r}")
        import scipy.sparse as sp

        x = np.atleast_1d(np.asarray(x, dtype=float))
        e, xi = self.locate(x)
        L = self.lengths[e]
        n = hermite_shape_functions(xi, L) if derivative == 0 else hermite_shape_derivatives(xi, L)
        cols_full = _element_dofs(e)
        full_to_free = -np.ones(2 * self.nodes.size, dtype=int)
        full_to_free[self.free] = np.arange(self.free.size)
        cols = full_to_free[cols_full]
        rows = np.repeat(np.arange(x.size), 4).reshape(-1, 4)
        keep = cols >= 0
        return sp.csr_matrix((n[keep], (rows[keep], cols[keep])), shape=(x.size, self.free.size))


def _element_dofs(elements: np.ndarray) -> np.ndarray:
    """Full-numbering DOFs ``(w1, theta1, w2, theta2)`` of each element, shape (n, 4)."""
    return 2 * np.asarray(elements)[:, None] + np.arange(4)[None, :]


def _weighted_dofs(n: np.ndarray, u_full: np.ndarray, elements: np.ndarray) -> np.ndarray:
    """``sum_j n[:, j] u_full[2 e + j]``: shape-function weights (len(x), 4) on the DOF values
    of each point's element ``e``; one row gather per local DOF (no (len(x), 4, k) array)."""
    n = n.reshape(n.shape + (1,) * (u_full.ndim - 1))
    out = n[:, 0] * np.take(u_full, 2 * elements, axis=0)
    for j in (1, 2, 3):
        out += n[:, j] * np.take(u_full, 2 * elements + j, axis=0)
    return out


#: Points per element run above which :func:`_weighted_dofs_by_run` is used.
_RUN_MIN_POINTS = 16


def _element_runs(elements: np.ndarray) -> np.ndarray | None:
    """Start indices of the runs of equal element index (plus the end), when the points come
    element by element (a walker's path) in runs of :data:`_RUN_MIN_POINTS` on average; else
    None."""
    if elements.size < 2 or np.any(np.diff(elements) < 0):
        return None
    starts = np.flatnonzero(np.diff(elements)) + 1
    if elements.size < _RUN_MIN_POINTS * (starts.size + 1):
        return None
    return np.concatenate([[0], starts, [elements.size]])


def _weighted_dofs_by_run(
    n: np.ndarray, u_full: np.ndarray, elements: np.ndarray, runs: np.ndarray
) -> np.ndarray:
    """:func:`_weighted_dofs` for points in runs of one element: one (run, 4) @ (4, k)
    product per run on the element's four DOF rows (same sums, no row gathers)."""
    out = np.empty((n.shape[0], u_full.shape[1]), dtype=np.result_type(n, u_full))
    for a, b in zip(runs[:-1], runs[1:], strict=True):
        d = 2 * int(elements[a])
        np.matmul(n[a:b], u_full[d : d + 4], out=out[a:b])
    return out


def _sub_intervals(a: float, b: float, n: int) -> np.ndarray:
    """``n + 1`` equally spaced coordinates from a to b."""
    return np.linspace(a, b, n + 1)


def _properties_at_points(model: BeamModel, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised :meth:`BeamModel.properties_at` plus :meth:`BeamModel.added_mass_at` at
    element mid-points ``x`` (m): ``(E*I, structural + added mass per length)``.

    Span values first, then the segments in reverse order (so the first matching segment
    wins, as in ``properties_at``), then the distributed added masses summed.
    """
    ends = model.span_ends
    i = np.searchsorted(ends, x + _GEOM_TOL, side="right") - 1
    i = np.minimum(np.maximum(i, 0), len(model.spans) - 1)  # np.clip, cheaper
    ei = np.array([s.flexural_stiffness for s in model.spans])[i]
    mass = np.array([s.mass_per_length for s in model.spans])[i]
    for g in reversed(model.segments):
        on = (g.x_start <= x) & (x <= g.x_end)
        ei[on], mass[on] = g.flexural_stiffness, g.mass_per_length
    added = np.zeros_like(mass)
    for d in model.distributed_masses:
        added += np.where((d.x_start <= x) & (x <= d.x_end), d.mass_per_length, 0.0)
    return ei, mass + added


def mesh_beam(
    model: BeamModel,
    *,
    elements_per_span: int | None = None,
    max_element_length: float | None = None,
    extra_nodes: Sequence[float] = (),
) -> Mesh:
    """Mesh the beam with equal-length elements within every stretch between mesh points.

    Mesh points (always nodes): span ends, segment and distributed-mass limits, point
    masses and ``extra_nodes`` (response points, stationary load positions). A stretch
    of length ``a`` inside a span of length ``L_s`` gets ``ceil(n a / L_s)`` elements for
    ``elements_per_span = n`` (so at least ``n`` per span), or ``ceil(a / h_max)`` for
    ``max_element_length = h_max``. Give at most one of the two; with neither,
    :data:`DEFAULT_ELEMENTS_PER_SPAN` applies.
    """
    if elements_per_span is not None and max_element_length is not None:
        raise ValueError("give elements_per_span or max_element_length, not both")
    if max_element_length is None and elements_per_span is None:
        elements_per_span = DEFAULT_ELEMENTS_PER_SPAN
    if elements_per_span is not None and (
        not isinstance(elements_per_span, (int, np.integer)) or elements_per_span < 1
    ):
        raise ValueError(f"elements_per_span must be an integer >= 1, got {elements_per_span!r}")
    if max_element_length is not None:
        _check_positive("max_element_length (m)", max_element_length)
    total = model.total_length
    extra = np.asarray(extra_nodes, dtype=float).ravel()
    if extra.size and (extra.min() < -_GEOM_TOL or extra.max() > total + _GEOM_TOL):
        raise ValueError(f"extra nodes {extra.tolist()} must lie on the beam [0, {total}] m")
    extra = np.minimum(np.maximum(extra, 0.0), total)
    pts = _unique_points(np.concatenate([model.breakpoints(), extra]))
    ends = model.span_ends
    nodes = [np.array([0.0])]
    for a, b in zip(pts[:-1].tolist(), pts[1:].tolist(), strict=True):
        if elements_per_span is not None:
            s = int(np.searchsorted(ends, 0.5 * (a + b))) - 1
            ls = model.spans[min(max(s, 0), len(model.spans) - 1)].length
            n = max(1, math.ceil(elements_per_span * (b - a) / ls - 1e-9))
        else:
            n = max(1, math.ceil((b - a) / max_element_length - 1e-9))
        nodes.append(_sub_intervals(a, b, n)[1:])
    x = np.concatenate(nodes)
    mid = 0.5 * (x[:-1] + x[1:])
    ei, mass = _properties_at_points(model, mid)
    restrained = []
    for xs, s in zip(ends, model.supports, strict=True):
        i = int(np.argmin(np.abs(x - xs)))
        rw, rt = SUPPORT_TYPES[s]
        if rw:
            restrained.append(2 * i)
        if rt:
            restrained.append(2 * i + 1)
    return Mesh(
        model=model,
        nodes=x,
        flexural_stiffness=ei,
        mass_per_length=mass,
        elements_per_span=elements_per_span,
        restrained=np.array(sorted(restrained), dtype=int),
    )


# ---------------------------------------------------------------------- assembly


@dataclass(frozen=True, eq=False)
class FeSystem:
    """Assembled, constrained system ``M u'' + K u = f`` on the free DOFs.

    Held as the element-matrix triplets (row, column, K entry, M entry) on the free DOFs,
    duplicates summed when a matrix is formed: dense (:meth:`dense`, what the dense
    eigensolver and the Newmark check use) or sparse (:attr:`stiffness`, :attr:`mass`,
    built on first use, so scipy.sparse is imported only by large models).

    Attributes
    ----------
    mesh : Mesh
    rows, cols : ndarray
        Free-DOF indices of each entry.
    k_values, m_values : ndarray
        Stiffness (N/m-type) and mass (kg-type) entries.
    n_dof : int
        Free DOFs.
    mass_matrix : str
        ``"consistent"`` or ``"lumped"``.
    """

    mesh: Mesh
    rows: np.ndarray
    cols: np.ndarray
    k_values: np.ndarray
    m_values: np.ndarray
    n_dof: int
    mass_matrix: str

    def _sparse(self, values: np.ndarray) -> sp.csr_matrix:
        import scipy.sparse as sp

        shape = (self.n_dof, self.n_dof)
        return sp.csr_matrix((values, (self.rows, self.cols)), shape=shape)

    @cached_property
    def stiffness(self) -> sp.csr_matrix:
        """Reduced stiffness matrix (sparse CSR)."""
        return self._sparse(self.k_values)

    @cached_property
    def mass(self) -> sp.csr_matrix:
        """Reduced mass matrix (sparse CSR)."""
        return self._sparse(self.m_values)

    def dense(self, values: np.ndarray) -> np.ndarray:
        """The (n_dof, n_dof) matrix of ``values`` (``k_values`` or ``m_values``)."""
        a = np.zeros(self.n_dof * self.n_dof)
        np.add.at(a, self.rows * self.n_dof + self.cols, values)
        return a.reshape(self.n_dof, self.n_dof)


def assemble(mesh: Mesh, mass_matrix: str = "consistent") -> FeSystem:
    """Assemble the global stiffness and mass matrices and remove the restrained DOFs.

    Point masses are added to the deflection DOF of their node (a mesh node by
    construction). ``mass_matrix`` is ``"consistent"`` (:func:`element_consistent_mass`)
    or ``"lumped"`` (:func:`element_lumped_mass`).
    """
    if mass_matrix not in MASS_MATRICES:
        raise ValueError(f"mass_matrix {mass_matrix!r} unknown; valid: {list(MASS_MATRICES)}")
    element_mass = element_consistent_mass if mass_matrix == "consistent" else element_lumped_mass
    n_full = 2 * mesh.nodes.size
    L = mesh.lengths
    ke = _element_stack(element_stiffness(1.0, 1.0), mesh.flexural_stiffness / L**3, L)
    me = _element_stack(element_mass(1.0, 1.0), mesh.mass_per_length * L, L)
    dofs = _element_dofs(np.arange(mesh.n_elements))
    rows = [np.repeat(dofs, 4, axis=1).ravel()]
    cols = [np.tile(dofs, (1, 4)).ravel()]
    kv, mv = [ke.ravel()], [me.ravel()]
    for p in mesh.model.point_masses:
        d = 2 * mesh.node_index(p.x)
        rows.append(np.array([d]))
        cols.append(np.array([d]))
        kv.append(np.array([0.0]))
        mv.append(np.array([p.mass]))
    # restrained rows and columns are dropped before the matrices are built
    full_to_free = -np.ones(n_full, dtype=int)
    full_to_free[mesh.free] = np.arange(mesh.free.size)
    r, c = full_to_free[np.concatenate(rows)], full_to_free[np.concatenate(cols)]
    keep = (r >= 0) & (c >= 0)
    kv_, mv_ = np.concatenate(kv)[keep], np.concatenate(mv)[keep]
    return FeSystem(mesh, r[keep], c[keep], kv_, mv_, int(mesh.free.size), mass_matrix)


def _element_stack(unit: np.ndarray, scale: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Element matrices (n_elements, 4, 4) ``scale_e D(L_e) unit D(L_e)``, vectorised.

    Every element matrix of this module is of that form with ``unit`` its value for unit
    property and length and ``D(L) = diag(1, L, 1, L)`` (the rotation DOFs carry one
    power of L): ``K_e = EI/L^3 D K_1 D`` and ``M_e = m L D M_1 D`` (consistent or lumped).
    """
    d = np.ones((lengths.size, 4))
    d[:, 1::2] = lengths[:, None]
    return (scale[:, None, None] * d[:, :, None] * d[:, None, :]) * unit
