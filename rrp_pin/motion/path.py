"""A straight Cartesian path of the tip, parametrised by arc length."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_vector

__all__ = ["StraightPath"]


@dataclass(frozen=True, eq=False)
class StraightPath:
    """The segment from ``start_m`` to ``end_m`` [m], world frame.

    Attributes
    ----------
    start_m, end_m
        End points [m], shape ``(3,)``.
    """

    start_m: NDArray[np.float64]
    end_m: NDArray[np.float64]

    def __post_init__(self) -> None:
        object.__setattr__(self, "start_m", as_vector("start", self.start_m))
        object.__setattr__(self, "end_m", as_vector("end", self.end_m))

    @property
    def length_m(self) -> float:
        """Length of the segment [m]."""
        return float(np.linalg.norm(self.end_m - self.start_m))

    @property
    def direction(self) -> NDArray[np.float64]:
        """Unit vector from start to end (zero for a path of zero length)."""
        length = self.length_m
        if length == 0.0:
            return np.zeros(3)
        return (self.end_m - self.start_m) / length

    def point(self, s_m: ArrayLike) -> NDArray[np.float64]:
        """Points [m] at arc lengths ``s_m`` [m] from the start, shape ``(..., 3)``."""
        s = np.asarray(s_m, dtype=float)[..., np.newaxis]
        return self.start_m + s * self.direction
