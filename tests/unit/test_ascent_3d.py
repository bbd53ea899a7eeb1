"""The in-plane model of a due-east launch against a full 3-D flight over the spherical earth.

rocketlib keeps a launch from 28.5 deg in the plane of the eastward great circle and lets the
earth turn at omega_E cos(phi) about that plane's normal (simulate_ascent). Issue 17 checked
the claim in three dimensions (tests/ascent_reference_3d.py): the in-plane burnout speed is
right, within 0.6 m/s, for a vehicle that holds its azimuth; a vehicle left to the sideways
pulls of the spherical, spinning earth has its azimuth swung while its horizontal speed is
still small, and ends in an orbit inclined 31.76 deg instead of 28.50 deg. The plumb-line
vertical of the real earth takes up the sideways centrifugal pull, and the swing with it.

The vehicle is the first of the page "To orbit": Example 13.7's stages sized for Problem
13.2's budget, flown to a level burnout. Each 3-D flight takes well under a second.
"""

import math

import pytest
from ascent_reference_3d import reference_ascent_3d

from rocketlib import G0, Stage, optimal_staging, pitchover_angle_for_ascent, simulate_ascent
from rocketlib.examples import EXAMPLE_13_7, PROBLEM_13_2

LAT = PROBLEM_13_2.latitude_deg
E = EXAMPLE_13_7
BUDGET = math.sqrt(398_600e9 / 6678e3) - 7.292115e-5 * 6378e3 * math.cos(math.radians(28.5)) + 2e3
TOLERANCE = 0.6  # m/s: the in-plane burnout speed against the 3-D one (issue 17)


@pytest.fixture(scope="module")
def first_flight():
    d = optimal_staging(BUDGET, isp=E.isp, structural_ratio=E.structural_ratio,
                        payload_mass=E.payload_mass)
    stages = [Stage(float(mp), float(me), float(isp), thrust=float(tw * m0 * G0))
              for mp, me, isp, tw, m0 in zip(d.propellant_masses, d.empty_masses, E.isp,
                                             (1.4, 1.0, 0.8), d.initial_masses, strict=True)]
    flight = dict(payload_mass=E.payload_mass, diameter=3.0, launch_latitude_deg=LAT)
    gamma0 = pitchover_angle_for_ascent(stages, **flight)
    in_plane = simulate_ascent(stages, pitchover_angle_deg=gamma0, **flight)
    tuples = [(s.propellant_mass, s.empty_mass, s.isp, s.thrust) for s in stages]

    def in_3d(**how):
        return reference_ascent_3d(tuples, E.payload_mass, 3.0, gamma0, LAT, **how)

    return in_plane, in_3d


def test_holding_the_azimuth_the_in_plane_model_is_right(first_flight):
    in_plane, in_3d = first_flight
    held = in_3d(vertical="radius", hold_azimuth=True)
    assert held["inclination_deg"] == pytest.approx(LAT, abs=1e-9)  # due east at 28.5 deg
    assert abs(held["out_of_plane"]) < 1e-3
    assert held["inertial_speed"] == pytest.approx(in_plane.burnout_inertial_speed,
                                                   abs=TOLERANCE)
    assert held["burnout_altitude"] == pytest.approx(in_plane.burnout_altitude, abs=100.0)
    assert abs(held["inertial_gamma_deg"]) < 0.01  # still level


def test_left_free_over_the_spherical_earth_the_azimuth_swings(first_flight):
    # The radius as the vertical, no steering: the pull toward the equator, omega^2 r
    # cos(phi) sin(phi), and the Coriolis term 2 omega_E sin(phi) v act on a path whose
    # horizontal speed is still a fraction of a m/s. Issue 17: inclination 31.76 deg.
    in_plane, in_3d = first_flight
    free = in_3d(vertical="radius", hold_azimuth=False)
    assert free["inclination_deg"] == pytest.approx(31.76, abs=0.005)
    # the pitch is as fragile: the same pitchover now burns out tens of km lower and falling
    assert free["burnout_altitude"] < in_plane.burnout_altitude - 30e3
    assert free["inertial_gamma_deg"] < -0.5


def test_the_plumb_line_vertical_takes_up_the_sideways_pull(first_flight):
    # Rising along the plumb line (gravity plus centrifugal), the same free flight keeps its
    # azimuth to within the Coriolis term's slow turn: the inclination stays near 28.5 deg and
    # the burnout speed is the in-plane one.
    in_plane, in_3d = first_flight
    plumb = in_3d(vertical="plumb", hold_azimuth=False)
    assert plumb["inclination_deg"] == pytest.approx(LAT, abs=0.1)
    assert plumb["inertial_speed"] == pytest.approx(in_plane.burnout_inertial_speed,
                                                    abs=TOLERANCE)
    assert plumb["burnout_altitude"] == pytest.approx(in_plane.burnout_altitude, abs=1e3)
