"""Holding efforts sample by sample along the motion: the main workflow.

[`analyze`][rrp_pin.analyze] samples the case's motion. Along a line (one straight move, or
several through via points, each with its own time-optimal profile) it places the tip on
it and solves the joints the way the robot's closed form says
(`rrp_pin.robot.closed_form`: damped least squares for a URDF robot, the closed-form
inverse kinematics for the RRP arm); a joint move or a trajectory gives the joints
themselves, and the tip is where they put it. Pinocchio then gives the gravity and
tip-load parts of the holding efforts (see `rrp_pin.robot.statics` for the convention).
[`analyze_trajectory`][rrp_pin.analyze_trajectory] does the same for a trajectory given as
arrays.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from numbers import Real
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin.analysis.result import Analysis
from rrp_pin.analysis.route import JointRoute, Route, TipRoute
from rrp_pin.config.case import Case
from rrp_pin.config.parse import load_config
from rrp_pin.config.trajectory_file import read_trajectory
from rrp_pin.errors import InvalidValueError
from rrp_pin.motion.motion import JointMotion
from rrp_pin.motion.trajectory import Trajectory
from rrp_pin.robot.robot import Robot

__all__ = ["analyze", "analyze_trajectory"]

_TRAJECTORY_SPEED_FIX = "slow the trajectory down, or check the limit"

Array = NDArray[np.float64]


def analyze(
    case: Case | str | Path | None = None,
    arm: Robot | None = None,
    *,
    near_axis_fraction: float = 0.05,
) -> Analysis:
    """Compute the holding efforts of ``case`` sample by sample.

    ``rrp_pin.analyze()`` is the seed case, ``rrp_pin.analyze("my_case.toml")`` a config
    file, ``rrp_pin.analyze(arm=heavy)`` the seed's load and path on an RRP arm of your
    own. A robot takes no seed load or path: give it a [`Case`][rrp_pin.Case] with ``end_m`` or
    ``move_m`` (its force defaults to zero), or a config with ``[path] end`` or ``move``.

    Parameters
    ----------
    case
        The load case, or the path of a TOML config ([`rrp_pin.load_config`][]); when
        omitted, the seed case on ``arm`` (the seed's arm when that is omitted too; a
        robot ``arm`` then fails, as it has no end). The joints follow the robot's
        closed form: damped least squares along the path for a
        [`RobotSpec`][rrp_pin.RobotSpec]'s robot
        (`rrp_pin.motion.tracking.track_points`), the closed form for the RRP arm.
    arm
        The robot built for ``case.arm`` (the RRP arm is one); built here when omitted.
    near_axis_fraction
        RRP arm: warn when a segment passes closer to the theta1 axis than this fraction
        of ``s3_max``, or when theta1 must turn faster than its URDF velocity limit.

    Returns
    -------
    Analysis
        The samples and efforts.

    Raises
    ------
    UnreachableError, AxisSingularityError
        RRP arm: if any point of the path (not only a sample) lies out of reach or on
        the theta1 axis; the error names the first such point, its segment and when the
        tip would get there.
    TrackingError
        A robot: if the tip cannot be put on a sample's point.
    InvalidValueError
        If ``case``, ``arm`` or ``near_axis_fraction`` is of the wrong type, the arm does
        not match the case, or a value of the case is bad (see [`Case`][rrp_pin.Case]).
    ConfigError
        If ``case`` names a config file that cannot be read or used.
    """
    if arm is not None and not isinstance(arm, Robot):
        raise InvalidValueError(
            "arm", arm, "a Robot (rrp_pin.build_arm, rrp_pin.load_robot), or None"
        )
    if isinstance(near_axis_fraction, bool) or not isinstance(near_axis_fraction, Real):
        raise InvalidValueError("near_axis_fraction", near_axis_fraction, "a number, e.g. 0.05")
    if isinstance(case, str | os.PathLike):
        case = load_config(case)
    elif case is None:
        case = Case() if arm is None else Case(arm=arm.spec)
    elif not isinstance(case, Case):
        raise InvalidValueError(
            "case", case, "a Case, the path of a TOML config (str or Path), or None (the seed)"
        )
    if arm is None:
        arm = case.arm.build()
    elif arm.spec != case.arm:
        raise InvalidValueError("arm", arm.spec, f"a robot built for the case's {case.arm}")
    elif arm.payload not in (None, case.payload):
        raise InvalidValueError(
            "arm", arm.payload, f"a robot without a payload, or holding {case.payload}"
        )
    robot = arm.with_payload(case.payload)  # the payload is part of the arm
    if case.kind == "joint":
        limits = np.asarray(robot.model.velocityLimit, dtype=float)
        move = case.joint_move(robot.q_start, limits, robot.joint_names)
        return _joint_samples(case, robot, JointRoute(move))
    if case.kind == "trajectory":
        if case.trajectory_file is None:
            raise InvalidValueError(
                "[trajectory] file", None, "a CSV file (or rrp_pin.analyze_trajectory)"
            )
        trajectory = read_trajectory(case.trajectory_file, robot.joint_names, robot.prismatic)
        return _trajectory_samples(case, robot, trajectory)
    known_home = case.arm.home_tip is not None  # exact, where fk would round it
    task = case.task(home_tip_m=None if known_home else robot.fk(robot.q_start))
    form = robot.closed_form
    warnings = form.check_task(robot, task, near_axis_fraction=near_axis_fraction)
    held = case.holds_orientation(len(robot.joint_names))
    rotation = robot.fk_pose(robot.q_start)[:3, :3] if held else None

    def joints(t: Array) -> tuple[Array, Array]:
        p = task.point(t)  # on the segments check_task has cleared
        return form.joints(robot, p, t, rotation), p

    return _samples(case, robot, TipRoute(task), joints, warnings, held)


def analyze_trajectory(
    robot: Robot,
    t: ArrayLike,
    q: ArrayLike,
    qd: ArrayLike | None = None,
    qdd: ArrayLike | None = None,
    load: Case | None = None,
) -> Analysis:
    """Compute the holding and dynamic efforts along a trajectory given as arrays.

    What a config's ``[trajectory] file`` does, from a notebook: the rows are the
    samples; missing rates come from cubic splines through them
    ([`Trajectory`][rrp_pin.motion.trajectory.Trajectory]).

    Parameters
    ----------
    robot
        The robot ([`rrp_pin.build_arm`][], [`rrp_pin.load_robot`][]); a payload comes
        with ``load``.
    t
        Sample times [s], strictly increasing, shape ``(N,)``.
    q
        Joint values [rad or m], shape ``(N, n)``, columns in ``robot.joint_names``' order.
    qd, qdd
        Joint velocities and accelerations, shape ``(N, n)``, or ``None``: from splines.
    load
        The loads and limits (force, moment, gravity, payload, effort limits) as a
        [`Case`][rrp_pin.Case] for ``robot``'s description with ``kind = "trajectory"``;
        ``None``: gravity alone, ``(0, 0, -9.81)`` m/s^2, and the URDF's limits.

    Returns
    -------
    Analysis
        The samples and efforts, as [`analyze`][rrp_pin.analyze] gives them.

    Raises
    ------
    InvalidValueError
        If ``robot`` is not a Robot, ``load`` is not a trajectory's case for it, or the
        arrays are not a trajectory of its joints (named ``t_s``, ``q``, ``qd``,
        ``qdd``).
    """
    if not isinstance(robot, Robot):
        raise InvalidValueError("robot", robot, "a Robot (rrp_pin.build_arm, rrp_pin.load_robot)")
    if load is None:
        load = Case(arm=robot.spec, force_world=(0.0, 0.0, 0.0), kind="trajectory")
    elif not isinstance(load, Case) or load.kind != "trajectory" or load.arm != robot.spec:
        raise InvalidValueError(
            "load",
            load,
            'a Case(arm=robot.spec, kind="trajectory", ...) with the loads, or None',
        )
    if robot.payload not in (None, load.payload):
        raise InvalidValueError(
            "robot", robot.payload, f"a robot without a payload, or holding {load.payload}"
        )
    trajectory = Trajectory(t, q, qd, qdd)
    n = len(robot.joint_names)
    if trajectory.n_joints != n:
        raise InvalidValueError(
            "q",
            f"{trajectory.n_joints} columns",
            f"{n} columns, one per joint: {', '.join(robot.joint_names)}",
        )
    return _trajectory_samples(load, robot.with_payload(load.payload), trajectory)


def _trajectory_samples(case: Case, robot: Robot, trajectory: Trajectory) -> Analysis:
    return _joint_samples(case, robot, JointRoute(trajectory, _TRAJECTORY_SPEED_FIX))


def _joint_samples(case: Case, robot: Robot, route: JointRoute) -> Analysis:
    """The analysis of a joint move or a trajectory: the tip is where the joints put it."""
    motion: JointMotion = route.motion

    def joints(times: Array) -> tuple[Array, Array]:
        q = motion.positions(times)
        return q, robot.fk(q).reshape(len(times), 3)

    return _samples(case, robot, route, joints, (), False)


def _samples(
    case: Case,
    arm: Robot,
    route: Route,
    joints: Callable[[Array], tuple[Array, Array]],
    warnings: tuple[str, ...],
    orientation_held: bool,
) -> Analysis:
    motion = route.motion
    if case.dwell_s > 0 and len(motion.segments) < 2:
        via = "[path] via_q" if case.kind == "joint" else "[path] via"
        warnings += (
            f"[profile] dwell = {case.dwell_s:g} s has no effect: the "
            f"{'joints rest' if case.kind != 'line' else 'tip rests'} only at via points, and "
            f"this {'move' if case.kind != 'line' else 'path'} has none ({via})",
        )

    def at(t: Array, fine: Callable[[], Analysis] | None) -> Analysis:
        q, p = joints(t)
        return Analysis(
            case=case,
            arm=arm,
            route=route,
            joint_names=arm.joint_names,
            prismatic=arm.prismatic,
            t_s=t,
            q=q,
            p_m=p,
            gravity=arm.gravity_torques(q, case.gravity_world).reshape(q.shape),
            force=_tip_load(arm, q, case),
            path_warnings=warnings,
            orientation_held=orientation_held,
            fine_motion=fine,
        )

    def fine() -> Analysis:
        times, weights = motion.fine_grid()
        return dataclasses.replace(at(times, None), time_weights=weights)

    return at(motion.sample_times(case.rate_hz), fine)


def _tip_load(arm: Robot, q: Array, case: Case) -> Array:
    """Holding efforts against the tip load: ``-J^T [F; M]`` [N·m or N]."""
    force = arm.force_torques(q, case.force_world).reshape(q.shape)
    if any(case.moment_world):
        force = force + arm.moment_torques(q, case.moment_world).reshape(q.shape)
    return force
