"""Sample times of a timed motion: a regular grid plus the times where the motion switches.

The grid is ``0, 1/rate, 2/rate, ...`` up to the duration ``T``; the switch times (a
profile's t1, t2 and T, a segment's start and end) come on top. A grid time within
``merge_tol_s`` of a switch time gives way to it, and switch times within ``merge_tol_s``
of each other are one sample (the latest of them), so no two samples are closer than that.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_positive
from rrp_pin.errors import InvalidValueError

__all__ = ["grid_count", "merged_times"]

Array = NDArray[np.float64]


def grid_count(
    duration_s: float,
    rate_hz: float,
    *,
    merge_tol_s: float = 1e-9,
    max_samples: int = 1_000_000,
    what: str = "move",
) -> int:
    """Number of grid times ``k / rate`` in ``[0, duration_s]`` (``merge_tol_s`` past T too).

    Parameters
    ----------
    duration_s
        The motion's duration T [s].
    rate_hz
        Sampling rate [Hz].
    merge_tol_s
        A grid time this close [s] past T still counts.
    max_samples
        Refuse a rate that would give more samples than this.
    what
        What is sampled, for the message (``"move"``, ``"task"``).

    Raises
    ------
    InvalidValueError
        Named ``rate``, if it is not positive or gives more than ``max_samples`` samples.
    """
    rate = as_positive("rate", rate_hz)
    span = duration_s * rate + merge_tol_s * rate  # may be inf: compare before floor
    count = math.floor(span) + 1 if span < max_samples else max_samples + 1
    if count > max_samples:
        raise InvalidValueError(
            "rate",
            rate_hz,
            f"at most {max_samples / duration_s:.3g} Hz for this {what} (T = {duration_s:.4g} s; "
            f"at most {max_samples:.0e} samples)",
            f"lower the rate, or raise v_max and a_max if the {what} is slower than meant",
        )
    return count


def merged_times(
    duration_s: float,
    rate_hz: float,
    switch_times_s: ArrayLike,
    *,
    merge_tol_s: float = 1e-9,
    max_samples: int = 1_000_000,
    what: str = "move",
) -> Array:
    """Sample times [s]: the grid up to ``duration_s`` and the switch times, merged.

    Parameters
    ----------
    duration_s, rate_hz, max_samples, what
        As for `grid_count`.
    switch_times_s
        Times [s] that must be samples.
    merge_tol_s
        Times closer than this [s] are one sample: a switch time replaces a grid time,
        and of several switch times the latest stays.

    Returns
    -------
    numpy.ndarray
        Increasing times, shape ``(N,)``.

    Raises
    ------
    InvalidValueError
        As `grid_count`.
    """
    count = grid_count(
        duration_s, rate_hz, merge_tol_s=merge_tol_s, max_samples=max_samples, what=what
    )
    grid = np.arange(count) / float(rate_hz)
    switches = np.sort(np.asarray(switch_times_s, dtype=float).ravel())
    if switches.size:
        keep = np.append(np.diff(switches) > merge_tol_s, True)  # the latest of a cluster
        switches = switches[keep]
        nearest = np.clip(np.searchsorted(switches, grid), 1, switches.size) - 1
        gaps = np.minimum(
            np.abs(grid - switches[nearest]),
            np.abs(grid - switches[np.minimum(nearest + 1, switches.size - 1)]),
        )
        grid = grid[gaps > merge_tol_s]
    return np.union1d(grid, switches)
