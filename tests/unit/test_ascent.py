"""Beyond the chapter: staged flight, the ascent to orbit, and the integrator behind it."""

import dataclasses
import math

import numpy as np
import pytest
from ascent_reference import reference_ascent
from scipy.integrate import solve_ivp

from rocketlib import (
    G0,
    MU_MODEL,
    R_EARTH,
    InfeasibleDesignError,
    Stage,
    hohmann_completion,
    pitchover_angle_for_ascent,
    simulate_ascent,
    simulate_gravity_turn,
    staged_delta_v,
    staged_sounding_rocket,
    surface_rotation_speed,
)
from rocketlib.examples import EXAMPLE_13_3, EXAMPLE_13_7, PROBLEM_13_2
from rocketlib.integrators import dop853

# --- The integrator -------------------------------------------------------------------------


def test_dop853_harmonic_oscillator_and_its_dense_output():
    # y'' = -y from (0, 1): sin and cos, exactly known, at the end and in between.
    sol = dop853(lambda t, y: [y[1], -y[0]], (0.0, 10.0), [0.0, 1.0], rtol=1e-12, atol=1e-12)
    assert sol.y_end == pytest.approx([math.sin(10.0), math.cos(10.0)], abs=1e-10)
    t = np.linspace(0.0, 10.0, 101)
    assert sol(t) == pytest.approx(np.array([np.sin(t), np.cos(t)]), abs=1e-10)
    assert sol(2.5) == pytest.approx([math.sin(2.5), math.cos(2.5)], abs=1e-10)


def test_dop853_terminal_event_located_on_the_dense_output():
    # y' = 1: y crosses 0.3 upward at t = 0.3; the downward event never fires.
    sol = dop853(lambda t, y: [1.0], (0.0, 1.0), [0.0], rtol=1e-10, atol=1e-12,
                 events=((lambda t, y: y[0] + 1.0, -1), (lambda t, y: y[0] - 0.3, 1)))
    assert sol.event == 1
    assert sol.t_end == pytest.approx(0.3, abs=1e-14)


def test_dop853_bad_span():
    with pytest.raises(ValueError, match="t_span"):
        dop853(lambda t, y: y, (1.0, 1.0), [1.0], rtol=1e-9, atol=1e-9)
    with pytest.raises(ValueError, match="rtol must be > 0"):
        dop853(lambda t, y: y, (0.0, 1.0), [1.0], rtol=0.0, atol=1e-9)


# --- Content defect 8: a weak upper stage of a sounding rocket ---------------------------------

# A climbing two-stage sounding rocket whose second stage pulls less than its weight:
# T/W at ignition = mdot c / (m g0) = 2 * 2943 / (300 * 9.81) = 2.0 (stage 1), and
# 0.25 * 2943 / (120 * 9.81) = 0.625 (stage 2).
STRONG = Stage(propellant_mass=150.0, empty_mass=30.0, isp=300.0, mdot=2.0)
WEAK = Stage(propellant_mass=60.0, empty_mass=40.0, isp=300.0, mdot=0.25)


def _vertical_flight(stages, payload, coast):
    """Independent check: dh/dt = v, dv/dt = mdot c / m - g0, dm/dt = -mdot, sampled finely.

    Returns the highest point (h, t) of the flight from liftoff to the top of the last coast.
    """
    tol = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-9}
    m = sum(s.propellant_mass + s.empty_mass for s in stages) + payload
    t, y, best = 0.0, [0.0, 0.0], (0.0, 0.0)
    for i, s in enumerate(stages):
        c = s.isp * G0
        tau = s.propellant_mass / s.mdot

        def burn(t_, y_, m_i=m, t_i=t, c=c, mdot=s.mdot):
            return [y_[1], c * mdot / (m_i - mdot * (t_ - t_i)) - G0]

        sol = solve_ivp(burn, (t, t + tau), y, dense_output=True, **tol)
        grid = np.linspace(t, t + tau, 200_001)
        h = sol.sol(grid)[0]
        k = int(np.argmax(h))
        best = max(best, (h[k], grid[k]))
        t, y, m = t + tau, list(sol.y[:, -1]), m - s.propellant_mass - s.empty_mass
        if i < len(stages) - 1:
            y = [y[0] + y[1] * coast - 0.5 * G0 * coast**2, y[1] - G0 * coast]
            t += coast
            best = max(best, (y[0], t))
    if y[1] > 0:
        best = max(best, (y[0] + y[1] ** 2 / (2 * G0), t + y[1] / G0))
    return best


def test_weak_upper_stage_still_climbs():
    # Issue 9, defect 8: the weak stage ignites while climbing and is flown, not rejected; it
    # slows the fall of the speed, so the vehicle tops out higher than with a dead stage 2.
    r = staged_sounding_rocket([STRONG, WEAK], payload_mass=0.0, coast_times=[2.0])
    assert r.ignition_speeds[1] > 0
    h_max, t_max = _vertical_flight([STRONG, WEAK], 0.0, 2.0)
    assert r.max_altitude == pytest.approx(h_max, rel=1e-9)
    assert r.max_altitude_time == pytest.approx(t_max, abs=2e-3)
    # Without it (its propellant as dead mass) the top would be lower:
    dead_top = r.ignition_altitudes[1] + r.ignition_speeds[1] ** 2 / (2 * G0)
    assert r.max_altitude > dead_top


def test_weak_upper_stage_tops_out_during_its_burn():
    # A 145 s coast leaves stage 2 about 100 m/s; its 80 s burn at T/W from 0.625 to 0.78
    # cannot hold the climb, so the highest point of the flight lies inside the burn, not at a
    # burnout or an apogee, and the vehicle is falling at burnout.
    short = Stage(propellant_mass=20.0, empty_mass=80.0, isp=300.0, mdot=0.25)
    r = staged_sounding_rocket([STRONG, short], payload_mass=0.0, coast_times=[145.0])
    assert 0 < r.ignition_speeds[1] < 150
    assert r.ignition_times[1] < r.max_altitude_time < r.burnout_times[1]
    h_max, t_max = _vertical_flight([STRONG, short], 0.0, 145.0)
    assert r.max_altitude == pytest.approx(h_max, rel=1e-9)
    assert r.max_altitude_time == pytest.approx(t_max, abs=2e-3)
    assert r.burnout_speeds[1] < 0


def test_weak_upper_stage_that_falls_to_the_ground_is_an_error():
    # After a 300 s coast the vehicle falls at about 1.4 km/s some 62 km up; the weak stage
    # cannot stop it before the ground.
    with pytest.raises(ValueError, match="coast_times .* during the burn of stage 2"):
        staged_sounding_rocket([STRONG, WEAK], payload_mass=0.0, coast_times=[300.0])


def test_first_stage_must_still_lift_off():
    # On the pad the model has no ground to stand on: stage 1 must out-pull its weight.
    with pytest.raises(ValueError, match=r"stages\[0\]\.mdot must be > .*lift off"):
        staged_sounding_rocket([WEAK, STRONG], payload_mass=0.0, coast_times=[2.0])


# --- simulate_ascent ----------------------------------------------------------------------------

# Problem 13.2's two stages with thrusts of our choosing (the problem gives none): liftoff
# T/W 1.4 as in Example 13.3, second-stage T/W 1.2 at its ignition; an 8 m diameter.
_M_PL = 114e3
_M0 = _M_PL + sum(s.propellant_mass + s.empty_mass for s in PROBLEM_13_2.stages)
_M2 = _M_PL + PROBLEM_13_2.stages[1].propellant_mass + PROBLEM_13_2.stages[1].empty_mass
TWO_STAGES = (
    dataclasses.replace(PROBLEM_13_2.stages[0], thrust=1.4 * _M0 * G0),
    dataclasses.replace(PROBLEM_13_2.stages[1], thrust=1.2 * _M2 * G0),
)
FLIGHT = dict(diameter=8.0, coast_times=[4.0])
KEYS = ("burnout_time", "burnout_speed", "burnout_gamma_deg", "burnout_altitude",
        "burnout_downrange", "drag_loss", "gravity_loss")


def _as_tuples(stages):
    return [(s.propellant_mass, s.empty_mass, s.isp, s.thrust) for s in stages]


@pytest.mark.parametrize("latitude", [None, 0.0, PROBLEM_13_2.latitude_deg])
def test_two_stage_ascent_matches_the_independent_cartesian_reference(latitude):
    # Every stage's burnout state and losses against Newton's law integrated in an inertial
    # Cartesian frame with the air turning with the earth (tests/ascent_reference.py).
    r = simulate_ascent(TWO_STAGES, payload_mass=_M_PL, **FLIGHT, launch_latitude_deg=latitude)
    ref = reference_ascent(_as_tuples(TWO_STAGES), _M_PL, **FLIGHT, launch_latitude_deg=latitude)
    assert len(r.stages) == len(ref) == 2
    for ours, theirs in zip(r.stages, ref, strict=True):
        for key in KEYS:
            assert getattr(ours, key) == pytest.approx(theirs[key], rel=1e-6), key
    assert r.burnout_inertial_speed == pytest.approx(ref[-1]["inertial_speed"], rel=1e-7)
    assert r.burnout_inertial_gamma_deg == pytest.approx(ref[-1]["inertial_gamma_deg"], rel=1e-6)
    assert r.separation_times == (pytest.approx(ref[0]["burnout_time"], rel=1e-12),)


def test_one_stage_without_rotation_is_simulate_gravity_turn():
    # Example 13.3's vehicle as a one-stage ascent: the same flight to 1e-9 relative.
    v = EXAMPLE_13_3
    stage = v.as_stage()
    r = simulate_ascent([stage], payload_mass=0.0, diameter=v.diameter)
    g = simulate_gravity_turn(v.m0, thrust=v.thrust, isp=v.isp, mass_ratio=v.mass_ratio,
                              diameter=v.diameter)
    for key in (*KEYS, "max_q", "max_q_time", "max_q_altitude", "pitchover_time"):
        assert getattr(r, key) == pytest.approx(getattr(g, key), rel=1e-9), key
    for key in ("t", "speed", "gamma_deg", "downrange", "altitude", "dynamic_pressure"):
        assert getattr(r, key) == pytest.approx(getattr(g, key), rel=1e-9, abs=1e-9), key
    assert r.rotation_gain == 0.0 and r.burnout_inertial_speed == r.burnout_speed
    # without rotation the state in space is the relative one at every sample, exactly
    assert np.array_equal(r.inertial_speed, r.speed)
    assert np.array_equal(r.inertial_gamma_deg, r.gamma_deg)


@pytest.mark.parametrize("latitude", [None, PROBLEM_13_2.latitude_deg])
def test_delta_v_budget_closes(latitude):
    # sum c ln n = v_inertial + drag loss + gravity loss - rotation gain, Eqs. (13.26), (13.80)
    # extended by the rotating-frame term; and the ideal speed gain is the field-free one.
    r = simulate_ascent(TWO_STAGES, payload_mass=_M_PL, **FLIGHT, launch_latitude_deg=latitude)
    closed = r.burnout_inertial_speed + r.drag_loss + r.gravity_loss - r.rotation_gain
    assert r.ideal_delta_v == pytest.approx(closed, rel=1e-9)
    assert r.ideal_delta_v == pytest.approx(
        staged_delta_v([Stage(s.propellant_mass, s.empty_mass, s.isp) for s in TWO_STAGES],
                       payload_mass=_M_PL), rel=1e-12)
    assert math.fsum(s.drag_loss for s in r.stages) == pytest.approx(r.drag_loss, rel=1e-12)


def _elements(h, v, gamma_deg, mu):
    """(a, e, perigee altitude, apogee altitude) from the energy and the angular momentum."""
    r = R_EARTH + h
    energy, momentum = v * v / 2 - mu / r, r * v * math.cos(math.radians(gamma_deg))
    a = -mu / (2 * energy)
    e = math.sqrt(1 + 2 * energy * momentum**2 / mu**2)
    return a, e, a * (1 - e) - R_EARTH, a * (1 + e) - R_EARTH


def test_targeted_ascent_burns_out_horizontal_and_is_judged_by_its_orbit():
    lat = PROBLEM_13_2.latitude_deg
    gamma0 = pitchover_angle_for_ascent(TWO_STAGES, payload_mass=_M_PL, **FLIGHT,
                                        launch_latitude_deg=lat)
    r = simulate_ascent(TWO_STAGES, payload_mass=_M_PL, **FLIGHT, launch_latitude_deg=lat,
                        pitchover_angle_deg=gamma0)
    ref = reference_ascent(_as_tuples(TWO_STAGES), _M_PL, **FLIGHT, launch_latitude_deg=lat,
                           pitchover_angle_deg=gamma0)[-1]
    assert abs(ref["inertial_gamma_deg"]) < 1e-5  # horizontal in space, independently
    # one mu: the field the equations integrate, g0 R_E^2
    v_c = math.sqrt(G0 * R_EARTH**2 / (R_EARTH + ref["burnout_altitude"]))
    assert r.circular_speed == pytest.approx(v_c, rel=1e-9)
    assert r.orbit_speed_margin == pytest.approx(ref["inertial_speed"] - v_c, abs=1e-2)
    a, e, perigee, apogee = _elements(ref["burnout_altitude"], ref["inertial_speed"],
                                      ref["inertial_gamma_deg"], G0 * R_EARTH**2)
    assert r.orbit.semi_major_axis == pytest.approx(a, rel=1e-7)
    assert r.orbit.eccentricity == pytest.approx(e, abs=1e-7)
    assert r.orbit.perigee_altitude == pytest.approx(perigee, abs=5.0)
    assert r.orbit.apogee_altitude == pytest.approx(apogee, abs=5.0)
    # an orbit only if its perigee clears the stated minimum
    assert r.min_perigee_altitude == 150e3
    assert r.in_orbit == (e < 1 and perigee >= 150e3)
    low = simulate_ascent(TWO_STAGES, payload_mass=_M_PL, **FLIGHT, launch_latitude_deg=lat,
                          pitchover_angle_deg=gamma0, min_perigee_altitude=perigee - 1e3)
    assert low.in_orbit == (e < 1)
    # Burning out horizontal, the vehicle keeps nearly all of the ground's eastward speed,
    # omega R_E cos(phi) = 408 m/s, as the chapter's budget credits it (a little more: the
    # ground's speed grows with the radius, and the centrifugal term adds along the way).
    v_rot = surface_rotation_speed(lat)
    assert v_rot < r.rotation_gain < 1.1 * v_rot
    assert "circular" in r.summary() and "orbit" in r.summary()
    # the sampled inertial speed and angle end at the burnout's
    assert r.inertial_speed[-1] == pytest.approx(r.burnout_inertial_speed, rel=1e-12)
    assert r.inertial_gamma_deg[-1] == pytest.approx(r.burnout_inertial_gamma_deg, abs=1e-9)
    assert r.inertial_speed[0] == pytest.approx(surface_rotation_speed(lat), rel=1e-12)


# Issue 17 re-checked the first flight of the page "To orbit": Example 13.7's stages sized for
# Problem 13.2's budget, thrust-to-weight 1.4 / 1.0 / 0.8, 3 m across, due east from 28.5 deg,
# aimed at a level burnout: gamma_0 = 89.628434 deg, burnout at 135.2897 km, v_I - v_c =
# 520.718 m/s with MU_EARTH; its orbit 135 x 2213 km, e = 0.1376; against 300 km (a Hohmann
# completion) 424 m/s.
def _first_vehicle():
    e = EXAMPLE_13_7
    budget = (math.sqrt(398_600e9 / 6678e3)
              - 7.292115e-5 * 6378e3 * math.cos(math.radians(28.5)) + 2e3)
    from rocketlib import optimal_staging

    d = optimal_staging(budget, isp=e.isp, structural_ratio=e.structural_ratio,
                        payload_mass=e.payload_mass)
    return [(mp, me, isp, tw * m0 * G0) for mp, me, isp, tw, m0 in zip(
        d.propellant_masses, d.empty_masses, e.isp, (1.4, 1.0, 0.8), d.initial_masses,
        strict=True)]


def test_the_first_flight_of_to_orbit_as_issue_17_rechecked_it():
    from ascent_reference import level_pitchover

    e, lat = EXAMPLE_13_7, PROBLEM_13_2.latitude_deg
    stages = _first_vehicle()

    def fly(g0):
        return reference_ascent(stages, e.payload_mass, 3.0, pitchover_angle_deg=g0,
                                launch_latitude_deg=lat)

    gamma0 = level_pitchover(fly)
    ref = fly(gamma0)[-1]
    assert gamma0 == pytest.approx(89.628434, abs=5e-7)
    assert ref["burnout_altitude"] / 1e3 == pytest.approx(135.2897, abs=5e-5)
    h, v = ref["burnout_altitude"], ref["inertial_speed"]
    assert v - math.sqrt(398_600e9 / (R_EARTH + h)) == pytest.approx(520.718, abs=5e-4)
    _, ecc, perigee, apogee = _elements(h, v, 0.0, 398_600e9)
    assert (perigee / 1e3, apogee / 1e3, ecc) == pytest.approx((135.29, 2213, 0.1376), abs=0.5)
    assert ecc == pytest.approx(0.1376, abs=5e-5)
    r_t = R_EARTH + 300e3

    def hohmann(mu):  # perigee speed of the r x r_t ellipse, then circular at r_t
        r = R_EARTH + h
        v_1 = math.sqrt(2 * mu * r_t / (r * (r + r_t)))
        return (v - v_1) - (math.sqrt(mu / r_t) - v_1 * r / r_t)

    assert hohmann(398_600e9) == pytest.approx(424, abs=0.5)
    # ours, in the model's own field, against the same reference flight
    ours = simulate_ascent([Stage(*s[:3], thrust=s[3]) for s in stages],
                           payload_mass=e.payload_mass, diameter=3.0, launch_latitude_deg=lat,
                           pitchover_angle_deg=pitchover_angle_for_ascent(
                               [Stage(*s[:3], thrust=s[3]) for s in stages],
                               payload_mass=e.payload_mass, diameter=3.0,
                               launch_latitude_deg=lat))
    mu = G0 * R_EARTH**2
    _, ecc_m, perigee_m, apogee_m = _elements(h, v, 0.0, mu)
    assert ours.orbit.eccentricity == pytest.approx(ecc_m, abs=1e-6)
    assert ours.orbit.apogee_altitude == pytest.approx(apogee_m, abs=50.0)
    assert ours.orbit_speed_margin == pytest.approx(v - math.sqrt(mu / (R_EARTH + h)), abs=0.01)
    assert not ours.in_orbit  # its perigee, the burnout point, is below 150 km
    assert -hohmann_completion(ours.burnout_altitude, speed=ours.burnout_inertial_speed,
                               orbit_altitude=300e3, mu=MU_MODEL) == pytest.approx(
        hohmann(mu), abs=0.01)


def test_example_13_3_alone_cannot_reach_orbit():
    # One stage with Example 13.3's mass ratio 7 and Isp 390 s has c ln n = 3826 ln 7 =
    # 7.44 km/s of ideal speed, less than the circular speed below about 800 km (7.46 km/s
    # there), so even before any loss it is short by v_c(h_bo) - c ln n.
    v = EXAMPLE_13_3
    stage = v.as_stage()
    gamma0 = pitchover_angle_for_ascent([stage], payload_mass=0.0, diameter=v.diameter)
    r = simulate_ascent([stage], payload_mass=0.0, diameter=v.diameter, pitchover_angle_deg=gamma0)
    assert r.burnout_gamma_deg == pytest.approx(0.0, abs=1e-7)
    assert r.burnout_altitude < 800e3
    ideal = v.isp * G0 * math.log(v.mass_ratio)
    v_c = math.sqrt(G0 * R_EARTH**2 / (R_EARTH + r.burnout_altitude))
    assert r.orbit_speed_margin < ideal - v_c < 0
    assert not r.in_orbit
    assert r.orbit.apogee_altitude == pytest.approx(r.burnout_altitude, abs=1.0)  # level, slow
    assert r.orbit.perigee_altitude < 0  # its orbit meets the ground


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (dict(stages=[Stage(1e5, 1e4, 300.0)]), r"stages\[0\]\.thrust must be given"),
        (dict(stages=TWO_STAGES[0]), "stages must be a non-empty sequence of Stage"),
        (dict(stages=[]), "stages must be a non-empty sequence of Stage"),
        (dict(stages=[TWO_STAGES[0], (1, 2, 3)]), r"stages\[1\] must be a Stage"),
        (dict(stages=[dataclasses.replace(TWO_STAGES[0], thrust=1e6), TWO_STAGES[1]]),
         r"stages\[0\]\.thrust must exceed the liftoff weight"),
        (dict(payload_mass=-1.0), "payload_mass must be >= 0"),
        (dict(diameter=0.0), "diameter must be > 0"),
        (dict(drag_coefficient=-0.5), "drag_coefficient must be >= 0"),
        (dict(pitchover_altitude=0.0), "pitchover_altitude must be > 0"),
        (dict(pitchover_angle_deg=95.0), r"pitchover_angle_deg must be in \(0, 90\]"),
        (dict(coast_times=[1.0, 2.0]), "coast_times must have 1 entry"),
        (dict(coast_times=[-1.0]), r"coast_times\[0\] must be >= 0"),
        (dict(coast_times="4"), "coast_times must be a sequence"),
        (dict(launch_latitude_deg=91.0), r"launch_latitude_deg must be in \[-90, 90\]"),
    ],
)
def test_simulate_ascent_bad_input(change, message):
    args = {**dict(stages=TWO_STAGES, payload_mass=_M_PL, **FLIGHT), **change}
    stages, payload = args.pop("stages"), args.pop("payload_mass")
    with pytest.raises(ValueError, match=message):
        simulate_ascent(stages, payload_mass=payload, **args)


def test_a_stage_given_by_its_mass_flow_flies_the_same_ascent():
    by_flow = [dataclasses.replace(s, thrust=None, mdot=s.thrust / (s.isp * G0))
               for s in TWO_STAGES]
    ours = simulate_ascent(by_flow, payload_mass=_M_PL, **FLIGHT)
    theirs = simulate_ascent(TWO_STAGES, payload_mass=_M_PL, **FLIGHT)
    for key in KEYS:
        assert getattr(ours, key) == pytest.approx(getattr(theirs, key), rel=1e-12), key


def test_a_flight_that_stalls_in_the_turn_has_no_answer():
    # Pitched over by nothing (gamma_0 = 90 deg), stage 1's vehicle coasts straight up for
    # ten minutes: its speed falls to zero at the top, where Eq. (13.7) divides by it.
    with pytest.raises(InfeasibleDesignError, match="lost all its speed"):
        simulate_ascent(TWO_STAGES, payload_mass=_M_PL, diameter=8.0, coast_times=[600.0],
                        pitchover_angle_deg=90.0)


def test_stage_thrust_field():
    assert Stage(1.0, 1.0, 300.0).thrust is None
    assert Stage(1.0, 1.0, 300.0, thrust=5.0).thrust == 5.0
    with pytest.raises(ValueError, match="thrust must be > 0"):
        Stage(1.0, 1.0, 300.0, thrust=0.0)
    with pytest.raises(ValueError, match="thrust must be finite"):
        Stage(1.0, 1.0, 300.0, thrust=math.inf)


def test_pitchover_angle_for_ascent_bad_input():
    with pytest.raises(ValueError, match="do not pass it"):
        pitchover_angle_for_ascent(TWO_STAGES, payload_mass=_M_PL, pitchover_angle_deg=89.0,
                                   **FLIGHT)
    with pytest.raises(ValueError, match="burnout_gamma_deg must be in"):
        pitchover_angle_for_ascent(TWO_STAGES, payload_mass=_M_PL, burnout_gamma_deg=90.0,
                                   **FLIGHT)
