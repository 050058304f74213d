"""Joint velocities and accelerations along the path: the joint motion of the tip's.

``J(q) qd = v_tip`` and ``J(q) qdd + Jdot(q, qd) qd = a_tip``, with ``J`` the tip's linear
Jacobian (``LOCAL_WORLD_ALIGNED``). For the RRP arm ``J`` is square and, off the theta1
axis, invertible: ``qd`` and ``qdd`` are the exact time derivatives of the closed-form
inverse kinematics along the path. For a redundant robot the least-squares (smallest)
solutions are the ones damped least squares tracking follows.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

__all__ = ["HasJacobian", "joint_accelerations", "joint_velocities"]

Array = NDArray[np.float64]


class HasJacobian(Protocol):
    """An arm or robot: its tip Jacobian and drift at joint coordinates."""

    def tip_jacobian(self, q: Array) -> Array:
        """Tip linear Jacobians ``(N, 3, n)`` [m/rad, m/m] at configurations ``(N, n)``."""

    def tip_drift(self, q: Array, qd: Array) -> Array:
        """``Jdot qd`` [m/s^2], ``(N, 3)``."""


def joint_velocities(
    arm: HasJacobian, q: Array, tip_velocity_mps: Array, *, jacobians: Array | None = None
) -> Array:
    """Joint velocities [rad/s or m/s] that move the tip at ``tip_velocity_mps``.

    Parameters
    ----------
    arm
        The arm or robot.
    q
        Joint coordinates [rad or m], shape ``(N, n)``.
    tip_velocity_mps
        Tip velocity [m/s], world frame, shape ``(N, 3)``.
    jacobians
        ``arm``'s tip Jacobians at ``q``, ``(N, 3, n)``, when already at hand.

    Returns
    -------
    numpy.ndarray
        Shape ``(N, n)``: the least-squares solution of ``J qd = v`` at each sample.
    """
    if jacobians is None:
        jacobians = arm.tip_jacobian(q).reshape(len(q), 3, -1)
    return np.einsum("nik,nk->ni", np.linalg.pinv(jacobians), tip_velocity_mps)


def joint_accelerations(
    arm: HasJacobian,
    q: Array,
    qd: Array,
    tip_acceleration_mps2: Array,
    *,
    jacobians: Array | None = None,
) -> Array:
    """Joint accelerations [rad/s^2 or m/s^2] that give the tip ``tip_acceleration_mps2``.

    Parameters
    ----------
    arm
        The arm or robot.
    q, qd
        Joint coordinates and velocities, shape ``(N, n)``.
    tip_acceleration_mps2
        Tip acceleration [m/s^2], world frame, shape ``(N, 3)``.
    jacobians
        As for `joint_velocities`.

    Returns
    -------
    numpy.ndarray
        Shape ``(N, n)``: the least-squares solution of ``J qdd = a - Jdot qd``.
    """
    if jacobians is None:
        jacobians = arm.tip_jacobian(q).reshape(len(q), 3, -1)
    rest = tip_acceleration_mps2 - arm.tip_drift(q, qd).reshape(len(q), 3)
    return np.einsum("nik,nk->ni", np.linalg.pinv(jacobians), rest)
