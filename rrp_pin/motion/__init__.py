"""How the tip moves: straight paths, their profiles, tasks of several moves, the joints.

Modules: :mod:`~rrp_pin.motion.path`, :mod:`~rrp_pin.motion.profile`,
:mod:`~rrp_pin.motion.sampling` (sample times), :mod:`~rrp_pin.motion.task` (segments
through via points),
:mod:`~rrp_pin.motion.workspace` (the RRP arm's reach along a whole segment),
:mod:`~rrp_pin.motion.axis_warning` (how near the theta1 axis a move comes) and
:mod:`~rrp_pin.motion.tracking` (a robot's joints, sample by sample). Uses
:mod:`rrp_pin.model`; knows nothing of loads or outputs.
"""

from rrp_pin.motion.axis_warning import AxisApproach, axis_approach
from rrp_pin.motion.path import StraightPath
from rrp_pin.motion.profile import TrapezoidalProfile
from rrp_pin.motion.task import Segment, Task
from rrp_pin.motion.tracking import track_points

__all__ = [
    "AxisApproach",
    "Segment",
    "StraightPath",
    "Task",
    "TrapezoidalProfile",
    "axis_approach",
    "track_points",
]
