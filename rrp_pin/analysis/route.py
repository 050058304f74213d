"""How the joints follow a motion: after the tip along a line, or as the motion gives them.

An [`Analysis`][rrp_pin.Analysis] asks its route for what depends on the kind of motion:

- [`TipRoute`][rrp_pin.analysis.route.TipRoute], a line's [`Task`][rrp_pin.Task]: the tip's
  velocity and acceleration are the task's, the joints' rates solve ``J qd = v`` and
  ``J qdd + Jdot qd = a`` (the robot's closed form), the profile columns are the task's;
- [`JointRoute`][rrp_pin.analysis.route.JointRoute], a joint move or a trajectory: the
  joints' rates are the motion's, the tip's velocity ``v = J qd`` and acceleration
  ``a = J qdd + Jdot qd`` follow from them (``LOCAL_WORLD_ALIGNED``, the tip point's), the
  speed is ``|v|``, the acceleration along the path ``d|v|/dt = v·a / |v|`` (at rest:
  ``|a|``, positive when the tip starts off, negative when it comes to rest), the distance
  the trapezoid rule's integral of the speed over the samples.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from rrp_pin.analysis.limit_warnings import SPEED_FIX, position_warnings
from rrp_pin.motion.motion import JointMotion, Motion
from rrp_pin.motion.task import Task

if TYPE_CHECKING:
    from rrp_pin.analysis.result import Analysis

__all__ = ["JointRoute", "Route", "TipRoute"]

Array = NDArray[np.float64]


class Route(Protocol):
    """What an analysis asks of the way its joints follow its motion."""

    motion: Motion
    speed_fix: str
    """What a warning of a joint over its velocity limit says to change."""

    def method(self, analysis: Analysis) -> str:
        """How the joints were found, in words, for the report's title."""

    def rates(self, analysis: Analysis) -> tuple[Array, Array]:
        """Joint velocities [rad/s or m/s] and accelerations at the samples, ``(N, n)``."""

    def tip_motion(self, analysis: Analysis) -> tuple[Array, Array]:
        """Tip velocity [m/s] and acceleration [m/s^2], world axes, at the samples."""

    def profile(self, analysis: Analysis) -> tuple[Array, Array, Array]:
        """Distance along the path [m], speed [m/s] and acceleration along it [m/s^2]."""

    def path_error(self, analysis: Analysis) -> tuple[str, float]:
        """What the samples are checked against, and their largest distance from it."""

    def speed_warned(self, analysis: Analysis) -> tuple[str, ...]:
        """Joints whose speed the path's own warnings already cover."""

    def limit_warnings(self, analysis: Analysis) -> tuple[str, ...]:
        """Warnings about joints the motion itself takes past their URDF position limits."""


@dataclass(frozen=True)
class TipRoute:
    """The joints follow the tip along a line's task, solved by the robot's closed form."""

    motion: Task
    speed_fix: str = SPEED_FIX

    def method(self, analysis: Analysis) -> str:
        """The closed form's (damped least squares, or the RRP arm's inverse kinematics)."""
        return analysis.arm.closed_form.method

    def rates(self, analysis: Analysis) -> tuple[Array, Array]:
        """``J qd = v`` and ``J qdd + Jdot qd = a``, the closed form's way."""
        v, a = analysis.tip_motion
        return analysis.arm.closed_form.rates(
            analysis.arm,
            analysis.q,
            analysis.p_m,
            v,
            a,
            analysis.tip_jacobians,
            hold_orientation=analysis.orientation_held,
        )

    def tip_motion(self, analysis: Analysis) -> tuple[Array, Array]:
        """The task's velocity and acceleration at the samples."""
        t = analysis.t_s
        return self.motion.velocity_world(t), self.motion.acceleration_world(t)

    def profile(self, analysis: Analysis) -> tuple[Array, Array, Array]:
        """The task's distance, speed and acceleration along the current segment."""
        t = analysis.t_s
        return self.motion.distance(t), self.motion.velocity(t), self.motion.acceleration(t)

    def path_error(self, analysis: Analysis) -> tuple[str, float]:
        """The tip points against the task's points at their times."""
        error = float(np.max(np.abs(self.motion.point(analysis.t_s) - analysis.p_m)))
        return "tip points against the path", error

    def speed_warned(self, analysis: Analysis) -> tuple[str, ...]:
        """The closed form's own (the RRP arm's theta1 warning)."""
        return analysis.arm.closed_form.speed_warned

    def limit_warnings(self, analysis: Analysis) -> tuple[str, ...]:
        """None: along a line the joints stay within them.

        The tracker clips every step to them; the RRP arm refuses a point out of reach.
        """
        return ()


@dataclass(frozen=True)
class JointRoute:
    """The joints follow a joint move or a trajectory; the tip follows them."""

    motion: JointMotion
    speed_fix: str = "lower qd_max and qdd_max ([profile]), or check the limit"

    def method(self, analysis: Analysis) -> str:
        """The motion's own joints."""
        return "joints as the motion gives them"

    def rates(self, analysis: Analysis) -> tuple[Array, Array]:
        """The motion's velocities and accelerations at the samples."""
        t = analysis.t_s
        return self.motion.velocities(t), self.motion.accelerations(t)

    def tip_motion(self, analysis: Analysis) -> tuple[Array, Array]:
        """``v = J qd`` and ``a = J qdd + Jdot qd`` of the tip point."""
        qd, qdd = analysis.joint_velocity, analysis.joint_acceleration
        jacobians = analysis.tip_jacobians
        v = np.einsum("kij,kj->ki", jacobians, qd)
        drift = analysis.arm.tip_drift(analysis.q, qd).reshape(v.shape)
        return v, np.einsum("kij,kj->ki", jacobians, qdd) + drift

    def profile(self, analysis: Analysis) -> tuple[Array, Array, Array]:
        """``|v|``, ``d|v|/dt`` and the trapezoid rule's distance (see the module)."""
        v, a = analysis.tip_motion
        speed = np.linalg.norm(v, axis=1)
        along = np.linalg.norm(a, axis=1)
        moving = speed > 0.0
        starting = np.append(speed[1:] > 0.0, False)  # at rest: off, or coming to rest
        tangent = np.einsum("ki,ki->k", v, a) / np.where(moving, speed, 1.0)
        accel = np.where(moving, tangent, np.where(starting, along, -along))
        steps = 0.5 * (speed[1:] + speed[:-1]) * np.diff(analysis.t_s)
        return np.concatenate([[0.0], np.cumsum(steps)]), speed, accel

    def path_error(self, analysis: Analysis) -> tuple[str, float]:
        """The samples' joints against the motion's at their times [rad or m]."""
        error = float(np.max(np.abs(self.motion.positions(analysis.t_s) - analysis.q)))
        return "joints against the motion", error

    def speed_warned(self, analysis: Analysis) -> tuple[str, ...]:
        """None: the velocity limits' warnings cover every joint."""
        return ()

    def limit_warnings(self, analysis: Analysis) -> tuple[str, ...]:
        """One per joint the motion takes outside its URDF limits, at the samples."""
        arm = analysis.arm
        return position_warnings(
            analysis.joint_names, analysis.prismatic, analysis.t_s, analysis.q, arm.bounds
        )
