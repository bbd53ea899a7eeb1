"""The atmosphere models of Example 13.3: exponential density, standard-atmosphere sound speed."""

import math

import numpy as np
import pytest

from rocketlib import density, mach_number, pressure, speed_of_sound


def test_exponential_density_example_13_3():
    # Eq. (h): rho0 = 1.225 kg/m^3 at sea level; at the 7.5 km scale height "about 37 %" of it
    assert density(0.0) == 1.225
    assert density(7.5e3) / 1.225 == pytest.approx(0.37, abs=0.005)
    assert density(7.5e3) == pytest.approx(1.225 / math.e, rel=1e-15)


def test_standard_atmosphere_values():
    # ICAO standard atmosphere: sea level 340.294 m/s and 101325 Pa; 295.07 m/s at the
    # tropopause (216.65 K): a = sqrt(1.4 * 287.05287 * 216.65)
    assert speed_of_sound(0.0) == pytest.approx(340.294, abs=1e-3)
    assert pressure(0.0) == pytest.approx(101_325.0, rel=1e-9)
    assert speed_of_sound(20e3) == pytest.approx(math.sqrt(1.4 * 287.05287 * 216.65), rel=1e-5)


def test_speed_of_sound_clipped_outside_the_model():
    # above 81.02 km the value at 81.02 km; arrays keep their shape
    top = speed_of_sound(81_020.0)
    assert speed_of_sound([100e3, 200e3]).tolist() == [top, top]
    assert speed_of_sound(np.zeros((2, 3))).shape == (2, 3)


def test_geopotential_reading_matches_atmosisa():
    # MATLAB's atmosisa reads its input as geopotential altitude H: in the troposphere
    # T = 288.15 - 0.0065 H, so at H = 9424 m, a = sqrt(1.4 * 287.05287 * 226.894)
    expected = math.sqrt(1.4 * 287.05287 * (288.15 - 0.0065 * 9424))
    assert speed_of_sound(9424.0, geopotential=True) == pytest.approx(expected, rel=1e-6)
    assert mach_number(expected, 9424.0, geopotential=True) == pytest.approx(1.0, rel=1e-6)


@pytest.mark.parametrize("function", [density, speed_of_sound, pressure])
def test_non_finite_altitude_rejected(function):
    with pytest.raises(ValueError, match="altitude must be finite"):
        function(math.nan)


def test_standard_atmosphere_is_the_icao_one_of_ambiance():
    # rocketlib computes the ICAO 1993 atmosphere itself (no scipy, for the live book);
    # the ambiance package is the independent reference, from -5.004 to 81.02 km and at
    # every layer's base
    ambiance = pytest.importorskip("ambiance")
    bases = [0.0, 11e3, 20e3, 32e3, 47e3, 51e3, 71e3]
    h = np.concatenate([np.linspace(-5004.0, 81020.0, 4001), bases,
                        ambiance.Atmosphere.geop2geom_height(np.array(bases))])
    reference = ambiance.Atmosphere(h)
    assert speed_of_sound(h) == pytest.approx(reference.speed_of_sound, rel=1e-13)
    assert pressure(h) == pytest.approx(reference.pressure, rel=1e-12)
    geopotential = np.linspace(-5000.0, 80000.0, 401)
    assert speed_of_sound(geopotential, geopotential=True) == pytest.approx(
        ambiance.Atmosphere(ambiance.Atmosphere.geop2geom_height(geopotential)).speed_of_sound,
        rel=1e-13)
