"""Warnings about the URDF's limits: joints driven faster, further or harder than allowed.

One line per joint over a limit: its peak speed against its velocity limit, its values
outside its position limits, or its peak utilisation (|total| / effort limit) and when.
The efforts stay right either way; the line says what to change.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

__all__ = ["effort_warnings", "position_warnings", "self_holding_warnings", "velocity_warnings"]

SPEED_FIX = "lower v_max and a_max, or check the limit"
"""What a line's velocity warning says to change."""

Array = NDArray[np.float64]


def velocity_warnings(
    joint_names: Sequence[str],
    prismatic: Sequence[bool],
    t_s: Array,
    joint_velocity: Array,
    velocity_limits: Array,
    *,
    skip: Sequence[str] = (),
    fix: str = SPEED_FIX,
) -> tuple[str, ...]:
    """One line per joint whose peak |speed| exceeds its (finite, positive) velocity limit.

    Parameters
    ----------
    joint_names, prismatic
        The joints and their kinds.
    t_s
        Sample times [s].
    joint_velocity
        Joint velocities [rad/s or m/s] at the samples, shape ``(N, n)``.
    velocity_limits
        The URDF's velocity limit of each joint [rad/s or m/s].
    skip
        Joints another warning covers (the RRP arm's theta1, see
        `rrp_pin.rrp.axis_warning`).
    fix
        What to change, in words (a line's, a joint move's or a trajectory's).
    """
    out = []
    for j, name in enumerate(joint_names):
        limit = float(velocity_limits[j])
        if name in skip or not np.isfinite(limit) or limit <= 0:
            continue
        i = int(np.argmax(np.abs(joint_velocity[:, j])))
        peak = abs(float(joint_velocity[i, j]))
        if peak > limit:
            unit = "m/s" if prismatic[j] else "rad/s"
            out.append(
                f"joint {name} moves at up to {peak:.3g} {unit} (at t = {t_s[i]:.4g} s), over "
                f"its URDF velocity limit of {limit:.3g} {unit}; {fix}"
            )
    return tuple(out)


def position_warnings(
    joint_names: Sequence[str],
    prismatic: Sequence[bool],
    t_s: Array,
    q: Array,
    bounds: tuple[Array, Array],
) -> tuple[str, ...]:
    """One line per joint whose values leave its URDF position limits (a joint motion's).

    Parameters
    ----------
    joint_names, prismatic
        The joints and their kinds.
    t_s
        Sample times [s].
    q
        Joint values [rad or m] at the samples, ``(N, n)``.
    bounds
        Lower and upper limit of each joint [rad or m] (infinite: none).
    """
    out = []
    lower, upper = bounds
    for j, name in enumerate(joint_names):
        below, above = lower[j] - q[:, j], q[:, j] - upper[j]
        beyond = np.maximum(below, above)
        i = int(np.argmax(beyond))
        if beyond[i] > 0:
            unit = "m" if prismatic[j] else "rad"
            out.append(
                f"joint {name} reaches {q[i, j]:.6g} {unit} (at t = {t_s[i]:.4g} s), outside "
                f"its URDF limits [{lower[j]:.6g}, {upper[j]:.6g}] {unit}; the efforts are "
                "those of the motion as given: check the motion or the limits"
            )
    return tuple(out)


def effort_warnings(joint_names: Sequence[str], t_s: Array, utilisation: Array) -> tuple[str, ...]:
    """One line per joint whose peak utilisation exceeds 1 (joints without a limit: none).

    Parameters
    ----------
    joint_names
        The joints.
    t_s
        Sample times [s].
    utilisation
        ``|total| / effort limit`` per sample and joint (NaN without a limit).
    """
    out = []
    for j, name in enumerate(joint_names):
        column = utilisation[:, j]
        if np.all(np.isnan(column)):
            continue
        i = int(np.nanargmax(column))
        if column[i] > 1.0:
            out.append(
                f"joint {name} needs {100 * column[i]:.0f} % of its effort limit (at t = "
                f"{t_s[i]:.4g} s): it cannot hold this load; lighten the load or choose a "
                "stronger actuator"
            )
    return tuple(out)


def self_holding_warnings(
    joint_names: Sequence[str],
    t_s: Array,
    bias: Array,
    effort_limits: Array,
    *,
    held: str = "gravity",
) -> tuple[str, ...]:
    """One line per joint that the bias alone (gravity, the tip moment) loads past its limit.

    The arm cannot hold itself there: no tip force can be held, the capability is 0.

    Parameters
    ----------
    joint_names
        The joints.
    t_s
        Sample times [s].
    bias
        Holding efforts before any tip force [N·m or N], ``(N, n)``: against gravity and
        the tip moment.
    effort_limits
        Effort limit of each joint (``inf``: none).
    held
        What the bias holds, in words (``"gravity"``, ``"gravity and the tip moment"``).
    """
    out = []
    for j, name in enumerate(joint_names):
        limit = float(effort_limits[j])
        over = np.abs(bias[:, j]) > limit
        if np.isfinite(limit) and np.any(over):
            i = int(np.argmax(np.abs(bias[:, j])))
            out.append(
                f"joint {name} cannot hold the arm itself: {held} alone "
                f"{'need' if ' and ' in held else 'needs'} "
                f"{100 * abs(bias[i, j]) / limit:.0f} % of its effort limit (at t = "
                f"{t_s[i]:.4g} s), so no tip force can be held there (capability 0)"
            )
    return tuple(out)
