"""Pseudo-force response spectrum of one stationary walker; paper, Section 2.5 and Fig. 3.

The ordinate at natural frequency ``f`` and damping ratio ``zeta`` is (paper, Eq. 4)::

    F(f, zeta) = max over f_s of  max_{0 <= t <= T} |a(t)| * m_bar

where ``a`` is the acceleration of the GSDF ``m_bar a + c v + k x = P sum_i alpha_i
cos(2 pi i f_s t + phi_i)`` started from rest. ``F`` does not depend on ``m_bar``, so it
is computed for unit mass. The step frequency ``f_s`` is the worst one in the walking
range (rule ``worst``) or the resonant one of
:func:`footcheck.loads.step_frequency.resonant_step_frequency` (rule ``resonant``).

The peak from rest is computed by :func:`footcheck.spectrum.kernel.periodic_peak` (closed
form, stroboscopic sampling, analytic slow-beat extremes, rigorous tail bound, Newton
polish); the worst ``f_s`` by a coarse grid holding every resonance ``f/i`` and both
range ends, then a zoom around the two best candidates down to ``step_tolerance``
(:func:`worst_step_frequency`), for every point (``search="exhaustive"``) or for anchors
about ``ANCHOR_SPACING`` Hz apart, the points between them starting from their worst
step frequencies, with the coarse candidates checked against that floor
(:func:`warm_step_frequency`, ``search="warm"``, the default; first every
``MID_SPLIT``-th of them, then the rest from those closer neighbours, with fewer coarse
candidates between two that follow one resonance crest or settled on one range end). See
docs/method-spectrum.md for the error budget.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from footcheck.arrays import median, unique_sorted
from footcheck.dynamics.sdof import steady_state_duration
from footcheck.loads.step_frequency import governing_harmonic, resonant_step_frequency
from footcheck.loads.walking import WalkingLoad, murray_table2
from footcheck.spectrum.kernel import TWO_PI, periodic_peak
from footcheck.spectrum.result import PseudoForceSpectrum, SpectrumError

#: Fig. 3 of the paper spans 1-10 Hz; 0.01 Hz step
DEFAULT_FREQUENCIES = np.round(np.arange(100, 1001) / 100.0, 2)
DEFAULT_DAMPING = (0.005, 0.01, 0.02, 0.03, 0.05)
RULES = ("worst", "resonant")
DURATION_RULES = ("auto", "steady")
#: coarse step-frequency grid spacing of the worst-case search (Hz)
COARSE_STEP = 0.05
#: items per kernel call (bounds the memory of the (items, phases, chunk) arrays) ...
BATCH = 2048
#: ... and items x phases per kernel call (a high natural frequency has many phases)
BATCH_ELEMENTS = 2048 * 96
#: spectrum points searched together (bounds the memory of the candidate tables). Each
#: chunk costs its own kernel calls at every search step, whose fixed cost counts:
#: measured on 2 cores (load ~0.8), `footcheck spectrum` 0.78 -> 0.70 s and
#: `--f-step 0.001` 3.8 -> 2.8 s wall from 1024 to 8192 points, peak memory 59 -> 87 MB
#: and 108 -> 158 MB; 16384 gave no more (and 189 MB on the fine grid)
POINTS_PER_CHUNK = 8192
#: worst-step-frequency searches: "warm" starts each point from its neighbours' worst
#: step frequency, "exhaustive" searches every point from scratch
SEARCHES = ("warm", "exhaustive")
#: spacing of the points searched from scratch by the warm search: about this many Hz
#: (every 32nd point of the default grid), at least every this many points
ANCHOR_SPACING = 0.32
ANCHOR_MAX_EVERY = 128
#: relative gain of a parabola's vertex below which final_polish does not evaluate it
VERTEX_GAIN = 1e-5
#: predictions of the two neighbours closer than this (Hz) are taken as one crest
WARM_SAME = 0.005
#: the warm points every ANCHOR_SPACING / MID_SPLIT (every 4th of the default grid, at
#: most 0.04 Hz apart) are searched first, from the anchors; the rest from those two
#: neighbours where both follow one resonance crest or settled on one range end. Between
#: two neighbours (anchors or not) that follow one resonance crest the coarse candidates
#: are the range ends and the resonances f / i only; between two settled on a range end
#: also the grid within SETTLED_REACH of it (that end is zoomed as any other)
MID_SPLIT = 8
#: ... and between two that settled on one range end, the grid within this of that end
#: (Hz; the detuned start-up crests of the default grid lie within 0.06 Hz of an end)
SETTLED_REACH = 0.1
#: steps the final polish of a warm point may walk towards a crest further out
WARM_EXPAND = 8
#: grid points from which the default is two threads: below, the GIL hand-over between
#: the small numpy operations costs more than the second core gains (measured on 2
#: cores, wall, 2026-12-22: default grid, 4505 points, 0.56 s on one thread vs 0.71 s on
#: two; 45005 points, 3.2-3.6 s vs 2.6-2.8 s)
THREADED_POINTS = 20000

Evaluator = Callable[..., tuple[np.ndarray, np.ndarray, np.ndarray]]


def load_arrays(load: WalkingLoad) -> tuple[np.ndarray, np.ndarray]:
    """Harmonic orders and complex amplitudes ``alpha_i P exp(i phi_i)`` (N) of ``load``."""
    orders = np.array([h.order for h in load.harmonics], dtype=float)
    force = np.array([load.amplitude(h) * np.exp(1j * h.phase) for h in load.harmonics])
    return orders, force


def check_grid(frequencies, damping_ratios) -> tuple[np.ndarray, np.ndarray]:
    """Validated, sorted float arrays of frequencies (Hz, > 0) and damping ratios (0 < zeta < 1)."""
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    z = np.atleast_1d(np.asarray(damping_ratios, dtype=float))
    if f.ndim != 1 or f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise SpectrumError("frequencies must be a non-empty 1-D list of positive values (Hz)")
    if z.ndim != 1 or z.size == 0 or np.any(z <= 0) or np.any(z >= 1):
        raise SpectrumError("damping ratios must be a non-empty 1-D list with 0 < zeta < 1")
    if np.any(np.diff(f) <= 0) or np.any(np.diff(z) <= 0):
        raise SpectrumError("frequencies and damping ratios must be strictly increasing")
    return f, z


def check_rule(rule: str) -> str:
    if rule not in RULES:
        raise SpectrumError(f"unknown step-frequency rule {rule!r}; valid: {', '.join(RULES)}")
    return rule


def _duration_of(duration: str | float, omega: np.ndarray, zeta: np.ndarray) -> np.ndarray:
    if isinstance(duration, str):
        if duration == "auto":
            return steady_state_duration(zeta, omega)
        if duration == "steady":
            return np.full(omega.shape, np.inf)
        raise SpectrumError(
            f"unknown duration rule {duration!r}; valid: {', '.join(DURATION_RULES)} "
            "or a positive number of seconds"
        )
    d = float(duration)
    if not d > 0:
        raise SpectrumError(f"duration must be positive, got {duration!r} s")
    return np.full(omega.shape, d)


def _batched(fun, n: int, key: np.ndarray, *arrays: np.ndarray):
    """Call ``fun`` on slices of ``arrays`` grouped by ``key`` (equal phase-grid size).

    ``key`` is the number of cycles of the fastest component per step period; a slice
    holds at most ``BATCH`` items and ``BATCH_ELEMENTS`` items x phases (at 24 phases
    per cycle).
    """
    outs = None
    for k in unique_sorted(key):
        idx = np.flatnonzero(key == k)
        size = int(max(64, min(BATCH, BATCH_ELEMENTS // (24 * k))))
        for lo in range(0, idx.size, size):
            sel = idx[lo : lo + size]
            res = fun(*(a[sel] for a in arrays))
            if outs is None:
                outs = [np.empty((n, *r.shape[1:]), dtype=r.dtype) for r in res]
            for o, r in zip(outs, res, strict=True):
                o[sel] = r
    return outs


def stationary_evaluator(
    omega: np.ndarray,
    zeta: np.ndarray,
    duration: np.ndarray,
    load: WalkingLoad,
    *,
    samples_per_cycle: int = 24,
    tail_tol: float = 1e-3,
    n_polish: int = 3,
) -> Evaluator:
    """Function ``(point index, f_s, floor) -> (peak, steady peak, coefficients)``.

    ``floor`` (per item, optional) skips items that provably cannot exceed it: their
    peak is returned as ``-inf``; ``floor = inf`` returns only the steady-state peaks.
    """
    orders, force = load_arrays(load)

    def run(om, ze, fs, du, fl):
        peak, steady, c = periodic_peak(
            om,
            ze,
            fs,
            du,
            orders,
            force,
            floor=fl,
            samples_per_cycle=samples_per_cycle,
            tail_tol=tail_tol,
            n_polish=n_polish,
        )
        return np.where(peak > fl, peak, -np.inf), steady, c

    def evaluate(point: np.ndarray, fs: np.ndarray, floor: np.ndarray | float = -np.inf):
        om, ze, du = omega[point], zeta[point], duration[point]
        fl = np.broadcast_to(np.asarray(floor, dtype=float), point.shape)
        key = np.ceil(np.maximum(orders.max(), om / (TWO_PI * fs)))
        return _batched(run, point.size, key, om, ze, fs, du, fl)

    return evaluate


def coarse_candidates(
    frequency: np.ndarray, load: WalkingLoad, coarse_step: float = COARSE_STEP
) -> tuple[np.ndarray, float]:
    """(points, candidates) table of step frequencies, the grid spacing (Hz) and a mask.

    A grid over the walking range at about ``coarse_step`` (its ends included) and every
    exact resonance ``f / i`` that falls in the range (an out-of-range one repeats the
    grid's first point; the mask is False there).
    """
    lo, hi = load.step_range
    n_pts = frequency.size
    n_grid = max(2, int(round((hi - lo) / coarse_step)) + 1)
    grid = np.linspace(lo, hi, n_grid)
    orders = np.array([h.order for h in load.harmonics], dtype=float)
    res = frequency[:, None] / orders[None, :]
    inside = (res >= lo) & (res <= hi)
    res = np.where(inside, res, grid[0])  # out-of-range: a duplicate
    cand = np.concatenate([np.broadcast_to(grid, (n_pts, n_grid)), res], axis=1)
    fresh = np.concatenate([np.ones((n_pts, n_grid), dtype=bool), inside], axis=1)
    return cand, (hi - lo) / (n_grid - 1), fresh


def _zoom(evaluate, load, sel, x, xv, best, h, step_tolerance):
    """Pattern search of the step frequency around ``x`` (values ``xv``) of points ``sel``.

    Four points at ``h/4`` and ``h/2`` either side are tried and the best kept; ``h``
    shrinks fourfold until ``h <= step_tolerance``. ``best = (fs, peak, coefficients)``
    over all points is updated in place wherever a trial beats it; trials are evaluated
    with that peak as their floor. Trials clipped onto ``x`` at a range end are not
    evaluated (their value is ``xv``).
    """
    lo, hi = load.step_range
    best_fs, best_v, best_c = best
    offsets = np.array([-2, -1, 1, 2]) / 4.0
    while h > step_tolerance and sel.size:
        trial = np.clip(x[:, None] + h * offsets[None, :], lo, hi)
        v, c = _try(evaluate, trial, best_v[sel], sel, trial != x[:, None])
        k = np.argmax(v, axis=1)
        at = np.arange(sel.size)
        vk = v[at, k]
        up = vk > xv
        x = np.where(up, trial[at, k], x)
        xv = np.where(up, vk, xv)
        gain = xv > best_v[sel]
        best_fs[sel] = np.where(gain, x, best_fs[sel])
        best_c[sel] = np.where(gain[:, None], c[at, k], best_c[sel])
        best_v[sel] = np.where(gain, xv, best_v[sel])
        h /= 4.0


def worst_step_frequency(
    evaluate: Evaluator,
    frequency: np.ndarray,
    load: WalkingLoad,
    *,
    step_tolerance: float = 1e-3,
    coarse_step: float = COARSE_STEP,
    n_brackets: int = 2,
    bracket_gap: float = 0.1,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Worst step frequency of every point: coarse grid with resonances, then zoom.

    Candidates: :func:`coarse_candidates`. The candidate with the largest steady-state
    peak is resolved first; its peak is a floor below which the other candidates are
    skipped when their bound ``S + |B|`` (steady-state peak plus transient amplitude)
    cannot reach it. Around the ``n_brackets`` best candidates (the runner-up only where
    it is within ``bracket_gap`` of the best) a :func:`_zoom` from the grid spacing down
    to ``step_tolerance``.

    Returns
    -------
    (step_frequency, peak, coefficients) : arrays over the points
    """
    n_pts = frequency.size
    rows = np.arange(n_pts)
    cand, h_grid, _ = coarse_candidates(frequency, load, coarse_step)
    n_c = cand.shape[1]
    pts = np.repeat(rows, n_c)
    _, steady, coef = evaluate(pts, cand.ravel(), np.inf)
    steady = steady.reshape(n_pts, n_c)
    coef = coef.reshape(n_pts, n_c, -1)
    first = np.argmax(steady, axis=1)
    floor, _, _ = evaluate(rows, cand[rows, first])
    val, _, _ = evaluate(pts, cand.ravel(), np.repeat(floor, n_c))
    val = val.reshape(n_pts, n_c)
    val[rows, first] = floor
    order = np.argsort(-val, axis=1)
    best = (cand[rows, order[:, 0]], val[rows, order[:, 0]], coef[rows, order[:, 0]])
    for r in range(min(n_brackets, n_c)):
        # a runner-up bracket is zoomed only where it is within `bracket_gap` of the best
        sel = (
            rows
            if r == 0
            else np.flatnonzero(val[rows, order[:, r]] >= (1.0 - bracket_gap) * best[1])
        )
        x, xv = cand[sel, order[sel, r]], val[sel, order[sel, r]]
        _zoom(evaluate, load, sel, x, xv, best, h_grid, step_tolerance)
    return best


def warm_step_frequency(
    evaluate: Evaluator,
    frequency: np.ndarray,
    load: WalkingLoad,
    warm: np.ndarray,
    *,
    step_tolerance: float = 1e-3,
    coarse_step: float = COARSE_STEP,
    bracket_gap: float = 0.1,
    agreed: np.ndarray | None = None,
    settled: np.ndarray | None = None,
    walked: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Worst step frequency of every point, started from its neighbours' worst ones.

    ``warm`` (points, k) holds step frequencies predicted from solved neighbours
    (:func:`warm_predictions`; ``nan`` = none). They are resolved first; their best peak
    is the floor with which every coarse candidate (:func:`coarse_candidates`) is
    evaluated, so that those whose bounds cannot reach it are skipped. A candidate on the
    predicted crest (within a quarter grid spacing) that beats the prediction replaces
    it. A crest at a range end is zoomed as in :func:`worst_step_frequency`; an inner one
    is left to :func:`final_polish` (its walk and parabola). The best candidate elsewhere
    is zoomed from the grid spacing where it beats the start or is within
    ``bracket_gap`` of the best (another crest: the runner-up of the search from
    scratch).

    Where ``agreed`` (per point; both neighbours on one resonance crest, close by) only
    the range ends and the resonances ``f / i`` are coarse candidates. Where ``settled``
    (both neighbours' worst step frequency the same range end) those and the grid within
    ``SETTLED_REACH`` of that end are; a start at that end is zoomed as any other unless
    ``walked`` (per point): then the final polish's walk covers the shift of a crest
    between the neighbours, and it probes that end's inner side.
    """
    n_pts = frequency.size
    rows = np.arange(n_pts)
    cand, h_grid, fresh = coarse_candidates(frequency, load, coarse_step)
    ok = np.isfinite(warm)
    wv, wc = _try(evaluate, np.where(ok, warm, load.step_range[0]), -np.inf, rows, ok)
    kw = np.argmax(wv, axis=1)
    xw, floor = warm[rows, kw], wv[rows, kw]
    # a candidate that is a warm start (a range end, mostly) is known already
    fresh &= ~np.any(cand[:, :, None] == warm[:, None, :], axis=2)
    if agreed is not None:
        lo, hi = load.step_range
        n_grid = cand.shape[1] - len(load.harmonics)
        ends_and_resonances = np.ones(cand.shape[1], dtype=bool)
        ends_and_resonances[1 : n_grid - 1] = False
        keep = ends_and_resonances[None, :] | ~(agreed | settled)[:, None]
        # a settled end: a detuned start-up crest can rise next to it
        end = np.where(xw <= lo, lo, hi)[:, None]
        keep |= settled[:, None] & (np.abs(cand - end) <= SETTLED_REACH + 1e-9)
        fresh &= keep
    val, c = _try(evaluate, cand, floor, rows, fresh)
    # candidates on the warm start's crest, and the best one elsewhere
    near = np.abs(cand - xw[:, None]) <= 0.25 * h_grid
    kn = np.argmax(np.where(near, val, -np.inf), axis=1)
    kf = np.argmax(np.where(near, -np.inf, val), axis=1)
    xn, vn, xf, vf = cand[rows, kn], val[rows, kn], cand[rows, kf], val[rows, kf]
    vf = np.where(near[rows, kf], -np.inf, vf)
    start = vn > floor  # the crest's better start
    best = (
        np.where(start, xn, xw),
        np.where(start, vn, floor),
        np.where(start[:, None], c[rows, kn], wc[rows, kw]),
    )
    lo, hi = load.step_range
    # a crest at a range end is zoomed here as in the search from scratch (no parabola
    # through an end; a detuned start-up overshoot can rise again within a grid
    # spacing), a settled end too unless ``walked`` (a crest can have left the end
    # between neighbours further apart than the final polish walks: up to 0.37 % lost on
    # harmonics {1, 2} at 9.1-9.6 Hz on a 0.01 Hz grid); an inner one is walked to and
    # refined by final_polish
    at_end = (best[0] <= lo) | (best[0] >= hi)
    if walked is not None:
        at_end &= ~(walked & (best[0] == xw))
    end = np.flatnonzero(at_end)
    x0, v0 = best[0][end], best[1][end]
    _zoom(evaluate, load, end, x0, v0, best, h_grid, step_tolerance)
    # another crest: zoomed from the grid spacing where it beats or comes close
    far = (vf > floor) | (vf >= (1.0 - bracket_gap) * best[1])
    gain = far & (vf > best[1])
    best[0][gain], best[1][gain], best[2][gain] = xf[gain], vf[gain], c[rows, kf][gain]
    sel = np.flatnonzero(far)
    _zoom(evaluate, load, sel, xf[sel], vf[sel], best, h_grid, step_tolerance)
    return best


def warm_predictions(
    frequency: np.ndarray, fs_solved: np.ndarray, f_solved: np.ndarray, load: WalkingLoad
) -> np.ndarray:
    """Step frequencies predicted at ``frequency`` from solved neighbours (points, k).

    A neighbour solved at ``f_solved`` with worst step frequency ``fs_solved`` (both
    (points, k)) predicts ``fs_solved f / f_solved`` (a resonance crest ``f / i`` moves
    with ``f``), or the same range end where its worst one is a range end.
    """
    lo, hi = load.step_range
    at_end = (fs_solved <= lo) | (fs_solved >= hi)
    return np.where(at_end, fs_solved, np.clip(fs_solved * frequency[:, None] / f_solved, lo, hi))


def parabolic_polish(
    evaluate: Evaluator,
    fs: np.ndarray,
    peak: np.ndarray,
    load: WalkingLoad,
    spacing: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Refine each worst step frequency by the vertex of a parabola through ``fs +- spacing``.

    Near a resonance the peak is a smooth function of ``f_s`` and the vertex is close to
    its crest; elsewhere (a range end) nothing changes. Only improvements are kept.
    """
    lo, hi = load.step_range
    trial = np.clip(fs[:, None] + np.array([-spacing, 0.0, spacing]), lo, hi)
    v, c = _try(evaluate, trial, -np.inf)
    ym, y0, yp = v[:, 0], np.maximum(v[:, 1], peak), v[:, 2]
    k = np.argmax(np.stack([ym, y0, yp], axis=1), axis=1)
    rows = np.arange(fs.size)
    best_fs, best_v, best_c = trial[rows, k], np.maximum(v[rows, k], y0), c[rows, k]
    curv = ym + yp - 2.0 * y0
    inner = (curv < 0) & (trial[:, 0] < fs) & (trial[:, 2] > fs)
    shift = np.where(inner, 0.5 * spacing * (ym - yp) / np.where(inner, curv, 1.0), 0.0)
    vert = np.clip(fs + np.clip(shift, -spacing, spacing), lo, hi)[:, None]
    v, c = _try(evaluate, vert, -np.inf)
    gain = v[:, 0] > best_v
    return (
        np.where(gain, vert[:, 0], best_fs),
        np.where(gain, v[:, 0], best_v),
        np.where(gain[:, None], c[:, 0], best_c),
    )


def final_polish(
    final: Evaluator,
    side: Evaluator,
    fs: np.ndarray,
    peak: np.ndarray,
    load: WalkingLoad,
    spacing: float,
    walk: int = 0,
    probe: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The final ordinate at each worst step frequency, with a parabolic refinement.

    :func:`parabolic_polish` with the evaluator ``side`` for ``fs +- spacing`` (not
    evaluated where they fall onto ``fs`` at a range end) and the vertex only where the
    parabola is concave and inner. Where a side is above the centre, the centre moves
    there, up to ``walk`` times (the crest lies further out). At a range end (zoomed by
    the search) only the centre is evaluated. The result is the largest of all values
    (each an actual ``|a(t)|``), ``final`` at the centre and the vertex. Where ``probe``
    (a range end not zoomed by the search) the inner side is evaluated and walked to as
    well.
    """
    lo, hi = load.step_range
    rows = np.arange(fs.size)
    v0, c0 = _try(final, fs[:, None], -np.inf, rows)
    x, y0, cx = fs.copy(), np.maximum(v0[:, 0], peak), c0[:, 0].copy()
    trial = np.clip(x[:, None] + np.array([-spacing, spacing]), lo, hi)
    # a range end was zoomed by the search: no sides there
    inside = (x > lo) & (x < hi)
    if probe is not None:
        inside |= probe
    v, c = _try(side, trial, -np.inf, rows, (trial != x[:, None]) & inside[:, None])
    moved = np.zeros(fs.size, dtype=bool)
    for _ in range(walk):
        k = np.argmax(v, axis=1)
        go = np.flatnonzero(v[rows, k] > y0)
        if not go.size:
            break
        kg = k[go]
        old = (x[go].copy(), y0[go].copy(), cx[go].copy())
        x[go], y0[go], cx[go] = trial[go, kg], v[go, kg], c[go, kg]
        moved[go] = True
        # the old centre becomes the side it came from; the far side is new
        out = np.clip(x[go] + np.where(kg == 0, -spacing, spacing), lo, hi)
        vo, co = _try(side, out[:, None], -np.inf, go, out[:, None] != x[go, None])
        back = 1 - kg
        trial[go, back], v[go, back], c[go, back] = old
        trial[go, kg], v[go, kg], c[go, kg] = out, vo[:, 0], co[:, 0]
    inner = (trial[:, 0] < x) & (trial[:, 1] > x) & np.isfinite(v).all(axis=1)
    ym, yp = np.where(inner, v[:, 0], 0.0), np.where(inner, v[:, 1], 0.0)
    curv = np.where(inner, ym + yp - 2.0 * y0, 0.0)
    inner &= curv < 0
    shift = np.where(inner, 0.5 * spacing * (ym - yp) / np.where(inner, curv, 1.0), 0.0)
    vert = np.clip(x + np.clip(shift, -spacing, spacing), lo, hi)
    # the parabola's gain at its vertex, (ym - yp)^2 / (-8 curv); not worth evaluating
    # below VERTEX_GAIN of the ordinate
    gain = np.where(inner, (ym - yp) ** 2 / np.where(inner, -8.0 * curv, 1.0), 0.0)
    inner &= gain > VERTEX_GAIN * y0
    # the final evaluator at the vertex and at a centre that moved
    last = np.stack([vert, x], axis=1)
    vl, cl = _try(final, last, -np.inf, rows, np.stack([inner, moved], axis=1))
    allv = np.concatenate([y0[:, None], v, vl], axis=1)
    allx = np.concatenate([x[:, None], trial, last], axis=1)
    allc = np.concatenate([cx[:, None], c, cl], axis=1)
    k = np.argmax(allv, axis=1)
    return allx[rows, k], allv[rows, k], allc[rows, k]


def _try(evaluate: Evaluator, trial: np.ndarray, floor, rows=None, mask=None):
    """Evaluate a (points, tries) table of step frequencies; returns (peaks, coefficients).

    Entries where ``mask`` is False are not evaluated: their peak is ``-inf``.
    """
    n_pts, n_t = trial.shape
    rows = np.arange(n_pts) if rows is None else rows
    fl = np.repeat(np.broadcast_to(np.asarray(floor, dtype=float), (n_pts,)), n_t)
    pts = np.repeat(rows, n_t)
    if mask is None:
        v, _, c = evaluate(pts, trial.ravel(), fl)
        return v.reshape(n_pts, n_t), c.reshape(n_pts, n_t, -1)
    m = mask.ravel()
    none = not m.any()
    if none:  # one item all the same, for the shape of the coefficients
        m = np.zeros_like(m)
        m[0] = True
    v = np.full(n_pts * n_t, -np.inf)
    vm, _, cm = evaluate(pts[m], trial.ravel()[m], fl[m])
    v[m] = -np.inf if none else vm
    c = np.zeros((n_pts * n_t, cm.shape[1]), dtype=complex)
    c[m] = cm
    return v.reshape(n_pts, n_t), c.reshape(n_pts, n_t, -1)


def _spread(fun, idx: np.ndarray, workers: int):
    """Run ``fun(points)`` on ``workers`` interleaved parts of ``idx`` in threads."""
    parts = [idx[r::workers] for r in range(workers)]
    parts = [p for p in parts if p.size]
    if len(parts) == 1:
        return [(parts[0], fun(parts[0]))]
    from concurrent.futures import ThreadPoolExecutor  # only here: 5 ms of start-up

    with ThreadPoolExecutor(max_workers=len(parts)) as ex:
        return list(zip(parts, ex.map(fun, parts), strict=True))


def spectrum_on_grid(
    f: np.ndarray,
    z: np.ndarray,
    freq: np.ndarray,
    load: WalkingLoad,
    rule: str,
    step_tolerance: float,
    workers: int,
    evaluator: Callable[[np.ndarray, int, int], Evaluator],
    samples_per_cycle: int,
    search_samples_per_cycle: int,
    search: str = "warm",
    **fields,
) -> PseudoForceSpectrum:
    """Step frequency, peak and governing harmonic at every point of the grid, as a result.

    ``freq`` is the (damping x frequency) grid ``f``, ``z`` flattened;
    ``evaluator(part, samples_per_cycle, n_polish)`` builds the peak evaluator for the
    points ``part`` of it: the search for the worst step frequency uses
    ``search_samples_per_cycle`` and one polished phase, the final values
    ``samples_per_cycle`` and three. With ``search="warm"`` every ``k``-th frequency of
    each damping ratio (and the last; ``k`` frequencies about ``ANCHOR_SPACING`` apart)
    is searched from scratch
    (:func:`worst_step_frequency`) and the frequencies between two such anchors start
    from their worst step frequencies (:func:`warm_step_frequency`): every
    ``k / MID_SPLIT``-th first, then the rest from those where both follow one
    resonance crest or settled on one range end (else from the anchors); ``"exhaustive"``
    searches every point from scratch. The work is spread over ``workers`` threads;
    ``fields`` are the remaining :class:`PseudoForceSpectrum` fields (duration, loading ...).
    """
    if search not in SEARCHES:
        raise SpectrumError(f"unknown search {search!r}; valid: {', '.join(SEARCHES)}")
    n_pts, n_f = freq.size, f.size
    fs_all, peak_all, harm_all = np.empty(n_pts), np.empty(n_pts), np.empty(n_pts, dtype=int)

    def solve(part: np.ndarray):
        # points in chunks: the search's (points x candidates) tables stay bounded
        outs = [
            solve_chunk(part[i : i + POINTS_PER_CHUNK])
            for i in range(0, part.size, POINTS_PER_CHUNK)
        ]
        return tuple(np.concatenate(x) for x in zip(*outs, strict=True))

    def solve_chunk(part: np.ndarray):
        final = evaluator(part, samples_per_cycle, 3)
        if rule == "worst":
            search_eval = evaluator(part, search_samples_per_cycle, 1)
            if stage:  # a point between anchors
                lo, hi = load.step_range
                # predictions from the anchors, with fewer coarse candidates where both
                # follow one resonance crest; at stage 2 from the closer points of stage 1
                # where both follow one resonance crest or settled on one range end, else
                # from the anchors as at stage 1
                w, agreed, _ = warm_of(part, every)
                settled = np.zeros(part.size, dtype=bool)
                if stage == 2:
                    w_mid, agreed, settled = warm_of(part, every_mid)
                    w = np.where((agreed | settled)[:, None], w_mid, w)
                # a settled end left to the final polish: the crest at f / i moves by at
                # most the neighbours' distance in f (i >= 1), within the polish's walk
                walked = settled & end_walked
                fs, peak, _ = warm_step_frequency(
                    search_eval,
                    freq[part],
                    load,
                    w,
                    step_tolerance=step_tolerance,
                    agreed=agreed,
                    settled=settled,
                    walked=walked,
                )
                side = evaluator(part, search_samples_per_cycle, 3)
                fs, peak, _ = final_polish(
                    final,
                    side,
                    fs,
                    peak,
                    load,
                    2.0 * step_tolerance,
                    walk=WARM_EXPAND,
                    probe=walked & ((fs <= lo) | (fs >= hi)),  # the ends the search did not zoom
                )
            else:  # searched from scratch
                fs, peak, _ = worst_step_frequency(
                    search_eval, freq[part], load, step_tolerance=step_tolerance
                )
                fs, peak, _ = parabolic_polish(final, fs, peak, load, 2.0 * step_tolerance)
        else:
            fs = np.array(
                [resonant_step_frequency(float(x), load).step_frequency for x in freq[part]]
            )
            peak, _, _ = final(np.arange(part.size), fs)
        return fs, peak, governing_harmonic(freq[part], fs, load)

    def warm_of(part: np.ndarray, gap: int):
        # the points solved `gap` apart either side of each point, on its own damping
        # ratio: the anchors (gap = every) or the points of stage 1 (every_mid)
        j = part % n_f
        left = part - j % gap
        right = np.minimum(left + gap, part - j + n_f - 1)
        nb = np.stack([left, right], axis=1)
        w = warm_predictions(freq[part], fs_all[nb], freq[nb], load)
        # on one crest (within WARM_SAME Hz): one prediction, interpolated between them
        same = np.abs(w[:, 1] - w[:, 0]) < WARM_SAME
        span = np.maximum(freq[right] - freq[left], 1e-300)
        lam = np.clip((freq[part] - freq[left]) / span, 0.0, 1.0)
        w[:, 0] = np.where(same, w[:, 0] + lam * (w[:, 1] - w[:, 0]), w[:, 0])
        w[:, 1] = np.where(same, np.nan, w[:, 1])
        lo, hi = load.step_range
        fs_nb = fs_all[nb]
        at_end = (fs_nb <= lo) | (fs_nb >= hi)
        settled = (fs_nb[:, 0] == fs_nb[:, 1]) & at_end[:, 0]
        # a crest that moves with f as f / i (within zeta f of a resonance) or stays at a
        # range end is followed; a detuned start-up crest (it moves otherwise, and others
        # rise near it) is searched with every coarse candidate
        resonant = np.min(np.abs(orders * fs_nb[:, :, None] - freq[nb][:, :, None]), axis=2)
        resonant = resonant <= zeta_of[nb] * freq[nb]
        agreed = same & np.all(resonant & ~at_end, axis=1)
        return w, agreed, settled

    j_all = np.arange(n_pts) % n_f
    zeta_of = np.repeat(z, n_f)
    orders = np.array([h.order for h in load.harmonics], dtype=float)
    step = median(np.diff(f)) if n_f > 1 else ANCHOR_SPACING
    every = int(np.clip(round(ANCHOR_SPACING / step), 1, ANCHOR_MAX_EVERY))
    every_mid = max(1, every // MID_SPLIT)
    # a settled range end is left to the final polish where the stage-1 neighbours are
    # no further apart than its walk (0.016 Hz: the 0.001 Hz grid), zoomed elsewhere
    end_walked = every_mid * step <= WARM_EXPAND * 2.0 * step_tolerance * (1.0 + 1e-9)
    anchor = np.ones(n_pts, dtype=bool)
    mid = anchor
    if rule == "worst" and search == "warm":
        anchor = (j_all % every == 0) | (j_all == n_f - 1)
        mid = anchor | (j_all % every_mid == 0)
    # the anchors first (stage 0), then the points every `every_mid` (1), then the rest (2)
    stages = (np.flatnonzero(anchor), np.flatnonzero(mid & ~anchor), np.flatnonzero(~mid))
    for k, idx in enumerate(stages):
        stage = k  # read by solve_chunk and warm_of
        for part, (fs, peak, harm) in _spread(solve, idx, workers) if idx.size else ():
            fs_all[part], peak_all[part], harm_all[part] = fs, peak, harm
    shape = (z.size, f.size)
    return PseudoForceSpectrum(
        frequencies=f,
        damping_ratios=z,
        pseudo_force=peak_all.reshape(shape),
        step_frequency=fs_all.reshape(shape),
        harmonic=harm_all.reshape(shape),
        load=load,
        rule=rule,
        step_tolerance=step_tolerance,
        **fields,
    )


def pseudo_force_spectrum(
    frequencies: Sequence[float] | np.ndarray | None = None,
    damping_ratios: Sequence[float] | np.ndarray = DEFAULT_DAMPING,
    *,
    load: WalkingLoad | None = None,
    rule: str = "worst",
    duration: str | float = "auto",
    step_tolerance: float = 1e-3,
    samples_per_cycle: int = 24,
    search_samples_per_cycle: int = 12,
    tail_tol: float = 1e-3,
    workers: int | None = None,
    search: str = "warm",
) -> PseudoForceSpectrum:
    """Pseudo-force response spectrum of a stationary walker (paper, Section 2.5, Fig. 3).

    Parameters
    ----------
    frequencies : array of float, optional
        GSDF natural frequencies (Hz); default 1-10 Hz by 0.01 Hz.
    damping_ratios : array of float
        Damping ratios (-); default 0.5, 1, 2, 3 and 5 %.
    load : WalkingLoad, optional
        Walking load; default :func:`footcheck.loads.walking.murray_table2` (P = 700 N).
    rule : {"worst", "resonant"}
        Step frequency: the worst over the walking range, or ``f1 / i`` of
        :func:`footcheck.loads.step_frequency.resonant_step_frequency`.
    duration : {"auto", "steady"} or float
        Load duration from rest: ``auto`` = ``ln(1000) / (zeta omega)`` (transient decayed
        to 0.1 %), ``steady`` = steady-state peak without the start-up, or seconds.
    step_tolerance : float
        Resolution of the worst step frequency (Hz).
    samples_per_cycle, tail_tol : see :func:`footcheck.spectrum.kernel.periodic_peak`.
        ``samples_per_cycle`` is used for the final ordinate at the worst step frequency.
    search_samples_per_cycle : int
        Phase sampling while searching the worst step frequency (one polished phase
        instead of three).
    workers : int, optional
        Threads (default: 2 from ``THREADED_POINTS`` grid points, else 1; the numpy
        kernels release the GIL).
    search : {"warm", "exhaustive"}
        Worst-step-frequency search (rule ``worst``): ``warm`` starts each point from its
        neighbours' worst step frequency, ``exhaustive`` searches every point from
        scratch (the reference of the warm search; several times slower).

    Returns
    -------
    PseudoForceSpectrum
    """
    f, z = check_grid(DEFAULT_FREQUENCIES if frequencies is None else frequencies, damping_ratios)
    check_rule(rule)
    load = murray_table2() if load is None else load
    if not step_tolerance > 0:
        raise SpectrumError(f"step_tolerance must be positive, got {step_tolerance} Hz")
    zz, ff = np.meshgrid(z, f, indexing="ij")
    freq, zeta = ff.ravel(), zz.ravel()
    omega = TWO_PI * freq
    dur = _duration_of(duration, omega, zeta)
    n_pts = freq.size
    workers = workers or (2 if n_pts >= THREADED_POINTS else 1)

    def evaluator(part: np.ndarray, samples: int, n_polish: int) -> Evaluator:
        return stationary_evaluator(
            omega[part],
            zeta[part],
            dur[part],
            load,
            samples_per_cycle=samples,
            tail_tol=tail_tol,
            n_polish=n_polish,
        )

    return spectrum_on_grid(
        f,
        z,
        freq,
        load,
        rule,
        step_tolerance,
        workers,
        evaluator,
        samples_per_cycle,
        search_samples_per_cycle,
        search=search,
        duration=duration,
    )
