"""How the tip or the joints move: lines and their profiles, joint moves, trajectories.

Modules: `motion` (what every kind of motion gives the analysis), `path` (a straight
move), `profile` (its time-optimal trapezoid), `sampling` (sample times), `timeline`
(segments on their profiles one after another), `task` (straight tip segments through via
points: a line), `tracking` (any robot's joints, sample by sample, by damped least
squares, on the tip point or the tool's pose), `joint_rates` (their velocities and
accelerations from the tip's), `joint_move` (straight segments in joint space, every joint
on one profile) and `trajectory` (recorded or planned joint samples, rates by splines).
The first stage:
it knows nothing of robots' models, loads or outputs (a robot is what
`tracking.Trackable` asks of one).
"""

from rrp_pin.motion.joint_move import JointMove
from rrp_pin.motion.path import StraightPath
from rrp_pin.motion.profile import TrapezoidalProfile
from rrp_pin.motion.task import Segment, Task
from rrp_pin.motion.tracking import track_points
from rrp_pin.motion.trajectory import Trajectory

__all__ = [
    "JointMove",
    "Segment",
    "StraightPath",
    "Task",
    "Trajectory",
    "TrapezoidalProfile",
    "track_points",
]
