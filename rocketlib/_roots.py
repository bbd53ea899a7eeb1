"""A root of a function of one variable inside a bracket: Brent's method.

Every root rocketlib solves for (an event of a flight, a burn time, the Lagrange
multiplier of optimal staging, a pitchover angle) is a zero of a smooth function of one
variable between two points where it has opposite signs. :func:`brentq` finds it by
R. P. Brent's method (*Algorithms for Minimization without Derivatives*, 1973, ch. 4):
inverse quadratic interpolation or a secant step where they behave, bisection where they
do not, so it never leaves the bracket and needs at most a few bisections' worth of calls.

The steps are those of ``scipy.optimize.brentq`` (its C routine follows Brent's ALGOL
one), in the same order of floating-point operations, so both give the same root. It is
here, and not taken from scipy, so that a flight needs no scipy: importing
``scipy.optimize`` brings in some three hundred modules and, in the live book, a 13 MB
package and OpenBLAS, which the reader's browser would unpack and compile before the
gravity-turn figure could draw.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable

_EPS = sys.float_info.epsilon  # the spacing of doubles at 1


def brentq(function: Callable[[float], float], a: float, b: float, *, xtol: float = 2e-12,
           rtol: float = 4 * _EPS, maxiter: int = 100) -> float:
    """A zero of ``function`` between ``a`` and ``b``, by Brent's method.

    Parameters
    ----------
    function : callable
        f(x) -> float; f(a) and f(b) must not have the same sign.
    a, b : float
        The ends of the bracket (in either order), in the unit of x.
    xtol, rtol : float
        The root is returned once the bracket is narrower than about
        ``xtol + rtol * |x|``; ``rtol`` is at least 4 eps (finer is below the spacing of
        doubles).
    maxiter : int
        The most steps taken before giving up.

    Returns
    -------
    float
        x in [a, b] with f(x) = 0 to within the tolerance (or exactly, if met on the way).

    Raises
    ------
    ValueError
        If f(a) and f(b) have the same sign, a tolerance is out of range, or the steps
        run out.

    Examples
    --------
    >>> round(brentq(lambda x: x * x - 2.0, 0.0, 2.0), 12)
    1.414213562373
    """
    if not xtol > 0:
        raise ValueError(f"xtol must be positive, got {xtol!r}")
    if not rtol >= 4 * _EPS:
        raise ValueError(f"rtol must be at least 4 eps = {4 * _EPS:.3g}, got {rtol!r}")
    x_pre, x_cur = float(a), float(b)
    f_pre, f_cur = float(function(x_pre)), float(function(x_cur))
    if math.isnan(f_pre) or math.isnan(f_cur):
        raise ValueError(f"the function is NaN at an end of the bracket [{a!r}, {b!r}]")
    if f_pre * f_cur > 0:
        raise ValueError(f"f(a) and f(b) must have opposite signs: f({a!r}) = {f_pre!r}, "
                         f"f({b!r}) = {f_cur!r}")
    if f_pre == 0:
        return x_pre
    if f_cur == 0:
        return x_cur
    x_blk = f_blk = s_pre = s_cur = 0.0
    for _ in range(maxiter):
        if f_pre != 0 and f_cur != 0 and (f_pre < 0) != (f_cur < 0):
            # the root lies between x_pre and x_cur: x_blk keeps the far end of the bracket
            x_blk, f_blk = x_pre, f_pre
            s_pre = s_cur = x_cur - x_pre
        if abs(f_blk) < abs(f_cur):  # x_cur is always the best point so far
            x_pre, x_cur, x_blk = x_cur, x_blk, x_cur
            f_pre, f_cur, f_blk = f_cur, f_blk, f_cur
        delta = (xtol + rtol * abs(x_cur)) / 2
        s_bis = (x_blk - x_cur) / 2
        if f_cur == 0 or abs(s_bis) < delta:
            return x_cur
        if abs(s_pre) > delta and abs(f_cur) < abs(f_pre):
            if x_pre == x_blk:  # a secant step
                s_try = -f_cur * (x_cur - x_pre) / (f_cur - f_pre)
            else:  # inverse quadratic interpolation through the three points
                d_pre = (f_pre - f_cur) / (x_pre - x_cur)
                d_blk = (f_blk - f_cur) / (x_blk - x_cur)
                s_try = -f_cur * (f_blk * d_blk - f_pre * d_pre) / (d_blk * d_pre * (f_blk - f_pre))
            if 2 * abs(s_try) < min(abs(s_pre), 3 * abs(s_bis) - delta):
                s_pre, s_cur = s_cur, s_try  # the interpolated step is good
            else:
                s_pre = s_cur = s_bis  # it is not: bisect
        else:
            s_pre = s_cur = s_bis
        x_pre, f_pre = x_cur, f_cur
        x_cur += s_cur if abs(s_cur) > delta else math.copysign(delta, s_bis)
        f_cur = float(function(x_cur))
    raise ValueError(f"no root to the tolerance within maxiter = {maxiter} steps "
                     f"(bracket [{a!r}, {b!r}])")
