"""Shared input checks: one helper per kind of check, one message style.

Every public function of rocketlib rejects impossible input with a ValueError
whose message names the parameter, its value and what is allowed, e.g.
``structural_ratio must be in (0, 1), got 1.2``.
"""

from __future__ import annotations

import math
import numbers

import numpy as np


class InfeasibleDesignError(ValueError):
    """The inputs are each valid, but no design meets the requirement together."""


def _fmt(value) -> str:
    return repr(value) if isinstance(value, str) else f"{value!s}"


def require_real(name: str, value) -> float:
    """Return ``value`` as a float; reject non-numbers, booleans, NaN and infinity."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a real number, got {_fmt(value)}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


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
    if np.isscalar(values) or isinstance(values, str):
        raise ValueError(f"{name} must be a sequence of numbers, got {_fmt(values)}")
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a sequence of numbers, got {_fmt(values)}") from None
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


def require_nonnegative_values(name: str, value):
    """Return a scalar as a float, an array-like as a float ndarray; every entry finite and >= 0.

    For inputs that may be one value or an array of them (e.g. an ambient pressure profile).
    """
    if not isinstance(value, np.ndarray | list | tuple):
        return require_nonnegative(name, value)
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        array = np.asarray(None)
    if array.dtype.kind not in "iuf" or array.size == 0:
        raise ValueError(f"{name} must be a number or an array of numbers, got {_fmt(value)}")
    array = array.astype(float)
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must contain only finite numbers, got {_fmt(value)}")
    if np.any(array < 0):
        raise ValueError(f"{name} must be >= 0 everywhere, got {_fmt(value)}")
    return array


def frozen_array(values) -> np.ndarray:
    """Return ``values`` as a read-only float array, so a frozen result stays frozen."""
    array = np.array(values, dtype=float)
    array.flags.writeable = False
    return array
