"""Actuator sizing against hand calculations on a one-link arm, and on the RRP arm."""

from __future__ import annotations

import numpy as np
import pytest
from independent import ONE_LINK

import rrp_pin
from rrp_pin.analysis.route import TipRoute
from rrp_pin.analysis.sizing import size_actuators
from rrp_pin.robot.robot import RobotSpec, load_robot

G = 9.81
MASS, LENGTH, LIMIT = 2.0, 0.5, 20.0  # the one-link arm: 2 kg at 0.25 m, tip at 0.5 m


@pytest.fixture
def one_link(tmp_path) -> RobotSpec:
    urdf = tmp_path / "one.urdf"
    urdf.write_text(ONE_LINK.format(effort=LIMIT))
    return RobotSpec(urdf=str(urdf), tip_frame="tip", q_start=(0.3,))


def _analysis(
    spec: RobotSpec, force=(0.0, 0.0, -10.0), moment=(0.0, 0.0, 0.0), **kwargs
) -> rrp_pin.Analysis:
    """Samples of the one-link arm at angles from -1 to 1.2 rad.

    A single link cannot follow a straight line, so the samples are set by hand; sizing
    needs only poses and efforts (the tip load's part: ``-J^T F - J_w^T M``).
    """
    robot = load_robot(spec)
    case = rrp_pin.Case(
        arm=spec,
        force_world=tuple(force),
        moment_world=tuple(moment),
        start_m=(0.5, 0.0, 0.0),
        end_m=(0.4, 0.0, 0.3),
        **kwargs,
    )
    q = np.linspace(-1.0, 1.2, 12)[:, np.newaxis]
    return rrp_pin.Analysis(
        case=case,
        arm=robot,
        route=TipRoute(case.task()),
        joint_names=robot.joint_names,
        prismatic=robot.prismatic,
        t_s=np.arange(12.0),
        q=q,
        p_m=robot.fk(q),
        gravity=robot.gravity_torques(q, case.gravity_world),
        force=robot.force_torques(q, force) + robot.moment_torques(q, moment),
    )


def test_one_link_utilisation_worst_direction_and_payload_by_hand(one_link):
    analysis = _analysis(one_link)
    sizing = size_actuators(analysis)
    angle = analysis.q[:, 0]  # positive raises the tip (axis -y)
    x_tip = LENGTH * np.cos(angle)  # lever of a vertical force at the tip
    gravity = MASS * G * 0.25 * np.cos(angle)  # holding the link's weight up
    total = gravity + 10.0 * x_tip  # and a 10 N downward push at the tip
    np.testing.assert_allclose(sizing.utilisation[:, 0], np.abs(total) / LIMIT, rtol=1e-9)
    # Worst direction of a 10 N force: perpendicular to the link, lever = the full length.
    np.testing.assert_allclose(
        sizing.worst_utilisation[:, 0], (np.abs(gravity) + 10.0 * LENGTH) / LIMIT, rtol=1e-9
    )
    # Payload: m more kg at the tip adds m g x_tip; the limit is reached at (L - total)/(g x).
    np.testing.assert_allclose(sizing.payload_kg, (LIMIT - total) / (G * x_tip), rtol=1e-9)
    assert set(sizing.payload_joint) == {0}
    np.testing.assert_allclose(sizing.margin, 1 - np.abs(total) / LIMIT, rtol=1e-9)
    sizing.check()


def test_limits_from_the_config_override_the_urdf(one_link):
    analysis = _analysis(one_link, effort_limits=(5.0,))
    sizing = size_actuators(analysis)
    assert sizing.effort_limits.tolist() == [5.0]
    with pytest.raises(
        rrp_pin.InvalidValueError,
        match=r"^\[limits\] effort = \[1.0, 2.0\]: expected 1 values, one per joint \(j\)$",
    ):
        size_actuators(_analysis(one_link, effort_limits=(1.0, 2.0)))


def test_over_the_limit_the_capacity_is_zero_and_the_margin_negative(one_link):
    sizing = size_actuators(_analysis(one_link, force=(0.0, 0.0, -100.0), effort_limits=(5.0,)))
    assert np.all(sizing.payload_kg == 0.0)
    assert np.all(sizing.margin < 0.0)


def test_a_joint_without_a_limit_is_never_the_limit(one_link, tmp_path):
    urdf = tmp_path / "free.urdf"
    urdf.write_text(ONE_LINK.format(effort=0))
    sizing = size_actuators(_analysis(RobotSpec(urdf=str(urdf), tip_frame="tip", q_start=(0.3,))))
    assert np.all(np.isnan(sizing.utilisation))  # no limit: no utilisation, not 0 %
    assert np.all(np.isnan(sizing.worst_utilisation))
    assert np.all(np.isnan(sizing.margin))
    assert set(sizing.limiting_joint) == {-1}
    assert np.all(np.isinf(sizing.payload_kg))
    assert set(sizing.payload_joint) == {-1}


def test_rrp_seed_payload_at_home_by_hand():
    sizing = size_actuators(rrp_pin.analyze())
    # At home a tip mass m loads theta2 by m g s3_max; theta2 holds 20 N·m; it starts at
    # total = m3 g s3_max/2 - Fz s3_max = 1.839375 - 1.875 N·m.
    tau0 = 3 * G * 0.0625 - 15 * 0.125
    assert sizing.payload_kg[0] == pytest.approx((20.0 - tau0) / (G * 0.125), rel=1e-12)
    assert rrp_pin.analyze().joint_names[sizing.payload_joint[0]] == "theta2"


def test_one_link_with_a_tip_moment_by_hand(one_link):
    """The moment is held like gravity: in the bias of the worst direction (issue 23)."""
    moment, force = np.array([0.0, 3.0, 0.0]), np.array([0.0, 0.0, -10.0])
    analysis = _analysis(one_link, force=force, moment=moment)
    q = analysis.q
    angle = q[:, 0]
    # The joint turns about -y: 3 N·m about +y pushes the angle down, the actuator holds +3.
    bias = MASS * G * 0.25 * np.cos(angle) + 3.0
    np.testing.assert_allclose(analysis.bias[:, 0], bias, rtol=1e-12)
    sizing = size_actuators(analysis)
    total = bias + 10.0 * LENGTH * np.cos(angle)
    np.testing.assert_allclose(sizing.utilisation[:, 0], np.abs(total) / LIMIT, rtol=1e-9)
    np.testing.assert_allclose(
        sizing.worst_utilisation[:, 0], (np.abs(bias) + 10.0 * LENGTH) / LIMIT, rtol=1e-9
    )
    np.testing.assert_allclose(
        sizing.payload_kg, (LIMIT - total) / (G * LENGTH * np.cos(angle)), rtol=1e-9
    )
    sizing.check()
