"""The moving walker for many step frequencies at once (moving_peaks) against the scalar path.

What is claimed (footcheck.fe.response.moving_peaks): each step frequency keeps the speed,
time step, record length, modal-load samples, recurrence and peak refinement (same
candidates) of its own moving_response; only the grouping of the arithmetic differs (the
block length of the batch's recurrence is set by its fastest-decaying record, the sums over
modes run in another order), so each peak equals moving_response(...).peak_acceleration to
round-off: 1e-11 relative allows the ~1e-13 of the a^m powers over a block
(footcheck.dynamics.recurrence) with margin. Layouts: a simple span, three continuous spans,
a main span with cantilevered (free) ends (force fades); full and ranking accuracy, the ramp,
several response points and per-mode damping. The pieces are checked on their own against
independent references: the ragged-row refinement against refine_peak row by row, and the
side-by-side hold against one hold per record.
"""

import numpy as np
import pytest

import footcheck.fe.response as response
from footcheck.dynamics.peaks import refine_peak
from footcheck.fe.beam import BeamModel
from footcheck.fe.hermite_hold import HermiteHold
from footcheck.fe.peaks import refine_own_rows
from footcheck.fe.response import moving_peaks, moving_response, with_more_modes
from footcheck.loads.walking import murray_table2

EI, M = 2.05e11 * 0.02524986, 1103.0  # paper's 30 m section (Table 4)
LOAD = murray_table2()
SPAN = BeamModel.uniform([30.0], EI, M, ["pinned", "roller"])
THREE = BeamModel.uniform([20.0, 30.0, 20.0], EI, M, ["pinned", "roller", "roller", "pinned"])
CANTILEVERS = BeamModel.uniform([6.0, 30.0, 6.0], EI, M, ["free", "pinned", "roller", "free"])
RANKING = {"force_tolerance": 3e-4, "resolve_modes": False}  # fe_path.ranking_options
FS = np.array([1.6, 1.7377, 1.8921, 1.89215, 1.95, 2.2])
ROUND_OFF = 1e-11


@pytest.mark.parametrize(
    "model, kw",
    [
        (SPAN, {"elements_per_span": 16} | RANKING),
        (SPAN, {"elements_per_span": 8, "response_points": [7.5, 15.0]}),
        (THREE, {"elements_per_span": 8, "damping": [0.01, 0.015, 0.02]} | RANKING),
        (THREE, {"elements_per_span": 8, "startup": "ramp", "ramp_time": 0.8}),
        (CANTILEVERS, {"elements_per_span": 8} | RANKING),
        (CANTILEVERS, {"elements_per_span": 8, "response_points": [0.0, 21.0, 42.0]}),
    ],
    ids=["span ranking", "span two points", "3 spans ranking", "3 spans ramp", "cantilevers",
         "cantilever tips"],
)  # fmt: skip
def test_moving_peaks_equal_each_moving_response(model, kw):
    got = moving_peaks(model, LOAD, FS, **kw)
    want = np.array([moving_response(model, LOAD, f, **kw).peak_acceleration for f in FS])
    assert np.all(want > 0)
    assert np.abs(got / want - 1.0).max() <= ROUND_OFF


def test_moving_peaks_of_a_large_batch_run_one_response_each(monkeypatch):
    # above KEEP_SAMPLES values the batch is moving_response per step frequency: equal
    kw = {"elements_per_span": 8} | RANKING
    monkeypatch.setattr(response, "KEEP_SAMPLES", 100)
    got = moving_peaks(THREE, LOAD, FS[:3], **kw)
    want = [moving_response(THREE, LOAD, f, **kw).peak_acceleration for f in FS[:3]]
    assert got.tolist() == want
    assert moving_peaks(THREE, LOAD, [], **kw).size == 0


def test_moving_peaks_ramp_longer_than_a_crossing_is_refused():
    with pytest.raises(ValueError, match="ramp_time"):
        moving_peaks(SPAN, LOAD, [1.8], startup="ramp", ramp_time=100.0)


def test_ragged_rows_refined_as_refine_peak_on_each_record():
    # Records of different lengths and steps side by side (padding ignored): each row's
    # result is refine_peak's on that row's own samples and function (the reference).
    rng = np.random.default_rng(3)
    steps = np.array([0.05, 0.031, 0.042])
    lengths = np.array([200, 333, 150])
    freq = rng.uniform(1.0, 2.0, (3, 3))

    def record(j, t):
        return sum(np.sin(2 * np.pi * freq[j, i] * t + i) * (1 + 0.3 * i) for i in range(3))

    n = lengths.max()
    times = np.arange(n)[None, :] * steps[:, None]
    y = np.array([record(j, times[j]) for j in range(3)])
    y[0, lengths[0] :] = 1e3  # padding: must not count

    def fun(t_rows):
        return np.array([record(j, t_rows[j]) for j in range(3)])

    peaks, whens = refine_own_rows(fun, times, y, n_valid=lengths)
    for j in range(3):
        t_j = times[j, : lengths[j]]
        v, when = refine_peak(lambda t, j=j: record(j, t), t_j, record(j, t_j))
        assert peaks[j] == pytest.approx(v, rel=1e-14)
        assert whens[j] == pytest.approx(when, rel=1e-14)


def test_side_by_side_hold_equals_one_hold_per_record():
    # Two records with their own steps and lengths in one hold (one oscillator per record
    # and mode): the grid and the intra-step accelerations equal those of separate holds.
    omega, zeta = np.array([9.0, 21.0]), np.array([0.01, 0.02])
    steps, lengths = np.array([0.004, 0.0055]), np.array([801, 600])
    w = np.array([[1.0, -0.5]])

    def force(h):
        def loads(k):
            t = np.asarray(k) * h
            p = np.sin(np.outer(t, [11.0, 23.0]))
            d = np.array([11.0, 23.0]) * np.cos(np.outer(t, [11.0, 23.0]))
            return p, d, d

        return loads

    n = lengths.max()
    parts = [force(h)(np.arange(n)) for h in steps]
    both = [np.concatenate([part[i] for part in parts], axis=1) for i in range(3)]
    hold, grid = HermiteHold.run_blocks(
        np.tile(omega, 2), np.tile(zeta, 2), np.repeat(steps, 2), n,
        lambda k: tuple(b[k] for b in both), np.kron(np.eye(2), w), block=256,
    )  # fmt: skip
    rng = np.random.default_rng(5)
    ends = (lengths - 1) * steps
    t_rows = np.stack([np.sort(rng.uniform(0, end, 40)) for end in ends])
    q = hold.modal_acceleration_rows(t_rows, np.array([[0, 1], [2, 3]]), np.repeat(lengths, 2))
    for j, (h, m) in enumerate(zip(steps, lengths, strict=True)):
        one, one_grid = HermiteHold.run_blocks(omega, zeta, h, int(m), force(h), w)
        scale = np.abs(one_grid).max()
        assert np.abs(grid[j, :m] - one_grid[0]).max() <= 1e-12 * scale
        want = one.modal_acceleration(t_rows[j])
        assert np.abs(q[j] - want).max() <= 1e-12 * np.abs(want).max()
    with pytest.raises(ValueError, match="samples"):
        HermiteHold(omega, zeta, 0.004, force(0.004), hold.eta[:, :2]).modal_acceleration_rows(
            t_rows[:1], np.array([[0, 1]])
        )


def test_more_modes_that_add_none_return_the_base_record():
    # a cut-off that keeps the same modes: the whole analysis would repeat base's own
    # (same mesh, modes, step and samples), so base is returned as it is, without a run
    base = moving_response(SPAN, LOAD, 1.87, elements_per_span=8, cutoff_hz=13.2)
    whole = moving_response(SPAN, LOAD, 1.87, elements_per_span=8, cutoff_hz=14.0)
    assert whole.n_modes == base.n_modes
    analyses = dict(response.ANALYSES)
    try:
        response.ANALYSES["moving"] = None
        more = with_more_modes(base, SPAN, LOAD, cutoff_hz=14.0)
    finally:
        response.ANALYSES.update(analyses)
    assert more is base
    assert more.peak_acceleration == pytest.approx(whole.peak_acceleration, rel=1e-12)


@pytest.mark.parametrize(
    "model", [SPAN, THREE, CANTILEVERS], ids=["span", "3 spans", "cantilevers"]
)
def test_element_cubics_are_the_hermite_interpolation_of_the_modes(model):
    # The walker's modal loads read the modes as cubics per element (Horner's rule); the
    # reference is the mesh's own Hermite interpolation (Mesh.field_at, the shape functions
    # on the element DOFs): same polynomial, so equal to round-off (1e-12 of the largest).
    from footcheck.fe.response import fe_modes
    from footcheck.fe.walking_force import deck_modal_loads, walker_force

    _, basis = fe_modes(model, (), 8, None, "consistent", None, 13.2)
    t = np.sort(np.random.default_rng(7).uniform(0.0, model.total_length / 1.5, 400))
    p, d = deck_modal_loads(basis, LOAD, 1.8, 1.5, t, model.total_length / 1.5, "cutoff", 1.0)
    env = None
    if model is CANTILEVERS:  # fades at both free ends, as deck_modal_loads applies them
        from footcheck.fe.walking_force import free_end_fades, half_cosine_fade

        env = half_cosine_fade(t, 0.0, model.total_length / 1.5, free_end_fades(basis, 1.8, True))
    f, df = walker_force(LOAD, 1.8, t, "cutoff", 1.0, True, env)
    x = 1.5 * t
    phi, slope = basis.shape_at(x), basis.shape_at(x, derivative=1)
    want_p, want_d = phi * f[:, None], phi * df[:, None] + slope * (1.5 * f)[:, None]
    assert np.abs(p - want_p).max() <= 1e-12 * np.abs(want_p).max()
    assert np.abs(d - want_d).max() <= 1e-12 * np.abs(want_d).max()


def test_harmonic_sum_on_a_grid_phasor_is_eq1_and_its_derivative():
    # F = P sum alpha_i cos(2 pi i f_s t + phi_i) (paper, Eq. 1: WalkingLoad.force) and
    # F' = -P sum alpha_i 2 pi i f_s sin(...), written out here; the grid phasor
    # exp(j w h k) = exp(j w t_k) to the phase rounding (~eps w t, 1e-13 at 90 s).
    from footcheck.fe.walking_force import grid_phasor, harmonic_sum_and_derivative

    f_s, h, start, n = 1.87, 0.0123, 37, 7000
    t = np.arange(start, start + n) * h
    z = grid_phasor(2 * np.pi * f_s * h, start, n)
    assert np.abs(z - np.exp(2j * np.pi * f_s * t)).max() <= 1e-12
    want = LOAD.force(t, f_s)
    want_d = -sum(
        LOAD.amplitude(g)
        * 2
        * np.pi
        * g.order
        * f_s
        * np.sin(2 * np.pi * g.order * f_s * t + g.phase)
        for g in LOAD.harmonics
    )
    for phasor in (None, z):
        got, got_d = harmonic_sum_and_derivative(LOAD, f_s, t, phasor)
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()
        assert np.abs(got_d - want_d).max() <= 1e-12 * np.abs(want_d).max()
