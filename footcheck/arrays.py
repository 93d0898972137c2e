"""Small array helpers that keep a check's start-up light.

``numpy.unique`` without its index outputs and ``numpy.median`` import ``numpy.ma`` on their
first call (to test for a masked array; numpy 2.x), about 10 ms of a one-bridge run's
start-up, for arrays that are never masked here. :func:`unique_sorted` and :func:`median`
are the same operations without that import.
"""

from __future__ import annotations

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
