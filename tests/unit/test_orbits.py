"""The orbit a state is on, the model's own gravitational parameter, Hohmann's completion.

Every expected value here is worked out a second way: the osculating elements from the
energy and the angular momentum (not from the polar equation the library uses), from the
eccentricity vector of a Cartesian state, and by integrating the two-body motion itself.
"""

import math

import numpy as np
import pytest
from ascent_reference import coast_to_apogee

from rocketlib import (
    MIN_PERIGEE_ALTITUDE,
    MU_EARTH,
    MU_MODEL,
    circular_orbit_speed,
    gravity,
    hohmann_completion,
    osculating_orbit,
)

R_E = 6378e3
MU = 9.81 * 6378e3**2  # g0 R_E^2 with the chapter's g0 and R_E (Examples 13.2, 13.3)


def by_energy_and_momentum(h, v, gamma_deg, mu):
    """(a, e, perigee altitude, apogee altitude) from E = v^2/2 - mu/r and H = r v cos(gamma)."""
    r = R_E + h
    energy = v * v / 2 - mu / r
    momentum = r * v * math.cos(math.radians(gamma_deg))
    a = -mu / (2 * energy)
    e = math.sqrt(1 + 2 * energy * momentum**2 / mu**2)
    apogee = a * (1 + e) - R_E if energy < 0 else math.inf
    return a, e, a * (1 - e) - R_E, apogee


# --- One gravitational parameter ----------------------------------------------------------------


def test_the_model_mu_is_the_field_of_eq_1_36():
    # Eq. (1.36), g = g0 / (1 + h/R_E)^2 = g0 R_E^2 / r^2: the field of mu = g0 R_E^2
    assert MU_MODEL == pytest.approx(MU, rel=1e-15)
    for h in (0.0, 130.0, 150e3, 300e3, 2000e3):
        assert gravity(h) * (R_E + h) ** 2 == pytest.approx(MU_MODEL, rel=1e-14)
    # issue 17: g0 R_E^2 / MU_EARTH - 1 = 0.1154 %, and 398,600 km^3/s^2 is Curtis's mu
    assert 100 * (MU_MODEL / MU_EARTH - 1) == pytest.approx(0.1154, abs=5e-5)
    assert circular_orbit_speed(300e3, mu=MU_MODEL) == pytest.approx(
        math.sqrt(MU / 6678e3), rel=1e-14)
    assert circular_orbit_speed(300e3) == pytest.approx(math.sqrt(398_600e9 / 6678e3), rel=1e-14)


def test_min_perigee_is_stated():
    assert MIN_PERIGEE_ALTITUDE == 150e3


# --- The osculating orbit ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("h", "v", "gamma_deg"),
    [
        (135.29e3, 8350.0, 0.0),  # level and fast: at perigee
        (151.3e3, 7861.7, 0.0),  # a transfer orbit's perigee
        (153.35e3, 7805.0, 0.0),  # level and a little slow: at apogee
        (100e3, 7600.0, 3.0),  # climbing
        (250e3, 7700.0, -2.0),  # falling
        (300e3, 11_500.0, 10.0),  # escaping: a hyperbola
        (300e3, 7000.0, 150.0),  # flying west
    ],
)
def test_osculating_orbit_by_energy_and_angular_momentum(h, v, gamma_deg):
    o = osculating_orbit(h, speed=v, flight_path_angle_deg=gamma_deg, mu=MU)
    a, e, perigee, apogee = by_energy_and_momentum(h, v, gamma_deg, MU)
    assert o.semi_major_axis == pytest.approx(a, rel=1e-12)
    assert o.eccentricity == pytest.approx(e, rel=1e-9, abs=1e-12)
    assert o.perigee_altitude == pytest.approx(perigee, rel=1e-9, abs=1e-6)
    assert o.apogee_altitude == pytest.approx(apogee, rel=1e-9, abs=1e-6)
    assert o.bound == (v * v / 2 < MU / (R_E + h))
    # the state's radius on the conic: r = p / (1 + e cos(nu))
    if o.eccentricity > 1e-9:
        p = o.semi_latus_rectum
        nu = math.radians(o.true_anomaly_deg)
        assert p / (1 + o.eccentricity * math.cos(nu)) == pytest.approx(R_E + h, rel=1e-12)
        if gamma_deg == 0:  # level: at perigee (fast) or apogee (slow)
            assert o.true_anomaly_deg == (0.0 if v * v > MU / (R_E + h) else 180.0)
        else:  # climbing from perigee to apogee, or falling back
            assert (o.true_anomaly_deg > 0) == (math.sin(math.radians(gamma_deg)) > 0)


def test_osculating_orbit_from_the_eccentricity_vector():
    # e = ((v^2 - mu/r) r - (r . v) v) / mu of a plane Cartesian state, 100 km up, 5 deg up
    h, v, gamma = 100e3, 7800.0, math.radians(5.0)
    r_vec = np.array([0.0, R_E + h])
    v_vec = v * np.array([math.cos(gamma), math.sin(gamma)])
    r = np.linalg.norm(r_vec)
    e_vec = ((v * v - MU / r) * r_vec - r_vec @ v_vec * v_vec) / MU
    o = osculating_orbit(h, speed=v, flight_path_angle_deg=5.0, mu=MU)
    assert o.eccentricity == pytest.approx(np.linalg.norm(e_vec), rel=1e-12)
    # the angle from the eccentricity vector (perigee) to the state, in the direction of motion
    nu = math.atan2(e_vec[0] * r_vec[1] - e_vec[1] * r_vec[0], e_vec @ r_vec)
    assert o.true_anomaly_deg == pytest.approx(-math.degrees(nu), abs=1e-9)


def _kepler_to_apogee(h, v, gamma_deg):
    """Two-body motion integrated from the state to its apogee (the Cartesian reference's coast)."""
    g = math.radians(gamma_deg)
    return coast_to_apogee([0.0, R_E + h], [v * math.cos(g), v * math.sin(g)])


@pytest.mark.parametrize(("h", "v", "gamma_deg"),
                         [(151.3e3, 7861.7, 0.0), (100e3, 7700.0, 2.0), (200e3, 7900.0, -1.0)])
def test_time_to_apogee_and_apogee_speed_by_integrating_the_coast(h, v, gamma_deg):
    o = osculating_orbit(h, speed=v, flight_path_angle_deg=gamma_deg, mu=MU)
    t, h_a, v_a = _kepler_to_apogee(h, v, gamma_deg)
    assert o.time_to_apogee == pytest.approx(t, abs=1e-3)
    assert o.apogee_altitude == pytest.approx(h_a, abs=1e-3)
    assert o.apogee_speed == pytest.approx(v_a, abs=1e-6)
    assert o.period == pytest.approx(2 * math.pi * math.sqrt(o.semi_major_axis**3 / MU))


def test_osculating_orbit_rejects_bad_input():
    with pytest.raises(ValueError, match="speed must be > 0"):
        osculating_orbit(100e3, speed=0.0, flight_path_angle_deg=0.0, mu=MU)
    with pytest.raises(ValueError, match="flight_path_angle_deg must be in"):
        osculating_orbit(100e3, speed=7e3, flight_path_angle_deg=181.0, mu=MU)
    with pytest.raises(ValueError, match="mu must be > 0"):
        osculating_orbit(100e3, speed=7e3, flight_path_angle_deg=0.0, mu=-1.0)
    with pytest.raises(TypeError):
        osculating_orbit(100e3, speed=7e3, flight_path_angle_deg=0.0)  # mu is never implied


# --- Completing a flight by a Hohmann transfer --------------------------------------------------


def test_hohmann_completion_from_a_circular_orbit_is_the_textbook_transfer():
    # Delta-v of a Hohmann transfer r1 -> r2 (Curtis, Section 6.2):
    # sqrt(mu/r1) (sqrt(2 r2 / (r1 + r2)) - 1) + sqrt(mu/r2) (1 - sqrt(2 r1 / (r1 + r2)))
    r1, r2 = R_E + 150e3, R_E + 300e3
    textbook = (math.sqrt(MU / r1) * (math.sqrt(2 * r2 / (r1 + r2)) - 1)
                + math.sqrt(MU / r2) * (1 - math.sqrt(2 * r1 / (r1 + r2))))
    v1 = math.sqrt(MU / r1)
    assert hohmann_completion(150e3, speed=v1, orbit_altitude=300e3, mu=MU) == pytest.approx(
        textbook, rel=1e-12)
    # already circular at the target: nothing to do
    v2 = math.sqrt(MU / r2)
    assert hohmann_completion(300e3, speed=v2, orbit_altitude=300e3, mu=MU) == pytest.approx(
        0.0, abs=1e-9)


def test_hohmann_completion_of_a_level_vehicle_whose_apogee_is_the_target():
    # Level at 150 km with the perigee speed of the 150 x 300 km ellipse: only the burn at
    # apogee is left, v_c(300 km) minus the apogee speed H / r_a.
    r1, r2 = R_E + 150e3, R_E + 300e3
    v_p = math.sqrt(2 * MU * r2 / (r1 * (r1 + r2)))
    o = osculating_orbit(150e3, speed=v_p, flight_path_angle_deg=0.0, mu=MU)
    assert o.apogee_altitude == pytest.approx(300e3, abs=1e-6)
    burn = math.sqrt(MU / r2) - v_p * r1 / r2
    assert o.apogee_speed == pytest.approx(v_p * r1 / r2, rel=1e-12)
    assert hohmann_completion(150e3, speed=v_p, orbit_altitude=300e3, mu=MU) == pytest.approx(
        burn, rel=1e-12)
    # 10 m/s faster: 10 m/s to spare on the first burn, a little less needed at apogee
    faster = hohmann_completion(150e3, speed=v_p + 10, orbit_altitude=300e3, mu=MU)
    assert faster == pytest.approx(burn - 10, rel=1e-12)


def test_hohmann_completion_rejects_a_lower_target():
    with pytest.raises(ValueError, match="orbit_altitude must be >= altitude"):
        hohmann_completion(300e3, speed=7.7e3, orbit_altitude=200e3, mu=MU)
