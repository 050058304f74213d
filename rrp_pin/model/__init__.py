"""The robot models: the RRP arm from its xacro model, any robot from a URDF, their statics.

Modules: :mod:`~rrp_pin.model.params` (the arm's dimensions and masses),
:mod:`~rrp_pin.model.xacro` (its URDF), :mod:`~rrp_pin.model.arm` (the arm in Pinocchio),
:mod:`~rrp_pin.model.robot` and :mod:`~rrp_pin.model.robot_source` (other robots and where
they come from), :mod:`~rrp_pin.model.kinematics`, :mod:`~rrp_pin.model.reach` and
:mod:`~rrp_pin.model.closed_form` (the report's equations), :mod:`~rrp_pin.model.statics`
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
