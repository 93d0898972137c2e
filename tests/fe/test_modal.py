"""Modal analysis (footcheck.fe.modal) against Euler-Bernoulli closed forms.

f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI / m)   (Clough & Penzien, Dynamics of Structures,
2nd ed., Table 18-1; Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1):
simply supported beta_n L = n pi, fixed-fixed 4.73004, cantilever 1.87510,
fixed-pinned 3.92660.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from footcheck.basis import resolve_design_basis
from footcheck.dynamics.damping import ModeDamping
from footcheck.fe.beam import BeamModel, PointMass, assemble, mesh_beam
from footcheck.fe.modal import (
    DENSE_MAX_DOF,
    count_below,
    default_cutoff_hz,
    modal_analysis,
    solve_modes,
)
from footcheck.loads.walking import murray_table2

EI, M, L = 2.05e11 * 0.003734776, 829.0, 15.0  # paper's 15 m bridge (Table 4)


def eb_frequency(beta_l: float, length: float = L) -> float:
    """f = (beta L)^2 / (2 pi L^2) sqrt(EI/m) (Hz)."""
    return beta_l**2 / (2 * math.pi * length**2) * math.sqrt(EI / M)


def basis(supports, spans=L, **mesh):
    return modal_analysis(assemble(mesh_beam(BeamModel.uniform(spans, EI, M, supports), **mesh)))


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_simply_supported_frequencies_at_default_mesh(n):
    # f_n = n^2 pi / (2 L^2) sqrt(EI/m). Default mesh (16 elements): Hermite frequency
    # error ~ (n pi / N_e)^4 / 1440 <= 6.3e-4 for n = 5; tolerance 0.1 %.
    f = basis("pinned").frequencies[n - 1]
    assert f == pytest.approx(n**2 * math.pi / (2 * L**2) * math.sqrt(EI / M), rel=1e-3)


@pytest.mark.parametrize(
    ("supports", "beta_l"), [(("fixed", "fixed"), 4.730041), (("fixed", "free"), 1.875104)]
)
def test_clamped_and_cantilever_fundamental(supports, beta_l):
    # beta_1 L of cosh(bL)cos(bL) = 1 (fixed-fixed) and = -1 (cantilever); tolerance 0.1 %
    # (measured error at 16 elements: 5e-6 and 1e-7).
    assert basis(supports).frequencies[0] == pytest.approx(eb_frequency(beta_l), rel=1e-3)


def test_two_equal_continuous_spans():
    # Mode 1 of two equal spans is antisymmetric: zero moment over the middle support, so
    # each span vibrates as a simply supported span, f1 = pi/(2L^2) sqrt(EI/m). Mode 2 is
    # symmetric: zero slope at the middle support, each span is fixed-pinned,
    # beta L = 3.92660. Tolerance 0.1 %.
    f = basis("pinned", spans=[L, L]).frequencies
    assert f[0] == pytest.approx(eb_frequency(math.pi), rel=1e-3)
    assert f[1] == pytest.approx(eb_frequency(3.926602), rel=1e-3)


@pytest.mark.parametrize("supports", [("pinned", "pinned"), ("fixed", "free")])
def test_consistent_mass_converges_monotonically_from_above(supports):
    # Consistent mass + conforming elements = Rayleigh-Ritz on nested spaces (each mesh
    # refines the previous one), so f1 decreases with refinement and bounds the exact value.
    beta_l = math.pi if supports[1] == "pinned" else 1.875104
    exact = eb_frequency(beta_l)
    f = [basis(supports, elements_per_span=n).frequencies[0] for n in (1, 2, 4, 8, 16, 32)]
    assert all(a > b for a, b in zip(f[:-1], f[1:], strict=False))
    assert all(x > exact * (1 - 1e-7) for x in f)  # 1e-7: beta_L constant given to 7 digits


def test_lumped_mass_converges_too():
    f = modal_analysis(
        assemble(mesh_beam(BeamModel.uniform(L, EI, M), elements_per_span=32), "lumped"),
        n_modes=1,
    ).frequencies[0]
    assert f == pytest.approx(eb_frequency(math.pi), rel=1e-3)


def test_modes_are_mass_normalised_and_m_orthogonal():
    b = basis("pinned")
    m = b.system.mass.toarray()
    k = b.system.stiffness.toarray()
    assert np.allclose(b.shapes.T @ m @ b.shapes, np.eye(b.n_modes), atol=1e-10)
    assert np.allclose(
        b.shapes.T @ k @ b.shapes, np.diag(b.omega**2), rtol=1e-9, atol=1e-9 * b.omega[-1] ** 2
    )


def test_mode_shape_between_nodes_matches_sine():
    # Mass-normalised exact mode: phi_1 = sqrt(2/(mL)) sin(pi x / L) since
    # int_0^L m sin^2 = mL/2. Hermite interpolation at points inside elements: shape
    # error ~ (h/L)^4, tolerance 1e-4 of the amplitude at 16 elements.
    b = basis("pinned")
    x = np.array([0.37, 2.9, 7.1, 7.5, 11.3, 14.2])
    amp = math.sqrt(2 / (M * L))
    assert np.allclose(b.shape_at(x)[:, 0], amp * np.sin(np.pi * x / L), atol=1e-4 * amp)
    slope = b.shape_at(x, derivative=1)[:, 0]
    assert np.allclose(slope, amp * np.pi / L * np.cos(np.pi * x / L), atol=1e-3 * amp * np.pi / L)


def test_default_cutoff_is_one_and_a_half_times_highest_harmonic():
    # 1.5 x 4 x 2.2 Hz (paper, Table 2: fourth harmonic up to 8.8 Hz).
    assert default_cutoff_hz(murray_table2()) == pytest.approx(13.2)


def test_mode_selection_by_cutoff_and_count():
    # 35 m paper bridge: f1 = 3.24 Hz, f2 = 4 f1 = 12.98 Hz, f3 = 9 f1 = 29.2 Hz, so a
    # 13.2 Hz cut-off keeps 2 modes; a cut-off below f1 still keeps the first mode.
    sys35 = assemble(mesh_beam(BeamModel.uniform(35.0, 2.05e11 * 0.038357, 1228.0)))
    assert modal_analysis(sys35, cutoff_hz=13.2).n_modes == 2
    assert modal_analysis(sys35, cutoff_hz=1.0).n_modes == 1
    assert modal_analysis(sys35, n_modes=4).n_modes == 4
    with pytest.raises(ValueError, match="not both"):
        modal_analysis(sys35, n_modes=2, cutoff_hz=13.2)


def test_fe_first_mode_reproduces_paper_table5_for_simple_span():
    # Paper Table 5: m_bar = mL/2, omega_1 = sqrt(pi^4 EI / (m L^4)), psi = sin(pi x/L).
    # m_bar = 1/max|phi_1|^2 = mL/2 for the mass-normalised sine. A point mass of 0 kg
    # keeps the mechanics of the simple span but sends the design basis down its FE path
    # (the sin shape is used only for a bare uniform span); 64 elements, tolerance 0.1 %.
    beam = BeamModel.uniform(L, EI, M, point_masses=(PointMass(3.0, 0.0),))
    d = resolve_design_basis(beam, ModeDamping(0.01), cutoff_hz=13.2)
    first = d.first_mode
    assert first.source.startswith("FE mode 1")
    assert first.modal_mass_kg == pytest.approx(M * L / 2, rel=1e-3)
    assert first.omega == pytest.approx(math.sqrt(math.pi**4 * EI / (M * L**4)), rel=1e-3)
    assert first.psi_walker == pytest.approx(1.0, abs=1e-4)  # walker at mid-span
    x = np.array([1.0, 4.0, 7.5, 12.0])
    phi = d.modal_basis.shape_at(x)[:, 0] / d.modal_basis.shape_at(L / 2)[0, 0]
    assert np.allclose(phi, np.sin(np.pi * x / L), atol=1e-4)


# --------------------------------------------------------------- large models (sparse path)


def twelve_spans(elements_per_span=64):
    """12 equal continuous 40 m spans on pinned/roller supports: 1525 free DOFs at 64
    elements per span, above DENSE_MAX_DOF, so the lowest modes come from the sparse path."""
    model = BeamModel.uniform([40.0] * 12, EI, M, ["pinned"] + ["roller"] * 12)
    return assemble(mesh_beam(model, elements_per_span=elements_per_span))


def test_sturm_count_equals_dense_count():
    # Sylvester's law of inertia: negative pivots of K - s M = eigenvalues below s. Shifts
    # at the midpoints between consecutive dense eigenvalues (no pivot near zero there).
    s = assemble(mesh_beam(BeamModel.uniform([15.0, 20.0, 15.0], EI, M), elements_per_span=8))
    w = solve_modes(s)[0]
    for n in (1, 2, 7, 20, 40):
        lam = 0.5 * (w[n - 1] ** 2 + w[n] ** 2)
        assert count_below(s, lam) == n
    assert count_below(s, 0.5 * w[0] ** 2) == 0


def test_sparse_modes_equal_dense_modes():
    # The same eigenproblem, solved two ways: frequencies agree to solver round-off
    # (tolerance 1e-7, measured 2.5e-9 at 1525 DOFs), the shapes are the same vectors up to
    # sign (|phi_sparse^T M phi_dense| = 1) and mass-normalised.
    s = twelve_spans()
    assert s.n_dof > DENSE_MAX_DOF
    w, phi = solve_modes(s)
    b = modal_analysis(s, cutoff_hz=13.2)
    assert b.n_modes == int(np.count_nonzero(w <= 2 * math.pi * 13.2))
    assert np.allclose(b.omega, w[: b.n_modes], rtol=1e-7)
    m = s.mass
    cross = np.abs(np.einsum("ij,ij->j", b.shapes, m @ phi[:, : b.n_modes]))
    assert np.allclose(cross, 1.0, atol=1e-8)
    assert np.allclose(b.shapes.T @ (m @ b.shapes), np.eye(b.n_modes), atol=1e-10)
    assert np.allclose(modal_analysis(s, n_modes=5).omega, w[:5], rtol=1e-7)


def test_sparse_path_is_the_same_on_every_run():
    # ARPACK starts from a random vector unless given one: footcheck gives a fixed one, so
    # two solutions of the same large model (fresh processes, as two runs of the CLI) are
    # bit-identical and a rerun's report is byte-identical (footcheck.provenance)
    import subprocess
    import sys

    here = str(Path(__file__).parent)
    code = (
        f"import sys; sys.path.insert(0, {here!r}); from test_modal import twelve_spans; "
        "from footcheck.fe.modal import modal_analysis; "
        "b = modal_analysis(twelve_spans(), cutoff_hz=6.0); "
        "print(b.omega.tobytes().hex(), b.shapes.tobytes().hex()[:4000])"
    )
    runs = [
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        for _ in range(2)
    ]
    assert runs[0].stdout == runs[1].stdout


def test_sparse_path_first_mode_of_equal_spans_is_simply_supported():
    # N equal continuous spans: the lowest mode alternates in sign from span to span with
    # zero moment over every support, so each span vibrates as a simply supported one,
    # f1 = pi/(2 L^2) sqrt(EI/m) (as in the two-span test above). Tolerance 0.1 %.
    f1 = modal_analysis(twelve_spans(), n_modes=1).frequencies[0]
    assert f1 == pytest.approx(eb_frequency(math.pi, 40.0), rel=1e-3)


@pytest.mark.parametrize(
    "model",
    [
        BeamModel.uniform([15.0, 20.0, 15.0], EI, M),
        BeamModel.uniform(20.0, EI, M, ("fixed", "free")),
    ],
)
def test_numpy_cholesky_reduction_equals_lapack_sygvd(model):
    # generalised_eigh (numpy, Cholesky reduction) against scipy's LAPACK *sygvd on the same
    # K, M: both err by about eps lambda_max, i.e. eps kappa relative on the lowest modes,
    # kappa = lambda_max / lambda_min ~ 1e8 here: eigenvalues to 1e-8 relative (measured
    # 3e-10 and 1e-9), every vector M-orthonormal to 1e-9 and the lowest 20 the same
    # vectors up to sign (|x_a^T M x_b| = 1 to 1e-8)
    sla = pytest.importorskip("scipy.linalg")
    from footcheck.fe.modal import generalised_eigh

    s = assemble(mesh_beam(model, elements_per_span=24))
    k, m = s.dense(s.k_values), s.dense(s.m_values)
    lam, x = generalised_eigh(k, m)
    ref_lam, ref_x = sla.eigh(k, m)
    assert np.allclose(lam, ref_lam, rtol=1e-8, atol=0.0)
    assert np.allclose(x.T @ m @ x, np.eye(lam.size), atol=1e-9)
    low = slice(0, 20)
    cross = np.abs(np.einsum("ij,ij->j", x[:, low], m @ ref_x[:, low]))
    assert np.allclose(cross, 1.0, atol=1e-8)
