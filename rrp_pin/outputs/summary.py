"""``summary.json``: the case, the joints, the peak efforts and the files, for programs.

One JSON object (CONTRACT's schema): ``"case"`` (the inputs in SI, in the config's tables,
so that the file's case can be run again), ``"joints"`` (names in column order),
``"peaks"`` (``{part: {joint: {"value", "time_s"}}}``, the signed value at the largest
magnitude and its first time), ``"files"`` (the names written), ``"effort_limits"``
(per joint, in use for the sizing; ``null`` for none), ``"task"`` (the motion: a
line's duration, rest at each via point and segments, with their end points, lengths and
times; a joint move's or a trajectory's data with its ``"kind"``:
`rrp_pin.analysis.motion_view`),
``"quasi_static"`` (the verdict: each joint's share and the 1 % speed-up), ``"motors"``
(what each motor must deliver), ``"capacity"`` (the weakest force capabilities),
``"tip_frame"``, ``"orientation"`` (whether the tool's orientation was held, and the
largest angle it turned), ``"robot"`` (the URDF's robot name, ``"rrp"`` for the RRP arm),
``"sizing"`` (the limiting joint, the margin and when, the smallest payload capacity)
and ``"warnings"`` (every warning line, as printed after ``warning:``).

A peak of an effort that is zero everywhere has ``"time_s": null``; numbers that are
round-off of zero are 0 (`rrp_pin.analysis.describe.round_off`).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence

import numpy as np

from rrp_pin.analysis.columns import DYNAMIC_PARTS, PARTS
from rrp_pin.analysis.describe import round_off
from rrp_pin.analysis.motion_view import view_of
from rrp_pin.analysis.result import Analysis
from rrp_pin.config.parse import case_as_config

__all__ = [
    "SUMMARY_JSON",
    "capacity_data",
    "motor_data",
    "orientation_data",
    "quasi_static_data",
    "robot_name",
    "sizing_data",
    "summary_data",
    "summary_json",
    "tip_frame",
]

SUMMARY_JSON = "summary.json"
"""File name of the summary in the output folder."""


def summary_data(analysis: Analysis, files: Sequence[str]) -> dict[str, object]:
    """The summary as a JSON-ready dict.

    Parameters
    ----------
    analysis
        The analysed case.
    files
        Names of the files written into the output folder.
    """
    peaks: dict[str, dict[str, dict[str, float | None]]] = {p: {} for p in (*PARTS, *DYNAMIC_PARTS)}
    for peak in analysis.peaks():
        when = None if peak.zero else peak.time_s
        peaks[peak.part][peak.joint] = {"value": peak.value, "time_s": when}
    limits = analysis.sizing.effort_limits
    return {
        "case": _case(analysis),
        "joints": list(analysis.joint_names),
        "peaks": peaks,
        "files": list(files),
        "effort_limits": {
            name: float(limit) if math.isfinite(limit) else None
            for name, limit in zip(analysis.joint_names, limits, strict=True)
        },
        "task": view_of(analysis).data(analysis),
        "quasi_static": quasi_static_data(analysis),
        "motors": motor_data(analysis),
        "capacity": capacity_data(analysis),
        "tip_frame": tip_frame(analysis),
        "orientation": orientation_data(analysis),
        "robot": robot_name(analysis),
        "sizing": sizing_data(analysis),
        "warnings": list(analysis.warnings),
    }


def _case(analysis: Analysis) -> dict[str, object]:
    """The case as config tables, its path's points without round-off of zero.

    A start from a robot's forward kinematics can have ``-2.7e-16`` m for 0.
    """
    case = case_as_config(analysis.case, analysis.task)
    path = case.get("path")
    if isinstance(path, dict):
        for key in ("start", "end"):
            if path.get(key) is not None:
                path[key] = round_off(path[key]).tolist()
        if path.get("via"):
            path["via"] = [round_off(point).tolist() for point in path["via"]]
    return case


def orientation_data(analysis: Analysis) -> dict[str, object]:
    """Whether the tool kept its start orientation, and how far it turned from it.

    ``"held"`` and ``"max_deviation_rad"``: the largest angle over the samples, round-off
    when held.
    """
    return {
        "held": analysis.orientation_held,
        "max_deviation_rad": float(round_off(analysis.orientation_deviation_rad)),
    }


def tip_frame(analysis: Analysis) -> str:
    """The frame that follows the path: ``"tip"`` for the RRP arm, else the robot's."""
    return analysis.arm.tip_frame


def robot_name(analysis: Analysis) -> str:
    """``"rrp"`` for the RRP arm; a robot's URDF name (``<robot name>``, else its spec's)."""
    return analysis.arm.name


def sizing_data(analysis: Analysis) -> dict[str, object]:
    """The sizing's answer over the whole motion (CONTRACT, "summary.json, more keys").

    ``"limiting_joint"`` (the joint with the largest utilisation ``|total| / limit`` over
    every sample), ``"margin"`` (1 - that utilisation: negative over a limit), ``"time_s"``
    (its first sample) and ``"payload_capacity_kg"`` (the smallest over the motion: the
    largest extra tip mass held at every sample). ``null`` where no joint has a limit
    (and for an unlimited payload).
    """
    sizing = analysis.sizing
    utilisation = sizing.utilisation
    payload = _number(float(np.min(sizing.payload_kg)))
    if np.all(np.isnan(utilisation)):
        return {
            "limiting_joint": None,
            "margin": None,
            "time_s": None,
            "payload_capacity_kg": payload,
        }
    i, j = np.unravel_index(int(np.nanargmax(utilisation)), utilisation.shape)
    return {
        "limiting_joint": analysis.joint_names[j],
        "margin": float(1.0 - utilisation[i, j]),
        "time_s": float(analysis.t_s[i]),
        "payload_capacity_kg": payload,
    }


def capacity_data(analysis: Analysis) -> dict[str, object]:
    """The weakest force capabilities along the motion and when (``null`` for unlimited).

    ``"direction"`` (the unit vector capacity along F is measured along), then for
    ``"along_force_N"``, ``"min_N"`` and ``"residual_min_N"`` the smallest value over the
    samples, its first time and its limiting joint, and ``"safety_factor_min"``.
    """
    capacity = analysis.capacity
    names = [*analysis.joint_names, None]
    out: dict[str, object] = {"direction": capacity.direction.tolist()}
    for key, values, joints in (
        ("along_force_N", capacity.along_force, capacity.along_force_joint),
        ("min_N", capacity.every_direction, capacity.every_direction_joint),
        ("residual_min_N", capacity.residual, capacity.residual_joint),
    ):
        i = int(np.argmin(values))
        out[key] = {
            "value": _number(values[i]),
            "time_s": float(analysis.t_s[i]),
            "joint": names[int(joints[i])],
        }
    safety = capacity.safety_factor
    out["safety_factor_min"] = None if np.all(np.isnan(safety)) else _number(np.nanmin(safety))
    return out


def _number(value: float) -> float | None:
    """A JSON number, or ``null`` for NaN and infinity."""
    return float(value) if math.isfinite(value) else None


def quasi_static_data(analysis: Analysis) -> dict[str, object]:
    """``{"share": {joint: peak |inertial| / peak |total|}, "speedup_1pct": k}`` (CONTRACT).

    Joints with zero total are left out of ``share`` and listed in ``"unloaded_but_moved"``
    when the motion loads them; ``speedup_1pct`` is ``null`` when nothing has inertia.
    """
    verdict = analysis.quasi_static
    return {
        "share": {
            name: float(share)
            for name, share in zip(analysis.joint_names, verdict.share, strict=True)
            if math.isfinite(share)
        },
        "speedup_1pct": _number(verdict.speedup_1pct),
        "peak_inertial": dict(
            zip(analysis.joint_names, verdict.peak_inertial.tolist(), strict=True)
        ),
        "unloaded_but_moved": list(verdict.unloaded_but_moved),
    }


def motor_data(analysis: Analysis) -> dict[str, dict[str, float | None]]:
    """Per joint what its motor must deliver (``rrp_pin.analysis.motor_sizing.MotorSizing``).

    ``peak_speed`` [rad/s or m/s], ``speed_share`` of the URDF velocity limit (``null``
    without one), ``peak_effort`` and ``rms_effort`` [N·m or N], ``peak_power_w`` [W],
    ``energy_j`` (net work) and ``positive_work_j`` [J].
    """
    motors = analysis.motors
    keys = (
        "peak_speed",
        "speed_share",
        "peak_effort",
        "rms_effort",
        "peak_power_w",
        "energy_j",
        "positive_work_j",
    )
    return {
        name: {key: _number(getattr(motors, key)[j]) for key in keys}
        for j, name in enumerate(analysis.joint_names)
    }


def summary_json(analysis: Analysis, files: Sequence[str]) -> str:
    """The ``summary.json`` text: `summary_data`, indented, floats in full precision."""
    return json.dumps(summary_data(analysis, files), indent=2, allow_nan=False) + "\n"
