"""How each kind of motion is shown: in words, in the summary, the profile figure, the scene.

One [`MotionView`][rrp_pin.analysis.motion_view.MotionView] per kind of motion
(`rrp_pin.motion.motion`): a line's task (`LineView`), a joint move (`JointMoveView`) and a
trajectory (`TrajectoryView`). The console's case line, the report's case rows and
segments, ``summary.json``'s ``"task"``, the profile figure and the scene's path ask the
analysis's view (`view_of`), so a new kind of motion is one new view here. Units as the
report's: mm and s; joint values in SI (rad or m).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from rrp_pin.analysis._markdown import table, vec
from rrp_pin.analysis.rounding import round_off

if TYPE_CHECKING:
    from rrp_pin.analysis.result import Analysis
    from rrp_pin.motion.joint_move import JointMove
    from rrp_pin.motion.task import Task
    from rrp_pin.motion.trajectory import Trajectory

__all__ = [
    "JointMoveView",
    "LineView",
    "MotionView",
    "PathDrawing",
    "Profile",
    "TrajectoryView",
    "view_of",
]

Array = NDArray[np.float64]
Row = tuple[str, str, str]

_DENSE_POINTS = 400
_MAX_LINE_POINTS = 2000
"""Most points of a joint motion's tip path drawn in the scene."""


@dataclass(frozen=True)
class Profile:
    """The profile figure's data: the tip's motion along its path.

    Attributes
    ----------
    times_s
        Times [s] of the curves.
    acceleration, velocity, distance
        Each at any times [s] within the motion: the tip's acceleration along its path
        [m/s^2], speed [m/s] and distance along it [m].
    title, limits
        The figure's title and its second line (the limits and the duration).
    """

    times_s: Array
    acceleration: Callable[[Array], Array]
    velocity: Callable[[Array], Array]
    distance: Callable[[Array], Array]
    title: str
    limits: str


@dataclass(frozen=True)
class PathDrawing:
    """What the scene draws of the motion, world frame [m].

    Attributes
    ----------
    tubes
        Straight pieces ``(start, end)`` drawn as tubes (a line's segments).
    points
        Points marked with a sphere (start, via points, end), ``(K, 3)``.
    polyline
        The tip's path through the samples, drawn as a line, ``(M, 3)``, or ``None``.
    """

    tubes: list[tuple[Array, Array]]
    points: Array
    polyline: Array | None = None

    @property
    def longest_m(self) -> float:
        """The longest tube [m] (0 without tubes)."""
        return max((float(np.linalg.norm(b - a)) for a, b in self.tubes), default=0.0)


class MotionView(Protocol):
    """How one kind of motion is shown."""

    def where(self, analysis: Analysis) -> str:
        """What the arm moves along, for the report's title (``"a straight path"``)."""

    def summary(self, analysis: Analysis) -> str:
        """The motion in one line, for the console's case line."""

    def sampling(self, analysis: Analysis) -> str:
        """How it was sampled, for the console's case line (``"27 samples at 10 Hz"``)."""

    def case_rows(self, analysis: Analysis) -> tuple[list[Row], str]:
        """The report's case rows of the motion, and the motion in words."""

    def segments_section(self, analysis: Analysis) -> list[str]:
        """The report's section on the segments (Markdown lines; none for no segments)."""

    def data(self, analysis: Analysis) -> dict[str, object]:
        """``summary.json``'s ``"task"``: the motion as JSON-ready data."""

    def profile(self, analysis: Analysis) -> Profile:
        """The profile figure's curves and titles."""

    def drawing(self, analysis: Analysis) -> PathDrawing:
        """What the scene draws of the motion."""


def view_of(analysis: Analysis) -> MotionView:
    """The view of the analysis's kind of motion."""
    return _VIEWS[analysis.task.kind]


def _mm(values: Iterable[float]) -> str:
    return "(" + ", ".join(f"{1e3 * v if abs(v) > 1e-12 else 0.0:.4g}" for v in values) + ")"


def _joints(values: Iterable[float]) -> str:
    """Joint values [rad or m] as ``(0, 1.571, 0.125)``."""
    return "(" + ", ".join(f"{float(v) + 0.0:.6g}" for v in values) + ")"


def _count(count: int, word: str) -> str:
    return f"{count} {word}" + ("" if count == 1 else "s")


def _shape(triangular: bool) -> str:
    return "triangular" if triangular else "trapezoidal"


def _at_rate(analysis: Analysis) -> str:
    return f"{len(analysis.t_s)} samples at {analysis.case.rate_hz:g} Hz"


def _timing_rows(analysis: Analysis, duration_name: str) -> list[Row]:
    """A line's or a joint move's times: one segment's t1, t2, T, or the rest and T; samples."""
    motion = analysis.task
    if len(motion.segments) == 1:
        profile = motion.segments[0].profile
        times = f"{profile.t1_s:.6g}, {profile.t2_s:.6g}, {profile.duration_s:.6g}"
        rows, switches = [("t1, t2, T", times, "s")], "t1, t2, T"
    else:
        rows = [
            ("rest at each via point", f"{motion.dwell_s:.6g}", "s"),
            (duration_name, f"{motion.duration_s:.6g}", "s"),
        ]
        switches = "every segment's start, t1, t2 and end"
    samples = f"{len(analysis.t_s)} at {analysis.case.rate_hz:g} Hz, plus {switches}"
    return [*rows, ("samples", samples, "")]


def _from_samples(analysis: Analysis, values: Array) -> Callable[[Array], Array]:
    """A function of time that is ``values`` at the samples, linear between them."""
    return lambda t: np.interp(t, analysis.t_s, values)


class LineView:
    """A line's task: straight tip segments, each on its own profile."""

    def where(self, analysis: Analysis) -> str:
        """``"a straight path"`` or ``"a task of K straight moves"``."""
        moves = len(analysis.task.segments)
        return "a straight path" if moves == 1 else f"a task of {moves} straight moves"

    def summary(self, analysis: Analysis) -> str:
        """The path (or task), its profile and limits."""
        case, task = analysis.case, self._task(analysis)
        limits = (
            f"v_max = {1e3 * case.v_max_mps:.4g} mm/s, a_max = {1e3 * case.a_max_mps2:.4g} mm/s^2"
        )
        points = task.points_m
        if len(task.segments) == 1:
            profile = task.segments[0].profile
            return (
                f"path {1e3 * task.length_m:.4g} mm from {_mm(points[0])} to {_mm(points[-1])} "
                f"mm; {_shape(profile.is_triangular)} profile {limits}: t1 = "
                f"{profile.t1_s:.3f} s, t2 = {profile.t2_s:.3f} s, T = {profile.duration_s:.3f} s"
            )
        via = ", ".join(_mm(p) for p in points[1:-1])
        return (
            f"task of {len(task.segments)} moves, {1e3 * task.length_m:.4g} mm from "
            f"{_mm(points[0])} through {via} to {_mm(points[-1])} mm, "
            f"{task.dwell_s:g} s rest at each via point; {limits}: T = {task.duration_s:.3f} s"
        )

    def sampling(self, analysis: Analysis) -> str:
        """The samples and the rate."""
        return _at_rate(analysis)

    def case_rows(self, analysis: Analysis) -> tuple[list[Row], str]:
        """The path's points, length, limits and profile."""
        case, task = analysis.case, self._task(analysis)
        points = task.points_m
        rows = [
            ("path start P0", vec(round_off(points[0]), 1e3), "mm"),
            *(
                (f"via point P{k}", vec(round_off(p), 1e3), "mm")
                for k, p in enumerate(points[1:-1], 1)
            ),
            (f"path end P{len(points) - 1}", vec(round_off(points[-1]), 1e3), "mm"),
            ("path length", f"{1e3 * task.length_m:.6g}", "mm"),
            (
                "v_max, a_max",
                f"{1e3 * case.v_max_mps:.6g}, {1e3 * case.a_max_mps2:.6g}",
                "mm/s, mm/s²",
            ),
        ]
        rows += _timing_rows(analysis, "task duration T")
        if len(task.segments) == 1:
            shape = _shape(task.segments[0].profile.is_triangular)
            return rows, f"a time-optimal {shape} profile along a straight path"
        return rows, (
            f"{len(task.segments)} straight moves, each with its own time-optimal profile, "
            "the tip at rest at each via point (see Segments)"
        )

    def segments_section(self, analysis: Analysis) -> list[str]:
        """Each segment's ends, length, times, peak speed and profile."""
        task = self._task(analysis)
        rows = []
        for segment in task.segments:
            path, profile, start = segment.path, segment.profile, segment.start_s
            rows.append(
                [
                    segment.number,
                    vec(round_off(path.start_m), 1e3),
                    vec(round_off(path.end_m), 1e3),
                    f"{1e3 * path.length_m:.6g}",
                    f"{start:.4f}",
                    f"{start + profile.t1_s:.4f}",
                    f"{start + profile.t2_s:.4f}",
                    f"{segment.end_s:.4f}",
                    f"{profile.duration_s:.4f}",
                    f"{1e3 * profile.v_peak_mps:.4g}",
                    _shape(profile.is_triangular),
                ]
            )
        header = ["segment", "from (mm)", "to (mm)", "length (mm)", "start (s)", "t1 (s)"]
        header += ["t2 (s)", "end (s)", "duration (s)", "peak speed (mm/s)", "profile"]
        note = f" and rests {task.dwell_s:g} s at each via point" if len(rows) > 1 else ""
        return [
            "## Segments",
            "",
            f"Each segment starts and ends at rest{note}; times are from the start of the task.",
            "",
            *table(header, rows),
        ]

    def data(self, analysis: Analysis) -> dict[str, object]:
        """Duration [s], rest [s], length [m] and the segments.

        Each segment has its ``number`` (1 for the first), ``from_m`` and ``to_m`` [m],
        ``length_m``, the task times [s] ``start_s``, ``t1_s``, ``t2_s`` and ``end_s``,
        ``duration_s`` and ``peak_speed_mps``.
        """
        task = self._task(analysis)
        segments = []
        for segment in task.segments:
            start, t1, t2, end = segment.switch_times_s
            segments.append(
                {
                    "number": segment.number,
                    "from_m": round_off(segment.path.start_m).tolist(),
                    "to_m": round_off(segment.path.end_m).tolist(),
                    "length_m": segment.path.length_m,
                    "start_s": start,
                    "t1_s": t1,
                    "t2_s": t2,
                    "end_s": end,
                    "duration_s": segment.profile.duration_s,
                    "peak_speed_mps": segment.profile.v_peak_mps,
                }
            )
        return {
            "duration_s": task.duration_s,
            "dwell_s": task.dwell_s,
            "length_m": task.length_m,
            "segments": segments,
        }

    def profile(self, analysis: Analysis) -> Profile:
        """The task's own profile, on a dense grid with every switch time."""
        task = self._task(analysis)
        dense = np.linspace(0.0, task.duration_s, _DENSE_POINTS)
        dense = np.unique(np.concatenate([dense, task.switch_times_s]))
        first = task.segments[0].profile
        limits = (
            f"v_max = {1e3 * first.v_max_mps:.4g} mm/s, "
            f"a_max = {1e3 * first.a_max_mps2:.4g} mm/s², "
            f"T = {task.duration_s:.3f} s"
        )
        if len(task.segments) == 1:
            title = (
                f"Time-optimal {_shape(first.is_triangular)} profile along the path: "
                f"{1e3 * task.length_m:.4g} mm"
            )
        else:
            title = (
                f"Time-optimal profile of each of {len(task.segments)} moves: "
                f"{1e3 * task.length_m:.4g} mm, {task.dwell_s:g} s rest (shaded) at each via "
                "point"
            )
        return Profile(dense, task.acceleration, task.velocity, task.distance, title, limits)

    def drawing(self, analysis: Analysis) -> PathDrawing:
        """The segments as tubes, their ends as points."""
        task = self._task(analysis)
        tubes = [(s.path.start_m, s.path.end_m) for s in task.segments]
        return PathDrawing(tubes, task.points_m)

    @staticmethod
    def _task(analysis: Analysis) -> Task:
        return analysis.task  # type: ignore[return-value]


class _JointView:
    """What a joint move and a trajectory show alike: the tip's path from the samples."""

    def profile(self, analysis: Analysis) -> Profile:
        """The tip's speed, acceleration and distance at the samples."""
        return Profile(
            analysis.t_s,
            _from_samples(analysis, analysis.accel_mps2),
            _from_samples(analysis, analysis.speed_mps),
            _from_samples(analysis, analysis.path_s_m),
            self._profile_title(analysis),
            f"the tip's motion from the joints', T = {analysis.task.duration_s:.3f} s",
        )

    def _profile_title(self, analysis: Analysis) -> str:
        raise NotImplementedError

    def drawing(self, analysis: Analysis) -> PathDrawing:
        """The tip's path through the samples as a line, its ends as points."""
        step = max(1, -(-len(analysis.t_s) // _MAX_LINE_POINTS))
        line = analysis.p_m[::step]
        if (len(analysis.p_m) - 1) % step:
            line = np.vstack([line, analysis.p_m[-1:]])
        return PathDrawing([], self._marked(analysis), line)

    def _marked(self, analysis: Analysis) -> Array:
        return analysis.p_m[[0, -1]]

    @staticmethod
    def _length_mm(analysis: Analysis) -> str:
        return f"{1e3 * float(analysis.path_s_m[-1]):.6g}"


class JointMoveView(_JointView):
    """A joint move: straight segments in joint space, every joint on one profile."""

    def where(self, analysis: Analysis) -> str:
        """``"a joint-space move"``, or one of K segments."""
        moves = len(analysis.task.segments)
        return "a joint-space move" + ("" if moves == 1 else f" of {moves} segments")

    def summary(self, analysis: Analysis) -> str:
        """The joint points, the profile and the duration."""
        move = self._move(analysis)
        points = move.points
        via = "".join(f" through {_joints(p)}" for p in points[1:-1])
        return (
            f"joint move from {_joints(points[0])}{via} to {_joints(points[-1])} rad or m, "
            f"{_count(len(move.segments), 'segment')}, {move.dwell_s:g} s rest at each via point; "
            f"tip path {self._length_mm(analysis)} mm: T = {move.duration_s:.3f} s"
        )

    def sampling(self, analysis: Analysis) -> str:
        """The samples and the rate."""
        return _at_rate(analysis)

    def case_rows(self, analysis: Analysis) -> tuple[list[Row], str]:
        """The joint points, the limits, the profile and the tip's path length."""
        move = self._move(analysis)
        points = move.points
        last = len(points) - 1
        rows: list[Row] = [
            ("start configuration q0", _joints(points[0]), "rad or m"),
            *(
                (f"via configuration q{k}", _joints(p), "rad or m")
                for k, p in enumerate(points[1:-1], 1)
            ),
            (f"end configuration q{last}", _joints(points[-1]), "rad or m"),
            ("qd_max per joint", _joints(move.qd_max), "rad/s or m/s"),
            ("qdd_max per joint", _joints(move.qdd_max), "rad/s² or m/s²"),
            ("tip path length (trapezoid rule over the samples)", self._length_mm(analysis), "mm"),
        ]
        rows += _timing_rows(analysis, "move duration T")
        if len(move.segments) == 1:
            shape = _shape(move.segments[0].profile.is_triangular)
            return rows, (
                f"a straight move in joint space, every joint on one time-optimal {shape} profile"
            )
        return rows, (
            f"{len(move.segments)} straight moves in joint space, every joint on one "
            "time-optimal profile per move, at rest at each via point (see Segments)"
        )

    def segments_section(self, analysis: Analysis) -> list[str]:
        """Each segment's joint points, times and profile."""
        move = self._move(analysis)
        rows = []
        for segment in move.segments:
            start, t1, t2, end = segment.switch_times_s
            rows.append(
                [
                    segment.number,
                    _joints(segment.q_start),
                    _joints(segment.q_end),
                    f"{start:.4f}",
                    f"{t1:.4f}",
                    f"{t2:.4f}",
                    f"{end:.4f}",
                    f"{segment.profile.duration_s:.4f}",
                    _shape(segment.profile.is_triangular),
                ]
            )
        header = ["segment", "from (rad or m)", "to (rad or m)", "start (s)", "t1 (s)"]
        header += ["t2 (s)", "end (s)", "duration (s)", "profile"]
        note = f" and rests {move.dwell_s:g} s at each via point" if len(rows) > 1 else ""
        return [
            "## Segments",
            "",
            "Every joint runs a straight segment in joint space on one profile, the joints "
            f"starting and stopping together; each segment starts and ends at rest{note}; "
            "times are from the start of the move.",
            "",
            *table(header, rows),
        ]

    def data(self, analysis: Analysis) -> dict[str, object]:
        """``kind``, duration [s], rest [s], limits and the segments' joint points and times."""
        move = self._move(analysis)
        segments = []
        for segment in move.segments:
            start, t1, t2, end = segment.switch_times_s
            segments.append(
                {
                    "number": segment.number,
                    "q_from": segment.q_start.tolist(),
                    "q_to": segment.q_end.tolist(),
                    "start_s": start,
                    "t1_s": t1,
                    "t2_s": t2,
                    "end_s": end,
                    "duration_s": segment.profile.duration_s,
                }
            )
        return {
            "kind": "joint",
            "duration_s": move.duration_s,
            "dwell_s": move.dwell_s,
            "qd_max": move.qd_max.tolist(),
            "qdd_max": move.qdd_max.tolist(),
            "tip_length_m": float(analysis.path_s_m[-1]),
            "segments": segments,
        }

    def _profile_title(self, analysis: Analysis) -> str:
        moves = len(analysis.task.segments)
        return (
            f"Tip along a joint-space move of {moves} segment{'s' if moves > 1 else ''}: "
            f"{self._length_mm(analysis)} mm"
        )

    def _marked(self, analysis: Analysis) -> Array:
        return analysis.arm.fk(self._move(analysis).points).reshape(-1, 3)

    @staticmethod
    def _move(analysis: Analysis) -> JointMove:
        return analysis.task  # type: ignore[return-value]


class TrajectoryView(_JointView):
    """A recorded or planned trajectory: its rows are the samples."""

    def where(self, analysis: Analysis) -> str:
        """``"a trajectory"``."""
        return "a trajectory"

    def summary(self, analysis: Analysis) -> str:
        """Its rows, time span and where the rates come from."""
        trajectory = self._trajectory(analysis)
        return (
            f"trajectory of {len(trajectory.t_s)} rows from t = {trajectory.start_s:g} s, "
            f"rates from the {trajectory.rates_from}; tip path {self._length_mm(analysis)} mm: "
            f"T = {trajectory.duration_s:.3f} s"
        )

    def sampling(self, analysis: Analysis) -> str:
        """The samples: its rows, whatever the rate."""
        return f"{len(analysis.t_s)} samples"

    def case_rows(self, analysis: Analysis) -> tuple[list[Row], str]:
        """Its file, rows, times and rates."""
        trajectory = self._trajectory(analysis)
        source = analysis.case.trajectory_file
        rows: list[Row] = [
            *([("trajectory file", source, "")] if source is not None else []),
            ("rows", f"{len(trajectory.t_s)}", ""),
            ("first and last time", f"{trajectory.start_s:.6g}, {trajectory.end_s:.6g}", "s"),
            ("duration T", f"{trajectory.duration_s:.6g}", "s"),
            ("velocities and accelerations", f"from the {trajectory.rates_from}", ""),
            ("tip path length (trapezoid rule over the rows)", self._length_mm(analysis), "mm"),
            ("samples", f"the {len(trajectory.t_s)} rows", ""),
        ]
        spline = "spline" in trajectory.rates_from
        how = " (a cubic spline through the rows, not-a-knot ends)" if spline else ""
        motion = f"a trajectory of given joint values, its rates from the {trajectory.rates_from}"
        return rows, motion + how

    def segments_section(self, analysis: Analysis) -> list[str]:
        """None: a trajectory has no segments."""
        return []

    def data(self, analysis: Analysis) -> dict[str, object]:
        """``kind``, its rows, times [s], where the rates come from, the tip's path [m]."""
        trajectory = self._trajectory(analysis)
        return {
            "kind": "trajectory",
            "rows": len(trajectory.t_s),
            "start_s": trajectory.start_s,
            "duration_s": trajectory.duration_s,
            "rates_from": trajectory.rates_from,
            "tip_length_m": float(analysis.path_s_m[-1]),
        }

    def _profile_title(self, analysis: Analysis) -> str:
        rows = len(analysis.t_s)
        return f"Tip along a trajectory of {rows} rows: {self._length_mm(analysis)} mm"

    @staticmethod
    def _trajectory(analysis: Analysis) -> Trajectory:
        return analysis.task  # type: ignore[return-value]


_VIEWS: dict[str, MotionView] = {
    "line": LineView(),
    "joint": JointMoveView(),
    "trajectory": TrajectoryView(),
}
