"""Equations of motion of a launch vehicle (13.2) and the gravity turn (Example 13.3).

Four forces act on a vehicle climbing through the air: its thrust T, pointed along the
velocity; the drag D, pointed against it; and its weight mg, pointed at the centre of
the earth. Over a spherical earth that does not turn, Newton's second law split into a
part along the path and a part across it gives

* Eq. (13.6)  dv/dt = T/m - D/m - g sin(gamma)
* Eq. (13.7)  v dgamma/dt = -(g - v^2/(R_E + h)) cos(gamma)
* Eq. (13.8)  dx/dt = R_E/(R_E + h) v cos(gamma),  dh/dt = v sin(gamma)

where gamma is the flight-path angle above the local horizontal, x the distance flown
over the ground and h the altitude. Gravity falls off as g = g0 / (1 + h/R_E)^2
(Eq. 1.36); the drag is D = q A C_D (Eq. 13.1) with q = rho v^2 / 2 and the density of
the exponential atmosphere; with constant thrust the mass falls linearly,
m = m0 - mdot t (Eq. 13.11). The drag loss (the integral of D/m) and the gravity loss
(the integral of g sin(gamma)) of Eq. (13.27) are integrated with the path.

On a gravity turn the vehicle rises straight up (gamma = 90 deg) until it passes the
pitchover altitude h_p. There its path is tipped to a slightly smaller angle gamma_0,
and from then on nothing steers it: by Eq. (13.7) gravity bends the path towards the
horizontal, the faster the slower the vehicle. :func:`simulate_gravity_turn` flies
Example 13.3's rocket this way, and :func:`pitchover_angle_for` finds the gamma_0 that
gives a wanted burnout angle.

It offers two integrators of the same equations (:mod:`rocketlib._flight`):
``"adaptive"`` (the default) is the converged solution, the DOP853 method with tight
tolerances, the pitchover found as an event rather than stepped across, and the peak of
the dynamic pressure located on the continuous solution. ``"rkf45"`` is the chapter's
own Runge-Kutta-Fehlberg 4(5) routine (:func:`rocketlib.rkf45`) with the peak taken at
its output points, as the chapter's program did: it reproduces the example's printed
table. They part in the third or fourth digit, mostly because the chapter's step control
bounds every component's error by one number scaled to the largest component (the
downrange distance, in metres), which lets the flight-path angle (in radians) wander
early in the turn, just when the path reacts most strongly to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketlib import _flight
from rocketlib._roots import brentq
from rocketlib._validation import (
    InfeasibleDesignError,
    frozen_array,
    real_values,
    require_greater,
    require_in_interval,
    require_nonnegative,
    require_positive,
    require_real,
)
from rocketlib.constants import ATM, G0, R_EARTH
from rocketlib.integrators import rkf45

_DEG = math.pi / 180


def gravity(altitude):
    """Gravitational acceleration at altitude, Eq. (1.36) as used in Example 13.3.

    Parameters
    ----------
    altitude : float or array_like
        Altitude h above the surface [m].

    Returns
    -------
    float or numpy.ndarray
        g = g0 / (1 + h/R_E)^2 [m/s^2], the inverse-square field mu / (R_E + h)^2 of
        mu = g0 R_E^2 (:data:`rocketlib.orbits.MU_MODEL`).

    Examples
    --------
    At the 300 km of a low orbit gravity is down by about a tenth:

    >>> round(gravity(300e3), 3)
    8.948
    """
    h = np.asarray(real_values("altitude", altitude))
    if np.any(h <= -R_EARTH):
        raise ValueError(f"altitude must be above the earth's centre (> -R_E), got {altitude}")
    g = _flight.gravity(h)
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

    Examples
    --------
    Near the peak of q in Example 13.3 (0.302 km/s at 9.424 km):

    >>> round(dynamic_pressure(302.0, 9424.0))
    15901
    """
    q = _flight.dynamic_pressure(real_values("speed", speed), altitude)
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

    Examples
    --------
    The section's own case, 110 m/s at 85 deg and 2 km:

    >>> round(flight_path_angle_rate(110.0, gamma_deg=85.0, altitude=2e3), 2)
    -0.44
    """
    v = require_positive("speed", speed)
    gamma_deg = require_real("gamma_deg", gamma_deg)
    if not -90 <= gamma_deg <= 90:
        raise ValueError(f"gamma_deg must be in [-90, 90], got {gamma_deg}")
    h = require_real("altitude", altitude)
    if h < 0:
        raise ValueError(f"altitude must be >= 0, got {h}")
    return _flight.GRAVITY_ONLY.turn_rates(0.0, (v, gamma_deg * _DEG, 0.0, h))[1] / _DEG


@dataclass(frozen=True, eq=False)
class TrajectoryResult:
    """A flown trajectory: Eqs. (13.6)-(13.8) integrated to the end of the last burn.

    What every flight of rocketlib gives, the gravity turn (:class:`GravityTurnResult`)
    and the staged ascent (:class:`AscentResult`) alike. SI units, angles in degrees.
    Like the other results it is frozen with read-only arrays, and two results compare
    equal only when they are the same object.

    Attributes
    ----------
    t, speed, gamma_deg, downrange, altitude : numpy.ndarray
        Time [s], speed v [m/s], flight-path angle [deg], downrange distance x
        [m] and altitude h [m] along the flight.
    dynamic_pressure : numpy.ndarray
        q = rho v^2 / 2 [Pa] at those points.
    mach : numpy.ndarray
        Mach number [-] at those points (standard-atmosphere speed of sound).
    burnout_time, burnout_speed, burnout_gamma_deg, burnout_altitude, burnout_downrange : float
        The state at the (last) burnout [s, m/s, deg, m, m] (at impact, if ``impacted``).
    drag_loss, gravity_loss : float
        The speed losses of Eq. (13.27) up to that point [m/s].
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

    def __post_init__(self):
        for name in ("t", "speed", "gamma_deg", "downrange", "altitude", "dynamic_pressure",
                     "mach"):
            object.__setattr__(self, name, frozen_array(getattr(self, name)))


@dataclass(frozen=True, eq=False)
class GravityTurnResult(TrajectoryResult):
    """A simulated gravity-turn ascent (Example 13.3): a :class:`TrajectoryResult` and more.

    Attributes
    ----------
    t, speed, gamma_deg, ..., impact_time
        Those of :class:`TrajectoryResult`; the burnout is the one burnout.
    integrator : str
        ``"adaptive"`` or ``"rkf45"``.
    """

    integrator: str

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



@dataclass(frozen=True)
class Turn:
    """What every gravity turn is given, checked: its drag, h_p [m] and gamma_0 [rad]."""

    drag_factor: float  # rho0 A C_D / 2 [kg/m]
    pitchover_altitude: float
    gamma0: float


def checked_turn(*, diameter, drag_coefficient, pitchover_altitude, pitchover_angle_deg):
    """The inputs :func:`simulate_gravity_turn` and :func:`rocketlib.simulate_ascent` share."""
    diameter = require_positive("diameter", diameter)
    drag_coefficient = require_nonnegative("drag_coefficient", drag_coefficient)
    pitchover_altitude = require_positive("pitchover_altitude", pitchover_altitude)
    pitchover_angle_deg = require_in_interval(
        "pitchover_angle_deg", pitchover_angle_deg, 0, 90, closed_high=True
    )
    return Turn(_flight.drag_factor(diameter, drag_coefficient), pitchover_altitude,
                pitchover_angle_deg * _DEG)


def _gravity_turn(m0, thrust, isp, mass_ratio, **turn):
    """Example 13.3's problem checked: its one burn phase, and the turn."""
    m0 = require_positive("m0", m0)
    thrust = require_positive("thrust", thrust)
    isp = require_positive("isp", isp)
    mass_ratio = require_greater("mass_ratio", mass_ratio, 1)
    turn = checked_turn(**turn)
    thrust_to_weight = thrust / (m0 * G0)
    if thrust_to_weight <= 1:
        raise ValueError(
            f"thrust must exceed the liftoff weight m0*g0 = {m0 * G0:.6g} N "
            f"(thrust-to-weight > 1), got {thrust} N (thrust-to-weight {thrust_to_weight:.4g})"
        )
    mdot = thrust / (isp * G0)
    burn = _flight.Phase(t_start=0.0, t_end=(m0 - m0 / mass_ratio) / mdot, m_start=m0,
                         thrust=thrust, mdot=mdot, drag_factor=turn.drag_factor)
    return burn, turn


def _simulate_rkf45(burn, turn):
    """The chapter's program: one right-hand side with the h <= h_p switch, rkf45."""
    y0 = [0.0, turn.gamma0, 0.0, 0.0, 0.0, 0.0]
    rates = _flight.chapter_rates(burn, turn.pitchover_altitude, turn.gamma0)
    t, y = rkf45(rates, (0.0, burn.t_end), y0, stop=lambda t, y: y[3] < 0)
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
    q = _flight.dynamic_pressure(v, h)
    k = int(np.argmax(q))
    above = np.flatnonzero(h > turn.pitchover_altitude)
    t_pitch = float(t[above[0]]) if above.size else float(t[-1])
    fields = _flight.trajectory_fields(t, y.T, q, (t[k], v[k], h[k]), (t[-1], y[-1]),
                                       pitchover_time=t_pitch, impact_time=impact,
                                       geopotential=True)
    return GravityTurnResult(**fields, integrator="rkf45")


def _simulate_adaptive(burn, turn):
    """The one burn phase flown by :func:`rocketlib._flight.fly`; events for pitchover, impact."""
    phases = (burn,)
    flight = _flight.fly(phases, turn.pitchover_altitude, turn.gamma0)
    t_end = flight.phase_ends[-1][0]
    t_pitch = flight.pitchover_time if flight.pitchover_time is not None else t_end
    t = np.union1d(np.linspace(0.0, t_end, _flight.N_SAMPLES),
                   [t_pitch] if t_pitch < t_end else [])
    states = _flight.sample(flight, t)
    if flight.impact_time is not None:
        states[3, -1] = 0.0
    q, max_q_point = _flight.max_q_point(flight, phases, t, states[0], states[3])
    fields = _flight.trajectory_fields(t, states, q, max_q_point, flight.phase_ends[-1],
                                       pitchover_time=t_pitch, impact_time=flight.impact_time)
    return GravityTurnResult(**fields, integrator="adaptive")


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
    burn, turn = _gravity_turn(m0, thrust, isp, mass_ratio, diameter=diameter,
                               drag_coefficient=drag_coefficient,
                               pitchover_altitude=pitchover_altitude,
                               pitchover_angle_deg=pitchover_angle_deg)
    if integrator == "adaptive":
        return _simulate_adaptive(burn, turn)
    if integrator == "rkf45":
        return _simulate_rkf45(burn, turn)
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

    Examples
    --------
    The burnout angle printed in Example 13.3, 9.154 deg, asks for the example's own
    pitchover angle:

    >>> from rocketlib.examples import EXAMPLE_13_3
    >>> round(pitchover_angle_for(9.154, **EXAMPLE_13_3.vehicle_inputs()), 3)
    89.85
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
