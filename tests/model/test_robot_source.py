"""example-robot-data's robots, found in its installed files."""

from __future__ import annotations

import pytest

import rrp_pin
from rrp_pin.model.robot_source import known_robots, resolve_example_robot


def test_the_robots_of_the_issue_are_there_with_their_meshes():
    robots = known_robots()
    assert robots["ur5"] == robots["ur5_robot"]
    assert robots["ur5"].name == "ur5_robot.urdf"
    assert robots["panda"].name == "panda.urdf"
    path, package_dirs = resolve_example_robot("panda")
    text = path.read_text()
    mesh = text.split('filename="package://', 1)[1].split('"', 1)[0]
    assert (package_dirs[0] / mesh).is_file()


def test_an_unknown_name_suggests_the_closest():
    with pytest.raises(
        rrp_pin.InvalidValueError,
        match=r"^\[robot\] example_robot_data = 'pandas': expected one of the \d+ robots of "
        r"example-robot-data \(did you mean 'panda'",
    ):
        resolve_example_robot("pandas")
