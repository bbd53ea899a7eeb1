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
