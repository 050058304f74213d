"""Round-off of zero: numbers that are zero but for rounding, shown and written as 0.

A number is zero but for rounding when it is below `ROUNDING_SI` in size, or within
`ROUNDING_REL` of the largest magnitude of its kind. The tables, the report and
``summary.json`` show such numbers as 0 (never ``-0.0``).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["ROUNDING_REL", "ROUNDING_SI", "round_off", "rounding_tolerance"]

ROUNDING_SI = 1e-9
"""[SI units]: a number below this in size is zero but for rounding, and shown as 0."""

ROUNDING_REL = 1e-9
"""A number within this fraction of the largest magnitude of its kind (the same quantity
over every joint and sample of the analysis: the efforts, the speeds, the powers, the
works) is zero but for rounding too, and shown as 0 (`round_off`)."""


def rounding_tolerance(scale: float) -> float:
    """Below this size a number of a kind whose largest magnitude is ``scale`` is 0.

    ``max(ROUNDING_SI, ROUNDING_REL * scale)``: relative to the largest of its kind, and
    never below `ROUNDING_SI` in SI units.
    """
    return max(ROUNDING_SI, ROUNDING_REL * float(scale)) if math.isfinite(scale) else ROUNDING_SI


def round_off(values: ArrayLike, scale: float | None = None) -> NDArray[np.float64]:
    """``values`` with every round-off of zero set to exactly 0, never ``-0.0``.

    Parameters
    ----------
    values
        Numbers of one kind (one quantity, SI units); NaN and infinity are kept.
    scale
        The largest magnitude of that kind; by default the largest finite one of
        ``values``. A number within `rounding_tolerance` of 0 becomes 0.
    """
    array = np.asarray(values, dtype=float)
    if scale is None:
        finite = np.abs(array[np.isfinite(array)])
        scale = float(np.max(finite)) if finite.size else 0.0
    zero = np.abs(array) <= rounding_tolerance(scale)
    return np.where(zero, 0.0, array) + 0.0  # + 0.0 turns -0.0 into 0.0
