"""rocketlib.lagrange against extrema worked out by hand, Eqs. (13.65)-(13.66).

On a circle g = (x - a)^2 + (y - b)^2 - r^2 = 0, h = f + eta g is stationary where
grad f = -eta grad g: the extrema of f along the circle, each with its multiplier
eta = -(grad f . grad g) / |grad g|^2. Each case below has its points in closed form.
"""

import math

import numpy as np
import pytest

from rocketlib.lagrange import extrema_on_circle

S = 1 / math.sqrt(2)


def _found(function, **circle):
    return [(e.kind, e.x, e.y, e.value, e.multiplier)
            for e in extrema_on_circle(function, **circle)]


def _check(found, expected):
    """Each expected point found once (points of equal value come in either order)."""
    assert len(found) == len(expected)
    values = [f[3] for f in found]
    assert values == sorted(values)
    for want in expected:
        near = [got for got in found if got[0] == want[0]
                and math.dist(got[1:3], want[1:3]) < 1e-6]
        assert len(near) == 1, f"{want} not found once in {found}"
        assert near[0][1:] == pytest.approx(want[1:], abs=1e-7)


def test_a_linear_function_on_the_unit_circle():
    # f = x + y: extreme where the circle's normal is (1, 1); eta = -(x + y) / 2 there
    _check(_found(lambda x, y: x + y),
           [("minimum", -S, -S, -math.sqrt(2), S), ("maximum", S, S, math.sqrt(2), -S)])


def test_a_product_has_four_extrema():
    # f = x y on the unit circle: +-1/2 at the diagonals; eta = -x y there
    _check(_found(lambda x, y: x * y),
           [("minimum", -S, S, -0.5, 0.5), ("minimum", S, -S, -0.5, 0.5),
            ("maximum", -S, -S, 0.5, -0.5), ("maximum", S, S, 0.5, -0.5)])


def test_a_circle_off_the_origin():
    # f = x on the circle of radius 2 about (3, -1): x = 1 and x = 5; eta = -+1/4
    _check(_found(lambda x, y: x, center=(3.0, -1.0), radius=2.0),
           [("minimum", 1.0, -1.0, 1.0, 0.25), ("maximum", 5.0, -1.0, 5.0, -0.25)])


def test_the_multiplier_satisfies_eq_13_66():
    # at each point, grad f + eta grad g = 0 (by finite differences of f)
    def f(x, y):
        return np.exp(0.3 * x) * (1 + y**2)

    a, b, r = 0.5, 0.2, 1.5
    for e in extrema_on_circle(f, center=(a, b), radius=r):
        d = 1e-6
        fx = (f(np.array(e.x + d), np.array(e.y)) - f(np.array(e.x - d), np.array(e.y))) / (2 * d)
        fy = (f(np.array(e.x), np.array(e.y + d)) - f(np.array(e.x), np.array(e.y - d))) / (2 * d)
        grad_g = (2 * (e.x - a), 2 * (e.y - b))
        assert (e.x - a) ** 2 + (e.y - b) ** 2 == pytest.approx(r**2, rel=1e-12)
        assert fx + e.multiplier * grad_g[0] == pytest.approx(0.0, abs=1e-6)
        assert fy + e.multiplier * grad_g[1] == pytest.approx(0.0, abs=1e-6)


@pytest.mark.parametrize(("kwargs", "name"), [
    ({"function": 3.0}, "function"),
    ({"function": lambda x, y: x, "radius": 0.0}, "radius"),
    ({"function": lambda x, y: x, "center": (1.0,)}, "center"),
    ({"function": lambda x, y: x, "samples": 4}, "samples"),
    ({"function": lambda x, y: 1.0}, "function"),  # one value, not one per point
    ({"function": lambda x, y: np.ones_like(x)}, "constant"),
    ({"function": lambda x, y: x / 0.0}, "finite"),
])
def test_bad_input_is_refused_by_name(kwargs, name):
    function = kwargs.pop("function")
    with np.errstate(divide="ignore", invalid="ignore"), pytest.raises(ValueError, match=name):
        extrema_on_circle(function, **kwargs)
