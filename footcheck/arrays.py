"""Small array helpers shared by the solvers.

``numpy.unique`` without its index outputs and ``numpy.median`` import ``numpy.ma`` on their
first call (to test for a masked array; numpy 2.x), about 10 ms of a one-bridge run's
start-up, for arrays that are never masked here. :func:`unique_sorted` and :func:`median`
are the same operations without that import. :func:`exp_powers` tabulates the powers of
many complex ratios at once (the FE hold's recurrence, the spectrum kernel's phase grid).
"""

from __future__ import annotations

import math

import numpy as np


def unique_sorted(a) -> np.ndarray:
    """The sorted distinct values of ``a`` (flattened), as ``numpy.unique(a)`` gives them
    for an array without NaN: sort, then keep each value that differs from the one before."""
    out = np.sort(np.asarray(a).ravel())
    if out.size < 2:
        return out
    keep = np.empty(out.size, dtype=bool)
    keep[0] = True
    np.not_equal(out[1:], out[:-1], out=keep[1:])
    return out[keep]


def median(a) -> float:
    """The median of ``a`` (flattened, no NaN), as ``numpy.median`` gives it: the middle
    value, or the mean of the two middle values of an even count."""
    v = np.sort(np.asarray(a, dtype=float).ravel())
    if v.size == 0:
        raise ValueError("the median of no values")
    m = v.size // 2
    return float(v[m]) if v.size % 2 else float((v[m - 1] + v[m]) / 2.0)


def exp_powers(log_a: np.ndarray, n: int) -> np.ndarray:
    """``exp(m log_a)`` for m < n (rows) and each element of ``log_a`` (columns), shape
    ``(n, *log_a.shape)``, as ``exp(q r log_a) exp(j log_a)`` with ``m = q r + j``,
    ``j < r = ceil(sqrt(n))``: about ``2 sqrt(n)`` complex exponentials instead of ``n``,
    the same rounding of ``log_a`` carried (relative error ~ m |log_a| eps either way) and
    one product more."""
    log_a = np.asarray(log_a)
    r = max(1, math.isqrt(n - 1) + 1) if n > 1 else 1
    fine = np.exp(np.arange(r).reshape(-1, *(1,) * log_a.ndim) * log_a)  # (r, ...)
    coarse = np.exp(np.arange(-(-n // r)).reshape(-1, *(1,) * log_a.ndim) * (r * log_a))
    return (coarse[:, None] * fine[None, :]).reshape(-1, *log_a.shape)[:n]
