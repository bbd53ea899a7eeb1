"""To a stated circular orbit: cutoff at the apogee wanted, coast, circularise; and the sizing.

The reference is tests/ascent_reference.py: Newton's law in inertial Cartesian coordinates,
the last stage shut down by an event on the apogee (written out from energy and angular
momentum), the coast integrated as two-body motion, the rocket equation by hand. All in the
field mu = g0 R_E^2 the equations integrate.
"""

import math

import pytest
from ascent_reference import reference_mission

from rocketlib import (
    G0,
    R_EARTH,
    Stage,
    fly_to_orbit,
    optimal_staging,
    size_for_orbit,
    staged_delta_v,
)
from rocketlib.examples import EXAMPLE_13_7, PROBLEM_13_2

MU = 9.81 * 6378e3**2
LAT = PROBLEM_13_2.latitude_deg
E = EXAMPLE_13_7
TW = (1.4, 1.0, 0.8)
# Problem 13.2's budget, by hand: sqrt(398,600 / 6678) km/s - omega R_E cos(28.5 deg) + 2 km/s
BUDGET = math.sqrt(398_600e9 / 6678e3) - 7.292115e-5 * 6378e3 * math.cos(math.radians(28.5)) + 2e3


def _stages(delta_v):
    d = optimal_staging(delta_v, isp=E.isp, structural_ratio=E.structural_ratio,
                        payload_mass=E.payload_mass)
    return [Stage(float(mp), float(me), float(isp), thrust=float(tw * m0 * G0))
            for mp, me, isp, tw, m0 in zip(d.propellant_masses, d.empty_masses, E.isp, TW,
                                           d.initial_masses, strict=True)]


def _tuples(stages):
    return [(s.propellant_mass, s.empty_mass, s.isp, s.thrust) for s in stages]


FIRST = _stages(BUDGET)  # the first pass of the page "To orbit"


def _rocket_equation(stages, payload):
    """sum c_i ln(m_ignition / m_burnout), written out."""
    total, m = 0.0, payload + sum(s.propellant_mass + s.empty_mass for s in stages)
    for s in stages:
        total += s.isp * 9.81 * math.log(m / (m - s.propellant_mass))
        m -= s.propellant_mass + s.empty_mass
    return total


def test_the_first_vehicle_flown_to_300_km_against_the_reference():
    shot = fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude=300e3, diameter=3.0,
                        launch_latitude_deg=LAT)
    ref = reference_mission(_tuples(FIRST), E.payload_mass, 3.0, 300e3, LAT)
    assert ref["cut"] and shot.reached
    assert shot.cutoff_stage == ref["cutoff_stage"] == 3
    assert shot.pitchover_angle_deg == pytest.approx(ref["pitchover_angle_deg"], abs=1e-8)
    assert shot.reserve_propellant_mass == pytest.approx(ref["reserve_mass"], rel=1e-6)
    cut = ref["states"][-1]
    assert abs(shot.ascent.burnout_inertial_gamma_deg) < 1e-6
    assert abs(cut["inertial_gamma_deg"]) < 1e-5  # level, independently
    assert shot.ascent.burnout_altitude == pytest.approx(cut["burnout_altitude"], abs=0.5)
    assert shot.ascent.burnout_inertial_speed == pytest.approx(cut["inertial_speed"], abs=1e-4)
    # the coast ends at 300 km, where the burn at apogee is made
    assert ref["apogee_altitude"] == pytest.approx(300e3, abs=1e-3)
    assert shot.transfer_orbit.apogee_altitude == pytest.approx(300e3, abs=1e-3)
    assert shot.transfer_orbit.perigee_altitude == pytest.approx(cut["burnout_altitude"], abs=0.5)
    assert shot.coast_time == pytest.approx(ref["coast_time"], abs=0.01)
    assert shot.delta_v_needed == pytest.approx(ref["needed"], abs=1e-4)
    assert shot.reserve_delta_v == pytest.approx(ref["reserve_delta_v"], abs=1e-4)
    assert shot.margin == pytest.approx(ref["margin"], abs=1e-3)
    assert shot.in_orbit and shot.margin > 0
    assert shot.ascent.drag_loss == pytest.approx(ref["drag_loss"], rel=1e-6)
    assert shot.ascent.gravity_loss == pytest.approx(ref["gravity_loss"], rel=1e-6)
    # cut off below the 150 km minimum perigee: the transfer orbit alone would not be an orbit,
    # which does not matter, since the vehicle climbs away from its perigee and circularises
    assert shot.transfer_orbit.perigee_altitude < 150e3 and not shot.ascent.in_orbit
    assert "margin" in shot.summary()


def test_the_budget_splits_term_by_term_like_problem_13_2s():
    # sum c ln n = v_c(300 km) + drag + gravity + climb - rotation + margin, with the ideal
    # speed gain of the whole stack by the rocket equation written out
    shot = fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude=300e3, diameter=3.0,
                        launch_latitude_deg=LAT)
    ideal = _rocket_equation(FIRST, E.payload_mass)
    v_t = math.sqrt(MU / (R_EARTH + 300e3))
    a = shot.ascent
    assert shot.ideal_delta_v == pytest.approx(ideal, rel=1e-10)
    assert v_t + shot.gross_losses - a.rotation_gain + shot.margin == pytest.approx(ideal,
                                                                                    rel=1e-10)
    # the climb is the speed traded for height on the coast: cutoff speed less apogee speed
    ref = reference_mission(_tuples(FIRST), E.payload_mass, 3.0, 300e3, LAT)
    v_apogee = v_t - ref["needed"]
    assert shot.climb_loss == pytest.approx(ref["states"][-1]["inertial_speed"] - v_apogee,
                                            abs=1e-3)
    assert shot.net_losses == pytest.approx(shot.gross_losses - a.rotation_gain, rel=1e-14)


def test_a_vehicle_that_cannot_reach_its_orbit_is_short_by_a_hohmann_completion():
    # The first vehicle's level burnout is on a 135 x 2190 km orbit: a 2500 km orbit is out of
    # reach, and what it lacks is the Hohmann transfer from its burnout.
    shot = fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude=2500e3,
                        diameter=3.0, launch_latitude_deg=LAT)
    ref = reference_mission(_tuples(FIRST), E.payload_mass, 3.0, 2500e3, LAT)
    assert not ref["cut"] and not shot.reached and not shot.in_orbit
    assert shot.reserve_propellant_mass == 0.0 and shot.reserve_delta_v == 0.0
    assert shot.margin == pytest.approx(ref["margin"], abs=1e-3)
    assert shot.coast_time == pytest.approx(ref["coast_time"], abs=0.01)
    v_t = math.sqrt(MU / (R_EARTH + 2500e3))
    ideal = _rocket_equation(FIRST, E.payload_mass)
    assert v_t + shot.gross_losses - shot.ascent.rotation_gain + shot.margin == pytest.approx(
        ideal, rel=1e-10)


def test_a_vehicle_too_big_for_its_orbit_is_cut_off_before_its_last_stage():
    # Sized for 1.5 km/s more, the vehicle's apogee reaches 300 km while stage 2 burns: it is
    # cut off there and keeps the rest of stage 2 and all of stage 3 for the burn at apogee.
    big = _stages(BUDGET + 1500.0)
    shot = fly_to_orbit(big, payload_mass=E.payload_mass, orbit_altitude=300e3, diameter=3.0,
                        launch_latitude_deg=LAT)
    ref = reference_mission(_tuples(big), E.payload_mass, 3.0, 300e3, LAT)
    assert shot.cutoff_stage == ref["cutoff_stage"] == 2
    assert len(shot.ascent.stages) == 2
    assert shot.reserve_propellant_mass == pytest.approx(ref["reserve_mass"], rel=1e-6)
    assert shot.reserve_propellant_mass > big[2].propellant_mass
    assert shot.margin == pytest.approx(ref["margin"], abs=1e-3)
    assert shot.coast_time == pytest.approx(ref["coast_time"], abs=0.01)
    ideal = _rocket_equation(big, E.payload_mass)
    v_t = math.sqrt(MU / (R_EARTH + 300e3))
    assert shot.ideal_delta_v == pytest.approx(ideal, rel=1e-10)
    assert v_t + shot.gross_losses - shot.ascent.rotation_gain + shot.margin == pytest.approx(
        ideal, rel=1e-10)


def test_size_for_orbit_sizes_for_the_stated_orbit_and_converges_from_above():
    sizing = size_for_orbit(E.isp, structural_ratio=E.structural_ratio,
                            payload_mass=E.payload_mass, thrust_to_weight=TW, diameter=3.0,
                            launch_latitude_deg=LAT, orbit_altitude=300e3,
                            assumed_losses=PROBLEM_13_2.losses, tolerance=1.0)
    assert sizing.converged and 2 <= len(sizing.steps) <= 12
    assert sizing.steps[0].required_delta_v == pytest.approx(BUDGET, rel=1e-12)
    for step, after in zip(sizing.steps, sizing.steps[1:], strict=False):
        # each stack gives exactly the speed it was sized for, Eq. (13.86) ...
        stages = [Stage(s.propellant_mass, s.empty_mass, s.isp) for s in step.stages]
        assert staged_delta_v(stages, payload_mass=E.payload_mass) == pytest.approx(
            step.required_delta_v, rel=1e-9)
        # ... and the next is sized for what its flight had left over (or lacked), aiming at
        # the middle of the tolerance
        assert after.required_delta_v == pytest.approx(
            step.required_delta_v - step.margin + 0.5, rel=1e-12)
    for step in sizing.steps:  # every pass flown to the same orbit, whatever it levels off at
        assert step.insertion.orbit_altitude == 300e3
        assert step.ascent.orbit.apogee_altitude == pytest.approx(300e3, abs=0.01)
    final = sizing.final
    assert 0 <= final.margin <= 1.0 and final.insertion.in_orbit
    # the final vehicle, flown independently, is in the orbit, and by less than 1 m/s
    ref = reference_mission(_tuples(final.stages), E.payload_mass, 3.0, 300e3, LAT)
    assert ref["cut"] and -1e-3 <= ref["margin"] <= 1.0 + 1e-3
    assert final.margin == pytest.approx(ref["margin"], abs=1e-3)
    # thrusts kept at the given thrust-to-weight of each stage's ignition mass
    for s, tw, m0 in zip(final.stages, TW, final.design.initial_masses, strict=True):
        assert s.thrust == pytest.approx(tw * m0 * G0, rel=1e-12)
    assert final.flown_losses == pytest.approx(final.insertion.net_losses, rel=1e-14)
    assert "margin [m/s]" in sizing.summary()


def test_a_tighter_tolerance_still_converges_from_above():
    sizing = size_for_orbit(E.isp, structural_ratio=E.structural_ratio,
                            payload_mass=E.payload_mass, thrust_to_weight=TW, diameter=3.0,
                            launch_latitude_deg=LAT, tolerance=0.05)
    assert sizing.converged and 0 <= sizing.final.margin <= 0.05


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (dict(thrust_to_weight=[1.4, 1.0]), "thrust_to_weight must have one entry per stage"),
        (dict(thrust_to_weight=[1.0, 1.0, 1.0]), r"thrust_to_weight\[0\] must be > 1"),
        (dict(thrust_to_weight=[1.4, 0.0, 1.0]), r"thrust_to_weight\[1\] must be > 0"),
        (dict(tolerance=0.0), "tolerance must be > 0"),
        (dict(orbit_altitude=140e3), "orbit_altitude must be >= min_perigee_altitude"),
        (dict(min_perigee_altitude=-1.0), "min_perigee_altitude must be >= 0"),
    ],
)
def test_size_for_orbit_bad_input(change, message):
    args = {**dict(structural_ratio=E.structural_ratio, payload_mass=E.payload_mass,
                   thrust_to_weight=[1.4, 1.0, 0.8], diameter=3.0), **change}
    with pytest.raises(ValueError, match=message):
        size_for_orbit(E.isp, **args)


def test_fly_to_orbit_bad_input():
    with pytest.raises(ValueError, match="orbit_altitude must be >= min_perigee_altitude"):
        fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude=100e3, diameter=3.0)
    with pytest.raises(ValueError, match="orbit_altitude must be a real number"):
        fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude="300e3", diameter=3.0)
    with pytest.raises(ValueError, match="stages must be a non-empty sequence of Stage"):
        fly_to_orbit([], payload_mass=E.payload_mass, orbit_altitude=300e3, diameter=3.0)
    with pytest.raises(TypeError, match="pitchover_angle_deg"):  # aimed, never given
        fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude=300e3, diameter=3.0,
                     pitchover_angle_deg=89.0)


def test_the_margins_split_like_problem_13_2s_budget_with_the_right_signs():
    # Issue 17, points 4 and 5. The first vehicle was sized for v_c,E(300) - v_rot + 2000
    # (Curtis's mu). Flown, sum c ln n = v_I + drag + gravity - rotation gain. So, level at
    # burnout h, its margin over circular speed there is
    #   (2000 - drag - gravity) + (gain - v_rot) - (v_c(h) - v_c(300)) - (v_c,M - v_c,E)(300):
    # the losses not spent and the extra rotation add, a burnout below 300 km costs margin.
    from ascent_reference import level_pitchover, reference_ascent

    stages = _tuples(FIRST)
    ideal = _rocket_equation(FIRST, E.payload_mass)
    v_rot = 7.292115e-5 * 6378e3 * math.cos(math.radians(LAT))
    r_t = R_EARTH + 300e3
    mu_shift = math.sqrt(MU / r_t) - math.sqrt(398_600e9 / r_t)

    def fly(g0):
        return reference_ascent(stages, E.payload_mass, 3.0, pitchover_angle_deg=g0,
                                launch_latitude_deg=LAT)

    flight = fly(level_pitchover(fly))
    end = flight[-1]
    losses = sum(s["drag_loss"] + s["gravity_loss"] for s in flight)
    gain = end["inertial_speed"] + losses - ideal
    r = R_EARTH + end["burnout_altitude"]
    lower = math.sqrt(MU / r) - math.sqrt(MU / r_t)
    margin = end["inertial_speed"] - math.sqrt(MU / r)
    assert lower > 0  # circular speed is higher at the lower burnout: it costs margin
    assert margin == pytest.approx((2e3 - losses) + (gain - v_rot) - lower - mu_shift,
                                   abs=1e-6)
    # issue 17's numbers (with Curtis's mu, so without the last term): 606, 12 and 97 m/s
    assert (2e3 - losses, gain - v_rot) == pytest.approx((606, 12), abs=0.5)
    assert math.sqrt(398_600e9 / r) - math.sqrt(398_600e9 / r_t) == pytest.approx(97, abs=0.5)
    # Flown into the orbit, like for like: gross losses (drag, gravity, the climb on the
    # coast) against the 2000 m/s, the rotation against v_rot
    shot = fly_to_orbit(FIRST, payload_mass=E.payload_mass, orbit_altitude=300e3, diameter=3.0,
                        launch_latitude_deg=LAT)
    assert shot.margin == pytest.approx(
        (2e3 - shot.gross_losses) + (shot.ascent.rotation_gain - v_rot) - mu_shift, abs=1e-6)
    assert shot.net_losses == pytest.approx(shot.gross_losses - shot.ascent.rotation_gain)
