"""Shared input checks: one helper per kind of check, one message style.

Every public function of rocketlib rejects impossible input with a ValueError
whose message names the parameter, its value and what is allowed, e.g.
``structural_ratio must be in (0, 1), got 1.2``.

One rule for input types, everywhere:

* a number is a Python or numpy real (``int``, ``float``, ``np.float64``, ...) or a
  0-d numpy array holding one; booleans are not numbers;
* text is never a number, alone or inside a list (``"390"`` is rejected, with a
  message that says so, never converted);
* the functions with a natural element-wise form (the rocket equation
  :func:`~rocketlib.delta_v`, :func:`~rocketlib.propellant_fraction`, the thrust
  functions, :func:`~rocketlib.mass_ratio`) take arrays as well, checked entry by
  entry (:func:`real_values`); every other scalar input takes one value at a time
  and says so when given a sequence.
"""

from __future__ import annotations

import math
import numbers

import numpy as np


class InfeasibleDesignError(ValueError):
    """The inputs are each valid, but no design meets the requirement together."""


def _fmt(value) -> str:
    return repr(value) if isinstance(value, str) else f"{value!s}"


def _unwrap(value):
    """A 0-d numpy array as the scalar it holds; anything else unchanged."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return value[()]
    return value


def _is_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool | np.bool_)


def require_real(name: str, value) -> float:
    """Return ``value`` as a float; reject non-numbers, booleans, NaN and infinity.

    A numpy scalar or 0-d array is a number; a string, a sequence or an array of
    several values is not (the message says to give one value at a time).
    """
    value = _unwrap(value)
    if isinstance(value, str | bytes):
        raise ValueError(f"{name} must be a real number, got the text {value!r} "
                         f"(give the number itself, not a string)")
    if isinstance(value, np.ndarray | list | tuple):
        raise ValueError(f"{name} must be a real number (one value at a time), got {_fmt(value)}")
    if not _is_number(value):
        raise ValueError(f"{name} must be a real number, got {_fmt(value)}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def _leaves(values):
    """The entries of nested lists and tuples (an array counts as one entry)."""
    for v in values:
        if isinstance(v, list | tuple):
            yield from _leaves(v)
        else:
            yield v


def _numeric_array(name: str, values) -> np.ndarray:
    """``values`` (a list, tuple or array) as a float array; no text, booleans or ragged lists."""
    if isinstance(values, list | tuple):
        leaves = list(_leaves(values))
        if any(isinstance(v, str | bytes) for v in leaves):
            raise ValueError(f"{name} must be numbers, got text in {_fmt(values)} "
                             f"(give the numbers themselves, not strings)")
        if any(isinstance(v, bool | np.bool_) for v in leaves):
            raise ValueError(f"{name} must be numbers, got a boolean in {_fmt(values)}")
    try:
        array = np.asarray(values)
    except (TypeError, ValueError):  # ragged nesting
        raise ValueError(f"{name} must be numbers, got {_fmt(values)}") from None
    if array.dtype.kind in "USO" and any(isinstance(v, str | bytes) for v in array.flat):
        raise ValueError(f"{name} must be numbers, got text in {_fmt(values)} "
                         f"(give the numbers themselves, not strings)")
    if array.dtype.kind == "O":
        if not all(_is_number(_unwrap(v)) for v in array.flat):
            raise ValueError(f"{name} must be numbers, got {_fmt(values)}")
        array = array.astype(float)
    elif array.dtype.kind not in "iuf":  # booleans, complex numbers, dates ...
        raise ValueError(f"{name} must be numbers, got {_fmt(values)}")
    return array.astype(float)


def real_values(name: str, value):
    """A number as a float, or a list/tuple/array of numbers as a float ndarray; all finite.

    For the element-wise functions. Text, booleans and empty or ragged sequences
    are rejected, also inside a list.
    """
    value = _unwrap(value)
    if not isinstance(value, np.ndarray | list | tuple):
        return require_real(name, value)
    array = _numeric_array(name, value)
    if array.size == 0:
        raise ValueError(f"{name} must be a number or a non-empty array of numbers, got "
                         f"{_fmt(value)}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must contain only finite numbers, got {_fmt(value)}")
    return array


def _check_values(name, value, ok, allowed):
    """Apply ``ok`` to a float or (element-wise) to an array; ``allowed`` says what is allowed."""
    if isinstance(value, np.ndarray):
        if not np.all(ok(value)):
            raise ValueError(f"{name} must be {allowed} everywhere, got {_fmt(value)}")
    elif not ok(value):
        raise ValueError(f"{name} must be {allowed}, got {value}")
    return value


def positive_values(name: str, value):
    """:func:`real_values`, every entry > 0."""
    return _check_values(name, real_values(name, value), lambda v: v > 0, "> 0")


def nonnegative_values(name: str, value):
    """:func:`real_values`, every entry >= 0."""
    return _check_values(name, real_values(name, value), lambda v: v >= 0, ">= 0")


def open_unit_values(name: str, value):
    """:func:`real_values`, every entry in (0, 1)."""
    return _check_values(name, real_values(name, value), lambda v: (v > 0) & (v < 1), "in (0, 1)")


def broadcast(**values):
    """Check that the named inputs broadcast together; return them unchanged."""
    try:
        np.broadcast_shapes(*(np.shape(v) for v in values.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in values.items())
        raise ValueError(f"{' and '.join(values)} must have shapes that broadcast together, "
                         f"got {shapes}") from None
    return values.values()


def scalar_or_array(value):
    """A 0-d result as a float, anything else as the ndarray it is."""
    return float(value) if np.ndim(value) == 0 else value


def require_positive(name: str, value) -> float:
    value = require_real(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    return value


def require_nonnegative(name: str, value) -> float:
    value = require_real(name, value)
    if value < 0:
        raise ValueError(f"{name} must be >= 0, got {value}")
    return value


def require_open_unit(name: str, value) -> float:
    value = require_real(name, value)
    if not 0 < value < 1:
        raise ValueError(f"{name} must be in (0, 1), got {value}")
    return value


def require_greater(name: str, value, bound: float, bound_text: str | None = None) -> float:
    """Require ``value > bound``; ``bound_text`` describes the bound in the message."""
    value = require_real(name, value)
    if not value > bound:
        raise ValueError(f"{name} must be > {bound_text or bound}, got {value}")
    return value


def require_in_interval(name: str, value, low: float, high: float, *, closed_high=False) -> float:
    """Require ``low < value < high`` (or ``<= high`` when ``closed_high``)."""
    value = require_real(name, value)
    inside = low < value <= high if closed_high else low < value < high
    if not inside:
        bracket = "]" if closed_high else ")"
        raise ValueError(f"{name} must be in ({low}, {high}{bracket}, got {value}")
    return value


def require_int_at_least(name: str, value, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer >= {low}, got {_fmt(value)}")
    if value < low:
        raise ValueError(f"{name} must be an integer >= {low}, got {value}")
    return int(value)


def as_float_array(name: str, values, *, length: int | None = None) -> np.ndarray:
    """Return a 1-D float array of finite values; a scalar is not accepted."""
    values = _unwrap(values)
    if not isinstance(values, np.ndarray | list | tuple):
        raise ValueError(f"{name} must be a sequence of numbers, got {_fmt(values)}")
    array = _numeric_array(name, values)
    if array.ndim != 1 or array.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D sequence, got {_fmt(values)}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must contain only finite numbers, got {_fmt(values)}")
    if length is not None and array.size != length:
        raise ValueError(
            f"{name} must have {length} entries (one per stage), got {array.size}: {_fmt(values)}"
        )
    return array


def require_less(name: str, value, bound: float, bound_text: str | None = None) -> float:
    """Require ``value < bound``; ``bound_text`` describes the bound in the message."""
    value = require_real(name, value)
    if not value < bound:
        raise ValueError(f"{name} must be < {bound_text or bound}, got {value}")
    return value


def frozen_array(values) -> np.ndarray:
    """Return ``values`` as a read-only float array, so a frozen result stays frozen."""
    array = np.array(values, dtype=float)
    array.flags.writeable = False
    return array


def reader_number(value, *, integer=False):
    """(number, '') from a number or the text a reader typed, else (None, what is wrong).

    For the explorers' number boxes and the book's answer boxes: a typographic minus (as
    pasted from a page) is a minus; a comma is refused, never guessed (decimal or
    thousands); a value that is not finite is refused. Never raises.

    >>> reader_number("\u22121.5")
    (-1.5, '')
    >>> reader_number("1,5")
    (None, "'1,5' is not a number (write the decimal point as '.')")
    """
    if isinstance(value, str):
        text = value.strip().replace("\u2212", "-")  # a typographic minus, as pasted
        if not text:
            return None, "enter a number"
        if "," in text:
            return None, f"{text!r} is not a number (write the decimal point as '.')"
        try:
            value = float(text)
        except ValueError:
            return None, f"{text!r} is not a number"
    elif isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        return None, f"{value!r} is not a number"
    if not math.isfinite(value):
        return None, "enter a finite number"
    if integer:
        if value != int(value):
            return None, f"{value:g} is not a whole number"
        return int(value), ""
    return float(value), ""
