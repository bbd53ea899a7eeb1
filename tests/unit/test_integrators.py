"""rocketlib.integrators against exact solutions and scipy: the chapter's RKF4(5) and DOP853.

References: closed-form solutions (exponential growth, the harmonic oscillator, a body thrown
upward under constant gravity) and scipy's ``solve_ivp(method="DOP853")``, whose method and
step-size control rocketlib's DOP853 follows.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rocketlib.integrators import dop853, rkf45

G = 9.81  # m/s^2
V_UP = 10.0  # m/s, the thrown body's initial speed


def _oscillator(t, y):
    return [y[1], -y[0]]


def _thrown(t, y):
    return [y[1], -G]


def _exact_oscillator(t):
    return np.array([np.cos(t), -np.sin(t)])


def _van_der_pol(t, y):
    return [y[1], 5.0 * (1 - y[0] ** 2) * y[1] - y[0]]


@pytest.mark.parametrize("rtol", [1e-6, 1e-9, 1e-12])
def test_dop853_follows_the_exponential_to_its_tolerance(rtol):
    sol = dop853(lambda t, y: [y[0]], (0.0, 2.0), [1.0], rtol=rtol, atol=rtol * 1e-3)
    assert sol.t_end == 2.0 and sol.event is None
    assert sol.y_end[0] == pytest.approx(math.exp(2.0), rel=20 * rtol)


def test_dop853_error_falls_with_the_tolerance():
    errors = [abs(dop853(_oscillator, (0.0, 20.0), [1.0, 0.0], rtol=rtol, atol=1e-3 * rtol)
                  .y_end - _exact_oscillator(20.0)).max() for rtol in (1e-5, 1e-8, 1e-11)]
    assert errors[0] > 100 * errors[1] > 1e4 * errors[2]


def test_dop853_dense_output_between_the_steps():
    sol = dop853(_oscillator, (0.0, 10.0), [1.0, 0.0], rtol=1e-10, atol=1e-12)
    times = np.linspace(0.0, 10.0, 101)
    assert np.abs(sol(times) - _exact_oscillator(times)).max() < 1e-8
    assert sol(0.0) == pytest.approx([1.0, 0.0], abs=1e-15)


def test_dop853_takes_the_steps_scipy_takes():
    # same method, same coefficients, same step-size control and first step: same steps
    ours = dop853(_van_der_pol, (0.0, 10.0), [2.0, 0.0], rtol=1e-8, atol=1e-10)
    theirs = solve_ivp(_van_der_pol, (0.0, 10.0), [2.0, 0.0], method="DOP853", rtol=1e-8,
                       atol=1e-10)
    assert len(ours._steps) == len(theirs.t) - 1
    assert ours.y_end == pytest.approx(theirs.y[:, -1], rel=1e-9)


def test_dop853_event_lands_on_the_ground_at_the_exact_time():
    ground = (lambda t, y: y[0], -1)
    sol = dop853(_thrown, (0.0, 10.0), [0.0, V_UP], rtol=1e-10, atol=1e-12, events=(ground,))
    assert sol.event == 0
    assert sol.t_end == pytest.approx(2 * V_UP / G, rel=1e-12)
    assert sol.y_end == pytest.approx([0.0, -V_UP], abs=1e-9)


@pytest.mark.parametrize(("direction", "sign"), [(+1, -1), (-1, +1)])
def test_dop853_event_direction_picks_the_crossing(direction, sign):
    # y = 3 m is crossed twice, going up and coming down: t = (v -/+ sqrt(v^2 - 2 g 3)) / g
    level = (lambda t, y: y[0] - 3.0, direction)
    sol = dop853(_thrown, (0.0, 10.0), [0.0, V_UP], rtol=1e-10, atol=1e-12, events=(level,))
    expected = (V_UP + sign * math.sqrt(V_UP**2 - 2 * G * 3.0)) / G
    assert sol.t_end == pytest.approx(expected, rel=1e-10)


def test_dop853_ends_at_the_first_of_two_events():
    events = ((lambda t, y: y[0] - 3.0, -1), (lambda t, y: y[1], -1))  # comes down; apex
    sol = dop853(_thrown, (0.0, 10.0), [0.0, V_UP], rtol=1e-10, atol=1e-12, events=events)
    assert sol.event == 1 and sol.t_end == pytest.approx(V_UP / G, rel=1e-10)


def test_rkf45_follows_the_oscillator():
    t, y = rkf45(_oscillator, (0.0, 2 * math.pi), [1.0, 0.0])
    assert t[0] == 0.0 and t[-1] == 2 * math.pi
    exact = _exact_oscillator(t[:-1]).T
    assert np.abs(y[:-1] - exact).max() < 1e-6


def test_rkf45_stops_at_the_first_step_where_stop_holds():
    t, y = rkf45(_thrown, (0.0, 10.0), [0.0, V_UP], stop=lambda t, y: y[0] < 0)
    assert y[-1, 0] < 0 <= y[-2, 0]
    assert t[-2] < 2 * V_UP / G <= t[-1] < 10.0


@pytest.mark.parametrize(("call", "name"), [
    (lambda: rkf45(_oscillator, (1.0, 0.0), [1.0, 0.0]), "t_span"),
    (lambda: rkf45(_oscillator, (0.0, 1.0), [1.0, 0.0], tol=0.0), "tol"),
    (lambda: dop853(_oscillator, (0.0, 0.0), [1.0, 0.0], rtol=1e-8, atol=0.0), "t_span"),
    (lambda: dop853(_oscillator, (0.0, 1.0), [1.0, 0.0], rtol=-1e-8, atol=0.0), "rtol"),
    (lambda: dop853(_oscillator, (0.0, 1.0), [1.0, 0.0], rtol=1e-8, atol=0.0,
                    first_step=0.0), "first_step"),
    (lambda: dop853(_oscillator, (0.0, float("nan")), [1.0, 0.0], rtol=1e-8, atol=0.0),
     "t_span"),
])
def test_bad_input_is_refused_by_name(call, name):
    with pytest.raises(ValueError, match=name):
        call()
