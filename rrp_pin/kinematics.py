"""Closed-form kinematics of the RRP arm (report eqs. 1.2-1.7), vectorised over batches.

The tip is ``P = R2 + s3 u`` with ``R2 = (0, 0, d1)`` and the arm's unit direction
``u = (cos theta2 cos theta1, cos theta2 sin theta1, sin theta2)``. The inverse uses
the branch ``theta2`` in [-pi/2, pi/2] (so that ``s3 >= 0``), with the atan2 arguments in
the correct order (the report swaps them). All arrays have a last axis of 3.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin.errors import AxisSingularityError, UnreachableError

__all__ = [
    "arm_direction",
    "check_workspace",
    "fk",
    "ik",
    "tip_jacobian",
]

Array = NDArray[np.float64]


def arm_direction(theta1: ArrayLike, theta2: ArrayLike) -> tuple[Array, Array, Array]:
    """Unit direction of the arm and its partial derivatives.

    Returns
    -------
    u, du_dtheta1, du_dtheta2
        Arrays of shape ``(..., 3)``, world axes.
    """
    c1, s1 = np.cos(theta1), np.sin(theta1)
    c2, s2 = np.cos(theta2), np.sin(theta2)
    zero = np.zeros_like(c1 * c2)
    u = np.stack([c2 * c1, c2 * s1, s2 + zero], axis=-1)
    du1 = np.stack([-c2 * s1, c2 * c1, zero], axis=-1)
    du2 = np.stack([-s2 * c1, -s2 * s1, c2 + zero], axis=-1)
    return u, du1, du2


def fk(q: ArrayLike, d1: float) -> Array:
    """Tip position [m] for ``q = (theta1, theta2, s3)`` [rad, rad, m] (eqs. 1.2-1.4)."""
    q = np.asarray(q, dtype=float)
    u, _, _ = arm_direction(q[..., 0], q[..., 1])
    p = q[..., 2, np.newaxis] * u
    p[..., 2] += d1
    return p


def ik(p: ArrayLike, d1: float) -> Array:
    """Joint values ``(theta1, theta2, s3)`` for tip points [m], branch theta2 in [-pi/2, pi/2].

    No reach check is made here: see :func:`check_workspace`.
    """
    p = np.asarray(p, dtype=float)
    x, y, h = p[..., 0], p[..., 1], p[..., 2] - d1
    r = np.hypot(x, y)
    return np.stack([np.arctan2(y, x), np.arctan2(h, r), np.hypot(r, h)], axis=-1)


def tip_jacobian(q: ArrayLike) -> Array:
    """Linear Jacobian ``dP/dq`` of the tip [m/rad, m/rad, m/m], shape ``(..., 3, 3)``.

    Columns are ``s3 du/dtheta1``, ``s3 du/dtheta2`` and ``u``: the matrix of the
    report's virtual-work section, in world axes.
    """
    q = np.asarray(q, dtype=float)
    u, du1, du2 = arm_direction(q[..., 0], q[..., 1])
    s3 = q[..., 2, np.newaxis]
    return np.stack([s3 * du1, s3 * du2, u], axis=-1)


def check_workspace(
    p: ArrayLike,
    d1: float,
    stroke: tuple[float, float],
    *,
    reach_tol_m: float = 1e-12,
    axis_tol_m: float = 1e-12,
    times_s: ArrayLike | None = None,
) -> None:
    """Raise if any tip point is out of reach or on the theta1 axis.

    Parameters
    ----------
    p
        Tip points [m], shape ``(3,)`` or ``(N, 3)``.
    d1
        Height of R2 [m].
    stroke
        ``(a2, s3_max)`` [m]: the range s3 may take.
    reach_tol_m
        How far [m] beyond the stroke a point may lie and still count as reachable.
    axis_tol_m
        Points closer than this [m] to the theta1 axis count as on it.
    times_s
        Sample times [s] of the points, used to say where a bad point lies.

    Raises
    ------
    AxisSingularityError
        For the first point on the theta1 axis.
    UnreachableError
        For the first point whose distance from R2 lies outside the stroke.
    """
    points = np.atleast_2d(np.asarray(p, dtype=float))
    times = None if times_s is None else np.atleast_1d(np.asarray(times_s, dtype=float))
    axis_distance = np.hypot(points[:, 0], points[:, 1])
    reach = np.hypot(axis_distance, points[:, 2] - d1)
    lo, hi = stroke
    on_axis = axis_distance <= axis_tol_m
    outside = (reach < lo - reach_tol_m) | (reach > hi + reach_tol_m)
    bad = np.flatnonzero(on_axis | outside)
    if bad.size == 0:
        return
    i = int(bad[0])
    where = {"time_s": float(times[i])} if times is not None else {"index": i}
    if on_axis[i]:
        raise AxisSingularityError(points[i], axis_distance[i], **where)
    raise UnreachableError(points[i], reach[i], stroke, **where)
