"""The result of an analysis: samples, holding efforts, sizing, and the table of them all.

An [`Analysis`][rrp_pin.Analysis] is what [`rrp_pin.analyze`][] returns: the samples, their holding
efforts, the joint motion (along a line, the one that moves the tip along the task: the
RRP arm's rates are the exact derivatives of its closed-form inverse kinematics, a
robot's solve ``J qd = v`` and ``J qdd + Jdot qd = a``; along a joint move or a trajectory,
the motion's own: `rrp_pin.analysis.route`) and the inertial efforts ``M qdd + C qd`` it
takes. It checks itself
([`Analysis.check`][rrp_pin.analysis.result.Analysis.check]), gives the ``reactions.csv``
table as columns ([`Analysis.columns`][rrp_pin.analysis.result.Analysis.columns]) or as a
pandas DataFrame
([`Analysis.to_dataframe`][rrp_pin.analysis.result.Analysis.to_dataframe]), and
shows its case and peaks in Jupyter (Markdown and HTML).
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rrp_pin.analysis import describe
from rrp_pin.analysis.capacity import Capacity, force_capacity
from rrp_pin.analysis.columns import DYNAMIC_PARTS, PARTS, Column, table_columns
from rrp_pin.analysis.limit_warnings import (
    effort_warnings,
    self_holding_warnings,
    velocity_warnings,
)
from rrp_pin.analysis.motor_sizing import MotorSizing, size_motors
from rrp_pin.analysis.polytope import ForcePolytope, force_polytopes
from rrp_pin.analysis.quasi_static import QuasiStatic, quasi_static
from rrp_pin.analysis.route import Route
from rrp_pin.analysis.sizing import Sizing, size_actuators
from rrp_pin.config.case import Case
from rrp_pin.errors import MissingExtraError, ResultCheckError
from rrp_pin.motion.motion import Motion
from rrp_pin.motion.tracking import rotation_angle
from rrp_pin.robot.robot import Robot

if TYPE_CHECKING:
    import pandas

__all__ = ["Analysis", "Peak"]

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Peak:
    """The largest magnitude of one effort series and when it occurs.

    Attributes
    ----------
    joint
        Joint name.
    part
        ``"gravity"``, ``"force"`` or ``"total"``.
    value
        The signed effort at the peak [N·m or N]; exactly 0 when the effort is zero but
        for rounding (`rrp_pin.analysis.describe.rounding_tolerance`).
    time_s
        When it occurs [s] (the first time, if several).
    zero
        Whether the effort is zero everywhere (but for rounding): then the peak has no
        meaningful time (``null`` in ``summary.json``, "—" in text).
    """

    joint: str
    part: str
    value: float
    time_s: float
    zero: bool = False


@dataclass(frozen=True, eq=False)
class Analysis:
    """Samples of one case: times, joints, tip points and holding efforts.

    Attributes
    ----------
    case
        The analysed case.
    arm
        The arm or robot it was analysed with.
    route
        How the joints follow the motion ([`task`][rrp_pin.analysis.result.Analysis.task]):
        after the tip along a line, or as a joint move or a trajectory gives them
        (`rrp_pin.analysis.route`).
    joint_names
        Names of the joints, in column order.
    prismatic
        For each joint, whether it is prismatic (efforts in N, values in m).
    t_s
        Sample times [s], shape ``(N,)``.
    q
        Joint values [rad or m], shape ``(N, n)``.
    p_m
        Tip points [m], world frame, shape ``(N, 3)``.
    gravity
        Holding efforts against gravity [N·m or N], shape ``(N, n)``.
    force
        Holding efforts against the tip force [N·m or N], shape ``(N, n)``.
    orientation_held
        Whether the tip frame was held at its start orientation along the path (a robot
        of 6 or more driven joints, unless ``[path] orientation = "free"``).
    path_warnings
        One-line warnings about the path that do not stop the analysis (a segment near
        the theta1 axis); [`warnings`][rrp_pin.analysis.result.Analysis.warnings] adds
        those about the joints' limits.
    fine_motion
        Makes the same motion on a fine grid of times (every phase of every segment,
        both sides of each jump of the acceleration), for the motors' time integrals:
        [`fine`][rrp_pin.analysis.result.Analysis.fine].
    time_weights
        Quadrature weights [s] of the samples, ``∫ f dt = sum(w f)``, when they are a
        fine grid ([`Task.fine_grid`][rrp_pin.motion.task.Task.fine_grid] and its kin).
    """

    case: Case
    arm: Robot = field(repr=False)
    route: Route
    joint_names: tuple[str, ...]
    prismatic: tuple[bool, ...]
    t_s: Array
    q: Array
    p_m: Array
    gravity: Array
    force: Array
    path_warnings: tuple[str, ...] = ()
    orientation_held: bool = False
    fine_motion: Callable[[], Analysis] | None = field(default=None, repr=False)
    time_weights: Array | None = field(default=None, repr=False)

    @property
    def task(self) -> Motion:
        """The motion, defaults resolved (`rrp_pin.motion.motion`).

        A line's [`Task`][rrp_pin.Task] (straight moves on their profiles, one segment
        unless the case has via points), a joint move or a trajectory.
        """
        return self.route.motion

    @property
    def total(self) -> Array:
        """Holding efforts against gravity and the tip force together [N·m or N]."""
        return self.gravity + self.force

    @functools.cached_property
    def moment(self) -> Array:
        """Holding efforts against the case's tip moment, ``-J_w(q)^T M`` [N·m or N].

        Part of `force` (the tip load is the wrench ``[F; M]``); zeros without a
        moment.
        """
        if not any(self.case.moment_world):
            return np.zeros_like(self.gravity)
        return self.arm.moment_torques(self.q, self.case.moment_world).reshape(self.q.shape)

    @property
    def bias(self) -> Array:
        """What the actuators spend before any tip force: ``g(q) - J_w(q)^T M`` [N·m or N].

        The bias of every bound on a tip force (sizing's worst direction, the force
        capability, the polytopes): the tip moment is held like gravity (a payload's
        weight is in `gravity`).
        """
        return self.gravity + self.moment

    @functools.cached_property
    def _profile(self) -> tuple[Array, Array, Array]:
        return self.route.profile(self)

    @property
    def path_s_m(self) -> Array:
        """Distance along the tip's path at each sample [m], from its start."""
        return self._profile[0]

    @property
    def speed_mps(self) -> Array:
        """Tip speed along the current segment at each sample [m/s]."""
        return self._profile[1]

    @property
    def accel_mps2(self) -> Array:
        """Tip acceleration along the current segment at each sample [m/s^2]."""
        return self._profile[2]

    @property
    def segment(self) -> NDArray[np.int64]:
        """The segment each sample belongs to, 1 for the first ([`Task`][rrp_pin.Task])."""
        return self.task.segment_index(self.t_s) + 1

    @functools.cached_property
    def tip_jacobians(self) -> Array:
        """Linear tip Jacobians at the samples, ``LOCAL_WORLD_ALIGNED``, ``(N, 3, n)``."""
        return self.arm.tip_jacobian(self.q).reshape(len(self.q), 3, -1)

    @functools.cached_property
    def tip_motion(self) -> tuple[Array, Array]:
        """Tip velocity [m/s] and acceleration [m/s^2], world frame, at the samples, ``(N, 3)``."""
        return self.route.tip_motion(self)

    @functools.cached_property
    def _rates(self) -> tuple[Array, Array]:
        return self.route.rates(self)

    @functools.cached_property
    def orientation_deviation_rad(self) -> float:
        """The largest angle [rad] the tip frame turns from its start orientation.

        Over the samples, from its orientation at the start configuration: round-off when
        held (`orientation_held`), how far the tool turns when free.
        """
        return self._forward_kinematics[1]

    @functools.cached_property
    def _forward_kinematics(self) -> tuple[float, float]:
        """Pinocchio's tip poses at the samples, in one pass, and what is read off them.

        The largest distance [m] of their points from ``p_m`` (for `check`), and the largest
        angle [rad] their orientations turn from the start configuration's.
        """
        poses = self.arm.fk_pose(self.q).reshape(len(self.q), 4, 4)
        start = self.arm.fk_pose(self.arm.q_start)[:3, :3]
        fk_error = float(np.max(np.abs(poses[:, :3, 3] - self.p_m)))
        return fk_error, float(np.max(rotation_angle(poses[:, :3, :3], start)))

    @property
    def joint_velocity(self) -> Array:
        """Joint velocities [rad/s or m/s] at the samples, ``J qd = v_tip``, ``(N, n)``.

        The RRP arm's are the exact time derivatives of its closed-form inverse
        kinematics (`rrp_pin.rrp.kinematics.ik_rates`).
        """
        return self._rates[0]

    @property
    def joint_acceleration(self) -> Array:
        """Joint accelerations [rad/s^2 or m/s^2], ``J qdd + Jdot qd = a_tip``, ``(N, n)``.

        Where the tip's acceleration jumps, the side of ``accel_mps2``.
        """
        return self._rates[1]

    @functools.cached_property
    def inertial(self) -> Array:
        """Efforts that move the arm along the path, ``M qdd + C qd`` [N·m or N]."""
        return self.arm.inertial_torques(self.q, self.joint_velocity, self.joint_acceleration)

    @property
    def dynamic(self) -> Array:
        """What the actuators apply to move the arm with the load: total + inertial."""
        return self.total + self.inertial

    @functools.cached_property
    def quasi_static(self) -> QuasiStatic:
        """How far the quasi-static table is off (`rrp_pin.analysis.quasi_static`).

        Joints holding under 1 % of their effort limit
        ([`sizing`][rrp_pin.analysis.result.Analysis.sizing]'s) are left out.
        """
        return quasi_static(self.joint_names, self.total, self.inertial, self.sizing.effort_limits)

    @functools.cached_property
    def capacity(self) -> Capacity:
        """Force capability at every sample (`rrp_pin.analysis.capacity.force_capacity`)."""
        return force_capacity(
            self.tip_jacobians,
            self.bias,
            self.inertial,
            self.sizing.effort_limits,
            np.array(self.case.force_world),
            np.array(self.case.gravity_world),
        )

    @functools.cached_property
    def polytopes(self) -> list[ForcePolytope]:
        """The force polytope (vertices, faces) at every sample, ``bias`` as the bias."""
        return self.polytopes_at(range(len(self.t_s)))

    def polytopes_at(self, samples: Sequence[int]) -> list[ForcePolytope]:
        """The force polytopes of the given samples only (a long run's few key frames)."""
        rows = np.asarray(list(samples), dtype=np.int64)
        return force_polytopes(self.tip_jacobians[rows], self.bias[rows], self.sizing.effort_limits)

    @functools.cached_property
    def fine(self) -> Analysis | None:
        """The motion on a fine grid (see ``fine_motion``), made when first asked for."""
        return self.fine_motion() if self.fine_motion is not None else None

    @functools.cached_property
    def motors(self) -> MotorSizing:
        """What each motor must deliver (`rrp_pin.analysis.motor_sizing.size_motors`)."""
        fine = self.fine if self.fine is not None else self
        limits = np.asarray(self.arm.model.velocityLimit, dtype=float)
        return _without_round_off(size_motors(self.joint_names, self, fine, limits))

    @functools.cached_property
    def warnings(self) -> tuple[str, ...]:
        """Every one-line warning: the path's, the joints' limits, the quasi-static verdict."""
        skip = self.route.speed_warned(self)  # the path's own warnings say it
        limits = np.asarray(self.arm.model.velocityLimit, dtype=float)
        return (
            *self.route.limit_warnings(self),
            *self.path_warnings,
            *velocity_warnings(
                self.joint_names,
                self.prismatic,
                self.t_s,
                self.joint_velocity,
                limits,
                skip=skip,
                fix=self.route.speed_fix,
            ),
            *effort_warnings(self.joint_names, self.t_s, self.sizing.utilisation),
            *self_holding_warnings(
                self.joint_names,
                self.t_s,
                self.bias,
                self.sizing.effort_limits,
                held="gravity and the tip moment" if any(self.case.moment_world) else "gravity",
            ),
            *self.quasi_static.warnings(),
        )

    @functools.cached_property
    def sizing(self) -> Sizing:
        """Actuator sizing along the path ([`rrp_pin.size_actuators`][])."""
        return size_actuators(self)

    def peaks(self) -> list[Peak]:
        """Peak magnitude of every joint's gravity, force, total, inertial and dynamic effort.

        Round-off of zero is 0 (relative to the largest effort of the analysis, every part
        and joint: `rrp_pin.analysis.describe.round_off`), and a peak of 0 is ``zero``.
        """
        parts = {part: getattr(self, part) for part in (*PARTS, *DYNAMIC_PARTS)}
        scale = max(float(np.max(np.abs(series), initial=0.0)) for series in parts.values())
        out = []
        for part, series in parts.items():
            for j, name in enumerate(self.joint_names):
                i = int(np.argmax(np.abs(series[:, j])))
                value = float(describe.round_off(series[i, j], scale))
                out.append(Peak(name, part, value, float(self.t_s[i]), value == 0.0))
        return out

    def telling_samples(self, parts: Sequence[str] = PARTS) -> NDArray[np.int64]:
        """Indices of the samples at every switch time and at each peak of ``parts``.

        What a long run's tables and figures keep so that no jump or peak is lost.
        """
        switches = np.searchsorted(self.t_s, self.task.switch_times_s - 1e-9)
        peaks = [np.argmax(np.abs(getattr(self, part)), axis=0) for part in parts]
        return np.unique(np.concatenate([np.minimum(switches, len(self.t_s) - 1), *peaks]))

    def check(self, *, position_tol_m: float = 1e-9, time_tol_s: float = 1e-9) -> None:
        """Check the samples against each other; raise ``ResultCheckError`` if not.

        Checks that the joints put the tip on the sampled points (Pinocchio's forward
        kinematics of the model), that the points lie on the task's segments at the
        profile's distance, that the times increase from 0 to T and include every
        segment's start, t1, t2 and end, and that the sizing is consistent
        ([`rrp_pin.Sizing.check`][rrp_pin.analysis.sizing.Sizing.check]).

        Parameters
        ----------
        position_tol_m
            Tolerance on tip positions [m].
        time_tol_s
            Tolerance on sample times [s].
        """
        fk_error = self._forward_kinematics[0]
        if fk_error > position_tol_m:
            raise ResultCheckError("forward kinematics of q against p", fk_error, position_tol_m)
        what, path_error = self.route.path_error(self)
        if path_error > position_tol_m:
            raise ResultCheckError(what, path_error, position_tol_m)
        t, start = self.t_s, self.task.start_s
        gaps = [float(np.min(np.abs(t - s))) for s in self.task.switch_times_s]
        end = start + self.task.duration_s
        time_error = max([abs(float(t[0]) - start), abs(float(t[-1] - end)), *gaps])
        if time_error > time_tol_s or np.any(np.diff(t) <= 0):
            raise ResultCheckError(
                "sample times (0, every segment's start, t1, t2 and end, T, increasing)",
                time_error,
                time_tol_s,
            )
        self.sizing.check()

    def columns(self) -> list[Column]:
        """The columns of ``reactions.csv`` as ``(header, values)`` pairs, in order.

        The registry `rrp_pin.analysis.columns.SERIES`, in order.
        """
        return table_columns(self)

    def to_dataframe(self) -> pandas.DataFrame:
        """The ``reactions.csv`` table as a pandas DataFrame: same columns, same values.

        Raises
        ------
        MissingExtraError
            If pandas is not installed (``pip install rrp-pin[notebook]``).
        """
        try:
            import pandas
        except ImportError:
            raise MissingExtraError("pandas", "notebook", "Analysis.to_dataframe") from None
        return pandas.DataFrame(dict(self.columns()))

    def _repr_markdown_(self) -> str:
        return describe.markdown(self)

    def _repr_html_(self) -> str:
        return describe.html(self)


def _without_round_off(motors: MotorSizing) -> MotorSizing:
    """The motors' figures with round-off of zero set to 0 (`describe.round_off`).

    Each kind against its largest over the joints: speeds, efforts (peak and RMS
    together), powers, and works (net and delivered together). A joint that never moves
    gets 0 rad/s, not 2e-17, and 0 J.
    """
    speed = describe.round_off(motors.peak_speed)
    effort = float(np.max(motors.peak_effort, initial=0.0))
    work = float(np.max(np.abs([*motors.energy_j, *motors.positive_work_j]), initial=0.0))
    share = np.where((speed == 0.0) & np.isfinite(motors.speed_share), 0.0, motors.speed_share)
    return dataclasses.replace(
        motors,
        peak_speed=speed,
        speed_share=share,
        peak_effort=describe.round_off(motors.peak_effort, effort),
        rms_effort=describe.round_off(motors.rms_effort, effort),
        peak_power_w=describe.round_off(motors.peak_power_w),
        energy_j=describe.round_off(motors.energy_j, work),
        positive_work_j=describe.round_off(motors.positive_work_j, work),
    )
