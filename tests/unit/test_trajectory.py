"""Section 13.2 and Example 13.3: the equations of motion and the gravity turn.

The chapter's printed output of Example 13.3 is met in tests/chapter/test_example_13_3.py;
here the flight is checked against the equations, an independent reference and its limits.
"""

import dataclasses
import math

import numpy as np
import pytest
from gravity_turn_reference import reference_gravity_turn

from rocketlib import (
    G0,
    GravityTurnResult,
    InfeasibleDesignError,
    dynamic_pressure,
    exhaust_velocity,
    flight_path_angle_rate,
    gravity,
    pitchover_angle_for,
    rkf45,
    simulate_gravity_turn,
)
from rocketlib.examples import EXAMPLE_13_3, EXAMPLE_13_3_PROGRAM

# Example 13.3 as stated in the text (rounded inputs) and as the chapter's program had them
# (68,000.08 kg, 4.99999 m, T = 1.4 m0 g0): rocketlib.examples.
EXAMPLE = EXAMPLE_13_3.vehicle_inputs()
PROGRAM = EXAMPLE_13_3_PROGRAM.vehicle_inputs()


def test_flight_path_angle_rate_vanishes_at_circular_speed_and_vertical():
    # Eq. (13.7): no turning when v^2/(R_E + h) = g, nor when flying straight up.
    h = 200e3
    v_circ = math.sqrt(gravity(h) * (6378e3 + h))
    at_circular_speed = flight_path_angle_rate(v_circ, gamma_deg=10.0, altitude=h)
    straight_up = flight_path_angle_rate(300.0, gamma_deg=90.0, altitude=1e3)
    assert at_circular_speed == pytest.approx(0.0, abs=1e-12)
    assert straight_up == pytest.approx(0.0, abs=1e-12)


def test_dynamic_pressure_eq_13_1():
    # q = rho v^2 / 2: at sea level 1.225 kg/m^3 and 100 m/s give 6125 Pa; at one scale height
    # (7.5 km) the density, and so q, is 1/e of that
    assert dynamic_pressure(100.0, 0.0) == pytest.approx(6125.0, rel=1e-15)
    assert dynamic_pressure([100.0], [7.5e3])[0] == pytest.approx(6125.0 / math.e, rel=1e-15)


def test_gravity_eq_1_36():
    # g0 / (1 + h/R_E)^2: at h = R_E gravity is a quarter of g0
    assert gravity(0.0) == G0
    assert gravity(6378e3) == pytest.approx(G0 / 4, rel=1e-15)


@pytest.mark.parametrize("inputs", [EXAMPLE, PROGRAM], ids=["text", "program"])
def test_adaptive_matches_the_independent_cartesian_reference(inputs):
    # The converged solution against Newton's law integrated in Cartesian coordinates
    # (tests/gravity_turn_reference.py) at rtol 1e-12: relative error <= 1e-6.
    r = simulate_gravity_turn(**inputs)
    ref = reference_gravity_turn(**inputs)
    for key in ("burnout_time", "burnout_speed", "burnout_gamma_deg", "burnout_altitude",
                "burnout_downrange", "drag_loss", "gravity_loss", "pitchover_time"):
        assert getattr(r, key) == pytest.approx(ref[key], rel=1e-6), key


def test_adaptive_max_q_is_the_maximum_of_the_continuous_solution():
    r = simulate_gravity_turn(**EXAMPLE)
    q = reference_gravity_turn(**EXAMPLE)["q"]
    around = np.linspace(r.max_q_time - 3, r.max_q_time + 3, 6001)
    q_ref = q(around)
    assert r.max_q == pytest.approx(q_ref.max(), rel=1e-6)
    assert r.max_q_time == pytest.approx(around[np.argmax(q_ref)], abs=2e-3)
    assert r.max_q == pytest.approx(q(r.max_q_time)[0], rel=1e-7)


def test_losses_close_the_rocket_equation_13_26():
    # Eq. (13.26): v_bo = c ln n - dv_D - dv_G, an identity the integration must keep.
    # (The chapter's rkf45 breaks it slightly on its last step: see the next tests.)
    for integrator, rel in (("adaptive", 1e-8), ("rkf45", 2e-5)):
        r = simulate_gravity_turn(**EXAMPLE, integrator=integrator)
        expected = exhaust_velocity(390.0) * math.log(7.0) - r.drag_loss - r.gravity_loss
        assert r.burnout_speed == pytest.approx(expected, rel=rel), integrator


def test_vertical_flight_without_drag_follows_the_rocket_equation():
    # gamma_0 = 90 deg: straight up; no drag: v = c ln(m0/m) - (gravity loss), and the
    # flight-path angle stays 90 deg with no downrange travel.
    r = simulate_gravity_turn(**{**EXAMPLE, "drag_coefficient": 0.0}, pitchover_angle_deg=90.0)
    assert r.drag_loss == 0.0
    assert r.burnout_gamma_deg == pytest.approx(90.0, abs=1e-9)
    assert abs(r.burnout_downrange) < 1e-6
    # g falls with altitude, so the gravity loss is below g0 t_bo (section 13.4 remark:
    # within 10 % of it below 300 km)
    assert 0.9 * G0 * r.burnout_time < r.gravity_loss < G0 * r.burnout_time


def test_result_arrays():
    r = simulate_gravity_turn(**EXAMPLE)
    assert isinstance(r, GravityTurnResult)
    n = r.t.size
    for name in ("speed", "gamma_deg", "downrange", "altitude", "dynamic_pressure", "mach"):
        assert getattr(r, name).shape == (n,), name
    assert np.all(np.diff(r.t) > 0)
    assert r.t[0] == 0.0 and r.t[-1] == r.burnout_time
    assert np.all(r.altitude >= 0)
    assert r.burnout_speed == r.speed[-1]
    assert r.pitchover_time in r.t
    assert not r.impacted and r.impact_time is None
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.burnout_speed = 0.0
    for name in ("t", "speed", "gamma_deg", "downrange", "altitude", "dynamic_pressure", "mach"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(r, name)[0] = 1.0
    again = simulate_gravity_turn(**EXAMPLE)
    assert r == r and r != again  # identity, like the other results: no elementwise ==
    assert "drag loss [km/s]" in r.summary()


@pytest.mark.parametrize("integrator", ["adaptive", "rkf45"])
def test_weak_liftoff_falls_back_to_the_ground(integrator):
    # With liftoff thrust-to-weight 1.35 and the chapter's pitchover the path bends over too
    # soon and the vehicle hits the ground before burnout: a real outcome, not bad input.
    weak = {**EXAMPLE, "thrust": 1.35 * EXAMPLE["m0"] * G0}
    r = simulate_gravity_turn(**weak, integrator=integrator)
    assert r.impacted
    assert 0 < r.impact_time < 238.776 * 1.4 / 1.35
    assert r.t[-1] == pytest.approx(r.impact_time)
    assert np.all(r.altitude >= 0) and r.altitude[-1] == pytest.approx(0.0, abs=1e-6)
    assert r.burnout_gamma_deg < 0
    assert r.summary().startswith("Fell back to the ground at t = ")


def test_pitchover_angle_for_round_trip():
    # Beyond the chapter: find gamma_0 for a burnout at the chapter's 9.154 deg, then fly it.
    gamma0 = pitchover_angle_for(9.154, **EXAMPLE)
    assert 89.5 < gamma0 < 90
    r = simulate_gravity_turn(**EXAMPLE, pitchover_angle_deg=gamma0)
    assert r.burnout_gamma_deg == pytest.approx(9.154, abs=1e-7)


def test_pitchover_angle_for_horizontal_burnout_is_steeper_sensitive():
    # The chapter: "the solution is very sensitive to the choice of gamma_0": a few hundredths
    # of a degree at pitchover change the burnout angle by degrees.
    flat = pitchover_angle_for(0.0, **EXAMPLE)
    steep = pitchover_angle_for(20.0, **EXAMPLE)
    assert 0 < steep - flat < 0.2


def test_pitchover_angle_for_unreachable_target():
    with pytest.raises(InfeasibleDesignError, match="burnout_gamma_deg = -85"):
        pitchover_angle_for(-85.0, **EXAMPLE)
    with pytest.raises(ValueError, match="burnout_gamma_deg must be in"):
        pitchover_angle_for(95.0, **EXAMPLE)
    with pytest.raises(ValueError, match="do not pass it"):
        pitchover_angle_for(5.0, pitchover_angle_deg=89.0, **EXAMPLE)


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("m0", 0.0, "m0 must be > 0"),
        ("m0", -1.0, "m0 must be > 0"),
        ("m0", math.nan, "m0 must be finite"),
        ("thrust", 0.0, "thrust must be > 0"),
        ("thrust", EXAMPLE["m0"] * G0, "thrust must exceed the liftoff weight"),
        ("thrust", 0.9 * EXAMPLE["m0"] * G0, r"thrust-to-weight 0\.9"),
        ("isp", -390.0, "isp must be > 0"),
        ("isp", math.inf, "isp must be finite"),
        ("mass_ratio", 1.0, "mass_ratio must be > 1"),
        ("diameter", 0.0, "diameter must be > 0"),
        ("drag_coefficient", -0.1, "drag_coefficient must be >= 0"),
        ("pitchover_altitude", 0.0, "pitchover_altitude must be > 0"),
        ("pitchover_angle_deg", 0.0, r"pitchover_angle_deg must be in \(0, 90\]"),
        ("pitchover_angle_deg", 90.5, r"pitchover_angle_deg must be in \(0, 90\]"),
        ("pitchover_angle_deg", True, "pitchover_angle_deg must be a real number"),
        ("integrator", "rk4", "integrator must be 'adaptive' or 'rkf45'"),
    ],
)
def test_bad_input(name, value, message):
    with pytest.raises(ValueError, match=message):
        simulate_gravity_turn(**{**EXAMPLE, name: value})


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((0.0, 85.0, 2e3), "speed must be > 0"),
        ((110.0, 95.0, 2e3), r"gamma_deg must be in \[-90, 90\]"),
        ((110.0, 85.0, -1.0), "altitude must be >= 0"),
        ((110.0, math.nan, 2e3), "gamma_deg must be finite"),
    ],
)
def test_flight_path_angle_rate_bad_input(args, message):
    with pytest.raises(ValueError, match=message):
        speed, gamma_deg, altitude = args
        flight_path_angle_rate(speed, gamma_deg=gamma_deg, altitude=altitude)


def test_rkf45_integrates_exponential_growth():
    # dy/dt = y from 0 to 1, exact solution e^t: every accepted point to the chapter's
    # tolerance but the last. The chapter's routine shortens the last step to land on t_f
    # only after evaluating its stages with the longer step, so the end point is off by a
    # few parts in 1e4. We keep that quirk: the printed Example 13.3 values depend on it.
    t, y = rkf45(lambda t, y: y, (0.0, 1.0), [1.0])
    assert t[0] == 0.0 and t[-1] == 1.0
    assert y[:-1, 0] == pytest.approx(np.exp(t[:-1]), rel=1e-7)
    assert 1e-5 < abs(y[-1, 0] / math.e - 1) < 1e-3


def test_rkf45_stop_and_bad_span():
    t, y = rkf45(lambda t, y: [1.0], (0.0, 10.0), [0.0], stop=lambda t, y: y[0] > 2.0)
    assert 2.0 < y[-1, 0] < 10.0 and t[-1] < 10.0
    with pytest.raises(ValueError, match="t_span"):
        rkf45(lambda t, y: y, (1.0, 1.0), [1.0])
    with pytest.raises(ValueError, match="tol must be > 0"):
        rkf45(lambda t, y: y, (0.0, 1.0), [1.0], tol=0.0)


def test_gravity_and_dynamic_pressure_reject_text():
    with pytest.raises(ValueError, match="altitude must be a real number"):
        gravity("1000")
    with pytest.raises(ValueError, match="speed must be a real number"):
        dynamic_pressure("100", 0.0)


def test_dop853_tableau_is_hairers_as_scipy_has_it():
    # rocketlib._dop853 writes out the coefficients of Hairer's dop853.f; scipy's DOP853 class
    # carries the same table, number for number
    from scipy.integrate import DOP853

    from rocketlib import _dop853

    assert _dop853.N_STAGES == DOP853.n_stages
    for name in ("A", "B", "C", "E3", "E5", "D", "A_EXTRA", "C_EXTRA"):
        assert np.array_equal(getattr(_dop853, name), getattr(DOP853, name)), name
    # the order conditions a method of order 8 must meet at least: the weights sum to 1 and
    # each row of the matrix to its node
    assert math.fsum(_dop853.B) == pytest.approx(1.0, abs=1e-15)
    assert _dop853.A.sum(axis=1) == pytest.approx(_dop853.C, abs=1e-14)
