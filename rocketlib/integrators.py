"""The two integrators behind the flights: the chapter's RKF4(5) and a lean DOP853.

:func:`rkf45` is the chapter's own Runge-Kutta-Fehlberg 4(5) routine (Appendix D.4 of
the book, a MATLAB function), with which Example 13.3 was computed. To reproduce the
example's printed output to its last digit it keeps the routine's step-size control,
including two habits of it:

* the error allowed on a step is ``tol * max(max|y|, 1)``: one absolute bound for all
  the components of the state, set by the largest of them (for the gravity turn, the
  downrange distance or the altitude in metres);
* the solution is advanced with the fifth-order weights, and the last step is cut short
  to land on the final time only *after* its stages were evaluated with the longer step,
  so the final point carries a small extra error.

:func:`dop853` is the converged integrator of :func:`rocketlib.simulate_gravity_turn`
(its default ``integrator="adaptive"``) and :func:`rocketlib.simulate_ascent`: Dormand
and Prince's eighth-order method with its dense output and terminal events, located by
Brent's method (:func:`rocketlib._roots.brentq`) on the dense output. Its coefficients
are Hairer's, written out in :mod:`rocketlib._dop853`.
"""

from __future__ import annotations

import math

import numpy as np

from rocketlib import _dop853
from rocketlib._roots import brentq
from rocketlib._validation import require_positive, require_real

_A = np.array([0.0, 1 / 4, 3 / 8, 12 / 13, 1.0, 1 / 2])
_B = np.array(
    [
        [0.0, 0.0, 0.0, 0.0, 0.0],
        [1 / 4, 0.0, 0.0, 0.0, 0.0],
        [3 / 32, 9 / 32, 0.0, 0.0, 0.0],
        [1932 / 2197, -7200 / 2197, 7296 / 2197, 0.0, 0.0],
        [439 / 216, -8.0, 3680 / 513, -845 / 4104, 0.0],
        [-8 / 27, 2.0, -3544 / 2565, 1859 / 4104, -11 / 40],
    ]
)
_C4 = np.array([25 / 216, 0.0, 1408 / 2565, 2197 / 4104, -1 / 5, 0.0])
_C5 = np.array([16 / 135, 0.0, 6656 / 12825, 28561 / 56430, -9 / 50, 2 / 55])
_EPS = np.finfo(float).eps


RKF45_TOLERANCE = 1e-8
"""The error tolerance of the chapter's rkf45 routine (Appendix D.4), its default here."""


def rkf45(rates, t_span, y0, tol=RKF45_TOLERANCE, stop=None):
    """Integrate ``dy/dt = rates(t, y)`` with the chapter's RKF4(5) method.

    Parameters
    ----------
    rates : callable
        ``rates(t, y) -> sequence`` of the time derivatives of ``y``.
    t_span : tuple of float
        Start and end times ``(t0, tf)`` [s], ``tf > t0``.
    y0 : array_like
        State at ``t0``.
    tol : float, optional
        Relative tolerance on the largest state component (the chapter's 1e-8).
    stop : callable, optional
        ``stop(t, y) -> bool``, checked after every accepted step; the
        integration ends at the first step where it is true (an addition of
        ours, used to end a trajectory that has hit the ground).

    Returns
    -------
    t : numpy.ndarray
        Accepted times, ``t[0] = t0`` and ``t[-1] = tf`` (or the time at which
        ``stop`` became true).
    y : numpy.ndarray
        States at those times, shape ``(len(t), len(y0))``.

    Raises
    ------
    ValueError
        For a bad span or tolerance, or when the step size falls below the
        resolution of the time variable (the chapter's routine warns and stops
        there; we raise instead, so no truncated solution passes unnoticed).

    Examples
    --------
    dy/dt = y from y(0) = 1: every point but the last follows e^t to the tolerance; the
    last, shortened after its stages were taken with the longer step, misses e by 1e-3.

    >>> import math
    >>> t, y = rkf45(lambda t, y: y, (0.0, 1.0), [1.0])
    >>> bool(max(abs(y[:-1, 0] - [math.exp(s) for s in t[:-1]])) < 1e-7)
    True
    >>> float(t[-1]), round(float(y[-1, 0]) - math.e, 4)
    (1.0, 0.0009)
    """
    t0 = require_real("t_span[0]", t_span[0])
    tf = require_real("t_span[1]", t_span[1])
    if not tf > t0:
        raise ValueError(f"t_span must have t_span[1] > t_span[0], got {t_span}")
    require_positive("tol", tol)
    y = np.array(y0, dtype=float)
    stages = np.empty((6, y.size))
    t = t0
    h = (tf - t0) / 100
    times, states = [t], [y.copy()]
    while t < tf:
        for i in range(6):
            stages[i] = rates(t + _A[i] * h, y + h * (_B[i, :i] @ stages[:i]))
        te_max = np.max(np.abs(h * ((_C4 - _C5) @ stages)))
        te_allowed = tol * max(np.max(np.abs(y)), 1.0)
        delta = (te_allowed / (te_max + _EPS)) ** 0.2
        if te_max <= te_allowed:
            h = min(h, tf - t)
            t = t + h
            y = y + h * (_C5 @ stages)
            times.append(t)
            states.append(y.copy())
            if stop is not None and stop(t, y):
                break
        h = min(delta * h, 4 * h)
        if h < 16 * np.spacing(t):
            raise ValueError(f"rkf45: the step size fell below its minimum at t = {t:.6g}")
    return np.array(times), np.array(states)


# --- The converged integrator -------------------------------------------------------------
# Dormand and Prince's explicit Runge-Kutta method of order 8 with error estimators of
# orders 5 and 3 and a dense output of order 7 (E. Hairer, S. P. Norsett, G. Wanner,
# *Solving Ordinary Differential Equations I*, 2nd ed., Sec. II.10): the method of scipy's
# ``solve_ivp(method="DOP853")``, with the same coefficients (rocketlib._dop853) and the
# same step-size control. It is written out
# here, lean, because the live book runs the gravity turn in the reader's browser, where
# every Python-level call is expensive: the right-hand side is called with a plain list and
# may return any sequence, no wrapper sits between the stages, and the three extra stages of
# the dense output are only computed for the steps that are sampled.

_N_STAGES = _dop853.N_STAGES  # 12
_DOP_A = _dop853.A
_DOP_C = _dop853.C.tolist()
_DOP_E3 = _dop853.E3
_DOP_E5 = _dop853.E5
_DOP_D = _dop853.D
_DOP_A_EXTRA = _dop853.A_EXTRA
_DOP_C_EXTRA = _dop853.C_EXTRA.tolist()
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
# (stage, c_s, row s of A up to the diagonal) for the stages after the first
_DOP_STAGES = tuple((s, _DOP_C[s], _DOP_A[s, :s].copy()) for s in range(1, _N_STAGES))
_DOP_B12 = _dop853.B.copy()


class DenseSolution:
    """The result of :func:`dop853`: the accepted steps and a continuous solution.

    Attributes
    ----------
    t0, t_end : float
        Start and end of the integrated interval (``t_end`` is the event time when an
        event ended the integration).
    y_end : numpy.ndarray
        The state at ``t_end``.
    event : int or None
        Index of the event that ended the integration, else None.
    nfev : int
        Number of right-hand-side evaluations so far.
    last_step : float
        The step size the controller proposed last, a good first step for a continuation.
    """

    def __init__(self, rates, t0, y0):
        self._rates = rates
        self.t0 = self.t_end = t0
        self.y_end = np.array(y0, dtype=float)
        self._steps = []  # (t_old, h, y_old, K) per accepted step; K holds 13 stage rows
        self._dense = {}  # step index -> its 7 interpolation rows (n-vectors)
        self.event = None
        self.nfev = 0
        self.last_step = None

    def _coefficients(self, i):
        if i not in self._dense:
            t_old, h, y_old, k13, y_new = self._steps[i]
            k = np.empty((16, y_old.size))
            k[:13] = k13
            for s, (a, c) in enumerate(zip(_DOP_A_EXTRA, _DOP_C_EXTRA, strict=True), start=13):
                k[s] = self._rates(t_old + c * h, (y_old + h * (a[:s] @ k[:s])).tolist())
                self.nfev += 1
            dy = y_new - y_old
            f = np.empty((7, y_old.size))
            f[0] = dy
            f[1] = h * k[0] - dy
            f[2] = 2 * dy - h * (k[12] + k[0])
            f[3:] = h * (_DOP_D @ k)
            self._dense[i] = f
        return self._dense[i]

    def __call__(self, t):
        """The state at time(s) ``t`` in [t0, t_end]: shape (n,) for a float, (n, m) for m times."""
        steps = self._steps
        if np.ndim(t) == 0:
            t = float(t)
            lo, hi = 0, len(steps) - 1  # the last step starting at or before t
            while lo < hi:
                mid = (lo + hi + 1) // 2
                if steps[mid][0] <= t:
                    lo = mid
                else:
                    hi = mid - 1
            t_old, h, y_old = steps[lo][:3]
            x = (t - t_old) / h
            rows = self._coefficients(lo)
            y = (((((((rows[6] * x + rows[5]) * (1 - x) + rows[4]) * x + rows[3]) * (1 - x)
                    + rows[2]) * x + rows[1]) * (1 - x) + rows[0]) * x)
            return y + y_old
        times = np.asarray(t, dtype=float)
        starts = np.array([step[0] for step in steps])
        index = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, len(steps) - 1)
        rows = np.stack([self._coefficients(i) for i in range(len(steps))])[index]
        t_old = starts[index]
        h = np.array([step[1] for step in steps])[index]
        y_old = np.stack([step[2] for step in steps])[index]
        x = ((times - t_old) / h)[:, None]
        y = rows[:, 6]
        for j in range(5, -1, -1):
            y = y * (x if j % 2 == 1 else 1 - x) + rows[:, j]
        return (y * x + y_old).T


def _error_norm(k, h, scale):
    """Hairer's combined 5th/3rd-order error estimate of DOP853, as a scaled RMS norm."""
    err5 = (_DOP_E5 @ k) / scale
    err3 = (_DOP_E3 @ k) / scale
    e5, e3 = float(err5 @ err5), float(err3 @ err3)
    if e5 == 0 and e3 == 0:
        return 0.0
    return abs(h) * e5 / math.sqrt((e5 + 0.01 * e3) * scale.size)


def dop853(rates, t_span, y0, *, rtol, atol, first_step=None, events=()):
    """Integrate ``dy/dt = rates(t, y)`` with Dormand and Prince's DOP853, error-controlled.

    The converged solutions of :func:`rocketlib.simulate_gravity_turn` and
    :func:`rocketlib.simulate_ascent` use it. The method and its step-size control are those
    of scipy's ``solve_ivp(method="DOP853")``; the implementation is lean for speed.

    Parameters
    ----------
    rates : callable
        ``rates(t, y) -> sequence`` of the time derivatives; ``y`` is passed as a list of floats.
    t_span : tuple of float
        ``(t0, tf)`` with ``tf > t0`` [s].
    y0 : array_like
        State at ``t0``.
    rtol : float
        Relative tolerance, > 0.
    atol : float or array_like
        Absolute tolerance(s), >= 0, one per component or one for all.
    first_step : float, optional
        Initial step size [s]; by default Hairer's starting-step estimate.
    events : sequence of (callable, int), optional
        Terminal events ``(g, direction)``: the integration ends where ``g(t, y)`` crosses zero
        upward (direction +1) or downward (-1), located on the dense output.

    Returns
    -------
    DenseSolution
        Steps, end state, the event that ended the integration (if any), and the continuous
        solution.

    Raises
    ------
    ValueError
        For a bad span, or when the step size falls below the resolution of time.

    Examples
    --------
    >>> sol = dop853(lambda t, y: [y[0]], (0.0, 1.0), [1.0], rtol=1e-10, atol=1e-12)
    >>> f"{sol.y_end[0]:.9f}"
    '2.718281828'
    """
    t0 = require_real("t_span[0]", t_span[0])
    tf = require_real("t_span[1]", t_span[1])
    if not tf > t0:
        raise ValueError(f"t_span must have t_span[1] > t_span[0], got {t_span}")
    require_positive("rtol", rtol)
    sol = DenseSolution(rates, t0, y0)
    y = sol.y_end
    atol = np.broadcast_to(np.asarray(atol, dtype=float), y.shape)
    k = np.empty((13, y.size))
    f = np.asarray(rates(t0, y.tolist()), dtype=float)
    nfev = 1
    if first_step is None:  # Hairer's estimate, as scipy's select_initial_step
        scale = atol + np.abs(y) * rtol
        d0 = math.sqrt(float(np.mean((y / scale) ** 2)))
        d1 = math.sqrt(float(np.mean((f / scale) ** 2)))
        h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
        h0 = min(h0, tf - t0)
        f1 = np.asarray(rates(t0 + h0, (y + h0 * f).tolist()), dtype=float)
        nfev += 1
        d2 = math.sqrt(float(np.mean(((f1 - f) / scale) ** 2))) / h0
        h1 = max(1e-6, h0 * 1e-3) if max(d1, d2) <= 1e-15 else (0.01 / max(d1, d2)) ** 0.125
        h_abs = min(100 * h0, h1, tf - t0)
    else:
        h_abs = min(require_positive("first_step", first_step), tf - t0)
    g_old = [g(t0, y.tolist()) for g, _ in events]
    t = t0
    while t < tf:
        min_step = 10 * (np.nextafter(t, math.inf) - t)
        h_abs = max(h_abs, min_step)
        rejected = False
        while True:
            if h_abs < min_step:
                raise ValueError(f"dop853: the step size fell below its minimum at t = {t:.6g}")
            t_new = min(t + h_abs, tf)
            h = t_new - t
            k[0] = f
            for s, c, a in _DOP_STAGES:
                k[s] = rates(t + c * h, (y + h * (a @ k[:s])).tolist())
            y_new = y + h * (_DOP_B12 @ k[:_N_STAGES])
            k[12] = f_new = np.asarray(rates(t_new, y_new.tolist()), dtype=float)
            nfev += _N_STAGES
            scale = atol + np.maximum(np.abs(y), np.abs(y_new)) * rtol
            error = _error_norm(k, h, scale)
            if error < 1:
                factor = _MAX_FACTOR if error == 0 else min(_MAX_FACTOR,
                                                          _SAFETY * error ** -0.125)
                h_abs *= min(1.0, factor) if rejected else factor
                break
            h_abs *= max(_MIN_FACTOR, _SAFETY * error**-0.125)
            rejected = True
        sol._steps.append((t, h, y, k.copy(), y_new))
        t, y, f = t_new, y_new, f_new
        if events:
            y_list = y.tolist()
            g_new = [g(t, y_list) for g, _ in events]
            fired = [i for i, ((_, d), a, b) in enumerate(zip(events, g_old, g_new, strict=True))
                     if (d > 0 and a < 0 <= b) or (d < 0 and a > 0 >= b)]
            if fired:
                sol.nfev += nfev
                t_old = sol._steps[-1][0]
                hits = []
                for i in fired:
                    g = events[i][0]

                    def along(s, g=g):
                        return g(s, sol(s).tolist())

                    hits.append((brentq(along, t_old, t, xtol=4 * _EPS, rtol=4 * _EPS), i))
                t_event, i_event = min(hits)
                y_event = sol(t_event)
                sol.t_end, sol.y_end, sol.event = t_event, y_event, i_event
                sol.last_step = h_abs
                return sol
            g_old = g_new
    sol.t_end, sol.y_end, sol.nfev, sol.last_step = t, y, sol.nfev + nfev, h_abs
    return sol
