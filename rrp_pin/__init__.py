"""rrp-pin: quasi-static force analysis of serial arms on Pinocchio.

The workflow: :func:`build_arm` makes the RRP arm from its xacro model, a :class:`Case`
(or :func:`load_config`) says what to analyse, :func:`analyze` returns an
:class:`Analysis` of holding efforts sample by sample along the path.
"""

from rrp_pin.analysis import Analysis, Peak, analyze
from rrp_pin.arm import Arm, build_arm
from rrp_pin.case import Case, seed_case
from rrp_pin.config import load_config
from rrp_pin.errors import (
    AxisSingularityError,
    ConfigError,
    InvalidValueError,
    ModelBuildError,
    ResultCheckError,
    RRPError,
    UnreachableError,
)
from rrp_pin.model import ArmParams
from rrp_pin.path import StraightPath
from rrp_pin.profile import TrapezoidalProfile

__all__ = [
    "Analysis",
    "Arm",
    "ArmParams",
    "AxisSingularityError",
    "Case",
    "ConfigError",
    "InvalidValueError",
    "ModelBuildError",
    "Peak",
    "RRPError",
    "ResultCheckError",
    "StraightPath",
    "TrapezoidalProfile",
    "UnreachableError",
    "analyze",
    "build_arm",
    "load_config",
    "seed_case",
]

__version__ = "0.1.0"
