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
is checked; its values are cached (it is a pure function of nothing).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from types import MappingProxyType

from rocketlib.exercises.model import Exercise, ExerciseList, Part

__all__ = ["EXERCISES", "exercise", "list_exercises"]

_REGISTRY: dict[str, Exercise] = {}
_SOLVERS: dict[str, Callable[[], dict]] = {}

EXERCISES = MappingProxyType(_REGISTRY)
"""Every exercise of the course by id (read-only), section by section; in each section the
exercises keep the order in which they were registered (the chapter's problems first)."""


def _require_text(name, value, *, one_line=False):
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{name} must be a non-empty str, got {value!r}")
    if one_line and "\n" in value:
        raise ValueError(f"{name} must be one line, got {value!r}")


def exercise(id, *, section, title, question, parts, printed=None, figure=None):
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
        ``print(exercise)``).
    parts : sequence of Part
        The numbers it asks for, each with its SI unit and tolerance.
    printed : str, optional
        The chapter's printed answer (for the chapter's problems).
    figure : str, optional
        The interactive figure it is worked with, e.g. ``"Fig. 13.3"``.

    Returns
    -------
    callable
        The decorator; it returns the solver unchanged. The solver takes no
        arguments and returns a dict with one value per part name, in the
        part's SI unit.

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
    for name, value in (("printed", printed), ("figure", figure)):
        if value is not None:
            _require_text(name, value)
    new = Exercise(id=id, section=section, title=title, question=question, parts=parts,
                   printed=printed, figure=figure)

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


@functools.cache
def solution(exercise_id):
    """The solution of an exercise: part name -> value in the part's SI unit (cached).

    For the checker; not shown to students by any page.
    """
    exercise_ = _REGISTRY[exercise_id]
    values = _SOLVERS[exercise_id]()
    missing = set(exercise_.part_names) - set(values)
    if missing:
        raise ValueError(f"the solver of {exercise_id} returned no value for "
                         f"{', '.join(sorted(missing))}")
    return MappingProxyType({p.name: float(values[p.name]) for p in exercise_.parts})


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
