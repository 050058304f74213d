"""What every motion gives the analysis: its times, its segments and their switch times.

Three kinds implement it: [`Task`][rrp_pin.Task] (straight tip segments through via
points, ``kind = "line"``), [`JointMove`][rrp_pin.motion.joint_move.JointMove] (straight
segments in joint space, ``"joint"``) and
[`Trajectory`][rrp_pin.motion.trajectory.Trajectory] (recorded or planned joint samples,
``"trajectory"``). The last two also give the joints themselves
([`JointMotion`][rrp_pin.motion.motion.JointMotion]); along a task the joints follow the
tip, solved by the robot's closed form.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin.motion.timeline import Timed

__all__ = ["JointMotion", "Motion"]

Array = NDArray[np.float64]


class Motion(Protocol):
    """A timed motion: when it starts and ends, its samples and its segments.

    Attributes
    ----------
    kind
        ``"line"``, ``"joint"`` or ``"trajectory"``.
    segments
        Its segments on their profiles, in order (none for a trajectory).
    dwell_s
        Rest [s] at each via point (0 for a trajectory).
    """

    kind: str
    segments: Sequence[Timed]
    dwell_s: float

    @property
    def start_s(self) -> float:
        """Time [s] at which it starts."""

    @property
    def duration_s(self) -> float:
        """Its duration T [s]."""

    @property
    def switch_times_s(self) -> Array:
        """Times [s] every set of samples includes: its ends, each segment's t1, t2, ends."""

    def sample_times(self, rate_hz: float) -> Array:
        """Sample times [s] at ``rate_hz`` [Hz] (a trajectory's are its rows)."""

    def segment_index(self, t_s: ArrayLike) -> NDArray[np.int64]:
        """Index (0 for the first) of the segment each time [s] belongs to."""

    def fine_grid(self) -> tuple[Array, Array]:
        """Times [s] that resolve the motion, and quadrature weights [s] for time integrals."""


class JointMotion(Motion, Protocol):
    """A motion of the joints themselves: their values and rates at any time within it."""

    @property
    def n_joints(self) -> int:
        """Number of joints n."""

    def positions(self, t_s: ArrayLike) -> Array:
        """Joint values [rad or m] at times ``t_s`` [s], shape ``t_s.shape + (n,)``."""

    def velocities(self, t_s: ArrayLike) -> Array:
        """Joint velocities [rad/s or m/s] at times ``t_s`` [s]."""

    def accelerations(self, t_s: ArrayLike) -> Array:
        """Joint accelerations [rad/s^2 or m/s^2] at times ``t_s`` [s]."""
