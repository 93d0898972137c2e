"""Peak of ``|f(t)|`` for a function known exactly between its samples.

The closed-form responses of :mod:`footcheck.dynamics.sdof` and the modal responses of
:mod:`footcheck.fe.response` are exact at any time; only the sampling of their peak
can err. :func:`refine_peak` removes that error (to ~1e-9 relative with >= 12 samples
per period of the response); :func:`peak_abs` samples and refines in one call.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


def parabolic_vertex(y0: np.ndarray, y1: np.ndarray, y2: np.ndarray) -> np.ndarray:
    """Height of the parabola through three equally spaced samples at its vertex.

    ``y1 + (y2 - y0)^2 / (8 (2 y1 - y0 - y2))``; used only to rank candidate peaks.
    """
    curv = 2.0 * y1 - y0 - y2
    return y1 + (y2 - y0) ** 2 / (8.0 * np.where(curv > 0, curv, np.inf))


def refine_peak(
    fun: Callable[[np.ndarray], np.ndarray],
    t: np.ndarray,
    y: np.ndarray,
    *,
    n_candidates: int = 8,
    n_sub: int = 16,
) -> tuple[float, float]:
    """Peak ``(max |fun|, time)`` from samples ``y = fun(t)`` of an exactly known function.

    The local maxima of ``|y|`` are ranked by their :func:`parabolic_vertex` (so that,
    among many near-equal crests, the sampling phase does not decide); each of the best
    ``n_candidates`` brackets ``[t_(k-1), t_(k+1)]`` is resampled at ``n_sub`` steps
    in one vectorised call, and ``fun`` is evaluated once more at the parabolic vertex of
    each resampled crest. With the grid at >= 12 samples per period the vertex time is
    off by ~1e-5 of a period, i.e. the peak by ~1e-9 relative. Every value returned is
    a value of ``fun`` (never an extrapolation); ``fun`` is called twice.
    """
    a = np.abs(y)
    k = int(np.argmax(a))
    best_v, best_t = float(a[k]), float(t[k])
    inner = np.flatnonzero((a[1:-1] >= a[:-2]) & (a[1:-1] >= a[2:])) + 1
    if inner.size == 0:
        return best_v, best_t
    rank = parabolic_vertex(a[inner - 1], a[inner], a[inner + 1])
    cand = inner[np.argsort(rank)[::-1][:n_candidates]]
    lo, hi = t[cand - 1], t[cand + 1]
    ts = lo[:, None] + (hi - lo)[:, None] * np.linspace(0.0, 1.0, n_sub + 1)[None, :]
    vs = np.abs(fun(ts.ravel())).reshape(ts.shape)
    j = np.clip(np.argmax(vs, axis=1), 1, n_sub - 1)
    r = np.arange(cand.size)
    y0, y1, y2 = vs[r, j - 1], vs[r, j], vs[r, j + 1]
    curv = y0 - 2.0 * y1 + y2
    shift = np.where(curv < 0, 0.5 * (y0 - y2) / np.where(curv < 0, curv, -1.0), 0.0)
    tv = ts[r, j] + np.clip(shift, -1.0, 1.0) * (hi - lo) / n_sub
    vv = np.abs(fun(tv))
    for vals, times in ((vs.ravel(), ts.ravel()), (vv, tv)):
        i = int(np.argmax(vals))
        if vals[i] > best_v:
            best_v, best_t = float(vals[i]), float(times[i])
    return best_v, best_t


def peak_abs(
    fun: Callable[[np.ndarray], np.ndarray], t: np.ndarray, *, n_refine: int = 8
) -> tuple[float, float]:
    """Peak ``(max |fun|, time)`` over the grid ``t``: :func:`refine_peak` of ``fun(t)``."""
    return refine_peak(fun, t, fun(t), n_candidates=n_refine)
