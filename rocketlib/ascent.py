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
the terms of a turning frame. :func:`pitchover_angle_for_ascent` finds the gamma_0 that
makes the last burnout level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketlib import _flight
from rocketlib._validation import (
    InfeasibleDesignError,
    require_in_interval,
    require_nonnegative,
    require_real,
)
from rocketlib.constants import G0, R_EARTH
from rocketlib.integrators import bracketed_root
from rocketlib.orbits import MU_EARTH, OMEGA_EARTH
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
        sqrt(mu / (R_E + h_bo)), the circular orbit speed at the burnout altitude [m/s].
    orbit_speed_margin : float
        ``burnout_inertial_speed - circular_speed`` [m/s]: >= 0 with a horizontal
        burnout means the vehicle is in orbit; < 0 says by how much it is short.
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

    @property
    def in_orbit(self):
        """True for a horizontal last burnout (abs(gamma) < 0.01 deg) at or above circular speed."""
        return (not self.impacted and abs(self.burnout_inertial_gamma_deg) < 0.01
                and self.orbit_speed_margin >= 0)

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
        verdict = ("in orbit" if self.in_orbit else
                   f"{margin if margin.startswith('-') else '+' + margin} m/s against it")
        lines.append(f"in space {self.burnout_inertial_speed / 1e3:.3f} km/s, circular "
                     f"{self.circular_speed / 1e3:.3f} km/s: {verdict}")
        if self.impacted:
            lines.insert(0, f"Fell back to the ground at t = {self.impact_time:.1f} s.")
        return "\n".join(lines)


def simulate_ascent(stages, *, payload_mass, diameter, drag_coefficient=0.5,
                    pitchover_altitude=130.0, pitchover_angle_deg=89.85, coast_times=None,
                    launch_latitude_deg=None):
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
    equatorial launch) this is exact.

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

    Returns
    -------
    AscentResult
        The trajectory, the per-stage burnouts and losses, the Delta-v budget and the
        comparison with circular speed. A vehicle that falls back to the ground is not an
        error: ``impacted`` is then True.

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

    flight = _flight.fly(tuple(phases), turn.pitchover_altitude, turn.gamma0)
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
    v_bo, gamma_bo, h_bo = y_end[0], y_end[1], y_end[3]
    r_bo = R_EARTH + h_bo
    v_east, v_up = v_bo * math.cos(gamma_bo) + omega * r_bo, v_bo * math.sin(gamma_bo)
    v_inertial = math.hypot(v_east, v_up)
    gain = v_inertial - v_bo + (y_end[6] if omega else 0.0)
    v_circ = math.sqrt(MU_EARTH / r_bo)
    return AscentResult(
        **_flight.trajectory_fields(times, states, q, max_q_point, flight.phase_ends[-1],
                                    pitchover_time=t_pitch, impact_time=flight.impact_time),
        stages=tuple(per_stage),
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
    return bracketed_root(miss, low, high, xtol=1e-12, rtol=1e-12)
