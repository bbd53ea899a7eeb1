"""An independent reference for the gravity turn: Newton's law in Cartesian coordinates.

rocketlib integrates the path equations (13.6)-(13.8) in (v, gamma, x, h). Here the
same physics is written from scratch as plain vectors in a non-rotating frame with
the earth's centre at the origin: thrust and drag along the velocity, gravity
g0 (R_E/r)^2 toward the centre. The flight-path angle, downrange distance and
losses are recovered from the vectors. Agreement of the two checks the path
equations themselves, not just the integrator. Integrated at rtol 1e-12.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

G0, R_E, RHO0, H0 = 9.81, 6378e3, 1.225, 7.5e3
RTOL, ATOL = 1e-12, 1e-9


def reference_gravity_turn(m0, thrust, isp, mass_ratio, diameter, drag_coefficient=0.5,
                           pitchover_altitude=130.0, pitchover_angle_deg=89.85):
    """Burnout state and losses as a dict (SI, gamma in degrees), plus a q(t) sampler."""
    mdot = thrust / (isp * G0)
    t_bo = (m0 - m0 / mass_ratio) / mdot
    k_drag = 0.5 * RHO0 * math.pi * diameter**2 / 4 * drag_coefficient

    def rates(t, s):
        px, py, ux, uy = s[:4]
        r = math.hypot(px, py)
        speed = math.hypot(ux, uy)
        m = m0 - mdot * t
        if speed == 0.0:  # at rest on the pad: the thrust points up
            ex, ey = px / r, py / r
        else:
            ex, ey = ux / speed, uy / speed
        drag = k_drag * math.exp(-(r - R_E) / H0) * speed**2
        g = G0 * (R_E / r) ** 2
        a_along = (thrust - drag) / m
        sin_gamma = (ex * px + ey * py) / r  # velocity direction . local vertical
        return [ux, uy, a_along * ex - g * px / r, a_along * ey - g * py / r,
                drag / m, g * sin_gamma]

    def altitude(t, s):
        return math.hypot(s[0], s[1]) - R_E - pitchover_altitude

    altitude.terminal, altitude.direction = True, 1
    tol = dict(method="DOP853", rtol=RTOL, atol=ATOL)
    up = solve_ivp(rates, (0, t_bo), [0.0, R_E, 0.0, 0.0, 0.0, 0.0], events=altitude,
                   dense_output=True, **tol)
    s = up.y[:, -1]
    # Pitchover: turn the (radial) velocity to gamma_0 from the local horizontal,
    # toward +x (downrange).
    r = math.hypot(s[0], s[1])
    rad_x, rad_y = s[0] / r, s[1] / r
    hor_x, hor_y = rad_y, -rad_x
    speed = math.hypot(s[2], s[3])
    g0r = math.radians(pitchover_angle_deg)
    s[2] = speed * (math.cos(g0r) * hor_x + math.sin(g0r) * rad_x)
    s[3] = speed * (math.cos(g0r) * hor_y + math.sin(g0r) * rad_y)
    turn = solve_ivp(rates, (up.t[-1], t_bo), s, dense_output=True, **tol)
    px, py, ux, uy, drag_loss, grav_loss = turn.y[:, -1]
    r = math.hypot(px, py)
    speed = math.hypot(ux, uy)
    gamma = math.degrees(math.asin((ux * px + uy * py) / (r * speed)))

    def q(t):
        """Dynamic pressure [Pa] at time t (array)."""
        t = np.atleast_1d(t)
        out = np.empty_like(t)
        for i, ti in enumerate(t):
            sol = up.sol if ti <= up.t[-1] else turn.sol
            px_, py_, ux_, uy_ = sol(ti)[:4]
            h_ = math.hypot(px_, py_) - R_E
            out[i] = 0.5 * RHO0 * math.exp(-h_ / H0) * (ux_**2 + uy_**2)
        return out

    return {
        "burnout_time": t_bo,
        "burnout_speed": speed,
        "burnout_gamma_deg": gamma,
        "burnout_altitude": r - R_E,
        "burnout_downrange": R_E * math.atan2(px, py),
        "drag_loss": drag_loss,
        "gravity_loss": grav_loss,
        "pitchover_time": up.t[-1],
        "q": q,
    }
