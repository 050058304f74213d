"""The robot models: the RRP arm from its xacro model, any robot from a URDF, their statics.

Modules: `params` (the arm's dimensions and masses), `xacro` (its URDF), `arm` (the arm in
Pinocchio), `kinematics` and `reach` (its closed-form kinematics and where it reaches);
`robot_spec`, `robot_source`, `robot_start`, `urdf_check`, `native_output` and `robot`
(any other robot: what names it, where it comes from, its start, the checks on its URDF,
Pinocchio's own output caught, the robot in Pinocchio), `visuals` (its meshes, confined),
`coordinates` (joint values as Pinocchio's configurations); `statics`, `dynamics` and
`_efforts` (holding and inertial efforts of any Pinocchio model, one call or a batch).
Nothing here knows about paths or outputs.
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
