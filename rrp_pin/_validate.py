"""Private helpers that check user values: finite numbers, vectors, batches."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin.errors import InvalidValueError

__all__ = [
    "MAX_LENGTH_M",
    "as_batch",
    "as_finite",
    "as_positive",
    "as_rest_time",
    "as_vector",
    "check_metres",
    "restore_shape",
]

MAX_LENGTH_M = 10.0
"""Largest length or coordinate [m] a config may give; a larger one is taken for millimetres."""


def as_finite(name: str, value: object) -> float:
    """Return ``value`` as a float if it is a finite real number (booleans are not).

    Raises
    ------
    InvalidValueError
        If it is not a number or not finite.
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InvalidValueError(name, value, "a number")
    if not math.isfinite(value):
        raise InvalidValueError(name, value, "a finite number (no NaN or infinity)")
    return float(value)


def as_positive(name: str, value: object) -> float:
    """Return ``value`` as a float if it is a positive finite number.

    Raises
    ------
    InvalidValueError
        If it is not a number (booleans are not), not finite or not positive.
    """
    number = as_finite(name, value)
    if number <= 0:
        raise InvalidValueError(name, value, "a positive number")
    return number


def as_rest_time(name: str, value: object) -> float:
    """Return ``value`` as a float if it is a finite number of seconds, 0 or more.

    Raises
    ------
    InvalidValueError
        If it is not a number, not finite or negative.
    """
    number = as_finite(name, value)
    if number < 0:
        raise InvalidValueError(name, value, "a rest time of 0 s or more")
    return number


def check_metres(
    name: str, value: float | tuple[float, ...], *, max_m: float = MAX_LENGTH_M
) -> None:
    """Refuse a length or point [m] that looks like millimetres (larger than ``max_m``).

    Raises
    ------
    InvalidValueError
        If the value, or a coordinate of the point, exceeds ``max_m`` in size; the hint
        gives the value read as millimetres.
    """
    values = value if isinstance(value, tuple) else (value,)
    if max(abs(v) for v in values) <= max_m:
        return
    if isinstance(value, tuple):
        guess = "(" + ", ".join(f"{v / 1000:g}" for v in values) + ") m"
    else:
        guess = f"{value / 1000:g} m"
    raise InvalidValueError(
        name,
        value,
        f"metres, at most {max_m:g} m in size",
        f"lengths are in metres, not millimetres: did you mean {guess}?",
    )


def _as_float_array(name: str, value: ArrayLike) -> NDArray[np.float64]:
    if value is None or isinstance(value, str | bytes):
        raise InvalidValueError(name, value, "an array of real numbers")
    try:
        raw = np.asarray(value)
        complex_numbers = np.iscomplexobj(raw)
        array = np.asarray(raw, dtype=float) if not complex_numbers else raw
    except (TypeError, ValueError):
        raise InvalidValueError(name, value, "an array of real numbers") from None
    if complex_numbers:
        raise InvalidValueError(name, value, "real numbers (not complex)")
    if not np.all(np.isfinite(array)):
        raise InvalidValueError(name, value, "finite numbers (no NaN or infinity)")
    return array


def as_vector(name: str, value: ArrayLike, size: int = 3) -> NDArray[np.float64]:
    """Return ``value`` as a finite float vector of shape ``(size,)``.

    Raises
    ------
    InvalidValueError
        If the value is not numeric, not finite or not of that shape.
    """
    array = _as_float_array(name, value)
    if array.shape != (size,):
        raise InvalidValueError(name, value, f"a vector of {size} numbers")
    return array


def as_batch(name: str, value: ArrayLike, size: int = 3) -> tuple[NDArray[np.float64], bool]:
    """Return ``value`` as an ``(N, size)`` array and whether it was a single vector.

    Raises
    ------
    InvalidValueError
        If the value is not numeric, not finite, or neither ``(size,)`` nor ``(N, size)``.
    """
    array = _as_float_array(name, value)
    if array.shape == (size,):
        return array[np.newaxis, :], True
    if array.ndim == 2 and array.shape[1] == size:
        return array, False
    raise InvalidValueError(
        name, f"array of shape {array.shape}", f"shape ({size},) or (N, {size})"
    )


def restore_shape(batch: NDArray[np.float64], single: bool) -> NDArray[np.float64]:
    """Undo :func:`as_batch`: drop the batch axis again when the input was one vector."""
    return batch[0] if single else batch
