"""rrp-pin: quasi-static force analysis of serial arms on Pinocchio.

The workflow: :func:`analyze` takes a :class:`Case` (the seed's by default, or a config
file's, :func:`load_config`) and returns an :class:`Analysis` of holding efforts sample by
sample along the path, with the actuator sizing; ``Analysis.to_dataframe()`` gives its
table. Then :func:`make_figures` plots it, :func:`make_scene` draws it in 3D (meshcat),
:func:`report_markdown` writes it up, and :func:`write_artifacts` writes every output
file. :func:`build_arm` makes the RRP arm from its xacro model; other robots come in
through a :class:`RobotSpec` as the case's arm (:func:`load_robot`); :func:`envelope` maps
the RRP arm's efforts over its whole workspace; :func:`equations` derives an arm's holding
efforts symbolically (SymPy) from its URDF.

The package runs in stages, and imports run one way, from the later stage to the earlier:
:mod:`rrp_pin.model` (robots and their statics) <- :mod:`rrp_pin.symbolic` (their
equations) <- :mod:`rrp_pin.motion` (path, profile,
joints along it) <- :mod:`rrp_pin.design` (sizing, envelope) <- the case, its config and
the analysis (:mod:`~rrp_pin.case`, :mod:`~rrp_pin.config`, :mod:`~rrp_pin.analysis`,
:mod:`~rrp_pin.result`, :mod:`~rrp_pin.describe`) <- :mod:`rrp_pin.outputs` <- the
command line (:mod:`~rrp_pin.cli`). :mod:`~rrp_pin.errors` serves them all. Importing
the package imports its modules and NumPy; Pinocchio, xacro, matplotlib, meshcat, SymPy,
SciPy and pandas are imported by the functions that need them.
"""

from rrp_pin.analysis import analyze
from rrp_pin.case import Case, seed_case
from rrp_pin.config import load_config
from rrp_pin.design.capacity import Capacity
from rrp_pin.design.envelope import Envelope, envelope
from rrp_pin.design.motor_sizing import MotorSizing
from rrp_pin.design.polytope import ForcePolytope
from rrp_pin.design.quasi_static import QuasiStatic
from rrp_pin.design.sizing import Sizing, size_actuators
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
from rrp_pin.model import Arm, ArmParams, Robot, RobotSpec, build_arm, load_robot
from rrp_pin.motion import Segment, StraightPath, Task, TrapezoidalProfile
from rrp_pin.outputs import (
    Scene,
    Written,
    make_figures,
    make_scene,
    report_markdown,
    scene_html,
    write_artifacts,
)
from rrp_pin.result import Analysis, Peak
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
    "TrapezoidalProfile",
    "UnreachableError",
    "Written",
    "analyze",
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
