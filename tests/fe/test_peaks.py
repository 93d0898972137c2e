"""refine_rows (footcheck.fe.peaks) is refine_peak row by row, with fun called twice in all.

Reference: footcheck.dynamics.peaks.refine_peak (tests/dynamics). The same candidates and
sub-samples are evaluated, so the peaks and times agree to round-off (1e-14 relative).
"""

import numpy as np

from footcheck.dynamics.peaks import refine_peak
from footcheck.fe.peaks import refine_rows

W = np.array([[3.1, 7.4, 11.0], [2.0, 5.5, 9.9], [4.4, 4.5, 13.0], [1.0, 1.0, 1.0]])
A = np.array([[1.0, 0.4, 0.2], [0.3, 1.2, -0.5], [0.7, 0.7, 0.1], [0.0, 0.0, 0.0]])


def fun(t):
    t = np.asarray(t, dtype=float)
    return np.einsum("pj,pjt->pt", A, np.cos(W[:, :, None] * t[None, None, :] + 0.3))


def test_rows_match_refine_peak_and_fun_is_called_twice():
    t = np.linspace(0.0, 20.0, 2001)
    calls = []

    def counted(x):
        calls.append(x.size)
        return fun(x)

    peaks, times = refine_rows(counted, t, fun(t))
    assert len(calls) == 2
    for j in range(W.shape[0]):
        want = refine_peak(lambda x, j=j: fun(x)[j], t, fun(t)[j])
        assert np.isclose(peaks[j], want[0], rtol=1e-14, atol=0.0)
        assert np.isclose(times[j], want[1], rtol=1e-14, atol=0.0)


def test_own_rows_match_refine_peak_per_row():
    # refine_own_rows: each row evaluated at its own candidate times (fun takes (rows, T));
    # the same candidates (best parabolic vertices), sub-samples and vertex step per row as
    # refine_peak, so the same peaks to round-off.
    from footcheck.fe.peaks import refine_own_rows

    t = np.linspace(0.0, 20.0, 2001)
    rows = np.arange(W.shape[0])

    def own(ts):
        return np.einsum("pj,pjt->pt", A, np.cos(W[:, :, None] * ts[:, None, :] + 0.3))

    calls = []

    def counted(ts):
        calls.append(ts.shape)
        return own(ts)

    peaks, times = refine_own_rows(counted, t, fun(t))
    assert len(calls) == 2 and all(c[0] == rows.size for c in calls)
    for j in rows:
        want = refine_peak(lambda x, j=j: fun(x)[j], t, fun(t)[j])
        assert np.isclose(peaks[j], want[0], rtol=1e-14, atol=0.0)
        assert np.isclose(times[j], want[1], rtol=1e-14, atol=0.0)
