"""Closed-form kinematics of the RRP arm (report eqs. 1.2-1.7), vectorised over batches.

The tip is ``P = R2 + s3 u`` with ``R2 = (0, 0, d1)`` and the arm's unit direction
``u = (cos theta2 cos theta1, cos theta2 sin theta1, sin theta2)``. The inverse uses
the branch ``theta2`` in [-pi/2, pi/2] (so that ``s3 >= 0``), with the atan2 arguments in
the correct order (the report swaps them). All arrays have a last axis of 3.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "arm_direction",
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

    No reach check is made here: see :func:`rrp_pin.motion.workspace.check_points`.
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
