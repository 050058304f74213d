"""The times of a move of several segments, each on its own profile, one after the other.

What a [`Task`][rrp_pin.Task] (straight tip segments) and a
[`JointMove`][rrp_pin.motion.joint_move.JointMove] (straight joint-space segments) share:
which segment a time belongs to (a time at a boundary to the segment that starts there,
the last one also covering the end), the time within it snapped to its switch times, its
profile's values there, the sample times (``k / rate`` plus every segment's start, t1, t2
and end) and the fine grid the motors' time integrals use.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin.motion.profile import TrapezoidalProfile
from rrp_pin.motion.sampling import grid_count, merged_times

__all__ = ["Timed", "TimedSegment", "Timeline"]

Array = NDArray[np.float64]


class Timed(Protocol):
    """One segment of a timeline: its profile and when it starts and ends."""

    profile: TrapezoidalProfile
    start_s: float

    @property
    def end_s(self) -> float:
        """Time [s] at which it ends."""

    @property
    def switch_times_s(self) -> tuple[float, float, float, float]:
        """Times [s] of its start, t1, t2 and end."""


class TimedSegment:
    """Mixin of a segment: needs ``profile`` and ``start_s`` (the time [s] it starts at)."""

    profile: TrapezoidalProfile
    start_s: float

    @property
    def end_s(self) -> float:
        """Time [s] at which the segment's motion ends."""
        return self.start_s + self.profile.duration_s

    @property
    def switch_times_s(self) -> tuple[float, float, float, float]:
        """Times [s] of its start, t1, t2 and end."""
        p = self.profile
        return (self.start_s, self.start_s + p.t1_s, self.start_s + p.t2_s, self.end_s)


class Timeline:
    """Mixin: needs ``segments`` (`Timed`), ``dwell_s`` and ``_what`` (its name in messages).

    ``segments`` in order, ``dwell_s`` the rest [s] between two of them.
    """

    segments: Sequence[Timed]
    dwell_s: float

    @property
    def _what(self) -> str:
        return "move"

    @property
    def start_s(self) -> float:
        """Time [s] at which the move starts: 0, times are from its start."""
        return 0.0

    @property
    def duration_s(self) -> float:
        """Duration T [s] of the whole move, rests included."""
        return self.segments[-1].end_s

    @property
    def switch_times_s(self) -> Array:
        """Every segment's start, t1, t2 and end [s], in order."""
        return np.array([t for s in self.segments for t in s.switch_times_s])

    def segment_index(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> NDArray[np.int64]:
        """Index (0 for the first) of the segment each time [s] belongs to.

        Parameters
        ----------
        t_s
            Times [s] from the start.
        snap_tol_s
            A time this close [s] before a segment's start belongs to that segment.
        """
        starts = np.array([s.start_s for s in self.segments]) - snap_tol_s
        index = np.searchsorted(starts, np.asarray(t_s, dtype=float), side="right") - 1
        return np.clip(index, 0, len(self.segments) - 1)

    def _local(self, t_s: ArrayLike, snap_tol_s: float) -> tuple[NDArray[np.int64], Array]:
        """Segment index and time within it [s], snapped to its switch times."""
        t = np.asarray(t_s, dtype=float)
        index = self.segment_index(t, snap_tol_s=snap_tol_s)
        local = t - np.array([s.start_s for s in self.segments])[index]
        switches = np.array(
            [[0.0, s.profile.t1_s, s.profile.t2_s, s.profile.duration_s] for s in self.segments]
        )[index]
        nearest = np.argmin(np.abs(switches - local[..., np.newaxis]), axis=-1)
        snapped = np.take_along_axis(switches, nearest[..., np.newaxis], axis=-1)[..., 0]
        return index, np.where(np.abs(snapped - local) <= snap_tol_s, snapped, local)

    def _each(self, t_s: ArrayLike, snap_tol_s: float, value: str) -> tuple[Array, Array]:
        """Segment index and its profile's ``value`` (position, velocity, acceleration)."""
        index, local = self._local(t_s, snap_tol_s)
        out = np.zeros(local.shape)
        for k, segment in enumerate(self.segments):
            here = index == k
            out[here] = getattr(segment.profile, value)(local[here])
        return index, out

    def sample_count(
        self, rate_hz: float, *, merge_tol_s: float = 1e-9, max_samples: int = 1_000_000
    ) -> int:
        """Number of grid samples ``0, 1/rate, ...`` up to T (the switch times come on top).

        Raises
        ------
        InvalidValueError
            If the rate is not positive or gives more than ``max_samples`` samples.
        """
        return grid_count(
            self.duration_s,
            rate_hz,
            merge_tol_s=merge_tol_s,
            max_samples=max_samples,
            what=self._what,
        )

    def sample_times(
        self, rate_hz: float, *, merge_tol_s: float = 1e-9, max_samples: int = 1_000_000
    ) -> Array:
        """Sample times [s]: ``k / rate`` up to T plus every segment's start, t1, t2 and end.

        Parameters
        ----------
        rate_hz
            Sampling rate [Hz].
        merge_tol_s
            Times closer than this [s] are one sample (a switch time replaces a grid
            time; of two switch times, the later stays).
        max_samples
            Refuse a rate that would give more grid samples than this.

        Raises
        ------
        InvalidValueError
            If the rate is not positive or gives more than ``max_samples`` samples.
        """
        return merged_times(
            self.duration_s,
            rate_hz,
            self.switch_times_s,
            merge_tol_s=merge_tol_s,
            max_samples=max_samples,
            what=self._what,
        )

    def fine_grid(self, *, per_phase: int = 33, side_s: float = 1e-6) -> tuple[Array, Array]:
        """Times [s] that resolve the motion, and quadrature weights [s] for time integrals.

        Each acceleration, cruise and deceleration phase of every segment gets
        ``per_phase`` (odd) evenly spaced times from ``side_s`` after its start to
        ``side_s`` before its end, so both sides of each jump of the acceleration are
        there, with Simpson's weights (the motion is smooth inside a phase); each rest gets
        two times; the short gaps between them, and 0 and T, get the trapezoid rule.
        ``sum(w * f(t))`` is then ``∫ f dt`` over the motion.
        """
        count = per_phase + 1 - per_phase % 2
        simpson = np.ones(count)
        simpson[1:-1:2], simpson[2:-1:2] = 4.0, 2.0
        pieces: list[tuple[Array, Array]] = []
        for k, segment in enumerate(self.segments):
            for start, end in itertools.pairwise(segment.switch_times_s):
                if end - start > 2 * side_s:
                    t = np.linspace(start + side_s, end - side_s, count)
                    pieces.append((t, simpson * (t[1] - t[0]) / 3.0))
            if k + 1 < len(self.segments) and self.dwell_s > 2 * side_s:
                t = np.array([segment.end_s + side_s, self.segments[k + 1].start_s - side_s])
                pieces.append((t, np.full(2, 0.5 * (t[1] - t[0]))))
        times = np.concatenate([[0.0], *(t for t, _ in pieces), [self.duration_s]])
        weights = np.concatenate([[0.0], *(w for _, w in pieces), [0.0]])
        edges = np.cumsum([1, *(len(t) for t, _ in pieces)])  # first index of each next piece
        for i in edges:  # the trapezoid over the gap before each piece and before T
            gap = 0.5 * (times[i] - times[i - 1])
            weights[i - 1] += gap
            weights[i] += gap
        return times, weights
