"""Equations of motion of a launch vehicle (13.2) and the gravity turn (Example 13.3).

Along the path the vehicle feels its thrust T (along the velocity), the drag D
(against it) and its weight mg. Resolving Newton's second law along and across
the path over a non-rotating spherical earth gives

* Eq. (13.6)  dv/dt = T/m - D/m - g sin(gamma)
* Eq. (13.7)  v dgamma/dt = -(g - v^2/(R_E + h)) cos(gamma)
* Eq. (13.8)  dx/dt = R_E/(R_E + h) v cos(gamma),  dh/dt = v sin(gamma)

with g = g0 / (1 + h/R_E)^2 (Eq. 1.36), the drag D = q A C_D of Eq. (13.1), the
dynamic pressure q = rho v^2 / 2 of the exponential atmosphere, and the mass
m = m0 - mdot t of Eq. (13.11). The losses of Eq. (13.27), the drag loss
integral of D/m and the gravity loss integral of g sin(gamma), are integrated
alongside.

A gravity turn starts vertical: gamma is held at 90 deg until the vehicle clears
the pitchover altitude h_p, where it is set to the slightly smaller gamma_0;
from then on gravity alone bends the path over.

Two integrators are offered. ``"adaptive"`` is the converged solution: scipy's
DOP853 with tight tolerances, the pitchover switch found as an event (not stepped
over), and the maximum dynamic pressure located on the continuous solution.
``"rkf45"`` is the chapter's own Runge-Kutta-Fehlberg routine
(:func:`rocketlib.rkf45`) with the maximum dynamic pressure taken at its output
points, as the chapter's program did; it reproduces the printed table of
Example 13.3. The two differ in the third or fourth digit, chiefly because the
chapter's error control, one bound set by the largest state (the downrange
distance in metres), lets the flight-path angle (in radians) drift early in the
turn, when the trajectory is most sensitive to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from rocketlib._validation import (
    InfeasibleDesignError,
    frozen_array,
    require_greater,
    require_in_interval,
    require_positive,
    require_real,
)
from rocketlib.atmosphere import density, mach_number
from rocketlib.constants import ATM, G0, R_EARTH, RHO0, SCALE_HEIGHT
from rocketlib.integrators import rkf45

_DEG = math.pi / 180
_N_SAMPLES = 400
_RTOL = 1e-9
# Absolute tolerances of (v [m/s], gamma [rad], x [m], h [m], drag loss, gravity loss [m/s]).
_ATOL = (1e-6, 1e-9, 1e-3, 1e-3, 1e-6, 1e-6)


def _g(h):
    """g0 / (1 + h/R_E)^2 for a float or an array h [m], unchecked: the rates' fast path."""
    return G0 / (1 + h / R_EARTH) ** 2


def gravity(altitude):
    """Gravitational acceleration at altitude, Eq. (1.36) as used in Example 13.3.

    Parameters
    ----------
    altitude : float or array_like
        Altitude h above the surface [m].

    Returns
    -------
    float or numpy.ndarray
        g = g0 / (1 + h/R_E)^2 [m/s^2].
    """
    h = np.asarray(altitude, dtype=float)
    if not np.all(np.isfinite(h)) or np.any(h <= -R_EARTH):
        raise ValueError(f"altitude must be finite and above the earth's centre, got {altitude}")
    g = _g(h)
    return float(g) if g.ndim == 0 else g


def dynamic_pressure(speed, altitude):
    """Dynamic pressure q = rho v^2 / 2 of Eq. (13.1), in the exponential atmosphere.

    Parameters
    ----------
    speed : float or array_like
        Speed v [m/s].
    altitude : float or array_like
        Altitude h [m]; rho from :func:`rocketlib.density` (Example 13.3, Eq. h).

    Returns
    -------
    float or numpy.ndarray
        q [Pa].
    """
    q = 0.5 * density(altitude) * np.asarray(speed, dtype=float) ** 2
    return float(q) if np.ndim(q) == 0 else q


def flight_path_angle_rate(speed, gamma_deg, altitude):
    """Rate of change of the flight-path angle, Eq. (13.7) [deg/s].

    Parameters
    ----------
    speed : float
        Speed v [m/s], > 0.
    gamma_deg : float
        Flight-path angle gamma [deg], in [-90, 90].
    altitude : float
        Altitude h [m], >= 0; sets g through Eq. (1.36).

    Returns
    -------
    float
        dgamma/dt [deg/s]; negative while the vehicle is slower than the local
        circular speed, so gravity turns the path over.
    """
    v = require_positive("speed", speed)
    gamma_deg = require_real("gamma_deg", gamma_deg)
    if not -90 <= gamma_deg <= 90:
        raise ValueError(f"gamma_deg must be in [-90, 90], got {gamma_deg}")
    h = require_real("altitude", altitude)
    if h < 0:
        raise ValueError(f"altitude must be >= 0, got {h}")
    return -(_g(h) - v * v / (R_EARTH + h)) * math.cos(gamma_deg * _DEG) / v / _DEG


@dataclass(frozen=True)
class _Vehicle:
    """The constant data of one gravity-turn simulation (SI, gamma0 in rad)."""

    m0: float
    thrust: float
    mdot: float
    area: float
    drag_coefficient: float
    burn_time: float
    pitchover_altitude: float
    gamma0: float

    @property
    def drag_factor(self):
        """D / (rho0 exp(-h/h0) v^2) = rho0 A C_D / 2 [kg/m], Eqs. (13.1) and (h)."""
        return 0.5 * RHO0 * self.area * self.drag_coefficient

    def forces(self, t, v, h):
        """Return (thrust/m, drag/m, g) at time t, speed v and altitude h (while burning)."""
        m = self.m0 - self.mdot * t
        drag = self.drag_factor * math.exp(-h / SCALE_HEIGHT) * v * v
        return self.thrust / m, drag / m, _g(h)

    def vertical_rates(self, t, y):
        """Rates of (v, h, drag loss, gravity loss) while gamma is held at 90 deg."""
        v, h = y[0], y[1]
        a_thrust, a_drag, g = self.forces(t, v, h)
        return [a_thrust - a_drag - g, v, a_drag, g]

    def turn_rates(self, t, y):
        """Rates of (v, gamma, x, h, drag loss, gravity loss), Eqs. (13.6)-(13.8), (13.27)."""
        v, gamma, h = y[0], y[1], y[3]
        a_thrust, a_drag, g = self.forces(t, v, h)
        r = R_EARTH + h
        sin_g, cos_g = math.sin(gamma), math.cos(gamma)
        return [
            a_thrust - a_drag - g * sin_g,
            -(g - v * v / r) * cos_g / v,
            R_EARTH / r * v * cos_g,
            v * sin_g,
            a_drag,
            g * sin_g,
        ]

    @cached_property
    def coasting(self):
        """The same vehicle after burnout: no thrust, the burnout mass, from t = 0 on."""
        return replace(self, m0=self.m0 - self.mdot * self.burn_time, thrust=0.0, mdot=0.0)

    def chapter_rates(self, t, y):
        """The chapter program's single right-hand side, switching on h <= h_p.

        Its integrator evaluates stages past the end time on the last step, where
        the thrust is off (the chapter's program switches on t < t_bo too). Once
        the turn has begun (gamma has left gamma_0) the switch stays off, so a
        vehicle falling back below h_p keeps turning instead of flying straight
        up again, as the chapter's program would have it.
        """
        vehicle = self if t < self.burn_time else self.coasting
        v, h = y[0], y[3]
        if h <= self.pitchover_altitude and y[1] == self.gamma0:
            v_dot, h_dot, drag_dot, grav_dot = vehicle.vertical_rates(t, (v, h))
            return [v_dot, 0.0, 0.0, h_dot, drag_dot, grav_dot]
        return vehicle.turn_rates(t, y)

    def q_slope(self, t, v, gamma, h):
        """A quantity with the sign of dq/dt: q = rho v^2/2, rho = rho0 exp(-h/h0)."""
        a_thrust, a_drag, g = self.forces(t, v, h)
        sin_g = math.sin(gamma)
        return 2 * (a_thrust - a_drag - g * sin_g) - v * v * sin_g / SCALE_HEIGHT


@dataclass(frozen=True, eq=False)
class GravityTurnResult:
    """A simulated gravity-turn ascent (Example 13.3). SI units, angles in degrees.

    Like the other results, it is frozen with read-only arrays, and two results
    compare equal only when they are the same object.

    Attributes
    ----------
    t, speed, gamma_deg, downrange, altitude : numpy.ndarray
        Time [s], speed v [m/s], flight-path angle [deg], downrange distance x
        [m] and altitude h [m] along the ascent.
    dynamic_pressure : numpy.ndarray
        q = rho v^2 / 2 [Pa] at those points.
    mach : numpy.ndarray
        Mach number [-] at those points (standard-atmosphere speed of sound).
    burnout_time, burnout_speed, burnout_gamma_deg, burnout_altitude, burnout_downrange : float
        The state at burnout [s, m/s, deg, m, m] (at impact, if ``impacted``).
    drag_loss, gravity_loss : float
        The speed losses of Eq. (13.27) up to burnout (or impact) [m/s].
    max_q, max_q_time, max_q_speed, max_q_altitude, max_q_mach : float
        The maximum dynamic pressure [Pa] and the time [s], speed [m/s],
        altitude [m] and Mach number [-] at which it occurs.
    pitchover_time : float
        When the vehicle reached the pitchover altitude [s] (the burnout time
        if it never did).
    impacted : bool
        True when the vehicle fell back to the ground before burnout; the
        arrays then end at the impact, never below ground.
    impact_time : float or None
        The time of that impact [s], else None.
    integrator : str
        ``"adaptive"`` or ``"rkf45"``.
    """

    t: np.ndarray
    speed: np.ndarray
    gamma_deg: np.ndarray
    downrange: np.ndarray
    altitude: np.ndarray
    dynamic_pressure: np.ndarray
    mach: np.ndarray
    burnout_time: float
    burnout_speed: float
    burnout_gamma_deg: float
    burnout_altitude: float
    burnout_downrange: float
    drag_loss: float
    gravity_loss: float
    max_q: float
    max_q_time: float
    max_q_speed: float
    max_q_altitude: float
    max_q_mach: float
    pitchover_time: float
    impacted: bool
    impact_time: float | None
    integrator: str

    def __post_init__(self):
        for name in ("t", "speed", "gamma_deg", "downrange", "altitude", "dynamic_pressure",
                     "mach"):
            object.__setattr__(self, name, frozen_array(getattr(self, name)))

    def in_chapter_units(self):
        """The twelve quantities of the chapter's printed output, in its order and units.

        Returns
        -------
        dict
            Name -> value, with the unit in the name: burn time [s]; max q [atm],
            its time [min], speed [km/s], altitude [km] and Mach number; burnout
            speed [km/s], flight-path angle [deg], altitude and downrange [km],
            drag and gravity losses [km/s].
        """
        return {
            "burn time [s]": self.burnout_time,
            "max q [atm]": self.max_q / ATM,
            "time of max q [min]": self.max_q_time / 60,
            "speed at max q [km/s]": self.max_q_speed / 1e3,
            "altitude at max q [km]": self.max_q_altitude / 1e3,
            "Mach number at max q": self.max_q_mach,
            "burnout speed [km/s]": self.burnout_speed / 1e3,
            "burnout flight-path angle [deg]": self.burnout_gamma_deg,
            "burnout altitude [km]": self.burnout_altitude / 1e3,
            "burnout downrange [km]": self.burnout_downrange / 1e3,
            "drag loss [km/s]": self.drag_loss / 1e3,
            "gravity loss [km/s]": self.gravity_loss / 1e3,
        }

    def summary(self):
        """The ascent as text, in the units of the chapter's printed output (3 decimals)."""
        lines = [f"{name:<34}{value:>10.3f}" for name, value in self.in_chapter_units().items()]
        if self.impacted:
            lines[:0] = [f"Fell back to the ground at t = {self.impact_time:.1f} s;",
                         "the burnout values are those at impact."]
        return "\n".join(lines)


def _vehicle(m0, thrust, isp, mass_ratio, diameter, drag_coefficient, pitchover_altitude,
             pitchover_angle_deg):
    m0 = require_positive("m0", m0)
    thrust = require_positive("thrust", thrust)
    isp = require_positive("isp", isp)
    mass_ratio = require_greater("mass_ratio", mass_ratio, 1)
    diameter = require_positive("diameter", diameter)
    drag_coefficient = require_real("drag_coefficient", drag_coefficient)
    if drag_coefficient < 0:
        raise ValueError(f"drag_coefficient must be >= 0, got {drag_coefficient}")
    pitchover_altitude = require_positive("pitchover_altitude", pitchover_altitude)
    pitchover_angle_deg = require_in_interval(
        "pitchover_angle_deg", pitchover_angle_deg, 0, 90, closed_high=True
    )
    thrust_to_weight = thrust / (m0 * G0)
    if thrust_to_weight <= 1:
        raise ValueError(
            f"thrust must exceed the liftoff weight m0*g0 = {m0 * G0:.6g} N "
            f"(thrust-to-weight > 1), got {thrust} N (thrust-to-weight {thrust_to_weight:.4g})"
        )
    mdot = thrust / (isp * G0)
    return _Vehicle(
        m0=m0,
        thrust=thrust,
        mdot=mdot,
        area=math.pi * diameter**2 / 4,
        drag_coefficient=drag_coefficient,
        burn_time=(m0 - m0 / mass_ratio) / mdot,
        pitchover_altitude=pitchover_altitude,
        gamma0=pitchover_angle_deg * _DEG,
    )


def _result(t, v, gamma, x, h, drag_loss, grav_loss, q, max_q_point, t_pitch, impact, name):
    """Assemble a GravityTurnResult from sampled arrays (gamma in rad, q in Pa)."""
    tq, vq, hq = (float(value) for value in max_q_point)
    return GravityTurnResult(
        t=t,
        speed=v,
        gamma_deg=gamma / _DEG,
        downrange=x,
        altitude=h,
        dynamic_pressure=q,
        mach=mach_number(v, h, geopotential=name == "rkf45"),
        burnout_time=float(t[-1]),
        burnout_speed=float(v[-1]),
        burnout_gamma_deg=float(gamma[-1] / _DEG),
        burnout_altitude=float(h[-1]),
        burnout_downrange=float(x[-1]),
        drag_loss=float(drag_loss[-1]),
        gravity_loss=float(grav_loss[-1]),
        max_q=dynamic_pressure(vq, hq),
        max_q_time=tq,
        max_q_speed=vq,
        max_q_altitude=hq,
        max_q_mach=mach_number(vq, hq, geopotential=name == "rkf45"),
        pitchover_time=t_pitch,
        impacted=impact is not None,
        impact_time=impact,
        integrator=name,
    )


def _simulate_rkf45(veh):
    """The chapter's program: one right-hand side with the h <= h_p switch, rkf45."""
    y0 = [0.0, veh.gamma0, 0.0, 0.0, 0.0, 0.0]
    t, y = rkf45(veh.chapter_rates, (0.0, veh.burn_time), y0, stop=lambda t, y: y[3] < 0)
    v, gamma, x, h, drag_loss, grav_loss = y.T
    below = np.flatnonzero((h < 0) & (t > 0))
    impact = None
    if below.size:
        # Cut at the first output point below ground, ending on the ground.
        k = below[0]
        frac = h[k - 1] / (h[k - 1] - h[k])
        t, y = t[: k + 1].copy(), y[: k + 1].copy()
        y[k] = y[k - 1] + frac * (y[k] - y[k - 1])
        t[k] = t[k - 1] + frac * (t[k] - t[k - 1])
        impact = float(t[k])
        v, gamma, x, h, drag_loss, grav_loss = y.T
    q = dynamic_pressure(v, h)
    k = int(np.argmax(q))
    above = np.flatnonzero(h > veh.pitchover_altitude)
    t_pitch = float(t[above[0]]) if above.size else float(t[-1])
    return _result(t, v, gamma, x, h, drag_loss, grav_loss, q, (t[k], v[k], h[k]),
                   t_pitch, impact, "rkf45")


def _event(function, direction, terminal=False):
    function.direction = direction
    function.terminal = terminal
    return function


def _peak_q(veh, piece, t_lo, t_hi, gamma_index):
    """Where q peaks on the continuous solution ``piece`` within [t_lo, t_hi] [s]."""

    def slope(t):
        y = piece(t)
        gamma = math.pi / 2 if gamma_index is None else y[gamma_index]
        return veh.q_slope(t, y[0], gamma, y[-3])

    if slope(t_lo) > 0 > slope(t_hi):
        return brentq(slope, t_lo, t_hi, xtol=1e-9, rtol=1e-12)
    return t_lo if slope(t_lo) <= 0 else t_hi


def _simulate_adaptive(veh):
    """Two phases, each integrated with DOP853; events for pitchover and impact."""
    t_bo = veh.burn_time

    # Phase 1: vertical until the pitchover altitude (or burnout, if never reached).
    def reach_pitchover(t, y):
        return y[1] - veh.pitchover_altitude

    vertical = solve_ivp(
        veh.vertical_rates, (0.0, t_bo), [0.0, 0.0, 0.0, 0.0], method="DOP853",
        rtol=_RTOL, atol=[_ATOL[0], _ATOL[3], _ATOL[4], _ATOL[5]], dense_output=True,
        events=[_event(reach_pitchover, 1, terminal=True)],
    )
    t_pitch = float(vertical.t[-1])
    v_p, h_p, drag_p, grav_p = vertical.y[:, -1]

    turn = None
    impact = None
    if t_pitch < t_bo:
        def hit_ground(t, y):
            return y[3]

        turn = solve_ivp(
            veh.turn_rates, (t_pitch, t_bo), [v_p, veh.gamma0, 0.0, h_p, drag_p, grav_p],
            method="DOP853", rtol=_RTOL, atol=_ATOL, dense_output=True,
            events=[_event(hit_ground, -1, terminal=True)],
        )
        if not turn.success or np.min(turn.y[0]) <= 0:
            raise InfeasibleDesignError(
                f"the vehicle lost all its speed before burnout (t = {turn.t[-1]:.1f} s); "
                "pitchover_angle_deg is too small for this thrust"
            )
        if turn.status == 1:
            impact = float(turn.t[-1])

    t_end = impact if impact is not None else t_bo
    t = np.union1d(np.linspace(0.0, t_end, _N_SAMPLES), [t_pitch] if t_pitch < t_end else [])
    first = t <= t_pitch
    v, h = np.empty_like(t), np.empty_like(t)
    gamma, x = np.full_like(t, math.pi / 2), np.zeros_like(t)
    drag_loss, grav_loss = np.empty_like(t), np.empty_like(t)
    v[first], h[first], drag_loss[first], grav_loss[first] = vertical.sol(t[first])
    if turn is not None:
        rest = ~first
        v[rest], gamma[rest], x[rest], h[rest], drag_loss[rest], grav_loss[rest] = turn.sol(t[rest])
    if impact is not None:
        h[-1] = 0.0
    # Refine the sampled maximum of q on the continuous solution of its phase.
    q = dynamic_pressure(v, h)
    k = int(np.argmax(q))
    t_lo, t_hi = t[max(k - 1, 0)], t[min(k + 1, t.size - 1)]
    if t[k] <= t_pitch:
        tq = _peak_q(veh, vertical.sol, t_lo, min(t_hi, t_pitch), None)
        vq, hq = vertical.sol(tq)[:2]
    else:
        tq = _peak_q(veh, turn.sol, max(t_lo, t_pitch), t_hi, 1)
        vq, hq = turn.sol(tq)[[0, 3]]
    return _result(t, v, gamma, x, h, drag_loss, grav_loss, q, (tq, vq, hq), t_pitch, impact,
                   "adaptive")


def simulate_gravity_turn(
    m0,
    *,
    thrust,
    isp,
    mass_ratio,
    diameter,
    drag_coefficient=0.5,
    pitchover_altitude=130.0,
    pitchover_angle_deg=89.85,
    integrator="adaptive",
):
    """Fly a gravity-turn ascent to burnout, Eqs. (13.6)-(13.8) and (13.27).

    The model is the chapter's (Example 13.3): constant thrust and mass flow,
    exponential atmosphere (rho0 = 1.225 kg/m^3, h0 = 7.5 km), constant drag
    coefficient, g = g0/(1 + h/R_E)^2, gamma held at 90 deg up to the pitchover
    altitude and then set to ``pitchover_angle_deg``.

    Parameters
    ----------
    m0 : float
        Liftoff mass [kg].
    thrust : float
        Constant thrust [N]; must exceed the liftoff weight m0 g0.
    isp : float
        Specific impulse [s]; with the thrust it sets the mass flow, Eq. (13.20).
    mass_ratio : float
        n = m0/mf of Eq. (13.24), > 1; with the mass flow it sets the burn time.
    diameter : float
        Vehicle diameter [m]; the frontal area is pi d^2/4.
    drag_coefficient : float, optional
        Constant C_D [-], >= 0 (0.5 in the chapter).
    pitchover_altitude : float, optional
        Altitude h_p at which the turn starts [m], > 0 (130 m in the chapter).
    pitchover_angle_deg : float, optional
        Flight-path angle gamma_0 set at pitchover [deg], in (0, 90]
        (89.85 in the chapter; 90 flies straight up).
    integrator : {"adaptive", "rkf45"}, optional
        ``"adaptive"``: the converged solution (events for the pitchover and
        the ground, max q on the continuous solution). ``"rkf45"``: the
        chapter's own integrator and max q at its output points, which
        reproduces the chapter's printed table.

    Returns
    -------
    GravityTurnResult
        The trajectory, the burnout state, the losses and the max-q point. A
        vehicle that falls back to the ground before burnout is not an error:
        the result then has ``impacted=True`` and ends at the ``impact_time``.

    Raises
    ------
    ValueError
        For impossible input, including a liftoff thrust-to-weight <= 1.
    """
    veh = _vehicle(m0, thrust, isp, mass_ratio, diameter, drag_coefficient, pitchover_altitude,
                   pitchover_angle_deg)
    if integrator == "adaptive":
        return _simulate_adaptive(veh)
    if integrator == "rkf45":
        return _simulate_rkf45(veh)
    raise ValueError(f"integrator must be 'adaptive' or 'rkf45', got {integrator!r}")


def pitchover_angle_for(burnout_gamma_deg, **vehicle):
    """The pitchover angle gamma_0 that gives a wanted burnout flight-path angle.

    The burnout flight-path angle grows with gamma_0, and steeply: the chapter
    notes how sensitive the trajectory is to it. This solves for gamma_0 with a
    bracketed root search on :func:`simulate_gravity_turn`.

    Parameters
    ----------
    burnout_gamma_deg : float
        The wanted flight-path angle at burnout [deg], in (-90, 90).
    **vehicle
        The other keyword arguments of :func:`simulate_gravity_turn`
        (``m0``, ``thrust``, ``isp``, ``mass_ratio``, ``diameter``, and
        optionally ``drag_coefficient``, ``pitchover_altitude``,
        ``integrator``); not ``pitchover_angle_deg``.

    Returns
    -------
    float
        The pitchover angle gamma_0 [deg], in (0, 90).

    Raises
    ------
    InfeasibleDesignError
        When no pitchover angle in (0, 90) deg reaches the wanted angle before
        the vehicle falls back to the ground (the message gives the reachable
        range).
    """
    target = require_in_interval("burnout_gamma_deg", burnout_gamma_deg, -90, 90)
    if "pitchover_angle_deg" in vehicle:
        raise ValueError("pitchover_angle_for solves for pitchover_angle_deg; do not pass it")

    def burnout_gamma(gamma0_deg):
        r = simulate_gravity_turn(pitchover_angle_deg=gamma0_deg, **vehicle)
        return None if r.impacted else r.burnout_gamma_deg

    high = 90.0 - 1e-9
    gamma_high = burnout_gamma(high)
    # The smallest pitchover angle that still reaches burnout in flight, by bisection
    # between an angle that falls back (fall) and one that does not (low).
    low, fall = 1e-9, 0.0
    if burnout_gamma(low) is None:
        low, fall = high, low
        while low - fall > 1e-9:
            mid = 0.5 * (low + fall)
            if burnout_gamma(mid) is None:
                fall = mid
            else:
                low = mid
    gamma_low = burnout_gamma(low)
    if gamma_high is None or gamma_low is None or not gamma_low <= target <= gamma_high:
        lo_text = "none" if gamma_low is None else f"{gamma_low:.4f}"
        raise InfeasibleDesignError(
            f"burnout_gamma_deg = {target} cannot be reached: with pitchover angles in (0, 90) "
            f"deg this vehicle burns out at flight-path angles from {lo_text} to "
            f"{gamma_high:.4f} deg"
        )
    return brentq(lambda g0: burnout_gamma(g0) - target, low, high, xtol=1e-12, rtol=1e-12)
