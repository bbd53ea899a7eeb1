"""The unchecked core of a powered flight: Eqs. (13.6)-(13.8) once, its phases and samples.

Everything that flies a vehicle along a path (:func:`rocketlib.simulate_gravity_turn`, in
both of its integrators, and :func:`rocketlib.simulate_ascent`) comes through here. Nothing
in this module checks its input: the public functions do that, then build the phases and
call in.

A flight is a chain of :class:`Phase` objects, each with a constant thrust and mass flow
(both zero on a coast). Within a phase the state is integrated in one of two layouts:

* vertical, before the pitchover: (v, h, drag loss, gravity loss), the flight-path angle
  held at 90 deg, so Eq. (13.8) reduces to dh/dt = v and Eq. (13.7) is not integrated;
* turning, from the pitchover on: (v, gamma, x, h, drag loss, gravity loss), all of
  Eqs. (13.6)-(13.8) with the two loss integrands of Eq. (13.27) alongside.

A phase may also carry the spin of the earth about the normal of the flight plane; its
rates then gain the centrifugal and Coriolis terms of the turning frame. Units are SI and
the flight-path angle is in radians throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketlib._roots import brentq
from rocketlib._validation import InfeasibleDesignError
from rocketlib.atmosphere import density, mach_number
from rocketlib.constants import G0, R_EARTH, RHO0, SCALE_HEIGHT
from rocketlib.integrators import DenseSolution, dop853

_DEG = math.pi / 180

N_SAMPLES = 400
"""Evenly spaced output times of a flown trajectory (the phase ends are added to them)."""

_RTOL = 1e-10
# Absolute tolerances of (v [m/s], gamma [rad], x [m], h [m], drag loss, gravity loss [m/s]).
_ATOL = (1e-6, 1e-9, 1e-3, 1e-3, 1e-6, 1e-6)
# The altitude while still vertical, below the pitchover altitude (130 m): the turn is most
# sensitive to the state at pitchover, so it is held to a nanometre.
_ATOL_VERTICAL_H = 1e-9


def gravity(h):
    """g0 / (1 + h/R_E)^2, Eq. (1.36), for a float or an array h [m]; unchecked.

    The field of mu = g0 R_E^2, :data:`rocketlib.orbits.MU_MODEL`.
    """
    return G0 / (1 + h / R_EARTH) ** 2


def dynamic_pressure(v, h):
    """q = rho v^2 / 2 [Pa] in the exponential atmosphere, for floats or arrays v [m/s], h [m]."""
    return 0.5 * density(h) * (v * v)


def drag_factor(diameter, drag_coefficient):
    """rho0 A C_D / 2 [kg/m] with A = pi d^2 / 4: the drag of Eq. (13.1) is this e^(-h/h0) v^2."""
    return 0.5 * RHO0 * math.pi * diameter**2 / 4 * drag_coefficient


@dataclass(frozen=True)
class Phase:
    """One stretch of a flight with constant thrust and mass flow (zero for a coast).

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
        g = gravity(h)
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
        g = gravity(h)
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

    def coast(self):
        """The flight after this phase: no thrust, the mass left at ``t_end``, on from there."""
        m_end = self.m_start - self.mdot * (self.t_end - self.t_start)
        return Phase(t_start=self.t_end, t_end=math.inf, m_start=m_end, thrust=0.0, mdot=0.0,
                     drag_factor=self.drag_factor, omega=self.omega)


GRAVITY_ONLY = Phase(t_start=0.0, t_end=math.inf, m_start=1.0, thrust=0.0, mdot=0.0,
                     drag_factor=0.0)
"""A phase without thrust or drag: its turn rate is that of Eq. (13.7), gravity alone."""


def chapter_rates(burn, pitchover_altitude, gamma0):
    """The chapter program's single right-hand side for a burn and the coast after it.

    One function of (t, y) in the turning layout, as the chapter's program has it, for its
    RKF4(5) (:func:`rocketlib.rkf45`): the vertical rates while h <= h_p and gamma is
    still gamma_0, the turn rates otherwise, and the thrust off from the end of the burn
    on (the integrator evaluates stages past the end time on its last step). Once the
    turn has begun (gamma has left gamma_0) the switch stays off, so a vehicle falling
    back below h_p keeps turning instead of flying straight up again, as the chapter's
    program would have it.
    """
    coast = burn.coast()

    def rates(t, y):
        phase = burn if t < burn.t_end else coast
        if y[3] <= pitchover_altitude and y[1] == gamma0:
            v_dot, h_dot, drag_dot, grav_dot = phase.vertical_rates(t, (y[0], y[3]))
            return [v_dot, 0.0, 0.0, h_dot, drag_dot, grav_dot]
        return phase.turn_rates(t, y)

    return rates


@dataclass(frozen=True)
class Segment:
    """A piece of the flight integrated in one go: its phase, mode and continuous solution."""

    phase: int
    vertical: bool
    t0: float
    t1: float
    solution: DenseSolution


@dataclass(frozen=True)
class Flight:
    """What :func:`fly` returns: the segments, the pitchover, impact and phase-end states."""

    segments: tuple[Segment, ...]
    pitchover_time: float | None
    impact_time: float | None
    phase_ends: tuple[tuple[float, list[float]], ...]  # (t, state, turning layout) per phase


def _vertical_to_turn(y, gamma0):
    """(v, h, losses...) with gamma = 90 deg -> (v, gamma, x, h, losses...)."""
    return [y[0], gamma0, 0.0, y[1], *y[2:]]


def fly(phases, pitchover_altitude, gamma0):
    """Integrate a flight through consecutive phases with :func:`rocketlib.integrators.dop853`.

    Vertical until the pitchover altitude (an event), then the gravity turn; the flight
    ends at the end of the last phase or where it hits the ground (an event). A turn
    whose speed falls to zero (another event) has no answer: the path angle's rate,
    Eq. (13.7), divides by the speed.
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

    def stalled(t, y):
        return y[0]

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
                                 atol=atol_turn, first_step=step,
                                 events=((ground_turn, -1), (stalled, -1)))
                except (ValueError, ZeroDivisionError, OverflowError):
                    # v = 0 met in a stage of a step (near it the turn rate, ~ 1 / v, throws
                    # the stage's trial state far off, e.g. thousands of km underground)
                    sol = None
                if sol is None or sol.event == 1:
                    when = t if sol is None else sol.t_end
                    raise InfeasibleDesignError(
                        f"the vehicle lost all its speed (by t = {when:.1f} s) before the last "
                        "burnout: pitchover_angle_deg is too small for this thrust, or a "
                        "coast too long"
                    )
            segments.append(Segment(index, vertical, t, sol.t_end, sol))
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
    return Flight(tuple(segments), t_pitch, impact, tuple(ends))


def sample(flight, times):
    """The states (turning layout, gamma in rad) at the given times, shape (n, len(times))."""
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


def max_q_point(flight, phases, t, v, h):
    """q at the samples, and (t, v, h) at its maximum: the sampled peak refined on its segment."""
    q = dynamic_pressure(v, h)
    k = int(np.argmax(q))
    seg = next(s for s in flight.segments if s.t0 <= t[k] <= s.t1)
    t_lo, t_hi = max(t[max(k - 1, 0)], seg.t0), min(t[min(k + 1, t.size - 1)], seg.t1)
    tq = _peak_q(phases[seg.phase], seg, t_lo, t_hi)
    y = seg.solution(tq)
    vq, hq = (y[0], y[1]) if seg.vertical else (y[0], y[3])
    return q, (tq, vq, hq)


def trajectory_fields(t, states, q, max_q_point, end, *, pitchover_time, impact_time,
                      geopotential=False):
    """The fields of a :class:`rocketlib.TrajectoryResult`, from a flight's samples.

    ``states`` holds the rows (v, gamma, x, h, ...) at the times ``t`` (gamma in rad) and
    ``q`` the dynamic pressure there; ``max_q_point`` is (t, v, h) at the peak of q and
    ``end`` is (t, state in the turning layout) where the flight ended, at the last
    burnout or on the ground. ``geopotential`` is passed on to the Mach numbers
    (:func:`rocketlib.speed_of_sound`).
    """
    v, gamma, x, h = states[0], states[1], states[2], states[3]
    tq, vq, hq = (float(value) for value in max_q_point)
    # One call for the samples and the max-q point: the standard atmosphere is costly.
    mach = mach_number(np.append(v, vq), np.append(h, hq), geopotential=geopotential)
    t_end, y_end = end
    return {
        "t": t, "speed": v, "gamma_deg": gamma / _DEG, "downrange": x, "altitude": h,
        "dynamic_pressure": q, "mach": mach[:-1],
        "burnout_time": float(t_end), "burnout_speed": float(y_end[0]),
        "burnout_gamma_deg": float(y_end[1] / _DEG), "burnout_altitude": float(y_end[3]),
        "burnout_downrange": float(y_end[2]), "drag_loss": float(y_end[4]),
        "gravity_loss": float(y_end[5]),
        "max_q": float(dynamic_pressure(vq, hq)), "max_q_time": tq, "max_q_speed": vq,
        "max_q_altitude": hq, "max_q_mach": float(mach[-1]),
        "pitchover_time": pitchover_time, "impacted": impact_time is not None,
        "impact_time": impact_time,
    }
