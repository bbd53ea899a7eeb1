"""The course's exercises and a self-check that never gives the answer away.

Every exercise has an id, a one-line title, the question, and one or more
*parts*, each a number with an SI unit and a stated tolerance. Ids:

* ``"P13.n"``: the chapter's Problem 13.n (``"P13.1"`` is our own problem of the
  same kind, the chapter's data table being missing from our copy);
* ``"E13.s.k"``: our exercise k on Section 13.s.

:func:`check` compares a student's answer with rocketlib's own solution::

    from rocketlib.exercises import check
    check("E13.2.2", 7.5, unit="km/s")           # one part: a number
    check("P13.4", {"n": 2.04, "delta_v": 6500})  # several parts: a dict by part name
    check("P13.4", {"delta_v": (6.50, "km/s")})   # a part with its own unit

Answers are in the part's SI unit unless ``unit`` (or a ``(value, unit)`` pair)
says otherwise; the units understood are those of :data:`UNITS`. A multi-part
answer may give any subset of the parts. The verdict says "Correct (within
1 %).", "Close, but not within 1 %: ..." or "Not yet: ..." and never shows the
expected value; an answer off by a clean unit factor (km/s for m/s, tonnes for
kg, minutes for seconds, radians for degrees, ...) or by its sign gets a hint.

The expected values are computed with rocketlib the first time an exercise is
checked (and cached: the computation is a pure function of the id).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from scipy.optimize import brentq

from rocketlib._validation import require_real
from rocketlib.constants import ATM, G0, R_EARTH
from rocketlib.lagrange import extrema_on_circle
from rocketlib.orbits import launch_delta_v
from rocketlib.performance import (
    SoundingStage,
    burn_time,
    propellant_fraction,
    round_trip_vehicle,
    staged_sounding_rocket,
)
from rocketlib.staging import (
    Stage,
    burnout_velocity_limit,
    optimal_staging,
    payload_for_delta_v,
    payload_ratio,
    restricted_staging,
)
from rocketlib.thrust import effective_exhaust_velocity, specific_impulse, thrust
from rocketlib.trajectory import (
    flight_path_angle_rate,
    gravity,
    pitchover_angle_for,
    simulate_gravity_turn,
)

__all__ = [
    "EXERCISES", "UNITS", "CheckResult", "Exercise", "Part", "PartCheck", "check", "glue_exercises",
]

# unit -> (dimension, value of one unit in the SI unit of its dimension)
UNITS = MappingProxyType(
    {
        "m": ("length", 1.0),
        "km": ("length", 1e3),
        "m/s": ("speed", 1.0),
        "km/s": ("speed", 1e3),
        "kg": ("mass", 1.0),
        "t": ("mass", 1e3),
        "s": ("time", 1.0),
        "min": ("time", 60.0),
        "deg": ("angle", 1.0),
        "rad": ("angle", 180 / math.pi),
        "deg/s": ("angular rate", 1.0),
        "rad/s": ("angular rate", 180 / math.pi),
        "N": ("force", 1.0),
        "kN": ("force", 1e3),
        "Pa": ("pressure", 1.0),
        "kPa": ("pressure", 1e3),
        "atm": ("pressure", ATM),
    }
)
"""The units :func:`check` converts from: unit -> (dimension, size in the SI unit).

The SI unit of each dimension is the one of size 1 (angles in degrees, the
project's convention).
"""

_DIMENSIONLESS = ""

# How a hint names a unit whose symbol alone may not be recognised.
_UNIT_WORDS = MappingProxyType(
    {"t": "tonnes (t)", "min": "minutes (min)", "rad": "radians (rad)", "rad/s": "rad/s"}
)


@dataclass(frozen=True)
class Part:
    """One number an exercise asks for.

    Attributes
    ----------
    name : str
        The key of this part in a dict answer, e.g. ``"delta_v"``.
    quantity : str
        What it is, in words, e.g. ``"burnout speed"``.
    unit : str
        Its SI unit (a key of :data:`UNITS`), or ``""`` for a pure number.
    rel_tol : float
        Accepted relative error (0.01 = 1 %); 0 when ``abs_tol`` is used.
    abs_tol : float
        Accepted absolute error, in ``unit``; 0 when ``rel_tol`` is used.
    integer : bool
        True when the answer is a whole number that must be exact (a count).
    """

    name: str
    quantity: str
    unit: str = _DIMENSIONLESS
    rel_tol: float = 0.01
    abs_tol: float = 0.0
    integer: bool = False

    @property
    def tolerance_text(self) -> str:
        """The tolerance in words, e.g. ``"within 1 %"``."""
        if self.integer:
            return "exactly"
        if self.abs_tol:
            return f"within {self.abs_tol:g}{' ' + self.unit if self.unit else ''}"
        return f"within {100 * self.rel_tol:g} %"


@dataclass(frozen=True)
class Exercise:
    """An exercise of the course.

    Attributes
    ----------
    id : str
        ``"P13.n"`` (the chapter's problems) or ``"E13.s.k"`` (ours).
    section : str
        The chapter section it belongs to, e.g. ``"13.5"``.
    title : str
        One line saying what it asks.
    question : str
        The question, with all its data.
    parts : tuple of Part
        The numbers it asks for, in order.
    printed : str or None
        The chapter's printed answer (chapter problems only).
    figure : str or None
        The interactive figure it is worked with, e.g. ``"Fig. 13.3"``.
    """

    id: str
    section: str
    title: str
    question: str
    parts: tuple[Part, ...]
    printed: str | None = None
    figure: str | None = None

    @property
    def part_names(self) -> tuple[str, ...]:
        """The names of the parts, in order."""
        return tuple(p.name for p in self.parts)

    def self_check_markdown(self) -> str:
        """How to check an answer to this exercise, as Markdown (no answer in it)."""

        def kind(part):
            if part.integer:
                return "a whole number"
            return f"in {part.unit}" if part.unit else "a pure number"

        if len(self.parts) == 1:
            (part,) = self.parts
            return (f'*Self-check:* `check("{self.id}", answer)` with the {part.quantity}, '
                    f"{kind(part)}; accepted {part.tolerance_text}.")
        lines = [f'*Self-check:* `check("{self.id}", {{...}})` with a dict of any of these parts:',
                 ""]
        lines += [f"- `{p.name}`: {p.quantity}, {kind(p)}; accepted {p.tolerance_text}"
                  for p in self.parts]
        return "\n".join(lines)

    def _repr_markdown_(self) -> str:
        return f"**{self.id}: {self.title}**\n\n{self.question}\n\n{self.self_check_markdown()}"


def glue_exercises(section):
    """Glue the title, question and self-check text of a section's exercises for its page.

    For the book's exercise pages: the names are ``"<id>-title"``,
    ``"<id>-question"`` and ``"<id>-parts"``, so the page shows exactly the text
    that :func:`check` grades against. Outside the book's build (plain Jupyter,
    JupyterLite, where myst-nb is absent) nothing is glued: the reader notebooks
    already carry the text.

    Parameters
    ----------
    section : str
        A chapter section, e.g. ``"13.5"``.

    Returns
    -------
    tuple of str
        The ids glued, in registry order.
    """
    ids = tuple(ex.id for ex in EXERCISES.values() if ex.section == section)
    if not ids:
        sections = sorted({ex.section for ex in EXERCISES.values()})
        raise ValueError(f"section must be one of {sections}, got {section!r}")
    try:
        from myst_nb import glue
    except ImportError:
        return ids
    from IPython.display import Markdown

    for exercise_id in ids:
        ex = EXERCISES[exercise_id]
        for kind, text in (("title", ex.title), ("question", ex.question),
                           ("parts", ex.self_check_markdown())):
            glue(f"{exercise_id}-{kind}", Markdown(text), display=False)
    return ids


@dataclass(frozen=True)
class PartCheck:
    """The verdict on one part of an answer.

    Attributes
    ----------
    part : str
        The part's name.
    correct : bool
        Whether the answer is within the part's tolerance.
    message : str
        ``"Correct (...)."`` or ``"Not yet: ..."``; never the expected value.
    """

    part: str
    correct: bool
    message: str


@dataclass(frozen=True)
class CheckResult:
    """What :func:`check` says about an answer.

    Attributes
    ----------
    exercise_id : str
        The exercise checked.
    parts : tuple of PartCheck
        One verdict per part answered.
    unchecked : tuple of str
        Parts of the exercise that the answer did not give.
    """

    exercise_id: str
    parts: tuple[PartCheck, ...]
    unchecked: tuple[str, ...] = ()

    @property
    def correct(self) -> bool:
        """True when every part answered is correct."""
        return all(p.correct for p in self.parts)

    def _lines(self, bold):
        if len(self.parts) == 1 and not self.unchecked:  # a one-part exercise
            return [f"{bold(self.exercise_id)}: {self.parts[0].message}"]
        # parts with the same verdict share a line, so a first try stays short
        by_message = {}
        for p in self.parts:
            by_message.setdefault(p.message, []).append(p.part)
        lines = [f"{bold(self.exercise_id)}:"]
        lines += [f"- {', '.join(parts)}: {message}" for message, parts in by_message.items()]
        if self.unchecked:
            lines.append(f"- not checked yet: {', '.join(self.unchecked)}")
        return lines

    def __str__(self) -> str:
        return "\n".join(self._lines(lambda s: s))

    def _repr_markdown_(self) -> str:
        return "\n".join(self._lines(lambda s: f"**{s}**"))


# ---------------------------------------------------------------------------------------------
# The exercises and their solutions (all with rocketlib)
# ---------------------------------------------------------------------------------------------

# Example 13.3's vehicle as the gravity-turn explorer starts (Fig. 13.3).
_EXAMPLE_13_3 = dict(m0=68_000.0, thrust=933.91e3, isp=390.0, mass_ratio=7.0, diameter=5.0)

# Our Problem 13.1: a two-stage solid sounding rocket (our data).
_P13_1_STAGES = (
    SoundingStage(propellant_mass=450.0, empty_mass=150.0, isp=230.0, mdot=30.0),
    SoundingStage(propellant_mass=100.0, empty_mass=50.0, isp=240.0, mdot=5.0),
)
_P13_1_PAYLOAD, _P13_1_COAST = 100.0, 3.0

# Problem 13.2's launch vehicle.
_P13_2_STAGES = (
    Stage(propellant_mass=2 * 450e3, empty_mass=2 * (525e3 - 450e3), isp=290.0),
    Stage(propellant_mass=600e3, empty_mass=30e3, isp=450.0),
)


def _p13_1():
    r = staged_sounding_rocket(_P13_1_STAGES, _P13_1_PAYLOAD, [_P13_1_COAST])
    return {"burnout_speed": r.burnout_speeds[1], "max_altitude": r.max_altitude}


def _p13_2():
    return {"payload_mass": payload_for_delta_v(launch_delta_v(300e3, 28.5, 2e3), _P13_2_STAGES)}


def _p13_3():
    return {"empty_mass": round_trip_vehicle(4.22e3, 4.22e3, 450.0, 3500.0, 4.0).empty_mass}


def _p13_4():
    r = restricted_staging(3, 310.0, 20e3 / (150e3 - 10e3), 10e3 / 150e3, 10e3)
    answers = {"n": r.mass_ratio, "delta_v": r.burnout_velocity}
    for i in range(3):
        answers[f"m_p{i + 1}"] = r.propellant_masses[i]
        answers[f"m_E{i + 1}"] = r.empty_masses[i]
        answers[f"m0_{i + 1}"] = r.initial_masses[i]
    return answers


def _p13_5():
    found = extrema_on_circle(lambda x, y: (x + y) ** 2, center=(1.0, 0.0), radius=1.0)
    maxima = sorted(e.value for e in found if e.kind == "maximum")
    minimum = min(e.value for e in found if e.kind == "minimum")
    return {"z_max": maxima[-1], "z_local_max": maxima[0], "z_min": minimum}


def _p13_6():
    return {"total_mass": optimal_staging(6.2e3, [300.0, 235.0], [0.2, 0.3], 10.0).total_mass}


def _e13_2_1():
    return {"gamma_rate": flight_path_angle_rate(250.0, 80.0, 5e3)}


def _e13_2_2():
    h = 250e3
    return {"speed": math.sqrt(gravity(h) * (R_EARTH + h))}  # Eq. (13.7) with dgamma/dt = 0


def _e13_2_3():
    def excess(v):
        return flight_path_angle_rate(v, 30.0, 50e3) + 0.1

    return {"speed": brentq(excess, 1.0, math.sqrt(gravity(50e3) * (R_EARTH + 50e3)))}


def _e13_3_1():
    return {
        "c_sea_level": effective_exhaust_velocity(250.0, 2800.0, 70e3, ATM, 1.2),
        "c_vacuum": effective_exhaust_velocity(250.0, 2800.0, 70e3, 0.0, 1.2),
    }


def _e13_3_2():
    return {"isp": specific_impulse(1.8e6, 540.0), "burn_time": 97.2e3 / 540.0}


def _e13_3_3():
    vacuum = thrust(250.0, 2800.0, 70e3, 0.0, 1.2)
    return {"thrust_gain": vacuum - thrust(250.0, 2800.0, 70e3, ATM, 1.2)}


def _e13_4_1():
    fraction = propellant_fraction(3.2e3, 320.0)  # Eq. (13.30)
    return {"propellant_fraction": fraction,
            "burn_time": burn_time(320.0, 1 / (1 - fraction), 0.8)}  # n from Eq. (13.29)


def _e13_4_2():
    return {"pitchover_angle": pitchover_angle_for(0.0, pitchover_altitude=300.0,
                                                   **_EXAMPLE_13_3)}


def _e13_4_3():
    before = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=89.85)
    after = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=89.84)
    return {"altitude_change": after.burnout_altitude - before.burnout_altitude}


def _e13_4_4():
    steep = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=89.90)
    shallow = simulate_gravity_turn(**_EXAMPLE_13_3, pitchover_angle_deg=89.80)
    return {"burnout_altitude": steep.burnout_altitude, "max_q": shallow.max_q}


def _e13_4_5():
    def payload(latitude_deg):
        return payload_for_delta_v(launch_delta_v(300e3, latitude_deg, 2e3), _P13_2_STAGES)

    return {"payload_gain": payload(5.2) - payload(28.5)}


def _e13_5_1():
    def speed(n):
        return restricted_staging(n, 300.0, 0.10, 0.02, 1.0).burnout_velocity

    n = 1
    while speed(n + 1) >= 1.01 * speed(n):
        n += 1
    return {"n_stages": n}


def _e13_5_2():
    # Eq. (13.43) is proportional to Isp: scale the speed of a 1 s stage.
    per_second = restricted_staging(1, 1.0, 0.08, 0.02, 1.0).burnout_velocity
    return {"isp": 9.3e3 / per_second}


def _e13_5_3():
    return {"payload_ratio": payload_ratio(math.exp(1.5), 0.10)}  # Eq. (13.39): n = e^1.5


def _e13_5_4():
    n = 1
    while restricted_staging(n, 400.0, 0.10, 0.02, 1.0).burnout_velocity < 12e3:
        n += 1
    return {"n_stages": n, "speed_limit": burnout_velocity_limit(400.0, 0.10, 0.02)}


def _e13_5_5():
    # Eq. (13.61) solved for the payload fraction
    return {"payload_fraction": math.exp(-9e3 / (330.0 * G0 * (1 - 0.10)))}


def _e13_6_1():
    r = optimal_staging(9e3, [300.0, 450.0], [0.10, 0.15], 5000.0)
    return {"total_mass": r.total_mass, "n1": r.mass_ratios[0]}


def _e13_6_2():
    r = optimal_staging(9e3, [450.0, 300.0], [0.15, 0.10], 5000.0)
    return {"total_mass": r.total_mass, "step_mass_1": r.step_masses[0]}


def _e13_6_3():
    found = extrema_on_circle(lambda x, y: x * y**2)
    top = max(found, key=lambda e: e.value)
    return {"f_max": top.value, "f_min": min(e.value for e in found),
            "eta": top.multiplier}


_EXERCISE_LIST = (
    Exercise(
        id="P13.1",
        section="13.4",
        title="Two-stage sounding rocket with a coast between the stages (our data)",
        question=(
            "A two-stage solid sounding rocket flies straight up. Stage 1: 450 kg of propellant, "
            "150 kg empty, Isp 230 s, burning 30 kg/s. Stage 2: 100 kg of propellant, 50 kg "
            "empty, Isp 240 s, burning 5 kg/s. The payload is 100 kg. Stage 1 is dropped at its "
            "burnout and stage 2 ignites 3 s later. With no drag and g = g0 throughout, find (a) "
            "the speed at second-stage burnout and (b) the greatest height reached."
        ),
        parts=(
            Part("burnout_speed", "speed at second-stage burnout", "m/s"),
            Part("max_altitude", "maximum altitude", "m"),
        ),
        printed=None,
    ),
    Exercise(
        id="P13.2",
        section="13.4",
        title="Payload of a two-stage launcher to a 300 km orbit from Kennedy Space Center",
        question=(
            "Stage 1 is a pair of solid boosters, each of 525,000 kg of which 450,000 kg is "
            "propellant, Isp 290 s. Stage 2 has two liquid engines, Isp 450 s, with 600,000 kg of "
            "propellant and a dry mass of 30,000 kg. Launched due east from Kennedy Space Center "
            "(latitude 28.5 deg) into a 300 km circular orbit, with 2 km/s of drag and gravity "
            "losses, how much payload does it carry? Take mu = 398,600 km^3/s^2, R_E = 6378 km, "
            "omega_E = 7.2921e-5 rad/s, and let the stages fire one after the other."
        ),
        parts=(Part("payload_mass", "payload mass", "kg"),),
        printed="114,000 kg",
    ),
    Exercise(
        id="P13.3",
        section="13.5",
        title="Empty mass of a reusable LEO-to-GEO tug",
        question=(
            "A tug based in low earth orbit is refuelled before each trip, takes a 3500 kg payload "
            "to geostationary orbit, leaves it there and returns. Each leg needs 4.22 km/s; "
            "Isp = 450 s; the outbound leg burns four times the propellant of the return leg. "
            "Find the tug's empty mass."
        ),
        parts=(Part("empty_mass", "empty mass of the tug", "kg"),),
        printed="2733 kg",
    ),
    Exercise(
        id="P13.4",
        section="13.5",
        title="Three similar stages: mass ratio, delta-v and every stage mass",
        question=(
            "Three similar stages (same Isp = 310 s, structural ratio and payload ratio) make up "
            "a 150,000 kg vehicle with 20,000 kg of empty mass in all and a 10,000 kg payload. "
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
    ),
    Exercise(
        id="P13.5",
        section="13.6",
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
    ),
    Exercise(
        id="P13.6",
        section="13.6",
        title="Lightest two-stage vehicle for a 10 kg payload at 6.2 km/s",
        question=(
            "Stage 1 has Isp = 300 s and structural ratio 0.2, stage 2 Isp = 235 s and 0.3. "
            "Find the smallest total mass that takes a 10 kg payload to 6.2 km/s in field-free "
            "space."
        ),
        parts=(Part("total_mass", "optimum total mass", "kg", rel_tol=0.005),),
        printed="1125 kg",
    ),
    Exercise(
        id="E13.2.1",
        section="13.2",
        title="How fast the flight path turns over at a given state",
        question=(
            "A vehicle climbs at 250 m/s with a flight-path angle of 80 deg at 5 km altitude. "
            "What is dgamma/dt, in deg/s (Eq. 13.7, g from Eq. 1.36)?"
        ),
        parts=(Part("gamma_rate", "rate of change of the flight-path angle", "deg/s"),),
    ),
    Exercise(
        id="E13.2.2",
        section="13.2",
        title="The speed at which gravity stops turning the path at 250 km",
        question=(
            "At 250 km altitude, at what speed does the flight-path angle stay constant, "
            "for any angle short of vertical (Eq. 13.7 with g from Eq. 1.36)?"
        ),
        parts=(Part("speed", "speed with dgamma/dt = 0", "m/s", rel_tol=0.005),),
    ),
    Exercise(
        id="E13.2.3",
        section="13.2",
        title="The speed that gives a prescribed turning rate",
        question=(
            "At 50 km altitude and a flight-path angle of 30 deg, at what speed does the path "
            "turn down at 0.1 deg/s (dgamma/dt = -0.1 deg/s)?"
        ),
        parts=(Part("speed", "speed", "m/s"),),
    ),
    Exercise(
        id="E13.3.1",
        section="13.3",
        title="Effective exhaust velocity at sea level and in vacuum",
        question=(
            "An engine ejects 250 kg/s at 2800 m/s relative to the nozzle, whose exit (area "
            "1.2 m^2) is at 70 kPa. Find the effective exhaust velocity (a) at sea level "
            "(101.325 kPa) and (b) in vacuum."
        ),
        parts=(
            Part("c_sea_level", "effective exhaust velocity at sea level", "m/s", rel_tol=0.005),
            Part("c_vacuum", "effective exhaust velocity in vacuum", "m/s", rel_tol=0.005),
        ),
    ),
    Exercise(
        id="E13.3.2",
        section="13.3",
        title="Specific impulse from thrust and flow, and the burn time",
        question=(
            "An engine gives 1.8 MN of thrust while consuming 540 kg/s of propellant. Find "
            "(a) its specific impulse and (b) how long it can fire on 97.2 t of propellant."
        ),
        parts=(
            Part("isp", "specific impulse", "s", rel_tol=0.005),
            Part("burn_time", "burn time", "s", rel_tol=0.005),
        ),
    ),
    Exercise(
        id="E13.3.3",
        section="13.3",
        title="How much thrust the engine of E13.3.1 gains from sea level to vacuum",
        question=(
            "For the engine of E13.3.1, by how much is the thrust in vacuum larger than the "
            "thrust at sea level?"
        ),
        parts=(Part("thrust_gain", "thrust gain", "N", rel_tol=0.005),),
    ),
    Exercise(
        id="E13.4.1",
        section="13.4",
        title="Propellant fraction and burn time of an upper stage",
        question=(
            "An upper stage with Isp = 320 s must add 3.2 km/s in field-free space. Its "
            "thrust-to-weight ratio at ignition (weight m0 g0) is 0.8. Find (a) the fraction of "
            "its initial mass that is propellant and (b) its burn time."
        ),
        parts=(
            Part("propellant_fraction", "propellant fraction", rel_tol=0.005),
            Part("burn_time", "burn time", "s"),
        ),
    ),
    Exercise(
        id="E13.4.2",
        section="13.4",
        title="Pitchover angle for a horizontal burnout",
        question=(
            "The vehicle of Example 13.3 now starts its pitchover higher, at 300 m instead of "
            "130 m. What initial flight-path angle gamma_0 makes it burn out flying "
            "horizontally (gamma = 0)?"
        ),
        parts=(Part("pitchover_angle", "pitchover angle", "deg", rel_tol=0.0, abs_tol=1e-3),),
    ),
    Exercise(
        id="E13.4.3",
        section="13.4",
        title="Burnout altitude change for a 0.01 deg change of pitchover angle",
        question=(
            "For the vehicle of Example 13.3, by how much does the burnout altitude change when "
            "gamma_0 is lowered from 89.85 deg to 89.84 deg? (Give a loss as a negative number.)"
        ),
        parts=(Part("altitude_change", "change of burnout altitude", "m", rel_tol=0.02),),
    ),
    Exercise(
        id="E13.4.4",
        section="13.4",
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
    ),
    Exercise(
        id="E13.4.5",
        section="13.4",
        title="What a launch site near the equator is worth",
        question=(
            "Launch the vehicle of Problem 13.2 due east from Kourou (latitude 5.2 deg) instead "
            "of Kennedy Space Center, with the same orbit and losses. How much more payload "
            "does it carry?"
        ),
        parts=(Part("payload_gain", "extra payload", "kg", rel_tol=0.02),),
    ),
    Exercise(
        id="E13.5.1",
        section="13.5",
        title="When another similar stage stops paying",
        question=(
            "Similar stages have Isp = 300 s and structural ratio 0.10; the payload fraction is "
            "0.02. What is the smallest number of stages N for which adding a stage raises the "
            "burnout speed by less than 1 %?"
        ),
        parts=(Part("n_stages", "number of stages", integer=True),),
    ),
    Exercise(
        id="E13.5.2",
        section="13.5",
        title="The specific impulse that makes single-stage-to-orbit possible",
        question=(
            "A single stage with structural ratio 0.08 and payload fraction 0.02 must reach "
            "9.3 km/s (orbit plus losses). What is the smallest specific impulse that does it?"
        ),
        parts=(Part("isp", "minimum specific impulse", "s", rel_tol=0.005),),
    ),
    Exercise(
        id="E13.5.3",
        section="13.5",
        title="Read the payload-ratio chart backwards",
        question=(
            "In the payload-ratio explorer (Fig. 13.4), on the curve for structural ratio 0.10, "
            "read the payload ratio lambda at which the burnout speed is 1.5 Isp g0."
        ),
        parts=(Part("payload_ratio", "payload ratio", rel_tol=0.05),),
        figure="Fig. 13.4",
    ),
    Exercise(
        id="E13.5.4",
        section="13.5",
        title="Read the stage-count chart: stages for 12 km/s and the limit",
        question=(
            "In the stage-count explorer (Fig. 13.8), set Isp = 400 s, payload fraction 0.02 and "
            "structural ratio 0.10. (a) How many similar stages are needed to reach 12 km/s? "
            "(b) What burnout speed do the points approach as N grows?"
        ),
        parts=(
            Part("n_stages", "fewest stages reaching 12 km/s", integer=True),
            Part("speed_limit", "limiting burnout speed", "m/s", rel_tol=0.02),
        ),
        figure="Fig. 13.8",
    ),
    Exercise(
        id="E13.5.5",
        section="13.5",
        title="The payload fraction that caps any number of stages at 9 km/s",
        question=(
            "Similar stages have Isp = 330 s and structural ratio 0.10. At what payload fraction "
            "is 9 km/s the limit that no number of stages can exceed?"
        ),
        parts=(Part("payload_fraction", "payload fraction"),),
    ),
    Exercise(
        id="E13.6.1",
        section="13.6",
        title="Optimal split of a kerosene first stage and a hydrogen second stage",
        question=(
            "Stage 1: Isp = 300 s, structural ratio 0.10; stage 2: Isp = 450 s, structural ratio "
            "0.15. Find the lightest vehicle that takes 5000 kg to 9 km/s in field-free space: "
            "(a) its total mass, (b) the mass ratio of stage 1."
        ),
        parts=(
            Part("total_mass", "total mass", "kg", rel_tol=0.005),
            Part("n1", "mass ratio of stage 1", rel_tol=0.005),
        ),
    ),
    Exercise(
        id="E13.6.2",
        section="13.6",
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
    ),
    Exercise(
        id="E13.6.3",
        section="13.6",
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
    ),
)

EXERCISES = MappingProxyType(
    {e.id: e for e in sorted(_EXERCISE_LIST, key=lambda e: e.section)}
)
"""Every exercise of the course by id (read-only), section by section; in each section the
chapter's problems come first."""

_SOLVERS = MappingProxyType(
    {
        "P13.1": _p13_1,
        "P13.2": _p13_2,
        "P13.3": _p13_3,
        "P13.4": _p13_4,
        "P13.5": _p13_5,
        "P13.6": _p13_6,
        "E13.2.1": _e13_2_1,
        "E13.2.2": _e13_2_2,
        "E13.2.3": _e13_2_3,
        "E13.3.1": _e13_3_1,
        "E13.3.2": _e13_3_2,
        "E13.3.3": _e13_3_3,
        "E13.4.1": _e13_4_1,
        "E13.4.2": _e13_4_2,
        "E13.4.3": _e13_4_3,
        "E13.4.4": _e13_4_4,
        "E13.4.5": _e13_4_5,
        "E13.5.1": _e13_5_1,
        "E13.5.2": _e13_5_2,
        "E13.5.3": _e13_5_3,
        "E13.5.4": _e13_5_4,
        "E13.5.5": _e13_5_5,
        "E13.6.1": _e13_6_1,
        "E13.6.2": _e13_6_2,
        "E13.6.3": _e13_6_3,
    }
)


@functools.cache
def _expected(exercise_id):
    """The solution of an exercise, part name -> value in the part's SI unit."""
    exercise = EXERCISES[exercise_id]
    values = _SOLVERS[exercise_id]()
    return MappingProxyType({p.name: float(values[p.name]) for p in exercise.parts})


# ---------------------------------------------------------------------------------------------
# Checking
# ---------------------------------------------------------------------------------------------


def _unit_size(unit):
    if unit not in UNITS:
        raise ValueError(
            f"unit must be one of {', '.join(map(repr, UNITS))} (or None for the exercise's own "
            f"unit), got {unit!r}"
        )
    return UNITS[unit]


def _close(value, expected, part, factor=1.0):
    tolerance = part.abs_tol if part.abs_tol else part.rel_tol * abs(expected)
    return abs(value - expected) <= factor * tolerance


def _judge(part, expected, value, unit):
    """The verdict on one part; ``value`` as given, in ``unit`` (None: the part's unit)."""
    if unit is not None:
        dimension, size = _unit_size(unit)
        if not part.unit:
            return PartCheck(part.name, False, f"Not yet: this is a pure number; {unit} is a "
                             f"unit of {dimension}. Give it without a unit.")
        if dimension != UNITS[part.unit][0]:
            return PartCheck(
                part.name, False,
                f"Not yet: this asks for a {UNITS[part.unit][0]} (in {part.unit}); {unit} is a "
                f"unit of {dimension}.",
            )
        value_si = value * size
    else:
        value_si = value

    if part.integer:
        if value_si == expected:
            return PartCheck(part.name, True, "Correct.")
        note = "" if value_si.is_integer() else " (a whole number is expected)"
        return PartCheck(part.name, False, f"Not yet{note}.")

    if _close(value_si, expected, part):
        return PartCheck(part.name, True, f"Correct ({part.tolerance_text}).")

    # Hints: a clean unit factor, or the sign.
    if part.unit:
        dimension = UNITS[part.unit][0]
        for other, (d, size) in UNITS.items():
            if d != dimension or other == (unit or part.unit):
                continue
            if _close(value * size, expected, part):
                words = _UNIT_WORDS.get(other, other)
                if unit is None:
                    text = (f"looks like {words}; this exercise expects {part.unit} "
                            f"(convert, or pass unit=\"{other}\").")
                else:
                    text = f"this looks like a value in {words}, but you passed unit=\"{unit}\"."
                return PartCheck(part.name, False, "Not yet: " + text)
    if expected and _close(-value_si, expected, part):
        return PartCheck(part.name, False, "Not yet: check the sign.")
    if _close(value_si, expected, part, factor=2.0):
        return PartCheck(
            part.name, False,
            f"Close, but not {part.tolerance_text}: carry more digits through the calculation.",
        )
    in_unit = (
        f" (answers are in {part.unit} unless you pass unit=...)"
        if part.unit and unit is None
        else ""
    )
    return PartCheck(part.name, False,
                     f"Not yet: not {part.tolerance_text} of our answer{in_unit}.")


def check(exercise_id, answer, unit=None):
    """Check an answer to an exercise without revealing the expected value.

    Parameters
    ----------
    exercise_id : str
        An id of :data:`EXERCISES`, e.g. ``"P13.2"`` or ``"E13.5.1"``.
    answer : float or dict
        For a one-part exercise, the number. For any exercise, a dict from part
        names (``EXERCISES[exercise_id].part_names``) to numbers or to
        ``(number, unit)`` pairs; parts left out are reported as not checked.
    unit : str, optional
        The unit of a number given alone, one of :data:`UNITS`; default: the
        part's own SI unit (see ``EXERCISES[exercise_id].parts``). Not allowed
        with a dict (give ``(number, unit)`` pairs instead).

    Returns
    -------
    CheckResult
        ``.correct`` and a message per part: "Correct (within 1 %).",
        "Close, but not within 1 %: ..." (within twice the tolerance) or
        "Not yet: ...", with a hint when the number looks like the right
        answer in another unit or with the wrong sign.

    Raises
    ------
    ValueError
        For an unknown exercise id, part name or unit, a number for a
        multi-part exercise, or an answer that is not a finite number.
    """
    if not isinstance(exercise_id, str) or exercise_id not in EXERCISES:
        raise ValueError(
            f"exercise_id must be one of {', '.join(EXERCISES)}, got {exercise_id!r}"
        )
    exercise = EXERCISES[exercise_id]
    if isinstance(answer, Mapping):
        if unit is not None:
            raise ValueError(
                f"unit must be None when answer is a dict (got {unit!r}); give a part its own "
                f"unit as a (number, unit) pair, e.g. {{'{exercise.parts[0].name}': (1.0, 'km')}}"
            )
        if not answer:
            raise ValueError(
                f"answer must give at least one part of {exercise_id} "
                f"({', '.join(exercise.part_names)}), got an empty dict"
            )
        given = {}
        for name, item in answer.items():
            if name not in exercise.part_names:
                raise ValueError(
                    f"answer has an unknown part {name!r}; the parts of {exercise_id} are "
                    f"{', '.join(exercise.part_names)}"
                )
            if isinstance(item, tuple):
                if len(item) != 2:
                    raise ValueError(f"answer[{name!r}] must be a number or a (number, unit) "
                                     f"pair, got {item!r}")
                value, item_unit = item
                if item_unit is not None:
                    _unit_size(item_unit)
            else:
                value, item_unit = item, None
            given[name] = (require_real(f"answer[{name!r}]", value), item_unit)
    else:
        if len(exercise.parts) > 1:
            raise ValueError(
                f"{exercise_id} has several parts ({', '.join(exercise.part_names)}): pass the "
                f"answer as a dict, e.g. {{'{exercise.parts[0].name}': ...}}"
            )
        if unit is not None:
            _unit_size(unit)
        given = {exercise.parts[0].name: (require_real("answer", answer), unit)}

    expected = _expected(exercise_id)
    verdicts = tuple(
        _judge(part, expected[part.name], *given[part.name])
        for part in exercise.parts
        if part.name in given
    )
    unchecked = tuple(name for name in exercise.part_names if name not in given)
    return CheckResult(exercise_id, verdicts, unchecked)
