"""Stages sized for the losses a flight really has, to a stated orbit (13.6 with 13.2).

Sizing a launcher by Section 13.6 needs the speed its stages must give, and a budget such
as Problem 13.2's sets it: the circular speed of the orbit, less the eastward speed the
launch site already has, plus a guess at the drag and gravity losses. The guess is the
weak part, because the losses depend on the vehicle, which is not sized yet. Flying the
sized vehicle to the stated orbit (:func:`rocketlib.fly_to_orbit`: cutoff, coast to
apogee, circularisation) tells how much Delta-v it has left over there, or lacks.
:func:`size_for_orbit` sizes again for that much less (more), flies again, and repeats
until the margin is small and not negative.
"""

from __future__ import annotations

from dataclasses import dataclass

from rocketlib._validation import require_positive, require_real
from rocketlib.ascent import AscentResult, OrbitInsertion, fly_to_orbit
from rocketlib.constants import G0
from rocketlib.orbits import MIN_PERIGEE_ALTITUDE, launch_delta_v
from rocketlib.staging import OptimalStagingResult, Stage, optimal_staging
from rocketlib.tables import fixed


@dataclass(frozen=True, eq=False)
class OrbitSizingStep:
    """One pass of :func:`size_for_orbit`: size the stages, fly them to the orbit, compare.

    Attributes
    ----------
    required_delta_v : float
        The ideal speed gain sum c_i ln n_i the stages were sized for [m/s].
    design : OptimalStagingResult
        The minimum-mass stages for it (Section 13.6).
    stages : tuple of Stage
        Those stages with their thrusts.
    insertion : OrbitInsertion
        Their flight to the orbit (:func:`rocketlib.fly_to_orbit`).
    """

    required_delta_v: float
    design: OptimalStagingResult
    stages: tuple[Stage, ...]
    insertion: OrbitInsertion

    @property
    def ascent(self) -> AscentResult:
        """The powered flight up to the last stage's cutoff (``insertion.ascent``)."""
        return self.insertion.ascent

    @property
    def pitchover_angle_deg(self) -> float:
        """The pitchover angle that makes the cutoff level [deg]."""
        return self.insertion.pitchover_angle_deg

    @property
    def margin(self) -> float:
        """Delta-v left over in the target orbit (< 0: lacking) [m/s] (``insertion.margin``)."""
        return self.insertion.margin

    @property
    def flown_losses(self) -> float:
        """What the flight cost beyond the orbit's speed, net of the earth's help [m/s].

        drag + gravity loss + climb loss - rotation gain (``insertion.net_losses``): the
        "losses" of Problem 13.2's budget, net of its rotation credit, as flown.
        """
        return self.insertion.net_losses


@dataclass(frozen=True, eq=False)
class OrbitSizingResult:
    """The passes of :func:`size_for_orbit`, the first sized with the assumed losses.

    Attributes
    ----------
    steps : tuple of OrbitSizingStep
        Every pass, in order; the last is the answer if ``converged``.
    converged : bool
        True when the last flight reached the orbit with 0 <= margin <= ``tolerance``.
    assumed_losses : float
        The losses the first sizing assumed [m/s].
    orbit_altitude : float
        The target circular orbit [m].
    tolerance : float
        The Delta-v accepted left over in orbit [m/s].
    """

    steps: tuple[OrbitSizingStep, ...]
    converged: bool
    assumed_losses: float
    orbit_altitude: float
    tolerance: float

    @property
    def final(self) -> OrbitSizingStep:
        """The last pass."""
        return self.steps[-1]

    def summary(self):
        """One line per pass: sizing speed, total mass, cutoff altitude, net loss, margin."""
        lines = ["pass  dv [km/s]  m0 [t]  h_cut [km]  net loss [km/s]  margin [m/s]"]
        for i, s in enumerate(self.steps, start=1):
            lines.append(
                f"{i:4d}  {s.required_delta_v / 1e3:9.3f} {s.design.total_mass / 1e3:7.1f} "
                f"{s.ascent.burnout_altitude / 1e3:11.1f} {s.flown_losses / 1e3:16.3f} "
                f"{fixed(s.margin, 1):>13}"
            )
        return "\n".join(lines)


def size_for_orbit(isp, *, structural_ratio, payload_mass, thrust_to_weight, diameter,
                   orbit_altitude=300e3, min_perigee_altitude=MIN_PERIGEE_ALTITUDE,
                   assumed_losses=2e3, launch_latitude_deg=None, drag_coefficient=0.5,
                   pitchover_altitude=130.0, coast_times=None, tolerance=1.0,
                   max_iterations=12):
    """Size minimum-mass stages (13.6) that a flown gravity turn really takes to an orbit.

    The budget of Problem 13.2 sizes a vehicle for the circular speed of its orbit less
    the earth's eastward help plus an assumed loss (:func:`rocketlib.launch_delta_v`, with
    the chapter's mu, :data:`rocketlib.MU_EARTH`). This closes that loop: size the stages
    for the budget (:func:`rocketlib.optimal_staging`), give them their thrusts and fly
    them to the circular orbit at ``orbit_altitude`` (:func:`rocketlib.fly_to_orbit`: the
    last stage cut off when the apogee reaches that altitude, a coast up to it, and the
    burn there with the propellant kept). The flight ends with Delta-v to spare or
    lacking, ``margin``, judged in the model's own field mu = g0 R_E^2; size again for
    ``margin - tolerance / 2`` less, and repeat until ``0 <= margin <= tolerance``: a
    vehicle that is in the orbit, and not by more than the tolerance.

    The orbit is the input, not whatever altitude the turn levels off at: a vehicle that
    burned out level lower would be sized for a lower orbit than the budget's.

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
        The target circular orbit [m] (300 km as in Problem 13.2); the first budget's
        circular speed is taken there.
    min_perigee_altitude : float, optional
        The lowest perigee called an orbit [m] (150 km), for :func:`rocketlib.fly_to_orbit`.
    assumed_losses : float, optional
        The first budget's drag plus gravity loss [m/s] (Problem 13.2's 2 km/s).
    launch_latitude_deg : float, optional
        Eastward launch from this latitude; None for the non-rotating earth.
    drag_coefficient, pitchover_altitude, coast_times : optional
        As for :func:`rocketlib.simulate_ascent`.
    tolerance : float, optional
        The Delta-v accepted left over in orbit [m/s], > 0 (1 m/s).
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
        gives a level cutoff.

    Examples
    --------
    >>> sizing = size_for_orbit([300.0, 350.0], structural_ratio=[0.1, 0.1],
    ...                         payload_mass=5e3, thrust_to_weight=[1.4, 1.0], diameter=4.0)
    >>> sizing.converged, 0 <= sizing.final.margin <= 1.0, sizing.final.insertion.in_orbit
    (True, True, True)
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
    flight = dict(orbit_altitude=orbit_altitude, min_perigee_altitude=min_perigee_altitude,
                  diameter=diameter, drag_coefficient=drag_coefficient,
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
        insertion = fly_to_orbit(stages, payload_mass=payload_mass, **flight)
        steps.append(OrbitSizingStep(required_delta_v=required, design=design, stages=stages,
                                     insertion=insertion))
        if 0 <= insertion.margin <= tolerance:
            break
        required -= insertion.margin - tolerance / 2
    return OrbitSizingResult(steps=tuple(steps), converged=0 <= steps[-1].margin <= tolerance,
                             assumed_losses=assumed_losses, orbit_altitude=orbit_altitude,
                             tolerance=tolerance)
