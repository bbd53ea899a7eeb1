"""Stages sized for the losses a flight really has, to a stated orbit (13.6 with 13.2).

Sizing a launcher by Section 13.6 needs the speed its stages must give, and a budget such
as Problem 13.2's sets it: the circular speed of the orbit, less the eastward speed the
launch site already has, plus a guess at the drag and gravity losses. The guess is the
weak part, because the losses depend on the vehicle, which is not sized yet. Flying the
sized vehicle (:mod:`rocketlib.ascent`) tells what they came to, and so how far short of
(or beyond) circular speed the guess left it. :func:`size_for_orbit` sizes again for the
flown budget, flies again, and repeats until the last burnout is level and at circular
speed within a tolerance.
"""

from __future__ import annotations

from dataclasses import dataclass

from rocketlib._validation import require_positive, require_real
from rocketlib.ascent import AscentResult, pitchover_angle_for_ascent, simulate_ascent
from rocketlib.constants import G0
from rocketlib.orbits import launch_delta_v
from rocketlib.staging import OptimalStagingResult, Stage, optimal_staging
from rocketlib.tables import fixed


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
    design: OptimalStagingResult
    stages: tuple[Stage, ...]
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

    steps: tuple[OrbitSizingStep, ...]
    converged: bool
    assumed_losses: float

    @property
    def final(self) -> OrbitSizingStep:
        """The last pass."""
        return self.steps[-1]

    def summary(self):
        """One line per pass: sizing speed, total mass, burnout altitude, speed margin."""
        lines = ["pass  dv [km/s]  m0 [t]  h_bo [km]  net loss [km/s]  v - v_c [m/s]"]
        for i, s in enumerate(self.steps, start=1):
            lines.append(
                f"{i:4d}  {s.required_delta_v / 1e3:9.3f} {s.design.total_mass / 1e3:7.1f} "
                f"{s.ascent.burnout_altitude / 1e3:10.1f} {s.flown_losses / 1e3:16.3f} "
                f"{fixed(s.ascent.orbit_speed_margin, 1):>14}"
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
    tw = [require_positive(f"thrust_to_weight[{i}]", x) for i, x in enumerate(thrust_to_weight)]
    if len(tw) != len(isp):
        raise ValueError(f"thrust_to_weight must have one entry per stage ({len(isp)}), got "
                         f"{len(tw)}: {list(thrust_to_weight)!r}")
    if tw[0] <= 1:
        raise ValueError(f"thrust_to_weight[0] must be > 1 to lift off, got {tw[0]}")
    tolerance = require_positive("tolerance", tolerance)
    assumed_losses = require_real("assumed_losses", assumed_losses)
    # Without rotation there is no credit for it: the budget of a launch from the pole.
    latitude = 90.0 if launch_latitude_deg is None else launch_latitude_deg
    required = launch_delta_v(orbit_altitude, latitude_deg=latitude, losses=assumed_losses)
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
