"""Every exercise of the course, in one place: each is a decorated solver.

To add an exercise, add one ``@exercise(...)`` block to the section it belongs to
(see CONTRIBUTING.md, "Adding an exercise"): the id, section, title, question and
parts are written there once, with the function that solves it with rocketlib.
The chapter's own problems come first in their section; the chapter's data
come from :mod:`rocketlib.examples`.

Most exercises have per-student variants: their data are ``parameters``, the
question a template, and ``answer_range`` states where every variant's answers lie
(tests/unit/test_variants.py checks it over 1,000 seeds each). These keep one statement:

* E13.2.2 and E13.4.5: their one datum is in the title or is a named launch site;
* E13.3.3 and E13.6.2: they reuse another exercise's data without restating them;
* E13.4.2: its solver searches the pitchover by flying the turn (0.3 s a variant);
* E13.4.4: it is read off the explorer, and its parts name the angles to set;
* P13.5 and E13.6.3: the functions and circles of a worked method, not data;
* EO.1 to EO.4: each sizes or flies a vehicle to orbit, a second or so a variant.
"""

import dataclasses
import math

from rocketlib._roots import brentq
from rocketlib.ascent import fly_to_orbit
from rocketlib.constants import ATM, G0, R_EARTH
from rocketlib.examples import (
    EXAMPLE_13_3,
    EXAMPLE_13_5,
    EXAMPLE_13_7,
    KOUROU,
    PROBLEM_13_1,
    PROBLEM_13_2,
    PROBLEM_13_2_ENGINES,
    PROBLEM_13_3,
    PROBLEM_13_4,
    PROBLEM_13_5,
    PROBLEM_13_6,
    TO_ORBIT_VEHICLE,
)
from rocketlib.exercises.design import StagedVehicleRequirement
from rocketlib.exercises.model import VEHICLE_DESIGN, Part
from rocketlib.exercises.registry import exercise
from rocketlib.exercises.variants import Parameter
from rocketlib.lagrange import extrema_on_circle
from rocketlib.orbits import launch_delta_v
from rocketlib.performance import (
    burn_time,
    delta_v,
    propellant_fraction,
    round_trip_vehicle,
    staged_sounding_rocket,
)
from rocketlib.sizing import size_for_orbit
from rocketlib.staging import (
    burnout_velocity_limit,
    optimal_staging,
    payload_for_delta_v,
    payload_ratio,
    restricted_staging,
)
from rocketlib.thrust import (
    effective_exhaust_velocity,
    exhaust_velocity,
    specific_impulse,
    thrust,
)
from rocketlib.trajectory import (
    flight_path_angle_rate,
    gravity,
    pitchover_angle_for,
    simulate_gravity_turn,
)

# Example 13.3's vehicle (the gravity-turn explorer of Fig. 13.3 starts with it).
_EXAMPLE_13_3 = EXAMPLE_13_3.vehicle_inputs()


def _around(name, default, *, spread, unit, decimals):
    """A parameter drawn within ``spread`` (0.2: +-20 %) of a value of rocketlib.examples."""
    scale = 10**decimals
    # rounded to 1e-6 of the last decimal first: 450,000 x 1.1 is 495,000.00000000006
    low, high = (round(default * (1 + sign * spread) * scale, 6) for sign in (-1, 1))
    return Parameter(name, default=default, low=math.floor(low) / scale,
                     high=math.ceil(high) / scale, unit=unit, decimals=decimals)


# ---------------------------------------------------------------------------------------------
# Section 13.2
# ---------------------------------------------------------------------------------------------

@exercise(
    "E13.2.1",
    section="13.2",
    difficulty="warm-up",
    kind="calculation",
    title="How fast the flight path turns over at a given state",
    question=(
        "A vehicle climbs at {speed} m/s with a flight-path angle of {gamma_deg} deg at "
        "{altitude_km} km altitude. What is dgamma/dt, in deg/s (Eq. 13.7, g from Eq. 1.36)?"
    ),
    parts=(Part("gamma_rate", "rate of change of the flight-path angle", "deg/s"),),
    parameters=(
        Parameter("speed", default=250, low=150, high=600, unit="m/s", decimals=0),
        Parameter("gamma_deg", default=80, low=30, high=89, unit="deg", decimals=0),
        Parameter("altitude_km", default=5, low=1, high=30, unit="km", decimals=0),
    ),
    # below orbital speed gravity turns the path down: at most g/v = 3.7 deg/s at 150 m/s
    answer_range={"gamma_rate": (-4.0, 0.0)},
    grading_notes=(
        "Full credit needs Eq. 13.7 with no thrust or drag across the path, gravity at the stated "
        "height and the rate in deg/s, negative. Half credit for the right formula with a slip in "
        "units or in the sign."
    ),
    misconceptions=(
        "Answers in rad/s: the number is a factor 180/pi too small.",
        "Drops the v/(R_E + h) term, the flat-earth version of the equation.",
        "Uses sin(gamma) where Eq. 13.7 has cos(gamma).",
        "Reports a positive rate although gravity bends the path downwards below orbital speed.",
    ),
)
def _e13_2_1(*, speed, gamma_deg, altitude_km):
    return {"gamma_rate": flight_path_angle_rate(speed, gamma_deg=gamma_deg,
                                                 altitude=altitude_km * 1e3)}


@exercise(
    "E13.2.2",
    section="13.2",
    difficulty="warm-up",
    kind="calculation",
    title="The speed at which gravity stops turning the path at 250 km",
    question=(
        "At 250 km altitude, at what speed does the flight-path angle stay constant, "
        "for any angle short of vertical (Eq. 13.7 with g from Eq. 1.36)?"
    ),
    parts=(Part("speed", "speed with dgamma/dt = 0", "m/s", rel_tol=0.005),),
    grading_notes=(
        "The working should set dgamma/dt to zero and notice that the angle drops out: what is "
        "left is the circular speed at that height. Credit a clear statement of that even when the"
        " arithmetic slips."
    ),
    misconceptions=(
        "Uses g0 with the radius R_E + h, mixing surface gravity with the orbit's radius.",
        "Uses R_E in place of R_E + h.",
        "Gives the escape speed, a factor sqrt(2) too large.",
        "Leaves the altitude in km inside the square root.",
    ),
)
def _e13_2_2():
    h = 250e3
    return {"speed": math.sqrt(gravity(h) * (R_EARTH + h))}


@exercise(
    "E13.2.3",
    section="13.2",
    difficulty="standard",
    kind="calculation",
    title="The speed that gives a prescribed turning rate",
    question=(
        "At {altitude_km} km altitude and a flight-path angle of {gamma_deg} deg, at what "
        "speed does the path turn down at {rate} deg/s (dgamma/dt = -{rate} deg/s)?"
    ),
    parts=(Part("speed", "speed", "m/s"),),
    parameters=(
        Parameter("altitude_km", default=50, low=20, high=100, unit="km", decimals=0),
        Parameter("gamma_deg", default=30, low=10, high=60, unit="deg", decimals=0),
        Parameter("rate", default=0.1, low=0.1, high=0.5, unit="deg/s", decimals=1),
    ),
    # between a slow climb and the circular speed (7.9 km/s at the ground)
    answer_range={"speed": (300.0, 7.9e3)},
    grading_notes=(
        "Setting Eq. 13.7 equal to the given rate leads to a quadratic in v with one positive "
        "root; accept a numerical solution as well. Half credit for the right equation solved with"
        " the rate still in deg/s."
    ),
    misconceptions=(
        "Keeps the rate in deg/s instead of converting it to rad/s.",
        "Flips the sign of the rate, which gives a speed above orbital speed or no root.",
        "Drops the v/(R_E + h) term and solves a linear equation instead.",
    ),
)
def _e13_2_3(*, altitude_km, gamma_deg, rate):
    h = altitude_km * 1e3

    def excess(v):
        return flight_path_angle_rate(v, gamma_deg=gamma_deg, altitude=h) + rate

    return {"speed": brentq(excess, 1.0, math.sqrt(gravity(h) * (R_EARTH + h)))}


# ---------------------------------------------------------------------------------------------
# Section 13.3
# ---------------------------------------------------------------------------------------------

@exercise(
    "E13.3.1",
    section="13.3",
    difficulty="warm-up",
    kind="calculation",
    title="Effective exhaust velocity at sea level and in vacuum",
    question=(
        "An engine ejects {mdot} kg/s at {c_a} m/s relative to the nozzle, whose exit (area "
        "{exit_area} m^2) is at {p_e_kpa} kPa. Find the effective exhaust velocity (a) at sea "
        "level (101.325 kPa) and (b) in vacuum."
    ),
    parts=(
        Part("c_sea_level", "effective exhaust velocity at sea level", "m/s", rel_tol=0.005,
             kind="exhaust velocity"),
        Part("c_vacuum", "effective exhaust velocity in vacuum", "m/s", rel_tol=0.005,
             kind="exhaust velocity"),
    ),
    parameters=(
        Parameter("mdot", default=250, low=150, high=400, unit="kg/s", decimals=0),
        Parameter("c_a", default=2800, low=2200, high=3500, unit="m/s", decimals=0),
        Parameter("exit_area", default=1.2, low=0.6, high=1.6, unit="m^2", decimals=1),
        Parameter("p_e_kpa", default=70, low=40, high=100, unit="kPa", decimals=0),
    ),
    # c_a - (101.325 - 40) kPa 1.6 m^2 / 150 kg/s > 1500 m/s; c_a + 100 kPa 1.6 m^2 / 150 kg/s
    answer_range={"c_sea_level": (1.5e3, 4e3), "c_vacuum": (2.2e3, 4.6e3)},
    grading_notes=(
        "Both parts come from c = c_a + (p_e - p_a) A_e / mdot; the vacuum part needs only p_a set"
        " to zero. Give one part's credit when the formula is right and only the pressure units "
        "are off."
    ),
    misconceptions=(
        "Pressures left in kPa, so the pressure term is a thousand times too small.",
        "Writes the pressure term with the wrong sign, p_a - p_e.",
        "Gives the nozzle speed c_a itself as the effective exhaust velocity.",
        "Divides the pressure thrust by the thrust rather than by the mass flow rate.",
    ),
)
def _e13_3_1(*, mdot, c_a, exit_area, p_e_kpa):
    engine = dict(c_a=c_a, p_e=p_e_kpa * 1e3, A_e=exit_area)
    return {
        "c_sea_level": effective_exhaust_velocity(mdot, p_a=ATM, **engine),
        "c_vacuum": effective_exhaust_velocity(mdot, p_a=0.0, **engine),
    }


@exercise(
    "E13.3.2",
    section="13.3",
    difficulty="warm-up",
    kind="calculation",
    title="Specific impulse from thrust and flow, and the burn time",
    question=(
        "An engine gives {thrust_mn} MN of thrust while consuming {mdot} kg/s of propellant. "
        "Find (a) its specific impulse and (b) how long it can fire on {propellant_t} t of "
        "propellant."
    ),
    parts=(
        Part("isp", "specific impulse", "s", rel_tol=0.005, kind="specific impulse"),
        Part("burn_time", "burn time", "s", rel_tol=0.005),
    ),
    parameters=(
        Parameter("thrust_mn", default=1.8, low=1.0, high=3.0, unit="MN", decimals=1),
        Parameter("mdot", default=540, low=300, high=1200, unit="kg/s", decimals=0),
        Parameter("propellant_t", default=97.2, low=50.0, high=200.0, unit="t", decimals=1),
    ),
    # a chemical engine (Isp 250 to 450 s)
    valid=lambda v: 250 <= v["thrust_mn"] * 1e6 / (v["mdot"] * G0) <= 450,
    answer_range={"isp": (250.0, 450.0), "burn_time": (40.0, 700.0)},
    grading_notes=(
        "Part (a) is the thrust over the weight flow, Isp = F / (mdot g0); part (b) is the "
        "propellant mass over the flow rate. Grade the parts independently."
    ),
    misconceptions=(
        "Gives F / mdot, the exhaust velocity in m/s, as the specific impulse (Isp against c).",
        "Divides by a local g instead of the standard g0.",
        "Forgets to turn MN into N or tonnes into kg.",
    ),
)
def _e13_3_2(*, thrust_mn, mdot, propellant_t):
    return {"isp": specific_impulse(thrust_mn * 1e6, mdot), "burn_time": propellant_t * 1e3 / mdot}


@exercise(
    "E13.3.3",
    section="13.3",
    difficulty="standard",
    kind="calculation",
    title="How much thrust the engine of E13.3.1 gains from sea level to vacuum",
    question=(
        "For the engine of E13.3.1, by how much is the thrust in vacuum larger than the "
        "thrust at sea level?"
    ),
    parts=(Part("thrust_gain", "thrust gain", "N", rel_tol=0.005),),
    grading_notes=(
        "The gain is the ambient pressure times the exit area; the flow and the exhaust speed "
        "cancel. This exercise has no variant and is answered for the book's engine of E13.3.1: a "
        "student who used the numbers of their own E13.3.1 variant reasoned rightly, so grade the "
        "working by hand."
    ),
    misconceptions=(
        "Uses p_e instead of p_a in the difference.",
        "Computes the two thrusts from rounded exhaust velocities and loses the small difference.",
        "Takes the ratio of the two thrusts instead of their difference.",
    ),
)
def _e13_3_3():
    vacuum = thrust(250.0, c_a=2800.0, p_e=70e3, p_a=0.0, A_e=1.2)
    return {"thrust_gain": vacuum - thrust(250.0, c_a=2800.0, p_e=70e3, p_a=ATM, A_e=1.2)}


# ---------------------------------------------------------------------------------------------
# Section 13.4
# ---------------------------------------------------------------------------------------------

@exercise(
    "P13.1",
    section="13.4",
    difficulty="standard",
    kind="calculation",
    title="Two-stage sounding rocket with a coast between the stages (our data)",
    question=(
        "A two-stage solid sounding rocket flies straight up. Stage 1: {propellant_1} kg of "
        "propellant, {empty_1} kg empty, Isp {isp_1} s, burning {mdot_1} kg/s. Stage 2: "
        "{propellant_2} kg of propellant, {empty_2} kg empty, Isp {isp_2} s, burning {mdot_2} "
        "kg/s. The payload is {payload} kg. Stage 1 is dropped at its burnout and stage 2 "
        "ignites {coast} s later. With no drag and g = g0 throughout, find (a) the speed at "
        "second-stage burnout and (b) the greatest height reached."
    ),
    parts=(
        Part("burnout_speed", "speed at second-stage burnout", "m/s"),
        Part("max_altitude", "maximum altitude", "m"),
    ),
    parameters=(
        *(parameter for i, stage in enumerate(PROBLEM_13_1.stages, start=1) for parameter in (
            _around(f"propellant_{i}", stage.propellant_mass, spread=0.2, unit="kg", decimals=0),
            _around(f"empty_{i}", stage.empty_mass, spread=0.2, unit="kg", decimals=0),
            _around(f"isp_{i}", stage.isp, spread=0.1, unit="s", decimals=0),
            _around(f"mdot_{i}", stage.mdot, spread=0.2, unit="kg/s", decimals=0))),
        _around("payload", PROBLEM_13_1.payload_mass, spread=0.2, unit="kg", decimals=0),
        Parameter("coast", default=PROBLEM_13_1.coast_times[0], low=0, high=10, unit="s",
                  decimals=0),
    ),
    # a small sounding rocket: a few km/s, and tens to hundreds of km up
    answer_range={"burnout_speed": (1e3, 4e3), "max_altitude": (50e3, 800e3)},
    grading_notes=(
        "Follow the flight in four legs: first burn, coast, second burn, coast to the top. Give "
        "the speed full credit on its own; for the height, give partial credit when only the climb"
        " during one leg is missing."
    ),
    misconceptions=(
        "Forgets the gravity loss g0 t_b of each burn (the answer for field-free space).",
        "Keeps stage 1's empty mass in the mass ratio of stage 2.",
        "Leaves stage 2 and the payload out of stage 1's initial mass.",
        "Ignores the speed lost and the height gained while coasting between the stages.",
        "Stops the height at second-stage burnout instead of adding the coast to the top.",
    ),
)
def _p13_1(*, payload, coast, **stage_data):
    stages = tuple(
        dataclasses.replace(stage, propellant_mass=stage_data[f"propellant_{i}"],
                            empty_mass=stage_data[f"empty_{i}"], isp=stage_data[f"isp_{i}"],
                            mdot=stage_data[f"mdot_{i}"])
        for i, stage in enumerate(PROBLEM_13_1.stages, start=1))
    r = staged_sounding_rocket(stages, payload_mass=payload, coast_times=(coast,))
    return {"burnout_speed": r.burnout_speeds[1], "max_altitude": r.max_altitude}


@exercise(
    "P13.2",
    section="13.4",
    difficulty="challenge",
    kind="calculation",
    title="Payload of a two-stage launcher to a 300 km orbit from Kennedy Space Center",
    question=(
        "Stage 1 is a pair of solid boosters, each of {booster_mass:,} kg of which "
        "{booster_propellant:,} kg is propellant, Isp {isp_1} s. Stage 2 has two liquid engines, "
        "Isp {isp_2} s, with {propellant_2:,} kg of propellant and a dry mass of {dry_2:,} kg. "
        "Launched due east from Kennedy Space Center "
        "(latitude 28.5 deg) into a 300 km circular orbit, with 2 km/s of drag and gravity "
        "losses, how much payload does it carry? Take mu = 398,600 km^3/s^2, R_E = 6378 km, "
        "omega_E = 7.2921e-5 rad/s, and let the stages fire one after the other."
    ),
    parts=(Part("payload_mass", "payload mass", "kg"),),
    printed="114,000 kg",
    parameters=(
        _around("booster_mass", (PROBLEM_13_2.stages[0].propellant_mass
                                 + PROBLEM_13_2.stages[0].empty_mass) / 2,
                spread=0.1, unit="kg", decimals=0),
        _around("booster_propellant", PROBLEM_13_2.stages[0].propellant_mass / 2, spread=0.1,
                unit="kg", decimals=0),
        _around("isp_1", PROBLEM_13_2.stages[0].isp, spread=0.05, unit="s", decimals=0),
        _around("isp_2", PROBLEM_13_2.stages[1].isp, spread=0.03, unit="s", decimals=0),
        _around("propellant_2", PROBLEM_13_2.stages[1].propellant_mass, spread=0.1, unit="kg",
                decimals=0),
        _around("dry_2", PROBLEM_13_2.stages[1].empty_mass, spread=0.2, unit="kg", decimals=0),
    ),
    # boosters whose casing is 10 to 20 % of their mass (the problem's: 14 %)
    valid=lambda v: 0.10 <= 1 - v["booster_propellant"] / v["booster_mass"] <= 0.20,
    # from a few per cent of the liftoff mass (2.2 million kg) down to nearly nothing
    answer_range={"payload_mass": (10e3, 250e3)},
    grading_notes=(
        "First the budget: circular speed at the orbit plus the losses, less the eastward help of "
        "the earth's spin at the site. Then find the payload that the two stages in series give "
        "that speed, by iteration or a root finder. Half credit for a correct budget."
    ),
    misconceptions=(
        "Leaves out the earth's rotation, or adds it to the requirement instead of subtracting "
        "it.",
        "Uses the speed of an orbit at R_E instead of R_E + h.",
        "Counts one booster instead of the pair in stage 1's masses.",
        "Takes the cosine of the latitude in radians when it is given in degrees.",
        "Fires both stages at one Isp instead of one after the other.",
    ),
)
def _p13_2(*, booster_mass, booster_propellant, isp_1, isp_2, propellant_2, dry_2):
    first, second = PROBLEM_13_2.stages
    stages = (
        dataclasses.replace(first, propellant_mass=2 * booster_propellant,
                            empty_mass=2 * (booster_mass - booster_propellant), isp=isp_1),
        dataclasses.replace(second, propellant_mass=propellant_2, empty_mass=dry_2, isp=isp_2),
    )
    dv = launch_delta_v(**PROBLEM_13_2.launch_delta_v_inputs())
    return {"payload_mass": payload_for_delta_v(dv, stages)}


@exercise(
    "E13.4.1",
    section="13.4",
    difficulty="standard",
    kind="calculation",
    title="Propellant fraction and burn time of an upper stage",
    question=(
        "An upper stage with Isp = {isp} s must add {delta_v_kms} km/s in field-free space. "
        "Its thrust-to-weight ratio at ignition (weight m0 g0) is {thrust_to_weight}. Find (a) "
        "the fraction of its initial mass that is propellant and (b) its burn time."
    ),
    parts=(
        Part("propellant_fraction", "propellant fraction", rel_tol=0.005),
        Part("burn_time", "burn time", "s"),
    ),
    parameters=(
        Parameter("isp", default=320, low=280, high=460, unit="s", decimals=0),
        Parameter("delta_v_kms", default=3.2, low=2.0, high=4.5, unit="km/s", decimals=1),
        Parameter("thrust_to_weight", default=0.8, low=0.5, high=1.5, unit="", decimals=1),
    ),
    answer_range={"propellant_fraction": (0.3, 0.85), "burn_time": (60.0, 1000.0)},
    grading_notes=(
        "The propellant fraction follows from the rocket equation alone; the burn time then uses "
        "that fraction, the Isp and the thrust-to-weight ratio. Give follow-through credit for (b)"
        " when (a) is wrong but used consistently."
    ),
    misconceptions=(
        "Leaves delta-v in km/s inside the exponent.",
        "Reports the mass ratio n instead of the propellant fraction 1 - 1/n.",
        "Divides the Isp by the thrust-to-weight ratio and forgets the propellant fraction.",
        "Takes the weight with a local g although the statement fixes it with g0.",
    ),
)
def _e13_4_1(*, isp, delta_v_kms, thrust_to_weight):
    fraction = propellant_fraction(delta_v_kms * 1e3, isp)  # Eq. (13.30)
    n = 1 / (1 - fraction)  # Eq. (13.29)
    return {"propellant_fraction": fraction,
            "burn_time": burn_time(isp, mass_ratio=n, thrust_to_weight=thrust_to_weight)}


@exercise(
    "E13.4.2",
    section="13.4",
    difficulty="challenge",
    kind="calculation",
    title="Pitchover angle for a horizontal burnout",
    question=(
        "The vehicle of Example 13.3 now starts its pitchover higher, at 300 m instead of "
        "130 m. What initial flight-path angle gamma_0 makes it burn out flying "
        "horizontally (gamma = 0)?"
    ),
    parts=(Part("pitchover_angle", "pitchover angle", "deg", rel_tol=0.0, abs_tol=1e-3),),
    grading_notes=(
        "The answer comes from a search: fly the turn, read the burnout flight-path angle and "
        "adjust gamma_0 until it is zero. The result is very sensitive, so the tolerance is a "
        "small absolute one; give partial credit for a sound bracketing method that stopped early."
    ),
    misconceptions=(
        "Keeps the chapter's pitchover height instead of the new one.",
        "Aims at a burnout altitude instead of a level burnout.",
        "Passes the angle in radians to a function that expects degrees.",
        "Reports the burnout angle instead of the initial angle that was searched for.",
    ),
)
def _e13_4_2():
    return {"pitchover_angle": pitchover_angle_for(0.0, pitchover_altitude=300.0,
                                                   **_EXAMPLE_13_3)}


@exercise(
    "E13.4.3",
    section="13.4",
    difficulty="standard",
    kind="calculation",
    title="Burnout altitude change for a 0.01 deg change of pitchover angle",
    question=(
        "For the vehicle of Example 13.3, by how much does the burnout altitude change when "
        "gamma_0 is lowered from {gamma_from_deg} deg to {gamma_to_deg} deg? (Give a loss as a "
        "negative number.)"
    ),
    parts=(Part("altitude_change", "change of burnout altitude", "m", rel_tol=0.02),),
    # Two decimals keep it to 21 pairs of angles (each two flights): the whole set is cheap.
    # From 89.82 deg up the vehicle still climbs at burnout.
    parameters=(
        Parameter("gamma_from_deg", default=EXAMPLE_13_3.pitchover_angle_deg, low=89.83,
                  high=89.90, unit="deg", decimals=2),
        Parameter("gamma_to_deg", default=89.84, low=89.82, high=89.89, unit="deg",
                  decimals=2),
    ),
    # lowered by 0.01 to 0.03 deg
    valid=lambda v: 1 <= round(100 * (v["gamma_from_deg"] - v["gamma_to_deg"])) <= 3,
    # each 0.01 deg less costs some 15 to 17 km here (Fig. 13.3)
    answer_range={"altitude_change": (-60e3, -10e3)},
    grading_notes=(
        "Two flights and a difference; the answer must be negative, as the statement asks. Full "
        "credit for the right magnitude with the wrong sign is too generous: give half."
    ),
    misconceptions=(
        "Gives the change as a positive number.",
        "Subtracts burnout altitudes rounded to the km, which wipes out the difference.",
        "Changes the pitchover altitude along with the angle.",
    ),
)
def _e13_4_3(*, gamma_from_deg, gamma_to_deg):
    before = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=gamma_from_deg)
    after = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=gamma_to_deg)
    return {"altitude_change": after.burnout_altitude - before.burnout_altitude}


@exercise(
    "E13.4.4",
    section="13.4",
    difficulty="standard",
    kind="figure reading",
    title="Read the gravity-turn explorer: a steeper and a shallower pitchover",
    question=(
        "In the gravity-turn explorer (Fig. 13.3), keep the chapter's vehicle. (a) Set the "
        "pitchover angle to 89.90 deg and read the burnout altitude. (b) Set it to 89.80 deg "
        "and read the maximum dynamic pressure."
    ),
    parts=(
        Part("burnout_altitude", "burnout altitude at gamma_0 = 89.90 deg", "m",
             rel_tol=0.03),
        Part("max_q", "maximum dynamic pressure at gamma_0 = 89.80 deg", "Pa", rel_tol=0.03),
    ),
    figure="Fig. 13.3",
    grading_notes=(
        "Readings off the explorer: the tolerance allows for reading a chart, not for reading the "
        "wrong line. Check the units the student wrote down."
    ),
    misconceptions=(
        "Reports the altitude in km and the dynamic pressure in kPa without saying so.",
        "Reads both values at one pitchover angle.",
        "Reads a value off the wrong curve of the explorer.",
        "Changes the vehicle from the chapter's defaults before reading.",
    ),
)
def _e13_4_4():
    steep = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=89.90)
    shallow = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=89.80)
    return {"burnout_altitude": steep.burnout_altitude, "max_q": shallow.max_q}


@exercise(
    "E13.4.5",
    section="13.4",
    difficulty="standard",
    kind="calculation",
    title="What a launch site near the equator is worth",
    question=(
        f"Launch the vehicle of Problem 13.2 due east from Kourou (latitude "
        f"{KOUROU.latitude_deg} deg) instead "
        "of Kennedy Space Center, with the same orbit and losses. How much more payload "
        "does it carry?"
    ),
    parts=(Part("payload_gain", "extra payload", "kg", rel_tol=0.02),),
    grading_notes=(
        "Only the launch site's rotational help changes; the payload must be found again for the "
        "smaller requirement and subtracted from the Kennedy one. Half credit for the right change"
        " in the delta-v budget with no payload."
    ),
    misconceptions=(
        "Gives the Kourou payload itself instead of the gain.",
        "Evaluates cos(latitude) with the latitude taken as radians.",
        "Changes the losses or the orbit along with the site.",
    ),
)
def _e13_4_5():
    def payload(latitude_deg):
        dv = launch_delta_v(**PROBLEM_13_2.launch_delta_v_inputs(latitude_deg=latitude_deg))
        return payload_for_delta_v(dv, PROBLEM_13_2.stages)

    return {"payload_gain": payload(KOUROU.latitude_deg) - payload(PROBLEM_13_2.latitude_deg)}



def _example_13_3_flight():
    """Example 13.3's gravity turn as the chapter flies it, with the chapter's pitchover."""
    return simulate_gravity_turn(**_EXAMPLE_13_3,
                                 pitchover_altitude=EXAMPLE_13_3.pitchover_altitude,
                                 pitchover_angle_deg=EXAMPLE_13_3.pitchover_angle_deg)


@exercise(
    "E13.4.6",
    section="13.4",
    difficulty="standard",
    kind="estimate",
    title="The gravity loss of a gravity turn, on the back of an envelope",
    question=(
        "Estimate the gravity loss of Example 13.3's gravity turn, the integral of "
        "g sin(gamma) in Eq. (13.27), without integrating the flight. Take g = g0 throughout "
        "and let sin(gamma) fall steadily, linearly in time, from 1 at liftoff to its "
        "burnout value; take the burn time and the burnout flight-path angle from Example "
        "13.3. An estimate within 10 % of the simulated flight's own loss is accepted."
    ),
    parts=(Part("gravity_loss", "gravity loss", "m/s", rel_tol=0.10),),
    grading_notes=(
        "A linear fall of sin(gamma) in time makes the integral g0 t_b times the mean of the two "
        "sines. Accept any estimate of that kind within the stated margin; the method earns credit"
        " even when a number from Example 13.3 is misread."
    ),
    misconceptions=(
        "Averages gamma itself and takes the sine of the mean.",
        "Uses the vertical-flight loss g0 t_b, which is far too large.",
        "Uses cos(gamma), the term of the other equation of motion.",
        "Takes the sine of the burnout angle in radians when it is given in degrees.",
    ),
)
def _e13_4_6():
    # graded against the flight itself: the estimate is the student's, the truth is this
    return {"gravity_loss": _example_13_3_flight().gravity_loss}



@exercise(
    "E13.4.7",
    section="13.4",
    difficulty="challenge",
    kind="programming",
    title="Your own integrator: Runge-Kutta for the gravity turn",
    question=(
        "Write a classical fourth-order Runge-Kutta step, step(f, t, y, dt), and fly "
        "Example 13.3's gravity turn with it at a fixed step of at most 1 s: straight up "
        "(gamma = 90 deg, d gamma/dt = 0) until the pitchover time that simulate_gravity_turn "
        "reports, then gamma = gamma_0 and Eqs. (13.6)-(13.8) until burnout, with g from "
        "Eq. (1.36) and the drag of the exponential atmosphere. Find (a) the burnout altitude "
        "and (b) the burnout speed. Within 0.1 % of simulate_gravity_turn's, your integrator "
        "works; the page's scaffold runs as it stands, with Euler's method, which is not "
        "good enough."
    ),
    parts=(
        Part("burnout_altitude", "burnout altitude", "m", rel_tol=0.001),
        Part("burnout_speed", "burnout speed", "m/s", rel_tol=0.001),
    ),
    grading_notes=(
        "The numbers test the integrator: with a correct RK4 step both parts fall well inside the "
        "tolerance, while Euler's method at the same step does not. When they miss, look at the "
        "step function and at the switch at the pitchover before anything else."
    ),
    misconceptions=(
        "Weights the four slopes wrongly, or evaluates the middle slopes at a full step.",
        "Never switches from vertical flight to gamma = gamma_0 at the pitchover time.",
        "Runs for a fixed time that does not end exactly at burnout.",
        "Uses surface gravity throughout instead of Eq. (1.36).",
    ),
)
def _e13_4_7():
    turn = _example_13_3_flight()
    return {"burnout_altitude": turn.burnout_altitude, "burnout_speed": turn.burnout_speed}


# ---------------------------------------------------------------------------------------------
# Section 13.5
# ---------------------------------------------------------------------------------------------

@exercise(
    "P13.3",
    section="13.5",
    difficulty="standard",
    kind="calculation",
    title="Empty mass of a reusable LEO-to-GEO tug",
    question=(
        "A tug based in low earth orbit is refuelled before each trip, takes a {payload} kg "
        "payload to geostationary orbit, leaves it there and returns. Each leg needs "
        "{delta_v_kms} km/s; Isp = {isp} s; the outbound leg burns four times the propellant of "
        "the return leg. Find the tug's empty mass."
    ),
    parts=(Part("empty_mass", "empty mass of the tug", "kg"),),
    printed="2733 kg",
    parameters=(
        _around("payload", PROBLEM_13_3.payload_mass, spread=0.3, unit="kg", decimals=0),
        _around("delta_v_kms", PROBLEM_13_3.delta_v_out / 1e3, spread=0.05, unit="km/s",
                decimals=2),
        Parameter("isp", default=PROBLEM_13_3.isp, low=420, high=465, unit="s", decimals=0),
    ),
    # the tug stays lighter than twice its payload: its empty mass is fixed by the four-to-one split
    answer_range={"empty_mass": (500.0, 8000.0)},
    grading_notes=(
        "Write one rocket equation per leg: going out the tug carries the payload and all its "
        "propellant, coming back only itself and the reserve. Two equations in the empty mass and "
        "the return propellant; half credit for setting them up correctly."
    ),
    misconceptions=(
        "Carries the payload on the return leg as well.",
        "Splits the propellant evenly between the legs, ignoring the four-to-one ratio.",
        "Treats the round trip as one burn of twice the delta-v.",
        "Uses km/s against an exhaust velocity in m/s.",
    ),
)
def _p13_3(*, payload, delta_v_kms, isp):
    # the statement's legs are equal (Problem 13.3's are): one speed for both
    inputs = dict(PROBLEM_13_3.round_trip_inputs(), payload_mass=payload, isp=isp,
                  delta_v_out=delta_v_kms * 1e3, delta_v_back=delta_v_kms * 1e3)
    return {"empty_mass": round_trip_vehicle(**inputs).empty_mass}


@exercise(
    "P13.4",
    section="13.5",
    difficulty="standard",
    kind="calculation",
    title="Three similar stages: mass ratio, delta-v and every stage mass",
    question=(
        "Three similar stages (same Isp = {isp} s, structural ratio and payload ratio) make up "
        "a {total_mass:,} kg vehicle with {empty_mass:,} kg of empty mass in all and a "
        "{payload_mass:,} kg payload. "
        "Find (a) the common mass ratio n and the total delta-v, (b) the propellant mass, "
        "(c) the empty mass and (d) the initial mass m0 of each stage."
    ),
    parts=(
        Part("n", "common mass ratio", rel_tol=0.005),
        Part("delta_v", "total delta-v", "m/s", rel_tol=0.005),
        *(Part(f"m_p{i}", f"propellant mass of stage {i}", "kg") for i in (1, 2, 3)),
        *(Part(f"m_E{i}", f"empty mass of stage {i}", "kg") for i in (1, 2, 3)),
        *(Part(f"m0_{i}", f"initial mass of stage {i}", "kg") for i in (1, 2, 3)),
    ),
    printed="n = 2.04, delta-v = 6.50 km/s",
    parameters=(
        _around("isp", PROBLEM_13_4.isp, spread=0.15, unit="s", decimals=0),
        _around("total_mass", PROBLEM_13_4.total_mass, spread=0.2, unit="kg", decimals=0),
        _around("empty_mass", PROBLEM_13_4.empty_mass, spread=0.2, unit="kg", decimals=0),
        _around("payload_mass", PROBLEM_13_4.payload_mass, spread=0.2, unit="kg", decimals=0),
    ),
    answer_range={
        "n": (1.5, 3.0), "delta_v": (3e3, 10e3),
        **{f"m_p{i}": (1e3, 150e3) for i in (1, 2, 3)},
        **{f"m_E{i}": (100.0, 30e3) for i in (1, 2, 3)},
        **{f"m0_{i}": (10e3, 200e3) for i in (1, 2, 3)},
    },
    grading_notes=(
        "One point per part. Once n is known everything else follows from the similar-stage "
        "relations, so give follow-through credit to parts that are right for a wrong n. The stage"
        " masses go down the stack in a fixed ratio, which is a quick check of the working."
    ),
    misconceptions=(
        "Mixes up the payload ratio lambda and the payload fraction pi_PL.",
        "Divides the propellant or the empty mass equally among the three stages.",
        "Counts the payload in the structural ratio.",
        "Gives stage 1's initial mass without the upper stages and payload it carries.",
    ),
)
def _p13_4(*, isp, total_mass, empty_mass, payload_mass):
    vehicle = dataclasses.replace(PROBLEM_13_4, isp=isp, total_mass=total_mass,
                                  empty_mass=empty_mass, payload_mass=payload_mass)
    r = restricted_staging(**vehicle.restricted_staging_inputs())
    answers = {"n": r.mass_ratio, "delta_v": r.burnout_velocity}
    for i in range(3):
        answers[f"m_p{i + 1}"] = r.propellant_masses[i]
        answers[f"m_E{i + 1}"] = r.empty_masses[i]
        answers[f"m0_{i + 1}"] = r.initial_masses[i]
    return answers


@exercise(
    "E13.5.1",
    section="13.5",
    difficulty="standard",
    kind="calculation",
    title="When another similar stage stops paying",
    question=(
        "Similar stages have Isp = {isp} s and structural ratio {structural_ratio}; the payload "
        "fraction is {payload_fraction}. What is the smallest number of stages N for which "
        "adding a stage raises the burnout speed by less than 1 %?"
    ),
    parts=(Part("n_stages", "number of stages", integer=True),),
    parameters=(
        Parameter("isp", default=300, low=250, high=460, unit="s", decimals=0),
        Parameter("structural_ratio", default=0.10, low=0.05, high=0.20, unit="", decimals=2),
        Parameter("payload_fraction", default=0.02, low=0.01, high=0.10, unit="",
                  decimals=2),
    ),
    answer_range={"n_stages": (2.0, 12.0)},
    grading_notes=(
        "An exact whole number, so watch for an off-by-one answer: the question asks for the N at "
        "which the step to N + 1 first gains less than the stated share. Give half credit for a "
        "neighbouring N with a correct table of speeds."
    ),
    misconceptions=(
        "Answers N + 1, the stage count reached after the small gain.",
        "Compares absolute gains in m/s with the percentage in the statement.",
        "Uses the burnout speed of one stage for every N instead of the N-stage formula.",
    ),
)
def _e13_5_1(*, isp, structural_ratio, payload_fraction):
    def speed(n):
        return restricted_staging(n, isp=isp, structural_ratio=structural_ratio,
                                  payload_fraction=payload_fraction,
                                  payload_mass=1.0).burnout_velocity

    n = 1
    while speed(n + 1) >= 1.01 * speed(n):
        n += 1
    return {"n_stages": n}


@exercise(
    "E13.5.2",
    section="13.5",
    difficulty="warm-up",
    kind="calculation",
    title="The specific impulse that makes single-stage-to-orbit possible",
    question=(
        "A single stage with structural ratio {structural_ratio} and payload fraction "
        "{payload_fraction} must reach {delta_v_kms} km/s (orbit plus losses). What is the "
        "smallest specific impulse that does it?"
    ),
    parts=(Part("isp", "minimum specific impulse", "s", rel_tol=0.005,
                kind="specific impulse"),),
    parameters=(
        Parameter("structural_ratio", default=0.08, low=0.04, high=0.12, unit="", decimals=2),
        Parameter("payload_fraction", default=0.02, low=0.01, high=0.04, unit="",
                  decimals=2),
        Parameter("delta_v_kms", default=9.3, low=8.8, high=9.8, unit="km/s", decimals=1),
    ),
    # more than any chemical engine's 460 s for the heavier stages: the point of the exercise
    answer_range={"isp": (250.0, 650.0)},
    grading_notes=(
        "Solve the single-stage speed, Isp g0 ln of the mass ratio, for Isp. The structural ratio "
        "enters the mass ratio; give half credit when it is left out."
    ),
    misconceptions=(
        "Takes the mass ratio as one over the payload fraction, ignoring the structure.",
        "Leaves the required speed in km/s.",
        "Divides by a local g or forgets g0 altogether.",
    ),
)
def _e13_5_2(*, structural_ratio, payload_fraction, delta_v_kms):
    # Eq. (13.43) is proportional to Isp: scale the speed of a 1 s stage.
    per_second = restricted_staging(1, isp=1.0, structural_ratio=structural_ratio,
                                    payload_fraction=payload_fraction,
                                    payload_mass=1.0).burnout_velocity
    return {"isp": delta_v_kms * 1e3 / per_second}


@exercise(
    "E13.5.3",
    section="13.5",
    difficulty="warm-up",
    kind="figure reading",
    title="Read the payload-ratio chart backwards",
    question=(
        "In the payload-ratio explorer (Fig. 13.4), on the curve for structural ratio 0.10, "
        "read the payload ratio lambda at which the burnout speed is {speed_over_c} Isp g0."
    ),
    parts=(Part("payload_ratio", "payload ratio", rel_tol=0.05),),
    figure="Fig. 13.4",
    # where the curve is steep enough to read, and lambda within the chart's default 0.5
    parameters=(
        Parameter("speed_over_c", default=1.5, low=1.0, high=1.8, unit="", decimals=1),
    ),
    answer_range={"payload_ratio": (0.05, 0.5)},
    grading_notes=(
        "The reading can be checked by turning n = (1 + lambda) / (epsilon + lambda) round; the "
        "tolerance is for reading the chart, so a value computed exactly is fine too."
    ),
    misconceptions=(
        "Reads the curve of another structural ratio.",
        "Gives the payload fraction, which the chart does not show, instead of the payload ratio.",
        "Reads the speed as km/s instead of as a multiple of Isp g0.",
    ),
)
def _e13_5_3(*, speed_over_c):
    return {"payload_ratio": payload_ratio(math.exp(speed_over_c), 0.10)}


def _stage_speeds(values, n_stages):
    """Burnout speed of ``n_stages`` similar stages of E13.5.4's variant ``values`` [m/s]."""
    return restricted_staging(n_stages, isp=values["isp"],
                              structural_ratio=values["structural_ratio"],
                              payload_fraction=values["payload_fraction"],
                              payload_mass=1.0).burnout_velocity


@exercise(
    "E13.5.4",
    section="13.5",
    difficulty="standard",
    kind="figure reading",
    title="Read the stage-count chart: stages for 12 km/s and the limit",
    question=(
        "In the stage-count explorer (Fig. 13.8), set Isp = {isp} s, payload fraction "
        "{payload_fraction} and structural ratio {structural_ratio}. (a) How many similar "
        "stages are needed to reach 12 km/s? (b) What burnout speed do the points approach as "
        "N grows?"
    ),
    parts=(
        Part("n_stages", "fewest stages reaching 12 km/s", integer=True),
        Part("speed_limit", "limiting burnout speed", "m/s", rel_tol=0.02),
    ),
    figure="Fig. 13.8",
    parameters=(
        Parameter("isp", default=400, low=350, high=460, unit="s", decimals=0),
        Parameter("payload_fraction", default=0.02, low=0.01, high=0.04, unit="",
                  decimals=2),
        Parameter("structural_ratio", default=0.10, low=0.05, high=0.15, unit="", decimals=2),
    ),
    # settings on the explorer's sliders (Isp in steps of 5 s) for which one stage falls short
    # of 12 km/s and the limit clears it by at least 4 % (a few stages reach it, fewer than
    # the explorer's 20)
    valid=lambda v: v["isp"] % 5 == 0 and _stage_speeds(v, 1) < 12e3 <= 12.5e3 <= (
        burnout_velocity_limit(v["isp"], structural_ratio=v["structural_ratio"],
                               payload_fraction=v["payload_fraction"])),
    answer_range={"n_stages": (2.0, 15.0), "speed_limit": (12.5e3, 20e3)},
    grading_notes=(
        "Part (a) is a whole number and must be exact: the first N whose point reaches the speed. "
        "Part (b) is the limit the chart's points approach; the closed form Isp g0 (1 - epsilon) "
        "ln(1 / pi_PL) gives it too and earns full credit."
    ),
    misconceptions=(
        "Gives the N just below the target, where the point is still short of it.",
        "Leaves the factor (1 - epsilon) out of the limit.",
        "Reads the limit off the last point drawn instead of the value the points approach.",
    ),
)
def _e13_5_4(**values):
    n = 1
    while _stage_speeds(values, n) < 12e3:
        n += 1
    return {"n_stages": n, "speed_limit": burnout_velocity_limit(
        values["isp"], structural_ratio=values["structural_ratio"],
        payload_fraction=values["payload_fraction"])}


@exercise(
    "E13.5.5",
    section="13.5",
    difficulty="challenge",
    kind="calculation",
    title="The payload fraction that caps any number of stages at 9 km/s",
    question=(
        "Similar stages have Isp = {isp} s and structural ratio {structural_ratio}. At what "
        "payload fraction is 9 km/s the limit that no number of stages can exceed?"
    ),
    parts=(Part("payload_fraction", "payload fraction"),),
    parameters=(
        Parameter("isp", default=330, low=280, high=460, unit="s", decimals=0),
        Parameter("structural_ratio", default=0.10, low=0.05, high=0.20, unit="", decimals=2),
    ),
    answer_range={"payload_fraction": (0.01, 0.15)},
    grading_notes=(
        "Invert the limit formula for the payload fraction. The working needs the logarithm taken "
        "the right way round; the result is a small number well below one."
    ),
    misconceptions=(
        "Drops the factor (1 - epsilon).",
        "Inverts ln(1 / pi_PL) as ln(pi_PL) and gets a fraction above one.",
        "Forgets g0, treating Isp as a speed.",
    ),
)
def _e13_5_5(*, isp, structural_ratio):
    # Eq. (13.61) solved for the payload fraction
    return {"payload_fraction": math.exp(-9e3 / (isp * G0 * (1 - structural_ratio)))}


# ---------------------------------------------------------------------------------------------
# Section 13.6

@exercise(
    "E13.5.6",
    section="13.5",
    difficulty="warm-up",
    kind="find the error",
    title="Far from every planet, no exhaust speed?",
    question=(
        "A probe coasting far from every planet fires an engine of Isp = {isp} s until its "
        "mass has fallen by a factor of {mass_ratio}. A classmate reasons: \"c = Isp g, and out "
        "here g is next to zero, so the gas leaves the nozzle slowly and the burn hardly "
        "changes the probe's speed.\" Say what is wrong with that, then find (a) the exhaust "
        "velocity and (b) the speed the burn gives the probe (Eq. 13.28)."
    ),
    parts=(
        Part("exhaust_velocity", "exhaust velocity", "m/s", rel_tol=0.005,
             kind="exhaust velocity"),
        Part("delta_v", "speed the burn gives", "m/s", rel_tol=0.005),
    ),
    parameters=(
        Parameter("isp", default=320, low=220, high=460, unit="s", decimals=0),
        Parameter("mass_ratio", default=3.0, low=1.5, high=6.0, unit="", decimals=1),
    ),
    answer_range={"exhaust_velocity": (2.1e3, 4.6e3), "delta_v": (8e2, 8.2e3)},
    grading_notes=(
        "The explanation counts as much as the numbers: g0 in c = Isp g0 is a fixed conversion "
        "factor, not the gravity where the engine is. The checker sees only the numbers, so read "
        "the explanation and grade it by hand."
    ),
    misconceptions=(
        "Agrees with the classmate and sets g to almost zero (the error to be found).",
        "Uses log base 10 in the rocket equation.",
        "Writes the mass ratio upside down and gets a negative speed.",
    ),
)
def _e13_5_6(*, isp, mass_ratio):
    # g0 is a fixed unit conversion (Eq. 13.21), not the local gravity
    return {"exhaust_velocity": exhaust_velocity(isp),
            "delta_v": delta_v(isp, m0=mass_ratio, mf=1.0)}

# ---------------------------------------------------------------------------------------------

@exercise(
    "P13.5",
    section="13.6",
    difficulty="standard",
    kind="calculation",
    title="Extrema of (x + y)^2 on a circle by Lagrange multipliers",
    question=(
        "Find the stationary values of z = (x + y)^2 for points on the circle "
        "(x - 1)^2 + y^2 = 1: the largest, the smallest, and the one left over (a local "
        "maximum along the circle)."
    ),
    parts=(
        Part("z_max", "largest value of z", rel_tol=0.005),
        Part("z_local_max", "value of z at the other maximum", rel_tol=0.005),
        Part("z_min", "smallest value of z", rel_tol=0.0, abs_tol=1e-3),
    ),
    printed=(
        "z = 0.1716 at (0.2929, -0.7071); z = 5.828 at (1.707, 0.7071); "
        "z = 0 at (0, 0) and (1, -1)"
    ),
    grading_notes=(
        "Three values: the global maximum, the local maximum and the minimum (zero, hence an "
        "absolute tolerance). Give credit per value; points without values earn nothing from the "
        "checker but show the method."
    ),
    misconceptions=(
        "Finds only the largest and smallest values and misses the local maximum.",
        "Gives the coordinates of the points instead of the values of z.",
        "Divides by x + y and loses the solutions where z = 0.",
    ),
)
def _p13_5():
    found = extrema_on_circle(**PROBLEM_13_5.extrema_on_circle_inputs())
    maxima = sorted(e.value for e in found if e.kind == "maximum")
    minimum = min(e.value for e in found if e.kind == "minimum")
    return {"z_max": maxima[-1], "z_local_max": maxima[0], "z_min": minimum}


@exercise(
    "E13.5.7",
    section="13.5",
    difficulty="challenge",
    kind="derivation",
    title="How fast the speed of many stages approaches its limit",
    question=(
        "(i) Carry the expansions behind Eq. (13.61) one order further, writing "
        "pi_PL^(1/N) = exp(ln(pi_PL)/N), to show that N similar stages fall short of the "
        "limit by about v_bo)_inf - v_bo)_N = Isp g0 eps (1 - eps) (ln pi_PL)^2 / (2N). "
        f"(ii) For Example 13.5's stages (Isp = {EXAMPLE_13_5.isp:.0f} s, "
        f"eps = {EXAMPLE_13_5.structural_ratio}, pi_PL = {EXAMPLE_13_5.payload_fraction}) and "
        "N = 10, find (a) that estimate of the shortfall and (b) the shortfall itself, from "
        "Eqs. (13.59) and (13.61)."
    ),
    parts=(
        Part("shortfall_estimate", "shortfall by the 1/N formula", "m/s", rel_tol=0.005),
        Part("shortfall", "shortfall from Eqs. (13.59) and (13.61)", "m/s", rel_tol=0.005),
    ),
    grading_notes=(
        "Part (i) is a derivation graded by hand: the expansion of exp(ln(pi_PL)/N) to second "
        "order, kept through the product. Part (ii) checks it: the estimate and the exact "
        "shortfall should be close but not equal."
    ),
    misconceptions=(
        "Stops at first order, which gives the limit and no shortfall.",
        "Loses a sign because ln(pi_PL) is negative.",
        "Reports the limit or the N-stage speed instead of their difference.",
    ),
)
def _e13_5_7():
    e, n = EXAMPLE_13_5, 10
    c, log_pi = e.isp * G0, math.log(e.payload_fraction)
    limit = burnout_velocity_limit(**e.limit_inputs())
    speed = restricted_staging(n, payload_mass=1.0, **e.limit_inputs()).burnout_velocity
    return {"shortfall_estimate": c * e.structural_ratio * (1 - e.structural_ratio)
            * log_pi**2 / (2 * n),
            "shortfall": limit - speed}


@exercise(
    "P13.6",
    section="13.6",
    difficulty="standard",
    kind="design",
    title="Lightest two-stage vehicle for a 10 kg payload at 6.2 km/s",
    question=(
        "Stage 1 has Isp = {isp_1} s and structural ratio {structural_ratio_1}, stage 2 Isp = "
        "{isp_2} s and {structural_ratio_2}. Find the smallest total mass that takes a 10 kg "
        "payload to 6.2 km/s in field-free space."
    ),
    parts=(Part("total_mass", "optimum total mass", "kg", rel_tol=0.005),),
    printed="1125 kg",
    # the payload and speed are in the title; the stages vary (one decimal, as printed)
    parameters=(
        _around("isp_1", PROBLEM_13_6.isp[0], spread=0.1, unit="s", decimals=0),
        Parameter("structural_ratio_1", default=PROBLEM_13_6.structural_ratio[0], low=0.1,
                  high=0.2, unit="", decimals=1),
        _around("isp_2", PROBLEM_13_6.isp[1], spread=0.1, unit="s", decimals=0),
        Parameter("structural_ratio_2", default=PROBLEM_13_6.structural_ratio[1], low=0.2,
                  high=0.3, unit="", decimals=1),
    ),
    # tens to a few hundred times the 10 kg payload
    answer_range={"total_mass": (100.0, 5000.0)},
    grading_notes=(
        "The two stages differ, so the equal-mass-ratio answer of Section 13.5 does not apply: the"
        " Lagrange condition has to be solved for the multiplier. Half credit for a correct set-up"
        " with an arithmetic slip."
    ),
    misconceptions=(
        "Gives both stages the same mass ratio, the restricted solution.",
        "Reports the mass without the payload, or the propellant only.",
        "Swaps the stage data between the first and the second stage.",
    ),
)
def _p13_6(**stages):
    inputs = PROBLEM_13_6.optimal_staging_inputs(
        isp=(stages["isp_1"], stages["isp_2"]),
        structural_ratio=(stages["structural_ratio_1"], stages["structural_ratio_2"]))
    return {"total_mass": optimal_staging(**inputs).total_mass}


@exercise(
    "E13.6.1",
    section="13.6",
    difficulty="standard",
    kind="design",
    title="Optimal split of a kerosene first stage and a hydrogen second stage",
    question=(
        "Stage 1: Isp = {isp_1} s, structural ratio {structural_ratio_1}; stage 2: Isp = "
        "{isp_2} s, structural ratio {structural_ratio_2}. Find the lightest vehicle that takes "
        "{payload_mass} kg to {delta_v_kms} km/s in field-free space: (a) its total mass, (b) the "
        "mass ratio of stage 1."
    ),
    parts=(
        Part("total_mass", "total mass", "kg", rel_tol=0.005),
        Part("n1", "mass ratio of stage 1", rel_tol=0.005),
    ),
    parameters=(
        Parameter("isp_1", default=300, low=270, high=340, unit="s", decimals=0),
        Parameter("structural_ratio_1", default=0.10, low=0.06, high=0.12, unit="", decimals=2),
        Parameter("isp_2", default=450, low=420, high=465, unit="s", decimals=0),
        Parameter("structural_ratio_2", default=0.15, low=0.10, high=0.18, unit="",
                  decimals=2),
        Parameter("payload_mass", default=5000, low=2000, high=10000, unit="kg", decimals=0),
        Parameter("delta_v_kms", default=9, low=8, high=9, unit="km/s", decimals=0),
    ),
    # a launcher of 5 to 100 payload masses, each stage doing part of the work
    answer_range={"total_mass": (10e3, 1e6), "n1": (1.1, 8.0)},
    grading_notes=(
        "Optimal staging of two unlike stages; part (b) is the mass ratio, a pure number above "
        "one. Give follow-through credit for (b) when the multiplier is right and (a) slips."
    ),
    misconceptions=(
        "Gives the payload ratio or the step mass in (b) instead of the mass ratio.",
        "Defines the mass ratio as final over initial mass, a number below one.",
        "Fires the stages in the wrong order.",
    ),
)
def _e13_6_1(*, isp_1, structural_ratio_1, isp_2, structural_ratio_2, payload_mass,
             delta_v_kms):
    r = optimal_staging(delta_v_kms * 1e3, isp=[isp_1, isp_2],
                        structural_ratio=[structural_ratio_1, structural_ratio_2],
                        payload_mass=payload_mass)
    return {"total_mass": r.total_mass, "n1": r.mass_ratios[0]}


@exercise(
    "E13.6.2",
    section="13.6",
    difficulty="standard",
    kind="design",
    title="Does the firing order of the stages matter?",
    question=(
        "Repeat E13.6.1 with the stages swapped: the 450 s stage (structural ratio 0.15) "
        "fires first. Find (a) the total mass of the new optimum and (b) the step mass of "
        "its first stage. Compare with E13.6.1."
    ),
    parts=(
        Part("total_mass", "total mass", "kg", rel_tol=0.005),
        Part("step_mass_1", "step mass of stage 1", "kg", rel_tol=0.005),
    ),
    grading_notes=(
        "This one has no variant: the answer is for the book's E13.6.1 with its stages swapped. A "
        "student who swapped the stages of their own variant did the right thing; grade that by "
        "hand. The comparison asked for is the point: the efficient stage belongs on top."
    ),
    misconceptions=(
        "Gives stage 1's initial mass, with the upper stage and payload, as its step mass.",
        "Keeps the structural ratios with their old positions while swapping the Isp values.",
        "Concludes that the order does not matter because the total delta-v is the same.",
    ),
)
def _e13_6_2():
    r = optimal_staging(9e3, isp=[450.0, 300.0], structural_ratio=[0.15, 0.10], payload_mass=5000.0)
    return {"total_mass": r.total_mass, "step_mass_1": r.step_masses[0]}


@exercise(
    "E13.6.3",
    section="13.6",
    difficulty="warm-up",
    kind="calculation",
    title="Extrema of x y^2 on the unit circle, and the multiplier",
    question=(
        "Find the largest and smallest values of f = x y^2 on the circle x^2 + y^2 = 1 and "
        "the Lagrange multiplier eta at the maximum, writing h = f + eta g with "
        "g = x^2 + y^2 - 1 (Eq. 13.65)."
    ),
    parts=(
        Part("f_max", "largest value of f", rel_tol=0.005),
        Part("f_min", "smallest value of f", rel_tol=0.005),
        Part("eta", "Lagrange multiplier at the maximum", rel_tol=0.005),
    ),
    grading_notes=(
        "Two extreme values and one multiplier; the sign of eta depends on writing h = f + eta g "
        "exactly as stated. Give half credit for eta with the opposite sign from h = f - eta g."
    ),
    misconceptions=(
        "Uses the convention h = f - eta g and reports eta with the opposite sign.",
        "Misses the negative minimum, taking x y^2 as never negative.",
        "Gives the points instead of the values of f.",
    ),
)
def _e13_6_3():
    found = extrema_on_circle(lambda x, y: x * y**2)
    top = max(found, key=lambda e: e.value)
    return {"f_max": top.value, "f_min": min(e.value for e in found),
            "eta": top.multiplier}


@exercise(
    "E13.6.4",
    section="13.6",
    difficulty="challenge",
    kind="derivation",
    title="Identical stages: the optimum is the restricted solution",
    question=(
        "Take N stages with one specific impulse and one structural ratio. (i) Show from Eqs. "
        "(13.86) and (13.87) that the optimum gives every stage the same mass ratio, "
        "n = exp(v_bo / (N Isp g0)), so that each stage has the same payload ratio: the "
        "similar stages of Section 13.5 are already optimal. (ii) Check it with three stages "
        "of Isp = {isp} s and structural ratio {structural_ratio} that carry {payload_mass} kg "
        "to {delta_v_kms} km/s: find (a) the mass ratio of each stage and (b) the total mass."
    ),
    parts=(
        Part("n", "mass ratio of each stage", rel_tol=0.002),
        Part("total_mass", "total mass", "kg", rel_tol=0.005),
    ),
    parameters=(
        Parameter("isp", default=350, low=300, high=420, unit="s", decimals=0),
        Parameter("structural_ratio", default=0.10, low=0.07, high=0.13, unit="", decimals=2),
        Parameter("payload_mass", default=1000, low=500, high=5000, unit="kg", decimals=0),
        Parameter("delta_v_kms", default=7, low=6, high=8, unit="km/s", decimals=1),
    ),
    # each stage below 1/eps (a payload left to carry), the vehicle 4 to 500 payloads
    answer_range={"n": (1.5, 8.0), "total_mass": (2e3, 2.5e6)},
    valid=lambda v: math.exp(v["delta_v_kms"] * 1e3 / (3 * v["isp"] * G0))
    < 0.9 / v["structural_ratio"],
    grading_notes=(
        "Part (i) is graded by hand: with equal Isp and structural ratios the optimality "
        "conditions give equal mass ratios. Part (ii) then needs only n and the stage masses built"
        " from the payload up."
    ),
    misconceptions=(
        "Builds the stack from the bottom and loses track of the payload.",
        "Divides the total delta-v by Isp without g0.",
        "Reports the mass without the payload.",
    ),
)
def _e13_6_4(*, isp, structural_ratio, payload_mass, delta_v_kms):
    r = optimal_staging(delta_v_kms * 1e3, isp=[isp] * 3, structural_ratio=[structural_ratio] * 3,
                        payload_mass=payload_mass)
    return {"n": r.mass_ratios[0], "total_mass": r.total_mass}


# E13.6.5's technology: what any stage may be built with (not drawn: the same for everyone)
_OPEN_DESIGN = StagedVehicleRequirement(payload_mass=1.0, delta_v=1.0, max_liftoff_mass=1.0)


def _lightest_open_design(values):
    """Lift-off mass of the lightest vehicle for E13.6.5's variant ``values`` [kg].

    Its stages are alike (the best Isp, the least structural ratio, as many as allowed), and
    for alike stages the optimum of Section 13.6 is Section 13.5's restricted staging: each
    stage the same mass ratio, n = exp(dv / (N c)), Eq. (13.39), and the payload ratio of
    Eq. (13.38) inverted; the lift-off mass is m_PL ((1 + lambda) / lambda)^N. In closed form,
    so the registry's check of the book's variant needs no root search.
    """
    t = _OPEN_DESIGN
    n = math.exp(values["delta_v_kms"] * 1e3 / (t.max_stages * t.isp_range[1] * G0))
    if n * t.min_structural_ratio >= 1:
        return math.inf  # no stage this light reaches that mass ratio with a payload on top
    lam = payload_ratio(n, t.min_structural_ratio)
    return values["payload_mass"] * ((1 + lam) / lam) ** t.max_stages


@exercise(
    "E13.6.5",
    section="13.6",
    difficulty="challenge",
    kind="design",
    title="An open design: any launcher that meets the requirement",
    question=(
        f"Design a launcher of at most {_OPEN_DESIGN.max_stages} stages, stacked in tandem "
        "and fired one after the other, that gives a {payload_mass:,} kg payload at least "
        "{delta_v_kms} km/s in field-free space (orbit speed and losses together) and weighs "
        "no more than {max_mass_t} t at lift-off, payload included. Each stage's engine may "
        f"have any specific impulse from {_OPEN_DESIGN.isp_range[0]:.0f} to "
        f"{_OPEN_DESIGN.isp_range[1]:.0f} s, and no stage can be built with a structural "
        f"ratio below {_OPEN_DESIGN.min_structural_ratio:.2f}. There is no single answer: "
        "any design that meets every requirement is accepted. Give it as a list of stages, "
        "stage 1 (the bottom) first, each with its Isp, propellant mass and empty mass."
    ),
    parts=(Part("stages", "vehicle design", kind=VEHICLE_DESIGN),),
    parameters=(
        Parameter("payload_mass", default=5000, low=2000, high=8000, unit="kg", decimals=0),
        Parameter("delta_v_kms", default=9.0, low=8.0, high=9.5, unit="km/s", decimals=1),
        Parameter("max_mass_t", default=70, low=20, high=120, unit="t", decimals=0),
    ),
    # feasible with room to spare (the lightest vehicle at most 90 % of the limit), yet not
    # so loose that any split passes (at least 60 %)
    valid=lambda v: 0.6 <= _lightest_open_design(v) / (v["max_mass_t"] * 1e3) <= 0.9,
    grading_notes=(
        "Grade the design, not a number: the check flies it with the rocket equation stage by "
        "stage and says which requirement it misses. Full credit for any vehicle that meets "
        "them all; ask for the reasoning behind the split (why two or three stages, why the "
        "best Isp) and give partial credit for a sound method whose arithmetic leaves it a "
        "few m/s short."
    ),
    misconceptions=(
        "Counts the payload out of the lift-off mass, or each stage's mass without the stages "
        "above it.",
        "Uses one stage and a mass ratio no structure reaches.",
        "Sets a structural ratio below the stated minimum to make the numbers close.",
        "Takes the staged speed as the sum of the stages' mass ratios rather than of their "
        "logarithms.",
    ),
)
def _e13_6_5(*, payload_mass, delta_v_kms, max_mass_t):
    # not a design: the requirement that judges the student's (rocketlib.exercises.design)
    return {"stages": dataclasses.replace(_OPEN_DESIGN, payload_mass=payload_mass,
                                          delta_v=delta_v_kms * 1e3,
                                          max_liftoff_mass=max_mass_t * 1e3)}


# ---------------------------------------------------------------------------------------------
# Beyond the chapter: the page "To orbit" (book/to_orbit.ipynb), section "orbit"
# ---------------------------------------------------------------------------------------------

# The capstone's own choices (thrusts, diameters, Kourou), which the chapter does not make,
# are in rocketlib.examples with their sources.


def _capstone_sizing(**change):
    """The page's sizing (Example 13.7's stages for Problem 13.2's orbit) with ``change``."""
    e, p, v = EXAMPLE_13_7, PROBLEM_13_2, TO_ORBIT_VEHICLE
    inputs = dict(structural_ratio=e.structural_ratio, payload_mass=e.payload_mass,
                  thrust_to_weight=v.thrust_to_weight, diameter=v.diameter,
                  orbit_altitude=p.orbit_altitude, assumed_losses=p.losses,
                  launch_latitude_deg=p.latitude_deg, tolerance=1.0)
    inputs.update(change)
    sizing = size_for_orbit(e.isp, **inputs)
    if not sizing.converged:  # pragma: no cover - each exercise below converges
        raise RuntimeError("the sizing did not converge")
    return sizing.final


_THE_PAGES_SIZING = (
    "Example 13.7's stage technology (Isp 400, 350 and 300 s; structural ratios 0.10, 0.15 "
    "and 0.20; 5000 kg payload), stage thrusts of {0}, {1} and {2} times the weight each "
    "lights with, {d:.0f} m across, C_D = 0.5 and the pitchover at 130 m. It is sized first by "
    "Problem 13.2's budget for its orbit and launch site, then by its own flights into the "
    "orbit (engines cut when the apogee reaches the orbit, the pitchover aimed for a level "
    "cutoff, a coast up and a burn at apogee, all in the field mu = g0 R_E^2) until 0 to "
    "1 m/s is left over"
).format(*TO_ORBIT_VEHICLE.thrust_to_weight, d=TO_ORBIT_VEHICLE.diameter)


def _p13_2_vehicle():
    """Problem 13.2's stages with the thrusts of EO.1, set at its printed payload."""
    p = PROBLEM_13_2
    payload = p.printed["payload mass [kg]"].value
    above = [payload + math.fsum(s.loaded_mass for s in p.stages[i:])
             for i in range(len(p.stages))]
    ratios = PROBLEM_13_2_ENGINES.thrust_to_weight
    return [dataclasses.replace(s, thrust=tw * m * G0)
            for s, tw, m in zip(p.stages, ratios, above, strict=True)]


def _p13_2_flight(payload_mass):
    p = PROBLEM_13_2
    return fly_to_orbit(_p13_2_vehicle(), payload_mass=payload_mass,
                        orbit_altitude=p.orbit_altitude, diameter=PROBLEM_13_2_ENGINES.diameter,
                        launch_latitude_deg=p.latitude_deg)


@exercise(
    "EO.1",
    section="orbit",
    difficulty="challenge",
    kind="calculation",
    title="Problem 13.2's own vehicle, flown to its 300 km orbit",
    question=(
        "Take Problem 13.2's two stages (two 525,000 kg boosters holding 450,000 kg of "
        "propellant each, Isp 290 s; then 600,000 kg of propellant and 30,000 kg dry at "
        "Isp 450 s) with its printed payload of 114,000 kg. Give stage 1 a thrust of "
        f"{PROBLEM_13_2_ENGINES.thrust_to_weight[0]} times that vehicle's liftoff weight and "
        f"stage 2 a thrust of {PROBLEM_13_2_ENGINES.thrust_to_weight[1]} times the weight it "
        "lights with, and keep these engines whatever the payload. The vehicle is "
        f"{PROBLEM_13_2_ENGINES.diameter:.0f} m across "
        "with C_D = 0.5 and pitches over at 130 m. Launch it due east from 28.5 deg into a "
        "circular 300 km orbit as this page does: engines cut when the apogee reaches 300 km, "
        "the pitchover aimed so that the cutoff is level, a coast up to the apogee and a burn "
        "there with what is left, in the field mu = g0 R_E^2. How much Delta-v does the "
        "printed payload leave over in the orbit (negative if it falls short), and what is "
        "the largest payload these stages put into it?"
    ),
    parts=(
        Part("margin", "Delta-v left over with 114,000 kg (negative: lacking)", "m/s",
             rel_tol=0.0, abs_tol=3.0),
        Part("payload", "largest payload into the 300 km orbit", "kg", rel_tol=0.003),
    ),
    grading_notes=(
        "A flown problem: both numbers come from simulating the ascent with the stated engines, "
        "not from the delta-v budget. The margin may be negative; check that its sign matches what"
        " the student says in words."
    ),
    misconceptions=(
        "Answers from Problem 13.2's budget instead of flying the vehicle.",
        "Scales the thrusts with the payload although the engines are to be kept.",
        "Reverses the sign of the margin.",
    ),
)
def _eo_1():
    printed = PROBLEM_13_2.printed["payload mass [kg]"].value
    largest = brentq(lambda m: _p13_2_flight(m).margin, 0.8 * printed, 1.2 * printed,
                     xtol=1.0)
    return {"margin": _p13_2_flight(printed).margin, "payload": largest}


@exercise(
    "EO.2",
    section="orbit",
    difficulty="challenge",
    kind="design",
    title="Thrust against losses: a harder push off the pad",
    question=(
        "Size the vehicle of this page again for a circular 300 km orbit, launched due east "
        "from 28.5 deg: " + _THE_PAGES_SIZING + ". This time stage 1 lifts off with a thrust "
        "of 2.0 times its weight instead of 1.4 (stages 2 and 3 keep 1.0 and 0.8). What is "
        "the liftoff mass of the final vehicle, and how much does drag take from it?"
    ),
    parts=(
        Part("liftoff_mass", "liftoff mass", "kg", rel_tol=0.005),
        Part("drag_loss", "drag loss", "m/s", rel_tol=0.02),
    ),
    grading_notes=(
        "The sizing must be run to convergence with the new liftoff thrust; a first pass from the "
        "budget alone is not the answer. Look for the trade: a harder push cuts the gravity loss "
        "and raises the drag loss."
    ),
    misconceptions=(
        "Reports the liftoff mass of the budget's first pass, before the flights.",
        "Expects every loss to fall with more thrust and reports the total loss as the drag loss.",
        "Raises the thrust of every stage instead of the first only.",
    ),
)
def _eo_2():
    final = _capstone_sizing(thrust_to_weight=(2.0, *TO_ORBIT_VEHICLE.thrust_to_weight[1:]))
    return {"liftoff_mass": final.design.total_mass, "drag_loss": final.ascent.drag_loss}


@exercise(
    "EO.3",
    section="orbit",
    difficulty="standard",
    kind="design",
    title="Move the launch site to Kourou",
    question=(
        "Size the vehicle of this page again for a circular 300 km orbit, but launched due "
        f"east from Kourou, at latitude {KOUROU.latitude_deg} deg, instead of 28.5 deg (its "
        f"orbit is then inclined {KOUROU.latitude_deg} deg): " + _THE_PAGES_SIZING
        + ". What is the liftoff mass of the final vehicle, and how much speed does the "
        "earth's rotation give its flight to cutoff?"
    ),
    parts=(
        Part("liftoff_mass", "liftoff mass", "kg", rel_tol=0.003),
        Part("rotation_gain", "the earth's help, rotation gain", "m/s", rel_tol=0.01),
    ),
    grading_notes=(
        "Only the site changes. The rotation gain is the one of the flight to cutoff; the simple "
        "estimate omega_E R_E cos(latitude) should be close, and is worth partial credit when it "
        "falls outside the tolerance."
    ),
    misconceptions=(
        "Takes the cosine of the latitude in radians when it is given in degrees.",
        "Keeps the Kennedy latitude in the budget of the first pass.",
        "Reports the payload gain instead of the liftoff mass.",
    ),
)
def _eo_3():
    final = _capstone_sizing(launch_latitude_deg=KOUROU.latitude_deg)
    return {"liftoff_mass": final.design.total_mass,
            "rotation_gain": final.ascent.rotation_gain}


@exercise(
    "EO.4",
    section="orbit",
    difficulty="challenge",
    kind="design",
    title="The lightest vehicle for a 500 km orbit",
    question=(
        "Size the vehicle of this page again, launched due east from 28.5 deg, but for a "
        "circular orbit at 500 km instead of 300 km: " + _THE_PAGES_SIZING + ". What is the "
        "liftoff mass of the lightest vehicle that gets there, and how large is its burn at "
        "apogee?"
    ),
    parts=(
        Part("liftoff_mass", "liftoff mass", "kg", rel_tol=0.005),
        Part("apogee_burn", "Delta-v of the burn at apogee", "m/s", rel_tol=0.02),
    ),
    grading_notes=(
        "The higher orbit needs a larger budget and a longer coast; the sizing must be run again, "
        "not scaled. The burn at apogee is the circularisation the flight leaves to the end."
    ),
    misconceptions=(
        "Reuses the 300 km vehicle and adds a transfer burn on top.",
        "Reports the total delta-v instead of the apogee burn alone.",
        "Stops at the first sizing pass instead of the converged vehicle.",
    ),
)
def _eo_4():
    final = _capstone_sizing(orbit_altitude=500e3)
    return {"liftoff_mass": final.design.total_mass,
            "apogee_burn": final.insertion.delta_v_needed}
