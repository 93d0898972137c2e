"""Vectorised closed-form peak acceleration of many unit-mass oscillators started from rest.

Every quantity here is per unit generalised mass, so an acceleration (m/s^2 per kg of
GSDF mass) *is* the pseudo force of the paper's Eq. (4) in newtons. Arrays of length
``n`` ("items") carry one (frequency, damping ratio, step frequency) combination each.

Equation of motion of item ``r`` (unit mass)::

    x'' + 2 zeta omega x' + omega^2 x = Re sum_j F_j exp(i W_j t),   x(0) = x'(0) = 0

Exact solution (the vectorised form of :class:`footcheck.dynamics.sdof.ClosedFormResponse`)::

    a(t) = Re sum_j c_j exp(i W_j t) + Re(B exp(lambda t)),   lambda = -zeta omega + i omega_d
    c_j  = -W_j^2 F_j / (omega^2 - W_j^2 + 2 i zeta omega W_j)

with ``B = lambda^2 (C1 - i C2)`` the free vibration that cancels the steady state's
displacement and velocity at t = 0.

Stroboscopic form. For a force whose components are multiples of the step frequency
(period ``tau = 1/f_s``), write ``t = n tau + s`` with ``0 <= s < tau``::

    a(n tau + s) = p(s) + Re(b(s) z^n),   p(s) = a_p(s),  b(s) = B exp(lambda s),
    z = exp(lambda tau) = rho exp(i phi),  rho = exp(-q),  q = zeta omega tau.

For a fixed phase ``s`` the response seen once per step period is a constant plus a
damped rotating phasor. When the phasor turns slowly (``|phi|`` small: the natural
frequency is close to a multiple of ``f_s``, i.e. near resonance, where the transient
lasts longest) its extremes over ``n`` are found analytically: the continuous envelope
``exp(-q x) cos(x phi + beta)`` has its largest crest first, at a closed-form ``x1``, so
the discrete maximum over ``n`` in ``[0, N]`` is at ``0``, ``N``, ``floor(x1)`` or
``floor(x1) + 1``. Otherwise (fast beat) ``n`` is scanned directly in chunks until the
rigorous tail bound ``|a(t)| <= S + |B| rho^n`` (``S`` = steady-state peak) cannot exceed
the peak found so far by more than ``tail_tol``. The best sample of each item is finally
polished by Newton steps on ``a'(t) = 0`` of the exact closed form.
"""

from __future__ import annotations

import math

import numpy as np

from footcheck.arrays import exp_powers

TWO_PI = 2.0 * np.pi

#: slow-beat (analytic) branch is used when |phi| <= this (rad per step period)
SLOW_PHI = 0.5
#: values (items x phases x periods) of one step of the fast-beat scan: bounds its memory
SCAN_ELEMENTS = 2**21


def modal_coefficients(
    omega: np.ndarray, zeta: np.ndarray, w: np.ndarray, force: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Steady-state acceleration coefficients and free-vibration term, unit mass, from rest.

    Parameters
    ----------
    omega, zeta : (n,) arrays
        Natural circular frequency (rad/s) and damping ratio (-).
    w : (n, k) array
        Circular frequencies of the force components (rad/s).
    force : (n, k) or (k,) complex array
        Complex amplitudes ``F_j = A_j exp(i theta_j)`` (N per kg of mass, i.e. m/s^2).

    Returns
    -------
    c : (n, k) complex
        Acceleration coefficients of the steady state.
    b : (n,) complex
        Coefficient ``B`` of the free vibration ``Re(B exp(lambda t))`` in the acceleration.
    lam : (n,) complex
        ``-zeta omega + i omega_d``.
    """
    om = omega[:, None]
    x = force / (om**2 - w**2 + 2j * zeta[:, None] * om * w)  # displacement coefficients
    c = -(w**2) * x
    x0 = np.real(x.sum(axis=1))
    v0 = np.real((1j * w * x).sum(axis=1))
    zw = zeta * omega
    wd = omega * np.sqrt(1.0 - zeta**2)
    c1 = -x0
    c2 = (-v0 + zw * c1) / wd
    lam = -zw + 1j * wd
    return c, lam**2 * (c1 - 1j * c2), lam


def acceleration_derivatives(
    t: np.ndarray, c: np.ndarray, w: np.ndarray, b: np.ndarray, lam: np.ndarray, order: int = 2
) -> tuple[np.ndarray, ...]:
    """Acceleration and its first ``order`` (2, or 0 for the value alone) time derivatives
    at one time ``t[r]`` per item.

    With ``g_k = c_k exp(i w_k t)`` and ``h = b exp(lam t)``: ``a = sum Re g_k + Re h``,
    ``a' = -sum w_k Im g_k + Re(lam h)``, ``a'' = -sum w_k^2 Re g_k + Re(lam^2 h)``.
    ``t`` may carry leading axes (several times per item): ``t`` (..., n), ``c, w`` (n, k).
    All components at once, (k, ..., n) arrays: a polish calls this on a few thousand
    values, where the number of array operations, not their size, sets the cost.
    """
    if order not in (0, 2):
        raise ValueError(f"order must be 0 or 2, got {order}")
    k = w.shape[1]
    wt = w.T.reshape(k, *(1,) * (t.ndim - 1), -1)  # (k, 1.., n)
    if k > 1 and np.array_equal(w, w[:, :1] * np.arange(1, k + 1)):
        # components at 1, 2, 3 ... times the first (a walking load's harmonics): the
        # powers of the first's phasor, one exponential in all
        g = np.empty((k, *t.shape), dtype=complex)
        g[0] = np.exp(1j * (wt[0] * t))
        for j in range(1, k):
            np.multiply(g[j - 1], g[0], out=g[j])
    else:
        g = np.exp(1j * (wt * t))
    g *= c.T.reshape(wt.shape)
    gr, gi = g.real, g.imag
    s0 = gr.sum(axis=0)
    h = b * np.exp(lam * t)
    if order == 0:
        return (s0 + h.real,)
    s1 = (wt * gi).sum(axis=0)
    s2 = ((wt * wt) * gr).sum(axis=0)
    lh = lam * h
    return s0 + h.real, lh.real - s1, (lam * lh).real - s2


def polish(
    t: np.ndarray,
    c: np.ndarray,
    w: np.ndarray,
    b: np.ndarray,
    lam: np.ndarray,
    step: np.ndarray,
    t_max: np.ndarray,
    n_iter: int = 2,
) -> np.ndarray:
    """Largest ``|a|`` found by Newton steps on ``a'(t) = 0`` from the sample time ``t``.

    Each step is limited to ``step`` (the sampling interval) and to ``[0, t_max]``; only
    improvements are kept, so the result is never below ``|a(t)|``. Newton converges
    quadratically from within half a sample of the crest: a third step changed no
    ordinate of the default spectrum by more than 1e-14 (measured), so two are made.
    """
    a0, a1, a2 = acceleration_derivatives(t, c, w, b, lam)
    best = np.abs(a0)
    tt = t.copy()
    for it in range(n_iter):
        sgn = np.sign(a0)
        concave = sgn * a2 < 0
        dt = np.where(concave, -a1 / np.where(concave, a2, 1.0), 0.0)
        dt = np.clip(dt, -step, step)
        tt = np.clip(tt + dt, 0.0, t_max)
        if it == n_iter - 1:  # no step after this one: the value alone
            (a0,) = acceleration_derivatives(tt, c, w, b, lam, order=0)
        else:
            a0, a1, a2 = acceleration_derivatives(tt, c, w, b, lam)
        best = np.maximum(best, np.abs(a0))
    return best


#: Taylor coefficients of cos and sin about 0: for |d| <= SLOW_PHI = 0.5 the omitted
#: terms are below 7.3e-19 (d^16 / 16!) and 2.3e-17 (d^15 / 15!), under half an ulp of 1
_COS_TAYLOR = tuple((-1) ** k / math.factorial(2 * k) for k in range(8))
_SIN_TAYLOR = tuple((-1) ** k / math.factorial(2 * k + 1) for k in range(1, 7))


def _cos_sin_small(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``cos d`` and ``sin d`` for ``|d| <= 0.5`` by their Taylor polynomials (Horner in d^2).

    About a third of the cost of ``numpy.cos`` and ``numpy.sin`` on this argument range;
    within about an ulp of them (``sin d = d + d (d^2 (-1/6 + ...))``: the leading term
    exact).
    """
    d2 = d * d
    c = np.full_like(d, _COS_TAYLOR[-1])
    for a in _COS_TAYLOR[-2::-1]:
        c *= d2
        c += a
    s = np.full_like(d, _SIN_TAYLOR[-1])
    for a in _SIN_TAYLOR[-2::-1]:
        s *= d2
        s += a
    s *= d2
    s *= d
    s += d
    return c, s


def _slow_rows(q: np.ndarray, phi: np.ndarray, bcoef: np.ndarray) -> dict[str, np.ndarray]:
    """Per-item constants of :func:`_slow_candidates` (arrays of shape ``q.shape``).

    The envelope ``exp(-q x) cos(x phi + beta)`` has its crests where the phase
    ``x phi + beta`` is ``theta0 = atan2(phi, q) - sign(phi) pi / 2`` (mod 2 pi).
    """
    sg = np.where(phi >= 0.0, 1.0, -1.0)
    theta0 = np.arctan2(phi, q) - sg * (np.pi / 2)
    rho = np.exp(-q)
    return {
        "q": q,
        "phi": phi,
        "sg": sg,
        "theta0": theta0,
        "inv_phi": 1.0 / np.maximum(np.abs(phi), 1e-300),
        # a phasor that does not turn has no crest: e^{-q n} cos(beta) is monotone in n,
        # so n = 0 and n_max are its candidates (the crest's phase identity needs phi != 0)
        "turns": np.abs(phi) >= 1e-300,
        "c0": np.cos(theta0),
        "s0": np.sin(theta0),
        "c1": rho * np.cos(theta0 + phi),
        "s1": rho * np.sin(theta0 + phi),
        "absb": np.abs(bcoef),
    }


def _slow_candidates(el: dict[str, np.ndarray], row: dict[str, np.ndarray]):
    """Candidate values ``|p + Re(b(s) z^n)|`` and periods ``n`` of the slow-phasor extreme.

    The max over integer n in [0, n_max] of ``|p + amp exp(-q n) cos(n phi + beta)|``
    (``amp exp(i beta) = b(s)``) is at ``0``, ``n_max`` or the integers either side of
    the first crest ``x1`` of the envelope ``exp(-q x) cos(x phi + beta)`` or of its
    negative (half a turn on). With ``n1 = floor(x1) = x1 - f`` the phase at ``n1`` is
    ``theta0 - f phi`` (``|f phi| < |phi| <= SLOW_PHI``: :func:`_cos_sin_small`) and at
    ``n1 + 1`` ``theta0 + phi - f phi``, so no trigonometric function of an element is
    called. ``el`` holds element arrays (``p, br, bi`` = Re/Im b, ``beta, u, n_max`` and
    ``zr, zi`` = Re/Im ``z^n_max``), ``row`` the per-item constants of :func:`_slow_rows`
    broadcastable against them. Returns (values, periods): six arrays each, in the order
    0, n_max, then n1 and n1 + 1 for the crest and for the negative one; a candidate past
    ``n_max`` has the value ``-inf``, that of an endless window's ``n_max`` (``zr, zi``
    NaN) NaN.
    """
    p, br, bi, n_max = el["p"], el["br"], el["bi"], el["n_max"]
    values = [np.abs(p + br)]  # n = 0
    v = br * el["zr"]
    v -= bi * el["zi"]
    v += p
    values.append(np.abs(v, out=v))  # n = n_max
    periods = [np.zeros_like(n_max), n_max]
    # crest phase of the envelope, x phi in [0, 2 pi): sign(phi) (theta0 - beta) mod 2 pi
    y = row["theta0"] - el["beta"]
    y *= row["sg"]
    x = np.floor(y * (1.0 / TWO_PI))
    x *= -TWO_PI
    x += y
    np.maximum(x, 0.0, out=x)
    x_neg = x + np.pi  # the negative's crest, half a turn on
    x_neg -= TWO_PI * (x >= np.pi)
    cap = n_max + 1.0
    for sign, turn in ((1.0, x), (-1.0, x_neg)):
        x1 = turn * row["inv_phi"]
        np.minimum(x1, cap, out=x1)  # beyond the window: not a candidate (and finite)
        n1 = np.floor(x1)
        x1 -= n1  # f
        x1 *= row["phi"]  # f phi
        cf, sf = _cos_sin_small(x1)
        e = n1 + el["u"]
        e *= -row["q"]
        np.exp(e, out=e)
        e *= sign * row["absb"]  # +-|B| exp(-q (n1 + s / tau))
        a = row["c0"] * cf
        a += row["s0"] * sf
        a *= e
        a += p
        np.abs(a, out=a)
        values.append(np.where((n1 <= n_max) & row["turns"], a, -np.inf))
        b = row["c1"] * cf
        b += row["s1"] * sf
        b *= e
        b += p
        np.abs(b, out=b)
        n2 = n1 + 1.0
        values.append(np.where((n2 <= n_max) & row["turns"], b, -np.inf))
        periods += [n1, n2]
    return values, periods


def _top_local_maxima(v: np.ndarray, k: int) -> list[np.ndarray]:
    """Column indices of the ``k`` largest local maxima (cyclic) of each row of ``v``."""
    top = np.argmax(v, axis=1)
    if k == 1:  # the largest sample is the largest local maximum
        return [top]
    # local maxima (cyclic): not below either neighbour
    lm = v.copy()
    lm[:, 1:][v[:, 1:] < v[:, :-1]] = -np.inf
    lm[:, 0][v[:, 0] < v[:, -1]] = -np.inf
    lm[:, :-1][v[:, :-1] < v[:, 1:]] = -np.inf
    lm[:, -1][v[:, -1] < v[:, 0]] = -np.inf
    # the k largest, one at a time; a row with fewer than k repeats its global maximum
    rows = np.arange(v.shape[0])
    out = []
    for _ in range(min(k, v.shape[1])):
        j = np.argmax(lm, axis=1)
        out.append(np.where(lm[rows, j] > -np.inf, j, top))
        lm[rows, j] = -np.inf
    return out


def periodic_peak(
    omega: np.ndarray,
    zeta: np.ndarray,
    fs: np.ndarray,
    duration: np.ndarray,
    orders: np.ndarray,
    force: np.ndarray,
    *,
    floor: np.ndarray | None = None,
    samples_per_cycle: int = 24,
    tail_tol: float = 1e-3,
    chunk: int = 16,
    n_polish: int = 3,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Peak ``|a|`` over ``[0, duration]`` from rest under a force periodic in ``1/f_s``.

    Parameters
    ----------
    omega, zeta, fs, duration : (n,) arrays
        Natural circular frequency (rad/s), damping ratio, step frequency (Hz) and load
        duration (s; ``inf`` gives the steady-state peak alone).
    orders : (k,) array
        Harmonic orders; component ``j`` acts at ``orders[j] * f_s``.
    force : (k,) complex array
        ``A_j exp(i phi_j)`` per unit mass (N/kg).
    floor : (n,) array, optional
        Items whose upper bound ``sum |c_j| + |B|`` or ``S + |B|`` is below ``floor`` are
        not resolved: their "peak" is that upper bound (used by the step-frequency search
        to skip step frequencies that cannot be the worst; where the first bound already
        is below ``floor`` the returned ``steady`` is that bound too). ``floor = inf``
        returns the steady-state peaks and the bound ``S + |B|``.
    samples_per_cycle : int
        Phase samples per cycle of the fastest of ``max(order) f_s`` and ``f_d``.
    tail_tol : float
        Relative tolerance of the fast-beat tail bound.

    Returns
    -------
    peak : (n,) array
        Peak |acceleration| (per unit mass: the pseudo force, N).
    steady : (n,) array
        Steady-state peak |acceleration|.
    c : (n, k) complex
        Steady-state acceleration coefficients (for the governing harmonic).
    """
    w = TWO_PI * fs[:, None] * orders[None, :]
    c, bcoef, lam = modal_coefficients(omega, zeta, w, force)
    if floor is not None:
        # first screen, before any phase grid: |a(t)| <= sum_j |c_j| + |B| for every t
        bound = np.abs(c).sum(axis=1) + np.abs(bcoef)
        keep = ~((bound <= floor) & np.isfinite(floor))
        if not keep.all():
            peak, steady = bound.copy(), bound.copy()
            if keep.any():
                i = np.flatnonzero(keep)
                peak[i], steady[i], _ = periodic_peak(
                    omega[i],
                    zeta[i],
                    fs[i],
                    duration[i],
                    orders,
                    force,
                    floor=floor[i],
                    samples_per_cycle=samples_per_cycle,
                    tail_tol=tail_tol,
                    chunk=chunk,
                    n_polish=n_polish,
                )
            return peak, steady, c
    tau = 1.0 / fs
    ratio = max(float(orders.max()), float(np.max(omega / (TWO_PI * fs))))
    m = int(samples_per_cycle * np.ceil(ratio))
    u = np.arange(m) / m
    # steady state on the phase grid, then Newton polish
    arg = TWO_PI * np.outer(orders, u)  # (k, m)
    cos_t, sin_t = np.cos(arg), np.sin(arg)
    p = np.zeros((omega.size, m))  # (n, m); explicit sum: no BLAS threads for k = 4
    for k in range(orders.size):  # Re(c_k e^{i arg}) in real arithmetic
        p += c[:, k, None].real * cos_t[k]
        p -= c[:, k, None].imag * sin_t[k]
    j = np.argmax(np.abs(p), axis=1)
    zero = np.zeros(omega.size, dtype=complex)
    steady = polish(u[j] * tau, c, w, zero, lam, tau / m, np.full(omega.size, np.inf))
    if np.all(np.isinf(duration)):
        return steady, steady, c
    reach = np.abs(bcoef)
    peak = steady * (1.0 + 1e-6) + reach  # upper bound for every t
    todo = np.ones(omega.size, dtype=bool) if floor is None else peak > floor
    if not todo.any():
        return peak, steady, c
    i = np.flatnonzero(todo)
    peak[i] = _transient_peak(
        p[i],
        steady[i],
        c[i],
        w[i],
        bcoef[i],
        lam[i],
        tau[i],
        duration[i],
        u,
        tail_tol=tail_tol,
        chunk=chunk,
        n_polish=n_polish,
        floor=None if floor is None else np.broadcast_to(floor, omega.shape)[i],
    )
    return peak, steady, c


def _transient_peak(
    p, steady, c, w, bcoef, lam, tau, duration, u, *, tail_tol, chunk, n_polish, floor=None
):
    n, m = p.shape
    lam_tau = lam * tau
    q = -lam_tau.real
    phi = np.angle(np.exp(1j * lam_tau.imag))  # wrapped to (-pi, pi]
    # b(s_j) = B exp(lambda s_j), s_j = u_j tau: the powers of exp(lambda tau / m)
    b = exp_powers(lam_tau / m, m).T * bcoef[:, None]  # (n, m)
    br, bi = np.ascontiguousarray(b.real), np.ascontiguousarray(b.imag)
    n_max = np.floor(duration[:, None] / tau[:, None] - u[None, :])
    valid = n_max >= 0
    n_max = np.maximum(n_max, 0.0)
    best = np.full((n, m), -np.inf)  # max over n of |a(n tau + s_j)|
    best_n = np.zeros((n, m))
    tail = np.full(n, -np.inf)  # bound of |a| beyond a fast scan that ended early

    slow = (np.abs(phi) <= SLOW_PHI) & (
        TWO_PI * q / np.maximum(np.abs(phi), 1e-300) >= (q**2 + phi**2) / 4
    )
    slow_at = np.full(n, -1)  # position of an item among the slow ones
    slow_periods = None  # (slow item, phase) -> period of its best sample, set below
    if slow.any():
        i = np.flatnonzero(slow)
        slow_at[i] = np.arange(i.size)
        row = _slow_rows(q[i], phi[i], bcoef[i])
        nm = n_max[i]
        # z^n_max: n_max is floor(T / tau) at u = 0 and one less at some other phases
        # (0 <= u < 1; clipped to 0 where that is -1, with top = 0 then)
        top = nm[:, :1]
        ztop, zlow = (np.exp(lam_tau[i, None] * k) for k in (top, top - 1.0))
        zn = np.where(nm == top, ztop, zlow)
        zn[np.isinf(nm)] = np.nan  # an endless window has no last period: no candidate
        beta = np.angle(bcoef[i])[:, None] + np.outer(lam_tau[i].imag, u)
        slow_el = {
            "p": p[i],
            "br": br[i],
            "bi": bi[i],
            "beta": beta,
            "u": np.broadcast_to(u, nm.shape),
            "n_max": nm,
            "zr": zn.real,
            "zi": zn.imag,
        }
        slow_row = {k: v[:, None] for k, v in row.items()}
        values, _ = _slow_candidates(slow_el, slow_row)
        v = values[0]
        for x in values[1:]:
            np.fmax(v, x, out=v)  # fmax: the NaN of an endless window's n_max is no value
        best[i] = np.where(valid[i], v, -np.inf)

        def slow_periods(k: np.ndarray, jj: np.ndarray) -> np.ndarray:
            # the best period of slow item k at phase jj: its candidates there again
            el = {key: a[k, jj] for key, a in slow_el.items()}
            vals, nn = _slow_candidates(el, {key: a[k] for key, a in row.items()})
            pick = np.argmax(np.nan_to_num(np.stack(vals), nan=-np.inf), axis=0)
            return np.take_along_axis(np.stack(nn), pick[None, :], axis=0)[0]

    # fast phasor: scan n in chunks on compact copies of the unfinished items
    active = np.flatnonzero(~slow)
    if active.size:
        reach = np.abs(bcoef[active])
        ap, aq, aphi = p[active], q[active], phi[active]
        br, bi = br[active], bi[active]
        a_nmax = np.where(valid[active], n_max[active], -1.0)
        a_best, a_bn, a_st = best[active], best_n[active], steady[active]
        # the scan of an item ends once its bound cannot reach the peak found so far or
        # the floor (an item below the floor is not reported)
        a_fl = np.full(active.size, -np.inf) if floor is None else floor[active]
        top = a_nmax.max(axis=1)
        n0, size = 0, max(1, chunk // 4)
        while active.size:
            nn = n0 + np.arange(size, dtype=float)
            decay = np.exp(-aq[:, None] * nn[None, :])
            ang = aphi[:, None] * nn[None, :]
            zr, zi = decay * np.cos(ang), decay * np.sin(ang)  # (a, chunk)
            vals = br[:, :, None] * zr[:, None, :]
            vals -= bi[:, :, None] * zi[:, None, :]
            vals += ap[:, :, None]
            np.abs(vals, out=vals)
            if nn[-1] > a_nmax.min():  # a window ends within this step
                vals[nn[None, None, :] > a_nmax[:, :, None]] = -np.inf
            k = np.argmax(vals, axis=2)
            got = np.take_along_axis(vals, k[:, :, None], axis=2)[:, :, 0]
            better = got > a_best
            a_best = np.where(better, got, a_best)
            a_bn = np.where(better, nn[k], a_bn)
            n0 += size
            # short first chunks (most scans end early), at most SCAN_ELEMENTS values
            size = max(1, min(2 * size, 4 * chunk, SCAN_ELEMENTS // max(1, active.size * m)))
            bound = a_st + reach * np.exp(-aq * n0)
            done = (bound <= np.maximum(a_best.max(axis=1) * (1.0 + tail_tol), a_fl)) | (n0 > top)
            if done.any():
                best[active[done]], best_n[active[done]] = a_best[done], a_bn[done]
                tail[active[done]] = np.where(n0 > top, -np.inf, bound)[done]
                keep = ~done
                active, reach, ap, aq, aphi = (x[keep] for x in (active, reach, ap, aq, aphi))
                br, bi, a_nmax, a_best, a_bn = (x[keep] for x in (br, bi, a_nmax, a_best, a_bn))
                a_st, top, a_fl = a_st[keep], top[keep], a_fl[keep]

    def period_at(items: np.ndarray, jj: np.ndarray) -> np.ndarray:
        # the best period of each item at its phase jj (the slow ones recomputed there)
        out = best_n[items, jj]
        k = slow_at[items]
        on = k >= 0
        if slow_periods is not None and on.any():
            out[on] = slow_periods(k[on], jj[on])
        return out

    peak = best.max(axis=1)
    if floor is not None:
        # items that provably stay below the floor are not polished. Every t in [0, T]
        # is within half a sample spacing d of a sample, of T or of the tail; at an inner
        # maximum a' = 0, so |a| there exceeds its neighbour's by at most sup|a''| d^2 / 8
        at_end = np.isfinite(duration)
        a_end = np.zeros(n)
        if at_end.any():
            e = np.flatnonzero(at_end)
            a_end[e] = np.abs(
                acceleration_derivatives(duration[e], c[e], w[e], bcoef[e], lam[e], order=0)[0]
            )
        curv = (np.abs(c) * w**2).sum(axis=1) + np.abs(bcoef) * np.abs(lam) ** 2
        cap = np.maximum(np.maximum(peak, tail), a_end) + curv * (tau / m) ** 2 / 8.0
        below = cap <= floor
        if below.any():
            out = cap.copy()
            i = np.flatnonzero(~below)
            if i.size:
                out[i] = _polished(
                    best[i],
                    lambda r, jj: period_at(i[r], jj),
                    n_max[i],
                    u,
                    tau[i],
                    c[i],
                    w[i],
                    bcoef[i],
                    lam[i],
                    duration[i],
                    peak[i],
                    n_polish,
                )
            return out
    return _polished(best, period_at, n_max, u, tau, c, w, bcoef, lam, duration, peak, n_polish)


def _polished(best, period_at, n_max, u, tau, c, w, bcoef, lam, duration, peak, n_polish):
    """``peak`` raised by Newton polish of the best samples (phases x periods).

    ``period_at(items, phases)`` gives the period of each item's best sample at a phase.
    """
    n, m = best.shape
    rows = np.arange(n)
    # the lobes of neighbouring periods are nearly equal near a beat crest: polish the
    # best sample's period and its two neighbours at each of the best phases (one call)
    t0 = []
    for i, jj in enumerate(_top_local_maxima(best, n_polish)):
        n_best = period_at(rows, jj)
        for dn in (-1.0, 0.0, 1.0):
            nj = np.clip(n_best + dn, 0.0, n_max[rows, jj])
            t = (nj + u[jj]) * tau
            if i == 0 and dn < 0:
                # the best sample at the window's start (t = 0: a detuned oscillator's
                # response there is the load's own value) has no period before it; that
                # start polishes the best sample of the next phase instead, whose crest
                # can be above the start's (f = 9.296 Hz, zeta = 5 %, f_s = 2.2 Hz:
                # 350.87 N against the start's 350 N, which the search saw alone)
                s = np.flatnonzero((jj == 0) & (n_best == 0.0))
                if s.size:
                    # (with fewer phases than n_polish + 1 there is no next one: phase 0)
                    nxt = _top_local_maxima(best[s], n_polish + 1)[min(n_polish, m - 1)]
                    t[s] = (period_at(s, nxt) + u[nxt]) * tau[s]
            t0.append(t)
    # and the window's end: a crest just before T can lie in a period whose sample at
    # the crest's phase is after T (the phase's last period is one earlier)
    t0.append(np.where(np.isfinite(duration), duration, t0[0]))
    polished = polish(np.stack(t0), c, w, bcoef, lam, tau / m, duration)  # (3 n_polish + 1, n)
    return np.maximum(peak, polished.max(axis=0))


def modulated_peak(
    omega: np.ndarray,
    zeta: np.ndarray,
    fs: np.ndarray,
    duration: np.ndarray,
    orders: np.ndarray,
    w: np.ndarray,
    force: np.ndarray,
    *,
    floor: np.ndarray | None = None,
    samples_per_cycle: int = 24,
    n_polish: int = 3,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Peak ``|a|`` over ``[0, duration]`` from rest under a sine-modulated harmonic sum.

    The moving walker's GSDF force ``F(t) sin(Omega t)`` (paper, Table 5) has components
    at ``i W + Omega`` (first ``k`` columns of ``w``/``force``, from
    :meth:`footcheck.dynamics.sdof.HarmonicForce.sine_modulated`) and ``i W - Omega``
    (last ``k`` columns). It is not periodic, but on the stroboscopic grid
    ``t = n tau + s`` every ``i W`` term returns to its phase, so::

        a(n tau + s) = Re(P+(s) r^n + P-(s) conj(r)^n + b(s) z^n),  r = exp(i Omega tau)

    with ``P+-(s) = sum_i c_i+- exp(i (i W +- Omega) s)``: three phasors per phase ``s``,
    advanced period by period up to the end of the window (the crossing time; no tail).
    ``floor`` skips items whose bound ``sum |c| + |B|`` cannot reach it (peak ``-inf``).

    Returns
    -------
    peak, bound, c : (n,), (n,), (n, 2k)
        Peak |a|, the upper bound ``sum |c| + |B|`` and the steady coefficients.
    """
    c_all, b_all, lam_all = modal_coefficients(omega, zeta, w, force)
    bound = np.abs(c_all).sum(axis=1) + np.abs(b_all)
    peak = np.full(omega.size, -np.inf)
    todo = np.ones(omega.size, dtype=bool) if floor is None else bound > floor
    if not todo.any():
        return peak, bound, c_all
    i = np.flatnonzero(todo)
    c, bcoef, lam, w = c_all[i], b_all[i], lam_all[i], w[i]
    tau, dur = 1.0 / fs[i], duration[i]
    n, k = i.size, orders.size
    ratio = max(float(orders.max()), float(np.max(omega[i] * tau / TWO_PI)))
    m = int(samples_per_cycle * np.ceil(ratio))
    s = np.arange(m)[None, :] / m * tau[:, None]  # (n, m)
    pp = np.einsum("nk,nkm->nm", c[:, :k], np.exp(1j * w[:, :k, None] * s[:, None, :]))
    pm = np.einsum("nk,nkm->nm", c[:, k:], np.exp(1j * w[:, k:, None] * s[:, None, :]))
    omega_m = 0.5 * (w[:, 0] - w[:, k])  # Omega, from the first harmonic's pair
    r = np.exp(1j * omega_m * tau)[:, None]
    bs = bcoef[:, None] * np.exp(lam[:, None] * s)
    zb = np.exp(lam * tau)[:, None]
    n_max = np.floor((dur[:, None] - s) / tau[:, None])
    best = np.full((n, m), -np.inf)
    best_n = np.zeros((n, m))
    for step in range(int(n_max.max()) + 1):
        val = np.abs(np.real(pp + pm + bs))
        val[step > n_max] = -np.inf
        better = val > best
        best = np.where(better, val, best)
        best_n = np.where(better, step, best_n)
        pp, pm, bs = pp * r, pm * np.conj(r), bs * zb
    out = best.max(axis=1)
    rows = np.arange(n)
    t0 = []  # polished together: the period of each best phase's sample and its neighbours
    for jj in _top_local_maxima(best, n_polish):
        for dn in (-1.0, 0.0, 1.0):
            nj = np.clip(best_n[rows, jj] + dn, 0.0, np.maximum(n_max[rows, jj], 0.0))
            t0.append(nj * tau + s[rows, jj])
    if t0:
        out = np.maximum(out, polish(np.stack(t0), c, w, bcoef, lam, tau / m, dur).max(axis=0))
    peak[i] = out
    return peak, bound, c_all
