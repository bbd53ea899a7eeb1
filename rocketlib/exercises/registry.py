"""The registry: every exercise, written once with the :func:`exercise` decorator on its solver.

An exercise is registered by decorating the function that solves it with
rocketlib::

    @exercise(
        "E13.2.2",
        section="13.2",
        title="...",
        question="...",
        parts=(Part("speed", "speed with dgamma/dt = 0", "m/s", rel_tol=0.005),),
    )
    def _e13_2_2():
        return {"speed": ...}  # one SI value per part name

Registration checks the id (unique, no spaces), the section, the title (one
line), the question and the parts (each :class:`~rocketlib.exercises.Part`
checks its own unit and tolerance). The solver runs the first time an answer
is checked; its values are cached (it is a pure function of its inputs).

An exercise whose data vary from student to student declares them as
:class:`~rocketlib.exercises.variants.Parameter` objects; its question is then a
template with one ``{name}`` placeholder per parameter, its solver takes them as
keyword arguments, and ``answer_range`` states where every variant's answers
lie::

    @exercise(
        "E13.2.2",
        ...,
        question="At {altitude_km} km altitude, ...",
        parameters=(Parameter("altitude_km", default=250, low=150, high=400,
                              unit="km", decimals=0),),
        answer_range={"speed": (7.5e3, 8e3)},
    )
    def _e13_2_2(*, altitude_km):
        ...

The book prints the default variant (every parameter at its default), whose text
is :attr:`Exercise.question`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from types import MappingProxyType

from rocketlib.exercises.model import (
    DIFFICULTIES,
    KINDS,
    VEHICLE_DESIGN,
    Exercise,
    ExerciseList,
    Part,
)
from rocketlib.exercises.variants import Parameter, Variant, check_template, render

__all__ = ["EXERCISES", "GradedByInstructor", "exercise", "list_exercises", "solution",
           "variant"]


class GradedByInstructor(LookupError):
    """The answer of an assessed exercise, which this copy of rocketlib does not hold.

    A student edition built for a course (``make book-student COURSE=course.toml``) ships
    the solvers of the course's assessed exercises as a stub raising this, so neither
    :func:`solution` nor the browser can reveal their answers; the instructor's
    ``python -m rocketlib.grade`` grades them with the full library.
    """

_REGISTRY: dict[str, Exercise] = {}
_SOLVERS: dict[str, Callable[..., dict]] = {}

EXERCISES = MappingProxyType(_REGISTRY)
"""Every exercise of the course by id (read-only), section by section; in each section the
exercises keep the order in which they were registered (the chapter's problems first)."""


def _require_text(name, value, *, one_line=False):
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{name} must be a non-empty str, got {value!r}")
    if one_line and "\n" in value:
        raise ValueError(f"{name} must be one line, got {value!r}")


def _answer_range(id, answer_range, parts, parameters):
    """``answer_range`` checked: a finite (low, high) per part, given only with parameters."""
    if not parameters:
        if answer_range:
            raise ValueError(f"answer_range of {id} is for an exercise with parameters")
        return MappingProxyType({})
    # a vehicle design has no range: any design meeting the requirement passes
    parts = [p for p in parts if p.kind != VEHICLE_DESIGN]
    if not parts and answer_range is None:
        return MappingProxyType({})
    if not isinstance(answer_range, dict) or set(answer_range) != {p.name for p in parts}:
        raise ValueError(f"answer_range of {id} must give a (low, high) for each part "
                         f"({', '.join(p.name for p in parts)}), got {answer_range!r}")
    checked = {}
    for part in parts:
        bounds = answer_range[part.name]
        if (not isinstance(bounds, tuple) or len(bounds) != 2
                or not all(isinstance(b, (int, float)) and math.isfinite(b) for b in bounds)
                or not bounds[0] < bounds[1]):
            raise ValueError(f"answer_range[{part.name!r}] of {id} must be a (low, high) pair "
                             f"of finite numbers with low < high, got {bounds!r}")
        checked[part.name] = (float(bounds[0]), float(bounds[1]))
    return MappingProxyType(checked)


def exercise(id, *, section, title, question, parts, difficulty, kind, printed=None,
             figure=None, parameters=(), answer_range=None, valid=None, grading_notes="",
             misconceptions=()):
    """Register the decorated function as the solver of a new exercise.

    Parameters
    ----------
    id : str
        The exercise's id, e.g. ``"E13.5.3"``; unique, without spaces.
    section : str
        The section it belongs to, e.g. ``"13.5"`` (its exercise page).
    title : str
        One line saying what it asks.
    question : str
        The question with all its data, in plain text (it is also shown by
        ``print(exercise)``). With ``parameters``, a str.format template with a
        ``{name}`` (or ``{name:,}``: thousands separated) placeholder for each, a
        literal brace doubled.
    parts : sequence of Part
        The numbers it asks for, each with its SI unit and tolerance.
    difficulty : str
        One of :data:`~rocketlib.exercises.model.DIFFICULTIES`: ``"warm-up"``,
        ``"standard"`` or ``"challenge"``.
    kind : str
        One of :data:`~rocketlib.exercises.model.KINDS`, e.g. ``"figure reading"``.
    printed : str, optional
        The chapter's printed answer (for the chapter's problems).
    figure : str, optional
        The interactive figure it is worked with, e.g. ``"Fig. 13.3"``.
    parameters : sequence of Parameter, optional
        The inputs that vary from student to student; default none (one fixed
        statement).
    answer_range : dict, optional
        With ``parameters``: part name -> (low, high), the sensible range every
        variant's answer lies in, in the part's SI unit (the tests prove it over
        1,000 seeds); none for a ``"vehicle design"`` part.
    valid : callable, optional
        ``valid(values) -> bool``: constraints between the parameters that a drawn
        variant must meet (a draw that fails is redrawn).
    grading_notes : str, optional
        For the instructor: what earns partial credit, what to look for in the
        working; no number of any variant (the instructor pack prints it, the book
        never does). Every exercise of the catalogue has them (a test says so).
    misconceptions : sequence of str, optional
        The usual wrong turns, one line each.

    Returns
    -------
    callable
        The decorator; it returns the solver unchanged. The solver takes the
        parameters' values as keyword arguments (none without parameters), each
        in its parameter's unit, and returns a dict with one value per part name,
        in the part's SI unit.

    Raises
    ------
    ValueError
        For a duplicate id or any malformed field (checked at registration, i.e.
        on import).
    """
    _require_text("id", id, one_line=True)
    if any(ch.isspace() for ch in id):
        raise ValueError(f"id must have no spaces, got {id!r}")
    if id in _REGISTRY:
        raise ValueError(f"id {id!r} is already registered")
    _require_text("section", section, one_line=True)
    _require_text("title", title, one_line=True)
    _require_text("question", question)
    parts = tuple(parts)
    if not parts or not all(isinstance(p, Part) for p in parts):
        raise ValueError(f"parts of {id} must be a non-empty sequence of Part, got {parts!r}")
    names = [p.name for p in parts]
    if len(set(names)) != len(names):
        raise ValueError(f"parts of {id} must have distinct names, got {names}")
    for name, value, allowed in (("difficulty", difficulty, DIFFICULTIES), ("kind", kind, KINDS)):
        if value not in allowed:
            raise ValueError(f"{name} of {id} must be one of {allowed}, got {value!r}")
    for name, value in (("printed", printed), ("figure", figure)):
        if value is not None:
            _require_text(name, value)
    if not isinstance(grading_notes, str):
        raise ValueError(f"grading_notes of {id} must be a str, got {grading_notes!r}")
    misconceptions = tuple(misconceptions)
    for item in misconceptions:
        _require_text(f"each of the misconceptions of {id}", item, one_line=True)
    parameters = tuple(parameters)
    if not all(isinstance(p, Parameter) for p in parameters):
        raise ValueError(f"parameters of {id} must be a sequence of Parameter, "
                         f"got {parameters!r}")
    ranges = _answer_range(id, answer_range, parts, parameters)
    template = None
    if parameters:
        check_template(id, question, parameters, valid)
        template = question
        question = render(template, parameters, {p.name: p.default for p in parameters})
    elif valid is not None:
        raise ValueError(f"valid of {id} is for an exercise with parameters")
    new = Exercise(id=id, section=section, title=title, question=question, parts=parts,
                   printed=printed, figure=figure, difficulty=difficulty, kind=kind,
                   parameters=parameters, template=template,
                   answer_range=ranges, valid=valid, grading_notes=grading_notes,
                   misconceptions=misconceptions)

    def register(solver):
        if not callable(solver):
            raise ValueError(f"@exercise({id!r}) must decorate the function that solves it")
        _SOLVERS[id] = solver
        _REGISTRY[id] = new
        ordered = sorted(_REGISTRY.values(), key=lambda e: e.section)  # stable within a section
        _REGISTRY.clear()
        _REGISTRY.update((e.id, e) for e in ordered)
        return solver

    return register


def _lookup(exercise_id):
    if not isinstance(exercise_id, str) or exercise_id not in _REGISTRY:
        raise ValueError(f"exercise_id must be one of {', '.join(_REGISTRY)}, "
                         f"got {exercise_id!r}")
    return _REGISTRY[exercise_id]


def variant(exercise_id, seed=None) -> Variant:
    """The values of one variant of an exercise.

    Parameters
    ----------
    exercise_id : str
        An id of :data:`EXERCISES`, e.g. ``"P13.3"``.
    seed : int, optional
        An int in [0, 2**64), from :func:`~rocketlib.exercises.seed_for`; default
        (None) the book's own values.

    Returns
    -------
    Variant
        The exercise id, the seed and the values, parameter name -> value in the
        parameter's unit (empty for an exercise without parameters).

    Raises
    ------
    ValueError
        For an unknown exercise id or a bad seed.

    Examples
    --------
    Problem 13.3 as the book prints it, and one student's variant of it:

    >>> dict(variant("P13.3").values)
    {'payload': 3500.0, 'delta_v_kms': 4.22, 'isp': 450.0}
    >>> from rocketlib.exercises import EXERCISES, seed_for
    >>> seed = seed_for(course_key="AE 4301 2027", student_id="s1234567", exercise_id="P13.3")
    >>> dict(variant("P13.3", seed).values)
    {'payload': 3873.0, 'delta_v_kms': 4.29, 'isp': 455.0}
    >>> print(EXERCISES["P13.3"].statement(seed))  # doctest: +NORMALIZE_WHITESPACE
    A tug based in low earth orbit is refuelled before each trip, takes a 3873 kg payload to
    geostationary orbit, leaves it there and returns. Each leg needs 4.29 km/s; Isp = 455 s;
    the outbound leg burns four times the propellant of the return leg. Find the tug's empty
    mass.
    """
    return _lookup(exercise_id).variant(seed)


# Variants that show the same values have the same answers: cached by values, not by seed.
@functools.lru_cache(maxsize=4096)
def _solve(exercise_id, items):
    exercise_ = _REGISTRY[exercise_id]
    values = _SOLVERS[exercise_id](**dict(items))
    missing = set(exercise_.part_names) - set(values)
    if missing:
        raise ValueError(f"the solver of {exercise_id} returned no value for "
                         f"{', '.join(sorted(missing))}")
    # a vehicle design part's "solution" is the requirement that judges a design
    return MappingProxyType({p.name: values[p.name] if p.kind == VEHICLE_DESIGN
                             else float(values[p.name]) for p in exercise_.parts})


def solution(exercise_id, seed=None):
    """The solution of an exercise: part name -> value in the part's SI unit (cached).

    For a ``"vehicle design"`` part the value is the requirement any design is judged by
    (:class:`~rocketlib.exercises.design.StagedVehicleRequirement`), not a design.

    For the checker; not shown to students by any page.

    Parameters
    ----------
    exercise_id : str
        An id of :data:`EXERCISES`.
    seed : int, optional
        The variant's seed (see :func:`variant`); default the book's values.
    """
    return _solve(exercise_id, tuple(variant(exercise_id, seed).values.items()))


def list_exercises(section=None):
    """The exercises, or those of one section; shows as their ids and titles.

    Parameters
    ----------
    section : str, optional
        A chapter section, e.g. ``"13.4"``; default all.

    Returns
    -------
    ExerciseList
        A tuple of :class:`~rocketlib.exercises.Exercise` that prints (and shows in
        Jupyter) as one line per exercise: id and title.

    Raises
    ------
    ValueError
        For a section that has no exercises (the message lists those that have).

    Examples
    --------
    >>> print(list_exercises(section="13.3"))  # doctest: +NORMALIZE_WHITESPACE
    E13.3.1  Effective exhaust velocity at sea level and in vacuum
    E13.3.2  Specific impulse from thrust and flow, and the burn time
    E13.3.3  How much thrust the engine of E13.3.1 gains from sea level to vacuum
    """
    if section is None:
        return ExerciseList(_REGISTRY.values())
    found = ExerciseList(e for e in _REGISTRY.values() if e.section == section)
    if not found:
        sections = sorted({e.section for e in _REGISTRY.values()})
        raise ValueError(f"section must be one of {sections}, got {section!r}")
    return found
