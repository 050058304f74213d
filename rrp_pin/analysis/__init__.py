"""The analysis of a case: holding efforts, dynamics and the metrics on them.

Modules: `analyze` (a case's analysis, a trajectory's), `result` (the
[`Analysis`][rrp_pin.Analysis]), `route` (how its joints follow its motion),
`columns` (the registry of its ``reactions.csv`` columns), `describe` and `_markdown`
(the analysis in words, for the console, Jupyter and the report), `sizing` (actuator
sizing), `capacity` (force capability), `polytope` (force polytopes), `quasi_static` (the
dynamics verdict), `motor_sizing` (motors and gearboxes), `limit_warnings` (joint limits
along the motion) and `envelope` (the RRP arm's efforts over its workspace).
"""

from rrp_pin.analysis.analyze import analyze, analyze_trajectory
from rrp_pin.analysis.result import Analysis, Peak

__all__ = ["Analysis", "Peak", "analyze", "analyze_trajectory"]
