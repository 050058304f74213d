"""Closed-form kinematics and the workspace check."""

from __future__ import annotations

import numpy as np
import pytest
from independent import jacobian, random_configurations

import rrp_pin
from rrp_pin import kinematics


def test_fk_is_the_report_equations(rng):
    for th1, th2, s3 in random_configurations(rng, 20, (0.0, 0.125)):
        expected = [
            s3 * np.cos(th2) * np.cos(th1),  # eq. 1.2
            s3 * np.cos(th2) * np.sin(th1),  # eq. 1.3
            0.125 + s3 * np.sin(th2),  # eq. 1.4
        ]
        np.testing.assert_allclose(kinematics.fk([th1, th2, s3], 0.125), expected, atol=1e-15)


def test_ik_round_trip_on_the_branch(rng):
    qs = random_configurations(rng, 500, (0.0, 0.3))
    np.testing.assert_allclose(kinematics.ik(kinematics.fk(qs, 0.2), 0.2), qs, atol=1e-12)


def test_ik_uses_atan2_in_the_right_order():
    # A point in the second quadrant below R2: theta1 in (pi/2, pi), theta2 < 0.
    theta1, theta2, s3 = kinematics.ik([-0.05, 0.05, 0.1], 0.125)
    assert theta1 == pytest.approx(3 * np.pi / 4)
    assert theta2 == pytest.approx(np.arctan2(-0.025, np.hypot(0.05, 0.05)))
    assert s3 == pytest.approx(np.sqrt(0.05**2 * 2 + 0.025**2))


def test_tip_jacobian_is_the_derivative_of_fk(rng):
    for q in random_configurations(rng, 20, (0.0, 0.125)):
        expected = jacobian(lambda x: kinematics.fk(x, 0.125), q)
        np.testing.assert_allclose(kinematics.tip_jacobian(q), expected, atol=1e-9)


def test_check_workspace_accepts_the_stroke_ends():
    kinematics.check_workspace([[0.125, 0, 0.125], [0.0, 0.04, 0.125]], 0.125, (0.04, 0.125))


def test_check_workspace_names_the_first_bad_point_and_its_time():
    points = [[0.1, 0.0, 0.125], [0.01, 0.0, 0.125], [0.0, 0.0, 0.3]]
    with pytest.raises(rrp_pin.UnreachableError) as info:
        kinematics.check_workspace(points, 0.125, (0.02, 0.125), times_s=[0.0, 0.5, 1.0])
    assert str(info.value) == (
        "point (10, 0, 125) mm at t = 0.5 s is out of reach: it needs s3 = 10 mm but the "
        "stroke is [20, 125] mm; move the point or change a2/s3_max"
    )
    assert info.value.stroke_m == (0.02, 0.125)
    assert info.value.time_s == 0.5


def test_check_workspace_rejects_the_theta1_axis():
    with pytest.raises(
        rrp_pin.AxisSingularityError,
        match=r"point \(0, 0, 200\) mm at index 0 is on the theta1 axis",
    ):
        kinematics.check_workspace([0.0, 0.0, 0.2], 0.125, (0.0, 0.125))


def test_reach_tolerance_is_a_keyword():
    beyond = [0.125 + 1e-7, 0.0, 0.125]
    with pytest.raises(rrp_pin.UnreachableError):
        kinematics.check_workspace(beyond, 0.125, (0.0, 0.125))
    kinematics.check_workspace(beyond, 0.125, (0.0, 0.125), reach_tol_m=1e-6)
