"""Meshes are looked up before Pinocchio loads them; a missing one only costs its drawing."""

from __future__ import annotations

from pathlib import Path

from independent import ONE_LINK

from rrp_pin.model.robot import RobotSpec, load_robot
from rrp_pin.model.visuals import find_mesh

CUBE_STL = """solid cube
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 0.1 0 0
vertex 0 0.1 0
endloop
endfacet
endsolid cube
"""


def _with_mesh(filename: str) -> str:
    visual = f'<visual><geometry><mesh filename="{filename}"/></geometry></visual></link>'
    return ONE_LINK.format(effort=10).replace("</inertial></link>", "</inertial>" + visual, 1)


def _ros_layout(root: Path) -> Path:
    """my_robot/urdf/arm.urdf and my_robot/meshes/part.stl, as a ROS package has them."""
    (root / "my_robot" / "urdf").mkdir(parents=True)
    (root / "my_robot" / "meshes").mkdir()
    (root / "my_robot" / "meshes" / "part.stl").write_text(CUBE_STL)
    urdf = root / "my_robot" / "urdf" / "arm.urdf"
    urdf.write_text(_with_mesh("package://my_robot/meshes/part.stl"))
    return urdf


def test_a_package_mesh_is_found_in_the_usual_ros_layout(tmp_path):
    urdf = _ros_layout(tmp_path)
    robot = load_robot(RobotSpec(urdf=str(urdf), tip_frame="tip"))
    assert find_mesh("package://my_robot/meshes/part.stl", urdf, robot.package_dirs) == (
        tmp_path / "my_robot" / "meshes" / "part.stl"
    )
    visuals, notes = robot.visuals()
    assert notes == ()
    assert [g.name for g in visuals.geometryObjects] == ["arm_0"]


def test_a_missing_mesh_is_left_out_with_a_note(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(_with_mesh("package://elsewhere/meshes/part.stl"))
    robot = load_robot(RobotSpec(urdf=str(urdf), tip_frame="tip"))
    visuals, notes = robot.visuals()
    assert len(visuals.geometryObjects) == 0
    assert notes == (
        "mesh package://elsewhere/meshes/part.stl of link arm not found; the link is drawn "
        "without it (set [robot] package_dirs to the folder holding its package)",
    )


def test_package_dirs_point_to_a_package_elsewhere(tmp_path):
    _ros_layout(tmp_path / "ws")
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(_with_mesh("package://my_robot/meshes/part.stl"))
    spec = RobotSpec(urdf=str(urdf), tip_frame="tip", package_dirs=(str(tmp_path / "ws"),))
    assert load_robot(spec).visuals()[1] == ()
