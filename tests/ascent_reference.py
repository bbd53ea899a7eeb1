"""An independent reference for a staged ascent: Newton's law in inertial Cartesian coordinates.

rocketlib flies the stages in path coordinates (v, gamma, x, h), relative to the earth, with
the rotating-frame terms added when the earth turns. Here the same flight is written from
scratch as plane vectors in a non-rotating frame, the earth's centre at the origin. The earth
(and its air) turns at Omega = omega_E cos(latitude) about the normal of the plane, so the
air at p moves with Omega x p; the vehicle's velocity relative to the air sets the drag
(against it) and the thrust direction (along it). Staging: constant thrust and mass flow per
stage, the empty mass dropped at burnout, thrust off during a coast.

The vertical rise to the pitchover altitude is the one place where the model is a constraint
(the vehicle held on its launch site's radius, turning with the earth), so it is integrated
as that one-dimensional motion: dv/dt = T/m - D/m - g + Omega^2 r. At pitchover the velocity
relative to the earth is tilted to gamma_0 toward the east and converted to inertial.
Integrated at rtol 1e-12.

A mission to a circular orbit (``cutoff_apogee_altitude``): the engines are shut down by a
terminal event when the apogee of the orbit the vehicle is on, written out from its energy
and angular momentum in the field mu = g0 R_E^2, reaches the altitude given.
:func:`coast_to_apogee` then integrates the unpowered two-body motion up to that apogee.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

G0, R_E, RHO0, H0 = 9.81, 6378e3, 1.225, 7.5e3
MU = G0 * R_E**2  # the field g = g0 (R_E / r)^2 integrated below
OMEGA_E = 7.292115e-5
TOL = dict(method="DOP853", rtol=1e-12, atol=1e-9)


def apogee_radius(p, u):
    """r_a = a (1 + e) of the plane state (p, u), from its energy and angular momentum."""
    r = math.hypot(p[0], p[1])
    energy = (u[0] ** 2 + u[1] ** 2) / 2 - MU / r
    if energy >= 0:
        return math.inf
    momentum = p[0] * u[1] - p[1] * u[0]
    a = -MU / (2 * energy)
    return a * (1 + math.sqrt(max(0.0, 1 + 2 * energy * momentum**2 / MU**2)))


def reference_ascent(stages, payload_mass, diameter, drag_coefficient=0.5,
                     pitchover_altitude=130.0, pitchover_angle_deg=89.85, coast_times=None,
                     launch_latitude_deg=None, cutoff_apogee_altitude=None):
    """Per-stage burnout states as a list of dicts (SI, angles in degrees).

    ``stages`` are (propellant_mass, empty_mass, isp, thrust) tuples. Each dict holds the
    earth-relative speed, flight-path angle, altitude, downrange distance (along the ground,
    from the launch site), the drag and gravity losses since the previous burnout, the
    inertial speed and flight-path angle, the mass, and the inertial position and velocity.
    With ``cutoff_apogee_altitude`` the last dict is the cutoff (``"cut"`` True, ``"stage"``
    the index of the stage cut off) if the apogee reached that altitude before the last
    burnout.
    """
    omega = 0.0 if launch_latitude_deg is None else OMEGA_E * math.cos(
        math.radians(launch_latitude_deg))
    k_drag = 0.5 * RHO0 * math.pi * diameter**2 / 4 * drag_coefficient
    coasts = list(coast_times) if coast_times is not None else [0.0] * (len(stages) - 1)
    # The flight as pieces (t_start, t_end, mass at t_start, thrust, mdot).
    pieces, burnouts, t = [], [], 0.0
    m = payload_mass + sum(mp + me for mp, me, _, _ in stages)
    for i, (mp, me, isp, thrust) in enumerate(stages):
        if i and coasts[i - 1] > 0:
            pieces.append((t, t + coasts[i - 1], m, 0.0, 0.0))
            t += coasts[i - 1]
        mdot = thrust / (isp * G0)
        pieces.append((t, t + mp / mdot, m, thrust, mdot))
        t += mp / mdot
        burnouts.append(t)
        m -= mp + me

    def mass_thrust(t):
        for t0, t1, m0, thrust, mdot in pieces:
            if t <= t1:
                return m0 - mdot * (t - t0), thrust
        raise AssertionError(t)

    # The vertical rise, as motion along the rotating radius: (r, v, drag loss, gravity loss).
    def up_rates(t, s):
        r, v = s[0], s[1]
        m, thrust = mass_thrust(t)
        drag = k_drag * math.exp(-(r - R_E) / H0) * v * v
        g = G0 * (R_E / r) ** 2
        return [v, thrust / m - drag / m - g + omega**2 * r, drag / m, g]

    def reach(t, s):
        return s[0] - R_E - pitchover_altitude

    reach.terminal, reach.direction = True, 1
    # (The pitchover altitude is reached during stage 1 for the vehicles tested.)
    up = solve_ivp(up_rates, (0.0, pieces[0][1]), [R_E, 0.0, 0.0, 0.0], events=reach, **TOL)
    t_p = up.t[-1]
    r, v, drag_loss, grav_loss = up.y[:, -1]
    beta = omega * t_p  # the site's (and the vehicle's) angle from the initial radius
    up_dir = np.array([math.sin(beta), math.cos(beta)])
    east = np.array([math.cos(beta), -math.sin(beta)])
    g0r = math.radians(pitchover_angle_deg)
    v_rel = v * (math.cos(g0r) * east + math.sin(g0r) * up_dir)
    p = r * up_dir
    u = v_rel + omega * r * east  # + Omega x p: the air's (and ground's) motion there

    def rates(t, s):
        px, py, ux, uy = s[:4]
        r = math.hypot(px, py)
        wx, wy = ux - omega * py, uy + omega * px  # relative to the air: u - Omega x p
        speed = math.hypot(wx, wy)
        ex, ey = wx / speed, wy / speed
        m, thrust = mass_thrust(t)
        drag = k_drag * math.exp(-(r - R_E) / H0) * speed**2
        g = G0 * (R_E / r) ** 2
        a = (thrust - drag) / m
        sin_gamma = (ex * px + ey * py) / r
        return [ux, uy, a * ex - g * px / r, a * ey - g * py / r, drag / m, g * sin_gamma]

    def apogee_reached(t, s):
        return apogee_radius(s[:2], s[2:4]) - (R_E + cutoff_apogee_altitude)

    apogee_reached.terminal, apogee_reached.direction = True, 1
    s = [p[0], p[1], u[0], u[1], drag_loss, grav_loss]
    t, out, last = t_p, [], (0.0, 0.0)
    ends = sorted({piece[1] for piece in pieces})
    for t_end in ends:
        # Piece by piece: thrust and mass flow jump at each end.
        burning = any(p[1] == t_end and p[3] > 0 for p in pieces)
        cut = cutoff_apogee_altitude is not None and burning
        sol = solve_ivp(rates, (t, t_end), s, events=apogee_reached if cut else None, **TOL)
        cut = cut and sol.status == 1
        t, s = (sol.t_events[0][0], sol.y_events[0][0]) if cut else (t_end, sol.y[:, -1])
        if cut or t_end in burnouts:
            px, py, ux, uy, dl, gl = s
            r = math.hypot(px, py)
            wx, wy = ux - omega * py, uy + omega * px
            speed = math.hypot(wx, wy)
            inertial = math.hypot(ux, uy)
            beta = math.atan2(px, py)
            out.append({
                "burnout_time": t,
                "burnout_speed": speed,
                "burnout_gamma_deg": math.degrees(math.asin((wx * px + wy * py) / (r * speed))),
                "burnout_altitude": r - R_E,
                "burnout_downrange": R_E * (beta - omega * t),
                "drag_loss": dl - last[0],
                "gravity_loss": gl - last[1],
                "inertial_speed": inertial,
                "inertial_gamma_deg": math.degrees(math.asin((ux * px + uy * py) / (r * inertial))),
                "mass": mass_thrust(t)[0],
                "stage": len(out),
                "position": (px, py),
                "velocity": (ux, uy),
                "cut": cut,
            })
            last = (dl, gl)
            if cut:
                break
    return out


def coast_to_apogee(position, velocity):
    """(time [s], apogee altitude [m], speed there [m/s]) of the two-body coast from a state
    at or after perigee."""

    def rates(t, s):
        r = math.hypot(s[0], s[1])
        return [s[2], s[3], -MU * s[0] / r**3, -MU * s[1] / r**3]

    def radial(t, s):
        return s[0] * s[2] + s[1] * s[3]

    radial.terminal, radial.direction = True, -1
    # From a level start (a perigee: the radial speed zero to rounding, of either sign) the
    # first fall of r . v through zero is the apogee.
    sol = solve_ivp(rates, (0.0, 4e4), [*position, *velocity], events=radial, **TOL)
    s = sol.y_events[0][0]
    return sol.t_events[0][0], math.hypot(s[0], s[1]) - R_E, math.hypot(s[2], s[3])


def level_pitchover(fly, high=89.95, step=0.05, low=70.0):
    """The pitchover angle at which ``fly(gamma0)`` (the last state's dict) ends level in space.

    Steps down from ``high`` by steps that double, to the first angle that ends below level,
    then a root search between it and the angle before.
    """
    from scipy.optimize import brentq

    def gamma(g0):
        return fly(g0)[-1]["inertial_gamma_deg"]

    upper = high
    while gamma(upper) <= 0:
        upper += (90 - upper) / 2
    lower = upper - step
    while gamma(lower) > 0:
        upper, lower, step = lower, lower - 2 * step, 2 * step
        assert lower > low, "no level end found"
    return brentq(gamma, lower, upper, xtol=1e-12, rtol=1e-14)


def reference_mission(stages, payload_mass, diameter, orbit_altitude, launch_latitude_deg,
                      **flight):
    """A mission to a circular orbit, worked out independently of rocketlib.

    The engines are cut off when the apogee reaches ``orbit_altitude`` (or the last stage
    burns out short of it), the pitchover aimed for a level cutoff; the coast to apogee is
    integrated; the propellant kept gives c ln(m_cut / m_dry) for the stage cut off and
    c ln n for each stage after it; the burn at apogee needs v_c - v_apogee.
    A vehicle that burns out short is completed by a Hohmann ellipse, written out here.
    Returns a dict (SI, degrees).
    """
    def fly(g0):
        return reference_ascent(stages, payload_mass, diameter, pitchover_angle_deg=g0,
                                launch_latitude_deg=launch_latitude_deg,
                                cutoff_apogee_altitude=orbit_altitude, **flight)

    gamma0 = level_pitchover(fly)
    states = fly(gamma0)
    end = states[-1]
    r_t = R_E + orbit_altitude
    v_t = math.sqrt(MU / r_t)
    kept = 0.0
    if end["cut"]:
        coast, apogee, v_apogee = coast_to_apogee(end["position"], end["velocity"])
        needed = v_t - v_apogee
        # the rest of the stage cut off, then every stage not yet lit, burned at apogee
        k = end["stage"]
        m = end["mass"]
        m_dry = payload_mass + stages[k][1] + sum(mp + me for mp, me, _, _ in stages[k + 1:])
        reserve_dv = stages[k][2] * G0 * math.log(m / m_dry)
        kept = m - m_dry + sum(mp for mp, _, _, _ in stages[k + 1:])
        m = m_dry - stages[k][1]
        for mp, me, isp, _ in stages[k + 1:]:
            reserve_dv += isp * G0 * math.log(m / (m - mp))
            m -= mp + me
    else:
        r = R_E + end["burnout_altitude"]
        v_1 = math.sqrt(2 * MU * r_t / (r * (r + r_t)))  # perigee speed of the r x r_t ellipse
        coast, apogee = math.pi * math.sqrt(((r + r_t) / 2) ** 3 / MU), orbit_altitude
        needed = (v_1 - end["inertial_speed"]) + (v_t - v_1 * r / r_t)
        reserve_dv = 0.0
    return {"pitchover_angle_deg": gamma0, "states": states, "cut": end["cut"],
            "reserve_mass": kept, "cutoff_stage": end["stage"] + 1,
            "coast_time": coast, "apogee_altitude": apogee, "needed": needed,
            "reserve_delta_v": reserve_dv, "margin": reserve_dv - needed,
            "drag_loss": sum(s["drag_loss"] for s in states),
            "gravity_loss": sum(s["gravity_loss"] for s in states)}
