"""rocketlib: the physics of Chapter 13 (rocket vehicle dynamics) as a small library.

Everything public is re-exported here; SI units in and out (kg, m, s, N, m/s),
angles in degrees only where a name ends in ``_deg``.
"""

from rocketlib._validation import InfeasibleDesignError
from rocketlib.atmosphere import density, mach_number, pressure, speed_of_sound
from rocketlib.constants import ATM, G0, R_EARTH, RHO0, SCALE_HEIGHT
from rocketlib.integrators import rkf45
from rocketlib.performance import (
    SoundingRocketResult,
    SoundingStage,
    StagedSoundingResult,
    burn_time,
    delta_v,
    propellant_fraction,
    sounding_rocket,
    staged_sounding_rocket,
)
from rocketlib.staging import (
    OptimalStagingResult,
    RestrictedStagingResult,
    burnout_velocity_limit,
    mass_ratio,
    optimal_staging,
    restricted_staging,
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
    flight_path_angle_rate,
    gravity,
    pitchover_angle_for,
    simulate_gravity_turn,
)

__all__ = [
    "ATM",
    "G0",
    "R_EARTH",
    "RHO0",
    "SCALE_HEIGHT",
    "GravityTurnResult",
    "InfeasibleDesignError",
    "OptimalStagingResult",
    "RestrictedStagingResult",
    "SoundingRocketResult",
    "SoundingStage",
    "StagedSoundingResult",
    "burn_time",
    "burnout_velocity_limit",
    "delta_v",
    "density",
    "effective_exhaust_velocity",
    "exhaust_velocity",
    "flight_path_angle_rate",
    "gravity",
    "mach_number",
    "mass_flow_rate",
    "mass_ratio",
    "optimal_staging",
    "pressure",
    "pitchover_angle_for",
    "propellant_fraction",
    "restricted_staging",
    "rkf45",
    "simulate_gravity_turn",
    "sounding_rocket",
    "specific_impulse",
    "speed_of_sound",
    "staged_sounding_rocket",
    "thrust",
]
