"""The joint motion and the inertial efforts at an analysis's samples (a mixin of it).

:class:`rrp_pin.result.Analysis` gets from :class:`SampleMotion` the joint velocities and
accelerations that move the tip along the task and the efforts ``M qdd + C qd`` that
takes; the RRP arm's rates are the exact derivatives of its closed-form inverse
kinematics, a robot's solve ``J qd = v`` and ``J qdd + Jdot qd = a``.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from rrp_pin.model import kinematics
from rrp_pin.motion.joint_rates import joint_accelerations, joint_velocities

if TYPE_CHECKING:
    from rrp_pin.motion.task import Task

__all__ = ["SampleMotion"]

Array = NDArray[np.float64]


class SampleMotion:
    """Mixin: needs ``arm``, ``task``, ``t_s``, ``q``, ``p_m``, ``total`` and ``is_rrp``."""

    arm: Any
    task: Task
    t_s: Array
    q: Array
    p_m: Array
    is_rrp: bool
    total: Array

    @functools.cached_property
    def tip_jacobians(self) -> Array:
        """Linear tip Jacobians at the samples, ``LOCAL_WORLD_ALIGNED``, ``(N, 3, n)``."""
        return self.arm.tip_jacobian(self.q).reshape(len(self.q), 3, -1)

    @functools.cached_property
    def _tip_motion(self) -> tuple[Array, Array]:
        """Tip velocity [m/s] and acceleration [m/s^2], world frame, at the samples."""
        return self.task.velocity_world(self.t_s), self.task.acceleration_world(self.t_s)

    @functools.cached_property
    def _rates(self) -> tuple[Array, Array]:
        v, a = self._tip_motion
        if self.is_rrp:  # the exact derivatives of the closed-form inverse kinematics
            return kinematics.ik_rates(self.p_m, v, a, self.arm.params.d1)[1:]
        jacobians = self.tip_jacobians
        qd = joint_velocities(self.arm, self.q, v, jacobians=jacobians)
        return qd, joint_accelerations(self.arm, self.q, qd, a, jacobians=jacobians)

    @property
    def joint_velocity(self) -> Array:
        """Joint velocities [rad/s or m/s] at the samples, ``J qd = v_tip``, ``(N, n)``.

        The RRP arm's are the exact time derivatives of its closed-form inverse
        kinematics (:func:`rrp_pin.model.kinematics.ik_rates`).
        """
        return self._rates[0]

    @property
    def joint_acceleration(self) -> Array:
        """Joint accelerations [rad/s^2 or m/s^2], ``J qdd + Jdot qd = a_tip``, ``(N, n)``.

        Where the tip's acceleration jumps, the side of ``accel_mps2``.
        """
        return self._rates[1]

    @functools.cached_property
    def inertial(self) -> Array:
        """Efforts that move the arm along the path, ``M qdd + C qd`` [N·m or N]."""
        return self.arm.inertial_torques(self.q, self.joint_velocity, self.joint_acceleration)

    @property
    def dynamic(self) -> Array:
        """What the actuators apply to move the arm with the load: total + inertial."""
        return self.total + self.inertial
