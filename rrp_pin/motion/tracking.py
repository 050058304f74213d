"""Joint values that put a robot's tip frame on each point of a path, sample by sample.

Damped least squares (Levenberg-Marquardt) on the tip position only (the orientation is
free), started from the previous sample's solution, with every step clipped to the joint
limits. For a redundant arm the steps are the smallest that reach the point, so the arm
moves little between samples.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from rrp_pin.errors import TrackingError

__all__ = ["Trackable", "track_points"]

Array = NDArray[np.float64]


class Trackable(Protocol):
    """What tracking needs of a robot ([`rrp_pin.Robot`][] is one).

    Attributes
    ----------
    bounds
        Lower and upper limits of each joint coordinate [rad or m].
    """

    @property
    def bounds(self) -> tuple[Array, Array]:
        """Lower and upper limits of each joint coordinate."""

    def fk(self, q: Array) -> Array:
        """Tip position [m] at joint coordinates ``q``."""

    def tip_jacobian(self, q: Array) -> Array:
        """Tip linear Jacobian ``(3, n)`` at joint coordinates ``q``."""


def track_points(
    robot: Trackable,
    points_m: Array,
    q_start: Array,
    times_s: Array,
    *,
    tol_m: float = 1e-10,
    damping_m: float = 1e-4,
    max_steps: int = 200,
) -> Array:
    """Solve the joints for each tip point in turn, each from the previous solution.

    Parameters
    ----------
    robot
        The robot; its joints are solved in joint coordinates (a continuous joint's
        angle runs on past a turn, it does not wrap).
    points_m
        Target points [m], world frame, shape ``(N, 3)``.
    q_start
        Where the first solve starts [rad or m].
    times_s
        Sample time of each point [s], for messages.
    tol_m
        A point counts as reached within this distance [m].
    damping_m
        Damping of the least-squares steps [m]: larger is steadier near singular poses.
    max_steps
        Steps allowed per point.

    Returns
    -------
    numpy.ndarray
        Joint coordinates, shape ``(N, n)``, within the robot's position limits.

    Raises
    ------
    TrackingError
        If a point is not reached within ``tol_m`` (out of reach, or past a joint limit).
    """
    lower, upper = robot.bounds
    q = np.clip(np.asarray(q_start, dtype=float), lower, upper)
    out = np.empty((len(points_m), q.size))
    eye = np.eye(3)
    for i, target in enumerate(points_m):
        for _ in range(max_steps):
            error = target - robot.fk(q)
            if np.linalg.norm(error) <= tol_m:
                break
            jac = robot.tip_jacobian(q)
            step = jac.T @ np.linalg.solve(jac @ jac.T + damping_m**2 * eye, error)
            q = np.clip(q + step, lower, upper)
        else:
            residual = target - robot.fk(q)
            if np.linalg.norm(residual) > tol_m:
                raise TrackingError(i, float(times_s[i]), target, float(np.linalg.norm(residual)))
        out[i] = q
    return out
