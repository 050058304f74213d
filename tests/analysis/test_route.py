"""Joint moves and trajectories through the whole pipeline, checked by independent routes.

The profile's closed form per joint, Pinocchio's own ``rnea`` and forward kinematics
called here, finite differences of the tip's positions, and a line's closed-form analysis
written out as a trajectory and read back.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rrp_pin
from rrp_pin.config.trajectory_file import trajectory_columns
from rrp_pin.errors import InvalidValueError

UR5 = rrp_pin.RobotSpec(
    example_robot_data="ur5", tip_frame="tool0", q_start=(0.0, -1.2, 1.5, -1.9, -1.57, 0.0)
)
Q_END = (0.9, -0.8, 1.1, -1.5, -1.3, 0.4)


@pytest.fixture(scope="module")
def ur5() -> rrp_pin.Robot:
    return UR5.build()


@pytest.fixture(scope="module")
def joint_move(ur5: rrp_pin.Robot) -> rrp_pin.Analysis:
    case = rrp_pin.Case(
        arm=UR5,
        kind="joint",
        q_end=Q_END,
        qd_max=(1.0, 1.0, 1.0, 2.0, 2.0, 2.0),
        qdd_max=2.0,
        rate_hz=40.0,
        payload_mass_kg=1.5,
        force_world=(0.0, 5.0, -20.0),
    )
    return rrp_pin.analyze(case, ur5)


def test_every_joint_follows_the_profiles_closed_form_and_they_stop_together(joint_move):
    q0, q1 = np.array(UR5.q_start), np.array(Q_END)
    dq = q1 - q0
    qd_max, qdd_max = np.array([1.0, 1.0, 1.0, 2.0, 2.0, 2.0]), 2.0
    v = np.min(qd_max / np.abs(dq))  # the segment's parameter, by hand
    a = np.min(qdd_max / np.abs(dq))
    t1 = v / a
    duration = 1.0 / v + t1  # a trapezoid: v^2 / a < 1 here
    assert v * v / a < 1.0
    t = joint_move.t_s
    s = np.where(
        t < t1,
        0.5 * a * t**2,
        np.where(t < duration - t1, v * (t - 0.5 * t1), 1.0 - 0.5 * a * (duration - t) ** 2),
    )
    np.testing.assert_allclose(joint_move.q, q0 + s[:, None] * dq, atol=1e-12)
    assert joint_move.task.duration_s == pytest.approx(duration, rel=1e-14)
    peak = np.max(np.abs(joint_move.joint_velocity), axis=0)
    limiting = int(np.argmin(qd_max / np.abs(dq)))
    assert peak[limiting] == pytest.approx(qd_max[limiting], rel=1e-12)
    assert np.all(peak <= qd_max * (1 + 1e-12))
    np.testing.assert_array_equal(joint_move.joint_velocity[[0, -1]], 0.0)
    joint_move.check()


def test_the_dynamic_efforts_are_rnea_with_the_payload_body_and_the_tip_load(joint_move, ur5):
    robot = ur5.with_payload(joint_move.case.payload)
    model, data = robot.model, robot.model.createData()
    frame = robot.tip_frame_id
    for k in range(0, len(joint_move.t_s), 7):
        q, qd, qdd = (
            joint_move.q[k],
            joint_move.joint_velocity[k],
            joint_move.joint_acceleration[k],
        )
        expected = pin.rnea(model, data, q, qd, qdd).copy()
        jacobian = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED)
        expected -= jacobian[:3].T @ np.array(joint_move.case.force_world)
        np.testing.assert_allclose(joint_move.dynamic[k], expected, atol=1e-9)


def test_the_tip_and_its_motion_are_the_forward_kinematics_and_its_derivatives(joint_move):
    model = UR5.build().model
    data = model.createData()
    frame = model.getFrameId("tool0")

    def tip(t):
        pin.framesForwardKinematics(model, data, joint_move.task.positions(t))
        return data.oMf[frame].translation.copy()

    h = 1e-5
    inside = [k for k, t in enumerate(joint_move.t_s) if 0.05 < t < joint_move.t_s[-1] - 0.05]
    for k in inside[::5]:
        t = joint_move.t_s[k]
        np.testing.assert_allclose(joint_move.p_m[k], tip(t), atol=1e-12)
        velocity = (tip(t + h) - tip(t - h)) / (2 * h)
        np.testing.assert_allclose(joint_move.tip_motion[0][k], velocity, atol=1e-7)
        assert joint_move.speed_mps[k] == pytest.approx(np.linalg.norm(velocity), abs=1e-7)
        speeds = [np.linalg.norm((tip(u + h) - tip(u - h)) / (2 * h)) for u in (t - 1e-4, t + 1e-4)]
        if not any(abs(t - s) < 2e-4 for s in joint_move.task.switch_times_s):
            assert joint_move.accel_mps2[k] == pytest.approx(
                (speeds[1] - speeds[0]) / 2e-4, abs=1e-4
            )
    dense = np.linspace(0.0, joint_move.task.duration_s, 20001)
    speed = np.linalg.norm(np.diff([tip(t) for t in dense], axis=0), axis=1)
    assert joint_move.path_s_m[-1] == pytest.approx(np.sum(speed), rel=2e-3)


def test_a_line_written_as_a_trajectory_gives_back_its_efforts(tmp_path, task_analysis):
    line = task_analysis  # the RRP arm's closed forms along a task of three moves
    q_names, qd_names, qdd_names = trajectory_columns(line.joint_names, line.prismatic)
    header = ["t_s", *q_names, *qd_names, *qdd_names]
    table = np.column_stack([line.t_s, line.q, line.joint_velocity, line.joint_acceleration])
    path = tmp_path / "line.csv"
    np.savetxt(path, table, delimiter=",", header=",".join(header), comments="", fmt="%.17g")
    case = rrp_pin.Case(kind="trajectory", trajectory_file=str(path), arm=line.case.arm)
    replay = rrp_pin.analyze(case)
    assert replay.task.rates_from == "file"
    np.testing.assert_allclose(replay.p_m, line.p_m, atol=1e-12)
    for part in ("gravity", "force", "inertial", "dynamic"):
        np.testing.assert_allclose(getattr(replay, part), getattr(line, part), atol=1e-9)
    np.testing.assert_allclose(replay.speed_mps, np.abs(line.speed_mps), atol=1e-9)
    assert replay.path_s_m[-1] == pytest.approx(line.task.length_m, rel=1e-3)
    replay.check()


def test_analyze_trajectory_from_arrays_takes_spline_rates_and_warns_past_a_limit(seed_arm):
    t = np.linspace(0.0, 2.0, 401)
    q = np.column_stack([0.4 * np.sin(t), 0.3 * np.sin(2 * t), 0.1 + 0.04 * t])
    analysis = rrp_pin.analyze_trajectory(seed_arm, t, q)
    assert analysis.task.rates_from == "spline"
    inside = (t > 0.2) & (t < 1.8)
    exact = np.column_stack([0.4 * np.cos(t), 0.6 * np.cos(2 * t), np.full_like(t, 0.04)])
    np.testing.assert_allclose(analysis.joint_velocity[inside], exact[inside], atol=1e-6)
    np.testing.assert_array_equal(analysis.force, 0.0)  # no load: gravity alone
    assert analysis.warnings[0] == (
        "joint s3 reaches 0.18 m (at t = 2 s), outside its URDF limits [0, 0.125] m; the "
        "efforts are those of the motion as given: check the motion or the limits"
    )
    loaded = rrp_pin.Case(kind="trajectory", force_world=(0.0, 0.0, -10.0), payload_mass_kg=0.5)
    heavier = rrp_pin.analyze_trajectory(seed_arm, t, q, load=loaded)
    assert np.all(heavier.gravity[:, 1] > analysis.gravity[:, 1])


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("not a robot",), "robot = 'not a robot': expected a Robot"),
        ((None, np.zeros((5, 2))), "q = '2 columns': expected 3 columns, one per joint: theta1"),
        ((None, None, None, None, "heavy"), "load = 'heavy': expected a Case(arm=robot.spec"),
        ((None, None, None, None, rrp_pin.Case()), "load = Case("),
    ],
)
def test_analyze_trajectory_refuses_what_is_not_a_trajectory_of_the_robot(seed_arm, args, message):
    robot, q, qd, qdd, load = (*args, None, None, None, None, None)[:5]
    t = np.linspace(0.0, 1.0, 5)
    with pytest.raises(InvalidValueError) as error:
        rrp_pin.analyze_trajectory(
            seed_arm if robot is None else robot,
            t,
            np.full((5, 3), [0.0, 0.1, 0.1]) if q is None else q,
            qd,
            qdd,
            load,
        )
    assert message in str(error.value)


def test_joint_moves_of_a_robot_refuse_points_and_limits_of_the_wrong_size(ur5):
    for kwargs, message in (
        ({"q_end": (1.0, 2.0)}, "[path] q_end = [1.0, 2.0]: expected 6 joint values"),
        ({"q_end": Q_END, "qd_max": (1.0, 2.0)}, "[profile] qd_max = [1.0, 2.0]: expected one"),
        ({"q_end": UR5.q_start}, "[path] q_end = (0.0, -1.2, 1.5, -1.9, -1.57, 0.0): expected a"),
    ):
        with pytest.raises(InvalidValueError) as error:
            rrp_pin.analyze(rrp_pin.Case(arm=UR5, kind="joint", **kwargs), ur5)
        assert message in str(error.value), str(error.value)


def test_a_joint_moves_default_limits_are_a_share_of_the_urdfs(ur5):
    from rrp_pin.config.case import JOINT_RAMP_S, JOINT_SPEED_SHARE

    analysis = rrp_pin.analyze(rrp_pin.Case(arm=UR5, kind="joint", q_end=Q_END), ur5)
    limits = np.asarray(ur5.model.velocityLimit)
    np.testing.assert_allclose(analysis.task.qd_max, JOINT_SPEED_SHARE * limits, rtol=1e-15)
    np.testing.assert_allclose(analysis.task.qdd_max, analysis.task.qd_max / JOINT_RAMP_S)
    peak = np.max(np.abs(analysis.joint_velocity), axis=0)
    assert np.max(peak / analysis.task.qd_max) == pytest.approx(1.0, rel=1e-12)
    assert not any("velocity limit" in w for w in analysis.warnings)


def test_joint_motions_analysed_in_threads_match_the_serial_analyses(seed_arm):
    from concurrent.futures import ThreadPoolExecutor

    t = np.linspace(0.0, 1.0, 81)

    def run(k: int) -> tuple:
        """Every lazy part computed here, in the thread that analyses."""
        q = np.column_stack([0.1 * k * t, 0.2 * np.sin((1 + k) * t), np.full_like(t, 0.1)])
        if k % 2:
            analysis = rrp_pin.analyze_trajectory(seed_arm, t, q)
        else:
            case = rrp_pin.Case(kind="joint", q_end=(0.1 * k, 0.3, 0.08 + 0.005 * k))
            analysis = rrp_pin.analyze(case, seed_arm)
        return (
            analysis.dynamic,
            analysis.p_m,
            analysis.capacity.every_direction,
            analysis.motors.rms_effort,
            analysis.warnings,
        )

    serial = [run(k) for k in range(8)]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(run, range(8)))
    for one, other in zip(serial, threaded, strict=True):
        for mine, theirs in zip(one[:-1], other[:-1], strict=True):
            np.testing.assert_array_equal(mine, theirs)
        assert one[-1] == other[-1]
