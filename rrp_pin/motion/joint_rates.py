"""Joint velocities along the path: the joint motion that gives the tip its velocity.

``J(q) qd = v_tip`` with ``J`` the tip's linear Jacobian (``LOCAL_WORLD_ALIGNED``). For
the RRP arm ``J`` is square and, off the theta1 axis, invertible: ``qd`` is the exact
derivative of the closed-form inverse kinematics along the path. For a redundant robot
the least-squares (smallest) ``qd`` is the one damped least squares tracking follows.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

__all__ = ["HasJacobian", "joint_velocities"]

Array = NDArray[np.float64]


class HasJacobian(Protocol):
    """An arm or robot: its tip Jacobian at joint coordinates, ``(N, 3, n)``."""

    def tip_jacobian(self, q: Array) -> Array:
        """Tip linear Jacobians ``(N, 3, n)`` [m/rad, m/m] at configurations ``(N, n)``."""


def joint_velocities(arm: HasJacobian, q: Array, tip_velocity_mps: Array) -> Array:
    """Joint velocities [rad/s or m/s] that move the tip at ``tip_velocity_mps``.

    Parameters
    ----------
    arm
        The arm or robot.
    q
        Joint coordinates [rad or m], shape ``(N, n)``.
    tip_velocity_mps
        Tip velocity [m/s], world frame, shape ``(N, 3)``.

    Returns
    -------
    numpy.ndarray
        Shape ``(N, n)``: the least-squares solution of ``J qd = v`` at each sample.
    """
    jacobians = arm.tip_jacobian(q).reshape(len(q), 3, -1)
    return np.einsum("nik,nk->ni", np.linalg.pinv(jacobians), tip_velocity_mps)
