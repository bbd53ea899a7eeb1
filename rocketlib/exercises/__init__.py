"""The course's exercises and a self-check that never gives the answer away.

Every exercise has an id, a one-line title, the question, and one or more
*parts*, each a number with an SI unit and a stated tolerance. Ids:

* ``"P13.n"``: the chapter's Problem 13.n (``"P13.1"`` is our own problem of the
  same kind, the chapter's data table being missing from our copy);
* ``"E13.s.k"``: our exercise k on Section 13.s.

:func:`check` compares a student's answer with rocketlib's own solution::

    from rocketlib.exercises import check
    check("E13.2.2", 7.5, unit="km/s")           # one part: a number
    check("E13.2.2", (7.5, "km/s"))              # ... or a (number, unit) pair
    check("P13.4", {"n": 2.04, "delta_v": 6500})  # several parts: a dict by part name
    check("P13.4", {"delta_v": (6.50, "km/s")})   # a part with its own unit

``list_exercises(section="13.4")`` shows the ids and titles of a section, and
``print(EXERCISES["P13.4"])`` the question.

Most exercises have per-student variants: their data are
:class:`~rocketlib.exercises.variants.Parameter` objects, and a seed made from a
course key, the student's id and the exercise id picks the numbers::

    seed = seed_for(course_key="...", student_id="s1234567", exercise_id="P13.3")
    EXERCISES["P13.3"].statement(seed)     # the student's question
    check("P13.3", 2500, seed=seed)        # graded against that variant

Without a seed, everything is the book's own variant.

The package has three layers: :mod:`~rocketlib.exercises.model` (parts, exercises,
verdicts, units), :mod:`~rocketlib.exercises.registry` (the ``@exercise``
decorator, :data:`EXERCISES` and :func:`variant`) and :mod:`~rocketlib.exercises.checker`
(:func:`check`), with :mod:`~rocketlib.exercises.variants` (parameters, seeds and
the draw) beneath them; the exercises themselves are written once each, in
:mod:`~rocketlib.exercises.catalogue`.
"""

from rocketlib.exercises import catalogue as _catalogue  # noqa: F401  (registers the exercises)
from rocketlib.exercises.checker import check
from rocketlib.exercises.model import UNITS, CheckResult, Exercise, ExerciseList, Part, PartCheck
from rocketlib.exercises.registry import (
    EXERCISES,
    GradedByInstructor,
    exercise,
    list_exercises,
    variant,
)
from rocketlib.exercises.variants import Parameter, Variant, seed_for

__all__ = [
    "EXERCISES",
    "UNITS",
    "CheckResult",
    "Exercise",
    "ExerciseList",
    "GradedByInstructor",
    "Parameter",
    "Part",
    "PartCheck",
    "Variant",
    "check",
    "exercise",
    "list_exercises",
    "seed_for",
    "variant",
]

