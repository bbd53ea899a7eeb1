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
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

G0, R_E, RHO0, H0 = 9.81, 6378e3, 1.225, 7.5e3
OMEGA_E = 7.292115e-5
TOL = dict(method="DOP853", rtol=1e-12, atol=1e-9)


def reference_ascent(stages, payload_mass, diameter, drag_coefficient=0.5,
                     pitchover_altitude=130.0, pitchover_angle_deg=89.85, coast_times=None,
                     launch_latitude_deg=None):
    """Per-stage burnout states as a list of dicts (SI, angles in degrees).

    ``stages`` are (propellant_mass, empty_mass, isp, thrust) tuples. Each dict holds the
    earth-relative speed, flight-path angle, altitude, downrange distance (along the ground,
    from the launch site), the drag and gravity losses since the previous burnout, and the
    inertial speed and flight-path angle.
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

    s = [p[0], p[1], u[0], u[1], drag_loss, grav_loss]
    t, out, last = t_p, [], (0.0, 0.0)
    ends = sorted({piece[1] for piece in pieces})
    for t_end in ends:
        # Piece by piece: thrust and mass flow jump at each end.
        sol = solve_ivp(rates, (t, t_end), s, **TOL)
        t, s = t_end, sol.y[:, -1]
        if t_end in burnouts:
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
            })
            last = (dl, gl)
    return out
