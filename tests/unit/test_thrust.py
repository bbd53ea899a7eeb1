"""Section 13.3, the thrust equation: Eqs. (13.16)-(13.21)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketlib import (
    G0,
    effective_exhaust_velocity,
    exhaust_velocity,
    mass_flow_rate,
    specific_impulse,
    thrust,
)
from rocketlib.examples import EXAMPLE_13_2

# A nozzle worked by hand (independent arithmetic, not our output):
#   mdot = 100 kg/s, c_a = 3000 m/s, p_e = 50 kPa, A_e = 0.5 m^2
#   jet thrust       mdot c_a             = 100 * 3000               = 300 000 N
#   sea level  (p_a = 101 325 Pa): (50 000 - 101 325) * 0.5 = -25 662.5 N -> T = 274 337.5 N
#   at 50 kPa  (p_a = p_e, matched nozzle): pressure thrust 0         -> T = 300 000 N
#   vacuum     (p_a = 0):          50 000 * 0.5 = +25 000 N           -> T = 325 000 N
#   c = T / mdot (Eq. 13.18-13.19): 2743.375, 3000, 3250 m/s
NOZZLE = {"mdot": 100.0, "c_a": 3000.0, "p_e": 50e3, "A_e": 0.5}


def test_pressure_thrust_by_hand_sea_level():
    assert thrust(**NOZZLE, p_a=101_325.0) == pytest.approx(274_337.5, rel=1e-12)


def test_pressure_thrust_by_hand_vacuum_and_matched():
    assert thrust(**NOZZLE, p_a=0.0) == pytest.approx(325_000.0, rel=1e-12)
    assert thrust(**NOZZLE, p_a=50e3) == pytest.approx(300_000.0, rel=1e-12)


def test_effective_exhaust_velocity_by_hand():
    assert effective_exhaust_velocity(**NOZZLE, p_a=101_325.0) == pytest.approx(2743.375, rel=1e-12)
    assert effective_exhaust_velocity(**NOZZLE) == pytest.approx(3250.0, rel=1e-12)


def test_thrust_along_an_ambient_pressure_profile():
    p_a = np.array([101_325.0, 50e3, 0.0])
    t = thrust(**NOZZLE, p_a=p_a)
    assert isinstance(t, np.ndarray) and t.shape == (3,)
    assert t == pytest.approx([274_337.5, 300_000.0, 325_000.0], rel=1e-12)
    c = effective_exhaust_velocity(**NOZZLE, p_a=list(p_a))
    assert c == pytest.approx([2743.375, 3000.0, 3250.0], rel=1e-12)


def test_array_shape_is_kept_and_scalars_stay_float():
    p_a = np.full((2, 3), 20e3)
    assert thrust(**NOZZLE, p_a=p_a).shape == (2, 3)
    assert type(thrust(**NOZZLE, p_a=20e3)) is float
    assert type(effective_exhaust_velocity(**NOZZLE, p_a=np.float64(20e3))) is float


def test_no_pressure_thrust_by_default():
    # Eq. (13.16) with p_e = p_a or A_e = 0: T = mdot c_a.
    assert thrust(244.10, c_a=3825.9) == pytest.approx(244.10 * 3825.9, rel=1e-15)
    assert effective_exhaust_velocity(244.10, c_a=3825.9) == 3825.9


def test_example_13_2_exhaust_velocity():
    # Chapter 13, Example 13.2, Eq. (e): c = 390 * 9.81 = 3825.9 m/s (printed to 0.1 m/s)
    printed = EXAMPLE_13_2.printed["exhaust velocity [m/s]"]
    assert exhaust_velocity(EXAMPLE_13_2.isp) == pytest.approx(3825.9, abs=0.05)
    assert printed.value == 3825.9 and printed.resolution == pytest.approx(0.1)


def test_example_13_2_mass_flow_rate():
    # Chapter 13, Example 13.2, Eq. (c): 933,910 / (390 * 9.81) = 244.10 kg/s (printed to 0.01)
    ours = mass_flow_rate(EXAMPLE_13_2.thrust, EXAMPLE_13_2.isp)
    assert ours == pytest.approx(244.10, abs=0.005)


def test_example_13_2_specific_impulse_from_printed_thrust_and_flow():
    # Chapter 13, Example 13.2: T = 933.91 kN and mdot = 244.10 kg/s belong to Isp = 390 s;
    # 244.10 is rounded to 5 significant figures, so Isp is good to ~ 390 * 2e-5.
    assert specific_impulse(EXAMPLE_13_2.thrust, 244.10) == pytest.approx(390, rel=5e-5)


@settings(max_examples=50, deadline=None)
@given(
    mdot=st.floats(1e-3, 1e5),
    c_a=st.floats(10.0, 1e5),
    p_e=st.floats(0.0, 1e7),
    p_a=st.floats(0.0, 2e5),
    A_e=st.floats(0.0, 50.0),
)
def test_thrust_is_mdot_times_effective_exhaust_velocity(mdot, c_a, p_e, p_a, A_e):
    # Eq. (13.19) T = mdot c with c from Eq. (13.18).
    t = thrust(mdot, c_a=c_a, p_e=p_e, p_a=p_a, A_e=A_e)
    c = effective_exhaust_velocity(mdot, c_a=c_a, p_e=p_e, p_a=p_a, A_e=A_e)
    scale = mdot * c_a + (p_e + p_a) * A_e  # size of the terms, for round-off
    assert math.isclose(t, mdot * c, rel_tol=0, abs_tol=1e-12 * scale)


@settings(max_examples=50, deadline=None)
@given(thrust_n=st.floats(1e-2, 1e8), mdot=st.floats(1e-4, 1e5))
def test_specific_impulse_round_trip(thrust_n, mdot):
    # Eqs. (13.20)-(13.21): Isp = T/(mdot g0), c = Isp g0 = T/mdot, mdot = T/(Isp g0).
    isp = specific_impulse(thrust_n, mdot)
    assert exhaust_velocity(isp) == pytest.approx(thrust_n / mdot, rel=1e-13)
    assert mass_flow_rate(thrust_n, isp) == pytest.approx(mdot, rel=1e-13)
    assert isp * G0 * mdot == pytest.approx(thrust_n, rel=1e-13)


BAD_SCALARS = [0.0, -1.0, math.nan, math.inf, True, "3", None]


@pytest.mark.parametrize("bad", BAD_SCALARS)
@pytest.mark.parametrize("name", ["mdot", "c_a"])
@pytest.mark.parametrize("func", [thrust, effective_exhaust_velocity])
def test_thrust_rejects_bad_positive_inputs(func, name, bad):
    kwargs = dict(NOZZLE, p_a=0.0)
    kwargs[name] = bad
    with pytest.raises(ValueError, match=name):
        func(**kwargs)


@pytest.mark.parametrize("bad", [-1.0, math.nan, -math.inf, False, "0"])
@pytest.mark.parametrize("name", ["p_e", "p_a", "A_e"])
@pytest.mark.parametrize("func", [thrust, effective_exhaust_velocity])
def test_thrust_rejects_bad_nonnegative_inputs(func, name, bad):
    kwargs = dict(NOZZLE, p_a=0.0)
    kwargs[name] = bad
    with pytest.raises(ValueError, match=name):
        func(**kwargs)


@pytest.mark.parametrize(
    "bad", [[1e5, -1.0], np.array([1e5, np.nan]), [np.inf], [True, False], [], ["a"], [[1], [1, 2]]]
)
def test_thrust_rejects_bad_pressure_arrays(bad):
    with pytest.raises(ValueError, match="p_a"):
        thrust(**NOZZLE, p_a=bad)


def test_error_message_names_value_and_allowed_range():
    with pytest.raises(ValueError, match=r"mdot must be > 0, got -2\.0"):
        thrust(-2.0, c_a=3000.0)


@pytest.mark.parametrize("bad", BAD_SCALARS)
def test_exhaust_velocity_rejects_bad_isp(bad):
    with pytest.raises(ValueError, match="isp"):
        exhaust_velocity(bad)


@pytest.mark.parametrize("bad", BAD_SCALARS)
@pytest.mark.parametrize(
    ("func", "name", "good"),
    [
        (specific_impulse, "thrust", {"mdot": 10.0}),
        (specific_impulse, "mdot", {"thrust": 1e4}),
        (mass_flow_rate, "thrust", {"isp": 300.0}),
        (mass_flow_rate, "isp", {"thrust": 1e4}),
    ],
)
def test_isp_and_flow_reject_bad_input(func, name, good, bad):
    with pytest.raises(ValueError, match=name):
        func(**good, **{name: bad})
