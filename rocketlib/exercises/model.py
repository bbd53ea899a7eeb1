"""What an exercise is: its parts, the units they may be answered in, and the verdicts.

Plain frozen dataclasses; the registry (:mod:`rocketlib.exercises.registry`) collects
the exercises and the checker (:mod:`rocketlib.exercises.checker`) grades answers.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from rocketlib.constants import ATM
from rocketlib.exercises.variants import Parameter, Variant, draw_variant, render

__all__ = ["DIFFICULTIES", "KINDS", "UNITS", "CheckResult", "Exercise", "ExerciseList", "Part",
           "PartCheck"]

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
"""The units :func:`~rocketlib.exercises.check` converts from: unit -> (dimension, size in SI).

The SI unit of each dimension is the one of size 1 (angles in degrees, the
project's convention). A part's own unit is always one of these SI units.
"""

DIMENSIONLESS = ""

DIFFICULTIES = ("warm-up", "standard", "challenge")
"""How hard an exercise is, for an instructor choosing what to set.

A warm-up applies one equation once; a standard exercise chains a few steps or reads one
back; a challenge needs a simulation aimed at a target, a search, or a design choice.
"""

KINDS = ("calculation", "figure reading", "design", "derivation", "find the error", "estimate",
         "programming")
"""What an exercise asks a student to do: compute a number, read one off a live figure,
choose a design (the lightest vehicle, the best split) that meets a requirement, derive
a result from the chapter's equations (and then check it with a number), find what is
wrong in a piece of reasoning and put it right (the number then checks the repair), or
estimate a number without the full calculation (judged against the full one, within a
tolerance an estimate can meet), or write a program (an integrator) whose numbers are then
checked against the library's."""

PART_KINDS = ("", "specific impulse", "exhaust velocity", "vehicle design")
"""What :attr:`Part.kind` may say; the two named quantities get the Isp <-> c = Isp g0 hint.
A ``"vehicle design"`` part is answered by a design, not a number: a list of stages
(:func:`rocketlib.exercises.design.read_design`), judged by the requirement the exercise's
solver returns (:class:`~rocketlib.exercises.design.StagedVehicleRequirement`)."""

VEHICLE_DESIGN = "vehicle design"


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
        Its SI unit (a key of :data:`UNITS` of size 1), or ``""`` for a pure number.
    rel_tol : float
        Accepted relative error (0.01 = 1 %); 0 when ``abs_tol`` is used.
    abs_tol : float
        Accepted absolute error, in ``unit``; 0 when ``rel_tol`` is used.
    integer : bool
        True when the answer is a whole number that must be exact (a count).
    kind : str
        ``"specific impulse"`` or ``"exhaust velocity"`` for those quantities (an
        answer given as the other one, c = Isp g0, then gets a hint); ``"vehicle design"``
        for a part answered by a design that any vehicle meeting the requirement passes
        (pure number unit ``""``; its tolerances are not used); else ``""``.

    Raises
    ------
    ValueError
        When it is made with an unknown or non-SI unit, a bad tolerance or kind:
        an exercise with such a part cannot be registered.
    """

    name: str
    quantity: str
    unit: str = DIMENSIONLESS
    rel_tol: float = 0.01
    abs_tol: float = 0.0
    integer: bool = False
    kind: str = ""

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise ValueError(f"name must be a Python identifier (the dict key of the part), "
                             f"got {self.name!r}")
        if not isinstance(self.quantity, str) or not self.quantity:
            raise ValueError(f"quantity must say in words what part {self.name!r} is, "
                             f"got {self.quantity!r}")
        if self.unit != DIMENSIONLESS:
            if self.unit not in UNITS:
                raise ValueError(f"unit of part {self.name!r} must be one of "
                                 f"{', '.join(map(repr, UNITS))} or '' (a pure number), "
                                 f"got {self.unit!r}")
            if UNITS[self.unit][1] != 1.0:
                si = next(u for u, (d, size) in UNITS.items()
                          if d == UNITS[self.unit][0] and size == 1.0)
                raise ValueError(f"unit of part {self.name!r} must be the SI unit of its "
                                 f"dimension ({si!r}, the unit the solver returns), got "
                                 f"{self.unit!r}")
        if not self.integer and (self.rel_tol > 0) == (self.abs_tol > 0):
            raise ValueError(f"part {self.name!r} needs exactly one of rel_tol > 0 and "
                             f"abs_tol > 0, got rel_tol={self.rel_tol}, abs_tol={self.abs_tol}")
        if self.rel_tol < 0 or self.abs_tol < 0:
            raise ValueError(f"tolerances of part {self.name!r} must be >= 0")
        if self.kind not in PART_KINDS:
            raise ValueError(f"kind of part {self.name!r} must be one of {PART_KINDS}, "
                             f"got {self.kind!r}")
        if self.kind == VEHICLE_DESIGN and (self.unit or self.integer):
            raise ValueError(f"a vehicle design part carries its units in its stages: unit "
                             f"'' and integer False, got {self.unit!r} for part {self.name!r}")
        expected_unit = {"specific impulse": "s", "exhaust velocity": "m/s"}.get(self.kind)
        if expected_unit and self.unit != expected_unit:
            raise ValueError(f"a {self.kind} part is in {expected_unit}, got unit "
                             f"{self.unit!r} for part {self.name!r}")

    @property
    def tolerance_text(self) -> str:
        """The tolerance in words, e.g. ``"within 1 %"``."""
        if self.kind == VEHICLE_DESIGN:
            return "when it meets every requirement"
        if self.integer:
            return "exactly"
        if self.abs_tol:
            return f"within {self.abs_tol:g}{' ' + self.unit if self.unit else ''}"
        return f"within {100 * self.rel_tol:g} %"

    def _kind_text(self):
        if self.kind == VEHICLE_DESIGN:
            return ("a list of stages, stage 1 first, each a dict of isp (s), "
                    "propellant_mass and empty_mass (kg)")
        if self.integer:
            return "a whole number"
        return f"in {self.unit}" if self.unit else "a pure number"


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
        The question, with all its data: the default variant's (the book's) text.
    parts : tuple of Part
        The numbers it asks for, in order.
    printed : str or None
        The chapter's printed answer (chapter problems only).
    figure : str or None
        The interactive figure it is worked with, e.g. ``"Fig. 13.3"``.
    difficulty : str
        One of :data:`DIFFICULTIES`.
    kind : str
        One of :data:`KINDS`.
    parameters : tuple of Parameter
        The inputs that vary from student to student (empty: one fixed statement).
    template : str or None
        The question with a ``{name}`` placeholder per parameter (None without
        parameters); :meth:`statement` fills it.
    answer_range : Mapping[str, tuple of float]
        Part name -> (low, high), the range every variant's answer lies in, in the
        part's SI unit (empty without parameters).
    valid : callable or None
        ``valid(values) -> bool``, the constraints between parameters that a
        drawn variant must meet (None: none).
    grading_notes : str
        For the instructor who grades by hand: what earns partial credit and what
        to look for in the working (no numbers of any variant). Shown in the
        instructor pack (:mod:`rocketlib.instructor_pack`), on no page of the book.
    misconceptions : tuple of str
        The usual wrong turns, one sentence each, for the same readers.
    """

    id: str
    section: str
    title: str
    question: str
    parts: tuple[Part, ...]
    # Not in the repr (nor the two below): the book's pages show an exercise, and their
    # stored outputs keep the repr of the other fields.
    difficulty: str = field(repr=False)
    kind: str = field(repr=False)
    printed: str | None = None
    figure: str | None = None
    parameters: tuple[Parameter, ...] = field(default=(), repr=False)
    template: str | None = field(default=None, repr=False)
    answer_range: Mapping[str, tuple[float, float]] = field(
        default_factory=lambda: MappingProxyType({}), repr=False, hash=False)
    valid: Callable[[dict], bool] | None = field(default=None, repr=False, compare=False)
    grading_notes: str = field(default="", repr=False)
    misconceptions: tuple[str, ...] = field(default=(), repr=False)

    @property
    def part_names(self) -> tuple[str, ...]:
        """The names of the parts, in order."""
        return tuple(p.name for p in self.parts)

    def variant(self, seed=None) -> Variant:
        """The values of one variant of this exercise (see :func:`rocketlib.exercises.variant`).

        Parameters
        ----------
        seed : int, optional
            From :func:`~rocketlib.exercises.seed_for`; default the book's values.

        Returns
        -------
        Variant
            The exercise id, the seed and the parameter values, each in its
            parameter's unit (none for an exercise without parameters).
        """
        return draw_variant(self.parameters, exercise_id=self.id, seed=seed, valid=self.valid)

    def statement(self, seed=None) -> str:
        """The question of one variant, as the student reads it.

        Parameters
        ----------
        seed : int, optional
            From :func:`~rocketlib.exercises.seed_for`; default the book's values,
            which give :attr:`question`.

        Returns
        -------
        str
            The question with the variant's values, each at its parameter's
            decimals (an exercise without parameters has only :attr:`question`).
        """
        if not self.parameters:
            self.variant(seed)  # checks the seed
            return self.question
        return render(self.template, self.parameters, self.variant(seed).values)

    @property
    def label(self) -> str:
        """Its difficulty and kind in a few words, e.g. ``"Warm-up · calculation"``."""
        return f"{self.difficulty.capitalize()} · {self.kind}"

    @property
    def heading(self) -> str:
        """Its title and label, as its box on the page and ``print(exercise)`` head it."""
        return f"{self.title} ({self.label})"

    def self_check_markdown(self) -> str:
        """How to check an answer to this exercise, as Markdown (no answer in it)."""
        if len(self.parts) == 1:
            (part,) = self.parts
            return (f'*Self-check:* `check("{self.id}", answer)` with the {part.quantity}, '
                    f"{part._kind_text()}; accepted {part.tolerance_text}.")
        lines = [f'*Self-check:* `check("{self.id}", {{...}})` with a dict of any of these parts:',
                 ""]
        lines += [f"- `{p.name}`: {p.quantity}, {p._kind_text()}; accepted {p.tolerance_text}"
                  for p in self.parts]
        return "\n".join(lines)

    def __str__(self) -> str:
        """The exercise as plain text: id, title, question and how to check an answer."""
        how = self.self_check_markdown().replace("*Self-check:* ", "Self-check: ")
        return f"{self.id}: {self.heading}\n\n{self.question}\n\n{how.replace('`', '')}"

    def _repr_markdown_(self) -> str:
        return f"**{self.id}: {self.heading}**\n\n{self.question}\n\n{self.self_check_markdown()}"


class ExerciseList(tuple):
    """A tuple of exercises that shows as their ids and titles (see ``list_exercises``)."""

    def _lines(self):
        width = max((len(e.id) for e in self), default=0)
        return [f"{e.id:<{width}}  {e.title}" for e in self]

    def __repr__(self) -> str:
        return "\n".join(self._lines())

    __str__ = __repr__

    def _repr_markdown_(self) -> str:
        return "\n".join(f"- **{e.id}**: {e.title}" for e in self)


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
    """What :func:`~rocketlib.exercises.check` says about an answer.

    Attributes
    ----------
    exercise_id : str
        The exercise checked.
    parts : tuple of PartCheck
        One verdict per part answered.
    unchecked : tuple of str
        Parts of the exercise that the answer did not give (also :attr:`unanswered`).
    """

    exercise_id: str
    parts: tuple[PartCheck, ...]
    unchecked: tuple[str, ...] = ()

    @property
    def unanswered(self) -> tuple[str, ...]:
        """The parts the answer did not give, in the exercise's order."""
        return self.unchecked

    @property
    def complete(self) -> bool:
        """True when the answer gave every part of the exercise."""
        return not self.unchecked

    @property
    def correct(self) -> bool:
        """True only when every part is answered and every answer is right."""
        return self.complete and all(p.correct for p in self.parts)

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
