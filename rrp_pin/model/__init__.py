"""The robot models: the RRP arm from its xacro model, any robot from a URDF, their statics.

Modules: `params` (the arm's dimensions and masses),
`xacro` (its URDF), `arm` (the arm in Pinocchio),
`robot` and `robot_source` (other robots and where
they come from), `kinematics`, `reach` and
`closed_form` (the report's equations), `statics`
(holding efforts of any Pinocchio model). Nothing here knows about paths or outputs.
"""

from rrp_pin.model.arm import Arm, build_arm
from rrp_pin.model.params import ArmParams
from rrp_pin.model.robot import Robot, RobotSpec, load_robot
from rrp_pin.model.xacro import render_urdf, xacro_file

__all__ = [
    "Arm",
    "ArmParams",
    "Robot",
    "RobotSpec",
    "build_arm",
    "load_robot",
    "render_urdf",
    "xacro_file",
]
