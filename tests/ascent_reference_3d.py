"""A three-dimensional reference for a staged gravity turn over the spinning, spherical earth.

rocketlib flies a due-east launch in one plane, the great circle heading east from the site,
with the earth turning at omega_E cos(latitude) about that plane's normal; the rest of the
spin is left out. Here nothing is left out: Newton's law in an inertial Cartesian frame (the
earth's centre at the origin, its axis along z), central gravity g0 (R_E / r)^2, the air
turning with the earth (omega x p), drag against and thrust along the velocity relative to
the air. The launch site is at the given latitude on the meridian x-z at t = 0.

The rise to the pitchover altitude is held on a line fixed in the earth, integrated as that
one-dimensional motion (the line takes up every sideways pull), along one of two verticals:

* ``"radius"``: the site's radius, as rocketlib's model has it;
* ``"plumb"``: the plumb line, along gravity plus the centrifugal pull at the site, which
  leans from the radius toward the pole by omega^2 R_E cos(phi) sin(phi) / g.

At pitchover the velocity relative to the earth is tilted to gamma_0 from that vertical
toward the local east. From there the flight is free, unless ``hold_azimuth``: then the part
of the thrust and drag acceleration across the launch plane (the plane of the earth's centre,
the site and the east at pitchover) is taken away, as a vehicle steered to stay in it would
do, and the path keeps to the plane. Integrated at rtol 1e-12.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

G0, R_E, RHO0, H0 = 9.81, 6378e3, 1.225, 7.5e3
OMEGA_E = 7.292115e-5
TOL = dict(method="DOP853", rtol=1e-12, atol=1e-9)


def reference_ascent_3d(stages, payload_mass, diameter, pitchover_angle_deg, latitude_deg,
                        drag_coefficient=0.5, pitchover_altitude=130.0, vertical="radius",
                        hold_azimuth=False):
    """The state at the last burnout, as a dict (SI, angles in degrees).

    ``stages`` are (propellant_mass, empty_mass, isp, thrust) tuples, fired one after the
    other without coasts. The dict holds the altitude, the inertial speed and flight-path
    angle, the inclination of the orbit's plane to the equator, and the distance of the
    vehicle from the launch plane.
    """
    k_drag = 0.5 * RHO0 * math.pi * diameter**2 / 4 * drag_coefficient
    phi = math.radians(latitude_deg)
    spin = np.array([0.0, 0.0, OMEGA_E])
    pieces, t = [], 0.0
    m = payload_mass + sum(mp + me for mp, me, _, _ in stages)
    for mp, me, isp, thrust in stages:
        mdot = thrust / (isp * G0)
        pieces.append((t, t + mp / mdot, m, thrust, mdot))
        t += mp / mdot
        m -= mp + me

    def mass_thrust(t):
        for t0, t1, m0, thrust, mdot in pieces:
            if t <= t1:
                return m0 - mdot * (t - t0), thrust
        raise AssertionError(t)

    # The site and its local frame at t = 0 (east, and up along the radius).
    up = np.array([math.cos(phi), 0.0, math.sin(phi)])
    east = np.array([0.0, 1.0, 0.0])
    site = R_E * up

    def gravity(p):
        return -G0 * (R_E / np.linalg.norm(p)) ** 2 * p / np.linalg.norm(p)

    def centrifugal(p):
        return -np.cross(spin, np.cross(spin, p))

    if vertical == "radius":
        line = up
    elif vertical == "plumb":
        line = -(gravity(site) + centrifugal(site))
        line /= np.linalg.norm(line)
    else:
        raise ValueError(vertical)

    # The rise along the line, in the earth's frame: s along it, ds/dt = v,
    # dv/dt = T/m - D/m + (gravity + centrifugal) . line (no Coriolis along the motion).
    def rise(t, y):
        s, v = y
        p = site + s * line
        m, thrust = mass_thrust(t)
        drag = k_drag * math.exp(-(np.linalg.norm(p) - R_E) / H0) * v * v
        return [v, thrust / m - drag / m + (gravity(p) + centrifugal(p)) @ line]

    def reach(t, y):
        return np.linalg.norm(site + y[0] * line) - R_E - pitchover_altitude

    reach.terminal, reach.direction = True, 1
    sol = solve_ivp(rise, (0.0, pieces[0][1]), [0.0, 0.0], events=reach, **TOL)
    t_p = sol.t[-1]
    s, v = sol.y[:, -1]
    # into the inertial frame: the earth has turned by omega t_p about z
    turn = OMEGA_E * t_p
    rot = np.array([[math.cos(turn), -math.sin(turn), 0.0],
                    [math.sin(turn), math.cos(turn), 0.0], [0.0, 0.0, 1.0]])
    p = rot @ (site + s * line)
    line_i, east_i = rot @ line, rot @ east
    g0r = math.radians(pitchover_angle_deg)
    u = v * (math.cos(g0r) * east_i + math.sin(g0r) * line_i) + np.cross(spin, p)
    normal = np.cross(p, east_i)
    normal /= np.linalg.norm(normal)  # of the launch plane (centre, site, east)

    def rates(t, y):
        p, u = y[:3], y[3:]
        r = np.linalg.norm(p)
        w = u - np.cross(spin, p)  # relative to the air
        speed = np.linalg.norm(w)
        m, thrust = mass_thrust(t)
        drag = k_drag * math.exp(-(r - R_E) / H0) * speed**2
        a = (thrust - drag) / m * w / speed
        if hold_azimuth:
            a = a - (a @ normal) * normal
        return np.concatenate([u, a + gravity(p)])

    y, t = np.concatenate([p, u]), t_p
    for _, t_end, _, _, _ in pieces:
        y, t = solve_ivp(rates, (t, t_end), y, **TOL).y[:, -1], t_end
    p, u = y[:3], y[3:]
    r, speed = np.linalg.norm(p), np.linalg.norm(u)
    h = np.cross(p, u)
    return {
        "burnout_altitude": r - R_E,
        "inertial_speed": speed,
        "inertial_gamma_deg": math.degrees(math.asin(p @ u / (r * speed))),
        "inclination_deg": math.degrees(math.acos(h[2] / np.linalg.norm(h))),
        "out_of_plane": p @ normal,
    }
