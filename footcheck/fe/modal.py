"""Undamped modal analysis of the assembled beam: ``K phi = omega^2 M phi``.

Solvers. Up to :data:`DENSE_MAX_DOF` free DOFs, or when every mode is wanted, the dense
symmetric-definite generalised eigensolver (:func:`generalised_eigh`: the Cholesky reduction of
LAPACK ``*sygv``, with numpy, so a small bridge never imports scipy): milliseconds, every mode
exact to round-off. Larger models (many spans, fine meshes) that
need only the lowest modes (a count or a cut-off) use shift-invert Lanczos around
``sigma = 0`` on the sparse matrices (ARPACK via :func:`scipy.sparse.linalg.eigsh`), whose
cost grows about linearly with the DOFs for a fixed number of modes. The set found is
certified complete by a Sturm sequence count: by Sylvester's law of inertia the number of
eigenvalues below ``s`` equals the number of negative pivots of ``K - s M = L D L^T``
(Bathe, *Finite Element Procedures*, 1996, Chapter 11, Sturm sequence check), computed on
the band of the matrix (half-bandwidth 3 for this beam's DOF ordering). If the count
disagrees or ARPACK fails, the dense solve is used.

Normalisation: mode shapes are **mass-normalised**, ``phi_n^T M phi_n = 1`` (kg^-1/2
units per DOF) and ``phi_m^T M phi_n = 0`` for m != n, so the modal mass is 1 and the
modal equation is ``q_n'' + 2 zeta_n omega_n q_n' + omega_n^2 q_n = phi_n^T f(t)``.
The sign is fixed so that the largest deflection entry of each mode is positive.

Mode selection: the first ``n_modes`` modes, or every mode with ``f_n <= cutoff_hz``
(at least the first). The default cut-off is 1.5 times the highest load-harmonic
frequency that the walking range can produce (:func:`default_cutoff_hz`).
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from footcheck.fe.beam import FeSystem
from footcheck.loads.walking import WalkingLoad

#: Cut-off = CUTOFF_FACTOR x highest harmonic frequency (modelling choice, see docs).
CUTOFF_FACTOR = 1.5

#: Systems with more free DOFs than this solve for the wanted modes only (sparse path).
#: The crossover counts scipy.sparse.linalg's import, which only the sparse path makes:
#: measured on 2 cores (2026-12-22), the dense solve takes 0.034 / 0.065 / 0.108 /
#: 0.24 s at 373 / 493 / 600 / 800 DOFs, the sparse one ~0.04 s plus 0.2 s for the import
#: once per process; at 500 the dense path is the cheaper for up to about 8 such models in
#: one run (12 x 40 m spans, 493 DOFs: 1.50-1.79 -> 1.38-1.56 s for the whole process)
DENSE_MAX_DOF = 500


def default_cutoff_hz(load: WalkingLoad, factor: float = CUTOFF_FACTOR) -> float:
    """Modal cut-off frequency (Hz) = ``factor * i_max * f_s,max``.

    ``i_max`` is the highest harmonic order and ``f_s,max`` the top of the walking
    step-frequency range (paper, Table 2: 1.5 * 4 * 2.2 Hz = 13.2 Hz). Using the range
    top rather than the chosen ``f_s`` keeps the mode set independent of ``f_s``.
    """
    i_max = max(h.order for h in load.harmonics)
    return factor * i_max * load.step_range[1]


def natural_frequency_hz(omega: np.ndarray | float) -> np.ndarray | float:
    """``f = omega / (2 pi)`` (Hz) from circular frequency (rad/s)."""
    return np.asarray(omega) / (2.0 * math.pi)


@dataclass(frozen=True, eq=False)
class ModalBasis:
    """Modes kept for the response.

    Attributes
    ----------
    system : FeSystem
    omega : ndarray
        Circular natural frequencies (rad/s), increasing.
    shapes : ndarray
        Mass-normalised mode shapes on the free DOFs, one per column
        (``shapes.T @ M @ shapes = I``).
    """

    system: FeSystem
    omega: np.ndarray
    shapes: np.ndarray

    @property
    def frequencies(self) -> np.ndarray:
        """Natural frequencies (Hz)."""
        return natural_frequency_hz(self.omega)

    @property
    def n_modes(self) -> int:
        return self.omega.size

    def shape_at(self, x: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """Mode-shape values ``phi_n(x)`` (or slopes) at points ``x`` (m), shape (len(x), n_modes).

        Hermite interpolation inside the element holding each point (exact for the FE
        displacement field), evaluated directly on the element DOF values
        (:meth:`footcheck.fe.beam.Mesh.field_at`).
        """
        return self.system.mesh.field_at(np.atleast_1d(x), self.full_shapes, derivative)

    @cached_property
    def full_shapes(self) -> np.ndarray:
        """Mode shapes on all DOFs of the mesh (restrained DOFs zero), one per column."""
        return self.system.mesh.expand(self.shapes)

    def shape_function(self, n: int = 0) -> Callable[[np.ndarray], np.ndarray]:
        """Callable ``x -> phi_n(x)`` for mode index ``n`` (0 = fundamental)."""
        if not 0 <= n < self.n_modes:
            raise ValueError(f"mode index {n} outside 0..{self.n_modes - 1}")

        def phi(x: np.ndarray) -> np.ndarray:
            return self.shape_at(x)[:, n].reshape(np.shape(x))

        return phi


def solve_modes(system: FeSystem) -> tuple[np.ndarray, np.ndarray]:
    """All modes ``(omega (rad/s), mass-normalised shapes)`` of ``system``, dense solve."""
    k = system.dense(system.k_values)
    m = system.dense(system.m_values)
    lam, vec = generalised_eigh(k, m)
    return _signed(system, lam, vec)


def generalised_eigh(k: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every eigenpair of ``K x = lambda M x``, K symmetric, M symmetric positive definite.

    Golub & Van Loan, *Matrix Computations* (4th ed., 2013), Section 8.7.2: with
    ``M = L L^T`` (Cholesky), ``A = L^-1 K L^-T`` is symmetric with the same eigenvalues and
    ``x = L^-T y`` for its eigenvectors ``y`` (the reduction LAPACK ``*sygv`` performs).
    Returns ascending ``lambda`` and M-orthonormal ``x`` (one per column).
    """
    l_inv = np.linalg.inv(np.linalg.cholesky(m))
    a = l_inv @ k @ l_inv.T
    lam, y = np.linalg.eigh(0.5 * (a + a.T))
    return lam, l_inv.T @ y


#: Dense solutions per system (identity): every mode selection of one mesh shares them.
_DENSE_SOLUTIONS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _all_modes(system: FeSystem) -> tuple[np.ndarray, np.ndarray]:
    """:func:`solve_modes` of ``system``, once per system (read-only arrays, shared)."""
    found = _DENSE_SOLUTIONS.get(system)
    if found is None:
        found = solve_modes(system)
        for a in found:
            a.setflags(write=False)
        _DENSE_SOLUTIONS[system] = found
    return found


def _signed(system: FeSystem, lam: np.ndarray, vec: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(omega, shapes)`` with the largest deflection entry of each shape positive."""
    lam = np.clip(lam, 0.0, None)  # round-off below zero for a stable system is noise
    w_rows = np.flatnonzero(system.mesh.free % 2 == 0)  # deflection DOFs 2 i
    defl = vec[w_rows] if w_rows.size else vec
    sign = np.sign(defl[np.argmax(np.abs(defl), axis=0), np.arange(vec.shape[1])])
    sign[sign == 0] = 1.0
    return np.sqrt(lam), vec * sign


def count_below(system: FeSystem, lam: float) -> int | None:
    """Number of eigenvalues ``omega^2`` of ``system`` below ``lam`` (rad^2/s^2), or None.

    Sturm sequence count: the negative pivots of ``L D L^T = K - lam M`` (no pivoting, on
    the band of the matrix). None when a pivot is too close to zero to trust its sign
    (``lam`` within round-off of an eigenvalue).
    """
    n = system.n_dof
    low = system.rows >= system.cols
    r, c = system.rows[low], system.cols[low]
    v = system.k_values[low] - lam * system.m_values[low]
    b = int((r - c).max()) if r.size else 0
    band = np.zeros((b + 1, n))  # band[d, j] = A[j + d, j]
    np.add.at(band, (r - c, c), v)
    scale = float(np.abs(band[0]).max()) or 1.0
    ab = band.T.tolist()  # rows of python floats: the loop is n * b^2 scalar operations
    diag = [0.0] * n
    lcol = [[0.0] * (b + 1) for _ in range(n)]  # lcol[j][d] = L[j + d, j]
    negative = 0
    for j in range(n):
        dj = ab[j][0]
        for d in range(1, min(b, j) + 1):
            k = j - d
            dj -= lcol[k][d] ** 2 * diag[k]
        if abs(dj) <= 1e-12 * scale:
            return None
        diag[j] = dj
        negative += dj < 0.0
        for d in range(1, min(b, n - 1 - j) + 1):
            # L[i, j] = (A[i, j] - sum_k L[i, k] L[j, k] D[k]) / D[j] with i = j + d
            acc = ab[j][d]
            for e in range(d + 1, b + 1):
                k = j - (e - d)  # column k < j with both L[i, k] and L[j, k] in the band
                if k < 0:
                    break
                acc -= lcol[k][e] * lcol[k][e - d] * diag[k]
            lcol[j][d] = acc / dj
    return negative


def _lowest_modes(
    system: FeSystem, n_modes: int | None, lam_cut: float | None
) -> tuple[np.ndarray, np.ndarray] | None:
    """The lowest modes by shift-invert Lanczos: the first ``n_modes``, or every mode with
    ``omega^2 <= lam_cut`` (at least one); certified by :func:`count_below`. None if the
    sparse path cannot give them (the caller then solves densely)."""
    from scipy.sparse.linalg import ArpackError, ArpackNoConvergence, eigsh

    n = system.n_dof
    k = n_modes if n_modes is not None else 8
    kk, mm = system.stiffness.tocsc(), system.mass.tocsc()
    # ARPACK's own start vector is random: a fixed one makes a rerun's report byte-identical
    v0 = np.random.default_rng(0).standard_normal(kk.shape[0])
    while True:
        want = min(k + 1, n - 2)  # one more than needed: the gap above the set is checked
        if want < k:
            return None
        try:
            lam, vec = eigsh(kk, k=want, M=mm, sigma=0.0, which="LM", v0=v0)
        except (ArpackError, ArpackNoConvergence, RuntimeError, ValueError):
            return None
        order = np.argsort(lam)
        lam, vec = lam[order], vec[:, order]
        if n_modes is None and lam[-1] <= lam_cut:
            k *= 2  # the cut-off lies beyond the modes found: ask for more
            continue
        keep = n_modes if n_modes is not None else max(1, int(np.count_nonzero(lam <= lam_cut)))
        # every eigenvalue below the midpoint of the gap above the kept set was found
        found = count_below(system, 0.5 * (lam[keep - 1] + lam[keep]))
        if found != keep:
            return None
        vec = vec[:, :keep]
        vec = vec / np.sqrt(np.einsum("ij,ij->j", vec, mm @ vec))  # phi^T M phi = 1
        return _signed(system, lam[:keep], vec)


def modal_analysis(
    system: FeSystem,
    *,
    n_modes: int | None = None,
    cutoff_hz: float | None = None,
) -> ModalBasis:
    """Natural frequencies and mass-normalised modes to keep.

    Parameters
    ----------
    system : FeSystem
        Assembled model.
    n_modes : int, optional
        Keep the first ``n_modes`` modes.
    cutoff_hz : float, optional
        Keep every mode with ``f <= cutoff_hz`` (Hz), at least the first.
        Give at most one of ``n_modes`` and ``cutoff_hz``; with neither, all modes.

    Above :data:`DENSE_MAX_DOF` free DOFs only the wanted modes are computed (module
    docstring); the result is the same set to solver round-off.
    """
    if n_modes is not None and cutoff_hz is not None:
        raise ValueError("give n_modes or cutoff_hz, not both")
    if cutoff_hz is not None and not cutoff_hz > 0:
        raise ValueError(f"cutoff_hz must be > 0, got {cutoff_hz!r}")
    if system.n_dof > DENSE_MAX_DOF and (
        cutoff_hz is not None or (n_modes is not None and 1 <= n_modes < system.n_dof - 2)
    ):
        lam_cut = None if cutoff_hz is None else (2.0 * math.pi * cutoff_hz) ** 2
        found = _lowest_modes(system, n_modes, lam_cut)
        if found is not None:
            return ModalBasis(system, *found)
    omega, shapes = _all_modes(system)
    if n_modes is not None:
        if not 1 <= n_modes <= omega.size:
            raise ValueError(f"n_modes must be in 1..{omega.size} for this mesh, got {n_modes}")
        keep = n_modes
    elif cutoff_hz is not None:
        keep = max(1, int(np.count_nonzero(omega <= 2.0 * math.pi * cutoff_hz)))
    else:
        keep = omega.size
    return ModalBasis(system, omega[:keep], shapes[:, :keep])


def generalised_mass(phi_at_response: float) -> float:
    """``m_bar = phi^T M phi / phi(x_r)^2 = 1 / phi(x_r)^2`` (kg) for a mass-normalised mode.

    The FE counterpart of the paper's Table 5 ``m L / 2``; the design basis uses it with
    ``x_r`` the largest deflection of the mode (:mod:`footcheck.basis`).

    Clough & Penzien, *Dynamics of Structures*, 2nd ed., Section 8-3 (generalised
    coordinate equal to the deflection at x_r). For a simply supported span,
    ``phi_1 = sqrt(2/(mL)) sin(pi x/L)`` and at mid-span ``m_bar = mL/2``, the paper's
    Table 5 value.
    """
    if phi_at_response == 0.0:
        raise ValueError("the mode has a node at the response point; no GSDF there")
    return 1.0 / phi_at_response**2
