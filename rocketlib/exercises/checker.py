"""The self-check: grade an answer against rocketlib's own solution, never showing it.

A verdict says "Correct (within 1 %).", "Close, but not within 1 %: ..." (within
twice the tolerance) or "Not yet: ...". A wrong answer gets a hint when it is
the right number in another unit (km/s for m/s, tonnes for kg, minutes for
seconds, radians for degrees, ...), with the wrong sign, or a specific impulse
given as the exhaust velocity c = Isp g0 (or the reverse). An open design (a
``"vehicle design"`` part) has no answer to compare with: the requirement its
exercise states judges the design (:mod:`rocketlib.exercises.design`).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from rocketlib._validation import require_real
from rocketlib.constants import G0
from rocketlib.exercises.design import read_design
from rocketlib.exercises.model import UNITS, VEHICLE_DESIGN, CheckResult, PartCheck
from rocketlib.exercises.registry import EXERCISES, GradedByInstructor, solution
from rocketlib.exercises.variants import require_seed

__all__ = ["check"]

# How a hint names a unit whose symbol alone may not be recognised.
_UNIT_WORDS = MappingProxyType(
    {"t": "tonnes (t)", "min": "minutes (min)", "rad": "radians (rad)", "rad/s": "rad/s"}
)

_ISP_AS_C = ("Not yet: this looks like the effective exhaust velocity c = Isp g0 (in m/s); "
             "the specific impulse is c / g0, in s.")
_C_AS_ISP = ("Not yet: this looks like the specific impulse Isp (in s); the effective exhaust "
             "velocity is c = Isp g0, in m/s.")


def _unit_size(unit):
    if not isinstance(unit, str) or unit not in UNITS:
        raise ValueError(
            f"unit must be one of {', '.join(map(repr, UNITS))} (or None for the exercise's own "
            f"unit), got {unit!r}"
        )
    return UNITS[unit]


def _close(value, expected, part, factor=1.0):
    tolerance = part.abs_tol if part.abs_tol else part.rel_tol * abs(expected)
    return abs(value - expected) <= factor * tolerance


def _swapped_isp_hint(part, expected, value_si_other):
    """The Isp <-> c hint when ``value_si_other`` (SI, in the other quantity) fits."""
    if part.kind == "specific impulse" and _close(value_si_other / G0, expected, part):
        return PartCheck(part.name, False, _ISP_AS_C)
    if part.kind == "exhaust velocity" and _close(value_si_other * G0, expected, part):
        return PartCheck(part.name, False, _C_AS_ISP)
    return None


def _unit_verdict(part, unit):
    """The verdict on ``unit`` alone for ``part``, or None where it is one of its dimension."""
    dimension, _ = _unit_size(unit)
    if not part.unit:
        return PartCheck(part.name, False, f"Not yet: this is a pure number; {unit} is a "
                         f"unit of {dimension}. Give it without a unit.")
    if dimension != UNITS[part.unit][0]:
        return PartCheck(part.name, False, f"Not yet: this asks for a {UNITS[part.unit][0]} "
                         f"(in {part.unit}); {unit} is a unit of {dimension}.")
    return None


def _form(part, value, unit):
    """The verdict on one part of an assessed exercise: its form and unit, never its value."""
    if part.kind == VEHICLE_DESIGN:  # its form was read with the answer
        return PartCheck(part.name, False, "Recorded; graded by your instructor.")
    wrong = None if unit is None else _unit_verdict(part, unit)
    if wrong is not None:
        return wrong
    if part.integer and not float(value).is_integer():
        return PartCheck(part.name, False, "Not yet: a whole number is expected.")
    return PartCheck(part.name, False, "Recorded; graded by your instructor.")


def _judge(part, expected, value, unit):
    """The verdict on one part; ``value`` as given, in ``unit`` (None: the part's unit)."""
    if part.kind == VEHICLE_DESIGN:  # any design meeting the requirement passes
        return expected.judge(value, part=part.name)
    if unit is not None:
        dimension, size = _unit_size(unit)
        wrong = _unit_verdict(part, unit)
        if wrong is not None:
            hint = None if not part.unit else _swapped_isp_hint(part, expected, value * size)
            return wrong if hint is None else hint
        value_si = value * size
    else:
        value_si = value

    if part.integer:
        if value_si == expected:
            return PartCheck(part.name, True, "Correct.")
        note = "" if float(value_si).is_integer() else " (a whole number is expected)"
        return PartCheck(part.name, False, f"Not yet{note}.")

    if _close(value_si, expected, part):
        return PartCheck(part.name, True, f"Correct ({part.tolerance_text}).")

    # Hints: a clean unit factor, Isp for c (or c for Isp), or the sign.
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
        if unit is None:
            hint = _swapped_isp_hint(part, expected, value_si)
            if hint is not None:
                return hint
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


def _pair(name, item):
    """``(value, unit)`` from a number or a (number, unit) pair."""
    if isinstance(item, tuple):
        if len(item) != 2:
            raise ValueError(f"{name} must be a number or a (number, unit) pair, got {item!r}")
        value, item_unit = item
        if item_unit is not None:
            _unit_size(item_unit)
    else:
        value, item_unit = item, None
    return require_real(name, value), item_unit


def check(exercise_id, answer, unit=None, *, seed=None):
    """Check an answer to an exercise without revealing the expected value.

    Parameters
    ----------
    exercise_id : str
        An id of :data:`~rocketlib.exercises.EXERCISES`, e.g. ``"P13.2"`` or ``"E13.5.1"``.
    answer : float, (float, str), list or dict
        For a one-part exercise, the number (a Python or numpy number) or a
        ``(number, unit)`` pair. For any exercise, a dict from part names
        (``EXERCISES[exercise_id].part_names``) to numbers or to ``(number, unit)``
        pairs; parts left out are reported as not checked yet. For an open design
        (a ``"vehicle design"`` part), the design: a list of stages, stage 1 first,
        each a dict of ``isp`` [s], ``propellant_mass`` and ``empty_mass`` [kg]
        (:mod:`rocketlib.exercises.design`), alone or as that part's value in the dict.
    unit : str, optional
        The unit of a number given alone, one of :data:`~rocketlib.exercises.UNITS`;
        default: the part's own SI unit (see ``EXERCISES[exercise_id].parts``).
        Not allowed with a dict or a pair (they carry their own units).
    seed : int, optional
        The seed of the student's variant (see :func:`~rocketlib.exercises.seed_for`);
        default the book's own values, the statement the book prints.

    Returns
    -------
    CheckResult
        A design is judged against the question's requirements, not against a
        design of ours: any that meets them all is "Correct: ...", any other is
        "Not yet: ..." with each requirement it misses.
        ``.correct`` (every part answered and right), ``.complete``,
        ``.unanswered`` and a message per part answered: "Correct (within 1 %).",
        "Close, but not within 1 %: ..." (within twice the tolerance) or
        "Not yet: ...", with a hint when the number looks like the right answer
        in another unit, with the wrong sign, or as c = Isp g0 for Isp.

    Raises
    ------
    ValueError
        For an unknown exercise id, part name or unit, a number for a
        multi-part exercise, an answer that is not a finite number, a design that is
        not a list of such stages, or a bad seed.

    Examples
    --------
    >>> print(check("E13.2.2", (7.76, "km/s")))
    E13.2.2: Correct (within 0.5 %).
    >>> result = check("E13.3.2", {"isp": 339.8})
    >>> result.correct, result.complete, result.unanswered
    (False, False, ('burn_time',))

    A student's variant is graded against its own numbers (the book's answer is not
    accepted for it):

    >>> from rocketlib.exercises import seed_for
    >>> seed = seed_for(course_key="AE 4301 2027", student_id="s1234567", exercise_id="P13.3")
    >>> check("P13.3", 2502, seed=seed).correct
    False
    """
    if not isinstance(exercise_id, str) or exercise_id not in EXERCISES:
        raise ValueError(
            f"exercise_id must be one of {', '.join(EXERCISES)}, got {exercise_id!r}"
        )
    exercise = EXERCISES[exercise_id]
    require_seed(seed)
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
        kinds = {p.name: p.kind for p in exercise.parts}
        for name, item in answer.items():
            if name not in exercise.part_names:
                raise ValueError(
                    f"answer has an unknown part {name!r}; the parts of {exercise_id} are "
                    f"{', '.join(exercise.part_names)}"
                )
            if kinds[name] == VEHICLE_DESIGN:
                read_design(item)  # its form, before any verdict
                given[name] = (item, None)
            else:
                given[name] = _pair(f"answer[{name!r}]", item)
    elif exercise.parts[0].kind == VEHICLE_DESIGN and len(exercise.parts) == 1:
        if unit is not None:
            raise ValueError(f"unit must be None for a design (its stages give isp in s and "
                             f"masses in kg), got {unit!r}")
        read_design(answer)
        given = {exercise.parts[0].name: (answer, None)}
    else:
        if len(exercise.parts) > 1:
            raise ValueError(
                f"{exercise_id} has several parts ({', '.join(exercise.part_names)}): pass the "
                f"answer as a dict, e.g. {{'{exercise.parts[0].name}': ...}}"
            )
        if isinstance(answer, tuple):
            if unit is not None:
                raise ValueError(f"unit must be None when answer is a (number, unit) pair, "
                                 f"got {unit!r}")
            given = {exercise.parts[0].name: _pair("answer", answer)}
        else:
            if unit is not None:
                _unit_size(unit)
            given = {exercise.parts[0].name: (require_real("answer", answer), unit)}

    try:
        expected = solution(exercise_id, seed)
    except GradedByInstructor:  # a student edition built for a course: form and unit only
        verdicts = tuple(_form(part, *given[part.name]) for part in exercise.parts
                         if part.name in given)
    else:
        verdicts = tuple(_judge(part, expected[part.name], *given[part.name])
                         for part in exercise.parts if part.name in given)
    unchecked = tuple(name for name in exercise.part_names if name not in given)
    return CheckResult(exercise_id, verdicts, unchecked)
