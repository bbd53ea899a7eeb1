"""Per-student variants of an exercise: its inputs drawn from their ranges, the same everywhere.

An exercise may declare its inputs as :class:`Parameter` objects, each with the
chapter's (or our) value, a range, the unit the statement shows and the number of
decimals it shows. A *seed* picks one variant: :func:`seed_for` makes it from a
course key, a student's id and the exercise id, and :func:`draw_variant` draws the
values from it. No ``random``, no numpy generator and no ``hash()`` take part: the
draw is SHA-256 in counter mode and integer arithmetic up to one final division, so
CPython and Pyodide give the same numbers bit for bit. No seed (``None``) gives the
default variant, the values the book prints.

:func:`rocketlib.exercises.variant` looks up an exercise and draws its variant;
this module knows nothing of the registry.
"""

from __future__ import annotations

import hashlib
import math
import string
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

__all__ = ["MAX_TRIES", "Parameter", "Variant", "draw_variant", "render", "seed_for"]

SEED_BITS = 64
"""A seed is an int in [0, 2**64): the first 8 bytes of a SHA-256 digest."""

MAX_TRIES = 100
"""How many draws :func:`draw_variant` makes before it gives up on the ``valid`` predicate."""

# Fixed prefix of every drawn message: a change of the scheme must change this tag.
_DRAW_TAG = b"rocketlib.exercises.variants/1"
_FRACTION_BITS = 53
# The format specs a statement may give a placeholder: none, or "," for thousands separators.
_SPECS = ("", ",")


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _scaled(value, decimals):
    """``value`` as an integer count of 10**-decimals, or None when it has more decimals."""
    count = round(value * 10**decimals)
    return count if count / 10**decimals == value else None


@dataclass(frozen=True)
class Parameter:
    """One input of an exercise that varies from student to student.

    Attributes
    ----------
    name : str
        Its placeholder in the question (``{name}``) and the solver's keyword
        argument; a Python identifier. Say a unit that is not SI in the name
        (``altitude_km``).
    default : float
        The value of the book's own statement (the default variant), in ``unit``.
    low, high : float
        The range it is drawn from, uniformly, ends included, in ``unit``;
        ``low <= default <= high``.
    unit : str
        The unit the statement shows it in (``"km"``, ``"deg"``, ``"m/s"``), or
        ``""`` for a pure number; the solver receives the value in this unit.
    decimals : int
        How many decimals the statement shows, >= 0. A drawn value is rounded to
        them, so the student reads exactly the number the solver uses; ``default``,
        ``low`` and ``high`` must have no more decimals than this.

    Raises
    ------
    ValueError
        For a name that is not an identifier, a non-finite or out-of-order value,
        a negative or non-integer ``decimals``, or a value with more decimals.

    Examples
    --------
    >>> Parameter("altitude_km", default=5, low=1, high=20, unit="km", decimals=0).text(5.0)
    '5'
    """

    name: str
    default: float
    low: float
    high: float
    unit: str
    decimals: int

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise ValueError(f"name must be a Python identifier (the placeholder and the "
                             f"solver's keyword), got {self.name!r}")
        if not isinstance(self.decimals, int) or isinstance(self.decimals, bool) \
                or self.decimals < 0:
            raise ValueError(f"decimals of parameter {self.name!r} must be an int >= 0, "
                             f"got {self.decimals!r}")
        for field_name in ("default", "low", "high"):
            value = getattr(self, field_name)
            if not _is_number(value) or not math.isfinite(value):
                raise ValueError(f"{field_name} of parameter {self.name!r} must be a finite "
                                 f"number, got {value!r}")
            object.__setattr__(self, field_name, float(value))
            if _scaled(value, self.decimals) is None:
                raise ValueError(f"{field_name} of parameter {self.name!r} must have at most "
                                 f"{self.decimals} decimals (its decimals), got {value!r}")
        if not self.low <= self.default <= self.high:
            raise ValueError(f"parameter {self.name!r} needs low <= default <= high, got "
                             f"low={self.low!r}, default={self.default!r}, high={self.high!r}")
        if not isinstance(self.unit, str):
            raise ValueError(f"unit of parameter {self.name!r} must be a str ('' for a pure "
                             f"number), got {self.unit!r}")

    def text(self, value, spec=""):
        """``value`` as the statement shows it: ``decimals`` decimals, ``","`` for thousands.

        Parameters
        ----------
        value : float
            A value of this parameter, in :attr:`unit`.
        spec : str, optional
            ``""`` (default) or ``","`` for thousands separators, as in ``{name:,}``.

        Returns
        -------
        str
            The number without its unit, e.g. ``"150,000"`` or ``"0.10"``.
        """
        if spec not in _SPECS:
            raise ValueError(f"the format of {{{self.name}}} must be one of {_SPECS}, "
                             f"got {spec!r}")
        return f"{value:{spec}.{self.decimals}f}"


@dataclass(frozen=True)
class Variant:
    """The values of one variant of an exercise.

    Attributes
    ----------
    exercise_id : str
        The exercise it belongs to.
    seed : int or None
        The seed it was drawn with; None for the default variant (the book's values).
    values : Mapping[str, float]
        Parameter name -> value, in the parameter's unit, rounded to its decimals
        (read-only, in the order the parameters are declared).
    """

    exercise_id: str
    seed: int | None
    values: Mapping[str, float]


def _require_text(name, value):
    if not isinstance(value, str) or not value:
        raise ValueError(f"{name} must be a non-empty str, got {value!r}")


def _encode(*texts):
    """The texts as bytes that no other texts give: each UTF-8, after its 4-byte length."""
    chunks = []
    for text in texts:
        data = text.encode("utf-8")
        chunks.append(len(data).to_bytes(4, "big") + data)
    return b"".join(chunks)


def seed_for(*, course_key, student_id, exercise_id):
    """The seed of one student's variant of one exercise: a stable hash of the three.

    Parameters
    ----------
    course_key : str
        The instructor's key for a run of the course (keep it private: with it
        anyone can compute every student's variant).
    student_id : str
        The student's id, as the instructor's list has it.
    exercise_id : str
        The exercise's id, e.g. ``"P13.3"``.

    Returns
    -------
    int
        The first 8 bytes, big-endian, of the SHA-256 digest of the three strings
        (UTF-8, each after its 4-byte length, so no two triples share an
        encoding): an int in [0, 2**64).

    Raises
    ------
    ValueError
        When any of the three is not a non-empty str.

    Examples
    --------
    >>> seed_for(course_key="AE 4301 2027", student_id="s1234567", exercise_id="P13.3")
    4914140339523778264
    """
    _require_text("course_key", course_key)
    _require_text("student_id", student_id)
    _require_text("exercise_id", exercise_id)
    digest = hashlib.sha256(_encode(course_key, student_id, exercise_id)).digest()
    return int.from_bytes(digest[:8], "big")


def require_seed(seed):
    """``seed`` if it is None or an int in [0, 2**64), else a ValueError."""
    if seed is None:
        return None
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**SEED_BITS:
        raise ValueError(f"seed must be None (the book's values) or an int in [0, 2**64), "
                         f"e.g. from seed_for(...), got {seed!r}")
    return seed


def _bits(seed, exercise_id, name, counter):
    """53 bits from SHA-256 of (tag, seed, exercise id, parameter name, counter)."""
    message = _DRAW_TAG + seed.to_bytes(8, "big") + _encode(exercise_id, name) \
        + counter.to_bytes(4, "big")
    return int.from_bytes(hashlib.sha256(message).digest()[:8], "big") >> (64 - _FRACTION_BITS)


def _draw(parameter, bits):
    """The value that 53 random ``bits`` pick: uniform on the grid of its decimals in range."""
    scale = 10**parameter.decimals
    low, high = _scaled(parameter.low, parameter.decimals), _scaled(parameter.high,
                                                                    parameter.decimals)
    count = low + (bits * (high - low + 1) >> _FRACTION_BITS)  # integers only, then
    return count / scale  # one correctly rounded division, the same in every runtime


def draw_variant(parameters, *, exercise_id, seed, valid=None):
    """The values of one variant of an exercise's parameters.

    Each value is drawn uniformly from the values its parameter can show (the
    multiples of 10**-decimals from ``low`` to ``high``) by the first 53 bits of
    SHA-256 of the seed, the exercise id, the parameter's name and a counter. When
    ``valid`` rejects a draw, all the parameters are drawn again with the next
    counter, at most :data:`MAX_TRIES` times.

    Parameters
    ----------
    parameters : sequence of Parameter
        The exercise's parameters.
    exercise_id : str
        The exercise's id (it enters the draw, so two exercises with a parameter of
        the same name differ even for one seed).
    seed : int or None
        An int in [0, 2**64) (see :func:`seed_for`), or None for every default.
    valid : callable, optional
        ``valid(values) -> bool`` for constraints between parameters (e.g. the
        propellant of a stage less than its mass); ``values`` is a dict name -> value.

    Returns
    -------
    Variant
        The exercise id, the seed and the values.

    Raises
    ------
    ValueError
        For a bad seed, or when ``valid`` rejects :data:`MAX_TRIES` draws in a row.

    Examples
    --------
    >>> p = (Parameter("isp", default=320, low=280, high=460, unit="s", decimals=0),)
    >>> draw_variant(p, exercise_id="E13.4.1", seed=None).values["isp"]
    320.0
    >>> draw_variant(p, exercise_id="E13.4.1", seed=2027).values["isp"]
    430.0
    """
    seed = require_seed(seed)
    _require_text("exercise_id", exercise_id)
    parameters = tuple(parameters)
    if seed is None:
        values = {p.name: p.default for p in parameters}
        return Variant(exercise_id, None, MappingProxyType(values))
    for counter in range(MAX_TRIES):
        values = {p.name: _draw(p, _bits(seed, exercise_id, p.name, counter))
                  for p in parameters}
        if valid is None or valid(dict(values)):
            return Variant(exercise_id, seed, MappingProxyType(values))
    raise ValueError(f"no valid variant of {exercise_id} in {MAX_TRIES} draws for seed "
                     f"{seed}: its parameters' ranges hardly meet its constraints")


def placeholders(template):
    """The ``(name, spec)`` of every ``{name}`` or ``{name:spec}`` in a str.format template."""
    found = []
    for _, name, spec, conversion in string.Formatter().parse(template):
        if name is None:
            continue
        if not name.isidentifier() or conversion is not None or spec not in _SPECS:
            raise ValueError(f"a placeholder must be {{name}} or {{name:,}}, got "
                             f"{{{name}{'!' + conversion if conversion else ''}"
                             f"{':' + spec if spec else ''}}}")
        found.append((name, spec))
    return found


class _Shown:
    """A value that formats itself as its parameter shows it (for str.format)."""

    def __init__(self, parameter, value):
        self.parameter, self.value = parameter, value

    def __format__(self, spec):
        return self.parameter.text(self.value, spec)


def render(template, parameters: Sequence[Parameter], values: Mapping[str, float]) -> str:
    """A question template filled with a variant's values, each at its parameter's decimals.

    Parameters
    ----------
    template : str
        The question with ``{name}`` (or ``{name:,}``, thousands separated)
        placeholders; a literal brace is written ``{{`` or ``}}``.
    parameters : sequence of Parameter
        The exercise's parameters.
    values : Mapping[str, float]
        A variant's values (:attr:`Variant.values`).

    Returns
    -------
    str
        The question as the student reads it.

    Examples
    --------
    >>> p = (Parameter("mass", default=150000, low=1e5, high=2e5, unit="kg", decimals=0),)
    >>> render("a {mass:,} kg vehicle", p, {"mass": 150000})
    'a 150,000 kg vehicle'
    """
    by_name = {p.name: p for p in parameters}
    return template.format(**{name: _Shown(by_name[name], values[name]) for name in by_name})


def check_template(exercise_id, template, parameters: Sequence[Parameter],
                   valid: Callable | None = None):
    """Raise ValueError unless the template's placeholders are exactly the parameters' names."""
    names = [p.name for p in parameters]
    if len(set(names)) != len(names):
        raise ValueError(f"parameters of {exercise_id} must have distinct names, got {names}")
    used = {name for name, _ in placeholders(template)}
    if used != set(names):
        raise ValueError(f"the question of {exercise_id} must use each parameter as a "
                         f"placeholder: missing {sorted(set(names) - used)}, unknown "
                         f"{sorted(used - set(names))}")
    if valid is not None:
        if not callable(valid):
            raise ValueError(f"valid of {exercise_id} must be callable, got {valid!r}")
        if not valid({p.name: p.default for p in parameters}):
            raise ValueError(f"valid of {exercise_id} rejects the default variant")
