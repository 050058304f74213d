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
the package loads neither Pinocchio, matplotlib, meshcat nor SymPy, and each exported
name's module is imported when the name is first used.
"""

from typing import TYPE_CHECKING

from rrp_pin._lazy import lazy_exports

if TYPE_CHECKING:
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


_EXPORTS = {
    "Analysis": "rrp_pin.result",
    "analyze": "rrp_pin.analysis",
    "Arm": "rrp_pin.model",
    "ArmParams": "rrp_pin.model",
    "AxisSingularityError": "rrp_pin.errors",
    "build_arm": "rrp_pin.model",
    "Capacity": "rrp_pin.design.capacity",
    "Case": "rrp_pin.case",
    "ConfigError": "rrp_pin.errors",
    "Envelope": "rrp_pin.design.envelope",
    "envelope": "rrp_pin.design.envelope",
    "Equations": "rrp_pin.symbolic",
    "equations": "rrp_pin.symbolic",
    "ForcePolytope": "rrp_pin.design.polytope",
    "InvalidValueError": "rrp_pin.errors",
    "load_config": "rrp_pin.config",
    "load_robot": "rrp_pin.model",
    "make_figures": "rrp_pin.outputs",
    "make_scene": "rrp_pin.outputs",
    "MissingExtraError": "rrp_pin.errors",
    "ModelBuildError": "rrp_pin.errors",
    "ModelLimitError": "rrp_pin.errors",
    "MotorSizing": "rrp_pin.design.motor_sizing",
    "Peak": "rrp_pin.result",
    "QuasiStatic": "rrp_pin.design.quasi_static",
    "RenderError": "rrp_pin.errors",
    "report_markdown": "rrp_pin.outputs",
    "ResultCheckError": "rrp_pin.errors",
    "Robot": "rrp_pin.model",
    "RobotSpec": "rrp_pin.model",
    "RRPError": "rrp_pin.errors",
    "Scene": "rrp_pin.outputs",
    "scene_html": "rrp_pin.outputs",
    "seed_case": "rrp_pin.case",
    "Segment": "rrp_pin.motion",
    "size_actuators": "rrp_pin.design.sizing",
    "Sizing": "rrp_pin.design.sizing",
    "StraightPath": "rrp_pin.motion",
    "Task": "rrp_pin.motion",
    "TrackingError": "rrp_pin.errors",
    "TrapezoidalProfile": "rrp_pin.motion",
    "UnreachableError": "rrp_pin.errors",
    "write_artifacts": "rrp_pin.outputs",
    "Written": "rrp_pin.outputs",
}
"""Where each exported name lives; imported on first use (:func:`__getattr__`)."""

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


__getattr__ = lazy_exports(__name__, _EXPORTS, globals())


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
