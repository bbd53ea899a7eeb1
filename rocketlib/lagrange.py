"""Constrained extrema and the Lagrange multiplier, Section 13.6.1.

A function f(x, y) is stationary on a curve g(x, y) = 0 where
``h = f + eta g`` (Eq. 13.65) is stationary in x, y and eta (Eq. 13.66): there
grad f is parallel to grad g and ``eta = -df/dn / |grad g|`` along the normal.

:func:`extrema_on_circle` finds those points when the constraint is a circle,
``g = (x - a)^2 + (y - b)^2 - r^2``, as in Problem 13.5. Instead of solving
Eqs. (13.66) symbolically it walks round the circle, ``x = a + r cos t``,
``y = b + r sin t``, brackets every local maximum and minimum of f(t) on a
fine grid and refines each one; the multiplier then follows from the normal
derivative of f. No root is missed that the grid resolves, which a Newton
solution of Eqs. (13.66) from a few starting points cannot promise.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from rocketlib._validation import require_int_at_least, require_positive, require_real


@dataclass(frozen=True)
class ConstrainedExtremum:
    """A point of a circle at which a function is stationary along the circle.

    Attributes
    ----------
    x, y : float
        Coordinates of the point.
    value : float
        The function's value there.
    multiplier : float
        The Lagrange multiplier eta of Eqs. (13.65)-(13.66) for the constraint
        written ``g = (x - a)^2 + (y - b)^2 - r^2 = 0``.
    kind : str
        ``"maximum"`` or ``"minimum"``: local, along the circle.
    """

    x: float
    y: float
    value: float
    multiplier: float
    kind: str


def _evaluate(function, x, y):
    values = np.asarray(function(x, y), dtype=float)
    if values.shape != x.shape:
        raise ValueError(
            "function must accept numpy arrays x, y and return one value per point "
            f"(shape {x.shape}), got shape {values.shape}"
        )
    if not np.all(np.isfinite(values)):
        raise ValueError("function must be finite on the circle, got NaN or infinity")
    return values


def extrema_on_circle(function, *, center=(0.0, 0.0), radius=1.0, samples=3600):
    """Local extrema of f(x, y) on the circle (x - a)^2 + (y - b)^2 = r^2, Eqs. (13.65)-(13.66).

    Parameters
    ----------
    function : callable
        ``function(x, y)`` taking numpy arrays and returning an array of the
        same shape (e.g. ``lambda x, y: (x + y)**2``); smooth near the circle.
    center : tuple of float, optional
        Centre (a, b) of the circle. Default (0, 0).
    radius : float, optional
        Radius r, > 0. Default 1.
    samples : int, optional
        Grid points round the circle used to bracket the extrema, >= 8; two
        extrema closer than about two grid steps may be missed. Default 3600.

    Returns
    -------
    tuple of ConstrainedExtremum
        Every local maximum and minimum along the circle, in increasing order
        of value (of x for equal values).

    Raises
    ------
    ValueError
        For invalid input, or if the function is constant on the circle
        (every point is then stationary).

    Examples
    --------
    Problem 13.5, z = (x + y)^2 on (x - 1)^2 + y^2 = 1:

    >>> found = extrema_on_circle(lambda x, y: (x + y) ** 2, center=(1.0, 0.0), radius=1.0)
    >>> [(e.kind, round(e.value, 4)) for e in found]
    [('minimum', 0.0), ('minimum', 0.0), ('maximum', 0.1716), ('maximum', 5.8284)]
    """
    if not callable(function):
        raise ValueError(f"function must be callable as function(x, y), got {function!r}")
    if (
        isinstance(center, str)
        or not isinstance(center, tuple | list | np.ndarray)
        or len(center) != 2
        or not all(isinstance(v, numbers.Real) for v in center)
    ):
        raise ValueError(f"center must be a pair of numbers (a, b), got {center!r}")
    a, b = (require_real(f"center[{i}]", v) for i, v in enumerate(center))
    r = require_positive("radius", radius)
    n = require_int_at_least("samples", samples, 8)

    # scipy only here, on first use: the rest of rocketlib, the live book's path among it,
    # runs without it
    from scipy import optimize

    t = 2 * math.pi * np.arange(n) / n
    f = _evaluate(function, a + r * np.cos(t), b + r * np.sin(t))
    scale = max(1.0, float(np.max(np.abs(f))))
    if np.ptp(f) <= 1e-12 * scale:
        raise ValueError("function is constant on the circle: every point is stationary")

    def along(s, radius=r):
        s = np.atleast_1d(s)
        return _evaluate(function, a + radius * np.cos(s), b + radius * np.sin(s))

    before, after = np.roll(f, 1), np.roll(f, -1)
    found = []
    for kind, sign, where in (
        ("maximum", -1.0, (f > before) & (f >= after)),
        ("minimum", 1.0, (f < before) & (f <= after)),
    ):
        for i in np.flatnonzero(where):
            step = 2 * math.pi / n
            best = optimize.minimize_scalar(
                lambda s, sign=sign: sign * float(along(s)[0]),
                bounds=(t[i] - step, t[i] + step),
                method="bounded",
                options={"xatol": 1e-12},
            )
            s = float(best.x)
            dr = 1e-6 * r
            df_dn = float(along(s, r + dr)[0] - along(s, r - dr)[0]) / (2 * dr)
            found.append(
                ConstrainedExtremum(
                    x=a + r * math.cos(s),
                    y=b + r * math.sin(s),
                    value=float(along(s)[0]),
                    multiplier=-df_dn / (2 * r),  # grad g = 2 r (unit normal)
                    kind=kind,
                )
            )
    return tuple(sorted(found, key=lambda e: (e.value, e.x)))
