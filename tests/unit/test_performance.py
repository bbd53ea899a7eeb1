"""Section 13.4, rocket performance: Eqs. (13.22)-(13.30), Examples 13.1-13.2, staged flight."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from rocketlib import (
    G0,
    SoundingRocketResult,
    Stage,
    StagedSoundingResult,
    burn_time,
    delta_v,
    mass_flow_rate,
    propellant_fraction,
    sounding_rocket,
    staged_sounding_rocket,
)
from rocketlib.examples import EXAMPLE_13_2

# Example 13.2: m0 = 68,000 kg, n = 7, Isp = 390 s, T = 933.91 kN (rocketlib.examples).
M0, MF, MDOT, ISP = EXAMPLE_13_2.sounding_rocket_inputs().values()


@pytest.fixture(scope="module")
def example_13_2():
    return sounding_rocket(m0=M0, mf=MF, mdot=MDOT, isp=ISP)


# --- Example 13.2, printed values -------------------------------------------------------------


def test_example_13_2_inputs_are_keywords_of_sounding_rocket():
    assert list(EXAMPLE_13_2.sounding_rocket_inputs()) == ["m0", "mf", "mdot", "isp"]
    assert MDOT == mass_flow_rate(EXAMPLE_13_2.thrust, isp=ISP)


def test_example_13_2_burnout_mass_and_flow():
    # Chapter 13, Example 13.2, Eqs. (b), (c): mf = 9714.3 kg, mdot = 244.10 kg/s
    assert MF == pytest.approx(9714.3, abs=0.05)
    assert MDOT == pytest.approx(244.10, abs=0.005)


def test_example_13_2_exhaust_velocity_and_mass_ratio(example_13_2):
    # Chapter 13, Example 13.2, Eq. (e): c = 3825.9 m/s; the data: n = 7
    assert example_13_2.exhaust_velocity == pytest.approx(3825.9, abs=0.05)
    assert example_13_2.mass_ratio == pytest.approx(7.0, rel=1e-14)


def test_example_13_2_burnout_time(example_13_2):
    # Chapter 13, Example 13.2(a): t_bo = 238.8 s
    assert example_13_2.burnout_time == pytest.approx(238.8, abs=0.05)


def test_example_13_2_burnout_altitude(example_13_2):
    # Chapter 13, Example 13.2(b): h_bo = 337.6 km
    assert example_13_2.burnout_altitude / 1e3 == pytest.approx(337.6, abs=0.05)


def test_example_13_2_burnout_speed(example_13_2):
    # Chapter 13, Example 13.2(c): v_bo = 5.102 km/s
    assert example_13_2.burnout_speed / 1e3 == pytest.approx(5.102, abs=0.0005)


def test_example_13_2_max_altitude(example_13_2):
    # Chapter 13, Example 13.2(d): h_max = 1664.6 km
    assert example_13_2.max_altitude / 1e3 == pytest.approx(1664.6, abs=0.05)


def test_example_13_2_coasts_to_nearly_five_times_burnout_altitude(example_13_2):
    # Chapter 13, Example 13.2: "the rocket coasts to a height nearly five times the burnout
    # altitude"
    ratio = example_13_2.max_altitude / example_13_2.burnout_altitude
    assert 4.5 < ratio < 5.0


def test_example_13_2_liftoff_thrust_to_weight(example_13_2):
    # 933,910 N / (68,000 kg * 9.81 m/s^2) = 1.39999700... (the T/W = 1.4 of Example 13.3)
    assert example_13_2.thrust_to_weight == pytest.approx(1.4, abs=5e-6)


def test_example_13_2_summary(example_13_2):
    text = example_13_2.summary()
    # the printed values of Example 13.2, at their printed precision
    for printed in ("238.8 s", "337.6 km", "5.102 km/s", "1664.6 km"):
        assert printed in text


def test_sounding_result_is_frozen(example_13_2):
    assert isinstance(example_13_2, SoundingRocketResult)
    with pytest.raises(dataclasses.FrozenInstanceError):
        example_13_2.max_altitude = 0.0


# --- Burn time, Eq. (13.25) -------------------------------------------------------------------


def test_example_13_3_burn_time():
    # Chapter 13, Example 13.3 program output: "Burn time = 238.776 s" (n = 7, Isp = 390 s,
    # T/W = 1.4 at liftoff)
    assert burn_time(390, mass_ratio=7, thrust_to_weight=1.4) == pytest.approx(238.776, abs=5e-4)


def test_burn_time_agrees_with_example_13_1_eq_b(example_13_2):
    # Eq. (13.25) and Example 13.1, Eq. (b), are the same burn time.
    t = burn_time(ISP, mass_ratio=M0 / MF, thrust_to_weight=example_13_2.thrust_to_weight)
    assert t == pytest.approx(example_13_2.burnout_time, rel=1e-13)


# --- The rocket equation, Eqs. (13.28)-(13.30) -----------------------------------------------


def test_eq_13_39_text_example():
    # Chapter 13, after Eq. (13.39): eps = 0.1, lambda = 0.05 gives n = 1.05/0.15 = 7 and
    # "Isp = 300 s ... would provide dv = 5.7 km/s"
    assert delta_v(300, m0=1.05, mf=0.15) / 1e3 == pytest.approx(5.7, abs=0.05)


def test_example_13_4a_single_stage_burnout_speed():
    # Chapter 13, Example 13.4(a): m0 = 200,000 kg, mE = 28,500 kg, mPL = 10,000 kg,
    # Isp = 350 s -> v_bo = 5.657 km/s
    assert delta_v(350, m0=200_000, mf=28_500 + 10_000) / 1e3 == pytest.approx(5.657, abs=0.0005)


def test_example_13_4a_propellant_fraction():
    # Chapter 13, Example 13.4(a): mp = 161,500 kg of m0 = 200,000 kg, i.e. 0.8075, for
    # v_bo = 5.657 km/s; +-0.5 m/s in v_bo moves the fraction by +-2.8e-5.
    assert propellant_fraction(5657, 350) == pytest.approx(161_500 / 200_000, abs=5e-5)


def test_example_13_4b_two_stage_burnout_speed():
    # Chapter 13, Example 13.4(b): mp1 = 131,990, mE1 = 23,292, mp2 = 29,513 kg of
    # m0 = 200,000 kg, Isp = 350 s -> v_bo = 7.407 km/s. The printed masses are rounded to
    # 5 significant figures, which moves the sum by about 0.5 m/s, hence abs = 1 m/s.
    m1_bo = 200_000 - 131_990
    m2_0 = m1_bo - 23_292
    m2_bo = m2_0 - 29_513
    v = delta_v(350, m0=200_000, mf=m1_bo) + delta_v(350, m0=m2_0, mf=m2_bo)
    assert v == pytest.approx(7407, abs=1.0)


def test_propellant_fraction_of_zero_delta_v_is_zero():
    assert propellant_fraction(0.0, 300) == 0.0


@settings(max_examples=50, deadline=None)
@given(
    isp=st.floats(50.0, 5000.0),
    m0=st.floats(1.0, 1e7),
    n=st.floats(1.001, 50.0),
)
def test_delta_v_and_propellant_fraction_are_inverse(isp, m0, n):
    mf = m0 / n
    dv = delta_v(isp, m0=m0, mf=mf)
    assert propellant_fraction(dv, isp) == pytest.approx((m0 - mf) / m0, rel=1e-12)


@settings(max_examples=50, deadline=None)
@given(
    isp=st.floats(50.0, 5000.0),
    m0=st.floats(1.0, 1e7),
    n1=st.floats(1.001, 20.0),
    n2=st.floats(1.001, 20.0),
)
def test_delta_v_is_additive_over_two_burns(isp, m0, n1, n2):
    m1 = m0 / n1
    mf = m1 / n2
    total = delta_v(isp, m0=m0, mf=mf)
    two_burns = delta_v(isp, m0=m0, mf=m1) + delta_v(isp, m0=m1, mf=mf)
    assert two_burns == pytest.approx(total, rel=1e-12)


# --- Example 13.1 checked against a numerical integration ------------------------------------


def _integrate_vertical_flight(m0, burns, coasts):
    """Independent check: integrate dh/dt = v, dv/dt = T/m - g0, dm/dt = -mdot numerically.

    ``burns`` is a list of (m_dropped_before, m_burned, c, mdot): at each ignition the mass
    ``m_dropped_before`` is dropped (0 for the first burn), then ``m_burned`` is burned. Burnout
    is located by an event on the mass, apogee by an event on the speed. Returns the burnout
    states (t, h, v), the ignition states, and the highest point (h, t) of the flight.
    """
    tol = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-10}
    t, h, v, m = 0.0, 0.0, 0.0, m0
    burnouts, ignitions, peaks = [], [], [(0.0, 0.0)]

    def coast(t0, y0, duration=None):
        def rhs(t, y):
            return [y[1], -G0]

        def top(t, y):
            return y[1]

        top.direction = -1
        top.terminal = duration is None
        t_end = t0 + duration if duration is not None else t0 + 1e6
        sol = solve_ivp(rhs, (t0, t_end), y0, events=top, dense_output=True, **tol)
        peaks.extend((y[0], tt) for tt, y in zip(sol.t_events[0], sol.y_events[0], strict=True))
        return sol.t[-1], sol.y[:, -1]

    for i, (dropped, burned, c, mdot) in enumerate(burns):
        m -= dropped
        m_f = m - burned
        ignitions.append((t, h, v))

        def rhs(t, y, c=c, mdot=mdot):
            return [y[1], c * mdot / y[2] - G0, -mdot]

        def burnout(t, y, m_f=m_f):
            return y[2] - m_f

        burnout.terminal = True
        # integrate towards half the burnout mass; the event stops it at burnout
        sol = solve_ivp(rhs, (t, t + (m - m_f / 2) / mdot), [h, v, m], events=burnout, **tol)
        t, (h, v, m) = sol.t_events[0][0], sol.y_events[0][0]
        burnouts.append((t, h, v))
        peaks.append((h, t))
        if i < len(coasts):
            t, (h, v) = coast(t, [h, v], coasts[i])
            peaks.append((h, t))
    if v > 0:
        coast(t, [h, v])
    return burnouts, ignitions, max(peaks)


def test_example_13_1_closed_forms_match_numerical_integration(example_13_2):
    c = ISP * G0
    (bo,), _, (h_max, t_max) = _integrate_vertical_flight(M0, [(0.0, M0 - MF, c, MDOT)], [])
    r = example_13_2
    assert r.burnout_time == pytest.approx(bo[0], rel=1e-10)
    assert r.burnout_altitude == pytest.approx(bo[1], rel=1e-9)
    assert r.burnout_speed == pytest.approx(bo[2], rel=1e-9)
    assert r.max_altitude_time == pytest.approx(t_max, rel=1e-9)
    assert r.max_altitude == pytest.approx(h_max, rel=1e-9)


# --- Example 13.1(b): the greatest height as mdot -> infinity --------------------------------


def test_example_13_1b_max_altitude_increases_with_flow_rate():
    c = ISP * G0
    minimum = M0 * G0 / c  # thrust = liftoff weight
    flows = minimum * np.geomspace(1.001, 1e6, 60)
    h = [sounding_rocket(M0, mf=MF, mdot=mdot, isp=ISP).max_altitude for mdot in flows]
    assert np.all(np.diff(h) > 0)


def test_example_13_1b_mortar_shell_limit():
    # Example 13.1(b): as mdot -> infinity, h_max -> c^2 ln^2 n / (2 g0) (the first term of
    # Eq. i), reached from below; the gap is (c m0/mdot)(n ln n - (n - 1))/n.
    c = ISP * G0
    limit = c**2 * math.log(7) ** 2 / (2 * G0)
    previous_gap = math.inf
    for mdot in (1e4, 1e6, 1e8, 1e10):
        gap = limit - sounding_rocket(M0, mf=MF, mdot=mdot, isp=ISP).max_altitude
        assert 0 < gap < previous_gap
        previous_gap = gap
    shell = sounding_rocket(M0, mf=MF, mdot=1e10, isp=ISP)
    assert shell.max_altitude == pytest.approx(limit, rel=1e-6)


@settings(max_examples=50, deadline=None)
@given(
    isp=st.floats(100.0, 500.0),
    n=st.floats(1.05, 20.0),
    excess=st.floats(1.01, 100.0),
    factor=st.floats(1.01, 10.0),
)
def test_max_altitude_increases_with_flow_rate_property(isp, n, excess, factor):
    m0 = 1000.0
    mdot = excess * m0 * G0 / (isp * G0)
    low = sounding_rocket(m0, mf=m0 / n, mdot=mdot, isp=isp).max_altitude
    high = sounding_rocket(m0, mf=m0 / n, mdot=mdot * factor, isp=isp).max_altitude
    assert high > low


# --- sounding_rocket: bad input ----------------------------------------------------------------


def test_no_liftoff_names_mdot_and_minimum():
    # Thrust = weight when mdot c = m0 g0, i.e. mdot = m0 / Isp = 68,000 / 390 = 174.358974 kg/s
    with pytest.raises(ValueError, match=r"mdot must be > 174\.359 kg/s.*does not lift off"):
        sounding_rocket(M0, mf=MF, mdot=68_000 / 390, isp=ISP)
    with pytest.raises(ValueError, match="mdot"):
        sounding_rocket(M0, mf=MF, mdot=100.0, isp=ISP)


BAD_POSITIVE = [0.0, -5.0, math.nan, math.inf, True, "1", None]


@pytest.mark.parametrize("bad", BAD_POSITIVE)
@pytest.mark.parametrize("name", ["m0", "mf", "mdot", "isp"])
def test_sounding_rocket_rejects_bad_input(name, bad):
    kwargs = {"m0": M0, "mf": MF, "mdot": MDOT, "isp": ISP}
    kwargs[name] = bad
    with pytest.raises(ValueError, match=name):
        sounding_rocket(**kwargs)


@pytest.mark.parametrize("mf", [M0, 2 * M0])
def test_sounding_rocket_rejects_mf_not_below_m0(mf):
    with pytest.raises(ValueError, match=r"mf must be < m0 = 68000\.0"):
        sounding_rocket(M0, mf=mf, mdot=MDOT, isp=ISP)


# --- delta_v, propellant_fraction, burn_time: bad input ----------------------------------------


@pytest.mark.parametrize("bad", BAD_POSITIVE)
@pytest.mark.parametrize("name", ["isp", "m0", "mf"])
def test_delta_v_rejects_bad_input(name, bad):
    kwargs = {"isp": 300.0, "m0": 100.0, "mf": 50.0}
    kwargs[name] = bad
    with pytest.raises(ValueError, match=name):
        delta_v(**kwargs)


@pytest.mark.parametrize("mf", [100.0, 150.0])
def test_delta_v_rejects_mf_not_below_m0(mf):
    with pytest.raises(ValueError, match="mf must be < m0"):
        delta_v(300.0, m0=100.0, mf=mf)


@pytest.mark.parametrize(
    ("name", "bad"),
    [("delta_v", -1.0), ("delta_v", math.nan), ("delta_v", math.inf), ("delta_v", True)]
    + [("isp", bad) for bad in BAD_POSITIVE],
)
def test_propellant_fraction_rejects_bad_input(name, bad):
    kwargs = {"delta_v": 1000.0, "isp": 300.0}
    kwargs[name] = bad
    with pytest.raises(ValueError, match=name):
        propellant_fraction(**kwargs)


@pytest.mark.parametrize(
    ("name", "bad"),
    [("isp", bad) for bad in BAD_POSITIVE]
    + [("mass_ratio", bad) for bad in (1.0, 0.5, -2.0, math.nan, math.inf, True)]
    + [("thrust_to_weight", bad) for bad in BAD_POSITIVE],
)
def test_burn_time_rejects_bad_input(name, bad):
    kwargs = {"isp": 390.0, "mass_ratio": 7.0, "thrust_to_weight": 1.4}
    kwargs[name] = bad
    with pytest.raises(ValueError, match=name):
        burn_time(**kwargs)


def test_burn_time_message_states_the_bound():
    with pytest.raises(ValueError, match=r"mass_ratio must be > 1, got 1\.0"):
        burn_time(390, mass_ratio=1.0, thrust_to_weight=1.4)


# --- Staged sounding rocket --------------------------------------------------------------------

# A small two-stage solid sounding rocket for the staged tests (our data; the chapter's
# Problem 13.1 has this shape, but its data table is missing from our copy).
TWO_STAGE = [
    Stage(propellant_mass=249.5 - 170.1, empty_mass=170.1 - 113.4, isp=300, mdot=10.61),
    Stage(propellant_mass=113.4 - 58.97, empty_mass=58.97, isp=235, mdot=4.053),
]


def _burns(stages, payload_mass):
    """(dropped before ignition, burned, c, mdot) per stage, for _integrate_vertical_flight."""
    burns = []
    for i, s in enumerate(stages):
        dropped = stages[i - 1].empty_mass if i else 0.0
        burns.append((dropped, s.propellant_mass, s.isp * G0, s.mdot))
    return sum(s.propellant_mass + s.empty_mass for s in stages) + payload_mass, burns


def test_single_stage_reduces_exactly_to_sounding_rocket():
    # masses exact in binary, so that stage + payload sums to m0 without round-off
    m0, mf, payload = M0, 9_714.25, 1_000.0
    stage = Stage(propellant_mass=m0 - mf, empty_mass=mf - payload, isp=ISP, mdot=MDOT)
    staged = staged_sounding_rocket([stage], payload_mass=payload)
    single = sounding_rocket(m0, mf=mf, mdot=MDOT, isp=ISP)
    assert staged.ignition_times.tolist() == [0.0]
    assert staged.burnout_times.tolist() == [single.burnout_time]
    assert staged.burnout_altitudes.tolist() == [single.burnout_altitude]
    assert staged.burnout_speeds.tolist() == [single.burnout_speed]
    assert staged.max_altitude == single.max_altitude
    assert staged.max_altitude_time == single.max_altitude_time


def test_single_stage_example_13_2():
    # Chapter 13, Example 13.2 as a one-stage staged rocket (payload in the empty mass):
    # t_bo = 238.8 s, h_bo = 337.6 km, v_bo = 5.102 km/s, h_max = 1664.6 km
    stage = Stage(propellant_mass=M0 - MF, empty_mass=MF, isp=ISP, mdot=MDOT)
    r = staged_sounding_rocket((stage,), payload_mass=0.0)
    assert r.burnout_times[0] == pytest.approx(238.8, abs=0.05)
    assert r.burnout_altitudes[0] / 1e3 == pytest.approx(337.6, abs=0.05)
    assert r.burnout_speeds[0] / 1e3 == pytest.approx(5.102, abs=0.0005)
    assert r.max_altitude / 1e3 == pytest.approx(1664.6, abs=0.05)


def _check_against_integration(stages, payload, coasts):
    r = staged_sounding_rocket(stages, payload_mass=payload, coast_times=coasts)
    m0, burns = _burns(stages, payload)
    burnouts, ignitions, (h_max, t_max) = _integrate_vertical_flight(m0, burns, coasts)
    t_bo, h_bo, v_bo = np.array(burnouts).T
    t_ig, h_ig, v_ig = np.array(ignitions).T
    assert r.burnout_times == pytest.approx(t_bo, rel=1e-10)
    assert r.burnout_altitudes == pytest.approx(h_bo, rel=1e-9)
    assert r.burnout_speeds == pytest.approx(v_bo, rel=1e-9)
    assert r.ignition_times == pytest.approx(t_ig, rel=1e-10)
    assert r.ignition_altitudes == pytest.approx(h_ig, rel=1e-9, abs=1e-6)
    assert r.ignition_speeds == pytest.approx(v_ig, rel=1e-9, abs=1e-6)
    assert r.max_altitude == pytest.approx(h_max, rel=1e-9)
    assert r.max_altitude_time == pytest.approx(t_max, rel=1e-9)
    return r


def test_two_stages_match_numerical_integration():
    _check_against_integration(TWO_STAGE, 0.0, [3.0])


def test_three_stages_with_payload_match_numerical_integration():
    stages = [
        Stage(propellant_mass=40_000, empty_mass=5_000, isp=280, mdot=400),
        Stage(propellant_mass=9_000, empty_mass=1_200, isp=320, mdot=80),
        Stage(propellant_mass=1_500, empty_mass=300, isp=340, mdot=12),
    ]
    _check_against_integration(stages, 250.0, [0.0, 12.5])


def test_coast_past_apogee_then_ignite_falling():
    # 150 s coast after the first burnout (v_bo ~ 1.05 km/s): apogee of the coast is passed and
    # stage 2 ignites falling.
    r = _check_against_integration(TWO_STAGE, 0.0, [150.0])
    assert r.ignition_speeds[1] < 0
    assert r.max_altitude_time > r.burnout_times[-1]


def test_highest_point_during_a_coast():
    # 200 s coast: the vehicle falls so far that stage 2 cannot climb back above the first
    # coast's apogee, which is then the highest point of the flight.
    r = _check_against_integration(TWO_STAGE, 0.0, [200.0])
    assert r.burnout_times[0] < r.max_altitude_time < r.ignition_times[1]
    # free-fall apogee after stage 1: h_bo + v_bo^2 / (2 g0)
    expected = r.burnout_altitudes[0] + r.burnout_speeds[0] ** 2 / (2 * G0)
    assert r.max_altitude == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("coast", [250.0, 218.0])
def test_falling_to_the_ground_before_last_burnout(coast):
    # 250 s: below ground at ignition; 218 s: ~0.3 km up at ~1.1 km/s down, and stage 2 cannot
    # stop the fall before the ground.
    with pytest.raises(ValueError, match="coast_times"):
        staged_sounding_rocket(TWO_STAGE, payload_mass=0.0, coast_times=[coast])


def test_staged_result_arrays_and_summary():
    r = staged_sounding_rocket(TWO_STAGE, payload_mass=0.0, coast_times=[3.0])
    assert isinstance(r, StagedSoundingResult)
    assert r.burnout_times.shape == (2,)
    assert r.ignition_times[1] == pytest.approx(r.burnout_times[0] + 3.0, rel=1e-15)
    with pytest.raises(ValueError):
        r.burnout_times[0] = 0.0  # read-only
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.max_altitude = 0.0
    assert "apogee" in r.summary() and r.summary().count("\n") == 3


def test_first_stage_thrust_below_weight_names_the_stage():
    # liftoff weight = thrust at mdot = m0 / Isp = 249.5 kg / 300 s = 0.831667 kg/s
    weak = dataclasses.replace(TWO_STAGE[0], mdot=0.83)
    with pytest.raises(ValueError, match=r"stages\[0\]\.mdot must be > 0\.831667 kg/s.*lift off"):
        staged_sounding_rocket([weak, TWO_STAGE[1]], payload_mass=0.0, coast_times=[3.0])


@pytest.mark.parametrize("coasts", [(), [1.0, 2.0], 3.0, "3", [-1.0], [math.nan], [True]])
def test_bad_coast_times(coasts):
    with pytest.raises(ValueError, match="coast_times"):
        staged_sounding_rocket(TWO_STAGE, payload_mass=0.0, coast_times=coasts)


def test_coast_times_given_for_a_single_stage():
    with pytest.raises(ValueError, match="coast_times must have 0 entries"):
        staged_sounding_rocket(TWO_STAGE[:1], payload_mass=0.0, coast_times=[1.0])


@pytest.mark.parametrize("stages", [[], TWO_STAGE[0], [TWO_STAGE[0], (1, 2, 3, 4)], None])
def test_bad_stages(stages):
    with pytest.raises(ValueError, match="stages"):
        staged_sounding_rocket(stages, payload_mass=0.0)


@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf, True, "0"])
def test_bad_payload_mass(bad):
    with pytest.raises(ValueError, match="payload_mass"):
        staged_sounding_rocket(TWO_STAGE, payload_mass=bad, coast_times=[3.0])


@pytest.mark.parametrize(
    ("name", "bad"),
    [(name, bad) for name in ("propellant_mass", "empty_mass", "isp", "mdot", "thrust")
     for bad in BAD_POSITIVE if not (bad is None and name in ("mdot", "thrust"))],  # not given
)
def test_stage_rejects_bad_fields(name, bad):
    fields = {"propellant_mass": 100.0, "empty_mass": 20.0, "isp": 250.0, name: bad}
    with pytest.raises(ValueError, match=name):
        Stage(**fields)


def test_stage_takes_its_thrust_or_its_mass_flow_not_both():
    with pytest.raises(ValueError, match="thrust and mdot must not both be given"):
        Stage(propellant_mass=100.0, empty_mass=20.0, isp=250.0, thrust=3e4, mdot=10.0)
    by_flow = Stage(propellant_mass=100.0, empty_mass=20.0, isp=250.0, mdot=10.0)
    by_thrust = Stage(propellant_mass=100.0, empty_mass=20.0, isp=250.0, thrust=10.0 * 250 * G0)
    assert by_flow.engine() == pytest.approx(by_thrust.engine(), rel=1e-15)  # Eq. (13.20)
    assert Stage(propellant_mass=100.0, empty_mass=20.0, isp=250.0).engine() is None


def test_a_stage_given_by_its_thrust_flies_the_same():
    by_thrust = [dataclasses.replace(s, mdot=None, thrust=s.mdot * s.isp * G0) for s in TWO_STAGE]
    ours = staged_sounding_rocket(by_thrust, payload_mass=0.0, coast_times=[3.0])
    theirs = staged_sounding_rocket(TWO_STAGE, payload_mass=0.0, coast_times=[3.0])
    assert ours.burnout_altitudes == pytest.approx(theirs.burnout_altitudes, rel=1e-12)
    assert ours.max_altitude == pytest.approx(theirs.max_altitude, rel=1e-12)


def test_no_coast_times_means_no_coasts():
    r = staged_sounding_rocket(TWO_STAGE, payload_mass=0.0)
    assert r.ignition_times[1] == r.burnout_times[0]
    assert r.max_altitude == staged_sounding_rocket(TWO_STAGE, payload_mass=0.0,
                                                    coast_times=[0.0]).max_altitude


def test_a_stage_without_its_engine_cannot_fly():
    with pytest.raises(ValueError, match=r"stages\[1\]\.thrust must be given .* or its mdot"):
        staged_sounding_rocket([TWO_STAGE[0], Stage(1.0, 1.0, 300.0)], payload_mass=0.0)
