"""Choice of the pedestrian step frequency for a bridge of fundamental frequency f1.

Rules (selected by name in the spec, ``analysis.step_frequency``):

``resonant``
    The paper's Section 2.4 wording: choose ``f_s`` so that harmonic ``i`` coincides
    with f1, ``f_s = f1 / i``, for the harmonic whose range ``i * [f_lo, f_hi]``
    contains f1 (the lowest such ``i`` when ranges overlap, i.e. the largest DLF).
    When no range contains f1 the ``fallback`` applies: ``nearest`` takes the in-range
    ``f_s`` whose harmonic comes closest to f1 (ties: the larger DLF).
``worst``
    The ``f_s`` in the walking range that maximises the computed response; found by
    :func:`maximise_over_range` (needs a response function, so it is carried out by
    the solvers on the method's own response).

:func:`resolve_step_frequency` turns the spec's rule into each method's choice once,
in the problem (:mod:`footcheck.problem`).
``fixed``
    A user-given ``f_s``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from footcheck.arrays import unique_sorted
from footcheck.loads.walking import Harmonic, WalkingLoad


@dataclass(frozen=True)
class ResonantChoice:
    step_frequency: float  # Hz
    harmonic: Harmonic
    in_range: bool  # False when the fallback was used


def resonant_step_frequency(f1: float, load: WalkingLoad) -> ResonantChoice:
    """Step frequency that puts one harmonic on (or nearest to) f1.

    Parameters
    ----------
    f1 : float
        Bridge fundamental frequency (Hz).
    load : WalkingLoad
        Load model giving harmonics and the step-frequency range.
    """
    lo, hi = load.step_range
    inside = [h for h in load.harmonics if h.order * lo <= f1 <= h.order * hi]
    if inside:
        h = min(inside, key=lambda h: (-h.dlf, h.order))
        return ResonantChoice(f1 / h.order, h, True)

    def miss(h: Harmonic) -> tuple[float, float]:
        fs = min(max(f1 / h.order, lo), hi)
        return abs(h.order * fs - f1), -h.dlf

    h = min(load.harmonics, key=miss)
    return ResonantChoice(min(max(f1 / h.order, lo), hi), h, False)


def governing_harmonic(f1, step_frequency, load: WalkingLoad):
    """The harmonic order whose frequency ``i f_s`` lies nearest f1 (ties: the larger DLF).

    The one definition of the report's "harmonic" column; element-wise on arrays of f1
    and f_s.
    """
    orders = np.array([h.order for h in load.harmonics], dtype=float)
    dlf = np.array([h.dlf for h in load.harmonics], dtype=float)
    f1 = np.asarray(f1, dtype=float)[..., None]
    fs = np.asarray(step_frequency, dtype=float)[..., None]
    miss = np.abs(orders * fs - f1)
    best = miss <= miss.min(axis=-1, keepdims=True) * (1 + 1e-12) + 1e-15
    pick = np.argmax(np.where(best, dlf, -np.inf), axis=-1)
    out = orders.astype(int)[pick]
    return int(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class StepFrequencyChoice:
    """What a method does for the step frequency, resolved before it runs.

    ``rule`` is ``worst`` (``value`` None: the method maximises its own response over
    the walking range with :func:`maximise_over_range`), ``resonant`` or ``fixed``
    (``value`` in Hz). ``asked`` is the rule of the spec, ``note`` why they differ.
    """

    rule: str
    value: float | None
    asked: str
    note: str = ""


def resolve_step_frequency(
    asked: str | float, f1: float, load: WalkingLoad, rules: tuple[str, ...], method: str
) -> StepFrequencyChoice:
    """The step-frequency choice of a method that honours ``rules`` (``worst``,
    ``resonant``, ``fixed``) when the spec asks for ``asked``.

    Raises ValueError where the method cannot honour a fixed value.
    """
    name = asked if isinstance(asked, str) else "fixed"
    label = name if isinstance(asked, str) else f"{float(asked):g} Hz"
    if name in rules:
        if name == "worst":
            return StepFrequencyChoice("worst", None, label)
        if name == "resonant":
            return StepFrequencyChoice(
                "resonant", resonant_step_frequency(f1, load).step_frequency, label
            )
        return StepFrequencyChoice("fixed", float(asked), label)
    if name == "worst" and "resonant" in rules:
        return StepFrequencyChoice(
            "resonant",
            resonant_step_frequency(f1, load).step_frequency,
            label,
            f"{method} is a resonant formula: f_s = f1 / i of the resonant harmonic",
        )
    raise ValueError(
        f"method {method!r} cannot use a fixed step frequency ({label}): it takes "
        f"{' or '.join(repr(r) for r in rules)}; drop {method!r} from methods or use "
        "'worst'/'resonant'"
    )


def candidate_step_frequencies(f1: float, load: WalkingLoad, n_grid: int = 61) -> np.ndarray:
    """A coarse grid over the walking range, plus its ends and every exact resonance f1/i."""
    lo, hi = load.step_range
    res = [f1 / h.order for h in load.harmonics if lo <= f1 / h.order <= hi]
    return unique_sorted(np.concatenate([np.linspace(lo, hi, n_grid), res]))


#: A mode for the screen of :func:`maximise_over_range`: (natural frequency Hz, damping
#: ratio, weights): acceleration at each response point per unit modal force through the
#: mode (m/s^2 per N), one value or one per response point.
ScreenMode = tuple[float, float, float | Sequence[float]]


def steady_state_screen(
    fs: np.ndarray, load: WalkingLoad, modes: Sequence[ScreenMode], coherent: bool = True
) -> np.ndarray:
    """Steady-state acceleration amplitude at the step frequencies ``fs`` (Hz), summed over
    the harmonics, largest over the response points.

    Mode ``n`` answers harmonic ``i`` (frequency ratio ``r = i f_s / f_n``) with the
    closed-form steady-state acceleration of a unit-mass oscillator,
    ``H_n = r^2 / (1 - r^2 + 2 i zeta_n r)`` times the force (Clough & Penzien, *Dynamics of
    Structures*, 2nd ed., Section 3-2). ``coherent``: ``sum_i alpha_i P |sum_n w_n H_n|``,
    the exact steady-state amplitude of each harmonic for a walker at a fixed point (the
    weights carry their signs); otherwise ``sum_i alpha_i P sum_n |w_n| |H_n|``, a bound
    for a walker whose modal forces change with position. Cheap and vectorised; it ranks
    step frequencies (its crests are the resonances ``f_n / i``).
    """
    fs = np.asarray(fs, dtype=float)
    w = np.array([np.broadcast_to(np.asarray(m[2], dtype=float), (np.size(m[2]),)) for m in modes])
    out = np.zeros((w.shape[1], fs.size))
    for h in load.harmonics:
        acc = np.zeros((w.shape[1], fs.size), dtype=complex if coherent else float)
        for (f_n, zeta, _), w_n in zip(modes, w, strict=True):
            r = h.order * fs / f_n
            hn = r**2 / (1.0 - r**2 + 2j * zeta * r)
            acc += w_n[:, None] * hn[None, :] if coherent else np.abs(w_n)[:, None] * np.abs(hn)
        out += load.amplitude(h) * np.abs(acc)
    return out.max(axis=0)


#: refinement window around a screened candidate, in grid steps either side
SCREEN_WINDOW = 2.0


def _screened_candidates(
    grid: np.ndarray, values: np.ndarray, n_candidates: int, keep: float
) -> np.ndarray:
    """Both ends of ``grid`` and its local maxima of ``values`` at least ``keep`` times the
    largest, at most ``n_candidates`` of those (largest first)."""
    left = np.concatenate([[-np.inf], values[:-1]])
    right = np.concatenate([values[1:], [-np.inf]])
    crest = np.flatnonzero((values >= left) & (values >= right) & (values >= keep * values.max()))
    crest = crest[np.argsort(-values[crest])][:n_candidates]
    return unique_sorted(np.concatenate([[0, grid.size - 1], crest]))


def _search_grid(
    f1: float,
    load: WalkingLoad,
    n_grid: int,
    modes: Sequence[ScreenMode] | None,
    coherent: bool,
    n_candidates: int,
    screen_keep: float,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The step frequencies at which the search evaluates the response first, and their
    screen values (None without ``modes``)."""
    lo, hi = load.step_range
    grid = candidate_step_frequencies(f1, load, n_grid)
    if modes is None:
        return grid, None
    res = [f / h.order for f, _, _ in modes for h in load.harmonics]
    grid = unique_sorted(np.concatenate([grid, [r for r in res if lo <= r <= hi]]))
    screen = steady_state_screen(grid, load, modes, coherent)
    keep = _screened_candidates(grid, screen, n_candidates, screen_keep)
    return grid[keep], screen[keep]


def _half_width(load: WalkingLoad, n_grid: int, screened: bool) -> float:
    """Half-width (Hz) of the bracket refined around a candidate: one grid step, or
    :data:`SCREEN_WINDOW` steps after the screen (a transient crest lies near, not at, its
    screen crest)."""
    lo, hi = load.step_range
    step = (hi - lo) / (n_grid - 1)
    return step * SCREEN_WINDOW if screened else step


def _brackets(values: np.ndarray, n_refine: int, screened: bool, refine_gap: float) -> np.ndarray:
    """Indices of the candidates to refine, best first: the ``n_refine`` largest (after
    the screen, only those within ``refine_gap`` of the largest)."""
    top = np.argsort(values)[::-1][:n_refine]
    if screened:
        top = top[values[top] >= (1.0 - refine_gap) * values.max()]
    return top


def maximise_over_range(
    response: Callable[[float], float],
    f1: float,
    load: WalkingLoad,
    *,
    n_grid: int = 61,
    n_refine: int = 3,
    xtol: float = 1e-4,
    modes: Sequence[ScreenMode] | None = None,
    coherent: bool = True,
    n_candidates: int = 6,
    screen_keep: float = 0.25,
    refine_gap: float = 0.1,
    prefetch: Callable[[np.ndarray], np.ndarray] | None = None,
) -> tuple[float, float]:
    """Worst-case step frequency: coarse grid, then bounded refinement of the best peaks.

    The grid holds every exact resonance ``f1/i`` and both ends of the range, so every
    resonance peak and every near-resonance at a range end is sampled at its crest;
    the ``n_refine`` best candidates are then refined by Brent's method
    (:func:`brent_max`, to ``xtol`` Hz) within one grid step on either side.

    With ``modes`` (the bridge's modes, :data:`ScreenMode`) the response is not evaluated
    on the whole grid: the grid (with the resonances ``f_n / i`` of every mode) is ranked
    by :func:`steady_state_screen` (``coherent`` for a walker at a fixed point), and the
    response is evaluated only at both range ends and at the ``n_candidates`` largest
    crests of the screen (those of at least ``screen_keep`` times its maximum); the
    refinement then starts from the candidates within ``refine_gap`` of the best value and
    spans :data:`SCREEN_WINDOW` grid steps
    either side (a moving walker's crest lies up to about 0.01 Hz from the steady-state
    one: measured on a 12-span bridge).

    :func:`maximise_over_range_vectorised` is the same search for a response that takes
    an array of step frequencies.

    ``prefetch``, the same response for an array of step frequencies (one call, cheaper
    than one ``response`` each), evaluates at once the candidates and the opening steps
    of Brent's method on the bracket of the largest screen value
    (:func:`brent_opening`, assuming each is below the candidate, as near a crest);
    ``response`` then gives only the other values. The search is otherwise the same: the
    same step frequencies are evaluated in the same order.

    Returns
    -------
    (step_frequency, response) : tuple of float
    """
    lo, hi = load.step_range
    grid, screen = _search_grid(f1, load, n_grid, modes, coherent, n_candidates, screen_keep)
    half = _half_width(load, n_grid, modes is not None)
    if prefetch is not None:
        ahead = grid.tolist()
        if screen is not None:
            k = int(np.argmax(screen))
            a, b = max(lo, grid[k] - half), min(hi, grid[k] + half)
            ahead += brent_opening(float(grid[k]), a, b, xtol)
        got = np.asarray(prefetch(np.array(ahead)), dtype=float).tolist()
        known = dict(zip(ahead, got, strict=True))
        scalar = response

        def response(f: float) -> float:
            f = float(f)
            return known[f] if f in known else scalar(f)

    values = np.array([response(float(f)) for f in grid])
    best_f, best_v = float(grid[int(np.argmax(values))]), float(values.max())
    top = _brackets(values, n_refine, modes is not None, refine_gap)
    for k in top:
        a, b = max(lo, grid[k] - half), min(hi, grid[k] + half)
        if b - a <= xtol:
            continue
        x, v = brent_max(response, a, b, xtol, known=(float(grid[k]), float(values[k])))
        if v > best_v:
            best_f, best_v = x, v
    return best_f, best_v


def maximise_over_range_vectorised(
    responses: Callable[[np.ndarray], np.ndarray],
    f1: float,
    load: WalkingLoad,
    *,
    n_grid: int = 61,
    n_refine: int = 3,
    xtol: float = 1e-4,
    modes: Sequence[ScreenMode] | None = None,
    coherent: bool = True,
    n_candidates: int = 6,
    screen_keep: float = 0.25,
    refine_gap: float = 0.1,
    levels: int = 2,
) -> tuple[float, float]:
    """:func:`maximise_over_range` for a response evaluated on many step frequencies at once.

    ``responses`` maps an array of step frequencies (Hz) to the array of responses. The
    candidates and brackets are those of :func:`maximise_over_range`; the brackets are
    refined together by :func:`zoom_max` (``levels`` calls), which leaves the step frequency
    within ``xtol`` of the crest of a response unimodal in its bracket, as the scalar
    search does. With ``modes``, the first zoom level around the candidate with the
    largest screen value (usually the bracket refined) is evaluated in the same call as
    the candidates, so that the whole search usually takes ``levels`` calls; no step
    frequency is evaluated twice.

    Returns
    -------
    (step_frequency, response) : tuple of float
    """
    lo, hi = load.step_range
    grid, screen = _search_grid(f1, load, n_grid, modes, coherent, n_candidates, screen_keep)
    memo = _Memo(responses)
    half = _half_width(load, n_grid, modes is not None)
    refine = hi - lo > xtol
    if screen is not None and refine:
        k = int(np.argmax(screen))
        first = zoom_grid(grid[k : k + 1], half, zoom_offsets(half, xtol, levels), (lo, hi))
        memo(np.concatenate([grid, first.ravel()]))
    values = memo(grid)
    k = int(np.argmax(values))
    best_f, best_v = float(grid[k]), float(values[k])
    top = _brackets(values, n_refine, modes is not None, refine_gap)
    if top.size and refine:
        x, v = zoom_max(memo, grid[top], values[top], half, (lo, hi), xtol, levels)
        j = int(np.argmax(v))
        if v[j] > best_v:
            best_f, best_v = float(x[j]), float(v[j])
    return best_f, best_v


class _Memo:
    """``responses`` evaluated once per distinct step frequency: a call evaluates only the
    step frequencies not seen before, in one call of ``responses`` (none: no call)."""

    def __init__(self, responses: Callable[[np.ndarray], np.ndarray]):
        self.responses = responses
        self.seen: dict[float, float] = {}

    def __call__(self, fs: np.ndarray) -> np.ndarray:
        fs = np.asarray(fs, dtype=float)
        flat = fs.ravel().tolist()
        new = sorted({f for f in flat if f not in self.seen})
        if new:
            got = np.asarray(self.responses(np.array(new)), dtype=float)
            self.seen.update(zip(new, got.tolist(), strict=True))
        return np.array([self.seen[f] for f in flat]).reshape(fs.shape)


def zoom_offsets(half_width: float, xtol: float, levels: int) -> np.ndarray:
    """Offsets (in half-widths) of one :func:`zoom_max` level: ``n + 1`` points on
    ``[-1, 1]``, ``n = 2 ceil((half_width / xtol)^(1 / levels))``."""
    n = 2 * math.ceil((half_width / xtol) ** (1.0 / max(1, levels)) - 1e-9)
    return np.linspace(-1.0, 1.0, n + 1)


def zoom_grid(
    centres: np.ndarray, half_width: float, offsets: np.ndarray, bounds: tuple[float, float]
) -> np.ndarray:
    """The step frequencies of one :func:`zoom_max` level, ``(centres, offsets)``."""
    return np.clip(centres[:, None] + half_width * offsets[None, :], *bounds)


def zoom_max(
    responses: Callable[[np.ndarray], np.ndarray],
    centres: np.ndarray,
    values: np.ndarray,
    half_width: float,
    bounds: tuple[float, float],
    xtol: float,
    levels: int = 2,
) -> tuple[np.ndarray, np.ndarray]:
    """Largest values of ``responses`` near each centre, by nested grids, all in one call
    per level.

    Level 1 samples ``[x - w, x + w]`` (``w = half_width``, clipped to ``bounds``) at
    ``n`` equal intervals around every centre ``x``; each next level samples one spacing
    either side of the best point so far at ``n`` intervals again. With
    ``n = 2 ceil((w / xtol)^(1 / levels))`` the spacing of the last level is at most
    ``xtol``: for a response unimodal in ``[x - w, x + w]`` the best point then lies within
    ``xtol`` of its crest (golden-section search to ``xtol`` would take about
    ``ln(xtol / 2w) / ln 0.618`` sequential evaluations: 12 for w = 0.02 Hz, 1e-4 Hz).
    ``values`` are the responses at the centres. Returns the best ``(x, value)`` per
    centre; every value returned is a value of ``responses``.
    """
    x = np.asarray(centres, dtype=float).copy()
    best = np.asarray(values, dtype=float).copy()
    offsets = zoom_offsets(half_width, xtol, levels)
    n = offsets.size - 1
    w = half_width
    while True:
        trial = zoom_grid(x, w, offsets, bounds)
        v = np.asarray(responses(trial.ravel()), dtype=float).reshape(trial.shape)
        k = np.argmax(v, axis=1)
        vk = v[np.arange(x.size), k]
        up = vk > best
        x = np.where(up, trial[np.arange(x.size), k], x)
        best = np.where(up, vk, best)
        w = 2.0 * w / n
        if w <= xtol * (1 + 1e-9):
            return x, best


#: Brent's golden-section step, (3 - sqrt 5) / 2
_GOLDEN_STEP = (3.0 - math.sqrt(5.0)) / 2.0


def brent_max(
    fun: Callable[[float], float],
    a: float,
    b: float,
    xtol: float,
    known: tuple[float, float] | None = None,
) -> tuple[float, float]:
    """Largest value of ``fun`` on ``[a, b]`` by Brent's method, to ``xtol`` (Hz).

    Brent, *Algorithms for Minimization without Derivatives* (1973), Ch. 5: a parabola
    through the three best points so far where it steps inside the bracket and shrinks it
    fast enough, a golden-section step otherwise. On a smooth crest it converges
    superlinearly (typically 6-9 evaluations from a bracket of 0.04 Hz to 1e-4 Hz, against
    15 for golden-section search); never much slower than golden-section search. It stops
    when the best point lies within ``xtol`` of both ends of the bracket, which holds the
    crest of a unimodal ``fun``: the returned ``x`` is then within ``xtol`` of the crest,
    the guarantee of golden-section search to ``xtol``. ``known``, a
    ``(x, fun(x))`` inside ``[a, b]`` already evaluated, is the starting point (no call);
    otherwise the search starts at the golden point. A ``known`` point at an end of the
    bracket (a crest at the end of the walking range) is first tested with one evaluation
    ``xtol`` inside: if that is not larger, a unimodal ``fun`` has its crest within ``xtol``
    of the end (it would otherwise rise from the end towards the crest), and the end is
    returned; if it is larger, the search goes on from that point. Returns the best
    ``(x, fun(x))`` evaluated.
    """
    tol = xtol / 2.0  # the loop stops when max(x - a, b - x) <= 2 tol
    if known is not None and known[0] in (a, b) and b - a > xtol:
        inside = b - xtol if known[0] == b else a + xtol
        f_inside = float(fun(inside))
        if f_inside <= known[1]:
            return float(known[0]), float(known[1])
        x, v = brent_max(fun, a, b, xtol, known=(inside, f_inside))
        return (x, v) if v > known[1] else (float(known[0]), float(known[1]))
    if known is not None and a < known[0] < b:
        x, fx = float(known[0]), -float(known[1])
    else:
        x = a + _GOLDEN_STEP * (b - a)
        fx = -float(fun(x))
    w = v = x
    fw = fv = fx
    d = e = 0.0
    while True:
        m = 0.5 * (a + b)
        if abs(x - m) <= 2.0 * tol - 0.5 * (b - a):
            break
        use_golden = True
        if abs(e) > tol:
            # parabola through (v, fv), (w, fw), (x, fx)
            r = (x - w) * (fx - fv)
            q = (x - v) * (fx - fw)
            p = (x - v) * q - (x - w) * r
            q = 2.0 * (q - r)
            if q > 0.0:
                p = -p
            q = abs(q)
            e_prev, e = e, d
            if abs(p) < abs(0.5 * q * e_prev) and q * (a - x) < p < q * (b - x):
                d = p / q
                u = x + d
                if u - a < 2.0 * tol or b - u < 2.0 * tol:
                    d = tol if x < m else -tol
                use_golden = False
        if use_golden:
            e = (b - x) if x < m else (a - x)
            d = _GOLDEN_STEP * e
        u = x + (d if abs(d) >= tol else math.copysign(tol, d))
        fu = -float(fun(u))
        if fu <= fx:
            if u < x:
                b = x
            else:
                a = x
            v, fv, w, fw, x, fx = w, fw, x, fx, u, fu
        else:
            if u < x:
                a = u
            else:
                b = u
            if fu <= fw or w == x:
                v, fv, w, fw = w, fw, u, fu
            elif fu <= fv or v in (x, w):
                v, fv = u, fu
    if known is not None and -fx < known[1]:
        return float(known[0]), float(known[1])
    return float(x), -fx


def brent_opening(x: float, a: float, b: float, xtol: float) -> list[float]:
    """The step frequencies :func:`brent_max` evaluates first from ``known = (x, fun(x))``
    on ``[a, b]`` while each value is below ``fun(x)``: the point ``xtol`` inside for a
    known end; otherwise its two golden-section steps, one into each side (with one known
    point there is no parabola yet). The same floating-point expressions as
    :func:`brent_max`, so that its calls find them."""
    if not b - a > xtol:
        return []
    if x in (a, b):
        return [b - xtol if x == b else a + xtol]
    if not a < x < b:
        return []
    out = []
    for _ in range(2):
        m = 0.5 * (a + b)
        e = (b - x) if x < m else (a - x)
        u = x + _GOLDEN_STEP * e
        out.append(u)
        if u < x:
            a = u
        else:
            b = u
    return out


#: 1 / golden ratio
_INV_PHI = (math.sqrt(5.0) - 1.0) / 2.0


def golden_section_max(
    fun: Callable[[float], float],
    a: float,
    b: float,
    xtol: float,
    known: tuple[float, float] | None = None,
) -> tuple[float, float]:
    """Largest value of ``fun`` found by golden-section search on ``[a, b]`` to ``xtol`` (Hz).

    Kiefer's golden-section search (Kiefer, Proc. AMS 4, 1953; Press et al., *Numerical
    Recipes*, 3rd ed., Section 10.2): the bracket shrinks by 0.618 per evaluation, so
    ``ceil(ln(xtol / (b - a)) / ln 0.618)`` evaluations. Exact for a unimodal ``fun``;
    otherwise a local crest. ``known``, a ``(x, fun(x))`` already evaluated, is returned
    when nothing larger is found. Returns ``(x, fun(x))``. Kept as the reference of
    :func:`brent_max` (tests).
    """
    best = known if known is not None else (a, -math.inf)
    c, d = b - _INV_PHI * (b - a), a + _INV_PHI * (b - a)
    fc, fd = fun(c), fun(d)
    while b - a > xtol:
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - _INV_PHI * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + _INV_PHI * (b - a)
            fd = fun(d)
    for x, v in ((c, fc), (d, fd)):
        if v > best[1]:
            best = (float(x), float(v))
    return best


def outside_walking_range(step_frequency: float, load: WalkingLoad) -> bool:
    """Whether a (fixed) step frequency lies outside the load model's walking range."""
    lo, hi = load.step_range
    return not lo <= step_frequency <= hi
