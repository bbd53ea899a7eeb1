"""The chapter's Runge-Kutta-Fehlberg 4(5) integrator, for reproducing its tables.

Example 13.3 was computed with the chapter's own ``rkf45`` routine (Appendix
D.4 of the book, a MATLAB function). To reproduce its printed output to the
last digit we need the same method with the same step-size control, including
its two peculiarities:

* the error allowed on a step is ``tol * max(max|y|, 1)``: one absolute bound
  for all state components, set by the largest of them (for the gravity turn,
  the downrange distance or altitude in metres);
* the solution is advanced with the fifth-order weights, and the last step is
  shortened to land on the final time *after* its stages were evaluated with
  the longer step, so the final point carries a small extra error.

For converged answers use :func:`rocketlib.simulate_gravity_turn` with its
default ``integrator="adaptive"`` instead.
"""

from __future__ import annotations

import numpy as np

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


def rkf45(rates, t_span, y0, tol=1e-8, stop=None):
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
