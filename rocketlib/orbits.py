"""Orbit speeds for launch problems: circular orbit speed and the earth's rotation.

The chapter's equations of motion (Section 13.2) are written for a non-rotating
earth, and its Problem 13.2 asks for the payload a launch vehicle puts into a
300 km circular orbit from Kennedy Space Center. Sizing such a launch with the
rocket equation needs the speed of the orbit and the speed the launch site
already has because the earth turns:

* the circular orbit speed at altitude h, ``v_c = sqrt(mu / (R_E + h))``;
* the eastward speed of a point on the surface at latitude phi,
  ``v_rot = omega_E R_E cos(phi)``;
* the delta-v a due-east launch must supply, estimated as
  ``v_c - v_rot + (gravity and drag losses)``, the budget of Eq. (13.26).

The two constants below are not printed in the chapter; each states its source.
SI units: m, m/s, rad/s; latitude in degrees.
"""

from __future__ import annotations

import math

from rocketlib._validation import require_nonnegative, require_real
from rocketlib.constants import R_EARTH

MU_EARTH = 398_600e9
"""Gravitational parameter of the earth, mu = G M [m^3/s^2].

398,600 km^3/s^2, the value used throughout H. D. Curtis, *Orbital Mechanics for
Engineering Students*, the textbook the chapter belongs to. With the chapter's
R_E = 6378 km it gives the circular speed at the earth's surface that Section 13.5
prints, sqrt(mu / R_E) = 7.905 km/s.
"""

OMEGA_EARTH = 7.292115e-5
"""Rotation rate of the earth relative to the stars (one sidereal day) [rad/s].

The WGS 84 defining value, 7.292115e-5 rad/s (NIMA TR8350.2, *Department of
Defense World Geodetic System 1984*, Table 3.1).
"""


def circular_orbit_speed(altitude):
    """Speed of a circular orbit of the earth at a given altitude.

    ``v_c = sqrt(mu / (R_E + h))`` with mu = :data:`MU_EARTH` and the chapter's
    R_E = 6378 km.

    Parameters
    ----------
    altitude : float
        Orbit altitude h above the surface, >= 0 [m].

    Returns
    -------
    float
        The inertial speed of the circular orbit [m/s].

    Examples
    --------
    At the earth's surface (Section 13.5: 7.905 km/s):

    >>> round(circular_orbit_speed(0.0))
    7905
    """
    h = require_nonnegative("altitude", altitude)
    return math.sqrt(MU_EARTH / (R_EARTH + h))


def surface_rotation_speed(latitude_deg):
    """Eastward speed of the launch site due to the earth's rotation.

    ``v_rot = omega_E R_E cos(phi)`` with omega_E = :data:`OMEGA_EARTH`.

    Parameters
    ----------
    latitude_deg : float
        Latitude phi of the launch site, in [-90, 90] [deg].

    Returns
    -------
    float
        The eastward speed of the ground in an inertial frame, >= 0 [m/s].
    """
    phi = require_real("latitude_deg", latitude_deg)
    if not -90 <= phi <= 90:
        raise ValueError(f"latitude_deg must be in [-90, 90], got {phi}")
    return OMEGA_EARTH * R_EARTH * math.cos(math.radians(phi))


def launch_delta_v(orbit_altitude, *, latitude_deg, losses):
    """Delta-v a due-east launch into a circular orbit must supply, Eq. (13.26) budget.

    ``dv = v_c - omega_E R_E cos(phi) + losses``: the rocket equation's ideal
    speed gain ``Isp g0 ln(m0/mf)`` of Eq. (13.26) must cover the orbit speed
    (:func:`circular_orbit_speed`) less the eastward speed the launch site
    already has (:func:`surface_rotation_speed`), plus the drag and gravity
    losses of Eq. (13.27). This is the usual first estimate: it adds the
    rotation speed as if it were parallel to the orbit velocity at injection.

    Parameters
    ----------
    orbit_altitude : float
        Altitude of the circular target orbit, >= 0 [m].
    latitude_deg : float
        Latitude of the launch site, in [-90, 90] [deg].
    losses : float
        Total drag and gravity loss, delta-v_D + delta-v_G of Eq. (13.27), >= 0 [m/s].

    Returns
    -------
    float
        The delta-v the vehicle's stages must provide [m/s].

    Examples
    --------
    Problem 13.2: a 300 km orbit from Kennedy Space Center with 2 km/s of losses:

    >>> round(launch_delta_v(300e3, latitude_deg=28.5, losses=2e3))
    9317
    """
    losses = require_nonnegative("losses", losses)
    return circular_orbit_speed(orbit_altitude) - surface_rotation_speed(latitude_deg) + losses
