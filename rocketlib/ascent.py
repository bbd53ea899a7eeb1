"""A staged vehicle flown along the gravity turn, over a turning earth if asked (beyond 13.2).

Example 13.3 flies one stage. A launcher to orbit has several, fired one after the other
(the tandem stacks of Sections 13.5-13.6), and may coast between them. The flight is the
same gravity turn of Eqs. (13.6)-(13.8): straight up to the pitchover altitude, tipped to
gamma_0 there, then bent over by gravity alone. At each burnout the empty stage is
dropped, the mass steps down, and the next stage lights (after its coast, if any) with
its own thrust and mass flow T / (Isp g0) (Eq. 13.20).

:func:`simulate_ascent` flies such a stack and keeps, for each stage, its burnout state
and its share of the drag and gravity losses of Eq. (13.27). It then asks the question a
launch has to answer: is the vehicle at the end of its last burn going as fast as a
circular orbit at that altitude demands, and is it flying level? The speed that matters
for the orbit is the one in space, so with a launch latitude the earth's eastward spin is
added (the credit the chapter's budget takes for it, Problem 13.2) and the equations gain
the terms of a turning frame. The verdict is the orbit the last burnout is on
(:func:`rocketlib.osculating_orbit`), judged in the field the equations integrate, mu =
g0 R_E^2 (:data:`rocketlib.orbits.MU_MODEL`): an orbit when its perigee clears a stated
altitude. :func:`pitchover_angle_for_ascent` finds the gamma_0 that makes the last burnout
level.

:func:`fly_to_orbit` flies a mission to a stated circular orbit: the last stage is cut off
when the apogee of the orbit it is on reaches the orbit's altitude, the vehicle coasts up
to that apogee, and the propellant left in the last stage circularises it there.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from rocketlib import _flight
from rocketlib._roots import brentq
from rocketlib._validation import (
    InfeasibleDesignError,
    require_in_interval,
    require_nonnegative,
    require_real,
)
from rocketlib.constants import G0, R_EARTH
from rocketlib.orbits import (
    MIN_PERIGEE_ALTITUDE,
    MU_MODEL,
    OMEGA_EARTH,
    OsculatingOrbit,
    circular_orbit_speed,
    hohmann_completion,
    osculating_orbit,
)
from rocketlib.staging import checked_coasts, checked_stages
from rocketlib.tables import fixed
from rocketlib.thrust import exhaust_velocity
from rocketlib.trajectory import TrajectoryResult, checked_turn

_DEG = math.pi / 180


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
class AscentResult(TrajectoryResult):
    """A staged vehicle flown along a gravity turn (:func:`simulate_ascent`). SI, degrees.

    A :class:`~rocketlib.TrajectoryResult` whose burnout is the last stage's, with the
    stages and the comparison with orbit added. Speeds and flight-path angles are
    relative to the earth (and its air); with a launch latitude they are those of the
    rotating frame, and the ``*_inertial_*`` values give the speed in space.

    Attributes
    ----------
    t, speed, gamma_deg, ..., impact_time
        Those of :class:`~rocketlib.TrajectoryResult`, over the whole flight.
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
        sqrt(mu / (R_E + h_bo)) with mu = g0 R_E^2 (:data:`rocketlib.orbits.MU_MODEL`, the
        field of the equations of motion), the circular speed at the burnout altitude [m/s].
    orbit_speed_margin : float
        ``burnout_inertial_speed - circular_speed`` [m/s]. It says how far the speed is
        from that of a circle through the burnout point, not whether the vehicle is in
        orbit: ``orbit`` does.
    orbit : OsculatingOrbit or None
        The orbit the vehicle is on at the last burnout (in the field mu = g0 R_E^2);
        None if it fell back to the ground.
    min_perigee_altitude : float
        The lowest perigee accepted as an orbit by ``in_orbit`` [m].
    """

    stages: tuple[AscentStage, ...]
    separation_times: tuple[float, ...]
    ideal_delta_v: float
    launch_latitude_deg: float | None
    rotation_gain: float
    burnout_inertial_speed: float
    burnout_inertial_gamma_deg: float
    circular_speed: float
    orbit_speed_margin: float
    orbit: OsculatingOrbit | None
    min_perigee_altitude: float

    @property
    def in_orbit(self):
        """True for a burnout orbit that is an ellipse with perigee >= ``min_perigee_altitude``."""
        return (not self.impacted and self.orbit.bound
                and self.orbit.perigee_altitude >= self.min_perigee_altitude)

    @property
    def _spin(self):
        """Omega = omega_E cos(latitude) about the normal of the flight plane [rad/s]."""
        if self.launch_latitude_deg is None:
            return 0.0
        return OMEGA_EARTH * math.cos(self.launch_latitude_deg * _DEG)

    @property
    def inertial_speed(self):
        """Speed in a non-rotating frame at the sample times [m/s] (``speed`` + the ground's)."""
        if not self._spin:  # no rotation: the relative speed, exactly
            return np.array(self.speed, dtype=float)
        gamma, r = self.gamma_deg * _DEG, R_EARTH + self.altitude
        return np.hypot(self.speed * np.cos(gamma) + self._spin * r, self.speed * np.sin(gamma))

    @property
    def inertial_gamma_deg(self):
        """Flight-path angle in a non-rotating frame at the sample times [deg]."""
        if not self._spin:  # no rotation: the relative angle, exactly
            return np.array(self.gamma_deg, dtype=float)
        gamma, r = self.gamma_deg * _DEG, R_EARTH + self.altitude
        return np.arctan2(self.speed * np.sin(gamma),
                          self.speed * np.cos(gamma) + self._spin * r) / _DEG

    def summary(self):
        """Per stage and at the end, in km, km/s and degrees (explicit formats)."""
        lines = ["stage burnout: t [s]  h [km]  x [km]  v [km/s]  gamma [deg]",
                 "                 drag loss [km/s]  gravity loss [km/s]"]

        for i, s in enumerate(self.stages, start=1):
            lines.append(
                f"{i:5d} {s.burnout_time:14.1f} {s.burnout_altitude / 1e3:7.1f} "
                f"{s.burnout_downrange / 1e3:7.1f} {s.burnout_speed / 1e3:9.3f} "
                f"{fixed(s.burnout_gamma_deg, 3):>12}"
            )
            lines.append(f"{'':17}{fixed(s.drag_loss / 1e3, 3):>16} "
                         f"{fixed(s.gravity_loss / 1e3, 3):>20}")
        margin = fixed(self.orbit_speed_margin, 1)
        lines.append(f"in space {self.burnout_inertial_speed / 1e3:.3f} km/s at "
                     f"{fixed(self.burnout_inertial_gamma_deg, 3)} deg, circular "
                     f"{self.circular_speed / 1e3:.3f} km/s "
                     f"({margin if margin.startswith('-') else '+' + margin} m/s)")
        if self.orbit is not None:
            o = self.orbit
            apogee = f"{o.apogee_altitude / 1e3:.0f}" if o.bound else "(unbound)"
            verdict = ("an orbit" if self.in_orbit else
                       f"not an orbit: perigee below {self.min_perigee_altitude / 1e3:.0f} km"
                       if o.bound else "not an orbit: it escapes")
            lines.append(f"orbit {o.perigee_altitude / 1e3:.0f} x {apogee} km, "
                         f"e = {o.eccentricity:.4f}: {verdict}")
        if self.impacted:
            lines.insert(0, f"Fell back to the ground at t = {self.impact_time:.1f} s.")
        return "\n".join(lines)


def simulate_ascent(stages, *, payload_mass, diameter, drag_coefficient=0.5,
                    pitchover_altitude=130.0, pitchover_angle_deg=89.85, coast_times=None,
                    launch_latitude_deg=None, min_perigee_altitude=MIN_PERIGEE_ALTITUDE):
    """Fly a tandem-staged vehicle along a gravity turn, stage after stage, to last burnout.

    The chapter's model of Example 13.3 (Eqs. 13.6-13.8 with the losses of 13.27), for
    several stages: stage 1 burns with everything above it; at its burnout its empty mass
    is dropped, the rest coasts ``coast_times[0]`` seconds (thrust off), stage 2 ignites,
    and so on. Each stage has a constant thrust and mass flow, tied by T = mdot Isp g0
    (Eq. 13.20).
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
    equatorial launch) this is exact. Off the equator the spin's other component,
    omega_E sin(phi), and the centrifugal pull toward the equator would swing the
    path's azimuth on a spherical earth while its horizontal speed is still small; the
    model assumes the vehicle holds its azimuth (steered, and with the plumb-line
    vertical of the real earth, which takes up most of that sideways pull).

    **The verdict** is in the field that the equations integrate, mu = g0 R_E^2
    (:data:`rocketlib.orbits.MU_MODEL`): the circular speed at burnout, and the orbit
    the burnout state is on (:func:`rocketlib.osculating_orbit`); ``in_orbit`` asks
    that its perigee clear ``min_perigee_altitude``.

    Parameters
    ----------
    stages : sequence of Stage
        Firing order, stage 1 first; each with its engine, a ``thrust`` [N] or an ``mdot``
        [kg/s]. Stage 1 must out-pull the liftoff weight; an upper stage may pull less
        than its weight.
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
    min_perigee_altitude : float, optional
        The lowest perigee that ``in_orbit`` accepts [m], >= 0
        (:data:`rocketlib.orbits.MIN_PERIGEE_ALTITUDE`, 150 km).

    Returns
    -------
    AscentResult
        The trajectory, the per-stage burnouts and losses, the Delta-v budget, the
        burnout orbit and the comparison with circular speed. A vehicle that falls back to
        the ground is not an error: ``impacted`` is then True.

    Raises
    ------
    ValueError
        For impossible input, including a stage without its engine or a liftoff
        thrust-to-weight <= 1.
    InfeasibleDesignError
        When the speed falls to zero in flight: the path turns over too fast, or a coast
        lasts past the top of a climb.

    Examples
    --------
    >>> from rocketlib import Stage
    >>> stages = [Stage(propellant_mass=2e5, empty_mass=2e4, isp=300.0, thrust=4.4e6),
    ...           Stage(propellant_mass=4e4, empty_mass=4e3, isp=350.0, thrust=6e5)]
    >>> r = simulate_ascent(stages, payload_mass=5e3, diameter=4.0)
    >>> len(r.stages), r.burnout_time > r.separation_times[0]
    (2, True)
    """
    plan = _plan(stages, payload_mass=payload_mass, diameter=diameter,
                 drag_coefficient=drag_coefficient, pitchover_altitude=pitchover_altitude,
                 pitchover_angle_deg=pitchover_angle_deg, coast_times=coast_times,
                 launch_latitude_deg=launch_latitude_deg)
    min_perigee_altitude = require_nonnegative("min_perigee_altitude", min_perigee_altitude)
    return _result(plan, _flight.fly(plan.phases, plan.turn.pitchover_altitude, plan.turn.gamma0),
                   min_perigee_altitude)


@dataclass(frozen=True)
class _Plan:
    """A checked vehicle as the phases of its flight (see :func:`_plan`)."""

    turn: object  # trajectory.checked_turn's result
    phases: tuple[_flight.Phase, ...]
    burn_phase: tuple[int, ...]  # the index in ``phases`` of each stage's burn
    ideal: tuple[float, ...]  # c ln(m_ignition / m_burnout) of each stage
    omega: float
    launch_latitude_deg: float | None


def _plan(stages, *, payload_mass, diameter, drag_coefficient, pitchover_altitude,
          pitchover_angle_deg, coast_times, launch_latitude_deg):
    """Check the input of a staged ascent and lay out its phases (coasts and burns)."""
    stages = checked_stages(stages, flown=True)
    payload_mass = require_nonnegative("payload_mass", payload_mass)
    turn = checked_turn(diameter=diameter, drag_coefficient=drag_coefficient,
                        pitchover_altitude=pitchover_altitude,
                        pitchover_angle_deg=pitchover_angle_deg)
    coasts = checked_coasts(coast_times, len(stages) - 1)
    if launch_latitude_deg is None:
        omega = 0.0
    else:
        launch_latitude_deg = require_real("launch_latitude_deg", launch_latitude_deg)
        if not -90 <= launch_latitude_deg <= 90:
            raise ValueError(f"launch_latitude_deg must be in [-90, 90], got {launch_latitude_deg}")
        omega = OMEGA_EARTH * math.cos(launch_latitude_deg * _DEG)

    m0 = payload_mass + math.fsum(s.loaded_mass for s in stages)
    liftoff_thrust = stages[0].engine()[0]
    if liftoff_thrust <= m0 * G0:
        raise ValueError(
            f"stages[0].thrust must exceed the liftoff weight m0*g0 = {m0 * G0:.6g} N "
            f"(thrust-to-weight > 1), got {liftoff_thrust} N (thrust-to-weight "
            f"{liftoff_thrust / (m0 * G0):.4g})"
        )
    phases, burn_phase, ideal = [], [], []
    t, m = 0.0, m0
    for i, stage in enumerate(stages):
        if i and coasts[i - 1] > 0:
            phases.append(_flight.Phase(t_start=t, t_end=t + coasts[i - 1], m_start=m,
                                        thrust=0.0, mdot=0.0, drag_factor=turn.drag_factor,
                                        omega=omega))
            t += coasts[i - 1]
        thrust, mdot = stage.engine()
        t_bo = t + stage.propellant_mass / mdot
        burn_phase.append(len(phases))
        phases.append(_flight.Phase(t_start=t, t_end=t_bo, m_start=m, thrust=thrust,
                                    mdot=mdot, drag_factor=turn.drag_factor, omega=omega))
        ideal.append(exhaust_velocity(stage.isp) * math.log(m / (m - stage.propellant_mass)))
        t, m = t_bo, m - stage.propellant_mass - stage.empty_mass
    return _Plan(turn=turn, phases=tuple(phases), burn_phase=tuple(burn_phase),
                 ideal=tuple(ideal), omega=omega, launch_latitude_deg=launch_latitude_deg)


def _inertial(state, omega):
    """(r, inertial speed, inertial flight-path angle [rad]) of a state (v, gamma, x, h, ...)."""
    v, gamma, r = state[0], state[1], R_EARTH + state[3]
    if not omega:  # no rotation: the state in space is the relative one, exactly (not to rounding)
        return r, v, gamma
    v_east, v_up = v * math.cos(gamma) + omega * r, v * math.sin(gamma)
    return r, math.hypot(v_east, v_up), math.atan2(v_up, v_east)


def _result(plan, flight, min_perigee_altitude):
    """The :class:`AscentResult` of a flown plan."""
    phases, burn_phase, ideal, omega = plan.phases, plan.burn_phase, plan.ideal, plan.omega
    t_end = flight.phase_ends[-1][0]
    t_pitch = flight.pitchover_time if flight.pitchover_time is not None else t_end
    flown = [i for i, p in enumerate(burn_phase) if p < len(flight.phase_ends)]
    marks = [t_pitch] + [phases[p].t_start for p in burn_phase] + [
        flight.phase_ends[burn_phase[i]][0] for i in flown]
    marks = [x for x in marks if 0 < x < t_end]
    times = np.union1d(np.linspace(0.0, t_end, _flight.N_SAMPLES), marks)
    states = _flight.sample(flight, times)
    if flight.impact_time is not None:
        states[3, -1] = 0.0
    q, max_q_point = _flight.max_q_point(flight, phases, times, states[0], states[3])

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
    r_bo, v_inertial, gamma_inertial = _inertial(y_end, omega)
    h_bo = r_bo - R_EARTH
    gain = v_inertial - y_end[0] + (y_end[6] if omega else 0.0)
    v_circ = circular_orbit_speed(h_bo, mu=MU_MODEL)
    orbit = None if flight.impact_time is not None else osculating_orbit(
        h_bo, speed=v_inertial, flight_path_angle_deg=gamma_inertial / _DEG, mu=MU_MODEL)
    return AscentResult(
        **_flight.trajectory_fields(times, states, q, max_q_point, flight.phase_ends[-1],
                                    pitchover_time=t_pitch, impact_time=flight.impact_time),
        stages=tuple(per_stage),
        separation_times=tuple(s.burnout_time for s in per_stage[:-1]),
        ideal_delta_v=math.fsum(s.ideal_delta_v for s in per_stage),
        launch_latitude_deg=plan.launch_latitude_deg, rotation_gain=gain,
        burnout_inertial_speed=v_inertial,
        burnout_inertial_gamma_deg=gamma_inertial / _DEG,
        circular_speed=v_circ, orbit_speed_margin=v_inertial - v_circ,
        orbit=orbit, min_perigee_altitude=min_perigee_altitude,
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

    def angle(gamma0_deg):
        """Inertial burnout angle; None where the flight ends on the ground or stalls."""
        try:
            r = simulate_ascent(stages, payload_mass=payload_mass,
                                pitchover_angle_deg=gamma0_deg, **flight)
        except InfeasibleDesignError:
            return None
        return None if r.impacted else r.burnout_inertial_gamma_deg

    return _aim(angle, target, "the last burnout")


def _aim(angle, target, where):
    """The pitchover angle [deg] at which ``angle(gamma0_deg)`` (a flight-path angle [deg] at
    ``where``, or None for a flight that falls back or stalls) equals ``target``."""

    def miss(gamma0_deg):
        value = angle(gamma0_deg)
        return None if value is None else value - target

    # The steep end of the bracket: near 90 deg with the earth turning, the Coriolis term
    # tips a nearly vertical path over backwards (to the west), so step down from 90 deg to
    # the first pitchover angle that ends steeper than wanted.
    for high in (90.0 - 1e-9, 89.99, 89.95, 89.9, 89.8, 89.5, 89.0, 88.0, 85.0, 80.0):
        miss_high = miss(high)
        if miss_high is not None and miss_high > 0:
            break
    else:
        raise InfeasibleDesignError(
            f"a flight-path angle of {target} deg at {where} cannot be reached: no pitchover "
            "angle from 80 to 90 deg gives a steeper one in flight"
        )
    # Bisect from a pitchover that falls short (or crashes) to one that is steep enough,
    # until the lower end flies and ends below the target; then a root search.
    low, miss_low = 1e-9, miss(1e-9)
    while miss_low is None or miss_low > 0:
        if miss_low is not None:  # flies, but still too steep: no angle is low enough
            raise InfeasibleDesignError(
                f"a flight-path angle of {target} deg at {where} cannot be reached: with "
                f"pitchover at {low} deg it is still {miss_low + target:.4f} deg"
            )
        mid = 0.5 * (low + high)
        miss_mid = miss(mid)
        if miss_mid is not None and miss_mid > 0:
            high, miss_high = mid, miss_mid
        else:
            low, miss_low = mid, miss_mid
            if miss_low is None and high - low < 1e-9:
                raise InfeasibleDesignError(
                    f"a flight-path angle of {target} deg at {where} cannot be reached: "
                    f"every pitchover angle below {high:.9f} deg falls back before it, and "
                    f"that one gives {miss_high + target:.4f} deg"
                )

    return brentq(miss, low, high, xtol=1e-12, rtol=1e-12)


# ---------------------------------------------------------------------------------------------
# To a stated circular orbit: cut off at the apogee wanted, coast up, circularise
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class OrbitInsertion:
    """A staged ascent flown into a stated circular orbit (:func:`fly_to_orbit`). SI, degrees.

    The engines are shut down as soon as the apogee of the orbit the vehicle is on reaches
    the target altitude, with the pitchover aimed so that this cutoff is level in space (so
    that the cutoff point is the transfer orbit's perigee). The vehicle coasts up to that
    apogee, and there the propellant it kept (the rest of the stage that was burning, and
    any stage not yet lit) is burned at once (an impulsive burn) to circular speed. The
    coast is a Kepler orbit in the field mu = g0 R_E^2; the thin air of the model above the
    cutoff is left out.

    A vehicle whose apogee never reaches the target burns all its stages, the last burnout
    level, and falls short by the Delta-v that a Hohmann transfer would still need from
    there (:func:`rocketlib.hohmann_completion`).

    With ``climb_loss`` defined below, the ideal speed gain of all the stages splits as
    ``sum c_i ln n_i = v_c(target) + drag_loss + gravity_loss + climb_loss
    - rotation_gain + margin``: the budget of Problem 13.2 (``v_c - v_rot + losses``)
    term by term.

    Attributes
    ----------
    ascent : AscentResult
        The powered flight up to the cutoff: the stages fired so far, the one cut off with
        its kept propellant carried as mass, the stages not yet lit as part of the payload.
        ``ascent.orbit`` is the transfer orbit.
    pitchover_angle_deg : float
        The aimed pitchover angle gamma_0 [deg].
    orbit_altitude : float
        The target circular orbit's altitude [m].
    cutoff_stage : int
        The stage burning at cutoff, 1 for the first.
    reserve_propellant_mass : float
        Propellant kept at cutoff, in that stage and the stages after it [kg] (0 if the
        vehicle burned out short of the target).
    reserve_delta_v : float
        What the kept propellant gives at apogee, burned stage by stage: c ln(m_cutoff /
        m_dry) for the stage cut off, then c_i ln n_i for each stage after it [m/s].
    delta_v_needed : float
        What the burn at apogee must give, v_c(target) minus the apogee speed [m/s] (for a
        vehicle that falls short, the whole Hohmann completion from its burnout).
    margin : float
        ``reserve_delta_v - delta_v_needed`` [m/s]: >= 0 means the vehicle ends in the
        circular orbit (with that much to spare), < 0 by how much it falls short.
    climb_loss : float
        The speed traded for height on the coast: the cutoff speed less the apogee speed
        [m/s], ``v_I,cutoff + delta_v_needed - v_c(target)`` (the gravity loss of the coast).
    coast_time : float
        From the cutoff to the apogee [s] (for a vehicle that falls short: half the period
        of the Hohmann ellipse that would complete it).
    """

    ascent: AscentResult
    pitchover_angle_deg: float
    orbit_altitude: float
    cutoff_stage: int
    reserve_propellant_mass: float
    reserve_delta_v: float
    delta_v_needed: float
    margin: float
    climb_loss: float
    coast_time: float

    @property
    def transfer_orbit(self) -> OsculatingOrbit:
        """The orbit from the cutoff up to the target altitude (``ascent.orbit``)."""
        return self.ascent.orbit

    @property
    def reached(self) -> bool:
        """True when the apogee reached the target before the last stage burned out."""
        return self.reserve_propellant_mass > 0

    @property
    def in_orbit(self) -> bool:
        """True when the burn at apogee completes the circular orbit (``margin >= 0``)."""
        return self.margin >= 0

    @property
    def circular_speed(self) -> float:
        """v_c of the target orbit in the field mu = g0 R_E^2 [m/s]."""
        return circular_orbit_speed(self.orbit_altitude, mu=MU_MODEL)

    @property
    def gross_losses(self) -> float:
        """drag + gravity (powered, Eq. 13.27) + climb loss [m/s]: Problem 13.2's "losses"."""
        return self.ascent.drag_loss + self.ascent.gravity_loss + self.climb_loss

    @property
    def net_losses(self) -> float:
        """``gross_losses`` less the earth's help ``ascent.rotation_gain`` [m/s]."""
        return self.gross_losses - self.ascent.rotation_gain

    @property
    def ideal_delta_v(self) -> float:
        """sum c_i ln n_i of all the stages: the flight to cutoff and the burn at apogee [m/s]."""
        return self.ascent.ideal_delta_v + self.reserve_delta_v

    def summary(self):
        """The cutoff, the transfer orbit and the burn at apogee (explicit formats)."""
        a, o = self.ascent, self.transfer_orbit
        kept = (f"stage {self.cutoff_stage} cut off, {self.reserve_propellant_mass:,.0f} kg "
                "of propellant kept" if self.reached else
                "burned out short of the apogee wanted")
        lines = [
            f"cutoff at t = {a.burnout_time:.1f} s, h = {a.burnout_altitude / 1e3:.1f} km, "
            f"{a.burnout_inertial_speed / 1e3:.3f} km/s in space: {kept}",
            f"transfer orbit {o.perigee_altitude / 1e3:.1f} x {o.apogee_altitude / 1e3:.1f} km, "
            f"coast {self.coast_time / 60:.1f} min",
            f"burn at {self.orbit_altitude / 1e3:.0f} km: needs {self.delta_v_needed:.1f} m/s, "
            f"has {self.reserve_delta_v:.1f} m/s: margin {fixed(self.margin, 1)} m/s "
            f"({'in orbit' if self.in_orbit else 'short'})",
        ]
        return "\n".join(lines)


def fly_to_orbit(stages, *, payload_mass, orbit_altitude, diameter, drag_coefficient=0.5,
                 pitchover_altitude=130.0, coast_times=None, launch_latitude_deg=None,
                 min_perigee_altitude=MIN_PERIGEE_ALTITUDE):
    """Fly a staged vehicle into a circular orbit: cutoff, coast to apogee, circularise.

    A gravity turn cannot choose the height at which it levels off, so a mission to a
    stated orbit is flown as launchers fly it: the stages burn as in
    :func:`simulate_ascent`, the engines are shut down as soon as the apogee of the orbit
    the vehicle is on (:func:`rocketlib.osculating_orbit`, in the field mu = g0 R_E^2
    the equations integrate) reaches ``orbit_altitude``, and the pitchover angle is aimed
    so that this cutoff is level in space. The vehicle then coasts half an orbit up to
    that apogee, where the propellant it kept is burned at once to circular speed. Taking
    this burn as impulsive, on a Kepler coast, is our idealisation: a burn of a few tens
    of m/s lasts seconds, and above the cutoff the model's air is thinner than a
    ten-millionth of its sea-level density.

    Parameters
    ----------
    stages, payload_mass, diameter, drag_coefficient, pitchover_altitude, coast_times, \
launch_latitude_deg
        As for :func:`simulate_ascent` (the pitchover angle is solved for).
    orbit_altitude : float
        Altitude of the target circular orbit [m], >= ``min_perigee_altitude``.
    min_perigee_altitude : float, optional
        The lowest perigee called an orbit [m] (150 km); passed on to the ascent's
        ``in_orbit`` (the transfer orbit's perigee is the cutoff point, which the vehicle
        leaves behind as it climbs).

    Returns
    -------
    OrbitInsertion
        The flight to cutoff, the transfer orbit, the burn at apogee and the margin.

    Raises
    ------
    ValueError
        For impossible input, as :func:`simulate_ascent`.
    InfeasibleDesignError
        When no pitchover gives a level cutoff.

    Examples
    --------
    >>> from rocketlib import Stage
    >>> stages = [Stage(propellant_mass=2e5, empty_mass=2e4, isp=300.0, thrust=4.4e6),
    ...           Stage(propellant_mass=4e4, empty_mass=4e3, isp=350.0, thrust=6e5)]
    >>> shot = fly_to_orbit(stages, payload_mass=1e3, orbit_altitude=300e3, diameter=4.0)
    >>> shot.cutoff_stage, round(shot.transfer_orbit.apogee_altitude / 1e3, 3)
    (2, 300.0)
    >>> abs(shot.ascent.burnout_inertial_gamma_deg) < 1e-6
    True
    """
    min_perigee_altitude = require_nonnegative("min_perigee_altitude", min_perigee_altitude)
    target = require_real("orbit_altitude", orbit_altitude)
    if target < min_perigee_altitude:
        raise ValueError(f"orbit_altitude must be >= min_perigee_altitude = "
                         f"{min_perigee_altitude}, got {target}")
    plan = _plan(stages, payload_mass=payload_mass, diameter=diameter,
                 drag_coefficient=drag_coefficient, pitchover_altitude=pitchover_altitude,
                 pitchover_angle_deg=90.0, coast_times=coast_times,
                 launch_latitude_deg=launch_latitude_deg)
    stages = checked_stages(stages, flown=True)
    coasts = checked_coasts(coast_times, len(stages) - 1)

    def cutoff(flight):
        """(stage index, t, state) where the apogee first reaches the target, or
        (None, t, state) at the last burnout if it never does."""
        def state(t):
            return _flight.sample(flight, np.array([t]))[:, 0]

        def above(t):
            r, v, gamma = _inertial(state(t), plan.omega)
            if v == 0:  # at rest on the pad (no rotation): the apogee is where it stands
                return r - R_EARTH - target
            o = osculating_orbit(r - R_EARTH, speed=v, flight_path_angle_deg=gamma / _DEG,
                                 mu=MU_MODEL)
            return (o.apogee_altitude if o.bound else math.inf) - target

        for i, k in enumerate(plan.burn_phase):
            t0, t1 = plan.phases[k].t_start, flight.phase_ends[k][0]
            if above(t1) >= 0:
                if above(t0) >= 0:
                    return i, t0, state(t0)

                t_cut = brentq(above, t0, t1, xtol=1e-9, rtol=1e-14)
                return i, t_cut, state(t_cut)
        return None, flight.phase_ends[-1][0], flight.phase_ends[-1][1]

    def fly(gamma0_deg):
        """The flight with this pitchover, or None if it falls back or stalls."""
        try:
            flight = _flight.fly(plan.phases, plan.turn.pitchover_altitude, gamma0_deg * _DEG)
        except InfeasibleDesignError:
            return None
        if flight.impact_time is not None or len(flight.phase_ends) < len(plan.phases):
            return None
        return flight

    def angle(gamma0_deg):
        flight = fly(gamma0_deg)
        if flight is None:
            return None
        return _inertial(cutoff(flight)[2], plan.omega)[2] / _DEG

    gamma0 = _aim(angle, 0.0, f"the cutoff for an apogee of {target / 1e3:g} km")
    cut, t_cut, _ = cutoff(fly(gamma0))
    k = len(stages) - 1 if cut is None else cut
    burning = plan.phases[plan.burn_phase[k]]
    stage = stages[k]
    burned = stage.propellant_mass if cut is None else min(
        burning.mdot * (t_cut - burning.t_start), stage.propellant_mass)
    if burned <= 0:
        raise InfeasibleDesignError(
            f"the apogee reaches {target / 1e3:g} km before stage {k + 1} lights, in its "
            "coast: this vehicle would not need that stage's propellant"
        )
    kept = stage.propellant_mass - burned
    later = stages[k + 1:]
    flown = [*stages[:k], dataclasses.replace(stage, propellant_mass=burned,
                                              empty_mass=stage.empty_mass + kept)]
    ascent = simulate_ascent(flown, payload_mass=payload_mass + math.fsum(
                                 s.loaded_mass for s in later),
                             diameter=diameter, drag_coefficient=drag_coefficient,
                             pitchover_altitude=pitchover_altitude, pitchover_angle_deg=gamma0,
                             coast_times=coasts[:k], launch_latitude_deg=launch_latitude_deg,
                             min_perigee_altitude=min_perigee_altitude)
    v_cut, h_cut, orbit = ascent.burnout_inertial_speed, ascent.burnout_altitude, ascent.orbit
    v_target = circular_orbit_speed(target, mu=MU_MODEL)
    if cut is not None:
        # the kept propellant, burned at apogee stage by stage
        m = burning.m_start - burned
        reserve_dv = exhaust_velocity(stage.isp) * math.log(m / (m - kept))
        m -= kept + stage.empty_mass
        for s in later:
            reserve_dv += exhaust_velocity(s.isp) * math.log(m / (m - s.propellant_mass))
            m -= s.loaded_mass
        needed = v_target - orbit.apogee_speed
        coast = orbit.time_to_apogee
    else:  # burned out level below the target apogee: what a Hohmann transfer still needs
        reserve_dv = 0.0
        needed = hohmann_completion(h_cut, speed=v_cut, orbit_altitude=target, mu=MU_MODEL)
        coast = math.pi * math.sqrt(((2 * R_EARTH + h_cut + target) / 2) ** 3 / MU_MODEL)
    return OrbitInsertion(
        ascent=ascent, pitchover_angle_deg=gamma0, orbit_altitude=target, cutoff_stage=k + 1,
        reserve_propellant_mass=0.0 if cut is None else kept + math.fsum(
            s.propellant_mass for s in later),
        reserve_delta_v=reserve_dv, delta_v_needed=needed, margin=reserve_dv - needed,
        climb_loss=v_cut + needed - v_target, coast_time=coast)
