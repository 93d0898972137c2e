"""Peaks of several exactly known records at once (the response points of one analysis).

:func:`refine_rows` is :func:`footcheck.dynamics.peaks.refine_peak` applied to every row of
a record ``y = fun(t)`` of shape (n_points, len(t)), with the same candidates, sub-samples
and parabolic vertex per row, but ``fun`` (which gives every point at once) called twice
in all instead of twice per point. :func:`refine_own_rows` is the same for many records
sampled at common times, each evaluated at its own candidate times (a batch of step
frequencies), every row at once.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from footcheck.dynamics.peaks import (
    candidate_brackets,
    parabolic_vertex,
    refine_peak,
    vertex_times,
)


def refine_rows(
    fun: Callable[[np.ndarray], np.ndarray],
    t: np.ndarray,
    y: np.ndarray,
    *,
    n_candidates: int = 8,
    n_sub: int = 16,
) -> tuple[np.ndarray, np.ndarray]:
    """Per row of ``y = fun(t)`` (n_points, len(t)): ``(max |fun|, time)`` as
    :func:`~footcheck.dynamics.peaks.refine_peak` finds them.

    ``fun(times)`` returns shape (n_points, len(times)). Returns two arrays (n_points,).
    """
    if y.shape[0] == 1:  # one point (the usual case): refine_peak itself, less bookkeeping
        v, when = refine_peak(lambda x: fun(x)[0], t, y[0], n_candidates=n_candidates, n_sub=n_sub)
        return np.array([v]), np.array([when])
    a = np.abs(y)
    n_rows = a.shape[0]
    k = np.argmax(a, axis=1)
    best_v = a[np.arange(n_rows), k].astype(float)
    best_t = t[k].astype(float)
    grids: list[tuple[int, np.ndarray, np.ndarray]] = []  # (row, candidate samples, widths)
    for j in range(n_rows):
        brackets = candidate_brackets(a[j], t, n_candidates, n_sub)
        if brackets is not None:
            grids.append((j, *brackets))
    if not grids:
        return best_v, best_t
    vs_all = np.abs(fun(np.concatenate([g[1].ravel() for g in grids])))
    tv_parts, start = [], 0
    for j, ts, width in grids:
        vs = vs_all[j, start : start + ts.size].reshape(ts.shape)
        start += ts.size
        tv_parts.append(vertex_times(vs, ts, width, n_sub))
        m = int(np.argmax(vs.ravel()))
        if vs.ravel()[m] > best_v[j]:
            best_v[j], best_t[j] = float(vs.ravel()[m]), float(ts.ravel()[m])
    vv_all = np.abs(fun(np.concatenate(tv_parts)))
    start = 0
    for (j, _, _), tv in zip(grids, tv_parts, strict=True):
        vv = vv_all[j, start : start + tv.size]
        start += tv.size
        m = int(np.argmax(vv))
        if vv[m] > best_v[j]:
            best_v[j], best_t[j] = float(vv[m]), float(tv[m])
    return best_v, best_t


def refine_own_rows(
    fun: Callable[[np.ndarray], np.ndarray],
    t: np.ndarray,
    y: np.ndarray,
    *,
    n_candidates: int = 8,
    n_sub: int = 16,
    n_valid: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Per row of ``y`` (n_rows, len(t)): ``(max |fun|, time)`` by the refinement of
    :func:`~footcheck.dynamics.peaks.refine_peak`, all rows in one pass.

    ``fun(times)`` takes times of shape (n_rows, T), one row of times per record, and
    returns the records there, shape (n_rows, T). Each row's local maxima of ``|y|`` are
    ranked by their :func:`~footcheck.dynamics.peaks.parabolic_vertex`, the brackets of the
    ``n_candidates`` best resampled at ``n_sub`` steps and ``fun`` evaluated once more at
    each parabolic vertex (``fun`` is called twice in all); a row with fewer maxima
    resamples its largest sample's bracket in their place. Every value returned is a
    value of ``fun`` or a sample.

    ``t`` holds the sample times common to every row (n_t,) or each row's own
    (n_rows, n_t); with ``n_valid`` (n_rows,), row ``i`` is only its first
    ``n_valid[i]`` samples (at least 3; records of several lengths side by side), the
    rest ignored.
    """
    a = np.abs(y)
    n_rows, n_t = a.shape
    rows = np.arange(n_rows)
    t = np.broadcast_to(np.asarray(t, dtype=float), a.shape)
    ends = np.full(n_rows, n_t) if n_valid is None else np.asarray(n_valid, dtype=int)
    if n_valid is not None:
        a = np.where(np.arange(n_t) < ends[:, None], a, -np.inf)
    k = np.argmax(a, axis=1)
    best_v, best_t = a[rows, k], t[rows, k]
    if int(ends.min()) < 3:
        return best_v, best_t
    mid = a[:, 1:-1]
    inner = (mid >= a[:, :-2]) & (mid >= a[:, 2:])  # local maxima, by row
    if n_valid is not None:
        inner &= np.arange(1, n_t - 1) < (ends - 1)[:, None]  # interior of each record
    r, c = np.nonzero(inner)
    rank = parabolic_vertex(a[r, c], a[r, c + 1], a[r, c + 2])
    order = np.lexsort((-rank, r))  # by row, best first
    r, c = r[order], c[order] + 1
    place = np.arange(r.size) - np.searchsorted(r, r)  # rank within the row
    keep = place < n_candidates
    n_c = min(n_candidates, int(ends.min()) - 2)
    top = np.repeat(np.clip(k, 1, ends - 2)[:, None], n_c, axis=1)  # rows short of maxima
    top[r[keep], place[keep]] = c[keep]
    lo, hi = t[rows[:, None], top - 1], t[rows[:, None], top + 1]
    sub = np.linspace(0.0, 1.0, n_sub + 1)
    ts = lo[..., None] + (hi - lo)[..., None] * sub  # (n_rows, n_c, n_sub + 1)
    vs = np.abs(fun(ts.reshape(n_rows, -1))).reshape(ts.shape)
    flat = n_rows * n_c
    tv = vertex_times(vs.reshape(flat, -1), ts.reshape(flat, -1), (hi - lo).ravel(), n_sub).reshape(
        n_rows, n_c
    )
    vv = np.abs(fun(tv))
    all_v = np.concatenate([best_v[:, None], vs.reshape(n_rows, -1), vv], axis=1)
    all_t = np.concatenate([best_t[:, None], ts.reshape(n_rows, -1), tv], axis=1)
    j = np.argmax(all_v, axis=1)
    return all_v[rows, j], all_t[rows, j]
