"""Physical constants with the values the chapter uses.

Every value is the one printed in Chapter 13 (Examples 13.2-13.3), so that our
numbers can be compared with the chapter's to the last printed digit.
"""

G0 = 9.81
"""Standard sea-level gravitational acceleration [m/s^2] (Example 13.2)."""

R_EARTH = 6378e3
"""Radius of the earth [m] (Example 13.3, Eq. i)."""

ATM = 101325.0
"""One standard atmosphere [Pa], for dynamic pressure in atm (Fig. 13.3b)."""

RHO0 = 1.225
"""Sea-level density of the exponential atmosphere [kg/m^3] (Example 13.3, Eq. h)."""

SCALE_HEIGHT = 7.5e3
"""Scale height of the exponential atmosphere [m] (Example 13.3, Eq. h)."""
