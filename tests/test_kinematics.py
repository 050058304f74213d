"""Closed-form kinematics and the workspace check."""

from __future__ import annotations

import numpy as np
import pytest
from independent import jacobian, random_configurations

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
