"""Fixtures of the symbolic tests: the UR5 derived once a test process."""

from __future__ import annotations

import pytest

import rrp_pin


@pytest.fixture(scope="session")
def ur5() -> rrp_pin.Robot:
    """example-robot-data's UR5 (six revolute joints, angles written 1.57079632679)."""
    return rrp_pin.load_robot(rrp_pin.RobotSpec(example_robot_data="ur5"))


@pytest.fixture(scope="session")
def ur5_equations(ur5: rrp_pin.Robot) -> rrp_pin.Equations:
    """The UR5's equations as derived (simplifying takes seconds), angles snapped."""
    return rrp_pin.equations(ur5, simplify=False)
