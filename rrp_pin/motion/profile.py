"""The time-optimal trapezoidal motion profile along a path, and its sample times.

With speed limit ``v`` and acceleration limit ``a`` over a length ``L``, the fastest
rest-to-rest motion accelerates at ``a``, cruises at ``v`` and decelerates at ``a``:
``t1 = v/a``, ``T = L/v + v/a``, ``t2 = T - t1``. When ``L < v^2/a`` the cruise vanishes
and the profile is triangular: ``t1 = t2 = sqrt(L/a)``, ``T = 2 t1``, peak speed
``sqrt(a L)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_positive
from rrp_pin.errors import InvalidValueError
from rrp_pin.motion.sampling import grid_count, merged_times

__all__ = ["TrapezoidalProfile"]

Array = NDArray[np.float64]


@dataclass(frozen=True)
class TrapezoidalProfile:
    """Time-optimal rest-to-rest motion over ``length_m`` within speed and acceleration limits.

    Attributes
    ----------
    length_m
        Path length [m], non-negative.
    v_max_mps
        Speed limit [m/s].
    a_max_mps2
        Acceleration limit [m/s^2].
    """

    length_m: float
    v_max_mps: float
    a_max_mps2: float

    def __post_init__(self) -> None:
        if not math.isfinite(self.length_m) or self.length_m < 0:
            raise InvalidValueError("path length", self.length_m, "a non-negative length [m]")
        object.__setattr__(self, "length_m", float(self.length_m))
        object.__setattr__(self, "v_max_mps", as_positive("v_max", self.v_max_mps))
        object.__setattr__(self, "a_max_mps2", as_positive("a_max", self.a_max_mps2))

    @property
    def is_triangular(self) -> bool:
        """True when the path is too short to reach ``v_max``."""
        return self.length_m < self.v_max_mps**2 / self.a_max_mps2

    @property
    def v_peak_mps(self) -> float:
        """Highest speed reached [m/s]."""
        if self.is_triangular:
            return math.sqrt(self.a_max_mps2 * self.length_m)
        return self.v_max_mps

    @property
    def t1_s(self) -> float:
        """End of the acceleration phase [s]."""
        return self.v_peak_mps / self.a_max_mps2

    @property
    def duration_s(self) -> float:
        """Total time T [s]."""
        if self.is_triangular:
            return 2 * self.t1_s
        return self.length_m / self.v_max_mps + self.t1_s

    @property
    def t2_s(self) -> float:
        """Start of the deceleration phase [s]."""
        return self.duration_s - self.t1_s

    def acceleration(self, t_s: ArrayLike) -> Array:
        """Acceleration along the path [m/s^2] at times ``t_s`` [s] (0 outside [0, T])."""
        t = np.asarray(t_s, dtype=float)
        a = self.a_max_mps2
        return np.select(
            [(t >= 0) & (t <= self.t1_s), (t > self.t2_s) & (t <= self.duration_s)],
            [a, -a],
            0.0,
        )

    def velocity(self, t_s: ArrayLike) -> Array:
        """Speed along the path [m/s] at times ``t_s`` [s] (0 outside [0, T])."""
        t = np.clip(np.asarray(t_s, dtype=float), 0.0, self.duration_s)
        a, t1, t2, total = self.a_max_mps2, self.t1_s, self.t2_s, self.duration_s
        return np.select([t <= t1, t <= t2], [a * t, self.v_peak_mps], a * (total - t))

    def position(self, t_s: ArrayLike) -> Array:
        """Distance travelled along the path [m] at times ``t_s`` [s], clamped to [0, T]."""
        t = np.clip(np.asarray(t_s, dtype=float), 0.0, self.duration_s)
        a, t1, t2, total = self.a_max_mps2, self.t1_s, self.t2_s, self.duration_s
        accel = 0.5 * a * t**2
        cruise = 0.5 * a * t1**2 + self.v_peak_mps * (t - t1)
        decel = self.length_m - 0.5 * a * (total - t) ** 2
        return np.select([t <= t1, t <= t2], [accel, cruise], decel)

    def time_at(self, s_m: ArrayLike) -> Array:
        """Time [s] at which the motion has covered ``s_m`` [m] (inverse of ``position``).

        Distances are clamped to ``[0, length_m]``.
        """
        s = np.clip(np.asarray(s_m, dtype=float), 0.0, self.length_m)
        a, t1 = self.a_max_mps2, self.t1_s
        s1 = 0.5 * a * t1**2
        accel = np.sqrt(2 * s / a)
        cruise = t1 + (s - s1) / self.v_peak_mps if self.v_peak_mps > 0 else 0.0 * s
        decel = self.duration_s - np.sqrt(2 * np.maximum(self.length_m - s, 0.0) / a)
        return np.select([s <= s1, s <= self.length_m - s1], [accel, cruise], decel)

    def sample_count(
        self, rate_hz: float, *, merge_tol_s: float = 1e-9, max_samples: int = 1_000_000
    ) -> int:
        """Number of grid samples ``0, 1/rate, ...`` up to T (t1, t2 and T come on top).

        Parameters are those of
        [`sample_times`][rrp_pin.motion.profile.TrapezoidalProfile.sample_times].

        Raises
        ------
        InvalidValueError
            If the rate is not positive or gives more than ``max_samples`` samples.
        """
        return grid_count(
            self.duration_s, rate_hz, merge_tol_s=merge_tol_s, max_samples=max_samples
        )

    def sample_times(
        self, rate_hz: float, *, merge_tol_s: float = 1e-9, max_samples: int = 1_000_000
    ) -> Array:
        """Sample times [s]: ``0, 1/rate, 2/rate, ...`` up to T, plus t1, t2 and T.

        Parameters
        ----------
        rate_hz
            Sampling rate [Hz].
        merge_tol_s
            A switch time closer than this [s] to a grid time replaces that grid time,
            so no two samples are closer than this.
        max_samples
            Refuse a rate that would give more samples than this.

        Raises
        ------
        InvalidValueError
            If the rate is not positive or gives more than ``max_samples`` samples.
        """
        return merged_times(
            self.duration_s,
            rate_hz,
            [self.t1_s, self.t2_s, self.duration_s],
            merge_tol_s=merge_tol_s,
            max_samples=max_samples,
        )
