"""Orbits for launch problems: circular speed, the earth's rotation, the orbit a burnout is on.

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

A flown vehicle is judged by the orbit its burnout state is on, the osculating orbit
(:func:`osculating_orbit`): its perigee must clear the air, not just its speed beat the
circular one. Two gravitational parameters appear, each for its own purpose:
:data:`MU_EARTH`, Curtis's 398,600 km^3/s^2, for the budget of Problem 13.2 as the
chapter's orbit chapters would compute it; :data:`MU_MODEL` = g0 R_E^2, the field that
the equations of motion integrate, for everything said about a flown vehicle.

The constants below other than :data:`MU_MODEL` are not printed in the chapter; each
states its source. SI units: m, m/s, rad/s; angles and latitude in degrees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocketlib._validation import (
    require_nonnegative,
    require_positive,
    require_real,
)
from rocketlib.constants import G0, R_EARTH

MU_EARTH = 398_600e9
"""Gravitational parameter of the earth, mu = G M [m^3/s^2].

398,600 km^3/s^2, the value used throughout H. D. Curtis, *Orbital Mechanics for
Engineering Students*, the textbook the chapter belongs to. With the chapter's
R_E = 6378 km it gives the circular speed at the earth's surface that Section 13.5
prints, sqrt(mu / R_E) = 7.905 km/s.
"""

MU_MODEL = G0 * R_EARTH**2
"""Gravitational parameter of the chapter's own field, g0 R_E^2 = 3.9906e14 m^3/s^2.

The equations of motion take gravity from Eq. (1.36), g = g0 / (1 + h/R_E)^2 =
g0 R_E^2 / r^2, with the chapter's g0 = 9.81 m/s^2 and R_E = 6378 km (Examples
13.2-13.3): the inverse-square field of mu = g0 R_E^2. It is 0.115 % larger than
:data:`MU_EARTH`, which makes circular speed 0.058 % (4.5 m/s at 300 km) higher. A
flown vehicle is in the orbit this field gives it, so every verdict on a flight
(:class:`rocketlib.AscentResult`, :func:`rocketlib.fly_to_orbit`) uses this value;
:func:`rocketlib.gravity` is this field, ``MU_MODEL / (R_E + h)^2``.
"""

MIN_PERIGEE_ALTITUDE = 150e3
"""The lowest perigee the course calls an orbit, 150 km [m]: our choice, not the chapter's.

A usual rule of thumb: an orbit whose perigee dips lower is dragged down within a few
revolutions. In the chapter's exponential atmosphere (Example 13.3, Eq. h) the air there
is e^-20, two parts in a billion, of its sea-level density.
"""

OMEGA_EARTH = 7.292115e-5
"""Rotation rate of the earth relative to the stars (one sidereal day) [rad/s].

The WGS 84 defining value, 7.292115e-5 rad/s (NIMA TR8350.2, *Department of
Defense World Geodetic System 1984*, Table 3.1).
"""


def circular_orbit_speed(altitude, *, mu=MU_EARTH):
    """Speed of a circular orbit of the earth at a given altitude.

    ``v_c = sqrt(mu / (R_E + h))`` with the chapter's R_E = 6378 km.

    Parameters
    ----------
    altitude : float
        Orbit altitude h above the surface, >= 0 [m].
    mu : float, optional
        Gravitational parameter [m^3/s^2], > 0: :data:`MU_EARTH` (the default, as
        Problem 13.2's budget has it) or :data:`MU_MODEL` (the field a flown vehicle
        is in).

    Returns
    -------
    float
        The inertial speed of the circular orbit [m/s].

    Examples
    --------
    At the earth's surface (Section 13.5: 7.905 km/s):

    >>> round(circular_orbit_speed(0.0))
    7905

    In the model's own field, 4.5 m/s faster at 300 km:

    >>> round(circular_orbit_speed(300e3, mu=MU_MODEL) - circular_orbit_speed(300e3), 1)
    4.5
    """
    h = require_nonnegative("altitude", altitude)
    mu = require_positive("mu", mu)
    return math.sqrt(mu / (R_EARTH + h))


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


@dataclass(frozen=True)
class OsculatingOrbit:
    """The Kepler orbit through a state of position and velocity, and where on it the state is.

    Attributes
    ----------
    semi_major_axis : float
        a [m]; negative for a hyperbola, ``inf`` for a parabola.
    eccentricity : float
        e [-], >= 0 (0 circular, < 1 an ellipse).
    perigee_altitude : float
        r_p - R_E [m], the lowest point of the orbit (below zero: it meets the ground).
    apogee_altitude : float
        r_a - R_E [m], the highest point; ``inf`` for an orbit that escapes.
    true_anomaly_deg : float
        The state's angle from perigee, in (-180, 180] [deg]: positive while climbing.
    mu : float
        The gravitational parameter of the field [m^3/s^2].
    """

    semi_major_axis: float
    eccentricity: float
    perigee_altitude: float
    apogee_altitude: float
    true_anomaly_deg: float
    mu: float

    @property
    def bound(self) -> bool:
        """True for an ellipse (negative energy, a > 0): the vehicle comes round again."""
        return 0 < self.semi_major_axis < math.inf

    @property
    def semi_latus_rectum(self) -> float:
        """p = a (1 - e^2) = h^2 / mu [m], for every kind of conic."""
        return (R_EARTH + self.perigee_altitude) * (1 + self.eccentricity)

    @property
    def apogee_speed(self) -> float:
        """Speed at apogee, h / r_a [m/s]; nan for an orbit without one."""
        if not self.bound:
            return math.nan
        return math.sqrt(self.mu * self.semi_latus_rectum) / (R_EARTH + self.apogee_altitude)

    @property
    def period(self) -> float:
        """2 pi sqrt(a^3 / mu) [s]; inf for an orbit that escapes."""
        if not self.bound:
            return math.inf
        return 2 * math.pi * math.sqrt(self.semi_major_axis**3 / self.mu)

    @property
    def time_to_apogee(self) -> float:
        """Time from the state to the next apogee, by Kepler's equation [s]; inf if unbound."""
        if not self.bound:
            return math.inf
        e, nu = self.eccentricity, math.radians(self.true_anomaly_deg)
        ecc_anomaly = 2 * math.atan2(math.sqrt(1 - e) * math.sin(nu / 2),
                                     math.sqrt(1 + e) * math.cos(nu / 2))
        mean_anomaly = ecc_anomaly - e * math.sin(ecc_anomaly)  # in (-pi, pi]
        return (math.pi - mean_anomaly) / (2 * math.pi) * self.period


def osculating_orbit(altitude, *, speed, flight_path_angle_deg, mu):
    """The orbit a vehicle is on, from its altitude, inertial speed and flight-path angle.

    With ``k = r v^2 / mu`` (r = R_E + h), the orbit's elements follow from the
    polar equation of a conic: ``e cos(nu) = k cos^2(gamma) - 1``, ``e sin(nu) =
    k cos(gamma) sin(gamma)``, the semi-latus rectum ``p = r k cos^2(gamma)`` and, from
    the energy, ``a = r / (2 - k)``; then ``r_p = p / (1 + e)`` and ``r_a = p / (1 - e)``.
    The speed and angle must be those in a non-rotating frame (``burnout_inertial_*``
    of :class:`rocketlib.AscentResult`); the field is the inverse-square one of ``mu``.

    Parameters
    ----------
    altitude : float
        h above the surface, >= 0 [m].
    speed : float
        Inertial speed, > 0 [m/s].
    flight_path_angle_deg : float
        Inertial flight-path angle above the local horizontal, in [-180, 180] [deg] (beyond
        +-90 deg the vehicle moves the other way round the earth, on an orbit of the same
        shape).
    mu : float
        Gravitational parameter [m^3/s^2], > 0: :data:`MU_MODEL` for a vehicle flown by
        this library's equations.

    Returns
    -------
    OsculatingOrbit
        Its semi-major axis, eccentricity, perigee and apogee altitudes, and the state's
        true anomaly.

    Examples
    --------
    Level at 300 km with the circular speed there: a circle, perigee = apogee = 300 km.

    >>> v = circular_orbit_speed(300e3, mu=MU_MODEL)
    >>> o = osculating_orbit(300e3, speed=v, flight_path_angle_deg=0.0, mu=MU_MODEL)
    >>> round(o.eccentricity, 12), round(o.perigee_altitude), round(o.apogee_altitude)
    (0.0, 300000, 300000)

    Level there with sqrt(1.5) times that speed, k = 1.5: e = k - 1 = 0.5, the state is the
    perigee and the apogee radius is (1 + e) / (1 - e) = 3 times r, 3 x 6678 - 6378 km:

    >>> o = osculating_orbit(300e3, speed=1.5**0.5 * v, flight_path_angle_deg=0.0, mu=MU_MODEL)
    >>> round(o.eccentricity, 12), round(o.perigee_altitude / 1e3), round(o.apogee_altitude / 1e3)
    (0.5, 300, 13656)
    """
    h = require_nonnegative("altitude", altitude)
    v = require_positive("speed", speed)
    gamma_deg = require_real("flight_path_angle_deg", flight_path_angle_deg)
    if not -180 <= gamma_deg <= 180:
        raise ValueError(f"flight_path_angle_deg must be in [-180, 180], got {gamma_deg}")
    mu = require_positive("mu", mu)
    r, gamma = R_EARTH + h, math.radians(gamma_deg)
    k = r * v * v / mu
    cos_g, sin_g = abs(math.cos(gamma)), math.sin(gamma)  # |cos|: either way round the earth
    e_cos, e_sin = k * cos_g * cos_g - 1, k * cos_g * sin_g
    e = math.hypot(e_cos, e_sin)
    r_p = r * k * cos_g * cos_g / (1 + e)  # p / (1 + e)
    a = math.inf if k == 2 else r / (2 - k)
    r_a = 2 * a - r_p if k < 2 else math.inf
    return OsculatingOrbit(semi_major_axis=a, eccentricity=e, perigee_altitude=r_p - R_EARTH,
                           apogee_altitude=r_a - R_EARTH,
                           true_anomaly_deg=math.degrees(math.atan2(e_sin, e_cos)), mu=mu)


def hohmann_completion(altitude, *, speed, orbit_altitude, mu):
    """Delta-v still needed by a level vehicle to reach a higher circular orbit, Hohmann's way.

    A vehicle moving horizontally at radius r with inertial speed v is put on the ellipse
    whose perigee is r and whose apogee is the orbit's radius r_t (a burn to the perigee
    speed ``v_1 = sqrt(2 mu r_t / (r (r + r_t)))``, negative when it is already faster),
    coasts half round to r_t and there burns up to circular speed (``sqrt(mu / r_t) -
    v_1 r / r_t``). Their sum is returned: what the vehicle lacks (> 0) or has to spare
    (< 0) to end in the circular orbit.

    Parameters
    ----------
    altitude : float
        h of the level vehicle, >= 0 [m].
    speed : float
        Its inertial speed, > 0 [m/s].
    orbit_altitude : float
        Altitude of the target circular orbit, >= ``altitude`` [m].
    mu : float
        Gravitational parameter [m^3/s^2], > 0.

    Returns
    -------
    float
        (v_1 - v) + (sqrt(mu / r_t) - v_1 r / r_t) [m/s].

    Examples
    --------
    Circular at 200 km, to 300 km: the two burns of a Hohmann transfer, 29.3 and 29.2 m/s:

    >>> v = circular_orbit_speed(200e3, mu=MU_MODEL)
    >>> round(hohmann_completion(200e3, speed=v, orbit_altitude=300e3, mu=MU_MODEL), 1)
    58.5
    """
    h = require_nonnegative("altitude", altitude)
    v = require_positive("speed", speed)
    h_t = require_real("orbit_altitude", orbit_altitude)
    if h_t < h:
        raise ValueError(f"orbit_altitude must be >= altitude = {h}, got {h_t}")
    mu = require_positive("mu", mu)
    r, r_t = R_EARTH + h, R_EARTH + h_t
    v_1 = math.sqrt(2 * mu * r_t / (r * (r + r_t)))
    return (v_1 - v) + (math.sqrt(mu / r_t) - v_1 * r / r_t)
