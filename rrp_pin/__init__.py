"""rrp-pin: force analysis of serial arms on Pinocchio.

The workflow: [`analyze`][rrp_pin.analyze] takes a [`Case`][rrp_pin.Case] (the seed's by
default, or a config file's, [`load_config`][rrp_pin.load_config]) and returns an
[`Analysis`][rrp_pin.Analysis] of the holding efforts, the dynamics and the metrics on
them (sizing, force capability, motors) sample by sample along the motion: a line, a
joint move or a trajectory file's rows; [`analyze_trajectory`][rrp_pin.analyze_trajectory]
takes a trajectory as arrays. ``Analysis.to_dataframe()`` gives its table. Then
[`make_figures`][rrp_pin.make_figures]
plots it, [`make_scene`][rrp_pin.make_scene] draws it in 3D (meshcat),
[`report_markdown`][rrp_pin.report_markdown] writes it up, and
[`write_artifacts`][rrp_pin.write_artifacts] writes every output file. Every arm is a
[`Robot`][rrp_pin.Robot]: [`load_robot`][rrp_pin.load_robot] loads one a
[`RobotSpec`][rrp_pin.RobotSpec] names; [`build_arm`][rrp_pin.build_arm] makes the RRP arm
from its xacro model, with its closed forms plugged in; [`envelope`][rrp_pin.envelope]
maps the RRP arm's efforts over its workspace; [`equations`][rrp_pin.equations] derives a
robot's holding efforts symbolically (SymPy) from its URDF.

The package runs in stages, one subpackage each, and imports run one way, from the later
stage to the earlier: `rrp_pin.motion` (how the tip or the joints move) <- `rrp_pin.robot` (any URDF
robot, its efforts, the closed-form interface) <- `rrp_pin.symbolic` (its equations) <-
`rrp_pin.rrp` (the RRP arm and its closed forms) <- `rrp_pin.config` (the case) <-
`rrp_pin.analysis` (analyze, the Analysis and its metrics) <- `rrp_pin.outputs` <- the
command line (`cli`). [`errors`][rrp_pin.errors] and `_validate` serve them all.
Importing the package imports its modules and NumPy; Pinocchio, xacro, matplotlib,
meshcat, SymPy, SciPy and pandas are imported by the functions that need them.
"""

from rrp_pin.analysis.analyze import analyze, analyze_trajectory
from rrp_pin.analysis.capacity import Capacity
from rrp_pin.analysis.envelope import Envelope, envelope
from rrp_pin.analysis.motor_sizing import MotorSizing
from rrp_pin.analysis.polytope import ForcePolytope
from rrp_pin.analysis.quasi_static import QuasiStatic
from rrp_pin.analysis.result import Analysis, Peak
from rrp_pin.analysis.sizing import Sizing, size_actuators
from rrp_pin.config.case import Case, seed_case
from rrp_pin.config.parse import load_config
from rrp_pin.errors import (
    AxisSingularityError,
    ConfigError,
    InvalidValueError,
    MissingExtraError,
    ModelBuildError,
    ModelLimitError,
    RenderError,
    ResultCheckError,
    RRPError,
    TrackingError,
    UnreachableError,
)
from rrp_pin.motion import (
    JointMove,
    Segment,
    StraightPath,
    Task,
    Trajectory,
    TrapezoidalProfile,
)
from rrp_pin.outputs import (
    Scene,
    Written,
    make_figures,
    make_scene,
    report_markdown,
    scene_html,
    write_artifacts,
)
from rrp_pin.robot import Robot, RobotSpec, load_robot
from rrp_pin.rrp import Arm, ArmParams, build_arm
from rrp_pin.symbolic import Equations, equations

__all__ = [
    "Analysis",
    "Arm",
    "ArmParams",
    "AxisSingularityError",
    "Capacity",
    "Case",
    "ConfigError",
    "Envelope",
    "Equations",
    "ForcePolytope",
    "InvalidValueError",
    "JointMove",
    "MissingExtraError",
    "ModelBuildError",
    "ModelLimitError",
    "MotorSizing",
    "Peak",
    "QuasiStatic",
    "RRPError",
    "RenderError",
    "ResultCheckError",
    "Robot",
    "RobotSpec",
    "Scene",
    "Segment",
    "Sizing",
    "StraightPath",
    "Task",
    "TrackingError",
    "Trajectory",
    "TrapezoidalProfile",
    "UnreachableError",
    "Written",
    "analyze",
    "analyze_trajectory",
    "build_arm",
    "envelope",
    "equations",
    "load_config",
    "load_robot",
    "make_figures",
    "make_scene",
    "report_markdown",
    "scene_html",
    "seed_case",
    "size_actuators",
    "write_artifacts",
]

__version__ = "0.1.0"
