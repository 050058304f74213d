"""How the tip moves: the straight path, its time-optimal profile, and the joints along it.

Modules: :mod:`~rrp_pin.motion.path`, :mod:`~rrp_pin.motion.profile`,
:mod:`~rrp_pin.motion.workspace` (the RRP arm's reach along a whole segment),
:mod:`~rrp_pin.motion.axis_warning` (how near the theta1 axis a move comes) and
:mod:`~rrp_pin.motion.tracking` (a robot's joints, sample by sample). Uses
:mod:`rrp_pin.model`; knows nothing of loads or outputs.
"""

from rrp_pin.motion.axis_warning import AxisApproach, axis_approach
from rrp_pin.motion.path import StraightPath
from rrp_pin.motion.profile import TrapezoidalProfile
from rrp_pin.motion.tracking import track_points

__all__ = ["AxisApproach", "StraightPath", "TrapezoidalProfile", "axis_approach", "track_points"]
