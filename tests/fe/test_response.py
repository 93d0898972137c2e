"""MDF response (footcheck.fe.response): closed forms, integrator bounds, start-up, convergence.

References: Clough & Penzien, Dynamics of Structures, 2nd ed., Ch. 12 (modal
superposition); Chopra, Dynamics of Structures, Sections 3.2 (resonance build-up) and
5.4 (Newmark accuracy); paper Table 5 (GSDF moving load F(t) sin(pi t / t_d)).
"""

import math

import numpy as np
import pytest

from footcheck.dynamics.peaks import peak_abs
from footcheck.dynamics.sdof import (
    ClosedFormResponse,
    HarmonicForce,
    Oscillator,
    steady_state_duration,
)
from footcheck.fe.beam import BeamModel, PointMass
from footcheck.fe.hermite_hold import hold_time_step, phi_functions
from footcheck.fe.newmark import newmark_response
from footcheck.fe.response import (
    ConvergenceError,
    converge_mesh,
    mdf_response,
    moving_response,
    stationary_response,
)
from footcheck.fe.walking_force import half_cosine_ramp
from footcheck.loads.walking import Harmonic, WalkingLoad, murray_table2, murray_table3

EI, M, L = 2.05e11 * 0.003734776, 829.0, 15.0  # paper's 15 m bridge (Table 4)
ZETA = 0.01
BRIDGE = BeamModel.uniform(L, EI, M)
LOAD = murray_table2()


def f1_exact() -> float:
    """Simply supported f1 = pi/(2L^2) sqrt(EI/m) (Hz)."""
    return math.pi / (2 * L**2) * math.sqrt(EI / M)


# ------------------------------------------------------------------ small formulas


def test_small_formulas():
    # ln(1000)/(zeta omega); h = (384 tol)^(1/4)/Omega; ramp r(0)=0, r(T/2)=1/2, r(T)=1.
    assert steady_state_duration(0.01, 10.0) == pytest.approx(math.log(1000) / 0.1)
    assert hold_time_step(50.0, 1e-4) == pytest.approx((384e-4) ** 0.25 / 50.0)
    assert np.allclose(half_cosine_ramp(np.array([0.0, 0.5, 1.0, 3.0]), 1.0), [0, 0.5, 1, 1])


@pytest.mark.parametrize("z", [0.3 + 0.2j, -0.05 + 0.9j, 0.99j, 1.01j, -2.0 + 15.0j])
def test_phi_functions_match_closed_forms(z):
    # phi_1 = (e^z - 1)/z, phi_2 = (e^z - 1 - z)/z^2, phi_3 = (e^z - 1 - z - z^2/2)/z^3,
    # phi_4 = (e^z - 1 - z - z^2/2 - z^3/6)/z^4 (series branch |z| < 1, recurrence above;
    # the direct forms lose ~eps/|z|^4 -> tolerance 1e-9 here).
    e = np.exp(z)
    expected = [
        (e - 1) / z,
        (e - 1 - z) / z**2,
        (e - 1 - z - z**2 / 2) / z**3,
        (e - 1 - z - z**2 / 2 - z**3 / 6) / z**4,
    ]
    assert np.allclose(phi_functions(z), expected, rtol=1e-9, atol=0)


# ------------------------------------------------------------------ stationary


def test_resonant_single_harmonic_reaches_steady_state_amplitude():
    # One harmonic A cos(omega_1 t) at mid-span, in resonance with mode 1. Steady-state
    # modal acceleration amplitude phi(x_p) A / (2 zeta) (unit modal mass), so
    # a(L/2) = phi(L/2)^2 A / (2 zeta) = A / (2 zeta m_bar) = A / (zeta m L) with
    # m_bar = mL/2 (Chopra Eq. 3.2.x: amplification 1/(2 zeta) at resonance). From rest
    # the envelope is 1 - exp(-zeta omega t); at the default duration it is 0.999:
    # tolerance 0.2 % (measured -0.07 %).
    a = 0.5 * 700.0
    one = WalkingLoad(700.0, (Harmonic(1, 0.5, 0.0),), (1.6, 2.2))
    fe_f1 = stationary_response(BRIDGE, one, 1.0, elements_per_span=32).frequencies[0]
    r = stationary_response(BRIDGE, one, fe_f1, elements_per_span=32)
    assert r.n_modes == 1
    assert r.peak_acceleration == pytest.approx(a / (ZETA * M * L), rel=2e-3)
    assert r.integrator == "closed-form"
    # build-up: one period in, the response is far below the steady state
    assert np.max(np.abs(r.acceleration[0, r.time < 1 / fe_f1])) < 0.1 * r.peak_acceleration


def test_stationary_matches_gsdf_closed_form_at_midspan():
    # With only mode 1 the MDF is exactly the GSDF of the FE mode: m_bar = 1/phi_1(L/2)^2,
    # omega_1 from the FE. Both use the same exact closed form, so the peaks agree to the
    # peak-search tolerance (1e-9 s in time -> ~1e-8 relative): tolerance 1e-6.
    r = stationary_response(BRIDGE, LOAD, 2.2, elements_per_span=32, n_modes=1)
    from footcheck.fe.beam import assemble, mesh_beam
    from footcheck.fe.modal import modal_analysis

    b = modal_analysis(
        assemble(mesh_beam(BRIDGE, elements_per_span=32, extra_nodes=[L / 2])), n_modes=1
    )
    m_bar = 1.0 / b.shape_at(L / 2)[0, 0] ** 2
    amp, omg, phs = LOAD.components(2.2)
    cf = ClosedFormResponse(Oscillator(m_bar, b.omega[0], ZETA), HarmonicForce(amp, omg, phs))
    expected, _ = peak_abs(cf.acceleration, np.linspace(0, r.time[-1], 40001))
    assert r.peak_acceleration == pytest.approx(expected, rel=1e-6)


def test_off_centre_response_and_two_points():
    # Symmetry: walker at x and response at L - x equals walker at L - x and response
    # at x (Maxwell-Betti reciprocity for the modal sum phi_n(x_p) phi_n(x_r)); exact.
    a = stationary_response(
        BRIDGE, LOAD, 2.0, position=4.0, response_points=[11.0, 7.5], duration=5.0
    )
    b = stationary_response(
        BRIDGE, LOAD, 2.0, position=11.0, response_points=[4.0, 7.5], duration=5.0
    )
    assert a.peaks[0] == pytest.approx(b.peaks[0], rel=1e-9)
    assert a.peak_acceleration == max(a.peaks)
    assert a.acceleration.shape == (2, a.time.size)


# ---------------------------------------------------------------------- moving


@pytest.mark.parametrize("tol", [1e-4, 1e-2])
def test_moving_integrator_within_stated_bound_of_exact_gsdf(tol):
    # Simply supported span, mode 1 only: p_1(t) = phi_1(v t) F(t) with
    # phi_1 = sin(pi x / L)/sqrt(m_bar) -> the paper's Table 5 moving GSDF load
    # F(t) sin(pi t / t_d), t_d = L/v, which ClosedFormResponse integrates exactly via
    # HarmonicForce.sine_modulated. The FOH integrator's peak error is bounded by
    # force_tolerance (Omega_max h)^2/12 (measured 0.58 tol); mode-shape error 1e-5.
    fs = 2.2
    r = moving_response(
        BRIDGE,
        LOAD,
        fs,
        n_modes=1,
        elements_per_span=32,
        free_vibration_time=0.0,
        force_tolerance=tol,
    )
    v = murray_table3()(fs)
    t_d = L / v
    m_bar = M * L / 2
    amp, omg, phs = LOAD.components(fs)
    cf = ClosedFormResponse(
        Oscillator(m_bar, 2 * math.pi * r.frequencies[0], ZETA),
        HarmonicForce(amp, omg, phs).sine_modulated(math.pi / t_d),
    )
    expected, when = peak_abs(cf.acceleration, np.linspace(0, t_d, 20001))
    assert r.integrator == "hermite-hold-exact"
    assert r.speed == pytest.approx(v)
    assert r.peak_acceleration == pytest.approx(expected, rel=tol + 2e-5)
    assert abs(r.peak_acceleration / expected - 1) > 1e-3 * tol  # the bound is not vacuous
    assert r.time_of_peak == pytest.approx(when, abs=0.5)


def test_moving_load_uses_consistent_loads_not_nodal_snapping():
    # Coarse mesh (4 elements, nodes every 3.75 m), mode 1 only. With consistent nodal
    # loads p_1(t) = phi_1(v t) F(t), phi_1 the Hermite cubic in each element, which is
    # within ~1e-3 of the sine, so the peak matches the exact GSDF (same omega_1 as the FE,
    # m_bar = mL/2) within 0.2 % (measured 0.05 %). Snapping the load to the nearest node
    # makes p_1 piecewise constant in x; measured that way the peak is 0.7 % low, outside
    # the tolerance.
    fs = 2.2
    r = moving_response(BRIDGE, LOAD, fs, n_modes=1, elements_per_span=4, free_vibration_time=0.0)
    assert r.n_elements == 4
    t_d = L / murray_table3()(fs)
    amp, omg, phs = LOAD.components(fs)
    cf = ClosedFormResponse(
        Oscillator(M * L / 2, 2 * math.pi * r.frequencies[0], ZETA),
        HarmonicForce(amp, omg, phs).sine_modulated(math.pi / t_d),
    )
    expected, _ = peak_abs(cf.acceleration, np.linspace(0, t_d, 20001))
    assert r.peak_acceleration == pytest.approx(expected, rel=2e-3)


# ------------------------------------------------------------------- start-up


OFF_RESONANCE = 1.6  # Hz: harmonics 1.6 ... 6.4 Hz, all off f1 = 6.71 Hz -> start-up visible


@pytest.mark.parametrize("startup", ["cutoff", "ramp"])
def test_startup_treatment_makes_peak_mesh_independent(startup):
    # Eq. 1 starts with F(0) = 0.5 P. With the cut-off (or the ramp) the peak must not
    # change by more than 0.1 % between 8, 16, 32 and 64 elements.
    peaks = [
        stationary_response(
            BRIDGE, LOAD, OFF_RESONANCE, elements_per_span=n, duration=8.0, startup=startup
        ).peak_acceleration
        for n in (8, 16, 32, 64)
    ]
    assert np.ptp(peaks) <= 1e-3 * peaks[-1]


def test_without_startup_treatment_peak_grows_with_mesh():
    # All modes and a jump: each mode adds phi_n(x_p) phi_n(x_r) F(0) (= 2 F(0)/(mL) for
    # odd modes at mid-span) to the initial acceleration, so more elements -> larger peak.
    # This is why the treatment exists; the difference is far above 0.1 %.
    peaks = [
        stationary_response(
            BRIDGE, LOAD, OFF_RESONANCE, elements_per_span=n, duration=0.5, startup="none"
        ).peak_acceleration
        for n in (4, 8)
    ]
    treated = stationary_response(BRIDGE, LOAD, OFF_RESONANCE, duration=0.5).peak_acceleration
    assert peaks[1] > 1.2 * peaks[0]
    assert peaks[0] > 1.2 * treated


# -------------------------------------------------------------------- Newmark


def test_newmark_full_system_converges_to_modal_stationary():
    # Same problem (load projected on the kept modes); average-acceleration Newmark has
    # period error (omega h)^2/12 -> the peak error must fall ~4x per halving of dt and
    # reach < 0.1 % at h = 5e-4 s (measured 0.06 %).
    ref = stationary_response(BRIDGE, LOAD, 2.2, duration=3.0, elements_per_span=8)
    errs = []
    for dt in (4e-3, 2e-3, 1e-3, 5e-4):
        nm = newmark_response(BRIDGE, LOAD, 2.2, dt=dt, duration=3.0, elements_per_span=8)
        errs.append(abs(nm.peak_acceleration / ref.peak_acceleration - 1))
    assert all(a > 2.5 * b for a, b in zip(errs[:-1], errs[1:], strict=False))
    assert errs[-1] < 1e-3
    assert nm.integrator == "newmark"


def test_newmark_full_system_all_modes_moving_ramped():
    # Full system with every mode (n_modes = all, so no projection), modal damping matrix,
    # ramped load, moving walker, response at quarter span where modes 1 and 2 both act.
    # The modal solution uses the same modes; Newmark converges to it: < 0.2 % at 5e-4 s.
    bridge = BeamModel.uniform(L, EI, M, point_masses=(PointMass(5.0, 500.0),))
    kw = dict(
        response_points=[L / 4],
        elements_per_span=4,
        startup="ramp",
        n_modes=6,
        speed=4.0,
        free_vibration_time=0.5,
    )
    ref = moving_response(bridge, LOAD, 2.0, **kw)
    errs = [
        abs(
            newmark_response(bridge, LOAD, 2.0, case="moving", dt=dt, **kw).peak_acceleration
            / ref.peak_acceleration
            - 1
        )
        for dt in (2e-3, 5e-4)
    ]
    assert errs[1] < errs[0]
    assert errs[1] < 2e-3


# ----------------------------------------------------------------- convergence


def test_convergence_loop_doubles_until_tolerance():
    r = mdf_response(BRIDGE, LOAD, 2.2, "stationary")
    ns = [n for n, _ in r.convergence]
    assert ns == [4 * 2**k for k in range(len(ns))]
    (_, a), (_, b) = r.convergence[-2:]
    assert abs(b - a) <= 1e-3 * b
    assert r.elements_per_span == ns[-1]
    assert r.n_elements >= ns[-1]
    assert r.startup == "cutoff"


def test_convergence_failure_is_loud():
    with pytest.raises(ConvergenceError, match="not converged"):
        converge_mesh(
            lambda n: stationary_response(BRIDGE, LOAD, 2.2, elements_per_span=n, duration=2.0),
            start=4,
            max_elements_per_span=4,
        )


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: stationary_response(BRIDGE, LOAD, 2.0, startup="soft"), "valid"),
        (lambda: mdf_response(BRIDGE, LOAD, 2.0, "running"), "valid"),
        (lambda: stationary_response(BRIDGE, LOAD, 2.0, damping=[0.01], n_modes=3), "damping"),
        (lambda: newmark_response(BRIDGE, LOAD, 2.0, dt=0.0), "dt"),
        (lambda: mdf_response(BRIDGE, LOAD, 2.0, "moving", elements_per_span=8), "loop"),
    ],
)
def test_bad_options_raise(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize(
    ("spans", "supports", "startup"),
    [
        ([20.0, 30.0, 20.0], ["pinned", "roller", "roller", "pinned"], "cutoff"),
        ([6.0, 30.0, 6.0], ["free", "pinned", "roller", "free"], "ramp"),  # free-end fades
    ],
)
def test_more_modes_added_to_a_record_equal_the_whole_analysis(spans, supports, startup):
    # Modal superposition is linear: the added modes' response on the same record, added
    # to the base's, is the response with all of them (to round-off, 1e-12).
    import footcheck.fe.response as response

    model = BeamModel.uniform(spans, EI, M, supports)
    kw = dict(startup=startup, response_points=[spans[0] / 2, sum(spans) / 2], damping=0.012)
    base = moving_response(model, LOAD, 1.87, elements_per_span=8, **kw)
    whole = moving_response(model, LOAD, 1.87, elements_per_span=8, cutoff_hz=26.4, **kw)
    analyses = dict(response.ANALYSES)
    try:  # the whole analysis must not be re-run
        response.ANALYSES["moving"] = None
        more = response.with_more_modes(base, model, LOAD, cutoff_hz=26.4, **kw)
    finally:
        response.ANALYSES.update(analyses)
    assert more.n_modes == whole.n_modes > base.n_modes
    assert more.peak_acceleration == pytest.approx(whole.peak_acceleration, rel=1e-12)
    assert np.allclose(more.peaks, whole.peaks, rtol=1e-12, atol=0.0)
    scale = np.abs(whole.acceleration).max()
    assert np.abs(more.acceleration - whole.acceleration).max() <= 1e-12 * scale


def test_more_modes_falls_back_to_the_whole_analysis_when_the_step_changes():
    # With a cut-off below the default one the wider set brings modes that set the time
    # step (highest mode below the default cut-off), so the records differ: whole analysis.
    model = BeamModel.uniform([20.0, 30.0, 20.0], EI, M, ["pinned", "roller", "roller", "pinned"])
    base = moving_response(model, LOAD, 1.87, elements_per_span=8, cutoff_hz=6.0)
    from footcheck.fe.response import with_more_modes

    more = with_more_modes(base, model, LOAD, cutoff_hz=12.0)
    whole = moving_response(model, LOAD, 1.87, elements_per_span=8, cutoff_hz=12.0)
    assert more.dt == whole.dt != base.dt
    assert more.peak_acceleration == whole.peak_acceleration


def test_output_grid_samples_every_mode_while_alive():
    # 12 samples per period of the load throughout, and of every mode above it while its
    # free vibration lives (ln(1000)/(zeta omega), Chopra Section 3.2); no more samples than
    # one grid per mode would take.
    from footcheck.fe.response import SAMPLES_PER_PERIOD, _output_grid

    freqs = np.array([3.0, 9.0, 13.1, 13.2, 13.25, 20.0])
    zeta = np.array([0.01, 0.01, 0.012, 0.01, 0.02, 0.03])
    f_load, duration = 8.0, 30.0
    t = _output_grid(freqs, zeta, f_load, duration)
    steps = np.diff(t)
    assert t[0] == 0.0 and t[-1] == duration
    assert steps.max() <= 1.0 / (SAMPLES_PER_PERIOD * f_load) * (1 + 1e-12)
    union = 1 + duration * SAMPLES_PER_PERIOD * f_load
    for f, z in zip(freqs, zeta, strict=True):
        if f <= f_load:
            continue
        alive = min(duration, steady_state_duration(z, 2 * math.pi * f))
        inside = t[t <= alive]
        assert np.diff(inside).max() <= 1.0 / (SAMPLES_PER_PERIOD * f) * (1 + 1e-12)
        union += alive * SAMPLES_PER_PERIOD * f
    assert t.size <= union


@pytest.mark.parametrize(
    "model, kw",
    [
        (BRIDGE, {}),
        (BRIDGE, {"position": 4.0, "response_points": [4.0, 7.5]}),
        (
            BeamModel.uniform(
                [20.0, 30.0], 2.05e11 * 0.02524986, 1103.0, ["pinned", "roller", "roller"]
            ),
            {"elements_per_span": 8, "damping": [0.01, 0.02]},
        ),
        (
            BeamModel.uniform(
                [6.0, 30.0, 6.0], 2.05e11 * 0.02524986, 1103.0, ["free", "pinned", "roller", "free"]
            ),
            {"elements_per_span": 8, "cutoff_hz": 26.4},
        ),
        (BRIDGE, {"startup": "ramp", "ramp_time": 0.8}),
    ],
    ids=["span", "two points", "two spans", "cantilevers", "ramp"],
)
def test_stationary_peaks_equal_each_stationary_response(model, kw):
    # One call for many step frequencies, sampled on the grid of the highest load
    # frequency of the batch (at least as fine as each record's own): both refine the same
    # exact closed form, whose sampled peak the refinement leaves within ~1e-9 relative
    # (footcheck.dynamics.peaks), so they agree to 1e-8.
    from footcheck.fe.response import stationary_peaks

    fs = np.array([1.6, 1.73, 1.8734, 1.9, 2.2])
    got = stationary_peaks(model, LOAD, fs, **kw)
    want = [stationary_response(model, LOAD, f, **kw).peak_acceleration for f in fs]
    assert got == pytest.approx(want, rel=1e-8)
