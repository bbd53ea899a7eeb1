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

Two integrators are offered. ``"adaptive"`` is the converged solution: the DOP853
method (:func:`rocketlib.integrators.dop853`, scipy's method in a lean form) with
tight tolerances, the pitchover switch found as an event (not stepped over), and the
maximum dynamic pressure located on the continuous solution.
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
from scipy.optimize import brentq

from rocketlib._validation import (
    InfeasibleDesignError,
    frozen_array,
    real_values,
    require_greater,
    require_in_interval,
    require_positive,
    require_real,
)
from rocketlib.atmosphere import density, mach_number
from rocketlib.constants import ATM, G0, R_EARTH, RHO0, SCALE_HEIGHT
from rocketlib.integrators import dop853, rkf45
from rocketlib.orbits import MU_EARTH, OMEGA_EARTH
from rocketlib.thrust import exhaust_velocity

_DEG = math.pi / 180
_N_SAMPLES = 400
_RTOL = 1e-10
# Absolute tolerances of (v [m/s], gamma [rad], x [m], h [m], drag loss, gravity loss [m/s]).
_ATOL = (1e-6, 1e-9, 1e-3, 1e-3, 1e-6, 1e-6)
# The altitude while still vertical, below the pitchover altitude (130 m): the turn is most
# sensitive to the state at pitchover, so it is held to a nanometre.
_ATOL_VERTICAL_H = 1e-9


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
    h = np.asarray(real_values("altitude", altitude))
    if np.any(h <= -R_EARTH):
        raise ValueError(f"altitude must be above the earth's centre (> -R_E), got {altitude}")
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
    q = 0.5 * density(altitude) * np.asarray(real_values("speed", speed)) ** 2
    return float(q) if np.ndim(q) == 0 else q


def flight_path_angle_rate(speed, *, gamma_deg, altitude):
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
    # One call for the samples and the max-q point: the standard atmosphere is costly.
    mach = mach_number(np.append(v, vq), np.append(h, hq), geopotential=name == "rkf45")
    return GravityTurnResult(
        t=t,
        speed=v,
        gamma_deg=gamma / _DEG,
        downrange=x,
        altitude=h,
        dynamic_pressure=q,
        mach=mach[:-1],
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
        max_q_mach=float(mach[-1]),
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


@dataclass(frozen=True)
class _Phase:
    """One segment of a flight with constant thrust and mass flow (zero for a coast).

    The mass is ``m_start - mdot (t - t_start)``. ``omega`` is the earth's spin rate about
    the normal of the flight plane [rad/s] (0: the chapter's non-rotating earth); with it
    the speed and flight-path angle are relative to the rotating earth and its atmosphere,
    and the rates gain the centrifugal and Coriolis terms of a rotating frame.
    """

    t_start: float
    t_end: float
    m_start: float
    thrust: float
    mdot: float
    drag_factor: float  # rho0 A C_D / 2 [kg/m]
    omega: float = 0.0

    def vertical_rates(self, t, y):
        """Rates of (v, h, drag loss, gravity loss[, centrifugal gain]), gamma held at 90 deg."""
        v, h = y[0], y[1]
        m = self.m_start - self.mdot * (t - self.t_start)
        a_drag = self.drag_factor * math.exp(-h / SCALE_HEIGHT) * v * v / m
        g = G0 / (1 + h / R_EARTH) ** 2
        if self.omega == 0.0:
            return (self.thrust / m - a_drag - g, v, a_drag, g)
        spin = self.omega * self.omega * (R_EARTH + h)
        return (self.thrust / m - a_drag - g + spin, v, a_drag, g, spin)

    def turn_rates(self, t, y):
        """Rates of (v, gamma, x, h, drag loss, gravity loss[, centrifugal gain]).

        Eqs. (13.6)-(13.8) and the loss integrands of (13.27); with ``omega`` the
        rotating-frame terms ``omega^2 r sin(gamma)`` (along the path) and
        ``2 omega v + omega^2 r cos(gamma)`` (across it) are added.
        """
        v, gamma, h = y[0], y[1], y[3]
        m = self.m_start - self.mdot * (t - self.t_start)
        a_drag = self.drag_factor * math.exp(-h / SCALE_HEIGHT) * v * v / m
        r = R_EARTH + h
        g = G0 / (1 + h / R_EARTH) ** 2
        sin_g, cos_g = math.sin(gamma), math.cos(gamma)
        if self.omega == 0.0:
            return (self.thrust / m - a_drag - g * sin_g, -(g - v * v / r) * cos_g / v,
                    R_EARTH / r * v * cos_g, v * sin_g, a_drag, g * sin_g)
        w = self.omega
        spin = w * w * r
        return (self.thrust / m - a_drag - g * sin_g + spin * sin_g,
                (-(g - v * v / r) * cos_g + 2 * w * v + spin * cos_g) / v,
                R_EARTH / r * v * cos_g, v * sin_g, a_drag, g * sin_g, spin * sin_g)

    def q_slope(self, t, y, vertical):
        """A quantity with the sign of dq/dt, q = rho v^2/2, rho = rho0 exp(-h/h0)."""
        if vertical:
            rates = self.vertical_rates(t, y)
            return 2 * rates[0] - y[0] * rates[1] / SCALE_HEIGHT
        rates = self.turn_rates(t, y)
        return 2 * rates[0] - y[0] * rates[3] / SCALE_HEIGHT


@dataclass(frozen=True)
class _Segment:
    """A piece of the flight integrated in one go: its phase, mode and continuous solution."""

    phase: int
    vertical: bool
    t0: float
    t1: float
    solution: object


@dataclass(frozen=True)
class _Flight:
    """What :func:`_fly` returns: the segments, the pitchover, impact and phase-end states."""

    segments: tuple
    pitchover_time: float | None
    impact_time: float | None
    phase_ends: tuple  # (t, state in turn layout) at the end of each phase flown


def _vertical_to_turn(y, gamma0):
    """(v, h, losses...) with gamma = 90 deg -> (v, gamma, x, h, losses...)."""
    return [y[0], gamma0, 0.0, y[1], *y[2:]]


def _fly(phases, pitchover_altitude, gamma0):
    """Integrate a flight through consecutive phases with :func:`rocketlib.integrators.dop853`.

    Vertical until the pitchover altitude (an event), then the gravity turn; the flight
    ends at the end of the last phase or where it hits the ground (an event). This is the
    one integration behind both :func:`simulate_gravity_turn` and :func:`simulate_ascent`.
    """
    rotating = phases[0].omega != 0.0
    extra = (_ATOL[4],) if rotating else ()
    atol_vertical = (_ATOL[0], _ATOL_VERTICAL_H, _ATOL[4], _ATOL[5], *extra)
    atol_turn = (*_ATOL, *extra)
    state = [0.0, 0.0, 0.0, 0.0, *([0.0] * len(extra))]
    vertical = True
    t_pitch = impact = None
    # From rest the first step would start at 1e-4 s and take several steps to grow: begin
    # instead at a quarter of the drag-free time to the pitchover altitude.
    first = phases[0]
    accel = first.thrust / first.m_start - G0
    step = 0.25 * math.sqrt(2 * pitchover_altitude / accel) if accel > 0 else None
    segments, ends = [], []

    def above_pitchover(t, y):
        return y[1] - pitchover_altitude

    def ground_vertical(t, y):
        return y[1]

    def ground_turn(t, y):
        return y[3]

    for index, phase in enumerate(phases):
        t = phase.t_start
        while t < phase.t_end and impact is None:
            if vertical:
                sol = dop853(phase.vertical_rates, (t, phase.t_end), state, rtol=_RTOL,
                             atol=atol_vertical, first_step=step,
                             events=((above_pitchover, 1), (ground_vertical, -1)))
            else:
                try:
                    sol = dop853(phase.turn_rates, (t, phase.t_end), state, rtol=_RTOL,
                                 atol=atol_turn, first_step=step, events=((ground_turn, -1),))
                except (ValueError, ZeroDivisionError):
                    sol = None
                if sol is None or min(s[4][0] for s in sol._steps) <= 0:
                    raise InfeasibleDesignError(
                        f"the vehicle lost all its speed before burnout (t = {t:.1f} s); "
                        "pitchover_angle_deg is too small for this thrust"
                    )
            segments.append(_Segment(index, vertical, t, sol.t_end, sol))
            step = sol.last_step
            t, state = sol.t_end, sol.y_end.tolist()
            if vertical and sol.event == 0:
                t_pitch, vertical = t, False
                state = _vertical_to_turn(state, gamma0)
            elif sol.event is not None:
                impact = t
                state[1 if vertical else 3] = 0.0
        ends.append((t, _vertical_to_turn(state, math.pi / 2) if vertical else list(state)))
        if impact is not None:
            break
    return _Flight(tuple(segments), t_pitch, impact, tuple(ends))


def _sample(flight, times):
    """The states (turn layout, gamma in rad) at the given times, shape (n, len(times))."""
    n = len(flight.phase_ends[0][1])
    out = np.empty((n, times.size))
    done = np.zeros(times.size, dtype=bool)
    for seg in flight.segments:
        mask = ~done & (times >= seg.t0) & (times <= seg.t1)
        if not mask.any():
            continue
        y = seg.solution(times[mask])
        if seg.vertical:
            out[0, mask], out[3, mask] = y[0], y[1]
            out[1, mask], out[2, mask] = math.pi / 2, 0.0
            out[4:, mask] = y[2:]
        else:
            out[:, mask] = y
        done |= mask
    return out


def _peak_q(phase, seg, t_lo, t_hi):
    """Where q peaks on the continuous solution of ``seg`` within [t_lo, t_hi] [s]."""

    def slope(t):
        return phase.q_slope(t, seg.solution(t).tolist(), seg.vertical)

    if slope(t_lo) > 0 > slope(t_hi):
        return brentq(slope, t_lo, t_hi, xtol=1e-9, rtol=1e-12)
    return t_lo if slope(t_lo) <= 0 else t_hi


def _max_q_point(flight, phases, t, v, h):
    """(t, v, h) at the maximum of q: the sampled maximum refined on its segment."""
    q = dynamic_pressure(v, h)
    k = int(np.argmax(q))
    seg = next(s for s in flight.segments if s.t0 <= t[k] <= s.t1)
    t_lo, t_hi = max(t[max(k - 1, 0)], seg.t0), min(t[min(k + 1, t.size - 1)], seg.t1)
    tq = _peak_q(phases[seg.phase], seg, t_lo, t_hi)
    y = seg.solution(tq)
    vq, hq = (y[0], y[1]) if seg.vertical else (y[0], y[3])
    return q, (tq, vq, hq)


def _simulate_adaptive(veh):
    """One burn phase flown by :func:`_fly`; events for pitchover and impact."""
    phase = _Phase(t_start=0.0, t_end=veh.burn_time, m_start=veh.m0, thrust=veh.thrust,
                   mdot=veh.mdot, drag_factor=veh.drag_factor)
    flight = _fly((phase,), veh.pitchover_altitude, veh.gamma0)
    t_end = flight.phase_ends[-1][0]
    t_pitch = flight.pitchover_time if flight.pitchover_time is not None else t_end
    t = np.union1d(np.linspace(0.0, t_end, _N_SAMPLES), [t_pitch] if t_pitch < t_end else [])
    v, gamma, x, h, drag_loss, grav_loss = _sample(flight, t)
    if flight.impact_time is not None:
        h[-1] = 0.0
    q, max_q_point = _max_q_point(flight, (phase,), t, v, h)
    return _result(t, v, gamma, x, h, drag_loss, grav_loss, q, max_q_point, t_pitch,
                   flight.impact_time, "adaptive")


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

    Examples
    --------
    Example 13.3, whose printed burnout speed is 5.737 km/s and whose losses are
    0.298 km/s to drag and 1.410 km/s to gravity:

    >>> from rocketlib.examples import EXAMPLE_13_3
    >>> r = simulate_gravity_turn(**EXAMPLE_13_3.gravity_turn_inputs())
    >>> round(r.burnout_speed / 1e3, 2), round(r.drag_loss / 1e3, 2), round(r.gravity_loss / 1e3, 2)
    (5.74, 0.3, 1.41)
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


# --- Beyond the chapter: a staged vehicle along the gravity turn -------------------------


@dataclass(frozen=True, eq=False)
class AscentStage:
    """One stage of a flown ascent: its burnout state and its share of the losses.

    Attributes
    ----------
    ignition_time : float
        When the stage ignited [s].
    burnout_time, burnout_speed, burnout_gamma_deg, burnout_altitude, burnout_downrange : float
        The state at its burnout [s, m/s, deg, m, m] (at impact, if the flight ended there).
    drag_loss, gravity_loss : float
        The losses of Eq. (13.27) accumulated since the previous burnout (for stage 1, since
        liftoff), so including the coast before this stage's ignition [m/s].
    ideal_delta_v : float
        c ln(m_ignition / m_burnout) of this stage, Eq. (13.28) [m/s].
    """

    ignition_time: float
    burnout_time: float
    burnout_speed: float
    burnout_gamma_deg: float
    burnout_altitude: float
    burnout_downrange: float
    drag_loss: float
    gravity_loss: float
    ideal_delta_v: float


@dataclass(frozen=True, eq=False)
class AscentResult:
    """A staged vehicle flown along a gravity turn (:func:`simulate_ascent`). SI, degrees.

    Speeds and flight-path angles are relative to the earth (and its air); with a
    launch latitude they are those of the rotating frame, and the ``*_inertial_*``
    values give the speed in space.

    Attributes
    ----------
    t, speed, gamma_deg, downrange, altitude, dynamic_pressure, mach : numpy.ndarray
        The whole flight, read-only, as in :class:`GravityTurnResult`.
    burnout_time, burnout_speed, burnout_gamma_deg, burnout_altitude, burnout_downrange : float
        The state at the last burnout (or at impact) [s, m/s, deg, m, m].
    drag_loss, gravity_loss : float
        The losses of Eq. (13.27) over the whole flight [m/s].
    max_q, max_q_time, max_q_speed, max_q_altitude, max_q_mach : float
        The maximum dynamic pressure [Pa] and where it occurs.
    pitchover_time : float
        When the pitchover altitude was reached [s].
    impacted : bool
        True if the vehicle fell back to the ground before the last burnout.
    impact_time : float or None
        When, else None.
    stages : tuple of AscentStage
        Per stage flown, in firing order.
    separation_times : tuple of float
        The burnouts before the last, where the spent stages are dropped [s].
    ideal_delta_v : float
        sum c_i ln n_i over the stages flown, Eq. (13.80) [m/s].
    launch_latitude_deg : float or None
        The latitude of the eastward launch, None for the chapter's non-rotating earth.
    rotation_gain : float
        What the earth's rotation adds to the inertial burnout speed [m/s]: the ground's
        eastward speed carried along plus the centrifugal term integrated along the path,
        so that ``ideal_delta_v = burnout_inertial_speed + drag_loss + gravity_loss -
        rotation_gain``. 0 without rotation.
    burnout_inertial_speed, burnout_inertial_gamma_deg : float
        Speed [m/s] and flight-path angle [deg] at the last burnout in a non-rotating frame.
    circular_speed : float
        sqrt(mu / (R_E + h_bo)), the circular orbit speed at the burnout altitude [m/s].
    orbit_speed_margin : float
        ``burnout_inertial_speed - circular_speed`` [m/s]: >= 0 with a horizontal
        burnout means the vehicle is in orbit; < 0 says by how much it is short.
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
    stages: tuple
    separation_times: tuple
    ideal_delta_v: float
    launch_latitude_deg: float | None
    rotation_gain: float
    burnout_inertial_speed: float
    burnout_inertial_gamma_deg: float
    circular_speed: float
    orbit_speed_margin: float

    @property
    def in_orbit(self):
        """True for a horizontal last burnout (abs(gamma) < 0.01 deg) at or above circular speed."""
        return (not self.impacted and abs(self.burnout_inertial_gamma_deg) < 0.01
                and self.orbit_speed_margin >= 0)

    def summary(self):
        """Per stage and at the end, in km, km/s and degrees (explicit formats)."""
        lines = ["stage burnout: t [s]  h [km]  x [km]  v [km/s]  gamma [deg]",
                 "                 drag loss [km/s]  gravity loss [km/s]"]

        def shown(value, digits):  # rounded, and never "-0.000"
            return round(value, digits) + 0.0

        for i, s in enumerate(self.stages, start=1):
            lines.append(
                f"{i:5d} {s.burnout_time:14.1f} {s.burnout_altitude / 1e3:7.1f} "
                f"{s.burnout_downrange / 1e3:7.1f} {s.burnout_speed / 1e3:9.3f} "
                f"{shown(s.burnout_gamma_deg, 3):12.3f}"
            )
            lines.append(f"{'':17}{shown(s.drag_loss / 1e3, 3):16.3f} "
                         f"{shown(s.gravity_loss / 1e3, 3):20.3f}")
        verdict = ("in orbit" if self.in_orbit else
                   f"{shown(self.orbit_speed_margin, 1):+.1f} m/s against it")
        lines.append(f"in space {self.burnout_inertial_speed / 1e3:.3f} km/s, circular "
                     f"{self.circular_speed / 1e3:.3f} km/s: {verdict}")
        if self.impacted:
            lines.insert(0, f"Fell back to the ground at t = {self.impact_time:.1f} s.")
        return "\n".join(lines)


def _validated_ascent_stages(stages):
    from rocketlib.staging import Stage

    if isinstance(stages, Stage) or not isinstance(stages, list | tuple) or not stages:
        raise ValueError(f"stages must be a non-empty sequence of Stage, got {stages!r}")
    for i, stage in enumerate(stages):
        if not isinstance(stage, Stage):
            raise ValueError(f"stages[{i}] must be a Stage, got {stage!r}")
        if stage.thrust is None:
            raise ValueError(
                f"stages[{i}].thrust must be given (> 0 N) to fly the ascent, got None"
            )
    return tuple(stages)


def _validated_coasts(coast_times, count):
    if coast_times is None:
        return (0.0,) * count
    if isinstance(coast_times, str | bytes) or not isinstance(coast_times, list | tuple
                                                              | np.ndarray):
        raise ValueError(f"coast_times must be a sequence of durations [s], got {coast_times!r}")
    if len(coast_times) != count:
        raise ValueError(
            f"coast_times must have {count} entries (one between each pair of consecutive "
            f"stages), got {len(coast_times)}: {coast_times!r}"
        )
    coasts = tuple(require_real(f"coast_times[{i}]", t) for i, t in enumerate(coast_times))
    for i, t in enumerate(coasts):
        if t < 0:
            raise ValueError(f"coast_times[{i}] must be >= 0, got {t}")
    return coasts


def simulate_ascent(stages, *, payload_mass, diameter, drag_coefficient=0.5,
                    pitchover_altitude=130.0, pitchover_angle_deg=89.85, coast_times=None,
                    launch_latitude_deg=None):
    """Fly a tandem-staged vehicle along a gravity turn, stage after stage, to last burnout.

    The chapter's model of Example 13.3 (Eqs. 13.6-13.8 with the losses of 13.27), for
    several stages: stage 1 burns with everything above it; at its burnout its empty mass
    is dropped, the rest coasts ``coast_times[0]`` seconds (thrust off), stage 2 ignites,
    and so on. Each stage has constant thrust and mass flow ``T / (Isp g0)`` (Eq. 13.20).
    The turn starts as in :func:`simulate_gravity_turn`: vertical to the pitchover
    altitude, then ``pitchover_angle_deg``. One drag coefficient and diameter serve the
    whole flight. With one stage and no rotation this is :func:`simulate_gravity_turn`,
    by the same integration.

    **The earth's rotation** (``launch_latitude_deg`` given): the launch is due east and
    the flight is kept in the plane of the launch site's eastward great circle. In that
    plane the earth spins at ``Omega = omega_E cos(phi)`` about the plane's normal (the
    spin's other component only pushes the path out of the plane, which this model
    leaves out); the site moves east at ``Omega R_E = omega_E R_E cos(phi)``, the credit
    the chapter's budget gives. The state is taken relative to the turning earth and its
    air, so drag and the thrust (along the relative velocity) need no change, and the
    equations gain the rotating-frame terms ``+ Omega^2 r sin(gamma)`` in Eq. (13.6) and
    ``+ 2 Omega v + Omega^2 r cos(gamma)`` in v times Eq. (13.7). For phi = 0 (an
    equatorial launch) this is exact.

    Parameters
    ----------
    stages : sequence of Stage
        Firing order, stage 1 first; each with its ``thrust`` [N]. Stage 1 must out-pull
        the liftoff weight; an upper stage may pull less than its weight.
    payload_mass : float
        Mass above the last stage, >= 0 [kg].
    diameter : float
        Vehicle diameter [m], > 0; frontal area pi d^2/4.
    drag_coefficient : float, optional
        Constant C_D, >= 0 (0.5).
    pitchover_altitude : float, optional
        h_p [m], > 0 (130).
    pitchover_angle_deg : float, optional
        gamma_0 [deg], in (0, 90] (89.85).
    coast_times : sequence of float, optional
        ``len(stages) - 1`` delays between a burnout and the next ignition, each >= 0 [s];
        None for none.
    launch_latitude_deg : float, optional
        Latitude of an eastward launch, in [-90, 90] [deg]; None (default) for the chapter's
        non-rotating earth.

    Returns
    -------
    AscentResult
        The trajectory, the per-stage burnouts and losses, the Delta-v budget and the
        comparison with circular speed. A vehicle that falls back to the ground is not an
        error: ``impacted`` is then True.

    Raises
    ------
    ValueError
        For impossible input, including a stage without thrust or a liftoff
        thrust-to-weight <= 1.
    InfeasibleDesignError
        When the path turns over so fast that the speed falls to zero in flight.

    Examples
    --------
    >>> from rocketlib import Stage
    >>> stages = [Stage(propellant_mass=2e5, empty_mass=2e4, isp=300.0, thrust=4.4e6),
    ...           Stage(propellant_mass=4e4, empty_mass=4e3, isp=350.0, thrust=6e5)]
    >>> r = simulate_ascent(stages, payload_mass=5e3, diameter=4.0)
    >>> len(r.stages), r.burnout_time > r.separation_times[0]
    (2, True)
    """
    stages = _validated_ascent_stages(stages)
    payload_mass = require_real("payload_mass", payload_mass)
    if payload_mass < 0:
        raise ValueError(f"payload_mass must be >= 0, got {payload_mass}")
    diameter = require_positive("diameter", diameter)
    drag_coefficient = require_real("drag_coefficient", drag_coefficient)
    if drag_coefficient < 0:
        raise ValueError(f"drag_coefficient must be >= 0, got {drag_coefficient}")
    pitchover_altitude = require_positive("pitchover_altitude", pitchover_altitude)
    pitchover_angle_deg = require_in_interval(
        "pitchover_angle_deg", pitchover_angle_deg, 0, 90, closed_high=True
    )
    coasts = _validated_coasts(coast_times, len(stages) - 1)
    if launch_latitude_deg is None:
        omega = 0.0
    else:
        launch_latitude_deg = require_real("launch_latitude_deg", launch_latitude_deg)
        if not -90 <= launch_latitude_deg <= 90:
            raise ValueError(f"launch_latitude_deg must be in [-90, 90], got {launch_latitude_deg}")
        omega = OMEGA_EARTH * math.cos(launch_latitude_deg * _DEG)

    drag_factor = 0.5 * RHO0 * math.pi * diameter**2 / 4 * drag_coefficient
    m0 = payload_mass + math.fsum(s.propellant_mass + s.empty_mass for s in stages)
    if stages[0].thrust <= m0 * G0:
        raise ValueError(
            f"stages[0].thrust must exceed the liftoff weight m0*g0 = {m0 * G0:.6g} N "
            f"(thrust-to-weight > 1), got {stages[0].thrust} N (thrust-to-weight "
            f"{stages[0].thrust / (m0 * G0):.4g})"
        )
    phases, burn_phase, ideal = [], [], []
    t, m = 0.0, m0
    for i, stage in enumerate(stages):
        if i and coasts[i - 1] > 0:
            phases.append(_Phase(t_start=t, t_end=t + coasts[i - 1], m_start=m, thrust=0.0,
                                 mdot=0.0, drag_factor=drag_factor, omega=omega))
            t += coasts[i - 1]
        mdot = stage.thrust / (stage.isp * G0)
        t_bo = t + stage.propellant_mass / mdot
        burn_phase.append(len(phases))
        phases.append(_Phase(t_start=t, t_end=t_bo, m_start=m, thrust=stage.thrust, mdot=mdot,
                             drag_factor=drag_factor, omega=omega))
        ideal.append(exhaust_velocity(stage.isp) * math.log(m / (m - stage.propellant_mass)))
        t, m = t_bo, m - stage.propellant_mass - stage.empty_mass

    flight = _fly(tuple(phases), pitchover_altitude, pitchover_angle_deg * _DEG)
    t_end = flight.phase_ends[-1][0]
    t_pitch = flight.pitchover_time if flight.pitchover_time is not None else t_end
    flown = [i for i, p in enumerate(burn_phase) if p < len(flight.phase_ends)]
    marks = [t_pitch] + [phases[p].t_start for p in burn_phase] + [
        flight.phase_ends[burn_phase[i]][0] for i in flown]
    marks = [x for x in marks if 0 < x < t_end]
    times = np.union1d(np.linspace(0.0, t_end, _N_SAMPLES), marks)
    v, gamma, x, h, drag_loss, grav_loss = _sample(flight, times)[:6]
    if flight.impact_time is not None:
        h[-1] = 0.0
    q, (tq, vq, hq) = _max_q_point(flight, phases, times, v, h)

    per_stage, before = [], (0.0, 0.0)
    for i in flown:
        te, y = flight.phase_ends[burn_phase[i]]
        per_stage.append(AscentStage(
            ignition_time=phases[burn_phase[i]].t_start, burnout_time=te, burnout_speed=y[0],
            burnout_gamma_deg=y[1] / _DEG, burnout_altitude=y[3], burnout_downrange=y[2],
            drag_loss=y[4] - before[0], gravity_loss=y[5] - before[1],
            ideal_delta_v=ideal[i] if te == phases[burn_phase[i]].t_end else math.nan,
        ))
        before = (y[4], y[5])
    y_end = flight.phase_ends[-1][1]
    v_bo, gamma_bo, h_bo = y_end[0], y_end[1], y_end[3]
    r_bo = R_EARTH + h_bo
    v_east, v_up = v_bo * math.cos(gamma_bo) + omega * r_bo, v_bo * math.sin(gamma_bo)
    v_inertial = math.hypot(v_east, v_up)
    gain = v_inertial - v_bo + (y_end[6] if omega else 0.0)
    v_circ = math.sqrt(MU_EARTH / r_bo)
    mach = mach_number(np.append(v, vq), np.append(h, hq))
    arrays = {name: frozen_array(a) for name, a in (
        ("t", times), ("speed", v), ("gamma_deg", gamma / _DEG), ("downrange", x),
        ("altitude", h), ("dynamic_pressure", q), ("mach", mach[:-1]))}
    return AscentResult(
        **arrays,
        burnout_time=t_end, burnout_speed=v_bo, burnout_gamma_deg=gamma_bo / _DEG,
        burnout_altitude=h_bo, burnout_downrange=y_end[2], drag_loss=y_end[4],
        gravity_loss=y_end[5], max_q=dynamic_pressure(vq, hq), max_q_time=float(tq),
        max_q_speed=float(vq), max_q_altitude=float(hq), max_q_mach=float(mach[-1]),
        pitchover_time=t_pitch, impacted=flight.impact_time is not None,
        impact_time=flight.impact_time, stages=tuple(per_stage),
        separation_times=tuple(s.burnout_time for s in per_stage[:-1]),
        ideal_delta_v=math.fsum(s.ideal_delta_v for s in per_stage),
        launch_latitude_deg=launch_latitude_deg, rotation_gain=gain,
        burnout_inertial_speed=v_inertial,
        burnout_inertial_gamma_deg=math.atan2(v_up, v_east) / _DEG,
        circular_speed=v_circ, orbit_speed_margin=v_inertial - v_circ,
    )


def pitchover_angle_for_ascent(stages, *, payload_mass, burnout_gamma_deg=0.0, **flight):
    """The pitchover angle gamma_0 that gives a wanted flight-path angle at the last burnout.

    The sibling of :func:`pitchover_angle_for` for :func:`simulate_ascent`. With a launch
    latitude the angle targeted is the inertial one (``burnout_inertial_gamma_deg``), the
    one that decides the orbit; without, the two are the same. ``burnout_gamma_deg=0``
    (the default) asks for a horizontal injection.

    Parameters
    ----------
    stages, payload_mass
        As for :func:`simulate_ascent`.
    burnout_gamma_deg : float, optional
        The wanted flight-path angle at the last burnout [deg], in (-90, 90) (0).
    **flight
        The other keyword arguments of :func:`simulate_ascent` (``diameter`` and optionally
        ``drag_coefficient``, ``pitchover_altitude``, ``coast_times``,
        ``launch_latitude_deg``); not ``pitchover_angle_deg``.

    Returns
    -------
    float
        gamma_0 [deg], in (0, 90).

    Raises
    ------
    InfeasibleDesignError
        When no pitchover angle reaches the wanted angle in flight (the vehicle falls back or
        stalls before, or burns out steeper than wanted even when flown straight up).

    Examples
    --------
    >>> from rocketlib import Stage
    >>> stages = [Stage(propellant_mass=2e5, empty_mass=2e4, isp=300.0, thrust=4.4e6),
    ...           Stage(propellant_mass=4e4, empty_mass=4e3, isp=350.0, thrust=6e5)]
    >>> g0 = pitchover_angle_for_ascent(stages, payload_mass=5e3, diameter=4.0)
    >>> r = simulate_ascent(stages, payload_mass=5e3, diameter=4.0, pitchover_angle_deg=g0)
    >>> abs(r.burnout_gamma_deg) < 1e-9
    True
    """
    target = require_in_interval("burnout_gamma_deg", burnout_gamma_deg, -90, 90)
    if "pitchover_angle_deg" in flight:
        raise ValueError("pitchover_angle_for_ascent solves for pitchover_angle_deg; "
                         "do not pass it")

    def miss(gamma0_deg):
        """Burnout angle minus target; None where the flight ends on the ground or stalls."""
        try:
            r = simulate_ascent(stages, payload_mass=payload_mass,
                                pitchover_angle_deg=gamma0_deg, **flight)
        except InfeasibleDesignError:
            return None
        return None if r.impacted else r.burnout_inertial_gamma_deg - target

    # The steep end of the bracket: near 90 deg with the earth turning, the Coriolis term
    # tips a nearly vertical path over backwards (to the west), so step down from 90 deg to
    # the first pitchover angle that burns out steeper than wanted.
    for high in (90.0 - 1e-9, 89.99, 89.95, 89.9, 89.8, 89.5, 89.0, 88.0, 85.0, 80.0):
        miss_high = miss(high)
        if miss_high is not None and miss_high > 0:
            break
    else:
        raise InfeasibleDesignError(
            f"burnout_gamma_deg = {target} cannot be reached: no pitchover angle from 80 to "
            "90 deg burns out steeper than that in flight"
        )
    # Bisect from a pitchover that falls short (or crashes) to one that is steep enough,
    # until the lower end flies and burns out below the target; then a root search.
    low, miss_low = 1e-9, miss(1e-9)
    while miss_low is None or miss_low > 0:
        if miss_low is not None:  # flies, but still too steep: no angle is low enough
            raise InfeasibleDesignError(
                f"burnout_gamma_deg = {target} cannot be reached: with pitchover at {low} deg "
                f"this ascent still burns out at {miss_low + target:.4f} deg"
            )
        mid = 0.5 * (low + high)
        miss_mid = miss(mid)
        if miss_mid is not None and miss_mid > 0:
            high, miss_high = mid, miss_mid
        else:
            low, miss_low = mid, miss_mid
            if miss_low is None and high - low < 1e-9:
                raise InfeasibleDesignError(
                    f"burnout_gamma_deg = {target} cannot be reached: every pitchover angle "
                    f"below {high:.9f} deg falls back before the last burnout, and that one "
                    f"burns out at {miss_high + target:.4f} deg"
                )
    return brentq(miss, low, high, xtol=1e-12, rtol=1e-12)


@dataclass(frozen=True, eq=False)
class OrbitSizingStep:
    """One pass of :func:`size_for_orbit`: size the stages, target, fly, compare.

    Attributes
    ----------
    required_delta_v : float
        The ideal speed gain sum c_i ln n_i the stages were sized for [m/s].
    design : OptimalStagingResult
        The minimum-mass stages for it (Section 13.6).
    stages : tuple of Stage
        Those stages with their thrusts.
    pitchover_angle_deg : float
        The pitchover angle that makes the last burnout horizontal [deg].
    ascent : AscentResult
        The flight.
    flown_losses : float
        What the flight cost beyond the speed it reached: drag loss + gravity loss -
        rotation gain [m/s] (the assumed "losses" of a Delta-v budget, net of the earth's
        help).
    """

    required_delta_v: float
    design: object
    stages: tuple
    pitchover_angle_deg: float
    ascent: AscentResult
    flown_losses: float


@dataclass(frozen=True, eq=False)
class OrbitSizingResult:
    """The passes of :func:`size_for_orbit`, the first sized with the assumed losses.

    Attributes
    ----------
    steps : tuple of OrbitSizingStep
        Every pass, in order; the last is the answer if ``converged``.
    converged : bool
        True when the last flight burned out horizontal within ``tolerance`` of circular speed.
    assumed_losses : float
        The losses the first sizing assumed [m/s].
    """

    steps: tuple
    converged: bool
    assumed_losses: float

    @property
    def final(self):
        """The last pass."""
        return self.steps[-1]

    def summary(self):
        """One line per pass: sizing speed, total mass, burnout altitude, speed margin."""
        lines = ["pass  dv [km/s]  m0 [t]  h_bo [km]  net loss [km/s]  v - v_c [m/s]"]
        for i, s in enumerate(self.steps, start=1):
            lines.append(
                f"{i:4d}  {s.required_delta_v / 1e3:9.3f} {s.design.total_mass / 1e3:7.1f} "
                f"{s.ascent.burnout_altitude / 1e3:10.1f} {s.flown_losses / 1e3:16.3f} "
                f"{round(s.ascent.orbit_speed_margin, 1) + 0.0:14.1f}"
            )
        return "\n".join(lines)


def size_for_orbit(isp, *, structural_ratio, payload_mass, thrust_to_weight, diameter,
                   orbit_altitude=300e3, assumed_losses=2e3, launch_latitude_deg=None,
                   drag_coefficient=0.5, pitchover_altitude=130.0, coast_times=None,
                   tolerance=1.0, max_iterations=12):
    """Size minimum-mass stages (13.6) that a flown gravity turn really takes to orbit.

    The budget of Problem 13.2 sizes a vehicle for the circular speed of its orbit less
    the earth's eastward help plus an assumed loss (:func:`rocketlib.launch_delta_v`). This
    closes that loop: size the stages for the budget (:func:`rocketlib.optimal_staging`),
    give them thrusts, find the pitchover that makes the last burnout horizontal
    (:func:`pitchover_angle_for_ascent`) and fly it (:func:`simulate_ascent`). The flight
    ends short of (or beyond) circular speed at the altitude it reached by
    ``orbit_speed_margin``; size again for that much more (less), i.e. for the flown
    budget ``v_c(h_bo) + drag loss + gravity loss - rotation gain``, and repeat until the
    margin is within ``tolerance``.

    Parameters
    ----------
    isp : sequence of float
        Specific impulse per stage, stage 1 first [s].
    structural_ratio : sequence of float
        epsilon per stage, in (0, 1).
    payload_mass : float
        m_PL [kg], > 0.
    thrust_to_weight : sequence of float
        Each stage's thrust over the weight m g0 of the vehicle at its ignition, > 0; the
        first > 1. Kept as the stages are resized, so the thrusts scale with the masses.
    diameter : float
        Vehicle diameter [m].
    orbit_altitude : float, optional
        The altitude of the first budget's circular speed [m] (300 km as in Problem 13.2).
    assumed_losses : float, optional
        The first budget's drag plus gravity loss [m/s] (Problem 13.2's 2 km/s).
    launch_latitude_deg : float, optional
        Eastward launch from this latitude; None for the non-rotating earth.
    drag_coefficient, pitchover_altitude, coast_times : optional
        As for :func:`simulate_ascent`.
    tolerance : float, optional
        Accepted absolute speed margin [m/s], > 0 (1 m/s).
    max_iterations : int, optional
        Passes at most (12).

    Returns
    -------
    OrbitSizingResult
        Every pass; ``converged`` says whether the last met the tolerance.

    Raises
    ------
    ValueError
        For bad input (as the functions it calls, and for ``thrust_to_weight``).
    InfeasibleDesignError
        When a budget exceeds what these stages can give at any mass, or no pitchover
        gives a horizontal burnout.

    Examples
    --------
    >>> sizing = size_for_orbit([300.0, 350.0], structural_ratio=[0.1, 0.1],
    ...                         payload_mass=5e3, thrust_to_weight=[1.4, 1.0], diameter=4.0)
    >>> sizing.converged, abs(sizing.final.ascent.orbit_speed_margin) <= 1.0
    (True, True)
    """
    from rocketlib.orbits import launch_delta_v
    from rocketlib.staging import Stage, optimal_staging

    tw = [require_positive(f"thrust_to_weight[{i}]", x) for i, x in enumerate(thrust_to_weight)]
    if len(tw) != len(isp):
        raise ValueError(f"thrust_to_weight must have one entry per stage ({len(isp)}), got "
                         f"{len(tw)}: {list(thrust_to_weight)!r}")
    if tw[0] <= 1:
        raise ValueError(f"thrust_to_weight[0] must be > 1 to lift off, got {tw[0]}")
    tolerance = require_positive("tolerance", tolerance)
    assumed_losses = require_real("assumed_losses", assumed_losses)
    latitude = 0.0 if launch_latitude_deg is None else launch_latitude_deg
    required = launch_delta_v(orbit_altitude, latitude_deg=latitude, losses=assumed_losses)
    if launch_latitude_deg is None:  # no rotation: no credit
        required = launch_delta_v(orbit_altitude, latitude_deg=90.0, losses=assumed_losses)
    flight = dict(diameter=diameter, drag_coefficient=drag_coefficient,
                  pitchover_altitude=pitchover_altitude, coast_times=coast_times,
                  launch_latitude_deg=launch_latitude_deg)
    steps = []
    for _ in range(max_iterations):
        design = optimal_staging(required, isp=isp, structural_ratio=structural_ratio,
                                 payload_mass=payload_mass)
        stages = tuple(
            Stage(propellant_mass=float(mp), empty_mass=float(me), isp=float(i_sp),
                  thrust=float(t * m0 * G0))
            for mp, me, i_sp, t, m0 in zip(design.propellant_masses, design.empty_masses, isp,
                                           tw, design.initial_masses, strict=True)
        )
        gamma0 = pitchover_angle_for_ascent(stages, payload_mass=payload_mass, **flight)
        ascent = simulate_ascent(stages, payload_mass=payload_mass,
                                 pitchover_angle_deg=gamma0, **flight)
        losses = ascent.drag_loss + ascent.gravity_loss - ascent.rotation_gain
        steps.append(OrbitSizingStep(required_delta_v=required, design=design, stages=stages,
                                     pitchover_angle_deg=gamma0, ascent=ascent,
                                     flown_losses=losses))
        if abs(ascent.orbit_speed_margin) <= tolerance:
            return OrbitSizingResult(steps=tuple(steps), converged=True,
                                     assumed_losses=assumed_losses)
        required = ascent.circular_speed + losses  # = required - margin
    return OrbitSizingResult(steps=tuple(steps), converged=False, assumed_losses=assumed_losses)
