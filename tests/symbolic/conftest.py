"""Fixtures of the symbolic tests: each derivation made once a test process."""

from __future__ import annotations

import pytest

import rrp_pin


@pytest.fixture(scope="session")
def rrp_equations(seed_arm: rrp_pin.Arm) -> rrp_pin.Equations:
    """The RRP arm's equations with the moment part, simplified."""
    return rrp_pin.equations(seed_arm, moment=True)


@pytest.fixture(scope="session")
def ur5() -> rrp_pin.Robot:
    """example-robot-data's UR5 (six revolute joints, angles written 1.57079632679)."""
    return rrp_pin.load_robot(rrp_pin.RobotSpec(example_robot_data="ur5"))


@pytest.fixture(scope="session")
def ur5_equations(ur5: rrp_pin.Robot) -> rrp_pin.Equations:
    """The UR5's equations, simplified, angles snapped (the default)."""
    return rrp_pin.equations(ur5, budget_s=60.0)
