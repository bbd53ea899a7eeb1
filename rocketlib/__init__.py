"""rocketlib: the physics of Chapter 13 (rocket vehicle dynamics) as a small library.

Every public name of the physics can be imported from the package itself. Units are SI
in and out (kg, m, s, N, m/s); angles are in degrees only where a name ends in ``_deg``.
A function with three or more physical inputs takes them as keywords after the first,
e.g. ``delta_v(isp, m0=..., mf=...)``. Numbers may be Python or numpy numbers (0-d arrays
too), never text; the element-wise functions (``delta_v``, ``propellant_fraction``, the
thrust functions, ``mass_ratio``) also take arrays.

Beside the physics: ``rocketlib.examples`` (the chapter's vehicles and data sets) and
``rocketlib.exercises`` (the exercises and ``check``), both loaded on first use after
``import rocketlib``; ``rocketlib.figures``, ``rocketlib.widgets`` and ``rocketlib.book``
(the book's helpers), which the physics never imports.
"""

from rocketlib._validation import InfeasibleDesignError
from rocketlib.ascent import (
    AscentResult,
    AscentStage,
    OrbitInsertion,
    fly_to_orbit,
    pitchover_angle_for_ascent,
    simulate_ascent,
)
from rocketlib.atmosphere import density, mach_number, pressure, speed_of_sound
from rocketlib.constants import ATM, G0, R_EARTH, RHO0, SCALE_HEIGHT
from rocketlib.integrators import rkf45
from rocketlib.lagrange import ConstrainedExtremum, extrema_on_circle
from rocketlib.orbits import (
    MIN_PERIGEE_ALTITUDE,
    MU_EARTH,
    MU_MODEL,
    OMEGA_EARTH,
    OsculatingOrbit,
    circular_orbit_speed,
    hohmann_completion,
    launch_delta_v,
    osculating_orbit,
    surface_rotation_speed,
)
from rocketlib.performance import (
    RoundTripResult,
    SoundingRocketResult,
    StagedSoundingResult,
    burn_time,
    delta_v,
    propellant_fraction,
    round_trip_vehicle,
    sounding_rocket,
    staged_sounding_rocket,
)
from rocketlib.sizing import OrbitSizingResult, OrbitSizingStep, size_for_orbit
from rocketlib.staging import (
    BurnoutSpeedRange,
    OptimalStagingResult,
    RestrictedStagingResult,
    Stage,
    burnout_speed_range,
    burnout_velocity_limit,
    lagrange_speed,
    lagrange_speed_slope,
    mass_ratio,
    optimal_staging,
    payload_for_delta_v,
    payload_ratio,
    restricted_staging,
    stage_delta_vs,
    staged_delta_v,
    step_masses,
)
from rocketlib.thrust import (
    effective_exhaust_velocity,
    exhaust_velocity,
    mass_flow_rate,
    specific_impulse,
    thrust,
)
from rocketlib.trajectory import (
    GravityTurnResult,
    TrajectoryResult,
    dynamic_pressure,
    flight_path_angle_rate,
    gravity,
    pitchover_angle_for,
    simulate_gravity_turn,
)

# Submodules loaded on first use, so that ``import rocketlib`` stays light: the exercises
# (``rocketlib.exercises.check``) and the chapter's data sets (``rocketlib.examples``).
_LAZY_SUBMODULES = ("examples", "exercises")


def __getattr__(name):
    if name in _LAZY_SUBMODULES:
        import importlib

        return importlib.import_module(f"rocketlib.{name}")
    raise AttributeError(f"module 'rocketlib' has no attribute {name!r}")


def __dir__():
    return sorted([*globals(), *_LAZY_SUBMODULES])


__all__ = [
    "AscentResult",
    "AscentStage",
    "ATM",
    "G0",
    "MIN_PERIGEE_ALTITUDE",
    "MU_EARTH",
    "MU_MODEL",
    "OMEGA_EARTH",
    "R_EARTH",
    "RHO0",
    "SCALE_HEIGHT",
    "BurnoutSpeedRange",
    "ConstrainedExtremum",
    "GravityTurnResult",
    "InfeasibleDesignError",
    "OptimalStagingResult",
    "OrbitInsertion",
    "OrbitSizingResult",
    "OrbitSizingStep",
    "OsculatingOrbit",
    "RestrictedStagingResult",
    "RoundTripResult",
    "SoundingRocketResult",
    "Stage",
    "StagedSoundingResult",
    "TrajectoryResult",
    "burn_time",
    "burnout_speed_range",
    "burnout_velocity_limit",
    "circular_orbit_speed",
    "delta_v",
    "density",
    "dynamic_pressure",
    "effective_exhaust_velocity",
    "exhaust_velocity",
    "extrema_on_circle",
    "flight_path_angle_rate",
    "fly_to_orbit",
    "gravity",
    "hohmann_completion",
    "launch_delta_v",
    "mach_number",
    "mass_flow_rate",
    "mass_ratio",
    "lagrange_speed",
    "lagrange_speed_slope",
    "optimal_staging",
    "osculating_orbit",
    "payload_for_delta_v",
    "payload_ratio",
    "pitchover_angle_for",
    "pitchover_angle_for_ascent",
    "pressure",
    "propellant_fraction",
    "restricted_staging",
    "rkf45",
    "round_trip_vehicle",
    "simulate_ascent",
    "simulate_gravity_turn",
    "size_for_orbit",
    "sounding_rocket",
    "specific_impulse",
    "speed_of_sound",
    "stage_delta_vs",
    "staged_delta_v",
    "staged_sounding_rocket",
    "step_masses",
    "surface_rotation_speed",
    "thrust",
]
