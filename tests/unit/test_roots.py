"""rocketlib._roots.brentq: Brent's method, against closed-form roots and scipy's brentq."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq as scipy_brentq

from rocketlib._roots import brentq

EPS = np.finfo(float).eps


@pytest.mark.parametrize(("function", "a", "b", "root"), [
    (lambda x: x * x - 2.0, 0.0, 2.0, math.sqrt(2.0)),
    (math.sin, 3.0, 4.0, math.pi),
    (lambda x: math.exp(x) - 3.0, -1.0, 5.0, math.log(3.0)),
    (lambda x: math.cos(x) - x, 0.0, 1.0, 0.7390851332151607),  # the Dottie number
    (lambda x: x**3 - 2 * x - 5, 3.0, 2.0, 2.0945514815423265),  # Wallis's cubic; b < a
])
def test_closed_form_roots(function, a, b, root):
    assert brentq(function, a, b, xtol=1e-14, rtol=4 * EPS) == pytest.approx(root, abs=2e-14)


def test_same_steps_as_scipy():
    # the same iteration as scipy's C routine, so the very same double, and the same
    # failures where the tolerance cannot be met in 100 steps
    rng = np.random.default_rng(7)
    functions = [lambda x: x**3 - 2 * x - 5, math.sin, lambda x: math.atan(x - 0.3) * 1e6,
                 lambda x: (x - 1e-3) ** 3, lambda x: math.tanh(50 * (x - 0.7))]
    compared = 0
    for function in functions:
        for _ in range(60):
            a, b = rng.uniform(-4, 4, 2)
            if function(a) * function(b) > 0:
                continue
            xtol = float(rng.choice([1e-12, 1e-9, 1e-6]))
            try:
                expected = scipy_brentq(function, a, b, xtol=xtol)
            except RuntimeError:  # not converged in 100 steps: nor here
                with pytest.raises(ValueError, match="maxiter"):
                    brentq(function, a, b, xtol=xtol)
                continue
            assert brentq(function, a, b, xtol=xtol) == expected
            compared += 1
    assert compared > 100


def test_ends_and_exact_zeros():
    assert brentq(lambda x: x, 0.0, 1.0) == 0.0
    assert brentq(lambda x: x - 1.0, 0.0, 1.0) == 1.0


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"xtol": 0.0}, "xtol must be positive"),
    ({"rtol": 1e-17}, "rtol must be at least 4 eps"),
    ({"xtol": 1e-300, "rtol": 4 * EPS, "maxiter": 3}, "maxiter = 3"),
])
def test_bad_tolerances_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        brentq(lambda x: x**3 - 2 * x - 5, 2.0, 3.0, **kwargs)


def test_a_bracket_without_a_sign_change_is_refused():
    with pytest.raises(ValueError, match="opposite signs"):
        brentq(lambda x: x * x + 1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="NaN"):
        brentq(lambda x: math.nan, 0.0, 1.0)
