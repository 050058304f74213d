"""A joint-space move: straight segments in joint space, every joint on one profile.

The joints start at rest at the first point ``q_0``, run a straight segment in joint
space to the next point, stop there, rest ``dwell_s`` and go on; they end at rest at the
last point. On segment ``k`` from ``q_a`` to ``q_b`` every joint follows

    q(t) = q_a + s(t) (q_b - q_a),

where the segment's parameter ``s`` runs from 0 to 1 on one time-optimal
[`TrapezoidalProfile`][rrp_pin.TrapezoidalProfile] over a length of 1 with

    v_max = min_j qd_max_j / |dq_j|,    a_max = min_j qdd_max_j / |dq_j|

over the joints that move (``dq = q_b - q_a``). The joint that sets ``v_max`` reaches its
``qd_max`` (unless the segment is too short: a triangle), the one that sets ``a_max`` its
``qdd_max``; every other joint stays within its limits, and all start and stop together.

Times are move times [s] from the start, with the rules of
[`Task`][rrp_pin.motion.task.Task]: a time at a boundary belongs to the segment that starts
there (the last segment also covers the end); at a switch time the acceleration is the
profile's, the side after the switch at a segment's start, the side before at t1, t2 and
a segment's end.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_positive, as_real_array, as_rest_time
from rrp_pin.errors import InvalidValueError
from rrp_pin.motion.profile import TrapezoidalProfile
from rrp_pin.motion.task import MAX_VIA_POINTS
from rrp_pin.motion.timeline import TimedSegment, Timeline

__all__ = ["JointMove", "JointSegment"]

Array = NDArray[np.float64]

_VELOCITY_UNIT = "rad/s or m/s"
_ACCELERATION_UNIT = "rad/s^2 or m/s^2"
_MAX_RATE = 1e100
"""Largest speed [1/s] and acceleration [1/s^2] of a segment's parameter."""


@dataclass(frozen=True, eq=False)
class JointSegment(TimedSegment):
    """One straight move in joint space.

    Attributes
    ----------
    number
        Its number in the move, 1 for the first.
    q_start, q_end
        Joint values [rad or m] where it starts and ends, shape ``(n,)``.
    profile
        The motion of its parameter ``s`` from 0 to 1 (a length of 1; speed [1/s] and
        acceleration [1/s^2] limits scaled from the joints' limits).
    start_s
        Move time [s] at which it starts.
    """

    number: int
    q_start: Array
    q_end: Array
    profile: TrapezoidalProfile
    start_s: float

    @property
    def delta(self) -> Array:
        """``q_end - q_start`` [rad or m], shape ``(n,)``."""
        return self.q_end - self.q_start


@dataclass(frozen=True, eq=False)
class JointMove(Timeline):
    """Straight segments in joint space through joint points, synchronised per segment.

    Build one with [`through`][rrp_pin.motion.joint_move.JointMove.through].

    Attributes
    ----------
    segments
        The moves, in order.
    qd_max, qdd_max
        Each joint's velocity [rad/s or m/s] and acceleration [rad/s^2 or m/s^2] limit,
        shape ``(n,)``.
    dwell_s
        Rest [s] at each via point.
    """

    kind: ClassVar[str] = "joint"
    segments: tuple[JointSegment, ...]
    qd_max: Array
    qdd_max: Array
    dwell_s: float = 0.0

    @classmethod
    def through(
        cls,
        q_points: ArrayLike,
        qd_max: ArrayLike,
        qdd_max: ArrayLike,
        *,
        dwell_s: float = 0.0,
        names: Sequence[str] | None = None,
    ) -> JointMove:
        """The move from the first of ``q_points`` through the others to the last.

        Parameters
        ----------
        q_points
            Start, via points and end [rad or m], shape ``(K + 1, n)``.
        qd_max
            Velocity limit [rad/s or m/s]: one for every joint, or one per joint ``(n,)``.
        qdd_max
            Acceleration limit [rad/s^2 or m/s^2]: one for every joint, or ``(n,)``.
        dwell_s
            Rest [s] at each via point, 0 or more.
        names
            What each point is called in messages (default ``q_start``, ``via_q[0]``, ...,
            ``q_end``).

        Raises
        ------
        InvalidValueError
            If ``q_points`` is not a ``(K + 1, n)`` array of two or more points, a point
            has a number that is not finite, a point equals the one before it (a segment
            with no motion), there are more than `MAX_VIA_POINTS` via points, a limit is
            of the wrong shape, not finite or not positive, a segment's duration is not a
            finite time, or ``dwell_s`` is negative or not finite.
        """
        points = _points(q_points)
        count, n = points.shape
        if count > MAX_VIA_POINTS + 2:
            raise InvalidValueError(
                "via_q",
                f"{count - 2} points",
                f"at most {MAX_VIA_POINTS} via points",
                "split the move into several runs",
            )
        if names is None:
            names = ["q_start", *(f"via_q[{i}]" for i in range(count - 2)), "q_end"]
        for k in range(count):
            if not np.all(np.isfinite(points[k])):
                raise InvalidValueError(
                    names[k], tuple(points[k].tolist()), "finite joint values [rad or m]"
                )
        velocity = _limits("qd_max", qd_max, n, _VELOCITY_UNIT)
        acceleration = _limits("qdd_max", qdd_max, n, _ACCELERATION_UNIT)
        dwell = as_rest_time("dwell", dwell_s)
        segments, start = [], 0.0
        for k in range(1, count):
            profile = _segment_profile(points, k, names, velocity, acceleration)
            segments.append(JointSegment(k, points[k - 1], points[k], profile, start))
            start += profile.duration_s + (dwell if k < count - 1 else 0.0)
        return cls(tuple(segments), velocity, acceleration, dwell)

    @property
    def n_joints(self) -> int:
        """Number of joints n."""
        return int(self.qd_max.size)

    @property
    def points(self) -> Array:
        """Start, via points and end [rad or m], shape ``(K + 1, n)``."""
        return np.vstack([self.segments[0].q_start, *(s.q_end for s in self.segments)])

    def _deltas(self, index: NDArray[np.int64]) -> Array:
        return np.array([s.delta for s in self.segments])[index]

    def parameter(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """The current segment's parameter ``s`` in [0, 1] at move times ``t_s`` [s]."""
        return self._each(t_s, snap_tol_s, "position")[1]

    def positions(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Joint values [rad or m] at move times ``t_s`` [s], shape ``t_s.shape + (n,)``.

        Clamped to the move; once a segment's motion is over, they are its end point
        exactly.
        """
        index, s = self._each(t_s, snap_tol_s, "position")
        starts = np.array([seg.q_start for seg in self.segments])[index]
        ends = np.array([seg.q_end for seg in self.segments])[index]
        moving = starts + s[..., np.newaxis] * self._deltas(index)
        return np.where((s >= 1.0)[..., np.newaxis], ends, moving)

    def velocities(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Joint velocities [rad/s or m/s] at move times ``t_s`` [s], ``t_s.shape + (n,)``."""
        index, rate = self._each(t_s, snap_tol_s, "velocity")
        return rate[..., np.newaxis] * self._deltas(index)

    def accelerations(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Joint accelerations [rad/s^2 or m/s^2] at move times ``t_s`` [s], ``(..., n)``.

        At a switch time, the side the module's rules give (after at a segment's start,
        before at t1, t2 and its end).
        """
        index, rate = self._each(t_s, snap_tol_s, "acceleration")
        return rate[..., np.newaxis] * self._deltas(index)


def _points(q_points: ArrayLike) -> Array:
    """The joint points as a ``(K + 1, n)`` float array (not yet checked finite)."""
    points = as_real_array("q_points", q_points, finite=False)
    if points.ndim != 2 or points.shape[0] < 2 or points.shape[1] < 1:
        raise InvalidValueError(
            "q_points",
            f"array of shape {points.shape}",
            "shape (K + 1, n): two or more joint points [rad or m] of n joints each",
        )
    return points


def _limits(name: str, value: ArrayLike, n: int, unit: str) -> Array:
    """A joint limit, one for all joints or one per joint, as a positive ``(n,)`` array."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if not isinstance(value, list | tuple | np.ndarray):
        return np.full(n, as_positive(name, value))
    array = as_real_array(name, value, finite=False)
    if array.shape != (n,):
        raise InvalidValueError(
            name,
            f"array of shape {array.shape}",
            f"one positive number [{unit}] for every joint, or {n}: one per joint",
        )
    for j, limit in enumerate(array.tolist()):
        if not np.isfinite(limit):
            raise InvalidValueError(f"{name}[{j}]", limit, "a finite number (no NaN or infinity)")
        if limit <= 0:
            raise InvalidValueError(f"{name}[{j}]", limit, f"a positive number [{unit}]")
    return array


def _segment_profile(
    points: Array, k: int, names: Sequence[str], velocity: Array, acceleration: Array
) -> TrapezoidalProfile:
    """The profile of the parameter of segment ``k`` (from point ``k - 1`` to point ``k``)."""
    size = np.abs(points[k] - points[k - 1])
    moving = size > 0
    if not np.any(moving):
        if len(points) == 2:
            expected = "a point other than the start (the move would have no motion)"
        else:
            expected = (
                f"a point other than {names[k - 1]}, the point before it (segment {k} "
                "would have no motion; remove one of the two or move it)"
            )
        raise InvalidValueError(names[k], tuple(points[k].tolist()), expected)
    with np.errstate(over="ignore", under="ignore"):
        v = float(np.min(velocity[moving] / size[moving]))
        a = float(np.min(acceleration[moving] / size[moving]))
    # A tiny step under a large limit has no bound there; past _MAX_RATE the profile's
    # squares would overflow, and the move takes under 1e-50 s anyway.
    profile = (
        TrapezoidalProfile(1.0, min(v, _MAX_RATE), min(a, _MAX_RATE)) if v > 0 and a > 0 else None
    )
    if profile is None or not np.isfinite(profile.duration_s):
        duration = profile.duration_s if profile is not None else np.inf
        raise InvalidValueError(
            names[k],
            tuple(points[k].tolist()),
            f"a point the joints reach from {names[k - 1]} in a finite time within qd_max "
            f"and qdd_max (segment {k} would take {duration:.4g} s)",
        )
    return profile
