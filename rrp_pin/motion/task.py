"""A task of several moves: straight segments through via points, a rest at each.

The tip starts at rest at the first point, runs a straight segment to the next point with
its own time-optimal profile ([`TrapezoidalProfile`][rrp_pin.TrapezoidalProfile], the
same ``v_max`` and ``a_max`` for every segment), stops there, rests ``dwell_s`` and goes
on; it ends at rest at the last point. A single move is a task of one segment.

Times are task times [s] from the start. A time at a boundary belongs to the segment that
starts there (segment ``k`` covers ``[start_k, start_k+1)``, its own motion and the rest
after it); the last segment also covers the task's end. At a switch time the
acceleration is the profile's: the side after the switch at a segment's start, the side
before at t1, t2 and a segment's end.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_rest_time
from rrp_pin.errors import InvalidValueError
from rrp_pin.motion.path import StraightPath
from rrp_pin.motion.profile import TrapezoidalProfile
from rrp_pin.motion.timeline import TimedSegment, Timeline

__all__ = ["MAX_VIA_POINTS", "Segment", "Task"]

Array = NDArray[np.float64]

MAX_VIA_POINTS = 1000
"""Most via points a task may have (1001 segments): the seed's arm through 1000 of them
runs, every output drawn, in about 90 s on one core; 10,000 took 370 s and 2.4 GB."""


@dataclass(frozen=True, eq=False)
class Segment(TimedSegment):
    """One straight move of a task.

    Attributes
    ----------
    number
        Its number in the task, 1 for the first.
    path
        The straight path of the tip.
    profile
        The motion along it.
    start_s
        Task time [s] at which it starts.
    distance_before_m
        Path length [m] of the task before it.
    """

    number: int
    path: StraightPath
    profile: TrapezoidalProfile
    start_s: float
    distance_before_m: float


@dataclass(frozen=True, eq=False)
class Task(Timeline):
    """Straight segments through ``points_m``, each timed by its own profile.

    Build one with [`through`][rrp_pin.motion.task.Task.through].

    Attributes
    ----------
    segments
        The moves, in order.
    dwell_s
        Rest [s] at each via point.
    """

    kind: ClassVar[str] = "line"
    segments: tuple[Segment, ...]
    dwell_s: float = 0.0

    @classmethod
    def through(
        cls,
        points_m: ArrayLike,
        v_max_mps: float,
        a_max_mps2: float,
        *,
        dwell_s: float = 0.0,
        names: Sequence[str] | None = None,
    ) -> Task:
        """The task from the first of ``points_m`` [m] through the others to the last.

        Parameters
        ----------
        points_m
            Start, via points and end [m], world frame, shape ``(K + 1, 3)``.
        v_max_mps, a_max_mps2
            Speed [m/s] and acceleration [m/s^2] limits of every segment.
        dwell_s
            Rest [s] at each via point, 0 or more.
        names
            What each point is called in messages (default ``start``, ``via[0]``, ...,
            ``end``).

        Raises
        ------
        InvalidValueError
            If a point equals the one before it (a segment of no length), if there are
            fewer than two points or more than `MAX_VIA_POINTS` via points, or if
            ``dwell_s`` is negative or not finite.
        """
        points = np.asarray(points_m, dtype=float)
        if points.ndim != 2 or points.shape[0] < 2 or points.shape[1] != 3:
            raise InvalidValueError("points", points.tolist(), "two or more points [x, y, z] [m]")
        if points.shape[0] > MAX_VIA_POINTS + 2:
            raise InvalidValueError(
                "via",
                f"{points.shape[0] - 2} points",
                f"at most {MAX_VIA_POINTS} via points",
                "split the task into several runs",
            )
        if names is None:
            names = ["start", *(f"via[{i}]" for i in range(len(points) - 2)), "end"]
        dwell = as_rest_time("dwell", dwell_s)
        segments, start, before = [], 0.0, 0.0
        for k in range(1, len(points)):
            path = StraightPath(points[k - 1], points[k])
            if path.length_m == 0.0:
                if len(points) == 2:
                    expected = "a point other than the start (the path would have no length)"
                else:
                    expected = (
                        f"a point other than {names[k - 1]}, the point before it (segment {k} "
                        "would have no length; remove one of the two or move it)"
                    )
                raise InvalidValueError(names[k], tuple(points[k].tolist()), expected)
            profile = TrapezoidalProfile(path.length_m, v_max_mps, a_max_mps2)
            segments.append(Segment(k, path, profile, start, before))
            start += profile.duration_s + (dwell if k < len(points) - 1 else 0.0)
            before += path.length_m
        return cls(tuple(segments), dwell)

    @property
    def points_m(self) -> Array:
        """Start, via points and end [m], shape ``(K + 1, 3)``."""
        return np.vstack([self.segments[0].path.start_m, *(s.path.end_m for s in self.segments)])

    @property
    def length_m(self) -> float:
        """Path length [m] of the whole task."""
        last = self.segments[-1]
        return last.distance_before_m + last.path.length_m

    def distance(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Path length [m] covered at task times ``t_s`` [s], clamped to the task."""
        index, s = self._each(t_s, snap_tol_s, "position")
        return s + np.array([seg.distance_before_m for seg in self.segments])[index]

    def point(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Tip points [m], world frame, at task times ``t_s`` [s], shape ``(..., 3)``.

        Once a segment's motion is over, the point is its end point exactly.
        """
        index, s = self._each(t_s, snap_tol_s, "position")
        starts = np.array([seg.path.start_m for seg in self.segments])[index]
        ends = np.array([seg.path.end_m for seg in self.segments])[index]
        directions = np.array([seg.path.direction for seg in self.segments])[index]
        arrived = s >= np.array([seg.path.length_m for seg in self.segments])[index]
        moving = starts + s[..., np.newaxis] * directions
        return np.where(arrived[..., np.newaxis], ends, moving)

    def velocity(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Speed along the path [m/s] at task times ``t_s`` [s]."""
        return self._each(t_s, snap_tol_s, "velocity")[1]

    def velocity_world(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Tip velocity [m/s], world frame, at task times ``t_s`` [s], shape ``(..., 3)``."""
        return self._along_segment(t_s, snap_tol_s, "velocity")

    def acceleration(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Acceleration along the current segment [m/s^2] at task times ``t_s`` [s]."""
        return self._each(t_s, snap_tol_s, "acceleration")[1]

    def acceleration_world(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Tip acceleration [m/s^2], world frame, at task times ``t_s`` [s], ``(..., 3)``.

        At a switch time, the side [`acceleration`][rrp_pin.motion.task.Task.acceleration] gives.
        """
        return self._along_segment(t_s, snap_tol_s, "acceleration")

    def _along_segment(self, t_s: ArrayLike, snap_tol_s: float, value: str) -> Array:
        """A profile ``value`` at task times, as a world vector along the current segment."""
        index, size = self._each(t_s, snap_tol_s, value)
        directions = np.array([seg.path.direction for seg in self.segments])[index]
        return size[..., np.newaxis] * directions

    @property
    def _what(self) -> str:
        return "move" if len(self.segments) == 1 else "task"
